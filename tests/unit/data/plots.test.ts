/**
 * Specification of the plot curves (src/data/plots.ts): x is the time or the row, quaternions with continuous
 * signs, unwrapped Euler angles, and the angular speed, on hand-checkable turns about z.
 */

import { describe, expect, it } from 'vitest';
import { plotData } from '../../../src/data/plots';
import type { RotationSeries } from '../../../src/data/rotations';
import { quatCanonical, type Quat } from '../../../src/math';

/** Rotations about z by these angles (degrees), stored with w ≥ 0 as read from a non-quaternion file. */
function aboutZ(degrees: readonly number[], time: readonly number[] | null): RotationSeries {
  const qs: Quat[] = degrees.map((d) => quatCanonical([Math.cos((d * Math.PI) / 360), 0, 0, Math.sin((d * Math.PI) / 360)]));
  return {
    rowCount: qs.length,
    time: time === null ? null : Float64Array.from(time),
    quaternions: Float64Array.from(qs.flat()),
    lines: Uint32Array.from(qs, (_, i) => i + 1),
  };
}

const rounded = (a: Float64Array, digits = 9): number[] => [...a].map((v) => (Number.isNaN(v) ? NaN : Math.round(v * 10 ** digits) / 10 ** digits));

describe('the plot curves', () => {
  it('10° every half second: x is the time, the speed 20°/s', () => {
    const plots = plotData(aboutZ([0, 10, 20], [0, 0.5, 1]), { sequence: 'xyz', units: 'deg' });
    expect(plots.xIsTime).toBe(true);
    expect([...plots.x]).toEqual([0, 0.5, 1]);
    expect(rounded(plots.speed)).toEqual([20, 20, 20]);
    expect(rounded(plots.euler[2])).toEqual([0, 10, 20]);
    expect(plots.speedUndefinedRows).toBe(0);
  });

  it('without time: x is the row, the speed per row, in radians if asked', () => {
    const plots = plotData(aboutZ([0, 10, 20], null), { sequence: 'xyz', units: 'rad' });
    expect(plots.xIsTime).toBe(false);
    expect([...plots.x]).toEqual([0, 1, 2]);
    expect(rounded(plots.speed)).toEqual(rounded(Float64Array.of(1, 1, 1).map(() => (10 * Math.PI) / 180)));
  });

  it('the speed is NaN where the time does not increase', () => {
    const plots = plotData(aboutZ([0, 10, 20, 30], [0, 1, 1, 0.5]), { sequence: 'xyz', units: 'deg' });
    expect(rounded(plots.speed)).toEqual([10, 10, NaN, NaN]);
    expect(plots.speedUndefinedRows).toBe(2);
  });

  it('turning past 180°: the quaternion signs stay continuous and the angle does not jump', () => {
    const plots = plotData(aboutZ([170, 180, 190, 200], [0, 1, 2, 3]), { sequence: 'xyz', units: 'deg' });
    // Stored with w ≥ 0, the quaternion of 190° is the negative of the continuation of 180°; the plot flips it back.
    expect(Math.sign(plots.quaternion[0][2]!)).toBe(-1);
    expect(rounded(plots.quaternion[3]).every((z) => z > 0.98)).toBe(true);
    expect(rounded(plots.euler[2])).toEqual([170, 180, 190, 200]);
    expect(rounded(plots.speed)).toEqual([10, 10, 10, 10]);
  });

  it('counts the rows at gimbal lock in the sequence', () => {
    // About y by 90°: 'xyz' has θ = 90° there (lock); 'zyz' does not (β = 90°).
    const s: RotationSeries = { rowCount: 1, time: null, quaternions: Float64Array.of(Math.SQRT1_2, 0, Math.SQRT1_2, 0), lines: Uint32Array.of(1) };
    expect(plotData(s, { sequence: 'xyz', units: 'deg' }).gimbalLockRows).toBe(1);
    expect(plotData(s, { sequence: 'zyz', units: 'deg' }).gimbalLockRows).toBe(0);
  });
});
