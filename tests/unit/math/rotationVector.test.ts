/**
 * Rotation vectors: rotationVectorToQuat, rotationVectorToMatrix, axisAngleToRotationVector, quatToRotationVector.
 * v = angle·u: the rotation by ‖v‖ radians about v (any length; the zero vector is the identity).
 */

import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import {
  axisAngleToRotationVector,
  matTranspose,
  quatToRotationVector,
  rotationVectorToMatrix,
  rotationVectorToQuat,
  type Mat3,
  type Quat,
  type Vec3,
} from '../../../src/math';
import {
  ERROR_BUDGET,
  ErrorLog,
  SQRT1_2,
  angleClasses,
  det3,
  logUniform,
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
import {
  decVec3,
  exact,
  geodesicError,
  maxEntryError,
  refRotationVectorToMatrix,
  refRotationVectorToQuat,
} from './reference';

const log = new ErrorLog();
afterAll(() => log.report('rotationVector.test.ts'));

const H = SQRT1_2;
const PI = Math.PI;
const I: Mat3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];
const X90: Mat3 = [1, 0, 0, 0, 0, -1, 0, 1, 0];
const Y90: Mat3 = [0, 0, 1, 0, 1, 0, -1, 0, 0];
const Z90: Mat3 = [0, -1, 0, 1, 0, 0, 0, 0, 1];
const CYCLE: Mat3 = [0, 0, 1, 1, 0, 0, 0, 1, 0]; // 120° about (1,1,1)
const X180: Mat3 = [1, 0, 0, 0, -1, 0, 0, 0, -1];
const XY180: Mat3 = [0, 1, 0, 1, 0, 0, 0, 0, -1]; // 180° about (1,1,0)/√2
const K120 = (2 * PI) / 3 / Math.sqrt(3); // (K120, K120, K120) has length 2π/3

/** Length classes of rotation vectors (radians). */
const lengthClasses = {
  'tiny, 1e-300 … 1e-12': logUniform(1e-300, 1e-12),
  'about 1e-12': logUniform(0.5e-12, 2e-12),
  'small, 1e-12 … 1e-3': angleClasses['small, 1e-12 … 1e-3'],
  'random in [0, π]': angleClasses['random in [0, π]'],
  'near π, π − (1e-12 … 1e-3)': angleClasses['near π, π − (1e-12 … 1e-3)'],
  'exactly Math.PI': angleClasses['exactly Math.PI'],
  'more than a turn, 10 … 30': angleClasses['more than a turn, 10 … 30'],
} as const;
const lengthClassNames = Object.keys(lengthClasses) as (keyof typeof lengthClasses)[];

const rotationVector = (length: fc.Arbitrary<number>): fc.Arbitrary<Vec3> =>
  fc.tuple(unitVector, length).map(([u, a]) => scale3(u, a));

describe('rotationVectorToMatrix', () => {
  it.each<{ name: string; v: Vec3; m: Mat3 }>([
    { name: 'zero vector: identity', v: [0, 0, 0], m: I },
    { name: '(π/2, 0, 0): 90° about x', v: [PI / 2, 0, 0], m: X90 },
    { name: '(0, π/2, 0): 90° about y', v: [0, PI / 2, 0], m: Y90 },
    { name: '(0, 0, π/2): 90° about z', v: [0, 0, PI / 2], m: Z90 },
    { name: '(0, 0, −π/2): −90° about z', v: [0, 0, -PI / 2], m: matTranspose(Z90) },
    { name: '(π, 0, 0): 180° about x', v: [PI, 0, 0], m: X180 },
    { name: '(1, 1, 1)·2π/(3√3): 120° about (1,1,1)', v: [K120, K120, K120], m: CYCLE },
    { name: '(π/√2, π/√2, 0): 180° about (1,1,0)/√2', v: [PI * H, PI * H, 0], m: XY180 },
    { name: '(2π, 0, 0): a full turn, identity', v: [2 * PI, 0, 0], m: I },
    { name: '(0, 0, 5π/2): a turn and a quarter about z', v: [0, 0, (5 * PI) / 2], m: Z90 },
    { name: '(1e-300, 0, 0): identity to rounding', v: [1e-300, 0, 0], m: I },
  ])('$name', ({ v, m }) => {
    expect(rotationVectorToMatrix(v)).toBeCloseToEntries(m, 1e-15);
  });

  it('(1e-12, 0, 0) turns y by 1e-12 towards z', () => {
    const m = rotationVectorToMatrix([1e-12, 0, 0]);
    expect(Math.abs(m[7] - 1e-12)).toBeLessThanOrEqual(1e-27); // sin(1e-12) = 1e-12 − 1.7e-37
    expect(Math.abs(m[5] + 1e-12)).toBeLessThanOrEqual(1e-27);
    expect(m[4]).toBe(1); // cos(1e-12) = 1 − 5e-25 rounds to 1
    expect(m[0]).toBe(1);
  });

  describe.each(lengthClassNames)('is within the budget per entry, length %s', (cls) => {
    it('any direction', () => {
      fc.assert(
        fc.property(rotationVector(lengthClasses[cls]), (v) => {
          const error = maxEntryError(rotationVectorToMatrix(v), refRotationVectorToMatrix(v));
          return log.measure(`rotationVectorToMatrix, ${cls}`, error, v) <= ERROR_BUDGET;
        }),
        { numRuns: 150 },
      );
    });
  });

  it('gives a rotation: orthonormal with determinant +1', () => {
    fc.assert(
      fc.property(fc.tuple(unitVector, uniform(0, 30)).map(([u, a]) => scale3(u, a)), (v) => {
        const m = rotationVectorToMatrix(v);
        return orthonormalityError(m) <= 2e-15 && Math.abs(det3(m) - 1) <= 2e-15;
      }),
      { numRuns: 1000 },
    );
  });

  it('−v is the inverse rotation', () => {
    fc.assert(
      fc.property(rotationVector(uniform(0, 30)), (v) => {
        expect(rotationVectorToMatrix(scale3(v, -1))).toBeCloseToEntries(matTranspose(rotationVectorToMatrix(v)), 0);
      }),
      { numRuns: 500 },
    );
  });
});

