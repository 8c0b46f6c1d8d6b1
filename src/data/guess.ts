/**
 * A first guess at what the columns of a file are, from the header names where they are clear and otherwise from the
 * numbers (unit quaternions, rotation matrices, an increasing first column). It is shown to the user as a guess to
 * correct, with a sentence per choice saying what it was based on.
 */

import { EULER_SEQUENCES, quatNorm, requireRotation, type EulerSequence, type Mat3 } from '../math';
import type { AngleUnit, MatrixMeaning } from '../text/conventions';
import { columnsFor, type ColumnSpec, type DataForm } from './forms';
import type { TableLayout } from './layout';
import { UNIT_TOLERANCE } from './rotations';

export interface GuessDefaults {
  /** For Euler angles the names do not give a sequence for (the panel's sequence). */
  readonly sequence: EulerSequence;
  /** For angles whose units neither the names nor the numbers give. */
  readonly units: AngleUnit;
}

export interface ColumnGuess {
  readonly spec: ColumnSpec;
  /** One sentence per choice, saying what it is and what it was based on. */
  readonly notes: readonly string[];
  /** Whether the header names gave the rotation's columns (else they come from the numbers, or the count of columns). */
  readonly fromNames: boolean;
}

type Component = 'w' | 'x' | 'y' | 'z';

interface Name {
  /** Lowercase letters and digits only, after the unit and any dotted prefix are taken off: "Field.Orientation.X" → "x". */
  readonly key: string;
  /** 'deg' or 'rad' if the name says so ("roll_deg", "yaw (rad)", "pitch[°]"). */
  readonly unit: AngleUnit | null;
}

const UNIT_WORDS: Readonly<Record<string, AngleUnit | 'other'>> = {
  deg: 'deg', degs: 'deg', degree: 'deg', degrees: 'deg', '°': 'deg',
  rad: 'rad', rads: 'rad', radian: 'rad', radians: 'rad',
  s: 'other', sec: 'other', secs: 'other', seconds: 'other', ms: 'other', us: 'other', ns: 'other',
};

/** "Roll (deg)" → { key: 'roll', unit: 'deg' }; "field.orientation.x" → { key: 'x' }; "q_w" → { key: 'qw' }. */
export function nameKey(name: string): Name {
  let text = name.trim().toLowerCase();
  let unit: AngleUnit | null = null;
  const takeUnit = (word: string): boolean => {
    const u = UNIT_WORDS[word.trim()];
    if (u === undefined) return false;
    if (u !== 'other') unit = u;
    return true;
  };
  // A unit in brackets or parentheses at the end, or after an underscore, space or dot.
  const bracketed = /^(.*?)\s*[([]\s*([^)\]]*)\s*[)\]]$/.exec(text);
  if (bracketed && takeUnit(bracketed[2]!)) text = bracketed[1]!;
  const suffixed = /^(.*?)[_ .]([a-z°]+)$/.exec(text);
  if (suffixed && suffixed[1] !== '' && takeUnit(suffixed[2]!)) text = suffixed[1]!;
  if (text.endsWith('°')) {
    unit = 'deg';
    text = text.slice(0, -1);
  }
  const dot = text.lastIndexOf('.');
  if (dot >= 0 && dot < text.length - 1) text = text.slice(dot + 1);
  return { key: text.replace(/[^a-z0-9]/g, ''), unit };
}

/** Time names the pattern below does not cover (it takes time, times, timestamp, timestamps, timesec, timems, …). */
const TIME_KEYS = new Set(['t', 'stamp', 'ts', 'sec', 'secs', 'seconds', 'tsec', 'elapsed']);
const isTimeKey = (key: string): boolean => TIME_KEYS.has(key) || /^time(stamp)?(s|sec|ms|us|ns)?$/.test(key);

