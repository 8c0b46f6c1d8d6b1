/**
 * The rotations of a table: each row turned into a unit quaternion by the core (src/math), so every row keeps the
 * core's accuracy and a row the core refuses (a zero quaternion, a matrix that is not a rotation, …) is a Refusal
 * with the core's own message.
 */

import {
  axisAngleToQuat,
  eulerSequenceToQuat,
  matrixToQuat,
  quatCanonical,
  quatNorm,
  quatNormalize,
  rotationVectorToQuat,
  type Mat3,
  type Quat,
} from '../math';
import { toRadians } from '../text/conventions';
import { requireColumnSpec, type ColumnSpec } from './forms';
import { MAX_LISTED_REFUSALS, type NumberTable, type Refusal, type RefusalMode } from './table';

/** A quaternion read with |‖q‖ − 1| above this counts as not unit (it is normalized all the same). */
export const UNIT_TOLERANCE = 1e-6;

export interface RotationSeries {
  readonly rowCount: number;
  /** The time column (in the file's own unit), or null. */
  readonly time: Float64Array | null;
  /**
   * Unit quaternions, scalar first: row r is (w, x, y, z) = quaternions[4r … 4r + 3]. Quaternions keep the sign they
   * were read with (normalized as in the panel); the other forms give w ≥ 0 (see quatCanonical).
   */
  readonly quaternions: Float64Array;
  /** The line number of each row in the file. */
  readonly lines: Uint32Array;
}

export interface ReadSummary {
  readonly rowCount: number;
  /** Rows not read, from the table and from the core, in line order (at most MAX_LISTED_REFUSALS). */
  readonly refused: readonly Refusal[];
  readonly refusedCount: number;
  /** In 'stop' mode, the refusal reading stopped at; else null. */
  readonly stoppedAt: Refusal | null;
  /** Quaternions with |‖q‖ − 1| > UNIT_TOLERANCE (a wrong column order often gives these). 0 for the other forms. */
  readonly nonUnitCount: number;
  /** Rows whose time is smaller than the previous row's (playback needs time that does not go back). */
  readonly timeDecreases: number;
  /** Lines in the file (read before stopping). */
  readonly lineCount: number;
}

export interface ReadRotations {
  readonly series: RotationSeries;
  readonly summary: ReadSummary;
}

/**
 * The unit quaternion of one row's numbers (in the spec's own order), by the core. Throws the core's RangeError.
 * The result may be the reader's own scratch array (the core's functions keep no reference to their arguments),
 * valid until its next call: copy it out.
 */
export type RowReader = (values: Float64Array, base: number) => Quat;

/** Reads one row of a table laid out by `spec`. */
export function rowReader(spec: ColumnSpec): RowReader {
  const [c0 = 0, c1 = 0, c2 = 0, c3 = 0] = spec.columns;
  const units = spec.units;
  // One array per reader, refilled each row: a million rows would otherwise be a million arrays for the collector.
  const four = [0, 0, 0, 0] as [number, number, number, number];
  const three = [0, 0, 0] as [number, number, number];
  switch (spec.form) {
    case 'quat-wxyz':
    case 'quat-xyzw': {
      // The columns of w, x, y, z (quat-xyzw's columns are x, y, z, w), chosen once here.
      const [w, x, y, z] = spec.form === 'quat-wxyz' ? [c0, c1, c2, c3] : [c3, c0, c1, c2];
      return (v, b) => {
        four[0] = v[b + w]!;
        four[1] = v[b + x]!;
        four[2] = v[b + y]!;
        four[3] = v[b + z]!;
        return quatNormalize(four);
      };
    }
    case 'euler': {
      const sequence = spec.sequence;
      return (v, b) => {
        three[0] = toRadians(v[b + c0]!, units);
        three[1] = toRadians(v[b + c1]!, units);
        three[2] = toRadians(v[b + c2]!, units);
        return quatCanonical(eulerSequenceToQuat(three, sequence));
      };
    }
    case 'axisAngle':
      return (v, b) => {
        three[0] = v[b + c0]!;
        three[1] = v[b + c1]!;
        three[2] = v[b + c2]!;
        return quatCanonical(axisAngleToQuat(three, toRadians(v[b + c3]!, units)));
      };
    case 'rotvec':
      return (v, b) => {
        three[0] = v[b + c0]!;
        three[1] = v[b + c1]!;
        three[2] = v[b + c2]!;
        return quatCanonical(rotationVectorToQuat(three));
      };
    case 'matrix': {
      const cs = spec.columns;
      const passive = spec.matrixMeaning === 'passive';
      const nine = [0, 0, 0, 0, 0, 0, 0, 0, 0] as unknown as Mat3 & number[];
      return (v, b) => {
        for (let i = 0; i < 9; i++) nine[i] = v[b + cs[i]!]!;
        const q = matrixToQuat(nine);
        // The file holds Rᵀ: q(Rᵀ) = q(R)*, and the message of a refusal names the file's own rows and columns.
        return passive ? quatCanonical([q[0], -q[1], -q[2], -q[3]]) : q;
      };
    }
  }
}

