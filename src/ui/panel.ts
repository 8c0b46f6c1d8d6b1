/**
 * The form panel: the conventions, then one form per representation (src/text/forms.ts), in one generic loop.
 * Every field shows the store's rotation in the current conventions, refreshed at most once per animation frame.
 * A form writes to the store only when all its fields can be read; otherwise it says why in its alert, marks the
 * fields at fault and keeps what the user typed. Applying a form unchanged, exactly as shown, changes nothing.
 */

import { IDENTITY_QUAT, type Quat } from '../math';
import type { ConventionsStore, RotationStore, Store } from '../store';
import { CONVENTION_PRESETS, presetOf, type Conventions } from '../text/conventions';
import { FORMS, FormInputError, readText, showText, type Form, type FormId, type Setting } from '../text/forms';
import { findNumbers } from '../text/numbers';
import { exactValues } from '../text/rotationText';
import { copyText } from './clipboard';
import { element, radioGroup, watchWindow } from './dom';

export interface PanelOptions {
  /** Read-only fields and no Apply or Reset (for ?readonly and the element's readonly). */
  readonly readonly?: boolean;
  /** Which forms, in this order (default: all five). */
  readonly forms?: readonly FormId[];
  /** Forms that fold (details/summary), for course pages. */
  readonly compact?: boolean;
  /** Where Reset goes: the identity in the app, the teacher's start in an element. */
  readonly resetRotation?: () => Quat;
  /** Says something to screen readers (a polite live region). */
  readonly announce?: (text: string) => void;
  /**
   * True while a drag turns the cube: forms out of the window then wait until it ends (every pointer move would
   * otherwise lay out the whole panel again, for fields nobody sees).
   */
  readonly dragging?: Store<boolean>;
}

interface FormView {
  readonly form: Form;
  readonly element: HTMLFormElement;
  readonly fieldsBox: HTMLElement;
  readonly rows: ReadonlyMap<string, { row: HTMLLabelElement; label: HTMLElement; input: HTMLInputElement }>;
  readonly convention: HTMLElement;
  readonly alert: HTMLElement;
  readonly status: HTMLElement;
  readonly copyFallback: HTMLInputElement;
  readonly notes: Map<string, HTMLElement>;
  /** What the fields were last set to, by input name. */
  readonly displayed: Map<string, string>;
  /** The field order last laid out (input names joined). */
  order: string;
  hasError: boolean;
  /** Edited and not applied: kept until the rotation changes while the focus is elsewhere. */
  dirty: boolean;
  /** The rotation the fields were last set from. */
  shownFor: Quat | undefined;
  /** The conventions they were last set in. */
  shownIn: Conventions | undefined;
  /** The rotation the status message is about; the message goes when the rotation changes. */
  statusFor: Quat | undefined;
}

let panelCount = 0;

function settingControl(setting: Setting, idPrefix: string): HTMLElement {
  if (setting.kind === 'select') {
    const select = element('select', { name: setting.name, id: `${idPrefix}-${setting.name}` });
    for (const option of setting.options) select.append(element('option', { value: String(option.value) }, option.label));
    return element('label', { class: 'setting' }, element('span', { class: 'setting-legend' }, setting.legend), select);
  }
  return radioGroup(
    setting.name,
    setting.legend,
    setting.options.map((option) => [String(option.value), option.label] as const),
  );
}

/** Sets a select or radio group named `name` inside `root` to `value`. */
function syncControl(root: HTMLElement, name: string, value: string): void {
  for (const control of root.querySelectorAll<HTMLInputElement | HTMLSelectElement>(`[name="${name}"]`)) {
    if (control instanceof HTMLSelectElement) {
      if (control.value !== value) control.value = value;
    } else {
      control.checked = control.value === value;
    }
  }
}

const UNIT_SETTING: Setting<'units'> = {
  key: 'units',
  name: 'units',
  legend: 'Angle unit (Euler angles, axis angle)',
  kind: 'radio',
  options: [
    { value: 'deg', label: 'degrees' },
    { value: 'rad', label: 'radians' },
  ],
};

