/**
 * Choosing degrees or radians for the Euler angles and the axis angle.
 */

import { applyForm, expectFields, expectRotation, form, openApp } from './support/app';
import { cubeView, expect, test } from './support/fixtures';
import { quatAbout } from '../support/rotation';

test.beforeEach(async ({ page }) => {
  await openApp(page);
});

test('degrees are the default, and the angle labels say so', async ({ page }) => {
  const units = page.getByRole('radio');
  await expect(page.getByRole('radio', { name: 'degrees' })).toBeChecked();
  await expect(page.getByRole('radio', { name: 'radians' })).not.toBeChecked();
  await expect(units).toHaveCount(2);
  await expect(page.locator('input[name="units"]:checked')).toHaveValue('deg');
  for (const label of ['φ (about x) (°)', 'θ (about y) (°)', 'ψ (about z) (°)', 'Angle (°)']) {
    await expect(page.getByLabel(label, { exact: true })).toBeVisible();
  }
});

test('switching to radians shows the same rotation in radians, and back', async ({ page }) => {
  await applyForm(page, 'euler', ['0', '0', '90']);
  await expectFields(page, { euler: ['0', '0', '90'], axisAngle: ['0', '0', '1', '90'] });
  const before = await cubeView(page).getAttribute('data-quaternion');

  await page.getByRole('radio', { name: 'radians' }).check();
  await expect(page.locator('input[name="units"]:checked')).toHaveValue('rad');
  await expectFields(page, {
    euler: ['0', '0', '1.570796'],
    axisAngle: ['0', '0', '1', '1.570796'],
    // Not angles in a unit: unchanged.
    quat: ['0.707107', '0', '0', '0.707107'],
    rotvec: ['0', '0', '1.570796'],
    matrix: ['0', '-1', '0', '1', '0', '0', '0', '0', '1'],
  });
  for (const label of ['φ (about x) (rad)', 'θ (about y) (rad)', 'ψ (about z) (rad)', 'Angle (rad)']) {
    await expect(page.getByLabel(label, { exact: true })).toBeVisible();
  }
  await expect(page.getByLabel('ψ (about z) (rad)', { exact: true })).toHaveValue('1.570796');
  // The rotation vector and matrix have no unit in their labels.
  await expect(page.getByLabel('v z', { exact: true })).toHaveValue('1.570796');
  await expect(page.getByLabel('r12', { exact: true })).toHaveValue('-1');
  await expect(form(page, 'euler').getByRole('status', { name: 'Second solution' })).toContainText('rad');
  // Changing the unit is not a change of rotation.
  await expect(cubeView(page)).toHaveAttribute('data-quaternion', before!);

  await page.getByRole('radio', { name: 'degrees' }).check();
  await expectFields(page, { euler: ['0', '0', '90'], axisAngle: ['0', '0', '1', '90'] });
  await expect(page.getByLabel('Angle (°)', { exact: true })).toHaveValue('90');
  await expect(cubeView(page)).toHaveAttribute('data-quaternion', before!);
});

test('in radians, typed Euler angles and axis angles are read as radians', async ({ page }) => {
  await page.getByRole('radio', { name: 'radians' }).check();
  await applyForm(page, 'euler', ['0.5', '0', '0']);
  // 0.5 rad about x: q = (cos 0.25, sin 0.25, 0, 0).
  await expectRotation(page, [Math.cos(0.25), Math.sin(0.25), 0, 0], 1e-15);
  await expectFields(page, {
    euler: ['0.5', '0', '0'],
    axisAngle: ['1', '0', '0', '0.5'],
    rotvec: ['0.5', '0', '0'],
  });

  // And a typed axis angle: π about z is a half turn.
  await applyForm(page, 'axisAngle', ['0', '0', '1', '3.141592653589793']);
  await expectRotation(page, [0, 0, 0, 1], 1e-15);
  await expectFields(page, {
    euler: ['0', '0', '3.141593'],
    axisAngle: ['0', '0', '1', '3.141593'],
    quat: ['0', '0', '0', '1'],
    matrix: ['-1', '0', '0', '0', '-1', '0', '0', '0', '1'],
  });
  await page.getByRole('radio', { name: 'degrees' }).check();
  await expectFields(page, { euler: ['0', '0', '180'], axisAngle: ['0', '0', '1', '180'] });
  await applyForm(page, 'euler', ['28.64788975654116', '0', '0']); // 0.5 rad in degrees
  await expectRotation(page, [Math.cos(0.25), Math.sin(0.25), 0, 0], 1e-15);
  await expectFields(page, { euler: ['28.64789', '0', '0'] });
});

test('the unit does not apply to the quaternion or the rotation vector', async ({ page }) => {
  await page.getByRole('radio', { name: 'radians' }).check();
  await applyForm(page, 'rotvec', ['0', '0', '1']);
  await expectRotation(page, quatAbout([0, 0, 1], 180 / Math.PI), 1e-15); // 1 rad about z
  await page.getByRole('radio', { name: 'degrees' }).check();
  await applyForm(page, 'rotvec', ['0', '0', '1']); // the same rotation: 1 rad, not 1°
  await expectRotation(page, quatAbout([0, 0, 1], 180 / Math.PI), 1e-15);
  await expectFields(page, { euler: ['0', '0', '57.29578'], rotvec: ['0', '0', '1'] });
});
