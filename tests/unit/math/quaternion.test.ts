/**
 * Quaternions: quatNorm, quatNormalize, quatCanonical, quatConjugate, quatMultiply, quatToMatrix, quatAngleBetween.
 * Quat = [w, x, y, z]; Mat3 row-major; R(q)·v = q ⊗ (0, v) ⊗ q* for unit q.
 */

import fc from 'fast-check';
import { glMatrix, mat3, quat } from 'gl-matrix';
import { afterAll, describe, expect, it } from 'vitest';
import {
  matMultiply,
  quatAngleBetween,
  quatCanonical,
  quatConjugate,
  quatMultiply,
  quatNorm,
  quatNormalize,
  quatToMatrix,
  type Mat3,
  type Quat,
} from '../../../src/math';
import {
  ERROR_BUDGET,
  ErrorLog,
  LIBRARY_TOLERANCE,
  SQRT1_2,
  angleClassNames,
  angleClasses,
  det3,
  direction,
  logUniform,
  negQuat,
  orthonormalityError,
  quatScale,
  quatWithAngle,
  unitQuat,
} from './helpers';
import {
  exact,
  geodesicError,
  maxEntryError,
  refGeodesicAngle,
  refMatMultiply,
  refQuatMultiply,
  refQuatNorm,
  refQuatNormalize,
  refQuatToMatrix,
  toNumber,
} from './reference';

glMatrix.setMatrixArrayType(Array);

const log = new ErrorLog();
afterAll(() => log.report('quaternion.test.ts'));

const H = SQRT1_2; // sin 45° = cos 45°

function scaleQuat(q: Quat, s: number): Quat {
  return [q[0] * s, q[1] * s, q[2] * s, q[3] * s];
}

/** Our [w, x, y, z] as gl-matrix's [x, y, z, w], and back. */
function toGl(q: Quat): quat {
  return [q[1], q[2], q[3], q[0]];
}
function fromGl(q: quat): Quat {
  return [q[3]!, q[0]!, q[1]!, q[2]!];
}

describe('quatNorm', () => {
  it.each<{ q: Quat; norm: number }>([
    { q: [1, 0, 0, 0], norm: 1 },
    { q: [0.5, 0.5, 0.5, 0.5], norm: 1 },
    { q: [3, 4, 0, 0], norm: 5 },
    { q: [1, 2, 2, 4], norm: 5 },
    { q: [0, 0, -12, 5], norm: 13 },
    { q: [0, 0, 0, 0], norm: 0 },
    { q: [1e300, 1e300, 1e300, 1e300], norm: 2e300 }, // the squares overflow
    { q: [1e-200, 2e-200, 2e-200, 4e-200], norm: 5e-200 }, // the squares underflow
  ])('‖$q‖ = $norm', ({ q, norm }) => {
    expect(quatNorm(q)).toBeCloseTo(norm, 15);
    expect(Math.abs(quatNorm(q) - norm)).toBeLessThanOrEqual(2 * Number.EPSILON * norm);
  });

  it('is within 2 ulp of the exact norm for scales 1e-150 … 1e150', () => {
    fc.assert(
      fc.property(unitQuat, quatScale, (u, s) => {
        const q = scaleQuat(u, s);
        const exactNorm = refQuatNorm(q);
        const relative = toNumber(exact(quatNorm(q)).minus(exactNorm).abs().div(exactNorm));
        return log.measure('quatNorm (relative)', relative, q) <= 2 * Number.EPSILON;
      }),
      { numRuns: 500 },
    );
  });

  it('agrees with gl-matrix quat.length', () => {
    fc.assert(
      fc.property(unitQuat, fc.double({ min: 0.01, max: 100, noNaN: true }), (u, s) => {
        const q = scaleQuat(u, s);
        return Math.abs(quatNorm(q) - quat.length(toGl(q))) <= LIBRARY_TOLERANCE * s;
      }),
    );
  });
});

