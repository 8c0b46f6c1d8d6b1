/**
 * A browser without WebGL (blocked by policy, an old GPU, a locked-down school machine): the cube cannot be drawn,
 * the view says so in words, and converting still works, since the converter needs no GPU. No console error either
 * (the fixture fails the test on one): three.js is never asked for a context that is not there.
 */

import { applyForm, cubeCanvas, expectFields, expectRotation, FORM_IDS, form } from './support/app';
import { cubeView, expect, readQuaternion, test } from './support/fixtures';
import { elementHostHtml, serveHostPage } from './support/embedding';
import { withoutWebgl } from './support/webgl';

const MESSAGE = /cannot be drawn here: this browser has no WebGL/;

test.beforeEach(async ({ page }) => {
  await withoutWebgl(page);
});

test('the app says WebGL is unavailable, and every form still converts', async ({ page }) => {
  await page.goto('./#euler=0,0,90');
  await expect(cubeView(page).getByText(MESSAGE)).toBeVisible();
  await expect(cubeView(page).getByText(MESSAGE)).toContainText('The forms still convert the rotation.');
  for (const id of FORM_IDS) await expect(form(page, id)).toBeVisible();
  await expectFields(page, { quat: ['0.707107', '0', '0', '0.707107'] });

  await applyForm(page, 'axisAngle', ['0', '1', '0', '90']);
  await expectRotation(page, [Math.SQRT1_2, 0, Math.SQRT1_2, 0], 1e-15);
  await expectFields(page, { euler: ['0', '90', '0'] });
  // The arrow keys still turn it, and it still says where it is.
  const before = await readQuaternion(cubeView(page));
  await cubeCanvas(page).press('ArrowUp');
  await expect.poll(() => readQuaternion(cubeView(page))).not.toEqual(before);
  await expect(cubeCanvas(page)).toHaveAccessibleDescription(/^turned \d/);
  // No letters or legend over a cube that is not there.
  await expect(cubeView(page).getByText('world axes')).toBeHidden();
});

test('?embed and a plain <arcball-viewer> say it too, and keep data-quaternion', async ({ page }) => {
  await page.goto('./?embed#q=0,1,0,0');
  await expect(cubeView(page).getByText(MESSAGE)).toBeVisible();
  // There are no forms here, so the message does not promise them.
  await expect(cubeView(page).getByText(MESSAGE)).not.toContainText('forms');
  await expect(cubeView(page)).toHaveAttribute('data-quaternion', '0,1,0,0');

  await serveHostPage(page, 'no-webgl.html', elementHostHtml('<arcball-viewer id="a" euler="0,0,90"></arcball-viewer>'));
  await page.goto('./no-webgl.html');
  const viewer = page.locator('#a');
  await expect(viewer.getByText(MESSAGE)).toBeVisible();
  await expect(viewer.getByText(MESSAGE)).not.toContainText('forms');
  await expect.poll(() => readQuaternion(viewer.locator('[data-quaternion]'))).toBeSameRotation([Math.SQRT1_2, 0, 0, Math.SQRT1_2], 1e-15);
  await page.evaluate(() => {
    (document.querySelector('#a') as HTMLElement & { quaternion: number[] }).quaternion = [0, 0, 1, 0];
  });
  await expect(viewer.locator('[data-quaternion]')).toHaveAttribute('data-quaternion', '0,0,1,0');
});
