/**
 * Input checks shared by the core. Each throws a RangeError whose message a student can act on; the UI shows these
 * messages as they are. The fast paths test `typeof … === 'number'` before any arithmetic: JavaScript turns null into
 * 0 and true into 1 in a sum, so a finite sum alone says nothing. For numbers, a finite sum means every one is
 * finite (an infinity or NaN makes the sum infinite or NaN). Messages are built only on failure, and describing a
 * value never converts it (no valueOf or toString of the caller's object runs).
 */

import { ORTHONORMAL_TOLERANCE, type Mat3, type Quat, type Vec3 } from './types';

const AXIS_NAMES = ['x', 'y', 'z'] as const;
const QUAT_NAMES = ['w', 'x', 'y', 'z'] as const;
const MATRIX_NAMES = ['r11', 'r12', 'r13', 'r21', 'r22', 'r23', 'r31', 'r32', 'r33'] as const;

/** At most this many characters of a string are quoted in a message. */
const QUOTED_LENGTH = 24;

/** What `value` is, in words, for "… but it is <describeValue>". */
export function describeValue(value: unknown): string {
  switch (typeof value) {
    case 'number':
      return String(value);
    case 'undefined':
      return 'undefined';
    case 'boolean':
      return `the boolean ${value}`;
    case 'string': {
      // By code points, so an emoji is never cut in half.
      const chars = Array.from(value);
      const shown = chars.length > QUOTED_LENGTH ? `${chars.slice(0, QUOTED_LENGTH).join('')}…` : value;
      return `the string ${JSON.stringify(shown)}`;
    }
    case 'bigint':
      return `the BigInt ${value}n`;
    case 'symbol':
      return 'a symbol';
    case 'function':
      return 'a function';
    default:
      if (value === null) return 'null';
      if (Array.isArray(value)) return 'an array';
      if (ArrayBuffer.isView(value)) return 'a typed array (a plain array is needed)';
      return 'an object';
  }
}

/** Throws unless `value` is a finite number (not null, a boolean or a string). `what` names it, e.g. "The angle". */
export function requireFinite(value: number, what: string): void {
  if (!Number.isFinite(value)) {
    throw new RangeError(`${what} must be a finite number, but it is ${describeValue(value)}.`);
  }
}

/**
 * The slow path of the tuple checks: finds what is wrong and throws saying so. Returns only if nothing is, which
 * happens for finite numbers whose sum overflowed.
 */
export function requireFiniteTuple(values: unknown, names: readonly string[], what: string): void {
  if (!Array.isArray(values)) {
    throw new RangeError(`${what} must have exactly ${names.length} numbers, but it is ${describeValue(values)}.`);
  }
  if (values.length !== names.length) {
    throw new RangeError(`${what} must have exactly ${names.length} numbers, but it has ${values.length}.`);
  }
  for (let i = 0; i < names.length; i++) {
    const v: unknown = values[i];
    if (!Number.isFinite(v)) {
      const it = i in values ? describeValue(v) : 'missing (an empty slot in the array)';
      throw new RangeError(`${what}: ${names[i]} must be a finite number, but it is ${it}.`);
    }
  }
}

/** Throws unless v is an array of 3 finite numbers; `what` names it, e.g. "The axis". */
export function requireVec3(v: Vec3, what: string): void {
  if (Array.isArray(v) && v.length === 3) {
    const x = v[0], y = v[1], z = v[2];
    if (typeof x === 'number' && typeof y === 'number' && typeof z === 'number' && Number.isFinite(x + y + z)) return;
  }
  requireFiniteTuple(v, AXIS_NAMES, what);
}

/** Throws unless q is an array of 4 finite numbers. */
export function requireQuat(q: Quat, what = 'The quaternion'): void {
  if (Array.isArray(q) && q.length === 4) {
    const w = q[0], x = q[1], y = q[2], z = q[3];
    if (
      typeof w === 'number' && typeof x === 'number' && typeof y === 'number' && typeof z === 'number' &&
      Number.isFinite(w + x + y + z)
    ) {
      return;
    }
  }
  requireFiniteTuple(q, QUAT_NAMES, what);
}

