/**
 * A high-precision reference for the rotation math core, in decimal.js with 40 significant digits.
 *
 * Every float64 input is converted to its EXACT binary value (Math.PI becomes 3.14159265358979311599796346854…, not π),
 * so each reference function gives the exact mathematical answer for the float64 numbers the code under test was
 * given, to about 1e-40. Errors of the code under test are then measured against these answers:
 * - matrices: the largest absolute error over the 9 entries (maxEntryError);
 * - rotations given any other way: the geodesic angle in radians between the returned and the true rotation
 *   (refGeodesicAngle), which treats q and −q as the same rotation.
 *
 * Conventions are those of src/math/types.ts: Quat = [w, x, y, z], Mat3 row-major, R = Rz(psi)·Ry(theta)·Rx(phi).
 * The formulas here are written out independently of src/math (textbook forms, full angles for Rodrigues), so that an
 * error in a formula there cannot be repeated here.
 */

import Decimal from 'decimal.js';
import type { Euler, Mat3, Quat, Vec3 } from '../../../src/math';

/** decimal.js with 40 significant digits; trigonometry is correctly rounded at this precision. */
export const D = Decimal.clone({ precision: 40, rounding: Decimal.ROUND_HALF_EVEN, minE: -9e15, maxE: 9e15 });

export type Dec = Decimal;
export type DVec3 = readonly [Dec, Dec, Dec];
export type DQuat = readonly [Dec, Dec, Dec, Dec];
/** Row-major 3×3, as Mat3. */
export type DMat3 = readonly [Dec, Dec, Dec, Dec, Dec, Dec, Dec, Dec, Dec];

const ZERO = new D(0);
const ONE = new D(1);
const TWO = new D(2);

const powersOfTwo = new Map<number, Dec>();

/** 2^e to 40 digits (cached: decimal.js's pow is slow, and only 2098 exponents occur). */
function powerOfTwo(e: number): Dec {
  let p = powersOfTwo.get(e);
  if (p === undefined) {
    p = TWO.pow(e);
    powersOfTwo.set(e, p);
  }
  return p;
}

/** The exact value of a finite float64 (sign · integer mantissa · 2^exponent), read from its bits. */
export function exact(x: number): Dec {
  if (!Number.isFinite(x)) throw new RangeError(`exact(): ${x} is not finite`);
  if (x === 0) return ZERO;
  const view = new DataView(new ArrayBuffer(8));
  view.setFloat64(0, x);
  const hi = view.getUint32(0);
  const lo = view.getUint32(4);
  const negative = hi >>> 31 === 1;
  const biased = (hi >>> 20) & 0x7ff;
  let mantissa = (BigInt(hi & 0xfffff) << 32n) | BigInt(lo);
  let exponent: number;
  if (biased === 0) {
    exponent = -1074; // subnormal
  } else {
    mantissa |= 1n << 52n;
    exponent = biased - 1075;
  }
  const magnitude = new D(mantissa).times(powerOfTwo(exponent));
  return negative ? magnitude.neg() : magnitude;
}

/** The float64 nearest to d (decimal.js rounds its 40-digit string correctly). */
export function toNumber(d: Dec): number {
  return d.toNumber();
}

export function toNumbers(ds: readonly Dec[]): number[] {
  return ds.map(toNumber);
}

function toDec(x: number | Dec): Dec {
  return typeof x === 'number' ? exact(x) : x;
}

export function decQuat(q: Quat | DQuat): DQuat {
  return [toDec(q[0]), toDec(q[1]), toDec(q[2]), toDec(q[3])];
}

export function decVec3(v: Vec3 | DVec3): DVec3 {
  return [toDec(v[0]), toDec(v[1]), toDec(v[2])];
}

export function decMat3(m: Mat3 | DMat3): DMat3 {
  return m.map(toDec) as unknown as DMat3;
}

/** Rounds a reference matrix to the nearest float64 entries (a valid input for the code under test). */
export function roundMat3(m: DMat3): Mat3 {
  return toNumbers(m) as unknown as Mat3;
}

export function roundQuat(q: DQuat): Quat {
  return [toNumber(q[0]), toNumber(q[1]), toNumber(q[2]), toNumber(q[3])];
}

