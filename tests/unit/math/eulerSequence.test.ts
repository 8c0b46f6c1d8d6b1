/**
 * Euler angles in all 24 sequences (src/math/euler.ts, src/math/eulerSequence.ts), in SciPy's notation:
 *   extrinsic 'abc' [α, β, γ]:  R = R_c(γ)·R_b(β)·R_a(α)      intrinsic 'ABC' [α, β, γ]:  R = R_A(α)·R_B(β)·R_C(γ)
 * Radians, one angle per letter in letter order. Checked against a 40-digit reference written here from these two
 * definitions (products of elementary rotations), against numbers computed with SciPy 1.10, and against three.js.
 */

import fc from 'fast-check';
import { Euler as ThreeEuler, Matrix4, Quaternion } from 'three';
import { afterAll, describe, expect, it } from 'vitest';
import {
  EULER_SEQUENCES,
  GIMBAL_LOCK_COS,
  counterpartSequence,
  describeEulerSequence,
  eulerSequenceToMatrix,
  eulerSequenceToQuat,
  gimbalLockCombination,
  matrixToEulerSequence,
  parseEulerSequence,
  quatToEulerSequence,
  quatToMatrix,
  type EulerSequence,
  type EulerSequenceSolutions,
  type Mat3,
  type Quat,
  type Vec3,
} from '../../../src/math';
import { ERROR_BUDGET, ErrorLog, LIBRARY_TOLERANCE, angleDifference, logUniform, uniform, unitQuat } from './helpers';
import {
  D,
  exact,
  geodesicError,
  maxEntryError,
  refAxisAngleToQuat,
  refMatMultiply,
  refQuatMultiply,
  refQuatToMatrix,
  roundMat3,
  type DMat3,
  type DQuat,
  type Dec,
} from './reference';

const log = new ErrorLog();
afterAll(() => log.report('eulerSequence.test.ts'));

const PI = Math.PI;
const DEG = PI / 180;
const S3 = Math.sqrt(3);

// ---------------------------------------------------------------------------------------------------------------------
// The reference: the definitions above, in 40 digits, from the sequence's letters (independently of src/math).

type Axis = 0 | 1 | 2;

function lettersOf(sequence: string): readonly [Axis, Axis, Axis] {
  return [...sequence.toLowerCase()].map((l) => 'xyz'.indexOf(l)) as unknown as [Axis, Axis, Axis];
}

const isIntrinsic = (sequence: string): boolean => sequence === sequence.toUpperCase();
const isProper = (sequence: string): boolean => sequence[0] === sequence[2];

const ONE = new D(1);
const ZERO = new D(0);

/** R_axis as the matrix with the given cosine and sine, e.g. Rx = [[1, 0, 0], [0, c, −s], [0, s, c]]. */
function refAxisRotation(axis: Axis, c: Dec, s: Dec): DMat3 {
  const m: Dec[] = [ONE, ZERO, ZERO, ZERO, ONE, ZERO, ZERO, ZERO, ONE];
  const u = (axis + 1) % 3, v = (axis + 2) % 3;
  m[3 * u + u] = c;
  m[3 * u + v] = s.neg();
  m[3 * v + u] = s;
  m[3 * v + v] = c;
  return m as unknown as DMat3;
}

/** The sequence's R from the cosine and sine of each angle (letter order). */
function refSequenceMatrixFromTrig(sequence: string, trig: readonly (readonly [Dec, Dec])[]): DMat3 {
  const [r1, r2, r3] = lettersOf(sequence).map((axis, n) => refAxisRotation(axis, trig[n]![0], trig[n]![1])) as [DMat3, DMat3, DMat3];
  return isIntrinsic(sequence) ? refMatMultiply(r1, refMatMultiply(r2, r3)) : refMatMultiply(r3, refMatMultiply(r2, r1));
}

/** The exact R of float angles. */
function refSequenceMatrix(angles: Vec3, sequence: string): DMat3 {
  return refSequenceMatrixFromTrig(sequence, angles.map((a) => [exact(a).cos(), exact(a).sin()] as const));
}

/** The exact quaternion of float angles, as the product of the three elementary quaternions in the same order. */
function refSequenceQuat(angles: Vec3, sequence: string): DQuat {
  const [q1, q2, q3] = lettersOf(sequence).map((axis, n) => {
    const unit: [number, number, number] = [0, 0, 0];
    unit[axis] = 1;
    return refAxisAngleToQuat(unit, angles[n]!);
  }) as [DQuat, DQuat, DQuat];
  return isIntrinsic(sequence) ? refQuatMultiply(q1, refQuatMultiply(q2, q3)) : refQuatMultiply(q3, refQuatMultiply(q2, q1));
}

/** Both solutions must reproduce m: the largest entry error of the exact matrices of the float angles. */
function reproductionError(m: Mat3 | DMat3, result: EulerSequenceSolutions, sequence: EulerSequence): number {
  return Math.max(...result.solutions.map((s) => maxEntryError(m, refSequenceMatrix(s, sequence))));
}

