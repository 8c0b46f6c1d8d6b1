/**
 * Conventions in <arcball-viewer> on a course page: euler="…" is read in euler-sequence (and units), quaternion="…"
 * in quaternion-order, matrix="…" in matrix-meaning; the four attributes set the panel's settings, now and when they
 * change, without changing the rotation; forms="…" chooses the forms (as ?forms= does in the app); a bad value is
 * shown in the element's notice and changes nothing.
 */

import type { Locator, Page } from '@playwright/test';
import { Euler, Quaternion } from 'three';
import { fieldLabels, fieldOrder, input, panelForm, radio, select, sequenceQuat, MATRIX_FIELDS } from './support/conventions';
import { openCoursePage, viewer } from './support/embedding';
import { expect, test } from './support/fixtures';
import { angle2dcm } from '../support/matlab';
import { DEG, hamilton, quatAbout, rotationDistance, type Quat4 } from '../support/rotation';

const openHost = openCoursePage;

/** The element's notice: its role="alert" that names the element (the forms' alerts are hidden). */
function notice(page: Page, id: string): Locator {
  return viewer(page, id).getByRole('alert').filter({ hasText: 'arcball-viewer' });
}

async function property(page: Page, id: string): Promise<number[]> {
  return page.evaluate((id) => document.querySelector<HTMLElement & { quaternion: number[] }>(`#${id}`)!.quaternion, id);
}

async function setAttribute(page: Page, id: string, name: string, value: string | null): Promise<void> {
  await page.evaluate(
    ({ id, name, value }) => {
      const el = document.getElementById(id)!;
      if (value === null) el.removeAttribute(name);
      else el.setAttribute(name, value);
    },
    { id, name, value },
  );
}

/** The element holds `expected` (±) to within `tolerance`, and its shadow root's data-quaternion agrees exactly. */
async function expectRotation(page: Page, id: string, expected: readonly number[], tolerance = 1e-15): Promise<void> {
  await expect.poll(async () => rotationDistance(await property(page, id), expected)).toBeLessThanOrEqual(tolerance);
  await expect(viewer(page, id).locator('[data-quaternion]')).toHaveAttribute('data-quaternion', (await property(page, id)).join(','));
}

const S = Math.SQRT1_2;
const threeXYZdeg = (x: number, y: number, z: number): Quat4 => {
  const q = new Quaternion().setFromEuler(new Euler(x * DEG, y * DEG, z * DEG, 'XYZ'));
  return [q.w, q.x, q.y, q.z];
};
const YAW_PITCH_ROLL = hamilton(quatAbout([0, 0, 1], 30), hamilton(quatAbout([0, 1, 0], 20), quatAbout([1, 0, 0], 10)));

