/**
 * Bad input: every exported function throws a RangeError whose message says what is wrong, for non-finite numbers,
 * the zero quaternion, a zero axis with a non-zero angle, a matrix that is not 9 finite numbers, and a matrix that is
 * not a rotation (entrywise |MᵀM − I| > 1e-6, or det ≤ 0). Valid edge cases right next to these must not throw.
 */

import { describe, expect, it } from 'vitest';
import {
  ORTHONORMAL_TOLERANCE,
  arcballPoint,
  arcballRotation,
  axisAngleToMatrix,
  axisAngleToQuat,
  axisAngleToRotationVector,
  eulerToMatrix,
  eulerToQuat,
  matrixToAxisAngle,
  matrixToEuler,
  matrixToQuat,
  nearestRotation,
  quatConjugate,
  quatMultiply,
  quatNorm,
  quatNormalize,
  quatToAxisAngle,
  quatToEuler,
  quatToMatrix,
  quatToRotationVector,
  requireRotation,
  rotationVectorToMatrix,
  rotationVectorToQuat,
  type Mat3,
  type Quat,
  type Vec3,
} from '../../../src/math';

const I: Mat3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];
const NON_FINITE = [NaN, Infinity, -Infinity] as const;

/** A copy of `values` with entry k replaced. */
function withEntry<T extends readonly number[]>(values: T, k: number, value: number): T {
  const copy = [...values];
  copy[k] = value;
  return copy as unknown as T;
}

type Case = readonly [name: string, call: () => unknown, message: RegExp];

function expectRangeError(call: () => unknown, message: RegExp): void {
  expect(call).toThrow(RangeError);
  expect(call).toThrow(message);
}

