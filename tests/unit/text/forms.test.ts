/**
 * Specification of the five rotation forms (src/ui/representations.ts): their public field names, their stated
 * conventions, hand-checked show/read values, errors, and the round trip read(show(q, unit), unit) ≡ q.
 * Test quaternions are built here from half angles (not with src/math), so a convention error there shows up here.
 */

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { Quat } from '../../../src/math/types';
import {
  MATRIX_FIELD_NAMES,
  REPRESENTATIONS,
  fromRadians,
  toRadians,
  type AngleUnit,
  type Representation,
} from '../../../src/text/forms';
import { rotationDistance } from '../../support/rotation';

type Id = Representation['id'];

const IDS: readonly Id[] = ['euler', 'axisAngle', 'quat', 'rotvec', 'matrix'];
const UNITS: readonly AngleUnit[] = ['deg', 'rad'];
const H = Math.SQRT1_2;
const PI = Math.PI;

function rep(id: Id): Representation {
  const found = REPRESENTATIONS.find((r) => r.id === id);
  if (!found) throw new Error(`no representation ${id}`);
  return found;
}

/** Rotation by `angle` radians about a coordinate axis, from half angles. */
function about(axis: 'x' | 'y' | 'z', angle: number): Quat {
  const c = Math.cos(angle / 2);
  const s = Math.sin(angle / 2);
  return axis === 'x' ? [c, s, 0, 0] : axis === 'y' ? [c, 0, s, 0] : [c, 0, 0, s];
}

/** Hamilton product a ⊗ b (b first, then a). */
function mul(a: Quat, b: Quat): Quat {
  const [aw, ax, ay, az] = a;
  const [bw, bx, by, bz] = b;
  return [
    aw * bw - ax * bx - ay * by - az * bz,
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
  ];
}

/** R = Rz(psi) · Ry(theta) · Rx(phi) as a quaternion. */
const fromEuler = (phi: number, theta: number, psi: number): Quat =>
  mul(about('z', psi), mul(about('y', theta), about('x', phi)));

function normalize(q: readonly number[]): Quat {
  const n = Math.hypot(...q);
  return [q[0]! / n, q[1]! / n, q[2]! / n, q[3]! / n];
}


function expectClose(actual: readonly number[], expected: readonly number[], tolerance: number): void {
  expect(actual).toHaveLength(expected.length);
  const worst = Math.max(0, ...actual.map((v, i) => Math.abs(v - expected[i]!)));
  expect(worst, `${JSON.stringify(actual)} vs ${JSON.stringify(expected)}`).toBeLessThanOrEqual(tolerance);
}

const QZ90 = about('z', PI / 2);
const QX90 = about('x', PI / 2);
const QY45 = about('y', PI / 4);

/** Rotations where conversions have special cases: identity, half turns, gimbal lock, tiny angles, w < 0. */
const SPECIAL: readonly [string, Quat][] = [
  ['identity', [1, 0, 0, 0]],
  ['half turn about x', [0, 1, 0, 0]],
  ['half turn about y', [0, 0, 1, 0]],
  ['half turn about z', [0, 0, 0, 1]],
  ['half turn about (1, 1, 0)', [0, H, H, 0]],
  ['half turn about (0.6, 0, −0.8)', [0, 0.6, 0, -0.8]],
  ['90° about z', QZ90],
  ['90° about x', QX90],
  ['gimbal lock θ = +90°', about('y', PI / 2)],
  ['gimbal lock θ = −90°', about('y', -PI / 2)],
  ['gimbal lock with φ = 20°, ψ = 30°', fromEuler((20 * PI) / 180, PI / 2, (30 * PI) / 180)],
  ['near gimbal lock θ = −90° + 1e-9 rad', fromEuler(1, -PI / 2 + 1e-9, -2)],
  ['tiny angle 2e-10 rad', normalize([1, 1e-10, 0, 0])],
  ['near half turn', normalize([1e-10, 0, 1, 0])],
  ['w < 0', [-H, 0, 0, H]],
  ['all components equal and negative', [-0.5, -0.5, -0.5, -0.5]],
];

// Subnormal components are flushed to 0 here: they hit a known underflow bug (tested on its own below), and
// would make the range properties fail only on the runs that happen to draw one.
const component = fc.double({ min: -1, max: 1, noNaN: true }).map((v) => (Math.abs(v) < 1e-300 ? 0 : v));
const randomRotation: fc.Arbitrary<Quat> = fc
  .tuple(component, component, component, component)
  .filter((q) => Math.hypot(...q) >= 0.1)
  .map(normalize);
