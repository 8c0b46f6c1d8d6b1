/**
 * Specification of rotations as motions (src/math/motion.ts): slerp along the shortest arc at constant angular
 * speed, and an Euler sequence's stages, each the product of the first k turns in the order they are applied.
 * Expected values are built by hand from half angles (tests/support/rotation.ts), not with src/math.
 */

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { EULER_SEQUENCES, eulerSequenceToQuat, eulerStageAt, eulerStages, quatAngleBetween, quatSlerp, type EulerSequence, type Quat, type Vec3 } from '../../../src/math';
import { DEG, hamilton, quatAbout, rotationDistance } from '../../support/rotation';

const X: Vec3 = [1, 0, 0];
const Y: Vec3 = [0, 1, 0];
const Z: Vec3 = [0, 0, 1];
const unit = fc
  .tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
  .filter((q) => Math.hypot(...q) > 0.1)
  .map((q) => q.map((v) => v / Math.hypot(...q)) as unknown as Quat);

describe('quatSlerp', () => {
  it.each<[string, Quat, Quat, number, Quat]>([
    ['t = 0 is the start', quatAbout(Z, 30), quatAbout(Z, 90), 0, quatAbout(Z, 30)],
    ['t = 1 is the end', quatAbout(Z, 30), quatAbout(Z, 90), 1, quatAbout(Z, 90)],
    ['halfway from 30° to 90° about z is 60°', quatAbout(Z, 30), quatAbout(Z, 90), 0.5, quatAbout(Z, 60)],
    ['from the identity, a third of 120° about x is 40°', [1, 0, 0, 0], quatAbout(X, 120), 1 / 3, quatAbout(X, 40)],
    // −q is the same rotation as q: the shorter way from 10° to 350° about y is through 0°, not 180°.
    ['the shorter way: from 10° to −10° about y (written as 350°)', quatAbout(Y, 10), quatAbout(Y, 350), 0.5, [1, 0, 0, 0]],
  ])('%s', (_, a, b, t, expected) => {
    expect(rotationDistance(quatSlerp(a, b, t), expected)).toBeLessThanOrEqual(4e-16);
  });

  it('moves at constant angular speed along the shortest arc: angle(a, slerp(a, b, t)) = t · angle(a, b)', () => {
    fc.assert(
      fc.property(unit, unit, fc.double({ min: 0, max: 1, noNaN: true }), (a, b, t) => {
        const total = quatAngleBetween(a, b);
        const q = quatSlerp(a, b, t);
        expect(Math.abs(quatAngleBetween(a, q) - t * total)).toBeLessThanOrEqual(1e-14);
        expect(Math.abs(quatAngleBetween(q, b) - (1 - t) * total)).toBeLessThanOrEqual(1e-14);
      }),
    );
  });

  it('refuses a zero quaternion and a non-finite t with a RangeError', () => {
    expect(() => quatSlerp([0, 0, 0, 0], [1, 0, 0, 0], 0.5)).toThrow(RangeError);
    expect(() => quatSlerp([1, 0, 0, 0], [1, 0, 0, 0], NaN)).toThrow(/fraction t/);
    // t · angle overflows: said as a bad t, not as an infinite angle.
    expect(() => quatSlerp([1, 0, 0, 0], quatAbout(Z, 90), 1.5e308)).toThrow(/fraction t is 1\.5e\+308/);
  });
});