describe('rotationVectorToQuat', () => {
  it.each<{ name: string; v: Vec3; q: Quat }>([
    { name: 'zero vector: identity', v: [0, 0, 0], q: [1, 0, 0, 0] },
    { name: '(π/2, 0, 0)', v: [PI / 2, 0, 0], q: [H, H, 0, 0] },
    { name: '(0, 0, −π/2)', v: [0, 0, -PI / 2], q: [H, 0, 0, -H] },
    { name: '(1, 1, 1)·2π/(3√3)', v: [K120, K120, K120], q: [0.5, 0.5, 0.5, 0.5] },
    { name: '(0, π, 0): a half turn', v: [0, PI, 0], q: [0, 0, 1, 0] },
    // Not canonicalized: more than half a turn gives w < 0.
    { name: '(0, 0, 2π): −1', v: [0, 0, 2 * PI], q: [-1, 0, 0, 0] },
    { name: '(0, 0, 3π/2): w < 0', v: [0, 0, (3 * PI) / 2], q: [-H, 0, 0, H] },
    { name: '(2e-12, 0, 0): (1, 1e-12, 0, 0)', v: [2e-12, 0, 0], q: [1, 1e-12, 0, 0] },
  ])('$name', ({ v, q }) => {
    expect(rotationVectorToQuat(v)).toBeCloseToEntries(q, 2.3e-16);
  });

  describe.each(lengthClassNames)('is within the budget (geodesic angle), length %s', (cls) => {
    it('any direction', () => {
      fc.assert(
        fc.property(rotationVector(lengthClasses[cls]), (v) => {
          const error = geodesicError(rotationVectorToQuat(v), refRotationVectorToQuat(v));
          return log.measure(`rotationVectorToQuat, ${cls}`, error, v) <= ERROR_BUDGET;
        }),
        { numRuns: 150 },
      );
    });
  });
});

describe('axisAngleToRotationVector', () => {
  it.each<{ name: string; axis: Vec3; angle: number; v: Vec3 }>([
    { name: '90° about x', axis: [1, 0, 0], angle: PI / 2, v: [PI / 2, 0, 0] },
    { name: 'angle 1 about (0, 2, 0)', axis: [0, 2, 0], angle: 1, v: [0, 1, 0] },
    { name: 'angle 5 about (3, 4, 0)', axis: [3, 4, 0], angle: 5, v: [3, 4, 0] },
    { name: 'angle −1 about x: kept negative', axis: [1, 0, 0], angle: -1, v: [-1, 0, 0] },
    { name: 'angle 10 about z: not reduced', axis: [0, 0, 1], angle: 10, v: [0, 0, 10] },
    { name: 'angle 0 about any axis: zero', axis: [1, 2, 3], angle: 0, v: [0, 0, 0] },
    { name: 'angle 0 about the zero axis: zero', axis: [0, 0, 0], angle: 0, v: [0, 0, 0] },
    { name: 'angle 2 about (0, 0, 1e-320): (0, 0, 2)', axis: [0, 0, 1e-320], angle: 2, v: [0, 0, 2] },
    { name: 'angle 2 about (0, 1e300, 0): (0, 2, 0)', axis: [0, 1e300, 0], angle: 2, v: [0, 2, 0] },
  ])('$name', ({ axis, angle, v }) => {
    expect(axisAngleToRotationVector(axis, angle)).toBeCloseToEntries(v, 4.5e-16 * Math.max(1, Math.abs(angle)));
  });

  it('is angle·axis/‖axis‖ to 3 ulp of the angle, axes of length 1e-150 … 1e150', () => {
    fc.assert(
      fc.property(scaledAxis, uniform(-30, 30), (axis, angle) => {
        const [x, y, z] = decVec3(axis);
        const n = x.times(x).plus(y.times(y)).plus(z.times(z)).sqrt();
        const a = exact(angle);
        const exactV = [x.times(a).div(n), y.times(a).div(n), z.times(a).div(n)];
        const relative = maxEntryError(axisAngleToRotationVector(axis, angle), exactV) / Math.max(Math.abs(angle), 1e-300);
        return log.measure('axisAngleToRotationVector (relative to the angle)', relative, [axis, angle]) <= 3 * Number.EPSILON;
      }),
      { numRuns: 500 },
    );
  });

  it('has length |angle|', () => {
    fc.assert(
      fc.property(scaledAxis, uniform(-30, 30), (axis, angle) => {
        const length = norm3(axisAngleToRotationVector(axis, angle));
        expect(Math.abs(length - Math.abs(angle))).toBeLessThanOrEqual(3 * Number.EPSILON * Math.abs(angle));
      }),
      { numRuns: 500 },
    );
  });
});

