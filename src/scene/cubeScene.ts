/**
 * The three.js objects: a labelled cube with its own axes (solid), the fixed world axes (dashed), and what a view
 * may show besides (overlays.ts: the rotation's axis and arc, an Euler step's turn, the gimbal rings; and an
 * exercise's target as a ghost cube). One scene serves every view: before each render the view passes its
 * ViewDrawState to `prepare`, which sets everything from it (nothing is left over from another view's frame). The
 * letters are not in the scene: the view lays them out in HTML (see axisLabels.ts).
 *
 * Draw calls: 4 (faces; edges and the cube's axis shafts; arrowheads and every overlay; world axes and the target's
 * dashed edges), 3 with the cube's axes hidden and no overlay, 5 with a target (its translucent faces).
 */

import {
  AmbientLight,
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  CanvasTexture,
  Color,
  ConeGeometry,
  CustomBlending,
  DirectionalLight,
  DynamicDrawUsage,
  EdgesGeometry,
  Float32BufferAttribute,
  Group,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshLambertMaterial,
  OneFactor,
  OneMinusSrcAlphaFactor,
  PerspectiveCamera,
  Scene,
  SrcAlphaFactor,
  SRGBColorSpace,
  type Texture,
} from 'three';
import { quatNormalize, quatToMatrix, type Mat3, type Quat } from '../math';
import { AXIS_COLORS, MAX_OVERLAY_INDICES, MAX_OVERLAY_VERTICES, SUN_POSITION, TriangleWriter, writeOverlays } from './overlays';
import type { MotionTurn } from '../ui/motion';
import type { ViewOverlays } from '../ui/teaching';

/** Face order of BoxGeometry (its groups and its vertices, 4 per face): +x, −x, +y, −y, +z, −z. */
const FACES = [
  { label: '+X', color: '#e8503a', text: '#ffffff' },
  { label: '−X', color: '#5fd0d8', text: '#10343a' },
  { label: '+Y', color: '#3fa34d', text: '#ffffff' },
  { label: '−Y', color: '#d986d9', text: '#3a103a' },
  { label: '+Z', color: '#3b6fd8', text: '#ffffff' },
  { label: '−Z', color: '#f2cf3c', text: '#3a3010' },
] as const;

/** Half the visible extent, in world units, of the smaller side of the view, at the cube's depth. */
export const VIEW_HALF_EXTENT = 1.6;
/** How far the world axes reach from the origin, world units. */
export const WORLD_AXIS_LENGTH = 1.35;
export const CAMERA_DISTANCE = 6;

/**
 * What one view shows in one frame: everything the shared scene needs from the view. New things a view shows (an
 * overlay, a second cube) are added here and applied in `prepare`.
 */
export interface ViewDrawState {
  /** The cube's rotation, [w, x, y, z]: the store's, or what an animation shows. */
  readonly rotation: Quat;
  /** What is drawn besides the cube. */
  readonly overlays: ViewOverlays;
  /** A turn under way or held (Play, an Euler step): its axis and swept arc. */
  readonly turn: MotionTurn | undefined;
  /** The drawing size, device pixels. */
  readonly width: number;
  readonly height: number;
}

/**
 * Where world point p shows in a view of width × height CSS px, in CSS px from its top left: the camera is at
 * (0, 0, CAMERA_DISTANCE) looking down −z, and VIEW_HALF_EXTENT at the cube's depth spans R = half the smaller side.
 */
export function projectToView(p: readonly [number, number, number], width: number, height: number): [number, number] {
  const perUnit = Math.min(width, height) / 2 / VIEW_HALF_EXTENT;
  const s = (CAMERA_DISTANCE / (CAMERA_DISTANCE - p[2])) * perUnit;
  return [width / 2 + p[0] * s, height / 2 - p[1] * s];
}

/** Whether the cube (the unit cube turned by `rotation`) is seen at the view's point (x, y), CSS px from top left. */
export function coversCube(rotation: Quat, x: number, y: number, width: number, height: number): boolean {
  return coversCubeAt(quatToMatrix(rotation), x, y, width, height);
}