// ---------------------------------------------------------------------------------------------------------------------
// Arbitraries: angles in letter order, by how far the middle angle is from gimbal lock.

const outer = uniform(-PI, PI);

/** β at least 1e-3 from lock. */
const middleAwayFromLock = (sequence: string) =>
  isProper(sequence) ? uniform(1e-3, PI - 1e-3) : uniform(-PI / 2 + 1e-3, PI / 2 - 1e-3);

/** β within 1e-12 … 1e-3 of lock, or the float lock itself (Math.PI/2, 0 or Math.PI): δ = 0. */
const middleNearLock = (sequence: string, delta = fc.oneof(fc.constant(0), logUniform(1e-12, 1e-3))) =>
  fc.tuple(delta, fc.boolean()).map(([d, up]) =>
    isProper(sequence) ? (up ? d : PI - d) : up ? PI / 2 - d : -PI / 2 + d,
  );

const anglesWith = (middle: fc.Arbitrary<number>): fc.Arbitrary<Vec3> =>
  fc.tuple(outer, middle, outer).map((a): Vec3 => a);

/** The exact matrix at lock (cos β = 0 or sin β = 0 exactly) for float outer angles: [α, γ, which lock]. */
function refLockMatrix(sequence: string, a: number, c: number, up: boolean): DMat3 {
  const middle: readonly [Dec, Dec] = isProper(sequence) ? [up ? ONE : ONE.neg(), ZERO] : [ZERO, up ? ONE : ONE.neg()];
  return refSequenceMatrixFromTrig(sequence, [[exact(a).cos(), exact(a).sin()], middle, [exact(c).cos(), exact(c).sin()]]);
}

function expectInRange(sequence: string, result: EulerSequenceSolutions): void {
  const [first, second] = result.solutions;
  if (isProper(sequence)) {
    expect(first[1]).toBeGreaterThanOrEqual(0);
    expect(first[1]).toBeLessThanOrEqual(PI);
  } else {
    expect(Math.abs(first[1])).toBeLessThanOrEqual(PI / 2);
  }
  for (const s of result.solutions) {
    for (const angle of s) {
      expect(angle).toBeGreaterThan(-PI);
      expect(angle).toBeLessThanOrEqual(PI);
    }
  }
  // The other branch: [α + π, π − β, γ + π] or [α + π, −β, γ + π].
  const otherMiddle = isProper(sequence) ? -first[1] : PI - first[1];
  expect(Math.abs(angleDifference(second[0], first[0] + PI))).toBeLessThanOrEqual(1e-15);
  expect(Math.abs(angleDifference(second[1], otherMiddle))).toBeLessThanOrEqual(1e-15);
  expect(Math.abs(angleDifference(second[2], first[2] + PI))).toBeLessThanOrEqual(1e-15);
}

// ---------------------------------------------------------------------------------------------------------------------

