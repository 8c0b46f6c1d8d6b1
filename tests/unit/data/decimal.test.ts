/**
 * Specification of src/data/decimal.ts: readDecimal is exactly Number() on plain decimals and NaN on anything else;
 * writeShortest writes exactly formatExact(x) (String(x), −0 as "0"). Hand-checkable tables, then fast-check
 * properties over every kind of double, and the hard cases: decimals next to the midpoint between two doubles.
 */

import fc from 'fast-check';
import { describe, expect, it, vi } from 'vitest';
import {
  MAX_SHORTEST_LENGTH,
  POWER_RANGE,
  decidedRounding,
  powerOfTenDoubleDouble,
  readDecimal,
  sideOfInterval,
  writeShortest,
} from '../../../src/data/decimal';
import { formatExact } from '../../../src/text/numbers';

fc.configureGlobal({ seed: 0x5eed_da7a, numRuns: 3000 });
// Tens of thousands of numbers per property, on a machine shared by others.
vi.setConfig({ testTimeout: 60_000 });

const encoder = new TextEncoder();
const decoder = new TextDecoder();
const read = (text: string): number => {
  const bytes = encoder.encode(text);
  return readDecimal(bytes, 0, bytes.length);
};
const write = (x: number): string => {
  const out = new Uint8Array(MAX_SHORTEST_LENGTH);
  return decoder.decode(out.subarray(0, writeShortest(x, out, 0)));
};

const view = new DataView(new ArrayBuffer(8));
/** The double after x (towards +∞), for finite x ≥ 0. */
function nextUp(x: number): number {
  view.setFloat64(0, x);
  view.setBigUint64(0, view.getBigUint64(0) + 1n);
  return view.getFloat64(0);
}

/** The double before x (towards 0), for finite x > 0. */
function nextDown(x: number): number {
  view.setFloat64(0, x);
  view.setBigUint64(0, view.getBigUint64(0) - 1n);
  return view.getFloat64(0);
}

/** The exact decimal value of a finite double, as digits and a power of ten: x = digits · 10^exponent. */
function exactDecimal(x: number): { digits: bigint; exponent: number } {
  view.setFloat64(0, Math.abs(x));
  const bits = view.getBigUint64(0);
  const biased = Number(bits >> 52n);
  let mantissa = bits & ((1n << 52n) - 1n);
  if (biased !== 0) mantissa |= 1n << 52n;
  const e = (biased === 0 ? 1 : biased) - 1075;
  // m·2^e = m·5^−e · 10^e for e < 0.
  return e >= 0 ? { digits: mantissa << BigInt(e), exponent: 0 } : { digits: mantissa * 5n ** BigInt(-e), exponent: e };
}

