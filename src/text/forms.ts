/**
 * The five ways to write a rotation, each as a form: its fields in the order shown (input names are public: tests and
 * course pages rely on them, and each name stays bound to its component whatever the order), its convention line,
 * how to read typed text into a quaternion and how to show a quaternion, all under the given Conventions.
 * Each form also owns its extras: the convention settings it offers, the notes under it (the second Euler solution,
 * gimbal lock), and the repair it offers for input it refuses (the nearest rotation).
 */

import {
  axisAngleToQuat,
  matTranspose,
  matrixToQuat,
  nearestRotation,
  quatNormalize,
  quatToAxisAngle,
  quatToMatrix,
  quatToRotationVector,
  requireRotation,
  rotationVectorToQuat,
  type Mat3,
  type Quat,
} from '../math';
import { fromRadians, toRadians, type Conventions } from './conventions';
import { eulerForm } from './eulerForm';
import { decimalPlaces, formatDisplay, parseNumber, shorten } from './numbers';

export type FormId = 'euler' | 'axisAngle' | 'quat' | 'rotvec' | 'matrix';

export const FORM_IDS: readonly FormId[] = ['euler', 'axisAngle', 'quat', 'rotvec', 'matrix'];

export interface Field {
  /** The input's name attribute, e.g. "euler.phi". */
  readonly name: string;
  /** The visible label, with the unit for angles: "1st: φ about x (°)". */
  readonly label: string;
  /** How messages name it, without the unit: "φ (about x)". */
  readonly what: string;
}

/** A line under a form that follows the rotation. */
export interface FormNote {
  readonly id: 'second-solution' | 'gimbal-lock';
  readonly text: string;
}

export interface ReadResult {
  readonly rotation: Quat;
  /** Said in the form after applying, e.g. "Rounded input: made orthonormal, largest change 4.2e-7." */
  readonly note?: string;
}

/** A way out offered with a refusal: a button with this label applies the result. */
export interface Repair {
  readonly label: string;
  apply(): ReadResult;
}

/** Typed input that is not a rotation. `fields`: the indexes (in shown order) of the fields at fault. */
export class FormInputError extends RangeError {
  constructor(
    message: string,
    readonly fields: readonly number[],
    readonly repair?: Repair,
  ) {
    super(message);
    this.name = 'RangeError';
  }
}

/** A convention choice a form offers (a select or a radio group named `name`), bound to one key of Conventions. */
export interface Setting<K extends keyof Conventions = keyof Conventions> {
  readonly key: K;
  readonly name: string;
  readonly legend: string;
  readonly kind: 'select' | 'radio';
  readonly options: readonly { readonly value: Conventions[K]; readonly label: string }[];
}

export interface Form {
  readonly id: FormId;
  readonly title: string;
  readonly settings: readonly Setting[];
  fields(c: Conventions): readonly Field[];
  /** The convention, stated where the user works: "R = Rz(ψ)·Ry(θ)·Rx(φ) …". */
  convention(c: Conventions): string;
  /**
   * Field values in shown order → rotation. `decimals[i]`: the decimal places typed in field i (see decimalPlaces),
   * for forms that accept rounded input. Throws RangeError (often a FormInputError) with a message for the user.
   */
  read(values: readonly number[], c: Conventions, decimals: readonly number[]): ReadResult;
  /** Rotation → field values, in shown order. */
  show(q: Quat, c: Conventions): number[];
  notes(q: Quat, c: Conventions): FormNote[];
}

/** The angle unit after a field's label: " (°)" or " (rad)". */
export const unitSuffix = (c: Conventions): string => (c.units === 'deg' ? ' (°)' : ' (rad)');
const xyzFields = (prefix: string, what: string): Field[] =>
  (['x', 'y', 'z'] as const).map((axis) => ({ name: `${prefix}.${axis}`, label: `${what} ${axis}`, what: `${what} ${axis}` }));

