import type { Mat3, Quat } from './types';
import { requireQuat } from './validate';
import { norm4, unit4 } from './vector';

// Components are read by index, not destructured: on the V8 of Node 20, destructuring costs more than the arithmetic.

/** ‖q‖. Throws RangeError on a non-finite component. */
export function quatNorm(q: Quat): number {
  requireQuat(q);
  return norm4(q[0], q[1], q[2], q[3]);
}

export function zeroQuatError(): RangeError {
  return new RangeError(
    'The quaternion is zero (all four components are 0): it has no direction, so it describes no rotation. Make at least one component non-zero.',
  );
}

/**
 * q / ‖q‖. Throws RangeError on a non-finite component or on the zero quaternion.
 * A q that is already unit to rounding (|‖q‖ − 1| ≤ 2ε) is returned as it is: normalizing is idempotent, so a unit
 * quaternion written out and read back keeps its exact bits.
 */
export function quatNormalize(q: Quat): Quat {
  requireQuat(q);
  const w = q[0], x = q[1], y = q[2], z = q[3];
  const sumSquares = w * w + x * x + y * y + z * z;
  // |‖q‖ − 1| ≤ 2ε, to first order.
  if (Math.abs(sumSquares - 1) <= 4 * Number.EPSILON) return q;
  if (w === 0 && x === 0 && y === 0 && z === 0) throw zeroQuatError();
  return unit4(w, x, y, z);
}

/** Whether −q is the canonical one of ±q: w < 0, or w = 0 and the first non-zero of x, y, z is negative. */
function isFlipped(w: number, x: number, y: number, z: number): boolean {
  return w !== 0 ? w < 0 : x !== 0 ? x < 0 : y !== 0 ? y < 0 : z < 0;
}

/**
 * The representative of ±q with w > 0; when w = 0 (a half turn), the first non-zero of x, y, z is made positive.
 * Throws RangeError on a non-finite component.
 */
export function quatCanonical(q: Quat): Quat {
  requireQuat(q);
  return canonicalQuat(q);
}

/** quatCanonical for a q already checked to be 4 finite numbers. */
export function canonicalQuat(q: Quat): Quat {
  const w = q[0], x = q[1], y = q[2], z = q[3];
  // `+ 0` turns −0 into 0, so equal rotations print the same.
  return isFlipped(w, x, y, z) ? [-w + 0, -x + 0, -y + 0, -z + 0] : [w + 0, x + 0, y + 0, z + 0];
}

/** (w, x, y, z) / ‖(w, x, y, z)‖ in canonical form. Precondition: finite, not all 0 (not checked). */
export function canonicalUnitQuat(w: number, x: number, y: number, z: number): Quat {
  return unit4(w, x, y, z, isFlipped(w, x, y, z) ? -1 : 1);
}

/** q*, the inverse rotation of a unit q. */
export function quatConjugate(q: Quat): Quat {
  requireQuat(q);
  return [q[0], -q[1], -q[2], -q[3]];
}

/**
 * Hamilton product a ⊗ b: the rotation b followed by a, so quatToMatrix(a ⊗ b) = quatToMatrix(a) · quatToMatrix(b).
 * Seed: q∘p = (q0·p0 − q·p, q0·p + p0·q + q × p). Not normalized.
 */
export function quatMultiply(a: Quat, b: Quat): Quat {
  requireQuat(a, 'The first quaternion');
  requireQuat(b, 'The second quaternion');
  const aw = a[0], ax = a[1], ay = a[2], az = a[3];
  const bw = b[0], bx = b[1], by = b[2], bz = b[3];
  return [
    aw * bw - ax * bx - ay * by - az * bz,
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
  ];
}

/**
 * The rotation matrix of q / ‖q‖ (the seed's quat2RotMat, with 2/‖q‖² in place of 2 so any non-zero q works).
 * Throws RangeError on a non-finite component or on the zero quaternion.
 */
export function quatToMatrix(q: Quat): Mat3 {
  requireQuat(q);
  return quatComponentsToMatrix(q[0], q[1], q[2], q[3]);
}

/** quatToMatrix for components already checked to be finite; throws RangeError if all are 0. */
export function quatComponentsToMatrix(w: number, x: number, y: number, z: number): Mat3 {
  const n2 = w * w + x * x + y * y + z * z;
  // Out of line, so the common path stays small enough for the JIT to inline.
  if (!(n2 > 1e-290 && n2 < 1e290)) return scaledQuatToMatrix(w, x, y, z);
  const s = 2 / n2;
  const xs = x * s, ys = y * s, zs = z * s;
  const xx = x * xs, yy = y * ys, zz = z * zs;
  const xy = x * ys, xz = x * zs, yz = y * zs;
  const wx = w * xs, wy = w * ys, wz = w * zs;
  return [
    1 - (yy + zz), xy - wz, xz + wy,
    xy + wz, 1 - (xx + zz), yz - wx,
    xz - wy, yz + wx, 1 - (xx + yy),
  ];
}

/** quatComponentsToMatrix where ‖q‖² over- or underflows: normalize first (unit4 keeps every digit). */
function scaledQuatToMatrix(w: number, x: number, y: number, z: number): Mat3 {
  if (w === 0 && x === 0 && y === 0 && z === 0) throw zeroQuatError();
  const u = unit4(w, x, y, z);
  return quatComponentsToMatrix(u[0], u[1], u[2], u[3]);
}

/**
 * Angle in [0, π] of the rotation that takes a to b (the geodesic distance), treating q and −q as equal.
 * Uses atan2 of the sine and cosine parts, so tiny and near-π distances keep their digits.
 * a and b need not be unit. Throws RangeError on a non-finite component or a zero quaternion.
 */
export function quatAngleBetween(a: Quat, b: Quat): number {
  requireQuat(a, 'The first quaternion');
  requireQuat(b, 'The second quaternion');
  let aw = a[0], ax = a[1], ay = a[2], az = a[3];
  let bw = b[0], bx = b[1], by = b[2], bz = b[3];
  const a2 = aw * aw + ax * ax + ay * ay + az * az;
  const b2 = bw * bw + bx * bx + by * by + bz * bz;
  if (!(a2 > 1e-140 && a2 < 1e140 && b2 > 1e-140 && b2 < 1e140)) {
    if ((aw === 0 && ax === 0 && ay === 0 && az === 0) || (bw === 0 && bx === 0 && by === 0 && bz === 0)) {
      throw zeroQuatError();
    }
    // Far from unit, the products below would over- or underflow (1e-200 gave 0, 1e160 NaN): make both unit first.
    [aw, ax, ay, az] = unit4(aw, ax, ay, az);
    [bw, bx, by, bz] = unit4(bw, bx, by, bz);
  }
  // a* ⊗ b
  const w = aw * bw + ax * bx + ay * by + az * bz;
  const x = aw * bx - ax * bw - ay * bz + az * by;
  const y = aw * by + ax * bz - ay * bw - az * bx;
  const z = aw * bz - ax * by + ay * bx - az * bw;
  return 2 * Math.atan2(norm4(0, x, y, z), Math.abs(w));
}
