/**
 * Specification of undo and redo (src/history.ts): each change is one step, a begin()/end() span is one step,
 * undo/redo walk the steps and are not steps themselves, a new change clears redo, and at least 100 steps are kept.
 */

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createHistory } from '../../src/history';
import type { Quat } from '../../src/math';
import { createRotationStore } from '../../src/store';
import { quatAbout } from '../support/rotation';

const turn = (deg: number): Quat => quatAbout([0, 0, 1], deg);
const angleOf = (q: Quat) => Math.round((2 * Math.atan2(q[3], q[0]) * 180) / Math.PI);

describe('steps', () => {
  it('each change is a step: undo walks back, redo forward, and buttons know when there is nothing to do', () => {
    const store = createRotationStore();
    const history = createHistory(store);
    expect(history.state.get()).toEqual({ canUndo: false, canRedo: false });
    store.set(turn(10));
    store.set(turn(20));
    expect(history.state.get()).toEqual({ canUndo: true, canRedo: false });
    history.undo();
    expect(angleOf(store.get())).toBe(10);
    expect(history.state.get()).toEqual({ canUndo: true, canRedo: true });
    history.undo();
    expect(angleOf(store.get())).toBe(0);
    expect(history.state.get()).toEqual({ canUndo: false, canRedo: true });
    history.undo(); // nothing to do: harmless
    expect(angleOf(store.get())).toBe(0);
    history.redo();
    history.redo();
    expect(angleOf(store.get())).toBe(20);
    expect(history.state.get()).toEqual({ canUndo: true, canRedo: false });
  });

  it('the changes between begin() and end() (a whole drag) are one step', () => {
    const store = createRotationStore();
    const history = createHistory(store);
    store.set(turn(5));
    history.begin();
    for (let deg = 6; deg <= 40; deg++) store.set(turn(deg));
    history.end();
    history.undo();
    expect(angleOf(store.get())).toBe(5);
    history.redo();
    expect(angleOf(store.get())).toBe(40);
  });

  it('an undo inside an open step (Ctrl+Z during a key burst) makes the changes after it a new step', () => {
    const store = createRotationStore();
    const history = createHistory(store);
    history.begin();
    store.set(turn(5));
    store.set(turn(10));
    history.undo();
    expect(angleOf(store.get())).toBe(0);
    store.set(turn(15));
    history.end();
    expect(history.state.get()).toEqual({ canUndo: true, canRedo: false });
    history.undo();
    expect(angleOf(store.get())).toBe(0);
  });

  it('a begin()/end() with no change adds no step', () => {
    const store = createRotationStore();
    const history = createHistory(store);
    history.begin();
    history.end();
    expect(history.state.get().canUndo).toBe(false);
  });

  it('a new change after undo clears what could be redone', () => {
    const store = createRotationStore();
    const history = createHistory(store);
    store.set(turn(10));
    history.undo();
    store.set(turn(30));
    expect(history.state.get().canRedo).toBe(false);
    history.undo();
    expect(angleOf(store.get())).toBe(0);
  });

  it('keeps at least 100 steps', () => {
    const store = createRotationStore();
    const history = createHistory(store);
    for (let i = 1; i <= 150; i++) store.set(turn(i));
    for (let i = 0; i < 100; i++) history.undo();
    expect(angleOf(store.get())).toBe(50);
  });

  it('matches a model: any sequence of sets, undos and redos', () => {
    fc.assert(
      fc.property(
        fc.array(fc.oneof(fc.integer({ min: 1, max: 179 }).map((deg) => ({ set: deg })), fc.constant('undo' as const), fc.constant('redo' as const)), { maxLength: 60 }),
        (actions) => {
          const store = createRotationStore();
          const history = createHistory(store);
          const model = { past: [] as number[], now: 0, future: [] as number[] };
          for (const action of actions) {
            if (action === 'undo') {
              history.undo();
              if (model.past.length) [model.future, model.now] = [[...model.future, model.now], model.past.pop()!];
            } else if (action === 'redo') {
              history.redo();
              if (model.future.length) [model.past, model.now] = [[...model.past, model.now], model.future.pop()!];
            } else if (action.set !== model.now) {
              store.set(turn(action.set));
              model.past.push(model.now);
              model.now = action.set;
              model.future = [];
            }
            expect(angleOf(store.get())).toBe(model.now);
          }
        },
      ),
    );
  });
});