const QUAT_PREFIXED = /^(?:q|quat|quaternion|orientation|orient|rotation|rot|att|attitude)(w|x|y|z)$/;
const QUAT_NUMBERED = /^q([0-4])$/;
const MATRIX = /^(r|m|rot|rotm|mat|matrix|dcm|c)([0-3])([0-3])$/;
const ROTVEC = /^(?:r|rv|rotvec|rotationvector|rvec)(x|y|z)$/;
const AXIS = /^(?:axis|ax|u|n|k|e)(x|y|z)$/;
const ANGLE_KEYS = new Set(['angle', 'ang', 'theta', 'phi', 'alpha']);

const TAIT_BRYAN_WORDS: Readonly<Record<string, 'x' | 'y' | 'z'>> = { roll: 'x', bank: 'x', pitch: 'y', elevation: 'y', yaw: 'z', heading: 'z' };
const GREEK_XYZ: Readonly<Record<string, 'x' | 'y' | 'z'>> = { phi: 'x', theta: 'y', psi: 'z' };

const columnList = (columns: readonly number[]): string => {
  const ones = columns.map((c) => c + 1);
  const consecutive = ones.every((c, i) => i === 0 || c === ones[i - 1]! + 1);
  return consecutive && ones.length > 2 ? `columns ${ones[0]}–${ones[ones.length - 1]}` : `columns ${ones.join(', ')}`;
};

/** The first column whose key satisfies `test`, or -1. */
function findKey(keys: readonly Name[], test: (key: string) => boolean, exclude: ReadonlySet<number> = new Set()): number {
  return keys.findIndex((k, i) => !exclude.has(i) && test(k.key));
}

interface NamedRotation {
  readonly form: DataForm;
  readonly columns: readonly number[];
  readonly sequence?: EulerSequence;
  readonly meaning?: MatrixMeaning;
  /** Units the names state outright (else from the names' unit suffixes or from the numbers). */
  readonly units?: AngleUnit;
  readonly note: string;
  /** Columns holding angles, for the units. */
  readonly angleColumns: readonly number[];
  /** From the numbers: whether they are clearly this form (rotation matrices, unit quaternions, unit axes). */
  readonly strong?: boolean;
}

function byComponents<C extends string>(
  keys: readonly Name[],
  pattern: RegExp,
  components: readonly C[],
): Partial<Record<C, number>> {
  const found: Partial<Record<C, number>> = {};
  keys.forEach((k, i) => {
    const m = pattern.exec(k.key);
    const c = m?.[1] as C | undefined;
    if (c !== undefined && components.includes(c) && found[c] === undefined) found[c] = i;
  });
  return found;
}

function quaternionFromNames(keys: readonly Name[]): NamedRotation | null {
  const all = (q: Partial<Record<Component, number>>): q is Record<Component, number> =>
    q.w !== undefined && q.x !== undefined && q.y !== undefined && q.z !== undefined;
  let q: Partial<Record<Component, number>> = byComponents(keys, QUAT_PREFIXED, ['w', 'x', 'y', 'z']);
  let how = 'named as quaternion components';
  if (!all(q)) {
    q = byComponents(keys, /^(w|x|y|z)$/, ['w', 'x', 'y', 'z']);
    how = 'named w, x, y, z';
  }
  if (!all(q)) {
    const numbered = byComponents(keys, QUAT_NUMBERED, ['0', '1', '2', '3', '4']);
    if (numbered['0'] !== undefined && numbered['1'] !== undefined && numbered['2'] !== undefined && numbered['3'] !== undefined) {
      q = { w: numbered['0'], x: numbered['1'], y: numbered['2'], z: numbered['3'] };
      how = 'named q0 … q3: taken as scalar first, q0 = w';
    } else if (numbered['1'] !== undefined && numbered['2'] !== undefined && numbered['3'] !== undefined && numbered['4'] !== undefined) {
      q = { x: numbered['1'], y: numbered['2'], z: numbered['3'], w: numbered['4'] };
      how = 'named q1 … q4: taken as scalar last, q4 = w (check this: some use q1 = w)';
    }
  }
  if (!all(q)) return null;
  const scalarLast = q.w > q.x && q.w > q.y && q.w > q.z;
  const form: DataForm = scalarLast ? 'quat-xyzw' : 'quat-wxyz';
  const columns = scalarLast ? [q.x, q.y, q.z, q.w] : [q.w, q.x, q.y, q.z];
  return {
    form,
    columns,
    angleColumns: [],
    note: `Quaternion in ${columnList(columns)} (${how}), ${scalarLast ? 'x, y, z, w: scalar last' : 'w, x, y, z: scalar first'}.`,
  };
}

