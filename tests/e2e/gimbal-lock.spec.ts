/**
 * Gimbal lock: at θ = ±90° the turns by φ and ψ are about the same axis, so only φ − ψ (θ = +90°) or φ + ψ
 * (θ = −90°) is determined; the Euler form says so in a plain note under it, and at exact lock shows φ = 0.
 * (Just inside the threshold, and the live-region announcement: gimbal-lock-notice.spec.ts.)
 *
 * By hand: Ry(90°)·Rx(φ) = [0, sφ, cφ; 0, cφ, −sφ; −1, 0, 0], so
 *   Rz(ψ)·Ry(90°)·Rx(φ)  = [0, sin(φ−ψ), cos(φ−ψ); 0, cos(φ−ψ), −sin(φ−ψ); −1, 0, 0], and likewise
 *   Rz(ψ)·Ry(−90°)·Rx(φ) = [0, −sin(φ+ψ), −cos(φ+ψ); 0, cos(φ+ψ), −sin(φ+ψ); 1, 0, 0].
 * For the proper sequence ZXZ (R = Rz(φ)·Rx(θ)·Rz(ψ)): Rx(0) = I gives Rz(φ + ψ), and Rx(180°) = diag(1, −1, −1)
 * gives Rz(φ)·Rz(−ψ)·Rx(180°) = Rz(φ − ψ)·diag(1, −1, −1) = [c, s, 0; s, −c, 0; 0, 0, −1] with c, s of φ − ψ.
 */

import type { Page } from '@playwright/test';
import { applyForm, expectFields, form, gimbalLockNote, openApp } from './support/app';
import { expect, test } from './support/fixtures';
import { DEG, shown } from '../support/rotation';

const sin = (deg: number) => shown(Math.sin(deg * DEG));
const cos = (deg: number) => shown(Math.cos(deg * DEG));

test.beforeEach(async ({ page }) => {
  await openApp(page);
});

async function chooseSequence(page: Page, sequence: string): Promise<void> {
  await form(page, 'euler').getByRole('combobox', { name: 'Sequence' }).selectOption(sequence);
}

test('θ = +90°: Euler (30, 90, 10) shows the notice, φ − ψ = 20°, and the matrix worked out by hand', async ({ page }) => {
  await applyForm(page, 'euler', ['30', '90', '10']);
  const notice = gimbalLockNote(page);
  await expect(notice).toHaveText(
    'Gimbal lock: θ = +90° (to within 1e-9 rad), so the first and third turns are about the same axis and only ' +
      'φ − ψ = 20° is determined. It is shown with φ = 0°; any φ with ψ to match is the same rotation.',
  );
  // A plain paragraph: it is not an alert (nothing is wrong), and it is said once, elsewhere, when it appears.
  await expect(form(page, 'euler').getByRole('alert')).toBeHidden();
  await expect(form(page, 'euler').getByRole('status').filter({ hasText: 'Gimbal lock' })).toHaveCount(0);
  await expect(notice).not.toHaveAttribute('aria-live');
  await expectFields(page, {
    matrix: ['0', sin(20), cos(20), '0', cos(20), `-${sin(20)}`, '-1', '0', '0'],
    // The same rotation, shown with φ = 0: ψ = −(φ − ψ) = −20°.
    euler: ['0', '90', '-20'],
  });
});

test('θ = −90°: Euler (30, −90, 10) shows the notice, φ + ψ = 40°, and the matrix worked out by hand', async ({ page }) => {
  await applyForm(page, 'euler', ['30', '-90', '10']);
  const notice = gimbalLockNote(page);
  await expect(notice).toBeVisible();
  await expect(notice).toContainText('θ = −90°');
  await expect(notice).toContainText('only φ + ψ = 40° is determined');
  await expect(notice).toContainText('shown with φ = 0°');
  await expect(notice).not.toContainText('φ − ψ');
  await expectFields(page, {
    matrix: ['0', `-${sin(40)}`, `-${cos(40)}`, '0', cos(40), `-${sin(40)}`, '1', '0', '0'],
    euler: ['0', '-90', '40'],
  });
});

test('the notice is hidden away from gimbal lock, and goes when the rotation leaves it', async ({ page }) => {
  const notice = gimbalLockNote(page);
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
  await expect(gimbalLockNote(page)).toBeVisible();
  await expect(gimbalLockNote(page)).toContainText('φ − ψ');
  await expectFields(page, { euler: ['0', '90', '0'] });
});

test.describe('a proper Euler sequence (ZXZ) locks at θ = 0° and 180°', () => {
  test('θ = 0°: only φ + ψ = 40° is determined, and the matrix is Rz(40°)', async ({ page }) => {
    await chooseSequence(page, 'ZXZ');
    await applyForm(page, 'euler', ['30', '0', '10']);
    const notice = gimbalLockNote(page);
    await expect(notice).toHaveText(
      'Gimbal lock: θ = 0° (to within 1e-9 rad), so the first and third turns are about the same axis and only ' +
        'φ + ψ = 40° is determined. It is shown with φ = 0°; any φ with ψ to match is the same rotation.',
    );
    await expectFields(page, {
      euler: ['0', '0', '40'],
      matrix: [cos(40), `-${sin(40)}`, '0', sin(40), cos(40), '0', '0', '0', '1'],
    });
  });

  test('θ = 180°: only φ − ψ = 20° is determined, and the matrix is Rz(20°)·diag(1, −1, −1)', async ({ page }) => {
    await chooseSequence(page, 'ZXZ');
    await applyForm(page, 'euler', ['30', '180', '10']);
    const notice = gimbalLockNote(page);
    await expect(notice).toContainText('θ = 180°');
    await expect(notice).toContainText('only φ − ψ = 20° is determined');
    await expectFields(page, {
      euler: ['0', '180', '-20'],
      matrix: [cos(20), sin(20), '0', sin(20), `-${cos(20)}`, '0', '0', '0', '-1'],
    });
    // Tait–Bryan xyz is not locked at this rotation (θ = 0 there): switching the sequence removes the notice.
    await chooseSequence(page, 'xyz');
    await expect(notice).toBeHidden();
  });
});
