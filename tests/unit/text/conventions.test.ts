/**
 * Specification of the conventions (src/text/conventions.ts): the defaults are the seed's, angle units convert
 * exactly as stated, and each preset is its tool's convention, checked numerically where the tool is at hand
 * (three.js is a dependency) and otherwise by its documented formula (tests/support).
 */

import fc from 'fast-check';
import { Euler, Quaternion } from 'three';
import { describe, expect, it } from 'vitest';
import {
  CONVENTION_PRESETS,
  DEFAULT_CONVENTIONS,
  fromRadians,
  presetOf,
  toRadians,
  type AngleUnit,
  type Conventions,
} from '../../../src/text/conventions';
import { formById, readText, showText } from '../../../src/text/forms';
import { angle2dcm, elementary, formatShort, largestDifference, quatMatrix, rotationAngle, transpose } from '../../support/conventions';
import { matTimes } from '../../support/rotation';
import { ALL_CONVENTIONS } from './helpers';

const PI = Math.PI;

const preset = (id: string): Conventions => {
  const found = CONVENTION_PRESETS.find((p) => p.id === id);
  if (!found) throw new Error(`no preset ${id}`);
  return found.conventions;
};

describe('DEFAULT_CONVENTIONS', () => {
  it("are the seed's: xyz about the fixed axes, degrees, scalar first, active", () => {
    expect(DEFAULT_CONVENTIONS).toEqual({ eulerSequence: 'xyz', units: 'deg', quatOrder: 'wxyz', matrixMeaning: 'active' });
  });
});

describe('toRadians / fromRadians', () => {
  it.each<[number, AngleUnit, number]>([
    [180, 'deg', PI],
    [90, 'deg', PI / 2],
    [-45, 'deg', -PI / 4],
    [0, 'deg', 0],
    [1, 'rad', 1],
    [-2.5, 'rad', -2.5],
  ])('toRadians(%s, %s) is %s', (a, unit, expected) => {
    expect(toRadians(a, unit)).toBeCloseTo(expected, 15);
  });

  it.each<[number, AngleUnit, number]>([
    [PI, 'deg', 180],
    [PI / 2, 'deg', 90],
    [-PI / 4, 'deg', -45],
    [2, 'rad', 2],
  ])('fromRadians(%s, %s) is %s', (a, unit, expected) => {
    expect(fromRadians(a, unit)).toBeCloseTo(expected, 12);
  });

  it('property: fromRadians(toRadians(a, unit), unit) is a, to rounding (exactly in rad)', () => {
    fc.assert(
      fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: true }), (a) => {
        // Plus 1e-300 for subnormal a, where a·(π/180) underflows.
        expect(Math.abs(fromRadians(toRadians(a, 'deg'), 'deg') - a)).toBeLessThanOrEqual(4 * Number.EPSILON * Math.abs(a) + 1e-300);
        expect(Object.is(fromRadians(toRadians(a, 'rad'), 'rad'), a)).toBe(true);
      }),
    );
  });
});

describe('presets', () => {
  it('have unique ids and labels, and the first is the seed\'s', () => {
    expect(new Set(CONVENTION_PRESETS.map((p) => p.id)).size).toBe(CONVENTION_PRESETS.length);
    expect(new Set(CONVENTION_PRESETS.map((p) => p.label)).size).toBe(CONVENTION_PRESETS.length);
    expect(CONVENTION_PRESETS[0]!.conventions).toEqual(DEFAULT_CONVENTIONS);
  });

  it.each<[string, Conventions]>([
    ['arcball', { eulerSequence: 'xyz', units: 'deg', quatOrder: 'wxyz', matrixMeaning: 'active' }],
    ['threejs', { eulerSequence: 'XYZ', units: 'rad', quatOrder: 'xyzw', matrixMeaning: 'active' }],
    ['ros', { eulerSequence: 'xyz', units: 'rad', quatOrder: 'xyzw', matrixMeaning: 'active' }],
    ['aerospace', { eulerSequence: 'ZYX', units: 'rad', quatOrder: 'wxyz', matrixMeaning: 'passive' }],
    ['unity', { eulerSequence: 'zxy', units: 'deg', quatOrder: 'xyzw', matrixMeaning: 'active' }],
    ['mechanics', { eulerSequence: 'ZXZ', units: 'deg', quatOrder: 'wxyz', matrixMeaning: 'active' }],
  ])('%s is %j', (id, conventions) => {
    expect(preset(id)).toEqual(conventions);
  });

  it('presetOf finds the preset of exactly these conventions, and no other', () => {
    for (const p of CONVENTION_PRESETS) expect(presetOf(p.conventions)?.id).toBe(p.id);
    const named = ALL_CONVENTIONS.filter((c) => presetOf(c) !== undefined);
    expect(named).toHaveLength(CONVENTION_PRESETS.length);
    expect(presetOf({ ...DEFAULT_CONVENTIONS, units: 'rad' })).toBeUndefined();
  });

  it("three.js: the Euler form reads what new Euler(a, b, c) means, and the quaternion form shows three.js's (x, y, z, w)", () => {
    const c = preset('threejs');
    const angle = fc.double({ min: -PI, max: PI, noNaN: true });
    fc.assert(
      fc.property(angle, angle, angle, (a, b, g) => {
        const three = new Quaternion().setFromEuler(new Euler(a, b, g)); // default order 'XYZ', radians
        const { rotation } = formById('euler').read([a, b, g], c, [0, 0, 0]);
        const xyzw = [three.x, three.y, three.z, three.w];
        expect(rotationAngle(rotation, [three.w, three.x, three.y, three.z])).toBeLessThanOrEqual(1e-14);
        const shown = formById('quat').show(rotation, c);
        const sign = Math.sign(shown[3]! * three.w) || 1;
        expect(largestDifference(shown, xyzw.map((v) => sign * v))).toBeLessThanOrEqual(1e-15);
        // And typed back in three.js's order, it is the same rotation.
        expect(rotationAngle(readText(formById('quat'), xyzw.map(String), c).rotation, rotation)).toBeLessThanOrEqual(1e-15);
      }),
    );
  });

  it('ROS (REP 103, tf2 setRPY): fixed-axis roll, pitch, yaw, radians: R = Rz(yaw)·Ry(pitch)·Rx(roll), quaternion x, y, z, w', () => {
    const c = preset('ros');
    const [roll, pitch, yaw] = [0.1, 0.2, 0.3];
    const { rotation } = formById('euler').read([roll, pitch, yaw], c, [0, 0, 0]);
    const byHand = matTimes(elementary(2, yaw), matTimes(elementary(1, pitch), elementary(0, roll)));
    expect(largestDifference(quatMatrix(rotation), byHand)).toBeLessThanOrEqual(1e-15);
    expect(formById('quat').fields(c).map((f) => f.name)).toEqual(['quat.x', 'quat.y', 'quat.z', 'quat.w']);
  });

  it('aerospace (MATLAB angle2dcm): the matrix shown is the DCM, and typed as MATLAB prints it, it reads back', () => {
    const c = preset('aerospace');
    const { rotation } = formById('euler').read([0.7854, 0.1, 0], c, [0, 0, 0]);
    const dcm = angle2dcm(0.7854, 0.1, 0);
    expect(largestDifference(formById('matrix').show(rotation, c), dcm)).toBeLessThanOrEqual(1e-15);
    expect(largestDifference(transpose(quatMatrix(rotation)), dcm)).toBeLessThanOrEqual(1e-15);
    expect(showText(formById('matrix'), rotation, c).map(Number).map(formatShort)).toEqual(dcm.map(formatShort));
  });
});
