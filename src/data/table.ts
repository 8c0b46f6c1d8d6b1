/**
 * Reads every line of a text table (UTF-8 bytes, in chunks of any size) into numbers, by the rules of ./layout.ts.
 * A row that cannot be read (a wrong count of fields, a field that is not a number, an empty field) is never
 * dropped silently: it is a Refusal with its 1-based line number and a reason for the user.
 */

import { parseNumber } from '../text/numbers';
import { scanDecimal } from './decimal';
import { splitFields, type TableLayout } from './layout';

/** What to do at a row that cannot be read: leave it out and go on, or stop reading there. */
export type RefusalMode = 'skip' | 'stop';

export interface Refusal {
  /** 1-based line number in the file (every LF counts; the header, comments and blank lines too). */
  readonly line: number;
  readonly reason: string;
}

/** Refusals kept with their reasons; beyond this only counted. */
export const MAX_LISTED_REFUSALS = 1000;

export interface NumberTable {
  readonly columnCount: number;
  readonly rowCount: number;
  /** Row-major: row r, column c is values[r·columnCount + c]. */
  readonly values: Float64Array;
  /** The line number of each row. */
  readonly lines: Uint32Array;
  /** The first MAX_LISTED_REFUSALS refusals, in line order. */
  readonly refused: readonly Refusal[];
  readonly refusedCount: number;
  /** In 'stop' mode, the refusal reading stopped at (the rows are those before it); else null. */
  readonly stoppedAt: Refusal | null;
  /** Lines read (all of them, unless stopped). */
  readonly lineCount: number;
}

export interface TableReader {
  /** Reads the complete lines in `bytes` (with what was left of the previous chunk); keeps the last, partial one. */
  push(bytes: Uint8Array): void;
  /** Reads the last line (which needs no LF) and returns the table. Call once, after the last push. */
  finish(): NumberTable;
  readonly rowCount: number;
  readonly stopped: boolean;
}

export interface TableReaderOptions {
  readonly onRefused: RefusalMode;
  /** Rows to make room for at first (say, from the file size); the arrays grow as needed anyway. */
  readonly expectedRows?: number;
}

const LF = 10, CR = 13, SPACE = 32, TAB = 9, HASH = 35, QUOTE = 34;

const utf8 = new TextDecoder();

function concat(parts: readonly Uint8Array[]): Uint8Array {
  const length = parts.reduce((n, p) => n + p.length, 0);
  const out = new Uint8Array(length);
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}

