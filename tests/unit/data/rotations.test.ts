/**
 * Specification of reading rotations (src/data/rotations.ts): each row by the core, in every form; rows the core
 * refuses are listed with their line number and the core's own message; the summary counts them.
 */

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { columnsFor, type ColumnSpec, type DataForm } from '../../../src/data/forms';
import { scanLayout } from '../../../src/data/layout';
import { readRotations, summaryText } from '../../../src/data/rotations';
import { readTable, type RefusalMode } from '../../../src/data/table';
import {
  axisAngleToQuat,
  matrixToQuat,
  quatAngleBetween,
  quatNormalize,
  quatToMatrix,
  type Mat3,
  type Quat,
} from '../../../src/math';

fc.configureGlobal({ seed: 0x5eed_0a75, numRuns: 200 });

const H = Math.SQRT1_2;
/** 90° about z. */
const QZ90: Quat = [H, 0, 0, H];

function spec(form: DataForm, columnCount: number, extra: Partial<ColumnSpec> = {}): ColumnSpec {
  const timeColumn = extra.timeColumn ?? null;
  return { form, columns: columnsFor(form, columnCount, timeColumn), timeColumn, sequence: 'xyz', units: 'deg', matrixMeaning: 'active', ...extra };
}

/** Reads `text` (no header) as `form`. */
function read(text: string, form: DataForm, extra: Partial<ColumnSpec> = {}, mode: RefusalMode = 'skip') {
  const { layout } = scanLayout(text, true);
  const table = readTable(text, layout, { onRefused: mode });
  return readRotations(table, spec(form, layout.columnCount, extra), mode);
}

const quats = (q: Float64Array): number[][] => Array.from({ length: q.length / 4 }, (_, r) => [...q.subarray(4 * r, 4 * r + 4)]);

/** The message the core throws for fn. */
function coreMessage(fn: () => unknown): string {
  try {
    fn();
  } catch (error) {
    if (error instanceof RangeError) return error.message;
    throw error;
  }
  throw new Error('the core did not refuse');
}

describe('each form, read by the core', () => {
  it.each<[string, string, DataForm, Partial<ColumnSpec>]>([
    ['quaternion w, x, y, z', `${H},0,0,${H}`, 'quat-wxyz', {}],
    ['quaternion x, y, z, w', `0,0,${H},${H}`, 'quat-xyzw', {}],
    ['a quaternion not unit (normalized)', '3,0,0,3', 'quat-wxyz', {}],
    ["Euler 'xyz' in degrees", '0,0,90', 'euler', { sequence: 'xyz', units: 'deg' }],
    ["Euler 'ZYX' in degrees (yaw first)", '90,0,0', 'euler', { sequence: 'ZYX', units: 'deg' }],
    ["Euler 'zyz' in radians", '1,0,0.5707963267948966', 'euler', { sequence: 'zyz', units: 'rad' }],
    ['axis and angle in degrees', '0,0,1,90', 'axisAngle', { units: 'deg' }],
    ['axis (not unit) and angle in radians', '0,0,2,1.5707963267948966', 'axisAngle', { units: 'rad' }],
    ['rotation vector', '0,0,1.5707963267948966', 'rotvec', {}],
    ['active matrix Rz(90°)', '0,-1,0,1,0,0,0,0,1', 'matrix', { matrixMeaning: 'active' }],
    ['passive matrix (the DCM of Rz(90°) is Rz(−90°))', '0,1,0,-1,0,0,0,0,1', 'matrix', { matrixMeaning: 'passive' }],
  ])('%s is 90° about z', (_, row, form, extra) => {
    const { series, summary } = read(`${row}\n`, form, extra);
    expect(summary.refusedCount).toBe(0);
    const q = quats(series.quaternions)[0]! as unknown as Quat;
    expect(quatAngleBetween(q, QZ90)).toBeLessThanOrEqual(4e-16);
  });

  it('keeps the sign of a quaternion as read; the other forms give w ≥ 0', () => {
    expect(quats(read('-1,0,0,0\n', 'quat-wxyz').series.quaternions)).toEqual([[-1, 0, 0, 0]]);
    // 360° about z is q = (cos 180°, 0, 0, sin 180°) = (−1, 0, 0, ~0): kept as its twin with w ≥ 0.
    expect(quats(read('0,0,1,360\n', 'axisAngle').series.quaternions)[0]![0]).toBe(1);
  });

  it('reads every row as the core does, bit for bit (matrices, both meanings)', () => {
    const unit = fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: 0.01, max: 1, noNaN: true }));
    fc.assert(
      fc.property(fc.array(unit, { minLength: 1, maxLength: 20 }), fc.constantFrom('active' as const, 'passive' as const), (qs, meaning) => {
        const matrices = qs.map((q) => quatToMatrix(quatNormalize([q[3], q[0], q[1], q[2]])));
        const text = matrices.map((m) => m.join(',')).join('\n');
        const { series } = read(text, 'matrix', { matrixMeaning: meaning });
        matrices.forEach((m, r) => {
          const expected = meaning === 'active' ? matrixToQuat(m) : matrixToQuat([m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]] as unknown as Mat3);
          const got = quats(series.quaternions)[r]! as unknown as Quat;
          expect(quatAngleBetween(got, expected)).toBeLessThanOrEqual(2e-16);
          if (meaning === 'active') expect(got).toEqual([...expected]);
        });
      }),
    );
  });

  it('takes the columns in the order the spec gives them', () => {
    // z, w, y, x in the file; the spec lists the columns of w, x, y, z.
    const { series } = read(`${H},${H},0,0\n`, 'quat-wxyz', { columns: [1, 3, 2, 0] });
    expect(quats(series.quaternions)).toEqual([[H, 0, 0, H]]);
  });

  it('keeps the time column and the line of each row', () => {
    const { series, summary } = read('0,1,0,0,0\n0.5,0,1,0,0\n0.25,0,0,1,0\n', 'quat-wxyz', { timeColumn: 0 });
    expect([...series.time!]).toEqual([0, 0.5, 0.25]);
    expect([...series.lines]).toEqual([1, 2, 3]);
    expect(summary.timeDecreases).toBe(1);
  });

  it('counts the quaternions that were not unit', () => {
    const { summary } = read('1,0,0,0\n2,0,0,0\n1.0000001,0,0,0\n1.000002,0,0,0\n', 'quat-wxyz');
    expect(summary.nonUnitCount).toBe(2);
  });
});