/** coversCube for the cube turned by the rotation matrix `m` (row-major), for callers that have it already. */
export function coversCubeAt(m: Mat3, x: number, y: number, width: number, height: number): boolean {
  const perUnit = Math.min(width, height) / 2 / VIEW_HALF_EXTENT;
  // The ray from the camera through the point's spot at depth 0, in the cube's coordinates: m^T · (origin, direction).
  const world = [(x - width / 2) / perUnit, (height / 2 - y) / perUnit, -CAMERA_DISTANCE];
  const eye = [m[6] * CAMERA_DISTANCE, m[7] * CAMERA_DISTANCE, m[8] * CAMERA_DISTANCE];
  const dir = [0, 1, 2].map((j) => m[j]! * world[0]! + m[3 + j]! * world[1]! + m[6 + j]! * world[2]!);
  // Slabs |eye + t·dir| ≤ ½ on each axis, for some t ≥ 0.
  let near = 0;
  let far = Infinity;
  for (let i = 0; i < 3; i++) {
    const o = eye[i]!;
    const d = dir[i]!;
    if (Math.abs(d) < 1e-12) {
      if (Math.abs(o) > 0.5) return false;
      continue;
    }
    const t1 = (-0.5 - o) / d;
    const t2 = (0.5 - o) / d;
    near = Math.max(near, Math.min(t1, t2));
    far = Math.min(far, Math.max(t1, t2));
    if (near > far) return false;
  }
  return true;
}

/** The six face labels in one texture: 3 columns × 2 rows of CELL px, face i at column i mod 3, row ⌊i/3⌋ from the top. */
const CELL = 256;

function labelAtlas(): Texture {
  const canvas = document.createElement('canvas');
  canvas.width = 3 * CELL;
  canvas.height = 2 * CELL;
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('This browser cannot draw text into a canvas (2D context unavailable).');
  FACES.forEach((face, i) => {
    const x = (i % 3) * CELL;
    const y = Math.floor(i / 3) * CELL;
    ctx.save();
    ctx.beginPath();
    ctx.rect(x, y, CELL, CELL);
    ctx.clip(); // the border's stroke stays in its own cell
    ctx.fillStyle = face.color;
    ctx.fillRect(x, y, CELL, CELL);
    ctx.strokeStyle = 'rgba(0,0,0,0.35)';
    ctx.lineWidth = CELL * 0.04;
    ctx.strokeRect(x, y, CELL, CELL);
    ctx.fillStyle = face.text;
    ctx.font = `bold ${Math.round(CELL * 0.42)}px system-ui, sans-serif`;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText(face.label, x + CELL / 2, y + CELL / 2);
    ctx.restore();
  });
  const texture = new CanvasTexture(canvas);
  texture.colorSpace = SRGBColorSpace;
  return texture;
}

/** A unit cube whose faces map onto their cells of the label atlas, in one group (one draw call). */
function atlasBox(): BoxGeometry {
  const box = new BoxGeometry(1, 1, 1);
  box.clearGroups();
  const uv = box.getAttribute('uv');
  for (let i = 0; i < uv.count; i++) {
    const face = Math.floor(i / 4);
    const column = face % 3;
    const row = Math.floor(face / 3);
    // The texture is flipped (v = 1 at the canvas' top): row 0 is v ∈ [½, 1].
    uv.setXY(i, (column + uv.getX(i)) / 3, (1 - row + uv.getY(i)) / 2);
  }
  return box;
}

/** Appends `color` (linear, as three.js keeps it) `count` times. */
function pushColor(out: number[], color: Color, count: number): void {
  for (let i = 0; i < count; i++) out.push(color.r, color.g, color.b);
}

const BODY_AXIS_LENGTH = 0.95;
const ARROW_HEAD_LENGTH = 0.14;
const ARROW_HEAD_RADIUS = 0.04;

/**
 * The cube's edges and the shafts of its own axes, as one set of line segments with a colour per vertex (one draw
 * call): edges dark, each axis in its colour, from the centre to the arrowhead's base.
 */
function edgesAndShafts(box: BoxGeometry): BufferGeometry {
  const edges = new EdgesGeometry(box);
  const positions = Array.from(edges.getAttribute('position').array as Float32Array);
  edges.dispose();
  const colors: number[] = [];
  pushColor(colors, new Color(0x222222), positions.length / 3);
  AXIS_COLORS.forEach((hex, axis) => {
    const end = [0, 0, 0];
    end[axis] = BODY_AXIS_LENGTH - ARROW_HEAD_LENGTH;
    positions.push(0, 0, 0, ...end);
    pushColor(colors, new Color(hex), 2);
  });
  return new BufferGeometry()
    .setAttribute('position', new Float32BufferAttribute(positions, 3))
    .setAttribute('color', new Float32BufferAttribute(colors, 3));
}

