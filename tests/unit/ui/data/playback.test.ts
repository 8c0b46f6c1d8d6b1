import { describe, expect, it } from 'vitest';
import { nearestIndex, positionAtTime, rowAtTime } from '../../../../src/ui/data/playback';
import { parseRow } from '../../../../src/ui/data/rowLink';

const time = Float64Array.from([0, 0.5, 1, 1, 2]);

describe('rowAtTime: the last row whose time is ≤ t', () => {
  it.each([
    [-1, 0], [0, 0], [0.49, 0], [0.5, 1], [0.99, 1], [1, 3], [1.5, 3], [2, 4], [9, 4],
  ])('t = %d → row %d (rows at 0, 0.5, 1, 1, 2)', (t, row) => {
    expect(rowAtTime(time, t)).toBe(row);
  });
});

describe('nearestIndex', () => {
  it.each([
    [0.2, 0], [0.25, 0], [0.3, 1], [0.8, 2], [1.6, 4], [-5, 0], [5, 4],
  ])('x = %d → row %d', (x, row) => {
    expect(nearestIndex(time, x)).toBe(row);
  });
});

describe('positionAtTime: the row, and the slerp towards the next row', () => {
  // Row 0 the identity, row 1 90° about z (cos 45°, 0, 0, sin 45°), at t 0 and 1.
  const s = Math.SQRT1_2;
  const series = { rowCount: 2, time: Float64Array.from([0, 1]), quaternions: Float64Array.from([1, 0, 0, 0, s, 0, 0, s]) };
  it('halfway: 45° about z, (cos 22.5°, 0, 0, sin 22.5°), row 0', () => {
    const { row, rotation } = positionAtTime(series, 0.5);
    expect(row).toBe(0);
    const expected = [Math.cos(Math.PI / 8), 0, 0, Math.sin(Math.PI / 8)];
    rotation.forEach((v, i) => expect(Math.abs(v - expected[i]!)).toBeLessThan(1e-15));
  });
  it('at or past the last row: that row exactly', () => {
    expect(positionAtTime(series, 1)).toEqual({ row: 1, rotation: [s, 0, 0, s] });
    expect(positionAtTime(series, 7)).toEqual({ row: 1, rotation: [s, 0, 0, s] });
  });
  it('two rows at the same time: no slerp between them', () => {
    const same = { rowCount: 2, time: Float64Array.from([1, 1]), quaternions: series.quaternions };
    expect(positionAtTime(same, 1).row).toBe(1);
  });
});

describe('parseRow (&row=)', () => {
  it.each([['0', 0], ['12', 12], [' 7 ', 7]])('"%s" → %d', (text, row) => expect(parseRow(text, 'row=')).toBe(row));
  it.each(['-1', '1.5', 'x', '', '1e3'])('"%s" is refused, saying what a row number is', (text) => {
    expect(() => parseRow(text, 'The link’s row=')).toThrow(/not a row number: use a whole number, 0 for the first row/);
  });
});
