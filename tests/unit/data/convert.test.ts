/**
 * Specification of converting a series (src/data/convert.ts): every row by the core, bit for bit; the CSV header,
 * time column and row order; numbers that read back bit for bit; continuous quaternion signs; unwrapped Euler angles.
 */

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { convertSeries, csvText } from '../../../src/data/convert';
import { DATA_FORMS, FORM_WIDTH, type DataForm, type OutputSpec } from '../../../src/data/forms';
import { scanLayout } from '../../../src/data/layout';
import { readRotations, type RotationSeries } from '../../../src/data/rotations';
import { readTable } from '../../../src/data/table';
import {
  EULER_SEQUENCES,
  eulerSequenceToQuat,
  quatCanonical,
  quatNormalize,
  quatToAxisAngle,
  quatToEulerSequence,
  quatToMatrix,
  quatToRotationVector,
  type Quat,
} from '../../../src/math';
import { fromRadians } from '../../../src/text/conventions';

fc.configureGlobal({ seed: 0x5eed_c0de, numRuns: 100 });

const H = Math.SQRT1_2;

function series(quaternions: readonly Quat[], time: readonly number[] | null = null): RotationSeries {
  return {
    rowCount: quaternions.length,
    time: time === null ? null : Float64Array.from(time),
    quaternions: Float64Array.from(quaternions.flat()),
    lines: Uint32Array.from(quaternions, (_, i) => i + 1),
  };
}

function output(form: DataForm, extra: Partial<OutputSpec> = {}): OutputSpec {
  return { form, sequence: 'xyz', units: 'deg', matrixMeaning: 'active', quatSigns: 'asRead', unwrap: false, ...extra };
}

const rowsOf = (values: Float64Array, width: number): number[][] =>
  Array.from({ length: values.length / width }, (_, r) => [...values.subarray(r * width, (r + 1) * width)]);

/** A random unit quaternion, any sign. */
const unitQuat = fc
  .tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
  .filter(([w, x, y, z]) => w * w + x * x + y * y + z * z > 1e-6)
  .map(([w, x, y, z]) => quatNormalize([w, x, y, z]));

const anySpec = fc.record({
  form: fc.constantFrom(...DATA_FORMS),
  sequence: fc.constantFrom(...EULER_SEQUENCES),
  units: fc.constantFrom('deg' as const, 'rad' as const),
  matrixMeaning: fc.constantFrom('active' as const, 'passive' as const),
  quatSigns: fc.constantFrom('asRead' as const, 'positive' as const, 'continuous' as const),
  unwrap: fc.boolean(),
});

describe('one rotation, 90° about z, in every form', () => {
  it.each<[string, Partial<OutputSpec> & { form: DataForm }, number[]]>([
    ['quaternion w, x, y, z', { form: 'quat-wxyz' }, [H, 0, 0, H]],
    ['quaternion x, y, z, w', { form: 'quat-xyzw' }, [0, 0, H, H]],
    ["Euler 'xyz' in degrees", { form: 'euler', sequence: 'xyz', units: 'deg' }, [0, 0, 90]],
    ["Euler 'ZYX' in degrees", { form: 'euler', sequence: 'ZYX', units: 'deg' }, [90, 0, 0]],
    ["Euler 'XYZ' in radians", { form: 'euler', sequence: 'XYZ', units: 'rad' }, [0, 0, Math.PI / 2]],
    ['axis and angle in degrees', { form: 'axisAngle', units: 'deg' }, [0, 0, 1, 90]],
    ['rotation vector', { form: 'rotvec' }, [0, 0, Math.PI / 2]],
    ['active matrix', { form: 'matrix', matrixMeaning: 'active' }, [0, -1, 0, 1, 0, 0, 0, 0, 1]],
    ['passive matrix (Rᵀ)', { form: 'matrix', matrixMeaning: 'passive' }, [0, 1, 0, -1, 0, 0, 0, 0, 1]],
  ])('%s', (_, spec, expected) => {
    const { values } = convertSeries(series([[H, 0, 0, H]]), output(spec.form, spec));
    expect(values).toHaveLength(expected.length);
    [...values].forEach((v, i) => expect(v).toBeCloseTo(expected[i]!, 13));
  });
});

