/**
 * The layout of a text table, found from its first lines: the separator, the header row if any, the number of
 * columns. Rules (the same in ./table.ts, which reads every line):
 *
 * - Lines end in LF or CRLF; a UTF-8 byte order mark at the start is ignored.
 * - Blank lines and lines whose first non-blank character is # are skipped; so is anything after a # on a line.
 * - The separator is a comma if the first rows have one, else a tab if tabs split the first two lines into as many
 *   fields each, else runs of spaces and tabs.
 *   A comma always separates: it is never a decimal mark (decimals are written with a point).
 * - The first line that is not blank or a comment is the header if any of its fields is not a number. Header names
 *   may be quoted ("roll (deg)", with "" for a quote inside). Without a header, a comment line just before the
 *   first row names the columns if it has as many fields (as in `# timestamp tx ty tz qx qy qz qw`).
 * - Every row has as many fields as the first row.
 */

import { parseNumber } from '../text/numbers';

/** ' ' means runs of spaces and tabs. */
export type Delimiter = ',' | '\t' | ' ';

export interface TableLayout {
  readonly delimiter: Delimiter;
  /** The 1-based line number of the header row (skipped when reading), or null. */
  readonly headerLine: number | null;
  /** The column names: from the header row, or from a comment line just before the first row; else null. */
  readonly names: readonly string[] | null;
  /** Fields per row: those of the first row (or of the header when no row follows it in the text scanned). */
  readonly columnCount: number;
}

export interface ScannedLayout {
  readonly layout: TableLayout;
  /** The first rows that are all numbers (at most SAMPLE_ROWS), row-major, `layout.columnCount` per row. */
  readonly sample: Float64Array;
  readonly sampleRows: number;
}

/** Rows the guess looks at. */
export const SAMPLE_ROWS = 200;

/** The fields of a line, split at `delimiter` outside double quotes; each trimmed and unquoted. */
export function splitFields(line: string, delimiter: Delimiter): string[] {
  const fields: string[] = [];
  let i = 0;
  const n = line.length;
  const isBlank = (ch: string | undefined): boolean => ch === ' ' || ch === '\t' || ch === '\r';
  for (;;) {
    while (i < n && isBlank(line[i]) && !(delimiter === '\t' && line[i] === '\t')) i++;
    if (delimiter === ' ' && i >= n) break;
    let field = '';
    if (line[i] === '"') {
      i++;
      for (; i < n; i++) {
        if (line[i] === '"') {
          if (line[i + 1] === '"') {
            field += '"';
            i++;
          } else {
            i++;
            break;
          }
        } else {
          field += line[i];
        }
      }
      // Anything after the closing quote, up to the separator, is kept too.
      let rest = '';
      while (i < n && !isSeparator(line[i]!, delimiter)) rest += line[i++];
      field += rest.trim();
    } else {
      while (i < n && !isSeparator(line[i]!, delimiter)) field += line[i++];
      field = field.trim();
    }
    fields.push(field);
    if (i >= n) break;
    i++; // the separator
    if (delimiter !== ' ' && i >= n) {
      fields.push('');
      break;
    }
  }
  return fields;
}

function isSeparator(ch: string, delimiter: Delimiter): boolean {
  return delimiter === ' ' ? ch === ' ' || ch === '\t' : ch === delimiter;
}

/** The line without a # comment (outside quotes) and without its CR. */
function stripComment(line: string): string {
  let quoted = false;
  for (let i = 0; i < line.length; i++) {
    const ch = line[i];
    if (ch === '"') quoted = !quoted;
    else if (ch === '#' && !quoted) return line.slice(0, i);
  }
  return line.endsWith('\r') ? line.slice(0, -1) : line;
}

function isNumber(field: string): boolean {
  try {
    parseNumber(field, 'x');
    return true;
  } catch (error) {
    if (error instanceof RangeError) return false;
    throw error;
  }
}

/**
 * The layout of the text that starts with `head`. `complete`: head is the whole text (else its last line, which may be
 * cut, is not looked at). Throws RangeError, with a message for the user, when there is no row of numbers or the
 * lines end in CR alone (classic Mac OS).
 */
export function scanLayout(head: string, complete: boolean): ScannedLayout {
  const text = head.charCodeAt(0) === 0xfeff ? head.slice(1) : head;
  if (!text.includes('\n') && text.includes('\r') && text.indexOf('\r') < text.length - 1) {
    throw new RangeError(
      'The lines of this text end in a carriage return alone (classic Mac OS). Save it with LF or CRLF line endings and open it again.',
    );
  }
  const lines = text.split('\n');
  if (!complete && lines.length > 1) lines.pop();

  // Content lines: not blank, not a comment. Keep their line numbers and the last comment before the first one.
  const content: { line: number; text: string }[] = [];
  let commentBefore: string | null = null;
  for (let i = 0; i < lines.length && content.length < SAMPLE_ROWS + 1; i++) {
    const raw = lines[i]!;
    const trimmed = raw.trim();
    if (trimmed === '') continue;
    if (trimmed.startsWith('#')) {
      if (content.length === 0) commentBefore = trimmed.slice(1);
      continue;
    }
    const stripped = stripComment(raw);
    if (stripped.trim() === '') continue;
    content.push({ line: i + 1, text: stripped });
  }
  if (content.length === 0) {
    throw new RangeError('There are no rows of numbers here: only blank lines and # comments.');
  }

  const firstTwo = content.slice(0, 2).map((c) => c.text);
  // Tabs separate only if they split the first lines into the same count of fields (else they are just blanks).
  const tabCounts = firstTwo.map((t) => splitFields(t, '\t').length);
  const delimiter: Delimiter = firstTwo.some((t) => t.includes(','))
    ? ','
    : tabCounts[0]! > 1 && tabCounts.every((n) => n === tabCounts[0])
      ? '\t'
      : ' ';
  const firstFields = splitFields(content[0]!.text, delimiter);
  const hasHeader = !firstFields.every(isNumber);
  const rows = hasHeader ? content.slice(1) : content;
  if (rows.length === 0) throw new RangeError('There is a header row, but no rows of numbers after it.');

  const firstRowFields = splitFields(rows[0]!.text, delimiter);
  const columnCount = firstRowFields.length;
  let names: string[] | null = hasHeader ? firstFields : null;
  if (!hasHeader && commentBefore !== null) {
    const commentNames = [delimiter, ' ' as const].map((d) => splitFields(commentBefore!, d)).find((f) => f.length === columnCount);
    if (commentNames && !commentNames.every(isNumber)) names = commentNames;
  }

  const sample = new Float64Array(SAMPLE_ROWS * columnCount);
  let sampleRows = 0;
  for (const row of rows) {
    if (sampleRows === SAMPLE_ROWS) break;
    const fields = splitFields(row.text, delimiter);
    if (fields.length !== columnCount || !fields.every(isNumber)) continue;
    fields.forEach((f, c) => (sample[sampleRows * columnCount + c] = parseNumber(f, 'x')));
    sampleRows++;
  }
  return {
    layout: { delimiter, headerLine: hasHeader ? content[0]!.line : null, names, columnCount },
    sample: sample.slice(0, sampleRows * columnCount),
    sampleRows,
  };
}
