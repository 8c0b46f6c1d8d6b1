/**
 * Specification of reading numbers out of what the user typed or pasted (src/text/numbers.ts): decimalPlaces, the
 * digits a number was typed to (for the matrix's rounding rule), and findNumbers, the numbers in pasted text: NumPy's
 * [[a, b, c], …], MATLAB's [a b c; d e f; g h i], tab- and line-separated columns, never parts of words.
 */

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { decimalPlaces, findNumbers, formatExact, parseNumber } from '../../../src/text/numbers';

describe('decimalPlaces', () => {
  it.each<[string, number]>([
    ['0.8660', 4],
    ['1', 0],
    ['1.', 0],
    ['-0.5', 1],
    ['+0.25', 2],
    ['.5', 1],
    [' 0.50 ', 2],
    ['\u22120.0998', 4], // unicode minus
    ['-0.0000', 4], // MATLAB's "−0.0000"
    ['1.5e-3', 4], // 0.0015
    ['1e-7', 7],
    ['12e2', 0],
    ['1.25e1', 1], // 12.5
    ['1.25E+1', 1],
    ['3.14159265358979', 14],
    ['0.7071067811865476', 16],
    ['abc', 0],
    ['', 0],
  ])('%j was typed to %i decimals', (text, places) => {
    expect(decimalPlaces(text)).toBe(places);
  });

  it('property: x.toFixed(d) has d decimals, for d in 0 … 20', () => {
    fc.assert(
      fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: true }), fc.integer({ min: 0, max: 20 }), (x, d) => {
        expect(decimalPlaces(x.toFixed(d))).toBe(d);
      }),
    );
  });
});

describe('findNumbers', () => {
  it.each<[string, string, string[]]>([
    ['a comma-separated list', '1, 0, 0, 0', ['1', '0', '0', '0']],
    ['without spaces', '0.5,-0.5,0.5,-0.5', ['0.5', '-0.5', '0.5', '-0.5']],
    [
      "NumPy's [[a, b, c], …]",
      '[[ 0.7036,  0.7036, -0.0998],\n [-0.7071,  0.7071,  0.    ],\n [ 0.0706,  0.0706,  0.995 ]]',
      ['0.7036', '0.7036', '-0.0998', '-0.7071', '0.7071', '0.', '0.0706', '0.0706', '0.995'],
    ],
    ["NumPy's repr with array(…)", 'array([[1., 0., 0.],\n       [0., 1., 0.],\n       [0., 0., 1.]])', ['1.', '0.', '0.', '0.', '1.', '0.', '0.', '0.', '1.']],
    ["MATLAB's [a b c; d e f; g h i]", '[0.7036 0.7036 -0.0998; -0.7071 0.7071 0; 0.0706 0.0706 0.9950]', ['0.7036', '0.7036', '-0.0998', '-0.7071', '0.7071', '0', '0.0706', '0.0706', '0.9950']],
    [
      "MATLAB's printed matrix (format short)",
      'dcm =\n\n    0.7036    0.7036   -0.0998\n   -0.7071    0.7071         0\n    0.0706    0.0706    0.9950\n',
      ['0.7036', '0.7036', '-0.0998', '-0.7071', '0.7071', '0', '0.0706', '0.0706', '0.9950'],
    ],
    ['tab-separated columns (a spreadsheet)', '1\t0\t0\n0\t1\t0\n0\t0\t1\n', ['1', '0', '0', '0', '1', '0', '0', '0', '1']],
    ['Windows line ends', '0.5\r\n0.5\r\n0.5\r\n0.5', ['0.5', '0.5', '0.5', '0.5']],
    ['exponents', '1e-3 2.5E+4 -6.1e-17', ['1e-3', '2.5E+4', '-6.1e-17']],
    ['a unicode minus, also in an exponent', '\u22120.5, 1e\u22123', ['\u22120.5', '1e\u22123']],
    ['named values', 'w=1 x=0 y=0 z=0', ['1', '0', '0', '0']],
    ['C float suffixes', 'new Quaternion(0.5f, -0.5f, 0.5f, 1f)', ['0.5', '-0.5', '0.5', '1']],
    ['a leading plus and a bare point', '+2 .5 3.', ['+2', '.5', '3.']],
  ])('%s', (_, text, numbers) => {
    expect(findNumbers(text)).toEqual(numbers);
  });

  it.each<[string, string]>([
    ['r11', 'a field name'],
    ['matrix.r12', 'an input name'],
    ['3x3', 'glued to a word'],
    ['a 3D rotation', 'a number glued to a letter (not a C double suffix)'],
    ['x1y2', 'inside a word'],
    ['1.2.3', 'a version number'],
    ['NaN Infinity -Infinity', 'words'],
    ['', 'nothing'],
  ])('%j gives no numbers (%s)', (text) => {
    expect(findNumbers(text)).toEqual([]);
  });

  it('finds the numbers among labels: "r11 = 0.5, r12 = -0.5" is 0.5 and -0.5', () => {
    expect(findNumbers('r11 = 0.5, r12 = -0.5')).toEqual(['0.5', '-0.5']);
  });

  it('every number it finds is one the fields accept, with the value it was written as', () => {
    const found = findNumbers('[[1., -0.5], [\u22120.25, 2e-3], [3.0f, +4]]');
    expect(found.map((text) => parseNumber(text, 'x'))).toEqual([1, -0.5, -0.25, 0.002, 3, 4]);
  });

  it('property: any finite numbers written out and joined by any of the separators people paste are found, in order, exactly', () => {
    const separator = fc.constantFrom(', ', ',', ' ', '  ', '\t', '\n', '; ', '], [', '\r\n');
    fc.assert(
      fc.property(fc.array(fc.double({ noNaN: true, noDefaultInfinity: true }), { minLength: 1, maxLength: 12 }), separator, (values, sep) => {
        const texts = values.map(formatExact);
        const found = findNumbers(`[${texts.join(sep)}]`);
        expect(found).toEqual(texts);
        expect(found.map((t) => parseNumber(t, 'x'))).toEqual(values.map((v) => v + 0));
      }),
      { numRuns: 1000 },
    );
  });
});
