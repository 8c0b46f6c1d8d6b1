/**
 * Specification of what the view draws besides the cube (src/scene/overlays.ts): the gimbal rings' planes for every
 * Euler sequence (the outer and middle rings lie in one plane exactly at gimbal lock), where the arcs start, and the
 * overlay triangles (world geometry stored in the cube's coordinates, coloured by what they show). Expected values
 * are built by hand from half angles (tests/support/rotation.ts), not with src/math.
 */

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { Color } from 'three';
import { EULER_SEQUENCES, type EulerSequence, type Quat } from '../../../src/math';
import {
  AXIS_COLORS,
  AXIS_ROD_LENGTH,
  GIMBAL_RADII,
  MAX_OVERLAY_INDICES,
  MAX_OVERLAY_VERTICES,
  ROTATION_AXIS_COLOR,
  TriangleWriter,
  arcStart,
  gimbalRings,
  intrinsicSequence,
  writeOverlays,
} from '../../../src/scene/overlays';
import { hamilton, quatAbout, type Quat4 } from '../../support/rotation';

fc.configureGlobal({ seed: 0x5eed_a4cb, numRuns: 200 });

type V3 = readonly [number, number, number];
const E: readonly V3[] = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];
const dot = (a: V3, b: V3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: V3, b: V3): V3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
/** v turned by the unit quaternion q, by hand: q ⊗ (0, v) ⊗ q*. */
function turn(q: Quat4, v: V3): V3 {
  const p = hamilton(hamilton(q, [0, v[0], v[1], v[2]]), [q[0], -q[1], -q[2], -q[3]]);
  return [p[1], p[2], p[3]];
}
const distance = (a: V3, b: V3) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
const letterAxis = (letter: string) => 'xyz'.indexOf(letter.toLowerCase());
/** R_A(α)·R_B(β)·R_C(γ) for intrinsic 'ABC', by hand; an extrinsic 'abc' is R_c(γ)·R_b(β)·R_a(α). Degrees. */
function sequenceQuat(sequence: string, [a, b, c]: readonly [number, number, number]): Quat4 {
  const [qa, qb, qc] = [...sequence].map((l, k) => quatAbout(E[letterAxis(l)]!, [a, b, c][k]!));
  return sequence === sequence.toUpperCase() ? hamilton(hamilton(qa!, qb!), qc!) : hamilton(hamilton(qc!, qb!), qa!);
}
const ringNormal = (ring: { u: V3; v: V3 }) => cross(ring.u, ring.v);

describe('intrinsicSequence: an extrinsic "abc" is the intrinsic "CBA"', () => {
  it.each([
    ['xyz', 'ZYX'],
    ['zxz', 'ZXZ'],
    ['yzx', 'XZY'],
    ['XYZ', 'XYZ'],
    ['ZYZ', 'ZYZ'],
  ] as const)('%s → %s', (sequence, intrinsic) => {
    expect(intrinsicSequence(sequence)).toBe(intrinsic);
  });
});

