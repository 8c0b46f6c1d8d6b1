/**
 * The timeline's row in the link (&row=K, the first row 0): the row shown, or, before the data is loaded, the row a
 * link asked for. The link never carries the data itself. Part of the main bundle (connectUrlState needs it at start);
 * the timeline (./timeline.ts, loaded with the data feature) reads `requested` and writes `shown`.
 */

import { createStore, type Store } from '../../store';
import { shorten } from '../../text/numbers';
import { readLinkParam, type LinkExtension } from '../share';

export interface RowLink {
  /** The row the timeline shows while it is active (the store holds that row's rotation), else null. */
  readonly shown: Store<number | null>;
  /** The row a link asked for; the timeline goes there once it has data with that many rows. Every set is heard. */
  readonly requested: Store<number | null>;
}

export function createRowLink(): RowLink {
  return {
    shown: createStore<number | null>(null),
    // A link may ask for the same row again (a hashchange back to it): each set is a request.
    requested: createStore<number | null>(null, { same: () => false }),
  };
}

/** "12" → 12. Throws RangeError (naming `what`) unless it is a whole number ≥ 0. */
export function parseRow(text: string, what: string): number {
  const trimmed = text.trim();
  if (!/^\d+$/.test(trimmed) || !Number.isSafeInteger(Number(trimmed))) {
    throw new RangeError(`${what} is "${shorten(text)}", which is not a row number: use a whole number, 0 for the first row.`);
  }
  return Number(trimmed);
}

/** &row=K: written while the timeline shows a row (or while a link's row waits for its data). */
export function rowLinkExtension(link: RowLink): LinkExtension {
  return {
    keys: ['row'],
    read(params) {
      const problems: string[] = [];
      readLinkParam(params, 'row', (v) => link.requested.set(parseRow(v, 'The link’s row=')), problems);
      return problems;
    },
    write() {
      const row = link.shown.get() ?? link.requested.get();
      return row === null ? [] : [['row', String(row)]];
    },
    listen(listener) {
      const unsubscribers = [link.shown.listen(listener), link.requested.listen(listener)];
      return () => unsubscribers.forEach((unsubscribe) => unsubscribe());
    },
  };
}
