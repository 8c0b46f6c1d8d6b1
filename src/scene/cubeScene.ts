/**
 * The three.js objects: a labelled cube with its own axes (solid), and the fixed world axes (dashed). One scene serves
 * every view: before each render the view passes its ViewDrawState to `prepare`. The world axes' letters are not in
 * the scene: the view lays them out in HTML, outside the cube (see axisLabels.ts).
 */

import {
  AmbientLight,
  BoxGeometry,
  BufferGeometry,
  CanvasTexture,
  Color,
  ConeGeometry,
  DirectionalLight,
  EdgesGeometry,
  Float32BufferAttribute,
  Group,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshLambertMaterial,
  PerspectiveCamera,
  Scene,
  SRGBColorSpace,
  type Texture,
} from 'three';
import type { Quat } from '../math';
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

const AXIS_COLORS = [0xd0302a, 0x2a9a3a, 0x2a5ad0] as const;

/** Half the visible extent, in world units, of the smaller side of the view, at the cube's depth. */
export const VIEW_HALF_EXTENT = 1.6;
/** How far the world axes reach from the origin, world units. */
export const WORLD_AXIS_LENGTH = 1.35;
const CAMERA_DISTANCE = 6;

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

/** The three arrowheads (cones, as three.js's ArrowHelper makes them), in one geometry with vertex colours. */
function arrowheads(): BufferGeometry {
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
  return new BufferGeometry()
    .setAttribute('position', new Float32BufferAttribute(positions, 3))
    .setAttribute('color', new Float32BufferAttribute(colors, 3));
}

const DASH = 0.06;
const GAP = 0.04;

/**
 * The fixed world axes, dashed (DASH on, GAP off, from the origin), darker than the cube's own: the dashes are
 * segments of their own, so the world axes share the cube lines' material and shader program (one draw call).
 */
function worldAxes(): BufferGeometry {
  const positions: number[] = [];
  const colors: number[] = [];
  AXIS_COLORS.forEach((hex, axis) => {
    const color = new Color(hex).multiplyScalar(0.7);
    for (let from = 0; from < WORLD_AXIS_LENGTH; from += DASH + GAP) {
      const start = [0, 0, 0];
      const end = [0, 0, 0];
      start[axis] = from;
      end[axis] = Math.min(from + DASH, WORLD_AXIS_LENGTH);
      positions.push(...start, ...end);
      pushColor(colors, color, 2);
    }
  });
  return new BufferGeometry()
    .setAttribute('position', new Float32BufferAttribute(positions, 3))
    .setAttribute('color', new Float32BufferAttribute(colors, 3));
}

export interface CubeScene {
  readonly scene: Scene;
  readonly camera: PerspectiveCamera;
  /** The object whose quaternion shows the rotation. */
  readonly cube: Group;
  /** Sets the scene up for one view's frame: the rotation, and the camera fitted to the view (smaller side ±VIEW_HALF_EXTENT). */
  prepare(state: ViewDrawState): void;
  dispose(): void;
}

export function createCubeScene(): CubeScene {
  const scene = new Scene();
  const disposables: { dispose(): void }[] = [];
  const track = <T extends { dispose(): void }>(d: T): T => (disposables.push(d), d);

  scene.add(new AmbientLight(0xffffff, 1.9));
  const sun = new DirectionalLight(0xffffff, 1.3);
  sun.position.set(1.5, 2, 3);
  scene.add(sun);

  // Four draw calls in all: the cube's faces, its edges and axis shafts, its arrowheads, the world axes.
  const cube = new Group();
  const box = track(atlasBox());
  cube.add(new Mesh(box, track(new MeshLambertMaterial({ map: track(labelAtlas()) }))));
  // One unlit vertex-coloured material (three.js's basic shader, for lines and triangles alike) serves the lines and
  // the arrowheads: two shader programs in all, to compile before the first frame.
  const unlit = track(new LineBasicMaterial({ vertexColors: true }));
  cube.add(new LineSegments(track(edgesAndShafts(box)), unlit));
  cube.add(new Mesh(track(arrowheads()), unlit));
  scene.add(cube);
  scene.add(new LineSegments(track(worldAxes()), unlit));

  const camera = new PerspectiveCamera(30, 1, 0.1, 100);
  camera.position.set(0, 0, CAMERA_DISTANCE); // looking down −z: screen right = +x, up = +y

  return {
    scene,
    camera,
    cube,
    prepare({ rotation: [w, x, y, z], width, height }) {
      cube.quaternion.set(x, y, z, w);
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
