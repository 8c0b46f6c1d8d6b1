/**
 * Euler angles: eulerToMatrix, eulerToQuat, matrixToEuler, quatToEuler, the seed's functions.
 * R = Rz(psi)·Ry(theta)·Rx(phi): turn by phi about x, then theta about y, then psi about z (fixed axes), radians.
 * They are the 'xyz' case of the 24 sequences (./eulerSequence.test.ts), and give the seed's numbers bit for bit.
 */

import fc from 'fast-check';
import { Euler as ThreeEuler, Matrix4, Quaternion } from 'three';
import { afterAll, describe, expect, it } from 'vitest';
import {
  GIMBAL_LOCK_COS,
  eulerSequenceToMatrix,
  eulerSequenceToQuat,
  eulerToMatrix,
  eulerToQuat,
  matrixToEuler,
  matrixToEulerSequence,
  quatToEuler,
  quatToEulerSequence,
  quatToMatrix,
  type Euler,
  type EulerSolutions,
  type Mat3,
  type Quat,
  type Vec3,
} from '../../../src/math';
import {
  ERROR_BUDGET,
  ErrorLog,
  LIBRARY_TOLERANCE,
  SQRT1_2,
  angleDifference,
  eulerAngles,
  gimbalEulerAngles,
  logUniform,
  uniform,
  unitQuat,
} from './helpers';
import { geodesicError, maxEntryError, refEulerToMatrix, refEulerToQuat, refQuatToMatrix, roundMat3 } from './reference';

const log = new ErrorLog();
afterAll(() => log.report('euler.test.ts'));

const H = SQRT1_2;
const PI = Math.PI;
const I: Mat3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];
const X90: Mat3 = [1, 0, 0, 0, 0, -1, 0, 1, 0];
const Y90: Mat3 = [0, 0, 1, 0, 1, 0, -1, 0, 0];
const Z90: Mat3 = [0, -1, 0, 1, 0, 0, 0, 0, 1];
const CYCLE: Mat3 = [0, 0, 1, 1, 0, 0, 0, 1, 0]; // 120° about (1,1,1) = Rz(90°)·Rx(90°)
const X180: Mat3 = [1, 0, 0, 0, -1, 0, 0, 0, -1];
const Z180: Mat3 = [-1, 0, 0, 0, -1, 0, 0, 0, 1];
const C30 = Math.sqrt(3) / 2; // cos 30°

const e = (phi: number, theta: number, psi: number): Euler => ({ phi, theta, psi });

/** Both solutions must reproduce m: the largest entry error of the exact matrices of the float angles. */
function reproductionError(m: Mat3, result: EulerSolutions): number {
  return Math.max(...result.solutions.map((s) => maxEntryError(m, refEulerToMatrix(s))));
}

function expectAnglesInRange(result: EulerSolutions): void {
  const [first, second] = result.solutions;
  expect(Math.abs(first.theta)).toBeLessThanOrEqual(PI / 2);
  for (const s of result.solutions) {
    for (const a of [s.phi, s.theta, s.psi]) {
      expect(a).toBeGreaterThan(-PI);
      expect(a).toBeLessThanOrEqual(PI);
    }
  }
  // The second branch has theta on the other side: π − theta (wrapped).
  expect(Math.abs(angleDifference(second.theta, PI - first.theta))).toBeLessThanOrEqual(1e-15);
}

