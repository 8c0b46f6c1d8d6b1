/**
 * The page draws only when something changes: no animation loop while idle, one frame per change.
 * requestAnimationFrame is counted from before the app starts.
 */

import { cubeCanvas } from './support/app';
import { cubeView, expect, test } from './support/fixtures';

declare global {
  interface Window {
    /** rAF callbacks waiting, and animation frames in which any ran. */
    __frames: { pending: number; ran: number; waitTwoFrames(): Promise<void> };
  }
}

test.beforeEach(async ({ page }) => {
  await page.addInitScript(() => {
    const request = window.requestAnimationFrame.bind(window);
    const cancel = window.cancelAnimationFrame.bind(window);
    const pending = new Set<number>();
    const frames = {
      get pending() {
        return pending.size;
      },
      ran: 0,
      // Two frames of the page's own clock, not counted: long enough for a loop to have asked for its next frame.
      waitTwoFrames: () => new Promise<void>((resolve) => request(() => request(() => resolve()))),
    };
    window.__frames = frames;
    // Frames, not callbacks: the view and the panel may each have one in the same frame (same timestamp).
    let lastTime = -1;
    window.requestAnimationFrame = (callback) => {
      const id = request((time) => {
        pending.delete(id);
        if (time !== lastTime) frames.ran++;
        lastTime = time;
        callback(time);
      });
      pending.add(id);
      return id;
    };
    window.cancelAnimationFrame = (id) => {
      pending.delete(id);
      cancel(id);
    };
  });
});

const frames = (page: import('@playwright/test').Page) =>
  page.evaluate(() => ({ pending: window.__frames.pending, ran: window.__frames.ran }));

test.describe('drawing on demand', () => {
  test('an idle page asks for no frames', async ({ page }) => {
    await page.goto('./');
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
    await expect.poll(async () => (await frames(page)).pending).toBe(0);
    const before = await frames(page);
    expect(before.ran).toBeGreaterThan(0); // it did draw the first frame
    await page.evaluate(() => window.__frames.waitTwoFrames());
    expect(await frames(page)).toEqual(before);
  });

  test('one key press draws one frame, then nothing more', async ({ page }) => {
    await page.goto('./');
    await expect.poll(async () => (await frames(page)).pending).toBe(0);
    const before = await frames(page);
    await cubeCanvas(page).press('ArrowRight');
    await expect(cubeView(page)).not.toHaveAttribute('data-quaternion', '1,0,0,0');
    await expect.poll(async () => (await frames(page)).pending).toBe(0);
    await page.evaluate(() => window.__frames.waitTwoFrames());
    expect(await frames(page)).toEqual({ pending: 0, ran: before.ran + 1 });
  });

  test('a course page of thirty cubes, once drawn, asks for no frames; a change to one draws one frame', async ({ page }) => {
    test.slow(); // 31 software-rendered views on a 2-core machine
    await page.goto('./embed-example.html');
    await page.waitForFunction(() => customElements.get('arcball-viewer') !== undefined);
    await expect(page.locator('#thirty arcball-viewer')).toHaveCount(30);
    await expect.poll(async () => (await frames(page)).pending).toBe(0);
    const before = await frames(page);
    expect(before.ran).toBeGreaterThan(0);
    await page.evaluate(() => window.__frames.waitTwoFrames());
    expect(await frames(page)).toEqual(before);

    await page.evaluate(() => {
      (document.querySelector('#thirty arcball-viewer') as HTMLElement & { quaternion: number[] }).quaternion = [0, 1, 0, 0];
    });
    await expect.poll(async () => (await frames(page)).pending).toBe(0);
    await page.evaluate(() => window.__frames.waitTwoFrames());
    expect(await frames(page)).toEqual({ pending: 0, ran: before.ran + 1 });
  });
});
