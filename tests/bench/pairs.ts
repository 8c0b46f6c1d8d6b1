/**
 * The benchmark pairs: each function of our math core next to the call a user would make instead (gl-matrix with
 * Float64Array, or three.js with reused objects). rotation.bench.ts loads this module bundled (see bundle.ts).
 *
 * Each side's run() makes POOL_SIZE calls, one per pooled input, and returns the sum of every output component, which
 * the caller adds to a sink: all outputs are used, so nothing can be dead-code eliminated, on either side alike.
 * Every run() is its own function literal with the call written out in its loop, so each call site has its own
 * (monomorphic) type feedback and can be inlined, as in an app; no shared `fn(x)` helper makes them megamorphic.
 *
 * check() verifies once, before timing, that both sides compute the same rotation for every pooled input (through
 * the conventions: gl-matrix quat is [x, y, z, w], matrices are column-major), so each ratio compares like with like.
 */
import { GL, OURS, POOL_SIZE, THREE } from './pool';
import { EULER_SEQUENCE_PAIRS } from './eulerSequencePairs';

export { POOL_SIZE };
import { mat3, mat4, quat, vec3 } from 'gl-matrix';
import { Euler as ThreeEuler, Matrix4 } from 'three';
import {
  arcballPoint,
  arcballRotation,
  axisAngleToMatrix,
  eulerToMatrix,
  matrixToAxisAngle,
  matrixToEuler,
  matrixToQuat,
  quatMultiply,
  quatNorm,
  quatNormalize,
  quatToMatrix,
  rotationVectorToMatrix,
  type Mat3,
  type Quat,
} from '../../src/math/index';

export interface Side {
  /** What the user writes, as shown in the output. */
  readonly label: string;
  /** POOL_SIZE calls; returns a checksum of all outputs. */
  readonly run: () => number;
}

export interface Pair {
  /** Our function (the row of the summary table). */
  readonly name: string;
  readonly ours: Side;
  readonly theirs: Side;
  /** Throws if the two sides disagree on some pooled input. */
  readonly check: () => void;
  /** What differs in the work done, if anything: shown under the table. */
  readonly note?: string;
}

const N = POOL_SIZE;

// Reused output objects, as a gl-matrix or three.js user keeps them.
// Float64Array (see pool.ts), typed as such so the checksums need no casts.
const outQ = quat.create() as Float64Array;
const outQ2 = quat.create() as Float64Array;
const outM3 = mat3.create() as Float64Array;
const outM4 = mat4.create() as Float64Array;
const outV3 = vec3.create() as Float64Array;
const outAxis = vec3.create() as Float64Array;
const outPoint = new Float64Array(3);
const outMatrix4 = new Matrix4();
const outEuler = new ThreeEuler(0, 0, 0, 'ZYX');

// Output checksums: every component counts.
const sumQuat = (q: Quat): number => q[0] + q[1] + q[2] + q[3];
const sumMat3 = (m: Mat3): number => m[0] + m[1] + m[2] + m[3] + m[4] + m[5] + m[6] + m[7] + m[8];
const sum3 = (a: Float64Array): number => a[0]! + a[1]! + a[2]!;
const sum4 = (a: Float64Array): number => a[0]! + a[1]! + a[2]! + a[3]!;
const sum9 = (a: Float64Array): number => a[0]! + a[1]! + a[2]! + a[3]! + a[4]! + a[5]! + a[6]! + a[7]! + a[8]!;
/** The 3×3 rotation part of a column-major 4×4: gl-matrix mat4 and three.js Matrix4.elements (two helpers, so each
 * sees one array type). */
const sumRot4 = (e: Float64Array): number => e[0]! + e[1]! + e[2]! + e[4]! + e[5]! + e[6]! + e[8]! + e[9]! + e[10]!;
const sumRot4Three = (e: readonly number[]): number =>
  e[0]! + e[1]! + e[2]! + e[4]! + e[5]! + e[6]! + e[8]! + e[9]! + e[10]!;

// --- Checks ----------------------------------------------------------------------------------------------------
const TOL = 1e-9;

function expectClose(what: string, i: number, actual: ArrayLike<number>, expected: ArrayLike<number>, tol = TOL): void {
  for (let k = 0; k < expected.length; k++) {
    if (!(Math.abs(actual[k]! - expected[k]!) <= tol)) {
      throw new Error(
        `${what}: the two sides disagree on pooled input ${i}, component ${k}: ${actual[k]} vs ${expected[k]}.`,
      );
    }
  }
}