describe('eulerStages', () => {
  const [phi, theta, psi] = [30, 20, 10];
  it('eulerStageAt refuses a turn that is not 0, 1 or 2, and stages that are not stages, with a RangeError', () => {
    const stages = eulerStages([0.1, 0.2, 0.3], 'xyz');
    expect(() => eulerStageAt(stages, 5 as 0, 0.5)).toThrow(RangeError);
    expect(() => eulerStageAt(null as unknown as typeof stages, 0, 0.5)).toThrow(/stages must come from eulerStages/);
  });

  it("extrinsic 'xyz': stage 1 = Rx(φ), stage 2 = Ry(θ)·Rx(φ), stage 3 = Rz(ψ)·Ry(θ)·Rx(φ), about fixed axes", () => {
    const { stages, turns } = eulerStages([phi * DEG, theta * DEG, psi * DEG], 'xyz');
    const expected = [
      [1, 0, 0, 0],
      quatAbout(X, phi),
      hamilton(quatAbout(Y, theta), quatAbout(X, phi)),
      hamilton(quatAbout(Z, psi), hamilton(quatAbout(Y, theta), quatAbout(X, phi))),
    ] as const;
    stages.forEach((q, k) => expect(rotationDistance(q, expected[k]!)).toBeLessThanOrEqual(4e-16));
    expect(turns.map((t) => [t.frame, t.letterAxis, t.axis])).toEqual([
      ['world', 0, X],
      ['world', 1, Y],
      ['world', 2, Z],
    ]);
  });

  it("intrinsic 'XYZ': stage 1 = Rx(α), stage 2 = Rx(α)·Ry(β), stage 3 = Rx(α)·Ry(β)·Rz(γ), about the turned axes", () => {
    const { stages, turns } = eulerStages([phi * DEG, theta * DEG, psi * DEG], 'XYZ');
    const expected = [
      [1, 0, 0, 0],
      quatAbout(X, phi),
      hamilton(quatAbout(X, phi), quatAbout(Y, theta)),
      hamilton(hamilton(quatAbout(X, phi), quatAbout(Y, theta)), quatAbout(Z, psi)),
    ] as const;
    stages.forEach((q, k) => expect(rotationDistance(q, expected[k]!)).toBeLessThanOrEqual(4e-16));
    // The second turn is about y as turned by Rx(30°): (0, cos 30°, sin 30°).
    expect(turns[1].frame).toBe('body');
    const [ax, ay, az] = turns[1].axis;
    expect(Math.abs(ax) + Math.abs(ay - Math.cos(30 * DEG)) + Math.abs(az - Math.sin(30 * DEG))).toBeLessThanOrEqual(4e-16);
  });

  it('the last stage is the rotation of the angles, for every sequence', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...EULER_SEQUENCES),
        fc.tuple(fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }), fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }), fc.double({ min: -Math.PI, max: Math.PI, noNaN: true })),
        (sequence: EulerSequence, angles) => {
          const { stages } = eulerStages(angles, sequence);
          expect(rotationDistance(stages[3], eulerSequenceToQuat(angles, sequence))).toBeLessThanOrEqual(2e-15);
        },
      ),
    );
  });

  it('a turn in progress stays on its axis: at t = 0 it is the stage before, at t = 1 the stage after', () => {
    const stages = eulerStages([0.4, -1.1, 2.5], 'ZXZ');
    for (const k of [0, 1, 2] as const) {
      expect(rotationDistance(eulerStageAt(stages, k, 0), stages.stages[k])).toBeLessThanOrEqual(4e-16);
      expect(rotationDistance(eulerStageAt(stages, k, 1), stages.stages[k + 1]!)).toBeLessThanOrEqual(1e-15);
      const half = eulerStageAt(stages, k, 0.5);
      expect(Math.abs(quatAngleBetween(stages.stages[k], half) - Math.abs(stages.turns[k].angleRad) / 2)).toBeLessThanOrEqual(1e-15);
    }
  });

  it.each<[EulerSequence, Quat]>([
    ['ZXZ', hamilton(quatAbout(Z, 70), quatAbout(X, 40))],
    ['ZYZ', hamilton(quatAbout(Z, 70), quatAbout(Y, 40))],
    ['zxz', hamilton(quatAbout(X, 40), quatAbout(Z, 70))],
  ])("proper '%s' [70°, 40°, 0]: stage 2 turns about the second letter's axis in its frame", (sequence, expected) => {
    const stages = eulerStages([70 * DEG, 40 * DEG, 0], sequence);
    expect(rotationDistance(stages.stages[2], expected)).toBeLessThanOrEqual(4e-16);
    expect(rotationDistance(stages.stages[3], expected)).toBeLessThanOrEqual(4e-16);
  });
});
