/**
 * Specification of reading a typed matrix (src/text/forms.ts, readMatrix): a rotation rounded to the digits typed
 * is accepted, made exact, and the form says by how much ("Rounded input: made orthonormal, largest change …");
 * a matrix further off than its digits explain is refused with the "Use nearest rotation" repair; a mirror
 * (determinant −1) is refused as a reflection, with no repair. Both meanings: active (R) and passive (the DCM Rᵀ).
 * Expected values: by hand here, MATLAB's documented angle2dcm output, and tests/support.
 */

import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import type { Quat } from '../../../src/math/types';
import { DEFAULT_CONVENTIONS, type Conventions } from '../../../src/text/conventions';
import { FormInputError, formById, readText, showText, type ReadResult } from '../../../src/text/forms';
import { formatDisplay } from '../../../src/text/numbers';
import { matTimes, type Mat9 } from '../../support/rotation';
import {
  angle2dcm,
  elementary,
  formatShort,
  largestDifference,
  quatMatrix,
  rotationAngle,
  sequenceQuat,
  transpose,
} from '../../support/conventions';
import { MEANINGS, WorstLog, anyRotation, randomRotation, readBackBound } from './helpers';

const matrix = formById('matrix');
const ACTIVE: Conventions = DEFAULT_CONVENTIONS;
const PASSIVE: Conventions = { ...DEFAULT_CONVENTIONS, matrixMeaning: 'passive' };
const inMeaning = (meaning: Conventions['matrixMeaning']): Conventions => (meaning === 'active' ? ACTIVE : PASSIVE);
/** What the fields show for R under c: R, or Rᵀ for passive. */
const shownAs = (m: Mat9, c: Conventions): Mat9 => (c.matrixMeaning === 'passive' ? transpose(m) : m);

const ROUNDED_NOTE = /^Rounded input: made orthonormal, largest change (\d[\d.e+-]*)\.$/;
const REPAIRED_NOTE = /^Applied the nearest rotation: the largest change is r([1-3])([1-3]), by (\d[\d.e+-]*)\.$/;

const log = new WorstLog();
afterAll(() => console.log(`Rounded matrices read back, rotation angle (rad):\n  ${log.lines().join('\n  ')}`));

/** The error readText throws for these texts (fails the test when it throws none, or not a FormInputError). */
function refusal(texts: readonly string[], c: Conventions): FormInputError {
  try {
    readText(matrix, texts, c);
  } catch (error) {
    if (error instanceof FormInputError) return error;
    throw error;
  }
  throw new Error(`${texts.join(', ')} was accepted`);
}

/** Largest |MᵀM − I| entry, by hand. */
function orthonormalityError(m: Mat9): number {
  return largestDifference(matTimes(transpose(m), m), [1, 0, 0, 0, 1, 0, 0, 0, 1]);
}

/**
 * The note of an accepted rounded matrix is true: it is there when the typed matrix is not orthonormal, and the
 * change it states is (to its 2 digits) the largest entry change from what was typed to the rotation applied.
 */
function expectTrueNote(result: ReadResult, typed: Mat9, c: Conventions): void {
  const applied = shownAs(quatMatrix(result.rotation), c);
  const change = largestDifference(typed, applied);
  if (result.note === undefined) {
    // Only an exact rotation (to float64 rounding) is applied without a word.
    expect(orthonormalityError(typed)).toBeLessThanOrEqual(1e-14);
    expect(change).toBeLessThanOrEqual(1e-14);
    return;
  }
  const stated = Number(ROUNDED_NOTE.exec(result.note)?.[1]);
  expect(result.note).toMatch(ROUNDED_NOTE);
  expect(Math.abs(stated - change), `${result.note} (measured ${change})`).toBeLessThanOrEqual(0.051 * change + 1e-15);
}