describe('every row by the core', () => {
  it('is bit for bit what the core gives for that row, in any form and convention', () => {
    fc.assert(
      fc.property(fc.array(unitQuat, { minLength: 1, maxLength: 12 }), anySpec, (qs, spec) => {
        const { values, width } = convertSeries(series(qs), { ...spec, quatSigns: 'asRead', unwrap: false });
        rowsOf(values, width).forEach((row, r) => {
          const q = qs[r]!;
          const m = quatToMatrix(q);
          const expected: Record<DataForm, () => number[]> = {
            'quat-wxyz': () => [...q],
            'quat-xyzw': () => [q[1], q[2], q[3], q[0]],
            euler: () => quatToEulerSequence(q, spec.sequence).solutions[0].map((a) => fromRadians(a, spec.units)),
            axisAngle: () => {
              const { axis, angle } = quatToAxisAngle(q);
              return [...axis, fromRadians(angle, spec.units)];
            },
            rotvec: () => [...quatToRotationVector(q)],
            matrix: () => (spec.matrixMeaning === 'active' ? [...m] : [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]]),
          };
          expect(row).toEqual(expected[spec.form]());
        });
      }),
    );
  });

  it('counts the rows at gimbal lock', () => {
    // θ = 90° in 'xyz': cos θ = 0.
    const locked = eulerSequenceToQuat([0, Math.PI / 2, 0], 'xyz');
    const { gimbalLockRows } = convertSeries(series([[1, 0, 0, 0], locked, locked]), output('euler'));
    expect(gimbalLockRows).toBe(2);
  });
});

describe('the CSV', () => {
  it('has a header naming the columns, the time first, the rows in order, shortest round-trip numbers', () => {
    const text = csvText(series([[1, 0, 0, 0], [H, 0, 0, H], [0, 1, 0, 0]], [0, 0.1, 0.30000000000000004]), output('euler', { sequence: 'ZYX', units: 'deg' }), 'time');
    expect(text).toBe(['time,ZYX_1_z_deg,ZYX_2_y_deg,ZYX_3_x_deg', '0,0,0,0', '0.1,90,0,0', '0.30000000000000004,0,0,180', ''].join('\n'));
  });

  it.each<[DataForm, string]>([
    ['quat-wxyz', 'qw,qx,qy,qz'],
    ['quat-xyzw', 'qx,qy,qz,qw'],
    ['axisAngle', 'axis_x,axis_y,axis_z,angle_deg'],
    ['rotvec', 'rotvec_x_rad,rotvec_y_rad,rotvec_z_rad'],
    ['matrix', 'r11,r12,r13,r21,r22,r23,r31,r32,r33'],
  ])('names the %s columns %s', (form, header) => {
    expect(csvText(series([[1, 0, 0, 0]]), output(form)).split('\n')[0]).toBe(header);
    expect(csvText(series([[1, 0, 0, 0]]), output('matrix', { matrixMeaning: 'passive' })).split('\n')[0]).toBe('dcm11,dcm12,dcm13,dcm21,dcm22,dcm23,dcm31,dcm32,dcm33');
  });

  it('quotes a time name with a comma or quote', () => {
    expect(csvText(series([[1, 0, 0, 0]], [1]), output('quat-wxyz'), 'time, "s"').split('\n')[0]).toBe('"time, ""s""",qw,qx,qy,qz');
  });

  it('reads back bit for bit: every number, and the time', () => {
    fc.assert(
      fc.property(fc.array(unitQuat, { minLength: 1, maxLength: 12 }), anySpec, fc.double({ noNaN: true, noDefaultInfinity: true }), (qs, spec, t0) => {
        const times = qs.map((_, i) => t0 + i * 0.001);
        const data = series(qs, times);
        const { values, width } = convertSeries(data, spec);
        const text = csvText(data, spec);
        const { layout } = scanLayout(text, true);
        const table = readTable(text, layout, { onRefused: 'skip' });
        expect(table.refusedCount).toBe(0);
        expect(table.columnCount).toBe(width + 1);
        rowsOf(table.values, width + 1).forEach((row, r) => {
          // −0 is written "0" (formatExact); everything else is the same float64.
          expect(row).toEqual([times[r]! + 0, ...rowsOf(values, width)[r]!.map((v) => v + 0)]);
        });
      }),
    );
  });

  it('reads back as the same rotations, bit for bit, as quaternions', () => {
    fc.assert(
      fc.property(fc.array(unitQuat, { minLength: 1, maxLength: 12 }), (qs) => {
        const text = csvText(series(qs), output('quat-xyzw'));
        const { layout, sample, sampleRows } = scanLayout(text, true);
        expect(sampleRows).toBe(qs.length);
        const table = readTable(text, layout, { onRefused: 'skip' });
        const back = readRotations(table, { form: 'quat-xyzw', columns: [0, 1, 2, 3], timeColumn: null, sequence: 'xyz', units: 'deg', matrixMeaning: 'active' }, 'skip');
        expect([...back.series.quaternions]).toEqual(qs.flat().map((v) => v + 0));
        void sample;
      }),
    );
  });
});

