/**
 * The five ways to write a rotation, each as a form: its fields (whose input names are public: tests and course
 * pages rely on them), how to read them into a quaternion and how to show a quaternion in them.
 * Angles are in the unit the user picked; the math core works in radians.
 */

import {
  axisAngleToQuat,
  eulerToQuat,
  matrixToQuat,
  quatNormalize,
  quatToAxisAngle,
  quatToEuler,
  quatToMatrix,
  quatToRotationVector,
  rotationVectorToQuat,
  type Mat3,
  type Quat,
} from '../math';
import { fromRadians, toRadians, type AngleUnit } from './conventions';

export { fromRadians, toRadians, type AngleUnit };


export interface Field {
  /** The input's name attribute, e.g. "euler.phi". */
  readonly name: string;
  /** The visible label; angle fields get the unit appended. */
  readonly label: string;
  /** Whether the value is an angle in the user's unit. */
  readonly isAngle?: true;
}

export interface Representation {
  readonly id: 'euler' | 'axisAngle' | 'quat' | 'rotvec' | 'matrix';
  readonly title: string;
  /** The convention, stated where the user sees it. */
  readonly convention: string;
  readonly fields: readonly Field[];
  /** Field values (angles in `unit`) → rotation. Throws RangeError with a message for the user. */
  read(values: readonly number[], unit: AngleUnit): Quat;
  /** Rotation → field values (angles in `unit`). */
  show(q: Quat, unit: AngleUnit): number[];
}


const xyz = (prefix: string, what: string): Field[] =>
  (['x', 'y', 'z'] as const).map((c) => ({ name: `${prefix}.${c}`, label: `${what} ${c}` }));

const euler: Representation = {
  id: 'euler',
  title: 'Euler angles',
  convention: 'R = Rz(ψ) · Ry(θ) · Rx(φ): turn by φ about x, then θ about y, then ψ about z (fixed axes).',
  fields: [
    { name: 'euler.phi', label: 'φ (about x)', isAngle: true },
    { name: 'euler.theta', label: 'θ (about y)', isAngle: true },
    { name: 'euler.psi', label: 'ψ (about z)', isAngle: true },
  ],
  read: ([phi = 0, theta = 0, psi = 0], unit) =>
    eulerToQuat({ phi: toRadians(phi, unit), theta: toRadians(theta, unit), psi: toRadians(psi, unit) }),
  show(q, unit) {
    const { phi, theta, psi } = quatToEuler(q).solutions[0];
    return [phi, theta, psi].map((a) => fromRadians(a, unit));
  },
};

const axisAngle: Representation = {
  id: 'axisAngle',
  title: 'Euler axis and angle',
  convention: 'Right-handed turn by the angle about the axis; the axis is normalized on apply. Shown with angle in [0°, 180°].',
  fields: [...xyz('axisAngle', 'Axis'), { name: 'axisAngle.angle', label: 'Angle', isAngle: true }],
  read: ([x = 0, y = 0, z = 0, angle = 0], unit) => axisAngleToQuat([x, y, z], toRadians(angle, unit)),
  show(q, unit) {
    const { axis, angle } = quatToAxisAngle(q);
    return [...axis, fromRadians(angle, unit)];
  },
};

const quat: Representation = {
  id: 'quat',
  title: 'Quaternion',
  convention: 'q = w + x·i + y·j + z·k, scalar w first (q0); normalized on apply; shown with w ≥ 0 (q and −q are the same rotation).',
  fields: [
    { name: 'quat.w', label: 'w (q0)' },
    { name: 'quat.x', label: 'x (q1)' },
    { name: 'quat.y', label: 'y (q2)' },
    { name: 'quat.z', label: 'z (q3)' },
  ],
  read: ([w = 0, x = 0, y = 0, z = 0]) => quatNormalize([w, x, y, z]),
  show: (q) => [...q],
};

const rotvec: Representation = {
  id: 'rotvec',
  title: 'Rotation vector',
  convention: 'v = angle · axis: its direction is the axis, its length the angle in radians. Zero is no rotation.',
  fields: xyz('rotvec', 'v'),
  read: ([x = 0, y = 0, z = 0]) => rotationVectorToQuat([x, y, z]),
  show: (q) => [...quatToRotationVector(q)],
};

export const MATRIX_FIELD_NAMES = [11, 12, 13, 21, 22, 23, 31, 32, 33].map((ij) => `matrix.r${ij}`);

const matrix: Representation = {
  id: 'matrix',
  title: 'Rotation matrix',
  convention: 'Row i, column j; acts on column vectors: v′ = R·v. Must be orthonormal with determinant +1.',
  fields: MATRIX_FIELD_NAMES.map((name) => ({ name, label: name.slice('matrix.'.length) })),
  read: (values) => matrixToQuat(values as unknown as Mat3),
  show: (q) => [...quatToMatrix(q)],
};

export const REPRESENTATIONS: readonly Representation[] = [euler, axisAngle, quat, rotvec, matrix];
