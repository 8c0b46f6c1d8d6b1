/**
 * "Copy as code": the current rotation as a snippet for a chosen library (src/text/code.ts), shown in a <pre> and
 * copied at full precision. Follows the rotation and the conventions, at most once per animation frame.
 */

import type { ConventionsStore, RotationStore, Store } from '../store';
import { CODE_TARGETS, rotationAsCode, type CodeTarget } from '../text/code';
import { copyText } from './clipboard';
import { element, watchWindow } from './dom';

export function connectCodeExport(
  root: HTMLElement,
  store: RotationStore,
  conventions: ConventionsStore,
  { dragging }: { readonly dragging?: Store<boolean> } = {},
): () => void {
  const controller = new AbortController();
  const { signal } = controller;
  const select = element(
    'select',
    { name: 'code.target' },
    ...CODE_TARGETS.map((t) => element('option', { value: t.value }, t.label)),
  );
  const copy = element('button', { type: 'button', class: 'secondary' }, 'Copy');
  copy.setAttribute('aria-label', 'Copy the code');
  const status = element('p', { class: 'form-status', role: 'status' });
  const code = element('code');
  const fallback = element('textarea', { class: 'copy-fallback', readonly: '', rows: '6', 'aria-label': 'The code, to copy by hand' });
  fallback.hidden = true;
  const section = element(
    'section',
    { class: 'rep code-export', 'aria-label': 'Copy as code' },
    element('h2', {}, 'Copy as code'),
    element('div', { class: 'form-actions' }, element('label', { class: 'setting' }, element('span', { class: 'setting-legend' }, 'Library'), select), copy),
    element('pre', { class: 'code-snippet' }, code),
    fallback,
    status,
  );
  root.replaceChildren(section);

  let frame = 0;
  // Out of the window during a drag, the snippet waits for the drag to end (see PanelOptions.dragging).
  const visibility = watchWindow([section], () => schedule());
  const refresh = () => {
    frame = 0;
    if (dragging?.get() && !visibility.inWindow(section)) return;
    const text = rotationAsCode(select.value as CodeTarget, store.get(), conventions.get());
    if (code.textContent !== text) code.textContent = text;
  };
  const schedule = () => {
    if (frame === 0) frame = requestAnimationFrame(refresh);
  };
  select.addEventListener('change', refresh, { signal });
  copy.addEventListener(
    'click',
    () => {
      refresh();
      const label = CODE_TARGETS.find((t) => t.value === select.value)!.label;
      void copyText(code.textContent ?? '', 'The code', { status, fallback }, `Copied the ${label} code.`);
    },
    { signal },
  );
  const unsubscribers = [
    store.listen(() => {
      status.textContent = '';
      schedule();
    }),
    conventions.listen(schedule),
    dragging?.listen(schedule) ?? (() => {}),
  ];
  refresh();
  return () => {
    unsubscribers.forEach((unsubscribe) => unsubscribe());
    visibility.disconnect();
    controller.abort();
    if (frame !== 0) cancelAnimationFrame(frame);
    root.replaceChildren();
  };
}
