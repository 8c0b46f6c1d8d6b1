/**
 * Reading the axes: the world axes' letters (x, y, z) and the legend (solid: the cube's own axes; dashed: the world
 * axes) are readable at every size from 150 px, also in forced-colors mode, and never cover the cube.
 *
 * By hand, in units of R (half the view's smaller side; ±1.6 world units across it, camera 6 units away): the
 * cube's bounding sphere (radius √3/2) projects within tan(asin(0.866/6))/(1.6/6) = 0.547 R of the centre, and its
 * own axes' tips (0.95 long) within 0.633 R. So nothing of ours may come nearer than 0.64 R.
 */

import type { Locator, Page } from '@playwright/test';
import { applyForm, cubeCanvas, openApp } from './support/app';
import { cubeSurface } from './support/canvas';
import { expect, test } from './support/fixtures';
import { elementHostHtml, serveHostPage } from './support/embedding';
import { boxIn, contrastIn, luma, picture, pixel, saturation, type Box, type Picture } from './support/pixels';

const CUBE_REACH = 0.64;


/** Distance from the view's centre to the nearest point of the box, in units of R. */
function nearestInR(box: Box, width: number, height: number): number {
  const cx = width / 2;
  const cy = height / 2;
  const dx = Math.max(box.x - cx, 0, cx - (box.x + box.width));
  const dy = Math.max(box.y - cy, 0, cy - (box.y + box.height));
  return Math.hypot(dx, dy) / (Math.min(width, height) / 2);
}

function letters(surface: Locator): Record<'x' | 'y' | 'z', Locator> {
  return {
    x: surface.getByText('x', { exact: true }),
    y: surface.getByText('y', { exact: true }),
    z: surface.getByText('z', { exact: true }),
  };
}

/** The legend's two rows (each a line sample and its words). */
function legendRows(surface: Locator): Locator[] {
  return [surface.getByText(/^(the cube’s axes|cube)$/), surface.getByText(/^(world axes|world)$/)].map((words) => words.locator('..'));
}


/** The height, px, of the rows in the box holding a pixel darker than luma 120 (a dark glyph on a light view). */
function glyphHeight(p: Picture, box: Box): number {
  let top = Infinity;
  let bottom = -Infinity;
  for (let y = Math.max(0, Math.floor(box.y)); y < Math.min(p.height, box.y + box.height); y++) {
    for (let x = Math.max(0, Math.floor(box.x)); x < Math.min(p.width, box.x + box.width); x++) {
      if (luma(pixel(p, x, y)) < 120) {
        top = Math.min(top, y);
        bottom = Math.max(bottom, y);
      }
    }
  }
  return bottom >= top ? bottom - top + 1 : 0;
}

/** Every check of size and place for the letters and the legend in one view. */
async function expectReadableAndClear(surface: Locator, label: string): Promise<void> {
  const { width, height } = (await surface.boundingBox())!;
  const p = await picture(surface);
  const boxes: [string, Box][] = [];
  for (const [name, letter] of Object.entries(letters(surface))) {
    await expect(letter, `${label}: the letter ${name}`).toBeVisible();
    const box = await boxIn(surface, letter);
    boxes.push([`letter ${name}`, box]);
    const fontPx = parseFloat(await letter.evaluate((el) => getComputedStyle(el).fontSize));
    expect(fontPx, `${label}: letter ${name}'s font size`).toBeGreaterThanOrEqual(12);
    // A 12 px italic x is about 7 px tall on screen; y and z more.
    expect(glyphHeight(p, box), `${label}: letter ${name}'s drawn height`).toBeGreaterThanOrEqual(6);
  }
  for (const [i, row] of legendRows(surface).entries()) {
    await expect(row, `${label}: legend row ${i}`).toBeVisible();
    const box = await boxIn(surface, row);
    boxes.push([`legend row ${i}`, box]);
    const fontPx = parseFloat(await row.evaluate((el) => getComputedStyle(el).fontSize));
    expect(fontPx, `${label}: legend font size`).toBeGreaterThanOrEqual(11);
    expect(glyphHeight(p, box), `${label}: legend row ${i}'s drawn height`).toBeGreaterThanOrEqual(6);
  }
  for (const [name, box] of boxes) {
    expect(nearestInR(box, width, height), `${label}: ${name} keeps off the cube`).toBeGreaterThanOrEqual(CUBE_REACH);
    expect(box.x, `${label}: ${name} inside the view`).toBeGreaterThanOrEqual(0);
    expect(box.y, `${label}: ${name} inside the view`).toBeGreaterThanOrEqual(0);
    expect(box.x + box.width, `${label}: ${name} inside the view`).toBeLessThanOrEqual(width + 0.5);
    expect(box.y + box.height, `${label}: ${name} inside the view`).toBeLessThanOrEqual(height + 0.5);
  }
  // No two overlap.
  for (const [i, [a, p1]] of boxes.entries()) {
    for (const [b, p2] of boxes.slice(i + 1)) {
      const apart = p1.x + p1.width <= p2.x || p2.x + p2.width <= p1.x || p1.y + p1.height <= p2.y || p2.y + p2.height <= p1.y;
      expect(apart, `${label}: ${a} and ${b} overlap`).toBe(true);
    }
  }
}

