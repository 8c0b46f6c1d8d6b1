/**
 * The app remembers the last conventions in localStorage (a link's settings, applied after, win).
 */

import type { ConventionsStore } from '../store';
import type { Conventions } from '../text/conventions';
import { IDENTITY_QUAT } from '../math';
import { formatLink, parseLink } from '../text/link';

const KEY = 'arcball.conventions';

/**
 * Reads the remembered conventions into `conventions` and keeps writing them. `storage` is undefined where the page
 * may not use it (a sandboxed iframe, some privacy modes): then nothing is remembered.
 */
export function connectConventionsMemory(conventions: ConventionsStore, storage: Storage | undefined): () => void {
  if (!storage) return () => {};
  const saved = storage.getItem(KEY);
  if (saved !== null) {
    // Stored in the link's own words, and read the same way: a bad or old value is ignored, not trusted.
    const remembered = parseLink(saved).conventions;
    conventions.set({ ...conventions.get(), ...remembered });
  }
  return conventions.listen((c: Conventions) => {
    const settings = formatLink(IDENTITY_QUAT, c).replace(/^#q=[^&]*&?/, '#');
    if (settings === '#') storage.removeItem(KEY);
    else storage.setItem(KEY, settings);
  });
}

/** localStorage, or undefined where reading it throws (SecurityError in sandboxed frames and some privacy modes). */
export function localStorageIfAllowed(): Storage | undefined {
  try {
    return window.localStorage;
  } catch (error) {
    if (error instanceof DOMException) return undefined;
    throw error;
  }
}