describe('rows the core refuses', () => {
  it("are listed with their line and the core's message, with the table's in line order", () => {
    const text = ['1,0,0,0', '0,0,0,0', 'x,0,0,0', '1,1,0,0', '0,0,0,1'].join('\n');
    const { series, summary } = read(text, 'quat-wxyz');
    expect(summary.refused).toEqual([
      { line: 2, reason: coreMessage(() => quatNormalize([0, 0, 0, 0])) },
      { line: 3, reason: expect.stringMatching(/^Column 1 is "x", which is not a number/) },
    ]);
    expect(summary.refused[0]!.reason).toMatch(/^The quaternion is zero/);
    expect(summary.refusedCount).toBe(2);
    expect([...series.lines]).toEqual([1, 4, 5]);
    expect(summary.nonUnitCount).toBe(1);
  });

  it('a matrix that is not a rotation, in the words of the file (passive: the columns as written)', () => {
    // Column 1 of the file is (1.5, 0.1, 0): length 1.50333. Row 1, the transpose's column 1, has length 1.5.
    const bad = [1.5, 0, 0, 0.1, 1, 0, 0, 0, 1];
    for (const meaning of ['active', 'passive'] as const) {
      const { summary } = read(`${bad.join(',')}\n`, 'matrix', { matrixMeaning: meaning });
      expect(summary.refused).toEqual([{ line: 1, reason: coreMessage(() => matrixToQuat(bad as unknown as Mat3)) }]);
      expect(summary.refused[0]!.reason).toMatch(/column 1 has length 1\.50333 instead of 1/);
    }
  });

  it('an axis of length 0 with an angle', () => {
    const { summary } = read('0,0,0,30\n0,0,0,0\n', 'axisAngle');
    expect(summary.refused).toEqual([{ line: 1, reason: coreMessage(() => axisAngleToQuat([0, 0, 0], 1)) }]);
    expect(summary.rowCount).toBe(1);
  });

  it("end the series in 'stop' mode, at the earliest refused line", () => {
    const text = ['1,0,0,0', '0,0,0,0', '1,0,0,0', 'x,0,0,0', '1,0,0,0'].join('\n');
    const { series, summary } = read(text, 'quat-wxyz', {}, 'stop');
    expect(summary.stoppedAt).toEqual({ line: 2, reason: coreMessage(() => quatNormalize([0, 0, 0, 0])) });
    expect(summary.refused).toEqual([summary.stoppedAt]);
    expect(summary.refusedCount).toBe(1);
    expect(series.rowCount).toBe(1);
    expect(summary.lineCount).toBe(2);
  });

  it('a spec that does not fit the table is refused as a whole', () => {
    expect(() => read('1,0,0\n', 'quat-wxyz')).toThrow(/needs 4 columns, but the file has 3/);
    expect(() => read('1,0,0,0\n', 'quat-wxyz', { columns: [0, 1, 1, 2] })).toThrow(/same column is chosen twice/);
    expect(() => read('1,0,0,0,0\n', 'quat-wxyz', { timeColumn: 1, columns: [0, 1, 2, 3] })).toThrow(/Column 2 cannot be the time and part of the rotation/);
  });
});

describe('the summary', () => {
  it.each<[string, Parameters<typeof summaryText>[0], string]>([
    ['plain', { rowCount: 3, refused: [], refusedCount: 0, stoppedAt: null, nonUnitCount: 0, timeDecreases: 0, lineCount: 4 }, '3 rows read, 0 refused.'],
    ['one row', { rowCount: 1, refused: [], refusedCount: 2, stoppedAt: null, nonUnitCount: 0, timeDecreases: 0, lineCount: 4 }, '1 row read, 2 refused.'],
    [
      'stopped, not unit, time going back',
      { rowCount: 5, refused: [], refusedCount: 1, stoppedAt: { line: 7, reason: 'Column 2 is empty.' }, nonUnitCount: 2, timeDecreases: 1, lineCount: 7 },
      '5 rows read, 1 refused. Stopped at line 7: Column 2 is empty. 2 of the quaternions were not unit (|‖q‖ − 1| > 1e-6) and were normalized; that often means a wrong column order. The time goes back at 1 row.',
    ],
  ])('%s', (_, summary, text) => {
    expect(summaryText(summary)).toBe(text);
  });
});
