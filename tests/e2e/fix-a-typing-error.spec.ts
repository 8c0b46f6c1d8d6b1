/**
 * A typing error is shown where it is: the form's alert says what is wrong, aria-invalid marks only the field at
 * fault (a bad number) or every field of the form (a whole-form error, such as the zero quaternion), and each marked
 * field's aria-describedby points at the alert, so a screen reader reads the reason with the field. Fixing the input
 * clears all of it.
 */

import type { Page } from '@playwright/test';
import { applyForm, FIELDS, field, form, openApp, type FormId } from './support/app';
import { expect, test } from './support/fixtures';

/** The fields of `id` marked aria-invalid="true", by input name. */
async function invalidFields(page: Page, id: FormId): Promise<string[]> {
  const marked: string[] = [];
  for (const name of FIELDS[id]) if ((await field(page, name).getAttribute('aria-invalid')) === 'true') marked.push(name);
  return marked;
}

async function expectDescribedByAlert(page: Page, id: FormId, names: readonly string[]): Promise<void> {
  const alert = form(page, id).getByRole('alert');
  const alertId = await alert.getAttribute('id');
  expect(alertId, 'the alert has an id to point at').toBeTruthy();
  const message = (await alert.textContent())!.trim();
  for (const name of names) {
    await expect(field(page, name)).toHaveAttribute('aria-describedby', alertId!);
    await expect(field(page, name)).toHaveAccessibleDescription(message);
  }
}

test('a bad number marks only its field, described by the alert; fixing it clears the marks', async ({ page }) => {
  await openApp(page);
  await applyForm(page, 'euler', ['10', '2O', '30']); // a letter O for a zero
  const alert = form(page, 'euler').getByRole('alert');
  await expect(alert).toBeVisible();
  await expect(alert).toContainText('θ');
  await expect(alert).toContainText('"2O"');
  expect(await invalidFields(page, 'euler')).toEqual(['euler.theta']);
  await expectDescribedByAlert(page, 'euler', ['euler.theta']);
  for (const name of ['euler.phi', 'euler.psi']) await expect(field(page, name)).not.toHaveAttribute('aria-describedby', /./);
  // Another form is untouched.
  expect(await invalidFields(page, 'quat')).toEqual([]);

  // An empty field in the quaternion: only that one.
  await applyForm(page, 'quat', ['1', '', '0', '0']);
  expect(await invalidFields(page, 'quat')).toEqual(['quat.x']);
  await expectDescribedByAlert(page, 'quat', ['quat.x']);

  await applyForm(page, 'euler', ['10', '20', '30']);
  await expect(alert).toBeHidden();
  expect(await invalidFields(page, 'euler')).toEqual([]);
  for (const name of FIELDS.euler) await expect(field(page, name)).not.toHaveAttribute('aria-describedby', /./);
});

test('a whole-form error (the zero quaternion) marks every field of the form, each described by the alert', async ({ page }) => {
  await openApp(page);
  await applyForm(page, 'quat', ['0', '0', '0', '0']);
  const alert = form(page, 'quat').getByRole('alert');
  await expect(alert).toBeVisible();
  expect(await invalidFields(page, 'quat')).toEqual(FIELDS.quat);
  await expectDescribedByAlert(page, 'quat', FIELDS.quat);
  expect(await invalidFields(page, 'euler')).toEqual([]);

  // From a whole-form error to one bad field: only that field stays marked.
  await applyForm(page, 'quat', ['1', '0', 'x', '0']);
  await expect(alert).toContainText('"x"');
  expect(await invalidFields(page, 'quat')).toEqual(['quat.y']);
  for (const name of ['quat.w', 'quat.x', 'quat.z']) await expect(field(page, name)).not.toHaveAttribute('aria-describedby', /./);

  await applyForm(page, 'quat', ['1', '0', '0', '0']);
  await expect(alert).toBeHidden();
  expect(await invalidFields(page, 'quat')).toEqual([]);
});
