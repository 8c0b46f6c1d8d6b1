/**
 * Sharing: the rotation and its settings in the URL fragment (kept current with history.replaceState, so a drag adds
 * no history entries), the link read at start and on hashchange, "Copy link", and the embed's "Open full view" link.
 */

import type { ConventionsStore, RotationStore } from '../store';
import { DEFAULT_CONVENTIONS, type Conventions } from '../text/conventions';
import { formatLink, parseLink } from '../text/link';
import { copyText } from './clipboard';

/** A feature that keeps its own state in the link (show=, target-…=, row=, …). */
export interface LinkExtension {
  /** The parameter names it reads. */
  readonly keys: readonly string[];
  /**
   * Takes the link's values of its keys (all of them, present or not); returns what it could not read. Numbers in them
   * are in `linkConventions`: the link's own settings, the defaults where it gives none (like its rotation), not the
   * settings the app remembers.
   */
  read(params: ReadonlyMap<string, string>, linkConventions: Conventions): string[];
  /** Its parameters as they should be written now ('' writes a bare key). */
  write(): (readonly [string, string])[];
  /** Calls `listener` when what write() returns may have changed; returns the unsubscribe function. */
  listen(listener: () => void): () => void;
}

/**
 * Reads one link parameter, if the link has it: `read` takes its value and throws RangeError for a bad one, whose
 * message goes to `problems` (the rest of the link still applies).
 */
export function readLinkParam(
  params: ReadonlyMap<string, string>,
  key: string,
  read: (value: string) => void,
  problems: string[],
): void {
  const value = params.get(key);
  if (value === undefined) return;
  try {
    read(value);
  } catch (error) {
    if (!(error instanceof RangeError)) throw error;
    problems.push(error.message);
  }
}

export interface UrlStateOptions {
  /** Shows what in a link could not be read (plain text). */
  readonly notice: HTMLElement;
  readonly extensions?: readonly LinkExtension[];
}

/** Browsers throttle (Chrome) or refuse (Safari) more than ~100 history updates in a few seconds; a drag makes more. */
const URL_UPDATE_INTERVAL_MS = 250;

/** The link fragment for the current state. */
function currentFragment(store: RotationStore, conventions: ConventionsStore, extensions: readonly LinkExtension[]): string {
  return formatLink(store.get(), conventions.get(), extensions.flatMap((e) => e.write()));
}

export function connectUrlState(
  store: RotationStore,
  conventions: ConventionsStore,
  { notice, extensions = [] }: UrlStateOptions,
): () => void {
  const controller = new AbortController();
  const otherKeys = new Set(extensions.flatMap((e) => e.keys));
  let timer: ReturnType<typeof setTimeout> | undefined;
  const writeHash = () => {
    timer = undefined;
    const hash = currentFragment(store, conventions, extensions);
    if (location.hash !== hash) history.replaceState(history.state, '', hash);
  };
  // At most one update per interval, and always the latest state at its end.
  const scheduleWrite = () => {
    timer ??= setTimeout(writeHash, URL_UPDATE_INTERVAL_MS);
  };
  const applyHash = (atStart: boolean) => {
    if (location.hash === currentFragment(store, conventions, extensions)) return; // our own link
    const link = parseLink(location.hash, otherKeys);
    if (Object.keys(link.conventions).length > 0) conventions.set({ ...conventions.get(), ...link.conventions });
    const linkConventions = { ...DEFAULT_CONVENTIONS, ...link.conventions };
    const problems = [...link.problems, ...extensions.flatMap((e) => e.read(link.params, linkConventions))];
    if (link.rotation) store.set(link.rotation);
    notice.hidden = problems.length === 0;
    if (problems.length > 0) {
      const rest = link.rotationRefused
        ? atStart
          ? ' Starting from no rotation (the identity) instead.'
          : ' Keeping the rotation shown.'
        : ' The rest of the link was used.';
      notice.textContent = `${problems.join(' ')}${rest}`;
    }
    // Also rewrites a fragment in another form (or a refused one) as #q=…
    clearTimeout(timer);
    writeHash();
  };
  applyHash(true);
  const unsubscribers = [
    store.listen(() => {
      notice.hidden = true; // what it said is about an earlier rotation
      scheduleWrite();
    }),
    conventions.listen(scheduleWrite),
    ...extensions.map((e) => e.listen(scheduleWrite)),
  ];
  window.addEventListener('hashchange', () => applyHash(false), { signal: controller.signal });
  return () => {
    unsubscribers.forEach((unsubscribe) => unsubscribe());
    controller.abort();
    clearTimeout(timer);
  };
}

/** The link to this page at the current state (not location.href, which may lag by an update interval). */
export function linkTo(
  store: RotationStore,
  conventions: ConventionsStore,
  { keepQuery, extensions = [] }: { keepQuery: boolean; extensions?: readonly LinkExtension[] },
): string {
  const url = new URL(location.href);
  if (!keepQuery) url.search = '';
  url.hash = currentFragment(store, conventions, extensions);
  return url.href;
}

export interface CopyLinkParts {
  readonly button: HTMLButtonElement;
  /** role="status": says whether it worked; cleared when the rotation changes. */
  readonly status: HTMLElement;
  /** A read-only field where the link is shown, selected, when the clipboard cannot be written. */
  readonly fallback: HTMLInputElement;
}

/** "Copy link": copies the link to the current rotation and says in `status` whether it worked. */
export function connectCopyLink(
  { button, status, fallback }: CopyLinkParts,
  store: RotationStore,
  conventions: ConventionsStore,
  extensions: readonly LinkExtension[] = [],
): () => void {
  const controller = new AbortController();
  button.addEventListener(
    'click',
    () => {
      const link = linkTo(store, conventions, { keepQuery: true, extensions });
      void copyText(link, 'The link', { status, fallback }, 'Link copied: it opens this exact rotation.');
    },
    { signal: controller.signal },
  );
  const unsubscribe = store.listen(() => {
    status.textContent = '';
    fallback.hidden = true;
  });
  return () => {
    controller.abort();
    unsubscribe();
  };
}

/** Keeps `link` pointing at the full app (no ?embed, no ?readonly) at the current state. */
export function connectFullViewLink(link: HTMLAnchorElement, store: RotationStore, conventions: ConventionsStore): () => void {
  const update = () => {
    link.href = linkTo(store, conventions, { keepQuery: false });
  };
  const unsubscribers = [store.subscribe(update), conventions.listen(update)];
  return () => unsubscribers.forEach((unsubscribe) => unsubscribe());
}