const axisAngle: Form = {
  id: 'axisAngle',
  title: 'Euler axis and angle',
  settings: [],
  fields: (c) => [...xyzFields('axisAngle', 'Axis'), { name: 'axisAngle.angle', label: `Angle${unitSuffix(c)}`, what: 'The angle' }],
  convention: (c) =>
    `Right-handed turn by the angle about the axis; the axis is normalized on apply. Shown with the angle in [0, ${c.units === 'deg' ? '180°' : 'π'}].`,
  read: ([x = 0, y = 0, z = 0, angle = 0], c) => ({ rotation: axisAngleToQuat([x, y, z], toRadians(angle, c.units)) }),
  show(q, c) {
    const { axis, angle } = quatToAxisAngle(q);
    return [...axis, fromRadians(angle, c.units)];
  },
  notes: () => [],
};

/** Shown position → component index of [w, x, y, z]. */
const QUAT_ORDER: Readonly<Record<Conventions['quatOrder'], readonly number[]>> = { wxyz: [0, 1, 2, 3], xyzw: [1, 2, 3, 0] };
const QUAT_FIELDS: readonly Field[] = [
  { name: 'quat.w', label: 'w (scalar)', what: 'w' },
  { name: 'quat.x', label: 'x', what: 'x' },
  { name: 'quat.y', label: 'y', what: 'y' },
  { name: 'quat.z', label: 'z', what: 'z' },
];

const quat: Form = {
  id: 'quat',
  title: 'Quaternion',
  settings: [
    {
      key: 'quatOrder',
      name: 'quat.order',
      legend: 'Order',
      kind: 'radio',
      options: [
        { value: 'wxyz', label: 'w, x, y, z (scalar first)' },
        { value: 'xyzw', label: 'x, y, z, w (scalar last: ROS, three.js, Unity, Eigen coeffs())' },
      ],
    },
  ],
  fields: (c) => QUAT_ORDER[c.quatOrder].map((i) => QUAT_FIELDS[i]!),
  convention: (c) =>
    `q = w + x·i + y·j + z·k, shown ${c.quatOrder === 'wxyz' ? 'scalar first: (w, x, y, z)' : 'scalar last: (x, y, z, w)'}; ` +
    'normalized on apply; shown with w ≥ 0 (q and −q are the same rotation).',
  read(values, c) {
    const q = [0, 0, 0, 0];
    QUAT_ORDER[c.quatOrder].forEach((component, shown) => (q[component] = values[shown]!));
    return { rotation: quatNormalize(q as unknown as Quat) };
  },
  show: (q, c) => QUAT_ORDER[c.quatOrder].map((i) => q[i]!),
  notes: () => [],
};

const rotvec: Form = {
  id: 'rotvec',
  title: 'Rotation vector',
  settings: [],
  fields: () => xyzFields('rotvec', 'v'),
  convention: () => 'v = angle · axis: its direction is the axis, its length the angle in radians (always). Zero is no rotation.',
  read: ([x = 0, y = 0, z = 0]) => ({ rotation: rotationVectorToQuat([x, y, z]) }),
  show: (q) => [...quatToRotationVector(q)],
  notes: () => [],
};

export const MATRIX_FIELD_NAMES = [11, 12, 13, 21, 22, 23, 31, 32, 33].map((ij) => `matrix.r${ij}`);
const ALL_MATRIX_FIELDS = [0, 1, 2, 3, 4, 5, 6, 7, 8] as const;

function determinant(m: Mat3): number {
  return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
}

/**
 * The sign of det m (−1, 0 or +1), for any finite m: from m divided by its largest |entry|, since det m itself
 * underflows to 0 below about 1e-103 per entry and overflows (or becomes ∞ − ∞ = NaN) above about 1e102.
 */
function determinantSign(m: Mat3): number {
  const largest = Math.max(...m.map(Math.abs));
  return largest === 0 ? 0 : Math.sign(determinant(m.map((v) => v / largest) as unknown as Mat3));
}

