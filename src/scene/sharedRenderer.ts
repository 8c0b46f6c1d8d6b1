/**
 * One WebGL renderer and one cube scene for the whole page, whatever the number of views. Browsers keep only about
 * 16 WebGL contexts alive, and a course page may hold 30 cubes, so there is never more than one context.
 *
 * - A view that is alone on its page owns the renderer's canvas: it sits in the view and is drawn straight into.
 * - With two views or more, each shows a 2D canvas of its own: the renderer draws the cube at that view's state, and
 *   the pixels are copied into the view's canvas (a readback, the price of sharing).
 * - When the count crosses between 1 and 2, the view concerned switches in the same task: its last frame is drawn
 *   into the canvas it is about to show, then that canvas takes the old one's place. No blank frame is ever
 *   composited, and only the drawing canvas changes: the view's own element (focus, pointer capture) stays.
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

/** The CSS class of whichever canvas a view shows. */
const DRAWING_CLASS = 'view-drawing';

interface Gpu {
  readonly renderer: WebGLRenderer;
  readonly cubeScene: CubeScene;
  /** The context is lost, and may yet be restored. */
  lost: boolean;
  giveUpTimer: ReturnType<typeof setTimeout> | undefined;
  readonly controller: AbortController;
}

interface Holder {
  /** The element the view's drawing canvas goes in (as its first child). */
  readonly slot: HTMLElement;
  readonly redraw: () => void;
  /** The view's own 2D canvas, made when it first shares. */
  copy: { canvas: HTMLCanvasElement; context: CanvasRenderingContext2D } | undefined;
  /** The state of the frame it shows, to draw again at a switch. */
  last: ViewDrawState | undefined;
  /** The canvas in its slot now. */
  shown: HTMLCanvasElement | undefined;
}

const holders = new Set<Holder>();
/** Holders whose frame is missing because the context was lost: they draw again when there is one. */
const waiting = new Set<Holder>();
let gpu: Gpu | undefined;
/** No WebGL 2 here (found once, for the page's lifetime). */
let unavailable = false;
let releaseTimer: ReturnType<typeof setTimeout> | undefined;

function createGpu(): Gpu | undefined {
  const canvas = document.createElement('canvas');
  canvas.className = DRAWING_CLASS;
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
      // The owner's picture went with the context; shared views keep theirs until they next draw.
      const owner = soleHolder();
      if (owner) waiting.add(owner);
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
      waiting.clear();
      holders.forEach((h) => h.redraw());
    },
    { signal },
  );
  const context = canvas.getContext('webgl2', CONTEXT_ATTRIBUTES);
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
  g.renderer.domElement.remove();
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

/** The view that owns the renderer's canvas: the only one, if there is only one. */
function soleHolder(): Holder | undefined {
  if (holders.size !== 1) return undefined;
  const [only] = holders;
  return only;
}

/** Puts `canvas` in the holder's slot, in place of what was shown there. */
function show(h: Holder, canvas: HTMLCanvasElement): void {
  if (h.shown === canvas && canvas.parentNode === h.slot) return;
  if (h.shown && h.shown.parentNode === h.slot) h.slot.replaceChild(canvas, h.shown);
  else h.slot.prepend(canvas);
  h.shown = canvas;
}

function copyCanvas(h: Holder): { canvas: HTMLCanvasElement; context: CanvasRenderingContext2D } {
  if (!h.copy) {
    const canvas = document.createElement('canvas');
    canvas.className = DRAWING_CLASS;
    const context = canvas.getContext('2d');
    if (!context) throw new Error('This browser cannot draw into a canvas (2D context unavailable).');
    h.copy = { canvas, context };
  }
  return h.copy;
}

/** Renders the cube at `state` into the bottom left state.width × state.height of the renderer's drawing buffer. */
function renderAt(g: Gpu, state: ViewDrawState): void {
  const { renderer, cubeScene } = g;
  const { width, height } = state;
  renderer.setViewport(0, 0, width, height);
  renderer.setScissor(0, 0, width, height);
  cubeScene.prepare(state);
  renderer.render(cubeScene.scene, cubeScene.camera);
}

