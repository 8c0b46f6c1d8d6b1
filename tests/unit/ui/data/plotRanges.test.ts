import { describe, expect, it } from 'vitest';
import { magnitudeRange, paddedRange } from '../../../../src/ui/data/plotRanges';

const f64 = (values: readonly number[]) => Float64Array.from(values);

describe('paddedRange: the curves, 5 % wider on each side', () => {
  it.each<[string, number[][], [number, number]]>([
    ['0 … 10', [[0, 10]], [-0.5, 10.5]],
    ['over two curves', [[-2, 1], [3]], [-2.25, 3.25]],
    ['NaN left out', [[NaN, 0, 10, NaN]], [-0.5, 10.5]],
    ['no values', [[], [NaN]], [-1, 1]],
  ])('%s', (_, curves, expected) => {
    const [lo, hi] = paddedRange(curves.map(f64));
    expect(lo).toBeCloseTo(expected[0], 12);
    expect(hi).toBeCloseTo(expected[1], 12);
  });

  it('a constant series with rounding noise gets a range a million times wider than the noise, around it', () => {
    const [lo, hi] = paddedRange([f64([30, 30 + 3.6e-15, 30 - 3.6e-15])]);
    expect(hi - lo).toBeGreaterThanOrEqual(30e-6);
    expect(lo).toBeLessThan(30);
    expect(hi).toBeGreaterThan(30);
  });

  it('an exactly constant 0 still gets a range', () => {
    const [lo, hi] = paddedRange([f64([0, 0, 0])]);
    expect(lo).toBeLessThan(0);
    expect(hi).toBeGreaterThan(0);
  });
});

describe('magnitudeRange: from 0, 5 % above the largest value', () => {
  it.each<[string, number[], [number, number]]>([
    ['a constant speed of 34.377 °/s, with noise', [34.377, 34.377 + 1e-12, 34.377 - 1e-12], [0, (34.377 + 1e-12) * 1.05]],
    ['0 … 20', [0, 20, 5], [0, 21]],
    ['all 0', [0, 0], [0, 1]],
    ['none', [], [0, 1]],
    ['NaN left out', [NaN, 10], [0, 10.5]],
  ])('%s', (_, curve, expected) => {
    const [lo, hi] = magnitudeRange(f64(curve));
    expect(lo).toBe(expected[0]);
    expect(hi).toBeCloseTo(expected[1], 12);
  });
});
