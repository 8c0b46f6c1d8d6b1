/**
 * Bad input: every exported function throws a RangeError whose message says what is wrong, for non-finite numbers,
 * for values that are not numbers at all (null, booleans, strings, …: a table over every function and a property),
 * the zero quaternion, a zero axis with a non-zero angle, a matrix that is not 9 finite numbers, and a matrix that is
 * not a rotation (entrywise |MᵀM − I| > 1e-6, or det ≤ 0). Valid edge cases right next to these must not throw.
 */

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import * as core from '../../../src/math';
import * as eulerModule from '../../../src/math/euler';
import * as eulerSequenceModule from '../../../src/math/eulerSequence';
// For fast-check's one seed of the suite.
import './helpers';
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
    ['8 numbers', () => matrixToQuat([1, 0, 0, 0, 1, 0, 0, 0] as unknown as Mat3), /The matrix must have exactly 9 numbers, but it has 8\./],
    ['10 numbers', () => matrixToEuler([1, 0, 0, 0, 1, 0, 0, 0, 1, 0] as unknown as Mat3), /exactly 9 numbers, but it has 10\./],
    ['no array', () => nearestRotation('identity' as unknown as Mat3), /exactly 9 numbers, but it is the string "identity"\./],
    ['a string entry', () => requireRotation([1, 0, 0, 0, '1', 0, 0, 0, 1] as unknown as Mat3), /The matrix: r22 must be a finite number, but it is the string "1"\./],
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
    ['a column of 1e200s: its length, not Infinity', () => matrixToQuat([1e200, 0, 0, 0, 1, 0, 0, 0, 1]), /column 1 has length 1\.00000e\+200 instead of 1/],
    ['a column of 1e-200s: its length, not 0', () => matrixToQuat([1, 0, 0, 0, 1e-200, 0, 0, 0, 1]), /column 2 has length 1\.00000e-200 instead of 1/],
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

// ---------------------------------------------------------------------------------------------------------------------
// Non-numbers. JavaScript reads null as 0, true as 1 and "1" as 1 in arithmetic, so a check that only looks at a sum
// of the inputs lets them through (issue 7, item 6). Every exported function must refuse every value that is not a
// finite number, name the component, say what the value is, and never convert it (no valueOf or toString runs).

/** A value that is not a finite number, and how a message describes it. */
interface BadValue {
  readonly kind: string;
  readonly make: () => unknown;
  readonly described: string;
}

/** Converting this (valueOf, toString or Symbol.toPrimitive) throws an Error that is not a RangeError. */
function trap(): object {
  const no = (): never => {
    throw new Error('the value was converted');
  };
  return { valueOf: no, toString: no, [Symbol.toPrimitive]: no };
}

const BAD_VALUES: readonly BadValue[] = [
  { kind: 'null', make: () => null, described: 'null' },
  { kind: 'undefined', make: () => undefined, described: 'undefined' },
  { kind: 'true', make: () => true, described: 'the boolean true' },
  { kind: 'false', make: () => false, described: 'the boolean false' },
  { kind: 'a numeric string', make: () => '1', described: 'the string "1"' },
  { kind: 'the empty string', make: () => '', described: 'the string ""' },
  { kind: 'a BigInt', make: () => 1n, described: 'the BigInt 1n' },
  { kind: 'a symbol', make: () => Symbol('one'), described: 'a symbol' },
  { kind: 'an object', make: () => ({}), described: 'an object' },
  { kind: 'an object that must not be converted', make: trap, described: 'an object' },
  { kind: 'a boxed number', make: () => new Number(1), described: 'an object' },
  { kind: 'an array of one number', make: () => [1], described: 'an array' },
  { kind: 'a function', make: () => () => 1, described: 'a function' },
  { kind: 'NaN', make: () => NaN, described: 'NaN' },
  { kind: 'Infinity', make: () => Infinity, described: 'Infinity' },
  { kind: '-Infinity', make: () => -Infinity, described: '-Infinity' },
];

/** An argument that is a tuple of numbers, its name in messages and its components' names. */
interface TupleArg {
  readonly arg: number;
  readonly what: string;
  readonly names: readonly string[];
}

/** An exported function, valid arguments for it, and where in them it takes numbers. */
interface Subject {
  readonly name: string;
  readonly call: (...args: unknown[]) => unknown;
  readonly args: readonly unknown[];
  readonly tuples: readonly TupleArg[];
  /** Arguments that are one number: [index, name in messages]. */
  readonly scalars?: readonly (readonly [arg: number, what: string])[];
  /** Fields of an object argument: [index, field, what the message says about it]. */
  readonly fields?: readonly (readonly [arg: number, field: string, what: RegExp])[];
}