describe('non-finite numbers', () => {
  const quatFunctions = [
    ['quatNorm', (q: Quat) => quatNorm(q)],
    ['quatNormalize', (q: Quat) => quatNormalize(q)],
    ['quatConjugate', (q: Quat) => quatConjugate(q)],
    ['quatToMatrix', (q: Quat) => quatToMatrix(q)],
    ['quatToAxisAngle', (q: Quat) => quatToAxisAngle(q)],
    ['quatToRotationVector', (q: Quat) => quatToRotationVector(q)],
    ['quatToEuler', (q: Quat) => quatToEuler(q)],
    ['quatMultiply (first)', (q: Quat) => quatMultiply(q, [1, 0, 0, 0])],
  ] as const;
  const names = ['w', 'x', 'y', 'z'] as const;

  describe.each(quatFunctions)('%s', (_, f) => {
    it.each(names.flatMap((name, k) => NON_FINITE.map((bad) => [name, k, bad] as const)))(
      'component %s = %s',
      (name, k, bad) => {
        expectRangeError(() => f(withEntry<Quat>([0.5, 0.5, 0.5, 0.5], k, bad)), new RegExp(`${name} must be a finite number, but it is ${bad}`));
      },
    );
  });

  it('quatMultiply names the quaternion at fault', () => {
    expectRangeError(() => quatMultiply([1, 0, 0, 0], [0, Infinity, 0, 0]), /The second quaternion: x must be a finite number, but it is Infinity/);
    expectRangeError(() => quatMultiply([1, 0, NaN, 0], [1, 0, 0, 0]), /The first quaternion: y must be a finite number, but it is NaN/);
  });

  const matrixFunctions = [
    ['matrixToQuat', (m: Mat3) => matrixToQuat(m)],
    ['matrixToAxisAngle', (m: Mat3) => matrixToAxisAngle(m)],
    ['matrixToEuler', (m: Mat3) => matrixToEuler(m)],
    ['nearestRotation', (m: Mat3) => nearestRotation(m)],
    ['requireRotation', (m: Mat3) => requireRotation(m)],
  ] as const;
  const entryNames = ['r11', 'r12', 'r13', 'r21', 'r22', 'r23', 'r31', 'r32', 'r33'];

  describe.each(matrixFunctions)('%s', (_, f) => {
    it.each(entryNames.flatMap((name, k) => NON_FINITE.map((bad) => [name, k, bad] as const)))('entry %s = %s', (name, k, bad) => {
      expectRangeError(() => f(withEntry(I, k, bad)), new RegExp(`The matrix: ${name} must be a finite number, but it is ${bad}`));
    });
  });

  it.each<Case>([
    ['axisAngleToMatrix: axis y', () => axisAngleToMatrix([1, NaN, 0], 1), /The axis: y must be a finite number, but it is NaN/],
    ['axisAngleToQuat: axis z', () => axisAngleToQuat([1, 0, -Infinity], 1), /The axis: z must be a finite number, but it is -Infinity/],
    ['axisAngleToRotationVector: axis x', () => axisAngleToRotationVector([Infinity, 0, 0], 1), /The axis: x must be a finite number/],
    ['axisAngleToMatrix: angle', () => axisAngleToMatrix([1, 0, 0], Infinity), /The angle must be a finite number, but it is Infinity/],
    ['axisAngleToQuat: angle', () => axisAngleToQuat([1, 0, 0], NaN), /The angle must be a finite number, but it is NaN/],
    ['axisAngleToRotationVector: angle', () => axisAngleToRotationVector([1, 0, 0], -Infinity), /The angle must be a finite number/],
    ['eulerToMatrix: phi', () => eulerToMatrix({ phi: NaN, theta: 0, psi: 0 }), /φ \(phi, about x\) must be a finite number, but it is NaN/],
    ['eulerToMatrix: theta', () => eulerToMatrix({ phi: 0, theta: Infinity, psi: 0 }), /θ \(theta, about y\) must be a finite number/],
    ['eulerToMatrix: psi', () => eulerToMatrix({ phi: 0, theta: 0, psi: -Infinity }), /ψ \(psi, about z\) must be a finite number/],
    ['eulerToQuat: phi', () => eulerToQuat({ phi: Infinity, theta: 0, psi: 0 }), /φ \(phi, about x\) must be a finite number/],
    ['eulerToQuat: psi', () => eulerToQuat({ phi: 0, theta: 0, psi: NaN }), /ψ \(psi, about z\) must be a finite number/],
    ['rotationVectorToMatrix: z', () => rotationVectorToMatrix([0, 0, -Infinity]), /The rotation vector: z must be a finite number/],
    ['rotationVectorToQuat: x', () => rotationVectorToQuat([NaN, 0, 0]), /The rotation vector: x must be a finite number, but it is NaN/],
    ['arcballPoint: x', () => arcballPoint(NaN, 0, 1), /The arcball x must be a finite number, but it is NaN/],
    ['arcballPoint: y', () => arcballPoint(0, Infinity, 1), /The arcball y must be a finite number/],
    ['arcballPoint: radius', () => arcballPoint(0, 0, Infinity), /The arcball radius must be a finite number/],
    ['arcballRotation: start', () => arcballRotation([0, NaN, 1], [0, 0, 1]), /The arcball start point: y must be a finite number/],
    ['arcballRotation: end', () => arcballRotation([0, 0, 1], [0, 0, -Infinity]), /The arcball end point: z must be a finite number/],
  ])('%s', (_, call, message) => {
    expectRangeError(call, message);
  });

  it('finite numbers whose sum overflows are still accepted', () => {
    // 1e308 + 1e308 is Infinity, but each number is finite.
    expect(quatNorm([1e308, 1e308, 0, 0])).toBeCloseTo(Math.SQRT2 * 1e308, -293);
    expect(() => quatToMatrix([1e308, 1e308, -1e308, 0])).not.toThrow();
    expect(() => axisAngleToMatrix([1e308, 1e308, 1e308], 1)).not.toThrow();
    expect(() => nearestRotation([1e308, 1e308, 0, 0, 1e308, 0, 0, 0, 1e308])).not.toThrow();
  });
});

