import { describe, expect, it } from 'vitest';
import { decimate, lowerBound, upperBound } from '../../../../src/ui/data/decimate';

const f64 = (values: readonly number[]) => Float64Array.from(values);

describe('lowerBound', () => {
  it.each([
    [0, 0], [0.5, 1], [1, 1], [2, 2], [2.5, 4], [3, 4], [9, 5],
  ])('in [0, 1, 2, 2, 3] the first x ≥ %d is at %d', (value, index) => {
    expect(lowerBound(f64([0, 1, 2, 2, 3]), value)).toBe(index);
  });
});

describe('upperBound', () => {
  it.each([
    [0, 1], [1, 2], [2, 4], [3, 5], [-1, 0],
  ])('in [0, 1, 2, 2, 3] the first x > %d is at %d', (value, index) => {
    expect(upperBound(f64([0, 1, 2, 2, 3]), value)).toBe(index);
  });
});

describe('decimate (M4)', () => {
  it('keeps every row when there are at most 4 per column, plus one row either side of the range', () => {
    const x = f64([0, 1, 2, 3, 4, 5, 6]);
    const y = f64([0, 10, 20, 30, 40, 50, 60]);
    const d = decimate(x, [y], 2, 4, 10);
    expect([...d.x]).toEqual([1, 2, 3, 4, 5]);
    expect([...d.curves[0]!]).toEqual([10, 20, 30, 40, 50]);
  });

  it('per column: the first, the last, and each curve’s min and max, in row order', () => {
    // 2 columns over x 0 … 20: rows 0–9 in column 0, rows 10–19 in column 1 (x = row), row 20 past the end.
    const x = f64(Array.from({ length: 21 }, (_, i) => i));
    const a = f64(Array.from({ length: 21 }, (_, i) => (i === 3 ? 100 : i === 6 ? -100 : 0)));
    const b = f64(Array.from({ length: 21 }, (_, i) => (i === 12 ? 7 : i === 17 ? -7 : 0)));
    const d = decimate(x, [a, b], 0, 20, 2);
    // Column 0: first 0, last 9, a's max 3 and min 6, b flat (its first row 0 is min and max).
    // Column 1: first 10, last 19, b's max 12 and min 17; a flat (10). Row 20 is a column of its own (clamped to 1).
    expect([...d.x]).toEqual([0, 3, 6, 9, 10, 12, 17, 20]);
    expect([...d.curves[0]!]).toEqual([0, 100, -100, 0, 0, 0, 0, 0]);
    expect([...d.curves[1]!]).toEqual([0, 0, 0, 0, 0, 7, -7, 0]);
  });

  it('never takes NaN as a min or max', () => {
    const x = f64(Array.from({ length: 40 }, (_, i) => i));
    const y = f64(Array.from({ length: 40 }, (_, i) => (i % 2 ? NaN : i === 4 ? 5 : 0)));
    const d = decimate(x, [y], 0, 39, 1);
    expect([...d.x]).toContain(4);
    expect(d.x.length).toBeLessThanOrEqual(4 + 1);
  });

  it('a million rows at 600 columns: at most 4 rows a column per curve, and the extremes kept', () => {
    const n = 1_000_000;
    const x = f64(Array.from({ length: n }, (_, i) => i / 100));
    const y = f64(Array.from({ length: n }, (_, i) => Math.sin(i / 1000) + (i === 123_456 ? 3 : 0)));
    const d = decimate(x, [y], 0, x[n - 1]!, 600);
    expect(d.x.length).toBeLessThanOrEqual(600 * 4 + 2);
    const extremes = (a: Float64Array): [number, number] => {
      let lo = Infinity;
      let hi = -Infinity;
      for (const v of a) [lo, hi] = [Math.min(lo, v), Math.max(hi, v)];
      return [lo, hi];
    };
    expect(extremes(d.curves[0]!)).toEqual(extremes(y));
    expect(extremes(d.curves[0]!)[1]).toBe(y[123_456]);
  });
});
