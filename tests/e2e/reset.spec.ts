/**
 * Reset: back to no rotation, from wherever the user was, including a form with an error in it.
 */

import {
  IDENTITY_FIELDS,
  applyForm,
  expectFields,
  field,
  fillForm,
  form,
  gimbalLockNote,
  openApp,
  secondSolution,
} from './support/app';
import { cubeView, expect, test } from './support/fixtures';

test.beforeEach(async ({ page }) => {
  await openApp(page);
});

test('Reset returns every form and the cube to the identity', async ({ page }) => {
  await applyForm(page, 'euler', ['30', '90', '10']); // also shows the gimbal-lock notice
  await expect(cubeView(page)).not.toHaveAttribute('data-quaternion', '1,0,0,0');
  await expect(gimbalLockNote(page)).toBeVisible();

  await page.getByRole('button', { name: 'Reset' }).click();
  await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
  await expectFields(page, IDENTITY_FIELDS);
  await expect(gimbalLockNote(page)).toBeHidden();
  // The identity's other branch: (0 + 180°, 180° − 0, 0 + 180°).
  await expect(secondSolution(page)).toHaveText('Second solution (same rotation): φ = 180°, θ = 180°, ψ = 180°');
});

test('Reset clears the "rounded input" note of a matrix typed to fewer digits', async ({ page }) => {
  // Rz(30°) to 3 decimals: a rotation rounded to the digits typed, made exact and said so.
  await applyForm(page, 'matrix', ['0.866', '-0.5', '0', '0.5', '0.866', '0', '0', '0', '1']);
  const note = form(page, 'matrix').getByRole('status').filter({ hasText: /^Rounded input: made orthonormal, largest change / });
  await expect(note).toBeVisible();
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect(note).toBeHidden();
  await expectFields(page, IDENTITY_FIELDS);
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
  // 0.25 in r12, typed to 2 decimals: further from a rotation than rounding to 2 decimals explains.
  await applyForm(page, 'matrix', ['1', '0.25', '0', '0', '1', '0', '0', '0', '1']);
  await form(page, 'matrix').getByRole('button', { name: 'Use nearest rotation' }).click();
  const status = form(page, 'matrix').getByRole('status').filter({ hasText: 'Applied the nearest rotation' });
  await expect(status).toBeVisible();
  const radians = page.getByRole('group', { name: 'Angle unit (Euler angles, axis angle)' }).getByRole('radio', { name: 'radians', exact: true });
  await radians.check();

  await page.getByRole('button', { name: 'Reset' }).click();
  await expect(status).toBeHidden();
  await expect(radians).toBeChecked();
  await expect(form(page, 'axisAngle').getByLabel('Angle (rad)', { exact: true })).toHaveValue('0');
  await expectFields(page, IDENTITY_FIELDS);
});