function matrixFromNames(keys: readonly Name[]): NamedRotation | null {
  const entries = new Map<string, { column: number; prefix: string }>();
  keys.forEach((k, i) => {
    const m = MATRIX.exec(k.key);
    if (m && !entries.has(`${m[2]}${m[3]}`)) entries.set(`${m[2]}${m[3]}`, { column: i, prefix: m[1]! });
  });
  for (const base of [1, 0]) {
    const ids = [0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => `${r + base}${c + base}`));
    if (!ids.every((id) => entries.has(id))) continue;
    const columns = ids.map((id) => entries.get(id)!.column);
    const passive = entries.get(ids[0]!)!.prefix === 'dcm';
    return {
      form: 'matrix',
      columns,
      meaning: passive ? 'passive' : 'active',
      angleColumns: [],
      note: passive
        ? `Rotation matrix in ${columnList(columns)}, row by row, named dcm: taken as passive (a DCM, Rᵀ).`
        : `Rotation matrix in ${columnList(columns)}, row by row, taken as active (v′ = R·v).`,
    };
  }
  return null;
}

/** The converter's own Euler names (see rotationColumnNames): 'ZYX_1_z_deg', 'ZYX_2_y_deg', 'ZYX_3_x_deg'. */
const SEQUENCE_NAME = /^([xyzXYZ]{3})_([123])_[xyz]_(deg|rad)$/;

function eulerFromSequenceNames(names: readonly string[]): NamedRotation | null {
  const found = new Map<string, { columns: number[]; units: AngleUnit }>();
  names.forEach((name, i) => {
    const m = SEQUENCE_NAME.exec(name.trim());
    if (!m || !(EULER_SEQUENCES as readonly string[]).includes(m[1]!)) return;
    const key = `${m[1]} ${m[3]}`;
    const entry = found.get(key) ?? { columns: [-1, -1, -1], units: m[3] as AngleUnit };
    const place = Number(m[2]) - 1;
    if (entry.columns[place] === -1) entry.columns[place] = i;
    found.set(key, entry);
  });
  for (const [key, { columns, units }] of found) {
    if (columns.includes(-1)) continue;
    const sequence = key.split(' ')[0] as EulerSequence;
    return {
      form: 'euler',
      columns,
      sequence,
      units,
      angleColumns: columns,
      note: `Euler angles '${sequence}' in ${columnList(columns)}, in ${units === 'deg' ? 'degrees' : 'radians'}, as the names say.`,
    };
  }
  return null;
}