describe('quatNormalize', () => {
  it.each<{ q: Quat; unit: Quat }>([
    { q: [2, 0, 0, 0], unit: [1, 0, 0, 0] },
    { q: [-2, 0, 0, 0], unit: [-1, 0, 0, 0] }, // the sign is kept: normalizing is not canonicalizing
    { q: [1, 1, 1, 1], unit: [0.5, 0.5, 0.5, 0.5] },
    { q: [0, 3, 0, 4], unit: [0, 0.6, 0, 0.8] },
    { q: [1e-300, 0, 0, 1e-300], unit: [H, 0, 0, H] },
    { q: [0, 0, 5e300, 0], unit: [0, 0, 1, 0] },
    { q: [0, 0, 0, 5e-324], unit: [0, 0, 0, 1] }, // the smallest subnormal
  ])('$q / ‖$q‖ = $unit', ({ q, unit }) => {
    expect(quatNormalize(q)).toBeCloseToEntries(unit, 2e-16);
  });

  it('gives norm 1 and each component within 4e-16 of the exact q/‖q‖ for scales 1e-150 … 1e150', () => {
    fc.assert(
      fc.property(unitQuat, quatScale, (u, s) => {
        const q = scaleQuat(u, s);
        const n = quatNormalize(q);
        const error = maxEntryError(n, refQuatNormalize(q));
        return log.measure('quatNormalize (per component)', error, q) <= 4e-16 && Math.abs(quatNorm(n) - 1) <= 3e-16;
      }),
      { numRuns: 500 },
    );
  });

  it('agrees with gl-matrix quat.normalize', () => {
    fc.assert(
      fc.property(unitQuat, fc.double({ min: 0.01, max: 100, noNaN: true }), (u, s) => {
        const q = scaleQuat(u, s);
        const gl = fromGl(quat.normalize(quat.create(), toGl(q)));
        return maxEntryError(quatNormalize(q), gl) <= LIBRARY_TOLERANCE;
      }),
    );
  });
});

describe('quatCanonical', () => {
  it.each<{ q: Quat; canonical: Quat }>([
    { q: [1, 0, 0, 0], canonical: [1, 0, 0, 0] },
    { q: [-1, 0, 0, 0], canonical: [1, 0, 0, 0] },
    { q: [-0.5, 0.5, -0.5, 0.5], canonical: [0.5, -0.5, 0.5, -0.5] },
    { q: [0.5, -0.5, -0.5, -0.5], canonical: [0.5, -0.5, -0.5, -0.5] },
    // Half turns (w = 0): the first non-zero of x, y, z is made positive.
    { q: [0, -1, 0, 0], canonical: [0, 1, 0, 0] },
    { q: [0, 0, -0.6, 0.8], canonical: [0, 0, 0.6, -0.8] },
    { q: [-0, 0, -0, -1], canonical: [0, 0, 0, 1] },
    { q: [0, 0.6, -0.8, 0], canonical: [0, 0.6, -0.8, 0] },
  ])('canonical($q) = $canonical', ({ q, canonical }) => {
    const c = quatCanonical(q);
    expect(c).toEqual(canonical);
    // No −0 anywhere, so equal rotations print the same.
    for (const x of c) expect(Object.is(x, -0)).toBe(false);
  });

  it('is the same rotation with w ≥ 0, is idempotent, and maps q and −q to the same quaternion', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const c = quatCanonical(q);
        expect(c[0]).toBeGreaterThanOrEqual(0);
        expect(geodesicError(c, q)).toBe(0);
        expect(quatCanonical(c)).toEqual(c);
        expect(quatCanonical(negQuat(q))).toEqual(c);
      }),
      { numRuns: 500 },
    );
  });
});

