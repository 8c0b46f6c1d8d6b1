/**
 * Holroyd's arcball: arcballPoint (sphere inside x² + y² < r²/2, hyperbolic sheet outside, scaled back to length r)
 * and arcballRotation (the shortest rotation taking the direction of m0 to that of m1).
 */

import fc from 'fast-check';
import { glMatrix, quat } from 'gl-matrix';
import { afterAll, describe, expect, it } from 'vitest';
import { arcballPoint, arcballRotation, matVec, quatNorm, quatToMatrix, type Quat, type Vec3 } from '../../../src/math';
import {
  ERROR_BUDGET,
  ErrorLog,
  SQRT1_2,
  cross3,
  dot3,
  logUniform,
  norm3,
  scale3,
  uniform,
  unitVector,
} from './helpers';
import {
  exact,
  geodesicError,
  maxEntryError,
  refAngleBetweenVectors,
  refArcballPoint,
  refAxisAngleToMatrix,
  refMatVec,
  refRotationBetweenVectors,
  toNumber,
  toNumbers,
} from './reference';

glMatrix.setMatrixArrayType(Array);

const log = new ErrorLog();
afterAll(() => log.report('arcball.test.ts'));

const H = SQRT1_2;
const PI = Math.PI;

/** ‖p‖ − r relative to r, in 40 digits. */
function lengthError(p: Vec3, r: number): number {
  const [x, y, z] = p.map(exact) as [ReturnType<typeof exact>, ReturnType<typeof exact>, ReturnType<typeof exact>];
  const n = x.times(x).plus(y.times(y)).plus(z.times(z)).sqrt();
  return toNumber(n.minus(exact(r)).abs().div(exact(r)));
}

/** A point (x, y) with r: x and y uniform in [−3r, 3r] (the window is bigger than the ball). */
const ballInput = (radius: fc.Arbitrary<number>) =>
  fc.tuple(uniform(-3, 3), uniform(-3, 3), radius).map(([a, b, r]) => [a * r, b * r, r] as const);

