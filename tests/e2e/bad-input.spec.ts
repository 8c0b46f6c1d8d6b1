/**
 * Typing something that is not a rotation: the form says why (role alert, inside that form), nothing else changes,
 * what was typed stays; then correcting it and applying works. And the "Use nearest rotation" way out for a matrix
 * that is almost a rotation.
 */

import { nearestRotation, matrixToQuat } from '../../src/math';
import {
  FORM_IDS,
  applyForm,
  expectFields,
  expectRotation,
  field,
  FIELDS,
  fillForm,
  form,
  openApp,
  readAllFields,
  type FormId,
} from './support/app';
import { cubeView, expect, test } from './support/fixtures';
import { quatAbout, shown } from '../support/rotation';
import type { Page } from '@playwright/test';

interface BadCase {
  readonly title: string;
  readonly group: 'number' | 'direction' | 'matrix';
  readonly form: FormId;
  readonly typed: readonly string[];
  /** Parts of the message the alert must contain. */
  readonly message: readonly (string | RegExp)[];
  /** Correct values to apply afterwards, and the rotation they give. */
  readonly fix: readonly string[];
  readonly fixed: readonly number[];
  /** Apply with Enter in this field instead of the Apply button. */
  readonly enterIn?: string;
}

const S = Math.SQRT1_2;

const CASES: readonly BadCase[] = [
  {
    title: 'an empty Euler angle',
    group: 'number',
    form: 'euler',
    typed: ['', '20', '10'],
    message: ['φ (about x) is empty', 'enter a number'],
    fix: ['0', '0', '90'],
    fixed: [S, 0, 0, S],
  },
  {
    title: 'an Euler angle that is not a number',
    group: 'number',
    form: 'euler',
    typed: ['30', 'abc', '10'],
    message: ['θ (about y) is "abc"', 'not a number'],
    fix: ['30', '0', '0'],
    fixed: quatAbout([1, 0, 0], 30),
    enterIn: 'euler.theta',
  },
  {
    title: '"Infinity" in the quaternion',
    group: 'number',
    form: 'quat',
    typed: ['Infinity', '0', '0', '0'],
    message: ['"Infinity"', 'not a number'],
    fix: ['0', '0', '1', '0'],
    fixed: [0, 0, 1, 0],
  },
  {
    title: '1e999 (too large for a number) in the rotation vector',
    group: 'number',
    form: 'rotvec',
    typed: ['0', '1e999', '0'],
    message: ['v y', /too large|finite/],
    fix: ['0', '0', '3.141592653589793'],
    fixed: [0, 0, 0, 1],
    enterIn: 'rotvec.z',
  },
  {
    title: 'a hexadecimal number in the axis angle',
    group: 'number',
    form: 'axisAngle',
    typed: ['0x1', '0', '0', '90'],
    message: ['"0x1"', 'not a number'],
    fix: ['1', '0', '0', '90'],
    fixed: [S, S, 0, 0],
  },
  {
    title: 'the zero quaternion',
    group: 'direction',
    form: 'quat',
    typed: ['0', '0', '0', '0'],
    message: [/quaternion is zero/i],
    fix: ['1', '0', '0', '1'],
    fixed: [S, 0, 0, S],
  },
  {
    title: 'a zero axis with a non-zero angle',
    group: 'direction',
    form: 'axisAngle',
    typed: ['0', '0', '0', '30'],
    message: ['axis is (0, 0, 0)', 'no direction'],
    fix: ['0', '0', '1', '30'],
    fixed: quatAbout([0, 0, 1], 30),
    enterIn: 'axisAngle.angle',
  },
  {
    title: 'a matrix whose column is not of length 1',
    group: 'matrix',
    form: 'matrix',
    typed: ['2', '0', '0', '0', '1', '0', '0', '0', '1'],
    message: ['not a rotation', 'column 1'],
    fix: ['1', '0', '0', '0', '0', '-1', '0', '1', '0'],
    fixed: [S, S, 0, 0],
  },
  {
    title: 'a matrix whose columns are not perpendicular',
    group: 'matrix',
    form: 'matrix',
    typed: ['1', '1', '0', '0', '1', '0', '0', '0', '1'],
    message: ['not a rotation', 'perpendicular'],
    fix: ['0', '-1', '0', '1', '0', '0', '0', '0', '1'],
    fixed: [S, 0, 0, S],
  },
  {
    title: 'a mirror matrix (determinant −1)',
    group: 'matrix',
    form: 'matrix',
    typed: ['-1', '0', '0', '0', '1', '0', '0', '0', '1'],
    message: ['not a rotation', 'determinant'],
    fix: ['-1', '0', '0', '0', '-1', '0', '0', '0', '1'],
    fixed: [0, 0, 0, 1],
    enterIn: 'matrix.r33',
  },
];

