/**
 * Mounting and disposing an ARCBALL (src/app.ts mountArcball): disposing leaves its roots empty and releases the
 * shared renderer, disposing twice is harmless, and remounting (an element's panel or readonly toggled) keeps the
 * page's one WebGL context instead of destroying and recreating it.
 */

import path from 'node:path';
import type { Page } from '@playwright/test';
import { build } from 'vite';
import { expect, test } from './support/fixtures';
import { elementHostHtml, serveHostPage } from './support/embedding';
import { countWebglContexts, recordWebglContexts } from './support/webgl';

/** tests/e2e/support/mount-harness.ts and the app's sources, bundled in memory (once per worker). */
let harness: string | undefined;
async function harnessBundle(): Promise<string> {
  if (harness === undefined) {
    const result = await build({
      configFile: false,
      logLevel: 'silent',
      build: {
        write: false,
        target: 'es2022',
        minify: false,
        lib: { entry: path.resolve('tests/e2e/support/mount-harness.ts'), formats: ['es'], fileName: () => 'mount-harness.js' },
      },
    });
    const outputs = (Array.isArray(result) ? result : [result]) as { output: { type: string; code?: string }[] }[];
    harness = outputs[0]!.output.find((o) => o.type === 'chunk')!.code!;
  }
  return harness;
}

async function activeViews(page: Page): Promise<number> {
  return page.evaluate(() => (customElements.get('arcball-viewer') as unknown as { activeViews: number }).activeViews);
}

test('toggling panel and readonly on the only element remounts it on the same WebGL context; removing it empties it', async ({ page }) => {
  await recordWebglContexts(page);
  await page.clock.install();
  await serveHostPage(page, 'course-page.html', elementHostHtml(`<arcball-viewer id="v" euler="30,20,10"></arcball-viewer>`));
  await page.goto('./course-page.html');
  const element = page.locator('#v');
  await expect(element.getByRole('application', { name: /^Cube view/ })).toBeVisible();
  await page.clock.runFor(500);
  expect(await countWebglContexts(page)).toEqual({ made: 1, alive: 1 });
  const rotation = await element.locator('[data-quaternion]').getAttribute('data-quaternion');

  for (const { name, on, forms, role } of [
    { name: 'panel', on: true, forms: 5, role: 'application' },
    { name: 'readonly', on: true, forms: 5, role: 'img' },
    { name: 'readonly', on: false, forms: 5, role: 'application' },
    { name: 'panel', on: false, forms: 0, role: 'application' },
  ] as const) {
    await page.evaluate(({ name, on }) => document.getElementById('v')!.toggleAttribute(name, on), { name, on });
    await expect(element.getByRole('form')).toHaveCount(forms);
    await expect(element.getByRole(role, { name: /^Cube view/ })).toHaveCount(1);
    await expect(element.locator('[data-quaternion]')).toHaveAttribute('data-quaternion', rotation!);
    expect(await activeViews(page), `after ${name} ${on ? 'on' : 'off'}`).toBe(1);
    await page.clock.runFor(100);
  }
  // Any delayed release has had its time: still the first context, alive.
  await page.clock.runFor(60_000);
  expect(await countWebglContexts(page)).toEqual({ made: 1, alive: 1 });

  // Removed: nothing left inside, the renderer released.
  await page.evaluate(() => {
    const el = document.getElementById('v')!;
    (window as unknown as { __removed: Element }).__removed = el;
    el.setAttribute('panel', '');
    el.remove();
  });
  await page.clock.runFor(60_000);
  expect(await activeViews(page)).toBe(0);
  expect(
    await page.evaluate(() => {
      const shadow = (window as unknown as { __removed: Element }).__removed.shadowRoot!;
      const view = shadow.querySelector('.arcball-view')!;
      const panel = shadow.querySelector('.arcball-panel')!;
      return { view: view.childElementCount, panel: panel.childElementCount, quaternion: view.hasAttribute('data-quaternion') };
    }),
  ).toEqual({ view: 0, panel: 0, quaternion: false });
});

test('mountArcball: mount, dispose twice: no error, every root emptied, the renderer released', async ({ page }) => {
  test.setTimeout(60_000); // the bundle is built once per worker
  const code = await harnessBundle();
  await page.route('**/mount-harness.js', (route) => route.fulfill({ contentType: 'text/javascript', body: code }));
  await serveHostPage(
    page,
    'mount.html',
    '<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Mount</title></head>' +
      '<body><div id="view"></div><div id="panel"></div><div id="tools"></div></body></html>',
  );
  await page.goto('./mount.html');
  const result = await page.evaluate(async () => {
    const harness = (await import('./mount-harness.js' as string)) as {
      mount(view: HTMLElement, panel: HTMLElement, tools: HTMLElement): () => void;
      sharedRendererHolderCount(): number;
    };
    const roots = ['view', 'panel', 'tools'].map((id) => document.getElementById(id)!) as [HTMLElement, HTMLElement, HTMLElement];
    const frame = () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
    const snapshot = () => ({
      children: roots.map((r) => r.childElementCount),
      quaternion: roots[0].hasAttribute('data-quaternion'),
      holders: harness.sharedRendererHolderCount(),
    });
    const dispose = harness.mount(...roots);
    await frame();
    const mounted = snapshot();
    dispose();
    const disposed = snapshot();
    dispose();
    const disposedTwice = snapshot();
    // A shortcut after disposal reaches nothing and throws nothing.
    document.dispatchEvent(new KeyboardEvent('keydown', { key: 'z', ctrlKey: true, bubbles: true }));
    await frame();
    return { mounted, disposed, disposedTwice, after: snapshot() };
  });
  expect(result.mounted.children.every((n) => n > 0), `mounted: ${JSON.stringify(result.mounted)}`).toBe(true);
  expect(result.mounted).toMatchObject({ quaternion: true, holders: 1 });
  const empty = { children: [0, 0, 0], quaternion: false, holders: 0 };
  expect(result.disposed).toEqual(empty);
  expect(result.disposedTwice).toEqual(empty);
  expect(result.after).toEqual(empty);
});
