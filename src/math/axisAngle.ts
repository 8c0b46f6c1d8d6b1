import { matrixToQuat } from './matrix';
import { norm4, quatCanonical, quatComponentsToMatrix, zeroQuatError } from './quaternion';
import { IDENTITY_MAT3, IDENTITY_QUAT, type AxisAngle, type Mat3, type Quat, type Vec3 } from './types';
import { requireFinite, requireQuat, requireVec3 } from './validate';

/** The axis used where every axis is right: the identity (angle 0). */
export const DEFAULT_AXIS: Vec3 = [1, 0, 0];

/**
 * ‖axis‖, after checking that axis and angle are finite. Throws RangeError for a zero axis with a non-zero angle;
 * returns 0 only for the zero axis with angle 0, which every caller treats as the identity.
 */
export function axisLength(axis: Vec3, angle: number): number {
  requireVec3(axis, 'The axis');
  requireFinite(angle, 'The angle');
  const n = norm4(0, axis[0], axis[1], axis[2]);
  if (n === 0 && angle !== 0) {
    throw new RangeError(
      'The axis is (0, 0, 0), which has no direction, so a non-zero angle about it means nothing. Enter a non-zero axis, or angle 0.',
    );
  }
  return n;
}

/**
 * (cos(angle/2), sin(angle/2)·u), u = axis/‖axis‖. Any finite angle; the axis need not be unit.
 * Angle 0 with a zero axis is the identity; a zero axis with a non-zero angle throws RangeError.
 */
export function axisAngleToQuat(axis: Vec3, angle: number): Quat {
  const n = axisLength(axis, angle);
  if (n === 0) return IDENTITY_QUAT;
  const k = Math.sin(angle / 2) / n;
  return [Math.cos(angle / 2), k * axis[0], k * axis[1], k * axis[2]];
}

/**
 * Rodrigues' rotation matrix (the seed's Eaa2rotMat), computed through the half-angle quaternion, which avoids
 * 1 − cos(angle) losing digits at small angles. The axis is normalized; see axisAngleToQuat for the zero axis.
 */
export function axisAngleToMatrix(axis: Vec3, angle: number): Mat3 {
  const n = axisLength(axis, angle);
  if (n === 0) return IDENTITY_MAT3;
  const k = Math.sin(angle / 2) / n;
  return quatComponentsToMatrix(Math.cos(angle / 2), k * axis[0], k * axis[1], k * axis[2]);
}

/**
 * Angle in [0, π] and unit axis of q (any non-zero, finite q). angle = 2·atan2(‖(x, y, z)‖, |w|), which keeps its
 * digits near 0 and π, unlike 2·acos(w). Degenerate cases: the identity gives angle 0 with DEFAULT_AXIS; a half turn
 * (angle π) has two opposite axes, and the one of quatCanonical is returned.
 */
export function quatToAxisAngle(q: Quat): AxisAngle {
  requireQuat(q);
  const [w, x, y, z] = quatCanonical(q);
  if (w === 0 && x === 0 && y === 0 && z === 0) throw zeroQuatError();
  return canonicalQuatToAxisAngle(w, x, y, z);
}

/** quatToAxisAngle for a finite, non-zero, canonical (w ≥ 0) quaternion, not checked. */
function canonicalQuatToAxisAngle(w: number, x: number, y: number, z: number): AxisAngle {
  const sinPart = norm4(0, x, y, z);
  if (sinPart === 0) return { axis: DEFAULT_AXIS, angle: 0 };
  return { axis: [x / sinPart, y / sinPart, z / sinPart], angle: 2 * Math.atan2(sinPart, w) };
}

/**
 * The seed's rotMat2Eaa: angle in [0, π] and unit axis of the rotation m; near π the axis comes from the symmetric
 * part of m (through Shepperd's method), not the vanishing skew part. Throws RangeError unless m is a rotation.
 */
export function matrixToAxisAngle(m: Mat3): AxisAngle {
  const q = matrixToQuat(m);
  return canonicalQuatToAxisAngle(q[0], q[1], q[2], q[3]);
}