const angle = fc.double({ min: -PI, max: PI, noNaN: true });
/** θ within 1e-6 rad of ±90° (sometimes exactly), φ and ψ anywhere. */
const nearGimbalLock: fc.Arbitrary<Quat> = fc
  .tuple(angle, fc.constantFrom(PI / 2, -PI / 2), fc.oneof(fc.constant(0), fc.double({ min: -1e-6, max: 1e-6, noNaN: true })), angle)
  .map(([phi, lock, d, psi]) => fromEuler(phi, lock + d, psi));
const anyRotation = fc.oneof(
  { arbitrary: randomRotation, weight: 6 },
  { arbitrary: nearGimbalLock, weight: 2 },
  { arbitrary: fc.constantFrom(...SPECIAL.map(([, q]) => q)), weight: 1 },
);

describe('REPRESENTATIONS', () => {
  it('lists the five forms in order: euler, axisAngle, quat, rotvec, matrix', () => {
    expect(REPRESENTATIONS.map((r) => r.id)).toEqual(IDS);
  });

  it.each<[Id, string[]]>([
    ['euler', ['euler.phi', 'euler.theta', 'euler.psi']],
    ['axisAngle', ['axisAngle.x', 'axisAngle.y', 'axisAngle.z', 'axisAngle.angle']],
    ['quat', ['quat.w', 'quat.x', 'quat.y', 'quat.z']],
    ['rotvec', ['rotvec.x', 'rotvec.y', 'rotvec.z']],
    [
      'matrix',
      ['matrix.r11', 'matrix.r12', 'matrix.r13', 'matrix.r21', 'matrix.r22', 'matrix.r23', 'matrix.r31', 'matrix.r32', 'matrix.r33'],
    ],
  ])('%s has exactly the field names %j', (id, names) => {
    expect(rep(id).fields.map((f) => f.name)).toEqual(names);
  });

  it('MATRIX_FIELD_NAMES are the matrix field names, row-major', () => {
    expect(MATRIX_FIELD_NAMES).toEqual(rep('matrix').fields.map((f) => f.name));
    expect(MATRIX_FIELD_NAMES).toEqual(['matrix.r11', 'matrix.r12', 'matrix.r13', 'matrix.r21', 'matrix.r22', 'matrix.r23', 'matrix.r31', 'matrix.r32', 'matrix.r33']);
  });

  it.each<[Id, boolean[]]>([
    ['euler', [true, true, true]],
    ['axisAngle', [false, false, false, true]],
    ['quat', [false, false, false, false]],
    ['rotvec', [false, false, false]], // always radians, by its convention
    ['matrix', Array<boolean>(9).fill(false)],
  ])('%s marks exactly the angle fields as angles: %j', (id, angles) => {
    expect(rep(id).fields.map((f) => f.isAngle === true)).toEqual(angles);
  });

  it('field names are unique across all forms, and every label is non-empty', () => {
    const names = REPRESENTATIONS.flatMap((r) => r.fields.map((f) => f.name));
    expect(new Set(names).size).toBe(names.length);
    for (const r of REPRESENTATIONS) for (const f of r.fields) expect(f.label.trim()).not.toBe('');
  });

  it.each(IDS)('%s has a non-empty title and convention', (id) => {
    expect(rep(id).title.trim()).not.toBe('');
    expect(rep(id).convention.trim()).not.toBe('');
  });

  it('the Euler convention states R = Rz(ψ) · Ry(θ) · Rx(φ)', () => {
    expect(rep('euler').convention).toContain('Rz(ψ) · Ry(θ) · Rx(φ)');
  });

  it.each(IDS.flatMap((id) => UNITS.map((unit) => [id, unit] as const)))(
    '%s show (%s) gives one value per field',
    (id, unit) => {
      expect(rep(id).show(about('x', 1), unit)).toHaveLength(rep(id).fields.length);
    },
  );
});

