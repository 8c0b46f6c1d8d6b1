/**
 * Typing something that is not a rotation: the form says why (role alert, inside that form), marks the fields at
 * fault (only the one field when one number is bad), nothing else changes, what was typed stays; then correcting it
 * and applying works. A matrix that is a rotation rounded to the digits typed is accepted and made exact, and the form
 * says so; one further off gets the "Use nearest rotation" way out; a mirror is refused as a reflection, with none.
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
  secondSolution,
  type FormId,
} from './support/app';
import { cubeView, expect, readQuaternion, test } from './support/fixtures';
import { angle2dcm, formatShort, rotationAngle } from '../support/conventions';
import { DEG, hamilton, quatAbout, shown } from '../support/rotation';
import type { Page } from '@playwright/test';

interface BadCase {
  readonly title: string;
  readonly group: 'number' | 'direction' | 'matrix';
  readonly form: FormId;
  readonly typed: readonly string[];
  /** The input names marked aria-invalid: the one field when one number is bad, every field when the whole is. */
  readonly atFault: readonly string[];
  /** Whether the alert offers "Use nearest rotation" (only a matrix that is not a rotation, and not a mirror). */
  readonly repair?: boolean;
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
    atFault: ['euler.phi'],
    message: ['φ (about x) is empty', 'enter a number'],
    fix: ['0', '0', '90'],
    fixed: [S, 0, 0, S],
  },
  {
    title: 'an Euler angle that is not a number',
    group: 'number',
    form: 'euler',
    typed: ['30', 'abc', '10'],
    atFault: ['euler.theta'],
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
    atFault: ['quat.w'],
    message: ['"Infinity"', 'not a number'],
    fix: ['0', '0', '1', '0'],
    fixed: [0, 0, 1, 0],
  },
  {
    title: '1e999 (too large for a number) in the rotation vector',
    group: 'number',
    form: 'rotvec',
    typed: ['0', '1e999', '0'],
    atFault: ['rotvec.y'],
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
    atFault: ['axisAngle.x'],
    message: ['"0x1"', 'not a number'],
    fix: ['1', '0', '0', '90'],
    fixed: [S, S, 0, 0],
  },
  {
    title: 'the zero quaternion',
    group: 'direction',
    form: 'quat',
    typed: ['0', '0', '0', '0'],
    atFault: FIELDS.quat,
    message: [/quaternion is zero/i],
    fix: ['1', '0', '0', '1'],
    fixed: [S, 0, 0, S],
  },
  {
    title: 'a zero axis with a non-zero angle',
    group: 'direction',
    form: 'axisAngle',
    typed: ['0', '0', '0', '30'],
    atFault: FIELDS.axisAngle,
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
    atFault: FIELDS.matrix,
    repair: true,
    message: ['not a rotation', 'column 1'],
    fix: ['1', '0', '0', '0', '0', '-1', '0', '1', '0'],
    fixed: [S, S, 0, 0],
  },
  {
    title: 'a matrix whose columns are not perpendicular',
    group: 'matrix',
    form: 'matrix',
    typed: ['1', '1', '0', '0', '1', '0', '0', '0', '1'],
    atFault: FIELDS.matrix,
    repair: true,
    message: ['not a rotation', 'perpendicular'],
    fix: ['0', '-1', '0', '1', '0', '0', '0', '0', '1'],
    fixed: [S, 0, 0, S],
  },
  {
    title: 'a mirror matrix (determinant −1)',
    group: 'matrix',
    form: 'matrix',
    typed: ['-1', '0', '0', '0', '1', '0', '0', '0', '1'],
    atFault: FIELDS.matrix,
    repair: false,
    message: ['This matrix is a reflection (its determinant is -1.00, negative)', 'not a rotation', 'no rotation is near it'],
    fix: ['-1', '0', '0', '0', '-1', '0', '0', '0', '1'],
    fixed: [0, 0, 0, 1],
    enterIn: 'matrix.r33',
  },
];

