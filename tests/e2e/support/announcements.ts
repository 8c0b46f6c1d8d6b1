/**
 * What a screen reader would hear from the page's polite live regions (aria-live="polite"): every text a region
 * takes, in order, recorded by a MutationObserver from before the app starts. Works with page.clock (the observer
 * runs on microtasks, which the clock does not fake).
 */

import type { Page } from '@playwright/test';

declare global {
  interface Window {
    __announcements?: string[];
  }
}

/** Call before page.goto: records from the first script on. */
export async function recordAnnouncements(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const said: string[] = [];
    window.__announcements = said;
    const last = new WeakMap<Element, string>();
    const check = () => {
      for (const region of document.querySelectorAll('[aria-live="polite"]')) {
        const text = (region.textContent ?? '').trim();
        if (text !== (last.get(region) ?? '')) {
          last.set(region, text);
          if (text !== '') said.push(text);
        }
      }
    };
    new MutationObserver(check).observe(document, { subtree: true, childList: true, characterData: true, attributes: true });
  });
}

/** Everything said so far. */
export async function announcements(page: Page): Promise<string[]> {
  return page.evaluate(() => [...(window.__announcements ?? [])]);
}

/** Forgets what was said so far. */
export async function clearAnnouncements(page: Page): Promise<void> {
  await page.evaluate(() => window.__announcements?.splice(0));
}

/** The polite live regions in the document (for checking that there is one, and that it is polite). */
export async function politeRegions(page: Page): Promise<number> {
  return page.locator('[aria-live="polite"]').count();
}
