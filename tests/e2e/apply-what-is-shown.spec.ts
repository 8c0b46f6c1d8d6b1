/**
 * What the forms show can be applied as it is. Over 25 seeded random rotations (and a few hard ones), for every form,
 * through the page's own formatting and parsing:
 *  - Apply on a form left as shown (or retyped as shown) changes nothing, bit for bit (data-quaternion);
 *  - the shown text typed into the form at another rotation is accepted (never refused), and gives the shown
 *    rotation to within what 6 decimals carry.
 */

import type { Page } from '@playwright/test';
import { FIELDS, FORMS, openApp, type FormId } from './support/app';
import { expect, test } from './support/fixtures';
import { hamilton, quatAbout, rotationDistance, type Quat4 } from '../support/rotation';
import { seededRandom } from '../support/random';


/** Uniform random rotations (Shoemake, Graphics Gems III: uniform random rotations). */
function randomRotations(count: number, seed: number): Quat4[] {
  const random = seededRandom(seed);
  return Array.from({ length: count }, () => {
    const [u1, u2, u3] = [random(), random(), random()];
    const a = Math.sqrt(1 - u1);
    const b = Math.sqrt(u1);
    return [a * Math.sin(2 * Math.PI * u2), a * Math.cos(2 * Math.PI * u2), b * Math.sin(2 * Math.PI * u3), b * Math.cos(2 * Math.PI * u3)];
  });
}

const HARD: Quat4[] = [
  [1, 0, 0, 0],
  [0, 1, 0, 0], // 180° about x
  quatAbout([0, 0, 1], 179.9999999),
  quatAbout([0.6, 0, 0.8], 1e-7),
  // Gimbal lock: Euler (30, 90, 10) = qz(10°) ⊗ qy(90°) ⊗ qx(30°).
  hamilton(quatAbout([0, 0, 1], 10), hamilton(quatAbout([0, 1, 0], 90), quatAbout([1, 0, 0], 30))),
];

const ROTATIONS = [...randomRotations(25, 20261214), ...HARD];

interface Problem {
  rotation: string;
  form: FormId;
  what: string;
}

/**
 * For each rotation: set it by the link (#q=…), then for each form press Apply as shown, then retyped as shown;
 * then, from the identity (Reset), type every form's shown text and Apply each. Runs in the page (hundreds of applies), with
 * the forms found by their accessible names and the fields by their input names.
 */
async function applyAsShown(
  page: Page,
  rotations: readonly Quat4[],
): Promise<{ problems: Problem[]; typed: { rotation: string; form: FormId; before: string; after: string }[] }> {
  return page.evaluate(
    async ({ rotations, forms, fields }) => {
      const problems: Problem[] = [];
      const typed: { rotation: string; form: FormId; before: string; after: string }[] = [];
      // The panel refreshes its fields in the next animation frame; Apply itself acts at once.
      const frame = () => new Promise((resolve) => requestAnimationFrame(resolve));
      const view = document.querySelector<HTMLElement>('[data-quaternion]')!;
      const formNamed = (name: string) => document.querySelector<HTMLFormElement>(`form[aria-label="${name}"]`)!;
      const button = (root: ParentNode, text: string) => [...root.querySelectorAll('button')].find((b) => b.textContent === text)!;
      const inputs = (id: FormId) => fields[id].map((name) => formNamed(forms[id]).querySelector<HTMLInputElement>(`input[name="${name}"]`)!);
      const alertShown = (id: FormId) => {
        const alert = formNamed(forms[id]).querySelector<HTMLElement>('[role="alert"]')!;
        return alert.hidden ? null : alert.textContent;
      };
      const type = (id: FormId, texts: readonly string[]) =>
        inputs(id).forEach((input, i) => {
          input.value = texts[i]!;
          input.dispatchEvent(new Event('input', { bubbles: true }));
        });
      const apply = (id: FormId) => button(formNamed(forms[id]), 'Apply').click();
      const ids = Object.keys(forms) as FormId[];
      for (const q of rotations) {
        const rotation = q.join(',');
        const changed = new Promise((resolve) => window.addEventListener('hashchange', resolve, { once: true }));
        // From no fragment, so the new one always differs from the app's own and fires hashchange.
        history.replaceState(history.state, '', location.pathname + location.search);
        location.hash = `#q=${rotation}`;
        await changed;
        await frame();
        const exact = view.dataset['quaternion']!;
        const shown = Object.fromEntries(ids.map((id) => [id, inputs(id).map((input) => input.value)])) as Record<FormId, string[]>;
        for (const id of ids) {
          apply(id);
          if (view.dataset['quaternion'] !== exact) problems.push({ rotation, form: id, what: `Apply as shown: ${exact} → ${view.dataset['quaternion']}` });
          if (alertShown(id)) problems.push({ rotation, form: id, what: `Apply as shown refused: ${alertShown(id)}` });
          type(id, shown[id]);
          apply(id);
          if (view.dataset['quaternion'] !== exact) problems.push({ rotation, form: id, what: `Retyped as shown: ${exact} → ${view.dataset['quaternion']}` });
        }
        // From the identity, each form typed as shown at q and applied in turn, within one task (so no refresh of
        // the fields comes between).
        button(document, 'Reset').click();
        await frame();
        for (const id of ids) type(id, shown[id]);
        for (const id of ids) {
          apply(id);
          const refused = alertShown(id);
          if (refused) problems.push({ rotation, form: id, what: `the shown text [${shown[id].join(', ')}] typed in was refused: ${refused}` });
          else typed.push({ rotation, form: id, before: exact, after: view.dataset['quaternion']! });
        }
      }
      return { problems, typed };
    },
    { rotations, forms: FORMS, fields: FIELDS },
  );
}

test('every form, applied as shown, changes nothing bit for bit, and its shown text is accepted anywhere', async ({ page }) => {
  test.setTimeout(90_000);
  // A small cube: each rotation redraws it, and that is most of the time here.
  await page.setViewportSize({ width: 360, height: 640 });
  await openApp(page);
  const { problems, typed } = await applyAsShown(page, ROTATIONS);
  for (const { rotation, form, before, after } of typed) {
    // 6 decimals carry each number to 5e-7; the matrix is then made orthonormal (a few 1e-7 more).
    const distance = rotationDistance(before.split(',').map(Number), after.split(',').map(Number));
    if (!(distance <= 2e-6)) problems.push({ rotation, form, what: `the shown text typed in gives ${after}, ${distance} from ${before}` });
  }
  expect(problems).toEqual([]);
  expect(typed.length, 'every rotation and form was typed in').toBe(ROTATIONS.length * 5);
});
