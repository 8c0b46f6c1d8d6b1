/**
 * Axis-angle: axisAngleToQuat, axisAngleToMatrix (Rodrigues), quatToAxisAngle, matrixToAxisAngle.
 * R = I + sin(angle)·[u]× + (1 − cos(angle))·[u]×², u = axis/‖axis‖; returned angles are in [0, π] with a unit axis.
 */

import fc from 'fast-check';
import { glMatrix, quat } from 'gl-matrix';
import { afterAll, describe, expect, it } from 'vitest';
import {
  DEFAULT_AXIS,
  axisAngleToMatrix,
  axisAngleToQuat,
  matTranspose,
  matrixToAxisAngle,
  quatToAxisAngle,
  type AxisAngle,
  type Mat3,
  type Quat,
  type Vec3,
} from '../../../src/math';
import {
  ERROR_BUDGET,
  ErrorLog,
  LIBRARY_TOLERANCE,
  SQRT1_2,
  angleClassNames,
  angleClasses,
  det3,
  direction,
  negQuat,
  norm3,
  orthonormalityError,
  quatScale,
  quatWithAngle,
  scale3,
  scaledAxis,
  uniform,
  unitQuat,
  unitVector,
} from './helpers';
import { geodesicError, maxEntryError, refAxisAngleToMatrix, refAxisAngleToQuat, refQuatToMatrix, roundMat3 } from './reference';

glMatrix.setMatrixArrayType(Array);

const log = new ErrorLog();
afterAll(() => log.report('axisAngle.test.ts'));

const H = SQRT1_2;
const PI = Math.PI;
const S3 = 1 / Math.sqrt(3);
const I: Mat3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];
const X90: Mat3 = [1, 0, 0, 0, 0, -1, 0, 1, 0];
const Y90: Mat3 = [0, 0, 1, 0, 1, 0, -1, 0, 0];
const Z90: Mat3 = [0, -1, 0, 1, 0, 0, 0, 0, 1];
const CYCLE: Mat3 = [0, 0, 1, 1, 0, 0, 0, 1, 0]; // 120° about (1,1,1)
const X180: Mat3 = [1, 0, 0, 0, -1, 0, 0, 0, -1];
const Y180: Mat3 = [-1, 0, 0, 0, 1, 0, 0, 0, -1];
const Z180: Mat3 = [-1, 0, 0, 0, -1, 0, 0, 0, 1];
const XY180: Mat3 = [0, 1, 0, 1, 0, 0, 0, 0, -1]; // 180° about (1,1,0)/√2

/** The exact rotation of a returned axis-angle, as a quaternion in 40 digits (axis normalized exactly). */
function rotationOf(aa: AxisAngle) {
  return refAxisAngleToQuat(aa.axis, aa.angle);
}

function expectUnitAxisAndAngleInRange(aa: AxisAngle): void {
  expect(aa.angle).toBeGreaterThanOrEqual(0);
  expect(aa.angle).toBeLessThanOrEqual(PI);
  expect(Math.abs(norm3(aa.axis) - 1)).toBeLessThanOrEqual(3.4e-16);
}

