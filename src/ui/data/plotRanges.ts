/**
 * The y ranges of the plots: fixed for a whole series, so they stay put while panning and zooming. Pure, no DOM.
 */

/**
 * From the smallest to the largest value of the curves (NaN left out), 5 % wider, and never narrower than 1e-6 of
 * their magnitude, so that rounding noise in a constant series draws a flat line, not a jagged one filling the plot.
 * [−1, 1] when there is no value.
 */
export function paddedRange(curves: readonly Float64Array[]): [number, number] {
  let min = Infinity;
  let max = -Infinity;
  for (const curve of curves) {
    for (let i = 0; i < curve.length; i++) {
      const v = curve[i]!;
      if (v < min) min = v;
      if (v > max) max = v;
    }
  }
  if (!(min <= max)) return [-1, 1];
  const span = Math.max((max - min) * 1.1, 1e-6 * Math.max(1, Math.abs(min), Math.abs(max)));
  const middle = min / 2 + max / 2;
  return [middle - span / 2, middle + span / 2];
}

/** A magnitude's range (an angular speed, ≥ 0): from 0 to 5 % above its largest value; [0, 1] when it is all 0. */
export function magnitudeRange(curve: Float64Array): [number, number] {
  let max = 0;
  for (let i = 0; i < curve.length; i++) if (curve[i]! > max) max = curve[i]!;
  return [0, max > 0 ? max * 1.05 : 1];
}