export function createTableReader(layout: TableLayout, options: TableReaderOptions): TableReader {
  const columnCount = layout.columnCount;
  const headerLine = layout.headerLine ?? 0;
  const separator = layout.delimiter === ' ' ? -1 : layout.delimiter.charCodeAt(0);
  const spaces = separator === -1;
  const tabs = separator === TAB;
  const stopMode = options.onRefused === 'stop';

  let capacity = Math.max(1024, Math.ceil(options.expectedRows ?? 0));
  let values = new Float64Array(capacity * columnCount);
  let lines = new Uint32Array(capacity);
  let rowCount = 0;
  let lineNumber = 0;
  const refused: Refusal[] = [];
  let refusedCount = 0;
  let stoppedAt: Refusal | null = null;
  let carry: Uint8Array[] = [];
  let first = true;

  const columnLabel = (c: number): string => {
    const name = layout.names?.[c];
    return name ? `Column ${c + 1} (${name})` : `Column ${c + 1}`;
  };

  function refuse(reason: string): void {
    refusedCount++;
    const refusal = { line: lineNumber, reason };
    if (refused.length < MAX_LISTED_REFUSALS) refused.push(refusal);
    if (stopMode) stoppedAt = refusal;
  }

  function wrongCount(count: number): string {
    const source = layout.names && layout.names.length === columnCount ? 'the header names' : 'the first row has';
    const hint =
      separator === 44 && count > columnCount
        ? ' (a comma always separates numbers: write decimals with a point, like 0.5)'
        : '';
    return `This row has ${count} ${count === 1 ? 'value' : 'values'}, but ${source} ${columnCount}${hint}.`;
  }

  /** A field the fast path did not take (quoted, not ASCII, not a number, too large): parseNumber decides. */
  let fieldError = '';
  function slowField(b: Uint8Array, start: number, end: number, c: number): number {
    const text = splitFields(utf8.decode(b.subarray(start, end)), layout.delimiter)[0] ?? '';
    const label = columnLabel(c);
    if (text === '') {
      fieldError = `${label} is empty.`;
      return NaN;
    }
    try {
      return parseNumber(text, label);
    } catch (error) {
      if (!(error instanceof RangeError)) throw error;
      fieldError = error.message;
      return NaN;
    }
  }

  function grow(): void {
    capacity *= 2;
    const v = new Float64Array(capacity * columnCount);
    v.set(values);
    values = v;
    const l = new Uint32Array(capacity);
    l.set(lines);
    lines = l;
  }

  /** One line, bytes [start, end) without its LF. */
  function readLine(b: Uint8Array, start: number, end: number): void {
    lineNumber++;
    if (lineNumber === headerLine) return;
    let p = start;
    while (p < end) {
      const ch = b[p];
      if (ch === SPACE || ch === TAB || ch === CR) p++;
      else break;
    }
    if (p === end || b[p] === HASH) return;
    if (rowCount === capacity) grow();
    const base = rowCount * columnCount;
    let c = 0;
    fieldError = '';
    for (;;) {
      while (p < end) {
        const ch = b[p];
        if (ch === SPACE || ch === CR || (ch === TAB && !tabs)) p++;
        else break;
      }
      // The fast path: a plain decimal, read in place, then blanks and the end of the field.
      let done = false;
      if (c < columnCount && fieldError === '') {
        const after = scanDecimal(b, p, end, values, base + c);
        if (after > 0) {
          let q = after;
          while (q < end) {
            const ch = b[q];
            if (ch === SPACE || ch === CR || (ch === TAB && !tabs)) q++;
            else break;
          }
          if (q === end || b[q] === separator || b[q] === HASH || (spaces && q > after)) {
            const v = values[base + c]!;
            if (v - v === 0) {
              p = q;
              done = true;
            }
          }
        }
      }
      if (!done) {
        const fieldStart = p;
        if (p < end && b[p] === QUOTE) {
          p++;
          while (p < end) {
            if (b[p] === QUOTE) {
              if (b[p + 1] === QUOTE) p += 2;
              else {
                p++;
                break;
              }
            } else {
              p++;
            }
          }
        }
        while (p < end) {
          const ch = b[p];
          if (ch === separator || ch === HASH || (spaces && (ch === SPACE || ch === TAB || ch === CR))) break;
          p++;
        }
        let fieldEnd = p;
        while (fieldEnd > fieldStart) {
          const ch = b[fieldEnd - 1];
          if (ch === SPACE || ch === CR || (ch === TAB && !tabs)) fieldEnd--;
          else break;
        }
        if (c < columnCount && fieldError === '') values[base + c] = slowField(b, fieldStart, fieldEnd, c);
      }
      c++;
      if (spaces) {
        while (p < end && (b[p] === SPACE || b[p] === TAB || b[p] === CR)) p++;
        if (p >= end || b[p] === HASH) break;
      } else {
        if (p < end && b[p] === separator) {
          p++;
          continue;
        }
        break;
      }
    }
    if (c !== columnCount) refuse(wrongCount(c));
    else if (fieldError !== '') refuse(fieldError);
    else lines[rowCount++] = lineNumber;
  }

  /** The complete lines of b[start, end), which ends just after an LF. */
  function readLines(b: Uint8Array, start: number, end: number): void {
    let lineStart = start;
    while (lineStart < end && stoppedAt === null) {
      const lf = b.indexOf(LF, lineStart);
      readLine(b, lineStart, lf);
      lineStart = lf + 1;
    }
  }

  return {
    get rowCount() {
      return rowCount;
    },
    get stopped() {
      return stoppedAt !== null;
    },
    push(bytes: Uint8Array): void {
      if (stoppedAt !== null) return;
      let start = 0;
      if (first) {
        // The byte order mark may come split over the first chunks.
        if (carry.length > 0) {
          bytes = concat([...carry, bytes]);
          carry = [];
        }
        if (bytes.length < 3 && [0xef, 0xbb, 0xbf].slice(0, bytes.length).every((b, i) => bytes[i] === b)) {
          carry.push(bytes.slice());
          return;
        }
        first = false;
        if (bytes[0] === 0xef && bytes[1] === 0xbb && bytes[2] === 0xbf) start = 3;
      }
      if (carry.length > 0) {
        const lf = bytes.indexOf(LF, start);
        if (lf < 0) {
          carry.push(bytes.slice(start));
          return;
        }
        const line = concat([...carry, bytes.subarray(start, lf + 1)]);
        carry = [];
        readLines(line, 0, line.length);
        start = lf + 1;
      }
      const last = bytes.lastIndexOf(LF);
      if (last >= start) {
        readLines(bytes, start, last + 1);
        start = last + 1;
      }
      if (start < bytes.length && stoppedAt === null) carry.push(bytes.slice(start));
    },
    finish(): NumberTable {
      if (carry.length > 0 && stoppedAt === null) {
        const line = concat(carry);
        carry = [];
        readLine(line, 0, line.length);
      }
      return {
        columnCount,
        rowCount,
        values: values.subarray(0, rowCount * columnCount),
        lines: lines.subarray(0, rowCount),
        refused,
        refusedCount,
        stoppedAt,
        lineCount: lineNumber,
      };
    },
  };
}

/** The table of a whole text or byte array at once (tests, pasted text). */
export function readTable(input: string | Uint8Array, layout: TableLayout, options: TableReaderOptions): NumberTable {
  const reader = createTableReader(layout, options);
  reader.push(typeof input === 'string' ? new TextEncoder().encode(input) : input);
  return reader.finish();
}