describe('axisAngleToMatrix', () => {
  it.each<{ name: string; axis: Vec3; angle: number; m: Mat3 }>([
    { name: 'angle 0: identity', axis: [0.3, -0.4, 12], angle: 0, m: I },
    { name: 'zero axis with angle 0: identity', axis: [0, 0, 0], angle: 0, m: I },
    { name: '90° about x', axis: [1, 0, 0], angle: PI / 2, m: X90 },
    { name: '90° about y', axis: [0, 1, 0], angle: PI / 2, m: Y90 },
    { name: '90° about z', axis: [0, 0, 1], angle: PI / 2, m: Z90 },
    { name: '90° about x, non-unit axis (7, 0, 0)', axis: [7, 0, 0], angle: PI / 2, m: X90 },
    { name: '90° about x, tiny axis (1e-300, 0, 0)', axis: [1e-300, 0, 0], angle: PI / 2, m: X90 },
    { name: '90° about x, subnormal axis (5e-324, 0, 0)', axis: [5e-324, 0, 0], angle: PI / 2, m: X90 },
    { name: '90° about x, huge axis (1e300, 0, 0)', axis: [1e300, 0, 0], angle: PI / 2, m: X90 },
    { name: '−90° about z (the transpose)', axis: [0, 0, 1], angle: -PI / 2, m: matTranspose(Z90) },
    { name: '90° about −z (the same)', axis: [0, 0, -1], angle: PI / 2, m: matTranspose(Z90) },
    { name: '270° about z = −90°', axis: [0, 0, 1], angle: (3 * PI) / 2, m: matTranspose(Z90) },
    { name: '120° about (1,1,1)', axis: [1, 1, 1], angle: (2 * PI) / 3, m: CYCLE },
    { name: '180° about x', axis: [1, 0, 0], angle: PI, m: X180 },
    { name: '180° about y', axis: [0, 1, 0], angle: PI, m: Y180 },
    { name: '180° about z', axis: [0, 0, 1], angle: PI, m: Z180 },
    { name: '180° about (1,1,0)/√2', axis: [1, 1, 0], angle: PI, m: XY180 },
    { name: 'a full turn: identity', axis: [1, 2, 3], angle: 2 * PI, m: I },
  ])('$name', ({ axis, angle, m }) => {
    expect(axisAngleToMatrix(axis, angle)).toBeCloseToEntries(m, 1e-15);
  });

  describe.each(angleClassNames)('is within the budget per entry of Rodrigues, angles %s', (cls) => {
    it('unit axes', () => {
      fc.assert(
        fc.property(unitVector, angleClasses[cls], (axis, angle) => {
          const error = maxEntryError(axisAngleToMatrix(axis, angle), refAxisAngleToMatrix(axis, angle));
          return log.measure(`axisAngleToMatrix, ${cls}`, error, [axis, angle]) <= ERROR_BUDGET;
        }),
        { numRuns: 100 },
      );
    });

    it('non-unit axes, length 1e-150 … 1e150', () => {
      fc.assert(
        fc.property(scaledAxis, angleClasses[cls], (axis, angle) => {
          const error = maxEntryError(axisAngleToMatrix(axis, angle), refAxisAngleToMatrix(axis, angle));
          return log.measure(`axisAngleToMatrix, ${cls}, scaled axis`, error, [axis, angle]) <= ERROR_BUDGET;
        }),
        { numRuns: 100 },
      );
    });
  });

  it('gives a rotation: orthonormal with determinant +1', () => {
    fc.assert(
      fc.property(scaledAxis, uniform(-30, 30), (axis, angle) => {
        const m = axisAngleToMatrix(axis, angle);
        return orthonormalityError(m) <= 2e-15 && Math.abs(det3(m) - 1) <= 2e-15;
      }),
      { numRuns: 1000 },
    );
  });

  it('turning by −angle about the axis is turning by angle about −axis, and is the inverse', () => {
    fc.assert(
      fc.property(direction, uniform(-PI, PI), (axis, angle) => {
        const m = axisAngleToMatrix(axis, angle);
        expect(axisAngleToMatrix(axis, -angle)).toBeCloseToEntries(axisAngleToMatrix(scale3(axis, -1), angle), 0);
        expect(axisAngleToMatrix(axis, -angle)).toBeCloseToEntries(matTranspose(m), 4.5e-16);
      }),
      { numRuns: 500 },
    );
  });

  it('leaves the axis fixed', () => {
    fc.assert(
      fc.property(unitVector, uniform(-PI, PI), (u, angle) => {
        const m = axisAngleToMatrix(u, angle);
        const mu: Vec3 = [m[0] * u[0] + m[1] * u[1] + m[2] * u[2], m[3] * u[0] + m[4] * u[1] + m[5] * u[2], m[6] * u[0] + m[7] * u[1] + m[8] * u[2]];
        expect(mu).toBeCloseToEntries(u, 1.2e-15);
      }),
      { numRuns: 500 },
    );
  });
});