describe('show: hand-checked values', () => {
  it.each<[Id, string, AngleUnit, number[], Quat]>([
    ['euler', '90° about z', 'deg', [0, 0, 90], QZ90],
    ['euler', '90° about z', 'rad', [0, 0, PI / 2], QZ90],
    ['euler', '90° about x', 'deg', [90, 0, 0], QX90],
    ['euler', '45° about y', 'deg', [0, 45, 0], QY45],
    ['euler', 'identity', 'deg', [0, 0, 0], [1, 0, 0, 0]],
    ['euler', 'φ = 10°, θ = 20°, ψ = 30°', 'deg', [10, 20, 30], fromEuler(PI / 18, PI / 9, PI / 6)],
    ['euler', 'gimbal lock θ = 90° (φ set to 0)', 'deg', [0, 90, 0], about('y', PI / 2)],
    ['axisAngle', 'identity', 'deg', [1, 0, 0, 0], [1, 0, 0, 0]],
    ['axisAngle', 'identity', 'rad', [1, 0, 0, 0], [1, 0, 0, 0]],
    ['axisAngle', '90° about z', 'deg', [0, 0, 1, 90], QZ90],
    ['axisAngle', '90° about z', 'rad', [0, 0, 1, PI / 2], QZ90],
    ['axisAngle', '−90° about z shown as +90° about −z', 'deg', [0, 0, -1, 90], about('z', -PI / 2)],
    ['axisAngle', 'half turn about x', 'deg', [1, 0, 0, 180], [0, 1, 0, 0]],
    ['quat', '90° about z', 'deg', [H, 0, 0, H], QZ90],
    ['quat', 'identity', 'rad', [1, 0, 0, 0], [1, 0, 0, 0]],
    ['rotvec', '90° about z (radians in either unit)', 'deg', [0, 0, PI / 2], QZ90],
    ['rotvec', '90° about z', 'rad', [0, 0, PI / 2], QZ90],
    ['rotvec', 'identity', 'deg', [0, 0, 0], [1, 0, 0, 0]],
    ['rotvec', 'half turn about y', 'rad', [0, PI, 0], [0, 0, 1, 0]],
    ['matrix', 'identity', 'deg', [1, 0, 0, 0, 1, 0, 0, 0, 1], [1, 0, 0, 0]],
    // Row-major, acting on column vectors: column 1 is the image of x, here y.
    ['matrix', '90° about z', 'deg', [0, -1, 0, 1, 0, 0, 0, 0, 1], QZ90],
    ['matrix', '90° about x', 'rad', [1, 0, 0, 0, 0, -1, 0, 1, 0], QX90],
    ['matrix', 'half turn about y', 'rad', [-1, 0, 0, 0, 1, 0, 0, 0, -1], [0, 0, 1, 0]],
  ])('%s show of %s in %s is %j', (id, _, unit, expected, q) => {
    expectClose(rep(id).show(q, unit), expected, 1e-12);
  });
});

describe('read: hand-checked values', () => {
  it.each<[Id, string, AngleUnit, Quat, number[]]>([
    ['euler', '[0, 0, 90]°', 'deg', QZ90, [0, 0, 90]],
    ['euler', '[0, 0, π/2] rad', 'rad', QZ90, [0, 0, PI / 2]],
    ['euler', '[90, 0, 0]°', 'deg', QX90, [90, 0, 0]],
    ['euler', '[0, 45, 0]°', 'deg', QY45, [0, 45, 0]],
    ['euler', '[10, 20, 30]°', 'deg', fromEuler(PI / 18, PI / 9, PI / 6), [10, 20, 30]],
    ['euler', '[0, 0, 0]', 'deg', [1, 0, 0, 0], [0, 0, 0]],
    ['euler', '[360, 0, 0]° (a full turn)', 'deg', [1, 0, 0, 0], [360, 0, 0]],
    ['axisAngle', '(0, 0, 1), 90°', 'deg', QZ90, [0, 0, 1, 90]],
    ['axisAngle', '(0, 0, 5), 90° (axis normalized)', 'deg', QZ90, [0, 0, 5, 90]],
    ['axisAngle', '(0, 0, 1), π/2 rad', 'rad', QZ90, [0, 0, 1, PI / 2]],
    ['axisAngle', '(0, 0, −1), −90°', 'deg', QZ90, [0, 0, -1, -90]],
    ['axisAngle', 'zero axis with angle 0', 'deg', [1, 0, 0, 0], [0, 0, 0, 0]],
    ['quat', '[2, 0, 0, 0]', 'deg', [1, 0, 0, 0], [2, 0, 0, 0]],
    ['quat', '[1, 1, 1, 1]', 'rad', [0.5, 0.5, 0.5, 0.5], [1, 1, 1, 1]],
    ['quat', '[0, 0, 0, 3]', 'deg', [0, 0, 0, 1], [0, 0, 0, 3]],
    ['rotvec', '(0, 0, π/2)', 'deg', QZ90, [0, 0, PI / 2]],
    ['rotvec', '(0, 0, π/2)', 'rad', QZ90, [0, 0, PI / 2]],
    ['rotvec', 'zero', 'rad', [1, 0, 0, 0], [0, 0, 0]],
    ['rotvec', '(0, 0, 2π) (a full turn)', 'rad', [1, 0, 0, 0], [0, 0, 2 * PI]],
    ['matrix', 'Rz(90°)', 'deg', QZ90, [0, -1, 0, 1, 0, 0, 0, 0, 1]],
    ['matrix', 'identity', 'rad', [1, 0, 0, 0], [1, 0, 0, 0, 1, 0, 0, 0, 1]],
    // Shepperd: w = √(1 + trace)/2 = 1, z = (r21 − r12)/(4w) = −2.5e-9.
    ['matrix', 'within the orthonormality tolerance', 'rad', [1, 0, 0, -2.5e-9], [1, 1e-8, 0, 0, 1, 0, 0, 0, 1]],
  ])('%s read of %s in %s is %j', (id, _, unit, expected, values) => {
    expect(rotationDistance(rep(id).read(values, unit), expected)).toBeLessThanOrEqual(1e-12);
  });

  it('quat read of [2, 0, 0, 0] is exactly [1, 0, 0, 0] (normalized)', () => {
    expect(rep('quat').read([2, 0, 0, 0], 'deg')).toEqual([1, 0, 0, 0]);
  });
});