/** The three arrowheads (cones, as three.js's ArrowHelper makes them): positions and vertex colours, unindexed. */
function arrowheads(): { positions: number[]; colors: number[] } {
  const positions: number[] = [];
  const colors: number[] = [];
  AXIS_COLORS.forEach((hex, axis) => {
    const cone = new ConeGeometry(ARROW_HEAD_RADIUS, ARROW_HEAD_LENGTH, 5).translate(0, BODY_AXIS_LENGTH - ARROW_HEAD_LENGTH / 2, 0);
    // Cones point along +y: turn them onto +x and +z.
    if (axis === 0) cone.rotateZ(-Math.PI / 2);
    if (axis === 2) cone.rotateX(Math.PI / 2);
    const flat = cone.toNonIndexed();
    cone.dispose();
    positions.push(...(flat.getAttribute('position').array as Float32Array));
    pushColor(colors, new Color(hex), flat.getAttribute('position').count);
    flat.dispose();
  });
  return { positions, colors };
}

/** A geometry whose attributes are rewritten now and then (uploaded from the start up to what changed). */
function dynamicAttribute(array: Float32Array | Uint16Array, itemSize: number): BufferAttribute {
  return new BufferAttribute(array, itemSize).setUsage(DynamicDrawUsage);
}

function markChanged(attribute: BufferAttribute, count: number): void {
  attribute.clearUpdateRanges();
  attribute.addUpdateRange(0, count);
  attribute.needsUpdate = true;
}

/**
 * The arrowheads and, after them, the overlays (overlays.ts), in one indexed geometry in the cube's coordinates:
 * one draw call for both, the arrowheads a fixed prefix, the overlays rewritten when they change.
 */
function trianglesGeometry(): { geometry: BufferGeometry; writer: TriangleWriter; arrowVertices: number } {
  const heads = arrowheads();
  const arrowVertices = heads.positions.length / 3;
  const vertices = arrowVertices + MAX_OVERLAY_VERTICES;
  if (vertices > 0xffff) throw new Error('The overlay buffer needs 32-bit indices.');
  const positions = new Float32Array(3 * vertices);
  const colors = new Float32Array(3 * vertices);
  const index = new Uint16Array(arrowVertices + MAX_OVERLAY_INDICES);
  positions.set(heads.positions);
  colors.set(heads.colors);
  for (let i = 0; i < arrowVertices; i++) index[i] = i;
  const geometry = new BufferGeometry()
    .setAttribute('position', dynamicAttribute(positions, 3))
    .setAttribute('color', dynamicAttribute(colors, 3))
    .setIndex(dynamicAttribute(index, 1));
  return { geometry, writer: new TriangleWriter(positions, colors, index, arrowVertices, arrowVertices), arrowVertices };
}

const DASH = 0.06;
const GAP = 0.04;

/** Pushes the segment from a to b as dashes (DASH on, GAP off, from a), in `color`. */
function pushDashes(positions: number[], colors: number[], a: readonly number[], b: readonly number[], color: Color): void {
  const length = Math.hypot(b[0]! - a[0]!, b[1]! - a[1]!, b[2]! - a[2]!);
  for (let from = 0; from < length; from += DASH + GAP) {
    const to = Math.min(from + DASH, length);
    for (const t of [from / length, to / length]) positions.push(...[0, 1, 2].map((i) => a[i]! + (b[i]! - a[i]!) * t));
    pushColor(colors, color, 2);
  }
}

/** The target's ghost: this much larger than the cube, so that a match shows as an even shell around it. */
const GHOST_SCALE = 1.08;
const GHOST_EDGE_COLOR = 0x6a6a6a;
const GHOST_OPACITY = 0.3;

