/**
 * One cube on a page draws straight into a WebGL canvas of its own, with no copy of pixels; two or more share the
 * one renderer and each shows a 2D copy. A course page that adds a second cube, or removes it again, switches the
 * first one between the two without the user noticing: the same pixels, no blank frame (the canvas it switches to
 * holds the picture in the very task of the switch), and the focus and a drag in progress are kept.
 */

import type { Page } from '@playwright/test';
import { cubeCanvas, openApp } from './support/app';
import { cubeSurface } from './support/canvas';
import { expect, test } from './support/fixtures';
import { elementHostHtml, serveHostPage } from './support/embedding';
import { picture, type Picture } from './support/pixels';
import { recordWebglContexts } from './support/webgl';

declare global {
  interface Window {
    /** drawImage and readPixels calls that copy WebGL pixels to the page, counted from the start. */
    __readbacks: number;
  }
}

/** Counts the page's copies of WebGL pixels: drawImage of a canvas with a WebGL context, and readPixels. */
async function countReadbacks(page: Page): Promise<void> {
  await page.addInitScript(() => {
    window.__readbacks = 0;
    const webgl = new WeakSet<HTMLCanvasElement>();
    const getContext = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, ...args: unknown[]) {
      const context = (getContext as (...a: unknown[]) => unknown).apply(this, args);
      if (context && /webgl/i.test(String(args[0]))) webgl.add(this);
      return context;
    } as typeof getContext;
    const drawImage = CanvasRenderingContext2D.prototype.drawImage;
    CanvasRenderingContext2D.prototype.drawImage = function (this: CanvasRenderingContext2D, ...args: unknown[]) {
      if (args[0] instanceof HTMLCanvasElement && webgl.has(args[0])) window.__readbacks++;
      return (drawImage as (...a: unknown[]) => void).apply(this, args);
    } as typeof drawImage;
    const readPixels = WebGL2RenderingContext.prototype.readPixels;
    WebGL2RenderingContext.prototype.readPixels = function (this: WebGL2RenderingContext, ...args: unknown[]) {
      window.__readbacks++;
      return (readPixels as (...a: unknown[]) => void).apply(this, args);
    } as typeof readPixels;
  });
}

const readbacks = (page: Page) => page.evaluate(() => window.__readbacks);

/** The largest channel difference between two pictures of the same size, and how many pixels differ by more than 24. */
function difference(a: Picture, b: Picture): { largest: number; pixelsOver24: number } {
  expect([b.width, b.height]).toEqual([a.width, a.height]);
  let largest = 0;
  let pixelsOver24 = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    let d = 0;
    for (let k = 0; k < 3; k++) d = Math.max(d, Math.abs(a.data[i + k]! - b.data[i + k]!));
    largest = Math.max(largest, d);
    if (d > 24) pixelsOver24++;
  }
  return { largest, pixelsOver24 };
}

/** Runs in the page: a second cube, #b, at the identity. */
function addSecond(): void {
  const second = document.createElement('arcball-viewer');
  second.id = 'b';
  document.body.append(second);
}

test('a cube alone draws straight into its own WebGL canvas: no copy of pixels, in the app and in an element', async ({ page }) => {
  await recordWebglContexts(page);
  await countReadbacks(page);
  await openApp(page);
  await expect.poll(() => page.evaluate(() => window.__webglContexts.length)).toBe(1);
  // The WebGL context's canvas is the one in the cube's surface.
  expect(await cubeCanvas(page).evaluate((el) => el.querySelector('canvas') === window.__webglContexts[0]!.canvas)).toBe(true);
  await cubeCanvas(page).focus();
  for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
  await expect.poll(async () => (await picture(cubeCanvas(page))).width).toBeGreaterThan(0);
  expect(await readbacks(page)).toBe(0);

  await serveHostPage(page, 'alone.html', elementHostHtml('<arcball-viewer id="a" euler="30,20,10"></arcball-viewer>'));
  await page.goto('./alone.html');
  const surface = cubeSurface(page.locator('#a'));
  await expect(surface).toBeVisible();
  await expect.poll(() => surface.evaluate((el) => el.querySelector('canvas') === window.__webglContexts[0]?.canvas)).toBe(true);
  expect(await readbacks(page)).toBe(0);
});

