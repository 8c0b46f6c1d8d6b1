/**
 * Sharing: the rotation in the URL fragment (kept current with history.replaceState, so a drag adds no history
 * entries), the link read at start and on hashchange, and the "Copy link" button.
 */

import type { RotationStore } from '../store';
import { formatFragment, parseFragment } from './fragment';

export interface UrlStateOptions {
  /** Shows why a link's rotation was refused (plain text). */
  readonly notice: HTMLElement;
}

export function connectUrlState(store: RotationStore, { notice }: UrlStateOptions): () => void {
  const controller = new AbortController();
  const applyHash = () => {
    const result = parseFragment(location.hash);
    notice.hidden = result.kind !== 'error';
    if (result.kind === 'error') {
      notice.textContent = `${result.message} Starting from no rotation (the identity) instead.`;
    } else if (result.kind === 'rotation') {
      store.set(result.rotation);
    }
    // Also rewrites a fragment in another form (or a refused one) as #q=…
    writeHash();
  };
  const writeHash = () => {
    const hash = formatFragment(store.get());
    if (location.hash !== hash) history.replaceState(history.state, '', hash);
  };
  applyHash();
  const unsubscribe = store.listen(writeHash);
  window.addEventListener('hashchange', applyHash, { signal: controller.signal });
  return () => {
    unsubscribe();
    controller.abort();
  };
}

/** The "Copy link" button: copies location.href and says in `status` whether it worked. */
export function connectCopyLink(button: HTMLButtonElement, status: HTMLElement): () => void {
  const controller = new AbortController();
  button.addEventListener(
    'click',
    () => {
      const link = location.href;
      navigator.clipboard.writeText(link).then(
        () => {
          status.textContent = 'Link copied: it opens this exact rotation.';
        },
        (error: unknown) => {
          status.textContent = `Could not copy the link (${error instanceof Error ? error.message : String(error)}). Copy it from the address bar: ${link}`;
        },
      );
    },
    { signal: controller.signal },
  );
  return () => controller.abort();
}

/** Keeps `link` pointing at the full app (no ?embed, no ?readonly) at the current rotation. */
export function connectFullViewLink(link: HTMLAnchorElement, store: RotationStore): () => void {
  return store.subscribe((q) => {
    const url = new URL(location.href);
    url.search = '';
    url.hash = formatFragment(q);
    link.href = url.href;
  });
}