test.describe('rotation attributes are read in the convention attributes', () => {
  const CASES: { id: string; attributes: string; expected: Quat4 }[] = [
    { id: 'three', attributes: 'euler="10,20,30" euler-sequence="XYZ"', expected: threeXYZdeg(10, 20, 30) },
    // The order of the attributes in the HTML does not matter.
    { id: 'three-reversed', attributes: 'euler-sequence="XYZ" euler="10,20,30"', expected: threeXYZdeg(10, 20, 30) },
    { id: 'seed', attributes: 'euler="30,20,10"', expected: sequenceQuat('xyz', [30, 20, 10]) },
    {
      id: 'aerospace',
      attributes: `euler="${[30, 20, 10].map((d) => d * DEG).join(',')}" euler-sequence="ZYX" units="rad"`,
      expected: YAW_PITCH_ROLL,
    },
    { id: 'mechanics', attributes: 'euler="40,75,-130" euler-sequence="ZXZ"', expected: sequenceQuat('ZXZ', [40, 75, -130]) },
    { id: 'ros', attributes: 'quaternion="0,0,0.7071067811865476,0.7071067811865476" quaternion-order="xyzw"', expected: [S, 0, 0, S] },
    { id: 'scalar-first', attributes: 'quaternion="0.7071067811865476,0,0,0.7071067811865476"', expected: [S, 0, 0, S] },
    { id: 'dcm', attributes: `matrix="${angle2dcm(30 * DEG, 20 * DEG, 10 * DEG).join(',')}" matrix-meaning="passive"`, expected: YAW_PITCH_ROLL },
    { id: 'axis-angle-rad', attributes: `axis-angle="0,0,1,${Math.PI / 2}" units="rad"`, expected: [S, 0, 0, S] },
  ];

  test('each element holds the rotation its attributes give, in their conventions', async ({ page }) => {
    await openHost(page, CASES.map(({ id, attributes }) => `<arcball-viewer id="${id}" ${attributes}></arcball-viewer>`).join('\n'));
    for (const { id, expected } of CASES) {
      await expectRotation(page, id, expected);
      await expect(notice(page, id)).toHaveCount(0);
    }
  });

  test('euler changed later is read in the euler-sequence of that moment', async ({ page }) => {
    await openHost(page, '<arcball-viewer id="v" euler-sequence="XYZ"></arcball-viewer>');
    await expectRotation(page, 'v', [1, 0, 0, 0], 0);
    await setAttribute(page, 'v', 'euler', '10,20,30');
    await expectRotation(page, 'v', threeXYZdeg(10, 20, 30));
    // A new sequence does not turn the cube; the next euler is read in it.
    await setAttribute(page, 'v', 'euler-sequence', 'zxz');
    await expectRotation(page, 'v', threeXYZdeg(10, 20, 30));
    await setAttribute(page, 'v', 'euler', '10,20,30');
    await expectRotation(page, 'v', sequenceQuat('zxz', [10, 20, 30]));
  });
});

test.describe("the convention attributes set the element's panel", () => {
  const BODY =
    '<arcball-viewer id="v" panel euler="0.1,0.2,0.3" euler-sequence="ZXZ" quaternion-order="xyzw" matrix-meaning="passive" units="rad"></arcball-viewer>';

  test('at start, and as they change, without changing the rotation', async ({ page }) => {
    await openHost(page, BODY);
    const v = viewer(page, 'v');
    await expectRotation(page, 'v', sequenceQuat('ZXZ', [0.1 / DEG, 0.2 / DEG, 0.3 / DEG]), 1e-15);
    const held = await property(page, 'v');

    await expect(select(v, 'euler.sequence')).toHaveValue('ZXZ');
    await expect(radio(v, 'quat.order', 'xyzw')).toBeChecked();
    await expect(radio(v, 'matrix.meaning', 'passive')).toBeChecked();
    await expect(radio(v, 'units', 'rad')).toBeChecked();
    await expect.poll(() => fieldLabels(v, 'euler')).toEqual(['1st: φ about z (rad)', '2nd: θ about x′ (rad)', '3rd: ψ about z″ (rad)']);
    for (const [i, value] of ['0.1', '0.2', '0.3'].entries()) await expect(input(v, ['euler.phi', 'euler.theta', 'euler.psi'][i]!)).toHaveValue(value);
    await expect.poll(() => fieldOrder(v, 'quat')).toEqual(['quat.x', 'quat.y', 'quat.z', 'quat.w']);
    await expect(panelForm(v, 'matrix').getByText('Shown: the DCM Rᵀ')).toBeVisible();
    const passive = await Promise.all(MATRIX_FIELDS.map((name) => input(v, name).inputValue()));

    await setAttribute(page, 'v', 'matrix-meaning', 'active');
    await expect(radio(v, 'matrix.meaning', 'active')).toBeChecked();
    const transposed = [0, 3, 6, 1, 4, 7, 2, 5, 8].map((k) => passive[k]!);
    for (const [i, name] of MATRIX_FIELDS.entries()) await expect(input(v, name)).toHaveValue(transposed[i]!);

    await setAttribute(page, 'v', 'quaternion-order', 'wxyz');
    await expect.poll(() => fieldOrder(v, 'quat')).toEqual(['quat.w', 'quat.x', 'quat.y', 'quat.z']);

    await setAttribute(page, 'v', 'units', 'deg');
    await expect(radio(v, 'units', 'deg')).toBeChecked();
    for (const [i, rad] of [0.1, 0.2, 0.3].entries()) {
      await expect(input(v, ['euler.phi', 'euler.theta', 'euler.psi'][i]!)).toHaveValue(String(Number((rad / DEG).toFixed(6))));
    }

    await setAttribute(page, 'v', 'euler-sequence', 'yxz');
    await expect(select(v, 'euler.sequence')).toHaveValue('yxz');
    await expect.poll(() => fieldLabels(v, 'euler')).toEqual(['1st: θ about y (°)', '2nd: φ about x (°)', '3rd: ψ about z (°)']);

    // Removing an attribute goes back to the default.
    await setAttribute(page, 'v', 'quaternion-order', 'xyzw');
    await expect.poll(() => fieldOrder(v, 'quat')).toEqual(['quat.x', 'quat.y', 'quat.z', 'quat.w']);
    await setAttribute(page, 'v', 'quaternion-order', null);
    await expect.poll(() => fieldOrder(v, 'quat')).toEqual(['quat.w', 'quat.x', 'quat.y', 'quat.z']);
    await setAttribute(page, 'v', 'euler-sequence', null);
    await expect(select(v, 'euler.sequence')).toHaveValue('xyz');

    expect(await property(page, 'v')).toEqual(held);
    await expect(v.locator('[data-quaternion]')).toHaveAttribute('data-quaternion', held.join(','));
  });

  test('the panel of one element does not change another', async ({ page }) => {
    await openHost(page, `${BODY}\n<arcball-viewer id="other" panel></arcball-viewer>`);
    await expect(radio(viewer(page, 'v'), 'quat.order', 'xyzw')).toBeChecked();
    await expect(radio(viewer(page, 'other'), 'quat.order', 'wxyz')).toBeChecked();
    await expect(select(viewer(page, 'other'), 'euler.sequence')).toHaveValue('xyz');
  });
});

