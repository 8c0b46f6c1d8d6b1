/**
 * Matrices: matMultiply, matTranspose, matVec, matrixToQuat (Shepperd), nearestRotation.
 * Mat3 is row-major [r11, r12, r13, r21, …, r33] acting on column vectors.
 */

import fc from 'fast-check';
import { glMatrix, quat } from 'gl-matrix';
import { afterAll, describe, expect, it } from 'vitest';
import {
  matMultiply,
  matTranspose,
  matVec,
  matrixToQuat,
  nearestRotation,
  quatMultiply,
  quatNorm,
  quatToMatrix,
  type Mat3,
  type Quat,
  type Vec3,
} from '../../../src/math';
import {
  ERROR_BUDGET,
  ErrorLog,
  LIBRARY_TOLERANCE,
  SQRT1_2,
  angleClassNames,
  angleClasses,
  anyMatrix,
  det3,
  logUniform,
  negQuat,
  orthonormalityError,
  quatWithAngle,
  unitQuat,
  unitVector,
  uniform,
} from './helpers';
import {
  geodesicError,
  maxEntryError,
  refFrobeniusDistance,
  refMatMultiply,
  refNearestRotation,
  refQuatToMatrix,
  roundMat3,
  decMat3,
  toNumber,
} from './reference';

glMatrix.setMatrixArrayType(Array);

const log = new ErrorLog();
afterAll(() => log.report('matrix.test.ts'));

const H = SQRT1_2;
const I: Mat3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];
const X90: Mat3 = [1, 0, 0, 0, 0, -1, 0, 1, 0];
const Y90: Mat3 = [0, 0, 1, 0, 1, 0, -1, 0, 0];
const Z90: Mat3 = [0, -1, 0, 1, 0, 0, 0, 0, 1];
const CYCLE: Mat3 = [0, 0, 1, 1, 0, 0, 0, 1, 0]; // 120° about (1,1,1): x → y → z → x
const X180: Mat3 = [1, 0, 0, 0, -1, 0, 0, 0, -1];
const Y180: Mat3 = [-1, 0, 0, 0, 1, 0, 0, 0, -1];
const Z180: Mat3 = [-1, 0, 0, 0, -1, 0, 0, 0, 1];
const XY180: Mat3 = [0, 1, 0, 1, 0, 0, 0, 0, -1]; // 180° about (1,1,0)/√2

function scaleMat(m: Mat3, s: number): Mat3 {
  return m.map((e) => e * s) as unknown as Mat3;
}

/** The exact rotation of a float quaternion, rounded entry by entry to float64: a rotation to within 1.2e-16. */
function roundedRotation(q: Quat): Mat3 {
  return roundMat3(refQuatToMatrix(q));
}

describe('matMultiply', () => {
  it.each<{ name: string; a: Mat3; b: Mat3; product: Mat3 }>([
    { name: 'I · X90 = X90', a: I, b: X90, product: X90 },
    { name: 'X90 · X90 = X180', a: X90, b: X90, product: X180 },
    { name: 'Z90 · X90 = 120° about (1,1,1)', a: Z90, b: X90, product: CYCLE },
    { name: 'X90 · Z90 ≠ Z90 · X90', a: X90, b: Z90, product: [0, -1, 0, 0, 0, -1, 1, 0, 0] },
    { name: 'CYCLE · CYCLE = CYCLEᵀ', a: CYCLE, b: CYCLE, product: [0, 1, 0, 0, 0, 1, 1, 0, 0] },
    { name: 'integers', a: [1, 2, 3, 4, 5, 6, 7, 8, 9], b: [9, 8, 7, 6, 5, 4, 3, 2, 1], product: [30, 24, 18, 84, 69, 54, 138, 114, 90] },
  ])('$name', ({ a, b, product }) => {
    expect(matMultiply(a, b)).toEqual(product);
  });

  it('CYCLE³ = I', () => {
    expect(matMultiply(CYCLE, matMultiply(CYCLE, CYCLE))).toEqual(I);
  });

  it('is within 2 ulp per entry of the exact product of rotations', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (a, b) => {
        const ma = quatToMatrix(a);
        const mb = quatToMatrix(b);
        return maxEntryError(matMultiply(ma, mb), refMatMultiply(decMat3(ma), decMat3(mb))) <= 2 * Number.EPSILON;
      }),
      { numRuns: 300 },
    );
  });
});

