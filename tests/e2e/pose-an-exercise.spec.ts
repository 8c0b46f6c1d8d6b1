/**
 * A teacher posing an exercise (issue 10 §3): "Make exercise link" copies a link to the app whose target is the
 * current rotation, whose start is the identity (or the rotation "Set exercise start" kept), in exercise mode, with
 * the current settings; opening it gives the exercise. With a clipboard (permissions granted) and without one (the
 * link is then shown selected in a field). Time is the page's clock (page.clock, paused).
 */

import type { Page } from '@playwright/test';
import { allowClipboard, input, panelForm, radio, readClipboard, select } from './support/conventions';
import { cubeView, expect, readQuaternion, test } from './support/fixtures';
import { button, openPaused } from './support/teaching';
import { rotationAngle } from '../support/conventions';
import { eulerStage } from '../support/motion';
import { DEG } from '../support/rotation';

/** The teacher's rotations, entered as Euler angles 'XYZ' in radians. */
const TARGET_RAD = [0.6, -0.4, 0.2] as const;
const START_RAD = [0, 0, Math.PI / 2] as const;
const inDegrees = (angles: readonly number[]) => angles.map((a) => a / DEG);

async function applyEuler(page: Page, angles: readonly number[]): Promise<void> {
  for (const [i, name] of ['euler.phi', 'euler.theta', 'euler.psi'].entries()) await input(page, name).fill(String(angles[i]));
  await panelForm(page, 'euler').getByRole('button', { name: 'Apply' }).click();
}

/** A link's fragment as ordered [key, value] pairs ('' for a bare key). */
function fragment(link: string): [string, string][] {
  return new URL(link).hash
    .slice(1)
    .split('&')
    .map((part) => {
      const at = part.indexOf('=');
      return at < 0 ? [part, ''] : [part.slice(0, at), decodeURIComponent(part.slice(at + 1))];
    });
}

/** data-quaternion "w,x,y,z" in the order x, y, z, w, as text (each number exactly as written there). */
async function inXyzw(page: Page): Promise<string> {
  const [w, x, y, z] = (await cubeView(page).getAttribute('data-quaternion'))!.split(',');
  return [x, y, z, w].join(',');
}

test('Make exercise link: target = the current rotation, start = the identity or the set start, the current settings; opening it gives the exercise', async ({
  page,
  context,
  baseURL,
}) => {
  await allowClipboard(context, baseURL);
  await openPaused(page, './');
  await select(page, 'euler.sequence').selectOption('XYZ');
  await radio(page, 'units', 'rad').check();
  await radio(page, 'quat.order', 'xyzw').check();
  await applyEuler(page, TARGET_RAD);
  const target = eulerStage('XYZ', inDegrees(TARGET_RAD), 3);
  expect(await readQuaternion(cubeView(page))).toBeSameRotation(target, 1e-15);
  const targetText = await inXyzw(page);
  const copied = page.getByRole('status').filter({ hasText: /^Exercise link copied/ });

  await test.step('from the identity', async () => {
    await button(page, 'Make exercise link').click();
    await expect(copied).toBeVisible();
    const link = await readClipboard(page);
    expect(new URL(link).origin + new URL(link).pathname).toBe(new URL('./', baseURL).href);
    expect(fragment(link)).toEqual([
      ['q', '0,0,0,1'], // the identity, in the order x, y, z, w
      ['seq', 'XYZ'],
      ['units', 'rad'],
      ['qorder', 'xyzw'],
      ['target-q', targetText],
      ['exercise', ''],
    ]);
  });

  let link = '';
  let startText = '';
  await test.step('from a start set with "Set exercise start"', async () => {
    await applyEuler(page, START_RAD);
    startText = (await cubeView(page).getAttribute('data-quaternion'))!;
    const startXyzw = await inXyzw(page);
    await button(page, 'Set exercise start').click();
    await expect(page.getByRole('status').filter({ hasText: /^Exercises will start from this rotation: / })).toBeVisible();
    await applyEuler(page, TARGET_RAD);
    await button(page, 'Make exercise link').click();
    await expect(copied).toBeVisible();
    link = await readClipboard(page);
    expect(Object.fromEntries(fragment(link))).toEqual({ q: startXyzw, seq: 'XYZ', units: 'rad', qorder: 'xyzw', 'target-q': targetText, exercise: '' });
  });

  await test.step('the student opens it', async () => {
    await page.goto('about:blank');
    await page.goto(link);
    await expect(cubeView(page), 'the start, bit for bit').toHaveAttribute('data-quaternion', startText);
    await expect(select(page, 'euler.sequence')).toHaveValue('XYZ');
    await expect(radio(page, 'quat.order', 'xyzw')).toBeChecked();
    await page.clock.runFor(50);
    await expect(page.getByText('Turn the cube to match the ghost cube (the target).')).toBeVisible();
    const start = eulerStage('XYZ', inDegrees(START_RAD), 3);
    await expect
      .poll(async () => Number(await cubeView(page).getAttribute('data-target-distance')))
      .toBeCloseTo(rotationAngle(start, target) / DEG, 9);
    await applyEuler(page, TARGET_RAD);
    await page.clock.runFor(50);
    await expect(page.getByRole('status').filter({ hasText: /^Matched/ })).toBeVisible();
  });
});

