/**
 * Embedding the app in a course page: ?embed shows the cube alone, filling its frame, with an "Open full view"
 * link at the current rotation; ?readonly locks the rotation; both take a fragment; and in iframes of any size the
 * cube fills the frame without scrollbars.
 */

import type { FrameLocator, Locator, Page } from '@playwright/test';
import { cubeView, expect, readQuaternion, test } from './support/fixtures';
import { dragAcross, rotationDistance, serveHostPage } from './support/embedding';
import { cubeSurface } from './support/canvas';
import { cubeProblem, readCanvasPixels } from './support/pixels';

const DEG = Math.PI / 180;

/** R = Rz(ψ)·Ry(θ)·Rx(φ) as a quaternion qz ⊗ qy ⊗ qx, angles in degrees (written out here, not taken from the app). */
function eulerDegToQuat(phi: number, theta: number, psi: number): number[] {
  const [cx, sx] = [Math.cos((phi * DEG) / 2), Math.sin((phi * DEG) / 2)];
  const [cy, sy] = [Math.cos((theta * DEG) / 2), Math.sin((theta * DEG) / 2)];
  const [cz, sz] = [Math.cos((psi * DEG) / 2), Math.sin((psi * DEG) / 2)];
  return [
    cz * cy * cx + sz * sy * sx,
    cz * cy * sx - sz * sy * cx,
    cz * sy * cx + sz * cy * sx,
    sz * cy * cx - cz * sy * sx,
  ];
}

/** The cube: role application, or img when read-only (support/canvas.ts). */
function cubeCanvas(scope: Page | FrameLocator): Locator {
  return cubeSurface(scope);
}

function fullViewLink(scope: Page | FrameLocator): Locator {
  return scope.getByRole('link', { name: /Open full view/ });
}

async function expectRotation(view: Locator, expected: readonly number[]): Promise<void> {
  await expect.poll(async () => rotationDistance(await readQuaternion(view), expected)).toBeLessThan(1e-12);
}

/** The full-view link points at the app without ?embed/?readonly, at exactly the view's rotation. */
async function expectFullViewLinkAt(link: Locator, view: Locator): Promise<void> {
  await expect
    .poll(async () => {
      const href = await link.getAttribute('href');
      const q = await view.getAttribute('data-quaternion');
      if (!href || !q) return 'no href or no data-quaternion';
      const url = new URL(href);
      return url.search === '' && url.hash === `#q=${q}` ? 'ok' : `href ${href}, data-quaternion ${q}`;
    })
    .toBe('ok');
}

/** Inside a document: whether it scrolls, and how the canvas sits in the viewport. */
function layoutOf() {
  const root = document.documentElement;
  const canvas = document.querySelector('canvas');
  const rect = canvas?.getBoundingClientRect();
  return {
    innerWidth: window.innerWidth,
    innerHeight: window.innerHeight,
    scrollWidth: root.scrollWidth,
    clientWidth: root.clientWidth,
    scrollHeight: root.scrollHeight,
    clientHeight: root.clientHeight,
    bodyScrollWidth: document.body.scrollWidth,
    bodyScrollHeight: document.body.scrollHeight,
    canvas: rect ? { x: rect.x, y: rect.y, width: rect.width, height: rect.height } : null,
  };
}

type Layout = ReturnType<typeof layoutOf>;

function expectFillsWithoutScrollbars(layout: Layout, width: number, height: number): void {
  expect(layout.innerWidth).toBe(width);
  expect(layout.innerHeight).toBe(height);
  expect(layout.scrollWidth, 'no horizontal scrollbar').toBeLessThanOrEqual(layout.clientWidth);
  expect(layout.scrollHeight, 'no vertical scrollbar').toBeLessThanOrEqual(layout.clientHeight);
  // Scrollbars would take from the client area.
  expect(layout.clientWidth).toBe(width);
  expect(layout.clientHeight).toBe(height);
  expect(layout.canvas).not.toBeNull();
  const c = layout.canvas!;
  expect(Math.abs(c.x)).toBeLessThanOrEqual(1);
  expect(Math.abs(c.y)).toBeLessThanOrEqual(1);
  expect(Math.abs(c.width - width)).toBeLessThanOrEqual(1);
  expect(Math.abs(c.height - height)).toBeLessThanOrEqual(1);
}

