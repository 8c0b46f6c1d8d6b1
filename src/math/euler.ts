/**
 * Euler angles in all 24 sequences, by one algorithm parametrized by axes, parity and frame (Shoemake, "Euler angle
 * conversion", Graphics Gems IV, 1994), and the seed's functions as its 'xyz' case.
 *
 * Conventions: radians, one angle per letter, in letter order; R_x, R_y, R_z turn vectors right-handedly (./types.ts).
 *   extrinsic 'abc' [α, β, γ]:  R = R_c(γ)·R_b(β)·R_a(α)   (about the fixed axes, a first)
 *   intrinsic 'ABC' [α, β, γ]:  R = R_A(α)·R_B(β)·R_C(γ)   (about the turned axes, A first)
 * This is SciPy's Rotation.from_euler. The seed's R = Rz(ψ)·Ry(θ)·Rx(φ) is 'xyz' [φ, θ, ψ]; 'ZYX' [ψ, θ, φ] is the same.
 *
 * The identities the algorithm rests on. Let i, j be the axes of the first two letters, k the remaining axis, and
 * P = [e_i e_j e_k] (a permutation matrix; det P = +1 for the cyclic orders xyz, yzx, zxy, else −1).
 * 1. Axes and parity: conjugation by P turns R_x(α) into R_i(det P·α), so with ε = det P
 *      Tait–Bryan 'ijk':  R_k(γ)·R_j(β)·R_i(α) = P·Rz(εγ)·Ry(εβ)·Rx(εα)·Pᵀ
 *      proper 'iji':      R_i(γ)·R_j(β)·R_i(α) = P·Rx(εγ)·Ry(εβ)·Rx(εα)·Pᵀ
 *    Every sequence is one of two base sequences, 'xyz' and 'xyx', on the permuted matrix M = Pᵀ·R·P.
 * 2. Frame: intrinsic 'ABC' [α, β, γ] is extrinsic 'cba' [γ, β, α] (the letters reversed), and equally, transposed,
 *    Rᵀ = R_C(−γ)·R_B(−β)·R_A(−α) is extrinsic 'abc' [−α, −β, −γ]. The code uses the transposed form, which keeps the
 *    first angle first: intrinsic reads Rᵀ (M = Pᵀ·Rᵀ·P) and flips ε. (Shoemake swaps the first and third angles.)
 * So with ε = det P · (−1 if intrinsic), M_rs = R[at[3r + s]] (EulerParameters in ./eulerSequence.ts) is
 *      M = Rz(εγ)·Ry(εβ)·Rx(εα)  (Tait–Bryan)    or    M = Rx(εγ)·Ry(εβ)·Rx(εα)  (proper),
 * and the quaternion of R has the base quaternion's vector part times ε, at the same permuted places.
 */

import { quatToMatrix } from './quaternion';
import { eulerParameters, type EulerParameters } from './eulerSequence';
import { GIMBAL_LOCK_COS, type Euler, type EulerSequence, type EulerSolutions, type Mat3, type Quat, type Vec3 } from './types';
import { describeValue, requireFinite, requireRotation } from './validate';

/** Both solutions of matrixToEulerSequence, angles in letter order. */
export interface EulerSequenceSolutions {
  /**
   * solutions[0]: the middle angle in [−π/2, π/2] (Tait–Bryan) or [0, π] (proper); the others in (−π, π].
   * solutions[1]: the other branch, [α + π, π − β, γ + π] (Tait–Bryan) or [α + π, −β, γ + π] (proper), wrapped
   * into (−π, π].
   */
  readonly solutions: readonly [Vec3, Vec3];
  /**
   * |cos β| ≤ GIMBAL_LOCK_COS (Tait–Bryan) or |sin β| ≤ GIMBAL_LOCK_COS (proper): the first and third axes (nearly)
   * coincide, and only a combination of the first and third angles is determined (see gimbalLockCombination).
   */
  readonly gimbalLock: boolean;
}

/** At gimbal lock, the determined combination α + sign·γ of the first and third angles, wrapped into (−π, π]. */
export interface GimbalLockCombination {
  readonly sign: 1 | -1;
  readonly value: number;
}

