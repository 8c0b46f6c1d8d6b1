/**
 * Benchmark pairs for the Euler sequences (src/math/euler.ts), added to PAIRS in ./pairs.ts: for each of three.js's
 * six orders (intrinsic 'XYZ' … 'ZYX' in SciPy's notation) our sequence functions next to three.js Euler ↔ Matrix4,
 * and eulerSequenceToQuat next to gl-matrix quat.fromEuler (whose order 'xyz' is intrinsic too: q = qx ⊗ qy ⊗ qz).
 *
 * As in ./pairs.ts, every run() is its own function literal with the call written out, the sequence a constant, so
 * each call site has its own type feedback, as in an app that works in one convention.
 * Angles: the pool's [phi, theta, psi] taken as [α, β, γ] in letter order (|β| ≤ 1.5, so away from gimbal lock).
 * three.js and gl-matrix take the angles by axis (x, y, z) instead: x is the angle of the letter X, and so on.
 */
import { mat3, quat } from 'gl-matrix';
import { Euler as ThreeEuler, Matrix4 } from 'three';
import {
  eulerSequenceToMatrix,
  eulerSequenceToQuat,
  matrixToEulerSequence,
  quatToMatrix,
  type EulerSequence,
  type Mat3,
  type Quat,
  type Vec3,
} from '../../src/math/index';
import type { Pair } from './pairs';
import { OURS, POOL_SIZE, THREE } from './pool';

const N = POOL_SIZE;

type ThreeOrder = 'XYZ' | 'YXZ' | 'ZXY' | 'ZYX' | 'YZX' | 'XZY';

/** Letter-order angles, for our side (the same for every sequence). */
const ANGLES: readonly Vec3[] = OURS.eulers.map((e): Vec3 => [e.phi, e.theta, e.psi]);

/** Angle of each axis x, y, z for a letter-order [α, β, γ] in `order`. */
function byAxis(angles: Vec3, order: ThreeOrder): [number, number, number] {
  const out: [number, number, number] = [0, 0, 0];
  for (let n = 0; n < 3; n++) out['XYZ'.indexOf(order[n]!)] = angles[n]!;
  return out;
}

function threeEulers(order: ThreeOrder): readonly ThreeEuler[] {
  return ANGLES.map((a) => new ThreeEuler(...byAxis(a, order), order));
}

function glDegrees(order: ThreeOrder): readonly Float64Array[] {
  return ANGLES.map((a) => Float64Array.from(byAxis(a, order), (r) => (r * 180) / Math.PI));
}

const POOLS = {
  threeXYZ: threeEulers('XYZ'), threeYXZ: threeEulers('YXZ'), threeZXY: threeEulers('ZXY'),
  threeZYX: threeEulers('ZYX'), threeYZX: threeEulers('YZX'), threeXZY: threeEulers('XZY'),
  glXYZ: glDegrees('XYZ'), glYXZ: glDegrees('YXZ'), glZXY: glDegrees('ZXY'),
  glZYX: glDegrees('ZYX'), glYZX: glDegrees('YZX'), glXZY: glDegrees('XZY'),
};

// Reused output objects, as a three.js or gl-matrix user keeps them.
const outMatrix4 = new Matrix4();
const outEuler = new ThreeEuler();
const outQ = quat.create() as Float64Array;
const outM3 = mat3.create() as Float64Array;

const sumMat3 = (m: Mat3): number => m[0] + m[1] + m[2] + m[3] + m[4] + m[5] + m[6] + m[7] + m[8];
const sumQuat = (q: Quat): number => q[0] + q[1] + q[2] + q[3];
const sumRot4 = (e: readonly number[]): number => e[0]! + e[1]! + e[2]! + e[4]! + e[5]! + e[6]! + e[8]! + e[9]! + e[10]!;
const sum4 = (a: Float64Array): number => a[0]! + a[1]! + a[2]! + a[3]!;
/** Our result: both solutions and the flag. */
const sumSolutions = (r: ReturnType<typeof matrixToEulerSequence>): number => {
  const a = r.solutions[0], b = r.solutions[1];
  return a[0] + a[1] + a[2] + b[0] + b[1] + b[2] + (r.gimbalLock ? 1 : 0);
};

const TOL = 1e-9;

function expectClose(what: string, i: number, actual: ArrayLike<number>, expected: ArrayLike<number>, tol = TOL): void {
  for (let k = 0; k < expected.length; k++) {
    if (!(Math.abs(actual[k]! - expected[k]!) <= tol)) {
      throw new Error(`${what}: the two sides disagree on pooled input ${i}, component ${k}: ${actual[k]} vs ${expected[k]}.`);
    }
  }
}

/** Our row-major Mat3 against the rotation part of a column-major 4×4. */
function rowMajorOf4(e: ArrayLike<number>): number[] {
  return [e[0]!, e[4]!, e[8]!, e[1]!, e[5]!, e[9]!, e[2]!, e[6]!, e[10]!];
}