describe('quatConjugate', () => {
  it.each<{ q: Quat; conjugate: Quat }>([
    { q: [1, 0, 0, 0], conjugate: [1, -0, -0, -0] },
    { q: [0.5, 0.5, 0.5, 0.5], conjugate: [0.5, -0.5, -0.5, -0.5] },
    { q: [1, 2, -3, 4], conjugate: [1, -2, 3, -4] },
  ])('$q* = $conjugate', ({ q, conjugate }) => {
    expect(quatConjugate(q)).toEqual(conjugate);
  });

  it('is the inverse rotation: q ⊗ q* = (‖q‖², 0, 0, 0) and R(q*) = R(q)ᵀ', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const norm2 = toNumber(refQuatNorm(q).pow(2));
        expect(quatMultiply(q, quatConjugate(q))).toBeCloseToEntries([norm2, 0, 0, 0], 3e-16);
        const r = quatToMatrix(q);
        const rt = [r[0], r[3], r[6], r[1], r[4], r[7], r[2], r[5], r[8]];
        expect(quatToMatrix(quatConjugate(q))).toBeCloseToEntries(rt, 0);
      }),
    );
  });
});

describe('quatMultiply', () => {
  const one: Quat = [1, 0, 0, 0];
  const i: Quat = [0, 1, 0, 0];
  const j: Quat = [0, 0, 1, 0];
  const k: Quat = [0, 0, 0, 1];
  const x90: Quat = [H, H, 0, 0];
  const z90: Quat = [H, 0, 0, H];

  it.each<{ name: string; a: Quat; b: Quat; product: Quat }>([
    { name: '1 ⊗ i = i', a: one, b: i, product: i },
    { name: 'i ⊗ j = k', a: i, b: j, product: k },
    { name: 'j ⊗ k = i', a: j, b: k, product: i },
    { name: 'k ⊗ i = j', a: k, b: i, product: j },
    { name: 'j ⊗ i = −k', a: j, b: i, product: [0, 0, 0, -1] },
    { name: 'i ⊗ i = −1', a: i, b: i, product: [-1, 0, 0, 0] },
    { name: 'k ⊗ k = −1', a: k, b: k, product: [-1, 0, 0, 0] },
    { name: '(1 + 2i + 3j + 4k) ⊗ (5 + 6i + 7j + 8k)', a: [1, 2, 3, 4], b: [5, 6, 7, 8], product: [-60, 12, 30, 24] },
    // Rotations: 90° about x twice is 180° about x; 90° about x, then 90° about z, is 120° about (1, 1, 1).
    { name: 'x90 ⊗ x90 = 180° about x', a: x90, b: x90, product: [0, 1, 0, 0] },
    { name: 'z90 ⊗ x90 = 120° about (1,1,1)', a: z90, b: x90, product: [0.5, 0.5, 0.5, 0.5] },
  ])('$name', ({ a, b, product }) => {
    expect(quatMultiply(a, b)).toBeCloseToEntries(product, 3e-16);
  });

  it('composes rotations: R(a ⊗ b) = R(a)·R(b), within the budget of the exact product', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (a, b) => {
        const error = maxEntryError(quatToMatrix(quatMultiply(a, b)), refMatMultiply(refQuatToMatrix(a), refQuatToMatrix(b)));
        return log.measure('quatMultiply: R(a⊗b) vs R(a)·R(b) (per entry)', error, [a, b]) <= ERROR_BUDGET;
      }),
    );
  });

  it('composes rotations (float check, many cases): R(a ⊗ b) = R(a)·R(b) to 2e-15', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (a, b) =>
        maxEntryError(quatToMatrix(quatMultiply(a, b)), matMultiply(quatToMatrix(a), quatToMatrix(b))) <= 2e-15,
      ),
      { numRuns: 2000 },
    );
  });

  it('is within 4e-16 per component of the exact Hamilton product of unit quaternions', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (a, b) => {
        const error = maxEntryError(quatMultiply(a, b), refQuatMultiply(a, b));
        return log.measure('quatMultiply (per component)', error, [a, b]) <= 4e-16;
      }),
      { numRuns: 500 },
    );
  });

  it('is bilinear in the scale: (s·a) ⊗ (t·b) has norm s·t, and is associative', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, unitQuat, fc.double({ min: 0.1, max: 10, noNaN: true }), (a, b, c, s) => {
        expect(quatNorm(quatMultiply(scaleQuat(a, s), scaleQuat(b, 1 / s)))).toBeCloseTo(1, 14);
        expect(quatMultiply(quatMultiply(a, b), c)).toBeCloseToEntries(quatMultiply(a, quatMultiply(b, c)), 1e-15);
      }),
    );
  });

  it('agrees with gl-matrix quat.multiply', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (a, b) => {
        const gl = fromGl(quat.multiply(quat.create(), toGl(a), toGl(b)));
        log.measure('gl-matrix quat.multiply (per component, vs exact)', maxEntryError(gl, refQuatMultiply(a, b)), [a, b]);
        return maxEntryError(quatMultiply(a, b), gl) <= LIBRARY_TOLERANCE;
      }),
      { numRuns: 500 },
    );
  });
});

