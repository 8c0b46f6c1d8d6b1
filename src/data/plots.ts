/**
 * What the plots of a series draw, one Float64Array per curve (the column layout of uPlot-style charts): the
 * quaternion components with continuous signs, the Euler angles in a sequence (unwrapped), and the angular speed.
 */

import { quatAngleBetween, type EulerSequence } from '../math';
import { fromRadians, type AngleUnit } from '../text/conventions';
import { rowConverter } from './convert';
import { ROWS_PER_STEP, runSteps, type RotationSeries } from './rotations';

export interface PlotOptions {
  readonly sequence: EulerSequence;
  readonly units: AngleUnit;
}

export interface PlotData {
  /** The x of every curve: the time column, or the row number (0, 1, 2, …) without one. */
  readonly x: Float64Array;
  readonly xIsTime: boolean;
  /** w, x, y, z, signs made continuous (q·q_previous ≥ 0), so q and −q do not show as jumps. */
  readonly quaternion: readonly [Float64Array, Float64Array, Float64Array, Float64Array];
  /** The angles of `sequence` in letter order, in `units`, unwrapped (each within half a turn of the previous row's). */
  readonly euler: readonly [Float64Array, Float64Array, Float64Array];
  /**
   * Angular speed in `units` per unit of x: speed[r] = angle(q[r − 1], q[r]) / (x[r] − x[r − 1]), the geodesic angle
   * (q and −q equal). speed[0] = speed[1] (0 for a single row). NaN where the time does not increase (Δt ≤ 0).
   */
  readonly speed: Float64Array;
  /** Rows where x does not increase, so speed is NaN. */
  readonly speedUndefinedRows: number;
  /** Rows at gimbal lock in `sequence` (the first angle is set to 0 there). */
  readonly gimbalLockRows: number;
  readonly sequence: EulerSequence;
  readonly units: AngleUnit;
}

export function* plotDataInSteps(series: RotationSeries, options: PlotOptions, rowsPerStep = ROWS_PER_STEP): Generator<number, PlotData, void> {
  const n = series.rowCount;
  const x = series.time ? series.time.slice() : Float64Array.from({ length: n }, (_, r) => r);
  const quaternion = [new Float64Array(n), new Float64Array(n), new Float64Array(n), new Float64Array(n)] as const;
  const euler = [new Float64Array(n), new Float64Array(n), new Float64Array(n)] as const;
  const speed = new Float64Array(n);
  const signs = rowConverter({ form: 'quat-wxyz', sequence: options.sequence, units: options.units, matrixMeaning: 'active', quatSigns: 'continuous', unwrap: false });
  const angles = rowConverter({ form: 'euler', sequence: options.sequence, units: options.units, matrixMeaning: 'active', quatSigns: 'asRead', unwrap: true });
  const q4 = new Float64Array(4);
  const a3 = new Float64Array(3);
  const qs = series.quaternions;
  let gimbalLockRows = 0;
  let speedUndefinedRows = 0;
  // Two arrays, this row's and the previous row's quaternion, swapped each row (the core keeps no reference).
  let q = [0, 0, 0, 0] as [number, number, number, number];
  let previous = [0, 0, 0, 0] as [number, number, number, number];
  for (let r = 0; r < n; r++) {
    if (r % rowsPerStep === 0 && r > 0) yield r;
    const swap = previous;
    previous = q;
    q = swap;
    q[0] = qs[4 * r]!;
    q[1] = qs[4 * r + 1]!;
    q[2] = qs[4 * r + 2]!;
    q[3] = qs[4 * r + 3]!;
    signs(q, q4);
    for (let i = 0; i < 4; i++) quaternion[i]![r] = q4[i]!;
    if (angles(q, a3)) gimbalLockRows++;
    for (let i = 0; i < 3; i++) euler[i]![r] = a3[i]!;
    if (r > 0) {
      const dt = x[r]! - x[r - 1]!;
      if (dt > 0) {
        speed[r] = fromRadians(quatAngleBetween(previous, q), options.units) / dt;
      } else {
        speed[r] = NaN;
        speedUndefinedRows++;
      }
    }
  }
  if (n > 1) speed[0] = speed[1]!;
  return { x, xIsTime: series.time !== null, quaternion, euler, speed, speedUndefinedRows, gimbalLockRows, sequence: options.sequence, units: options.units };
}

export function plotData(series: RotationSeries, options: PlotOptions): PlotData {
  return runSteps(plotDataInSteps(series, options));
}
