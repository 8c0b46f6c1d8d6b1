/**
 * Undo and Redo: two buttons (disabled when there is nothing to do) and the shortcuts Ctrl+Z, Ctrl+Shift+Z and
 * Ctrl+Y (⌘ on macOS), except in a text field, where they stay the field's own undo.
 */

import type { History } from '../history';
import { element } from './dom';

export interface HistoryButtons {
  readonly undo: HTMLButtonElement;
  readonly redo: HTMLButtonElement;
}

export function createHistoryButtons(): HistoryButtons {
  return {
    undo: element('button', { type: 'button', class: 'secondary', 'aria-keyshortcuts': 'Control+Z Meta+Z' }, 'Undo'),
    redo: element('button', { type: 'button', class: 'secondary', 'aria-keyshortcuts': 'Control+Shift+Z Control+Y Meta+Shift+Z' }, 'Redo'),
  };
}

const isTextField = (target: EventTarget | null): boolean =>
  target instanceof HTMLTextAreaElement ||
  (target instanceof HTMLInputElement && !['button', 'checkbox', 'radio', 'range', 'submit', 'reset'].includes(target.type)) ||
  (target instanceof HTMLElement && target.isContentEditable);

/** Wires the buttons; the shortcuts work for key presses inside `keyRoot` (the page, or an element's shadow root). */
export function connectHistoryControls(buttons: HistoryButtons, history: History, keyRoot: Document | ShadowRoot): () => void {
  const controller = new AbortController();
  const { signal } = controller;
  buttons.undo.addEventListener('click', () => history.undo(), { signal });
  buttons.redo.addEventListener('click', () => history.redo(), { signal });
  const unsubscribe = history.state.subscribe(({ canUndo, canRedo }) => {
    buttons.undo.disabled = !canUndo;
    buttons.redo.disabled = !canRedo;
  });
  keyRoot.addEventListener(
    'keydown',
    (event) => {
      const e = event as KeyboardEvent;
      if (!(e.ctrlKey || e.metaKey) || e.altKey || isTextField(e.composedPath()[0] ?? e.target)) return;
      const key = e.key.toLowerCase();
      if (key === 'z' && !e.shiftKey) history.undo();
      else if ((key === 'z' && e.shiftKey) || key === 'y') history.redo();
      else return;
      e.preventDefault();
    },
    { signal },
  );
  return () => {
    unsubscribe();
    controller.abort();
  };
}