const Q = (what: string, arg = 0): TupleArg => ({ arg, what, names: ['w', 'x', 'y', 'z'] });
const M = (what: string, arg = 0): TupleArg => ({
  arg,
  what,
  names: ['r11', 'r12', 'r13', 'r21', 'r22', 'r23', 'r31', 'r32', 'r33'],
});
const V = (what: string, arg = 0): TupleArg => ({ arg, what, names: ['x', 'y', 'z'] });

const QUAT: Quat = [0.5, 0.5, 0.5, 0.5];
const Z90: Mat3 = [0, -1, 0, 1, 0, 0, 0, 0, 1];
const EULER = { phi: 0.1, theta: 0.2, psi: 0.3 };
const EULER_FIELDS = [
  [0, 'phi', /φ \(phi, about x\)/],
  [0, 'theta', /θ \(theta, about y\)/],
  [0, 'psi', /ψ \(psi, about z\)/],
] as const;

const call = <A extends unknown[]>(f: (...args: A) => unknown) => f as (...args: unknown[]) => unknown;

const SUBJECTS: readonly Subject[] = [
  { name: 'quatNorm', call: call(core.quatNorm), args: [QUAT], tuples: [Q('The quaternion')] },
  { name: 'quatNormalize', call: call(core.quatNormalize), args: [QUAT], tuples: [Q('The quaternion')] },
  { name: 'quatCanonical', call: call(core.quatCanonical), args: [QUAT], tuples: [Q('The quaternion')] },
  { name: 'quatConjugate', call: call(core.quatConjugate), args: [QUAT], tuples: [Q('The quaternion')] },
  { name: 'quatToMatrix', call: call(core.quatToMatrix), args: [QUAT], tuples: [Q('The quaternion')] },
  { name: 'quatToAxisAngle', call: call(core.quatToAxisAngle), args: [QUAT], tuples: [Q('The quaternion')] },
  { name: 'quatToRotationVector', call: call(core.quatToRotationVector), args: [QUAT], tuples: [Q('The quaternion')] },
  { name: 'quatToEuler', call: call(core.quatToEuler), args: [QUAT], tuples: [Q('The quaternion')] },
  {
    name: 'quatMultiply',
    call: call(core.quatMultiply),
    args: [QUAT, QUAT],
    tuples: [Q('The first quaternion'), Q('The second quaternion', 1)],
  },
  {
    name: 'quatAngleBetween',
    call: call(core.quatAngleBetween),
    args: [QUAT, QUAT],
    tuples: [Q('The first quaternion'), Q('The second quaternion', 1)],
  },
  { name: 'matrixToQuat', call: call(core.matrixToQuat), args: [Z90], tuples: [M('The matrix')] },
  { name: 'matrixToAxisAngle', call: call(core.matrixToAxisAngle), args: [Z90], tuples: [M('The matrix')] },
  { name: 'matrixToEuler', call: call(core.matrixToEuler), args: [Z90], tuples: [M('The matrix')] },
  { name: 'requireRotation', call: call(core.requireRotation), args: [Z90], tuples: [M('The matrix')] },
  { name: 'nearestRotation', call: call(core.nearestRotation), args: [Z90], tuples: [M('The matrix')] },
  { name: 'matTranspose', call: call(core.matTranspose), args: [Z90], tuples: [M('The matrix')] },
  {
    name: 'matMultiply',
    call: call(core.matMultiply),
    args: [Z90, Z90],
    tuples: [M('The first matrix'), M('The second matrix', 1)],
  },
  { name: 'matVec', call: call(core.matVec), args: [Z90, [1, 2, 3]], tuples: [M('The matrix'), V('The vector', 1)] },
  ...(['axisAngleToMatrix', 'axisAngleToQuat', 'axisAngleToRotationVector'] as const).map(
    (name): Subject => ({
      name,
      call: call(core[name]),
      args: [[0, 0, 1], 1],
      tuples: [V('The axis')],
      scalars: [[1, 'The angle']],
    }),
  ),
  ...(['rotationVectorToMatrix', 'rotationVectorToQuat'] as const).map(
    (name): Subject => ({ name, call: call(core[name]), args: [[0, 0, 1]], tuples: [V('The rotation vector')] }),
  ),
  {
    name: 'arcballPoint',
    call: call(core.arcballPoint),
    args: [0.1, 0.2, 1],
    tuples: [],
    scalars: [
      [0, 'The arcball x'],
      [1, 'The arcball y'],
      [2, 'The arcball radius'],
    ],
  },
  {
    name: 'arcballRotation',
    call: call(core.arcballRotation),
    args: [
      [0, 0, 1],
      [0, 1, 0],
    ],
    tuples: [V('The arcball start point'), V('The arcball end point', 1)],
  },
  { name: 'eulerToMatrix', call: call(core.eulerToMatrix), args: [EULER], tuples: [], fields: EULER_FIELDS },
  { name: 'eulerToQuat', call: call(core.eulerToQuat), args: [EULER], tuples: [], fields: EULER_FIELDS },
  {
    name: 'quatSlerp',
    call: call(core.quatSlerp),
    args: [QUAT, [1, 0, 0, 0], 0.5],
    tuples: [Q('The start quaternion'), Q('The end quaternion', 1)],
    scalars: [[2, 'The fraction t']],
  },
  { name: 'eulerStages', call: call(core.eulerStages), args: [[0.1, 0.2, 0.3], 'xyz'], tuples: [V('The Euler angles')] },
  {
    name: 'eulerStageAt',
    call: call(core.eulerStageAt),
    args: [core.eulerStages([0.1, 0.2, 0.3], 'xyz'), 1, 0.5],
    tuples: [],
    scalars: [[2, 'The fraction t']],
  },
];

