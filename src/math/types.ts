/**
 * The conventions of the whole math core, stated once.
 *
 * - All numbers are float64; all angles are in radians (degrees exist only in the UI).
 * - Vectors are column vectors; a rotation R turns a vector v into R·v (active rotation).
 * - `Quat` is scalar first, `[w, x, y, z]` = w + x·i + y·j + z·k (the seed's q0 first).
 *   q and −q are the same rotation; where one is chosen, w ≥ 0.
 *   R(q) = the seed's quat2RotMat, so that R(q)·v = q ⊗ (0, v) ⊗ q*  for unit q.
 * - `Mat3` is row-major: `[r11, r12, r13, r21, r22, r23, r31, r32, r33]`, rij = row i, column j.
 *   (gl-matrix and WebGL are column-major: the transpose.)
 * - Euler angles: R = Rz(psi) · Ry(theta) · Rx(phi): turn by phi about x, then by theta about y,
 *   then by psi about z, all about the fixed world axes (the seed's eAngles2rotM).
 * - Axis-angle: R = I + sin(angle)·[u]× + (1 − cos(angle))·[u]×², u = axis/‖axis‖ (Rodrigues).
 * - Rotation vector: v = angle · u, so ‖v‖ is the angle in radians.
 */

export type Vec3 = readonly [x: number, y: number, z: number];

export type Quat = readonly [w: number, x: number, y: number, z: number];

export type Mat3 = readonly [
  r11: number, r12: number, r13: number,
  r21: number, r22: number, r23: number,
  r31: number, r32: number, r33: number,
];

/** R = Rz(psi) · Ry(theta) · Rx(phi), radians. */
export interface Euler {
  readonly phi: number;
  readonly theta: number;
  readonly psi: number;
}

/** Rotation by `angle` radians about the unit vector `axis`, right-handed. */
export interface AxisAngle {
  readonly axis: Vec3;
  readonly angle: number;
}

export interface EulerSolutions {
  /** solutions[0].theta ∈ [−π/2, π/2]; solutions[1] is the other branch (π − theta). All angles ∈ (−π, π]. */
  readonly solutions: readonly [Euler, Euler];
  /** |cos theta| ≤ GIMBAL_LOCK_COS: only phi − psi (theta = +90°) or phi + psi (theta = −90°) is determined. */
  readonly gimbalLock: boolean;
}

/** |cos theta| at or below which matrixToEuler reports gimbal lock (theta within ~1e-9 rad of ±90°). */
export const GIMBAL_LOCK_COS = 1e-9;

/** Largest entrywise |MᵀM − I| a matrix may have and still be accepted as a rotation. */
export const ORTHONORMAL_TOLERANCE = 1e-6;

export const IDENTITY_QUAT: Quat = [1, 0, 0, 0];

export const IDENTITY_MAT3: Mat3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];

/**
 * An Euler-angle sequence in SciPy's notation: three axis letters, the angles given one per letter in their order.
 * Lowercase is extrinsic (about the fixed axes): 'abc' with [α, β, γ] is R = R_c(γ)·R_b(β)·R_a(α).
 * Uppercase is intrinsic (about the body's turned axes): 'ABC' with [α, β, γ] is R = R_A(α)·R_B(β)·R_C(γ).
 * Tait–Bryan sequences use three different axes; proper Euler sequences repeat the first axis last.
 * The seed's convention is 'xyz' with [φ, θ, ψ]; 'ZYX' with [ψ, θ, φ] is the same rotation.
 */
export type EulerSequence =
  | 'xyz' | 'xzy' | 'yxz' | 'yzx' | 'zxy' | 'zyx'
  | 'xyx' | 'xzx' | 'yxy' | 'yzy' | 'zxz' | 'zyz'
  | 'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX'
  | 'XYX' | 'XZX' | 'YXY' | 'YZY' | 'ZXZ' | 'ZYZ';
