/**
 * An engineer enters a rotation matrix as another tool printed it: rounded to 6 decimals (this app's own fields) or
 * to 4 (MATLAB's default `format short`: "Short, fixed-decimal format with 4 digits after the decimal point", exact
 * zeros printed as 0). Such a matrix is a rotation rounded to the digits typed: it is accepted, made orthonormal, and
 * the form says by how much. A matrix further off is refused with the "Use nearest rotation" offer. A mirror
 * (determinant −1) is refused as a reflection, with no offer: no rotation is near it.
 *
 * By hand: Rz(30°) = [cos 30°, −sin 30°, 0; sin 30°, cos 30°, 0; 0, 0, 1], which format short prints as
 *   0.8660  -0.5000       0
 *   0.5000   0.8660       0
 *        0        0  1.0000
 */

import type { Page } from '@playwright/test';
import { applyForm, expectRotation, FIELDS, field, form, openApp } from './support/app';
import { cubeView, expect, readQuaternion, test } from './support/fixtures';
import { eulerMatrix, hamilton, quatAbout, shown } from '../support/rotation';

const MATLAB_ROTZ_30 = ['0.8660', '-0.5000', '0', '0.5000', '0.8660', '0', '0', '0', '1.0000'];
/** "…largest change 4.2e-7." or "…largest change 0.000019.": two digits, and smaller than 4-decimal rounding. */
const ROUNDED_NOTE = /^Rounded input: made orthonormal, largest change (\d(\.\d)?e-(\d\d|[5-9])|0\.0000\d\d?)\.$/;

function matrixAlert(page: Page) {
  return form(page, 'matrix').getByRole('alert');
}

function matrixStatus(page: Page) {
  return form(page, 'matrix').getByRole('status');
}

async function matrixFields(page: Page): Promise<string[]> {
  return Promise.all(FIELDS.matrix.map((name) => field(page, name).inputValue()));
}

test.describe('a rotation rounded to the digits typed is accepted', () => {
  test('Euler (0, 10, 40), then Apply on the matrix as shown: accepted, unchanged; typed into a fresh page: accepted', async ({ page }) => {
    await openApp(page);
    await applyForm(page, 'euler', ['0', '10', '40']);
    // R = Rz(40°)·Ry(10°), to 6 decimals, worked out by hand.
    const shownMatrix = eulerMatrix(0, 10, 40).map(shown);
    await expect.poll(() => matrixFields(page)).toEqual(shownMatrix);
    const before = await cubeView(page).getAttribute('data-quaternion');
    await form(page, 'matrix').getByRole('button', { name: 'Apply' }).click();
    await expect(matrixAlert(page)).toBeHidden();
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', before!);

    await openApp(page);
    await applyForm(page, 'matrix', shownMatrix);
    await expect(matrixAlert(page)).toBeHidden();
    await expect(matrixStatus(page)).toHaveText(ROUNDED_NOTE);
    // qz(40°) ⊗ qy(10°), to what 6 decimals carry.
    await expectRotation(page, hamilton(quatAbout([0, 0, 1], 40), quatAbout([0, 1, 0], 10)), 2e-6);
  });

  test('MATLAB format short: Rz(30°) to 4 decimals, and Euler (30, 20, 10) to 4 decimals', async ({ page }) => {
    await openApp(page);
    await applyForm(page, 'matrix', MATLAB_ROTZ_30);
    await expect(matrixAlert(page)).toBeHidden();
    await expect(matrixStatus(page)).toHaveText(ROUNDED_NOTE);
    await expectRotation(page, quatAbout([0, 0, 1], 30), 5e-5);

    const printed = eulerMatrix(30, 20, 10).map((v) => v.toFixed(4));
    await applyForm(page, 'matrix', printed);
    await expect(matrixAlert(page)).toBeHidden();
    await expect(matrixStatus(page)).toHaveText(ROUNDED_NOTE);
    const q = hamilton(quatAbout([0, 0, 1], 10), hamilton(quatAbout([0, 1, 0], 20), quatAbout([1, 0, 0], 30)));
    await expectRotation(page, q, 1e-4);
    // The note goes when the rotation changes.
    await applyForm(page, 'euler', ['1', '2', '3']);
    await expect(matrixStatus(page)).toBeHidden();
  });

  test('a matrix further off than its rounding is refused, with "Use nearest rotation", which then applies', async ({ page }) => {
    await openApp(page);
    const offByAThousandth = ['0.8760', ...MATLAB_ROTZ_30.slice(1)];
    await applyForm(page, 'matrix', offByAThousandth);
    await expect(matrixAlert(page)).toBeVisible();
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
    const nearest = matrixAlert(page).getByRole('button', { name: 'Use nearest rotation' });
    await expect(nearest).toBeVisible();
    await nearest.click();
    await expect(matrixAlert(page)).toBeHidden();
    await expect(matrixStatus(page)).toContainText('Applied the nearest rotation');
    await expectRotation(page, quatAbout([0, 0, 1], 30), 5e-3);
  });
});

test.describe('a mirror is refused as a reflection, with no nearest rotation offered', () => {
  for (const { name, values } of [
    { name: 'diag(1, 1, −1)', values: ['1', '0', '0', '0', '1', '0', '0', '0', '-1'] },
    { name: 'x and y swapped', values: ['0', '1', '0', '1', '0', '0', '0', '0', '1'] },
  ]) {
    test(name, async ({ page }) => {
      await openApp(page);
      await applyForm(page, 'euler', ['10', '20', '30']);
      const before = await readQuaternion(cubeView(page));
      await applyForm(page, 'matrix', values);
      const alert = matrixAlert(page);
      await expect(alert).toBeVisible();
      await expect(alert).toContainText('reflection');
      await expect(alert).toContainText(/determinant is -1(\.0+)?\b/);
      await expect(alert.getByRole('button')).toHaveCount(0);
      await expect(page.getByRole('button', { name: 'Use nearest rotation' })).toHaveCount(0);
      expect(await readQuaternion(cubeView(page))).toEqual(before);
      // What was typed stays, for the user to correct.
      expect(await matrixFields(page)).toEqual(values);
    });
  }
});