test('without a clipboard, Make exercise link shows the link selected in a field, and the link works', async ({ page, baseURL }) => {
  await page.addInitScript(() => {
    Object.defineProperty(Navigator.prototype, 'clipboard', { get: () => undefined, configurable: true });
  });
  await openPaused(page, './');
  await applyEuler(page, [30, 20, 10]);
  await button(page, 'Make exercise link').click();
  const field = page.getByRole('textbox', { name: 'Link to this rotation' });
  await expect(field).toBeVisible();
  await expect(field).toBeFocused();
  await expect(page.getByRole('status').filter({ hasText: /^Could not copy: / })).toBeVisible();
  const link = await field.inputValue();
  expect(await field.evaluate((el: HTMLInputElement) => [el.selectionStart, el.selectionEnd]), 'all of it selected').toEqual([0, link.length]);
  expect(link.startsWith(new URL('./', baseURL).href)).toBe(true);
  const target = eulerStage('xyz', [30, 20, 10], 3);
  expect(fragment(link).map(([key]) => key)).toEqual(['q', 'target-q', 'exercise']);
  expect(fragment(link)[0]).toEqual(['q', '1,0,0,0']);
  const targetQ = fragment(link)[1]![1].split(',').map(Number);
  expect(targetQ).toEqual(await readQuaternion(cubeView(page)));
  expect(targetQ).toBeSameRotation(target, 1e-15);

  await page.goto('about:blank');
  await page.goto(link);
  await page.clock.runFor(50);
  await expect(page.getByText('Turn the cube to match the ghost cube (the target).')).toBeVisible();
  await expect.poll(async () => Number(await cubeView(page).getAttribute('data-target-distance'))).toBeCloseTo(rotationAngle([1, 0, 0, 0], target) / DEG, 9);
});

test('the exercise link keeps what the teacher shows (&show=), the tolerance, the hidden forms and ?forms=', async ({ page, context, baseURL }) => {
  await allowClipboard(context, baseURL);
  await openPaused(page, './?forms=euler,quat#euler=30,20,10&show=axis&tol=5&target-euler=1,2,3&hide=euler');
  await expect(page.getByRole('form', { name: 'Euler angles' })).toHaveCount(0); // hidden by hide=euler
  await expect(panelForm(page, 'quat')).toBeVisible();
  await button(page, 'Make exercise link').click();
  await expect(page.getByRole('status').filter({ hasText: /^Exercise link copied/ })).toBeVisible();
  const link = await readClipboard(page);
  expect(new URL(link).search).toBe('?forms=euler,quat');
  expect(fragment(link).map(([key]) => key)).toEqual(['q', 'show', 'target-q', 'tol', 'exercise', 'hide']);
  expect(Object.fromEntries(fragment(link))).toMatchObject({ q: '1,0,0,0', show: 'axis', tol: '5', hide: 'euler' });
  // Its target is the rotation on the page when it was made (Euler 30, 20, 10), not the old target.
  expect(fragment(link)[2]![1].split(',').map(Number)).toEqual(await readQuaternion(cubeView(page)));
});
