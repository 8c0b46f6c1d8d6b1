/**
 * Shared helpers for tests/unit/text: every convention, fast-check arbitraries for rotations (random, and each hard
 * class: near and at gimbal lock for a given sequence, half turns, tiny angles), and the error bounds that the
 * 6 decimals the fields show allow. Test rotations are built with tests/support (hand arithmetic), not with src/.
 */

import fc from 'fast-check';
import { vi } from 'vitest';
import type { Quat } from '../../../src/math/types';
import type { Conventions } from '../../../src/text/conventions';
import { SEQUENCES, isProper, sequenceQuat, type Sequence } from '../../support/conventions';

/** Properties over thousands of rotations take seconds on the shared 2-core machines. */
vi.setConfig({ testTimeout: 60_000 });

/** One seed, so that every run (and CI) checks the same cases; a random seed once found an edge the tests mishandled. */
fc.configureGlobal({ seed: 0x5eed_7e47 });

export const UNITS = ['deg', 'rad'] as const;
export const QUAT_ORDERS = ['wxyz', 'xyzw'] as const;
export const MEANINGS = ['active', 'passive'] as const;

/** All 24 · 2 · 2 · 2 = 192 combinations. */
export const ALL_CONVENTIONS: readonly Conventions[] = SEQUENCES.flatMap((eulerSequence) =>
  UNITS.flatMap((units) =>
    QUAT_ORDERS.flatMap((quatOrder) => MEANINGS.map((matrixMeaning) => ({ eulerSequence, units, quatOrder, matrixMeaning }))),
  ),
);

export const anyConventions: fc.Arbitrary<Conventions> = fc.record({
  eulerSequence: fc.constantFrom(...SEQUENCES),
  units: fc.constantFrom(...UNITS),
  quatOrder: fc.constantFrom(...QUAT_ORDERS),
  matrixMeaning: fc.constantFrom(...MEANINGS),
});

export const DEG = Math.PI / 180;
const PI = Math.PI;

export function normalize(q: readonly number[]): Quat {
  const n = Math.hypot(q[0]!, q[1]!, q[2]!, q[3]!);
  return [q[0]! / n, q[1]! / n, q[2]! / n, q[3]! / n];
}

/** The canonical sign (w ≥ 0), as the store keeps it. */
export function canonical(q: Quat): Quat {
  return q[0] < 0 ? [-q[0], -q[1], -q[2], -q[3]] : q;
}

// Subnormal components are flushed to 0: they say nothing about text, and a rotation needs none.
const component = fc.double({ min: -1, max: 1, noNaN: true }).map((v) => (Math.abs(v) < 1e-300 ? 0 : v));

/** Uniform enough over the rotations: 4 components in [−1, 1], normalized. */
export const randomRotation: fc.Arbitrary<Quat> = fc
  .tuple(component, component, component, component)
  .filter((q) => Math.hypot(...q) >= 0.1)
  .map(normalize);

export const angleRad = fc.double({ min: -PI, max: PI, noNaN: true });

/** The middle angles at which a sequence is at gimbal lock: ±π/2 (Tait–Bryan) or 0 and π (proper). */
export function lockAngles(sequence: Sequence): readonly [number, number] {
  return isProper(sequence) ? [0, PI] : [PI / 2, -PI / 2];
}

/** Rotations with the middle angle of `sequence` within 1e-6 rad of gimbal lock (sometimes exactly at it). */
export function nearGimbalLock(sequence: Sequence): fc.Arbitrary<Quat> {
  return fc
    .tuple(
      angleRad,
      fc.constantFrom(...lockAngles(sequence)),
      fc.oneof(fc.constant(0), fc.double({ min: -1e-6, max: 1e-6, noNaN: true })),
      angleRad,
    )
    .map(([a, lock, d, c]) => normalize(sequenceQuat([a, lock + d, c], sequence)));
}

const S = Math.SQRT1_2;

