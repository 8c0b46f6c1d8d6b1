/**
 * Undo and redo for one rotation store. Every change of the store is a step, except that the changes between
 * begin() and end() (a whole drag, a burst of arrow keys, a playback) make one step together. Undo and redo set the
 * store themselves, and those changes are not steps.
 */

import type { Quat } from './math';
import { createStore, type RotationStore, type Store } from './store';

export interface HistoryState {
  readonly canUndo: boolean;
  readonly canRedo: boolean;
}

export interface History {
  undo(): void;
  redo(): void;
  /** Opens a step that may span many changes; nested begin()s need as many end()s. */
  begin(): void;
  end(): void;
  /** canUndo / canRedo, for the buttons. */
  readonly state: Store<HistoryState>;
  dispose(): void;
}

/** At least 100 steps are kept (the oldest go first). */
export const HISTORY_LIMIT = 200;

export function createHistory(store: RotationStore, limit = HISTORY_LIMIT): History {
  const past: Quat[] = [];
  const future: Quat[] = [];
  const state = createStore<HistoryState>(
    { canUndo: false, canRedo: false },
    { same: (a, b) => a.canUndo === b.canUndo && a.canRedo === b.canRedo },
  );
  const publish = () => state.set({ canUndo: past.length > 0, canRedo: future.length > 0 });
  let last = store.get();
  let open = 0;
  let recorded = false;
  let replaying = false;

  const record = (before: Quat) => {
    past.push(before);
    if (past.length > limit) past.shift();
    future.length = 0;
    publish();
  };
  const unsubscribe = store.listen((q) => {
    const before = last;
    last = q;
    if (replaying) return;
    if (open === 0) record(before);
    else if (!recorded) {
      record(before);
      recorded = true;
    }
  });
  const replay = (from: Quat[], to: Quat[]) => {
    const target = from.pop();
    if (!target) return;
    to.push(store.get());
    replaying = true;
    try {
      store.set(target);
    } finally {
      replaying = false;
    }
    // A step still open (a key burst under way) starts afresh: its next change is a new step, after the undo.
    recorded = false;
    publish();
  };

  return {
    undo: () => replay(past, future),
    redo: () => replay(future, past),
    begin() {
      if (open++ === 0) recorded = false;
    },
    end() {
      if (open > 0) open--;
    },
    state,
    dispose: unsubscribe,
  };
}