describe('the zero quaternion', () => {
  const zeros: Quat[] = [
    [0, 0, 0, 0],
    [-0, 0, -0, 0],
  ];
  it.each<Case>(
    zeros.flatMap((z): Case[] => [
      [`quatNormalize(${z.map(String)})`, () => quatNormalize(z), /zero/],
      [`quatToMatrix(${z.map(String)})`, () => quatToMatrix(z), /zero/],
      [`quatToAxisAngle(${z.map(String)})`, () => quatToAxisAngle(z), /zero/],
      [`quatToRotationVector(${z.map(String)})`, () => quatToRotationVector(z), /zero/],
      [`quatToEuler(${z.map(String)})`, () => quatToEuler(z), /zero/],
    ]),
  )('%s throws', (_, call, message) => {
    expectRangeError(call, message);
    expect(call).toThrow(/describes no rotation/);
  });

  it('quatNorm of zero is 0, and the smallest non-zero quaternions are fine', () => {
    expect(quatNorm([0, 0, 0, 0])).toBe(0);
    expect(quatToMatrix([0, 0, 0, 5e-324])).toEqual([-1, 0, 0, 0, -1, 0, 0, 0, 1]);
    expect(quatNormalize([5e-324, 0, 0, 0])).toEqual([1, 0, 0, 0]);
    expect(quatToAxisAngle([0, 5e-324, 0, 0])).toEqual({ axis: [1, 0, 0], angle: Math.PI });
  });
});

describe('a zero axis with a non-zero angle', () => {
  it.each<Case>([
    ['axisAngleToMatrix', () => axisAngleToMatrix([0, 0, 0], 1), /axis is \(0, 0, 0\)/],
    ['axisAngleToQuat', () => axisAngleToQuat([0, 0, 0], -0.5), /axis is \(0, 0, 0\)/],
    ['axisAngleToRotationVector', () => axisAngleToRotationVector([0, -0, 0], 1e-300), /axis is \(0, 0, 0\)/],
  ])('%s throws', (_, call, message) => {
    expectRangeError(call, message);
    expect(call).toThrow(/non-zero angle about it means nothing/);
  });

  it('is fine with angle 0 (the identity), and a tiny axis is fine with any angle', () => {
    expect(axisAngleToMatrix([0, 0, 0], 0)).toEqual(I);
    expect(axisAngleToQuat([0, 0, 0], -0)).toEqual([1, 0, 0, 0]);
    expect(axisAngleToRotationVector([0, 0, 0], 0)).toEqual([0, 0, 0]);
    expect(axisAngleToQuat([0, 0, 5e-324], Math.PI)).toEqual([Math.cos(Math.PI / 2), 0, 0, 1]);
  });

  it('arcballRotation: a point at the origin has no direction', () => {
    expectRangeError(() => arcballRotation([0, 0, 0], [1, 0, 0]), /arcball point is \(0, 0, 0\)/);
    expectRangeError(() => arcballRotation([1, 0, 0], [0, -0, 0]), /has no direction/);
  });

  it('arcballPoint: the radius must be positive', () => {
    expectRangeError(() => arcballPoint(0, 0, 0), /radius must be positive, but it is 0/);
    expectRangeError(() => arcballPoint(0, 0, -1), /radius must be positive, but it is -1/);
    expect(() => arcballPoint(0, 0, 5e-324)).not.toThrow();
  });

  it('rotationVectorToMatrix: a vector longer than the largest number', () => {
    const v: Vec3 = [1.5e308, 1.5e308, 0];
    expectRangeError(() => rotationVectorToMatrix(v), /too long/);
    expectRangeError(() => rotationVectorToQuat(v), /beyond the largest number/);
    expect(() => rotationVectorToMatrix([1e308, 1e308, 0])).not.toThrow(); // length 1.41e308
  });
});

describe('not 9 (or 4, or 3) numbers', () => {
  it.each<Case>([
    ['8 numbers', () => matrixToQuat([1, 0, 0, 0, 1, 0, 0, 0] as unknown as Mat3), /The matrix must have exactly 9 numbers/],
    ['10 numbers', () => matrixToEuler([1, 0, 0, 0, 1, 0, 0, 0, 1, 0] as unknown as Mat3), /exactly 9 numbers/],
    ['no array', () => nearestRotation('identity' as unknown as Mat3), /exactly 9 numbers/],
    ['a string entry', () => requireRotation([1, 0, 0, 0, '1', 0, 0, 0, 1] as unknown as Mat3), /r22 must be a finite number, but it is string/],
    ['3 quaternion components', () => quatToMatrix([1, 0, 0] as unknown as Quat), /The quaternion must have exactly 4 numbers/],
    ['an undefined component', () => quatNorm([1, 0, undefined, 0] as unknown as Quat), /y must be a finite number, but it is undefined/],
    ['a 2-vector axis', () => axisAngleToMatrix([1, 0] as unknown as Vec3, 1), /The axis must have exactly 3 numbers/],
    ['a 4-vector rotation vector', () => rotationVectorToMatrix([1, 0, 0, 0] as unknown as Vec3), /exactly 3 numbers/],
  ])('%s', (_, call, message) => {
    expectRangeError(call, message);
  });
});