describe('quatToMatrix', () => {
  // Hand-checkable: columns are the images of the basis vectors.
  const I: Mat3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];
  const X90: Mat3 = [1, 0, 0, 0, 0, -1, 0, 1, 0]; // y → z, z → −y
  const Y90: Mat3 = [0, 0, 1, 0, 1, 0, -1, 0, 0]; // z → x, x → −z
  const Z90: Mat3 = [0, -1, 0, 1, 0, 0, 0, 0, 1]; // x → y, y → −x
  const CYCLE: Mat3 = [0, 0, 1, 1, 0, 0, 0, 1, 0]; // 120° about (1,1,1): x → y → z → x
  const X180: Mat3 = [1, 0, 0, 0, -1, 0, 0, 0, -1];
  const Y180: Mat3 = [-1, 0, 0, 0, 1, 0, 0, 0, -1];
  const Z180: Mat3 = [-1, 0, 0, 0, -1, 0, 0, 0, 1];
  const XY180: Mat3 = [0, 1, 0, 1, 0, 0, 0, 0, -1]; // 180° about (1,1,0)/√2: x ↔ y, z → −z

  it.each<{ name: string; q: Quat; m: Mat3 }>([
    { name: 'identity', q: [1, 0, 0, 0], m: I },
    { name: '90° about x', q: [H, H, 0, 0], m: X90 },
    { name: '90° about y', q: [H, 0, H, 0], m: Y90 },
    { name: '90° about z', q: [H, 0, 0, H], m: Z90 },
    { name: '−90° about z (the transpose)', q: [H, 0, 0, -H], m: [0, 1, 0, -1, 0, 0, 0, 0, 1] },
    { name: '120° about (1,1,1)', q: [0.5, 0.5, 0.5, 0.5], m: CYCLE },
    { name: '180° about x', q: [0, 1, 0, 0], m: X180 },
    { name: '180° about y', q: [0, 0, 1, 0], m: Y180 },
    { name: '180° about z', q: [0, 0, 0, 1], m: Z180 },
    { name: '180° about (1,1,0)/√2', q: [0, H, H, 0], m: XY180 },
    // Any non-zero q: the rotation of q/‖q‖.
    { name: 'non-unit identity (2, 0, 0, 0)', q: [2, 0, 0, 0], m: I },
    { name: '−q is the same rotation: (−1, 0, 0, 0)', q: [-1, 0, 0, 0], m: I },
    { name: 'non-unit half turn (0, 0, 0, −5)', q: [0, 0, 0, -5], m: Z180 },
    { name: 'non-unit 120° (3, 3, 3, 3)', q: [3, 3, 3, 3], m: CYCLE },
    { name: 'tiny 90° about x (1e-200, 1e-200, 0, 0)', q: [1e-200, 1e-200, 0, 0], m: X90 },
    { name: 'huge 90° about z (1e200, 0, 0, 1e200)', q: [1e200, 0, 0, 1e200], m: Z90 },
    { name: 'huge half turn (0, 3e300, 3e300, 0)', q: [0, 3e300, 3e300, 0], m: XY180 },
  ])('$name', ({ q, m }) => {
    expect(quatToMatrix(q)).toBeCloseToEntries(m, 3e-16);
  });

  it('−q gives exactly the same matrix as q', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        expect(quatToMatrix(negQuat(q))).toEqual(quatToMatrix(q));
      }),
      { numRuns: 500 },
    );
  });

  it('rotates as R(q)·v = q ⊗ (0, v) ⊗ q* (the convention of types.ts)', () => {
    fc.assert(
      fc.property(unitQuat, direction, (q, v) => {
        const r = quatToMatrix(q);
        const rv = [r[0] * v[0] + r[1] * v[1] + r[2] * v[2], r[3] * v[0] + r[4] * v[1] + r[5] * v[2], r[6] * v[0] + r[7] * v[1] + r[8] * v[2]];
        const n = refQuatNormalize(q);
        const conj = [n[0], n[1].neg(), n[2].neg(), n[3].neg()] as const;
        const [, x, y, z] = refQuatMultiply(refQuatMultiply(n, [0, v[0], v[1], v[2]]), conj);
        return maxEntryError(rv, [x, y, z]) <= 4e-15;
      }),
    );
  });

  describe.each(angleClassNames)('is within the budget per entry, angles %s', (cls) => {
    it('unit quaternions', () => {
      fc.assert(
        fc.property(quatWithAngle(angleClasses[cls]), (q) => {
          const error = maxEntryError(quatToMatrix(q), refQuatToMatrix(q));
          return log.measure(`quatToMatrix, ${cls}`, error, q) <= ERROR_BUDGET;
        }),
      );
    });

    it('non-unit quaternions, scale 1e-150 … 1e150', () => {
      fc.assert(
        fc.property(quatWithAngle(angleClasses[cls]), quatScale, (u, s) => {
          const q = scaleQuat(u, s);
          const error = maxEntryError(quatToMatrix(q), refQuatToMatrix(q));
          return log.measure(`quatToMatrix, ${cls}, scaled`, error, q) <= ERROR_BUDGET;
        }),
      );
    });
  });

  it('gives an orthonormal matrix with determinant +1 for any non-zero q', () => {
    fc.assert(
      fc.property(unitQuat, fc.oneof(quatScale, fc.constant(1)), (u, s) => {
        const m = quatToMatrix(scaleQuat(u, s));
        const orthonormality = log.measure('quatToMatrix: |MᵀM − I|', orthonormalityError(m), [u, s]);
        return orthonormality <= 2e-15 && Math.abs(det3(m) - 1) <= 2e-15;
      }),
      { numRuns: 2000 },
    );
  });

  it('agrees with gl-matrix mat3.fromQuat (which is column-major: our transpose)', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const gl = Array.from(mat3.fromQuat(mat3.create(), toGl(q)));
        const glRowMajor = [gl[0]!, gl[3]!, gl[6]!, gl[1]!, gl[4]!, gl[7]!, gl[2]!, gl[5]!, gl[8]!];
        log.measure('gl-matrix mat3.fromQuat (per entry, vs exact)', maxEntryError(glRowMajor, refQuatToMatrix(q)), q);
        return maxEntryError(quatToMatrix(q), glRowMajor) <= LIBRARY_TOLERANCE;
      }),
      { numRuns: 500 },
    );
  });
});

