/**
 * The page draws only when something changes: no animation loop while idle, one frame per change.
 * requestAnimationFrame is counted from before the app starts.
 */

import { cubeCanvas } from './support/app';
import { cubeView, expect, test } from './support/fixtures';
import { countFrames, frameCount as frames } from './support/motion';

test.beforeEach(async ({ page }) => {
  await page.addInitScript(countFrames);
});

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

test.describe('drawing on demand after the teaching tools (issue 10)', () => {
  // On Playwright's clock, paused: frames run only in runFor.
  const settle = async (page: import('@playwright/test').Page) => {
    await page.clock.runFor(2_000); // past Play (1.5 s), a step (1 s), the URL update (250 ms), a key burst (500 ms)
    await expect.poll(async () => (await frames(page)).pending).toBe(0);
    return frames(page);
  };
  const expectIdle = async (page: import('@playwright/test').Page, after: string) => {
    const before = await settle(page);
    await page.clock.runFor(3_000);
    expect(await frames(page), `frames drawn while idle after ${after}`).toEqual(before);
    return before.ran;
  };

  test('after Play, Euler steps, a Turn, an Undo and a target match, an idle page draws no frame', async ({ page }) => {
    test.slow(); // many steps in one page; SwiftShader on a loaded machine
    await page.clock.install({ time: 0 });
    await page.clock.pauseAt(1_000);
    // Init scripts run in the order they were added: count again, on top of the clock's requestAnimationFrame.
    await page.addInitScript(countFrames);
    await page.goto('./#euler=0,0,45&target-euler=0,0,90');
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', /^0\.92/);
    let ran = await expectIdle(page, 'loading');
    const button = (name: string) => page.getByRole('button', { name, exact: true });
    const steps: [string, () => Promise<void>][] = [
      ['Play', () => button('Play').click()],
      ['Euler steps and Play steps', async () => {
        await button('Euler steps').click();
        await button('Play steps').click();
        await page.clock.runFor(3_000);
      }],
      ['Close steps', () => button('Close steps').click()],
      ['a Turn (+90° about z)', () => page.getByRole('button', { name: 'Plus 90° about z', exact: true }).click()],
      ['an Undo', () => button('Undo').click()],
      ['a Turn onto the target (45° about z)', async () => {
        await page.locator('select[name="turn.axis"]').selectOption('z');
        await page.locator('input[name="turn.angle"]').fill('45');
        await button('Turn').click();
        await page.clock.runFor(100);
        await expect(page.getByRole('status').filter({ hasText: /^Matched/ })).toBeVisible();
      }],
    ];
    for (const [what, act] of steps) {
      await act();
      const now = await expectIdle(page, what);
      expect(now, `${what} drew`).toBeGreaterThan(ran);
      ran = now;
    }
  });
});
