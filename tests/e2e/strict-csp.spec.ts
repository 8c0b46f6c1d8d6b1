/**
 * A course site with a strict Content-Security-Policy: `default-src 'self'; script-src 'self'; style-src 'self'`
 * (no inline scripts, no inline styles). dist/ served with that header still works and is styled: the page's CSS is
 * a stylesheet file, each element's comes as a constructable stylesheet (adoptedStyleSheets). No
 * securitypolicyviolation event fires (listened for from before the page's first script), and the browser logs no
 * CSP error (the fixture fails the test on any console error).
 */

import type { Locator, Page } from '@playwright/test';
import { expect, test } from './support/fixtures';

const CSP = "default-src 'self'; script-src 'self'; style-src 'self'";

declare global {
  interface Window {
    __cspViolations?: string[];
  }
}

/** Every response of the page (and its frames) gets the CSP header; violations are recorded in each frame. */
async function serveWithStrictCsp(page: Page): Promise<void> {
  await page.route('**/*', async (route) => {
    const response = await route.fetch();
    await route.fulfill({ response, headers: { ...response.headers(), 'content-security-policy': CSP } });
  });
  await page.addInitScript(() => {
    const seen: string[] = [];
    window.__cspViolations = seen;
    document.addEventListener('securitypolicyviolation', (e) =>
      seen.push(`${e.effectiveDirective} blocked ${e.blockedURI || '(inline)'} at ${e.sourceFile}:${e.lineNumber}`),
    );
  });
}

/** Violations recorded in the page and in each of its frames. */
async function violations(page: Page): Promise<string[]> {
  const all: string[] = [];
  for (const frame of page.frames()) all.push(...(await frame.evaluate(() => window.__cspViolations ?? ['(not listening)'])));
  return all;
}

async function box(locator: Locator) {
  const b = await locator.boundingBox();
  if (!b) throw new Error('not laid out');
  return b;
}

/** The view is square, its drawing fills it (not a default 300×150 canvas), and it has the stylesheet's border. */
async function expectStyledCube(view: Locator, size?: number): Promise<void> {
  const v = await box(view);
  expect(Math.abs(v.width - v.height), `the view is ${v.width}×${v.height}`).toBeLessThan(2);
  if (size !== undefined) expect(Math.abs(v.width - size)).toBeLessThan(2);
  const drawing = await box(view.locator('canvas').first());
  expect(drawing.width, 'the drawing fills the view').toBeGreaterThan(v.width - 4);
  expect(drawing.height).toBeGreaterThan(v.height - 4);
  expect(await view.evaluate((el) => getComputedStyle(el).borderTopLeftRadius)).not.toBe('0px');
}

test.beforeEach(async ({ page }) => {
  await serveWithStrictCsp(page);
});

test('the app under a strict CSP: styled, the cube square, the panel in its own column, no violation', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  const response = await page.goto('./#euler=30,20,10');
  expect(response?.headers()['content-security-policy']).toBe(CSP);
  const view = page.locator('#view');
  await expect(view).not.toHaveAttribute('data-quaternion', '1,0,0,0');
  await expect(page.getByRole('form', { name: 'Quaternion', exact: true })).toBeVisible();
  await expectStyledCube(view);
  expect((await box(view)).width).toBeGreaterThan(400);
  // Two columns: the forms to the right of the cube.
  const panel = await box(page.getByRole('region', { name: 'Rotation forms' }));
  const pane = await box(page.getByRole('region', { name: 'Cube' }));
  expect(panel.x).toBeGreaterThanOrEqual(pane.x + pane.width);
  expect(panel.y).toBeLessThan(pane.y + 50);
  // The stylesheet's own colours.
  expect(await page.evaluate(() => getComputedStyle(document.body).backgroundColor)).toBe('rgb(244, 246, 250)');
  expect(await violations(page)).toEqual([]);
});

test('the example page under a strict CSP: its iframes and elements styled and sized, no violation', async ({ page }) => {
  test.slow(); // 31 software-rendered views on a 2-core machine
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.goto('./embed-example.html');
  await expect(page.locator('#thirty arcball-viewer')).toHaveCount(30);
  // The page's own stylesheet: its grid puts the thirty elements in 180 px cells.
  for (const viewer of await page.locator('#thirty arcball-viewer').all()) {
    const b = await box(viewer);
    expect([Math.round(b.width), Math.round(b.height)]).toEqual([180, 180]);
  }
  // Inside each element, its adopted stylesheet: the view fills the element (178 px inside a 1 px border).
  const first = page.locator('#thirty arcball-viewer').first().locator('[data-quaternion]');
  await expect(first).toHaveAttribute('data-quaternion', '1,0,0,0');
  await expectStyledCube(first, 178);
  const withPanel = page.locator('#with-panel');
  await expect(withPanel.getByRole('form', { name: 'Quaternion', exact: true })).toBeVisible();
  await expectStyledCube(withPanel.locator('[data-quaternion]'));
  expect(await withPanel.locator('form button[type="submit"]').first().evaluate((el) => getComputedStyle(el).borderTopLeftRadius)).toBe('6px');
  // The iframes: the cube alone, filling the frame.
  for (const frame of page.frames().slice(1)) {
    await expect(frame.locator('[data-quaternion]')).not.toHaveAttribute('data-quaternion', '1,0,0,0');
    const v = await box(frame.locator('#view'));
    expect(v.width).toBeGreaterThan(150);
  }
  expect(await violations(page)).toEqual([]);
});
