import { canonicalUnitQuat, quatToMatrix } from './quaternion';
import type { Mat3, Quat, Vec3 } from './types';
import { isRotation, requireMat3, requireVec3, rotationError } from './validate';

/** a · b for row-major 3×3 matrices. Throws RangeError unless both are 9 finite numbers. */
export function matMultiply(a: Mat3, b: Mat3): Mat3 {
  requireMat3(a, 'The first matrix');
  requireMat3(b, 'The second matrix');
  const [a11, a12, a13, a21, a22, a23, a31, a32, a33] = a;
  const [b11, b12, b13, b21, b22, b23, b31, b32, b33] = b;
  return [
    a11 * b11 + a12 * b21 + a13 * b31, a11 * b12 + a12 * b22 + a13 * b32, a11 * b13 + a12 * b23 + a13 * b33,
    a21 * b11 + a22 * b21 + a23 * b31, a21 * b12 + a22 * b22 + a23 * b32, a21 * b13 + a22 * b23 + a23 * b33,
    a31 * b11 + a32 * b21 + a33 * b31, a31 * b12 + a32 * b22 + a33 * b32, a31 * b13 + a32 * b23 + a33 * b33,
  ];
}

/** mᵀ (also the inverse of a rotation). Throws RangeError unless m is 9 finite numbers. */
export function matTranspose(m: Mat3): Mat3 {
  requireMat3(m);
  return [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];
}

/** m · v. Throws RangeError unless m is 9 and v 3 finite numbers. */
export function matVec(m: Mat3, v: Vec3): Vec3 {
  requireMat3(m);
  requireVec3(v, 'The vector');
  const [x, y, z] = v;
  return [m[0] * x + m[1] * y + m[2] * z, m[3] * x + m[4] * y + m[5] * z, m[6] * x + m[7] * y + m[8] * z];
}

/**
 * The unit quaternion of the rotation m, with w ≥ 0 (see quatCanonical for w = 0).
 * Throws RangeError unless m is a rotation (see requireRotation).
 */
export function matrixToQuat(m: Mat3): Quat {
  if (!isRotation(m)) throw rotationError(m);
  // Apart from the check, so that V8 inlines it into the caller (both together are more than it inlines).
  return rotationToQuat(m);
}

/**
 * matrixToQuat for an m that isRotation accepted. Shepperd's method (Shepperd 1978; the seed's rotMat2quat, cases
 * 1–4): the largest of 4w², 4x², 4y², 4z² comes from the diagonal alone, and the other entries give it times each of
 * the other components, so the result keeps its digits near 0 and near π. Shepperd divides by the largest, 4w say:
 * p = (4w², 4wx, 4wy, 4wz) = 4w·q; p/‖p‖ is the same direction with one square root fewer, and unit also for an m that
 * is a rotation only to within the tolerance.
 */
function rotationToQuat(m: Mat3): Quat {
  const r11 = m[0], r12 = m[1], r13 = m[2], r21 = m[3], r22 = m[4], r23 = m[5], r31 = m[6], r32 = m[7], r33 = m[8];
  const trace = r11 + r22 + r33;
  let w: number, x: number, y: number, z: number;
  if (trace >= r11 && trace >= r22 && trace >= r33) {
    w = 1 + trace; // 4w²
    x = r32 - r23;
    y = r13 - r31;
    z = r21 - r12;
  } else if (r11 >= r22 && r11 >= r33) {
    w = r32 - r23;
    x = 1 + r11 - r22 - r33; // 4x²
    y = r12 + r21;
    z = r13 + r31;
  } else if (r22 >= r33) {
    w = r13 - r31;
    x = r12 + r21;
    y = 1 - r11 + r22 - r33; // 4y²
    z = r23 + r32;
  } else {
    w = r21 - r12;
    x = r13 + r31;
    y = r23 + r32;
    z = 1 - r11 - r22 + r33; // 4z²
  }
  if (w === 0) return canonicalUnitQuat(w, x, y, z);
  // The largest component is at least 1 (the four sum to about 4), so the squares neither over- nor underflow.
  // The sign makes w > 0; `+ 0` turns −0 into 0.
  const k = (w < 0 ? -1 : 1) / Math.sqrt(w * w + x * x + y * y + z * z);
  return [w * k, x * k + 0, y * k + 0, z * k + 0];
}

