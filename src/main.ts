/**
 * The page: wires the stores, the cube, the panel and the URL together. ?embed shows the cube alone; ?readonly
 * locks it; ?forms=euler,quat chooses the forms.
 */

import './ui/styles.css';
import { mountArcball } from './app';
import { createConventionsStore, createRotationStore } from './store';
import { parseFormList } from './text/forms';
import { connectConventionsMemory, localStorageIfAllowed } from './ui/conventionsMemory';
import { connectCopyLink, connectFullViewLink, connectUrlState } from './ui/share';

const byId = <T extends HTMLElement>(id: string): T => {
  const el = document.getElementById(id);
  if (!el) throw new Error(`index.html has no element #${id}.`);
  return el as T;
};

const params = new URLSearchParams(location.search);
const embed = params.has('embed');
const readonly = params.has('readonly');
document.documentElement.classList.toggle('embed', embed);

const store = createRotationStore();
const conventions = createConventionsStore();
const notice = byId('link-notice');
connectConventionsMemory(conventions, localStorageIfAllowed());
connectUrlState(store, conventions, { notice });

let forms;
const formsParam = params.get('forms');
if (formsParam !== null) {
  try {
    forms = parseFormList(formsParam, '?forms=');
  } catch (error) {
    if (!(error instanceof RangeError)) throw error;
    notice.textContent = `${error.message} Showing all five forms.`;
    notice.hidden = false;
  }
}

mountArcball(store, conventions, {
  viewRoot: byId('view'),
  ...(embed ? {} : { panelRoot: byId('panel') }),
  readonly,
  ...(forms ? { forms } : {}),
});
if (embed) {
  const fullView = byId<HTMLAnchorElement>('full-view');
  fullView.hidden = false;
  connectFullViewLink(fullView, store, conventions);
} else {
  connectCopyLink(
    { button: byId<HTMLButtonElement>('copy-link'), status: byId('copy-status'), fallback: byId<HTMLInputElement>('copy-link-text') },
    store,
    conventions,
  );
}
