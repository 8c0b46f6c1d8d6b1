/**
 * Hand arithmetic for the teaching tools (issue 10), from the definitions, not from the app: a unit quaternion's
 * axis and angle, the shortest path from the identity (slerp), the stages of Euler steps as partial products of
 * turns about the axes, and composing a turn in the world or in the body frame.
 */

import { hamilton, quatAbout, type Quat4 } from './rotation';

export type Vec3 = readonly [number, number, number];

/** q*: the inverse rotation of a unit quaternion. */
export function conjugate([w, x, y, z]: Quat4): Quat4 {
  return [w, -x, -y, -z];
}

/**
 * The axis (unit) and angle (radians, in [0, π]) of the rotation q: with q taken as ±q so that w ≥ 0,
 * angle = 2·atan2(‖v‖, w) and axis = v / ‖v‖. The identity has no axis (null).
 */
export function axisAngleOf(q: readonly number[]): { axis: Vec3 | null; angle: number } {
  const sign = q[0]! < 0 ? -1 : 1;
  const [w, x, y, z] = q.map((v) => sign * v) as [number, number, number, number];
  const s = Math.hypot(x, y, z);
  return { axis: s === 0 ? null : [x / s, y / s, z / s], angle: 2 * Math.atan2(s, w) };
}

/** The point a fraction t along the shortest path from the identity to q: the turn by t·angle about q's axis. */
export function slerpFromIdentity(q: Quat4, t: number): Quat4 {
  const { axis, angle } = axisAngleOf(q);
  if (!axis) return [1, 0, 0, 0];
  return quatAbout(axis, (t * angle * 180) / Math.PI);
}

const UNIT: Readonly<Record<'x' | 'y' | 'z', Vec3>> = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };

/**
 * Stage k (0 … 3) of the Euler steps of angles (degrees, one per letter, in letter order) in `sequence`: the
 * product of the first k turns in the order they are applied. Extrinsic 'abc': stage 1 = R_a(α), stage 2 =
 * R_b(β)·R_a(α), stage 3 = R_c(γ)·R_b(β)·R_a(α). Intrinsic 'ABC': stage 1 = R_A(α), stage 2 = R_A(α)·R_B(β),
 * stage 3 = R_A(α)·R_B(β)·R_C(γ).
 */
export function eulerStage(sequence: string, anglesDeg: readonly number[], k: 0 | 1 | 2 | 3): Quat4 {
  const intrinsic = sequence === sequence.toUpperCase();
  let stage: Quat4 = [1, 0, 0, 0];
  for (let i = 0; i < k; i++) {
    const turn = quatAbout(UNIT[sequence[i]!.toLowerCase() as 'x' | 'y' | 'z'], anglesDeg[i]!);
    stage = intrinsic ? hamilton(stage, turn) : hamilton(turn, stage);
  }
  return stage;
}

/** A turn Δ composed with q: about the fixed world axes q ← Δ ⊗ q; about the cube's own axes q ← q ⊗ Δ. */
export function composeTurn(q: Quat4, delta: Quat4, frame: 'world' | 'body'): Quat4 {
  return frame === 'world' ? hamilton(delta, q) : hamilton(q, delta);
}

/** v turned by the unit quaternion q (R(q)·v), written out: v + 2w(u × v) + 2u × (u × v), u = (x, y, z). */
export function turnVector([w, x, y, z]: Quat4, [a, b, c]: Vec3): Vec3 {
  const cross = (p: Vec3, q: Vec3): Vec3 => [p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]];
  const u: Vec3 = [x, y, z];
  const uv = cross(u, [a, b, c]);
  const uuv = cross(u, uv);
  return [a + 2 * (w * uv[0] + uuv[0]), b + 2 * (w * uv[1] + uuv[1]), c + 2 * (w * uv[2] + uuv[2])];
}

/** Largest |a_i − b_i| between two axes (Infinity if either is missing). */
export function axisDifference(a: Vec3 | null, b: Vec3 | null): number {
  if (!a || !b) return Infinity;
  return Math.max(...a.map((v, i) => Math.abs(v - b[i]!)));
}