test('adding a second cube and removing it again: the first looks the same, never blank, and keeps the focus', async ({ page }) => {
  await recordWebglContexts(page);
  await serveHostPage(page, 'grow.html', elementHostHtml('<arcball-viewer id="a" euler="30,20,10"></arcball-viewer>'));
  await page.goto('./grow.html');
  const surface = cubeSurface(page.locator('#a'));
  await expect.poll(() => surface.evaluate((el) => el.querySelector('canvas') === window.__webglContexts[0]?.canvas)).toBe(true);
  await surface.focus();
  const alone = await picture(surface);

  // In the task that adds the second cube, the first already shows a 2D canvas with its cube in it.
  const atSwitch = await page.evaluate(() => {
    const second = document.createElement('arcball-viewer');
    second.id = 'b';
    document.body.append(second);
    const surface = document.querySelector('#a')!.shadowRoot!.querySelector('[role="application"]')!;
    const canvas = surface.querySelector('canvas')!;
    const context = canvas.getContext('2d');
    if (!context) return { kind: 'not a 2D canvas' };
    const [r, g, b, a] = context.getImageData(canvas.width / 2 + 0.1 * canvas.width, canvas.height / 2 + 0.05 * canvas.height, 1, 1).data;
    return { kind: '2d', rgba: [r, g, b, a], focused: document.querySelector('#a')!.shadowRoot!.activeElement === surface };
  });
  expect(atSwitch).toMatchObject({ kind: '2d', focused: true });
  const [r, g, b, a] = (atSwitch as { rgba: number[] }).rgba;
  expect(a, 'the cube is drawn at the switch').toBe(255);
  expect(Math.max(r!, g!, b!) - Math.min(r!, g!, b!), 'a face colour at the switch').toBeGreaterThan(60);

  await expect(cubeSurface(page.locator('#b'))).toBeVisible();
  const shared = await picture(surface);
  const toShared = difference(alone, shared);
  expect(toShared.largest, 'alone → shared: the largest difference').toBeLessThanOrEqual(32);
  expect(toShared.pixelsOver24, 'alone → shared: pixels that differ by more than 24').toBeLessThanOrEqual(20);
  await expect(surface).toBeFocused();

  // Removing the second: in that task the first shows the WebGL canvas again, already drawn.
  const atReturn = await page.evaluate(() => {
    document.querySelector('#b')!.remove();
    const surface = document.querySelector('#a')!.shadowRoot!.querySelector('[role="application"]')!;
    const canvas = surface.querySelector('canvas')!;
    const gl = canvas.getContext('webgl2');
    if (!gl || gl !== window.__webglContexts[0]) return { kind: 'not the WebGL canvas' };
    const pixel = new Uint8Array(4);
    // readPixels counts from the bottom left.
    gl.readPixels(Math.round(canvas.width * 0.6), Math.round(canvas.height * 0.45), 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    return { kind: 'webgl', rgba: [...pixel], focused: document.querySelector('#a')!.shadowRoot!.activeElement === surface };
  });
  expect(atReturn).toMatchObject({ kind: 'webgl', focused: true });
  const [r2, g2, b2, a2] = (atReturn as { rgba: number[] }).rgba;
  expect(a2, 'the cube is drawn at the return').toBe(255);
  expect(Math.max(r2!, g2!, b2!) - Math.min(r2!, g2!, b2!), 'a face colour at the return').toBeGreaterThan(60);

  const back = await picture(surface);
  expect(difference(alone, back).largest, 'back alone: the same pixels as before').toBeLessThanOrEqual(2);
  await expect(surface).toBeFocused();
});

test('a drag in progress keeps its pointer capture across the switch', async ({ page }) => {
  await serveHostPage(page, 'drag.html', elementHostHtml('<arcball-viewer id="a" style="width: 240px; height: 240px"></arcball-viewer>'));
  await page.goto('./drag.html');
  const viewer = page.locator('#a');
  const surface = cubeSurface(viewer);
  await expect(surface).toBeVisible();
  const box = (await surface.boundingBox())!;
  const cx = box.x + box.width / 2;
  const cy = box.y + box.height / 2;
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  await page.mouse.move(cx + 30, cy, { steps: 3 });
  const quaternion = () => page.evaluate(() => (document.querySelector('#a') as HTMLElement & { quaternion: number[] }).quaternion);
  const during = await quaternion();
  expect(during).not.toEqual([1, 0, 0, 0]);

  await page.evaluate(addSecond);
  await expect(cubeSurface(page.locator('#b'))).toBeVisible();
  // Further right, beyond the element: only a captured pointer still turns it.
  await page.mouse.move(cx + box.width, cy, { steps: 4 });
  await expect.poll(quaternion).not.toEqual(during);
  const turned = await quaternion();
  // A right drag through the centre turns about +y only.
  expect(Math.abs(turned[1]!) + Math.abs(turned[3]!)).toBeLessThan(1e-12);
  await page.mouse.up();
  await page.mouse.move(cx, cy + 50, { steps: 3 });
  expect(await quaternion()).toEqual(turned);
});