// ---------------------------------------------------------------------------------------------------------------------
// Quaternions

export function refQuatNorm(q: Quat | DQuat): Dec {
  const [w, x, y, z] = decQuat(q);
  return w.times(w).plus(x.times(x)).plus(y.times(y)).plus(z.times(z)).sqrt();
}

export function refQuatNormalize(q: Quat | DQuat): DQuat {
  const dq = decQuat(q);
  const n = refQuatNorm(dq);
  if (n.isZero()) throw new RangeError('refQuatNormalize(): zero quaternion');
  return [dq[0].div(n), dq[1].div(n), dq[2].div(n), dq[3].div(n)];
}

/** Hamilton product a ⊗ b = (a0·b0 − a⃗·b⃗, a0·b⃗ + b0·a⃗ + a⃗ × b⃗), written in vector form. */
export function refQuatMultiply(a: Quat | DQuat, b: Quat | DQuat): DQuat {
  const [a0, a1, a2, a3] = decQuat(a);
  const [b0, b1, b2, b3] = decQuat(b);
  const dot = a1.times(b1).plus(a2.times(b2)).plus(a3.times(b3));
  const cross = [
    a2.times(b3).minus(a3.times(b2)),
    a3.times(b1).minus(a1.times(b3)),
    a1.times(b2).minus(a2.times(b1)),
  ] as const;
  return [
    a0.times(b0).minus(dot),
    a0.times(b1).plus(b0.times(a1)).plus(cross[0]),
    a0.times(b2).plus(b0.times(a2)).plus(cross[1]),
    a0.times(b3).plus(b0.times(a3)).plus(cross[2]),
  ];
}

/**
 * The rotation of q/‖q‖ as R = (w² − ‖v‖²)·I + 2·v·vᵀ + 2·w·[v]× (the vector form, not the 1 − 2(y² + z²) form of
 * the code under test).
 */
export function refQuatToMatrix(q: Quat | DQuat): DMat3 {
  const [w, x, y, z] = refQuatNormalize(q);
  const d = w.times(w).minus(x.times(x)).minus(y.times(y)).minus(z.times(z));
  const v = [x, y, z] as const;
  // [v]×, row-major
  const skew = [ZERO, z.neg(), y, z, ZERO, x.neg(), y.neg(), x, ZERO] as const;
  const out: Dec[] = [];
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      let e = TWO.times(v[i]!).times(v[j]!).plus(TWO.times(w).times(skew[3 * i + j]!));
      if (i === j) e = e.plus(d);
      out.push(e);
    }
  }
  return out as unknown as DMat3;
}

/** Geodesic angle in [0, π] between the rotations of a and b (any non-zero scale; q and −q are the same). */
export function refGeodesicAngle(a: Quat | DQuat, b: Quat | DQuat): Dec {
  const na = refQuatNormalize(a);
  const nb = refQuatNormalize(b);
  const conjA: DQuat = [na[0], na[1].neg(), na[2].neg(), na[3].neg()];
  const [w, x, y, z] = refQuatMultiply(conjA, nb);
  const s = x.times(x).plus(y.times(y)).plus(z.times(z)).sqrt();
  return TWO.times(D.atan2(s, w.abs()));
}

/**
 * The geodesic angle as a float64, for measuring errors: the sine and cosine parts are computed in 40 digits and
 * rounded, and only the final atan2 is float64, so the result has a relative error of about 1e-16 at any size (the
 * 40-digit atan2 of refGeodesicAngle is much slower and not needed for an error).
 */
export function geodesicError(actual: Quat | DQuat, expected: Quat | DQuat): number {
  const na = refQuatNormalize(actual);
  const nb = refQuatNormalize(expected);
  const [w, x, y, z] = refQuatMultiply([na[0], na[1].neg(), na[2].neg(), na[3].neg()], nb);
  const s = x.times(x).plus(y.times(y)).plus(z.times(z)).sqrt();
  return 2 * Math.atan2(toNumber(s), toNumber(w.abs()));
}

/**
 * The unit quaternion of an exact rotation matrix, by the textbook trace formula on the largest diagonal of
 * 4·q·qᵀ (in 40 digits no case is ill-conditioned for a float64 rotation). Precondition: m is a rotation to ~1e-30.
 */
