/**
 * One WebGL renderer and one cube scene shared by every view on the page. Browsers keep only about 16 WebGL contexts
 * alive, and a course page may hold 30 cubes, so no view owns a context: each draws the shared scene at its own
 * rotation and size, then copies the pixels into its own 2D canvas.
 *
 * The context exists while at least one view holds it, and a task longer: a view that is remounted (an attribute
 * toggled) takes it again in the same task, so the context is not destroyed and re-created. It is made here, not by
 * three.js, so that a browser without WebGL is found without an error in the console. A lost context is given
 * RESTORE_WAIT_MS to come back; one that does not (evicted by the page's other contexts) is replaced at the next draw.
 */

import { WebGLRenderer } from 'three';
import { createCubeScene, type CubeScene, type ViewDrawState } from './cubeScene';

/** How long a lost context may take to be restored before it is given up and a new one is made. */
export const RESTORE_WAIT_MS = 1000;

/** three.js's own defaults, with antialiasing. */
const CONTEXT_ATTRIBUTES: WebGLContextAttributes = {
  alpha: true,
  antialias: true,
  depth: true,
  stencil: false,
  premultipliedAlpha: true,
  preserveDrawingBuffer: false,
  powerPreference: 'default',
  failIfMajorPerformanceCaveat: false,
};

interface Gpu {
  readonly renderer: WebGLRenderer;
  readonly cubeScene: CubeScene;
  /** The context is lost, and may yet be restored. */
  lost: boolean;
  giveUpTimer: ReturnType<typeof setTimeout> | undefined;
  readonly controller: AbortController;
}

interface Holder {
  readonly redraw: () => void;
}

const holders = new Set<Holder>();
/** Holders that asked to draw while the context was lost: they draw again when there is one. */
const waiting = new Set<Holder>();
let gpu: Gpu | undefined;
/** No WebGL 2 here (found once, for the page's lifetime). */
let unavailable = false;
let releaseTimer: ReturnType<typeof setTimeout> | undefined;

/** A WebGL 2 context on a new canvas, or null where the browser has none. */
function createContext(canvas: HTMLCanvasElement): WebGL2RenderingContext | null {
  return canvas.getContext('webgl2', CONTEXT_ATTRIBUTES);
}

function createGpu(): Gpu | undefined {
  const canvas = document.createElement('canvas');
  const controller = new AbortController();
  const { signal } = controller;
  // Listeners before the context exists (three.js #12753).
  canvas.addEventListener(
    'webglcontextlost',
    (event) => {
      event.preventDefault(); // lets the browser restore it
      const g = gpu;
      if (!g || g.renderer.domElement !== canvas) return;
      g.lost = true;
      g.giveUpTimer = setTimeout(() => giveUp(g), RESTORE_WAIT_MS);
    },
    { signal },
  );
  canvas.addEventListener(
    'webglcontextrestored',
    () => {
      const g = gpu;
      if (!g || g.renderer.domElement !== canvas) return;
      clearTimeout(g.giveUpTimer);
      g.lost = false;
      holders.forEach((h) => h.redraw());
      waiting.clear();
    },
    { signal },
  );
  const context = createContext(canvas);
  if (!context) {
    controller.abort();
    return undefined;
  }
  const renderer = new WebGLRenderer({ canvas, context, antialias: true, alpha: true });
  renderer.setPixelRatio(1); // views pass device pixels
  renderer.setClearColor(0x000000, 0);
  renderer.setScissorTest(true);
  return { renderer, cubeScene: createCubeScene(), lost: false, giveUpTimer: undefined, controller };
}

function disposeGpu(g: Gpu): void {
  g.controller.abort();
  clearTimeout(g.giveUpTimer);
  g.cubeScene.dispose();
  g.renderer.dispose();
  if (!g.lost) g.renderer.forceContextLoss();
  if (gpu === g) gpu = undefined;
}

/** The lost context did not come back: drop it; the views that are waiting draw with a new one. */
function giveUp(g: Gpu): void {
  if (gpu !== g) return;
  disposeGpu(g);
  const again = [...waiting];
  waiting.clear();
  again.forEach((h) => h.redraw());
}

/** The renderer, made if there is none; undefined where WebGL is unavailable. */
function currentGpu(): Gpu | undefined {
  if (!gpu && !unavailable) {
    gpu = createGpu();
    unavailable = gpu === undefined;
  }
  return gpu;
}

export interface RenderTarget {
  readonly context: CanvasRenderingContext2D;
}

/**
 * What a draw did: 'drawn'; 'waiting' (the context is lost: the canvas keeps its picture, and `redraw` is called when
 * there is a context again); 'unavailable' (this browser has no WebGL).
 */
export type DrawResult = 'drawn' | 'waiting' | 'unavailable';

export interface SharedRendererHandle {
  /** Draws the cube as `state` says into the target's whole canvas (state.width × state.height device pixels). */
  draw(target: RenderTarget, state: ViewDrawState): DrawResult;
  release(): void;
}

/** Joins the shared renderer; `redraw` is called when the view must draw again (its context came back or was replaced). */
export function holdSharedRenderer(redraw: () => void): SharedRendererHandle {
  clearTimeout(releaseTimer);
  releaseTimer = undefined;
  const holder: Holder = { redraw };
  holders.add(holder);
  return {
    draw(target, state) {
      const g = currentGpu();
      if (!g) return 'unavailable';
      if (g.lost) {
        waiting.add(holder);
        return 'waiting';
      }
      const { renderer, cubeScene } = g;
      const { width, height } = state;
      const canvas = renderer.domElement;
      // Grow only: reallocating the drawing buffer for every view of another size would be slow.
      if (canvas.width < width || canvas.height < height) {
        renderer.setSize(Math.max(canvas.width, width), Math.max(canvas.height, height), false);
      }
      renderer.setViewport(0, 0, width, height);
      renderer.setScissor(0, 0, width, height);
      cubeScene.prepare(state);
      renderer.render(cubeScene.scene, cubeScene.camera);
      // WebGL's origin is bottom left: the viewport is the bottom `height` rows of the drawing buffer.
      target.context.clearRect(0, 0, width, height);
      target.context.drawImage(canvas, 0, canvas.height - height, width, height, 0, 0, width, height);
      return 'drawn';
    },
    release() {
      if (!holders.delete(holder)) return;
      waiting.delete(holder);
      if (holders.size > 0) return;
      // A task later, unless a view holds it again by then (a remount does so in the same task).
      clearTimeout(releaseTimer);
      releaseTimer = setTimeout(() => {
        releaseTimer = undefined;
        if (holders.size === 0 && gpu) disposeGpu(gpu);
      }, 0);
    },
  };
}

/** How many views hold the shared renderer now. For tests and diagnostics. */
export function sharedRendererHolderCount(): number {
  return holders.size;
}
