/** Parsing what the user typed. Errors are RangeErrors with a message for the person who typed it. */

// A plain decimal number: 12, -0.5, .5, 3., 1e-3, +2.5E+4. No hex, no "Infinity", no empty string
// (Number() would take all three).
const DECIMAL = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?$/i;

/** At most 24 characters (code points, so no emoji is cut in half), for quoting what the user typed. */
function shorten(text: string): string {
  const characters = [...text.slice(0, 100)];
  return characters.length > 24 ? `${characters.slice(0, 24).join('')}…` : text;
}

/**
 * The number in `text`, or a RangeError naming `label`. Accepts the Unicode minus sign (−), as copied from text.
 */
export function parseNumber(text: string, label: string): number {
  const trimmed = text.trim().replace(/\u2212/g, '-');
  if (trimmed === '') throw new RangeError(`${label} is empty: enter a number.`);
  if (!DECIMAL.test(trimmed)) {
    throw new RangeError(`${label} is "${shorten(text.trim())}", which is not a number. Use digits, a point and an optional exponent, like -0.5 or 1e-3.`);
  }
  const value = Number(trimmed);
  if (!Number.isFinite(value)) throw new RangeError(`${label} is too large: it must be a finite number.`);
  return value;
}

/**
 * A comma-separated list of exactly `count` numbers (as in a URL fragment or an attribute), or a RangeError.
 */
export function parseNumberList(text: string, count: number, what: string): number[] {
  const parts = text.split(',');
  if (parts.length !== count) {
    throw new RangeError(`${what} needs ${count} comma-separated numbers, but has ${parts.length}.`);
  }
  return parts.map((part, i) => parseNumber(part, `${what}, number ${i + 1},`));
}
