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