/**
 * The rotation closest to m in the Frobenius norm, for any 9 finite numbers (a reflection gives the nearest proper
 * rotation). Bar-Itzhack 2000: the unit quaternion maximising trace(R(q)ᵀ·m) is the top eigenvector of a symmetric
 * 4×4 matrix K (Horn 1987), found here by Jacobi's method. Degenerate case: when the top eigenvalue is repeated
 * (e.g. m = 0), one of the equally near rotations is returned.
 */
export function nearestRotation(m: Mat3): Mat3 {
  requireMat3(m);
  // The nearest rotation does not change when m is scaled by a positive number; far from 1, scale by the largest
  // entry, or the squares in the eigenvalue iteration over- or underflow (and for tiny m it would not start).
  const largest = Math.max(...m.map(Math.abs));
  const keep = largest === 0 || (largest > 1e-100 && largest < 1e100);
  const [m11, m12, m13, m21, m22, m23, m31, m32, m33] = keep ? m : (m.map((e) => e / largest) as unknown as Mat3);
  // Row-major 4×4, symmetric.
  const k = [
    m11 + m22 + m33, m32 - m23, m13 - m31, m21 - m12,
    m32 - m23, m11 - m22 - m33, m21 + m12, m13 + m31,
    m13 - m31, m21 + m12, -m11 + m22 - m33, m32 + m23,
    m21 - m12, m13 + m31, m32 + m23, -m11 - m22 + m33,
  ];
  const { eigenvalues, eigenvectors } = symmetricEigen4(k);
  let best = 0;
  for (let i = 1; i < 4; i++) if (eigenvalues[i]! > eigenvalues[best]!) best = i;
  const q: Quat = [eigenvectors[best]!, eigenvectors[4 + best]!, eigenvectors[8 + best]!, eigenvectors[12 + best]!];
  return quatToMatrix(q);
}

/**
 * Cyclic Jacobi eigenvalue method for a symmetric 4×4 matrix (row-major).
 * Returns the eigenvalues and the eigenvectors as the columns of a row-major 4×4.
 */
function symmetricEigen4(input: readonly number[]): { eigenvalues: number[]; eigenvectors: number[] } {
  const a = input.slice();
  const v = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
  for (let sweep = 0; sweep < 50; sweep++) {
    let off = 0;
    for (let p = 0; p < 3; p++) for (let q = p + 1; q < 4; q++) off += a[4 * p + q]! ** 2;
    if (off === 0) break;
    for (let p = 0; p < 3; p++) {
      for (let q = p + 1; q < 4; q++) {
        const apq = a[4 * p + q]!;
        if (apq === 0) continue;
        const app = a[5 * p]!;
        const aqq = a[5 * q]!;
        const tau = (aqq - app) / (2 * apq);
        const t = (tau >= 0 ? 1 : -1) / (Math.abs(tau) + Math.sqrt(1 + tau * tau));
        const c = 1 / Math.sqrt(1 + t * t);
        const s = t * c;
        for (let r = 0; r < 4; r++) {
          // A ← Jᵀ A J, columns then rows.
          const arp = a[4 * r + p]!;
          const arq = a[4 * r + q]!;
          a[4 * r + p] = c * arp - s * arq;
          a[4 * r + q] = s * arp + c * arq;
        }
        for (let r = 0; r < 4; r++) {
          const apr = a[4 * p + r]!;
          const aqr = a[4 * q + r]!;
          a[4 * p + r] = c * apr - s * aqr;
          a[4 * q + r] = s * apr + c * aqr;
        }
        for (let r = 0; r < 4; r++) {
          const vrp = v[4 * r + p]!;
          const vrq = v[4 * r + q]!;
          v[4 * r + p] = c * vrp - s * vrq;
          v[4 * r + q] = s * vrp + c * vrq;
        }
      }
    }
    // Stop once what is left off the diagonal is below rounding of the diagonal.
    let diag = 0;
    for (let i = 0; i < 4; i++) diag += a[5 * i]! ** 2;
    if (off <= 1e-34 * diag) break;
  }
  return { eigenvalues: [a[0]!, a[5]!, a[10]!, a[15]!], eigenvectors: v };
}
