/**
 * The cube survives losing its WebGL context: a context the browser restores (a GPU reset, simulated with
 * WEBGL_lose_context) is used again, and one it never restores (evicted by 16 newer contexts on the page, as
 * Chromium does past its limit) is replaced at the next draw. Each time, the cube is drawn again at the rotation of
 * the moment, read from the view's own pixels: −90° about y (18 × 5° about −y, ArrowLeft) puts +X, red, in front.
 */

import type { Page } from '@playwright/test';
import { cubeCanvas, openApp } from './support/app';
import { colourAt, type Rgba } from './support/canvas';
import { expect, test } from './support/fixtures';
import { countWebglContexts, recordWebglContexts } from './support/webgl';

/** How much red leads the other two channels at (0.2 R, 0.2 R) on the front face, clear of its label. */
async function redLead(page: Page): Promise<number> {
  const c: Rgba = await colourAt(cubeCanvas(page), 0.2, 0.2);
  return c.r - Math.max(c.g, c.b);
}

/** 18 presses of ArrowLeft, dispatched in the page in one go. */
function turnRedToFront(): void {
  const surface = document.querySelector('[role="application"]')!;
  for (let i = 0; i < 18; i++) surface.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowLeft', bubbles: true }));
}

test.beforeEach(async ({ page }) => {
  await recordWebglContexts(page);
  await openApp(page);
  await expect.poll(() => countWebglContexts(page)).toEqual({ made: 1, alive: 1 });
  await expect.poll(() => redLead(page)).toBeLessThan(0); // +Z, blue, in front
});

test('a lost context that the browser restores is used again, and the cube shows the rotation set meanwhile', async ({ page }) => {
  await page.evaluate(async () => {
    const gl = window.__webglContexts[0]!;
    const lose = gl.getExtension('WEBGL_lose_context')!;
    const lost = new Promise((resolve) => gl.canvas.addEventListener('webglcontextlost', resolve, { once: true }));
    lose.loseContext();
    await lost;
    const surface = document.querySelector('[role="application"]')!;
    for (let i = 0; i < 18; i++) surface.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowLeft', bubbles: true }));
    // Two frames with the context lost, then restored.
    await new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
    lose.restoreContext();
  });
  await expect.poll(() => redLead(page)).toBeGreaterThan(60);
  // The same context, not a new one.
  expect(await countWebglContexts(page)).toEqual({ made: 1, alive: 1 });
});

test('a context evicted by 16 newer ones is replaced, and the cube is drawn again after a change', async ({ page }) => {
  const evicted = await page.evaluate(() => {
    const others: WebGL2RenderingContext[] = [];
    for (let i = 0; i < 16; i++) others.push(document.createElement('canvas').getContext('webgl2')!);
    (window as unknown as { __others: unknown }).__others = others; // keep them alive
    return window.__webglContexts[0]!.isContextLost();
  });
  // Chromium keeps 16: the app's, the oldest, is lost.
  expect(evicted).toBe(true);
  await page.evaluate(turnRedToFront);
  await expect.poll(() => redLead(page), { timeout: 15_000 }).toBeGreaterThan(60);
  const count = await countWebglContexts(page);
  expect(count.made).toBe(18); // the app's first, the 16, and the app's new one
  expect(await page.evaluate(() => window.__webglContexts.at(-1)!.isContextLost())).toBe(false);
  // And it keeps drawing: back to +Z in front.
  await cubeCanvas(page).focus();
  for (let i = 0; i < 18; i++) await page.keyboard.press('ArrowRight');
  await expect.poll(() => redLead(page)).toBeLessThan(0);
});