describe('quatAngleBetween', () => {
  it.each<{ name: string; a: Quat; b: Quat; angle: number }>([
    { name: 'identity and itself', a: [1, 0, 0, 0], b: [1, 0, 0, 0], angle: 0 },
    { name: 'q and −q (the same rotation)', a: [0.5, 0.5, 0.5, 0.5], b: [-0.5, -0.5, -0.5, -0.5], angle: 0 },
    { name: 'identity and 90° about x', a: [1, 0, 0, 0], b: [H, H, 0, 0], angle: Math.PI / 2 },
    { name: 'identity and 180° about y', a: [1, 0, 0, 0], b: [0, 0, 1, 0], angle: Math.PI },
    { name: '90° about x and 90° about y', a: [H, H, 0, 0], b: [H, 0, H, 0], angle: (2 * Math.PI) / 3 },
    { name: '90° about z and −90° about z', a: [H, 0, 0, H], b: [H, 0, 0, -H], angle: Math.PI },
    { name: 'non-unit: (2, 0, 0, 0) and (0, 0, 0, 3)', a: [2, 0, 0, 0], b: [0, 0, 0, 3], angle: Math.PI },
    { name: 'tiny and huge: 1e-200·(1, 0, 0, 0) and 1e200·(1, 1, 0, 0)', a: [1e-200, 0, 0, 0], b: [1e200, 1e200, 0, 0], angle: Math.PI / 2 },
    { name: 'both tiny: 1e-200·(1, 0, 0, 0) and 1e-200·(1, 1, 0, 0)', a: [1e-200, 0, 0, 0], b: [1e-200, 1e-200, 0, 0], angle: Math.PI / 2 },
    { name: 'both huge: 1e200·(1, 1, 0, 0) and 1e200·(1, 0, 1, 0)', a: [1e200, 1e200, 0, 0], b: [1e200, 0, 1e200, 0], angle: (2 * Math.PI) / 3 },
    { name: 'both subnormal: (5e-324, 0, 0, 0) and (0, 0, 0, 5e-324)', a: [5e-324, 0, 0, 0], b: [0, 0, 0, 5e-324], angle: Math.PI },
  ])('$name: $angle', ({ a, b, angle }) => {
    expect(Math.abs(quatAngleBetween(a, b) - angle)).toBeLessThanOrEqual(5e-16);
  });

  describe.each(angleClassNames)('is within the budget of the exact geodesic angle, angles %s', (cls) => {
    it('from a random rotation, both scaled by 1e-300 … 1e300', () => {
      fc.assert(
        fc.property(unitQuat, quatWithAngle(angleClasses[cls]), logUniform(1e-300, 1e300), logUniform(1e-300, 1e300), (a, delta, s, t) => {
          const b = quatMultiply(a, delta);
          const sa = scaleQuat(a, s);
          const tb = scaleQuat(b, t);
          const error = Math.abs(quatAngleBetween(sa, tb) - toNumber(refGeodesicAngle(sa, tb)));
          return log.measure(`quatAngleBetween, ${cls}`, error, [sa, tb]) <= ERROR_BUDGET;
        }),
      );
    });
  });

  it('is a metric: symmetric, zero on equal rotations, and obeys the triangle inequality', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, unitQuat, (a, b, c) => {
        expect(Math.abs(quatAngleBetween(a, b) - quatAngleBetween(b, a))).toBeLessThanOrEqual(1e-15);
        expect(quatAngleBetween(a, negQuat(a))).toBeLessThanOrEqual(1e-15);
        expect(quatAngleBetween(a, c)).toBeLessThanOrEqual(quatAngleBetween(a, b) + quatAngleBetween(b, c) + 1e-15);
        expect(quatAngleBetween(a, b)).toBeLessThanOrEqual(Math.PI);
      }),
      { numRuns: 500 },
    );
  });

  it('agrees with gl-matrix quat.getAngle on well-conditioned pairs (angle 0.01 … 3.13)', () => {
    fc.assert(
      fc.property(unitQuat, quatWithAngle(fc.double({ min: 0.01, max: 3.13, noNaN: true })), (a, delta) => {
        const b = quatMultiply(a, delta);
        return Math.abs(quatAngleBetween(a, b) - quat.getAngle(toGl(a), toGl(b))) <= LIBRARY_TOLERANCE;
      }),
    );
  });
});
