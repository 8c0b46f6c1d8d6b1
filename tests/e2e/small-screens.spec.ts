/**
 * On a phone, at 200 % zoom (a 1280 px screen shows 640 px of CSS), on a tiny 320×256 window, and on a desktop: a
 * keyboard user reaches every control, and each one is in view and uncovered when it takes the focus (WCAG 2.4.11:
 * focus not obscured); nothing overlaps (the hint, Copy link, the fields); the page never scrolls sideways.
 */

import type { Page } from '@playwright/test';
import { expect, test } from './support/fixtures';
import { VIEWPORTS, overlappingPairs, sidewaysScroll, tabThrough } from './support/layout';

/** What must never overlap each other: every control, label and line of text of the page. */
const BOXES = [
  'h1', '.app-header p', '.hint', '#copy-link', '#copy-status', '#copy-link-text', '.arcball-view',
  'main input', 'main select', 'main button', 'main textarea', 'main a[href]', '.field-label', '.setting-legend',
  'fieldset.setting label', '.rep h2', '.convention', '.note', 'main pre', 'summary',
].join(', ');

/** The controls a keyboard user must be able to reach: focusable, shown, and one per radio group. */
async function reachableControls(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const seenGroups = new Set<string>();
    const out: string[] = [];
    for (const el of document.querySelectorAll<HTMLElement>('input, select, button, textarea, a[href], [tabindex]')) {
      if (el.tabIndex < 0 || (el as HTMLButtonElement).disabled || el.getClientRects().length === 0) continue;
      if (el instanceof HTMLInputElement && el.type === 'radio') {
        if (seenGroups.has(el.name)) continue;
        seenGroups.add(el.name);
      }
      const label = el.getAttribute('name') ?? el.getAttribute('aria-label') ?? el.textContent?.trim().slice(0, 30) ?? '';
      out.push(`<${el.tagName.toLowerCase()} ${label}>`);
    }
    return out;
  });
}

for (const { name, width, height } of VIEWPORTS) {
  test(`${name} (${width}×${height}): every control reachable and uncovered when focused, no overlap, no sideways scroll`, async ({ page }) => {
    await page.setViewportSize({ width, height });
    await page.goto('./#euler=-179.999999,-89.999999,-179.999999');
    await expect(page.locator('input[name="euler.phi"]')).toHaveValue('-179.999999');

    expect(await sidewaysScroll(page), 'the page scrolls sideways by').toBeLessThanOrEqual(0);
    expect(await overlappingPairs(page, BOXES)).toEqual([]);

    const stops = await tabThrough(page);
    const hidden = stops.filter((s) => !s.inViewport || !s.uncovered).map((s) => `${s.what}${s.inViewport ? '' : ' out of view'}${s.uncovered ? '' : ' covered'}`);
    expect(hidden, 'controls hidden when focused').toEqual([]);
    // Radios: Tab reaches the checked one of each group (the arrow keys move within it).
    const reached = stops.map((s) => s.what.replace(/=[^>]*>$/, '>'));
    expect(reached.sort()).toEqual((await reachableControls(page)).sort());
    expect(stops.length).toBeGreaterThan(30);
    // Still no sideways scroll after the focus has moved everything into view once.
    expect(await sidewaysScroll(page)).toBeLessThanOrEqual(0);
  });
}
