/**
 * One WebGL renderer and one cube scene shared by every view on the page. Browsers keep only about 16 WebGL contexts
 * alive, and a course page may hold 30 cubes, so no view owns a context: each draws the shared scene at its own
 * rotation and size, then copies the pixels into its own 2D canvas. The context exists while at least one view
 * holds it.
 */

import { Vector2, WebGLRenderer } from 'three';
import type { Quat } from '../math';
import { createCubeScene, type CubeScene } from './cubeScene';

interface Shared {
  renderer: WebGLRenderer;
  cubeScene: CubeScene;
  holders: Set<() => void>;
  /** Scratch for getSize: the drawing buffer's size. */
  bufferSize: Vector2;
  dispose(): void;
}

let shared: Shared | undefined;

function createShared(): Shared {
  const renderer = new WebGLRenderer({ antialias: true, alpha: true });
  renderer.setPixelRatio(1); // views pass device pixels
  renderer.setClearColor(0x000000, 0);
  renderer.setScissorTest(true);
  const cubeScene = createCubeScene();
  const holders = new Set<() => void>();
  const controller = new AbortController();
  const canvas = renderer.domElement;
  // Prevent the default so the browser may restore the context; then every view draws again.
  canvas.addEventListener('webglcontextlost', (e) => e.preventDefault(), { signal: controller.signal });
  canvas.addEventListener('webglcontextrestored', () => holders.forEach((redraw) => redraw()), {
    signal: controller.signal,
  });
  return {
    renderer,
    cubeScene,
    holders,
    bufferSize: new Vector2(),
    dispose() {
      controller.abort();
      cubeScene.dispose();
      renderer.dispose();
      renderer.forceContextLoss();
    },
  };
}

export interface RenderTarget {
  readonly context: CanvasRenderingContext2D;
  /** Device pixels. */
  readonly width: number;
  readonly height: number;
}

export interface SharedRendererHandle {
  /** Draws the cube at `rotation` into the target's whole canvas (replacing what was there). */
  draw(target: RenderTarget, rotation: Quat): void;
  release(): void;
}

/** Joins the shared renderer; `redraw` is called when the context was lost and is back. */
export function holdSharedRenderer(redraw: () => void): SharedRendererHandle {
  shared ??= createShared();
  const s = shared;
  s.holders.add(redraw);
  return {
    draw(target, [w, x, y, z]) {
      const { renderer, cubeScene } = s;
      const { width, height } = target;
      const size = renderer.getSize(s.bufferSize);
      // Grow only: reallocating the drawing buffer for every view of another size would be slow.
      if (size.x < width || size.y < height) {
        renderer.setSize(Math.max(size.x, width), Math.max(size.y, height), false);
      }
      renderer.setViewport(0, 0, width, height);
      renderer.setScissor(0, 0, width, height);
      cubeScene.setViewSize(width, height);
      cubeScene.cube.quaternion.set(x, y, z, w);
      renderer.render(cubeScene.scene, cubeScene.camera);
      // WebGL's origin is bottom left: the viewport is the bottom `height` rows of the drawing buffer.
      const source = renderer.domElement;
      target.context.clearRect(0, 0, width, height);
      target.context.drawImage(source, 0, source.height - height, width, height, 0, 0, width, height);
    },
    release() {
      s.holders.delete(redraw);
      if (s.holders.size === 0 && shared === s) {
        s.dispose();
        shared = undefined;
      }
    },
  };
}

/** How many views hold the shared renderer now (0: no WebGL context exists). For tests and diagnostics. */
export function sharedRendererHolderCount(): number {
  return shared?.holders.size ?? 0;
}