describe('eulerToMatrix', () => {
  it.each<{ name: string; angles: Euler; m: Mat3 }>([
    { name: 'all zero: identity', angles: e(0, 0, 0), m: I },
    { name: 'phi = 90°: Rx(90°)', angles: e(PI / 2, 0, 0), m: X90 },
    { name: 'theta = 90°: Ry(90°)', angles: e(0, PI / 2, 0), m: Y90 },
    { name: 'psi = 90°: Rz(90°)', angles: e(0, 0, PI / 2), m: Z90 },
    { name: 'phi = 180°: Rx(180°)', angles: e(PI, 0, 0), m: X180 },
    { name: 'psi = −180°: Rz(180°)', angles: e(0, 0, -PI), m: Z180 },
    { name: 'psi = 90° after phi = 90°: Rz·Rx = 120° about (1,1,1)', angles: e(PI / 2, 0, PI / 2), m: CYCLE },
    // The order matters: x first, then y, then z (about the fixed axes).
    { name: 'phi = theta = 90°: Ry(90°)·Rx(90°)', angles: e(PI / 2, PI / 2, 0), m: [0, 1, 0, 0, 0, -1, -1, 0, 0] },
    { name: 'theta = psi = 90°: Rz(90°)·Ry(90°)', angles: e(0, PI / 2, PI / 2), m: [0, -1, 0, 0, 0, 1, -1, 0, 0] },
    { name: 'psi = 30°: Rz(30°)', angles: e(0, 0, PI / 6), m: [C30, -0.5, 0, 0.5, C30, 0, 0, 0, 1] },
    { name: 'phi = −30°: Rx(−30°)', angles: e(-PI / 6, 0, 0), m: [1, 0, 0, 0, C30, 0.5, 0, -0.5, C30] },
    { name: 'a full turn in each angle: identity', angles: e(2 * PI, -2 * PI, 2 * PI), m: I },
  ])('$name', ({ angles, m }) => {
    expect(eulerToMatrix(angles)).toBeCloseToEntries(m, 1e-15);
  });

  it.each([
    ['random angles', eulerAngles],
    ['near gimbal lock', gimbalEulerAngles],
    ['any angles in ±30 rad', fc.record({ phi: uniform(-30, 30), theta: uniform(-30, 30), psi: uniform(-30, 30) })],
  ] as const)('is within the budget per entry: %s', (name, angles) => {
    fc.assert(
      fc.property(angles, (a) => {
        const error = maxEntryError(eulerToMatrix(a), refEulerToMatrix(a));
        return log.measure(`eulerToMatrix, ${name}`, error, a) <= ERROR_BUDGET;
      }),
    );
  });

  it('agrees with three.js Euler order ZYX (x = phi, y = theta, z = psi)', () => {
    fc.assert(
      fc.property(eulerAngles, (a) => {
        const el = new Matrix4().makeRotationFromEuler(new ThreeEuler(a.phi, a.theta, a.psi, 'ZYX')).elements;
        // three.js stores column-major: entry (row i, column j) is elements[4j + i].
        const three = [el[0]!, el[4]!, el[8]!, el[1]!, el[5]!, el[9]!, el[2]!, el[6]!, el[10]!];
        log.measure('three.js makeRotationFromEuler ZYX (per entry, vs exact)', maxEntryError(three, refEulerToMatrix(a)), a);
        return maxEntryError(eulerToMatrix(a), three) <= LIBRARY_TOLERANCE;
      }),
      { numRuns: 200 },
    );
  });
});

describe('eulerToQuat', () => {
  it.each<{ name: string; angles: Euler; q: Quat }>([
    { name: 'all zero: identity', angles: e(0, 0, 0), q: [1, 0, 0, 0] },
    { name: 'phi = 90°', angles: e(PI / 2, 0, 0), q: [H, H, 0, 0] },
    { name: 'theta = 90°', angles: e(0, PI / 2, 0), q: [H, 0, H, 0] },
    { name: 'psi = 90°', angles: e(0, 0, PI / 2), q: [H, 0, 0, H] },
    { name: 'psi = −90°', angles: e(0, 0, -PI / 2), q: [H, 0, 0, -H] },
    { name: 'phi = 180°', angles: e(PI, 0, 0), q: [0, 1, 0, 0] },
    { name: 'phi = psi = 90°: 120° about (1,1,1)', angles: e(PI / 2, 0, PI / 2), q: [0.5, 0.5, 0.5, 0.5] },
  ])('$name', ({ angles, q }) => {
    expect(eulerToQuat(angles)).toBeCloseToEntries(q, 2.3e-16);
  });

  it.each([
    ['random angles', eulerAngles],
    ['near gimbal lock', gimbalEulerAngles],
  ] as const)('is within the budget (geodesic angle) and the same rotation as eulerToMatrix: %s', (name, angles) => {
    fc.assert(
      fc.property(angles, (a) => {
        const q = eulerToQuat(a);
        expect(maxEntryError(quatToMatrix(q), eulerToMatrix(a))).toBeLessThanOrEqual(2e-15);
        const error = geodesicError(q, refEulerToQuat(a));
        return log.measure(`eulerToQuat, ${name}`, error, a) <= ERROR_BUDGET;
      }),
    );
  });

  it('agrees with three.js Quaternion.setFromEuler, order ZYX, up to sign', () => {
    fc.assert(
      fc.property(eulerAngles, (a) => {
        const t = new Quaternion().setFromEuler(new ThreeEuler(a.phi, a.theta, a.psi, 'ZYX'));
        expect(eulerToQuat(a)).toBeSameRotationAs([t.w, t.x, t.y, t.z], LIBRARY_TOLERANCE);
      }),
    );
  });
});

