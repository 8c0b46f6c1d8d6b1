/**
 * The init script the harness adds to every page it measures (page.addInitScript runs it before any of the page's
 * own scripts). It wraps the WebGL draw calls and the ways to read WebGL pixels back, on the prototypes, so it sees
 * them for every canvas (in shadow roots too), whatever the renderer does:
 *   - a draw call is any call of drawArrays, drawElements, drawArraysInstanced, drawElementsInstanced,
 *     drawRangeElements (WebGL 1 and 2), the ANGLE_instanced_arrays variants, and the WEBGL_multi_draw calls (one
 *     multi-draw call counts as one call);
 *   - a frame's draw calls (and readbacks) are those made from the first one after a frame until the next
 *     requestAnimationFrame callback (a rendering opportunity) begins;
 *   - a readback is a copy of WebGL pixels back to the page: readPixels, drawImage or createImageBitmap with a canvas
 *     that has a WebGL context as the source (the browser's own readbacks, e.g. for software compositing, are not
 *     seen: they are not calls of the page);
 *   - a shader program is a linkProgram call (with software WebGL, each costs the GPU process a compile that the
 *     first frame waits for);
 *   - the first frame is the first rAF callback after the first draw call: the browser has begun the next frame, so
 *     the frame holding the first drawing has been produced. Times are performance.now(): ms since navigation start.
 * It must stay self-contained: Playwright sends its source text to the page.
 */

/** What the page did in one frame. */
export interface FrameRecord {
  draws: number;
  /** Copies of WebGL pixels back to the page: readPixels, and drawImage with a WebGL canvas as the source. */
  readbacks: number;
}

export interface BenchState {
  /** ms since navigation start of the first draw call, or −1. */
  firstDrawMs: number;
  /** ms since navigation start of the first rAF callback after the first draw call, or −1. */
  firstFrameMs: number;
  /** Each finished frame that had a draw call or a readback, oldest first (the harness clears it). */
  frames: FrameRecord[];
  /** All draw calls so far. */
  draws: number;
  /** linkProgram calls so far, and by the first frame (−1 before it): each is a shader program to compile. */
  programs: number;
  programsByFirstFrame: number;
  /** Resolves after `count` animation frames (with the page's original requestAnimationFrame). */
  waitFrames(count: number): Promise<void>;
}

declare global {
  interface Window {
    __uiBench: BenchState;
  }
}

export function instrumentDrawCalls(): void {
  const now = performance.now.bind(performance);
  const raf = window.requestAnimationFrame.bind(window);
  let frame: FrameRecord | undefined;
  const state: BenchState = {
    firstDrawMs: -1,
    firstFrameMs: -1,
    frames: [],
    draws: 0,
    programs: 0,
    programsByFirstFrame: -1,
    waitFrames: (count) =>
      new Promise<void>((resolve) => {
        const step = (left: number) => (left === 0 ? resolve() : raf(() => step(left - 1)));
        step(count);
      }),
  };
  window.__uiBench = state;

  const current = (): FrameRecord => {
    if (!frame) {
      const record: FrameRecord = { draws: 0, readbacks: 0 };
      frame = record;
      raf(() => {
        state.frames.push(record);
        frame = undefined;
      });
    }
    return frame;
  };
  const onDraw = () => {
    state.draws++;
    if (state.firstDrawMs < 0) {
      state.firstDrawMs = now();
      raf(() => {
        state.firstFrameMs = now();
        state.programsByFirstFrame = state.programs;
      });
    }
    current().draws++;
  };
  const onReadback = () => {
    current().readbacks++;
  };

  type Callable = (...args: unknown[]) => unknown;
  const wrap = (target: object, names: readonly string[], before: (args: unknown[]) => void) => {
    const record = target as Record<string, unknown>;
    for (const name of names) {
      const original = record[name];
      if (typeof original !== 'function') continue;
      record[name] = function (this: unknown, ...args: unknown[]) {
        before(args);
        return (original as Callable).apply(this, args);
      };
    }
  };
  const DRAWS = ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced', 'drawRangeElements'];
  const EXTENSION_DRAWS: Record<string, readonly string[]> = {
    ANGLE_instanced_arrays: ['drawArraysInstancedANGLE', 'drawElementsInstancedANGLE'],
    WEBGL_multi_draw: [
      'multiDrawArraysWEBGL',
      'multiDrawElementsWEBGL',
      'multiDrawArraysInstancedWEBGL',
      'multiDrawElementsInstancedWEBGL',
    ],
    WEBGL_multi_draw_instanced_base_vertex_base_instance: [
      'multiDrawArraysInstancedBaseInstanceWEBGL',
      'multiDrawElementsInstancedBaseVertexBaseInstanceWEBGL',
    ],
    WEBGL_draw_instanced_base_vertex_base_instance: [
      'drawArraysInstancedBaseInstanceWEBGL',
      'drawElementsInstancedBaseVertexBaseInstanceWEBGL',
    ],
  };
  const wrapped = new WeakSet<object>();
  for (const context of [window.WebGLRenderingContext, window.WebGL2RenderingContext]) {
    if (!context) continue;
    wrap(context.prototype, DRAWS, onDraw);
    wrap(context.prototype, ['readPixels'], onReadback);
    wrap(context.prototype, ['linkProgram'], () => void state.programs++);
    const getExtension = context.prototype.getExtension as Callable;
    (context.prototype as unknown as Record<string, unknown>)['getExtension'] = function (this: unknown, name: string) {
      const extension = getExtension.call(this, name);
      const names = EXTENSION_DRAWS[name];
      if (extension && typeof extension === 'object' && names && !wrapped.has(extension)) {
        wrapped.add(extension);
        wrap(extension, names, onDraw);
      }
      return extension;
    };
  }

  // Canvases that have a WebGL context: drawing one into a 2D canvas reads its pixels back from the GPU.
  const webglCanvases = new WeakSet<object>();
  for (const canvasClass of [window.HTMLCanvasElement, window.OffscreenCanvas]) {
    if (!canvasClass) continue;
    const getContext = canvasClass.prototype.getContext as Callable;
    (canvasClass.prototype as unknown as Record<string, unknown>)['getContext'] = function (this: object, ...args: unknown[]) {
      const context = getContext.apply(this, args);
      if (context && /^(experimental-)?webgl2?$/.test(String(args[0]))) webglCanvases.add(this);
      return context;
    };
  }
  for (const context2d of [window.CanvasRenderingContext2D, window.OffscreenCanvasRenderingContext2D]) {
    if (!context2d) continue;
    wrap(context2d.prototype, ['drawImage'], (args) => {
      if (typeof args[0] === 'object' && args[0] !== null && webglCanvases.has(args[0])) onReadback();
    });
  }
  const createImageBitmap = window.createImageBitmap.bind(window) as Callable;
  (window as unknown as Record<string, unknown>)['createImageBitmap'] = (...args: unknown[]) => {
    if (typeof args[0] === 'object' && args[0] !== null && webglCanvases.has(args[0])) onReadback();
    return createImageBitmap(...args);
  };
}
