/**
 * Specification of input parsing (src/ui/parse.ts): plain decimal numbers only, RangeErrors whose message names the
 * field and says what is wrong, and comma-separated lists of a fixed length.
 */

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { formatExact, formatNumberList, parseNumber, parseNumberList } from '../../../src/text/numbers';
import { thrown } from './helpers';

const LABEL = 'ψ (about z, °)';
const anyFinite = fc.double({ noNaN: true, noDefaultInfinity: true });

/** A lone (unpaired) UTF-16 surrogate: what slicing a string in the middle of an emoji leaves. */
const LONE_SURROGATE = /[\uD800-\uDBFF](?![\uDC00-\uDFFF])|(?<![\uD800-\uDBFF])[\uDC00-\uDFFF]/;

describe('parseNumber', () => {
  it.each<[string, number]>([
    ['12', 12],
    [' -0.5 ', -0.5],
    ['.5', 0.5],
    ['3.', 3],
    ['1e-3', 0.001],
    ['+2.5E+4', 25000],
    ['\u22121', -1], // Unicode minus sign
    ['\u22122.5e\u22123', -0.0025], // Unicode minus in the mantissa and the exponent
    ['0', 0],
    ['007', 7],
    ['\t7\n', 7],
    ['-.25', -0.25],
    ['1E3', 1000],
    ['1e+21', 1e21],
    ['5e-324', 5e-324],
    ['1.7976931348623157e308', Number.MAX_VALUE],
    ['0.1', 0.1],
  ])('accepts %j as %s', (text, expected) => {
    expect(parseNumber(text, LABEL)).toBe(expected);
  });

  it.each<[string, RegExp]>([
    ['', /is empty/],
    ['   ', /is empty/],
    ['\t\n', /is empty/],
    ['abc', /not a number/],
    ['1,5', /not a number/],
    ['0x10', /not a number/],
    ['0b1', /not a number/],
    ['Infinity', /not a number/],
    ['-Infinity', /not a number/],
    ['NaN', /not a number/],
    ['1 2', /not a number/],
    ['1e', /not a number/],
    ['e5', /not a number/],
    ['.', /not a number/],
    ['-', /not a number/],
    ['\u2212', /not a number/],
    ['--1', /not a number/],
    ['+-1', /not a number/],
    ['1.2.3', /not a number/],
    ['1e2.5', /not a number/],
    ['1_000', /not a number/],
    ['١٢', /not a number/], // Arabic-Indic digits
    ['1e999', /too large/],
    ['-1e999', /too large/],
  ])('refuses %j with a RangeError naming the field: %s', (text, what) => {
    const error = thrown(() => parseNumber(text, LABEL));
    expect(error).toBeInstanceOf(RangeError);
    expect(error.message).toContain(LABEL);
    expect(error.message).toMatch(what);
  });

  it('refuses a 401-digit integer (beyond float64) as too large', () => {
    const error = thrown(() => parseNumber(`1${'0'.repeat(400)}`, LABEL));
    expect(error).toBeInstanceOf(RangeError);
    expect(error.message).toContain(LABEL);
    expect(error.message).toMatch(/too large/);
  });

  it('quotes what was typed when it is not a number', () => {
    expect(thrown(() => parseNumber('  abc ', 'Angle')).message).toContain('"abc"');
  });

  it('keeps the message short for a very long junk string (truncated with …)', () => {
    const junk = 'x'.repeat(10_000);
    const { message } = thrown(() => parseNumber(junk, 'Angle'));
    expect(message.length).toBeLessThan(200);
    expect(message).toContain('…');
    expect(message).toContain('Angle');
    expect(message).toMatch(/not a number/);
  });

  it('does not cut a character in half when it truncates', () => {
    // 23 ASCII characters, then an emoji (two UTF-16 code units) straddling the cut.
    const { message } = thrown(() => parseNumber(`${'a'.repeat(23)}😀${'b'.repeat(50)}`, 'Angle'));
    expect(message).not.toMatch(LONE_SURROGATE);
  });

  it('property: parseNumber(String(x)) === x for every finite double', () => {
    fc.assert(
      fc.property(anyFinite, (x) => {
        expect(parseNumber(String(x), LABEL) === x).toBe(true);
      }),
      { numRuns: 5000 },
    );
  });

  it('property: parseNumber(formatExact(x)) === x, with surrounding whitespace too', () => {
    fc.assert(
      fc.property(anyFinite, fc.constantFrom('', ' ', '\t', '  \n'), (x, pad) => {
        expect(parseNumber(`${pad}${formatExact(x)}${pad}`, LABEL) === x).toBe(true);
      }),
    );
  });

  it('property: a Unicode minus in front of a positive number negates it', () => {
    fc.assert(
      fc.property(fc.double({ min: Number.MIN_VALUE, max: Number.MAX_VALUE, noNaN: true }), (x) => {
        expect(parseNumber(`\u2212${String(x)}`, LABEL)).toBe(-x);
      }),
    );
  });

  it('property: for any text, either a finite number or a RangeError naming the field', () => {
    const text = fc.oneof(
      fc.string(),
      fc.string({ unit: fc.constantFrom('0', '1', '9', '.', 'e', 'E', '+', '-', '\u2212', ' ', 'x', ',') }),
    );
    fc.assert(
      fc.property(text, (t) => {
        let value: number;
        try {
          value = parseNumber(t, LABEL);
        } catch (error) {
          expect(error).toBeInstanceOf(RangeError);
          expect((error as Error).message).toContain(LABEL);
          return;
        }
        expect(Number.isFinite(value)).toBe(true);
      }),
      { numRuns: 3000 },
    );
  });
});