describe('matrixToEuler', () => {
  it.each<{ name: string; m: Mat3; first: Euler; second: Euler }>([
    { name: 'identity', m: I, first: e(0, 0, 0), second: e(PI, PI, PI) },
    { name: 'Rx(90°)', m: X90, first: e(PI / 2, 0, 0), second: e(-PI / 2, PI, PI) },
    { name: 'Rz(90°)', m: Z90, first: e(0, 0, PI / 2), second: e(PI, PI, -PI / 2) },
    { name: '120° about (1,1,1) = Rz(90°)·Rx(90°)', m: CYCLE, first: e(PI / 2, 0, PI / 2), second: e(-PI / 2, PI, -PI / 2) },
    { name: 'Rx(180°): phi = π, not −π', m: X180, first: e(PI, 0, 0), second: e(0, PI, PI) },
    { name: 'Rz(180°): psi = π, not −π', m: Z180, first: e(0, 0, PI), second: e(PI, PI, 0) },
    { name: 'Rz(30°)', m: [C30, -0.5, 0, 0.5, C30, 0, 0, 0, 1], first: e(0, 0, PI / 6), second: e(PI, PI, PI / 6 - PI) },
  ])('$name', ({ m, first, second }) => {
    const result = matrixToEuler(m);
    expect(result.gimbalLock).toBe(false);
    const [s0, s1] = result.solutions;
    for (const [got, want] of [
      [s0, first],
      [s1, second],
    ] as const) {
      expect(got.phi).toBeCloseTo(want.phi, 15);
      expect(got.theta).toBeCloseTo(want.theta, 15);
      expect(got.psi).toBeCloseTo(want.psi, 15);
    }
    expectAnglesInRange(result);
  });

  // At gimbal lock only phi − psi (theta = +90°) or phi + psi (theta = −90°) is determined; phi = 0 is reported.
  it.each<{ name: string; m: Mat3; theta: number; psi: number }>([
    { name: 'Ry(90°)', m: Y90, theta: PI / 2, psi: 0 },
    { name: 'Ry(−90°)', m: [0, 0, -1, 0, 1, 0, 1, 0, 0], theta: -PI / 2, psi: 0 },
    { name: 'Rz(30°)·Ry(90°)', m: [0, -0.5, C30, 0, C30, 0.5, -1, 0, 0], theta: PI / 2, psi: PI / 6 },
    { name: 'Rz(90°)·Ry(90°)', m: [0, -1, 0, 0, 0, 1, -1, 0, 0], theta: PI / 2, psi: PI / 2 },
    { name: 'Ry(90°)·Rx(90°) (the same rotation as psi = −90°)', m: [0, 1, 0, 0, 0, -1, -1, 0, 0], theta: PI / 2, psi: -PI / 2 },
    { name: 'Rz(30°)·Ry(−90°)', m: [0, -0.5, -C30, 0, C30, -0.5, 1, 0, 0], theta: -PI / 2, psi: PI / 6 },
  ])('gimbal lock: $name', ({ m, theta, psi }) => {
    const result = matrixToEuler(m);
    expect(result.gimbalLock).toBe(true);
    const [first] = result.solutions;
    expect(first.phi).toBe(0);
    expect(first.theta).toBeCloseTo(theta, 15);
    expect(first.psi).toBeCloseTo(psi, 15);
    expect(reproductionError(m, result)).toBeLessThanOrEqual(ERROR_BUDGET);
    expectAnglesInRange(result);
  });

  it.each<{ cosTheta: number; gimbalLock: boolean }>([
    { cosTheta: 0, gimbalLock: true },
    { cosTheta: 1e-12, gimbalLock: true },
    { cosTheta: 0.5e-9, gimbalLock: true },
    { cosTheta: 0.99e-9, gimbalLock: true },
    { cosTheta: 1.01e-9, gimbalLock: false },
    { cosTheta: 2e-9, gimbalLock: false },
    { cosTheta: 1e-6, gimbalLock: false },
  ])(`gimbalLock is $gimbalLock for cos theta = $cosTheta (threshold ${GIMBAL_LOCK_COS})`, ({ cosTheta, gimbalLock }) => {
    // Ry(theta) with sin theta = ±√(1 − cos²), rounded: cos theta = ‖(r32, r33)‖ = |r33|.
    for (const sign of [1, -1]) {
      const s = sign * Math.sqrt(1 - cosTheta * cosTheta);
      const m: Mat3 = [cosTheta, 0, s, 0, 1, 0, -s, 0, cosTheta];
      const result = matrixToEuler(m);
      expect(result.gimbalLock).toBe(gimbalLock);
      expect(reproductionError(m, result)).toBeLessThanOrEqual(ERROR_BUDGET);
    }
  });

  it.each([
    ['random angles', eulerAngles, 100],
    ['near gimbal lock, cos theta 6e-17 … 1e-6', gimbalEulerAngles, 200],
  ] as const)('both solutions reproduce m within the budget per entry: %s', (name, angles, numRuns) => {
    fc.assert(
      fc.property(angles, (a) => {
        const m = roundMat3(refEulerToMatrix(a));
        const result = matrixToEuler(m);
        expectAnglesInRange(result);
        const error = reproductionError(m, result);
        return log.measure(`matrixToEuler (reproduces m), ${name}`, error, a) <= ERROR_BUDGET;
      }),
      { numRuns },
    );
  });

  it('both solutions reproduce m exactly at gimbal lock (r31 = ∓1, r32 = r33 = 0) within the budget', () => {
    fc.assert(
      fc.property(uniform(-PI, PI), fc.boolean(), (a, up) => {
        const c = Math.cos(a), s = Math.sin(a);
        // theta = +90°: [[0, sin(phi − psi), cos(phi − psi)], [0, cos(phi − psi), −sin(phi − psi)], [−1, 0, 0]];
        // theta = −90°: [[0, −sin(phi + psi), −cos(phi + psi)], [0, cos(phi + psi), −sin(phi + psi)], [1, 0, 0]].
        const m: Mat3 = up ? [0, s, c, 0, c, -s, -1, 0, 0] : [0, -s, -c, 0, c, -s, 1, 0, 0];
        const result = matrixToEuler(m);
        expect(result.gimbalLock).toBe(true);
        expect(result.solutions[0].theta).toBe(up ? PI / 2 : -PI / 2);
        expectAnglesInRange(result);
        const error = reproductionError(m, result);
        return log.measure('matrixToEuler (reproduces m), exactly at gimbal lock', error, [a, up]) <= ERROR_BUDGET;
      }),
    );
  });

  it('reports gimbalLock exactly when |cos theta| ≤ 1e-9', () => {
    const nearLock = fc.record({
      phi: uniform(-PI, PI),
      theta: fc.tuple(logUniform(1e-12, 1e-6), fc.boolean()).map(([d, up]) => (up ? PI / 2 - d : -PI / 2 + d)),
      psi: uniform(-PI, PI),
    });
    fc.assert(
      fc.property(nearLock, (a) => {
        const cosTheta = Math.cos(a.theta);
        fc.pre(Math.abs(cosTheta - GIMBAL_LOCK_COS) > 1e-14); // the matrix only knows cos theta to rounding
        const m = roundMat3(refEulerToMatrix(a));
        const result = matrixToEuler(m);
        expect(result.gimbalLock).toBe(cosTheta <= GIMBAL_LOCK_COS);
        expect(Math.abs(Math.cos(result.solutions[0].theta) - cosTheta)).toBeLessThanOrEqual(1e-15);
      }),
      { numRuns: 300 },
    );
  });

  it('gives back the angles away from gimbal lock (|theta| ≤ 90° − 0.06°), up to 2π', () => {
    const principal = fc.record({
      phi: uniform(-PI, PI),
      theta: uniform(-PI / 2 + 1e-3, PI / 2 - 1e-3),
      psi: uniform(-PI, PI),
    });
    fc.assert(
      fc.property(principal, (a) => {
        const [first] = matrixToEuler(eulerToMatrix(a)).solutions;
        // phi and psi are conditioned like 1/cos theta ≤ 1e3.
        expect(Math.abs(angleDifference(first.phi, a.phi))).toBeLessThanOrEqual(1e-12);
        expect(Math.abs(first.theta - a.theta)).toBeLessThanOrEqual(1e-15);
        expect(Math.abs(angleDifference(first.psi, a.psi))).toBeLessThanOrEqual(1e-12);
      }),
      { numRuns: 1000 },
    );
  });

  it('agrees with three.js Euler.setFromRotationMatrix, order ZYX, away from gimbal lock (|theta| ≤ 89.4°)', () => {
    const away = fc.record({ phi: uniform(-PI, PI), theta: uniform(-1.56, 1.56), psi: uniform(-PI, PI) });
    fc.assert(
      fc.property(away, (a) => {
        const m = eulerToMatrix(a);
        // Row-major m into three.js's Matrix4.set, which takes row-major arguments.
        const m4 = new Matrix4().set(m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1);
        const three = new ThreeEuler().setFromRotationMatrix(m4, 'ZYX');
        const [first] = matrixToEuler(m).solutions;
        // three.js uses asin(−r31) for theta: error about 1e-16/cos theta ≤ 1e-14 here.
        expect(Math.abs(angleDifference(first.phi, three.x))).toBeLessThanOrEqual(LIBRARY_TOLERANCE);
        expect(Math.abs(first.theta - three.y)).toBeLessThanOrEqual(LIBRARY_TOLERANCE);
        expect(Math.abs(angleDifference(first.psi, three.z))).toBeLessThanOrEqual(LIBRARY_TOLERANCE);
      }),
      { numRuns: 500 },
    );
  });
});