describe('EULER_SEQUENCES, describeEulerSequence, parseEulerSequence', () => {
  it('lists the 24 sequences in the issue order: extrinsic Tait–Bryan, extrinsic proper, then the same intrinsic', () => {
    const extrinsic = ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx', 'xyx', 'xzx', 'yxy', 'yzy', 'zxz', 'zyz'];
    expect(EULER_SEQUENCES).toEqual([...extrinsic, ...extrinsic.map((s) => s.toUpperCase())]);
  });

  it.each<{ sequence: EulerSequence; axes: readonly number[]; intrinsic: boolean; proper: boolean }>([
    { sequence: 'xyz', axes: [0, 1, 2], intrinsic: false, proper: false },
    { sequence: 'yzx', axes: [1, 2, 0], intrinsic: false, proper: false },
    { sequence: 'zxz', axes: [2, 0, 2], intrinsic: false, proper: true },
    { sequence: 'ZYX', axes: [2, 1, 0], intrinsic: true, proper: false },
    { sequence: 'XZY', axes: [0, 2, 1], intrinsic: true, proper: false },
    { sequence: 'ZXZ', axes: [2, 0, 2], intrinsic: true, proper: true },
    { sequence: 'YXY', axes: [1, 0, 1], intrinsic: true, proper: true },
  ])('describes $sequence', ({ sequence, axes, intrinsic, proper }) => {
    expect(describeEulerSequence(sequence)).toEqual({ axes, intrinsic, proper });
  });

  it.each(EULER_SEQUENCES)('describes %s by its letters', (sequence) => {
    const d = describeEulerSequence(sequence);
    expect(d.axes.map((a) => 'xyz'[a]).join('')).toBe(sequence.toLowerCase());
    expect(d.intrinsic).toBe(isIntrinsic(sequence));
    expect(d.proper).toBe(isProper(sequence));
    expect(parseEulerSequence(sequence)).toBe(sequence);
  });

  it.each<{ text: string; reason: RegExp }>([
    { text: 'xyy', reason: /"xyy" is not an Euler sequence: it turns about y twice in a row/ },
    { text: 'XyZ', reason: /"XyZ" is not an Euler sequence: it mixes lowercase \(extrinsic\) and uppercase/ },
    { text: '', reason: /"" is not an Euler sequence: it is empty/ },
    { text: 'abc', reason: /"abc" is not an Euler sequence: "a" is not an axis/ },
    { text: 'xyzx', reason: /it has 4 characters, not 3/ },
    { text: ' xyz', reason: /it has 4 characters/ },
    { text: 'XX', reason: /it has 2 characters/ },
    { text: 'zzx', reason: /it turns about z twice in a row/ },
    { text: 'constructor', reason: /"constructor" is not an Euler sequence/ },
    { text: '__proto__', reason: /"__proto__" is not an Euler sequence/ },
    { text: 'toString', reason: /"toString" is not an Euler sequence/ },
    { text: 'x😀z', reason: /"😀" is not an axis/ },
    { text: 'xyz'.repeat(20), reason: /"xyzxyzxyzxyzxyzxyzxyzxyz…" is not an Euler sequence: it has 60 characters/ },
  ])('rejects $text with a RangeError that says why and names the valid forms', ({ text, reason }) => {
    expect(() => parseEulerSequence(text)).toThrow(RangeError);
    expect(() => parseEulerSequence(text)).toThrow(reason);
    expect(() => parseEulerSequence(text)).toThrow(/all lowercase for extrinsic .*'xyz', 'xzy', .*'zyz', or the same in uppercase/);
  });

  it('rejects a value that is not text', () => {
    expect(() => parseEulerSequence(undefined as unknown as string)).toThrow(/must be text, but it is undefined\./);
    expect(() => parseEulerSequence(null as unknown as string)).toThrow(/must be text, but it is null/);
  });

  it('every function that takes a sequence rejects a wrong one with the same RangeError', () => {
    const bad = 'xyy' as EulerSequence;
    for (const call of [
      () => eulerSequenceToMatrix([0, 0, 0], bad),
      () => eulerSequenceToQuat([0, 0, 0], bad),
      () => matrixToEulerSequence([1, 0, 0, 0, 1, 0, 0, 0, 1], bad),
      () => quatToEulerSequence([1, 0, 0, 0], bad),
      () => gimbalLockCombination(bad, [0, 0, 0]),
      () => describeEulerSequence(bad),
    ]) {
      expect(call).toThrow(RangeError);
      expect(call).toThrow(/"xyy" is not an Euler sequence/);
    }
  });
});

describe('counterpartSequence: the same rotation in the other frame, angles reversed', () => {
  it.each<[EulerSequence, EulerSequence]>([
    ['xyz', 'ZYX'], ['ZYX', 'xyz'], ['zxy', 'YXZ'], ['XZY', 'yzx'], ['zxz', 'ZXZ'], ['YXY', 'yxy'],
  ])("'%s' → '%s'", (sequence, counterpart) => {
    expect(counterpartSequence(sequence)).toBe(counterpart);
  });

  it.each(EULER_SEQUENCES)("'%s' [a, b, c] is its counterpart [c, b, a], and the counterpart's counterpart is itself", (sequence) => {
    const other = counterpartSequence(sequence);
    expect(EULER_SEQUENCES).toContain(other);
    expect(describeEulerSequence(other).intrinsic).toBe(!describeEulerSequence(sequence).intrinsic);
    expect(counterpartSequence(other)).toBe(sequence);
    const m = eulerSequenceToMatrix([0.3, -1.1, 2.5], sequence);
    expect(maxEntryError(m, eulerSequenceToMatrix([2.5, -1.1, 0.3], other))).toBeLessThanOrEqual(1e-15);
  });

  it('rejects a wrong sequence with the same RangeError as the others', () => {
    expect(() => counterpartSequence('xyy' as EulerSequence)).toThrow(RangeError);
    expect(() => counterpartSequence('xyy' as EulerSequence)).toThrow(/"xyy" is not an Euler sequence/);
  });
});