describe('quatToRotationVector', () => {
  it.each<{ name: string; q: Quat; v: Vec3 }>([
    { name: 'identity: zero', q: [1, 0, 0, 0], v: [0, 0, 0] },
    { name: '−identity: zero', q: [-1, 0, 0, 0], v: [0, 0, 0] },
    { name: '90° about x', q: [H, H, 0, 0], v: [PI / 2, 0, 0] },
    { name: '−q: the same', q: [-H, -H, 0, 0], v: [PI / 2, 0, 0] },
    { name: '−90° about z', q: [H, 0, 0, -H], v: [0, 0, -PI / 2] },
    { name: '270° about z (w < 0): the shorter −90°', q: [-H, 0, 0, H], v: [0, 0, -PI / 2] },
    { name: '120° about (1,1,1)', q: [0.5, 0.5, 0.5, 0.5], v: [K120, K120, K120] },
    { name: 'non-unit (0, 0, 7, 0): a half turn about y', q: [0, 0, 7, 0], v: [0, PI, 0] },
    { name: 'a half turn about −y: the canonical +y', q: [0, 0, -1, 0], v: [0, PI, 0] },
  ])('$name', ({ q, v }) => {
    expect(quatToRotationVector(q)).toBeCloseToEntries(v, 4.5e-16);
  });

  describe.each([
    ['random rotations', unitQuat],
    ['small angles, 1e-12 … 1e-3', quatWithAngle(angleClasses['small, 1e-12 … 1e-3'])],
    ['near π', quatWithAngle(angleClasses['near π, π − (1e-12 … 1e-3)'])],
    ['more than a turn', quatWithAngle(angleClasses['more than a turn, 10 … 30'])],
  ] as const)('is within the budget (geodesic angle), %s, scaled by 1e-150 … 1e150', (name, rotation) => {
    it('and gives the shortest vector, length in [0, π]', () => {
      fc.assert(
        fc.property(rotation, quatScale, (u, s) => {
          const q: Quat = [u[0] * s, u[1] * s, u[2] * s, u[3] * s];
          const v = quatToRotationVector(q);
          expect(norm3(v)).toBeLessThanOrEqual(PI * (1 + 2 * Number.EPSILON)); // π, to the rounding of a unit axis
          const error = geodesicError(refRotationVectorToQuat(v), q);
          return log.measure(`quatToRotationVector, ${name}`, error, q) <= ERROR_BUDGET;
        }),
        { numRuns: 150 },
      );
    });
  });

  it('gives the same vector for q and −q (w ≠ 0)', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        fc.pre(q[0] !== 0);
        expect(quatToRotationVector(negQuat(q))).toEqual(quatToRotationVector(q));
      }),
      { numRuns: 500 },
    );
  });

  it('gives back a vector of length < π', () => {
    fc.assert(
      fc.property(rotationVector(uniform(0, PI - 1e-6)), (v) => {
        // The length is conditioned well; the direction like 1/length (a tiny v has a tiny absolute error).
        expect(quatToRotationVector(rotationVectorToQuat(v))).toBeCloseToEntries(v, 2e-15);
      }),
      { numRuns: 500 },
    );
  });

  it('rounds the exact length: ‖quatToRotationVector(q)‖ is the geodesic angle of q from the identity', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const angle = geodesicError(q, [1, 0, 0, 0]);
        return Math.abs(norm3(quatToRotationVector(q)) - angle) <= 1.5e-15;
      }),
    );
  });
});