describe('gimbalRings', () => {
  it('intrinsic XYZ at 0°, 90°, 0° (gimbal lock): the outer ring in the xy-plane, the middle one too (R_y(90°) takes z to x)', () => {
    const { rings } = gimbalRings(quatAbout([0, 1, 0], 90), 'XYZ');
    const [outer, middle, inner] = rings;
    // Outer: unturned, plane span(x, y). Middle: turned by R_y(90°), plane span(y, x). Inner: ⊥ y, span(x, −z).
    expect(distance(ringNormal(outer!), [0, 0, 1])).toBeLessThan(1e-15);
    expect(distance(ringNormal(middle!), [0, 0, -1])).toBeLessThan(1e-15);
    expect(Math.abs(dot(ringNormal(inner!), [0, 1, 0]))).toBeCloseTo(1, 15);
    // The outer ring pivots on the fixed x; the inner one on z turned to x: the two pivots line up.
    expect(distance(outer!.pivot, [1, 0, 0])).toBeLessThan(1e-15);
    expect(Math.abs(dot(inner!.pivot, [1, 0, 0]))).toBeCloseTo(1, 15);
  });

  it('intrinsic XYZ at 0°, 60°, 0°: the middle ring tilts 30° out of the outer ring’s plane (|n·n′| = sin 60°)', () => {
    const { rings } = gimbalRings(quatAbout([0, 1, 0], 60), 'XYZ');
    expect(Math.abs(dot(ringNormal(rings[0]!), ringNormal(rings[1]!)))).toBeCloseTo(Math.sin(Math.PI / 3), 14);
  });

  it('the default xyz (extrinsic) is ZYX: the outer ring pivots on the fixed z', () => {
    const { sequence, rings } = gimbalRings(quatAbout([1, 0, 0], 30), 'xyz');
    expect(sequence).toBe('ZYX');
    expect(distance(rings[0]!.pivot, [0, 0, 1])).toBeLessThan(1e-15);
  });

  const angle = fc.double({ min: -179, max: 179, noNaN: true });
  it.each(EULER_SEQUENCES.map((s) => [s]))(
    '%s: the outer and middle rings’ normals meet at |sin β| (Tait–Bryan) or |cos β| (proper): parallel just at gimbal lock',
    (sequence: EulerSequence) => {
      const proper = sequence[0] === sequence[2];
      fc.assert(
        fc.property(angle, fc.double({ min: proper ? 0 : -90, max: proper ? 180 : 90, noNaN: true }), angle, (a, b, c) => {
          // The middle letter's angle is the middle angle in both frames.
          const q = sequenceQuat(sequence, [a, b, c]);
          const { rings } = gimbalRings(q as Quat, sequence);
          const meet = Math.abs(dot(ringNormal(rings[0]!), ringNormal(rings[1]!)));
          const beta = (b * Math.PI) / 180;
          expect(meet).toBeCloseTo(Math.abs(proper ? Math.cos(beta) : Math.sin(beta)), 9);
        }),
        { numRuns: 40 },
      );
    },
  );

  it.each(EULER_SEQUENCES.map((s) => [s]))('%s: the inner ring carries the cube (it pivots on the cube’s own last-letter axis)', (sequence: EulerSequence) => {
    const q = sequenceQuat(sequence, [40, 25, -70]);
    const { sequence: intrinsic, rings, cubeStub } = gimbalRings(q as Quat, sequence);
    const c = letterAxis(intrinsic[2]!);
    expect(distance(rings[2]!.pivot, turn(q, E[c]!))).toBeLessThan(1e-14);
    expect(Math.abs(dot(cubeStub, turn(q, E[letterAxis(intrinsic[1]!)]!)))).toBeLessThan(1e-14);
  });
});

describe('arcStart', () => {
  it.each<[string, V3]>([
    ['z (towards the viewer)', [0, 0, 1]],
    ['y', [0, 1, 0]],
    ['(1, 1, 1)/√3', [1 / Math.sqrt(3), 1 / Math.sqrt(3), 1 / Math.sqrt(3)]],
    ['the direction arcs start towards', [0.35 / Math.hypot(0.35, 0.5, 1), 0.5 / Math.hypot(0.35, 0.5, 1), 1 / Math.hypot(0.35, 0.5, 1)]],
  ])('about %s: u and v are unit, perpendicular to the axis and to each other, and u, v, axis is right-handed', (_name, axis) => {
    const { u, v } = arcStart(axis);
    expect(Math.hypot(...u)).toBeCloseTo(1, 15);
    expect(Math.hypot(...v)).toBeCloseTo(1, 15);
    expect(Math.abs(dot(u, axis))).toBeLessThan(1e-15);
    expect(Math.abs(dot(u, v))).toBeLessThan(1e-15);
    expect(dot(cross(u, v), axis)).toBeCloseTo(1, 15);
  });

  it('about y, the arc starts in front of the cube (towards the viewer), so a turn about a screen axis is seen', () => {
    expect(arcStart([0, 1, 0]).u[2]).toBeGreaterThan(0.9);
  });
});

function writer(): TriangleWriter {
  return new TriangleWriter(
    new Float32Array(3 * MAX_OVERLAY_VERTICES),
    new Float32Array(3 * MAX_OVERLAY_VERTICES),
    new Uint16Array(MAX_OVERLAY_INDICES),
    0,
    0,
  );
}

/** The written vertices, back in world coordinates (the cube is turned by q). */
function worldVertices(out: TriangleWriter, q: Quat4): V3[] {
  const vertices: V3[] = [];
  for (let i = 0; i < out.vertexCount; i++) {
    vertices.push(turn(q, [out.positions[3 * i]!, out.positions[3 * i + 1]!, out.positions[3 * i + 2]!]));
  }
  return vertices;
}

/** The written colours' hue: each vertex's colour divided by its largest channel (the shade drops out). */
function hues(out: TriangleWriter): V3[] {
  const result: V3[] = [];
  for (let i = 0; i < out.vertexCount; i++) {
    const c: V3 = [out.colors[3 * i]!, out.colors[3 * i + 1]!, out.colors[3 * i + 2]!];
    const top = Math.max(...c);
    result.push([c[0] / top, c[1] / top, c[2] / top]);
  }
  return result;
}
function hueOf(hex: number): V3 {
  const c = new Color(hex);
  const top = Math.max(c.r, c.g, c.b);
  return [c.r / top, c.g / top, c.b / top];
}