/** Our [w, x, y, z] vs gl-matrix [x, y, z, w], optionally up to sign (q and −q are one rotation). */
function expectSameQuat(what: string, i: number, ours: Quat, gl: ArrayLike<number>, upToSign = false, tol = TOL): void {
  const s = upToSign && ours[0] * gl[3]! + ours[1] * gl[0]! + ours[2] * gl[1]! + ours[3] * gl[2]! < 0 ? -1 : 1;
  expectClose(what, i, [ours[1], ours[2], ours[3], ours[0]], Array.from(gl, (c) => s * c), tol);
}

/** Our row-major Mat3 vs a column-major 3×3 (stride 3) or the rotation part of a column-major 4×4 (stride 4). */
function expectSameMatrix(what: string, i: number, ours: Mat3, colMajor: ArrayLike<number>, stride: 3 | 4): void {
  const rowMajor: number[] = [];
  for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) rowMajor.push(colMajor[c * stride + r]!);
  expectClose(what, i, ours, rowMajor);
}

const forEachInput = (body: (i: number) => void): void => {
  for (let i = 0; i < N; i++) body(i);
};

// --- The pairs -------------------------------------------------------------------------------------------------
export const PAIRS: readonly Pair[] = [
  {
    name: 'quatMultiply',
    ours: {
      label: 'quatMultiply(a, b)',
      run() {
        const A = OURS.quatsA, B = OURS.quatsB;
        let s = 0;
        for (let i = 0; i < N; i++) s += sumQuat(quatMultiply(A[i]!, B[i]!));
        return s;
      },
    },
    theirs: {
      label: 'gl-matrix quat.multiply(out, a, b)',
      run() {
        const A = GL.quatsA, B = GL.quatsB;
        let s = 0;
        for (let i = 0; i < N; i++) {
          quat.multiply(outQ, A[i]!, B[i]!);
          s += sum4(outQ);
        }
        return s;
      },
    },
    check: () =>
      forEachInput((i) =>
        expectSameQuat('quatMultiply', i, quatMultiply(OURS.quatsA[i]!, OURS.quatsB[i]!), quat.multiply(outQ, GL.quatsA[i]!, GL.quatsB[i]!)),
      ),
  },
  {
    name: 'quatToMatrix',
    ours: {
      label: 'quatToMatrix(q)',
      run() {
        const Q = OURS.quatsA;
        let s = 0;
        for (let i = 0; i < N; i++) s += sumMat3(quatToMatrix(Q[i]!));
        return s;
      },
    },
    theirs: {
      label: 'gl-matrix mat3.fromQuat(out, q)',
      run() {
        const Q = GL.quatsA;
        let s = 0;
        for (let i = 0; i < N; i++) {
          mat3.fromQuat(outM3, Q[i]!);
          s += sum9(outM3);
        }
        return s;
      },
    },
    check: () =>
      forEachInput((i) => expectSameMatrix('quatToMatrix', i, quatToMatrix(OURS.quatsA[i]!), mat3.fromQuat(outM3, GL.quatsA[i]!), 3)),
    note: 'ours accepts any non-zero q (scales by 2/‖q‖²); mat3.fromQuat assumes ‖q‖ = 1.',
  },
  {
    name: 'matrixToQuat',
    ours: {
      label: 'matrixToQuat(m)',
      run() {
        const M = OURS.mats;
        let s = 0;
        for (let i = 0; i < N; i++) s += sumQuat(matrixToQuat(M[i]!));
        return s;
      },
    },
    theirs: {
      label: 'gl-matrix quat.fromMat3(out, m)',
      run() {
        const M = GL.mats;
        let s = 0;
        for (let i = 0; i < N; i++) {
          quat.fromMat3(outQ, M[i]!);
          s += sum4(outQ);
        }
        return s;
      },
    },
    check: () =>
      forEachInput((i) => expectSameQuat('matrixToQuat', i, matrixToQuat(OURS.mats[i]!), quat.fromMat3(outQ, GL.mats[i]!), true)),
    note: 'ours checks that m is a rotation (MᵀM ≈ I, det > 0), renormalises and canonicalises (w ≥ 0); fromMat3 does none of these.',
  },
  {
    name: 'matrixToAxisAngle',
    ours: {
      label: 'matrixToAxisAngle(m)',
      run() {
        const M = OURS.mats;
        let s = 0;
        for (let i = 0; i < N; i++) {
          const { axis, angle } = matrixToAxisAngle(M[i]!);
          s += axis[0] + axis[1] + axis[2] + angle;
        }
        return s;
      },
    },
    theirs: {
      label: 'gl-matrix quat.fromMat3 + quat.getAxisAngle',
      run() {
        const M = GL.mats;
        let s = 0;
        for (let i = 0; i < N; i++) {
          const angle = quat.getAxisAngle(outAxis, quat.fromMat3(outQ, M[i]!));
          s += sum3(outAxis) + angle;
        }
        return s;
      },
    },
    check: () =>
      forEachInput((i) => {
        const { axis, angle } = matrixToAxisAngle(OURS.mats[i]!);
        let glAngle = quat.getAxisAngle(outAxis, quat.fromMat3(outQ, GL.mats[i]!));
        const glAxis = Array.from(outAxis);
        // getAxisAngle returns an angle in [0, 2π]; ours is in [0, π] (the same rotation about −axis).
        if (glAngle > Math.PI) {
          glAngle = 2 * Math.PI - glAngle;
          for (let k = 0; k < 3; k++) glAxis[k] = -glAxis[k]!;
        }
        // acos loses digits near 0 and π, hence the looser tolerance.
        expectClose('matrixToAxisAngle', i, [...axis, angle], [...glAxis, glAngle], 1e-6);
      }),
    note: 'ours: rotation check + Shepperd + atan2 (accurate near 0 and π); gl-matrix: acos (loses digits there), angle in [0, 2π].',
  },
  {
    name: 'axisAngleToMatrix',
    ours: {
      label: 'axisAngleToMatrix(axis, angle)',
      run() {
        const X = OURS.axes, T = OURS.angles;
        let s = 0;
        for (let i = 0; i < N; i++) s += sumMat3(axisAngleToMatrix(X[i]!, T[i]!));
        return s;
      },
    },
    theirs: {
      label: 'gl-matrix quat.setAxisAngle + mat3.fromQuat',
      run() {
        const X = GL.axes, T = GL.angles;
        let s = 0;
        for (let i = 0; i < N; i++) {
          mat3.fromQuat(outM3, quat.setAxisAngle(outQ, X[i]!, T[i]!));
          s += sum9(outM3);
        }
        return s;
      },
    },
    check: () =>
      forEachInput((i) =>
        expectSameMatrix(
          'axisAngleToMatrix',
          i,
          axisAngleToMatrix(OURS.axes[i]!, OURS.angles[i]!),
          mat3.fromQuat(outM3, quat.setAxisAngle(outQ, GL.axes[i]!, GL.angles[i]!)),
          3,
        ),
      ),
    note: 'ours normalises the axis (the pool holds unit axes); quat.setAxisAngle requires a unit axis.',
  },
  {
    name: 'axisAngleToMatrix',
    ours: {
      label: 'axisAngleToMatrix(axis, angle)',
      run() {
        const X = OURS.axes, T = OURS.angles;
        let s = 0;
        for (let i = 0; i < N; i++) s += sumMat3(axisAngleToMatrix(X[i]!, T[i]!));
        return s;
      },
    },
    theirs: {
      label: 'gl-matrix mat4.fromRotation(out, angle, axis)',
      run() {
        const X = GL.axes, T = GL.angles;
        let s = 0;
        for (let i = 0; i < N; i++) {
          mat4.fromRotation(outM4, T[i]!, X[i]!);
          s += sumRot4(outM4);
        }
        return s;
      },
    },
    check: () =>
      forEachInput((i) =>
        expectSameMatrix(
          'axisAngleToMatrix',
          i,
          axisAngleToMatrix(OURS.axes[i]!, OURS.angles[i]!),
          mat4.fromRotation(outM4, GL.angles[i]!, GL.axes[i]!)!,
          4,
        ),
      ),
    note: 'mat4.fromRotation normalises the axis too (Rodrigues with 1 − cos: loses digits at small angles).',
  },
  {
    name: 'quatNormalize',
    ours: {
      label: 'quatNormalize(q)',
      run() {
        const Q = OURS.quatsScaled;
        let s = 0;
        for (let i = 0; i < N; i++) s += sumQuat(quatNormalize(Q[i]!));
        return s;
      },
    },
    theirs: {
      label: 'gl-matrix quat.normalize(out, q)',
      run() {
        const Q = GL.quatsScaled;
        let s = 0;
        for (let i = 0; i < N; i++) {
          quat.normalize(outQ, Q[i]!);
          s += sum4(outQ);
        }
        return s;
      },
    },
    check: () =>
      forEachInput((i) => expectSameQuat('quatNormalize', i, quatNormalize(OURS.quatsScaled[i]!), quat.normalize(outQ, GL.quatsScaled[i]!))),
    note: 'ours divides by ‖q‖ (4 divisions) and throws on a zero q; gl-matrix multiplies by 1/√… and returns 0 for it.',
  },
  {
    name: 'quatNorm',
    ours: {
      label: 'quatNorm(q)',
      run() {
        const Q = OURS.quatsScaled;
        let s = 0;
        for (let i = 0; i < N; i++) s += quatNorm(Q[i]!);
        return s;
      },
    },
    theirs: {
      label: 'gl-matrix quat.length(q)',
      run() {
        const Q = GL.quatsScaled;
        let s = 0;
        for (let i = 0; i < N; i++) s += quat.length(Q[i]!);
        return s;
      },
    },
    check: () =>
      forEachInput((i) => expectClose('quatNorm', i, [quatNorm(OURS.quatsScaled[i]!)], [quat.length(GL.quatsScaled[i]!)])),
  },
  {
    name: 'eulerToMatrix',
    ours: {
      label: 'eulerToMatrix(e)',
      run() {
        const E = OURS.eulers;
        let s = 0;
        for (let i = 0; i < N; i++) s += sumMat3(eulerToMatrix(E[i]!));
        return s;
      },
    },
    theirs: {
      label: "three.js m4.makeRotationFromEuler(e 'ZYX')",
      run() {
        const E = THREE.eulers;
        let s = 0;
        for (let i = 0; i < N; i++) {
          outMatrix4.makeRotationFromEuler(E[i]!);
          s += sumRot4Three(outMatrix4.elements);
        }
        return s;
      },
    },
    check: () =>
      forEachInput((i) =>
        expectSameMatrix('eulerToMatrix', i, eulerToMatrix(OURS.eulers[i]!), outMatrix4.makeRotationFromEuler(THREE.eulers[i]!).elements, 4),
      ),
    note: 'makeRotationFromEuler also writes the other 7 entries of the 4×4 and branches on the order string.',
  },
  {
    name: 'eulerToMatrix',
    ours: {
      label: 'eulerToMatrix(e)',
      run() {
        const E = OURS.eulers;
        let s = 0;
        for (let i = 0; i < N; i++) s += sumMat3(eulerToMatrix(E[i]!));
        return s;
      },
    },
    theirs: {
      label: "gl-matrix quat.fromEuler(q, °, 'zyx') + mat3.fromQuat",
      run() {
        const D = GL.eulerDegrees;
        let s = 0;
        for (let i = 0; i < N; i++) {
          const d = D[i]!;
          mat3.fromQuat(outM3, quat.fromEuler(outQ, d[0]!, d[1]!, d[2]!, 'zyx'));
          s += sum9(outM3);
        }
        return s;
      },
    },
    check: () =>
      forEachInput((i) => {
        const d = GL.eulerDegrees[i]!;
        expectSameMatrix('eulerToMatrix', i, eulerToMatrix(OURS.eulers[i]!), mat3.fromQuat(outM3, quat.fromEuler(outQ, d[0]!, d[1]!, d[2]!, 'zyx')), 3);
      }),
    note: 'quat.fromEuler takes degrees (the pool holds degrees for it).',
  },
  {
    name: 'matrixToEuler',
    ours: {
      label: 'matrixToEuler(m)',
      run() {
        const M = OURS.mats;
        let s = 0;
        for (let i = 0; i < N; i++) {
          const { solutions: [a, b], gimbalLock } = matrixToEuler(M[i]!);
          s += a.phi + a.theta + a.psi + b.phi + b.theta + b.psi + (gimbalLock ? 1 : 0);
        }
        return s;
      },
    },
    theirs: {
      label: "three.js e.setFromRotationMatrix(m4, 'ZYX')",
      run() {
        const M = THREE.matrices;
        let s = 0;
        for (let i = 0; i < N; i++) {
          const e = outEuler.setFromRotationMatrix(M[i]!, 'ZYX');
          s += e.x + e.y + e.z;
        }
        return s;
      },
    },
    check: () =>
      forEachInput((i) => {
        const [first] = matrixToEuler(OURS.mats[i]!).solutions;
        const e = outEuler.setFromRotationMatrix(THREE.matrices[i]!, 'ZYX');
        // three.js takes theta from asin, which keeps fewer digits than atan2.
        expectClose('matrixToEuler', i, [first.phi, first.theta, first.psi], [e.x, e.y, e.z], 1e-7);
      }),
    note: 'ours checks that m is a rotation and returns both solutions and a gimbal-lock flag; three.js returns one (asin).',
  },
  {
    name: 'rotationVectorToMatrix',
    ours: {
      label: 'rotationVectorToMatrix(v)',
      run() {
        const V = OURS.rotationVectors;
        let s = 0;
        for (let i = 0; i < N; i++) s += sumMat3(rotationVectorToMatrix(V[i]!));
        return s;
      },
    },
    theirs: {
      label: 'gl-matrix vec3.length, scale, quat.setAxisAngle, mat3.fromQuat',
      run() {
        const V = GL.rotationVectors;
        let s = 0;
        for (let i = 0; i < N; i++) {
          const v = V[i]!;
          const angle = vec3.length(v);
          if (angle === 0) mat3.identity(outM3);
          else mat3.fromQuat(outM3, quat.setAxisAngle(outQ, vec3.scale(outV3, v, 1 / angle), angle));
          s += sum9(outM3);
        }
        return s;
      },
    },
    check: () =>
      forEachInput((i) => {
        const v = GL.rotationVectors[i]!;
        const angle = vec3.length(v);
        mat3.fromQuat(outM3, quat.setAxisAngle(outQ, vec3.scale(outV3, v, 1 / angle), angle));
        expectSameMatrix('rotationVectorToMatrix', i, rotationVectorToMatrix(OURS.rotationVectors[i]!), outM3, 3);
      }),
  },
  {
    name: 'arcballRotation',
    ours: {
      label: 'arcballRotation(m0, m1)',
      run() {
        const A = OURS.arcballStarts, B = OURS.arcballEnds;
        let s = 0;
        for (let i = 0; i < N; i++) s += sumQuat(arcballRotation(A[i]!, B[i]!));
        return s;
      },
    },
    theirs: {
      label: 'gl-matrix quat.rotationTo(out, a, b)',
      run() {
        const A = GL.arcballStarts, B = GL.arcballEnds;
        let s = 0;
        for (let i = 0; i < N; i++) {
          quat.rotationTo(outQ2, A[i]!, B[i]!);
          s += sum4(outQ2);
        }
        return s;
      },
    },
    check: () =>
      forEachInput((i) =>
        expectSameQuat(
          'arcballRotation',
          i,
          arcballRotation(OURS.arcballStarts[i]!, OURS.arcballEnds[i]!),
          quat.rotationTo(outQ2, GL.arcballStarts[i]!, GL.arcballEnds[i]!),
          false,
          // rotationTo's cross product goes through a temporary made by vec3.create() when gl-matrix loads, before
          // setMatrixArrayType: a Float32Array, so its result has float32 precision.
          1e-6,
        ),
      ),
    note:
      'ours accepts non-unit points (divides by ‖m0‖‖m1‖) and is accurate near π; rotationTo needs unit vectors ' +
      '(the pool has them) and rounds the cross product to float32 (a module-level Float32Array temporary).',
  },
  {
    name: 'arcballPoint',
    ours: {
      label: 'arcballPoint(x, y, r)',
      run() {
        const X = OURS.screenX, Y = OURS.screenY;
        let s = 0;
        for (let i = 0; i < N; i++) {
          const p = arcballPoint(X[i]!, Y[i]!, 1);
          s += p[0] + p[1] + p[2];
        }
        return s;
      },
    },
    theirs: {
      label: 'inline Holroyd formula, out-parameter (no library has one)',
      run() {
        const X = OURS.screenX, Y = OURS.screenY;
        let s = 0;
        for (let i = 0; i < N; i++) s += sum3(inlineArcballPoint(outPoint, X[i]!, Y[i]!, 1));
        return s;
      },
    },
    check: () =>
      forEachInput((i) =>
        expectClose('arcballPoint', i, arcballPoint(OURS.screenX[i]!, OURS.screenY[i]!, 1), inlineArcballPoint(outPoint, OURS.screenX[i]!, OURS.screenY[i]!, 1)),
      ),
    note: 'neither gl-matrix nor three.js has an arcball point function (three.js ArcballControls keeps its own private); the counterpart is the formula a user would inline: no validation, no overflow-safe norm.',
  },
  ...EULER_SEQUENCE_PAIRS,
];

/** Holroyd's m(x, y) as a user would write it: gl-matrix style, unchecked, plain Math.sqrt. */
function inlineArcballPoint(out: Float64Array, x: number, y: number, r: number): Float64Array {
  const d2 = x * x + y * y;
  const r2 = r * r;
  if (d2 < r2 / 2) {
    out[0] = x;
    out[1] = y;
    out[2] = Math.sqrt(r2 - d2);
  } else {
    const z = r2 / (2 * Math.sqrt(d2));
    const k = r / Math.sqrt(d2 + z * z);
    out[0] = k * x;
    out[1] = k * y;
    out[2] = k * z;
  }
  return out;
}

/** Runs every check(); throws on the first disagreement. */
export function checkAllPairs(): void {
  for (const pair of PAIRS) pair.check();
}
