/**
 * The 40-digit reference (./reference.ts) checked against itself and against known values, so that an error measured
 * against it is an error of the code under test.
 */

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { direction, eulerAngles, uniform, unitQuat, unitVector } from './helpers';
import {
  D,
  exact,
  geodesicError,
  maxEntryError,
  refAngleBetweenVectors,
  refAxisAngleToMatrix,
  refAxisAngleToQuat,
  refDeterminant,
  refEulerToMatrix,
  refEulerToQuat,
  refGeodesicAngle,
  refMatMultiply,
  refMatrixToQuat,
  refNearestRotation,
  refQuatToMatrix,
  refRotationBetweenVectors,
  refRotationVectorToMatrix,
  refTranspose,
  toNumber,
} from './reference';

describe('exact(): the exact value of a double', () => {
  // Expansions from Number.prototype.toPrecision(60), which the spec makes correctly rounded (exact for the first four).
  it.each([
    [0.1, '0.100000000000000005551115123125782702118158340454101562500000'],
    [Math.PI, '3.14159265358979311599796346854418516159057617187500000000000'],
    [1 / 3, '0.333333333333333314829616256247390992939472198486328125000000'],
    [-2.5, '-2.5'],
    [2 ** -1074, '4.94065645841246544176568792868221372365059802614324764425586e-324'],
    [Number.MAX_VALUE, '1.79769313486231570814527423731704356798070567525844996598917e+308'],
  ])('%s is %s to 39 digits', (x, digits) => {
    const relative = exact(x).minus(new D(digits)).div(new D(digits)).abs();
    expect(relative.lt(1e-39)).toBe(true);
    expect(toNumber(exact(x))).toBe(x);
  });

  it('sin(Math.PI) is 1.2246467991473532e-16, not 0: Math.PI is not π', () => {
    expect(toNumber(exact(Math.PI).sin())).toBe(1.2246467991473532e-16);
    expect(exact(Math.PI).minus(D.acos(-1)).toNumber()).toBeCloseTo(-1.2246467991473532e-16, 30);
  });

  it('round-trips every double', () => {
    fc.assert(fc.property(fc.double({ noNaN: true, noDefaultInfinity: true }), (x) => Object.is(toNumber(exact(x)), x) || x === 0));
  });
});

describe('the reference formulas agree with each other to 1e-35', () => {
  const agree = (a: readonly ReturnType<typeof exact>[], b: readonly ReturnType<typeof exact>[]) =>
    a.every((x, k) => x.minus(b[k]!).abs().lt(1e-35));

  it('Rodrigues (full angle) = the matrix of the half-angle quaternion', () => {
    fc.assert(
      fc.property(direction, uniform(-30, 30), (axis, angle) =>
        agree(refAxisAngleToMatrix(axis, angle), refQuatToMatrix(refAxisAngleToQuat(axis, angle))),
      ),
      { numRuns: 50 },
    );
  });

  it('Rz·Ry·Rx (matrix product) = the matrix of qz ⊗ qy ⊗ qx', () => {
    fc.assert(
      fc.property(eulerAngles, (e) => agree(refEulerToMatrix(e), refQuatToMatrix(refEulerToQuat(e)))),
      { numRuns: 50 },
    );
  });

  it('quaternion → matrix → quaternion is the identity (up to sign), and R(q) is a rotation', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const m = refQuatToMatrix(q);
        expect(refDeterminant(m).minus(1).abs().lt(1e-35)).toBe(true);
        expect(agree(refMatMultiply(refTranspose(m), m), refQuatToMatrix([1, 0, 0, 0]))).toBe(true);
        expect(refGeodesicAngle(refMatrixToQuat(m), q).lt(1e-35)).toBe(true);
      }),
      { numRuns: 50 },
    );
  });

  it('the polar factor of a rotation is itself, and of 3·R is R', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const m = refQuatToMatrix(q);
        expect(agree(refNearestRotation(m), m)).toBe(true);
        expect(agree(refNearestRotation(m.map((x) => x.times(3)) as unknown as typeof m), m)).toBe(true);
      }),
      { numRuns: 20 },
    );
  });

  it('the half-angle rotation between vectors = the rotation about a × b by their angle', () => {
    fc.assert(
      fc.property(unitVector, unitVector, (a, b) => {
        fc.pre(refAngleBetweenVectors(a, b) < 3);
        const c: [number, number, number] = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
        fc.pre(Math.hypot(...c) > 0.1);
        // (Through the float cross product, so the axes differ by rounding: compare to 1e-15.)
        return geodesicError(refRotationBetweenVectors(a, b), refAxisAngleToQuat(c, refAngleBetweenVectors(a, b))) < 1e-15;
      }),
      { numRuns: 50 },
    );
  });
});

describe('known values', () => {
  it('90° about z, exactly: Rodrigues of (0, 0, 1), π/2 is [[0, −1, 0], [1, 0, 0], [0, 0, 1]] to 1e-16', () => {
    expect(maxEntryError(refAxisAngleToMatrix([0, 0, 1], Math.PI / 2), [0, -1, 0, 1, 0, 0, 0, 0, 1])).toBeLessThan(1e-16);
  });

  it('the rotation vector (0, 0, 2π) is the identity up to the error of 2·Math.PI', () => {
    const error = maxEntryError(refRotationVectorToMatrix([0, 0, 2 * Math.PI]), [1, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect(error).toBeCloseTo(2.4492935982947064e-16, 30); // sin(2·Math.PI)
  });

  it('geodesic angles: 90° about x vs the identity is π/2, q vs −q is 0', () => {
    const h = Math.SQRT1_2;
    expect(toNumber(refGeodesicAngle([h, h, 0, 0], [1, 0, 0, 0]))).toBeCloseTo(Math.PI / 2, 15);
    expect(geodesicError([0.5, 0.5, 0.5, 0.5], [-0.5, -0.5, -0.5, -0.5])).toBe(0);
    expect(geodesicError([1, 1e-20, 0, 0], [1, 0, 0, 0])).toBeCloseTo(2e-20, 34);
  });
});
