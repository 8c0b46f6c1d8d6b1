/**
 * The form panel: one form per representation, the unit choice and Reset. Every field shows the store's rotation;
 * a form writes to the store only when all its fields are valid, and otherwise shows why in its alert and keeps
 * what the user typed.
 */

import { IDENTITY_QUAT, matrixToQuat, nearestRotation, quatToEuler, quatToMatrix, type Mat3, type Quat } from '../math';
import type { RotationStore } from '../store';
import { formatDisplay, parseNumber } from '../text/numbers';
import { MATRIX_FIELD_NAMES, REPRESENTATIONS, fromRadians, type AngleUnit, type Representation } from '../text/forms';

interface FormView {
  readonly representation: Representation;
  readonly form: HTMLFormElement;
  readonly inputs: readonly HTMLInputElement[];
  readonly labels: readonly HTMLElement[];
  readonly alert: HTMLElement;
}

function element<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  props: Partial<Record<string, string>> = {},
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [key, value] of Object.entries(props)) if (value !== undefined) el.setAttribute(key, value);
  el.append(...children);
  return el;
}

function unitSuffix(unit: AngleUnit): string {
  return unit === 'deg' ? ' (°)' : ' (rad)';
}

function buildForm(representation: Representation): FormView {
  const { id, title, convention, fields } = representation;
  const alert = element('div', { role: 'alert', class: 'form-error' });
  alert.hidden = true;
  const labels: HTMLElement[] = [];
  const inputs = fields.map((field) => {
    const input = element('input', {
      name: field.name,
      type: 'text',
      inputmode: 'decimal',
      autocomplete: 'off',
      spellcheck: 'false',
    });
    return input;
  });
  const fieldRows = fields.map((field, i) => {
    const text = element('span', { class: 'field-label' }, field.label);
    labels.push(text);
    return element('label', { class: 'field' }, text, inputs[i]!);
  });
  const form = element(
    'form',
    { class: `rep rep-${id}`, 'aria-label': title, novalidate: '' },
    element('h2', {}, title),
    element('p', { class: 'convention' }, convention),
    element('div', { class: `fields fields-${id}` }, ...fieldRows),
    element('div', { class: 'form-actions' }, element('button', { type: 'submit' }, 'Apply')),
    alert,
  );
  return { representation, form, inputs, labels, alert };
}

function showError(view: FormView, message: string, extra?: Node): void {
  view.alert.replaceChildren(element('span', {}, message));
  if (extra) view.alert.append(' ', extra);
  view.alert.hidden = false;
  view.inputs.forEach((input) => input.setAttribute('aria-invalid', 'true'));
}

function clearError(view: FormView): void {
  view.alert.replaceChildren();
  view.alert.hidden = true;
  view.inputs.forEach((input) => input.removeAttribute('aria-invalid'));
}

function hasError(view: FormView): boolean {
  return !view.alert.hidden;
}

/** The typed numbers, or a RangeError naming the first bad field. */
function readNumbers(view: FormView): number[] {
  return view.inputs.map((input, i) => parseNumber(input.value, view.representation.fields[i]!.label));
}

export interface PanelOptions {
  /** Makes the fields read-only and disables every button (for ?readonly and the element's readonly). */
  readonly readonly?: boolean;
}