describe('quaternion signs', () => {
  const flips: Quat[] = [[H, 0, 0, H], [-H, 0, 0, -H], [-0.5, -0.5, -0.5, -0.5], [0.5, 0.5, 0.5, 0.5]];

  it.each<[OutputSpec['quatSigns'], number[][]]>([
    ['asRead', flips.map((q) => [...q])],
    ['positive', [[H, 0, 0, H], [H, 0, 0, H], [0.5, 0.5, 0.5, 0.5], [0.5, 0.5, 0.5, 0.5]]],
    ['continuous', [[H, 0, 0, H], [H, 0, 0, H], [0.5, 0.5, 0.5, 0.5], [0.5, 0.5, 0.5, 0.5]]],
  ])('%s', (quatSigns, expected) => {
    expect(rowsOf(convertSeries(series(flips), output('quat-wxyz', { quatSigns })).values, 4)).toEqual(expected);
  });

  it('continuous: w may go negative to stay near the previous row', () => {
    // Turning about z past 180°: w goes through 0 and on below it.
    const qs: Quat[] = [170, 180, 190].map((deg) => [Math.cos((deg * Math.PI) / 360), 0, 0, Math.sin((deg * Math.PI) / 360)]);
    const canonical = qs.map((q) => quatCanonical(q));
    const rows = rowsOf(convertSeries(series(canonical), output('quat-wxyz', { quatSigns: 'continuous' })).values, 4);
    expect(rows.map((r) => Math.sign(r[3]!))).toEqual([1, 1, 1]);
    expect(rows[2]![0]).toBeLessThan(0);
  });

  it('continuous: each row is ±its quaternion, and consecutive rows have q·q_previous ≥ 0', () => {
    fc.assert(
      fc.property(fc.array(unitQuat, { minLength: 2, maxLength: 30 }), (qs) => {
        const rows = rowsOf(convertSeries(series(qs), output('quat-wxyz', { quatSigns: 'continuous' })).values, 4);
        rows.forEach((row, r) => {
          const sign = row[0] === qs[r]![0] && row[1] === qs[r]![1] ? 1 : -1;
          expect(row).toEqual(qs[r]!.map((v) => sign * v + 0));
          if (r > 0) expect(row.reduce((s, v, i) => s + v * rows[r - 1]![i]!, 0)).toBeGreaterThanOrEqual(0);
        });
      }),
    );
  });
});

describe('unwrapping Euler angles', () => {
  /** Rotations about z by these angles (degrees), as 'xyz' Euler angles give them. */
  const aboutZ = (degrees: readonly number[]): Quat[] => degrees.map((d) => eulerSequenceToQuat([0, 0, (d * Math.PI) / 180], 'xyz'));

  it('does not jump from 180° to −180°', () => {
    const data = series(aboutZ([170, 179, 181, 190, 350, 370, 10]));
    const wrapped = rowsOf(convertSeries(data, output('euler')).values, 3).map((r) => Math.round(r[2]! * 1e9) / 1e9);
    const unwrapped = rowsOf(convertSeries(data, output('euler', { unwrap: true })).values, 3).map((r) => Math.round(r[2]! * 1e9) / 1e9);
    expect(wrapped).toEqual([170, 179, -179, -170, -10, 10, 10]);
    expect(unwrapped).toEqual([170, 179, 181, 190, 350, 370, 370]);
  });

  it('in radians, by 2π', () => {
    const data = series(aboutZ([179, -179]));
    const unwrapped = rowsOf(convertSeries(data, output('euler', { units: 'rad', unwrap: true })).values, 3).map((r) => r[2]!);
    expect(unwrapped[1]).toBeCloseTo((181 * Math.PI) / 180, 14);
  });

  it('changes each angle by whole turns only, and leaves each within half a turn of the one before', () => {
    fc.assert(
      fc.property(fc.array(unitQuat, { minLength: 2, maxLength: 30 }), fc.constantFrom(...EULER_SEQUENCES), fc.constantFrom('deg' as const, 'rad' as const), (qs, sequence, units) => {
        const turn = units === 'deg' ? 360 : 2 * Math.PI;
        const plain = rowsOf(convertSeries(series(qs), output('euler', { sequence, units })).values, 3);
        const unwrapped = rowsOf(convertSeries(series(qs), output('euler', { sequence, units, unwrap: true })).values, 3);
        unwrapped.forEach((row, r) =>
          row.forEach((a, i) => {
            const turns = (a - plain[r]![i]!) / turn;
            expect(Math.abs(turns - Math.round(turns))).toBeLessThan(1e-9);
            if (r > 0) expect(Math.abs(a - unwrapped[r - 1]![i]!)).toBeLessThanOrEqual(turn / 2 + 1e-9);
          }),
        );
      }),
    );
  });
});

describe('the forms', () => {
  it('have the widths of their rows', () => {
    for (const form of DATA_FORMS) expect(convertSeries(series([[1, 0, 0, 0]]), output(form)).width).toBe(FORM_WIDTH[form]);
  });

  it('refuses an unknown output spec with a RangeError', () => {
    expect(() => convertSeries(series([[1, 0, 0, 0]]), output('euler', { sequence: 'xyy' as never }))).toThrow(/not an Euler sequence/);
    expect(() => convertSeries(series([[1, 0, 0, 0]]), output('nope' as never))).toThrow(RangeError);
  });
});