/**
 * The face in front, seen square on, is all face colour between its own label (the middle, |x| ≤ 0.24 R,
 * |y| ≤ 0.15 R) and its edges (at 0.5 · 6/5.5 / 1.6 = 0.341 R): no letter, grey or white, lies on it.
 */
function greyOnFrontFace(p: Picture): string[] {
  const radius = Math.min(p.width, p.height) / 2;
  const grey: string[] = [];
  for (let v = -0.3; v <= 0.3; v += 1 / radius) {
    for (let u = -0.3; u <= 0.3; u += 1 / radius) {
      if (Math.abs(u) <= 0.24 && Math.abs(v) <= 0.15) continue;
      const c = pixel(p, p.width / 2 + u * radius, p.height / 2 - v * radius);
      if (saturation(c) < 30) grey.push(`(${u.toFixed(3)} R, ${v.toFixed(3)} R): rgb(${c.r}, ${c.g}, ${c.b})`);
    }
  }
  return grey;
}

test.describe('the letters never cover the cube', () => {
  // Each rotation puts one face square on in front: by hand, R_y(−90°) takes +X to +z, R_x(90°) takes +Y to +z, …
  const FACES = [
    ['+Z', ['0', '0', '1', '0']],
    ['+X', ['0', '1', '0', '-90']],
    ['−X', ['0', '1', '0', '90']],
    ['+Y', ['1', '0', '0', '90']],
    ['−Y', ['1', '0', '0', '-90']],
    ['−Z', ['0', '1', '0', '180']],
  ] as const;

  test('with each face in front, nothing is drawn over that face', async ({ page }) => {
    await openApp(page);
    for (const [face, axisAngle] of FACES) {
      await test.step(`${face} in front`, async () => {
        await applyForm(page, 'axisAngle', axisAngle);
        await expect.poll(async () => greyOnFrontFace(await picture(cubeCanvas(page))), `${face} face`).toEqual([]);
      });
    }
  });

  test('at tilted rotations, no face colour reaches a letter or the legend, all 0.64 R or more from the centre', async ({ page }) => {
    test.slow(); // many screenshots
    await openApp(page);
    const surface = cubeCanvas(page);
    for (const euler of [['30', '20', '10'], ['-50', '70', '130'], ['45', '35.26', '0']] as const) {
      await test.step(`Euler ${euler.join(', ')}`, async () => {
        await applyForm(page, 'euler', euler);
        await expectReadableAndClear(surface, `Euler ${euler.join(', ')}`);
        const p = await picture(surface);
        for (const target of [...Object.values(letters(surface)), ...legendRows(surface)]) {
          const box = await boxIn(surface, target);
          let face = 0;
          for (let y = Math.ceil(box.y); y < box.y + box.height; y++) {
            for (let x = Math.ceil(box.x); x < box.x + box.width; x++) if (saturation(pixel(p, x, y)) >= 60) face++;
          }
          expect(face, `face-coloured pixels under ${await target.textContent()}`).toBe(0);
        }
      });
    }
  });
});