test.describe('forms chooses the forms', () => {
  async function formNames(scope: Page | Locator): Promise<string[]> {
    return scope.getByRole('form').evaluateAll((forms) => forms.map((f) => f.getAttribute('aria-label') ?? ''));
  }

  test('forms="euler,quat" shows only those two, with only their settings', async ({ page }) => {
    await openHost(page, '<arcball-viewer id="v" panel forms="euler,quat" euler="30,20,10"></arcball-viewer>');
    const v = viewer(page, 'v');
    await expect.poll(() => formNames(v)).toEqual(['Euler angles', 'Quaternion']);
    await expect(select(v, 'euler.sequence')).toHaveCount(1);
    await expect(v.locator('input[name="quat.order"]')).toHaveCount(2);
    await expect(v.locator('input[name="matrix.meaning"]')).toHaveCount(0);
    await expect(notice(page, 'v')).toHaveCount(0);

    await setAttribute(page, 'v', 'forms', 'matrix');
    await expect.poll(() => formNames(v)).toEqual(['Rotation matrix']);
    await setAttribute(page, 'v', 'forms', null);
    await expect.poll(() => formNames(v)).toEqual(['Euler angles', 'Euler axis and angle', 'Quaternion', 'Rotation vector', 'Rotation matrix']);
    await expectRotation(page, 'v', sequenceQuat('xyz', [30, 20, 10]));
  });

  test("forms named in another order are shown in the panel's own order", async ({ page }) => {
    await openHost(page, '<arcball-viewer id="v" panel forms="matrix,quat,euler"></arcball-viewer>');
    await expect.poll(() => formNames(viewer(page, 'v'))).toEqual(['Euler angles', 'Quaternion', 'Rotation matrix']);
    await page.goto('./?forms=rotvec,euler');
    await expect.poll(() => formNames(page)).toEqual(['Euler angles', 'Rotation vector']);
  });

  test('?forms=euler,quat in the app shows only those two', async ({ page }) => {
    await page.goto('./?forms=euler,quat#euler=30,20,10');
    await expect.poll(() => formNames(page)).toEqual(['Euler angles', 'Quaternion']);
    await expect(page.getByRole('alert').filter({ hasText: 'forms' })).toHaveCount(0);
    await expect(input(page, 'euler.phi')).toHaveValue('30');
  });

  test('?forms= with an unknown form shows the notice, and all five forms', async ({ page }) => {
    await page.goto('./?forms=euler,quaternions');
    const appNotice = page.getByRole('alert').filter({ hasText: '?forms=' });
    await expect(appNotice).toContainText('"quaternions"');
    await expect(appNotice).toContainText('Showing all five forms.');
    await expect.poll(() => formNames(page)).toHaveLength(5);
  });
});