/** A rotation that is not the identity, so that "unchanged" means something. */
async function startAway(page: Page): Promise<void> {
  await openApp(page);
  await applyForm(page, 'euler', ['30', '20', '10']);
  await expect(secondSolution(page)).toHaveText('Second solution (same rotation): φ = -150°, θ = 160°, ψ = -170°');
}

async function apply(page: Page, id: FormId, enterIn?: string): Promise<void> {
  if (enterIn) await field(page, enterIn).press('Enter');
  else await form(page, id).getByRole('button', { name: 'Apply' }).click();
}

/** One bad input, from the rotation Euler (30, 20, 10): the alert, nothing else changed, then the correction. */
async function badThenCorrected(page: Page, c: BadCase): Promise<void> {
  await applyForm(page, 'euler', ['30', '20', '10']);
  // Shown: the other branch of (30°, 20°, 10°), by hand (φ + 180°, 180° − θ, ψ + 180°).
  await expect(secondSolution(page)).toHaveText('Second solution (same rotation): φ = -150°, θ = 160°, ψ = -170°');
  await expectRotation(page, hamilton(quatAbout([0, 0, 1], 10), hamilton(quatAbout([0, 1, 0], 20), quatAbout([1, 0, 0], 30))), 1e-15);
  const rotationBefore = await cubeView(page).getAttribute('data-quaternion');
  const fieldsBefore = await readAllFields(page);

  await fillForm(page, c.form, c.typed);
  await apply(page, c.form, c.enterIn);

  const alert = form(page, c.form).getByRole('alert');
  await expect(alert).toBeVisible();
  for (const part of c.message) await expect(alert).toContainText(part);
  // Only this form complains.
  await expect(page.getByRole('alert')).toHaveCount(1);
  const invalid = form(page, c.form).locator('input[aria-invalid="true"]');
  await expect(invalid).toHaveCount(c.atFault.length);
  expect(await invalid.evaluateAll((inputs) => inputs.map((i) => (i as HTMLInputElement).name))).toEqual([...c.atFault]);
  // Each field at fault points at the message (aria-describedby), so a screen reader reads why.
  const alertId = await alert.getAttribute('id');
  for (const name of c.atFault) await expect(field(page, name)).toHaveAttribute('aria-describedby', alertId!);
  await expect(alert.getByRole('button', { name: 'Use nearest rotation' })).toHaveCount(c.repair ? 1 : 0);
  // The rotation, and every other form, are as they were; what was typed is still there.
  await expect(cubeView(page)).toHaveAttribute('data-quaternion', rotationBefore!);
  const others = Object.fromEntries(FORM_IDS.filter((id) => id !== c.form).map((id) => [id, fieldsBefore[id]]));
  await expectFields(page, { ...others, [c.form]: c.typed });
  await expect(secondSolution(page)).toHaveText('Second solution (same rotation): φ = -150°, θ = 160°, ψ = -170°');

  // Correct it and apply: the alert goes, the rotation follows.
  await fillForm(page, c.form, c.fix);
  await apply(page, c.form, c.enterIn);
  await expect(alert).toBeHidden();
  await expect(page.getByRole('alert')).toHaveCount(0);
  await expectRotation(page, c.fixed, 1e-15);
  await expect(form(page, c.form).locator('input[aria-invalid="true"]')).toHaveCount(0);
  // The forms show the new rotation from the next frame on; a person sees it before typing the next case. (Typing
  // within that frame exposes a panel bug, reported separately: the text shown for an earlier rotation, retyped,
  // is taken as "unchanged" and not applied.)
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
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

test.describe('a matrix that is a rotation rounded to the digits typed is accepted, made exact, and said so', () => {
  test('1 + 0.02 in r12, typed to 2 decimals: within what rounding to 2 decimals allows', async ({ page }) => {
    await startAway(page);
    await applyForm(page, 'matrix', ['1', '0.02', '0', '0', '1', '0', '0', '0', '1']);
    await expect(form(page, 'matrix').getByRole('alert')).toBeHidden();
    // The nearest rotation turns about z by −atan(0.01) (maximize trace(Rᵀ·M) = 2 cos + 0.02 sin in the xy block);
    // r12 moves from 0.02 to sin(atan 0.01) = 0.0099995: by 0.0100005, said to 2 digits.
    const angle = -Math.atan(0.01);
    await expect(form(page, 'matrix').getByRole('status')).toHaveText('Rounded input: made orthonormal, largest change 0.010.');
    await expectRotation(page, [Math.cos(angle / 2), 0, 0, Math.sin(angle / 2)], 1e-12);
    await expect(field(page, 'matrix.r12')).toHaveValue(shown(Math.sin(-angle)));
    await expect(page.getByRole('alert')).toHaveCount(0);
  });

  test("a DCM as MATLAB's format short prints it (4 decimals), in the aerospace conventions, reads back as yaw, pitch, roll", async ({ page }) => {
    await openApp(page);
    // angle2dcm(0.7854, 0.1, 0), as printed on its documentation page (tests/support/conventions.ts reproduces it).
    const printed = ['0.7036', '0.7036', '-0.0998', '-0.7071', '0.7071', '0', '0.0706', '0.0706', '0.9950'];
    expect(angle2dcm(0.7854, 0.1, 0).map(formatShort)).toEqual(printed);
    await page.getByRole('combobox', { name: 'Conventions of' }).selectOption('aerospace');
    await expect(page.locator('input[name="matrix.meaning"]:checked')).toHaveValue('passive');
    await applyForm(page, 'matrix', printed);
    await expect(form(page, 'matrix').getByRole('alert')).toBeHidden();
    await expect(form(page, 'matrix').getByRole('status')).toHaveText(/^Rounded input: made orthonormal, largest change \S+\.$/);
    // 'ZYX' in radians: yaw, pitch, roll = 0.7854, 0.1, 0 to the 4 digits typed.
    const angles = await Promise.all(['euler.phi', 'euler.theta', 'euler.psi'].map((name) => field(page, name).inputValue()));
    expect(angles.map((a) => Number(Number(a).toFixed(4)) + 0)).toEqual([0.7854, 0.1, 0]);
    // The rotation is MATLAB's (dcm = Rᵀ, R = Rz(yaw)·Ry(pitch)), to what 4 decimals allow (3·5e-5/√2 rad).
    const exact = hamilton(quatAbout([0, 0, 1], 0.7854 / DEG), quatAbout([0, 1, 0], 0.1 / DEG));
    await expect.poll(async () => rotationAngle(await readQuaternion(cubeView(page)), exact)).toBeLessThan(1.1e-4);
  });
});

test.describe('a matrix further off than its digits explain: "Use nearest rotation"', () => {
  // 0.25 in r12, typed to 2 decimals (rounding explains 0.005): the nearest rotation turns about z by −atan(0.125)
  // (maximize 2 cos + 0.25 sin in the xy block), so r12 becomes sin(atan 0.125) = 0.124035: a change of 0.126.
  const typed = ['1', '0.25', '0', '0', '1', '0', '0', '0', '1'];
  const angle = -Math.atan(0.125);
  const APPLIED = `Applied the nearest rotation: the largest change is r12, by ${(0.25 - Math.sin(Math.atan(0.125))).toPrecision(3)}.`;

  test('applies the nearest rotation and says which entry changed most', async ({ page }) => {
    expect(APPLIED).toBe('Applied the nearest rotation: the largest change is r12, by 0.126.');
    await startAway(page);
    const rotationBefore = await cubeView(page).getAttribute('data-quaternion');
    await applyForm(page, 'matrix', typed);
    const alert = form(page, 'matrix').getByRole('alert');
    await expect(alert).toContainText('not a rotation');
    await expect(alert).toContainText('columns 1 and 2 are not perpendicular');
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', rotationBefore!);

    await alert.getByRole('button', { name: 'Use nearest rotation' }).click();
    await expect(alert).toBeHidden();
    await expect(form(page, 'matrix').getByRole('status')).toHaveText(APPLIED);
    await expectRotation(page, [Math.cos(angle / 2), 0, 0, Math.sin(angle / 2)], 1e-12);
    // The math core's nearest rotation agrees.
    const m = typed.map(Number) as unknown as Parameters<typeof nearestRotation>[0];
    await expectRotation(page, matrixToQuat(nearestRotation(m)), 1e-12);
    const [cos, sin] = [Math.cos(angle), Math.sin(angle)];
    await expectFields(page, {
      matrix: [cos, -sin, 0, sin, cos, 0, 0, 0, 1].map(shown),
      euler: ['0', '0', shown(angle / DEG)],
      axisAngle: ['0', '0', '-1', shown(-angle / DEG)],
    });
    await expect(field(page, 'matrix.r12')).toHaveValue('0.124035');
    await expect(field(page, 'matrix.r11')).toHaveValue('0.992278');
  });

  test('a matrix that is a rotation to 1e-6, but not to the 7 decimals typed, is refused', async ({ page }) => {
    await startAway(page);
    const rotationBefore = await cubeView(page).getAttribute('data-quaternion');
    // 5e-7 in r12 with 7 decimals: rounding to 7 decimals explains 5e-8 per entry, the nearest rotation is 2.5e-7 away.
    await applyForm(page, 'matrix', ['1', '0.0000005', '0', '0', '1', '0', '0', '0', '1']);
    const alert = form(page, 'matrix').getByRole('alert');
    await expect(alert).toContainText('This matrix is not a rotation to the digits typed: the nearest rotation differs from it by up to 2.5e-7');
    await expect(alert.getByRole('button', { name: 'Use nearest rotation' })).toBeVisible();
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', rotationBefore!);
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
    await expect(field(page, 'matrix.r22')).toHaveValue('0.992278');
    await expect(form(page, 'matrix').getByRole('status')).toHaveText(APPLIED);
  });
});

test('text retyped exactly as an older rotation showed it, after another change overtook the form, is applied', async ({ page }) => {
  await openApp(page);
  await applyForm(page, 'euler', ['30', '20', '10']);
  await expect(field(page, 'euler.phi')).toHaveValue('30');
  // Typing in the Euler form; meanwhile a link gives another rotation (the form being edited is left alone).
  await field(page, 'euler.phi').fill('31');
  await page.evaluate(() => (location.hash = '#euler=0,0,90'));
  await expectRotation(page, quatAbout([0, 0, 1], 90), 1e-15);
  await expect(field(page, 'euler.phi')).toHaveValue('31');
  // Back to what the form showed for the old rotation, and Enter: that is a real change now, not "unchanged".
  await field(page, 'euler.phi').fill('30');
  await field(page, 'euler.phi').press('Enter');
  await expectRotation(page, hamilton(quatAbout([0, 0, 1], 10), hamilton(quatAbout([0, 1, 0], 20), quatAbout([1, 0, 0], 30))), 1e-15);
});

test.describe('a mirror is refused as a reflection, with no nearest rotation to offer', () => {
  for (const { title, typed } of [
    { title: 'diag(1, 1, −1)', typed: ['1', '0', '0', '0', '1', '0', '0', '0', '-1'] },
    { title: 'x and y swapped', typed: ['0', '1', '0', '1', '0', '0', '0', '0', '1'] },
  ]) {
    test(title, async ({ page }) => {
      await startAway(page);
      const rotationBefore = await cubeView(page).getAttribute('data-quaternion');
      await applyForm(page, 'matrix', typed);
      const alert = form(page, 'matrix').getByRole('alert');
      await expect(alert).toContainText('This matrix is a reflection (its determinant is -1.00, negative)');
      await expect(alert).toContainText('no rotation is near it');
      // Before issue 7, "Use nearest rotation" was offered here, and quietly gave the identity.
      await expect(alert.getByRole('button')).toHaveCount(0);
      await expect(cubeView(page)).toHaveAttribute('data-quaternion', rotationBefore!);
      await expectFields(page, { matrix: typed });
    });
  }
});