describe('matTranspose', () => {
  it.each<{ m: Mat3; t: Mat3 }>([
    { m: [1, 2, 3, 4, 5, 6, 7, 8, 9], t: [1, 4, 7, 2, 5, 8, 3, 6, 9] },
    { m: Z90, t: [0, 1, 0, -1, 0, 0, 0, 0, 1] },
    { m: XY180, t: XY180 },
  ])('$m ᵀ = $t', ({ m, t }) => {
    expect(matTranspose(m)).toEqual(t);
  });

  it('is the inverse of a rotation, and (A·B)ᵀ = Bᵀ·Aᵀ exactly', () => {
    fc.assert(
      fc.property(unitQuat, anyMatrix, anyMatrix, (q, a, b) => {
        const r = quatToMatrix(q);
        expect(matMultiply(matTranspose(r), r)).toBeCloseToEntries(I, 1.2e-15);
        expect(matTranspose(matMultiply(a, b))).toEqual(matMultiply(matTranspose(b), matTranspose(a)));
        expect(matTranspose(matTranspose(a))).toEqual(a);
      }),
    );
  });
});

describe('matVec', () => {
  it.each<{ name: string; m: Mat3; v: Vec3; mv: Vec3 }>([
    { name: 'X90: y → z', m: X90, v: [0, 1, 0], mv: [0, 0, 1] },
    { name: 'X90: z → −y', m: X90, v: [0, 0, 1], mv: [0, -1, 0] },
    { name: 'Y90: z → x', m: Y90, v: [0, 0, 1], mv: [1, 0, 0] },
    { name: 'Z90: x → y', m: Z90, v: [1, 0, 0], mv: [0, 1, 0] },
    { name: 'CYCLE: (1, 2, 3) → (3, 1, 2)', m: CYCLE, v: [1, 2, 3], mv: [3, 1, 2] },
    { name: 'XY180: (1, 2, 3) → (2, 1, −3)', m: XY180, v: [1, 2, 3], mv: [2, 1, -3] },
  ])('$name', ({ m, v, mv }) => {
    expect(matVec(m, v)).toEqual(mv);
  });

  it('(A·B)·v = A·(B·v)', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, unitVector, (a, b, v) => {
        const ma = quatToMatrix(a);
        const mb = quatToMatrix(b);
        expect(matVec(matMultiply(ma, mb), v)).toBeCloseToEntries(matVec(ma, matVec(mb, v)), 2e-15);
      }),
    );
  });
});

