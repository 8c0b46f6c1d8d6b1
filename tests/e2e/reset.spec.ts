/**
 * Reset: back to no rotation, from wherever the user was, including a form with an error in it.
 */

import { IDENTITY_FIELDS, applyForm, expectFields, field, fillForm, form, openApp } from './support/app';
import { cubeView, expect, test } from './support/fixtures';

test.beforeEach(async ({ page }) => {
  await openApp(page);
});

test('Reset returns every form and the cube to the identity', async ({ page }) => {
  await applyForm(page, 'euler', ['30', '90', '10']); // also shows the gimbal-lock notice
  await expect(cubeView(page)).not.toHaveAttribute('data-quaternion', '1,0,0,0');
  await expect(form(page, 'euler').getByText(/Gimbal lock/)).toBeVisible();

  await page.getByRole('button', { name: 'Reset' }).click();
  await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
  await expectFields(page, IDENTITY_FIELDS);
  await expect(form(page, 'euler').getByText(/Gimbal lock/)).toBeHidden();
  await expect(form(page, 'euler').getByRole('status', { name: 'Second solution' })).toHaveText(
    'φ = 180°, θ = 180°, ψ = 180°',
  );
});

test('Reset clears a pending error and what was typed in that form', async ({ page }) => {
  await applyForm(page, 'axisAngle', ['0', '0', '1', '45']);
  await applyForm(page, 'quat', ['abc', '0', '0', '0']);
  const quatAlert = form(page, 'quat').getByRole('alert');
  await expect(quatAlert).toBeVisible();

  await page.getByRole('button', { name: 'Reset' }).click();
  await expect(quatAlert).toBeHidden();
  await expect(page.getByRole('alert')).toHaveCount(0); // no visible alert anywhere
  await expect(field(page, 'quat.w')).not.toHaveAttribute('aria-invalid', 'true');
  await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
  await expectFields(page, IDENTITY_FIELDS);
});

test('Reset at the identity still clears an error and typed values (the rotation itself does not change)', async ({ page }) => {
  await applyForm(page, 'matrix', ['2', '0', '0', '0', '1', '0', '0', '0', '1']);
  await expect(form(page, 'matrix').getByRole('alert')).toBeVisible();
  await expect(field(page, 'matrix.r11')).toHaveValue('2');

  await fillForm(page, 'rotvec', ['1', '2', '3']); // typed, not applied
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect(form(page, 'matrix').getByRole('alert')).toBeHidden();
  await expectFields(page, IDENTITY_FIELDS);
  await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
});

test('Reset clears the "nearest rotation" message and keeps the chosen unit', async ({ page }) => {
  await applyForm(page, 'matrix', ['1', '0.02', '0', '0', '1', '0', '0', '0', '1']);
  await form(page, 'matrix').getByRole('button', { name: 'Use nearest rotation' }).click();
  const status = form(page, 'matrix').getByRole('status').filter({ hasText: 'Applied the nearest rotation' });
  await expect(status).toBeVisible();
  await page.getByRole('radio', { name: 'radians' }).check();

  await page.getByRole('button', { name: 'Reset' }).click();
  await expect(status).toBeHidden();
  await expect(page.getByRole('radio', { name: 'radians' })).toBeChecked();
  await expect(page.getByLabel('Angle (rad)', { exact: true })).toHaveValue('0');
  await expectFields(page, IDENTITY_FIELDS);
});