/** The owner's frame: straight into the renderer's canvas, sized to the view. */
function drawOwned(g: Gpu, h: Holder, state: ViewDrawState): void {
  const { renderer } = g;
  const { width, height } = state;
  const canvas = renderer.domElement;
  if (canvas.width !== width || canvas.height !== height) renderer.setSize(width, height, false);
  renderAt(g, state);
  show(h, canvas);
}

/** A sharing view's frame: drawn in the renderer's canvas (off the page), then copied into the view's own. */
function drawCopied(g: Gpu, h: Holder, state: ViewDrawState): void {
  const { renderer } = g;
  const { width, height } = state;
  const source = renderer.domElement;
  if (source.parentNode) source.remove();
  // Grow only: reallocating the drawing buffer for every view of another size would be slow.
  if (source.width < width || source.height < height) {
    renderer.setSize(Math.max(source.width, width), Math.max(source.height, height), false);
  }
  renderAt(g, state);
  const target = copyCanvas(h);
  if (target.canvas.width !== width || target.canvas.height !== height) {
    target.canvas.width = width;
    target.canvas.height = height;
  } else {
    target.context.clearRect(0, 0, width, height);
  }
  // WebGL's origin is bottom left: the viewport is the bottom `height` rows of the drawing buffer.
  target.context.drawImage(source, 0, source.height - height, width, height, 0, 0, width, height);
  show(h, target.canvas);
}

/** The holder's frame, as its mode shows it: owned while it is the only view, copied while it shares. */
function drawFrame(g: Gpu, h: Holder, state: ViewDrawState): void {
  if (soleHolder() === h) drawOwned(g, h, state);
  else drawCopied(g, h, state);
}

/** Draws the holder's last frame again the way its new mode shows it (a switch), or asks it to draw. */
function redrawForSwitch(h: Holder): void {
  const g = gpu;
  if (g && !g.lost && h.last) {
    drawFrame(g, h, h.last);
  } else {
    // Nothing to draw now: never leave the renderer's canvas in a view that no longer owns it.
    if (soleHolder() !== h) show(h, copyCanvas(h).canvas);
    h.redraw();
  }
}

/**
 * What a draw did: 'drawn'; 'waiting' (the context is lost: the view keeps what it shows, and `redraw` is called when
 * there is a context again); 'unavailable' (this browser has no WebGL).
 */
export type DrawResult = 'drawn' | 'waiting' | 'unavailable';

export interface SharedRendererHandle {
  /** Draws the cube as `state` says (state.width × state.height device pixels) in the view's slot. */
  draw(state: ViewDrawState): DrawResult;
  release(): void;
}

/**
 * Joins the shared renderer. The view's drawing canvas is put in `slot` (as its first child) and may be swapped
 * there at any time; `redraw` is called when the view must draw again (its context came back or was replaced).
 */
export function holdSharedRenderer(slot: HTMLElement, redraw: () => void): SharedRendererHandle {
  clearTimeout(releaseTimer);
  releaseTimer = undefined;
  const holder: Holder = { slot, redraw, copy: undefined, last: undefined, shown: undefined };
  const previousOwner = soleHolder();
  holders.add(holder);
  if (previousOwner) redrawForSwitch(previousOwner); // it shares from now on
  return {
    draw(state) {
      const g = currentGpu();
      if (!g) {
        show(holder, copyCanvas(holder).canvas);
        return 'unavailable';
      }
      if (g.lost) {
        waiting.add(holder);
        return 'waiting';
      }
      drawFrame(g, holder, state);
      holder.last = state;
      return 'drawn';
    },
    release() {
      if (!holders.delete(holder)) return;
      waiting.delete(holder);
      holder.shown?.remove();
      holder.shown = undefined;
      const newOwner = soleHolder();
      if (newOwner) redrawForSwitch(newOwner); // alone from now on: it owns the renderer's canvas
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
