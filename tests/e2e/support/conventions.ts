/**
 * Helpers for the conventions tests: the settings found by their public input names, a real paste, the clipboard,
 * and one read of everything the panel shows. Work the same in the app and inside an <arcball-viewer>'s shadow root
 * (CSS and role locators pierce open shadow roots).
 */

import type { BrowserContext, Locator, Page } from '@playwright/test';
import { expect } from './fixtures';
import { hamilton, quatAbout, type Quat4 } from '../../support/rotation';
import { FORMS } from './app';

/** Where the panel lives: the page, or an <arcball-viewer> element. */
export type Scope = Page | Locator;

export const FORM_NAMES = FORMS;
export type FormName = keyof typeof FORMS;

export function panelForm(scope: Scope, id: FormName): Locator {
  return scope.getByRole('form', { name: FORM_NAMES[id], exact: true });
}

/** A text field by its public input name, e.g. "quat.w". */
export function input(scope: Scope, name: string): Locator {
  return scope.locator(`form input[name="${name}"]`);
}

/** The select named `name` ("euler.sequence", "conventions.preset", "code.target"). */
export function select(scope: Scope, name: string): Locator {
  return scope.locator(`select[name="${name}"]`);
}

/** The radio button of group `name` ("quat.order", "matrix.meaning", "units") with this value. */
export function radio(scope: Scope, name: string, value: string): Locator {
  return scope.locator(`input[type="radio"][name="${name}"][value="${value}"]`);
}

export const EULER_FIELDS = ['euler.phi', 'euler.theta', 'euler.psi'] as const;
export const MATRIX_FIELDS = [11, 12, 13, 21, 22, 23, 31, 32, 33].map((ij) => `matrix.r${ij}`);

/** The text inputs of a form in the order they are laid out, as input names. */
export async function fieldOrder(scope: Scope, id: FormName): Promise<string[]> {
  return panelForm(scope, id).locator('input[type="text"]').evaluateAll((inputs) => inputs.map((i) => (i as HTMLInputElement).name));
}

/** The visible label of each text input of a form, in layout order. */
export async function fieldLabels(scope: Scope, id: FormName): Promise<string[]> {
  return panelForm(scope, id)
    .locator('input[type="text"]')
    .evaluateAll((inputs) => inputs.map((i) => (i as HTMLInputElement).labels?.[0]?.textContent?.trim() ?? ''));
}

/** Everything the panel shows that a setting may change: every field's value and label, and each setting's value. */
export interface PanelSnapshot {
  readonly values: Record<string, string>;
  readonly labels: Record<string, string>;
  readonly settings: Record<string, string>;
}

export async function panelSnapshot(scope: Scope): Promise<PanelSnapshot> {
  return scope.locator('form').first().evaluate((first) => {
    const root = first.getRootNode() as Document | ShadowRoot;
    const values: Record<string, string> = {};
    const labels: Record<string, string> = {};
    for (const field of root.querySelectorAll<HTMLInputElement>('form input[type="text"]')) {
      values[field.name] = field.value;
      labels[field.name] = field.labels?.[0]?.textContent?.trim() ?? '';
    }
    // The panel's conventions and the copy-as-code target (not the teaching tools' or the data feature's choices).
    const isSetting = (name: string) => !/^(turn|show|data|convert|timeline)\./.test(name);
    const settings: Record<string, string> = {};
    for (const control of root.querySelectorAll<HTMLSelectElement>('select')) if (isSetting(control.name)) settings[control.name] = control.value;
    for (const control of root.querySelectorAll<HTMLInputElement>('input[type="radio"]:checked')) {
      if (isSetting(control.name)) settings[control.name] = control.value;
    }
    return { values, labels, settings };
  });
}

/** Lets the page read and write the clipboard (Chromium asks for both permissions). */
export async function allowClipboard(context: BrowserContext, baseURL: string | undefined): Promise<void> {
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], baseURL ? { origin: new URL(baseURL).origin } : {});
}

export async function readClipboard(page: Page): Promise<string> {
  return page.evaluate(() => navigator.clipboard.readText());
}

/**
 * A real paste, as a user does it: `text` goes onto the system clipboard, then Ctrl+V (⌘V on macOS) in `target`.
 * Needs allowClipboard first.
 */
export async function pasteInto(page: Page, target: Locator, text: string): Promise<void> {
  await page.evaluate((text) => navigator.clipboard.writeText(text), text);
  await expect.poll(() => readClipboard(page)).toBe(text);
  await target.focus();
  await page.keyboard.press('ControlOrMeta+V');
}

/** The 24 Euler sequences in SciPy's notation (issue 8): lowercase extrinsic, uppercase intrinsic. */
export const SEQUENCES = [
  'xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx', 'xyx', 'xzx', 'yxy', 'yzy', 'zxz', 'zyz',
  'XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ',
] as const;

const UNIT_AXES = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] } as const;

/**
 * The rotation of Euler angles (degrees, one per letter, in letter order) in `sequence`, composed by hand from
 * turns about the axes: extrinsic 'abc' is R = R_c(γ)·R_b(β)·R_a(α), intrinsic 'ABC' is R = R_A(α)·R_B(β)·R_C(γ).
 */
export function sequenceQuat(sequence: string, anglesDeg: readonly number[]): Quat4 {
  const turns = [...sequence].map((letter, i) => quatAbout(UNIT_AXES[letter.toLowerCase() as 'x' | 'y' | 'z'], anglesDeg[i]!));
  const [a, b, c] = turns as [Quat4, Quat4, Quat4];
  return sequence === sequence.toUpperCase() ? hamilton(a, hamilton(b, c)) : hamilton(c, hamilton(b, a));
}

/** Presses the form's "Copy" (full precision) and returns the numbers it copied, in the shown order. */
export async function copyFormValues(page: Page, id: FormName): Promise<number[]> {
  const sentinel = `(not copied yet: ${id})`;
  await page.evaluate((text) => navigator.clipboard.writeText(text), sentinel);
  await panelForm(page, id).getByRole('button', { name: /^Copy .* at full precision$/ }).click();
  await expect.poll(() => readClipboard(page), { message: `the ${id} values reach the clipboard` }).not.toBe(sentinel);
  const text = await readClipboard(page);
  expect(text, 'copied comma-separated').toMatch(/^[^,]+(, [^,]+)+$/);
  return text.split(', ').map(Number);
}