describe('eulerSequenceToMatrix', () => {
  // A quarter turn about the first, second or third letter's axis alone is that elementary rotation.
  const QUARTER: Record<Axis, Mat3> = {
    0: [1, 0, 0, 0, 0, -1, 0, 1, 0],
    1: [0, 0, 1, 0, 1, 0, -1, 0, 0],
    2: [0, -1, 0, 1, 0, 0, 0, 0, 1],
  };
  it.each(EULER_SEQUENCES)('%s: one angle of 90° alone is a quarter turn about its letter', (sequence) => {
    const axes = lettersOf(sequence);
    for (let n = 0; n < 3; n++) {
      const angles: [number, number, number] = [0, 0, 0];
      angles[n] = PI / 2;
      expect(eulerSequenceToMatrix(angles, sequence)).toBeCloseToEntries(QUARTER[axes[n]!], 1e-16);
    }
  });

  // Angles [90°, 60°, 30°] in letter order. With c = cos, s = sin: c90 = 0, s90 = 1, c60 = s30 = 1/2,
  // s60 = c30 = √3/2, so every entry is 0, ±1/4, ±1/2, ±3/4, ±√3/4 or ±√3/2. Written from the definitions by hand and
  // verified with SciPy 1.10.1: Rotation.from_euler(sequence, [90, 60, 30], degrees=True).as_matrix() (within 3e-16).
  // For example 'xyz' is Rz(30°)·Ry(60°)·Rx(90°), whose first column is (c30·c60, s30·c60, −s60) = (√3/4, 1/4, −√3/2).
  const q = S3 / 4, h = 0.5, t = 0.75, f = 0.25, r = S3 / 2;
  it.each<[EulerSequence, Mat3]>([
    ['xyz', [q, t, h, f, q, -r, -r, h, 0]],
    ['xzy', [q, h, t, r, 0, -h, -f, r, -q]],
    ['yxz', [-q, -f, r, t, q, h, -h, r, 0]],
    ['yzx', [0, -r, h, h, q, t, -r, f, q]],
    ['zxy', [q, -r, f, h, 0, -r, t, h, q]],
    ['zyx', [0, -h, r, r, -q, -f, h, t, q]],
    ['xyx', [h, r, 0, q, -f, -r, -t, q, -h]],
    ['xzx', [h, 0, r, t, -h, -q, q, r, -f]],
    ['yxy', [-f, q, r, r, h, 0, -q, t, -h]],
    ['yzy', [-h, -t, q, 0, h, r, -r, q, -f]],
    ['zxz', [-f, -r, q, q, -h, -t, r, 0, h]],
    ['zyz', [-h, -q, t, r, -f, q, 0, r, h]],
    ['XYZ', [q, -f, r, t, -q, -h, h, r, 0]],
    ['XZY', [q, -r, f, h, 0, -r, t, h, q]],
    ['YXZ', [q, t, h, f, q, -r, -r, h, 0]],
    ['YZX', [0, h, r, r, q, -f, -h, t, -q]],
    ['ZXY', [-q, -h, t, r, 0, h, -f, r, q]],
    ['ZYX', [0, -r, h, h, q, t, -r, f, q]],
    ['XYX', [h, q, t, r, -f, -q, 0, r, -h]],
    ['XZX', [h, -t, q, 0, -h, -r, r, q, -f]],
    ['YXY', [-f, r, q, q, h, -t, -r, 0, -h]],
    ['YZY', [-h, 0, r, t, h, q, -q, r, -f]],
    ['ZXZ', [-f, -q, r, r, -h, 0, q, t, h]],
    ['ZYZ', [-h, -r, 0, q, -f, r, -t, q, h]],
  ])('%s [90°, 60°, 30°], as SciPy computes it', (sequence, m) => {
    expect(eulerSequenceToMatrix([90 * DEG, 60 * DEG, 30 * DEG], sequence)).toBeCloseToEntries(m, 4e-16);
  });

  it.each<[EulerSequence, EulerSequence]>([
    ['xyz', 'ZYX'], ['xzy', 'YZX'], ['yxz', 'ZXY'], ['yzx', 'XZY'], ['zxy', 'YXZ'], ['zyx', 'XYZ'],
    ['xyx', 'XYX'], ['xzx', 'XZX'], ['yxy', 'YXY'], ['yzy', 'YZY'], ['zxz', 'ZXZ'], ['zyz', 'ZYZ'],
  ])("extrinsic '%s' [α, β, γ] is intrinsic '%s' [γ, β, α]", (extrinsic, intrinsic) => {
    fc.assert(
      fc.property(anglesWith(uniform(-PI, PI)), ([a, b, c]) => {
        const m = eulerSequenceToMatrix([a, b, c], extrinsic);
        expect(maxEntryError(m, eulerSequenceToMatrix([c, b, a], intrinsic))).toBeLessThanOrEqual(1e-15);
      }),
      { numRuns: 100 },
    );
  });

  it.each(EULER_SEQUENCES)('%s: is within the budget per entry of the definition (any angles in ±30 rad)', (sequence) => {
    fc.assert(
      fc.property(fc.tuple(uniform(-30, 30), uniform(-30, 30), uniform(-30, 30)), (angles) => {
        const error = maxEntryError(eulerSequenceToMatrix(angles, sequence), refSequenceMatrix(angles, sequence));
        return log.measure('eulerSequenceToMatrix (vs the definition), any angles', error, [sequence, angles]) <= ERROR_BUDGET;
      }),
      { numRuns: 10 },
    );
  });

  it.each<{ angles: unknown; message: RegExp }>([
    { angles: [0, Number.NaN, 0], message: /The 2nd angle of 'zxz' \(about x\) must be a finite number, but it is NaN/ },
    { angles: [Infinity, 0, 0], message: /The 1st angle of 'zxz' \(about z\) must be a finite number, but it is Infinity/ },
    { angles: [0, 0, null], message: /The 3rd angle of 'zxz' \(about z\) must be a finite number, but it is null/ },
    { angles: [0, 0], message: /The angles of 'zxz' must be an array of 3 numbers, one per letter, but they are 2 numbers/ },
    { angles: new Float64Array(3), message: /but they are a typed array/ },
    { angles: undefined, message: /but they are undefined/ },
  ])('rejects $angles with a RangeError that names the angle', ({ angles, message }) => {
    expect(() => eulerSequenceToMatrix(angles as Vec3, 'zxz')).toThrow(RangeError);
    expect(() => eulerSequenceToMatrix(angles as Vec3, 'zxz')).toThrow(message);
    expect(() => eulerSequenceToQuat(angles as Vec3, 'zxz')).toThrow(message);
  });

  it('takes finite angles whose sum overflows', () => {
    expect(eulerSequenceToMatrix([1e308, 1e308, 0], 'xyz').every(Number.isFinite)).toBe(true);
  });
});