test.describe('readable at every size', () => {
  const SIZES = [
    [150, 150],
    [200, 150],
    [150, 220],
    [249, 249],
    [300, 300],
  ] as const;

  test('in <arcball-viewer> elements from 150 px: letters of 12 px or more, a legend of 11 px or more', async ({ page }) => {
    await serveHostPage(
      page,
      'sizes.html',
      elementHostHtml(
        SIZES.map(([w, h], i) => `<arcball-viewer id="v${i}" euler="30,20,10" style="width: ${w}px; height: ${h}px"></arcball-viewer>`).join('\n'),
      ),
    );
    await page.goto('./sizes.html');
    for (const [i, [w, h]] of SIZES.entries()) {
      const surface = cubeSurface(page.locator(`#v${i}`));
      await expect(surface).toBeVisible();
      await expectReadableAndClear(surface, `${w}×${h}`);
    }
    // Small views say it shortly; larger ones in full.
    await expect(cubeSurface(page.locator('#v0')).getByText('world', { exact: true })).toBeVisible();
    await expect(cubeSurface(page.locator('#v4')).getByText('world axes', { exact: true })).toBeVisible();
    await expect(cubeSurface(page.locator('#v4')).getByText('the cube’s axes', { exact: true })).toBeVisible();
  });

  test('in the app, and in a 150 × 150 ?embed', async ({ page }) => {
    await openApp(page);
    await expectReadableAndClear(cubeCanvas(page), 'the app');
    await page.setViewportSize({ width: 150, height: 150 });
    await page.goto('./?embed#euler=30,20,10');
    await expectReadableAndClear(cubeCanvas(page), '?embed at 150 × 150');
  });
});

test.describe('forced colors (a dark high-contrast theme)', () => {
  test.beforeEach(async ({ page }) => {
    await page.emulateMedia({ forcedColors: 'active', colorScheme: 'dark' });
  });

  test('the letters and the legend take the theme’s colours, with a contrast of 4.5 or more', async ({ page }) => {
    await openApp(page);
    const surface = cubeCanvas(page);
    const p = await picture(surface);
    for (const [name, letter] of Object.entries(letters(surface))) {
      expect(contrastIn(p, await boxIn(surface, letter)), `letter ${name}`).toBeGreaterThanOrEqual(4.5);
    }
    for (const [i, row] of legendRows(surface).entries()) {
      expect(contrastIn(p, await boxIn(surface, row)), `legend row ${i}`).toBeGreaterThanOrEqual(4.5);
    }
  });

  test('the focus ring shows', async ({ page }) => {
    await openApp(page);
    const surface = cubeCanvas(page);
    const top = async () => {
      const p = await picture(surface);
      return pixel(p, p.width / 2, 1);
    };
    const unfocused = await top();
    let focused = false;
    for (let i = 0; i < 30 && !focused; i++) {
      await page.keyboard.press('Tab');
      focused = await surface.evaluate((el) => el === document.activeElement);
    }
    expect(focused, 'Tab reaches the cube').toBe(true);
    const ring = await top();
    const difference = Math.max(Math.abs(ring.r - unfocused.r), Math.abs(ring.g - unfocused.g), Math.abs(ring.b - unfocused.b));
    expect(difference, `the top edge is ${JSON.stringify(unfocused)} unfocused and ${JSON.stringify(ring)} focused`).toBeGreaterThan(100);
  });
});

test('the legend says what solid and dashed mean, and the letters name the world axes', async ({ page }: { page: Page }) => {
  await openApp(page);
  const surface = cubeCanvas(page);
  await expect(surface.getByText('the cube’s axes', { exact: true })).toBeVisible();
  await expect(surface.getByText('world axes', { exact: true })).toBeVisible();
  // Solid beside the cube's, dashed beside the world's: the samples differ (dashes have gaps).
  const [solidRow, dashedRow] = legendRows(surface);
  const p = await picture(surface);
  const sampleRun = async (row: Locator) => {
    const box = await boxIn(surface, row);
    // The sample is the row's first 14 px; count light gaps along its darkest line, inside its ends.
    let darkestRow = 0;
    let darkest = Infinity;
    const x0 = Math.ceil(box.x) + 1;
    for (let y = Math.ceil(box.y); y < box.y + box.height; y++) {
      let sum = 0;
      for (let x = x0; x < x0 + 12; x++) sum += luma(pixel(p, x, y));
      if (sum < darkest) [darkest, darkestRow] = [sum, y];
    }
    let gaps = 0;
    let inGap = false;
    for (let x = x0; x < x0 + 12; x++) {
      const light = luma(pixel(p, x, darkestRow)) > 180;
      if (light && !inGap) gaps++;
      inGap = light;
    }
    return gaps;
  };
  expect(await sampleRun(solidRow!)).toBe(0);
  expect(await sampleRun(dashedRow!)).toBeGreaterThanOrEqual(2);
});