function eulerFromNames(keys: readonly Name[], defaults: GuessDefaults): NamedRotation | null {
  const roll = findKey(keys, (k) => TAIT_BRYAN_WORDS[k] === 'x');
  const pitch = findKey(keys, (k) => TAIT_BRYAN_WORDS[k] === 'y');
  const yaw = findKey(keys, (k) => TAIT_BRYAN_WORDS[k] === 'z');
  if (roll >= 0 && pitch >= 0 && yaw >= 0) {
    const reversed = yaw < pitch && pitch < roll;
    const columns = reversed ? [yaw, pitch, roll] : [roll, pitch, yaw];
    return {
      form: 'euler',
      columns,
      sequence: reversed ? 'ZYX' : 'xyz',
      angleColumns: columns,
      note:
        `Roll, pitch, yaw in ${columnList([roll, pitch, yaw])}: about x, y, z, R = Rz(yaw)·Ry(pitch)·Rx(roll) ` +
        `(aerospace, ROS), which is ${reversed ? "intrinsic 'ZYX' with the angles yaw, pitch, roll" : "extrinsic 'xyz' with the angles roll, pitch, yaw"}.`,
    };
  }
  const phi = findKey(keys, (k) => GREEK_XYZ[k] === 'x');
  const theta = findKey(keys, (k) => GREEK_XYZ[k] === 'y');
  const psi = findKey(keys, (k) => GREEK_XYZ[k] === 'z');
  if (phi >= 0 && theta >= 0 && psi >= 0) {
    const columns = [phi, theta, psi];
    return {
      form: 'euler',
      columns,
      sequence: 'xyz',
      angleColumns: columns,
      note: `φ, θ, ψ in ${columnList(columns)}: taken as the app's default, R = Rz(ψ)·Ry(θ)·Rx(φ) (extrinsic 'xyz'); classical mechanics often means 'ZXZ' instead: choose the sequence if so.`,
    };
  }
  const alpha = findKey(keys, (k) => k === 'alpha');
  const beta = findKey(keys, (k) => k === 'beta');
  const gamma = findKey(keys, (k) => k === 'gamma');
  if (alpha >= 0 && beta >= 0 && gamma >= 0) {
    const columns = [alpha, beta, gamma];
    return {
      form: 'euler',
      columns,
      sequence: defaults.sequence,
      angleColumns: columns,
      note: `α, β, γ in ${columnList(columns)}: Euler angles, but the names do not say the sequence; taken as '${defaults.sequence}': choose the right one.`,
    };
  }
  return null;
}

function axisAngleFromNames(keys: readonly Name[]): NamedRotation | null {
  const axis = byComponents(keys, AXIS, ['x', 'y', 'z']);
  if (axis.x === undefined || axis.y === undefined || axis.z === undefined) return null;
  const angle = findKey(keys, (k) => ANGLE_KEYS.has(k));
  if (angle < 0) return null;
  const columns = [axis.x, axis.y, axis.z, angle];
  return { form: 'axisAngle', columns, angleColumns: [angle], note: `Axis and angle in ${columnList(columns)}.` };
}

function rotationVectorFromNames(keys: readonly Name[]): NamedRotation | null {
  const v = byComponents(keys, ROTVEC, ['x', 'y', 'z']);
  if (v.x === undefined || v.y === undefined || v.z === undefined) return null;
  const columns = [v.x, v.y, v.z];
  return { form: 'rotvec', columns, angleColumns: [], note: `Rotation vector in ${columnList(columns)} (radians).` };
}

/** Sample column c, row r; column −1 reads as 0. */
const at = (sample: Float64Array, columnCount: number, r: number, c: number): number => (c < 0 ? 0 : sample[r * columnCount + c]!);

function strictlyIncreasing(sample: Float64Array, columnCount: number, rows: number, c: number): boolean {
  if (rows < 2) return false;
  for (let r = 1; r < rows; r++) if (!(at(sample, columnCount, r, c) > at(sample, columnCount, r - 1, c))) return false;
  return true;
}

/** Whether every sampled row has unit (w, x, y, z) in these columns, within UNIT_TOLERANCE (1e-6). */
function unitQuaternions(sample: Float64Array, columnCount: number, rows: number, columns: readonly number[]): boolean {
  if (rows === 0) return false;
  for (let r = 0; r < rows; r++) {
    const q = columns.map((c) => at(sample, columnCount, r, c)) as unknown as [number, number, number, number];
    if (!(Math.abs(quatNorm(q) - 1) <= UNIT_TOLERANCE)) return false;
  }
  return true;
}

