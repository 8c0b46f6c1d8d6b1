/**
 * A course page's only <arcball-viewer> keeps its WebGL context while the page toggles `panel` or `readonly` (the
 * element remounts its view, which lets go of the shared renderer and takes it again in the same task), and lets
 * it go once the element is removed: then no context is left alive.
 */

import { cubeSurface } from './support/canvas';
import { expect, test } from './support/fixtures';
import { elementHostHtml, serveHostPage } from './support/embedding';
import { cubeProblem, readCanvasPixels } from './support/pixels';
import { countWebglContexts, recordWebglContexts } from './support/webgl';

test('toggling panel and readonly keeps the one context; removing the element releases it', async ({ page }) => {
  await recordWebglContexts(page);
  await serveHostPage(page, 'one-viewer.html', elementHostHtml('<arcball-viewer id="a" euler="30,20,10"></arcball-viewer>'));
  await page.goto('./one-viewer.html');
  const viewer = page.locator('#a');
  await expect.poll(async () => cubeProblem(await readCanvasPixels(cubeSurface(viewer)))).toBe('');
  expect(await countWebglContexts(page)).toEqual({ made: 1, alive: 1 });

  for (const [name, present] of [
    ['panel', true],
    ['panel', false],
    ['readonly', true],
    ['readonly', false],
    ['panel', true],
  ] as const) {
    await test.step(`${present ? 'add' : 'remove'} ${name}`, async () => {
      await page.evaluate(({ name, present }) => document.querySelector('#a')!.toggleAttribute(name, present), { name, present });
      await expect.poll(async () => cubeProblem(await readCanvasPixels(cubeSurface(viewer)))).toBe('');
      expect(await countWebglContexts(page)).toEqual({ made: 1, alive: 1 });
      expect(await page.evaluate(() => (customElements.get('arcball-viewer') as unknown as { activeViews: number }).activeViews)).toBe(1);
    });
  }

  await page.evaluate(() => document.querySelector('#a')!.remove());
  expect(await page.evaluate(() => (customElements.get('arcball-viewer') as unknown as { activeViews: number }).activeViews)).toBe(0);
  // Released a task later.
  await expect.poll(() => countWebglContexts(page)).toEqual({ made: 1, alive: 0 });
});
