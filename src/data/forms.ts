/**
 * What the columns of a file of rotations are (ColumnSpec, for reading) and what to write (OutputSpec, for
 * converting), with the app's conventions (src/math/types.ts, src/text/conventions.ts). Column indices are 0-based.
 */

import { EULER_SEQUENCES, type EulerSequence } from '../math';
import type { AngleUnit, MatrixMeaning } from '../text/conventions';

/** The values of `data.form` and `convert.form`. */
export type DataForm = 'quat-wxyz' | 'quat-xyzw' | 'euler' | 'axisAngle' | 'rotvec' | 'matrix';

export const DATA_FORMS: readonly DataForm[] = Object.freeze([
  'quat-wxyz', 'quat-xyzw', 'euler', 'axisAngle', 'rotvec', 'matrix',
] as const);

/** How many numbers a row of each form has. */
export const FORM_WIDTH: Readonly<Record<DataForm, number>> = Object.freeze({
  'quat-wxyz': 4,
  'quat-xyzw': 4,
  euler: 3,
  axisAngle: 4,
  rotvec: 3,
  matrix: 9,
});

/** Each form in words, with its convention, for a select's options. */
export const FORM_LABELS: Readonly<Record<DataForm, string>> = Object.freeze({
  'quat-wxyz': 'Quaternion w, x, y, z (scalar first)',
  'quat-xyzw': 'Quaternion x, y, z, w (scalar last: ROS, three.js, SciPy)',
  euler: 'Euler angles (in the chosen sequence and units)',
  axisAngle: 'Axis x, y, z and angle',
  rotvec: 'Rotation vector x, y, z (radians)',
  matrix: 'Rotation matrix r11 … r33 (row by row)',
});

/** What the columns of a file are. */
export interface ColumnSpec {
  readonly form: DataForm;
  /**
   * The columns of the form's numbers, in the form's own order: w, x, y, z (quat-wxyz); x, y, z, w (quat-xyzw); the
   * angles in letter order (euler); x, y, z, angle (axisAngle); x, y, z (rotvec); r11, r12, … r33 (matrix).
   */
  readonly columns: readonly number[];
  /** The time column, or null. */
  readonly timeColumn: number | null;
  /** euler: angles α, β, γ in letter order; 'abc' is R = R_c(γ)·R_b(β)·R_a(α), 'ABC' is R = R_A(α)·R_B(β)·R_C(γ). */
  readonly sequence: EulerSequence;
  /** euler and axisAngle (the rotation vector is always in radians). */
  readonly units: AngleUnit;
  /** matrix: active, v′ = R·v; passive, the file holds the DCM Rᵀ. */
  readonly matrixMeaning: MatrixMeaning;
}

/** How to write each rotation. */
export interface OutputSpec {
  readonly form: DataForm;
  readonly sequence: EulerSequence;
  readonly units: AngleUnit;
  readonly matrixMeaning: MatrixMeaning;
  /**
   * Quaternion signs (q and −q are the same rotation): 'asRead' keeps each row's sign as stored (as read for quaternion
   * files, w ≥ 0 for the other forms); 'positive' writes w ≥ 0, as the panel shows; 'continuous' writes the one of ±q
   * with q·q_previous ≥ 0 (the previous row as written), so a series has no sign flips.
   */
  readonly quatSigns: 'asRead' | 'positive' | 'continuous';
  /**
   * Euler angles: each angle minus the multiple of a full turn (360° or 2π) that brings it within half a turn of the
   * same angle in the previous row (as written), so a series does not jump from 180° to −180°.
   */
  readonly unwrap: boolean;
}

/** The form's columns: the first FORM_WIDTH[form] columns other than the time column, in file order. */
export function columnsFor(form: DataForm, columnCount: number, timeColumn: number | null): number[] {
  const columns: number[] = [];
  for (let c = 0; c < columnCount && columns.length < FORM_WIDTH[form]; c++) if (c !== timeColumn) columns.push(c);
  return columns;
}

/** `spec` with another form (and its columns in file order, see columnsFor): what choosing a form in the UI does. */
export function withForm(spec: ColumnSpec, form: DataForm, columnCount: number): ColumnSpec {
  return { ...spec, form, columns: columnsFor(form, columnCount, spec.timeColumn) };
}

/** `spec` with another time column (or none), the form's columns laid out again in file order (see columnsFor). */
export function withTimeColumn(spec: ColumnSpec, timeColumn: number | null, columnCount: number): ColumnSpec {
  return { ...spec, timeColumn, columns: columnsFor(spec.form, columnCount, timeColumn) };
}