test.describe('?embed', () => {
  test('shows only the cube, filling the viewport, and an "Open full view" link at the current rotation', async ({ page }) => {
    await page.goto('./?embed');
    const canvas = cubeCanvas(page);
    await expect(canvas).toBeVisible();
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
    await expect(page.getByRole('form')).toHaveCount(0);
    await expect(page.getByRole('button', { name: 'Copy link' })).toBeHidden();
    // The page's one heading stays for screen readers (a page needs one), visually hidden: its header is 1 px.
    const heading = page.getByRole('heading', { name: 'ARCBALL', level: 1 });
    await expect(heading).toHaveCount(1);
    const header = await heading.evaluate((el) => el.closest('header')!.getBoundingClientRect().toJSON() as DOMRect);
    expect([header.width, header.height]).toEqual([1, 1]);

    const viewport = page.viewportSize()!;
    expectFillsWithoutScrollbars(await page.evaluate(layoutOf), viewport.width, viewport.height);
    await expect.poll(async () => cubeProblem(await readCanvasPixels(canvas))).toBe('');

    const link = fullViewLink(page);
    await expect(link).toBeVisible();
    await expectFullViewLinkAt(link, cubeView(page));
    expect(new URL((await link.getAttribute('href'))!).hash).toBe('#q=1,0,0,0');

    await dragAcross(page, canvas, 120, 50);
    await expect(cubeView(page)).not.toHaveAttribute('data-quaternion', '1,0,0,0');
    await expectFullViewLinkAt(link, cubeView(page));
    // The URL of the embed follows the rotation too.
    await expect.poll(() => new URL(page.url()).hash).toBe(`#q=${await cubeView(page).getAttribute('data-quaternion')}`);
  });

  test('the full-view link opens the full app at the same rotation', async ({ page, context }) => {
    await page.goto('./?embed#euler=30,20,10');
    await expectRotation(cubeView(page), eulerDegToQuat(30, 20, 10));
    const q = await cubeView(page).getAttribute('data-quaternion');
    const [full] = await Promise.all([context.waitForEvent('page'), fullViewLink(page).click()]);
    await expect(cubeView(full)).toHaveAttribute('data-quaternion', q!);
    await expect(full.getByRole('form', { name: 'Quaternion' })).toBeVisible();
    expect(new URL(full.url()).search).toBe('');
    await full.close();
  });

  test('in a 160 px frame the cube\'s letters x′ y′ z′ keep off the "Open full view" link', async ({ page }) => {
    await page.setViewportSize({ width: 160, height: 160 });
    // A half turn about z: y′ points down, to where the link sits (the example page's small frame).
    await page.goto('./?embed&readonly#axisAngle=0,0,1,180');
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', /^\S+$/);
    const link = await fullViewLink(page).boundingBox();
    expect(link).not.toBeNull();
    await expect(cubeView(page).getByText('x′', { exact: true })).toBeVisible();
    for (const name of ['x′', 'y′', 'z′']) {
      const letter = cubeView(page).getByText(name, { exact: true });
      if (!(await letter.isVisible())) continue;
      const box = (await letter.boundingBox())!;
      const apart = box.x + box.width <= link!.x || link!.x + link!.width <= box.x || box.y + box.height <= link!.y || link!.y + link!.height <= box.y;
      expect(apart, `${name} at ${JSON.stringify(box)} under the link at ${JSON.stringify(link)}`).toBe(true);
    }
  });

  test('?embed#euler=30,20,10 shows that rotation', async ({ page }) => {
    await page.goto('./?embed#euler=30,20,10');
    await expectRotation(cubeView(page), eulerDegToQuat(30, 20, 10));
    await expect(page.getByRole('form')).toHaveCount(0);
  });

  test('a bad fragment in an embed shows the notice over the cube and starts at the identity', async ({ page }) => {
    await page.goto('./?embed#q=0,0,0,0');
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
    await expect(page.getByRole('alert')).toHaveText(/Starting from no rotation \(the identity\) instead\.$/);
    const viewport = page.viewportSize()!;
    const layout = await page.evaluate(layoutOf);
    expect(layout.scrollHeight).toBeLessThanOrEqual(layout.clientHeight);
    expect(Math.abs(layout.canvas!.height - viewport.height)).toBeLessThanOrEqual(1);
  });
});