describe('axisAngleToQuat', () => {
  it.each<{ name: string; axis: Vec3; angle: number; q: Quat }>([
    { name: 'angle 0', axis: [0, 5, 0], angle: 0, q: [1, 0, 0, 0] },
    { name: 'zero axis with angle 0: identity', axis: [0, 0, 0], angle: 0, q: [1, 0, 0, 0] },
    { name: '90° about x', axis: [1, 0, 0], angle: PI / 2, q: [H, H, 0, 0] },
    { name: '90° about (0, 0, 3)', axis: [0, 0, 3], angle: PI / 2, q: [H, 0, 0, H] },
    { name: '120° about (1,1,1)', axis: [1, 1, 1], angle: (2 * PI) / 3, q: [0.5, 0.5, 0.5, 0.5] },
    { name: '180° about y', axis: [0, 1, 0], angle: PI, q: [0, 0, 1, 0] },
    // Not canonicalized: a full turn is −1, and 270° has w < 0.
    { name: '360° about x: −1', axis: [1, 0, 0], angle: 2 * PI, q: [-1, 0, 0, 0] },
    { name: '270° about z', axis: [0, 0, 1], angle: (3 * PI) / 2, q: [-H, 0, 0, H] },
  ])('$name', ({ axis, angle, q }) => {
    expect(axisAngleToQuat(axis, angle)).toBeCloseToEntries(q, 2.3e-16);
  });

  describe.each(angleClassNames)('is within the budget (geodesic angle), angles %s', (cls) => {
    it('non-unit axes, length 1e-150 … 1e150', () => {
      fc.assert(
        fc.property(scaledAxis, angleClasses[cls], (axis, angle) => {
          const error = geodesicError(axisAngleToQuat(axis, angle), refAxisAngleToQuat(axis, angle));
          return log.measure(`axisAngleToQuat, ${cls}`, error, [axis, angle]) <= ERROR_BUDGET;
        }),
        { numRuns: 100 },
      );
    });
  });

  it('agrees with gl-matrix quat.setAxisAngle (unit axis, [x, y, z, w])', () => {
    fc.assert(
      fc.property(unitVector, uniform(-30, 30), (u, angle) => {
        const gl = quat.setAxisAngle(quat.create(), [u[0], u[1], u[2]], angle);
        const glQuat: Quat = [gl[3]!, gl[0]!, gl[1]!, gl[2]!];
        log.measure('gl-matrix quat.setAxisAngle (geodesic, vs exact)', geodesicError(glQuat, refAxisAngleToQuat(u, angle)), [u, angle]);
        return maxEntryError(axisAngleToQuat(u, angle), glQuat) <= LIBRARY_TOLERANCE;
      }),
      { numRuns: 300 },
    );
  });
});

