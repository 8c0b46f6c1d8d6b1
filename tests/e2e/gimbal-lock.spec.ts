/**
 * Gimbal lock: at θ = ±90° the turns by φ and ψ are about the same axis, so only φ − ψ (θ = +90°) or φ + ψ
 * (θ = −90°) is determined; the Euler form says so and shows φ = 0.
 *
 * By hand: Ry(90°)·Rx(φ) = [0, sφ, cφ; 0, cφ, −sφ; −1, 0, 0], so
 *   Rz(ψ)·Ry(90°)·Rx(φ)  = [0, sin(φ−ψ), cos(φ−ψ); 0, cos(φ−ψ), −sin(φ−ψ); −1, 0, 0], and likewise
 *   Rz(ψ)·Ry(−90°)·Rx(φ) = [0, −sin(φ+ψ), −cos(φ+ψ); 0, cos(φ+ψ), −sin(φ+ψ); 1, 0, 0].
 */

import { applyForm, expectFields, form, openApp } from './support/app';
import { expect, test } from './support/fixtures';
import { DEG, shown } from '../support/rotation';

const sin = (deg: number) => shown(Math.sin(deg * DEG));
const cos = (deg: number) => shown(Math.cos(deg * DEG));

test.beforeEach(async ({ page }) => {
  await openApp(page);
});

function gimbalNotice(page: import('@playwright/test').Page) {
  return form(page, 'euler').getByText(/Gimbal lock/);
}

test('θ = +90°: Euler (30, 90, 10) shows the notice, φ − ψ = 20°, and the matrix worked out by hand', async ({ page }) => {
  await applyForm(page, 'euler', ['30', '90', '10']);
  const notice = gimbalNotice(page);
  await expect(notice).toBeVisible();
  await expect(notice).toContainText('φ − ψ');
  await expect(notice).toContainText('20°');
  await expect(notice).toContainText('φ = 0');
  await expect(notice).not.toContainText('φ + ψ');
  await expectFields(page, {
    matrix: ['0', sin(20), cos(20), '0', cos(20), `-${sin(20)}`, '-1', '0', '0'],
    // The same rotation, shown with φ = 0: ψ = −(φ − ψ) = −20°.
    euler: ['0', '90', '-20'],
  });
  await expect(form(page, 'euler').getByRole('alert')).toBeHidden();
});

test('θ = −90°: Euler (30, −90, 10) shows the notice, φ + ψ = 40°, and the matrix worked out by hand', async ({ page }) => {
  await applyForm(page, 'euler', ['30', '-90', '10']);
  const notice = gimbalNotice(page);
  await expect(notice).toBeVisible();
  await expect(notice).toContainText('φ + ψ');
  await expect(notice).toContainText('40°');
  await expect(notice).not.toContainText('φ − ψ');
  await expectFields(page, {
    matrix: ['0', `-${sin(40)}`, `-${cos(40)}`, '0', cos(40), `-${sin(40)}`, '1', '0', '0'],
    euler: ['0', '-90', '40'],
  });
});

test('the notice is hidden away from gimbal lock, and goes when the rotation leaves it', async ({ page }) => {
  const notice = gimbalNotice(page);
  await expect(notice).toBeHidden(); // the identity
  await applyForm(page, 'euler', ['30', '89', '10']);
  await expectFields(page, { euler: ['30', '89', '10'] });
  await expect(notice).toBeHidden();

  await applyForm(page, 'euler', ['30', '90', '10']);
  await expect(notice).toBeVisible();

  // θ within 1e-5° of 90° is still far from the lock threshold (|cos θ| ≤ 1e-9).
  await applyForm(page, 'euler', ['30', '89.99999', '10']);
  await expectFields(page, { euler: ['30', '89.99999', '10'] });
  await expect(notice).toBeHidden();
});

test('gimbal lock reached from another form (the matrix) shows the notice too', async ({ page }) => {
  // Ry(90°): r31 = −1.
  await applyForm(page, 'matrix', ['0', '0', '1', '0', '1', '0', '-1', '0', '0']);
  await expect(gimbalNotice(page)).toBeVisible();
  await expect(gimbalNotice(page)).toContainText('φ − ψ');
  await expectFields(page, { euler: ['0', '90', '0'] });
});
