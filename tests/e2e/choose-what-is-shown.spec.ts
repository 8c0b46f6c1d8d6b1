/**
 * What is drawn besides the cube (issue 10 §1): the checkboxes show.axis, show.bodyAxes and show.gimbal, kept in the
 * link as &show=axis,gimbal and read from it, and the element's show="axis". A bad value gives the link notice (or
 * the element's notice), and the rest works. (What each overlay looks like is tested with the view's pixels, in the
 * scene's specs.) The URL is written 250 ms after a change: time is the page's clock (page.clock, paused).
 */

import type { Page } from '@playwright/test';
import { elementHostHtml, serveHostPage } from './support/embedding';
import { cubeView, expect, readQuaternion, test } from './support/fixtures';
import type { Scope } from './support/conventions';
import { linkNotice, openPaused } from './support/teaching';
import { eulerStage } from '../support/motion';

const NAMES = ['axis', 'bodyAxes', 'gimbal'] as const;
type Shown = Partial<Record<(typeof NAMES)[number], true>>;

const box = (scope: Scope, name: string) => scope.locator(`input[type="checkbox"][name="show.${name}"]`);

async function expectShown(scope: Scope, shown: Shown, why: string): Promise<void> {
  for (const name of NAMES) {
    if (shown[name]) await expect(box(scope, name), `${why}: show.${name} checked`).toBeChecked();
    else await expect(box(scope, name), `${why}: show.${name} not checked`).not.toBeChecked();
  }
}

/** The show= part of the URL after the URL update: its value, '' for a bare &show, null for none. */
async function showInUrl(page: Page): Promise<string | null> {
  await page.clock.runFor(300);
  const hash = await page.evaluate(() => location.hash);
  const part = hash.slice(1).split('&').find((p) => p === 'show' || p.startsWith('show='));
  return part === undefined ? null : part.slice('show='.length);
}

test('the choices are in the link (&show=axis,gimbal), follow the checkboxes, and come back from the link', async ({ page }) => {
  await openPaused(page, './#euler=30,20,10&show=axis,gimbal');
  await expectShown(page, { axis: true, gimbal: true }, 'from the link');
  await expect(linkNotice(page)).toHaveCount(0);
  expect(await showInUrl(page)).toBe('axis,gimbal');

  await box(page, 'gimbal').uncheck();
  expect(await showInUrl(page)).toBe('axis');
  await box(page, 'bodyAxes').check();
  expect(await showInUrl(page)).toBe('axis,bodyAxes');
  await box(page, 'axis').uncheck();
  expect(await showInUrl(page), 'the default (the cube’s own axes only) is not written').toBeNull();
  await box(page, 'bodyAxes').uncheck();
  expect(await showInUrl(page), 'nothing shown').toBe('');

  await test.step('reopened from its own link: nothing shown, not the default', async () => {
    await page.reload();
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', /,/);
    await expectShown(page, {}, 'after a reload');
  });
  await test.step('a link entered later (hashchange) sets them', async () => {
    await page.evaluate(() => (location.hash = '#euler=30,20,10&show=bodyAxes,gimbal'));
    await expectShown(page, { bodyAxes: true, gimbal: true }, 'after hashchange');
    expect(await readQuaternion(cubeView(page))).toBeSameRotation(eulerStage('xyz', [30, 20, 10], 3), 1e-15);
  });
});

test('a bad show value gives the link notice; the rotation is used and the checkboxes still work', async ({ page }) => {
  await openPaused(page, './#euler=30,20,10&show=axis,spin');
  await expect(linkNotice(page)).toBeVisible();
  await expect(linkNotice(page)).toContainText('show=');
  await expect(linkNotice(page)).toContainText('"spin"');
  expect(await readQuaternion(cubeView(page))).toBeSameRotation(eulerStage('xyz', [30, 20, 10], 3), 1e-15);
  await expectShown(page, { bodyAxes: true }, 'the default');
  await box(page, 'gimbal').check();
  expect(await showInUrl(page)).toBe('bodyAxes,gimbal');
});

test('<arcball-viewer show="axis">, a bad show value (notice, the rest works), and show changed later', async ({ page }) => {
  await serveHostPage(
    page,
    'show-host.html',
    elementHostHtml(`
      <arcball-viewer id="axis" panel show="axis" euler="30,20,10"></arcball-viewer>
      <arcball-viewer id="bad" panel show="axis,spin" euler="30,20,10"></arcball-viewer>
      <arcball-viewer id="plain" panel></arcball-viewer>`),
  );
  await page.goto('./show-host.html');
  const viewer = (id: string) => page.locator(`arcball-viewer#${id}`);
  const notice = (id: string) => viewer(id).getByRole('alert').filter({ hasText: /arcball-viewer/ });
  await expect(viewer('plain').locator('[data-quaternion]')).toHaveAttribute('data-quaternion', '1,0,0,0');

  await expectShown(viewer('axis'), { axis: true }, 'show="axis"');
  await expect(notice('axis')).toHaveCount(0);
  await expectShown(viewer('plain'), { bodyAxes: true }, 'no show attribute: the default');

  await expect(notice('bad')).toBeVisible();
  await expect(notice('bad')).toContainText('show=');
  await expect(notice('bad')).toContainText('"spin"');
  await expectShown(viewer('bad'), { bodyAxes: true }, 'a bad show: the default');
  const q = (await viewer('bad').locator('[data-quaternion]').getAttribute('data-quaternion'))!.split(',').map(Number);
  expect(q, 'the euler attribute still applies').toBeSameRotation(eulerStage('xyz', [30, 20, 10], 3), 1e-15);
  await box(viewer('bad'), 'gimbal').check();
  await expectShown(viewer('bad'), { bodyAxes: true, gimbal: true }, 'its checkboxes still work');

  await viewer('axis').evaluate((el) => el.setAttribute('show', 'gimbal,bodyAxes'));
  await expectShown(viewer('axis'), { bodyAxes: true, gimbal: true }, 'show changed later');
  await viewer('bad').evaluate((el) => el.setAttribute('show', 'axis'));
  await expect(notice('bad'), 'a good value clears the notice').toHaveCount(0);
  await expectShown(viewer('bad'), { axis: true }, 'show corrected');
  await viewer('axis').evaluate((el) => el.removeAttribute('show'));
  await expectShown(viewer('axis'), { bodyAxes: true }, 'show removed: the default');
});