describe('quatToAxisAngle', () => {
  it.each<{ name: string; q: Quat; axis: Vec3; angle: number }>([
    { name: 'identity: angle 0, the default axis', q: [1, 0, 0, 0], axis: DEFAULT_AXIS, angle: 0 },
    { name: '−identity: angle 0', q: [-1, 0, 0, 0], axis: DEFAULT_AXIS, angle: 0 },
    { name: '90° about x', q: [H, H, 0, 0], axis: [1, 0, 0], angle: PI / 2 },
    { name: '−q: the same', q: [-H, -H, 0, 0], axis: [1, 0, 0], angle: PI / 2 },
    { name: '−90° about z: 90° about −z', q: [H, 0, 0, -H], axis: [0, 0, -1], angle: PI / 2 },
    { name: '270° about z (w < 0): 90° about −z', q: [-H, 0, 0, H], axis: [0, 0, -1], angle: PI / 2 },
    { name: '120° about (1,1,1)', q: [0.5, 0.5, 0.5, 0.5], axis: [S3, S3, S3], angle: (2 * PI) / 3 },
    { name: 'non-unit (3, 3, 3, 3)', q: [3, 3, 3, 3], axis: [S3, S3, S3], angle: (2 * PI) / 3 },
    { name: 'tiny (1e-300, 0, 1e-300, 0): 90° about y', q: [1e-300, 0, 1e-300, 0], axis: [0, 1, 0], angle: PI / 2 },
    { name: 'half turn about x', q: [0, 1, 0, 0], axis: [1, 0, 0], angle: PI },
    { name: 'half turn about −x: the canonical axis +x', q: [0, -1, 0, 0], axis: [1, 0, 0], angle: PI },
    { name: 'half turn about (1,1,0)/√2', q: [0, H, H, 0], axis: [H, H, 0], angle: PI },
    { name: 'half turn (0, 0, −3, 4)/5: the canonical axis (0, 3, −4)/5', q: [0, 0, -3, 4], axis: [0, 0.6, -0.8], angle: PI },
  ])('$name', ({ q, axis, angle }) => {
    const aa = quatToAxisAngle(q);
    expect(aa.axis).toBeCloseToEntries(axis, 2.3e-16);
    expect(aa.angle).toBeCloseTo(angle, 15);
  });

  describe.each(angleClassNames)('is within the budget (geodesic angle), angles %s', (cls) => {
    it('non-unit quaternions, scale 1e-150 … 1e150', () => {
      fc.assert(
        fc.property(quatWithAngle(angleClasses[cls]), quatScale, (u, s) => {
          const q: Quat = [u[0] * s, u[1] * s, u[2] * s, u[3] * s];
          const aa = quatToAxisAngle(q);
          expectUnitAxisAndAngleInRange(aa);
          const error = geodesicError(rotationOf(aa), q);
          return log.measure(`quatToAxisAngle, ${cls}`, error, q) <= ERROR_BUDGET;
        }),
        { numRuns: 100 },
      );
    });
  });

  it('gives the same axis and angle for q and −q (w ≠ 0)', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        fc.pre(q[0] !== 0);
        expect(quatToAxisAngle(negQuat(q))).toEqual(quatToAxisAngle(q));
      }),
      { numRuns: 500 },
    );
  });

  it('agrees with gl-matrix quat.getAxisAngle for w ≥ 0 and angles 0.1 … π − 0.01', () => {
    fc.assert(
      fc.property(unitVector, uniform(0.1, PI - 0.01), (u, angle) => {
        const q = axisAngleToQuat(u, angle);
        const glAxis = [0, 0, 0];
        const glAngle = quat.getAxisAngle(glAxis, [q[1], q[2], q[3], q[0]]);
        const ours = quatToAxisAngle(q);
        expect(ours.angle).toBeCloseTo(glAngle, 12);
        expect(ours.axis).toBeCloseToEntries(glAxis, LIBRARY_TOLERANCE);
      }),
      { numRuns: 500 },
    );
  });
});

