/**
 * Shared test helpers for tests/unit/math: a custom matcher that treats q and −q as the same rotation, fast-check
 * arbitraries for random rotations and for each hard class of input, and a log of the worst errors measured.
 *
 * Error budget: every function must be within ERROR_BUDGET (4e-15) of the 40-digit reference (./reference.ts), as a
 * per-entry absolute error for matrices and as a geodesic angle in radians for rotations given any other way.
 */

import fc from 'fast-check';
import { expect, vi } from 'vitest';
import type { Mat3, Quat, Vec3 } from '../../../src/math';
import { geodesicError, maxEntryError, type DQuat } from './reference';

/** Worst-case error allowed against the high-precision reference (radians, or per matrix entry). */
export const ERROR_BUDGET = 4e-15;

/** Agreement required with gl-matrix and three.js on well-conditioned inputs. */
export const LIBRARY_TOLERANCE = 1e-12;

/** The 40-digit reference is slow (≈0.2–1 ms per sine or atan2): properties that use it get more than 5 s. */
vi.setConfig({ testTimeout: 30_000 });

/** One seed for the whole suite, so that every run checks the same cases; numRuns is set per property. */
fc.configureGlobal({ seed: 0x5eed_a4cb, numRuns: 200 });

// ---------------------------------------------------------------------------------------------------------------------
// Matchers

interface RotationMatchers<R = unknown> {
  /** Same rotation as `expected` (q and −q are equal): geodesic angle ≤ tolerance, measured in 40 digits. */
  toBeSameRotationAs: (expected: Quat | DQuat, tolerance?: number) => R;
  /** Every entry within `tolerance` (absolute) of `expected`, and the same length. */
  toBeCloseToEntries: (expected: readonly number[], tolerance?: number) => R;
}

declare module 'vitest' {
  interface Matchers<T = any> extends RotationMatchers<T> {}
}

function format(v: readonly number[]): string {
  return `[${v.map((x) => String(x)).join(', ')}]`;
}

expect.extend({
  toBeSameRotationAs(received: Quat, expected: Quat | DQuat, tolerance = 1e-15) {
    const angle = geodesicError(received, expected);
    return {
      pass: angle <= tolerance,
      message: () =>
        `expected ${format(received)} ${this.isNot ? 'not ' : ''}to be the same rotation as ${format(expected.map(Number))} ` +
        `(up to sign), within ${tolerance} rad; the angle between them is ${angle}`,
    };
  },
  toBeCloseToEntries(received: readonly number[], expected: readonly number[], tolerance = 1e-15) {
    const error = received.length === expected.length ? maxEntryError(received, expected) : Infinity;
    return {
      pass: error <= tolerance,
      message: () =>
        `expected ${format(received)} ${this.isNot ? 'not ' : ''}to be within ${tolerance} of ${format(expected)} ` +
        `entry by entry; the largest difference is ${error}`,
    };
  },
});

// ---------------------------------------------------------------------------------------------------------------------
// Small float helpers (independent of src/math)

export const SQRT1_2 = Math.SQRT1_2;

export function scale3(v: Vec3, k: number): Vec3 {
  return [v[0] * k, v[1] * k, v[2] * k];
}

export function negQuat(q: Quat): Quat {
  return [-q[0], -q[1], -q[2], -q[3]];
}

export function norm3(v: Vec3): number {
  return Math.hypot(v[0], v[1], v[2]);
}

export function dot3(a: Vec3, b: Vec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

export function cross3(a: Vec3, b: Vec3): Vec3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

/** Largest entrywise |MᵀM − I|. */
export function orthonormalityError(m: Mat3): number {
  let worst = 0;
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      let s = 0;
      for (let k = 0; k < 3; k++) s += m[3 * k + i]! * m[3 * k + j]!;
      worst = Math.max(worst, Math.abs(s - (i === j ? 1 : 0)));
    }
  }
  return worst;
}

export function det3(m: Mat3): number {
  const [a, b, c, d, e, f, g, h, i] = m;
  return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
}

/** The difference of two angles reduced to (−π, π], for comparing angles that may differ by 2π. */
export function angleDifference(a: number, b: number): number {
  const d = (a - b) % (2 * Math.PI);
  return d > Math.PI ? d - 2 * Math.PI : d <= -Math.PI ? d + 2 * Math.PI : d;
}

// ---------------------------------------------------------------------------------------------------------------------
// Arbitraries

/**
 * Uniform in [lo, hi]. (fc.double is uniform over the float64 bit patterns, so most of its values are tiny; it is
 * used below only as a source of edge values: subnormals, ±0, the ends of the range.)
 */
export function uniform(lo: number, hi: number): fc.Arbitrary<number> {
  return fc.maxSafeNat().map((n) => Math.min(hi, lo + (hi - lo) * (n / 2 ** 53)));
}

/** Log-uniform in [lo, hi] (both > 0): every decade equally likely. */
export function logUniform(lo: number, hi: number): fc.Arbitrary<number> {
  return uniform(Math.log(lo), Math.log(hi)).map((t) => Math.min(hi, Math.max(lo, Math.exp(t))));
}

/** Mostly uniform in [lo, hi], sometimes an edge value of fc.double in the same range. */
function uniformWithEdges(lo: number, hi: number): fc.Arbitrary<number> {
  return fc.oneof(
    { weight: 5, arbitrary: uniform(lo, hi) },
    { weight: 1, arbitrary: fc.double({ min: lo, max: hi, noNaN: true }) },
  );
}

const coordinate = uniformWithEdges(-1, 1);

/**
 * A direction: a random float vector of length ≥ 0.1, not normalized (the code under test normalizes; the reference
 * normalizes the exact float values). Now and then an axis-aligned or diagonal direction, where many entries are 0.
 */
