/**
 * Input checks shared by the core. Each throws a RangeError whose message a student can act on;
 * the UI shows these messages as they are. Each has a fast path for valid input (a finite sum of finite numbers
 * means every one is finite); the messages are built only on failure.
 */

import { ORTHONORMAL_TOLERANCE, type Mat3, type Quat, type Vec3 } from './types';

const AXIS_NAMES = ['x', 'y', 'z'] as const;
const QUAT_NAMES = ['w', 'x', 'y', 'z'] as const;
const MATRIX_NAMES = ['r11', 'r12', 'r13', 'r21', 'r22', 'r23', 'r31', 'r32', 'r33'] as const;

function describe(value: unknown): string {
  return typeof value === 'number' ? String(value) : typeof value;
}

/** Throws unless `value` is a finite number. `what` names it in the message, e.g. "The angle". */
export function requireFinite(value: number, what: string): void {
  if (!Number.isFinite(value)) {
    throw new RangeError(`${what} must be a finite number, but it is ${describe(value)}.`);
  }
}

/** The slow path: finds what is wrong and says so; returns if nothing is (finite values whose sum overflowed). */
function requireFiniteTuple(values: readonly number[], names: readonly string[], what: string): void {
  if (!Array.isArray(values) || values.length !== names.length) {
    throw new RangeError(`${what} must have exactly ${names.length} numbers.`);
  }
  for (let i = 0; i < names.length; i++) {
    const v = values[i];
    if (!Number.isFinite(v)) throw new RangeError(`${what}: ${names[i]} must be a finite number, but it is ${describe(v)}.`);
  }
}

export function requireVec3(v: Vec3, what: string): void {
  if (Array.isArray(v) && v.length === 3 && Number.isFinite(v[0] + v[1] + v[2])) return;
  requireFiniteTuple(v, AXIS_NAMES, what);
}

export function requireQuat(q: Quat, what = 'The quaternion'): void {
  if (Array.isArray(q) && q.length === 4 && Number.isFinite(q[0] + q[1] + q[2] + q[3])) return;
  requireFiniteTuple(q, QUAT_NAMES, what);
}

/** Throws unless m is 9 finite numbers. */
export function requireMat3(m: Mat3, what = 'The matrix'): void {
  if (Array.isArray(m) && m.length === 9 && Number.isFinite(m[0] + m[1] + m[2] + m[3] + m[4] + m[5] + m[6] + m[7] + m[8])) {
    return;
  }
  requireFiniteTuple(m, MATRIX_NAMES, what);
}

/**
 * Throws unless m is a rotation: 9 finite numbers, entrywise |MᵀM − I| ≤ ORTHONORMAL_TOLERANCE, det > 0.
 */
export function requireRotation(m: Mat3): void {
  requireMat3(m);
  const a = m[0], b = m[1], c = m[2], d = m[3], e = m[4], f = m[5], g = m[6], h = m[7], i = m[8];
  // MᵀM: the columns' squared lengths and pairwise dot products.
  const g11 = a * a + d * d + g * g, g22 = b * b + e * e + h * h, g33 = c * c + f * f + i * i;
  const g12 = a * b + d * e + g * h, g13 = a * c + d * f + g * i, g23 = b * c + e * f + h * i;
  const det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
  const t = ORTHONORMAL_TOLERANCE;
  // Written so that NaN (from overflow) fails too.
  if (
    Math.abs(g11 - 1) <= t && Math.abs(g22 - 1) <= t && Math.abs(g33 - 1) <= t &&
    Math.abs(g12) <= t && Math.abs(g13) <= t && Math.abs(g23) <= t && det > 0
  ) {
    return;
  }
  throw notARotation([g11, g12, g13, g22, g23, g33], det);
}

/** 6 digits, or 12 where 6 would show a length just outside the tolerance as "1.00000" (instead of 1). */
function lengthText(length: number): string {
  const short = length.toPrecision(6);
  return Number(short) === 1 ? length.toPrecision(12) : short;
}

function notARotation(gram: readonly number[], det: number): RangeError {
  // gram = [g11, g12, g13, g22, g23, g33]: the worst deviation from I, named by the columns involved.
  const entries = [[1, 1], [1, 2], [1, 3], [2, 2], [2, 3], [3, 3]] as const;
  let worst = 0;
  let worstDeviation = -1;
  entries.forEach(([r, c], k) => {
    const deviation = Math.abs(gram[k]! - (r === c ? 1 : 0));
    if (!(deviation <= worstDeviation)) {
      worst = k;
      worstDeviation = deviation;
    }
  });
  if (worstDeviation > ORTHONORMAL_TOLERANCE || Number.isNaN(worstDeviation)) {
    const [r, c] = entries[worst]!;
    const value = gram[worst]!;
    const where =
      r === c
        ? `column ${r} has length ${lengthText(Math.sqrt(value))} instead of 1`
        : `columns ${r} and ${c} are not perpendicular (dot product ${value.toPrecision(6)})`;
    return new RangeError(`This matrix is not a rotation: its columns must be perpendicular unit vectors, but ${where}.`);
  }
  return new RangeError(
    `This matrix is not a rotation: its determinant is ${det.toPrecision(6)}, but a rotation has determinant +1 (this one mirrors space).`,
  );
}