describe('matrixToQuat', () => {
  it.each<{ name: string; m: Mat3; q: Quat }>([
    { name: 'identity', m: I, q: [1, 0, 0, 0] },
    { name: '90° about x', m: X90, q: [H, H, 0, 0] },
    { name: '90° about y', m: Y90, q: [H, 0, H, 0] },
    { name: '90° about z', m: Z90, q: [H, 0, 0, H] },
    { name: '−90° about z', m: matTranspose(Z90), q: [H, 0, 0, -H] },
    { name: '120° about (1,1,1)', m: CYCLE, q: [0.5, 0.5, 0.5, 0.5] },
    { name: '−120° about (1,1,1)', m: matTranspose(CYCLE), q: [0.5, -0.5, -0.5, -0.5] },
    // Half turns: w = 0, and the first non-zero of x, y, z is positive.
    { name: '180° about x', m: X180, q: [0, 1, 0, 0] },
    { name: '180° about y', m: Y180, q: [0, 0, 1, 0] },
    { name: '180° about z', m: Z180, q: [0, 0, 0, 1] },
    { name: '180° about (1,1,0)/√2', m: XY180, q: [0, H, H, 0] },
    { name: '180° about (1,−1,0)/√2', m: [0, -1, 0, -1, 0, 0, 0, 0, -1], q: [0, H, -H, 0] },
    { name: '180° about (0,−3,4)/5', m: [-1, 0, 0, 0, -0.28, -0.96, 0, -0.96, 0.28], q: [0, 0, 0.6, -0.8] },
  ])('$name', ({ m, q }) => {
    expect(matrixToQuat(m)).toBeCloseToEntries(q, 2.3e-16);
  });

  it('accepts a matrix within the tolerance of a rotation and returns a unit quaternion', () => {
    const nearlyX90: Mat3 = [1, 0, 0, 0, 2e-7, -1, 0, 1, 3e-7]; // |MᵀM − I| ≤ 3e-7
    const q = matrixToQuat(nearlyX90);
    expect(Math.abs(quatNorm(q) - 1)).toBeLessThanOrEqual(2.3e-16);
    expect(q).toBeSameRotationAs([H, H, 0, 0], 1e-6);
  });

  describe.each(angleClassNames)('is within the budget (geodesic angle), angles %s', (cls) => {
    it('for the rounded exact matrix of a rotation', () => {
      fc.assert(
        fc.property(quatWithAngle(angleClasses[cls]), (q) => {
          const error = geodesicError(matrixToQuat(roundedRotation(q)), q);
          return log.measure(`matrixToQuat, ${cls}`, error, q) <= ERROR_BUDGET;
        }),
      );
    });
  });

  it('returns a unit quaternion with w ≥ 0, and ±q for R(q)', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const p = matrixToQuat(quatToMatrix(q));
        expect(p[0]).toBeGreaterThanOrEqual(0);
        expect(Math.abs(quatNorm(p) - 1)).toBeLessThanOrEqual(2.3e-16);
        expect(p).toBeSameRotationAs(q, 2e-15);
        // q and −q are the same rotation, so give the same quaternion.
        expect(matrixToQuat(quatToMatrix(negQuat(q)))).toEqual(p);
      }),
      { numRuns: 300 },
    );
  });

  it('agrees with gl-matrix quat.fromMat3 (column-major input, [x, y, z, w] output) up to sign', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const m = roundedRotation(q);
        const gl = quat.fromMat3(quat.create(), matTranspose(m) as unknown as number[]);
        const glQuat: Quat = [gl[3]!, gl[0]!, gl[1]!, gl[2]!];
        const ours = matrixToQuat(m);
        log.measure('gl-matrix quat.fromMat3 (geodesic, vs exact), random rotations', geodesicError(glQuat, q), q);
        return Math.min(maxEntryError(ours, glQuat), maxEntryError(ours, negQuat(glQuat))) <= LIBRARY_TOLERANCE;
      }),
      { numRuns: 300 },
    );
  });
});