describe('matrixToEuler keeps its digits near gimbal lock, where three.js (asin(−r31)) loses them', () => {
  // theta = 90° − δ, δ from 1e-7 to 1e-5 (cos theta = δ, far above our 1e-9 gimbal-lock threshold). three.js calls
  // |r31| ≥ 0.9999999 (within 4.5e-4 rad of ±90°) gimbal lock and sets phi = 0 there, so it misses m by up to about
  // 2δ: the entries cos theta·sin phi etc. it drops. (Below that threshold its asin(−r31) still costs 1e-16/cos theta.)
  it('reproduces m within the budget while three.js Euler.setFromRotationMatrix is off by more than 1e-7', () => {
    const nearLock = fc.record({
      phi: uniform(-PI, PI),
      theta: logUniform(1e-7, 1e-5).map((d) => PI / 2 - d),
      psi: uniform(-PI, PI),
    });
    let worstThree = 0;
    fc.assert(
      fc.property(nearLock, (a) => {
        const m = roundMat3(refEulerToMatrix(a));
        const ours = reproductionError(m, matrixToEuler(m));
        const m4 = new Matrix4().set(m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1);
        const t = new ThreeEuler().setFromRotationMatrix(m4, 'ZYX');
        const three = maxEntryError(m, refEulerToMatrix({ phi: t.x, theta: t.y, psi: t.z }));
        worstThree = Math.max(worstThree, log.measure('three.js setFromRotationMatrix ZYX (reproduces m), θ = 90° − (1e-7 … 1e-5)', three, a));
        return log.measure('matrixToEuler (reproduces m), θ = 90° − (1e-7 … 1e-5)', ours, a) <= ERROR_BUDGET;
      }),
      { numRuns: 100 },
    );
    expect(worstThree).toBeGreaterThan(1e-7);
  });
});

