/**
 * What a line plot needs to draw of a long series at a given width: per pixel column, the first and the last point
 * and each curve's smallest and largest (M4 aggregation, Jugel et al. 2014, "M4: a visualization-oriented time
 * series data aggregation"): the lines drawn through these points alone cover exactly the pixels the whole series
 * would, so a million rows draw as a few thousand points. The curves share one x, so the points kept are the union
 * of every curve's, in row order; each kept point is a real row.
 */

/** The first index with x[i] ≥ value (x non-decreasing); x.length if none. */
export function lowerBound(x: Float64Array, value: number): number {
  let lo = 0;
  let hi = x.length;
  while (lo < hi) {
    const mid = (lo + hi) >>> 1;
    if (x[mid]! < value) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

/** The first index with x[i] > value (x non-decreasing); x.length if none. */
export function upperBound(x: Float64Array, value: number): number {
  let lo = 0;
  let hi = x.length;
  while (lo < hi) {
    const mid = (lo + hi) >>> 1;
    if (x[mid]! <= value) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

export interface Decimated {
  readonly x: Float64Array;
  readonly curves: Float64Array[];
}

/**
 * The rows to draw of `curves` over `x` (non-decreasing) between xMin and xMax at `columns` pixel columns: every
 * row there when they are few, else M4's per column, plus one row either side of the range so the lines reach its
 * edges. NaN values are never a column's min or max.
 */
export function decimate(x: Float64Array, curves: readonly Float64Array[], xMin: number, xMax: number, columns: number): Decimated {
  const n = x.length;
  const from = Math.max(0, lowerBound(x, xMin) - 1);
  const to = Math.min(n, upperBound(x, xMax) + 1); // exclusive: the first row past xMax is drawn too
  const count = to - from;
  const width = Math.max(1, Math.floor(columns));
  if (count <= 4 * width) return { x: x.subarray(from, to), curves: curves.map((c) => c.subarray(from, to)) };

  const keep = new Uint8Array(count);
  const span = xMax - xMin;
  const columnOf = (v: number): number => (span > 0 ? Math.min(width - 1, Math.max(0, Math.floor(((v - xMin) / span) * width))) : 0);
  let start = 0;
  while (start < count) {
    const column = columnOf(x[from + start]!);
    let end = start + 1;
    while (end < count && columnOf(x[from + end]!) === column) end++;
    keep[start] = 1;
    keep[end - 1] = 1;
    for (const curve of curves) {
      let minAt = -1;
      let maxAt = -1;
      let min = Infinity;
      let max = -Infinity;
      for (let i = start; i < end; i++) {
        const v = curve[from + i]!;
        if (v < min) {
          min = v;
          minAt = i;
        }
        if (v > max) {
          max = v;
          maxAt = i;
        }
      }
      if (minAt >= 0) keep[minAt] = 1;
      if (maxAt >= 0) keep[maxAt] = 1;
    }
    start = end;
  }
  let kept = 0;
  for (let i = 0; i < count; i++) kept += keep[i]!;
  const outX = new Float64Array(kept);
  const outCurves = curves.map(() => new Float64Array(kept));
  let k = 0;
  for (let i = 0; i < count; i++) {
    if (!keep[i]) continue;
    outX[k] = x[from + i]!;
    for (let c = 0; c < curves.length; c++) outCurves[c]![k] = curves[c]![from + i]!;
    k++;
  }
  return { x: outX, curves: outCurves };
}
