/**
 * Choosing what the view draws besides the cube (show.axis, show.bodyAxes, an exercise's target) and reading it:
 * each overlay is seen by its own pixels where it should be, and by none where it should not; a change draws one
 * frame and then nothing; the cube's own letters x′, y′, z′ are readable and never cover the cube; and on a page of
 * several cubes each view draws its own overlays.
 *
 * By hand, for the pixels: the camera is 6 units away and ±1.6 units span the smaller side (projectToR), so a point
 * at distance d in the screen's plane shows d/1.6 R from the centre; the cube reaches at most 0.866 units from its
 * centre, the rotation's axis 1.15 units (then its arrowhead), the cube's own axes 0.95.
 */

import type { Page } from '@playwright/test';
import { cubeCanvas } from './support/app';
import { colourIn, cubeSurface, projectToR } from './support/canvas';
import { cubeView, expect, test } from './support/fixtures';
import { elementHostHtml, serveHostPage } from './support/embedding';
import { frameCount, installClockAndFrameCounter, letTimePass } from './support/motion';
import { boxIn, contrastIn, isViolet, lead, picture, pixel, saturation, type Box, type Rgba } from './support/pixels';
import { hamilton, quatAbout } from '../support/rotation';

const checkbox = (page: Page, name: 'axis' | 'bodyAxes' | 'gimbal') => page.locator(`input[name="show.${name}"]`);

/** Lets the page draw, and checks that exactly one frame was drawn for it and that the page is idle again. */
async function expectOneFrame(page: Page, change: () => Promise<void>): Promise<void> {
  const before = await frameCount(page);
  await change();
  await letTimePass(page, 100);
  await letTimePass(page, 1000);
  expect(await frameCount(page)).toEqual({ pending: 0, ran: before.ran + 1 });
}

test.describe('the rotation’s axis (show.axis)', () => {
  test('is drawn through the cube, violet, out both sides; unchecked it is gone; each change draws one frame', async ({ page }) => {
    // 90° about (1, 1, 0)/√2, in the screen's plane: the axis leaves the cube on both sides and reaches past 1.05.
    await installClockAndFrameCounter(page);
    await page.goto('./#axisAngle=1,1,0,90');
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', /,/);
    await letTimePass(page, 200);
    const u = 1.05 * Math.SQRT1_2;
    const ends = [projectToR([u, u, 0]), projectToR([-u, -u, 0])];
    const violetEnds = async () => {
      const p = await picture(cubeCanvas(page));
      return ends.map(([x, y]) => isViolet(colourIn(p, x, y, 1)));
    };
    expect(await violetEnds()).toEqual([false, false]);
    await expectOneFrame(page, () => checkbox(page, 'axis').check());
    expect(await violetEnds()).toEqual([true, true]);
    await expectOneFrame(page, () => checkbox(page, 'axis').uncheck());
    expect(await violetEnds()).toEqual([false, false]);
  });
});

