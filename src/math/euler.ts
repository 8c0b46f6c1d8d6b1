import { quatToMatrix } from './quaternion';
import { GIMBAL_LOCK_COS, type Euler, type EulerSolutions, type Mat3, type Quat } from './types';
import { requireFinite, requireRotation } from './validate';

function requireEuler(e: Euler): void {
  requireFinite(e.phi, 'The angle φ (phi, about x)');
  requireFinite(e.theta, 'The angle θ (theta, about y)');
  requireFinite(e.psi, 'The angle ψ (psi, about z)');
}

/** The seed's eAngles2rotM: R = Rz(psi) · Ry(theta) · Rx(phi), radians, any finite angles. */
export function eulerToMatrix(e: Euler): Mat3 {
  requireEuler(e);
  const cx = Math.cos(e.phi), sx = Math.sin(e.phi);
  const cy = Math.cos(e.theta), sy = Math.sin(e.theta);
  const cz = Math.cos(e.psi), sz = Math.sin(e.psi);
  return [
    cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx,
    sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx,
    -sy, cy * sx, cy * cx,
  ];
}

/** qz(psi) ⊗ qy(theta) ⊗ qx(phi), from half angles: the same rotation as eulerToMatrix, not canonicalised. */
export function eulerToQuat(e: Euler): Quat {
  requireEuler(e);
  const cx = Math.cos(e.phi / 2), sx = Math.sin(e.phi / 2);
  const cy = Math.cos(e.theta / 2), sy = Math.sin(e.theta / 2);
  const cz = Math.cos(e.psi / 2), sz = Math.sin(e.psi / 2);
  return [
    cz * cy * cx + sz * sy * sx,
    cz * cy * sx - sz * sy * cx,
    cz * sy * cx + sz * cy * sx,
    sz * cy * cx - cz * sy * sx,
  ];
}

/** Wraps an angle in (−3π, 3π) into (−π, π]. */
function wrapAngle(a: number): number {
  if (a > Math.PI) return a - 2 * Math.PI;
  if (a <= -Math.PI) return a + 2 * Math.PI;
  return a;
}

/** Below this, r32 and r33 are rounding noise: cos(theta) is 0 to working precision. */
const COS_THETA_NOISE = 4 * Number.EPSILON;

/**
 * Euler angles of a rotation matrix, both solutions (the seed's rotM2eAngles, with its second solution and flag).
 * Precondition: m is a rotation (checked, RangeError otherwise); no precondition on the precision of m.
 *
 * theta = atan2(−r31, cos theta) with cos theta = ‖(r32, r33)‖ ≥ 0, never asin(−r31), which loses half the digits
 * near ±90°; phi = atan2(r32, r33). Then psi comes from R·Rx(phi)ᵀ = Rz(psi)·Ry(theta), whose middle column is
 * (−sin psi, cos psi, 0): entries of size 1, so even near gimbal lock, where phi is poorly determined, psi is chosen to
 * match it and the angles reproduce m to rounding. At gimbal lock (cos theta at rounding level), phi = 0 and psi
 * carries phi ∓ psi.
 */
export function matrixToEuler(m: Mat3): EulerSolutions {
  requireRotation(m);
  return matrixToEulerUnchecked(m);
}

function matrixToEulerUnchecked(m: Mat3): EulerSolutions {
  const r12 = m[1], r13 = m[2], r22 = m[4], r23 = m[5], r31 = m[6], r32 = m[7], r33 = m[8];
  const cosTheta = Math.sqrt(r32 * r32 + r33 * r33);
  let phi = 0, sinPhi = 0, cosPhi = 1;
  if (cosTheta > COS_THETA_NOISE) {
    phi = wrapAngle(Math.atan2(r32, r33));
    sinPhi = r32 / cosTheta;
    cosPhi = r33 / cosTheta;
  }
  const theta = Math.atan2(-r31, cosTheta);
  const psi = wrapAngle(Math.atan2(sinPhi * r13 - cosPhi * r12, cosPhi * r22 - sinPhi * r23));
  const first: Euler = { phi, theta, psi };
  // Rz(psi + π)·Ry(π − theta)·Rx(phi + π) is the same rotation.
  const second: Euler = { phi: wrapAngle(phi + Math.PI), theta: wrapAngle(Math.PI - theta), psi: wrapAngle(psi + Math.PI) };
  return { solutions: [first, second], gimbalLock: cosTheta <= GIMBAL_LOCK_COS };
}

/** Euler angles of a non-zero quaternion (see matrixToEuler). Throws RangeError on a zero or non-finite q. */
export function quatToEuler(q: Quat): EulerSolutions {
  return matrixToEulerUnchecked(quatToMatrix(q));
}