const PI = Math.PI;
const TWO_PI = 2 * Math.PI;

/**
 * Below this, cos β (Tait–Bryan) or sin β (proper) is rounding noise: the entries that carry the first angle are
 * noise too, so it is set to 0 (the third angle then carries the combination).
 */
const LOCK_NOISE = 4 * Number.EPSILON;

const ORDINALS = ['1st', '2nd', '3rd'] as const;

function requireAngles(angles: Vec3, p: EulerParameters): void {
  if (Array.isArray(angles) && angles.length === 3) {
    const a = angles[0], b = angles[1], c = angles[2];
    if (typeof a === 'number' && typeof b === 'number' && typeof c === 'number' && Number.isFinite(a + b + c)) return;
  }
  checkAnglesSlowly(angles, p);
}

/** requireAngles' slow path, out of line so the fast path stays small enough to inline: throws saying what is wrong,
 * or returns for finite angles whose sum overflowed. */
function checkAnglesSlowly(angles: Vec3, p: EulerParameters): void {
  if (!Array.isArray(angles) || angles.length !== 3) {
    const it = Array.isArray(angles) ? `${angles.length} numbers` : ArrayBuffer.isView(angles) ? 'a typed array' : typeof angles;
    throw new RangeError(`The angles of '${p.sequence}' must be an array of 3 numbers, one per letter, but they are ${it}.`);
  }
  for (let n = 0; n < 3; n++) {
    requireFinite(angles[n]!, `The ${ORDINALS[n]} angle of '${p.sequence}' (about ${p.sequence[n]!.toLowerCase()})`);
  }
}

/** Wraps an angle in (−3π, 3π) into (−π, π]. */
function wrapAngle(a: number): number {
  if (a > PI) return a - TWO_PI;
  if (a <= -PI) return a + TWO_PI;
  return a;
}

// ---------------------------------------------------------------------------------------------------------------------
// The two base sequences, 'xyz' (Tait–Bryan) and 'xyx' (proper), for angles α' = εα, β' = εβ, γ' = εγ. They take
// cosines and sines (sin α' = ε·sin α) or matrix entries, and return in the base frame. Each is small enough for the
// JIT to inline; the seed's functions call the 'xyz' base directly (its permutation is the identity and ε = 1).

/** M = Rz(γ')·Ry(β')·Rx(α'): the seed's eAngles2rotM, term for term. */
function taitBryanMatrix(ca: number, sa: number, cb: number, sb: number, cc: number, sc: number): Mat3 {
  return [
    cc * cb, cc * sb * sa - sc * ca, cc * sb * ca + sc * sa,
    sc * cb, sc * sb * sa + cc * ca, sc * sb * ca - cc * sa,
    -sb, cb * sa, cb * ca,
  ];
}

/** M = Rx(γ')·Ry(β')·Rx(α'). */
function properMatrix(ca: number, sa: number, cb: number, sb: number, cc: number, sc: number): Mat3 {
  return [
    cb, sb * sa, sb * ca,
    sc * sb, cc * ca - sc * cb * sa, -cc * sa - sc * cb * ca,
    -cc * sb, sc * ca + cc * cb * sa, cc * cb * ca - sc * sa,
  ];
}

/** qz(γ') ⊗ qy(β') ⊗ qx(α') from the half angles' cosines and sines (the seed's eulerToQuat). */
function taitBryanQuat(ca: number, sa: number, cb: number, sb: number, cc: number, sc: number): Quat {
  return [
    cc * cb * ca + sc * sb * sa,
    cc * cb * sa - sc * sb * ca,
    cc * sb * ca + sc * cb * sa,
    sc * cb * ca - cc * sb * sa,
  ];
}

/** qx(γ') ⊗ qy(β') ⊗ qx(α'). */
function properQuat(ca: number, sa: number, cb: number, sb: number, cc: number, sc: number): Quat {
  return [
    cc * cb * ca - sc * cb * sa,
    cc * cb * sa + sc * cb * ca,
    cc * sb * ca + sc * sb * sa,
    sc * sb * ca - cc * sb * sa,
  ];
}

