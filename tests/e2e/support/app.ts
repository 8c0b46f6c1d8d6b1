/**
 * Helpers that drive the app the way a user does: the five forms found by their accessible names, fields by their
 * public input names, Apply by its role, the Euler form's notes by their words.
 */

import type { Locator, Page } from '@playwright/test';
import { cubeView, expect, readQuaternion } from './fixtures';

export const FORMS = {
  euler: 'Euler angles',
  axisAngle: 'Euler axis and angle',
  quat: 'Quaternion',
  rotvec: 'Rotation vector',
  matrix: 'Rotation matrix',
} as const;

export type FormId = keyof typeof FORMS;

export const FORM_IDS = Object.keys(FORMS) as FormId[];

/** Each form's input names, in order. */
export const FIELDS: Readonly<Record<FormId, readonly string[]>> = {
  euler: ['euler.phi', 'euler.theta', 'euler.psi'],
  axisAngle: ['axisAngle.x', 'axisAngle.y', 'axisAngle.z', 'axisAngle.angle'],
  quat: ['quat.w', 'quat.x', 'quat.y', 'quat.z'],
  rotvec: ['rotvec.x', 'rotvec.y', 'rotvec.z'],
  matrix: ['11', '12', '13', '21', '22', '23', '31', '32', '33'].map((ij) => `matrix.r${ij}`),
};

/** What every field shows at the identity. */
export const IDENTITY_FIELDS: Readonly<Record<FormId, readonly string[]>> = {
  euler: ['0', '0', '0'],
  axisAngle: ['1', '0', '0', '0'],
  quat: ['1', '0', '0', '0'],
  rotvec: ['0', '0', '0'],
  matrix: ['1', '0', '0', '0', '1', '0', '0', '0', '1'],
};

export type FieldValues = Partial<Record<FormId, readonly string[]>>;

export function form(page: Page, id: FormId): Locator {
  return page.getByRole('form', { name: FORMS[id], exact: true });
}

export function field(page: Page, name: string): Locator {
  return page.locator(`form input[name="${name}"]`);
}

/** The cube's interactive surface: role application, named "Cube view". */
export function cubeCanvas(page: Page): Locator {
  return page.getByRole('application', { name: /^Cube view/ });
}

/** The Euler form's note with the other solution: a plain paragraph (not a live region, so not read on every drag). */
export function secondSolution(page: Page): Locator {
  return form(page, 'euler').getByText(/^Second solution \(same rotation\): /);
}

/** The Euler form's gimbal-lock note: a plain paragraph (its appearance is said in the polite live region). */
export function gimbalLockNote(page: Page): Locator {
  return form(page, 'euler').getByText(/^Gimbal lock: /);
}

/** Opens the app and waits until it shows the identity. */
export async function openApp(page: Page): Promise<void> {
  await page.goto('./');
  await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
  await expect(field(page, 'quat.w')).toHaveValue('1');
}

/** Types `values` into the form's fields, in order (all of them). */
export async function fillForm(page: Page, id: FormId, values: readonly (string | number)[]): Promise<void> {
  const names = FIELDS[id];
  if (values.length !== names.length) throw new Error(`${id} has ${names.length} fields, got ${values.length} values.`);
  for (const [i, name] of names.entries()) await field(page, name).fill(String(values[i]));
}

/** Types `values` into the form and presses its Apply button. */
export async function applyForm(page: Page, id: FormId, values: readonly (string | number)[]): Promise<void> {
  await fillForm(page, id, values);
  await form(page, id).getByRole('button', { name: 'Apply' }).click();
}

/** The values of the named fields, read in one go (null for a field that is not there). */
async function readFields(page: Page, names: readonly string[]): Promise<Record<string, string | null>> {
  return page.evaluate(
    (names) =>
      Object.fromEntries(
        names.map((name) => [
          name,
          document.querySelector<HTMLInputElement>(`form input[name="${CSS.escape(name)}"]`)?.value ?? null,
        ]),
      ),
    names,
  );
}

/**
 * Every listed form shows exactly these values (retried until they do, like toHaveValue; one read of all the
 * fields per try, and a failure shows the fields that differ).
 */
export async function expectFields(page: Page, expected: FieldValues): Promise<void> {
  const want: Record<string, string> = {};
  for (const id of FORM_IDS) {
    const values = expected[id];
    if (!values) continue;
    if (values.length !== FIELDS[id].length) throw new Error(`${id} has ${FIELDS[id].length} fields, got ${values.length} values.`);
    FIELDS[id].forEach((name, i) => (want[name] = values[i]!));
  }
  await expect.poll(() => readFields(page, Object.keys(want)), { message: 'the fields show' }).toEqual(want);
}

/** What every field holds now, by form. */
export async function readAllFields(page: Page): Promise<Record<FormId, string[]>> {
  const values = await readFields(page, FORM_IDS.flatMap((id) => FIELDS[id]));
  const out = {} as Record<FormId, string[]>;
  for (const id of FORM_IDS) out[id] = FIELDS[id].map((name) => values[name] ?? '');
  return out;
}

/** Waits until the app holds this rotation (±q), to within `tolerance` per component. */
export async function expectRotation(
  page: Page,
  expected: readonly number[],
  tolerance = 1e-9,
): Promise<void> {
  await expect.poll(() => readQuaternion(cubeView(page))).toBeSameRotation(expected, tolerance);
}
