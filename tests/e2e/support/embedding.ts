/**
 * Helpers for the embedding and sharing tests: host pages served on the app's own origin, drags with the real
 * mouse, and rotations compared by value.
 */

import type { Locator, Page } from '@playwright/test';

/**
 * Serves `html` at `path` (e.g. "element-host.html", relative to the app's base URL) for this page only, so a host
 * page lives on the same origin as the built app and can use relative URLs like ./arcball-viewer.js.
 */
export async function serveHostPage(page: Page, path: string, html: string): Promise<void> {
  await page.route(`**/${path}`, (route) => route.fulfill({ status: 200, contentType: 'text/html; charset=utf-8', body: html }));
}

/** A minimal host page that loads the built element. */
export function elementHostHtml(body: string, head = ''): string {
  return `<!doctype html>
<html lang="en">
  <head>
    <meta charset="utf-8" />
    <title>A course page</title>
    <link rel="icon" href="./favicon.svg" type="image/svg+xml" />
    ${head}
    <script type="module" src="./arcball-viewer.js"></script>
  </head>
  <body>
    ${body}
  </body>
</html>`;
}

/** Drags with the mouse across `target`'s centre, from (−dx/2, −dy/2) to (+dx/2, +dy/2) around it, in steps. */
export async function dragAcross(page: Page, target: Locator, dx = 60, dy = 30): Promise<void> {
  await target.scrollIntoViewIfNeeded();
  const box = await target.boundingBox();
  if (!box) throw new Error('The drag target is not laid out (no bounding box).');
  const cx = box.x + box.width / 2;
  const cy = box.y + box.height / 2;
  await page.mouse.move(cx - dx / 2, cy - dy / 2);
  await page.mouse.down();
  await page.mouse.move(cx + dx / 2, cy + dy / 2, { steps: 8 });
  await page.mouse.up();
}

/** "w,x,y,z" → numbers. */
export function parseQuaternionText(text: string): number[] {
  return text.split(',').map(Number);
}

/** The largest component difference between a and the nearer of ±b (q and −q are the same rotation). */
export function rotationDistance(a: readonly number[], b: readonly number[]): number {
  if (a.length !== 4 || b.length !== 4 || [...a, ...b].some((v) => !Number.isFinite(v))) return Infinity;
  const plus = Math.max(...a.map((v, i) => Math.abs(v - b[i]!)));
  const minus = Math.max(...a.map((v, i) => Math.abs(v + b[i]!)));
  return Math.min(plus, minus);
}

export const COS45 = Math.SQRT1_2;

/** Warnings or errors about WebGL contexts: too many of them, or one lost. SwiftShader's ReadPixels stall note is fine. */
export function webglContextProblems(messages: readonly string[]): string[] {
  return messages.filter(
    (m) => /WebGL|context lost|CONTEXT_LOST/i.test(m) && !/GPU stall due to ReadPixels/i.test(m),
  );
}

/** Opens a course page with `body` (and `head`) that loads the built element, once <arcball-viewer> is defined. */
export async function openCoursePage(page: Page, body: string, head = ''): Promise<void> {
  await serveHostPage(page, 'course-page.html', elementHostHtml(body, head));
  await page.goto('./course-page.html');
  await page.waitForFunction(() => customElements.get('arcball-viewer') !== undefined);
}

/** The <arcball-viewer> with this id. */
export function viewer(page: Page, id: string): Locator {
  return page.locator(`arcball-viewer#${id}`);
}