describe('matrixToAxisAngle', () => {
  it.each<{ name: string; m: Mat3; axis: Vec3; angle: number }>([
    { name: 'identity: angle exactly 0', m: I, axis: DEFAULT_AXIS, angle: 0 },
    { name: '90° about x', m: X90, axis: [1, 0, 0], angle: PI / 2 },
    { name: '90° about y', m: Y90, axis: [0, 1, 0], angle: PI / 2 },
    { name: '90° about z', m: Z90, axis: [0, 0, 1], angle: PI / 2 },
    { name: '−90° about z: 90° about −z (angle in [0, π])', m: matTranspose(Z90), axis: [0, 0, -1], angle: PI / 2 },
    { name: '120° about (1,1,1)', m: CYCLE, axis: [S3, S3, S3], angle: (2 * PI) / 3 },
    { name: '−120° about (1,1,1): 120° about −(1,1,1)', m: matTranspose(CYCLE), axis: [-S3, -S3, -S3], angle: (2 * PI) / 3 },
    { name: '180° about x', m: X180, axis: [1, 0, 0], angle: PI },
    { name: '180° about y', m: Y180, axis: [0, 1, 0], angle: PI },
    { name: '180° about z', m: Z180, axis: [0, 0, 1], angle: PI },
    { name: '180° about (1,1,0)/√2', m: XY180, axis: [H, H, 0], angle: PI },
  ])('$name', ({ m, axis, angle }) => {
    const aa = matrixToAxisAngle(m);
    expect(aa.axis).toBeCloseToEntries(axis, 2.3e-16);
    expect(aa.angle).toBeCloseTo(angle, 15);
  });

  it('gives angle exactly 0 for the identity', () => {
    expect(matrixToAxisAngle(I).angle).toBe(0);
  });

  describe.each(angleClassNames)('is within the budget (geodesic angle), angles %s', (cls) => {
    it('for the rounded exact matrix of a rotation', () => {
      fc.assert(
        fc.property(quatWithAngle(angleClasses[cls]), (q) => {
          const aa = matrixToAxisAngle(roundMat3(refQuatToMatrix(q)));
          expectUnitAxisAndAngleInRange(aa);
          const error = geodesicError(rotationOf(aa), q);
          return log.measure(`matrixToAxisAngle, ${cls}`, error, q) <= ERROR_BUDGET;
        }),
        { numRuns: 100 },
      );
    });
  });

  it('gives back axis and angle for angles in (0, π) (axis within 1e-15 / sin angle)', () => {
    fc.assert(
      fc.property(unitVector, uniform(1e-3, PI - 1e-3), (u, angle) => {
        const aa = matrixToAxisAngle(axisAngleToMatrix(u, angle));
        expect(Math.abs(aa.angle - angle)).toBeLessThanOrEqual(2e-15);
        expect(aa.axis).toBeCloseToEntries(u, 2e-15 / Math.sin(angle));
      }),
      { numRuns: 500 },
    );
  });

  describe('keeps its digits at small angles, where gl-matrix (quat.fromMat3 + quat.getAxisAngle) loses them', () => {
    const axis: Vec3 = [2 / 7, -3 / 7, 6 / 7];

    function ourRelativeAngleError(angle: number): number {
      const m = roundMat3(refAxisAngleToMatrix(axis, angle));
      const ours = matrixToAxisAngle(m);
      const error = geodesicError(rotationOf(ours), refAxisAngleToQuat(axis, angle));
      log.measure(`matrixToAxisAngle at ${angle} rad (accuracy demo)`, error);
      expect(error).toBeLessThanOrEqual(ERROR_BUDGET);
      return Math.abs(ours.angle - angle) / angle;
    }

    it.each([1e-5, 1e-7, 1e-9, 1e-12])('ours: angle %s rad about (2, −3, 6)/7 to 1e-14 relative', (angle) => {
      expect(ourRelativeAngleError(angle)).toBeLessThanOrEqual(1e-14);
    });

    // gl-matrix computes 2·acos(w). Near w = 1 the doubles are 1 − k·2⁻⁵³, so the only angles it can return near 0 are
    // 2·acos(1 − k·2⁻⁵³) ≈ 2.98e-8·√k: 0, 2.98e-8, 4.21e-8, …, 9.884e-8 (k = 11), 1.0324e-7 (k = 12), … So at 1e-7
    // it is off by at least 1.15e-9 (1.15 %), and at 1e-9 it returns 0 or 2.98e-8: no correct digit.
    it.each([
      { angle: 1e-7, glAtLeast: 1e-2 },
      { angle: 1e-9, glAtLeast: 0.9 },
    ])('gl-matrix: angle $angle rad is off by at least $glAtLeast relative', ({ angle, glAtLeast }) => {
      const m = roundMat3(refAxisAngleToMatrix(axis, angle));
      const glq = quat.fromMat3(quat.create(), matTranspose(m) as unknown as number[]);
      const glAngle = quat.getAxisAngle([0, 0, 0], glq);
      const glRelativeAngleError = Math.abs(glAngle - angle) / angle;
      log.measure(`gl-matrix fromMat3+getAxisAngle relative angle error at ${angle} rad`, glRelativeAngleError);
      expect(glRelativeAngleError).toBeGreaterThanOrEqual(glAtLeast);
      expect(glRelativeAngleError).toBeGreaterThan(1e10 * ourRelativeAngleError(angle));
    });
  });
});