function rotations(sample: Float64Array, columnCount: number, rows: number, columns: readonly number[]): boolean {
  if (rows === 0) return false;
  for (let r = 0; r < rows; r++) {
    try {
      requireRotation(columns.map((c) => at(sample, columnCount, r, c)) as unknown as Mat3);
    } catch (error) {
      if (error instanceof RangeError) return false;
      throw error;
    }
  }
  return true;
}

/** Whether every sampled row has a unit vector in these three columns, within 1e-6. */
function unitAxes(sample: Float64Array, columnCount: number, rows: number, columns: readonly number[]): boolean {
  return unitQuaternions(sample, columnCount, rows, [columns[0]!, columns[1]!, columns[2]!, -1]);
}

const allNonNegative = (sample: Float64Array, columnCount: number, rows: number, c: number): boolean => {
  for (let r = 0; r < rows; r++) if (at(sample, columnCount, r, c) < 0) return false;
  return true;
};

/** Largest |value| in the columns. */
function largest(sample: Float64Array, columnCount: number, rows: number, columns: readonly number[]): number {
  let m = 0;
  for (let r = 0; r < rows; r++) for (const c of columns) m = Math.max(m, Math.abs(at(sample, columnCount, r, c)));
  return m;
}

/** A guess from the numbers alone: a block of unit quaternions or rotation matrices, else by the count of columns. */
function rotationFromNumbers(
  sample: Float64Array,
  columnCount: number,
  rows: number,
  timeColumn: number | null,
  defaults: GuessDefaults,
): NamedRotation {
  const rest = [...Array(columnCount).keys()].filter((c) => c !== timeColumn);
  for (let s = 0; s + 9 <= rest.length; s++) {
    const columns = rest.slice(s, s + 9);
    if (rotations(sample, columnCount, rows, columns)) {
      return { form: 'matrix', columns, meaning: 'active', angleColumns: [], strong: true, note: `The numbers in ${columnList(columns)} are rotation matrices: taken as active (v′ = R·v), row by row.` };
    }
  }
  for (let s = 0; s + 4 <= rest.length; s++) {
    const columns = rest.slice(s, s + 4);
    if (!unitQuaternions(sample, columnCount, rows, columns)) continue;
    // Files often store the sign with w ≥ 0; if one end column never goes below 0 and the other does, that is w.
    const firstPositive = allNonNegative(sample, columnCount, rows, columns[0]!);
    const lastPositive = allNonNegative(sample, columnCount, rows, columns[3]!);
    const scalarLast = lastPositive && !firstPositive;
    const why = firstPositive !== lastPositive
      ? `the ${scalarLast ? 'last' : 'first'} of them is never negative, as w often is`
      : 'the names do not say which is w: choose x, y, z, w if the scalar is last';
    return {
      form: scalarLast ? 'quat-xyzw' : 'quat-wxyz',
      columns: scalarLast ? [columns[0]!, columns[1]!, columns[2]!, columns[3]!] : columns,
      angleColumns: [],
      strong: true,
      note: `The numbers in ${columnList(columns)} are unit quaternions; taken as ${scalarLast ? 'x, y, z, w' : 'w, x, y, z'}, since ${why}.`,
    };
  }
  if (rest.length === 3 || rest.length === 6) {
    const columns = rest.slice(rest.length - 3);
    return {
      form: 'euler',
      columns,
      sequence: defaults.sequence,
      angleColumns: columns,
      note: `Three numbers per row in ${columnList(columns)}: taken as Euler angles in '${defaults.sequence}'; choose the form and sequence they are.`,
    };
  }
  if (rest.length === 4) {
    const columns = rest;
    if (unitAxes(sample, columnCount, rows, columns.slice(0, 3))) {
      return { form: 'axisAngle', columns, angleColumns: [columns[3]!], strong: true, note: `The first three numbers in ${columnList(columns)} are unit vectors: taken as axis x, y, z and angle.` };
    }
    return {
      form: 'quat-wxyz',
      columns,
      angleColumns: [],
      note: `Four numbers per row in ${columnList(columns)}, but not unit quaternions: taken as a quaternion w, x, y, z; choose the form they are.`,
    };
  }
  const columns = columnsFor('quat-wxyz', columnCount, timeColumn);
  return {
    form: 'quat-wxyz',
    columns,
    angleColumns: [],
    note: `The rotation's columns could not be told from the ${rows > 0 ? 'numbers' : 'text'}: taken as a quaternion w, x, y, z in ${columnList(columns)}; choose the form and columns.`,
  };
}