/** The cube's 12 edges, [from, to] corners of the unit cube (±½). */
const CUBE_EDGES: readonly (readonly [readonly number[], readonly number[]])[] = (() => {
  const edges: [number[], number[]][] = [];
  for (let axis = 0; axis < 3; axis++) {
    for (const s of [-0.5, 0.5]) {
      for (const t of [-0.5, 0.5]) {
        const from = [0, 0, 0];
        const other = [0, 1, 2].filter((i) => i !== axis);
        from[other[0]!] = s;
        from[other[1]!] = t;
        from[axis] = -0.5;
        const to = [...from];
        to[axis] = 0.5;
        edges.push([from, to]);
      }
    }
  }
  return edges;
})();

/**
 * The fixed world axes, dashed (DASH on, GAP off, from the origin), darker than the cube's own, and after them, when
 * there is a target, the ghost cube's edges, dashed too (it is not the cube): the dashes are segments of their own,
 * so all share the cube lines' material and shader program (one draw call).
 */
function worldLines(): { geometry: BufferGeometry; axisVertices: number; writeGhost(target: Quat): number } {
  const positions: number[] = [];
  const colors: number[] = [];
  AXIS_COLORS.forEach((hex, axis) => {
    const end = [0, 0, 0];
    end[axis] = WORLD_AXIS_LENGTH;
    pushDashes(positions, colors, [0, 0, 0], end, new Color(hex).multiplyScalar(0.7));
  });
  const axisVertices = positions.length / 3;
  // The ghost's edges in its own coordinates, turned by the target when it is set.
  const ghostPositions: number[] = [];
  const ghostColors: number[] = [];
  const ghostColor = new Color(GHOST_EDGE_COLOR);
  for (const [from, to] of CUBE_EDGES) {
    pushDashes(ghostPositions, ghostColors, from.map((v) => v * GHOST_SCALE), to.map((v) => v * GHOST_SCALE), ghostColor);
  }
  const all = new Float32Array(positions.length + ghostPositions.length);
  all.set(positions);
  const allColors = new Float32Array(all.length);
  allColors.set(colors);
  allColors.set(ghostColors, colors.length);
  const position = dynamicAttribute(all, 3);
  const geometry = new BufferGeometry()
    .setAttribute('position', position)
    .setAttribute('color', new BufferAttribute(allColors, 3));
  return {
    geometry,
    axisVertices,
    writeGhost(target) {
      const m = quatToMatrix(target);
      for (let i = 0; i < ghostPositions.length; i += 3) {
        const x = ghostPositions[i]!, y = ghostPositions[i + 1]!, z = ghostPositions[i + 2]!;
        all[3 * axisVertices + i] = m[0] * x + m[1] * y + m[2] * z;
        all[3 * axisVertices + i + 1] = m[3] * x + m[4] * y + m[5] * z;
        all[3 * axisVertices + i + 2] = m[6] * x + m[7] * y + m[8] * z;
      }
      markChanged(position, all.length);
      return ghostPositions.length / 3;
    },
  };
}

export interface CubeScene {
  readonly scene: Scene;
  readonly camera: PerspectiveCamera;
  /** The object whose quaternion shows the rotation. */
  readonly cube: Group;
  /**
   * Sets the scene up for one view's frame: everything it draws, and the camera fitted to the view (smaller side
   * ±VIEW_HALF_EXTENT).
   */
  prepare(state: ViewDrawState): void;
  dispose(): void;
}

/** What the overlay mesh was last written for: rewritten only when this changes (another view, another frame). */
function overlayKey(state: ViewDrawState): string {
  const { rotation, overlays, turn } = state;
  if (!overlays.rotationAxis && !overlays.gimbal && !turn) return '';
  return JSON.stringify([rotation, overlays.rotationAxis, overlays.gimbal ?? '', turn ?? '']);
}

