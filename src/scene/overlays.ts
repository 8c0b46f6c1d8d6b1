/**
 * What a view draws besides the cube, as triangles with a colour per vertex: the rotation's axis (a rod through the
 * cube) with its angle (an arc about the axis, a spoke to each end, an arrowhead), an Euler step's turn axis and arc,
 * and the gimbal rings. Built in world coordinates and stored in the cube's own, so that the cube scene's one unlit
 * mesh for the arrowheads draws them too (no draw call of their own). The unlit material has no lights: the shading
 * (ambient plus the scene's sun) is baked into the colours.
 *
 * Radii, world units, the cube's half diagonal being √3/2 = 0.866: the rotation's arc 1.0, an Euler step's arc 0.92,
 * the rings 0.9, 0.99 and 1.08; nothing reaches past 1.27 from the centre (the world axes' letters are beyond).
 */

import { Color } from 'three';
import {
  counterpartSequence,
  describeEulerSequence,
  eulerStages,
  quatToAxisAngle,
  quatToEulerSequence,
  quatToMatrix,
  type EulerSequence,
  type Mat3,
  type Quat,
  type Vec3,
} from '../math';
import type { MotionTurn } from '../ui/motion';
import type { ViewOverlays } from '../ui/teaching';

/** The rotation's axis and arc (Play, and the show.axis overlay): a violet no face, axis or ring has. */
export const ROTATION_AXIS_COLOR = 0x7b1fa2;
/** The axes x, y, z (and the rings and Euler turns about them), as the cube's own axes are drawn. */
export const AXIS_COLORS = [0xd0302a, 0x2a9a3a, 0x2a5ad0] as const;
/** The gimbal's pivots and the stubs that hold the cube in the inner ring. */
const PIVOT_COLOR = 0x5a5a5a;

/** How far the axis rods reach from the centre, each way, before the arrowhead. */
export const AXIS_ROD_LENGTH = 1.15;
const ROD_RADIUS = 0.016;
const HEAD_LENGTH = 0.12;
const HEAD_RADIUS = 0.045;
const ROTATION_ARC_RADIUS = 1.0;
const TURN_ARC_RADIUS = 0.92;
const ARC_TUBE = 0.016;
const SPOKE_RADIUS = 0.008;
const ARC_HEAD_LENGTH = 0.11;
const ARC_HEAD_RADIUS = 0.04;
/** The rings, inner to outer: all clear the cube (0.866) and its arcs' tubes touch none of them edge-on. */
export const GIMBAL_RADII = [0.9, 0.99, 1.08] as const;
const RING_TUBE = 0.017;
const PIVOT_RADIUS = 0.012;
/** The outer ring's pivots reach this far past it (to the fixed frame). */
const OUTER_PIVOT_LENGTH = 0.09;
/** Below this angle (radians) a rotation has no axis to show. */
const NO_ANGLE = 1e-9;

const SIDES = 6;
/** cos and sin of 2πk/SIDES, k = 0 … SIDES − 1: the angles round every rod, cone and tube. */
const SIDE_COS = Array.from({ length: SIDES }, (_, k) => Math.cos((2 * Math.PI * k) / SIDES));
const SIDE_SIN = Array.from({ length: SIDES }, (_, k) => Math.sin((2 * Math.PI * k) / SIDES));
/** Segments of a whole circle: a ring 0.7 R across deviates from its chords by under 0.2 px at R = 300 px. */
const FULL_CIRCLE_SEGMENTS = 72;

/** Where the cube scene's directional light (the sun) is, shining towards the origin. */
export const SUN_POSITION: Vec3 = [1.5, 2, 3];
/** The sun's direction, for the shading baked into the overlays' colours; the rest is ambient. */
const SUN: Vec3 = normalize(SUN_POSITION);
const AMBIENT = 0.62;
const DIFFUSE = 0.48;

/** Where the arcs start: the point of the arc's circle nearest to this direction (up, right and towards the viewer). */
const ARC_START_TOWARDS: Vec3 = normalize([0.35, 0.5, 1]);