describe('not a rotation', () => {
  const c = Math.sqrt(0.5);
  it.each<Case>([
    ['2·I: column 1 has length 2', () => matrixToQuat([2, 0, 0, 0, 2, 0, 0, 0, 2]), /not a rotation.*column 1 has length 2\.00000 instead of 1/],
    ['the zero matrix', () => matrixToEuler([0, 0, 0, 0, 0, 0, 0, 0, 0]), /not a rotation.*has length 0\.00000 instead of 1/],
    ['column 3 too short', () => matrixToAxisAngle([1, 0, 0, 0, 1, 0, 0, 0, 0.5]), /column 3 has length 0\.500000 instead of 1/],
    ['a shear: columns 1 and 2 not perpendicular', () => requireRotation([1, 0.1, 0, 0, 1, 0, 0, 0, 1]), /columns 1 and 2 are not perpendicular \(dot product 0\.100000\)/],
    ['columns 2 and 3 not perpendicular', () => matrixToQuat([1, 0, 0, 0, c, c, 0, c, c]), /columns 2 and 3 are not perpendicular/],
    ['a mirror diag(1, 1, −1)', () => matrixToQuat([1, 0, 0, 0, 1, 0, 0, 0, -1]), /determinant is -1\.00000.*mirrors space/],
    ['the point reflection −I', () => matrixToEuler([-1, 0, 0, 0, -1, 0, 0, 0, -1]), /determinant is -1\.00000/],
    ['a mirrored half turn', () => matrixToAxisAngle([0, 1, 0, 1, 0, 0, 0, 0, 1]), /determinant/],
    ['integers 1 … 9', () => requireRotation([1, 2, 3, 4, 5, 6, 7, 8, 9]), /not a rotation/],
  ])('%s', (_, call, message) => {
    expectRangeError(call, message);
  });

  // (1 + δ)² − 1 ≈ 2δ: the tolerance 1e-6 on MᵀM lets the length of a column be off by about 5e-7.
  it.each([
    { delta: 4e-7, accepted: true },
    { delta: -4.9e-7, accepted: true },
    { delta: 5.1e-7, accepted: false },
    { delta: -6e-7, accepted: false },
  ])(`r11 = 1 + $delta: accepted is $accepted (tolerance ${ORTHONORMAL_TOLERANCE})`, ({ delta, accepted }) => {
    const m = withEntry(I, 0, 1 + delta);
    if (accepted) {
      expect(() => requireRotation(m)).not.toThrow();
      expect(() => matrixToQuat(m)).not.toThrow();
    } else {
      expectRangeError(() => requireRotation(m), /column 1 has length/);
      expectRangeError(() => matrixToQuat(m), /not a rotation/);
    }
  });

  it.each([
    { dot: 0.9e-6, accepted: true },
    { dot: 1.1e-6, accepted: false },
  ])('columns 1 and 2 with dot product $dot: accepted is $accepted', ({ dot, accepted }) => {
    const m = withEntry(I, 1, dot); // r12 = dot: column 2 = (dot, 1, 0), (MᵀM)12 = dot, (MᵀM)22 = 1 + dot²
    if (accepted) expect(() => requireRotation(m)).not.toThrow();
    else expectRangeError(() => requireRotation(m), /columns 1 and 2 are not perpendicular/);
  });

  it('says by how much when a column is only just too long (not "1.00000 instead of 1")', () => {
    expectRangeError(() => requireRotation(withEntry(I, 4, 1 + 6e-7)), /column 2 has length 1\.0000006\d* instead of 1/);
  });

  it('nearestRotation accepts what is not a rotation (it exists to fix it)', () => {
    expect(() => nearestRotation([1, 2, 3, 4, 5, 6, 7, 8, 9])).not.toThrow();
    expect(() => nearestRotation([1, 0, 0, 0, 1, 0, 0, 0, -1])).not.toThrow();
  });
});
