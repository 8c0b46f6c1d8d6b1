/**
 * Rotations as motions, for teaching: the path from one rotation to another, and an Euler sequence as its three
 * turns one after another. Conventions as in ./types.ts (Hamilton product a ⊗ b: b first, then a).
 */

import { axisAngleToQuat, quatToAxisAngle } from './axisAngle';
import { describeEulerSequence } from './eulerSequence';
import { quatMultiply, quatNormalize } from './quaternion';
import type { EulerSequence, Quat, Vec3 } from './types';
import { describeValue, requireFinite, requireQuat, requireVec3 } from './validate';

/**
 * The rotation a fraction t of the way from a to b along the shortest arc, at constant angular speed
 * (Shoemake 1985): a ⊗ exp(t · log(a* ⊗ b)), with b replaced by −b when that is shorter. t = 0 gives a, t = 1 gives b
 * (as rotations); t outside [0, 1] extrapolates. Throws RangeError on a zero or non-finite a or b, or a non-finite t.
 */
export function quatSlerp(a: Quat, b: Quat, t: number): Quat {
  requireQuat(a, 'The start quaternion');
  requireQuat(b, 'The end quaternion');
  requireFinite(t, 'The fraction t');
  const ua = quatNormalize(a);
  const ub = quatNormalize(b);
  const delta = quatMultiply([ua[0], -ua[1], -ua[2], -ua[3]], ub);
  // quatToAxisAngle takes the shorter of ±delta: angle ∈ [0, π].
  const { axis, angle } = quatToAxisAngle(delta);
  if (!Number.isFinite(t * angle)) throw new RangeError(`The fraction t is ${t}, too large to turn by.`);
  return quatMultiply(ua, axisAngleToQuat(axis, t * angle));
}

/** One turn of an Euler sequence, as it is applied. */
export interface EulerTurn {
  /** The axis it turns about, in world coordinates when the turn is made (a fixed axis, or the body's turned one). */
  readonly axis: Vec3;
  /** Which letter's axis it is: 0 = x, 1 = y, 2 = z (of the world, or of the body, for intrinsic sequences). */
  readonly letterAxis: 0 | 1 | 2;
  readonly angleRad: number;
  /** 'world' for extrinsic sequences (fixed axes), 'body' for intrinsic ones (the turned axes). */
  readonly frame: 'world' | 'body';
}

export interface EulerStages {
  /** stages[0] is the identity; stages[k] is the product of the first k turns in the order applied; stages[3] = R. */
  readonly stages: readonly [Quat, Quat, Quat, Quat];
  readonly turns: readonly [EulerTurn, EulerTurn, EulerTurn];
}

const BASIS: readonly Vec3[] = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

/** v turned by the unit quaternion q: q ⊗ (0, v) ⊗ q*. */
function turnVector(q: Quat, v: Vec3): Vec3 {
  const p = quatMultiply(quatMultiply(q, [0, v[0], v[1], v[2]]), [q[0], -q[1], -q[2], -q[3]]);
  return [p[1], p[2], p[3]];
}

/**
 * The three turns of Euler angles (radians, one per letter, in letter order) and the stages between them.
 * Extrinsic 'abc' [α, β, γ]: stage 1 = R_a(α), stage 2 = R_b(β)·R_a(α), stage 3 = R_c(γ)·R_b(β)·R_a(α), each turn about
 * a fixed axis. Intrinsic 'ABC': stage 1 = R_A(α), stage 2 = R_A(α)·R_B(β), stage 3 = R_A(α)·R_B(β)·R_C(γ), turn k
 * about the body's axis as turned by stage k − 1 (so stage k = R_{turned axis}(angle) ⊗ stage k − 1 in both frames).
 */
export function eulerStages(anglesRad: Vec3, sequence: EulerSequence): EulerStages {
  requireVec3(anglesRad, 'The Euler angles');
  const { axes, intrinsic } = describeEulerSequence(sequence);
  const stages: Quat[] = [[1, 0, 0, 0]];
  const turns: EulerTurn[] = [];
  for (let k = 0; k < 3; k++) {
    const before = stages[k]!;
    const letterAxis = axes[k]!;
    const axis = intrinsic ? turnVector(before, BASIS[letterAxis]!) : BASIS[letterAxis]!;
    const angleRad = anglesRad[k]!;
    const turn = axisAngleToQuat(BASIS[letterAxis]!, angleRad);
    // Intrinsic: stage k = stage k−1 ⊗ R_letter(angle); extrinsic: R_letter(angle) ⊗ stage k−1.
    stages.push(intrinsic ? quatMultiply(before, turn) : quatMultiply(turn, before));
    turns.push({ axis, letterAxis, angleRad, frame: intrinsic ? 'body' : 'world' });
  }
  return {
    stages: stages as unknown as readonly [Quat, Quat, Quat, Quat],
    turns: turns as unknown as readonly [EulerTurn, EulerTurn, EulerTurn],
  };
}

/** The rotation a fraction t ∈ [0, 1] through turn k (0, 1, 2) of `stages`: R_axis(t·angle) ⊗ stage k. */
export function eulerStageAt(stages: EulerStages, k: 0 | 1 | 2, t: number): Quat {
  requireFinite(t, 'The fraction t');
  if (k !== 0 && k !== 1 && k !== 2) throw new RangeError(`The turn must be 0, 1 or 2, but it is ${describeValue(k)}.`);
  if (typeof stages !== 'object' || stages === null || !Array.isArray(stages.turns)) {
    throw new RangeError(`The stages must come from eulerStages, but they are ${describeValue(stages)}.`);
  }
  const turn = stages.turns[k];
  return quatMultiply(axisAngleToQuat(turn.axis, t * turn.angleRad), stages.stages[k]);
}