/**
 * Both solutions of a base sequence, [a, b, c] and [a1, b1, c1], and the lock flag. Flat, because the JIT removes an
 * intermediate flat object when it inlines, but not nested arrays.
 */
interface BaseSolutions {
  readonly a: number;
  readonly b: number;
  readonly c: number;
  readonly a1: number;
  readonly b1: number;
  readonly c1: number;
  readonly lock: boolean;
}

/**
 * [α, β, γ] of M = Rz(εγ)·Ry(εβ)·Rx(εα), both solutions, from its entries m_rs: cos β = ‖(m32, m33)‖ ≥ 0,
 * β = atan2(−ε·m31, cos β), α = atan2(ε·m32, m33); never asin(−m31), which loses half the digits near ±90°.
 * Then γ from M·Rx(εα)ᵀ = Rz(εγ)·Ry(εβ), whose middle column is (−sin εγ, cos εγ, 0): entries of size 1, so even near
 * gimbal lock, where α is poorly determined, γ is chosen to match it and the angles reproduce M to rounding.
 */
function taitBryanAngles(
  m12: number, m13: number, m22: number, m23: number, m31: number, m32: number, m33: number, e: 1 | -1,
): BaseSolutions {
  const cosB = Math.sqrt(m32 * m32 + m33 * m33);
  let a = 0, sinA = 0, cosA = 1;
  if (cosB > LOCK_NOISE) {
    a = wrapAngle(Math.atan2(e * m32, m33));
    sinA = e * m32 / cosB;
    cosA = m33 / cosB;
  }
  const b = Math.atan2(-e * m31, cosB);
  const c = wrapAngle(Math.atan2(sinA * m13 - e * cosA * m12, cosA * m22 - e * sinA * m23));
  // Rz(γ + π)·Ry(π − β)·Rx(α + π) is the same rotation.
  return { a, b, c, a1: wrapAngle(a + PI), b1: wrapAngle(PI - b), c1: wrapAngle(c + PI), lock: cosB <= GIMBAL_LOCK_COS };
}

/**
 * [α, β, γ] of M = Rx(εγ)·Ry(εβ)·Rx(εα), both solutions: sin β = ‖(m12, m13)‖ ≥ 0, β = atan2(sin β, m11),
 * α = atan2(m12, ε·m13), never acos(m11); then γ from M·Rx(εα)ᵀ = Rx(εγ)·Ry(εβ), middle column (0, cos εγ, sin εγ).
 */
function properAngles(
  m11: number, m12: number, m13: number, m22: number, m23: number, m32: number, m33: number, e: 1 | -1,
): BaseSolutions {
  const sinB = Math.sqrt(m12 * m12 + m13 * m13);
  let a = 0, sinA = 0, cosA = 1;
  if (sinB > LOCK_NOISE) {
    a = wrapAngle(Math.atan2(m12, e * m13));
    sinA = m12 / sinB;
    cosA = e * m13 / sinB;
  }
  const b = Math.atan2(sinB, m11);
  const c = wrapAngle(Math.atan2(e * cosA * m32 - sinA * m33, cosA * m22 - e * sinA * m23));
  // Rx(γ + π)·Ry(−β)·Rx(α + π) is the same rotation; 0 − β keeps +0 for β = 0 (and −π wraps to π).
  return { a, b, c, a1: wrapAngle(a + PI), b1: wrapAngle(0 - b), c1: wrapAngle(c + PI), lock: sinB <= GIMBAL_LOCK_COS };
}

// ---------------------------------------------------------------------------------------------------------------------
// Axes, parity and frame: any sequence as a base sequence, through its EulerParameters (M_rs = R[at[3r + s]]).

/** R from the base matrix M: R[n] = M[from[n]]. (Gathering into a literal is faster than scattering into zeros.) */
function placeMatrix(m: Mat3, from: readonly number[]): Mat3 {
  return [
    m[from[0]!]!, m[from[1]!]!, m[from[2]!]!,
    m[from[3]!]!, m[from[4]!]!, m[from[5]!]!,
    m[from[6]!]!, m[from[7]!]!, m[from[8]!]!,
  ];
}