describe('eulerSequenceToQuat', () => {
  const H = Math.SQRT1_2;
  it.each<[EulerSequence, Vec3, Quat]>([
    ['xyz', [PI / 2, 0, 0], [H, H, 0, 0]],
    ['zxz', [0, PI / 2, 0], [H, H, 0, 0]],
    ['ZYX', [PI / 2, 0, 0], [H, 0, 0, H]],
    ['YZY', [0, 0, -PI / 2], [H, 0, -H, 0]],
    // 'xyz' [90°, 0, 90°] = Rz(90°)·Rx(90°) and 'XYZ' [90°, 0, 90°] = Rx(90°)·Rz(90°): 120° about (1, 1, 1) and (1, −1, 1).
    ['xyz', [PI / 2, 0, PI / 2], [0.5, 0.5, 0.5, 0.5]],
    ['XYZ', [PI / 2, 0, PI / 2], [0.5, 0.5, -0.5, 0.5]],
    ['zxz', [PI, 0, 0], [0, 0, 0, 1]],
  ])('%s %j', (sequence, angles, expected) => {
    expect(eulerSequenceToQuat(angles, sequence)).toBeCloseToEntries(expected, 2.3e-16);
  });

  it.each(EULER_SEQUENCES)('%s: the same rotation as eulerSequenceToMatrix, within the budget of the definition', (sequence) => {
    fc.assert(
      fc.property(anglesWith(uniform(-PI, PI)), (angles) => {
        const q = eulerSequenceToQuat(angles, sequence);
        expect(maxEntryError(quatToMatrix(q), eulerSequenceToMatrix(angles, sequence))).toBeLessThanOrEqual(2e-15);
        const error = geodesicError(q, refSequenceQuat(angles, sequence));
        return log.measure('eulerSequenceToQuat (geodesic, vs the definition)', error, [sequence, angles]) <= ERROR_BUDGET;
      }),
      { numRuns: 10 },
    );
  });
});