export function refMatrixToQuat(m: DMat3): DQuat {
  const [r11, r12, r13, r21, r22, r23, r31, r32, r33] = m;
  const candidates = [
    ONE.plus(r11).plus(r22).plus(r33), // 4w²
    ONE.plus(r11).minus(r22).minus(r33), // 4x²
    ONE.minus(r11).plus(r22).minus(r33), // 4y²
    ONE.minus(r11).minus(r22).plus(r33), // 4z²
  ];
  let k = 0;
  for (let i = 1; i < 4; i++) if (candidates[i]!.gt(candidates[k]!)) k = i;
  const s = candidates[k]!.sqrt().times(2); // 4·|q_k|
  const q = [
    [s.div(4), r32.minus(r23).div(s), r13.minus(r31).div(s), r21.minus(r12).div(s)],
    [r32.minus(r23).div(s), s.div(4), r12.plus(r21).div(s), r13.plus(r31).div(s)],
    [r13.minus(r31).div(s), r12.plus(r21).div(s), s.div(4), r23.plus(r32).div(s)],
    [r21.minus(r12).div(s), r13.plus(r31).div(s), r23.plus(r32).div(s), s.div(4)],
  ][k]!;
  return [q[0]!, q[1]!, q[2]!, q[3]!];
}

// ---------------------------------------------------------------------------------------------------------------------
// Matrices

export function refMatMultiply(a: DMat3, b: DMat3): DMat3 {
  const out: Dec[] = [];
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      let s = ZERO;
      for (let k = 0; k < 3; k++) s = s.plus(a[3 * i + k]!.times(b[3 * k + j]!));
      out.push(s);
    }
  }
  return out as unknown as DMat3;
}

export function refTranspose(m: DMat3): DMat3 {
  return [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];
}

export function refDeterminant(m: DMat3): Dec {
  const [a, b, c, d, e, f, g, h, i] = m;
  return a
    .times(e.times(i).minus(f.times(h)))
    .minus(b.times(d.times(i).minus(f.times(g))))
    .plus(c.times(d.times(h).minus(e.times(g))));
}

/** Largest |actual_k − expected_k| over the entries (as a float64; exact comparison in 40 digits). */
export function maxEntryError(actual: readonly (number | Dec)[], expected: readonly (number | Dec)[]): number {
  if (actual.length !== expected.length) throw new RangeError('maxEntryError(): lengths differ');
  let worst = ZERO;
  for (let k = 0; k < actual.length; k++) {
    const e = toDec(actual[k]!).minus(toDec(expected[k]!)).abs();
    if (e.gt(worst)) worst = e;
  }
  return toNumber(worst);
}

/** ‖a − b‖_F in 40 digits. */
export function refFrobeniusDistance(a: Mat3 | DMat3, b: Mat3 | DMat3): Dec {
  const da = decMat3(a);
  const db = decMat3(b);
  let s = ZERO;
  for (let k = 0; k < 9; k++) {
    const d = da[k]!.minus(db[k]!);
    s = s.plus(d.times(d));
  }
  return s.sqrt();
}

// ---------------------------------------------------------------------------------------------------------------------
// Axis-angle, rotation vector, Euler angles

function decNormalize3(v: DVec3): DVec3 {
  const n = v[0].times(v[0]).plus(v[1].times(v[1])).plus(v[2].times(v[2])).sqrt();
  if (n.isZero()) throw new RangeError('zero vector');
  return [v[0].div(n), v[1].div(n), v[2].div(n)];
}

/** Rodrigues with the full angle: R = I + sin(a)·[u]× + (1 − cos a)·[u]×², u = axis/‖axis‖, exact float inputs. */
export function refAxisAngleToMatrix(axis: Vec3 | DVec3, angle: number | Dec): DMat3 {
  const [x, y, z] = decNormalize3(decVec3(axis));
  const a = toDec(angle);
  const s = a.sin();
  const c1 = ONE.minus(a.cos());
  const k = [ZERO, z.neg(), y, z, ZERO, x.neg(), y.neg(), x, ZERO] as const;
  const k2 = refMatMultiply(k as unknown as DMat3, k as unknown as DMat3);
  const out: Dec[] = [];
  for (let i = 0; i < 9; i++) {
    const id = i % 4 === 0 ? ONE : ZERO;
    out.push(id.plus(s.times(k[i]!)).plus(c1.times(k2[i]!)));
  }
  return out as unknown as DMat3;
}