/** Largest |a − b| over the entries, and where. */
function largestChange(a: Mat3, b: Mat3): { index: number; change: number } {
  let index = 0;
  for (let i = 1; i < 9; i++) if (Math.abs(a[i]! - b[i]!) > Math.abs(a[index]! - b[index]!)) index = i;
  return { index, change: Math.abs(a[index]! - b[index]!) };
}

/** Rounding noise of a rotation computed in float64 (nearestRotation of an exact rotation moves it ~6e-16). */
const FLOAT_NOISE = 8 * Number.EPSILON;

/**
 * How far each entry of the nearest rotation R* may be from M when M is a rotation R rounded to the digits typed.
 * Entry ij typed with d > 0 decimals is off by at most h_ij = ½·10^−d; a whole number among decimals ("0" among
 * 4-decimal entries, as MATLAB prints) is taken to the largest h of the others; whole numbers only must be exact.
 * With M = R + E, to first order R* = R·(I + K) for K the skew part of RᵀE, so M − R* = (E + R·Eᵀ·R)/2 and
 * |M − R*|_ij ≤ (h_ij + ‖E‖_F)/2 ≤ (h_ij + √(Σ h²))/2; 5·h² covers the second-order terms.
 */
function roundingAllowance(decimals: readonly number[]): number[] {
  const typed = decimals.map((d) => (d > 0 ? 0.5 * 10 ** -d : 0));
  const widest = Math.max(...typed);
  const h = typed.map((hij) => (hij > 0 ? hij : widest));
  const frobenius = Math.sqrt(h.reduce((sum, hij) => sum + hij * hij, 0));
  return h.map((hij) => (hij + frobenius) / 2 + 5 * widest * widest + FLOAT_NOISE);
}

/**
 * The typed matrix M (as the user meant it: Rᵀ already undone for passive) → a rotation. M is taken as a rotation
 * rounded to the digits typed when the nearest rotation R* (Bar-Itzhack) is within that rounding (roundingAllowance):
 * then R* is applied, and the note says by how much it moved. Mirrors (det ≤ 0) are refused with no repair: no
 * rotation is near a reflection.
 */
function readMatrix(typed: Mat3, decimals: readonly number[], shownAs: (m: Mat3) => Mat3): ReadResult {
  const sign = determinantSign(typed);
  if (sign <= 0) {
    const det = determinant(typed);
    const value = Number.isFinite(det) && det !== 0 ? `${det.toPrecision(3)}, negative` : 'negative';
    throw new FormInputError(
      sign < 0
        ? `This matrix is a reflection (its determinant is ${value}): it mirrors space, like a mirror image, so it is not a rotation, and no rotation is near it. A rotation has determinant +1: check the signs, for example of one row or column.`
        : 'This matrix flattens space (its determinant is 0), so it is not a rotation. A rotation has perpendicular unit columns and determinant +1.',
      ALL_MATRIX_FIELDS,
    );
  }
  const nearest = nearestRotation(typed);
  const { change } = largestChange(typed, nearest);
  if (change <= FLOAT_NOISE) return { rotation: matrixToQuat(typed) };
  const allowance = roundingAllowance(shownAs(decimals as unknown as Mat3));
  if (typed.every((v, i) => Math.abs(v - nearest[i]!) <= allowance[i]!)) {
    return { rotation: matrixToQuat(nearest), note: `Rounded input: made orthonormal, largest change ${change.toPrecision(2)}.` };
  }
  const repair: Repair = {
    label: 'Use nearest rotation',
    apply() {
      const applied = quatToMatrix(matrixToQuat(nearest));
      const { index, change } = largestChange(shownAs(typed), shownAs(applied));
      return {
        rotation: matrixToQuat(nearest),
        note: `Applied the nearest rotation: the largest change is ${MATRIX_FIELD_NAMES[index]!.slice('matrix.'.length)}, by ${change.toPrecision(3)}.`,
      };
    },
  };
  let message: string;
  try {
    requireRotation(typed);
    message =
      `This matrix is not a rotation to the digits typed: the nearest rotation differs from it by up to ${change.toPrecision(2)}, ` +
      'more than rounding to the decimal places typed explains.';
  } catch (error) {
    if (!(error instanceof RangeError)) throw error;
    message = error.message;
  }
  throw new FormInputError(message, ALL_MATRIX_FIELDS, repair);
}

