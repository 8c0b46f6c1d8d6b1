import { quatToAxisAngle, unitAxis } from './axisAngle';
import { quatComponentsToMatrix } from './quaternion';
import { norm4 } from './vector';
import { IDENTITY_MAT3, IDENTITY_QUAT, type Mat3, type Quat, type Vec3 } from './types';
import { requireVec3 } from './validate';

/**
 * (cos(θ/2), sin(θ/2)/θ · v) with θ = ‖v‖; sin(θ/2)/θ is computed as it stands, which is exact to rounding for any θ > 0
 * (it tends to 1/2), so no series is needed near 0. The zero vector is the identity. Any length: 10 or 30 rad work
 * (more than one turn).
 */
export function rotationVectorToQuat(v: Vec3): Quat {
  const angle = rotationVectorAngle(v);
  if (angle === 0) return IDENTITY_QUAT;
  const k = Math.sin(angle / 2) / angle;
  return [Math.cos(angle / 2), k * v[0], k * v[1], k * v[2]];
}

/** The seed's V2rotMat: the rotation by ‖v‖ radians about v. The zero vector gives the identity. */
export function rotationVectorToMatrix(v: Vec3): Mat3 {
  const angle = rotationVectorAngle(v);
  if (angle === 0) return IDENTITY_MAT3;
  const k = Math.sin(angle / 2) / angle;
  return quatComponentsToMatrix(Math.cos(angle / 2), k * v[0], k * v[1], k * v[2]);
}

/** ‖v‖, after checking v. Throws RangeError if it is not finite (an angle beyond the largest number). */
function rotationVectorAngle(v: Vec3): number {
  requireVec3(v, 'The rotation vector');
  const angle = norm4(0, v[0], v[1], v[2]);
  if (angle === Infinity) {
    throw new RangeError('The rotation vector is too long: its length, the angle in radians, is beyond the largest number.');
  }
  return angle;
}

/**
 * The seed's Eaa2V: angle · axis/‖axis‖ (the angle is kept as given, not reduced to [0, π]).
 * A zero axis is allowed only with angle 0 (giving the zero vector); otherwise it throws RangeError.
 */
export function axisAngleToRotationVector(axis: Vec3, angle: number): Vec3 {
  const u = unitAxis(axis, angle);
  if (!u) return [0, 0, 0];
  return [angle * u[1], angle * u[2], angle * u[3]];
}

/** The shortest rotation vector of q: length in [0, π]; the identity gives (0, 0, 0). */
export function quatToRotationVector(q: Quat): Vec3 {
  const { axis, angle } = quatToAxisAngle(q);
  return [axis[0] * angle, axis[1] * angle, axis[2] * angle];
}