describe('matrixToEulerSequence', () => {
  // One rotation in all 24 sequences: R0 = Rotation.from_euler('xyz', [10, 20, 30], degrees=True), and the angles
  // SciPy 1.10.1 gives for it, as_euler(sequence, degrees=True). ('ZYX' has 'xyz''s angles reversed, 'XYZ' 'zyx''s.)
  const R0: Mat3 = [
    0.8137976813493736, -0.44096961052988237, 0.37852230636979245,
    0.4698463103929541, 0.8825641192593854, 0.018028311236297265,
    -0.34202014332566866, 0.1631759111665348, 0.9254165783983233,
  ];
  it.each<[EulerSequence, Vec3]>([
    ['xyz', [10.0, 20.000000000000004, 29.999999999999996]],
    ['xzy', [-1.1702294330787708, 28.024320673604684, 22.795877258858464]],
    ['yxz', [20.283559454529673, 9.391285802043495, 26.548821602981157]],
    ['yzx', [24.944585788682023, 26.165762477221275, 10.47503812708596]],
    ['zxy', [28.029277886561104, -1.033002108467321, 22.245989694114957]],
    ['zyx', [28.451775256585506, 22.242180910309518, -1.1160546770046271]],
    ['xyx', [-49.35765795204402, 35.531347762804195, 53.947611267612096]],
    ['xzx', [40.64234204795598, 35.531347762804195, -36.05238873238791]],
    ['yxy', [92.19739866434247, 28.0467644314486, -69.69356571361577]],
    ['yzy', [2.197398664342468, 28.0467644314486, 20.30643428638423]],
    ['zxz', [-64.49444973901743, 22.268744495296897, 92.72683044319635]],
    ['zyz', [25.505550260982567, 22.268744495296897, 2.7268304431963415]],
    ['XYZ', [-1.1160546770046271, 22.242180910309518, 28.451775256585506]],
    ['XZY', [10.47503812708596, 26.165762477221275, 24.944585788682023]],
    ['YXZ', [22.245989694114957, -1.033002108467321, 28.029277886561104]],
    ['YZX', [22.795877258858464, 28.024320673604684, -1.1702294330787708]],
    ['ZXY', [26.548821602981157, 9.391285802043495, 20.283559454529673]],
    ['ZYX', [29.999999999999996, 20.000000000000004, 10.0]],
    ['XYX', [53.947611267612096, 35.531347762804195, -49.35765795204402]],
    ['XZX', [-36.05238873238791, 35.531347762804195, 40.64234204795598]],
    ['YXY', [-69.69356571361577, 28.0467644314486, 92.19739866434247]],
    ['YZY', [20.30643428638423, 28.0467644314486, 2.197398664342468]],
    ['ZXZ', [92.72683044319635, 22.268744495296897, -64.49444973901743]],
    ['ZYZ', [2.7268304431963415, 22.268744495296897, 25.505550260982567]],
  ])('%s: the rotation xyz [10°, 20°, 30°] is %j degrees, as SciPy says', (sequence, degrees) => {
    const result = matrixToEulerSequence(R0, sequence);
    expect(result.gimbalLock).toBe(false);
    expect(result.solutions[0].map((a) => a / DEG)).toBeCloseToEntries(degrees, 1e-12);
    expect(eulerSequenceToMatrix(degrees.map((d) => d * DEG) as unknown as Vec3, sequence)).toBeCloseToEntries(R0, 1e-15);
    expectInRange(sequence, result);
  });

  it.each(EULER_SEQUENCES)('%s: a quarter turn about the first axis alone gives [90°, 0, 0] (or the lock)', (sequence) => {
    const m = eulerSequenceToMatrix([PI / 2, 0, 0], sequence);
    const result = matrixToEulerSequence(m, sequence);
    if (isProper(sequence)) {
      // β = 0 is gimbal lock for proper sequences: only α + γ = 90° is determined, and α = 0 is shown.
      expect(result.gimbalLock).toBe(true);
      expect(result.solutions[0]).toBeCloseToEntries([0, 0, PI / 2], 1e-15);
    } else {
      expect(result.gimbalLock).toBe(false);
      expect(result.solutions[0]).toBeCloseToEntries([PI / 2, 0, 0], 1e-15);
    }
  });

  it.each(EULER_SEQUENCES)('%s: both solutions reproduce m within the budget per entry, random rotations', (sequence) => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const exactM = refQuatToMatrix(q);
        const m = roundMat3(exactM);
        const result = matrixToEulerSequence(m, sequence);
        expectInRange(sequence, result);
        return log.measure('matrixToEulerSequence (reproduces m), random rotations', reproductionError(m, result, sequence), [sequence, q]) <= ERROR_BUDGET;
      }),
      { numRuns: 8 },
    );
  });

  it.each(EULER_SEQUENCES)('%s: both solutions reproduce m within the budget per entry, β within 1e-12 … 1e-3 of lock', (sequence) => {
    fc.assert(
      fc.property(anglesWith(middleNearLock(sequence)), (angles) => {
        const m = roundMat3(refSequenceMatrix(angles, sequence));
        const result = matrixToEulerSequence(m, sequence);
        expectInRange(sequence, result);
        return log.measure('matrixToEulerSequence (reproduces m), near lock', reproductionError(m, result, sequence), [sequence, angles]) <= ERROR_BUDGET;
      }),
      { numRuns: 10 },
    );
  });

  it.each(EULER_SEQUENCES)('%s: exactly at lock, the first angle is 0 and both solutions reproduce m', (sequence) => {
    fc.assert(
      fc.property(outer, outer, fc.boolean(), (a, c, up) => {
        const exactM = refLockMatrix(sequence, a, c, up);
        const m = roundMat3(exactM);
        const result = matrixToEulerSequence(m, sequence);
        expect(result.gimbalLock).toBe(true);
        expect(result.solutions[0][0]).toBe(0);
        expect(result.solutions[0][1]).toBe(isProper(sequence) ? (up ? 0 : PI) : up ? PI / 2 : -PI / 2);
        expectInRange(sequence, result);
        return log.measure('matrixToEulerSequence (reproduces m), exactly at lock', reproductionError(m, result, sequence), [sequence, a, c, up]) <= ERROR_BUDGET;
      }),
      { numRuns: 6 },
    );
  });

  it.each(EULER_SEQUENCES)('%s: at the float lock (β = Math.PI/2, 0 or Math.PI) the first angle is 0', (sequence) => {
    fc.assert(
      fc.property(anglesWith(middleNearLock(sequence, fc.constant(0))), (angles) => {
        const result = matrixToEulerSequence(eulerSequenceToMatrix(angles, sequence), sequence);
        expect(result.gimbalLock).toBe(true);
        expect(result.solutions[0][0]).toBe(0);
        expect(Math.abs(result.solutions[0][1] - angles[1])).toBeLessThanOrEqual(2e-16);
      }),
      { numRuns: 50 },
    );
  });

  it.each(EULER_SEQUENCES)(`%s: gimbalLock is set exactly when |cos β| (|sin β|) ≤ ${GIMBAL_LOCK_COS}`, (sequence) => {
    fc.assert(
      fc.property(anglesWith(middleNearLock(sequence, logUniform(1e-12, 1e-6))), (angles) => {
        const distance = isProper(sequence) ? Math.abs(Math.sin(angles[1])) : Math.abs(Math.cos(angles[1]));
        fc.pre(Math.abs(distance - GIMBAL_LOCK_COS) > 1e-14); // the matrix only knows it to rounding
        const result = matrixToEulerSequence(eulerSequenceToMatrix(angles, sequence), sequence);
        expect(result.gimbalLock).toBe(distance <= GIMBAL_LOCK_COS);
      }),
      { numRuns: 100 },
    );
  });

  it.each(EULER_SEQUENCES)('%s: gives back the angles away from lock (β 1e-3 or more from it), within the budget', (sequence) => {
    fc.assert(
      fc.property(anglesWith(middleAwayFromLock(sequence)), (angles) => {
        const [first] = matrixToEulerSequence(eulerSequenceToMatrix(angles, sequence), sequence).solutions;
        const error = Math.max(...first.map((got, n) => Math.abs(angleDifference(got, angles[n]!))));
        return log.measure('angles → eulerSequenceToMatrix → matrixToEulerSequence, away from lock', error, [sequence, angles]) <= ERROR_BUDGET;
      }),
      { numRuns: 300 },
    );
  });

  it('throws a RangeError for a matrix that is not a rotation', () => {
    expect(() => matrixToEulerSequence([1, 0, 0, 0, 1, 0, 0, 0, -1], 'ZXZ')).toThrow(RangeError);
    expect(() => matrixToEulerSequence([2, 0, 0, 0, 1, 0, 0, 0, 1], 'XYZ')).toThrow(/not a rotation/);
  });
});

