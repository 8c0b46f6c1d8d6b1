/**
 * The single source of truth for one app instance or one embedded element: the current rotation, as a unit
 * quaternion in canonical form (w ≥ 0), and beside it the conventions it is written in. Every representation is
 * derived from the two on read. Small on purpose (after nanostores): get, set, listen, subscribe.
 */

import { IDENTITY_QUAT, quatCanonical, quatNormalize, type Quat } from './math';
import { DEFAULT_CONVENTIONS, type Conventions } from './text/conventions';

export interface Store<T> {
  get(): T;
  /** Listeners are called only when the value differs from the current one. */
  set(value: T): void;
  /** Calls `listener` on every change; returns the unsubscribe function. */
  listen(listener: (value: T) => void): () => void;
  /** Like listen, but also calls `listener` at once with the current value. */
  subscribe(listener: (value: T) => void): () => void;
}

/**
 * A store of one value. `prepare` turns what is set into what is kept (and may throw, which changes nothing);
 * `same` decides whether that is a change.
 */
export function createStore<T>(
  initial: T,
  { prepare = (v: T) => v, same = Object.is }: { prepare?: (value: T) => T; same?: (a: T, b: T) => boolean } = {},
): Store<T> {
  let current = prepare(initial);
  const listeners = new Set<(value: T) => void>();
  const store: Store<T> = {
    get: () => current,
    set(value) {
      const next = prepare(value);
      if (same(next, current)) return;
      current = next;
      // A copy, so a listener that unsubscribes (or subscribes) during the call does not disturb this round.
      for (const listener of [...listeners]) listener(current);
    },
    listen(listener) {
      // A wrapper per call, so the same function subscribed twice needs two unsubscribes, as expected.
      const entry = (value: T) => listener(value);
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

export type RotationListener = (rotation: Quat) => void;

/**
 * The rotation: set(q) keeps q/‖q‖ in canonical form; it throws RangeError (and changes nothing) on a zero or
 * non-finite q, or on anything that is not 4 numbers.
 */
export type RotationStore = Store<Quat>;

export function createRotationStore(initial: Quat = IDENTITY_QUAT): RotationStore {
  return createStore<Quat>(initial, {
    prepare: (q) => quatCanonical(quatNormalize(q)),
    same: (a, b) => a[0] === b[0] && a[1] === b[1] && a[2] === b[2] && a[3] === b[3],
  });
}

/** The conventions the rotation is read and shown in (see src/text/conventions.ts). */
export type ConventionsStore = Store<Conventions>;

export function createConventionsStore(initial: Conventions = DEFAULT_CONVENTIONS): ConventionsStore {
  return createStore<Conventions>(initial, {
    prepare: (c) => ({ eulerSequence: c.eulerSequence, units: c.units, quatOrder: c.quatOrder, matrixMeaning: c.matrixMeaning }),
    same: (a, b) =>
      a.eulerSequence === b.eulerSequence && a.units === b.units && a.quatOrder === b.quatOrder &&
      a.matrixMeaning === b.matrixMeaning,
  });
}
