/**
 * Round trips between every pair of representations: quaternion, matrix, Euler angles, axis-angle, rotation vector.
 *
 * For each ordered pair (A, B): start from an A made from a known exact rotation (random, or from a hard class),
 * convert to B and back to A with the public functions, and check that both B and the final A are that rotation,
 * within the error budget (per entry for matrices, geodesic angle otherwise; q and −q are the same rotation).
 */

import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import {
  axisAngleToMatrix,
  axisAngleToQuat,
  axisAngleToRotationVector,
  eulerToMatrix,
  eulerToQuat,
  matrixToAxisAngle,
  matrixToEuler,
  matrixToQuat,
  quatCanonical,
  quatToAxisAngle,
  quatToEuler,
  quatToMatrix,
  quatToRotationVector,
  rotationVectorToMatrix,
  rotationVectorToQuat,
  type AxisAngle,
  type Euler,
  type Mat3,
  type Quat,
  type Vec3,
} from '../../../src/math';
import {
  ERROR_BUDGET,
  ErrorLog,
  angleClasses,
  eulerAngles,
  gimbalEulerAngles,
  logUniform,
  norm3,
  quatScale,
  quatWithAngle,
  scale3,
  scaledAxis,
  uniform,
  unitQuat,
  unitVector,
} from './helpers';
import {
  geodesicError,
  maxEntryError,
  refAxisAngleToQuat,
  refEulerToQuat,
  refQuatToMatrix,
  refRotationVectorToQuat,
  roundMat3,
  type DQuat,
} from './reference';

const log = new ErrorLog();
afterAll(() => log.report('roundTrips.test.ts'));

interface Values {
  quat: Quat;
  matrix: Mat3;
  euler: Euler;
  axisAngle: AxisAngle;
  rotationVector: Vec3;
}
type Name = keyof Values;
const NAMES: readonly Name[] = ['quat', 'matrix', 'euler', 'axisAngle', 'rotationVector'];

/** The public conversions, for every ordered pair (where there is no direct function, through the quaternion). */
const convert: { [A in Name]: { [B in Name]: (a: Values[A]) => Values[B] } } = {
  quat: {
    quat: (q) => q,
    matrix: quatToMatrix,
    euler: (q) => quatToEuler(q).solutions[0],
    axisAngle: quatToAxisAngle,
    rotationVector: quatToRotationVector,
  },
  matrix: {
    quat: matrixToQuat,
    matrix: (m) => m,
    euler: (m) => matrixToEuler(m).solutions[0],
    axisAngle: matrixToAxisAngle,
    rotationVector: (m) => quatToRotationVector(matrixToQuat(m)),
  },
  euler: {
    quat: eulerToQuat,
    matrix: eulerToMatrix,
    euler: (e) => e,
    axisAngle: (e) => quatToAxisAngle(eulerToQuat(e)),
    rotationVector: (e) => quatToRotationVector(eulerToQuat(e)),
  },
  axisAngle: {
    quat: ({ axis, angle }) => axisAngleToQuat(axis, angle),
    matrix: ({ axis, angle }) => axisAngleToMatrix(axis, angle),
    euler: ({ axis, angle }) => quatToEuler(axisAngleToQuat(axis, angle)).solutions[0],
    axisAngle: (a) => a,
    rotationVector: ({ axis, angle }) => axisAngleToRotationVector(axis, angle),
  },
  rotationVector: {
    quat: rotationVectorToQuat,
    matrix: rotationVectorToMatrix,
    euler: (v) => quatToEuler(rotationVectorToQuat(v)).solutions[0],
    axisAngle: (v) => quatToAxisAngle(rotationVectorToQuat(v)),
    rotationVector: (v) => v,
  },
};

/**
 * How far a value is from the exact rotation `truth`: per matrix entry for matrices, the geodesic angle of the exact
 * rotation of the float values for the others.
 */
function errorOf<N extends Name>(name: N, value: Values[N], truth: Quat | DQuat): number {
  switch (name) {
    case 'quat':
      return geodesicError(value as Quat, truth);
    case 'matrix':
      return maxEntryError(value as Mat3, refQuatToMatrix(truth));
    case 'euler':
      return geodesicError(refEulerToQuat(value as Euler), truth);
    case 'axisAngle': {
      const { axis, angle } = value as AxisAngle;
      return geodesicError(refAxisAngleToQuat(axis, angle), truth);
    }
    default:
      return geodesicError(refRotationVectorToQuat(value as Vec3), truth);
  }
}

interface Sample<N extends Name> {
  readonly value: Values[N];
  /** The exact rotation the value stands for. */
  readonly truth: Quat | DQuat;
}

const hardQuats = fc.oneof(
  unitQuat,
  quatWithAngle(angleClasses['small, 1e-12 … 1e-3']),
  quatWithAngle(angleClasses['near π, π − (1e-12 … 1e-3)']),
  quatWithAngle(angleClasses['exactly Math.PI']),
);