describe('nearestRotation', () => {
  const cos = 2 / Math.sqrt(4.01);
  const sin = -0.1 / Math.sqrt(4.01);

  it.each<{ name: string; m: Mat3; nearest: Mat3 }>([
    { name: 'identity is its own nearest rotation', m: I, nearest: I },
    { name: 'a rotation is its own nearest rotation', m: CYCLE, nearest: CYCLE },
    { name: 'a half turn is its own nearest rotation', m: XY180, nearest: XY180 },
    { name: '2·I → I (the scale does not matter)', m: scaleMat(I, 2), nearest: I },
    { name: '1e-200·X90 → X90', m: scaleMat(X90, 1e-200), nearest: X90 },
    { name: '1e200·Z90 → Z90', m: scaleMat(Z90, 1e200), nearest: Z90 },
    { name: 'diag(1, 2, 3) → I (a symmetric positive matrix)', m: [1, 0, 0, 0, 2, 0, 0, 0, 3], nearest: I },
    // A shear in the xy plane: the nearest rotation is about z by atan2(m21 − m12, m11 + m22) = atan2(−0.1, 2).
    { name: 'the shear [[1, 0.1, 0], [0, 1, 0], [0, 0, 1]]', m: [1, 0.1, 0, 0, 1, 0, 0, 0, 1], nearest: [cos, -sin, 0, sin, cos, 0, 0, 0, 1] },
  ])('$name', ({ m, nearest }) => {
    expect(nearestRotation(m)).toBeCloseToEntries(nearest, 4e-16);
  });

  it.each<{ name: string; m: Mat3; distance: number }>([
    // Frobenius distance² = 3 + ‖m‖² − 2·max trace(Rᵀm). diag(1, 1, −1): max trace = 1 (e.g. R = I), distance 2.
    { name: 'the reflection diag(1, 1, −1)', m: [1, 0, 0, 0, 1, 0, 0, 0, -1], distance: 2 },
    { name: 'the reflection diag(−1, 1, 1)', m: [-1, 0, 0, 0, 1, 0, 0, 0, 1], distance: 2 },
    { name: 'the point reflection −I', m: [-1, 0, 0, 0, -1, 0, 0, 0, -1], distance: 2 }, // any half turn
    { name: 'the zero matrix', m: [0, 0, 0, 0, 0, 0, 0, 0, 0], distance: Math.sqrt(3) }, // every rotation
    { name: 'the mirrored rotation −CYCLE', m: scaleMat(CYCLE, -1), distance: 2 },
  ])('$name: some rotation at the least distance, $distance', ({ m, distance }) => {
    const r = nearestRotation(m);
    expect(orthonormalityError(r)).toBeLessThanOrEqual(1e-15);
    expect(det3(r)).toBeCloseTo(1, 15);
    expect(toNumber(refFrobeniusDistance(r, m))).toBeCloseTo(distance, 14);
  });

  it('returns a rotation itself to 1e-15 per entry', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const r = roundedRotation(q);
        const error = maxEntryError(nearestRotation(r), r);
        return log.measure('nearestRotation of a rotation (per entry)', error, q) <= 1e-15;
      }),
      { numRuns: 500 },
    );
  });

  it('of a perturbed rotation: within the budget of the exact polar factor, and no farther than the rotation', () => {
    fc.assert(
      fc.property(
        unitQuat,
        fc.array(uniform(-1, 1), { minLength: 9, maxLength: 9 }),
        logUniform(1e-12, 1e-2),
        (q, noise, size) => {
          const r = roundedRotation(q);
          const m = r.map((e, k) => e + size * noise[k]!) as unknown as Mat3;
          const n = nearestRotation(m);
          const error = maxEntryError(n, refNearestRotation(m));
          log.measure('nearestRotation of a perturbed rotation vs exact polar factor (per entry)', error, [q, size]);
          // Nearer to m than the rotation it was made from (to rounding), and within about the perturbation of it.
          const perturbation = toNumber(refFrobeniusDistance(r, m));
          expect(toNumber(refFrobeniusDistance(n, m))).toBeLessThanOrEqual(perturbation + 1e-15);
          expect(toNumber(refFrobeniusDistance(n, r))).toBeLessThanOrEqual(2 * perturbation + 1e-15);
          return error <= ERROR_BUDGET;
        },
      ),
    );
  });

  it('always returns a rotation: any 9 numbers, reflections, scales 1e-300 … 1e300', () => {
    const mirror = fc.constantFrom<Mat3>([1, 0, 0, 0, 1, 0, 0, 0, -1], [-1, 0, 0, 0, -1, 0, 0, 0, -1]);
    const input = fc.oneof(
      anyMatrix,
      fc.tuple(unitQuat, mirror).map(([q, f]) => matMultiply(quatToMatrix(q), f)),
      fc.tuple(anyMatrix, logUniform(1e-300, 1e300)).map(([m, s]) => scaleMat(m, s)),
    );
    fc.assert(
      fc.property(input, (m) => {
        const r = nearestRotation(m);
        const orthonormality = log.measure('nearestRotation: |RᵀR − I|', orthonormalityError(r), m);
        return orthonormality <= 2e-15 && Math.abs(det3(r) - 1) <= 2e-15;
      }),
      { numRuns: 1000 },
    );
  });

  it('is nearest: no random rotation, and no small turn of the result, is closer to m', () => {
    const smallTurn = quatWithAngle(logUniform(1e-4, 1e-2));
    fc.assert(
      fc.property(anyMatrix, unitQuat, smallTurn, (m, other, turn) => {
        const r = nearestRotation(m);
        const distance = refFrobeniusDistance(r, m);
        expect(distance.lte(refFrobeniusDistance(quatToMatrix(other), m).plus(1e-15))).toBe(true);
        // A turn by δ ≥ 1e-4 changes the distance at second order, δ² ≥ 1e-8: far above rounding.
        const turned = quatToMatrix(quatMultiply(matrixToQuat(r), turn));
        expect(distance.lte(refFrobeniusDistance(turned, m).plus(1e-15))).toBe(true);
      }),
      { numRuns: 300 },
    );
  });

  it('equals the exact polar factor for matrices with det > 0', () => {
    fc.assert(
      fc.property(
        anyMatrix.filter((m) => det3(m) > 0.1),
        (m) => {
          const error = maxEntryError(nearestRotation(m), refNearestRotation(m));
          // The polar factor of a matrix with singular values σ has condition about 1/(σ2 + σ3): allow for it.
          return log.measure('nearestRotation of any matrix with det > 0.1 vs exact polar factor', error, m) <= 1e-13;
        },
      ),
      { numRuns: 200 },
    );
  });
});