describe('read: errors', () => {
  it('quat read of [0, 0, 0, 0] throws a RangeError about the zero quaternion', () => {
    expect(() => rep('quat').read([0, 0, 0, 0], 'deg')).toThrow(RangeError);
    expect(() => rep('quat').read([0, 0, 0, 0], 'deg')).toThrow(/zero/);
  });

  it.each(UNITS)('axisAngle read of a zero axis with angle 90 throws a RangeError about the axis (%s)', (unit) => {
    expect(() => rep('axisAngle').read([0, 0, 0, 90], unit)).toThrow(RangeError);
    expect(() => rep('axisAngle').read([0, 0, 0, 90], unit)).toThrow(/axis/i);
  });

  it.each<[string, number[]]>([
    ['2·I (columns too long)', [2, 0, 0, 0, 2, 0, 0, 0, 2]],
    ['a shear', [1, 1, 0, 0, 1, 0, 0, 0, 1]],
    ['a reflection (determinant −1)', [1, 0, 0, 0, 1, 0, 0, 0, -1]],
    ['minus the identity (determinant −1)', [-1, 0, 0, 0, -1, 0, 0, 0, -1]],
    ['the zero matrix', [0, 0, 0, 0, 0, 0, 0, 0, 0]],
    ['the identity off by 1e-3', [1, 1e-3, 0, 0, 1, 0, 0, 0, 1]],
  ])('matrix read of %s throws RangeError /not a rotation/', (_, values) => {
    expect(() => rep('matrix').read(values, 'deg')).toThrow(RangeError);
    expect(() => rep('matrix').read(values, 'deg')).toThrow(/not a rotation/);
  });

  const VALID: Record<Id, number[]> = {
    euler: [0, 0, 0],
    axisAngle: [1, 0, 0, 0],
    quat: [1, 0, 0, 0],
    rotvec: [0, 0, 0],
    matrix: [1, 0, 0, 0, 1, 0, 0, 0, 1],
  };
  it.each(
    IDS.flatMap((id) =>
      [NaN, Infinity, -Infinity].flatMap((bad) =>
        [0, VALID[id].length - 1].map((index) => [id, bad, index] as const),
      ),
    ),
  )('%s read throws RangeError when a field is %s (field %i)', (id, bad, index) => {
    const values = VALID[id].slice();
    values[index] = bad;
    expect(() => rep(id).read(values, 'deg')).toThrow(RangeError);
  });
});