describe('parseNumberList', () => {
  it.each<[string, number, number[]]>([
    ['1,0,0,0', 4, [1, 0, 0, 0]],
    [' 0.5 , -0.5,0.5,\u22120.5', 4, [0.5, -0.5, 0.5, -0.5]],
    ['3', 1, [3]],
    ['1,0,0,0,1,0,0,0,1', 9, [1, 0, 0, 0, 1, 0, 0, 0, 1]],
    ['0.7071067811865476,0,0,0.7071067811865476', 4, [Math.SQRT1_2, 0, 0, Math.SQRT1_2]],
  ])('parses %j (count %i) as %j', (text, count, expected) => {
    expect(parseNumberList(text, count, 'The quaternion')).toEqual(expected);
  });

  it.each<[string, number, number]>([
    ['1,0,0', 4, 3],
    ['1,0,0,0,0', 4, 5],
    ['', 4, 1],
    ['1 0 0 0', 4, 1],
    ['1,2', 9, 2],
  ])('refuses %j (count %i): RangeError mentioning the expected count and the %i found', (text, count, found) => {
    const error = thrown(() => parseNumberList(text, count, 'The quaternion'));
    expect(error).toBeInstanceOf(RangeError);
    expect(error.message).toContain('The quaternion');
    expect(error.message).toContain(`${count} comma-separated`);
    expect(error.message).toContain(`has ${found}`);
  });

  it.each<[string, number, RegExp]>([
    ['1,x,0,0', 2, /not a number/],
    ['1,,0,0', 2, /is empty/],
    ['1,0,0,1e999', 4, /too large/],
    ['NaN,0,0,0', 1, /not a number/],
  ])('refuses %j: RangeError naming the entry (number %i) and the problem', (text, index, what) => {
    const error = thrown(() => parseNumberList(text, 4, 'The quaternion'));
    expect(error).toBeInstanceOf(RangeError);
    expect(error.message).toContain('The quaternion');
    expect(error.message).toContain(`number ${index}`);
    expect(error.message).toMatch(what);
  });

  it('property: parseNumberList(formatNumberList(values), values.length) gives the values back exactly', () => {
    fc.assert(
      fc.property(fc.array(anyFinite, { minLength: 1, maxLength: 9 }), (values) => {
        const back = parseNumberList(formatNumberList(values), values.length, 'The list');
        expect(back).toHaveLength(values.length);
        back.forEach((v, i) => expect(v === values[i]).toBe(true));
      }),
    );
  });
});
