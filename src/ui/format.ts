/** Number formatting for what the user reads. */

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
