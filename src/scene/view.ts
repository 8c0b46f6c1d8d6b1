/**
 * The cube view: in `container`, one interactive element (the surface: focus, pointer and keys go to it) holding the
 * drawing (a canvas the shared renderer puts there and may swap), the letters of the world axes and of the cube's own,
 * the legend and the arcball circles shown while dragging. It is also what the teaching tools draw with: a rotation
 * shown instead of the store's (show), a turn's axis and arc (setTurn), the overlays (setOverlays); all of it is
 * this view's own draw state, passed to the shared scene with each frame.
 *
 * Draws only when what it shows changes, at most once per animation frame. The container carries
 * data-quaternion="w,x,y,z" (the store's rotation, full precision) for tests and course pages; while the view draws
 * another rotation (an animation, an Euler stage held) also data-shown-quaternion (the rotation of its last frame),
 * and data-animating="true" while that moves. The surface's accessible description says the store's rotation in words.
 */

import type { Quat } from '../math';
import type { RotationStore } from '../store';
import type { MotionTurn } from '../ui/motion';
import type { TeachingView, ViewOverlays } from '../ui/teaching';
import { formatNumberList } from '../text/numbers';
import { createAxisLabels, createBodyAxisLabels, type Box } from './axisLabels';
import { rotationInWords } from './rotationWords';
import { holdSharedRenderer } from './sharedRenderer';

export interface CubeView extends TeachingView {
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
export const NO_WEBGL_MESSAGE = 'The cube cannot be drawn here: this browser has no WebGL.';
/** Added where a panel is shown with the view (not in ?embed, nor in an element without `panel`). */
export const NO_WEBGL_FORMS_MESSAGE = 'The forms still convert the rotation.';

let nextId = 0;

export function connectView(
  container: HTMLElement,
  store: RotationStore,
  { readonly = false, withForms = false } = {},
): CubeView {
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

  const labels = createAxisLabels();
  const bodyLabels = createBodyAxisLabels();
  const circles = createArcballCircles();
  const message = document.createElement('p');
  message.className = 'view-message';
  message.textContent = withForms ? `${NO_WEBGL_MESSAGE} ${NO_WEBGL_FORMS_MESSAGE}` : NO_WEBGL_MESSAGE;
  message.hidden = true;
  surface.append(...labels.elements, ...bodyLabels.elements, circles.element, message, description);
  container.append(surface);

  let cssWidth = 0;
  let cssHeight = 0;
  let laidOut = '';
  let described = '';
  /** The store's rotation the description was made for: made again only when that changes (not as Play moves). */
  let describedFor: Quat | undefined;
  let frame = 0;
  /** What an animation draws instead of the store's rotation. */
  let shownRotation: Quat | undefined;
  let turn: MotionTurn | undefined;
  let overlays: ViewOverlays = { rotationAxis: false, bodyAxes: true };
  labels.setBodyAxes(overlays.bodyAxes);

  /** What the cube's letters keep off: the world letters, the legend, and what the page puts over the view. */
  let keepOff: readonly Box[] = [];
  /** The boxes of the container's children marked `data-over-view` (the embed's "Open full view"), read at a resize. */
  const boxesOverView = (): Box[] => {
    const origin = surface.getBoundingClientRect();
    return [...container.querySelectorAll<HTMLElement>(':scope > [data-over-view]')]
      .filter((el) => !el.hidden)
      .map((el) => {
        const r = el.getBoundingClientRect();
        return { left: r.left - origin.left, top: r.top - origin.top, width: r.width, height: r.height };
      });
  };

  const draw = () => {
    frame = 0;
    const stored = store.get();
    const rotation = shownRotation ?? stored;
    if (shownRotation) container.dataset['shownQuaternion'] = formatNumberList(shownRotation);
    else delete container.dataset['shownQuaternion'];
    if (!describedFor || !sameQuat(stored, describedFor)) {
      describedFor = stored;
      const words = `${rotationInWords(stored)}. ${readonly ? READONLY_VIEW_HELP : VIEW_HELP}`;
      if (words !== described) description.textContent = described = words;
    }
    if (cssWidth === 0 || cssHeight === 0) return;
    const size = `${cssWidth}×${cssHeight}`;
    if (size !== laidOut) {
      laidOut = size;
      labels.layout(cssWidth, cssHeight);
      circles.layout(cssWidth, cssHeight);
      keepOff = [...labels.occupied, ...boxesOverView()];
    }
    const dpr = window.devicePixelRatio || 1;
    const width = Math.max(1, Math.round(cssWidth * dpr));
    const height = Math.max(1, Math.round(cssHeight * dpr));
    const unavailable = renderer.draw({ rotation, overlays, turn, width, height }) === 'unavailable';
    if (unavailable !== !message.hidden) {
      message.hidden = !unavailable;
      surface.classList.toggle('view-no-webgl', unavailable);
    }
    bodyLabels.update(rotation, overlays.bodyAxes && !unavailable, cssWidth, cssHeight, keepOff);
  };
  const invalidate = () => {
    if (frame === 0) frame = requestAnimationFrame(draw);
  };
  const renderer = holdSharedRenderer(surface, invalidate);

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
      surface.classList.toggle('view-dragging', visible);
    },
    show(q, animating) {
      shownRotation = q;
      if (animating) container.dataset['animating'] = 'true';
      else delete container.dataset['animating'];
      invalidate();
    },
    setTurn(next) {
      turn = next;
      invalidate();
    },
    setOverlays(next) {
      if (sameOverlays(overlays, next)) return;
      overlays = next;
      labels.setBodyAxes(overlays.bodyAxes);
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
      delete container.dataset['shownQuaternion'];
      delete container.dataset['animating'];
    },
  };
}