describe('quatToEuler', () => {
  it.each<{ name: string; q: Quat; first: Euler }>([
    { name: 'identity', q: [1, 0, 0, 0], first: e(0, 0, 0) },
    { name: '90° about x', q: [H, H, 0, 0], first: e(PI / 2, 0, 0) },
    { name: '−q: the same rotation', q: [-H, -H, 0, 0], first: e(PI / 2, 0, 0) },
    { name: 'non-unit (2, 0, 0, 2): 90° about z', q: [2, 0, 0, 2], first: e(0, 0, PI / 2) },
    { name: '120° about (1,1,1)', q: [0.5, 0.5, 0.5, 0.5], first: e(PI / 2, 0, PI / 2) },
    { name: 'tiny (1e-200, 0, 0, 1e-200): 90° about z', q: [1e-200, 0, 0, 1e-200], first: e(0, 0, PI / 2) },
  ])('$name', ({ q, first }) => {
    const [s] = quatToEuler(q).solutions;
    expect(s.phi).toBeCloseTo(first.phi, 15);
    expect(s.theta).toBeCloseTo(first.theta, 15);
    expect(s.psi).toBeCloseTo(first.psi, 15);
  });

  it('90° about y is gimbal lock', () => {
    const result = quatToEuler([H, 0, H, 0]);
    expect(result.gimbalLock).toBe(true);
    expect(result.solutions[0].theta).toBeCloseTo(PI / 2, 15);
  });

  it('both solutions reproduce R(q) within the budget per entry', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const result = quatToEuler(q);
        expectAnglesInRange(result);
        const exactM = refQuatToMatrix(q);
        const error = Math.max(...result.solutions.map((s) => maxEntryError(refEulerToMatrix(s), exactM)));
        return log.measure('quatToEuler (reproduces R(q))', error, q) <= ERROR_BUDGET;
      }),
    );
  });
});