describe('a rotation rounded to the digits typed is accepted, with a note that says by how much it moved', () => {
  it.each(MEANINGS)('every matrix the form shows (6 decimals) reads back, in %s meaning', (meaning) => {
    const c = inMeaning(meaning);
    fc.assert(
      fc.property(anyRotation, (q) => {
        const texts = showText(matrix, q, c);
        const result = readText(matrix, texts, c);
        expectTrueNote(result, texts.map(Number) as unknown as Mat9, c);
        const angle = rotationAngle(result.rotation, q);
        log.record(`6 decimals, ${meaning}`, angle, readBackBound('matrix', c));
        expect(angle).toBeLessThanOrEqual(readBackBound('matrix', c));
      }),
      { numRuns: 3000 },
    );
  });

  it.each(MEANINGS)("every 4-decimal matrix, as MATLAB's `format short` prints it, reads back, in %s meaning", (meaning) => {
    const c = inMeaning(meaning);
    const h = 5e-5;
    fc.assert(
      fc.property(anyRotation, (q) => {
        const typed = shownAs(quatMatrix(q), c);
        const texts = typed.map(formatShort);
        const result = readText(matrix, texts, c);
        expectTrueNote(result, texts.map(Number) as unknown as Mat9, c);
        const angle = rotationAngle(result.rotation, q);
        log.record(`4 decimals (format short), ${meaning}`, angle, readBackBound('matrix', c, h));
        expect(angle).toBeLessThanOrEqual(readBackBound('matrix', c, h));
      }),
      { numRuns: 3000 },
    );
  });

  it('any number of decimals from 1 to 12, with or without trailing zeros', () => {
    fc.assert(
      fc.property(anyRotation, fc.integer({ min: 1, max: 12 }), fc.boolean(), fc.constantFrom(...MEANINGS), (q, d, trim, meaning) => {
        const c = inMeaning(meaning);
        const typed = shownAs(quatMatrix(q), c);
        // Trimmed ("0.5" among "0.7071"), an entry has fewer decimals, so it is allowed more: still accepted.
        const texts = typed.map((x) => (trim ? formatDisplay(x, d) : x.toFixed(d)));
        const result = readText(matrix, texts, c);
        expectTrueNote(result, texts.map(Number) as unknown as Mat9, c);
        expect(rotationAngle(result.rotation, q)).toBeLessThanOrEqual(readBackBound('matrix', c, 0.5 * 10 ** -d));
      }),
      { numRuns: 3000 },
    );
  });

  it.each<[string, string[], number]>([
    // Hand-checked: the nearest rotation of [1 k; 0 1] (in the xy block) turns about z by −atan(k/2), so r12 moves
    // by k − sin(atan(k/2)).
    ['1 + 0.02 in r12, typed to 2 decimals: within rounding to 2 decimals', ['1', '0.02', '0', '0', '1', '0', '0', '0', '1'], 0.02 - Math.sin(Math.atan(0.01))],
    ['0.001 in r12, typed to 3 decimals', ['1', '0.001', '0', '0', '1', '0', '0', '0', '1'], 0.001 - Math.sin(Math.atan(0.0005))],
    ['1e-8 in r12 (8 decimals)', ['1', '1e-8', '0', '0', '1', '0', '0', '0', '1'], 1e-8 - Math.sin(Math.atan(5e-9))],
    ['Rz(30°) to 3 decimals', ['0.866', '-0.5', '0', '0.5', '0.866', '0', '0', '0', '1'], NaN],
  ])('%s', (_, texts, change) => {
    const result = readText(matrix, texts, ACTIVE);
    expect(result.note).toMatch(ROUNDED_NOTE);
    if (!Number.isNaN(change)) expect(result.note).toBe(`Rounded input: made orthonormal, largest change ${change.toPrecision(2)}.`);
    expectTrueNote(result, texts.map(Number) as unknown as Mat9, ACTIVE);
  });

  it.each<[string, string[], Quat]>([
    ['the identity', ['1', '0', '0', '0', '1', '0', '0', '0', '1'], [1, 0, 0, 0]],
    ['the identity, typed with decimals', ['1.0000', '0.0000', '-0.0000', '0', '1.0000', '0', '0', '0', '1.0000'], [1, 0, 0, 0]],
    ['Rz(90°)', ['0', '-1', '0', '1', '0', '0', '0', '0', '1'], [Math.SQRT1_2, 0, 0, Math.SQRT1_2]],
    ['a half turn about y', ['-1', '0', '0', '0', '1', '0', '0', '0', '-1'], [0, 0, 1, 0]],
  ])('an exact rotation (%s) is applied without a note', (_, texts, expected) => {
    const result = readText(matrix, texts, ACTIVE);
    expect(result.note).toBeUndefined();
    expect(rotationAngle(result.rotation, expected)).toBeLessThanOrEqual(1e-15);
  });
});