/** q from the base quaternion: the vector part times ε, axis u carried by base axis vectorFrom[u]. */
function placeQuat(q: Quat, p: EulerParameters): Quat {
  const e = p.sign, v = p.vectorFrom;
  return [q[0], e * q[1 + v[0]!]!, e * q[1 + v[1]!]!, e * q[1 + v[2]!]!];
}

function anglesToMatrix(a: number, b: number, c: number, p: EulerParameters): Mat3 {
  const e = p.sign;
  const ca = Math.cos(a), sa = e * Math.sin(a);
  const cb = Math.cos(b), sb = e * Math.sin(b);
  const cc = Math.cos(c), sc = e * Math.sin(c);
  return p.proper
    ? placeMatrix(properMatrix(ca, sa, cb, sb, cc, sc), p.from)
    : placeMatrix(taitBryanMatrix(ca, sa, cb, sb, cc, sc), p.from);
}

function anglesToQuat(a: number, b: number, c: number, p: EulerParameters): Quat {
  const e = p.sign;
  const ca = Math.cos(a / 2), sa = e * Math.sin(a / 2);
  const cb = Math.cos(b / 2), sb = e * Math.sin(b / 2);
  const cc = Math.cos(c / 2), sc = e * Math.sin(c / 2);
  return p.proper ? placeQuat(properQuat(ca, sa, cb, sb, cc, sc), p) : placeQuat(taitBryanQuat(ca, sa, cb, sb, cc, sc), p);
}

/** Both solutions for a rotation m (not checked). Where cos β (sin β) is rounding noise, α = 0. */
function matrixToAngles(m: Mat3, p: EulerParameters): EulerSequenceSolutions {
  const at = p.at, e = p.sign;
  const r = p.proper
    ? properAngles(m[at[0]!]!, m[at[1]!]!, m[at[2]!]!, m[at[4]!]!, m[at[5]!]!, m[at[7]!]!, m[at[8]!]!, e)
    : taitBryanAngles(m[at[1]!]!, m[at[2]!]!, m[at[4]!]!, m[at[5]!]!, m[at[6]!]!, m[at[7]!]!, m[at[8]!]!, e);
  return { solutions: [[r.a, r.b, r.c], [r.a1, r.b1, r.c1]], gimbalLock: r.lock };
}

// ---------------------------------------------------------------------------------------------------------------------
// The sequence API

/** R of Euler angles [α, β, γ] (radians, letter order) in any of the 24 sequences; any finite angles. */
export function eulerSequenceToMatrix(angles: Vec3, sequence: EulerSequence): Mat3 {
  const p = eulerParameters(sequence);
  requireAngles(angles, p);
  return anglesToMatrix(angles[0], angles[1], angles[2], p);
}

/** The quaternion of Euler angles (see eulerSequenceToMatrix), from half angles; not canonicalised. */
export function eulerSequenceToQuat(angles: Vec3, sequence: EulerSequence): Quat {
  const p = eulerParameters(sequence);
  requireAngles(angles, p);
  return anglesToQuat(angles[0], angles[1], angles[2], p);
}

/**
 * Euler angles of a rotation matrix in a sequence, both solutions, and whether it is at gimbal lock.
 * Throws RangeError unless m is a rotation (requireRotation) and the sequence one of the 24.
 * At gimbal lock (|cos β| or |sin β| ≤ 1e-9) only α ± γ is determined (see gimbalLockCombination). Where cos β
 * (sin β) is at rounding level, ≤ 4·Number.EPSILON, as for every matrix built with β exactly at lock, the entries that
 * carry α are rounding noise too and solutions[0] has α = 0. Above that level m still carries α, in entries such as
 * cos β·sin α of up to 1e-9 that α = 0 would miss by as much, so α is kept: both solutions always reproduce m.
 */
export function matrixToEulerSequence(m: Mat3, sequence: EulerSequence): EulerSequenceSolutions {
  const p = eulerParameters(sequence);
  requireRotation(m);
  return matrixToAngles(m, p);
}

/** Euler angles of a non-zero quaternion (see matrixToEulerSequence). Throws RangeError on a zero or non-finite q. */
export function quatToEulerSequence(q: Quat, sequence: EulerSequence): EulerSequenceSolutions {
  const p = eulerParameters(sequence);
  return matrixToAngles(quatToMatrix(q), p);
}