/** (cos(a/2), sin(a/2)·u), u = axis/‖axis‖: the exact quaternion of float axis and angle. */
export function refAxisAngleToQuat(axis: Vec3 | DVec3, angle: number | Dec): DQuat {
  const [x, y, z] = decNormalize3(decVec3(axis));
  const half = toDec(angle).div(2);
  const s = half.sin();
  return [half.cos(), s.times(x), s.times(y), s.times(z)];
}

/** The exact angle ‖v‖ and the exact unit axis of a float rotation vector (angle 0: identity). */
export function refRotationVectorToQuat(v: Vec3): DQuat {
  const dv = decVec3(v);
  const angle = dv[0].times(dv[0]).plus(dv[1].times(dv[1])).plus(dv[2].times(dv[2])).sqrt();
  if (angle.isZero()) return [ONE, ZERO, ZERO, ZERO];
  return refAxisAngleToQuat(dv, angle);
}

export function refRotationVectorToMatrix(v: Vec3): DMat3 {
  const dv = decVec3(v);
  const angle = dv[0].times(dv[0]).plus(dv[1].times(dv[1])).plus(dv[2].times(dv[2])).sqrt();
  if (angle.isZero()) return [ONE, ZERO, ZERO, ZERO, ONE, ZERO, ZERO, ZERO, ONE];
  return refAxisAngleToMatrix(dv, angle);
}

function rx(a: Dec): DMat3 {
  const c = a.cos(), s = a.sin();
  return [ONE, ZERO, ZERO, ZERO, c, s.neg(), ZERO, s, c];
}

function ry(a: Dec): DMat3 {
  const c = a.cos(), s = a.sin();
  return [c, ZERO, s, ZERO, ONE, ZERO, s.neg(), ZERO, c];
}

function rz(a: Dec): DMat3 {
  const c = a.cos(), s = a.sin();
  return [c, s.neg(), ZERO, s, c, ZERO, ZERO, ZERO, ONE];
}

/** R = Rz(psi)·Ry(theta)·Rx(phi) as a product of the three elementary matrices, exact float angles. */
export function refEulerToMatrix(e: Euler): DMat3 {
  return refMatMultiply(rz(exact(e.psi)), refMatMultiply(ry(exact(e.theta)), rx(exact(e.phi))));
}

/** qz(psi) ⊗ qy(theta) ⊗ qx(phi) by quaternion products, exact float angles. */
export function refEulerToQuat(e: Euler): DQuat {
  const qx = refAxisAngleToQuat([1, 0, 0], e.phi);
  const qy = refAxisAngleToQuat([0, 1, 0], e.theta);
  const qz = refAxisAngleToQuat([0, 0, 1], e.psi);
  return refQuatMultiply(qz, refQuatMultiply(qy, qx));
}

/**
 * Angle in [0, π] between two float vectors: atan2(‖a × b‖, a·b) with ‖a × b‖ and a·b exact to 40 digits and only the
 * final atan2 in float64 (error ≤ 1 ulp of the angle; the 40-digit atan2 is slow).
 */
export function refAngleBetweenVectors(a: Vec3, b: Vec3): number {
  const { cross, dot } = crossAndDot(a, b);
  const crossNorm = cross[0].times(cross[0]).plus(cross[1].times(cross[1])).plus(cross[2].times(cross[2])).sqrt();
  return Math.atan2(toNumber(crossNorm), toNumber(dot));
}

function crossAndDot(a: Vec3, b: Vec3): { cross: DVec3; dot: Dec } {
  const [a1, a2, a3] = decVec3(a);
  const [b1, b2, b3] = decVec3(b);
  return {
    cross: [a2.times(b3).minus(a3.times(b2)), a3.times(b1).minus(a1.times(b3)), a1.times(b2).minus(a2.times(b1))],
    dot: a1.times(b1).plus(a2.times(b2)).plus(a3.times(b3)),
  };
}