type V = [number, number, number];

function normalize(v: Vec3): V {
  const n = Math.hypot(v[0], v[1], v[2]);
  return [v[0] / n, v[1] / n, v[2] / n];
}
function dot(a: Vec3, b: Vec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
function cross(a: Vec3, b: Vec3): V {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}
function scale(a: Vec3, s: number): V {
  return [a[0] * s, a[1] * s, a[2] * s];
}
/** a·s + b·t (+ c·u). */
function combine(a: Vec3, s: number, b: Vec3, t: number, c: Vec3 = [0, 0, 0], u = 0): V {
  return [a[0] * s + b[0] * t + c[0] * u, a[1] * s + b[1] * t + c[1] * u, a[2] * s + b[2] * t + c[2] * u];
}
/** Column j of a row-major matrix: where the rotation takes axis j. */
function column(m: Mat3, j: number): V {
  return [m[j]!, m[3 + j]!, m[6 + j]!];
}
/** A unit vector perpendicular to the unit vector a. */
function perpendicular(a: Vec3): V {
  const other: Vec3 = Math.abs(a[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
  return normalize(cross(a, other));
}

/**
 * Vertices (cube coordinates) and colours (linear, as three.js keeps them) written from `offset` on into the
 * buffers, and triangles into `index`. Fixed capacity: the most the overlays need (see MAX_OVERLAY_VERTICES).
 */
export class TriangleWriter {
  vertexCount: number;
  indexCount: number;
  private toBody: Mat3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];

  constructor(
    readonly positions: Float32Array,
    readonly colors: Float32Array,
    readonly index: Uint16Array | Uint32Array,
    readonly firstVertex: number,
    readonly firstIndex: number,
  ) {
    this.vertexCount = firstVertex;
    this.indexCount = firstIndex;
  }

  /** Starts again after the fixed part, for a cube turned by `rotationMatrix` (world = M · cube). */
  reset(rotationMatrix: Mat3): void {
    this.vertexCount = this.firstVertex;
    this.indexCount = this.firstIndex;
    const m = rotationMatrix;
    this.toBody = [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];
  }

  /** A vertex at world point p with world normal n, in `color` shaded by the sun. Returns its index. */
  vertex(p: Vec3, n: Vec3, color: Color): number {
    return this.vertexAt(p[0], p[1], p[2], n[0], n[1], n[2], color);
  }

  /** vertex() with the point and the normal as numbers (the rings' inner loop, which must not allocate). */
  vertexAt(px: number, py: number, pz: number, nx: number, ny: number, nz: number, color: Color): number {
    const i = this.vertexCount++;
    if (3 * i + 3 > this.positions.length) throw new Error('The overlay has more vertices than its buffer holds.');
    const m = this.toBody;
    const positions = this.positions;
    positions[3 * i] = m[0] * px + m[1] * py + m[2] * pz;
    positions[3 * i + 1] = m[3] * px + m[4] * py + m[5] * pz;
    positions[3 * i + 2] = m[6] * px + m[7] * py + m[8] * pz;
    const shade = AMBIENT + DIFFUSE * Math.max(0, nx * SUN[0] + ny * SUN[1] + nz * SUN[2]);
    const colors = this.colors;
    colors[3 * i] = color.r * shade;
    colors[3 * i + 1] = color.g * shade;
    colors[3 * i + 2] = color.b * shade;
    return i;
  }

  triangle(a: number, b: number, c: number): void {
    if (this.indexCount + 3 > this.index.length) throw new Error('The overlay has more triangles than its buffer holds.');
    this.index[this.indexCount++] = a;
    this.index[this.indexCount++] = b;
    this.index[this.indexCount++] = c;
  }

  /** Two rings of SIDES vertices (first, first + SIDES) joined by quads, front faces outwards. */
  private band(first: number, second: number): void {
    for (let k = 0; k < SIDES; k++) {
      const k1 = (k + 1) % SIDES;
      this.triangle(first + k, second + k, second + k1);
      this.triangle(first + k, second + k1, first + k1);
    }
  }

  /** A rod (a SIDES-sided prism) of `radius` from a to b. */
  rod(a: Vec3, b: Vec3, radius: number, color: Color): void {
    const along = normalize(combine(b, 1, a, -1));
    const u = perpendicular(along);
    const w = cross(along, u);
    const start = this.vertexCount;
    for (const end of [a, b]) {
      for (let k = 0; k < SIDES; k++) {
        const n = combine(u, SIDE_COS[k]!, w, SIDE_SIN[k]!);
        this.vertex(combine(end, 1, n, radius), n, color);
      }
    }
    this.band(start, start + SIDES);
  }

  /** A cone with its base (radius) centred at `base` and its tip at `tip`. */
  cone(base: Vec3, tip: Vec3, radius: number, color: Color): void {
    const axis = combine(tip, 1, base, -1);
    const along = normalize(axis);
    const length = Math.hypot(axis[0], axis[1], axis[2]);
    const u = perpendicular(along);
    const w = cross(along, u);
    const start = this.vertexCount;
    for (let k = 0; k < SIDES; k++) {
      const radial = combine(u, SIDE_COS[k]!, w, SIDE_SIN[k]!);
      this.vertex(combine(base, 1, radial, radius), normalize(combine(radial, length, along, radius)), color);
    }
    const apex = this.vertex(tip, along, color);
    const centre = this.vertex(base, scale(along, -1), color);
    for (let k = 0; k < SIDES; k++) {
      const k1 = (k + 1) % SIDES;
      this.triangle(start + k, start + k1, apex);
      this.triangle(start + k1, start + k, centre);
    }
  }

  /**
   * A tube of radius `tube` along the circle of `radius` about the centre in the plane of the orthonormal u, v, from
   * angle `from` to `to` (radians, counterclockwise from u towards v), closed if it goes all the way round.
   */
  arc(u: Vec3, v: Vec3, radius: number, tube: number, from: number, to: number, color: Color): void {
    const [ux, uy, uz] = u;
    const [vx, vy, vz] = v;
    const [wx, wy, wz] = cross(u, v);
    const sweep = to - from;
    const closed = Math.abs(sweep) >= 2 * Math.PI - 1e-12;
    const segments = Math.max(2, Math.ceil((Math.abs(sweep) / (2 * Math.PI)) * FULL_CIRCLE_SEGMENTS));
    const rings = closed ? segments : segments + 1;
    const start = this.vertexCount;
    for (let s = 0; s < rings; s++) {
      const t = from + (sweep * s) / segments;
      const c = Math.cos(t);
      const sn = Math.sin(t);
      const rx = ux * c + vx * sn;
      const ry = uy * c + vy * sn;
      const rz = uz * c + vz * sn;
      for (let k = 0; k < SIDES; k++) {
        const cp = SIDE_COS[k]!;
        const sp = SIDE_SIN[k]!;
        const nx = rx * cp + wx * sp;
        const ny = ry * cp + wy * sp;
        const nz = rz * cp + wz * sp;
        this.vertexAt(rx * radius + nx * tube, ry * radius + ny * tube, rz * radius + nz * tube, nx, ny, nz, color);
      }
    }
    for (let s = 0; s < segments; s++) {
      const a = start + s * SIDES;
      const b = start + ((s + 1) % rings) * SIDES;
      // Front faces outwards whichever way the arc runs.
      if (sweep >= 0) this.band(a, b);
      else this.band(b, a);
    }
  }
}

/** The most vertices and indices the overlays can need at once (rotation and turn shown, and the gimbal). */
export const MAX_OVERLAY_VERTICES = 4096;
export const MAX_OVERLAY_INDICES = 3 * 8192;

const linear = (hex: number) => new Color(hex);
const ROTATION_COLOR = linear(ROTATION_AXIS_COLOR);
const LETTER_COLORS = AXIS_COLORS.map(linear);
const PIVOT = linear(PIVOT_COLOR);

/** Where the arc about the unit `axis` starts (u: unit, perpendicular to the axis), and v = axis × u. */
export function arcStart(axis: Vec3): { u: V; v: V } {
  const along = dot(ARC_START_TOWARDS, axis);
  const towards = combine(ARC_START_TOWARDS, 1, axis, -along);
  const u = Math.hypot(...towards) > 0.2 ? normalize(towards) : perpendicular(axis);
  return { u, v: cross(axis, u) };
}

/**
 * An axis through the cube, both ways, with an arrowhead at its positive end, and the angle as an arc about it:
 * a right-handed turn by `sweptRad` from arcStart to the arrowhead, with a spoke from the axis to each end.
 */
function axisWithArc(out: TriangleWriter, axis: Vec3, sweptRad: number, radius: number, color: Color): void {
  const a = normalize(axis);
  out.rod(scale(a, -AXIS_ROD_LENGTH), scale(a, AXIS_ROD_LENGTH), ROD_RADIUS, color);
  out.cone(scale(a, AXIS_ROD_LENGTH), scale(a, AXIS_ROD_LENGTH + HEAD_LENGTH), HEAD_RADIUS, color);
  const { u, v } = arcStart(a);
  // Spokes from the axis to the arc's ends make the angle a wedge (inside the cube they are hidden, as the axis is).
  out.rod([0, 0, 0], scale(u, radius), SPOKE_RADIUS, color);
  const swept = Math.max(-2 * Math.PI, Math.min(2 * Math.PI, sweptRad));
  if (Math.abs(swept) < 1e-6) return;
  out.rod([0, 0, 0], combine(u, radius * Math.cos(swept), v, radius * Math.sin(swept)), SPOKE_RADIUS, color);
  const headAngle = ARC_HEAD_LENGTH / radius;
  const sign = Math.sign(swept);
  const withHead = Math.abs(swept) > 1.2 * headAngle;
  const tubeEnd = withHead ? swept - sign * headAngle : swept;
  out.arc(u, v, radius, ARC_TUBE, 0, tubeEnd, color);
  if (withHead) {
    const base = combine(u, radius * Math.cos(tubeEnd), v, radius * Math.sin(tubeEnd));
    const tip = combine(u, radius * Math.cos(swept), v, radius * Math.sin(swept));
    out.cone(base, tip, ARC_HEAD_RADIUS, color);
  }
}

/** The letter (0, 1, 2) of the world axis or of the cube's axis (columns of `rotation`) nearest to `axis`. */
function letterOf(axis: Vec3, frame: Mat3 | undefined): number {
  let best = 0;
  let bestDot = -1;
  for (let i = 0; i < 3; i++) {
    const e: Vec3 = frame ? column(frame, i) : [i === 0 ? 1 : 0, i === 1 ? 1 : 0, i === 2 ? 1 : 0];
    const d = Math.abs(dot(axis, e));
    if (d > bestDot) [best, bestDot] = [i, d];
  }
  return best;
}

/** The intrinsic sequence that is the same rotation: 'ABC' itself, or for an extrinsic 'abc', 'CBA' (angles reversed). */
export function intrinsicSequence(sequence: EulerSequence): EulerSequence {
  return describeEulerSequence(sequence).intrinsic ? sequence : counterpartSequence(sequence);
}

/** The planes of the three rings (world unit normals, outer, middle, inner), for a drawn rotation. */
export interface GimbalRings {
  /** The intrinsic sequence the rings follow, and its angles. */
  readonly sequence: EulerSequence;
  readonly anglesRad: Vec3;
  /** Each ring's two in-plane unit vectors (u, v) and its pivot axis (world), outer first. */
  readonly rings: readonly { readonly u: V; readonly v: V; readonly pivot: V }[];
  /** The direction (world) of the stubs holding the cube in the inner ring. */
  readonly cubeStub: V;
}

/**
 * The gimbal for intrinsic 'ABC' [α, β, γ] (eulerStages' stages 1, 2, 3: R_A(α), R_A(α)·R_B(β), R):
 * - outer ring: turned by stage 1; pivots on the fixed A and holds the middle ring's pivot B: plane span(A, B);
 * - middle ring: turned by stage 2; pivots on B, holds C: plane span(B, C);
 * - inner ring: turned by stage 3; pivots on C, plane ⊥ B; holds the cube (stubs along its third in-plane axis).
 * The outer and middle rings' normals, stage1·(A × B) and stage2·(B × C), are parallel exactly at gimbal lock
 * (Tait–Bryan: cos β = 0; proper: sin β = 0): then those two rings lie in one plane.
 */
export function gimbalRings(rotation: Quat, sequence: EulerSequence): GimbalRings {
  const intrinsic = intrinsicSequence(sequence);
  const anglesRad = quatToEulerSequence(rotation, intrinsic).solutions[0];
  const [a, b, c] = describeEulerSequence(intrinsic).axes;
  const { stages } = eulerStages(anglesRad, intrinsic);
  const m1 = quatToMatrix(stages[1]);
  const m2 = quatToMatrix(stages[2]);
  const m3 = quatToMatrix(stages[3]);
  const d = 3 - b - c; // ⊥ B, and not C
  return {
    sequence: intrinsic,
    anglesRad,
    rings: [
      { u: column(m1, a), v: column(m1, b), pivot: column(m1, a) },
      { u: column(m2, b), v: column(m2, c), pivot: column(m2, b) },
      { u: column(m3, c), v: column(m3, d), pivot: column(m3, c) },
    ],
    cubeStub: column(m3, d),
  };
}

function drawGimbal(out: TriangleWriter, rotation: Quat, sequence: EulerSequence): void {
  const { sequence: intrinsic, rings, cubeStub } = gimbalRings(rotation, sequence);
  const axes = describeEulerSequence(intrinsic).axes;
  const radii = [GIMBAL_RADII[2], GIMBAL_RADII[1], GIMBAL_RADII[0]]; // outer, middle, inner
  rings.forEach((ring, k) => {
    out.arc(ring.u, ring.v, radii[k]!, RING_TUBE, 0, 2 * Math.PI, LETTER_COLORS[axes[k]!]!);
    // Each ring pivots in the one outside it (the outer one in the fixed frame, past it).
    const inner = radii[k]! + RING_TUBE * 0.5;
    const outer = k === 0 ? radii[0]! + OUTER_PIVOT_LENGTH : radii[k - 1]! - RING_TUBE * 0.5;
    for (const side of [1, -1]) {
      out.rod(scale(ring.pivot, side * inner), scale(ring.pivot, side * outer), PIVOT_RADIUS, PIVOT);
    }
  });
  for (const side of [1, -1]) {
    out.rod(scale(cubeStub, side * 0.5), scale(cubeStub, side * (radii[2]! - RING_TUBE * 0.5)), PIVOT_RADIUS, PIVOT);
  }
}

/** Writes the overlays of a frame that draws the cube at `rotation`; returns whether there is anything. */
export function writeOverlays(
  out: TriangleWriter,
  rotation: Quat,
  overlays: Pick<ViewOverlays, 'rotationAxis' | 'gimbal'>,
  turn: MotionTurn | undefined,
): boolean {
  const matrix = quatToMatrix(rotation);
  out.reset(matrix);
  if (turn) {
    const letter = letterOf(turn.axis, turn.kind === 'body' ? matrix : undefined);
    const color = turn.kind === 'rotation' ? ROTATION_COLOR : LETTER_COLORS[letter]!;
    axisWithArc(out, turn.axis, turn.sweptRad, turn.kind === 'rotation' ? ROTATION_ARC_RADIUS : TURN_ARC_RADIUS, color);
  }
  // Play's turn is the rotation's own axis and angle so far: drawn once.
  if (overlays.rotationAxis && turn?.kind !== 'rotation') {
    const { axis, angle } = quatToAxisAngle(rotation);
    if (angle > NO_ANGLE) axisWithArc(out, axis, angle, ROTATION_ARC_RADIUS, ROTATION_COLOR);
  }
  if (overlays.gimbal) drawGimbal(out, rotation, overlays.gimbal);
  return out.vertexCount > out.firstVertex;
}