describe('quatToEulerSequence', () => {
  it.each(EULER_SEQUENCES)('%s: is matrixToEulerSequence of R(q), bit for bit, and reproduces R(q) within the budget', (sequence) => {
    fc.assert(
      fc.property(unitQuat, fc.constantFrom(1, -1, 1e-200, 3e150), (unit, k) => {
        const q: Quat = [unit[0] * k, unit[1] * k, unit[2] * k, unit[3] * k];
        const result = quatToEulerSequence(q, sequence);
        expect(result).toEqual(matrixToEulerSequence(quatToMatrix(q), sequence));
        const error = reproductionError(refQuatToMatrix(q), result, sequence);
        return log.measure('quatToEulerSequence (reproduces R(q))', error, [sequence, q]) <= ERROR_BUDGET;
      }),
      { numRuns: 6 },
    );
  });

  it('throws a RangeError for the zero quaternion', () => {
    expect(() => quatToEulerSequence([0, 0, 0, 0], 'zyz')).toThrow(RangeError);
  });
});

describe('gimbalLockCombination', () => {
  // At lock only α + sign·γ is determined. Written out: 'xyz' = Rz(γ)·Ry(β)·Rx(α) at β = +90° depends on α − γ,
  // at −90° on α + γ (the seed's φ − ψ and φ + ψ); 'ZYX' [γ, β, α] is the same rotation, so it is γ − α and γ + α.
  // Proper: 'zxz' at β = 0 is Rz(α + γ); at β = 180° Rz(γ)·Rx(π)·Rz(α) = Rz(γ − α)·Rx(π).
  it.each<[EulerSequence, number, 1 | -1]>([
    ['xyz', 90, -1], ['xyz', -90, 1],
    ['ZYX', 90, -1], ['ZYX', -90, 1],
    ['XYZ', 90, 1], ['XYZ', -90, -1],
    ['zxz', 0, 1], ['zxz', 180, -1],
    ['ZXZ', 0, 1], ['ZXZ', 180, -1],
  ])("%s at β = %d° determines α + (%d)·γ", (sequence, betaDeg, sign) => {
    const result = gimbalLockCombination(sequence, [0.25, betaDeg * DEG, 0.5]);
    expect(result.sign).toBe(sign);
    expect(result.value).toBeCloseTo(0.25 + sign * 0.5, 15);
  });

  it.each(EULER_SEQUENCES)('%s: α + sign·γ is all that a rotation at lock depends on, for both locks', (sequence) => {
    fc.assert(
      fc.property(outer, outer, uniform(-PI, PI), fc.boolean(), (a, c, shift, up) => {
        const beta = isProper(sequence) ? (up ? 0 : PI) : up ? PI / 2 : -PI / 2;
        const { sign, value } = gimbalLockCombination(sequence, [a, beta, c]);
        // Moving α by t and γ by −sign·t keeps α + sign·γ, and the rotation.
        const m = eulerSequenceToMatrix([a, beta, c], sequence);
        expect(maxEntryError(eulerSequenceToMatrix([a + shift, beta, c - sign * shift], sequence), m)).toBeLessThanOrEqual(2e-15);
        // Moving α alone changes it.
        if (Math.abs(angleDifference(shift, 0)) > 0.1) {
          expect(maxEntryError(eulerSequenceToMatrix([a + shift, beta, c], sequence), m)).toBeGreaterThan(0.01);
        }
        expect(Math.abs(angleDifference(value, a + sign * c))).toBeLessThanOrEqual(1e-15);
        expect(value).toBeGreaterThan(-PI);
        expect(value).toBeLessThanOrEqual(PI);
        // Both solutions that matrixToEulerSequence gives at lock carry the same combination.
        const result = matrixToEulerSequence(m, sequence);
        expect(result.gimbalLock).toBe(true);
        for (const s of result.solutions) {
          const found = gimbalLockCombination(sequence, s);
          expect(found.sign).toBe(sign);
          expect(Math.abs(angleDifference(found.value, value))).toBeLessThanOrEqual(2e-15);
        }
      }),
      { numRuns: 50 },
    );
  });

  it('rejects angles that are not 3 finite numbers', () => {
    expect(() => gimbalLockCombination('xyz', [0, Number.NaN, 0])).toThrow(/The 2nd angle of 'xyz' \(about y\)/);
  });
});

