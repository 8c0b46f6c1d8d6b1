import { matrixToQuat } from './matrix';
import { canonicalQuat, quatComponentsToMatrix, zeroQuatError } from './quaternion';
import { norm4, unit4 } from './vector';
import { IDENTITY_MAT3, IDENTITY_QUAT, type AxisAngle, type Mat3, type Quat, type Vec3 } from './types';
import { requireFinite, requireQuat, requireVec3 } from './validate';

/** The axis used where every axis is right: the identity (angle 0). */
export const DEFAULT_AXIS: Vec3 = [1, 0, 0];

/**
 * The unit axis, as [0, ux, uy, uz], after checking that axis and angle are finite. Returns undefined for the zero
 * axis with angle 0 (every caller treats it as the identity); throws RangeError for a zero axis with another angle.
 */
export function unitAxis(axis: Vec3, angle: number): readonly [0, number, number, number] | undefined {
  requireVec3(axis, 'The axis');
  requireFinite(angle, 'The angle');
  const x = axis[0], y = axis[1], z = axis[2];
  if (x === 0 && y === 0 && z === 0) {
    if (angle === 0) return undefined;
    throw new RangeError(
      'The axis is (0, 0, 0), which has no direction, so a non-zero angle about it means nothing. Enter a non-zero axis, or angle 0.',
    );
  }
  return unit4(0, x, y, z) as [0, number, number, number];
}

/**
 * (cos(angle/2), sin(angle/2)·u), u = axis/‖axis‖. Any finite angle; the axis need not be unit.
 * Angle 0 with a zero axis is the identity; a zero axis with a non-zero angle throws RangeError.
 */
export function axisAngleToQuat(axis: Vec3, angle: number): Quat {
  const u = unitAxis(axis, angle);
  if (!u) return IDENTITY_QUAT;
  const s = Math.sin(angle / 2);
  return [Math.cos(angle / 2), s * u[1], s * u[2], s * u[3]];
}

/**
 * Rodrigues' rotation matrix (the seed's Eaa2rotMat), computed through the half-angle quaternion, which avoids
 * 1 − cos(angle) losing digits at small angles. The axis is normalized; see axisAngleToQuat for the zero axis.
 */
export function axisAngleToMatrix(axis: Vec3, angle: number): Mat3 {
  if (Array.isArray(axis) && axis.length === 3 && typeof angle === 'number') {
    const x = axis[0], y = axis[1], z = axis[2];
    if (typeof x === 'number' && typeof y === 'number' && typeof z === 'number') {
      const n2 = x * x + y * y + z * z;
      // In this range the axis is finite, not zero, and its squares neither over- nor underflowed.
      if (n2 > 1e-290 && n2 < 1e290 && Number.isFinite(angle)) {
        // (‖axis‖·cos(angle/2), sin(angle/2)·axis) is ‖axis‖ times the unit quaternion, and quatComponentsToMatrix
        // divides by its squared norm: the axis needs no division of its own.
        const s = Math.sin(angle / 2);
        return quatComponentsToMatrix(Math.sqrt(n2) * Math.cos(angle / 2), s * x, s * y, s * z);
      }
    }
  }
  // What is wrong (a non-number, a zero axis with an angle), or an axis too long or short to square.
  const u = unitAxis(axis, angle);
  if (!u) return IDENTITY_MAT3;
  const s = Math.sin(angle / 2);
  return quatComponentsToMatrix(Math.cos(angle / 2), s * u[1], s * u[2], s * u[3]);
}

/**
 * Angle in [0, π] and unit axis of q (any non-zero, finite q). angle = 2·atan2(‖(x, y, z)‖, |w|), which keeps its
 * digits near 0 and π, unlike 2·acos(w). Degenerate cases: the identity gives angle 0 with DEFAULT_AXIS; a half turn
 * (angle π) has two opposite axes, and the one of quatCanonical is returned.
 */
export function quatToAxisAngle(q: Quat): AxisAngle {
  requireQuat(q);
  const [w, x, y, z] = canonicalQuat(q);
  if (w === 0 && x === 0 && y === 0 && z === 0) throw zeroQuatError();
  return canonicalQuatToAxisAngle(w, x, y, z);
}

/** quatToAxisAngle for a finite, non-zero, canonical (w ≥ 0) quaternion, not checked. */
function canonicalQuatToAxisAngle(w: number, x: number, y: number, z: number): AxisAngle {
  if (x === 0 && y === 0 && z === 0) return { axis: DEFAULT_AXIS, angle: 0 };
  const u = unit4(0, x, y, z);
  return { axis: [u[1], u[2], u[3]], angle: 2 * Math.atan2(norm4(0, x, y, z), w) };
}

/**
 * The seed's rotMat2Eaa: angle in [0, π] and unit axis of the rotation m; near π the axis comes from the symmetric
 * part of m (through Shepperd's method), not the vanishing skew part. Throws RangeError unless m is a rotation.
 */
export function matrixToAxisAngle(m: Mat3): AxisAngle {
  const q = matrixToQuat(m);
  return canonicalQuatToAxisAngle(q[0], q[1], q[2], q[3]);
}