describe("MATLAB's documented angle2dcm examples, typed as MATLAB prints them, read as the DCM (passive)", () => {
  it("tests/support's angle2dcm prints exactly MATLAB's documented output", () => {
    // uk.mathworks.com/help/aerotbx/ug/angle2dcm.html: dcm = angle2dcm(0.7854, 0.1, 0).
    expect(angle2dcm(0.7854, 0.1, 0).map(formatShort)).toEqual(
      ['0.7036', '0.7036', '-0.0998', '-0.7071', '0.7071', '0', '0.0706', '0.0706', '0.9950'],
    );
    // The same page: angle2dcm(pitch, roll, yaw, 'YXZ') with pitch 0.1, roll 0, yaw 0.7854.
    expect(angle2dcm(0.1, 0, 0.7854, 'YXZ').map(formatShort)).toEqual(
      ['0.7036', '0.7071', '-0.0706', '-0.7036', '0.7071', '0.0706', '0.0998', '0', '0.9950'],
    );
  });

  it.each<[string, string[], Conventions['eulerSequence'], [number, number, number]]>([
    ["angle2dcm(0.7854, 0.1, 0): yaw, pitch, roll in 'ZYX'", ['0.7036', '0.7036', '-0.0998', '-0.7071', '0.7071', '0', '0.0706', '0.0706', '0.9950'], 'ZYX', [0.7854, 0.1, 0]],
    ["angle2dcm(0.1, 0, 0.7854, 'YXZ'): pitch, roll, yaw in 'YXZ'", ['0.7036', '0.7071', '-0.0706', '-0.7036', '0.7071', '0.0706', '0.0998', '0', '0.9950'], 'YXZ', [0.1, 0, 0.7854]],
  ])('%s reads back to the 4 digits', (_, printed, eulerSequence, angles) => {
    const c: Conventions = { eulerSequence, units: 'rad', quatOrder: 'wxyz', matrixMeaning: 'passive' };
    const result = readText(matrix, printed, c);
    expect(result.note).toMatch(ROUNDED_NOTE);
    expect(Number(ROUNDED_NOTE.exec(result.note!)![1])).toBeLessThanOrEqual(1e-4);
    const read = formById('euler').show(result.rotation, c);
    expect(read.map((a) => Number(a.toFixed(4)) + 0)).toEqual(angles);
    // And the rotation is MATLAB's: the active R = dcmᵀ of the exact angles, to what 4 decimals allow.
    const exact = sequenceQuat(angles, eulerSequence as never);
    expect(rotationAngle(result.rotation, exact)).toBeLessThanOrEqual(readBackBound('matrix', c, 5e-5));
  });

  it('read as active instead, the same numbers are the inverse rotation: not yaw 0.7854', () => {
    const printed = ['0.7036', '0.7036', '-0.0998', '-0.7071', '0.7071', '0', '0.0706', '0.0706', '0.9950'];
    const c: Conventions = { eulerSequence: 'ZYX', units: 'rad', quatOrder: 'wxyz', matrixMeaning: 'active' };
    const [yaw] = formById('euler').show(readText(matrix, printed, c).rotation, c);
    expect(Math.abs(yaw! - 0.7854)).toBeGreaterThan(0.1);
  });
});