export function connectPanel(root: HTMLElement, store: RotationStore, options: PanelOptions = {}): () => void {
  const controller = new AbortController();
  const { signal } = controller;
  const views = REPRESENTATIONS.map(buildForm);
  const eulerView = views.find((v) => v.representation.id === 'euler')!;
  const matrixView = views.find((v) => v.representation.id === 'matrix')!;

  const unitChoice = element(
    'fieldset',
    { class: 'units' },
    element('legend', {}, 'Angle unit (Euler angles, axis angle)'),
    ...(['deg', 'rad'] as const).map((unit) =>
      element(
        'label',
        {},
        element('input', { type: 'radio', name: 'units', value: unit, ...(unit === 'deg' ? { checked: '' } : {}) }),
        unit === 'deg' ? ' degrees' : ' radians',
      ),
    ),
  );
  const unit = (): AngleUnit =>
    (unitChoice.querySelector<HTMLInputElement>('input[name="units"]:checked')?.value as AngleUnit | undefined) ?? 'deg';

  const secondSolution = element('output', { class: 'second-solution', 'aria-label': 'Second solution' });
  const gimbalNotice = element('p', { class: 'gimbal-notice', role: 'note' });
  eulerView.form.insertBefore(
    element('p', { class: 'solution-line' }, 'Second solution (same rotation): ', secondSolution),
    eulerView.alert,
  );
  eulerView.form.insertBefore(gimbalNotice, eulerView.alert);
  const matrixStatus = element('p', { class: 'form-status', role: 'status' });
  matrixView.form.append(matrixStatus);

  const reset = element('button', { type: 'button', class: 'reset' }, 'Reset');
  root.replaceChildren(unitChoice, ...views.map((v) => v.form), element('div', { class: 'panel-actions' }, reset));

  const show = (view: FormView, q: Quat) => {
    const values = view.representation.show(q, unit());
    view.inputs.forEach((input, i) => (input.value = formatDisplay(values[i]!)));
  };
  const showEulerExtras = (q: Quat) => {
    const { solutions, gimbalLock } = quatToEuler(q);
    const u = unit();
    const symbol = u === 'deg' ? '°' : ' rad';
    const fmt = (rad: number) => `${formatDisplay(fromRadians(rad, u))}${symbol}`;
    const [, second] = solutions;
    secondSolution.value = `φ = ${fmt(second.phi)}, θ = ${fmt(second.theta)}, ψ = ${fmt(second.psi)}`;
    gimbalNotice.hidden = !gimbalLock;
    if (gimbalLock) {
      const up = solutions[0].theta > 0;
      const combined = up ? solutions[0].phi - solutions[0].psi : solutions[0].phi + solutions[0].psi;
      gimbalNotice.textContent =
        `Gimbal lock: θ = ${up ? '+' : '−'}90°, so the turns by φ and by ψ are about the same axis and only ` +
        `φ ${up ? '−' : '+'} ψ = ${fmt(combined)} is determined. It is shown with φ = 0; any φ with ψ to match is the same rotation.`;
    }
  };
  const refreshLabels = () => {
    const suffix = unitSuffix(unit());
    views.forEach((view) =>
      view.representation.fields.forEach((field, i) => {
        view.labels[i]!.textContent = field.isAngle ? field.label + suffix : field.label;
      }),
    );
  };

  /** Every form without a pending error shows the rotation; `force` also overwrites the ones with errors. */
  const refresh = (force = false) => {
    const q = store.get();
    for (const view of views) {
      if (force) clearError(view);
      if (!hasError(view)) show(view, q);
    }
    showEulerExtras(q);
  };

  for (const view of views) {
    view.form.addEventListener(
      'submit',
      (event) => {
        event.preventDefault();
        matrixStatus.textContent = '';
        let numbers: number[];
        let q: Quat;
        try {
          numbers = readNumbers(view);
        } catch (error) {
          if (!(error instanceof RangeError)) throw error;
          showError(view, error.message);
          return;
        }
        try {
          q = view.representation.read(numbers, unit());
        } catch (error) {
          if (!(error instanceof RangeError)) throw error;
          // Nine numbers that are not a rotation: offer the closest one that is.
          showError(view, error.message, view === matrixView ? nearestButton(numbers as unknown as Mat3) : undefined);
          return;
        }
        clearError(view);
        store.set(q);
        // The store does not notify when the rotation is unchanged; the form still shows its normalized values.
        show(view, store.get());
      },
      { signal },
    );
  }

  const nearestButton = (typed: Mat3) => {
    const button = element('button', { type: 'button', class: 'nearest' }, 'Use nearest rotation');
    button.addEventListener('click', () => {
      const nearest = nearestRotation(typed);
      clearError(matrixView);
      store.set(matrixToQuat(nearest));
      show(matrixView, store.get());
      matrixStatus.textContent = describeChange(typed, quatToMatrix(store.get()));
    }, { signal });
    return button;
  };

  reset.addEventListener(
    'click',
    () => {
      matrixStatus.textContent = '';
      store.set(IDENTITY_QUAT);
      refresh(true);
    },
    { signal },
  );
  unitChoice.addEventListener(
    'change',
    () => {
      refreshLabels();
      refresh();
    },
    { signal },
  );

  if (options.readonly) {
    views.forEach((view) => {
      view.inputs.forEach((input) => (input.readOnly = true));
      view.form.querySelectorAll('button').forEach((button) => (button.disabled = true));
    });
    reset.disabled = true;
  }

  refreshLabels();
  const unsubscribe = store.listen(() => refresh());
  refresh(true);

  return () => {
    unsubscribe();
    controller.abort();
    root.replaceChildren();
  };
}

/** "Applied the nearest rotation: the largest change is r12, by 0.02." */
function describeChange(typed: Mat3, applied: Mat3): string {
  let worst = 0;
  for (let i = 1; i < 9; i++) {
    if (Math.abs(applied[i]! - typed[i]!) > Math.abs(applied[worst]! - typed[worst]!)) worst = i;
  }
  const change = Math.abs(applied[worst]! - typed[worst]!);
  return `Applied the nearest rotation: the largest change is ${MATRIX_FIELD_NAMES[worst]!.slice(7)}, by ${change.toPrecision(3)}.`;
}