describe('round trip read(show(q, unit), unit) is the same rotation as q', () => {
  it.each(IDS.flatMap((id) => UNITS.flatMap((unit) => SPECIAL.map(([name, q]) => [id, unit, name, q] as const))))(
    '%s in %s: %s',
    (id, unit, _, q) => {
      const r = rep(id);
      expect(rotationDistance(r.read(r.show(q, unit), unit), q)).toBeLessThanOrEqual(1e-12);
    },
  );

  it.each(IDS.flatMap((id) => UNITS.map((unit) => [id, unit] as const)))('%s in %s, random rotations', (id, unit) => {
    const r = rep(id);
    fc.assert(
      fc.property(anyRotation, fc.boolean(), (q, negate) => {
        const input: Quat = negate ? [-q[0], -q[1], -q[2], -q[3]] : q;
        expect(rotationDistance(r.read(r.show(input, unit), unit), q)).toBeLessThanOrEqual(1e-12);
      }),
      { numRuns: 1000 },
    );
  });
});

describe('show: stated ranges', () => {
  it('euler (deg): θ ∈ [−90°, 90°], φ and ψ ∈ (−180°, 180°]', () => {
    fc.assert(
      fc.property(anyRotation, (q) => {
        const [phi, theta, psi] = rep('euler').show(q, 'deg') as [number, number, number];
        expect(Math.abs(theta)).toBeLessThanOrEqual(90);
        for (const a of [phi, psi]) {
          expect(a).toBeGreaterThan(-180);
          expect(a).toBeLessThanOrEqual(180);
        }
      }),
      { numRuns: 1000 },
    );
  });

  it('axisAngle (deg): unit axis, angle ∈ [0°, 180°]', () => {
    fc.assert(
      fc.property(anyRotation, (q) => {
        const [x, y, z, a] = rep('axisAngle').show(q, 'deg') as [number, number, number, number];
        expect(Math.abs(Math.hypot(x, y, z) - 1)).toBeLessThanOrEqual(1e-15);
        expect(a).toBeGreaterThanOrEqual(0);
        expect(a).toBeLessThanOrEqual(180);
      }),
      { numRuns: 1000 },
    );
  });

  it.each<[string, Quat]>([
    ['two equal subnormal components', [-1, 5e-323, 5e-323, 0]],
    ['the smallest subnormal twice', [1, 5e-324, 0, 5e-324]],
    ['subnormals of different size', [1, 1e-320, 3e-321, 0]],
  ])('axisAngle: the axis is unit even for a rotation by a subnormal angle (%s)', (_, q) => {
    const [x, y, z, a] = rep('axisAngle').show(q, 'rad') as [number, number, number, number];
    expect(Math.abs(Math.hypot(x, y, z) - 1)).toBeLessThanOrEqual(1e-15);
    expect(a).toBeGreaterThanOrEqual(0);
  });

  it('rotvec: length ∈ [0, π] in either unit', () => {
    fc.assert(
      fc.property(anyRotation, fc.constantFrom(...UNITS), (q, unit) => {
        const length = Math.hypot(...rep('rotvec').show(q, unit));
        expect(length).toBeLessThanOrEqual(PI * (1 + 4 * Number.EPSILON));
      }),
      { numRuns: 1000 },
    );
  });

  it('quat: a unit quaternion with w ≥ 0 is shown as itself', () => {
    fc.assert(
      fc.property(randomRotation, (q) => {
        const canonical: Quat = q[0] < 0 ? [-q[0], -q[1], -q[2], -q[3]] : q;
        expect(rep('quat').show(canonical, 'deg')).toEqual([...canonical]);
      }),
    );
  });

  it('matrix: orthonormal with determinant 1', () => {
    fc.assert(
      fc.property(anyRotation, (q) => {
        const [a, b, c, d, e, f, g, h, i] = rep('matrix').show(q, 'rad') as [number, number, number, number, number, number, number, number, number];
        const cols = [[a, d, g], [b, e, h], [c, f, i]] as const;
        for (let j = 0; j < 3; j++) {
          for (let k = 0; k < 3; k++) {
            const dot = cols[j]![0] * cols[k]![0] + cols[j]![1] * cols[k]![1] + cols[j]![2] * cols[k]![2];
            expect(Math.abs(dot - (j === k ? 1 : 0))).toBeLessThanOrEqual(1e-14);
          }
        }
        const det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
        expect(Math.abs(det - 1)).toBeLessThanOrEqual(1e-14);
      }),
    );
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
        expect(toRadians(fromRadians(a, 'deg'), 'deg') - a).toBeCloseTo(0, 8);
        expect(Object.is(fromRadians(toRadians(a, 'rad'), 'rad'), a)).toBe(true);
      }),
    );
  });
});
