/**
 * The cube view: a 2D canvas in `container` that shows the store's rotation, drawn by the shared renderer.
 * Draws only when the rotation, the size or the drag overlay changes, at most once per animation frame.
 * The container carries data-quaternion="w,x,y,z" (full precision) for tests and course pages.
 */

import type { RotationStore } from '../store';
import { formatNumberList } from '../text/numbers';
import { holdSharedRenderer } from './sharedRenderer';

export interface CubeView {
  readonly canvas: HTMLCanvasElement;
  /** Shows or hides the arcball circles drawn while dragging. */
  setDragOverlay(visible: boolean): void;
  dispose(): void;
}

export const CANVAS_LABEL = 'Cube view. Drag to turn the cube; or focus it and use the arrow keys (5° a press, 1° with Shift).';
export const READONLY_CANVAS_LABEL = 'Cube view (read-only): it shows the rotation, and cannot be turned here.';

export function connectView(container: HTMLElement, store: RotationStore, { readonly = false } = {}): CubeView {
  const controller = new AbortController();
  const canvas = document.createElement('canvas');
  canvas.className = 'arcball-canvas';
  canvas.tabIndex = readonly ? -1 : 0;
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', readonly ? READONLY_CANVAS_LABEL : CANVAS_LABEL);
  canvas.classList.toggle('readonly', readonly);
  container.append(canvas);
  const context = canvas.getContext('2d');
  if (!context) throw new Error('This browser cannot draw into a canvas (2D context unavailable).');

  let cssWidth = 0;
  let cssHeight = 0;
  let overlay = false;
  let frame = 0;

  const draw = () => {
    frame = 0;
    const dpr = window.devicePixelRatio || 1;
    const width = Math.max(1, Math.round(cssWidth * dpr));
    const height = Math.max(1, Math.round(cssHeight * dpr));
    if (cssWidth === 0 || cssHeight === 0) return;
    if (canvas.width !== width || canvas.height !== height) {
      canvas.width = width;
      canvas.height = height;
    }
    renderer.draw({ context, width, height }, store.get());
    if (overlay) drawArcballCircles(context, width, height);
  };
  const invalidate = () => {
    if (frame === 0) frame = requestAnimationFrame(draw);
  };
  const renderer = holdSharedRenderer(invalidate);

  const resizeObserver = new ResizeObserver(([entry]) => {
    if (!entry) return;
    cssWidth = entry.contentRect.width;
    cssHeight = entry.contentRect.height;
    invalidate();
  });
  resizeObserver.observe(canvas);
  // devicePixelRatio changes (zoom, another screen) do not always resize the element.
  const watchPixelRatio = () => {
    matchMedia(`(resolution: ${window.devicePixelRatio}dppx)`).addEventListener(
      'change',
      () => {
        invalidate();
        watchPixelRatio();
      },
      { once: true, signal: controller.signal },
    );
  };
  watchPixelRatio();

  const unsubscribe = store.subscribe((q) => {
    container.dataset['quaternion'] = formatNumberList(q);
    invalidate();
  });

  return {
    canvas,
    setDragOverlay(visible) {
      if (visible === overlay) return;
      overlay = visible;
      invalidate();
    },
    dispose() {
      unsubscribe();
      controller.abort();
      resizeObserver.disconnect();
      if (frame !== 0) cancelAnimationFrame(frame);
      renderer.release();
      canvas.remove();
      delete container.dataset['quaternion'];
    },
  };
}

/** The arcball (radius R = half the smaller side) and, fainter, the r²/2 boundary where sphere turns into sheet. */
function drawArcballCircles(context: CanvasRenderingContext2D, width: number, height: number): void {
  const radius = Math.min(width, height) / 2;
  context.save();
  context.lineWidth = Math.max(1, radius / 150);
  context.strokeStyle = 'rgba(40, 60, 120, 0.55)';
  context.beginPath();
  context.arc(width / 2, height / 2, radius - context.lineWidth / 2, 0, 2 * Math.PI);
  context.stroke();
  context.setLineDash([radius / 30, radius / 40]);
  context.strokeStyle = 'rgba(40, 60, 120, 0.3)';
  context.beginPath();
  context.arc(width / 2, height / 2, radius / Math.SQRT2, 0, 2 * Math.PI);
  context.stroke();
  context.restore();
}
