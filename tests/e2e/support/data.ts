/**
 * Helpers for the data feature, as a user finds it: the Data region and the Timeline region by role and name, inputs
 * by their public names, a file given through the file chooser.
 */

import type { Locator, Page } from '@playwright/test';
import { expect } from './fixtures';

export function dataRegion(page: Page): Locator {
  return page.getByRole('region', { name: 'Data' });
}

export function timelineRegion(page: Page): Locator {
  return page.getByRole('region', { name: 'Timeline' });
}

/** The Data region's summary, "N rows read, M refused." (role status). */
export function dataSummary(page: Page): Locator {
  return dataRegion(page).getByRole('status').filter({ hasText: /rows? read/ });
}

/** Opens the app (at `hash`) and the Data section; resolves once its controls are there. */
export async function openData(page: Page, hash = ''): Promise<void> {
  await page.goto(`./${hash}`);
  await dataRegion(page).getByRole('button', { name: /^Data: open a file/ }).click();
  await expect(page.locator('input[name="data.file"]')).toBeVisible();
}

/** Chooses a file in data.file through the browser's file chooser, as a user does. */
export async function chooseFile(page: Page, name: string, text: string): Promise<void> {
  const chooser = page.waitForEvent('filechooser');
  await page.locator('input[name="data.file"]').click();
  await (await chooser).setFiles({ name, mimeType: 'text/csv', buffer: Buffer.from(text) });
}

/** The refused rows as listed, each "line K: …". */
export function refusedRows(page: Page): Locator {
  return dataRegion(page).getByRole('list', { name: 'Refused rows' }).getByRole('listitem');
}

/** The same with a file on disk (large files: the browser reads it itself, nothing is copied through the page). */
export async function chooseFileOnDisk(page: Page, path: string): Promise<void> {
  const chooser = page.waitForEvent('filechooser');
  await page.locator('input[name="data.file"]').click();
  await (await chooser).setFiles(path);
}

/**
 * Like overlappingPairs (./layout.ts), but of what is seen: each box cut to its scrolling or clipping ancestors
 * (the cube's pane scrolls what is under the cube inside itself on a desktop, so boxes scrolled out of it are not
 * over what lies below the pane).
 */
export async function visiblyOverlappingPairs(page: Page, selector: string): Promise<string[]> {
  return page.evaluate((selector) => {
    const describe = (el: Element) =>
      `<${el.tagName.toLowerCase()} ${el.getAttribute('name') ?? el.id ?? ''}${el.className ? `.${el.className}` : ''}> "${(el.textContent ?? '').trim().slice(0, 30)}"`;
    const visibleBox = (el: Element) => {
      const r = el.getBoundingClientRect();
      let { left, top, right, bottom } = r;
      for (let p = el.parentElement; p; p = p.parentElement) {
        const style = getComputedStyle(p);
        if (style.overflowX === 'visible' && style.overflowY === 'visible') continue;
        const c = p.getBoundingClientRect();
        left = Math.max(left, c.left);
        top = Math.max(top, c.top);
        right = Math.min(right, c.right);
        bottom = Math.min(bottom, c.bottom);
      }
      return { left, top, right, bottom };
    };
    const shown = [...document.querySelectorAll(selector)]
      .map((el) => ({ el, r: visibleBox(el) }))
      .filter(({ el, r }) => r.right - r.left > 0 && r.bottom - r.top > 0 && getComputedStyle(el).visibility !== 'hidden');
    const out: string[] = [];
    for (let i = 0; i < shown.length; i++) {
      for (let j = i + 1; j < shown.length; j++) {
        const a = shown[i]!;
        const b = shown[j]!;
        if (a.el.contains(b.el) || b.el.contains(a.el)) continue;
        const dx = Math.min(a.r.right, b.r.right) - Math.max(a.r.left, b.r.left);
        const dy = Math.min(a.r.bottom, b.r.bottom) - Math.max(a.r.top, b.r.top);
        if (dx > 1 && dy > 1) out.push(`${describe(a.el)} overlaps ${describe(b.el)} by ${dx.toFixed(0)}×${dy.toFixed(0)} px`);
      }
    }
    return out;
  }, selector);
}
