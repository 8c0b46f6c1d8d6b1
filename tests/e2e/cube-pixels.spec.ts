/**
 * What the cube looks like: the face in front has its colour (+X red, +Y green, +Z blue, −Z yellow), read from a
 * screenshot of the view. Lighting changes the shade, so each check asks only which channels dominate.
 * The sample patch is at (0.2 R, 0.2 R) up and right of the centre: on the front face, clear of its label, of the
 * cube's own axes and of the world axes and their labels.
 */

import { applyForm, cubeCanvas, openApp } from './support/app';
import { colourAt, drawnFraction, type Rgba } from './support/canvas';
import { expect, test } from './support/fixtures';
import { isDrawn, isFaceColour } from './support/pixels';

const SAMPLE = [0.2, 0.2] as const;

/** How much the named channel stands out above the larger of the other two (negative: it does not). */
function lead(c: Rgba, channel: 'r' | 'g' | 'b'): number {
  const others = (['r', 'g', 'b'] as const).filter((k) => k !== channel).map((k) => c[k]);
  return c[channel] - Math.max(...others);
}

const describe = (c: Rgba) => `rgba(${[c.r, c.g, c.b, c.a].map((v) => v.toFixed(0)).join(', ')})`;

async function frontColour(page: import('@playwright/test').Page): Promise<Rgba> {
  return colourAt(cubeCanvas(page), SAMPLE[0], SAMPLE[1]);
}

test.beforeEach(async ({ page }) => {
  await openApp(page);
});

test('the view is drawn: not blank, with the background at its corners', async ({ page }) => {
  const canvas = cubeCanvas(page);
  await expect.poll(() => drawnFraction(canvas)).toBeGreaterThan(0.05);
  await expect.poll(() => drawnFraction(canvas)).toBeLessThan(0.9);
  // Far corner of the view: nothing drawn there (the view's background shows).
  expect(isDrawn(await colourAt(canvas, -0.95, -0.95))).toBe(false);
  const size = await canvas.evaluate((el) => {
    const drawing = el.querySelector('canvas')!;
    return [drawing.width, drawing.height];
  });
  const box = await canvas.boundingBox();
  // One drawing pixel per device pixel (device scale factor 1 here).
  expect(size[0]).toBe(Math.round(box!.width));
  expect(size[1]).toBe(Math.round(box!.height));
});

test('at the identity the +Z face (blue) is in front', async ({ page }) => {
  await expect.poll(async () => lead(await frontColour(page), 'b')).toBeGreaterThan(60);
  const c = await frontColour(page);
  expect(isFaceColour(c), `the front face is ${describe(c)}`).toBe(true);
  // The exact centre is blue too (the face, or the blue z axes that point at the viewer).
  await expect.poll(async () => lead(await colourAt(cubeCanvas(page), 0, 0, 1), 'b')).toBeGreaterThan(40);
});

test('the face in front follows the rotation: +X red, +Y green, −Z yellow, and Reset brings +Z blue back', async ({ page }) => {
  const canvas = cubeCanvas(page);
  await expect.poll(async () => lead(await frontColour(page), 'b')).toBeGreaterThan(60);

  // −90° about y takes +X to +z, towards the viewer.
  await applyForm(page, 'axisAngle', ['0', '1', '0', '-90']);
  await expect.poll(async () => lead(await frontColour(page), 'r')).toBeGreaterThan(60);
  await expect.poll(async () => lead(await colourAt(canvas, 0, 0, 1), 'r')).toBeGreaterThan(40);

  // 90° about x takes +Y to +z.
  await applyForm(page, 'euler', ['90', '0', '0']);
  await expect.poll(async () => lead(await frontColour(page), 'g')).toBeGreaterThan(40);

  // A half turn about y shows the back face, −Z: yellow, red and green both well above blue.
  await applyForm(page, 'quat', ['0', '0', '1', '0']);
  await expect.poll(async () => {
    const c = await frontColour(page);
    return Math.min(c.r, c.g) - c.b;
  }).toBeGreaterThan(60);

  await page.getByRole('button', { name: 'Reset' }).click();
  await expect.poll(async () => lead(await frontColour(page), 'b')).toBeGreaterThan(60);
});
