/**
 * The three.js objects: a labelled cube with its own axes (solid), and the fixed world axes (dashed). One scene serves
 * every view: before each render the view passes its ViewDrawState to `prepare`. The world axes' letters are not in
 * the scene: the view lays them out in HTML, outside the cube (see axisLabels.ts).
 */

import type { Quat } from '../math';

import {
  AmbientLight,
  ArrowHelper,
  BoxGeometry,
  BufferGeometry,
  CanvasTexture,
  Color,
  DirectionalLight,
  EdgesGeometry,
  Group,
  LineBasicMaterial,
  LineDashedMaterial,
  LineSegments,
  Line,
  Mesh,
  MeshLambertMaterial,
  PerspectiveCamera,
  Scene,
  SRGBColorSpace,
  Vector3,
  type Texture,
} from 'three';

/** Face order of BoxGeometry's material groups: +x, −x, +y, −y, +z, −z. */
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
  /** The cube's rotation, [w, x, y, z]. */
  readonly rotation: Quat;
  /** The drawing size, device pixels. */
  readonly width: number;
  readonly height: number;
}

function labelTexture(text: string, background: string, foreground: string, size = 256): Texture {
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = size;
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('This browser cannot draw text into a canvas (2D context unavailable).');
  ctx.fillStyle = background;
  ctx.fillRect(0, 0, size, size);
  ctx.strokeStyle = 'rgba(0,0,0,0.35)';
  ctx.lineWidth = size * 0.04;
  ctx.strokeRect(0, 0, size, size);
  ctx.fillStyle = foreground;
  ctx.font = `bold ${Math.round(size * 0.42)}px system-ui, sans-serif`;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(text, size / 2, size / 2);
  const texture = new CanvasTexture(canvas);
  texture.colorSpace = SRGBColorSpace;
  return texture;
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

  const cube = new Group();
  const materials = FACES.map(
    (f) => track(new MeshLambertMaterial({ map: track(labelTexture(f.label, f.color, f.text)) })),
  );
  const box = track(new BoxGeometry(1, 1, 1));
  cube.add(new Mesh(box, materials));
  cube.add(
    new LineSegments(track(new EdgesGeometry(box)), track(new LineBasicMaterial({ color: 0x222222 }))),
  );
  // The cube's own axes, turning with it.
  const bodyAxes = [new Vector3(1, 0, 0), new Vector3(0, 1, 0), new Vector3(0, 0, 1)].map(
    (dir, i) => new ArrowHelper(dir, new Vector3(0, 0, 0), 0.95, AXIS_COLORS[i], 0.14, 0.08),
  );
  for (const arrow of bodyAxes) {
    cube.add(arrow);
    track(arrow);
  }
  scene.add(cube);

  // The fixed world axes (dashed).
  const world = new Group();
  [0, 1, 2].forEach((i) => {
    const end = new Vector3().setComponent(i, WORLD_AXIS_LENGTH);
    const line = new Line(
      track(new BufferGeometry().setFromPoints([new Vector3(), end])),
      track(new LineDashedMaterial({ color: new Color(AXIS_COLORS[i]!).multiplyScalar(0.7), dashSize: 0.06, gapSize: 0.04 })),
    );
    line.computeLineDistances();
    world.add(line);
  });
  scene.add(world);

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
