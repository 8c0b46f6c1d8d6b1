/**
 * "Turn by" (a group of controls, not one of the rotation forms): composes a turn Δ with the current rotation q, about the fixed world axes (q ← Δ ⊗ q: Δ comes after q)
 * or about the cube's own turned axes (q ← q ⊗ Δ: Δ comes first, in the body frame); ±90° buttons for each axis,
 * so that "x then y" against "y then x" is a two-click experiment; and "Invert", q ← q*.
 */

import { axisAngleToQuat, quatConjugate, quatMultiply, type Quat, type Vec3 } from '../math';
import type { ConventionsStore, RotationStore } from '../store';
import { toRadians } from '../text/conventions';
import { unitSuffix } from '../text/forms';
import { parseNumber } from '../text/numbers';
import { element, radioGroup } from './dom';

export type TurnFrame = 'world' | 'body';

/** Δ applied to q in `frame`: world q ← Δ ⊗ q; body q ← q ⊗ Δ. */
export function composeTurn(q: Quat, delta: Quat, frame: TurnFrame): Quat {
  return frame === 'world' ? quatMultiply(delta, q) : quatMultiply(q, delta);
}

const AXES: Readonly<Record<'x' | 'y' | 'z', Vec3>> = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };

export const TURN_EXPLANATION =
  'World: about the fixed axes, after the rotation so far (Δ·R). Body: about the cube’s own turned axes (R·Δ). ' +
  'The two differ because rotations do not commute: try +90° x then +90° y, and the other way round.';

export function connectTurnForm(
  root: HTMLElement,
  store: RotationStore,
  conventions: ConventionsStore,
  { readonly = false }: { readonly?: boolean } = {},
): () => void {
  const controller = new AbortController();
  const { signal } = controller;
  const input = (name: string, label: string, value: string) => {
    const field = element('input', { name, type: 'text', inputmode: 'decimal', autocomplete: 'off', spellcheck: 'false', value });
    return { field, row: element('label', { class: 'field' }, element('span', { class: 'field-label' }, label), field) };
  };
  const axisSelect = element(
    'select',
    { name: 'turn.axis' },
    ...(['x', 'y', 'z'] as const).map((a) => element('option', { value: a }, a)),
    element('option', { value: 'typed' }, 'the axis typed below'),
  );
  const typed = (['x', 'y', 'z'] as const).map((c) => input(`turn.${c}`, `Axis ${c}`, c === 'z' ? '1' : '0'));
  const angle = input('turn.angle', 'Turn angle', '90');
  const frameChoice = radioGroup(
    'turn.frame',
    'About',
    [
      ['world', 'the fixed world axes'],
      ['body', 'the cube’s own axes'],
    ],
    'world',
  );
  const alert = element('div', { role: 'alert', class: 'form-error', id: `turn-error-${Math.random().toString(36).slice(2)}` });
  alert.hidden = true;
  const quick = element('div', { class: 'form-actions quick-turns' });
  for (const axis of ['x', 'y', 'z'] as const) {
    for (const sign of [1, -1] as const) {
      const button = element('button', { type: 'button', class: 'secondary' }, `${sign > 0 ? '+' : '−'}90° ${axis}`);
      button.setAttribute('aria-label', `${sign > 0 ? 'Plus' : 'Minus'} 90° about ${axis}`);
      button.addEventListener('click', () => turn(axisAngleToQuat(AXES[axis], sign * (Math.PI / 2))), { signal });
      quick.append(button);
    }
  }
  const invert = element('button', { type: 'button', class: 'secondary' }, 'Invert');
  // A group, not a form landmark (a <form> may not take role="group"): the five rotation forms stay the forms.
  const form = element(
    'form',
    { class: 'rep rep-turn', novalidate: '' },
    element(
      'div',
      { role: 'group', 'aria-label': 'Turn by' },
      element('h2', {}, 'Turn by'),
      element('p', { class: 'convention' }, TURN_EXPLANATION),
      element('div', { class: 'settings' }, element('label', { class: 'setting' }, element('span', { class: 'setting-legend' }, 'Axis'), axisSelect), frameChoice),
      element('div', { class: 'fields fields-turn' }, ...typed.map((t) => t.row), angle.row),
      element('div', { class: 'form-actions' }, element('button', { type: 'submit' }, 'Turn'), invert),
      quick,
      alert,
    ),
  );
  root.replaceChildren(form);

  const frame = (): TurnFrame => (form.querySelector<HTMLInputElement>('input[name="turn.frame"]:checked')?.value as TurnFrame) ?? 'world';
  const showTyped = () => typed.forEach((t) => (t.field.disabled = axisSelect.value !== 'typed'));
  const showAngleUnit = () => {
    angle.row.querySelector('.field-label')!.textContent = `Turn angle${unitSuffix(conventions.get())}`;
  };
  const fail = (message: string, fields: HTMLInputElement[]) => {
    alert.textContent = message;
    alert.hidden = false;
    for (const f of [...typed.map((t) => t.field), angle.field]) {
      if (fields.includes(f)) {
        f.setAttribute('aria-invalid', 'true');
        f.setAttribute('aria-describedby', alert.id);
      } else {
        f.removeAttribute('aria-invalid');
        f.removeAttribute('aria-describedby');
      }
    }
  };
  const clear = () => {
    fail('', []);
    alert.hidden = true;
  };
  /** q ← Δ ⊗ q about the world axes, q ⊗ Δ about the cube's own. */
  const turn = (delta: Quat) => {
    if (readonly) return;
    clear();
    store.set(composeTurn(store.get(), delta, frame()));
  };

  form.addEventListener(
    'submit',
    (event) => {
      event.preventDefault();
      let axis: Vec3;
      let angleRad: number;
      const which = axisSelect.value as keyof typeof AXES | 'typed';
      try {
        angleRad = toRadians(parseNumber(angle.field.value, 'The angle'), conventions.get().units);
      } catch (error) {
        if (!(error instanceof RangeError)) throw error;
        return fail(error.message, [angle.field]);
      }
      if (which === 'typed') {
        const values: number[] = [];
        for (const [i, t] of typed.entries()) {
          try {
            values.push(parseNumber(t.field.value, `Axis ${'xyz'[i]}`));
          } catch (error) {
            if (!(error instanceof RangeError)) throw error;
            return fail(error.message, [t.field]);
          }
        }
        axis = values as unknown as Vec3;
      } else {
        axis = AXES[which];
      }
      let delta: Quat;
      try {
        delta = axisAngleToQuat(axis, angleRad);
      } catch (error) {
        if (!(error instanceof RangeError)) throw error;
        return fail(error.message, typed.map((t) => t.field));
      }
      turn(delta);
    },
    { signal },
  );
  invert.addEventListener('click', () => !readonly && store.set(quatConjugate(store.get())), { signal });
  axisSelect.addEventListener('change', showTyped, { signal });
  if (readonly) form.querySelectorAll('button, input, select').forEach((c) => ((c as HTMLInputElement).disabled = true));
  showTyped();
  showAngleUnit();
  const unsubscribe = conventions.listen(showAngleUnit);
  return () => {
    unsubscribe();
    controller.abort();
    root.replaceChildren();
  };
}