/** Rows per step of the chunked reading (so a worker can report progress and take a Cancel between steps). */
export const ROWS_PER_STEP = 32768;

/**
 * The rotations of `table` by `spec`, in steps: each step yields the rows done so far; the return value is the
 * result. Throws RangeError if the spec does not fit the table. `mode` as for the table: in 'stop' mode the first
 * row the core refuses ends the series (unless the table stopped earlier).
 */
export function* readRotationsInSteps(
  table: NumberTable,
  spec: ColumnSpec,
  mode: RefusalMode,
  rowsPerStep = ROWS_PER_STEP,
): Generator<number, ReadRotations, void> {
  requireColumnSpec(spec, table.columnCount);
  const n = table.rowCount;
  const stride = table.columnCount;
  const values = table.values;
  const read = rowReader(spec);
  const quaternionForm = spec.form === 'quat-wxyz' || spec.form === 'quat-xyzw';
  const timeColumn = spec.timeColumn;

  const quaternions = new Float64Array(4 * n);
  const time = timeColumn === null ? null : new Float64Array(n);
  const lines = new Uint32Array(n);
  const refused: Refusal[] = [];
  let refusedCount = 0;
  let stoppedAt: Refusal | null = null;
  let nonUnitCount = 0;
  let timeDecreases = 0;
  let kept = 0;
  const [c0 = 0, c1 = 0, c2 = 0, c3 = 0] = spec.columns;
  const raw = [0, 0, 0, 0] as [number, number, number, number];

  for (let r = 0; r < n && stoppedAt === null; r++) {
    if (r % rowsPerStep === 0 && r > 0) yield r;
    const base = r * stride;
    let q: Quat;
    try {
      q = read(values, base);
    } catch (error) {
      if (!(error instanceof RangeError)) throw error;
      refusedCount++;
      const refusal = { line: table.lines[r]!, reason: error.message };
      if (refused.length < MAX_LISTED_REFUSALS) refused.push(refusal);
      if (mode === 'stop') stoppedAt = refusal;
      continue;
    }
    if (quaternionForm) {
      raw[0] = values[base + c0]!;
      raw[1] = values[base + c1]!;
      raw[2] = values[base + c2]!;
      raw[3] = values[base + c3]!;
      if (!(Math.abs(quatNorm(raw) - 1) <= UNIT_TOLERANCE)) nonUnitCount++;
    }
    const o = 4 * kept;
    quaternions[o] = q[0];
    quaternions[o + 1] = q[1];
    quaternions[o + 2] = q[2];
    quaternions[o + 3] = q[3];
    if (time !== null) {
      const t = values[base + timeColumn!]!;
      if (kept > 0 && t < time[kept - 1]!) timeDecreases++;
      time[kept] = t;
    }
    lines[kept] = table.lines[r]!;
    kept++;
  }

  // Both lists are in line order; merge them.
  const merged = [...table.refused, ...refused].sort((a, b) => a.line - b.line).slice(0, MAX_LISTED_REFUSALS);
  const earliestStop = stoppedAt ?? table.stoppedAt;
  return {
    series: {
      rowCount: kept,
      time: time === null ? null : time.subarray(0, kept),
      quaternions: quaternions.subarray(0, 4 * kept),
      lines: lines.subarray(0, kept),
    },
    summary: {
      rowCount: kept,
      refused: earliestStop === null ? merged : [earliestStop],
      refusedCount: earliestStop === null ? table.refusedCount + refusedCount : 1,
      stoppedAt: earliestStop,
      nonUnitCount,
      timeDecreases,
      lineCount: stoppedAt === null ? table.lineCount : stoppedAt.line,
    },
  };
}

/** Runs a stepped computation to its end at once. */
export function runSteps<T>(steps: Generator<number, T, void>): T {
  for (;;) {
    const step = steps.next();
    if (step.done) return step.value;
  }
}

/** readRotationsInSteps at once (tests, small files). */
export function readRotations(table: NumberTable, spec: ColumnSpec, mode: RefusalMode): ReadRotations {
  return runSteps(readRotationsInSteps(table, spec, mode));
}

/** "N rows read, M refused", as the Data region's status says it, then what else the user should know. */
export function summaryText(summary: ReadSummary): string {
  const rows = (n: number): string => `${n} ${n === 1 ? 'row' : 'rows'}`;
  const parts = [`${rows(summary.rowCount)} read, ${summary.refusedCount} refused.`];
  if (summary.stoppedAt !== null) parts.push(`Stopped at line ${summary.stoppedAt.line}: ${summary.stoppedAt.reason}`);
  // nonUnitCount is counted only in the quaternion forms (0 in the others).
  if (summary.nonUnitCount > 0) {
    parts.push(
      `${summary.nonUnitCount} of the quaternions ${summary.nonUnitCount === 1 ? 'was' : 'were'} not unit (|‖q‖ − 1| > 1e-6) and ${summary.nonUnitCount === 1 ? 'was' : 'were'} normalized; that often means a wrong column order.`,
    );
  }
  if (summary.timeDecreases > 0) {
    parts.push(`The time goes back at ${rows(summary.timeDecreases)}.`);
  }
  return parts.join(' ');
}
