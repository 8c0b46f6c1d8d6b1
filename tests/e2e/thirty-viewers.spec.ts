/**
 * Thirty cubes on one course page (public/embed-example.html): browsers keep only about 16 WebGL contexts, so the
 * views share one renderer. Every cube must show, stay interactive, and no context may be lost.
 */

import { expect, test } from './support/fixtures';
import { dragAcross, rotationDistance, webglContextProblems } from './support/embedding';
import { cubeSurface } from './support/canvas';
import { cubeProblem, readViewerPixels } from './support/pixels';

test('thirty <arcball-viewer> elements all show their cube, stay interactive, and lose no WebGL context', async ({
  page,
  consoleProblems,
}) => {
  test.slow(); // 30 software-rendered views on a 2-core machine
  await page.goto('./embed-example.html');
  await page.waitForFunction(() => customElements.get('arcball-viewer') !== undefined);
  const viewers = page.locator('#thirty arcball-viewer');
  await expect(viewers).toHaveCount(30);
  // 30 in the grid and one with the panel; each holds the shared renderer.
  await expect.poll(() => page.evaluate(() => (customElements.get('arcball-viewer') as unknown as { activeViews: number }).activeViews)).toBe(31);

  // Each at its rotation: i·12° about (1, 1, 0).
  const rotations = await page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement & { quaternion: number[] }>('#thirty arcball-viewer')].map((el) => el.quaternion),
  );
  rotations.forEach((q, i) => {
    const half = (i * 12 * Math.PI) / 360;
    const s = Math.sin(half) / Math.SQRT2;
    expect(rotationDistance(q, [Math.cos(half), s, s, 0]), `viewer ${i}`).toBeLessThan(1e-12);
  });

  // Scroll through the whole page, one viewer after another.
  for (let i = 0; i < 30; i++) {
    const v = viewers.nth(i);
    await v.scrollIntoViewIfNeeded();
    await expect(cubeSurface(v)).toBeVisible();
  }
  await page.locator('iframe').last().scrollIntoViewIfNeeded();

  // Every one shows its cube, read from a screenshot of its own view.
  await expect
    .poll(async () => {
      const pixels = await readViewerPixels(page, '#thirty arcball-viewer');
      return pixels.flatMap((p, i) => {
        const problem = cubeProblem(p);
        return problem ? [`viewer ${i}: ${problem}`] : [];
      });
    })
    .toEqual([]);
  // The one with the panel too.
  await expect.poll(async () => (await readViewerPixels(page, '#with-panel')).map((p) => cubeProblem(p))).toEqual(['']);

  // A late one is still interactive: a drag turns it (and only it).
  const late = viewers.nth(27);
  const before = await late.evaluate((el) => (el as HTMLElement & { quaternion: number[] }).quaternion);
  const neighbour = await viewers.nth(26).evaluate((el) => (el as HTMLElement & { quaternion: number[] }).quaternion);
  await dragAcross(page, cubeSurface(late), 70, 30);
  await expect
    .poll(async () => rotationDistance(await late.evaluate((el) => (el as HTMLElement & { quaternion: number[] }).quaternion), before))
    .toBeGreaterThan(0.01);
  await expect(late.locator('[data-quaternion]')).toHaveAttribute(
    'data-quaternion',
    (await late.evaluate((el) => (el as HTMLElement & { quaternion: number[] }).quaternion)).join(','),
  );
  expect(await viewers.nth(26).evaluate((el) => (el as HTMLElement & { quaternion: number[] }).quaternion)).toEqual(neighbour);
  // It still draws after the drag.
  await expect.poll(async () => cubeProblem((await readViewerPixels(page, '#thirty figure:nth-child(28) arcball-viewer'))[0]!)).toBe('');

  // The first one, scrolled back to, too.
  const first = viewers.nth(0);
  await dragAcross(page, cubeSurface(first), -70, 30);
  await expect.poll(() => first.evaluate((el) => (el as HTMLElement & { quaternion: number[] }).quaternion)).not.toEqual([1, 0, 0, 0]);

  // No WebGL context trouble (too many contexts, a context lost); SwiftShader's ReadPixels note is allowed.
  expect(webglContextProblems([...consoleProblems.warnings, ...consoleProblems.errors])).toEqual([]);
});
