/**
 * The cube view: in `container`, one interactive element (the surface: focus, pointer and keys go to it) holding the
 * drawing, the world axes' letters and the legend. Draws only when the rotation, the size or the drag overlay
 * changes, at most once per animation frame. The container carries data-quaternion="w,x,y,z" (full precision) for
 * tests and course pages; the surface's accessible description says the rotation in words.
 */

import type { RotationStore } from '../store';
import { formatNumberList } from '../text/numbers';
import { createAxisLabels } from './axisLabels';
import { rotationInWords } from './rotationWords';
import { holdSharedRenderer } from './sharedRenderer';

export interface CubeView {
  /** The element the user drags and focuses (role application, or img when read-only). */
  readonly canvas: HTMLElement;
  /** Shows or hides the arcball circles drawn while dragging. */
  setDragOverlay(visible: boolean): void;
  dispose(): void;
}

export const VIEW_NAME = 'Cube view';
export const READONLY_VIEW_NAME = 'Cube view (read-only)';
export const VIEW_ROLE_DESCRIPTION = '3D rotation control';
export const VIEW_HELP = 'Drag to turn it, or use the arrow keys: 5° a press, 1° with Shift.';
export const READONLY_VIEW_HELP = 'It shows the rotation, and cannot be turned here.';
export const NO_WEBGL_MESSAGE =
  'The cube cannot be drawn here: this browser has no WebGL. The rotation still works, and the forms still convert it.';

let nextId = 0;

export function connectView(container: HTMLElement, store: RotationStore, { readonly = false } = {}): CubeView {
  const controller = new AbortController();
  const surface = document.createElement('div');
  surface.className = 'arcball-canvas';
  surface.classList.toggle('readonly', readonly);
  if (!readonly) surface.tabIndex = 0;
  surface.setAttribute('role', readonly ? 'img' : 'application');
  if (!readonly) surface.setAttribute('aria-roledescription', VIEW_ROLE_DESCRIPTION);
  surface.setAttribute('aria-label', readonly ? READONLY_VIEW_NAME : VIEW_NAME);
  const description = document.createElement('span');
  description.id = `arcball-view-description-${++nextId}`;
  description.hidden = true;
  surface.setAttribute('aria-describedby', description.id);

  const canvas = document.createElement('canvas');
  canvas.className = 'view-drawing';
  const context = canvas.getContext('2d');
  if (!context) throw new Error('This browser cannot draw into a canvas (2D context unavailable).');
  const labels = createAxisLabels();
  const message = document.createElement('p');
  message.className = 'view-message';
  message.textContent = NO_WEBGL_MESSAGE;
  message.hidden = true;
  surface.append(canvas, ...labels.elements, message, description);
  container.append(surface);

  let cssWidth = 0;
  let cssHeight = 0;
  let laidOut = '';
  let described = '';
  let overlay = false;
  let frame = 0;

  const draw = () => {
    frame = 0;
    const rotation = store.get();
    const words = `${rotationInWords(rotation)}. ${readonly ? READONLY_VIEW_HELP : VIEW_HELP}`;
    if (words !== described) description.textContent = described = words;
    if (cssWidth === 0 || cssHeight === 0) return;
    const size = `${cssWidth}×${cssHeight}`;
    if (size !== laidOut) {
      laidOut = size;
      labels.layout(cssWidth, cssHeight);
    }
    const dpr = window.devicePixelRatio || 1;
    const width = Math.max(1, Math.round(cssWidth * dpr));
    const height = Math.max(1, Math.round(cssHeight * dpr));
    if (canvas.width !== width || canvas.height !== height) {
      canvas.width = width;
      canvas.height = height;
    }
    const result = renderer.draw({ context }, { rotation, width, height });
    const unavailable = result === 'unavailable';
    if (unavailable !== !message.hidden) {
      message.hidden = !unavailable;
      surface.classList.toggle('view-no-webgl', unavailable);
    }
    if (result === 'drawn' && overlay) drawArcballCircles(context, width, height);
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
  resizeObserver.observe(surface);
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
    canvas: surface,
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
      surface.remove();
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
