/**
 * axe-core finds no accessibility violation of any impact (moderate and minor included) in each state a user meets:
 * the app, at gimbal lock, with an error shown, in radians; the cube alone (?embed) and read-only; the course-page
 * example with its iframes and elements; and one <arcball-viewer panel>.
 */

import { applyForm, form, openApp } from './support/app';
import { axeViolations } from './support/a11y';
import { cubeView, expect, test } from './support/fixtures';
import { elementHostHtml, serveHostPage } from './support/embedding';

test('the app: as opened, at gimbal lock, with an error shown, in radians', async ({ page }) => {
  await openApp(page);
  expect(await axeViolations(page), 'as opened').toEqual([]);

  await applyForm(page, 'euler', ['30', '90', '10']);
  await expect(form(page, 'euler').getByText(/^Gimbal lock/)).toBeVisible();
  expect(await axeViolations(page), 'at gimbal lock').toEqual([]);

  await applyForm(page, 'quat', ['1', 'x', '0', '0']);
  await expect(form(page, 'quat').getByRole('alert')).toBeVisible();
  await applyForm(page, 'matrix', ['1', '0', '0', '0', '1', '0', '0', '0', '-1']);
  await expect(form(page, 'matrix').getByRole('alert')).toBeVisible();
  expect(await axeViolations(page), 'with errors shown').toEqual([]);

  await page.getByRole('radio', { name: 'radians' }).check();
  await expect(page.locator('input[name="euler.theta"]')).toHaveValue('1.570796');
  expect(await axeViolations(page), 'in radians').toEqual([]);
});

test('?embed and ?embed&readonly: the cube alone', async ({ page }) => {
  for (const query of ['?embed', '?embed&readonly']) {
    await page.goto(`./${query}#euler=30,20,10`);
    await expect(cubeView(page)).not.toHaveAttribute('data-quaternion', '1,0,0,0');
    await expect(page.getByRole('link', { name: /Open full view/ })).toBeVisible();
    expect(await axeViolations(page), query).toEqual([]);
  }
});

test('embed-example.html: iframes, one element with the panel, thirty elements', async ({ page }) => {
  test.setTimeout(60_000);
  await page.goto('./embed-example.html');
  await expect(page.locator('arcball-viewer')).toHaveCount(31);
  await expect(page.locator('#with-panel').getByRole('form', { name: 'Quaternion', exact: true })).toBeVisible();
  for (const frame of page.frames().slice(1)) await expect(frame.locator('[data-quaternion]')).not.toHaveAttribute('data-quaternion', '1,0,0,0');
  expect(await axeViolations(page)).toEqual([]);
});

test('one <arcball-viewer panel> in a course page', async ({ page }) => {
  await serveHostPage(
    page,
    'course-page.html',
    elementHostHtml(`<main><h1>Rotations</h1><arcball-viewer id="v" panel euler="30,20,10"></arcball-viewer></main>`),
  );
  await page.goto('./course-page.html');
  await expect(page.locator('#v').getByRole('form', { name: 'Rotation matrix', exact: true })).toBeVisible();
  expect(await axeViolations(page)).toEqual([]);
});