// three.js: "Three.js uses intrinsic Tait-Bryan angles. This means that rotations are performed with respect to the
// local coordinate system. That is, for order 'XYZ', the rotation is first around the local-X axis ..., then around
// local-Y ..., then local-Z" (Euler docs, threejs.org/docs/#api/en/math/Euler.order). So three.js order 'XYZ' is our
// intrinsic 'XYZ'; three.js holds the angles by axis (x, y, z), we by letter.
describe('agrees with three.js for its six orders (intrinsic)', () => {
  const ORDERS = ['XYZ', 'YXZ', 'ZXY', 'ZYX', 'YZX', 'XZY'] as const;
  const byAxis = (angles: Vec3, order: string): [number, number, number] => {
    const out: [number, number, number] = [0, 0, 0];
    for (let n = 0; n < 3; n++) out['XYZ'.indexOf(order[n]!)] = angles[n]!;
    return out;
  };
  const rowMajor = (m4: Matrix4): number[] => {
    const e = m4.elements; // column-major
    return [e[0]!, e[4]!, e[8]!, e[1]!, e[5]!, e[9]!, e[2]!, e[6]!, e[10]!];
  };

  it.each(ORDERS)("'%s': eulerSequenceToMatrix is Matrix4.makeRotationFromEuler", (order) => {
    fc.assert(
      fc.property(anglesWith(uniform(-PI, PI)), (angles) => {
        const three = rowMajor(new Matrix4().makeRotationFromEuler(new ThreeEuler(...byAxis(angles, order), order)));
        expect(maxEntryError(eulerSequenceToMatrix(angles, order), three)).toBeLessThanOrEqual(LIBRARY_TOLERANCE);
      }),
      { numRuns: 100 },
    );
  });

  it.each(ORDERS)("'%s': eulerSequenceToQuat is Quaternion.setFromEuler, up to sign", (order) => {
    fc.assert(
      fc.property(anglesWith(uniform(-PI, PI)), (angles) => {
        const t = new Quaternion().setFromEuler(new ThreeEuler(...byAxis(angles, order), order));
        expect(eulerSequenceToQuat(angles, order)).toBeSameRotationAs([t.w, t.x, t.y, t.z], LIBRARY_TOLERANCE);
      }),
      { numRuns: 100 },
    );
  });

  it.each(ORDERS)("'%s': matrixToEulerSequence gives Euler.setFromRotationMatrix's angles, away from lock (|β| ≤ 89.4°)", (order) => {
    fc.assert(
      fc.property(anglesWith(uniform(-1.56, 1.56)), (angles) => {
        const m = eulerSequenceToMatrix(angles, order);
        const m4 = new Matrix4().set(m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1);
        const three = new ThreeEuler().setFromRotationMatrix(m4, order);
        const ours = byAxis(matrixToEulerSequence(m, order).solutions[0], order);
        // three.js takes β from asin: error about 1e-16/cos β ≤ 1e-14 here.
        [three.x, three.y, three.z].forEach((angle, n) => {
          expect(Math.abs(angleDifference(ours[n]!, angle))).toBeLessThanOrEqual(LIBRARY_TOLERANCE);
        });
      }),
      { numRuns: 200 },
    );
  });
});