/** Values of each representation, built from exact rotations of every hard class. */
const samples: { [N in Name]: fc.Arbitrary<Sample<N>> } = {
  quat: fc
    .tuple(hardQuats, fc.oneof(fc.constant(1), fc.constant(-1), quatScale))
    .map(([q, s]) => {
      const value: Quat = [q[0] * s, q[1] * s, q[2] * s, q[3] * s];
      return { value, truth: value };
    }),
  matrix: fc.oneof(
    hardQuats.map((q) => ({ value: roundMat3(refQuatToMatrix(q)), truth: q })),
    gimbalEulerAngles.map((e) => {
      const truth = refEulerToQuat(e);
      return { value: roundMat3(refQuatToMatrix(truth)), truth };
    }),
  ),
  euler: fc.oneof(eulerAngles, gimbalEulerAngles).map((e) => ({ value: e, truth: refEulerToQuat(e) })),
  axisAngle: fc
    .tuple(
      fc.oneof(unitVector, scaledAxis),
      fc.oneof(
        angleClasses['random in [0, π]'],
        angleClasses['small, 1e-12 … 1e-3'],
        angleClasses['near π, π − (1e-12 … 1e-3)'],
        angleClasses['exactly Math.PI'],
        angleClasses['negative, −π … 0'],
        angleClasses['more than a turn, 10 … 30'],
      ),
    )
    .map(([axis, angle]) => ({ value: { axis, angle }, truth: refAxisAngleToQuat(axis, angle) })),
  rotationVector: fc
    .tuple(
      unitVector,
      fc.oneof(
        logUniform(1e-13, 1e-11),
        angleClasses['small, 1e-12 … 1e-3'],
        uniform(0, Math.PI),
        angleClasses['near π, π − (1e-12 … 1e-3)'],
        angleClasses['exactly Math.PI'],
        angleClasses['more than a turn, 10 … 30'],
      ),
    )
    .map(([u, length]) => {
      const value = scale3(u, length);
      return { value, truth: refRotationVectorToQuat(value) };
    }),
};

function checkPair<A extends Name, B extends Name>(a: A, b: B): void {
  const forward = convert[a][b] as (x: Values[A]) => Values[B];
  const back = convert[b][a] as (x: Values[B]) => Values[A];
  fc.assert(
    fc.property(samples[a] as fc.Arbitrary<Sample<A>>, ({ value, truth }) => {
      const there = forward(value);
      // A rotation vector in float64 is itself only within √3·‖v‖·2⁻⁵³ of the exact one (half an ulp per component,
      // 3.3e-15 at 30 rad): on the way through one, that much more is unavoidable.
      const allowance = b === 'rotationVector' ? Math.sqrt(3) * norm3(there as Vec3) * 2 ** -53 : 0;
      const thereError = log.measure(`${a} → ${b}`, errorOf(b, there, truth), value);
      const backAgain = back(there);
      const backError = log.measure(`${a} → ${b} → ${a}`, errorOf(a, backAgain, truth), value);
      return thereError <= ERROR_BUDGET + allowance && backError <= ERROR_BUDGET + allowance;
    }),
    { numRuns: 60 },
  );
}

describe('round trips between every pair of representations, within the budget', () => {
  const pairs = NAMES.flatMap((a) => NAMES.filter((b) => b !== a).map((b) => [a, b] as const));

  it('covers all 20 ordered pairs', () => {
    expect(pairs).toHaveLength(20);
  });

  it.each(pairs)('%s → %s → back', (a, b) => {
    checkPair(a, b);
  });
});

describe('round trips that give back the very same value', () => {
  it('quat → matrix → quat gives ±q, as the canonical q/‖q‖', () => {
    fc.assert(
      fc.property(samples.quat, ({ value }) => {
        const back = matrixToQuat(quatToMatrix(value));
        expect(back).toBeSameRotationAs(value, ERROR_BUDGET);
        // Away from half turns (where the sign of w is rounding noise), exactly the canonical form.
        const n = norm3([value[1], value[2], value[3]]);
        if (Math.abs(value[0]) > 1e-3 * n) {
          const c = quatCanonical(value);
          const norm = Math.hypot(...c);
          expect(back).toBeCloseToEntries(c.map((x) => x / norm), 1e-15);
        }
      }),
      { numRuns: 200 },
    );
  });

  it('matrix → quat → matrix and matrix → Euler → matrix reproduce m per entry', () => {
    fc.assert(
      fc.property(samples.matrix, ({ value }) => {
        expect(log.measure('matrix → quat → matrix (vs m)', maxEntryError(quatToMatrix(matrixToQuat(value)), value))).toBeLessThanOrEqual(
          ERROR_BUDGET,
        );
        const [first, second] = matrixToEuler(value).solutions;
        expect(log.measure('matrix → euler → matrix (vs m)', maxEntryError(eulerToMatrix(first), value))).toBeLessThanOrEqual(ERROR_BUDGET);
        expect(maxEntryError(eulerToMatrix(second), value)).toBeLessThanOrEqual(ERROR_BUDGET);
      }),
      { numRuns: 200 },
    );
  });

  it('axis-angle (unit axis, angle in (0, π)) → quat → axis-angle gives the same axis and angle', () => {
    fc.assert(
      fc.property(unitVector, uniform(1e-6, Math.PI - 1e-6), (axis, angle) => {
        const back = quatToAxisAngle(axisAngleToQuat(axis, angle));
        expect(Math.abs(back.angle - angle)).toBeLessThanOrEqual(2e-15);
        expect(back.axis).toBeCloseToEntries(axis, 1e-15);
      }),
      { numRuns: 300 },
    );
  });

  it('rotation vector of length < π → quat → rotation vector gives the same vector', () => {
    fc.assert(
      fc.property(unitVector, uniform(0, Math.PI - 1e-6), (u, length) => {
        const v = scale3(u, length);
        expect(quatToRotationVector(rotationVectorToQuat(v))).toBeCloseToEntries(v, 2e-15);
      }),
      { numRuns: 300 },
    );
  });

  it('a rotation vector longer than π comes back as the shorter one, 2π shorter along the same line', () => {
    fc.assert(
      fc.property(unitVector, uniform(Math.PI + 1e-6, 2 * Math.PI - 1e-6), (u, length) => {
        const back = quatToRotationVector(rotationVectorToQuat(scale3(u, length)));
        expect(back).toBeCloseToEntries(scale3(u, length - 2 * Math.PI), 4e-15);
      }),
      { numRuns: 300 },
    );
  });
});