test.describe('?readonly', () => {
  async function expectLocked(page: Page): Promise<void> {
    const view = cubeView(page);
    const before = await view.getAttribute('data-quaternion');
    expect(before).not.toBeNull();
    const canvas = cubeCanvas(page);
    await dragAcross(page, canvas, 120, 60);
    await canvas.focus();
    for (const key of ['ArrowRight', 'ArrowLeft', 'ArrowUp', 'ArrowDown', 'Shift+ArrowRight']) await page.keyboard.press(key);
    // A change would be synchronous with the events; check after one more frame for good measure.
    await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(resolve)));
    await expect(view).toHaveAttribute('data-quaternion', before!);
  }

  test('a drag and the arrow keys leave the rotation as it is; the forms show it but have no Apply or Reset', async ({ page }) => {
    await page.goto('./?readonly#axisAngle=0,0,1,180');
    await expectRotation(cubeView(page), [0, 0, 0, 1]);
    // Read-only, the cube says so in its name, and is an image rather than a control.
    await expect(page.getByRole('img', { name: /^Cube view \(read-only\)/ })).toBeVisible();
    await expect(page.getByRole('application', { name: /^Cube view/ })).toHaveCount(0);
    await expectLocked(page);
    const quat = page.getByRole('form', { name: 'Quaternion' });
    await expect(quat).toBeVisible();
    await expect(quat.locator('input[name="quat.z"]')).toHaveValue('1');
    await expect(quat.locator('input[name="quat.w"]')).not.toBeEditable();
    await expect(page.getByRole('button', { name: 'Apply' })).toHaveCount(0);
    await expect(page.getByRole('button', { name: 'Reset' })).toHaveCount(0);
    // Enter in a field applies nothing either.
    const held = (await cubeView(page).getAttribute('data-quaternion'))!;
    await quat.locator('input[name="quat.w"]').press('Enter');
    await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(resolve)));
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', held);
  });

  test('?embed&readonly: the cube alone, locked, at the fragment\'s rotation', async ({ page }) => {
    await page.goto('./?embed&readonly#euler=30,20,10');
    await expectRotation(cubeView(page), eulerDegToQuat(30, 20, 10));
    await expect(page.getByRole('form')).toHaveCount(0);
    const viewport = page.viewportSize()!;
    expectFillsWithoutScrollbars(await page.evaluate(layoutOf), viewport.width, viewport.height);
    await expectLocked(page);
    const link = fullViewLink(page);
    await expect(link).toBeVisible();
    await expectFullViewLinkAt(link, cubeView(page));
  });
});

