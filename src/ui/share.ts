/**
 * Sharing: the rotation in the URL fragment (kept current with history.replaceState, so a drag adds no history
 * entries), the link read at start and on hashchange, and the "Copy link" button.
 */

import type { RotationStore } from '../store';
import { formatFragment, parseFragment } from '../text/link';

export interface UrlStateOptions {
  /** Shows why a link's rotation was refused (plain text). */
  readonly notice: HTMLElement;
}

/** Browsers throttle (Chrome) or refuse (Safari) more than ~100 history updates in a few seconds; a drag makes more. */
const URL_UPDATE_INTERVAL_MS = 250;

export function connectUrlState(store: RotationStore, { notice }: UrlStateOptions): () => void {
  const controller = new AbortController();
  let timer: ReturnType<typeof setTimeout> | undefined;
  const writeHash = () => {
    timer = undefined;
    const hash = formatFragment(store.get());
    if (location.hash !== hash) history.replaceState(history.state, '', hash);
  };
  // At most one update per interval, and always the latest rotation at its end.
  const scheduleWrite = () => {
    timer ??= setTimeout(writeHash, URL_UPDATE_INTERVAL_MS);
  };
  const applyHash = (atStart: boolean) => {
    const result = parseFragment(location.hash);
    notice.hidden = result.kind !== 'error';
    if (result.kind === 'error') {
      notice.textContent = atStart
        ? `${result.message} Starting from no rotation (the identity) instead.`
        : `${result.message} Keeping the rotation shown.`;
    } else if (result.kind === 'rotation') {
      store.set(result.rotation);
    }
    // Also rewrites a fragment in another form (or a refused one) as #q=…
    clearTimeout(timer);
    writeHash();
  };
  applyHash(true);
  const unsubscribe = store.listen(() => {
    notice.hidden = true; // what it said is about an earlier rotation
    scheduleWrite();
  });
  window.addEventListener('hashchange', () => applyHash(false), { signal: controller.signal });
  return () => {
    unsubscribe();
    controller.abort();
    clearTimeout(timer);
  };
}

/** The link to this page at the store's rotation (not location.href, which may lag by an update interval). */
export function linkTo(store: RotationStore, { keepQuery }: { keepQuery: boolean }): string {
  const url = new URL(location.href);
  if (!keepQuery) url.search = '';
  url.hash = formatFragment(store.get());
  return url.href;
}

/** The "Copy link" button: copies the link to the current rotation and says in `status` whether it worked. */
export function connectCopyLink(button: HTMLButtonElement, status: HTMLElement, store: RotationStore): () => void {
  const controller = new AbortController();
  button.addEventListener(
    'click',
    () => {
      const link = linkTo(store, { keepQuery: true });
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
  return store.subscribe(() => {
    link.href = linkTo(store, { keepQuery: false });
  });
}
