/**
 * Input checks shared by the core. Each throws a RangeError whose message a student can act on;
 * the UI shows these messages as they are.
 */

import { ORTHONORMAL_TOLERANCE, type Mat3, type Quat, type Vec3 } from './types';

const AXIS_NAMES = ['x', 'y', 'z'] as const;
const QUAT_NAMES = ['w', 'x', 'y', 'z'] as const;

function describe(value: unknown): string {
  return typeof value === 'number' ? String(value) : typeof value;
}

/** Throws unless `value` is a finite number. `what` names it in the message, e.g. "The angle". */
export function requireFinite(value: number, what: string): void {
  if (!Number.isFinite(value)) {
    throw new RangeError(`${what} must be a finite number, but it is ${describe(value)}.`);
  }
}

function requireFiniteTuple(values: readonly number[], length: number, names: readonly string[], what: string): void {
  if (!Array.isArray(values) || values.length !== length) {
    throw new RangeError(`${what} must have exactly ${length} numbers.`);
  }
  for (let i = 0; i < length; i++) {
    const v = values[i];
    if (!Number.isFinite(v)) throw new RangeError(`${what}: ${names[i]} must be a finite number, but it is ${describe(v)}.`);
  }
}

export function requireVec3(v: Vec3, what: string): void {
  requireFiniteTuple(v, 3, AXIS_NAMES, what);
}

export function requireQuat(q: Quat, what = 'The quaternion'): void {
  requireFiniteTuple(q, 4, QUAT_NAMES, what);
}

const MATRIX_NAMES = ['r11', 'r12', 'r13', 'r21', 'r22', 'r23', 'r31', 'r32', 'r33'] as const;

/** Throws unless m is 9 finite numbers. */
export function requireMat3(m: Mat3, what = 'The matrix'): void {
  requireFiniteTuple(m, 9, MATRIX_NAMES, what);
}

/**
 * Throws unless m is a rotation: 9 finite numbers, entrywise |MᵀM − I| ≤ ORTHONORMAL_TOLERANCE, det > 0.
 */
export function requireRotation(m: Mat3): void {
  requireMat3(m);
  const [a, b, c, d, e, f, g, h, i] = m;
  // Columns of m and their pairwise dot products: MᵀM.
  const gram = [
    [a * a + d * d + g * g, a * b + d * e + g * h, a * c + d * f + g * i],
    [0, b * b + e * e + h * h, b * c + e * f + h * i],
    [0, 0, c * c + f * f + i * i],
  ] as const;
  let worst = 0;
  let worstRow = 0;
  let worstCol = 0;
  for (let r = 0; r < 3; r++) {
    for (let col = r; col < 3; col++) {
      const deviation = Math.abs(gram[r]![col]! - (r === col ? 1 : 0));
      if (!(deviation <= worst)) {
        worst = deviation;
        worstRow = r;
        worstCol = col;
      }
    }
  }
  if (worst > ORTHONORMAL_TOLERANCE) {
    const where =
      worstRow === worstCol
        ? `column ${worstRow + 1} has length ${Math.sqrt(gram[worstRow]![worstCol]!).toPrecision(6)} instead of 1`
        : `columns ${worstRow + 1} and ${worstCol + 1} are not perpendicular (dot product ${gram[worstRow]![worstCol]!.toPrecision(6)})`;
    throw new RangeError(
      `This matrix is not a rotation: its columns must be perpendicular unit vectors, but ${where}.`,
    );
  }
  const det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
  if (det <= 0) {
    throw new RangeError(
      `This matrix is not a rotation: its determinant is ${det.toPrecision(6)}, but a rotation has determinant +1 (this one mirrors space).`,
    );
  }
}
