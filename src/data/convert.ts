/**
 * Every row of a series in another form and convention, by the core (src/math), as numbers or as CSV text: a header
 * naming the columns (see rotationColumnNames), the time column first if there is one, the rows in their order, and
 * every number the shortest decimal that reads back as exactly the same float64 (formatExact, bit-exact).
 */

import {
  quatCanonical,
  quatToAxisAngle,
  quatToEulerSequence,
  quatToMatrix,
  quatToRotationVector,
  type Quat,
} from '../math';
import { fromRadians } from '../text/conventions';
import { MAX_SHORTEST_LENGTH, writeShortest } from './decimal';
import { FORM_WIDTH, requireOutputSpec, rotationColumnNames, type OutputSpec } from './forms';
import { ROWS_PER_STEP, runSteps, type RotationSeries } from './rotations';

/**
 * Writes one row's numbers (FORM_WIDTH[spec.form] of them) into out[0 …], from its unit quaternion q (w, x, y, z).
 * Returns whether the Euler angles are at gimbal lock (false for the other forms). Call it on the rows in order: it
 * remembers the previous row for 'continuous' signs and for unwrapping.
 */
export type RowConverter = (q: Quat, out: Float64Array) => boolean;

const TURN = { deg: 360, rad: 2 * Math.PI } as const;

export function rowConverter(spec: OutputSpec): RowConverter {
  requireOutputSpec(spec);
  switch (spec.form) {
    case 'quat-wxyz':
    case 'quat-xyzw': {
      const scalarLast = spec.form === 'quat-xyzw';
      const signs = spec.quatSigns;
      let pw = 0, px = 0, py = 0, pz = 0, first = true;
      return (q, out) => {
        let w = q[0], x = q[1], y = q[2], z = q[3];
        if (signs === 'positive') {
          [w, x, y, z] = quatCanonical(q);
        } else if (signs === 'continuous') {
          if (!first && w * pw + x * px + y * py + z * pz < 0) {
            // `+ 0`: −0 becomes 0, as in quatCanonical.
            w = -w + 0;
            x = -x + 0;
            y = -y + 0;
            z = -z + 0;
          }
          pw = w;
          px = x;
          py = y;
          pz = z;
          first = false;
        }
        if (scalarLast) {
          out[0] = x;
          out[1] = y;
          out[2] = z;
          out[3] = w;
        } else {
          out[0] = w;
          out[1] = x;
          out[2] = y;
          out[3] = z;
        }
        return false;
      };
    }
    case 'euler': {
      const { sequence, units, unwrap } = spec;
      const turn = TURN[units];
      let p0 = 0, p1 = 0, p2 = 0, first = true;
      return (q, out) => {
        const { solutions, gimbalLock } = quatToEulerSequence(q, sequence);
        const angles = solutions[0];
        let a0 = fromRadians(angles[0], units), a1 = fromRadians(angles[1], units), a2 = fromRadians(angles[2], units);
        if (unwrap && !first) {
          a0 -= turn * Math.round((a0 - p0) / turn);
          a1 -= turn * Math.round((a1 - p1) / turn);
          a2 -= turn * Math.round((a2 - p2) / turn);
        }
        p0 = a0;
        p1 = a1;
        p2 = a2;
        first = false;
        out[0] = a0;
        out[1] = a1;
        out[2] = a2;
        return gimbalLock;
      };
    }
    case 'axisAngle': {
      const units = spec.units;
      return (q, out) => {
        const { axis, angle } = quatToAxisAngle(q);
        out[0] = axis[0];
        out[1] = axis[1];
        out[2] = axis[2];
        out[3] = fromRadians(angle, units);
        return false;
      };
    }
    case 'rotvec':
      return (q, out) => {
        const v = quatToRotationVector(q);
        out[0] = v[0];
        out[1] = v[1];
        out[2] = v[2];
        return false;
      };
    case 'matrix': {
      // Passive: the DCM Rᵀ, whose entry (i, j) is R's (j, i).
      const order = spec.matrixMeaning === 'active' ? [0, 1, 2, 3, 4, 5, 6, 7, 8] : [0, 3, 6, 1, 4, 7, 2, 5, 8];
      return (q, out) => {
        const m = quatToMatrix(q);
        for (let i = 0; i < 9; i++) out[i] = m[order[i]!]!;
        return false;
      };
    }
  }
}

export interface Converted {
  /** FORM_WIDTH[spec.form] numbers per row, row-major. */
  readonly values: Float64Array;
  readonly width: number;
  readonly gimbalLockRows: number;
}

