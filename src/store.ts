/**
 * The single source of truth for one app instance or one embedded element: the current rotation, as a unit
 * quaternion in canonical form (w ≥ 0). Every other representation is derived from it on read.
 * Small on purpose (after nanostores): get, set, listen, subscribe.
 */

import { IDENTITY_QUAT, quatCanonical, quatNormalize, type Quat } from './math';

export type RotationListener = (rotation: Quat) => void;

export interface RotationStore {
  /** The current rotation: unit, canonical. */
  get(): Quat;
  /**
   * Sets the rotation to q/‖q‖ in canonical form. Throws RangeError (and changes nothing) on a zero or non-finite q.
   * Listeners are called only when the canonical value differs from the current one.
   */
  set(q: Quat): void;
  /** Calls `listener` on every change; returns the unsubscribe function. */
  listen(listener: RotationListener): () => void;
  /** Like listen, but also calls `listener` at once with the current rotation. */
  subscribe(listener: RotationListener): () => void;
}

export function createRotationStore(initial: Quat = IDENTITY_QUAT): RotationStore {
  let current = quatCanonical(quatNormalize(initial));
  const listeners = new Set<RotationListener>();

  const store: RotationStore = {
    get: () => current,
    set(q) {
      const next = quatCanonical(quatNormalize(q));
      if (next.every((v, i) => v === current[i])) return;
      current = next;
      // A copy, so a listener that unsubscribes (or subscribes) during the call does not disturb this round.
      for (const listener of [...listeners]) listener(current);
    },
    listen(listener) {
      // A wrapper per call, so the same function subscribed twice needs two unsubscribes, as expected.
      const entry: RotationListener = (q) => listener(q);
      listeners.add(entry);
      return () => {
        listeners.delete(entry);
      };
    },
    subscribe(listener) {
      const unsubscribe = store.listen(listener);
      listener(current);
      return unsubscribe;
    },
  };
  return store;
}