const matrix: Form = {
  id: 'matrix',
  title: 'Rotation matrix',
  settings: [
    {
      key: 'matrixMeaning',
      name: 'matrix.meaning',
      legend: 'Meaning',
      kind: 'radio',
      options: [
        { value: 'active', label: 'active: v′ = R·v turns vectors' },
        { value: 'passive', label: 'passive: the frame transformation (DCM) Rᵀ' },
      ],
    },
  ],
  fields: () => MATRIX_FIELD_NAMES.map((name) => ({ name, label: name.slice('matrix.'.length), what: name.slice('matrix.'.length) })),
  convention: (c) =>
    c.matrixMeaning === 'active'
      ? 'Shown: R, row i, column j; it turns column vectors: v′ = R·v. Must be orthonormal with determinant +1.'
      : 'Shown: the DCM Rᵀ, row i, column j: the coordinates of a fixed vector in the turned frame, v_body = Rᵀ·v (MATLAB angle2dcm). Must be orthonormal with determinant +1.',
  read(values, c, decimals) {
    const shownAs = (m: Mat3) => (c.matrixMeaning === 'passive' ? matTranspose(m) : m);
    return readMatrix(shownAs(values as unknown as Mat3), decimals, shownAs);
  },
  show: (q, c) => {
    const m = quatToMatrix(q);
    return [...(c.matrixMeaning === 'passive' ? matTranspose(m) : m)];
  },
  notes: () => [],
};

export const FORMS: readonly Form[] = [eulerForm, axisAngle, quat, rotvec, matrix];

export function formById(id: FormId): Form {
  return FORMS.find((f) => f.id === id)!;
}

/** What the form's fields show for q: 6 decimals (formatDisplay). */
export function showText(form: Form, q: Quat, c: Conventions): string[] {
  return form.show(q, c).map((v) => formatDisplay(v));
}

/**
 * Typed text, one string per field in shown order → the rotation. Throws FormInputError naming the field of a bad
 * number, or the form's own RangeError.
 */
export function readText(form: Form, texts: readonly string[], c: Conventions): ReadResult {
  const fields = form.fields(c);
  if (texts.length !== fields.length) {
    throw new FormInputError(`${form.title} needs ${fields.length} numbers, but has ${texts.length}.`, fields.map((_, i) => i));
  }
  const values = texts.map((text, i) => {
    try {
      return parseNumber(text, fields[i]!.what);
    } catch (error) {
      if (error instanceof RangeError) throw new FormInputError(error.message, [i]);
      throw error;
    }
  });
  try {
    return form.read(values, c, texts.map(decimalPlaces));
  } catch (error) {
    if (error instanceof RangeError && !(error instanceof FormInputError)) {
      throw new FormInputError(error.message, fields.map((_, i) => i));
    }
    throw error;
  }
}

/**
 * "euler,quat" → the forms, in that order (?forms= and the element's forms attribute). Throws RangeError naming
 * `what` for an unknown or repeated name, or an empty list.
 */
export function parseFormList(text: string, what: string): FormId[] {
  const names = text.split(',').map((name) => name.trim()).filter((name) => name !== '');
  if (names.length === 0) throw new RangeError(`${what} names no forms: give some of ${FORM_IDS.join(', ')}.`);
  for (const name of names) {
    if (!(FORM_IDS as readonly string[]).includes(name)) {
      throw new RangeError(`${what} has "${shorten(name)}", which is not a form: use ${FORM_IDS.join(', ')}.`);
    }
  }
  if (new Set(names).size !== names.length) throw new RangeError(`${what} names a form twice.`);
  return names as FormId[];
}