export function createCubeScene(): CubeScene {
  const scene = new Scene();
  const disposables: { dispose(): void }[] = [];
  const track = <T extends { dispose(): void }>(d: T): T => (disposables.push(d), d);

  scene.add(new AmbientLight(0xffffff, 1.9));
  const sun = new DirectionalLight(0xffffff, 1.3);
  sun.position.set(...SUN_POSITION);
  scene.add(sun);

  const cube = new Group();
  const box = track(atlasBox());
  const atlas = track(labelAtlas());
  cube.add(new Mesh(box, track(new MeshLambertMaterial({ map: atlas }))));
  // One unlit vertex-coloured material (three.js's basic shader, for lines and triangles alike) serves every line, the
  // arrowheads and the overlays: two shader programs in all for the default view, to compile before the first frame.
  const unlit = track(new LineBasicMaterial({ vertexColors: true }));
  const lines = track(edgesAndShafts(box));
  const edgeVertices = lines.getAttribute('position').count - 6; // the shafts are the last 3 segments
  cube.add(new LineSegments(lines, unlit));
  const triangles = trianglesGeometry();
  track(triangles.geometry);
  const trianglesMesh = new Mesh(triangles.geometry, unlit);
  trianglesMesh.frustumCulled = false; // its bounds change with the overlays; the camera sees all of it anyway
  cube.add(trianglesMesh);
  scene.add(cube);
  const world = worldLines();
  track(world.geometry);
  const worldMesh = new LineSegments(world.geometry, unlit);
  worldMesh.frustumCulled = false;
  scene.add(worldMesh);

  // The target's translucent faces, drawn first (renderOrder) among the opaque objects and writing no depth, so
  // that the cube and everything else draw over them: the ghost shows only where it is outside the student's cube.
  // Opaque-list objects with custom blending are blended (three.js blends NormalBlending only when transparent).
  const ghostMaterial = track(
    new MeshLambertMaterial({
      map: atlas,
      opacity: GHOST_OPACITY,
      transparent: false,
      depthWrite: false,
      blending: CustomBlending,
      blendSrc: SrcAlphaFactor,
      blendDst: OneMinusSrcAlphaFactor,
      blendSrcAlpha: OneFactor,
      blendDstAlpha: OneMinusSrcAlphaFactor,
    }),
  );
  const ghost = new Mesh(box, ghostMaterial);
  ghost.renderOrder = -1;
  ghost.scale.setScalar(GHOST_SCALE);
  ghost.visible = false;
  scene.add(ghost);

  const camera = new PerspectiveCamera(30, 1, 0.1, 100);
  camera.position.set(0, 0, CAMERA_DISTANCE); // looking down −z: screen right = +x, up = +y

  let writtenOverlay = '';
  let overlayIndices = 0;
  let writtenTarget = '';
  let ghostVertices = 0;

  return {
    scene,
    camera,
    cube,
    prepare(state) {
      const { rotation: [w, x, y, z], width, height, overlays } = state;
      cube.quaternion.set(x, y, z, w);

      const key = overlayKey(state);
      if (key !== writtenOverlay) {
        writtenOverlay = key;
        const { writer } = triangles;
        const any = key !== '' && writeOverlays(writer, state.rotation, overlays, state.turn);
        overlayIndices = any ? writer.indexCount - writer.firstIndex : 0;
        if (overlayIndices > 0) {
          markChanged(triangles.geometry.getAttribute('position') as BufferAttribute, 3 * writer.vertexCount);
          markChanged(triangles.geometry.getAttribute('color') as BufferAttribute, 3 * writer.vertexCount);
          markChanged(triangles.geometry.getIndex()!, writer.indexCount);
        }
      }
      const arrows = overlays.bodyAxes ? triangles.arrowVertices : 0;
      triangles.geometry.setDrawRange(triangles.arrowVertices - arrows, arrows + overlayIndices);
      trianglesMesh.visible = arrows + overlayIndices > 0;
      lines.setDrawRange(0, overlays.bodyAxes ? Infinity : edgeVertices);

      const { target } = overlays;
      const targetKey = target ? target.join(',') : '';
      if (targetKey !== writtenTarget) {
        writtenTarget = targetKey;
        if (target) {
          ghostVertices = world.writeGhost(target);
          const [tw, tx, ty, tz] = quatNormalize(target);
          ghost.quaternion.set(tx, ty, tz, tw);
        }
      }
      ghost.visible = target !== undefined;
      world.geometry.setDrawRange(0, world.axisVertices + (target ? ghostVertices : 0));

      const aspect = width / height;
      const halfHeight = aspect >= 1 ? VIEW_HALF_EXTENT : VIEW_HALF_EXTENT / aspect;
      camera.aspect = aspect;
      camera.fov = (2 * Math.atan(halfHeight / CAMERA_DISTANCE) * 180) / Math.PI;
      camera.updateProjectionMatrix();
    },
    dispose() {
      for (const d of disposables) d.dispose();
    },
  };
}