test.describe('inside an iframe', () => {
  test('the example page: both iframes show their cube, filling the frame, without scrollbars', async ({ page }) => {
    await page.goto('./embed-example.html');
    const frames = page.locator('iframe[title^="ARCBALL cube"]');
    await expect(frames).toHaveCount(2);
    const expected = [
      { rotation: eulerDegToQuat(30, 20, 10), width: 320, height: 240, locked: false },
      { rotation: [0, 0, 0, 1], width: 160, height: 160, locked: true },
    ];
    for (const [i, { rotation, width, height, locked }] of expected.entries()) {
      const iframe = frames.nth(i);
      await iframe.scrollIntoViewIfNeeded();
      const frame = iframe.contentFrame();
      const view = frame.locator('[data-quaternion]');
      await expectRotation(view, rotation);
      await expect.poll(async () => cubeProblem(await readCanvasPixels(cubeCanvas(frame)))).toBe('');
      const layout = await cubeCanvas(frame).evaluate(layoutOf);
      expectFillsWithoutScrollbars(layout, width, height);
      await expect(frame.getByRole('form')).toHaveCount(0);
      await expect(fullViewLink(frame)).toBeVisible();

      const before = await view.getAttribute('data-quaternion');
      await dragAcross(page, cubeCanvas(frame), Math.min(60, width / 3), Math.min(30, height / 4));
      if (locked) {
        await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(resolve)));
        await expect(view).toHaveAttribute('data-quaternion', before!);
      } else {
        await expect(view).not.toHaveAttribute('data-quaternion', before!);
        await expectFullViewLinkAt(fullViewLink(frame), view);
      }
    }
  });

  const sizes = [
    { width: 150, height: 150, fragment: '#euler=30,20,10', rotation: eulerDegToQuat(30, 20, 10) },
    { width: 300, height: 200, fragment: '#axisAngle=1,1,1,120', rotation: [0.5, 0.5, 0.5, 0.5] },
    { width: 800, height: 600, fragment: '#q=0.5,0.5,0.5,0.5', rotation: [0.5, 0.5, 0.5, 0.5] },
  ];

  test('iframes of 150×150, 300×200 and 800×600 each show the cube filling the frame, without scrollbars', async ({ page }) => {
    await page.setViewportSize({ width: 1400, height: 900 });
    const iframes = sizes
      .map(
        ({ width, height, fragment }) =>
          `<iframe title="ARCBALL cube ${width}×${height}" src="./index.html?embed${fragment}" width="${width}" height="${height}" style="border: 0; display: block; margin: 8px"></iframe>`,
      )
      .join('\n');
    await serveHostPage(
      page,
      'iframe-host.html',
      `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Host</title><link rel="icon" href="./favicon.svg"></head><body>${iframes}</body></html>`,
    );
    await page.goto('./iframe-host.html');
    for (const [i, { width, height, rotation }] of sizes.entries()) {
      const iframe = page.locator('iframe').nth(i);
      await iframe.scrollIntoViewIfNeeded();
      const frame = iframe.contentFrame();
      const canvas = cubeCanvas(frame);
      await expect(canvas).toBeVisible();
      await expectRotation(frame.locator('[data-quaternion]'), rotation);
      await expect.poll(async () => cubeProblem(await readCanvasPixels(canvas)), `the ${width}×${height} frame shows the cube`).toBe('');
      const pixels = await readCanvasPixels(canvas);
      expect(pixels.width).toBe(width); // device pixel ratio 1
      expect(pixels.height).toBe(height);
      expectFillsWithoutScrollbars(await canvas.evaluate(layoutOf), width, height);
      await expect(fullViewLink(frame)).toBeVisible();
      // The canvas as the host page sees it: inside the iframe's box.
      const frameBox = (await iframe.boundingBox())!;
      const canvasBox = (await canvas.boundingBox())!;
      expect(Math.abs(canvasBox.x - frameBox.x)).toBeLessThanOrEqual(1);
      expect(Math.abs(canvasBox.width - frameBox.width)).toBeLessThanOrEqual(1);
      expect(Math.abs(canvasBox.height - frameBox.height)).toBeLessThanOrEqual(1);
    }

    // Each frame is its own app: dragging the small one changes it alone.
    const small = page.locator('iframe').nth(0).contentFrame();
    const large = page.locator('iframe').nth(2).contentFrame();
    const largeBefore = await large.locator('[data-quaternion]').getAttribute('data-quaternion');
    const smallBefore = await small.locator('[data-quaternion]').getAttribute('data-quaternion');
    await page.locator('iframe').nth(0).scrollIntoViewIfNeeded();
    await dragAcross(page, cubeCanvas(small), 50, 20);
    await expect(small.locator('[data-quaternion]')).not.toHaveAttribute('data-quaternion', smallBefore!);
    await expectFullViewLinkAt(fullViewLink(small), small.locator('[data-quaternion]'));
    await expect(large.locator('[data-quaternion]')).toHaveAttribute('data-quaternion', largeBefore!);
  });
});