/** One place a number goes: how to put a value there, and what the message calls it. */
interface Slot {
  readonly label: string;
  readonly put: (args: readonly unknown[], value: unknown) => unknown[];
  /** The exact start of the message ("The axis: y"), or a pattern for messages another module words. */
  readonly named: string | RegExp;
  /** Whether this is a component of an array, which can also be an empty slot. */
  readonly inArray: boolean;
}

function slotsOf(subject: Subject): Slot[] {
  const withArg = (args: readonly unknown[], k: number, value: unknown): unknown[] => {
    const copy = [...args];
    copy[k] = value;
    return copy;
  };
  return [
    ...subject.tuples.flatMap(({ arg, what, names }) =>
      names.map(
        (name, k): Slot => ({
          label: `${what}: ${name}`,
          put: (args, value) => withArg(args, arg, withArg(args[arg] as unknown[], k, value)),
          named: `${what}: ${name}`,
          inArray: true,
        }),
      ),
    ),
    ...(subject.scalars ?? []).map(
      ([arg, what]): Slot => ({ label: what, put: (args, value) => withArg(args, arg, value), named: what, inArray: false }),
    ),
    ...(subject.fields ?? []).map(
      ([arg, field, what]): Slot => ({
        label: field,
        put: (args, value) => withArg(args, arg, { ...(args[arg] as object), [field]: value }),
        named: what,
        inArray: false,
      }),
    ),
  ];
}

/** What `run` throws, or undefined. */
function thrown(run: () => unknown): unknown {
  try {
    run();
  } catch (error) {
    return error;
  }
  return undefined;
}

function expectRefusal(run: () => unknown, named: string | RegExp, described: string, where: string): void {
  const error = thrown(run);
  expect(error, `${where}: a RangeError`).toBeInstanceOf(RangeError);
  const message = (error as RangeError).message;
  const rest = ` must be a finite number, but it is ${described}.`;
  if (typeof named === 'string') expect(message, where).toBe(`${named}${rest}`);
  else {
    expect(message, where).toMatch(named);
    expect(message.endsWith(rest), `${where}: "${message}" ends with "${rest}"`).toBe(true);
  }
}