describe('readDecimal', () => {
  it.each<[string, number]>([
    ['0', 0],
    ['1', 1],
    ['-2.5', -2.5],
    ['+2.5E+4', 25000],
    ['.5', 0.5],
    ['3.', 3],
    ['1e-3', 0.001],
    ['0.1', 0.1],
    ['0.30000000000000004', 0.30000000000000004],
    ['007', 7],
    ['0.000000000000000000000000000001234', 1.234e-30],
    ['9007199254740993', 9007199254740992], // 2^53 + 1: exactly between two doubles; ties go to the even one
    ['9007199254740995', 9007199254740996],
    ['1.7976931348623157e308', Number.MAX_VALUE],
    ['2.2250738585072014e-308', 2.2250738585072014e-308], // the smallest normal double
    ['5e-324', 5e-324], // the smallest subnormal
    ['1e400', Infinity], // beyond the largest double: Number() gives Infinity, and so does readDecimal
    ['1e-400', 0],
    ['1700000000.123456789', 1700000000.123456789], // a time stamp in ns: 19 significant digits
    ['123456789012345678901234567890', 1.2345678901234568e29], // 30 digits
  ])('%s is %s', (text, expected) => {
    expect(read(text)).toBe(expected);
    expect(read(text)).toBe(Number(text));
  });

  it('keeps the sign of zero, as Number() does', () => {
    expect(Object.is(read('-0'), -0)).toBe(true);
    expect(Object.is(read('-0.000e5'), -0)).toBe(true);
    expect(Object.is(read('0'), 0)).toBe(true);
  });

  it.each(['', '.', '-', '+', 'e5', '1e', '1e+', '--1', '1..2', '1.2.3', '0x10', 'Infinity', 'NaN', ' 1', '1 ', '1_000', '1,5', '١', '\u22121'])(
    '%j is not a plain decimal: NaN',
    (text) => {
      expect(read(text)).toBeNaN();
    },
  );

  it('reads only the bytes between start and end', () => {
    const bytes = encoder.encode('12,-0.25,3e2');
    expect([readDecimal(bytes, 0, 2), readDecimal(bytes, 3, 8), readDecimal(bytes, 9, 12)]).toEqual([12, -0.25, 300]);
  });

  it('is Number() of the shortest, 15-, 16-, 17- and 19-digit forms of any double', () => {
    fc.assert(
      fc.property(fc.double({ noNaN: true, noDefaultInfinity: true }), (x) =>
        [String(x), x.toPrecision(15), x.toPrecision(16), x.toPrecision(17), x.toExponential(18)].every((text) =>
          Object.is(read(text), Number(text)),
        ),
      ),
    );
  });

  it('is Number() of any string of up to 25 digits with a point and an exponent', () => {
    const digits = fc.string({ unit: fc.constantFrom(...'0123456789'), minLength: 1, maxLength: 25 });
    fc.assert(
      fc.property(digits, fc.nat(25), fc.integer({ min: -330, max: 330 }), fc.boolean(), (d, point, e, negative) => {
        const at = Math.min(point, d.length);
        const text = `${negative ? '-' : ''}${d.slice(0, at)}.${d.slice(at)}e${e}`;
        return Object.is(read(text), Number(text));
      }),
    );
  });

  it('is Number() next to the midpoint between two doubles (the hard cases for any fast path)', () => {
    // The exact midpoint between x and the next double, cut to 17 … 19 significant digits, and ±1 in the last one.
    fc.assert(
      fc.property(fc.double({ min: 1e-250, max: 1e250, noNaN: true }), fc.integer({ min: 17, max: 19 }), (x, keep) => {
        const a = exactDecimal(x), b = exactDecimal(nextUp(x));
        const scale = a.exponent - b.exponent; // align the two exponents
        const sum = scale >= 0 ? a.digits * 10n ** BigInt(scale) + b.digits : a.digits + b.digits * 10n ** BigInt(-scale);
        const exponent = Math.min(a.exponent, b.exponent);
        // midpoint = sum / 2 · 10^exponent = sum · 5 · 10^(exponent − 1)
        const mid = (sum * 5n).toString();
        const cut = mid.slice(0, keep);
        const e = exponent - 1 + (mid.length - keep);
        return [BigInt(cut) - 1n, BigInt(cut), BigInt(cut) + 1n].every((digits) => read(`${digits}e${e}`) === Number(`${digits}e${e}`));
      }),
    );
  });
});

describe('the rounding of a double-double, decided only outside the margin', () => {
  const ulp1 = 2 ** -52; // ulp(1) above 1; below 1 the gap is half of it
  it.each<[string, number, number, number]>([
    ['well below halfway: hi', 1, ulp1 * 0.25, 1],
    ['a little below halfway, outside the margin: hi', 1, (ulp1 / 2) * (1 - 2 ** -20), 1],
    ['within 2⁻⁴⁰ of halfway: undecided', 1, (ulp1 / 2) * (1 - 2 ** -40), NaN],
    ['exactly halfway: undecided', 1, ulp1 / 2, NaN],
    ['halfway below 1, where the gap is 2⁻⁵³: undecided', 1, -ulp1 / 4, NaN],
    ['a quarter gap below 1: hi', 1, -ulp1 / 8, 1],
    ['negative numbers alike', -3, -(2 ** -51) * (1 - 2 ** -40), NaN],
  ])('%s', (_, hi, lo, expected) => {
    expect(decidedRounding(hi, lo)).toBe(expected);
  });
});

describe('the shortest-decimal decisions, taken only outside the margin', () => {
  it.each<[number, number, 1 | 0 | -1]>([
    [0.5, 0.6, 1],
    [0.6 - 1e-5, 0.6, 1],
    [0.6 - 1e-7, 0.6, 0],
    [0.6, 0.6, 0],
    [0.6 + 1e-7, 0.6, 0],
    [0.6 + 1e-5, 0.6, -1],
    [Infinity, 11, -1],
  ])('a decimal %s from X, half-width %s: %s', (distance, u, side) => {
    expect(sideOfInterval(distance, u)).toBe(side);
  });
});

