/**
 * Turning the cube with the pointer (Holroyd's arcball) and with the arrow keys. Writes only to the store.
 * The screen frame is the world frame (camera looking down −z), so rotations are composed on the left:
 * q = normalize(arcballRotation(m0, m1) ⊗ q_start), always from the drag's start, so a drag never drifts.
 */

import { arcballPoint, arcballRotation, axisAngleToQuat, quatMultiply, type Quat, type Vec3 } from '../math';
import type { RotationStore } from '../store';

export interface ArcballOptions {
  /** Called with true when a drag starts and false when it ends (the view draws the arcball circles). */
  onDragChange?: (dragging: boolean) => void;
  /**
   * Called with true at the first arrow key of a burst and false once no key has come for KEY_BURST_MS (undo takes a
   * burst as one step).
   */
  onKeyBurstChange?: (active: boolean) => void;
}

/** Arrow keys less than this apart are one burst. */
export const KEY_BURST_MS = 500;

export interface ArcballControls {
  /** Ends a drag under way where it is (as if released) and a burst of keys. */
  cancel(): void;
  dispose(): void;
}

export const KEY_STEP_DEG = 5;
export const KEY_FINE_STEP_DEG = 1;

/** Arrow key → the screen axis it turns about, matching a drag in that direction. */
const KEY_AXES: Readonly<Record<string, Vec3>> = {
  ArrowRight: [0, 1, 0],
  ArrowLeft: [0, -1, 0],
  ArrowUp: [-1, 0, 0],
  ArrowDown: [1, 0, 0],
};

/**
 * The arcball point under a pointer at (clientX, clientY): x = (px − cx)/R, y = (cy − py)/R, with (cx, cy) the
 * canvas centre and R half its smaller CSS side; r = 1.
 */
export function pointerToArcball(canvas: HTMLElement, clientX: number, clientY: number): Vec3 {
  const rect = canvas.getBoundingClientRect();
  const radius = Math.min(rect.width, rect.height) / 2;
  const x = (clientX - (rect.left + rect.width / 2)) / radius;
  const y = (rect.top + rect.height / 2 - clientY) / radius;
  return arcballPoint(x, y, 1);
}

export function connectArcballControls(
  canvas: HTMLElement,
  store: RotationStore,
  options: ArcballOptions = {},
): ArcballControls {
  const controller = new AbortController();
  const { signal } = controller;
  let drag: { pointerId: number; start: Vec3; startRotation: Quat } | undefined;
  let burst: ReturnType<typeof setTimeout> | undefined;
  const endBurst = () => {
    if (burst === undefined) return;
    clearTimeout(burst);
    burst = undefined;
    options.onKeyBurstChange?.(false);
  };

  const endDrag = (event: PointerEvent) => {
    if (drag?.pointerId !== event.pointerId) return;
    drag = undefined;
    options.onDragChange?.(false);
  };

  canvas.addEventListener(
    'pointerdown',
    (event) => {
      if (drag || (event.pointerType === 'mouse' && event.button !== 0)) return;
      canvas.setPointerCapture(event.pointerId);
      canvas.focus({ preventScroll: true });
      drag = {
        pointerId: event.pointerId,
        start: pointerToArcball(canvas, event.clientX, event.clientY),
        startRotation: store.get(),
      };
      options.onDragChange?.(true);
      event.preventDefault();
    },
    { signal },
  );
  canvas.addEventListener(
    'pointermove',
    (event) => {
      if (drag?.pointerId !== event.pointerId) return;
      const current = pointerToArcball(canvas, event.clientX, event.clientY);
      store.set(quatMultiply(arcballRotation(drag.start, current), drag.startRotation));
    },
    { signal },
  );
  canvas.addEventListener('pointerup', endDrag, { signal });
  canvas.addEventListener('pointercancel', endDrag, { signal });
  canvas.addEventListener('lostpointercapture', endDrag, { signal });

  canvas.addEventListener(
    'keydown',
    (event) => {
      const axis = KEY_AXES[event.key];
      if (!axis || event.altKey || event.ctrlKey || event.metaKey) return;
      event.preventDefault();
      if (burst === undefined) options.onKeyBurstChange?.(true);
      else clearTimeout(burst);
      burst = setTimeout(endBurst, KEY_BURST_MS);
      const stepRad = ((event.shiftKey ? KEY_FINE_STEP_DEG : KEY_STEP_DEG) * Math.PI) / 180;
      store.set(quatMultiply(axisAngleToQuat(axis, stepRad), store.get()));
    },
    { signal },
  );

  const cancel = () => {
    if (drag) {
      if (canvas.hasPointerCapture(drag.pointerId)) canvas.releasePointerCapture(drag.pointerId);
      drag = undefined;
      options.onDragChange?.(false);
    }
    endBurst();
  };
  return {
    cancel,
    dispose() {
      controller.abort();
      cancel();
    },
  };
}