describe('non-numbers are refused by every exported function', () => {
  it('the examples of issue 7: null and true are not read as 0 and 1', () => {
    expectRangeError(() => matrixToQuat([1, null, 0, 0, true, 0, 0, 0, 1] as unknown as Mat3), /^The matrix: r12 must be a finite number, but it is null\.$/);
    expectRangeError(() => quatNormalize([true, null, false, 0] as unknown as Quat), /^The quaternion: w must be a finite number, but it is the boolean true\.$/);
    // What the sum of the old check saw: 1 + 0 + 0 + 0, a unit quaternion.
    expectRangeError(() => quatNormalize([1, null, 0, 0] as unknown as Quat), /x must be a finite number, but it is null/);
    expectRangeError(() => requireRotation([true, 0, 0, 0, 1, 0, 0, 0, 1] as unknown as Mat3), /r11 must be a finite number, but it is the boolean true/);
  });

  describe.each(SUBJECTS)('$name', (subject) => {
    const slots = slotsOf(subject);

    it('accepts its valid arguments (so each refusal below is the bad value’s doing)', () => {
      expect(() => subject.call(...subject.args)).not.toThrow();
    });

    it.each(BAD_VALUES)('refuses $kind in each of its numbers, naming it', ({ make, described }) => {
      for (const slot of slots) {
        expectRefusal(() => subject.call(...slot.put(subject.args, make())), slot.named, described, slot.label);
      }
    });

    if (slots.some((s) => s.inArray)) it('refuses an empty slot (a hole) in an array', () => {
      for (const slot of slots.filter((s) => s.inArray)) {
        const args = slot.put(subject.args, 0);
        const tuple = subject.tuples.find((t) => slot.label.startsWith(`${t.what}:`))!;
        const holey = [...(args[tuple.arg] as unknown[])];
        delete holey[tuple.names.indexOf(slot.label.slice(tuple.what.length + 2))];
        args[tuple.arg] = holey;
        expectRefusal(() => subject.call(...args), slot.named, 'missing (an empty slot in the array)', slot.label);
      }
    });

    if (subject.tuples.length > 0) it('refuses an argument that is not an array of the right length', () => {
      for (const { arg, what, names } of subject.tuples) {
        const n = names.length;
        const withArg = (value: unknown): unknown[] => subject.args.map((a, k) => (k === arg ? value : a));
        const wrong: readonly (readonly [unknown, string])[] = [
          [null, 'it is null'],
          [undefined, 'it is undefined'],
          [7, 'it is 7'],
          [true, 'it is the boolean true'],
          ['xyz', 'it is the string "xyz"'],
          [{ length: n }, 'it is an object'],
          [new Float64Array(n), 'it is a typed array (a plain array is needed)'],
          [Array(n - 1).fill(0.5), `it has ${n - 1}`],
          [Array(n + 1).fill(0.5), `it has ${n + 1}`],
          [[], 'it has 0'],
        ];
        for (const [value, it] of wrong) {
          const error = thrown(() => subject.call(...withArg(value)));
          expect(error, `${what} = ${String(value)}`).toBeInstanceOf(RangeError);
          expect((error as RangeError).message).toBe(`${what} must have exactly ${n} numbers, but ${it}.`);
        }
      }
    });
  });

  it('covers every exported function of the core outside the Euler modules', () => {
    const others = new Set([...Object.keys(eulerModule), ...Object.keys(eulerSequenceModule)]);
    const exported = Object.entries(core)
      .filter(([name, value]) => typeof value === 'function' && !others.has(name))
      .map(([name]) => name)
      .sort();
    const covered = new Set(SUBJECTS.map((s) => s.name));
    expect(exported.filter((name) => !covered.has(name))).toEqual([]);
    expect(SUBJECTS.map((s) => s.name).filter((name) => !(name in core))).toEqual([]);
  });

  /** Anything at all (fast-check's anything, plus the values it never makes), with numbers now and then. */
  const anyValue: fc.Arbitrary<unknown> = fc.oneof(
    fc.anything({ withBoxedValues: true, withMap: true, withSet: true, withTypedArray: true, withSparseArray: true }),
    fc.bigInt(),
    fc.constantFrom(null, undefined, true, false, NaN, Infinity, -Infinity, Symbol('s')),
    fc.double(),
  );

  it('refuses a value as a non-number exactly when it is not a finite number (property)', () => {
    const cases = SUBJECTS.flatMap((subject) => slotsOf(subject).map((slot) => ({ subject, slot })));
    fc.assert(
      fc.property(fc.constantFrom(...cases), anyValue, ({ subject, slot }, value) => {
        const error = thrown(() => subject.call(...slot.put(subject.args, value)));
        const refusedAsNonNumber = error instanceof RangeError && / must be a finite number, but it is /.test(error.message);
        if (typeof value === 'number' && Number.isFinite(value)) {
          // A number may still be refused for what it does (not a rotation, a zero axis), but never as a non-number,
          // and nothing else than a RangeError is ever thrown.
          expect(refusedAsNonNumber).toBe(false);
          if (error !== undefined) expect(error).toBeInstanceOf(RangeError);
        } else {
          expect(error).toBeInstanceOf(RangeError);
          expect(refusedAsNonNumber).toBe(true);
          const { named } = slot;
          if (typeof named === 'string') expect((error as RangeError).message.startsWith(`${named} must be`)).toBe(true);
          else expect((error as RangeError).message).toMatch(named);
        }
      }),
      { numRuns: 2000 },
    );
  });
});

describe('describing a value', () => {
  it('quotes at most 24 characters of a string, never cutting an emoji in half', () => {
    expectRangeError(() => quatNorm(['a'.repeat(30), 0, 0, 0] as unknown as Quat), new RegExp(`it is the string "${'a'.repeat(24)}…"\\.$`));
    expectRangeError(() => quatNorm(['😀'.repeat(30), 0, 0, 0] as unknown as Quat), new RegExp(`it is the string "${'😀'.repeat(24)}…"\\.$`, 'u'));
    expectRangeError(() => quatNorm(['say "hi"', 0, 0, 0] as unknown as Quat), /it is the string "say \\"hi\\""\.$/);
  });
});