describe('arcballPoint', () => {
  const k5 = 1 / Math.sqrt(5);
  const k2501 = 1 / Math.sqrt(25.01);
  it.each<{ name: string; x: number; y: number; r: number; p: Vec3 }>([
    { name: 'the centre: the top of the ball', x: 0, y: 0, r: 1, p: [0, 0, 1] },
    { name: 'inside: (0.5, 0) on the sphere', x: 0.5, y: 0, r: 1, p: [0.5, 0, Math.sqrt(0.75)] },
    { name: 'inside: (0, −0.6) on the sphere', x: 0, y: -0.6, r: 1, p: [0, -0.6, 0.8] },
    { name: 'inside: (0.3, 0.4) on the sphere', x: 0.3, y: 0.4, r: 1, p: [0.3, 0.4, Math.sqrt(0.75)] },
    { name: 'inside, r = 10: (−3, −4)', x: -3, y: -4, r: 10, p: [-3, -4, Math.sqrt(75)] },
    // x² + y² = r²/2: sphere and sheet meet, z = r/√2.
    { name: 'on the boundary: (0.5, 0.5)', x: 0.5, y: 0.5, r: 1, p: [0.5, 0.5, H] },
    { name: 'on the boundary, r = 2: (1, 1)', x: 1, y: 1, r: 2, p: [1, 1, Math.SQRT2] },
    // Outside: (x, y, r²/(2d)) scaled to length r.
    { name: 'outside: (1, 0) → (1, 0, 1/2)·2/√5', x: 1, y: 0, r: 1, p: [2 * k5, 0, k5] },
    { name: 'outside: (3, 4) → (3, 4, 0.1)/√25.01', x: 3, y: 4, r: 1, p: [3 * k2501, 4 * k2501, 0.1 * k2501] },
    { name: 'outside, r = 10: (6, 8) → (6, 8, 5)·2/√5', x: 6, y: 8, r: 10, p: [12 * k5, 16 * k5, 10 * k5] },
    // (x, y, r²/(2d)) = (1e6, 0, 5e-7), scaled by r/‖…‖ ≈ 1e-6: z = r³/(2d²).
    { name: 'far outside: (1e6, 0) → (1, 0, 5e-13) to rounding', x: 1e6, y: 0, r: 1, p: [1, 0, 5e-13] },
    { name: 'huge radius 1e200: (0.5e200, 0)', x: 0.5e200, y: 0, r: 1e200, p: [0.5e200, 0, Math.sqrt(0.75) * 1e200] },
    { name: 'tiny radius 1e-200: the centre', x: 0, y: 0, r: 1e-200, p: [0, 0, 1e-200] },
    { name: 'tiny radius 1e-200: (1e-200, 0) outside', x: 1e-200, y: 0, r: 1e-200, p: [2e-200 * k5, 0, 1e-200 * k5] },
  ])('$name', ({ x, y, r, p }) => {
    const got = arcballPoint(x, y, r);
    expect(maxEntryError(got, p) / r).toBeLessThanOrEqual(4.5e-16);
  });

  it.each([
    ['r from 1e-3 to 1e3', logUniform(1e-3, 1e3)],
    ['r from 1e-300 to 1e300', logUniform(1e-300, 1e300)],
  ] as const)('has length r and z > 0, and matches the definition in 40 digits: %s', (name, radius) => {
    fc.assert(
      fc.property(ballInput(radius), ([x, y, r]) => {
        const p = arcballPoint(x, y, r);
        expect(p[2]).toBeGreaterThan(0);
        expect(log.measure(`arcballPoint: |‖p‖ − r|/r, ${name}`, lengthError(p, r), [x, y, r])).toBeLessThanOrEqual(
          2 * Number.EPSILON,
        );
        const error = maxEntryError(p, refArcballPoint(x, y, r)) / r;
        return log.measure(`arcballPoint (per entry, relative to r), ${name}`, error, [x, y, r]) <= 4 * Number.EPSILON;
      }),
      { numRuns: 300 },
    );
  });

  // Slope: moving the mouse by s moves the point by at most √2·s. On the sphere a radial step moves it by s/cos β
  // (β from the top, cos β ≥ 1/√2 inside); on the sheet by (2u)^1.5/(1 + u²)·s with u = r²/(2d²) ≤ 1; both are √2
  // on the circle, and sideways steps move it by at most s.
  const SLOPE = Math.SQRT2;

  it('is continuous across the circle x² + y² = r²/2 where sphere and sheet meet', () => {
    fc.assert(
      fc.property(uniform(-PI, PI), logUniform(1e-3, 1e3), logUniform(1e-15, 1e-6), (phi, r, delta) => {
        const d = r * H; // on the circle
        const inside = arcballPoint((1 - delta) * d * Math.cos(phi), (1 - delta) * d * Math.sin(phi), r);
        const outside = arcballPoint((1 + delta) * d * Math.cos(phi), (1 + delta) * d * Math.sin(phi), r);
        // A step of 2·delta·d across the circle moves the point by at most √2 times that (plus rounding): no jump.
        const jump = norm3([inside[0] - outside[0], inside[1] - outside[1], inside[2] - outside[2]]);
        return jump <= SLOPE * 2 * delta * d * 1.01 + 4e-15 * r;
      }),
      { numRuns: 500 },
    );
  });

  it('moves by at most √2 times the mouse step anywhere', () => {
    fc.assert(
      fc.property(ballInput(fc.constant(1)), uniform(-PI, PI), logUniform(1e-9, 1e-2), ([x, y, r], dir, step) => {
        const p = arcballPoint(x, y, r);
        const q = arcballPoint(x + step * Math.cos(dir), y + step * Math.sin(dir), r);
        return norm3([p[0] - q[0], p[1] - q[1], p[2] - q[2]]) <= SLOPE * step * (1 + 1e-6) + 4e-15;
      }),
      { numRuns: 1000 },
    );
  });
});