/** A rotation that is not the identity, so that "unchanged" means something. */
async function startAway(page: Page): Promise<void> {
  await openApp(page);
  await applyForm(page, 'euler', ['30', '20', '10']);
  await expect(field(page, 'euler.phi')).toHaveValue('30');
}

async function apply(page: Page, id: FormId, enterIn?: string): Promise<void> {
  if (enterIn) await field(page, enterIn).press('Enter');
  else await form(page, id).getByRole('button', { name: 'Apply' }).click();
}

/** One bad input, from the rotation Euler (30, 20, 10): the alert, nothing else changed, then the correction. */
async function badThenCorrected(page: Page, c: BadCase): Promise<void> {
  await applyForm(page, 'euler', ['30', '20', '10']);
  await expect(field(page, 'euler.phi')).toHaveValue('30');
  const rotationBefore = await cubeView(page).getAttribute('data-quaternion');
  const fieldsBefore = await readAllFields(page);

  await fillForm(page, c.form, c.typed);
  await apply(page, c.form, c.enterIn);

  const alert = form(page, c.form).getByRole('alert');
  await expect(alert).toBeVisible();
  for (const part of c.message) await expect(alert).toContainText(part);
  // Only this form complains.
  await expect(page.getByRole('alert')).toHaveCount(1);
  await expect(form(page, c.form).locator('input[aria-invalid="true"]')).toHaveCount(FIELDS[c.form].length);
  // The rotation, and every other form, are as they were; what was typed is still there.
  await expect(cubeView(page)).toHaveAttribute('data-quaternion', rotationBefore!);
  const others = Object.fromEntries(FORM_IDS.filter((id) => id !== c.form).map((id) => [id, fieldsBefore[id]]));
  await expectFields(page, { ...others, [c.form]: c.typed });
  await expect(form(page, 'euler').getByRole('status', { name: 'Second solution' })).toHaveText(
    'φ = -150°, θ = 160°, ψ = -170°',
  );

  // Correct it and apply: the alert goes, the rotation follows.
  await fillForm(page, c.form, c.fix);
  await apply(page, c.form, c.enterIn);
  await expect(alert).toBeHidden();
  await expect(page.getByRole('alert')).toHaveCount(0);
  await expectRotation(page, c.fixed, 1e-15);
  await expect(form(page, c.form).locator('input[aria-invalid="true"]')).toHaveCount(0);
}

const GROUPS = {
  number: 'a field that is not a finite number (empty, text, "Infinity", 1e999, hexadecimal)',
  direction: 'a quaternion or an axis with no direction (all zeros)',
  matrix: 'a matrix that is not a rotation (wrong length, not perpendicular, a mirror)',
} as const;

for (const [group, title] of Object.entries(GROUPS)) {
  test(`${title}: the form says why, nothing changes, and correcting it works`, async ({ page }) => {
    test.slow(); // several cases in one page
    await openApp(page);
    for (const c of CASES.filter((k) => k.group === group)) {
      await test.step(c.title, () => badThenCorrected(page, c));
    }
  });
}