function toMatrixPair(order: ThreeOrder, ours: () => number, theirs: () => number): Pair {
  const sequence = order as EulerSequence;
  const eulers = threeEulers(order);
  return {
    ...(order === 'XYZ' && {
      note:
        'ours checks its input, looks up the sequence and returns a new array, gathered from the base matrix by the ' +
        "sequence's permutation (the seed's eulerToMatrix returns the base matrix itself); three.js writes into a Matrix4 it keeps.",
    }),
    name: `eulerSequenceToMatrix '${order}'`,
    ours: { label: `eulerSequenceToMatrix(a, '${order}')`, run: ours },
    theirs: { label: `three.js m4.makeRotationFromEuler(e '${order}')`, run: theirs },
    check: () => {
      for (let i = 0; i < N; i++) {
        const three = rowMajorOf4(outMatrix4.makeRotationFromEuler(eulers[i]!).elements);
        expectClose(`eulerSequenceToMatrix '${order}'`, i, eulerSequenceToMatrix(ANGLES[i]!, sequence), three);
      }
    },
  };
}

function fromMatrixPair(order: ThreeOrder, ours: () => number, theirs: () => number): Pair {
  const sequence = order as EulerSequence;
  return {
    name: `matrixToEulerSequence '${order}'`,
    ours: { label: `matrixToEulerSequence(m, '${order}')`, run: ours },
    theirs: { label: `three.js e.setFromRotationMatrix(m4, '${order}')`, run: theirs },
    check: () => {
      for (let i = 0; i < N; i++) {
        const [first] = matrixToEulerSequence(OURS.mats[i]!, sequence).solutions;
        const e = outEuler.setFromRotationMatrix(THREE.matrices[i]!, order);
        const three = [e.x, e.y, e.z];
        const oursByAxis = byAxis(first, order);
        // three.js takes the middle angle from asin, which keeps fewer digits than atan2.
        expectClose(`matrixToEulerSequence '${order}'`, i, oursByAxis, three, 1e-7);
      }
    },
    ...(order === 'XYZ' && {
      note: 'ours checks that m is a rotation and returns both solutions and a gimbal-lock flag; three.js returns one (asin).',
    }),
  };
}

function toQuatPair(order: ThreeOrder, ours: () => number, theirs: () => number): Pair {
  const sequence = order as EulerSequence;
  const degrees = glDegrees(order);
  const glOrder = order.toLowerCase() as Lowercase<ThreeOrder>;
  return {
    name: `eulerSequenceToQuat '${order}'`,
    ours: { label: `eulerSequenceToQuat(a, '${order}')`, run: ours },
    theirs: { label: `gl-matrix quat.fromEuler(q, °, '${glOrder}')`, run: theirs },
    check: () => {
      for (let i = 0; i < N; i++) {
        const d = degrees[i]!;
        const gl = quat.fromEuler(outQ, d[0]!, d[1]!, d[2]!, glOrder);
        // Through matrices, so that q and −q count as the same.
        const theirsM = mat3.fromQuat(outM3, gl);
        const theirsRowMajor = [0, 3, 6, 1, 4, 7, 2, 5, 8].map((k) => theirsM[k]!);
        expectClose(`eulerSequenceToQuat '${order}'`, i, quatToMatrix(eulerSequenceToQuat(ANGLES[i]!, sequence)), theirsRowMajor);
      }
    },
    ...(order === 'XYZ' && { note: 'quat.fromEuler takes degrees (the pool holds degrees for it) and does not check its input.' }),
  };
}

const A = ANGLES, M = OURS.mats, M4 = THREE.matrices, P = POOLS;