describe('a matrix further off than its digits explain is refused, with "Use nearest rotation"', () => {
  /** [1 k 0; 0 1 0; 0 0 1]: the nearest rotation turns about z by −atan(k/2) (maximize trace(Rᵀ·M) = 2 cos − k sin). */
  const shearNearest = (k: number): Quat => [Math.cos(-Math.atan(k / 2) / 2), 0, 0, Math.sin(-Math.atan(k / 2) / 2)];

  it.each<[string, string[], RegExp, Quat, string]>([
    [
      '0.25 in r12 (2 decimals: rounding explains 0.005)',
      ['1', '0.25', '0', '0', '1', '0', '0', '0', '1'],
      /columns 1 and 2 are not perpendicular/,
      shearNearest(0.25),
      `Applied the nearest rotation: the largest change is r12, by ${(0.25 - Math.sin(Math.atan(0.125))).toPrecision(3)}.`,
    ],
    [
      '0.001000 in r12 (6 decimals, though 0.001 with 3 is accepted)',
      ['1.000000', '0.001000', '0.000000', '0.000000', '1.000000', '0.000000', '0.000000', '0.000000', '1.000000'],
      /not perpendicular/,
      shearNearest(0.001),
      `Applied the nearest rotation: the largest change is r12, by ${(0.001 - Math.sin(Math.atan(0.0005))).toPrecision(3)}.`,
    ],
    [
      '5e-7 in r12 with 7 decimals: a rotation to 1e-6, but not to the digits typed',
      ['1', '0.0000005', '0', '0', '1', '0', '0', '0', '1'],
      /^This matrix is not a rotation to the digits typed: the nearest rotation differs from it by up to 2\.5e-7, more than rounding/,
      shearNearest(5e-7),
      'Applied the nearest rotation: the largest change is r12, by 2.50e-7.',
    ],
    ['2·I (columns of length 2)', ['2', '0', '0', '0', '2', '0', '0', '0', '2'], /column 1 has length 2/, [1, 0, 0, 0], 'Applied the nearest rotation: the largest change is r11, by 1.00.'],
  ])('%s', (_, texts, message, nearest, note) => {
    const error = refusal(texts, ACTIVE);
    expect(error).toBeInstanceOf(RangeError);
    expect(error.message).toMatch(/not a rotation/);
    expect(error.message).toMatch(message);
    expect(error.fields).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8]);
    expect(error.repair?.label).toBe('Use nearest rotation');
    const repaired = error.repair!.apply();
    expect(rotationAngle(repaired.rotation, nearest)).toBeLessThanOrEqual(1e-12);
    expect(repaired.note).toBe(note);
  });

  it('property: a rotation rounded to d decimals with one entry off by 20 units of the last decimal is refused; the repair is the nearest rotation', () => {
    fc.assert(
      fc.property(
        randomRotation,
        fc.integer({ min: 2, max: 8 }),
        fc.integer({ min: 0, max: 8 }),
        fc.constantFrom(-1, 1),
        fc.constantFrom(...MEANINGS),
        (q, d, entry, sign, meaning) => {
          const c = inMeaning(meaning);
          const typed = [...shownAs(quatMatrix(q), c).map((x) => Number(x.toFixed(d)))];
          typed[entry] = Number((typed[entry]! + sign * 20 * 10 ** -d).toFixed(d));
          const texts = typed.map((x) => x.toFixed(d));
          const error = refusal(texts, c);
          expect(error.message).toMatch(/not a rotation/);
          expect(error.fields).toHaveLength(9);
          expect(error.repair?.label).toBe('Use nearest rotation');
          const repaired = error.repair!.apply();
          const match = REPAIRED_NOTE.exec(repaired.note ?? '');
          expect(match, repaired.note).not.toBeNull();
          // The note names the shown entry that changed most, and by how much (3 digits).
          const applied = shownAs(quatMatrix(repaired.rotation), c);
          const changes = typed.map((v, i) => Math.abs(v - applied[i]!));
          const named = 3 * (Number(match![1]) - 1) + (Number(match![2]) - 1);
          expect(changes[named]).toBeGreaterThanOrEqual(Math.max(...changes) - 1e-12);
          expect(Math.abs(Number(match![3]) - changes[named]!)).toBeLessThanOrEqual(0.006 * changes[named]! + 1e-15);
          // Nearest in the Frobenius norm: no closer than the rotation it was rounded from, nor than small turns of it.
          const distance = (r: Mat9) => Math.hypot(...typed.map((v, i) => v - r[i]!));
          const best = distance(applied);
          expect(best).toBeLessThanOrEqual(distance(shownAs(quatMatrix(q), c)) + 1e-12);
          for (const axis of [0, 1, 2] as const) {
            for (const turn of [-1e-3, 1e-3]) {
              expect(best).toBeLessThanOrEqual(distance(matTimes(applied, elementary(axis, turn))) + 1e-12);
            }
          }
        },
      ),
      { numRuns: 2000 },
    );
  });

  it('a field that is not a number is refused on its own, with no repair (there is no matrix to be near)', () => {
    const error = refusal(['1', '0', '0', '0', 'abc', '0', '0', '0', '1'], ACTIVE);
    expect(error.message).toBe('r22 is "abc", which is not a number. Use digits, a point and an optional exponent, like -0.5 or 1e-3.');
    expect(error.fields).toEqual([4]);
    expect(error.repair).toBeUndefined();
  });
});

