/**
 * A 200,000-row recording (about 12 MB of text at full precision) loads with a progress bar (rows done, rows per
 * second) and is plotted while the page's main thread is never blocked for more than 50 ms: a PerformanceObserver for
 * 'longtask' (every task over 50 ms) sees none from the moment the file is chosen until the plots are drawn. Then it
 * plays. Cancel stops a load and keeps what was there.
 */

import { writeFile } from 'node:fs/promises';
import { chooseFile, chooseFileOnDisk, dataRegion, dataSummary, openData, timelineRegion } from './support/data';
import { cubeView, expect, test } from './support/fixtures';
import { generatedRecording } from '../support/dataFiles';

declare global {
  interface Window {
    __longTasks: number[];
    __progressTexts: string[];
  }
}

const ROWS = 200_000;

// One after the other: the second's million rows would otherwise compete with the first's page for the 2 cores.
test.describe.configure({ mode: 'serial' });

test('200,000 rows: a progress bar, the plots, no long task over 50 ms while loading and plotting, and it plays', async ({ page }, testInfo) => {
  test.setTimeout(90_000);
  await page.addInitScript(() => {
    window.__longTasks = [];
    window.__progressTexts = [];
    new PerformanceObserver((list) => {
      for (const entry of list.getEntries()) window.__longTasks.push(entry.duration);
    }).observe({ type: 'longtask' });
    new MutationObserver(() => {
      const text = document.querySelector('.data-progress:not([hidden]) .data-progress-text')?.textContent;
      if (text && window.__progressTexts.at(-1) !== text) window.__progressTexts.push(text);
    }).observe(document, { subtree: true, childList: true, characterData: true, attributes: true });
  });
  const path = testInfo.outputPath('recording.csv');
  await writeFile(path, generatedRecording(ROWS));
  await openData(page);
  // The app's own start (three.js, the first frame) is not what is measured.
  await page.evaluate(() => (window.__longTasks.length = 0));
  await chooseFileOnDisk(page, path);
  await expect(dataSummary(page)).toHaveText('200000 rows read, 0 refused.', { timeout: 60_000 });
  await expect(timelineRegion(page).locator('.plot canvas')).toHaveCount(3, { timeout: 30_000 });
  await expect(timelineRegion(page).locator('input[name="timeline.row"]')).toHaveAttribute('max', String(ROWS - 1));
  const progress = await page.evaluate(() => window.__progressTexts);
  expect(progress.some((t) => /^Reading: [\d,]+ rows, [\d,.]+ rows per second$/.test(t)), progress.join(' | ')).toBe(true);
  const longTasks = await page.evaluate(() => window.__longTasks);
  console.log(`long tasks (ms) while loading and plotting ${ROWS} rows: [${longTasks.map((d) => d.toFixed(0)).join(', ')}]`);
  expect(longTasks, 'tasks over 50 ms on the main thread').toEqual([]);

  // And it plays (each frame is the cube's drawing, as for any rotation).
  await timelineRegion(page).getByRole('button', { name: 'Play', exact: true }).click();
  await expect(cubeView(page)).not.toHaveAttribute('data-row', '0');
  await timelineRegion(page).getByRole('button', { name: 'Pause', exact: true }).click();
});

test('Cancel stops a load: the rows read before are kept', async ({ page }, testInfo) => {
  test.setTimeout(90_000);
  // A million rows (about 60 MB): reading takes far longer than pressing Cancel.
  const path = testInfo.outputPath('recording.csv');
  await writeFile(path, generatedRecording(1_000_000));
  await openData(page);
  await chooseFile(page, 'small.csv', generatedRecording(10));
  await expect(dataSummary(page)).toHaveText('10 rows read, 0 refused.');
  await chooseFileOnDisk(page, path);
  const cancel = dataRegion(page).getByRole('button', { name: 'Cancel' });
  await cancel.click();
  await expect(dataSummary(page)).toHaveText('Reading recording.csv: cancelled. Still showing the data read before: 10 rows read, 0 refused.');
  await expect(timelineRegion(page).locator('input[name="timeline.row"]')).toHaveAttribute('max', '9');
});