test.describe('a matrix that is almost a rotation: "Use nearest rotation"', () => {
  // 1 + 0.02 in r12: the nearest rotation turns about z by −atan(0.01) (maximize trace(Rᵀ·M) in the xy block).
  const typed = ['1', '0.02', '0', '0', '1', '0', '0', '0', '1'];
  const angle = -Math.atan(0.01);

  test('applies the nearest rotation and says which entry changed most', async ({ page }) => {
    await startAway(page);
    const rotationBefore = await cubeView(page).getAttribute('data-quaternion');
    await applyForm(page, 'matrix', typed);
    const alert = form(page, 'matrix').getByRole('alert');
    await expect(alert).toContainText('not a rotation');
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', rotationBefore!);

    await alert.getByRole('button', { name: 'Use nearest rotation' }).click();
    await expect(alert).toBeHidden();
    const status = form(page, 'matrix').getByRole('status');
    // r12: typed 0.02, nearest sin(atan 0.01) = 0.0099995: changed by 0.0100005 (r21 only by 0.0099995).
    await expect(status).toHaveText('Applied the nearest rotation: the largest change is r12, by 0.0100.');
    await expectRotation(page, [Math.cos(angle / 2), 0, 0, Math.sin(angle / 2)], 1e-12);
    // The math core's nearest rotation agrees.
    const m = typed.map(Number) as unknown as Parameters<typeof nearestRotation>[0];
    await expectRotation(page, matrixToQuat(nearestRotation(m)), 1e-12);
    const [cos, sin] = [Math.cos(angle), Math.sin(angle)];
    await expectFields(page, {
      matrix: [cos, -sin, 0, sin, cos, 0, 0, 0, 1].map(shown),
      euler: ['0', '0', shown((angle * 180) / Math.PI)],
      axisAngle: ['0', '0', '-1', shown((-angle * 180) / Math.PI)],
    });
    await expect(field(page, 'matrix.r12')).toHaveValue('0.01');
    await expect(field(page, 'matrix.r11')).toHaveValue('0.99995');
  });

  test('a matrix entry that is not a number gets no "Use nearest rotation" offer', async ({ page }) => {
    await startAway(page);
    const rotationBefore = await cubeView(page).getAttribute('data-quaternion');
    await applyForm(page, 'matrix', ['abc', '0', '0', '0', '1', '0', '0', '0', '1']);
    const alert = form(page, 'matrix').getByRole('alert');
    await expect(alert).toContainText('r11 is "abc"');
    // There is no matrix to be near to, so no button (before commit 177d901 it was offered, and clicking it threw).
    await expect(alert.getByRole('button', { name: 'Use nearest rotation' })).toHaveCount(0);
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', rotationBefore!);
  });

  test('the nearest rotation is of the matrix that was refused, even if a field was edited since', async ({ page }) => {
    await startAway(page);
    const rotationBefore = await cubeView(page).getAttribute('data-quaternion');
    await applyForm(page, 'matrix', typed);
    const alert = form(page, 'matrix').getByRole('alert');
    await expect(alert.getByRole('button', { name: 'Use nearest rotation' })).toBeVisible();
    await field(page, 'matrix.r22').fill('x'); // edited, not applied
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', rotationBefore!);
    await alert.getByRole('button', { name: 'Use nearest rotation' }).click();
    // No page error (the fixture checks); the refused matrix's nearest rotation is applied and shown.
    await expect(alert).toBeHidden();
    await expectRotation(page, [Math.cos(angle / 2), 0, 0, Math.sin(angle / 2)], 1e-12);
    await expect(field(page, 'matrix.r22')).toHaveValue('0.99995');
    await expect(form(page, 'matrix').getByRole('status')).toHaveText(
      'Applied the nearest rotation: the largest change is r12, by 0.0100.',
    );
  });
});