export const direction: fc.Arbitrary<Vec3> = fc.oneof(
  { weight: 8, arbitrary: fc.tuple(coordinate, coordinate, coordinate).filter((v) => norm3(v) >= 0.1) },
  {
    weight: 1,
    arbitrary: fc.constantFrom<Vec3>([1, 0, 0], [0, 1, 0], [0, 0, 1], [-1, 0, 0], [1, 1, 0], [0, -1, 1], [1, 1, 1]),
  },
);

/** A unit vector (normalized in float64, so ‖u‖ = 1 to about 1e-16). */
export const unitVector: fc.Arbitrary<Vec3> = direction.map((v) => scale3(v, 1 / norm3(v)));

/** A non-unit axis: a direction scaled by 1e-150 … 1e150. */
export const scaledAxis: fc.Arbitrary<Vec3> = fc
  .tuple(direction, logUniform(1e-150, 1e150))
  .map(([v, s]) => scale3(v, s));

/** A scale factor for non-unit quaternions. */
export const quatScale = logUniform(1e-150, 1e150);

/** The angle classes the error budget is checked on (radians). */
export const angleClasses = {
  'random in [0, π]': uniformWithEdges(0, Math.PI),
  'small, 1e-12 … 1e-3': logUniform(1e-12, 1e-3),
  'near π, π − (1e-12 … 1e-3)': logUniform(1e-12, 1e-3).map((d) => Math.PI - d),
  'exactly Math.PI': fc.constant(Math.PI),
  'more than a turn, 10 … 30': uniform(10, 30),
  'negative, −π … 0': uniformWithEdges(-Math.PI, 0),
} as const satisfies Record<string, fc.Arbitrary<number>>;

export type AngleClass = keyof typeof angleClasses;

export const angleClassNames = Object.keys(angleClasses) as AngleClass[];

/**
 * A random rotation as a float64 quaternion of norm ≈ 1 (a 4-vector from the cube, normalized: every direction in 4D
 * occurs, though not uniformly). Also the exact half turns (w = 0) and the identity now and then.
 */
export const unitQuat: fc.Arbitrary<Quat> = fc.oneof(
  {
    weight: 10,
    arbitrary: fc
      .tuple(coordinate, coordinate, coordinate, coordinate)
      .filter((q) => Math.hypot(...q) >= 0.1)
      .map((q): Quat => {
        const n = Math.hypot(...q);
        return [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
      }),
  },
  { weight: 1, arbitrary: unitVector.map((u): Quat => [0, u[0], u[1], u[2]]) },
  { weight: 1, arbitrary: fc.constant<Quat>([1, 0, 0, 0]) },
);

/** A rotation with an angle from the given class, as a float64 quaternion (cos(a/2), sin(a/2)·u). */
export function quatWithAngle(angle: fc.Arbitrary<number>): fc.Arbitrary<Quat> {
  return fc.tuple(unitVector, angle).map(([u, a]): Quat => {
    const s = Math.sin(a / 2);
    return [Math.cos(a / 2), s * u[0], s * u[1], s * u[2]];
  });
}

/** Random Euler angles, phi and psi in [−π, π], theta in [−π/2, π/2]. */
export const eulerAngles = fc.record({
  phi: uniformWithEdges(-Math.PI, Math.PI),
  theta: uniformWithEdges(-Math.PI / 2, Math.PI / 2),
  psi: uniformWithEdges(-Math.PI, Math.PI),
});

/**
 * Euler angles near gimbal lock: theta = ±(π/2 − δ) with δ = 0 or log-uniform in [1e-17, 1e-6], so cos theta runs from
 * 6e-17 (Math.PI/2 itself) to 1e-6.
 */
export const gimbalEulerAngles = fc.record({
  phi: uniformWithEdges(-Math.PI, Math.PI),
  theta: fc
    .tuple(fc.oneof(fc.constant(0), logUniform(1e-17, 1e-6)), fc.boolean())
    .map(([d, up]) => (up ? Math.PI / 2 - d : -Math.PI / 2 + d)),
  psi: uniformWithEdges(-Math.PI, Math.PI),
});

/** Any 9 finite numbers in [−2, 2]. */
export const anyMatrix: fc.Arbitrary<Mat3> = fc
  .array(uniformWithEdges(-2, 2), { minLength: 9, maxLength: 9 })
  .map((a) => a as unknown as Mat3);

// ---------------------------------------------------------------------------------------------------------------------
// Error log

/**
 * The worst error measured per function and input class. `measure` records an error and returns it, so a property
 * can both record and assert. With MATH_ERROR_REPORT=1 in the environment, `report()` prints the table.
 */
export class ErrorLog {
  private readonly worst = new Map<string, { error: number; input: string }>();

  measure(name: string, error: number, input?: unknown): number {
    const previous = this.worst.get(name);
    if (previous === undefined || !(error <= previous.error)) {
      this.worst.set(name, { error, input: input === undefined ? '' : JSON.stringify(input) });
    }
    return error;
  }

  get(name: string): number {
    const entry = this.worst.get(name);
    if (entry === undefined) throw new Error(`ErrorLog: nothing measured for ${name}`);
    return entry.error;
  }

  report(title: string): void {
    if (process.env['MATH_ERROR_REPORT'] === undefined) return;
    const lines = [...this.worst.entries()].map(
      ([name, { error, input }]) => `  ${name.padEnd(64)} ${error.toExponential(2)}   ${input.slice(0, 160)}`,
    );
    console.log(`worst errors, ${title}:\n${lines.join('\n')}`);
  }
}

export { geodesicError, maxEntryError };
