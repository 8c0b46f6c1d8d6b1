/**
 * What the view draws besides the cube: the rotation's axis and angle, the cube's own axes, the gimbal rings of the
 * current Euler sequence. Checkboxes show.axis, show.bodyAxes, show.gimbal; kept in the link as &show=axis,gimbal
 * (the ones shown) and read from the element's show="axis" attribute.
 */

import { createStore, type Store } from '../store';
import { shorten } from '../text/numbers';
import { element } from './dom';
import { readLinkParam, type LinkExtension } from './share';

export interface ShowOptions {
  readonly axis: boolean;
  readonly bodyAxes: boolean;
  readonly gimbal: boolean;
}

export const SHOW_NAMES = ['axis', 'bodyAxes', 'gimbal'] as const;
export type ShowName = (typeof SHOW_NAMES)[number];

/** The cube's own axes are drawn unless a link or attribute says otherwise. */
export const DEFAULT_SHOW: ShowOptions = { axis: false, bodyAxes: true, gimbal: false };

const LABELS: Readonly<Record<ShowName, string>> = {
  axis: 'the rotation’s axis and angle',
  bodyAxes: 'the cube’s own axes x′, y′, z′',
  gimbal: 'gimbal rings of the Euler sequence',
};

export function createShowStore(initial: ShowOptions = DEFAULT_SHOW): Store<ShowOptions> {
  return createStore(initial, { same: (a, b) => SHOW_NAMES.every((n) => a[n] === b[n]) });
}

/** "axis,gimbal" → those shown, the others not. Throws RangeError (naming `what`) for an unknown name. */
export function parseShowList(text: string, what: string): ShowOptions {
  const names = text.split(',').map((n) => n.trim()).filter((n) => n !== '');
  for (const name of names) {
    if (!(SHOW_NAMES as readonly string[]).includes(name)) {
      throw new RangeError(`${what} has "${shorten(name)}", which is not something to show: use ${SHOW_NAMES.join(', ')}.`);
    }
  }
  return { axis: names.includes('axis'), bodyAxes: names.includes('bodyAxes'), gimbal: names.includes('gimbal') };
}

export function formatShowList(show: ShowOptions): string {
  return SHOW_NAMES.filter((n) => show[n]).join(',');
}

/** The checkboxes, kept in step with the store both ways. */
export function connectShowCheckboxes(root: HTMLElement, show: Store<ShowOptions>): () => void {
  const controller = new AbortController();
  const boxes = SHOW_NAMES.map((name) => {
    const box = element('input', { type: 'checkbox', name: `show.${name}` });
    box.addEventListener('change', () => show.set({ ...show.get(), [name]: box.checked }), { signal: controller.signal });
    return { name, box, label: element('label', {}, box, ` ${LABELS[name]}`) };
  });
  root.replaceChildren(
    element('fieldset', { class: 'setting setting-radio show-options' }, element('legend', { class: 'setting-legend' }, 'Show'), ...boxes.map((b) => b.label)),
  );
  const unsubscribe = show.subscribe((s) => boxes.forEach((b) => (b.box.checked = s[b.name])));
  return () => {
    unsubscribe();
    controller.abort();
    root.replaceChildren();
  };
}

/** &show=… in the link: written only when it differs from the default. */
export function showLinkExtension(show: Store<ShowOptions>): LinkExtension {
  return {
    keys: ['show'],
    read(params) {
      const problems: string[] = [];
      readLinkParam(params, 'show', (v) => show.set(parseShowList(v, 'The link’s show=')), problems);
      return problems;
    },
    write() {
      const s = show.get();
      return SHOW_NAMES.every((n) => s[n] === DEFAULT_SHOW[n]) ? [] : [['show', formatShowList(s)]];
    },
    listen: (listener) => show.listen(listener),
  };
}