describe('readDecimal at exact ties that need an inexact power of ten', () => {
  // Between 2^52 and 2^53 the doubles are the integers, so k + 0.5 is exactly halfway (17 digits, E = −1); below,
  // k + 0.25 (18 digits) and k + 0.125 (19 digits). 10^−1 … 10^−3 are not doubles, so the double-double product
  // lands within ~2⁻¹⁰⁴ of the tie, on either side: only the margin sends these to Number(), which takes the even one.
  it.each<[string, number, number]>([
    ['k + 0.5 in [2^52, 2^53)', 2 ** 52, 0.5],
    ['k + 0.25 in [2^51, 2^52)', 2 ** 51, 0.25],
    ['k + 0.125 in [2^50, 2^51)', 2 ** 50, 0.125],
  ])('%s', (_, base, half) => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 2 ** 30 }), fc.boolean(), (k, negative) => {
        const text = `${negative ? '-' : ''}${base + k}${String(half).slice(1)}`;
        return Object.is(read(text), Number(text));
      }),
      { numRuns: 20000 },
    );
  });
});

describe('writeShortest', () => {
  it.each<[number, string]>([
    [0, '0'],
    [-0, '0'],
    [1, '1'],
    [-1, '-1'],
    [0.1, '0.1'],
    [0.30000000000000004, '0.30000000000000004'],
    [1 / 3, '0.3333333333333333'],
    [2 / 3, '0.6666666666666666'],
    [123.456, '123.456'],
    [-180, '-180'],
    [1e21, '1e+21'],
    [123456789012345680000, '123456789012345680000'],
    [1e-7, '1e-7'],
    [0.000001, '0.000001'],
    [1.5e-6, '0.0000015'],
    [-1.2345678901234567e-6, '-0.0000012345678901234567'], // the longest: MAX_SHORTEST_LENGTH
    [5e-324, '5e-324'],
    [Number.MAX_VALUE, '1.7976931348623157e+308'],
    [2 ** 53, '9007199254740992'],
    [2 ** 53 + 2, '9007199254740994'],
    [Math.PI, '3.141592653589793'],
    [180 / Math.PI, '57.29577951308232'],
  ])('%s is written %s', (x, expected) => {
    expect(write(x)).toBe(expected);
    expect(write(x)).toBe(formatExact(x));
  });

  it('never needs more than MAX_SHORTEST_LENGTH bytes', () => {
    expect(write(-1.2345678901234567e-6)).toHaveLength(MAX_SHORTEST_LENGTH);
  });

  it('writes at pos and returns the position after the number (what is before pos is left alone)', () => {
    const out = new Uint8Array(40).fill(35);
    const end = writeShortest(-0.5, out, 3);
    expect(end).toBe(7);
    expect(decoder.decode(out.subarray(0, end))).toBe('###-0.5');
  });

  it('is formatExact for any double', () => {
    fc.assert(
      fc.property(fc.double({ noNaN: true, noDefaultInfinity: true }), (x) => write(x) === formatExact(x)),
      { numRuns: 20000 },
    );
  });

  it('is formatExact for the numbers of rotation files: unit components, angles, time steps', () => {
    fc.assert(
      fc.property(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -360, max: 360, noNaN: true }), fc.nat(10_000_000), (u, angle, i) =>
        [u, angle, angle * (Math.PI / 180), i * 0.01, i / 1000, i * 1e-7, 1.7e9 + i * 0.001].every((x) => write(x) === formatExact(x)),
      ),
      { numRuns: 10000 },
    );
  });

  it('is formatExact next to every power of ten and of two', () => {
    for (let e = -320; e <= 308; e++) {
      const p = Number(`1e${e}`);
      for (const x of [p, nextUp(p), -p, p > 0 ? nextDown(p) : p]) expect(write(x), `near 1e${e}`).toBe(formatExact(x));
    }
    for (let e = -1074; e <= 1023; e++) {
      const p = 2 ** e;
      for (const x of [p, nextUp(p), p * 3]) if (Number.isFinite(x)) expect(write(x), `near 2^${e}`).toBe(formatExact(x));
    }
  });
});

describe('the double-double powers of ten', () => {
  it('are 10^s to within 2^-104 relative, checked in exact integer arithmetic', () => {
    let worst = 0;
    for (let s = -290; s <= POWER_RANGE.max; s++) {
      const [hi, lo] = powerOfTenDoubleDouble(s);
      // (hi + lo) − 10^s, scaled by 10^1100 so that everything is an integer (a double is digits · 10^e, e ≥ −1074).
      const scaled = (x: number): bigint => {
        const { digits, exponent } = exactDecimal(x);
        const v = digits * 10n ** BigInt(1100 + exponent);
        return x < 0 ? -v : v;
      };
      const exact = 10n ** BigInt(1100 + s);
      const error = scaled(hi) + scaled(lo) - exact;
      const relative = Math.abs(Number((error * 10n ** 40n) / exact)) / 1e40;
      worst = Math.max(worst, relative);
    }
    expect(worst).toBeLessThanOrEqual(2 ** -104);
  });
});
