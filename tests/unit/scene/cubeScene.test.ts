/**
 * Specification of where the scene shows things (src/scene/cubeScene.ts), worked out by hand: the camera is 6 units
 * from the centre on +z, and ±1.6 units at the cube's depth span the smaller side; a point at depth z is scaled by
 * 6/(6 − z). The unit cube's front face (z = ½) at the identity reaches ½ · 6/5.5 / 1.6 = 0.3409 R from the centre.
 */

import { describe, expect, it } from 'vitest';
import { coversCube, projectToView } from '../../../src/scene/cubeScene';
import { quatAbout } from '../../support/rotation';

// A 400 × 300 view: R = 150 px, centre (200, 150).
const W = 400;
const H = 300;

describe('projectToView', () => {
  it.each<[string, [number, number, number], [number, number]]>([
    ['the centre', [0, 0, 0], [200, 150]],
    ['1.6 units right, at the cube’s depth: the edge of the smaller side', [1.6, 0, 0], [350, 150]],
    ['1.6 units up: y up on the screen is rows up', [0, 1.6, 0], [200, 0]],
    ['half a unit right, half a unit nearer: scaled by 6/5.5', [0.5, 0, 0.5], [200 + (0.5 * 6) / 5.5 / 1.6 * 150, 150]],
  ])('%s', (_name, point, expected) => {
    const [x, y] = projectToView(point, W, H);
    expect(x).toBeCloseTo(expected[0], 10);
    expect(y).toBeCloseTo(expected[1], 10);
  });
});

describe('coversCube', () => {
  const at = (r: number): [number, number] => [200 + r * 150, 150];
  it.each<[string, readonly [number, number, number, number], number, boolean]>([
    ['the identity, at the centre', [1, 0, 0, 0], 0, true],
    ['the identity, just inside the front face’s edge (0.3409 R)', [1, 0, 0, 0], 0.33, true],
    ['the identity, just outside it', [1, 0, 0, 0], 0.35, false],
    // 45° about y: the vertical edge at x = √½ = 0.7071, z = 0 bounds the silhouette: 0.7071/1.6 = 0.4419 R.
    ['45° about y, just inside the edge at 0.4419 R', quatAbout([0, 1, 0], 45), 0.43, true],
    ['45° about y, just outside it', quatAbout([0, 1, 0], 45), 0.45, false],
    ['far out, at any rotation', quatAbout([0.6, 0, 0.8], 70), 0.8, false],
  ])('%s', (_name, q, r, covered) => {
    expect(coversCube(q, ...at(r), W, H)).toBe(covered);
  });
});