const isColumn = (c: unknown, columnCount: number): boolean => Number.isInteger(c) && (c as number) >= 0 && (c as number) < columnCount;

/** Throws RangeError unless `form` is one of DATA_FORMS. */
function requireForm(form: DataForm): void {
  if (!(DATA_FORMS as readonly string[]).includes(form)) {
    throw new RangeError(`"${String(form)}" is not a form; choose one of ${DATA_FORMS.join(', ')}.`);
  }
}

/**
 * Throws RangeError, with a message for the user, unless `spec` fits a file of `columnCount` columns: a known form,
 * as many distinct columns as it needs, a time column that is not one of them, and a known sequence and units.
 */
export function requireColumnSpec(spec: ColumnSpec, columnCount: number): void {
  requireForm(spec.form);
  const width = FORM_WIDTH[spec.form];
  if (columnCount < width + (spec.timeColumn === null ? 0 : 1)) {
    throw new RangeError(
      `This form needs ${width} columns${spec.timeColumn === null ? '' : ' besides the time'}, but the file has ${columnCount}.`,
    );
  }
  if (!Array.isArray(spec.columns) || spec.columns.length !== width || !spec.columns.every((c) => isColumn(c, columnCount))) {
    throw new RangeError(`This form needs ${width} columns, each a column of the file (1 to ${columnCount}).`);
  }
  if (new Set(spec.columns).size !== width) throw new RangeError('The same column is chosen twice; choose each column once.');
  if (spec.timeColumn !== null) {
    if (!isColumn(spec.timeColumn, columnCount)) {
      throw new RangeError(`The time column must be a column of the file (1 to ${columnCount}) or none.`);
    }
    if (spec.columns.includes(spec.timeColumn)) {
      throw new RangeError(`Column ${spec.timeColumn + 1} cannot be the time and part of the rotation at once.`);
    }
  }
  requireSettings(spec);
}

/** Throws RangeError unless the sequence, units and matrix meaning are known values. */
function requireSettings(spec: Pick<ColumnSpec, 'sequence' | 'units' | 'matrixMeaning'>): void {
  if (!EULER_SEQUENCES.includes(spec.sequence)) {
    throw new RangeError(`"${String(spec.sequence)}" is not an Euler sequence; use one of ${EULER_SEQUENCES.join(', ')}.`);
  }
  if (spec.units !== 'deg' && spec.units !== 'rad') throw new RangeError('The units must be deg or rad.');
  if (spec.matrixMeaning !== 'active' && spec.matrixMeaning !== 'passive') {
    throw new RangeError('The matrix meaning must be active or passive.');
  }
}

/** Throws RangeError unless `spec` is a valid output spec. */
export function requireOutputSpec(spec: OutputSpec): void {
  requireForm(spec.form);
  requireSettings(spec);
  if (spec.quatSigns !== 'asRead' && spec.quatSigns !== 'positive' && spec.quatSigns !== 'continuous') {
    throw new RangeError('Quaternion signs must be asRead, positive or continuous.');
  }
}

/**
 * The CSV header of the rotation columns. Each says what it is, and reading the file back guesses the same form:
 *   quat-wxyz  qw,qx,qy,qz            quat-xyzw  qx,qy,qz,qw
 *   euler      ZYX_1_z_deg,ZYX_2_y_deg,ZYX_3_x_deg   (sequence, angle's place in it, its axis, units)
 *   axisAngle  axis_x,axis_y,axis_z,angle_deg       rotvec  rotvec_x_rad,rotvec_y_rad,rotvec_z_rad
 *   matrix     r11 … r33 (active), dcm11 … dcm33 (passive: the file holds Rᵀ)
 */
export function rotationColumnNames(spec: Pick<OutputSpec, 'form' | 'sequence' | 'units' | 'matrixMeaning'>): string[] {
  switch (spec.form) {
    case 'quat-wxyz':
      return ['qw', 'qx', 'qy', 'qz'];
    case 'quat-xyzw':
      return ['qx', 'qy', 'qz', 'qw'];
    case 'euler':
      return [0, 1, 2].map((i) => `${spec.sequence}_${i + 1}_${spec.sequence[i]!.toLowerCase()}_${spec.units}`);
    case 'axisAngle':
      return ['axis_x', 'axis_y', 'axis_z', `angle_${spec.units}`];
    case 'rotvec':
      return ['rotvec_x_rad', 'rotvec_y_rad', 'rotvec_z_rad'];
    case 'matrix': {
      const prefix = spec.matrixMeaning === 'active' ? 'r' : 'dcm';
      return [11, 12, 13, 21, 22, 23, 31, 32, 33].map((ij) => `${prefix}${ij}`);
    }
  }
}