test.describe("bad values show the element's notice and change nothing", () => {
  const BAD = [
    { attribute: 'euler-sequence', value: 'xyy', control: 'euler.sequence', kept: 'xyz' },
    { attribute: 'quaternion-order', value: 'zyxw', control: 'quat.order', kept: 'wxyz' },
    { attribute: 'matrix-meaning', value: 'sideways', control: 'matrix.meaning', kept: 'active' },
    { attribute: 'units', value: 'grad', control: 'units', kept: 'deg' },
  ] as const;

  for (const { attribute, value, control, kept } of BAD) {
    test(`${attribute}="${value}" in the HTML`, async ({ page }) => {
      await openHost(page, `<arcball-viewer id="v" panel quaternion="0.5,0.5,0.5,0.5" ${attribute}="${value}"></arcball-viewer>`);
      const v = viewer(page, 'v');
      await expect(notice(page, 'v')).toContainText(`${attribute}="${value}"`);
      if (control === 'euler.sequence') await expect(select(v, control)).toHaveValue(kept);
      else await expect(radio(v, control, kept)).toBeChecked();
      await expectRotation(page, 'v', [0.5, 0.5, 0.5, 0.5], 0);
    });
  }

  test('a bad value set later keeps the setting that was there; a good one clears the notice', async ({ page }) => {
    await openHost(page, '<arcball-viewer id="v" panel euler="30,20,10" quaternion-order="xyzw" euler-sequence="ZYX"></arcball-viewer>');
    const v = viewer(page, 'v');
    await expectRotation(page, 'v', sequenceQuat('ZYX', [30, 20, 10]));
    const held = await property(page, 'v');

    await setAttribute(page, 'v', 'quaternion-order', 'w,x,y,z');
    await expect(notice(page, 'v')).toContainText('quaternion-order="w,x,y,z"');
    await expect(radio(v, 'quat.order', 'xyzw')).toBeChecked();
    await setAttribute(page, 'v', 'euler-sequence', 'ZYXZ');
    await expect(notice(page, 'v')).toContainText('euler-sequence="ZYXZ"');
    await expect(select(v, 'euler.sequence')).toHaveValue('ZYX');
    expect(await property(page, 'v')).toEqual(held);

    await setAttribute(page, 'v', 'quaternion-order', 'wxyz');
    await setAttribute(page, 'v', 'euler-sequence', 'zyx');
    await expect(notice(page, 'v')).toHaveCount(0);
    await expect(radio(v, 'quat.order', 'wxyz')).toBeChecked();
    await expect(select(v, 'euler.sequence')).toHaveValue('zyx');
    expect(await property(page, 'v')).toEqual(held);
  });

  test('a bad rotation attribute in the given sequence is refused with the notice', async ({ page }) => {
    await openHost(page, '<arcball-viewer id="v" euler="10,20" euler-sequence="XYZ"></arcball-viewer>');
    await expect(notice(page, 'v')).toContainText('euler="10,20"');
    await expect(notice(page, 'v')).toContainText('needs 3 comma-separated numbers');
    await expectRotation(page, 'v', [1, 0, 0, 0], 0);
  });

  test('forms="euler,bogus" shows the notice and all five forms', async ({ page }) => {
    await openHost(page, '<arcball-viewer id="v" panel forms="euler,bogus"></arcball-viewer>');
    await expect(notice(page, 'v')).toContainText('"bogus"');
    await expect(notice(page, 'v')).toContainText('All five are shown.');
    await expect(viewer(page, 'v').getByRole('form')).toHaveCount(5);
  });
});
