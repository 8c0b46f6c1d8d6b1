/**
 * Pre-built benchmark inputs: POOL_SIZE random rotations (fixed seed), each held in the form every library wants,
 * so no benchmark pays for conversions. Every benchmark cycles through the whole pool, so the JIT never sees one
 * constant input it could fold.
 *
 * Our core: Quat = [w, x, y, z], Mat3 row-major, plain arrays. gl-matrix: quat = [x, y, z, w] (scalar last), mat3
 * column-major (the transpose), Float64Array (see glMatrix.setMatrixArrayType below). three.js: Matrix4 column-major,
 * Euler (x, y, z, order).
 */
import { glMatrix, mat3, quat, vec3 } from 'gl-matrix';
import { Euler as ThreeEuler, Matrix4 } from 'three';
import type { Euler, Mat3, Quat, Vec3 } from '../../src/math/index';
import { seededRandom } from '../support/random';

// gl-matrix allocates Float32Array by default; float64 is the like-for-like comparison with our plain numbers.
// This must run before any gl-matrix create() (here and in pairs.ts, which imports this module first).
// (Its typings list only Array and Float32Array; the library accepts any array constructor.)
glMatrix.setMatrixArrayType(Float64Array as unknown as Float32ArrayConstructor);

/** A power of two: big enough to defeat constant folding and branch-history memorisation, small enough for L1/L2. */
export const POOL_SIZE = 1024;


const random = seededRandom(0x5eed_a4cb);
const uniform = (lo: number, hi: number): number => lo + (hi - lo) * random();

/** Uniformly random unit quaternion (Shoemake 1992), scalar first, w ≥ 0. */
function randomQuat(): [number, number, number, number] {
  const u1 = random(), u2 = 2 * Math.PI * random(), u3 = 2 * Math.PI * random();
  const a = Math.sqrt(1 - u1), b = Math.sqrt(u1);
  const q: [number, number, number, number] = [b * Math.cos(u3), a * Math.sin(u2), a * Math.cos(u2), b * Math.sin(u3)];
  return q[0] < 0 ? [-q[0], -q[1], -q[2], -q[3]] : q;
}

function randomUnitVec3(): [number, number, number] {
  const z = uniform(-1, 1), t = uniform(0, 2 * Math.PI), s = Math.sqrt(1 - z * z);
  return [s * Math.cos(t), s * Math.sin(t), z];
}

/** Row-major rotation matrix of a unit [w, x, y, z], computed here (not by the code under test). */
function quatToRowMajor([w, x, y, z]: readonly number[]): number[] {
  const [ww, xx, yy, zz] = [w! * w!, x! * x!, y! * y!, z! * z!];
  return [
    ww + xx - yy - zz, 2 * (x! * y! - w! * z!), 2 * (x! * z! + w! * y!),
    2 * (x! * y! + w! * z!), ww - xx + yy - zz, 2 * (y! * z! - w! * x!),
    2 * (x! * z! - w! * y!), 2 * (y! * z! + w! * x!), ww - xx - yy + zz,
  ];
}

/** Holroyd's arcball point for radius 1 (unit length), written out independently of src/. */
function unitArcballPoint(x: number, y: number): [number, number, number] {
  const d2 = x * x + y * y;
  if (d2 < 0.5) return [x, y, Math.sqrt(1 - d2)];
  const z = 1 / (2 * Math.sqrt(d2));
  const k = 1 / Math.sqrt(d2 + z * z);
  return [k * x, k * y, k * z];
}

const f64 = (values: readonly number[]): Float64Array => Float64Array.from(values);
const times = <T>(make: (i: number) => T): T[] => Array.from({ length: POOL_SIZE }, (_, i) => make(i));

// --- Quaternions -----------------------------------------------------------------------------------------------
const quatsA = times(randomQuat);
const quatsB = times(randomQuat);
/** Non-unit quaternions (‖q‖ in [0.5, 2]), for the normalisation benchmarks. */
const quatsScaled = times(() => {
  const k = uniform(0.5, 2);
  return randomQuat().map((c) => c * k) as [number, number, number, number];
});
/** gl-matrix order [x, y, z, w]. */
const toGl = ([w, x, y, z]: readonly number[]): Float64Array => f64([x!, y!, z!, w!]);