function sameQuat(a: Quat, b: Quat): boolean {
  return a === b || a.every((v, i) => Object.is(v, b[i]));
}

function sameOverlays(a: ViewOverlays, b: ViewOverlays): boolean {
  const sameTarget =
    a.target === b.target || (a.target !== undefined && b.target !== undefined && a.target.every((v, i) => v === b.target![i]));
  return a.rotationAxis === b.rotationAxis && a.bodyAxes === b.bodyAxes && a.gimbal === b.gimbal && sameTarget;
}

const SVG = 'http://www.w3.org/2000/svg';

/**
 * The arcball (radius R = half the smaller side) and, dashed, the r²/2 boundary where sphere turns into sheet: an
 * SVG over the drawing, shown while the surface has the class view-dragging. No frame is drawn to show or hide it.
 */
function createArcballCircles(): { element: SVGSVGElement; layout(width: number, height: number): void } {
  const element = document.createElementNS(SVG, 'svg');
  element.setAttribute('class', 'view-arcball');
  element.setAttribute('aria-hidden', 'true');
  const ball = document.createElementNS(SVG, 'circle');
  ball.setAttribute('class', 'view-arcball-ball');
  const boundary = document.createElementNS(SVG, 'circle');
  boundary.setAttribute('class', 'view-arcball-boundary');
  element.append(ball, boundary);
  return {
    element,
    layout(width, height) {
      const radius = Math.min(width, height) / 2;
      const lineWidth = Math.max(1, radius / 150);
      element.setAttribute('viewBox', `0 0 ${width} ${height}`);
      for (const circle of [ball, boundary]) {
        circle.setAttribute('cx', String(width / 2));
        circle.setAttribute('cy', String(height / 2));
        circle.setAttribute('stroke-width', String(lineWidth));
      }
      ball.setAttribute('r', String(radius - lineWidth / 2));
      boundary.setAttribute('r', String(radius / Math.SQRT2));
      boundary.setAttribute('stroke-dasharray', `${radius / 30} ${radius / 40}`);
    },
  };
}
