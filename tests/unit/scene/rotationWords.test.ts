import { describe, expect, it } from 'vitest';
import { rotationInWords } from '../../../src/scene/rotationWords';

const c = (deg: number) => Math.cos((deg * Math.PI) / 360);
const s = (deg: number) => Math.sin((deg * Math.PI) / 360);

describe('rotationInWords', () => {
  it.each([
    ['the identity', [1, 0, 0, 0], 'not turned (the identity)'],
    ['45° about z', [c(45), 0, 0, s(45)], 'turned 45° about the axis (0, 0, 1)'],
    ['−90° about y, shown as 90° about −y', [c(-90), 0, s(-90), 0], 'turned 90° about the axis (0, \u22121, 0)'],
    ['a half turn about x', [0, 1, 0, 0], 'turned 180° about the axis (1, 0, 0)'],
    // (1, 1, 1)/√3 = 0.577…: two decimals.
    ['120° about (1, 1, 1)', [0.5, 0.5, 0.5, 0.5], 'turned 120° about the axis (0.58, 0.58, 0.58)'],
    ['0.04° rounds to 0', [c(0.04), s(0.04), 0, 0], 'not turned (the identity)'],
    ['0.06° shows as 0.1°', [c(0.06), s(0.06), 0, 0], 'turned 0.1° about the axis (1, 0, 0)'],
    ['−q is the same rotation', [-c(45), 0, 0, -s(45)], 'turned 45° about the axis (0, 0, 1)'],
  ] as const)('%s', (_name, q, words) => {
    expect(rotationInWords(q)).toBe(words);
  });
});