describe('arcballRotation', () => {
  const c8 = Math.cos(PI / 8), s8 = Math.sin(PI / 8);
  const c38 = Math.cos((3 * PI) / 8), s38 = Math.sin((3 * PI) / 8);
  it.each<{ name: string; m0: Vec3; m1: Vec3; q: Quat }>([
    { name: 'x → y: 90° about z', m0: [1, 0, 0], m1: [0, 1, 0], q: [H, 0, 0, H] },
    { name: 'y → z: 90° about x', m0: [0, 1, 0], m1: [0, 0, 1], q: [H, H, 0, 0] },
    { name: 'z → x: 90° about y', m0: [0, 0, 1], m1: [1, 0, 0], q: [H, 0, H, 0] },
    { name: 'z → y (lengths 5 and 3): 90° about −x', m0: [0, 0, 5], m1: [0, 3, 0], q: [H, -H, 0, 0] },
    { name: 'x → (1, 1, 0): 45° about z', m0: [1, 0, 0], m1: [1, 1, 0], q: [c8, 0, 0, s8] },
    { name: 'x → (−1, 1, 0): 135° about z', m0: [1, 0, 0], m1: [-1, 1, 0], q: [c38, 0, 0, s38] },
    { name: 'parallel: identity', m0: [1, 0, 0], m1: [2, 0, 0], q: [1, 0, 0, 0] },
    { name: 'parallel, not unit: identity', m0: [1, 2, 3], m1: [2, 4, 6], q: [1, 0, 0, 0] },
    { name: 'the same point: identity', m0: [0.3, -0.4, 0.5], m1: [0.3, -0.4, 0.5], q: [1, 0, 0, 0] },
    { name: 'tiny points 1e-200: x → y', m0: [1e-200, 0, 0], m1: [0, 1e-200, 0], q: [H, 0, 0, H] },
    { name: 'huge points 1e200: x → z, 90° about −y', m0: [1e200, 0, 0], m1: [0, 0, 1e200], q: [H, 0, -H, 0] },
    { name: 'mixed 1e-200 and 1e200: x → y', m0: [1e-200, 0, 0], m1: [0, 1e200, 0], q: [H, 0, 0, H] },
  ])('$name', ({ m0, m1, q }) => {
    expect(arcballRotation(m0, m1)).toBeCloseToEntries(q, 2.3e-16);
  });

  it.each<{ m0: Vec3; m1: Vec3 }>([
    { m0: [0, 0, 1], m1: [0, 0, -1] },
    { m0: [1, 0, 0], m1: [-3, 0, 0] },
    { m0: [1, 2, 3], m1: [-2, -4, -6] },
    { m0: [1e-200, -1e-200, 0], m1: [-1e200, 1e200, 0] },
  ])('opposite $m0 → $m1: a half turn about an axis perpendicular to m0', ({ m0, m1 }) => {
    const q = arcballRotation(m0, m1);
    expect(q[0]).toBe(0);
    expect(Math.abs(quatNorm(q) - 1)).toBeLessThanOrEqual(2.3e-16);
    const axis: Vec3 = [q[1], q[2], q[3]];
    expect(Math.abs(dot3(axis, scale3(m0, 1 / norm3(m0))))).toBeLessThanOrEqual(2.3e-16);
  });

  /** m1 = the exact rotation of m0 by `angle` about a direction perpendicular to it, rounded to float64. */
  const pairAtAngle = (angle: fc.Arbitrary<number>) =>
    fc
      .tuple(unitVector, unitVector, angle, logUniform(1e-150, 1e150), logUniform(1e-150, 1e150))
      .filter(([u, w]) => norm3(cross3(u, w)) > 0.1)
      .map(([u, w, a, s0, s1]) => {
        const m1 = toNumbers(refMatVec(refAxisAngleToMatrix(cross3(u, w), a), u)) as unknown as Vec3;
        return { m0: scale3(u, s0), m1: scale3(m1, s1), u, a };
      });

  const angleClasses = {
    'small, 1e-12 … 1e-3': logUniform(1e-12, 1e-3),
    'random in [0, π − 1e-3]': uniform(0, PI - 1e-3),
    'near π, π − (1e-12 … 1e-3)': logUniform(1e-12, 1e-3).map((d) => PI - d),
  } as const;

  it('is within the budget (geodesic angle) of the exact rotation near angle 0 (1e-12 … 1e-3), any lengths', () => {
    fc.assert(
      fc.property(pairAtAngle(angleClasses['small, 1e-12 … 1e-3']), ({ m0, m1 }) => {
        const error = geodesicError(arcballRotation(m0, m1), refRotationBetweenVectors(m0, m1));
        return log.measure('arcballRotation, small angles 1e-12 … 1e-3 (geodesic)', error, [m0, m1]) <= ERROR_BUDGET;
      }),
    );
  });

  it.each(Object.keys(angleClasses) as (keyof typeof angleClasses)[])(
    'turns by the angle between m0 and m1, within the budget: %s',
    (cls) => {
      fc.assert(
        fc.property(pairAtAngle(angleClasses[cls]), ({ m0, m1 }) => {
          const q = arcballRotation(m0, m1);
          expect(Math.abs(quatNorm(q) - 1)).toBeLessThanOrEqual(2.3e-16);
          expect(q[0]).toBeGreaterThanOrEqual(0);
          const angle = 2 * Math.atan2(Math.hypot(q[1], q[2], q[3]), q[0]);
          const error = Math.abs(angle - refAngleBetweenVectors(m0, m1));
          return log.measure(`arcballRotation: angle, ${cls}`, error, [m0, m1]) <= ERROR_BUDGET;
        }),
      );
    },
  );

  it.each(Object.keys(angleClasses) as (keyof typeof angleClasses)[])(
    'rotates m0 onto the direction of m1, about an axis perpendicular to both: %s',
    (cls) => {
      fc.assert(
        fc.property(pairAtAngle(angleClasses[cls]), ({ m0, m1 }) => {
          const q = arcballRotation(m0, m1);
          const u0 = scale3(m0, 1 / norm3(m0));
          const u1 = scale3(m1, 1 / norm3(m1));
          const residual = maxEntryError(matVec(quatToMatrix(q), u0), u1);
          // The axis is m0 × m1, whose direction float64 knows to about 1e-16/sin(angle): near π that is all the
          // accuracy there is (the inputs themselves only fix the axis that well).
          const sinAngle = Math.sin(refAngleBetweenVectors(m0, m1));
          log.measure(`arcballRotation: |R·m0 − m1| (unit), ${cls}`, residual, [m0, m1]);
          log.measure(`arcballRotation: |R·m0 − m1|·sin(angle), ${cls}`, residual * sinAngle, [m0, m1]);
          const axis: Vec3 = [q[1], q[2], q[3]];
          const bound = Math.max(ERROR_BUDGET, ERROR_BUDGET / sinAngle);
          expect(Math.abs(dot3(axis, u0))).toBeLessThanOrEqual(bound);
          expect(Math.abs(dot3(axis, u1))).toBeLessThanOrEqual(bound);
          return residual <= bound;
        }),
      );
    },
  );

  it('does not depend on the lengths of m0 and m1 (1e-150 … 1e150)', () => {
    fc.assert(
      fc.property(unitVector, unitVector, logUniform(1e-150, 1e150), logUniform(1e-150, 1e150), (a, b, s, t) => {
        fc.pre(dot3(a, b) > -0.99);
        expect(arcballRotation(scale3(a, s), scale3(b, t))).toBeSameRotationAs(arcballRotation(a, b), 1e-15);
      }),
      { numRuns: 300 },
    );
  });

  // gl-matrix's rotationTo keeps a × b in a scratch vector made by vec3.create() when the module loads, before
  // setMatrixArrayType(Array) can run: a Float32Array. So it agrees only to float32 precision (≈ 6e-8 relative).
  it('agrees with gl-matrix quat.rotationTo on unit vectors 0.01 … 3.1 rad apart, to float32 precision', () => {
    fc.assert(
      fc.property(unitVector, unitVector, (a, b) => {
        const angle = Math.acos(Math.max(-1, Math.min(1, dot3(a, b))));
        fc.pre(angle > 0.01 && angle < 3.1);
        const gl = quat.rotationTo(quat.create(), [...a], [...b]) as number[];
        const glQuat: Quat = [gl[3]!, gl[0]!, gl[1]!, gl[2]!];
        const difference = maxEntryError(arcballRotation(a, b), glQuat);
        log.measure('gl-matrix quat.rotationTo vs arcballRotation (per component)', difference, [a, b]);
        return difference <= 1e-6;
      }),
      { numRuns: 500 },
    );
  });
});