/**
 * The combination of the first and third angles that a rotation at gimbal lock still determines: α + sign·γ, its
 * value wrapped into (−π, π]. The identities, in the base sequences (α' = εα, γ' = εγ, ε as above):
 *   Tait–Bryan: Rz(γ')·Ry(±π/2)·Rx(α') depends only on α' ∓ γ' (the seed's φ − ψ at θ = +90°, φ + ψ at θ = −90°),
 *               so sign = −ε·sgn(sin β);
 *   proper:     Rx(γ')·Ry(0)·Rx(α') = Rx(α' + γ') and Rx(γ')·Ry(π)·Rx(α') = Rx(γ' − α')·Ry(π), so sign = sgn(cos β).
 * Meant for a solution at lock; for any other it gives the combination of the lock nearest to its β.
 * Throws RangeError for a sequence that is not one of the 24 or angles that are not 3 finite numbers.
 */
export function gimbalLockCombination(sequence: EulerSequence, solution: Vec3): GimbalLockCombination {
  const p = eulerParameters(sequence);
  requireAngles(solution, p);
  const a = solution[0], b = solution[1], c = solution[2];
  const sign: 1 | -1 = p.proper ? (Math.cos(b) >= 0 ? 1 : -1) : Math.sin(b) >= 0 ? (-p.sign as 1 | -1) : p.sign;
  return { sign, value: wrapAngle((a + sign * c) % TWO_PI) };
}

// ---------------------------------------------------------------------------------------------------------------------
// The seed's functions: the 'xyz' case, R = Rz(ψ)·Ry(θ)·Rx(φ), with the angles as an object. For 'xyz' the
// permutation is the identity and ε = 1, so they call the base directly.

function requireEuler(e: Euler): void {
  if (typeof e !== 'object' || e === null) {
    throw new RangeError(`The Euler angles must be an object { phi, theta, psi }, but they are ${describeValue(e)}.`);
  }
  requireFinite(e.phi, 'The angle φ (phi, about x)');
  requireFinite(e.theta, 'The angle θ (theta, about y)');
  requireFinite(e.psi, 'The angle ψ (psi, about z)');
}

/** The seed's eAngles2rotM: R = Rz(psi)·Ry(theta)·Rx(phi), radians, any finite angles ('xyz' [phi, theta, psi]). */
export function eulerToMatrix(e: Euler): Mat3 {
  requireEuler(e);
  return taitBryanMatrix(Math.cos(e.phi), Math.sin(e.phi), Math.cos(e.theta), Math.sin(e.theta), Math.cos(e.psi), Math.sin(e.psi));
}

/** qz(psi) ⊗ qy(theta) ⊗ qx(phi), from half angles: the same rotation as eulerToMatrix, not canonicalised. */
export function eulerToQuat(e: Euler): Quat {
  requireEuler(e);
  const a = e.phi / 2, b = e.theta / 2, c = e.psi / 2;
  return taitBryanQuat(Math.cos(a), Math.sin(a), Math.cos(b), Math.sin(b), Math.cos(c), Math.sin(c));
}

/** The 'xyz' base on m itself, as objects. */
function seedAngles(m: Mat3): EulerSolutions {
  const r = taitBryanAngles(m[1], m[2], m[4], m[5], m[6], m[7], m[8], 1);
  return {
    solutions: [
      { phi: r.a, theta: r.b, psi: r.c },
      { phi: r.a1, theta: r.b1, psi: r.c1 },
    ],
    gimbalLock: r.lock,
  };
}

/**
 * Euler angles of a rotation matrix, both solutions (the seed's rotM2eAngles, with its second solution and flag):
 * matrixToEulerSequence(m, 'xyz'). Throws RangeError unless m is a rotation.
 */
export function matrixToEuler(m: Mat3): EulerSolutions {
  requireRotation(m);
  return seedAngles(m);
}

/** Euler angles of a non-zero quaternion (see matrixToEuler). Throws RangeError on a zero or non-finite q. */
export function quatToEuler(q: Quat): EulerSolutions {
  return seedAngles(quatToMatrix(q));
}
