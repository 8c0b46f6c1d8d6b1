/**
 * The conventions a rotation is written in, besides the rotation itself: which Euler sequence, which angle unit,
 * which quaternion order and what a matrix means. They are state of their own (see createConventionsStore in
 * src/store.ts), passed to every form's read, show and labels, to links, attributes, paste, copy and CSV.
 */

import type { EulerSequence } from '../math';

/** Degrees or radians, for Euler angles and the axis angle (the rotation vector is always in radians). */
export type AngleUnit = 'deg' | 'rad';

/** wxyz: q = (w, x, y, z), scalar first (the seed, SciPy ≥ 1.14 scalar_first, MATLAB, Eigen's constructor).
 * xyzw: scalar last (ROS, three.js, Unity, Eigen's coeffs(), SciPy's default). */
export type QuatOrder = 'wxyz' | 'xyzw';

/** active: v′ = R·v turns vectors. passive: the frame transformation (DCM) Rᵀ, the coordinates of a fixed vector in
 * the turned frame (MATLAB Aerospace Toolbox's angle2dcm, quat2dcm). */
export type MatrixMeaning = 'active' | 'passive';

export interface Conventions {
  readonly eulerSequence: EulerSequence;
  readonly units: AngleUnit;
  readonly quatOrder: QuatOrder;
  readonly matrixMeaning: MatrixMeaning;
}

/** The seed's conventions. */
export const DEFAULT_CONVENTIONS: Conventions = {
  eulerSequence: 'xyz',
  units: 'deg',
  quatOrder: 'wxyz',
  matrixMeaning: 'active',
};

const DEG = Math.PI / 180;

export function toRadians(angle: number, unit: AngleUnit): number {
  return unit === 'deg' ? angle * DEG : angle;
}

export function fromRadians(angleRad: number, unit: AngleUnit): number {
  return unit === 'deg' ? angleRad / DEG : angleRad;
}

export interface ConventionPreset {
  readonly id: string;
  readonly label: string;
  readonly conventions: Conventions;
}

/**
 * The conventions of the tools people arrive from, each as that tool's own API takes them. Each claim is checked
 * against the tool's documentation (cited).
 */
export const CONVENTION_PRESETS: readonly ConventionPreset[] = [
  { id: 'arcball', label: 'ARCBALL (the seed): xyz about fixed axes, degrees, w first, active', conventions: DEFAULT_CONVENTIONS },
  {
    // threejs.org/docs Euler: angles in radians, default order 'XYZ', intrinsic Tait–Bryan; Quaternion(x, y, z, w).
    id: 'threejs',
    label: 'three.js: Euler XYZ (intrinsic), radians, quaternion x, y, z, w',
    conventions: { eulerSequence: 'XYZ', units: 'rad', quatOrder: 'xyzw', matrixMeaning: 'active' },
  },
  {
    // ROS REP 103: "fixed axis roll, pitch, yaw about X, Y, Z axes respectively", radians; geometry_msgs/Quaternion
    // has fields x, y, z, w.
    id: 'ros',
    label: 'ROS: roll, pitch, yaw about fixed axes (xyz), radians, quaternion x, y, z, w',
    conventions: { eulerSequence: 'xyz', units: 'rad', quatOrder: 'xyzw', matrixMeaning: 'active' },
  },
  {
    // MATLAB Aerospace Toolbox angle2dcm: default sequence 'ZYX' (yaw, pitch, roll), angles in radians, "right-hand
    // intrinsic passive rotations": the DCM is the passive matrix; quaternions are scalar first (quat2dcm).
    id: 'aerospace',
    label: 'Aerospace (MATLAB angle2dcm): yaw, pitch, roll ZYX, radians, w first, DCM (passive)',
    conventions: { eulerSequence: 'ZYX', units: 'rad', quatOrder: 'wxyz', matrixMeaning: 'passive' },
  },
  {
    // Unity Quaternion.Euler(x, y, z): "rotates z degrees around the z axis, x degrees around the x axis, and y degrees
    // around the y axis; applied in that order" (extrinsic zxy, degrees); Quaternion(x, y, z, w). Unity's axes are
    // left-handed: the numbers convert exactly, the picture here is right-handed.
    id: 'unity',
    label: 'Unity: Quaternion.Euler, z then x then y about fixed axes (zxy), degrees, quaternion x, y, z, w',
    conventions: { eulerSequence: 'zxy', units: 'deg', quatOrder: 'xyzw', matrixMeaning: 'active' },
  },
  {
    // Goldstein, Classical Mechanics (x-convention): φ about z, θ about the turned x′, ψ about z″.
    id: 'mechanics',
    label: 'Classical mechanics: ZXZ (Goldstein), degrees, w first, active',
    conventions: { eulerSequence: 'ZXZ', units: 'deg', quatOrder: 'wxyz', matrixMeaning: 'active' },
  },
];

/** The preset whose conventions are exactly `c`, if any. */
export function presetOf(c: Conventions): ConventionPreset | undefined {
  return CONVENTION_PRESETS.find(
    ({ conventions: p }) =>
      p.eulerSequence === c.eulerSequence && p.units === c.units && p.quatOrder === c.quatOrder && p.matrixMeaning === c.matrixMeaning,
  );
}