// ---------------------------------------------------------------------------------------------------------------------
// The seed's implementation before the 24 sequences (src/math/euler.ts at commit 3ce7b86), kept here as the oracle:
// the app's links and tests depend on its exact numbers, so the new code must give them bit for bit.

const seed = {
  wrapAngle(a: number): number {
    if (a > Math.PI) return a - 2 * Math.PI;
    if (a <= -Math.PI) return a + 2 * Math.PI;
    return a;
  },
  eulerToMatrix(e: Euler): Mat3 {
    const cx = Math.cos(e.phi), sx = Math.sin(e.phi);
    const cy = Math.cos(e.theta), sy = Math.sin(e.theta);
    const cz = Math.cos(e.psi), sz = Math.sin(e.psi);
    return [
      cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx,
      sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx,
      -sy, cy * sx, cy * cx,
    ];
  },
  eulerToQuat(e: Euler): Quat {
    const cx = Math.cos(e.phi / 2), sx = Math.sin(e.phi / 2);
    const cy = Math.cos(e.theta / 2), sy = Math.sin(e.theta / 2);
    const cz = Math.cos(e.psi / 2), sz = Math.sin(e.psi / 2);
    return [
      cz * cy * cx + sz * sy * sx,
      cz * cy * sx - sz * sy * cx,
      cz * sy * cx + sz * cy * sx,
      sz * cy * cx - cz * sy * sx,
    ];
  },
  matrixToEuler(m: Mat3): EulerSolutions {
    const r12 = m[1], r13 = m[2], r22 = m[4], r23 = m[5], r31 = m[6], r32 = m[7], r33 = m[8];
    const cosTheta = Math.sqrt(r32 * r32 + r33 * r33);
    let phi = 0, sinPhi = 0, cosPhi = 1;
    if (cosTheta > 4 * Number.EPSILON) {
      phi = seed.wrapAngle(Math.atan2(r32, r33));
      sinPhi = r32 / cosTheta;
      cosPhi = r33 / cosTheta;
    }
    const theta = Math.atan2(-r31, cosTheta);
    const psi = seed.wrapAngle(Math.atan2(sinPhi * r13 - cosPhi * r12, cosPhi * r22 - sinPhi * r23));
    const w = seed.wrapAngle;
    return {
      solutions: [{ phi, theta, psi }, { phi: w(phi + Math.PI), theta: w(Math.PI - theta), psi: w(psi + Math.PI) }],
      gimbalLock: cosTheta <= GIMBAL_LOCK_COS,
    };
  },
};

/** Every number the same float64, −0 and +0 told apart. */
function expectSameBits(actual: readonly number[], expected: readonly number[]): void {
  expect(actual.length).toBe(expected.length);
  actual.forEach((x, k) => {
    if (!Object.is(x, expected[k])) throw new Error(`component ${k}: ${x} is not bit for bit ${expected[k]}`);
  });
}