export function connectPanel(
  root: HTMLElement,
  store: RotationStore,
  conventions: ConventionsStore,
  options: PanelOptions = {},
): () => void {
  const controller = new AbortController();
  const { signal } = controller;
  const uid = `arcball-panel-${++panelCount}`;
  const readonly = options.readonly ?? false;
  const announce = options.announce ?? (() => {});
  const forms = (options.forms ?? FORMS.map((f) => f.id)).map((id) => FORMS.find((f) => f.id === id)!);

  // --- Building -------------------------------------------------------------------------------------------
  const presetSelect = element(
    'select',
    { name: 'conventions.preset', id: `${uid}-preset` },
    element('option', { value: 'custom' }, 'Custom (as set in each form)'),
    ...CONVENTION_PRESETS.map((p) => element('option', { value: p.id }, p.label)),
  );
  const conventionsBar = element(
    'div',
    { class: 'conventions', role: 'group', 'aria-label': 'Conventions' },
    element('label', { class: 'setting' }, element('span', { class: 'setting-legend' }, 'Conventions of'), presetSelect),
    settingControl(UNIT_SETTING, uid),
  );

  const views: FormView[] = forms.map((form) => {
    const formId = `${uid}-${form.id}`;
    const alert = element('div', { role: 'alert', class: 'form-error', id: `${formId}-error` });
    alert.hidden = true;
    const rows = new Map<string, { row: HTMLLabelElement; label: HTMLElement; input: HTMLInputElement }>();
    for (const field of form.fields(conventions.get())) {
      const input = element('input', {
        name: field.name,
        type: 'text',
        inputmode: 'decimal',
        autocomplete: 'off',
        spellcheck: 'false',
      });
      input.readOnly = readonly;
      const label = element('span', { class: 'field-label' });
      rows.set(field.name, { row: element('label', { class: 'field' }, label, input), label, input });
    }
    const fieldsBox = element('div', { class: `fields fields-${form.id}` });
    const convention = element('p', { class: 'convention' });
    const status = element('p', { class: 'form-status', role: 'status' });
    const copyFallback = element('input', { class: 'copy-fallback', readonly: '', 'aria-label': `${form.title}: exact values` });
    copyFallback.hidden = true;
    const copy = element('button', { type: 'button', class: 'secondary copy' }, 'Copy');
    copy.setAttribute('aria-label', `Copy the ${form.title.toLowerCase()} at full precision`);
    const actions = element('div', { class: 'form-actions' });
    if (!readonly) actions.append(element('button', { type: 'submit' }, 'Apply'));
    actions.append(copy);
    const formElement = element(
      'form',
      { class: `rep rep-${form.id}`, 'aria-label': form.title, novalidate: '' },
      element('h2', {}, form.title),
      ...(form.settings.length ? [element('div', { class: 'settings' }, ...form.settings.map((s) => settingControl(s, formId)))] : []),
      convention,
      fieldsBox,
      actions,
      copyFallback,
      alert,
      status,
    );
    const view: FormView = {
      form,
      element: formElement,
      fieldsBox,
      rows,
      convention,
      alert,
      status,
      copyFallback,
      notes: new Map(),
      displayed: new Map(),
      order: '',
      hasError: false,
      dirty: false,
      shownFor: undefined,
      shownIn: undefined,
      statusFor: undefined,
    };
    copy.addEventListener(
      'click',
      () => {
        const text = exactValues(form.id, store.get(), conventions.get()).join(', ');
        view.statusFor = store.get();
        void copyText(text, 'The values', { status, fallback: copyFallback }, `Copied at full precision: ${text}`);
      },
      { signal },
    );
    return view;
  });

  const reset = readonly ? undefined : element('button', { type: 'button', class: 'reset secondary' }, 'Reset');
  const formNodes = views.map((view, i) => {
    if (!options.compact) return view.element;
    const fold = element('details', { class: 'rep-fold' }, element('summary', {}, view.form.title), view.element);
    fold.open = i === 0;
    return fold;
  });
  root.replaceChildren(
    conventionsBar,
    ...formNodes,
    ...(reset ? [element('div', { class: 'panel-actions' }, reset)] : []),
  );

  // --- Showing --------------------------------------------------------------------------------------------
  const layOut = (view: FormView, c: Conventions) => {
    const fields = view.form.fields(c);
    const order = fields.map((f) => f.name).join();
    if (order !== view.order) {
      view.fieldsBox.replaceChildren(...fields.map((f) => view.rows.get(f.name)!.row));
      view.order = order;
    }
    for (const field of fields) {
      const { label } = view.rows.get(field.name)!;
      if (label.textContent !== field.label) label.textContent = field.label;
    }
    const text = view.form.convention(c);
    if (view.convention.textContent !== text) view.convention.textContent = text;
    for (const setting of view.form.settings) syncControl(view.element, setting.name, String(c[setting.key]));
  };

  const showError = (view: FormView, error: RangeError) => {
    const fields = view.form.fields(conventions.get());
    const atFault = new Set((error instanceof FormInputError ? error.fields : fields.map((_, i) => i)).map((i) => fields[i]!.name));
    view.alert.replaceChildren(element('span', {}, error.message));
    const repair = error instanceof FormInputError ? error.repair : undefined;
    if (repair && !readonly) {
      const button = element('button', { type: 'button', class: 'secondary nearest' }, repair.label);
      button.addEventListener('click', () => commit(view, repair.apply()), { signal });
      view.alert.append(' ', button);
    }
    view.alert.hidden = false;
    view.hasError = true;
    for (const [name, { input }] of view.rows) {
      if (atFault.has(name)) {
        input.setAttribute('aria-invalid', 'true');
        input.setAttribute('aria-describedby', view.alert.id);
      } else {
        input.removeAttribute('aria-invalid');
        input.removeAttribute('aria-describedby');
      }
    }
  };

  const clearError = (view: FormView) => {
    view.alert.replaceChildren();
    view.alert.hidden = true;
    view.hasError = false;
    for (const { input } of view.rows.values()) {
      input.removeAttribute('aria-invalid');
      input.removeAttribute('aria-describedby');
    }
  };

  const setStatus = (view: FormView, text: string, about: Quat | undefined) => {
    view.status.textContent = text;
    view.statusFor = about;
    view.copyFallback.hidden = true;
  };

  const hasFocus = (view: FormView) => {
    const active = (view.element.getRootNode() as Document | ShadowRoot).activeElement;
    return !!active && view.element.contains(active);
  };
  /** A refused form keeps what was typed; an edited one too, unless another change overtook it while away. */
  const keepsTyping = (view: FormView, q: Quat) =>
    view.hasError || (view.dirty && (hasFocus(view) || view.shownFor === q));

  let gimbalLockShown = false;
  const showValues = (view: FormView, q: Quat, c: Conventions) => {
    if (!keepsTyping(view, q)) {
      view.dirty = false;
      view.shownFor = q;
      view.shownIn = c;
      const texts = showText(view.form, q, c);
      view.form.fields(c).forEach((field, i) => {
        const { input } = view.rows.get(field.name)!;
        if (input.value !== texts[i]) input.value = texts[i]!;
        view.displayed.set(field.name, texts[i]!);
      });
    }
    if (view.statusFor && view.statusFor !== q) setStatus(view, '', undefined);
    const notes = view.form.notes(q, c);
    const seen = new Set<string>();
    for (const note of notes) {
      seen.add(note.id);
      let line = view.notes.get(note.id);
      if (!line) {
        line = element('p', { class: `note note-${note.id}` });
        view.notes.set(note.id, line);
        view.element.insertBefore(line, view.alert);
      }
      if (line.textContent !== note.text) line.textContent = note.text;
      line.hidden = false;
    }
    for (const [id, line] of view.notes) if (!seen.has(id)) line.hidden = true;
    if (view.form.id === 'euler') {
      const lock = notes.find((n) => n.id === 'gimbal-lock');
      if (lock && !gimbalLockShown) announce(lock.text);
      gimbalLockShown = !!lock;
    }
  };

  let frame = 0;
  let relayout = true;
  const refresh = () => {
    frame = 0;
    const q = store.get();
    const c = conventions.get();
    if (relayout) {
      for (const view of views) layOut(view, c);
      syncControl(conventionsBar, UNIT_SETTING.name, c.units);
      presetSelect.value = presetOf(c)?.id ?? 'custom';
      relayout = false;
    }
    const dragging = options.dragging?.get() ?? false;
    for (const view of views) if (!dragging || visibility.inWindow(view.element)) showValues(view, q, c);
  };
  const scheduleRefresh = () => {
    if (frame === 0) frame = requestAnimationFrame(refresh);
  };
  const visibility = watchWindow(views.map((v) => v.element), scheduleRefresh);

  // --- Changing -------------------------------------------------------------------------------------------
  const commit = (view: FormView, result: { rotation: Quat; note?: string }) => {
    for (const other of views) setStatus(other, '', undefined);
    clearError(view);
    view.dirty = false;
    store.set(result.rotation);
    if (result.note) setStatus(view, result.note, store.get());
    // The store does not notify when the rotation is unchanged; the form still shows its normalized values.
    scheduleRefresh();
  };

  for (const view of views) {
    view.element.addEventListener(
      'submit',
      (event) => {
        event.preventDefault();
        if (readonly) return;
        const c = conventions.get();
        const fields = view.form.fields(c);
        const texts = fields.map((f) => view.rows.get(f.name)!.input.value);
        // Exactly what is shown for the current rotation in the current conventions: that rotation, bit for bit (the
        // 6 decimals shown are not). Only if the fields were last set from it: a form kept while another change
        // overtook it shows an older rotation's text.
        const shownNow = view.shownFor === store.get() && view.shownIn === c;
        if (shownNow && texts.every((text, i) => text === view.displayed.get(fields[i]!.name))) {
          clearError(view);
          view.dirty = false;
          return;
        }
        try {
          commit(view, readText(view.form, texts, c));
        } catch (error) {
          if (!(error instanceof RangeError)) throw error;
          showError(view, error);
        }
      },
      { signal },
    );
    view.element.addEventListener(
      'paste',
      (event) => {
        if (readonly || !(event.target instanceof HTMLInputElement) || !view.rows.has(event.target.name)) return;
        const numbers = findNumbers(event.clipboardData?.getData('text/plain') ?? '');
        if (numbers.length < 2) return; // one number: the field's own paste
        event.preventDefault();
        const fields = view.form.fields(conventions.get());
        if (numbers.length !== fields.length) {
          showError(
            view,
            new FormInputError(
              `The pasted text has ${numbers.length} numbers, but the ${view.form.title.toLowerCase()} takes ${fields.length} ` +
                `(${fields.map((f) => f.what).join(', ')}), so nothing was filled in.`,
              [],
            ),
          );
          return;
        }
        clearError(view);
        fields.forEach((field, i) => (view.rows.get(field.name)!.input.value = numbers[i]!));
        view.dirty = true;
        setStatus(view, 'Pasted: press Apply (or Enter) to use these numbers.', undefined);
      },
      { signal },
    );
    view.element.addEventListener(
      'input',
      (event) => {
        if (event.target instanceof HTMLInputElement && view.rows.has(event.target.name)) view.dirty = true;
      },
      { signal },
    );
    for (const setting of view.form.settings) {
      view.element.addEventListener(
        'change',
        (event) => {
          const target = event.target as HTMLInputElement | HTMLSelectElement;
          if (target.name !== setting.name) return;
          conventions.set({ ...conventions.get(), [setting.key]: target.value });
        },
        { signal },
      );
    }
  }

  conventionsBar.addEventListener(
    'change',
    (event) => {
      const target = event.target as HTMLInputElement | HTMLSelectElement;
      if (target === presetSelect) {
        const preset = CONVENTION_PRESETS.find((p) => p.id === presetSelect.value);
        if (preset) conventions.set(preset.conventions);
      } else if (target.name === UNIT_SETTING.name) {
        conventions.set({ ...conventions.get(), units: target.value as Conventions['units'] });
      }
    },
    { signal },
  );

  reset?.addEventListener(
    'click',
    () => {
      for (const view of views) {
        clearError(view);
        setStatus(view, '', undefined);
        view.dirty = false;
      }
      store.set(options.resetRotation?.() ?? IDENTITY_QUAT);
      scheduleRefresh();
    },
    { signal },
  );

  const unsubscribeRotation = store.listen(scheduleRefresh);
  const unsubscribeDragging = options.dragging?.listen(scheduleRefresh) ?? (() => {});
  const unsubscribeConventions = conventions.listen(() => {
    relayout = true;
    scheduleRefresh();
  });
  refresh();

  return () => {
    unsubscribeRotation();
    unsubscribeDragging();
    unsubscribeConventions();
    visibility.disconnect();
    controller.abort();
    if (frame !== 0) cancelAnimationFrame(frame);
    root.replaceChildren();
  };
}
