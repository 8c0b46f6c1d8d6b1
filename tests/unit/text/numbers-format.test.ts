/**
 * Specification of number formatting (src/ui/format.ts): formatDisplay for the fields (6 decimals, trimmed, no "-0"),
 * formatExact for data attributes and URLs (shortest round trip), formatNumberList for "w,x,y,z".
 */

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { DISPLAY_DECIMALS, formatDisplay, formatExact, formatNumberList } from '../../../src/text/numbers';

const anyFinite = fc.double({ noNaN: true, noDefaultInfinity: true });
/** Below 1e21, where toFixed writes plain decimals. */
const plainRange = fc.double({ min: -1e20, max: 1e20, noNaN: true });

describe('DISPLAY_DECIMALS', () => {
  it('is 6', () => {
    expect(DISPLAY_DECIMALS).toBe(6);
  });
});

describe('formatDisplay', () => {
  it.each<[number, string]>([
    [30, '30'],
    [29.9999999999, '30'],
    [0.5, '0.5'],
    [-1e-17, '0'],
    [-0, '0'],
    [0, '0'],
    [1 / 3, '0.333333'],
    [2 / 3, '0.666667'],
    [-2.5, '-2.5'],
    [1e-7, '0'],
    [-1e-7, '0'],
    [123456.7, '123456.7'],
    [1, '1'],
    [-1, '-1'],
    [90, '90'],
    [100, '100'], // trailing zeros of an integer are kept
    [-180, '-180'],
    [-179.99999999, '-180'],
    [1.0000004, '1'],
    [1.0000006, '1.000001'],
    [0.000001, '0.000001'],
    [0.1, '0.1'],
    [Math.PI, '3.141593'],
    [-Math.SQRT1_2, '-0.707107'],
    [2e20, '200000000000000000000'],
  ])('formatDisplay(%s) is %j', (x, expected) => {
    expect(formatDisplay(x)).toBe(expected);
  });

  // toFixed switches to exponent notation at 1e21; the exponent's digits are not trailing decimal zeros.
  it.each<[number, string]>([
    [1e21, '1e+21'],
    [1.5e21, '1.5e+21'],
    [1.5e30, '1.5e+30'],
    [2.5e100, '2.5e+100'],
    [-1.25e40, '-1.25e+40'],
  ])('formatDisplay(%s) is %j (exponent kept whole)', (x, expected) => {
    expect(formatDisplay(x)).toBe(expected);
  });

  it.each<[number, number, string]>([
    [1 / 3, 2, '0.33'],
    [1 / 3, 10, '0.3333333333'],
    [1234.5678, 0, '1235'],
    [-0.4, 0, '0'],
    [2.5, 3, '2.5'],
    [10, 1, '10'],
  ])('formatDisplay(%s, %i decimals) is %j', (x, decimals, expected) => {
    expect(formatDisplay(x, decimals)).toBe(expected);
  });

  it('property: below 1e21, at most 6 decimals, no trailing zeros after the point, never "-0"', () => {
    fc.assert(
      fc.property(plainRange, (x) => {
        const s = formatDisplay(x);
        expect(s).toMatch(/^-?\d+(\.\d{0,5}[1-9])?$/);
        expect(s).not.toBe('-0');
      }),
      { numRuns: 2000 },
    );
  });

  it('property: for every finite x, the text reads back within 1e-6 of x', () => {
    // |Number(s) − x| ≤ |Number(s) − s| + |s − x| ≤ 2 · 5e-7: s is within 5e-7 of x, and Number(s) is the double nearest s.
    fc.assert(
      fc.property(anyFinite, (x) => {
        expect(Math.abs(Number(formatDisplay(x)) - x)).toBeLessThanOrEqual(1e-6);
      }),
      { numRuns: 2000 },
    );
  });

  it('property: formatDisplay(−x) is "-" + formatDisplay(x), or "0" when that is "0"', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1e20, noNaN: true }), (x) => {
        const positive = formatDisplay(x);
        expect(formatDisplay(-x)).toBe(positive === '0' ? '0' : `-${positive}`);
      }),
    );
  });
});

describe('formatExact', () => {
  it.each<[number, string]>([
    [0, '0'],
    [-0, '0'],
    [1, '1'],
    [0.1, '0.1'],
    [-2.5, '-2.5'],
    [1 / 3, '0.3333333333333333'],
    [Math.PI, '3.141592653589793'],
    [Math.SQRT1_2, '0.7071067811865476'],
    [1e21, '1e+21'],
    [1e-7, '1e-7'],
    [5e-324, '5e-324'],
    [Number.MAX_VALUE, '1.7976931348623157e+308'],
    [0.1 + 0.2, '0.30000000000000004'],
  ])('formatExact(%s) is %j', (x, expected) => {
    expect(formatExact(x)).toBe(expected);
  });

  it('property: Number(formatExact(x)) === x for every finite double, and the text is never "-0"', () => {
    fc.assert(
      fc.property(anyFinite, (x) => {
        const s = formatExact(x);
        expect(Number(s) === x).toBe(true);
        expect(s).not.toBe('-0');
      }),
      { numRuns: 5000 },
    );
  });

  it('property: the text is the shortest that round-trips (no fewer significant digits read back as x)', () => {
    fc.assert(
      fc.property(anyFinite.filter((x) => x !== 0), (x) => {
        const digits = formatExact(x).replace(/^-/, '').replace(/e.*$/, '').replace('.', '').replace(/^0+|0+$/g, '');
        if (digits.length > 1) expect(Number(x.toPrecision(digits.length - 1)) === x).toBe(false);
      }),
      { numRuns: 2000 },
    );
  });
});

describe('formatNumberList', () => {
  it.each<[readonly number[], string]>([
    [[1, 0, 0, 0], '1,0,0,0'],
    [[], ''],
    [[42], '42'],
    [[-0, 0.5, -1e-7], '0,0.5,-1e-7'],
    [[Math.SQRT1_2, 0, 0, Math.SQRT1_2], '0.7071067811865476,0,0,0.7071067811865476'],
    [[1e21, -5e-324], '1e+21,-5e-324'],
  ])('formatNumberList(%j) is %j', (values, expected) => {
    expect(formatNumberList(values)).toBe(expected);
  });

  it('property: splitting at commas gives back exactly the numbers', () => {
    fc.assert(
      fc.property(fc.array(anyFinite, { minLength: 1, maxLength: 9 }), (values) => {
        const parts = formatNumberList(values).split(',');
        expect(parts).toHaveLength(values.length);
        parts.forEach((part, i) => expect(Number(part) === values[i]).toBe(true));
      }),
    );
  });
});