/**
 * The guess for a table of this layout, `sample` being its first rows (see scanLayout). Names win over numbers;
 * among names: a matrix, a quaternion, axis and angle, Euler angles, a rotation vector, in that order.
 */
export function guessColumns(layout: TableLayout, sample: Float64Array, sampleRows: number, defaults: GuessDefaults): ColumnGuess {
  const { columnCount } = layout;
  const notes: string[] = [];
  const keys: Name[] = (layout.names ?? []).slice(0, columnCount).map(nameKey);
  if (layout.names && layout.names.length !== columnCount) {
    notes.push(`The header has ${layout.names.length} names but the rows have ${columnCount} numbers; the names are matched from the left.`);
  }

  let timeColumn: number | null = null;
  const namedTime = findKey(keys, isTimeKey);
  if (namedTime >= 0) {
    timeColumn = namedTime;
    notes.push(`Time in column ${namedTime + 1} ("${layout.names![namedTime]}").`);
  }

  const named =
    matrixFromNames(keys) ??
    quaternionFromNames(keys) ??
    axisAngleFromNames(keys) ??
    eulerFromSequenceNames((layout.names ?? []).slice(0, columnCount)) ??
    eulerFromNames(keys, defaults) ??
    rotationVectorFromNames(keys);
  let rotation: NamedRotation;
  if (named && (timeColumn === null || !named.columns.includes(timeColumn))) {
    rotation = named;
  } else {
    rotation = rotationFromNumbers(sample, columnCount, sampleRows, timeColumn, defaults);
    // An increasing first column may be the time; take it so unless the rotation is clearer without it.
    if (timeColumn === null && columnCount >= 4 && strictlyIncreasing(sample, columnCount, sampleRows, 0)) {
      const withTime = rotationFromNumbers(sample, columnCount, sampleRows, 0, defaults);
      if (withTime.strong || !rotation.strong) {
        rotation = withTime;
        timeColumn = 0;
        notes.push('Time in column 1: its numbers increase row by row.');
      }
    }
  }
  notes.push(rotation.note);

  // Units of the angles: from the names, else from the numbers (beyond 2π they must be degrees).
  let units = defaults.units;
  if (rotation.units) {
    units = rotation.units;
  } else if (rotation.angleColumns.length > 0) {
    const named = rotation.angleColumns.map((c) => keys[c]?.unit ?? null).find((u) => u !== null);
    if (named) {
      units = named;
      notes.push(`Angles in ${named === 'deg' ? 'degrees' : 'radians'}, as the names say.`);
    } else if (sampleRows > 0) {
      const max = largest(sample, columnCount, sampleRows, rotation.angleColumns);
      units = max > 2 * Math.PI ? 'deg' : 'rad';
      notes.push(
        units === 'deg'
          ? 'Angles in degrees: some are larger than 2π.'
          : 'Angles in radians: every one is within ±2π (a guess: choose degrees if they are degrees).',
      );
    }
  }
  return {
    spec: {
      form: rotation.form,
      columns: rotation.columns,
      timeColumn,
      sequence: rotation.sequence ?? defaults.sequence,
      units,
      matrixMeaning: rotation.meaning ?? 'active',
    },
    notes,
    fromNames: named !== null && rotation === named,
  };
}
