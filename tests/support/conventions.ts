/**
 * Hand arithmetic for the conventions of issue 8, written from their definitions and from the tools' own
 * documentation, not from the app: the 24 Euler sequences as products of elementary rotations, MATLAB's angle2dcm,
 * MATLAB's `format short` display, and the distance between two rotations as an angle.
 */

import { hamilton, matTimes, type Mat9, type Quat4 } from './rotation';

/** The 24 sequences, in SciPy's notation (lowercase: about the fixed axes; uppercase: about the turned axes). */
export const SEQUENCES = [
  'xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx',
  'xyx', 'xzx', 'yxy', 'yzy', 'zxz', 'zyz',
  'XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX',
  'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ',
] as const;

export type Sequence = (typeof SEQUENCES)[number];

const AXIS_INDEX = { x: 0, y: 1, z: 2 } as const;

/** The axes of a sequence by index (x = 0), in letter order. */
export function sequenceAxes(sequence: Sequence): [0 | 1 | 2, 0 | 1 | 2, 0 | 1 | 2] {
  return [...sequence.toLowerCase()].map((letter) => AXIS_INDEX[letter as 'x' | 'y' | 'z']) as [0 | 1 | 2, 0 | 1 | 2, 0 | 1 | 2];
}

export const isIntrinsic = (sequence: Sequence): boolean => sequence !== sequence.toLowerCase();
/** Proper Euler: the first axis is also the last (zxz); Tait–Bryan otherwise (xyz). */
export const isProper = (sequence: Sequence): boolean => sequence[0]!.toLowerCase() === sequence[2]!.toLowerCase();

/** The right-handed elementary rotation about axis 0 (x), 1 (y) or 2 (z), angle in radians. */
export function elementary(axis: 0 | 1 | 2, angleRad: number): Mat9 {
  const c = Math.cos(angleRad), s = Math.sin(angleRad);
  if (axis === 0) return [1, 0, 0, 0, c, -s, 0, s, c];
  if (axis === 1) return [c, 0, s, 0, 1, 0, -s, 0, c];
  return [c, -s, 0, s, c, 0, 0, 0, 1];
}

/** (cos(a/2), sin(a/2)·e_axis): the same elementary rotation as a quaternion [w, x, y, z]. */
export function elementaryQuat(axis: 0 | 1 | 2, angleRad: number): Quat4 {
  const q = [Math.cos(angleRad / 2), 0, 0, 0];
  q[1 + axis] = Math.sin(angleRad / 2);
  return q as unknown as Quat4;
}

/**
 * The matrix of Euler angles [α, β, γ] (radians, one per letter, in letter order), by issue 8's definition:
 * extrinsic 'abc' is R = R_c(γ)·R_b(β)·R_a(α) (a first, about the fixed axes);
 * intrinsic 'ABC' is R = R_A(α)·R_B(β)·R_C(γ) (A first, then about the turned axes).
 */
export function sequenceMatrix(angles: readonly [number, number, number], sequence: Sequence): Mat9 {
  const [a, b, c] = sequenceAxes(sequence).map((axis, i) => elementary(axis, angles[i]!)) as [Mat9, Mat9, Mat9];
  return isIntrinsic(sequence) ? matTimes(a, matTimes(b, c)) : matTimes(c, matTimes(b, a));
}

/** The same rotation as sequenceMatrix, as a product of quaternions (p ⊗ q: q first). */
export function sequenceQuat(angles: readonly [number, number, number], sequence: Sequence): Quat4 {
  const [a, b, c] = sequenceAxes(sequence).map((axis, i) => elementaryQuat(axis, angles[i]!)) as [Quat4, Quat4, Quat4];
  return isIntrinsic(sequence) ? hamilton(a, hamilton(b, c)) : hamilton(c, hamilton(b, a));
}

/** R(q) for a unit quaternion [w, x, y, z], row-major: the textbook formula (R·v = q ⊗ (0, v) ⊗ q*). */
export function quatMatrix(q: readonly number[]): Mat9 {
  const n = Math.hypot(q[0]!, q[1]!, q[2]!, q[3]!);
  const [w, x, y, z] = q.map((v) => v / n) as [number, number, number, number];
  return [
    1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
    2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
    2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y),
  ];
}

export function transpose(m: Mat9): Mat9 {
  return [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];
}

/**
 * MATLAB Aerospace Toolbox angle2dcm(r1, r2, r3, seq) (radians), from its documentation: "a series of right-hand
 * intrinsic passive rotations from frame A to frame B", so dcm = T3(r3)·T2(r2)·T1(r1) with the passive elementary
 * matrices Tx(a) = [1 0 0; 0 c s; 0 −s c], Ty(a) = [c 0 −s; 0 1 0; s 0 c], Tz(a) = [c s 0; −s c 0; 0 0 1].
 * The documented example: angle2dcm(0.7854, 0.1, 0) is [0.7036 0.7036 −0.0998; −0.7071 0.7071 0; 0.0706 0.0706 0.9950].
 */
export function angle2dcm(r1: number, r2: number, r3: number, seq = 'ZYX'): Mat9 {
  const passive = (letter: string, a: number): Mat9 => {
    const c = Math.cos(a), s = Math.sin(a);
    if (letter === 'X') return [1, 0, 0, 0, c, s, 0, -s, c];
    if (letter === 'Y') return [c, 0, -s, 0, 1, 0, s, 0, c];
    if (letter === 'Z') return [c, s, 0, -s, c, 0, 0, 0, 1];
    throw new Error(`angle2dcm: no axis ${letter}`);
  };
  return matTimes(passive(seq[2]!, r3), matTimes(passive(seq[1]!, r2), passive(seq[0]!, r1)));
}

/**
 * How MATLAB's `format short` prints a matrix entry of size below 1000 (as a rotation's are): 4 decimals, and an
 * exact zero as "0" (see the angle2dcm example above: "−0.7071    0.7071         0").
 */
export function formatShort(x: number): string {
  return x === 0 ? '0' : x.toFixed(4);
}

/**
 * The angle (radians, in [0, π]) of the rotation that takes the rotation a to b: 2·atan2(‖v‖, |w|) for
 * (w, v) = a* ⊗ b. Any non-zero quaternions; q and −q are the same rotation.
 */
export function rotationAngle(a: readonly number[], b: readonly number[]): number {
  const na = Math.hypot(a[0]!, a[1]!, a[2]!, a[3]!);
  const nb = Math.hypot(b[0]!, b[1]!, b[2]!, b[3]!);
  const conj: Quat4 = [a[0]! / na, -a[1]! / na, -a[2]! / na, -a[3]! / na];
  const [w, x, y, z] = hamilton(conj, [b[0]! / nb, b[1]! / nb, b[2]! / nb, b[3]! / nb]);
  return 2 * Math.atan2(Math.hypot(x, y, z), Math.abs(w));
}

/** Largest |a_i − b_i|. */
export function largestDifference(a: readonly number[], b: readonly number[]): number {
  if (a.length !== b.length) return Infinity;
  return Math.max(0, ...a.map((v, i) => Math.abs(v - b[i]!)));
}