// --- Matrices --------------------------------------------------------------------------------------------------
const matsRowMajor = quatsA.map(quatToRowMajor);
const transpose = (m: readonly number[]): number[] => [0, 3, 6, 1, 4, 7, 2, 5, 8].map((i) => m[i]!);
/** three.js Matrix4.set takes row-major arguments. */
const toMatrix4 = (m: readonly number[]): Matrix4 =>
  new Matrix4().set(m[0]!, m[1]!, m[2]!, 0, m[3]!, m[4]!, m[5]!, 0, m[6]!, m[7]!, m[8]!, 0, 0, 0, 0, 1);

// --- Euler angles (theta kept away from ±90° so both libraries take their regular branch) ---------------------
const eulerAngles = times(() => [uniform(-Math.PI, Math.PI), uniform(-1.5, 1.5), uniform(-Math.PI, Math.PI)] as const);

// --- Axis-angle and rotation vectors ---------------------------------------------------------------------------
const axes = times(randomUnitVec3);
const angles = times(() => uniform(0.01, Math.PI - 0.01));
const rotationVectors = axes.map((a, i) => a.map((c) => c * angles[i]!) as [number, number, number]);

// --- Arcball ---------------------------------------------------------------------------------------------------
/** Screen points in [−1.5, 1.5]², radius 1: about a third of them land on the hyperbolic sheet. */
const screenX = times(() => uniform(-1.5, 1.5));
const screenY = times(() => uniform(-1.5, 1.5));
const arcballStarts = times(() => unitArcballPoint(uniform(-1.5, 1.5), uniform(-1.5, 1.5)));
const arcballEnds = times(() => unitArcballPoint(uniform(-1.5, 1.5), uniform(-1.5, 1.5)));

/** Inputs for our core (plain arrays and objects, as the app holds them). */
export const OURS = {
  quatsA: quatsA as readonly Quat[],
  quatsB: quatsB as readonly Quat[],
  quatsScaled: quatsScaled as readonly Quat[],
  mats: matsRowMajor as unknown as readonly Mat3[],
  eulers: eulerAngles.map(([phi, theta, psi]): Euler => ({ phi, theta, psi })),
  axes: axes as readonly Vec3[],
  angles: f64(angles),
  rotationVectors: rotationVectors as readonly Vec3[],
  screenX: f64(screenX),
  screenY: f64(screenY),
  arcballStarts: arcballStarts as readonly Vec3[],
  arcballEnds: arcballEnds as readonly Vec3[],
} as const;

/** The same inputs for gl-matrix: Float64Array, quat scalar last, mat3 column-major. */
export const GL = {
  quatsA: quatsA.map(toGl),
  quatsB: quatsB.map(toGl),
  quatsScaled: quatsScaled.map(toGl),
  mats: matsRowMajor.map((m) => f64(transpose(m))),
  /** Degrees, as quat.fromEuler wants: [x, y, z] = [phi, theta, psi]. */
  eulerDegrees: eulerAngles.map((e) => f64(e.map((a) => (a * 180) / Math.PI))),
  axes: axes.map(f64),
  angles: f64(angles),
  rotationVectors: rotationVectors.map(f64),
  arcballStarts: arcballStarts.map(f64),
  arcballEnds: arcballEnds.map(f64),
} as const;

/** The same inputs for three.js. */
export const THREE = {
  eulers: eulerAngles.map(([phi, theta, psi]) => new ThreeEuler(phi, theta, psi, 'ZYX')),
  matrices: matsRowMajor.map(toMatrix4),
} as const;

// gl-matrix really is float64 now (create() uses the array type set above).
if (!(quat.create() instanceof Float64Array) || !(mat3.create() instanceof Float64Array) || !(vec3.create() instanceof Float64Array)) {
  throw new Error('glMatrix.setMatrixArrayType(Float64Array) did not take effect.');
}