test.describe('the cube’s own axes (show.bodyAxes)', () => {
  test('unchecked, its arrows, its letters x′ y′ z′ and the legend’s “the cube’s axes” go; the world axes stay', async ({ page }) => {
    // 45° about z: the cube's x axis points up and right, its arrowhead (0.81 to 0.95 out) at 0.88·(0.707, 0.707).
    await installClockAndFrameCounter(page);
    await page.goto('./#axisAngle=0,0,1,45');
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', /,/);
    await letTimePass(page, 200);
    const surface = cubeCanvas(page);
    const [hx, hy] = projectToR([0.88 * Math.SQRT1_2, 0.88 * Math.SQRT1_2, 0]);
    const xLetter = surface.getByText('x′', { exact: true });
    const legendRow = surface.getByText('the cube’s axes', { exact: true });
    expect(lead(colourIn(await picture(surface), hx, hy, 1), 'r')).toBeGreaterThan(40);
    await expect(xLetter).toBeVisible();
    await expect(legendRow).toBeVisible();

    await expectOneFrame(page, () => checkbox(page, 'bodyAxes').uncheck());
    expect(lead(colourIn(await picture(surface), hx, hy, 1), 'r')).toBeLessThan(10);
    await expect(xLetter).toBeHidden();
    await expect(legendRow).toBeHidden();
    await expect(surface.getByText('world axes', { exact: true })).toBeVisible();
    await expect(surface.getByText('x', { exact: true })).toBeVisible();

    await expectOneFrame(page, () => checkbox(page, 'bodyAxes').check());
    expect(lead(colourIn(await picture(surface), hx, hy, 1), 'r')).toBeGreaterThan(40);
    await expect(xLetter).toBeVisible();
  });


  for (const euler of [['30', '20', '10'], ['-50', '70', '130'], ['120', '-30', '75']] as const) {
    test(`the letters x′ y′ z′ at Euler ${euler.join(', ')}: 12 px or more, contrast 4.5 or more, never over the cube`, async ({ page }) => {
      await page.goto(`./#euler=${euler.join(',')}`);
      await expect(cubeView(page)).toHaveAttribute('data-quaternion', /,/);
      const surface = cubeCanvas(page);
      await expect(surface.locator('.view-drawing')).toBeVisible();
      const withLetters = await picture(surface);
      const boxes: [string, Box][] = [];
      for (const name of ['x′', 'y′', 'z′']) {
        const letter = surface.getByText(name, { exact: true });
        if (!(await letter.isVisible())) continue; // its place is over the cube (in front of it or behind): not shown
        boxes.push([name, await boxIn(surface, letter)]);
        expect(parseFloat(await letter.evaluate((el) => getComputedStyle(el).fontSize)), `${name}: font size`).toBeGreaterThanOrEqual(12);
      }
      expect(boxes.length, 'some of the letters show').toBeGreaterThanOrEqual(1);
      // What lies under the letters: the same view without the cube's axes (arrows and letters), where every
      // saturated pixel off the world axes' lines is the cube's.
      await checkbox(page, 'bodyAxes').uncheck();
      // The letters and the legend's row go in the same frame as the arrows.
      await expect(surface.getByText('the cube’s axes', { exact: true })).toBeHidden();
      for (const [name] of boxes) await expect(surface.getByText(name, { exact: true })).toBeHidden();
      const under = await picture(surface);
      const cx = under.width / 2;
      const cy = under.height / 2;
      for (const [name, box] of boxes) {
        let cube = 0;
        for (let y = Math.ceil(box.y); y < box.y + box.height - 1; y++) {
          for (let x = Math.ceil(box.x); x < box.x + box.width - 1; x++) {
            const onWorldAxis = (x >= cx && Math.abs(y - cy) <= 3) || (y <= cy && Math.abs(x - cx) <= 3);
            if (!onWorldAxis && saturation(pixel(under, x, y)) >= 60) cube++;
          }
        }
        expect(cube, `${name}: pixels of the cube under it`).toBe(0);
        expect(contrastIn(withLetters, box), `${name}: contrast`).toBeGreaterThanOrEqual(4.5);
      }
    });
  }
});