/**
 * The exact shortest rotation taking the direction of a to that of b (not antiparallel), from the half-angle identity
 * q ∝ (‖a‖‖b‖ + a·b, a × b), whose scalar part is ‖a × b‖²/(‖a‖‖b‖ − a·b) when a·b < 0 (no cancellation).
 */
export function refRotationBetweenVectors(a: Vec3, b: Vec3): DQuat {
  const { cross, dot } = crossAndDot(a, b);
  const [a1, a2, a3] = decVec3(a);
  const [b1, b2, b3] = decVec3(b);
  const lengths = a1.times(a1).plus(a2.times(a2)).plus(a3.times(a3)).sqrt()
    .times(b1.times(b1).plus(b2.times(b2)).plus(b3.times(b3)).sqrt());
  const cross2 = cross[0].times(cross[0]).plus(cross[1].times(cross[1])).plus(cross[2].times(cross[2]));
  if (cross2.isZero() && dot.lt(0)) throw new RangeError('refRotationBetweenVectors(): antiparallel');
  const w = dot.gte(0) ? lengths.plus(dot) : cross2.div(lengths.minus(dot));
  return refQuatNormalize([w, cross[0], cross[1], cross[2]]);
}

/** R·v for an exact matrix and float vector. */
export function refMatVec(m: DMat3, v: Vec3): DVec3 {
  const [x, y, z] = decVec3(v);
  return [
    m[0].times(x).plus(m[1].times(y)).plus(m[2].times(z)),
    m[3].times(x).plus(m[4].times(y)).plus(m[5].times(z)),
    m[6].times(x).plus(m[7].times(y)).plus(m[8].times(z)),
  ];
}

/**
 * The rotation nearest to m in the Frobenius norm, for m with det m > 0: the orthogonal polar factor, by Newton's
 * iteration X ← (X + X⁻ᵀ)/2 from X = m (quadratically convergent; 40 digits after a few dozen steps).
 * Not for det m ≤ 0 (where the nearest rotation is not the polar factor).
 */
export function refNearestRotation(m: Mat3 | DMat3): DMat3 {
  let x = decMat3(m);
  if (!refDeterminant(x).gt(0)) throw new RangeError('refNearestRotation(): needs det > 0');
  const tolerance = new D(10).pow(-36);
  for (let iteration = 0; iteration < 100; iteration++) {
    const inverseTranspose = refTranspose(refInverse(x));
    const next = x.map((e, k) => e.plus(inverseTranspose[k]!).div(2)) as unknown as DMat3;
    const change = next.reduce((worst, e, k) => Decimal.max(worst, e.minus(x[k]!).abs()), ZERO);
    x = next;
    if (change.lt(tolerance)) return x;
  }
  throw new Error('refNearestRotation(): no convergence');
}

export function refInverse(m: DMat3): DMat3 {
  const [a, b, c, d, e, f, g, h, i] = m;
  const det = refDeterminant(m);
  const cof = [
    e.times(i).minus(f.times(h)), c.times(h).minus(b.times(i)), b.times(f).minus(c.times(e)),
    f.times(g).minus(d.times(i)), a.times(i).minus(c.times(g)), c.times(d).minus(a.times(f)),
    d.times(h).minus(e.times(g)), b.times(g).minus(a.times(h)), a.times(e).minus(b.times(d)),
  ];
  return cof.map((x) => x.div(det)) as unknown as DMat3;
}

/**
 * Holroyd's arcball point from its definition, in 40 digits: on the sphere (x, y, √(r² − d²)) where d² < r²/2,
 * otherwise r·(x, y, r²/(2d))/‖(x, y, r²/(2d))‖, d = ‖(x, y)‖.
 */
export function refArcballPoint(x: number, y: number, r: number): DVec3 {
  const [dx, dy, dr] = [exact(x), exact(y), exact(r)];
  const d2 = dx.times(dx).plus(dy.times(dy));
  const r2 = dr.times(dr);
  if (d2.lt(r2.div(2))) return [dx, dy, r2.minus(d2).sqrt()];
  const z = r2.div(d2.sqrt().times(2));
  const k = dr.div(d2.plus(z.times(z)).sqrt());
  return [dx.times(k), dy.times(k), z.times(k)];
}