/** Every row of the series in `spec`'s form, as numbers, in steps (see readRotationsInSteps). */
export function* convertSeriesInSteps(series: RotationSeries, spec: OutputSpec, rowsPerStep = ROWS_PER_STEP): Generator<number, Converted, void> {
  const convert = rowConverter(spec);
  const width = FORM_WIDTH[spec.form];
  const n = series.rowCount;
  const values = new Float64Array(n * width);
  const row = new Float64Array(width);
  const qs = series.quaternions;
  const q = [0, 0, 0, 0] as [number, number, number, number];
  let gimbalLockRows = 0;
  for (let r = 0; r < n; r++) {
    if (r % rowsPerStep === 0 && r > 0) yield r;
    q[0] = qs[4 * r]!;
    q[1] = qs[4 * r + 1]!;
    q[2] = qs[4 * r + 2]!;
    q[3] = qs[4 * r + 3]!;
    if (convert(q, row)) gimbalLockRows++;
    values.set(row, r * width);
  }
  return { values, width, gimbalLockRows };
}

export function convertSeries(series: RotationSeries, spec: OutputSpec): Converted {
  return runSteps(convertSeriesInSteps(series, spec));
}

export interface CsvOutput {
  /** The CSV text as UTF-8 (ASCII) byte chunks, in order: what a Blob of type text/csv is made of. */
  readonly parts: readonly Uint8Array[];
  readonly byteLength: number;
  readonly rowCount: number;
  readonly gimbalLockRows: number;
}

/** Bytes per output chunk. */
const CHUNK_BYTES = 1 << 20;

/** A CSV field for a header name: quoted if it has a comma, quote or line break. */
function csvName(name: string): string {
  return /[",\r\n]/.test(name) ? `"${name.replace(/"/g, '""')}"` : name;
}

/**
 * The CSV of the series in `spec`'s form, in steps (see readRotationsInSteps): header, then one line per row, LF
 * line ends. `timeName`: the time column's header (the input's own name, or "t"); ignored without a time column.
 */
export function* csvInSteps(
  series: RotationSeries,
  spec: OutputSpec,
  timeName = 't',
  rowsPerStep = ROWS_PER_STEP,
): Generator<number, CsvOutput, void> {
  const convert = rowConverter(spec);
  const width = FORM_WIDTH[spec.form];
  const time = series.time;
  const names = [...(time === null ? [] : [timeName]), ...rotationColumnNames(spec)].map(csvName);
  const header = new TextEncoder().encode(`${names.join(',')}\n`);
  const parts: Uint8Array[] = [header];
  let byteLength = header.length;
  const rowBytes = (width + 1) * (MAX_SHORTEST_LENGTH + 1) + 1;
  let chunk = new Uint8Array(CHUNK_BYTES);
  let pos = 0;
  const row = new Float64Array(width);
  const qs = series.quaternions;
  const n = series.rowCount;
  // One array for every row's quaternion (the core keeps no reference to it).
  const q = [0, 0, 0, 0] as [number, number, number, number];
  let gimbalLockRows = 0;
  for (let r = 0; r < n; r++) {
    if (r % rowsPerStep === 0 && r > 0) yield r;
    if (pos + rowBytes > CHUNK_BYTES) {
      parts.push(chunk.subarray(0, pos));
      byteLength += pos;
      chunk = new Uint8Array(CHUNK_BYTES);
      pos = 0;
    }
    q[0] = qs[4 * r]!;
    q[1] = qs[4 * r + 1]!;
    q[2] = qs[4 * r + 2]!;
    q[3] = qs[4 * r + 3]!;
    if (convert(q, row)) gimbalLockRows++;
    if (time !== null) {
      pos = writeShortest(time[r]!, chunk, pos);
      chunk[pos++] = 44;
    }
    for (let i = 0; i < width; i++) {
      pos = writeShortest(row[i]!, chunk, pos);
      chunk[pos++] = 44;
    }
    chunk[pos - 1] = 10;
  }
  if (pos > 0) {
    parts.push(chunk.subarray(0, pos));
    byteLength += pos;
  }
  return { parts, byteLength, rowCount: n, gimbalLockRows };
}

/** The CSV as one string (tests, small series). */
export function csvText(series: RotationSeries, spec: OutputSpec, timeName = 't'): string {
  const { parts } = runSteps(csvInSteps(series, spec, timeName));
  const decoder = new TextDecoder();
  return parts.map((p) => decoder.decode(p)).join('');
}
