/**
 * The page: wires the stores, the cube, the panel, the teaching tools and the URL together. ?embed shows the cube
 * alone; ?readonly locks it; ?forms=euler,quat chooses the forms.
 */

import './ui/styles.css';
import { mountArcball } from './app';
import { createHistory } from './history';
import { createConventionsStore, createRotationStore } from './store';
import { parseFormList, type FormId } from './text/forms';
import { connectConventionsMemory, localStorageIfAllowed } from './ui/conventionsMemory';
import { connectDataEntry } from './ui/data/entry';
import { createRowLink, rowLinkExtension } from './ui/data/rowLink';
import { connectExerciseLink, createExerciseStore, exerciseLinkExtension } from './ui/exercise';
import { connectCopyLink, connectFullViewLink, connectUrlState } from './ui/share';
import { createShowStore, showLinkExtension } from './ui/showOptions';

const byId = <T extends HTMLElement>(id: string): T => {
  const el = document.getElementById(id);
  if (!el) throw new Error(`index.html has no element #${id}.`);
  return el as T;
};

const params = new URLSearchParams(location.search);
const embed = params.has('embed');
const readonly = params.has('readonly');
document.documentElement.classList.toggle('embed', embed);

const rotation = createRotationStore();
const conventions = createConventionsStore();
const show = createShowStore();
const exercise = createExerciseStore();
const rowLink = createRowLink();
const showLink = showLinkExtension(show);
const extensions = [showLink, exerciseLinkExtension(exercise, conventions), rowLinkExtension(rowLink)];
const notice = byId('link-notice');
// Only the full app remembers: an embedded view must not change the app's defaults on that site.
if (!embed) connectConventionsMemory(conventions, localStorageIfAllowed());
connectUrlState(rotation, conventions, { notice, extensions });
// The link's rotation is the exercise's start: undo goes no further back.
const history = createHistory(rotation);

let forms: FormId[] | undefined;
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

mountArcball(
  { rotation, conventions, show, exercise, history },
  {
    viewRoot: byId('view'),
    keyRoot: document,
    ...(embed ? {} : { panelRoot: byId('panel'), toolsRoot: byId('tools') }),
    readonly,
    ...(forms ? { forms } : {}),
  },
);
if (embed) {
  // A course page's frames are one page to a screen reader (and to axe): its landmarks are listed together. The cube's
  // main takes its iframe's title where the page lets it read it (same origin), and is the frame's only landmark.
  const frameTitle = window.frameElement?.getAttribute('title');
  if (frameTitle) byId('page').setAttribute('aria-label', frameTitle);
  byId('view-pane').removeAttribute('aria-label');
  const fullView = byId<HTMLAnchorElement>('full-view');
  fullView.hidden = false;
  connectFullViewLink(fullView, rotation, conventions);
} else {
  connectCopyLink(
    { button: byId<HTMLButtonElement>('copy-link'), status: byId('copy-status'), fallback: byId<HTMLInputElement>('copy-link-text') },
    rotation,
    conventions,
    extensions,
  );
  connectExerciseLink(
    {
      make: byId<HTMLButtonElement>('make-exercise'),
      setStart: byId<HTMLButtonElement>('set-exercise-start'),
      status: byId('copy-status'),
      fallback: byId<HTMLInputElement>('copy-link-text'),
    },
    rotation,
    conventions,
    { exercise, extra: () => showLink.write() },
  );
  // The data feature (a separate chunk) loads when the Data section is opened or a file is dropped on the page.
  connectDataEntry(
    { toggle: byId<HTMLButtonElement>('data-toggle'), root: byId('data'), timelineRoot: byId('timeline'), viewRoot: byId('view'), dropTarget: document },
    { rotation, conventions, history, rowLink },
  );
}