/** Throws unless m is an array of 9 finite numbers. */
export function requireMat3(m: Mat3, what = 'The matrix'): void {
  if (Array.isArray(m) && m.length === 9) {
    const a = m[0], b = m[1], c = m[2], d = m[3], e = m[4], f = m[5], g = m[6], h = m[7], i = m[8];
    if (
      typeof a === 'number' && typeof b === 'number' && typeof c === 'number' &&
      typeof d === 'number' && typeof e === 'number' && typeof f === 'number' &&
      typeof g === 'number' && typeof h === 'number' && typeof i === 'number' &&
      Number.isFinite(a + b + c + d + e + f + g + h + i)
    ) {
      return;
    }
  }
  requireFiniteTuple(m, MATRIX_NAMES, what);
}

/**
 * Whether m is a rotation: an array of 9 numbers with entrywise |MᵀM − I| ≤ ORTHONORMAL_TOLERANCE and det > 0.
 * One pass over the entries. No separate finiteness test is needed: every entry is squared into a diagonal entry of
 * MᵀM, which an infinity or NaN makes infinite or NaN, and NaN fails every comparison.
 * (Its bytecode is over the 460 bytes V8 inlines, so callers call it and keep their inlining budget for their own
 * helpers: inlined, it made matrixToEuler 1.4× slower, measured with the bench pairs.)
 */
export function isRotation(m: Mat3): boolean {
  if (!Array.isArray(m) || m.length !== 9) return false;
  const a = m[0], b = m[1], c = m[2], d = m[3], e = m[4], f = m[5], g = m[6], h = m[7], i = m[8];
  const t = ORTHONORMAL_TOLERANCE;
  return (
    typeof a === 'number' && typeof b === 'number' && typeof c === 'number' &&
    typeof d === 'number' && typeof e === 'number' && typeof f === 'number' &&
    typeof g === 'number' && typeof h === 'number' && typeof i === 'number' &&
    // MᵀM: the columns' squared lengths and pairwise dot products; then det.
    Math.abs(a * a + d * d + g * g - 1) <= t &&
    Math.abs(b * b + e * e + h * h - 1) <= t &&
    Math.abs(c * c + f * f + i * i - 1) <= t &&
    Math.abs(a * b + d * e + g * h) <= t &&
    Math.abs(a * c + d * f + g * i) <= t &&
    Math.abs(b * c + e * f + h * i) <= t &&
    a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g) > 0
  );
}

/** Throws unless m is a rotation (see isRotation), saying what is wrong. */
export function requireRotation(m: Mat3): void {
  if (!isRotation(m)) throw rotationError(m);
}

/**
 * The error for an m that isRotation refused: a non-number (thrown from here), or what keeps the 9 numbers from
 * being a rotation. Out of line, so the callers' fast paths stay small.
 */
export function rotationError(m: Mat3): RangeError {
  requireMat3(m);
  const a = m[0], b = m[1], c = m[2], d = m[3], e = m[4], f = m[5], g = m[6], h = m[7], i = m[8];
  const gram = [
    a * a + d * d + g * g, a * b + d * e + g * h, a * c + d * f + g * i,
    b * b + e * e + h * h, b * c + e * f + h * i,
    c * c + f * f + i * i,
  ];
  // Lengths by hypot: the squared length of a column of 1e200s overflows to Infinity.
  const lengths = [Math.hypot(a, d, g), Math.hypot(b, e, h), Math.hypot(c, f, i)];
  return notARotation(gram, lengths, a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g));
}

/** 6 digits, or 12 where 6 would show a length just outside the tolerance as "1.00000" (instead of 1). */
function lengthText(length: number): string {
  const short = length.toPrecision(6);
  return Number(short) === 1 ? length.toPrecision(12) : short;
}

function notARotation(gram: readonly number[], lengths: readonly number[], det: number): RangeError {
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
        ? `column ${r} has length ${lengthText(lengths[r - 1]!)} instead of 1`
        : `columns ${r} and ${c} are not perpendicular (dot product ${value.toPrecision(6)})`;
    return new RangeError(`This matrix is not a rotation: its columns must be perpendicular unit vectors, but ${where}.`);
  }
  return new RangeError(
    `This matrix is not a rotation: its determinant is ${det.toPrecision(6)}, but a rotation has determinant +1 (this one mirrors space).`,
  );
}