export const EULER_SEQUENCE_PAIRS: readonly Pair[] = [
  // Angles → matrix, three.js's six orders.
  toMatrixPair('XYZ',
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumMat3(eulerSequenceToMatrix(A[i]!, 'XYZ')); return s; },
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumRot4(outMatrix4.makeRotationFromEuler(P.threeXYZ[i]!).elements); return s; }),
  toMatrixPair('YXZ',
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumMat3(eulerSequenceToMatrix(A[i]!, 'YXZ')); return s; },
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumRot4(outMatrix4.makeRotationFromEuler(P.threeYXZ[i]!).elements); return s; }),
  toMatrixPair('ZXY',
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumMat3(eulerSequenceToMatrix(A[i]!, 'ZXY')); return s; },
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumRot4(outMatrix4.makeRotationFromEuler(P.threeZXY[i]!).elements); return s; }),
  toMatrixPair('ZYX',
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumMat3(eulerSequenceToMatrix(A[i]!, 'ZYX')); return s; },
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumRot4(outMatrix4.makeRotationFromEuler(P.threeZYX[i]!).elements); return s; }),
  toMatrixPair('YZX',
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumMat3(eulerSequenceToMatrix(A[i]!, 'YZX')); return s; },
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumRot4(outMatrix4.makeRotationFromEuler(P.threeYZX[i]!).elements); return s; }),
  toMatrixPair('XZY',
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumMat3(eulerSequenceToMatrix(A[i]!, 'XZY')); return s; },
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumRot4(outMatrix4.makeRotationFromEuler(P.threeXZY[i]!).elements); return s; }),

  // Matrix → angles.
  fromMatrixPair('XYZ',
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumSolutions(matrixToEulerSequence(M[i]!, 'XYZ')); return s; },
    () => { let s = 0; for (let i = 0; i < N; i++) { const e = outEuler.setFromRotationMatrix(M4[i]!, 'XYZ'); s += e.x + e.y + e.z; } return s; }),
  fromMatrixPair('YXZ',
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumSolutions(matrixToEulerSequence(M[i]!, 'YXZ')); return s; },
    () => { let s = 0; for (let i = 0; i < N; i++) { const e = outEuler.setFromRotationMatrix(M4[i]!, 'YXZ'); s += e.x + e.y + e.z; } return s; }),
  fromMatrixPair('ZXY',
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumSolutions(matrixToEulerSequence(M[i]!, 'ZXY')); return s; },
    () => { let s = 0; for (let i = 0; i < N; i++) { const e = outEuler.setFromRotationMatrix(M4[i]!, 'ZXY'); s += e.x + e.y + e.z; } return s; }),
  fromMatrixPair('ZYX',
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumSolutions(matrixToEulerSequence(M[i]!, 'ZYX')); return s; },
    () => { let s = 0; for (let i = 0; i < N; i++) { const e = outEuler.setFromRotationMatrix(M4[i]!, 'ZYX'); s += e.x + e.y + e.z; } return s; }),
  fromMatrixPair('YZX',
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumSolutions(matrixToEulerSequence(M[i]!, 'YZX')); return s; },
    () => { let s = 0; for (let i = 0; i < N; i++) { const e = outEuler.setFromRotationMatrix(M4[i]!, 'YZX'); s += e.x + e.y + e.z; } return s; }),
  fromMatrixPair('XZY',
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumSolutions(matrixToEulerSequence(M[i]!, 'XZY')); return s; },
    () => { let s = 0; for (let i = 0; i < N; i++) { const e = outEuler.setFromRotationMatrix(M4[i]!, 'XZY'); s += e.x + e.y + e.z; } return s; }),

  // Angles → quaternion, against gl-matrix (degrees).
  toQuatPair('XYZ',
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumQuat(eulerSequenceToQuat(A[i]!, 'XYZ')); return s; },
    () => { let s = 0; for (let i = 0; i < N; i++) { const d = P.glXYZ[i]!; s += sum4(quat.fromEuler(outQ, d[0]!, d[1]!, d[2]!, 'xyz') as Float64Array); } return s; }),
  toQuatPair('YXZ',
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumQuat(eulerSequenceToQuat(A[i]!, 'YXZ')); return s; },
    () => { let s = 0; for (let i = 0; i < N; i++) { const d = P.glYXZ[i]!; s += sum4(quat.fromEuler(outQ, d[0]!, d[1]!, d[2]!, 'yxz') as Float64Array); } return s; }),
  toQuatPair('ZXY',
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumQuat(eulerSequenceToQuat(A[i]!, 'ZXY')); return s; },
    () => { let s = 0; for (let i = 0; i < N; i++) { const d = P.glZXY[i]!; s += sum4(quat.fromEuler(outQ, d[0]!, d[1]!, d[2]!, 'zxy') as Float64Array); } return s; }),
  toQuatPair('ZYX',
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumQuat(eulerSequenceToQuat(A[i]!, 'ZYX')); return s; },
    () => { let s = 0; for (let i = 0; i < N; i++) { const d = P.glZYX[i]!; s += sum4(quat.fromEuler(outQ, d[0]!, d[1]!, d[2]!, 'zyx') as Float64Array); } return s; }),
  toQuatPair('YZX',
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumQuat(eulerSequenceToQuat(A[i]!, 'YZX')); return s; },
    () => { let s = 0; for (let i = 0; i < N; i++) { const d = P.glYZX[i]!; s += sum4(quat.fromEuler(outQ, d[0]!, d[1]!, d[2]!, 'yzx') as Float64Array); } return s; }),
  toQuatPair('XZY',
    () => { let s = 0; for (let i = 0; i < N; i++) s += sumQuat(eulerSequenceToQuat(A[i]!, 'XZY')); return s; },
    () => { let s = 0; for (let i = 0; i < N; i++) { const d = P.glXZY[i]!; s += sum4(quat.fromEuler(outQ, d[0]!, d[1]!, d[2]!, 'xzy') as Float64Array); } return s; }),
];
