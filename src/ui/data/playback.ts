/**
 * Where a playback is, without the DOM: the row at a time, the rotation between two rows (slerp), the row nearest a
 * plot's x. Times are in the file's own unit, played as seconds.
 */

import { quatSlerp, type Quat } from '../../math';
import { upperBound } from './decimate';

export interface PlaybackSeries {
  readonly rowCount: number;
  /** One time per row that never decreases, or null: playback is then by rows per second. */
  readonly time: Float64Array | null;
  /** w, x, y, z per row, unit. */
  readonly quaternions: Float64Array;
}

/** Row r's quaternion (w, x, y, z). */
export function rowRotation(series: PlaybackSeries, row: number): Quat {
  const q = series.quaternions;
  const o = 4 * row;
  return [q[o]!, q[o + 1]!, q[o + 2]!, q[o + 3]!];
}

/** The last row whose time is ≤ t (0 before the first, for NaN and for no rows). `time` must not decrease. */
export function rowAtTime(time: Float64Array, t: number): number {
  return Math.max(0, upperBound(time, t) - 1);
}

/** The index of the value nearest `value` in the non-decreasing `x` (the earlier one on a tie). */
export function nearestIndex(x: Float64Array, value: number): number {
  const r = rowAtTime(x, value);
  if (r + 1 < x.length && x[r + 1]! - value < value - x[r]!) return r + 1;
  return r;
}

export interface PlaybackPosition {
  /** The row shown: the last row at or before the time. */
  readonly row: number;
  /** The rotation drawn: row's, or slerp(row, row + 1, f) between them, f = (t − t_row) / (t_row+1 − t_row). */
  readonly rotation: Quat;
}

/** Where time t is in a series with a time column: the row and the rotation slerped towards the next row. */
export function positionAtTime(series: PlaybackSeries & { readonly time: Float64Array }, t: number): PlaybackPosition {
  const { time } = series;
  const row = rowAtTime(time, t);
  const q = rowRotation(series, row);
  if (row + 1 >= series.rowCount) return { row, rotation: q };
  const t0 = time[row]!;
  const t1 = time[row + 1]!;
  if (!(t1 > t0) || !(t > t0)) return { row, rotation: q };
  return { row, rotation: quatSlerp(q, rowRotation(series, row + 1), Math.min(1, (t - t0) / (t1 - t0))) };
}