/** Rotations where conversions have special cases. */
export const SPECIAL: readonly (readonly [string, Quat])[] = [
  ['identity', [1, 0, 0, 0]],
  ['half turn about x', [0, 1, 0, 0]],
  ['half turn about y', [0, 0, 1, 0]],
  ['half turn about z', [0, 0, 0, 1]],
  ['half turn about (1, 1, 0)', [0, S, S, 0]],
  ['half turn about (0.6, 0, −0.8)', [0, 0.6, 0, -0.8]],
  ['90° about z', [S, 0, 0, S]],
  ['90° about x', [S, S, 0, 0]],
  ['90° about y', [S, 0, S, 0]],
  ['tiny angle 2e-10 rad', normalize([1, 1e-10, 0, 0])],
  ['near half turn', normalize([1e-10, 0, 1, 0])],
  ['w < 0', [-S, 0, 0, S]],
  ['120° about (1, 1, 1)', [0.5, 0.5, 0.5, 0.5]],
];

/** Random rotations, the special ones, and rotations near gimbal lock of every sequence. */
export const anyRotation: fc.Arbitrary<Quat> = fc.oneof(
  { arbitrary: randomRotation, weight: 6 },
  { arbitrary: fc.constantFrom(...SEQUENCES).chain(nearGimbalLock), weight: 2 },
  { arbitrary: fc.constantFrom(...SPECIAL.map(([, q]) => q)), weight: 1 },
);

/** Half a unit in the 6th decimal: how far a shown number may be from the value it shows. */
export const HALF_6TH = 5e-7;

/**
 * The largest rotation angle (radians) between q and what its shown fields read back as, when each field is off by
 * at most h (half a unit in the last decimal shown). Worked out per form:
 * - Euler: each angle off by h (in the unit); each elementary factor then turns by at most that much more, and
 *   rotation angles add at most (the metric is bi-invariant): 3·h.
 * - axis and angle: the shown axis u′ is within √3·h of the unit axis u, so the normalized axis is within
 *   δ ≤ √3·h/(1 − √3·h) of it (as an angle); turning by θ about axes δ apart differs by at most 2·sin(θ/2)·δ ≤ 2δ;
 *   plus h of angle.
 * - quaternion: q + e with ‖e‖ ≤ 2h makes an angle of at most asin(2h) with q in 4D, which is a rotation angle of
 *   twice that.
 * - rotation vector: ‖e‖ ≤ √3·h, and the exponential map of SO(3) is 1-Lipschitz in this metric (its differential
 *   has singular values 1 and sin(θ/2)/(θ/2)).
 * - matrix: M = R + E, ‖E‖_F ≤ 3h; to first order the nearest rotation is R·exp(K), K the skew part of RᵀE, whose
 *   angle ‖K‖_F/√2 ≤ 3h/√2; 1.001 covers the second order.
 * Plus 1e-14 of float64 rounding in the conversions themselves.
 */
export function readBackBound(form: 'euler' | 'axisAngle' | 'quat' | 'rotvec' | 'matrix', c: Conventions, h = HALF_6TH): number {
  const inUnit = c.units === 'deg' ? h * DEG : h;
  const float = 1e-14;
  switch (form) {
    case 'euler':
      return 3 * inUnit + float;
    case 'axisAngle': {
      const delta = (Math.sqrt(3) * h) / (1 - Math.sqrt(3) * h);
      return 2 * delta + inUnit + float;
    }
    case 'quat':
      return 2 * Math.asin(2 * h) + float;
    case 'rotvec':
      return Math.sqrt(3) * h + float;
    case 'matrix':
      return ((3 * h) / Math.SQRT2) * 1.001 + float;
  }
}

/** Keeps the worst ratio measured/bound per key, for the report printed at the end of a file. */
export class WorstLog {
  readonly #worst = new Map<string, { value: number; bound: number }>();
  record(key: string, value: number, bound: number): void {
    const old = this.#worst.get(key);
    if (!old || value / bound > old.value / old.bound) this.#worst.set(key, { value, bound });
  }
  lines(): string[] {
    return [...this.#worst].map(([key, { value, bound }]) => `${key}: worst ${value.toExponential(2)} (bound ${bound.toExponential(2)}, ${((100 * value) / bound).toFixed(0)} %)`);
  }
}

/** The error `fn` throws (fails the test if it throws none, or throws something that is not an Error). */
export function thrown(fn: () => unknown): Error {
  try {
    fn();
  } catch (error) {
    if (error instanceof Error) return error;
    throw new Error(`threw a non-Error: ${String(error)}`);
  }
  throw new Error('did not throw');
}
