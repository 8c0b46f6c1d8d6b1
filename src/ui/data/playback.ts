/**
 * Where a playback is, without the DOM: the row at a time, the rotation between two rows (slerp), the row nearest a
 * plot's x. Times are in the file's own unit, played as seconds.
 */

import { quatSlerp, type Quat } from '../../math';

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

/** The last row whose time is ≤ t (binary search; 0 before the first). `time` must not decrease. */
export function rowAtTime(time: Float64Array, t: number): number {
  let lo = 0;
  let hi = time.length - 1;
  if (hi < 0 || !(t >= time[0]!)) return 0;
  while (lo < hi) {
    const mid = (lo + hi + 1) >>> 1;
    if (time[mid]! <= t) lo = mid;
    else hi = mid - 1;
  }
  return lo;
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
