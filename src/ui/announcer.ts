/**
 * Saying things to screen readers without flooding them: one polite live region, visually hidden, and the rotation
 * said in words once a change settles (after a drag ends, an Apply, a burst of keys), not on every pointer move.
 */

import type { Quat } from '../math';
import type { RotationStore } from '../store';
import { element } from './dom';

export interface Announcer {
  /** Says `text` once (politely: after what the screen reader is saying). */
  announce(text: string): void;
  dispose(): void;
}

export function connectAnnouncer(container: HTMLElement): Announcer {
  const region = element('div', { class: 'visually-hidden', 'aria-live': 'polite', 'aria-atomic': 'true' });
  container.append(region);
  let timer: ReturnType<typeof setTimeout> | undefined;
  return {
    announce(text) {
      // Emptied first, so the same words said twice are said twice.
      region.textContent = '';
      clearTimeout(timer);
      timer = setTimeout(() => (region.textContent = text), 50);
    },
    dispose() {
      clearTimeout(timer);
      region.remove();
    },
  };
}

/** How long the rotation must stay unchanged (and no drag be under way) before it is said. */
export const SETTLE_MS = 600;

export interface RotationAnnouncements {
  /** A drag (or another continuous change) started or ended: nothing is said until it ends. */
  setBusy(busy: boolean): void;
  dispose(): void;
}

export function connectRotationAnnouncements(
  store: RotationStore,
  announcer: Announcer,
  inWords: (q: Quat) => string,
): RotationAnnouncements {
  let busy = false;
  let pending = false;
  let timer: ReturnType<typeof setTimeout> | undefined;
  const sayLater = () => {
    clearTimeout(timer);
    timer = setTimeout(() => {
      if (busy) return;
      pending = false;
      announcer.announce(`Rotation: ${inWords(store.get())}.`);
    }, SETTLE_MS);
  };
  const unsubscribe = store.listen(() => {
    pending = true;
    sayLater();
  });
  return {
    setBusy(next) {
      busy = next;
      if (!busy && pending) sayLater();
    },
    dispose() {
      unsubscribe();
      clearTimeout(timer);
    },
  };
}