test.describe('an exercise’s target', () => {
  test('shows as a translucent ghost where it is outside the cube; the cube itself stays solid, untinted', async ({ page }) => {
    // The target Ry(−90°)·Rx(45°), the cube at the identity: the ghost's +X face (red) is in front, as a square on its
    // corner, over the cube's blue +Z. The ghost (1.08 × the cube) then reaches 0.54·√2 = 0.764 out along x, past
    // the cube's front face (0.5 out, at 0.341 R): at (−0.45 R, 0) the ghost is seen, and nothing else (no world axis
    // points that way). Where the ghost's red face lies in front of the cube, at (0.2 R, 0.2 R), the cube shows as
    // without a target.
    const target = hamilton(quatAbout([0, 1, 0], -90), quatAbout([1, 0, 0], 45));
    const read = async (fragment: string) => {
      await page.goto(`./${fragment}`);
      await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
      const surface = cubeCanvas(page);
      await expect(surface.locator('.view-drawing')).toBeVisible();
      await expect.poll(async () => lead(colourIn(await picture(surface), 0.2, 0.2), 'b')).toBeGreaterThan(60); // drawn
      const p = await picture(surface);
      return { ghost: colourIn(p, -0.45, 0, 2), face: colourIn(p, 0.2, 0.2, 2) };
    };
    const without = await read('#q=1,0,0,0');
    await page.goto('about:blank');
    const withTarget = await read(`#q=1,0,0,0&target-q=${target.join(',')}`);
    const change = (a: Rgba, b: Rgba) => Math.max(Math.abs(a.r - b.r), Math.abs(a.g - b.g), Math.abs(a.b - b.b));
    expect(change(without.ghost, withTarget.ghost), `beside the cube: ${JSON.stringify(without.ghost)} → ${JSON.stringify(withTarget.ghost)}`).toBeGreaterThan(20);
    expect(saturation(withTarget.ghost), 'the ghost is tinted, not opaque').toBeLessThan(saturation(withTarget.face));
    expect(change(without.face, withTarget.face), 'the cube’s face').toBeLessThanOrEqual(2);
  });
});

test('on a page of several cubes, each draws its own overlays', async ({ page }) => {
  // Three elements share one renderer and one scene: the rings of the first (XYZ at lock: the outer ring, red, on
  // the circle of 0.675 R) must not show in the others, nor the second's ghost in the first or third.
  const viewer = (id: string, attributes: string) =>
    `<arcball-viewer id="${id}" euler-sequence="XYZ" euler="0,90,0" ${attributes} style="width: 260px; height: 260px"></arcball-viewer>`;
  await serveHostPage(
    page,
    'overlays.html',
    elementHostHtml([viewer('rings', 'show="gimbal"'), viewer('ghost', `target="${Math.cos(Math.PI / 8)},0,0,${Math.sin(Math.PI / 8)}"`), viewer('plain', '')].join('\n')),
  );
  await page.goto('./overlays.html');
  const ringShare = async (id: string) => {
    const p = await picture(cubeSurface(page.locator(`#${id}`)));
    let red = 0;
    let all = 0;
    for (let deg = 0; deg < 360; deg++) {
      if (Math.min(...[0, 90, 180, 270, 360].map((d) => Math.abs(deg - d))) <= 15) continue;
      const t = (deg * Math.PI) / 180;
      all++;
      if (lead(colourIn(p, 0.675 * Math.cos(t), 0.675 * Math.sin(t), 1), 'r') > 40) red++;
    }
    return red / all;
  };
  // The ghost, 45° about z, reaches 0.764 out along −y (see above); the cube, at R_y(90°) square on, 0.341 R; the
  // inner ring of the first view lies along x, its other rings and pivots further out.
  const ghostSpot = async (id: string) => colourIn(await picture(cubeSurface(page.locator(`#${id}`))), 0, -0.45, 1);
  await expect.poll(() => ringShare('rings')).toBeGreaterThan(0.9);
  expect(await ringShare('ghost')).toBeLessThan(0.05);
  expect(await ringShare('plain')).toBeLessThan(0.05);
  const plain = await ghostSpot('plain');
  const ghost = await ghostSpot('ghost');
  expect(Math.max(Math.abs(plain.r - ghost.r), Math.abs(plain.g - ghost.g), Math.abs(plain.b - ghost.b)), 'the ghost shows in its own view').toBeGreaterThan(15);
  const rings = await ghostSpot('rings');
  expect(Math.max(Math.abs(plain.r - rings.r), Math.abs(plain.g - rings.g), Math.abs(plain.b - rings.b)), 'and not in the rings’ view').toBeLessThanOrEqual(3);
});