const flat = (r: EulerSolutions): number[] => [
  ...r.solutions.flatMap((s) => [s.phi, s.theta, s.psi]),
  r.gimbalLock ? 1 : 0,
];
const flatSequence = (r: ReturnType<typeof matrixToEulerSequence>): number[] => [...r.solutions.flat(), r.gimbalLock ? 1 : 0];
const vec = (a: Euler): Vec3 => [a.phi, a.theta, a.psi];

describe("the seed's functions are the 'xyz' case and keep their numbers bit for bit", () => {
  const anyAngles = fc.oneof(
    eulerAngles,
    gimbalEulerAngles,
    fc.record({ phi: uniform(-30, 30), theta: uniform(-30, 30), psi: uniform(-30, 30) }),
    fc.record({ phi: fc.double({ noNaN: true, noDefaultInfinity: true }), theta: fc.double({ noNaN: true, noDefaultInfinity: true }), psi: fc.constant(0) }),
  );

  it('eulerToMatrix and eulerToQuat, and eulerSequenceToMatrix/Quat(…, "xyz")', () => {
    fc.assert(
      fc.property(anyAngles, (a) => {
        expectSameBits(eulerToMatrix(a), seed.eulerToMatrix(a));
        expectSameBits(eulerSequenceToMatrix(vec(a), 'xyz'), seed.eulerToMatrix(a));
        expectSameBits(eulerToQuat(a), seed.eulerToQuat(a));
        expectSameBits(eulerSequenceToQuat(vec(a), 'xyz'), seed.eulerToQuat(a));
      }),
      { numRuns: 3000 },
    );
  });

  const matrices: fc.Arbitrary<Mat3> = fc.oneof(
    unitQuat.map(quatToMatrix),
    gimbalEulerAngles.map(seed.eulerToMatrix),
    eulerAngles.map(seed.eulerToMatrix),
    // Exactly at lock, and the matrices with many zeros.
    fc.tuple(uniform(-PI, PI), fc.boolean()).map(([a, up]): Mat3 => {
      const c = Math.cos(a), s = Math.sin(a);
      return up ? [0, s, c, 0, c, -s, -1, 0, 0] : [0, -s, -c, 0, c, -s, 1, 0, 0];
    }),
    fc.constantFrom(I, X90, Y90, Z90, CYCLE, X180, Z180),
  );

  it('matrixToEuler and quatToEuler, and matrixToEulerSequence/quatToEulerSequence(…, "xyz")', () => {
    fc.assert(
      fc.property(matrices, unitQuat, (m, q) => {
        const expected = flat(seed.matrixToEuler(m));
        expectSameBits(flat(matrixToEuler(m)), expected);
        expectSameBits(flatSequence(matrixToEulerSequence(m, 'xyz')), expected);
        const expectedQ = flat(seed.matrixToEuler(quatToMatrix(q)));
        expectSameBits(flat(quatToEuler(q)), expectedQ);
        expectSameBits(flatSequence(quatToEulerSequence(q, 'xyz')), expectedQ);
      }),
      { numRuns: 3000 },
    );
  });

  it("'ZYX' [ψ, θ, φ] is the same rotation as the seed's [φ, θ, ψ] (to rounding: it is computed as Rᵀ)", () => {
    fc.assert(
      fc.property(anyAngles.filter((a) => Math.abs(a.phi) < 100 && Math.abs(a.theta) < 100), (a) => {
        expect(maxEntryError(eulerSequenceToMatrix([a.psi, a.theta, a.phi], 'ZYX'), eulerToMatrix(a))).toBeLessThanOrEqual(1e-15);
      }),
      { numRuns: 500 },
    );
  });
});

describe('the seed functions refuse what is not an Euler object', () => {
  it.each([null, undefined, 3, 'xyz'])('eulerToMatrix(%s) and eulerToQuat(%s) throw a RangeError that says what they got', (value) => {
    expect(() => eulerToMatrix(value as never)).toThrow(/The Euler angles must be an object/);
    expect(() => eulerToQuat(value as never)).toThrow(RangeError);
  });
});