describe('writeOverlays', () => {
  const q = quatAbout([0, 0, 1], 90);

  it('writes nothing when nothing is shown', () => {
    const out = writer();
    expect(writeOverlays(out, q, { rotationAxis: false }, undefined)).toBe(false);
    expect(out.vertexCount).toBe(0);
  });

  it('nothing for the rotation’s axis at the identity, which has none', () => {
    expect(writeOverlays(writer(), [1, 0, 0, 0], { rotationAxis: true }, undefined)).toBe(false);
  });

  it('the rotation’s axis (90° about z): violet, out to the arrow tip at 1.27 along +z, the arc of radius 1 about it', () => {
    const out = writer();
    expect(writeOverlays(out, q, { rotationAxis: true }, undefined)).toBe(true);
    const vertices = worldVertices(out, q);
    const alongZ = vertices.map((p) => p[2]);
    expect(Math.max(...alongZ)).toBeCloseTo(AXIS_ROD_LENGTH + 0.12, 6);
    expect(Math.min(...alongZ)).toBeCloseTo(-AXIS_ROD_LENGTH, 1);
    // Arc: some vertices at the start (arcStart(z).u) and some at 90° on (u turned 90° about z), radius 1.
    const { u } = arcStart([0, 0, 1]);
    const end = turn(quatAbout([0, 0, 1], 90), u);
    const near = (target: V3) => vertices.some((p) => distance(p, target) < 0.03);
    expect(near(u)).toBe(true);
    expect(near(end)).toBe(true);
    expect(near(turn(quatAbout([0, 0, 1], 45), u))).toBe(true);
    expect(near(turn(quatAbout([0, 0, 1], 135), u)), 'the arc stops at the angle').toBe(false);
    for (const hue of hues(out)) expect(distance(hue, hueOf(ROTATION_AXIS_COLOR))).toBeLessThan(1e-6);
  });

  it('a turn in progress (Play: kind rotation) is drawn once even with the rotation’s axis shown too', () => {
    const alone = writer();
    writeOverlays(alone, q, { rotationAxis: false }, { axis: [0, 0, 1], sweptRad: Math.PI / 2, kind: 'rotation' });
    const both = writer();
    writeOverlays(both, q, { rotationAxis: true }, { axis: [0, 0, 1], sweptRad: Math.PI / 2, kind: 'rotation' });
    expect(both.vertexCount).toBe(alone.vertexCount);
  });

  it.each([
    ['a fixed world axis, y', 'world', [0, 1, 0], 1],
    ['the cube’s x turned by 90° about z (now along y), seen as x', 'body', [0, 1, 0], 0],
  ] as const)('an Euler step about %s is in that axis’ colour', (_name, kind, axis, letter) => {
    const out = writer();
    writeOverlays(out, q, { rotationAxis: false }, { axis, sweptRad: 0.5, kind });
    for (const hue of hues(out)) expect(distance(hue, hueOf(AXIS_COLORS[letter]))).toBeLessThan(1e-6);
  });

  it('the gimbal: three rings at radii 0.9, 0.99, 1.08, in their letters’ colours, outer first (XYZ: red, green, blue)', () => {
    const out = writer();
    writeOverlays(out, q, { rotationAxis: false, gimbal: 'XYZ' }, undefined);
    const vertices = worldVertices(out, q);
    const colours = hues(out);
    for (const [k, radius] of [GIMBAL_RADII[2], GIMBAL_RADII[1], GIMBAL_RADII[0]].entries()) {
      const onRing = vertices.filter((p, i) => Math.abs(Math.hypot(...p) - radius) < 0.02 && distance(colours[i]!, hueOf(AXIS_COLORS[k]!)) < 1e-6);
      expect(onRing.length, `ring ${k}`).toBeGreaterThanOrEqual(72 * 6);
    }
  });

  it('everything at once fits the buffer (rotation, an Euler turn, the gimbal)', () => {
    const out = writer();
    expect(() =>
      writeOverlays(out, quatAbout([0.6, 0, 0.8], 170), { rotationAxis: true, gimbal: 'ZXZ' }, { axis: [1, 0, 0], sweptRad: -2 * Math.PI, kind: 'world' }),
    ).not.toThrow();
    expect(out.vertexCount).toBeLessThanOrEqual(MAX_OVERLAY_VERTICES);
  });
});
