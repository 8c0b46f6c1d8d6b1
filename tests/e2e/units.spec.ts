/**
 * Choosing degrees or radians for the Euler angles and the axis angle.
 */

import type { Page } from '@playwright/test';
import { applyForm, expectFields, expectRotation, form, openApp, secondSolution } from './support/app';
import { cubeView, expect, test } from './support/fixtures';
import { quatAbout } from '../support/rotation';

test.beforeEach(async ({ page }) => {
  await openApp(page);
});

/** The unit choice: a radio group in the conventions, named by its legend. */
function unitGroup(page: Page) {
  return page.getByRole('group', { name: 'Angle unit (Euler angles, axis angle)' });
}

function unit(page: Page, name: 'degrees' | 'radians') {
  return unitGroup(page).getByRole('radio', { name, exact: true });
}

/** [form, label] of each angle field, in degrees and in radians. */
const DEGREE_LABELS = [['euler', '1st: φ about x (°)'], ['euler', '2nd: θ about y (°)'], ['euler', '3rd: ψ about z (°)'], ['axisAngle', 'Angle (°)']] as const;
const RADIAN_LABELS = [['euler', '1st: φ about x (rad)'], ['euler', '2nd: θ about y (rad)'], ['euler', '3rd: ψ about z (rad)'], ['axisAngle', 'Angle (rad)']] as const;

test('degrees are the default, and the angle labels say so', async ({ page }) => {
  await expect(unitGroup(page).getByRole('radio')).toHaveCount(2);
  await expect(unit(page, 'degrees')).toBeChecked();
  await expect(unit(page, 'radians')).not.toBeChecked();
  await expect(page.locator('input[name="units"]:checked')).toHaveValue('deg');
  for (const [id, label] of DEGREE_LABELS) await expect(form(page, id).getByLabel(label, { exact: true })).toBeVisible();
  for (const [id, label] of RADIAN_LABELS) await expect(form(page, id).getByLabel(label, { exact: true })).toHaveCount(0);
});

test('switching to radians shows the same rotation in radians, and back', async ({ page }) => {
  await applyForm(page, 'euler', ['0', '0', '90']);
  await expectFields(page, { euler: ['0', '0', '90'], axisAngle: ['0', '0', '1', '90'] });
  const before = await cubeView(page).getAttribute('data-quaternion');

  await unit(page, 'radians').check();
  await expect(page.locator('input[name="units"]:checked')).toHaveValue('rad');
  await expectFields(page, {
    euler: ['0', '0', '1.570796'],
    axisAngle: ['0', '0', '1', '1.570796'],
    // Not angles in a unit: unchanged.
    quat: ['0.707107', '0', '0', '0.707107'],
    rotvec: ['0', '0', '1.570796'],
    matrix: ['0', '-1', '0', '1', '0', '0', '0', '0', '1'],
  });
  for (const [id, label] of RADIAN_LABELS) await expect(form(page, id).getByLabel(label, { exact: true })).toBeVisible();
  for (const [id, label] of DEGREE_LABELS) await expect(form(page, id).getByLabel(label, { exact: true })).toHaveCount(0);
  await expect(form(page, 'euler').getByLabel('3rd: ψ about z (rad)', { exact: true })).toHaveValue('1.570796');
  // The rotation vector and matrix have no unit in their labels.
  await expect(form(page, 'rotvec').getByLabel('v z', { exact: true })).toHaveValue('1.570796');
  await expect(form(page, 'matrix').getByLabel('r12', { exact: true })).toHaveValue('-1');
  // (φ + π, π − θ, ψ + π) = (π, π, −π/2), in radians.
  await expect(secondSolution(page)).toHaveText('Second solution (same rotation): φ = 3.141593 rad, θ = 3.141593 rad, ψ = -1.570796 rad');
  // Changing the unit is not a change of rotation.
  await expect(cubeView(page)).toHaveAttribute('data-quaternion', before!);

  await unit(page, 'degrees').check();
  await expectFields(page, { euler: ['0', '0', '90'], axisAngle: ['0', '0', '1', '90'] });
  await expect(form(page, 'axisAngle').getByLabel('Angle (°)', { exact: true })).toHaveValue('90');
  await expect(cubeView(page)).toHaveAttribute('data-quaternion', before!);
});

test('in radians, typed Euler angles and axis angles are read as radians', async ({ page }) => {
  await unit(page, 'radians').check();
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
  await unit(page, 'degrees').check();
  await expectFields(page, { euler: ['0', '0', '180'], axisAngle: ['0', '0', '1', '180'] });
  await applyForm(page, 'euler', ['28.64788975654116', '0', '0']); // 0.5 rad in degrees
  await expectRotation(page, [Math.cos(0.25), Math.sin(0.25), 0, 0], 1e-15);
  await expectFields(page, { euler: ['28.64789', '0', '0'] });
});

test('the unit does not apply to the quaternion or the rotation vector', async ({ page }) => {
  await unit(page, 'radians').check();
  await applyForm(page, 'rotvec', ['0', '0', '1']);
  await expectRotation(page, quatAbout([0, 0, 1], 180 / Math.PI), 1e-15); // 1 rad about z
  await unit(page, 'degrees').check();
  await applyForm(page, 'rotvec', ['0', '0', '1']); // the same rotation: 1 rad, not 1°
  await expectRotation(page, quatAbout([0, 0, 1], 180 / Math.PI), 1e-15);
  await expectFields(page, { euler: ['0', '0', '57.29578'], rotvec: ['0', '0', '1'] });
});
