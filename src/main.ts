/** The page: wires the store, the cube, the panel and the URL together. ?embed shows the cube alone; ?readonly locks it. */

import { mountArcball } from './app';
import { createRotationStore } from './store';
import { connectCopyLink, connectFullViewLink, connectUrlState } from './ui/share';
import styles from './ui/styles.css?inline';

const byId = <T extends HTMLElement>(id: string): T => {
  const el = document.getElementById(id);
  if (!el) throw new Error(`index.html has no element #${id}.`);
  return el as T;
};

const params = new URLSearchParams(location.search);
const embed = params.has('embed');
const readonly = params.has('readonly');

const style = document.createElement('style');
style.textContent = styles;
document.head.append(style);
document.documentElement.classList.toggle('embed', embed);

const store = createRotationStore();
connectUrlState(store, { notice: byId('link-notice') });
mountArcball(store, {
  viewRoot: byId('view'),
  ...(embed ? {} : { panelRoot: byId('panel') }),
  readonly,
});
if (embed) {
  const fullView = byId<HTMLAnchorElement>('full-view');
  fullView.hidden = false;
  connectFullViewLink(fullView, store);
} else {
  connectCopyLink(byId<HTMLButtonElement>('copy-link'), byId('copy-status'), store);
}
