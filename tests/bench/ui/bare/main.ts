/**
 * The bench:ui baseline: the least a three.js page needs to show ARCBALL's cube and turn it by dragging. One
 * WebGLRenderer drawing straight into its own canvas, one BoxGeometry with six labelled MeshLambertMaterials (6 draw
 * calls), the app's lights, camera and framing, redrawn at most once per animation frame after a pointer move.
 * Nothing of src/ is imported: this page must not change when the app does.
 *
 * ?width=W&height=H: the canvas size in CSS px (the harness passes the app's cube canvas size); default 480 × 480.
 */

import {
  AmbientLight,
  BoxGeometry,
  CanvasTexture,
  DirectionalLight,
  Mesh,
  MeshLambertMaterial,
  PerspectiveCamera,
  Scene,
  SRGBColorSpace,
  WebGLRenderer,
} from 'three';

const params = new URLSearchParams(location.search);
const width = Number(params.get('width') ?? 480);
const height = Number(params.get('height') ?? 480);

/** The app's framing: the smaller side of the view shows ±1.6 world units at the cube's depth, camera at z = 6. */
const VIEW_HALF_EXTENT = 1.6;
const CAMERA_DISTANCE = 6;
/** Radians of turn per CSS px of drag. */
const TURN_PER_PX = 0.01;

const FACES = [
  ['+X', '#e8503a', '#ffffff'],
  ['−X', '#5fd0d8', '#10343a'],
  ['+Y', '#3fa34d', '#ffffff'],
  ['−Y', '#d986d9', '#3a103a'],
  ['+Z', '#3b6fd8', '#ffffff'],
  ['−Z', '#f2cf3c', '#3a3010'],
] as const;

function label(text: string, background: string, foreground: string): CanvasTexture {
  const size = 256;
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = size;
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('No 2D context for the face labels.');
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

const renderer = new WebGLRenderer({ antialias: true, alpha: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
renderer.setClearColor(0x000000, 0);
renderer.setSize(width, height);
const canvas = renderer.domElement;
canvas.setAttribute('role', 'img');
canvas.setAttribute('aria-label', 'Cube view (bare three.js baseline)');
document.getElementById('view')!.append(canvas);

const scene = new Scene();
scene.add(new AmbientLight(0xffffff, 1.9));
const sun = new DirectionalLight(0xffffff, 1.3);
sun.position.set(1.5, 2, 3);
scene.add(sun);
const cube = new Mesh(
  new BoxGeometry(1, 1, 1),
  FACES.map(([text, background, foreground]) => new MeshLambertMaterial({ map: label(text, background, foreground) })),
);
scene.add(cube);

const aspect = width / height;
const halfHeight = aspect >= 1 ? VIEW_HALF_EXTENT : VIEW_HALF_EXTENT / aspect;
const camera = new PerspectiveCamera((2 * Math.atan(halfHeight / CAMERA_DISTANCE) * 180) / Math.PI, aspect, 0.1, 100);
camera.position.set(0, 0, CAMERA_DISTANCE);

let frame = 0;
const invalidate = () => {
  frame ||= requestAnimationFrame(() => {
    frame = 0;
    renderer.render(scene, camera);
  });
};

let drag: { pointerId: number; x: number; y: number; rx: number; ry: number } | undefined;
canvas.addEventListener('pointerdown', (event) => {
  canvas.setPointerCapture(event.pointerId);
  drag = { pointerId: event.pointerId, x: event.clientX, y: event.clientY, rx: cube.rotation.x, ry: cube.rotation.y };
});
canvas.addEventListener('pointermove', (event) => {
  if (drag?.pointerId !== event.pointerId) return;
  cube.rotation.set(drag.rx + (event.clientY - drag.y) * TURN_PER_PX, drag.ry + (event.clientX - drag.x) * TURN_PER_PX, 0);
  invalidate();
});
const end = (event: PointerEvent) => {
  if (drag?.pointerId === event.pointerId) drag = undefined;
};
canvas.addEventListener('pointerup', end);
canvas.addEventListener('pointercancel', end);

invalidate();
