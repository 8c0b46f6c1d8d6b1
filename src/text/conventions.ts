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