describe('a mirror (determinant −1) is refused as a reflection, with no nearest rotation', () => {
  const S = Math.SQRT1_2;
  it.each<[string, string[]]>([
    ['diag(1, 1, −1)', ['1', '0', '0', '0', '1', '0', '0', '0', '-1']],
    ['x and y swapped', ['0', '1', '0', '1', '0', '0', '0', '0', '1']],
    ['−I', ['-1', '0', '0', '0', '-1', '0', '0', '0', '-1']],
    ['diag(−1, 1, 1)', ['-1', '0', '0', '0', '1', '0', '0', '0', '1']],
    ['Rz(45°) with its third row negated, to 6 decimals', [S, -S, 0, S, S, 0, 0, 0, -1].map((x) => formatDisplay(x))],
    ['diag(1, 1, −1) with a unicode minus', ['1', '0', '0', '0', '1', '0', '0', '0', '\u22121']],
  ])('%s', (_, texts) => {
    for (const c of [ACTIVE, PASSIVE]) {
      const error = refusal(texts, c);
      expect(error.message).toMatch(/^This matrix is a reflection \(its determinant is -1\.00, negative\)/);
      expect(error.message).toContain('not a rotation');
      expect(error.message).toContain('no rotation is near it');
      expect(error.repair).toBeUndefined();
      expect(error.fields).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8]);
    }
  });

  it('property: any rotation times −1 (a reflection), shown to 6 or 4 decimals, is refused with no repair', () => {
    fc.assert(
      fc.property(randomRotation, fc.constantFrom(4, 6), fc.constantFrom(...MEANINGS), (q, d, meaning) => {
        const texts = quatMatrix(q).map((x) => formatDisplay(-x, d));
        const error = refusal(texts, inMeaning(meaning));
        expect(error.message).toMatch(/reflection/);
        expect(error.repair).toBeUndefined();
      }),
      { numRuns: 1000 },
    );
  });

  it.each<[string, string[]]>([
    ['the zero matrix', ['0', '0', '0', '0', '0', '0', '0', '0', '0']],
    ['a projection onto the xy plane', ['1', '0', '0', '0', '1', '0', '0', '0', '0']],
  ])('a matrix that flattens space (%s, determinant 0) is refused with no repair', (_, texts) => {
    const error = refusal(texts, ACTIVE);
    expect(error.message).toMatch(/flattens space \(its determinant is 0\)/);
    expect(error.repair).toBeUndefined();
  });
});

describe('the determinant is judged without overflow or underflow', () => {
  // det of these is +1e-360 and +1e600 (positive: no mirror, nothing flattened), which float64 cannot hold: computed
  // directly, the first underflows to 0 and the second becomes ∞ − ∞ = NaN, and both were called "flattens space".
  it.each<[string, string[], RegExp]>([
    ['a rotation scaled by 1e-120', ['0', '-1e-120', '0', '1e-120', '0', '0', '0', '0', '1e-120'], /column 1 has length 1\.00000e-120 instead of 1/],
    ['huge entries with a positive determinant', ['1e200', '0', '0', '0', '1e200', '1e200', '0', '1e200', '2e200'], /^This matrix is not a rotation: its columns must be perpendicular unit vectors/],
  ])('%s is refused as not a rotation, with the nearest rotation offered', (_, texts, message) => {
    const error = refusal(texts, ACTIVE);
    expect(error.message).not.toMatch(/flattens|reflection/);
    expect(error.message).toMatch(message);
    expect(error.repair?.label).toBe('Use nearest rotation');
  });

  it.each<[string, string[]]>([
    ['a mirror scaled by 1e-120', ['1e-120', '0', '0', '0', '1e-120', '0', '0', '0', '-1e-120']],
    ['a mirror scaled by 1e200', ['1e200', '0', '0', '0', '1e200', '0', '0', '0', '-1e200']],
  ])('%s is still a reflection', (_, texts) => {
    const error = refusal(texts, ACTIVE);
    expect(error.message).toMatch(/^This matrix is a reflection \(its determinant is negative\)/);
    expect(error.repair).toBeUndefined();
  });
});

describe('passive: the grid shows and reads Rᵀ', () => {
  it('Rz(90°) shows as its transpose [0 1 0; −1 0 0; 0 0 1], and reads back from it', () => {
    const q: Quat = [Math.SQRT1_2, 0, 0, Math.SQRT1_2];
    expect(showText(matrix, q, PASSIVE)).toEqual(['0', '1', '0', '-1', '0', '0', '0', '0', '1']);
    expect(showText(matrix, q, ACTIVE)).toEqual(['0', '-1', '0', '1', '0', '0', '0', '0', '1']);
    expect(rotationAngle(readText(matrix, ['0', '1', '0', '-1', '0', '0', '0', '0', '1'], PASSIVE).rotation, q)).toBeLessThanOrEqual(1e-16);
  });

  it('property: the passive fields are the active fields transposed', () => {
    fc.assert(
      fc.property(anyRotation, (q) => {
        const a = showText(matrix, q, ACTIVE);
        expect(showText(matrix, q, PASSIVE)).toEqual([a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]]);
      }),
    );
  });

  it('the repair note names the entry as shown: r21 in passive where active says r12', () => {
    const active = refusal(['1', '0.25', '0', '0', '1', '0', '0', '0', '1'], ACTIVE).repair!.apply();
    const passive = refusal(['1', '0', '0', '0.25', '1', '0', '0', '0', '1'], PASSIVE).repair!.apply();
    expect(active.note).toMatch(/largest change is r12,/);
    expect(passive.note).toMatch(/largest change is r21,/);
    expect(rotationAngle(active.rotation, passive.rotation)).toBeLessThanOrEqual(1e-15);
  });
});
