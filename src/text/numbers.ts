/**
 * Numbers as text: what the fields show (6 decimals), exact shortest round-trip decimals (links, data-quaternion, copy,
 * CSV), and parsing what the user typed. Parse errors are RangeErrors with a message for the person who typed it.
 */

/** Decimal places the fields show. */
export const DISPLAY_DECIMALS = 6;

/**
 * x rounded to `decimals` places, without trailing zeros and without "-0": 29.9999999999 shows as "30",
 * 0.5 as "0.5", −1e-17 as "0".
 */
export function formatDisplay(x: number, decimals = DISPLAY_DECIMALS): string {
  const fixed = x.toFixed(decimals);
  // toFixed switches to exponent notation from 1e21 on: trim only plain decimals.
  const trimmed = fixed.includes('.') && !fixed.includes('e') ? fixed.replace(/\.?0+$/, '') : fixed;
  return trimmed === '-0' ? '0' : trimmed;
}

/** The shortest decimal that reads back as exactly x (JavaScript's own round-trip rule), with −0 as "0". */
export function formatExact(x: number): string {
  return Object.is(x, -0) ? '0' : String(x);
}

/** "w,x,y,z" at full precision: what data-quaternion and the URL carry. */
export function formatNumberList(values: readonly number[]): string {
  return values.map(formatExact).join(',');
}

// A plain decimal number: 12, -0.5, .5, 3., 1e-3, +2.5E+4. No hex, no "Infinity", no empty string
// (Number() would take all three).
const DECIMAL = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?$/i;

/** At most 24 characters (code points, so no emoji is cut in half), for quoting what the user typed. */
export function shorten(text: string): string {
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
 * The decimal places a typed number was written to: "0.8660" 4, "1" 0, "1.5e-3" 4, "12e2" 0. Text that is not a
 * plain decimal gives 0.
 */
export function decimalPlaces(text: string): number {
  const match = /^[+-]?\d*(?:\.(\d*))?(?:e([+-]?\d+))?$/i.exec(text.trim().replace(/\u2212/g, '-'));
  if (!match) return 0;
  return Math.max(0, (match[1]?.length ?? 0) - Number(match[2] ?? 0));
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

// A number not glued to a word or another number: "r11", "3x3" and "3D" give none; a C#/C float suffix (0.5f, as Unity
// code has it) is allowed.
const NUMBER_IN_TEXT = /(?<![\w.])[+\-\u2212]?(?:\d+\.?\d*|\.\d+)(?:e[+\-\u2212]?\d+)?(?:f(?![\w.]))?(?![\w.])/giu;

/**
 * The numbers in pasted text, in reading order, as the text of each: "1, 0, 0, 0", "[[1, 0, 0], [0, 1, 0], …]"
 * (NumPy), "[1 0 0; 0 1 0; 0 0 1]" (MATLAB), tab- or line-separated columns, "w=1 x=0 …".
 */
export function findNumbers(text: string): string[] {
  return [...text.matchAll(NUMBER_IN_TEXT)].map((m) => m[0].replace(/f$/i, ''));
}
