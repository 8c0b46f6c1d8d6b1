/**
 * The data tools wherever the app goes: axe finds no violation with a file loaded (its plots, the refused rows);
 * on a phone, at 200 % zoom, in a tiny window and on a desktop, with a recording loaded, every control is reached by
 * Tab and is in view and uncovered when focused, nothing overlaps, nothing scrolls sideways; under a strict CSP
 * (style-src 'self': uPlot's stylesheet is a file, it injects no <style>) the worker runs and the plots are styled.
 */

import type { Page } from '@playwright/test';
import { axeViolations } from './support/a11y';
import { chooseFile, dataSummary, openData, timelineRegion } from './support/data';
import { expect, test } from './support/fixtures';
import { VIEWPORTS, overlappingPairs, sidewaysScroll, tabThrough } from './support/layout';
import { BAD_ROWS_CSV, IMU_CSV } from '../support/dataFiles';

async function openRecording(page: Page, text = IMU_CSV): Promise<void> {
  await openData(page);
  await chooseFile(page, 'imu.csv', text);
  await expect(dataSummary(page)).toHaveText(/rows? read/);
  await expect(timelineRegion(page).locator('.plot canvas')).toHaveCount(3);
}

test('axe: a recording loaded (timeline, plots, conversion) and a file with refused rows', async ({ page }) => {
  await openRecording(page);
  expect(await axeViolations(page), 'a recording loaded').toEqual([]);
  await chooseFile(page, 'bad.csv', BAD_ROWS_CSV);
  await expect(dataSummary(page)).toHaveText('3 rows read, 3 refused.');
  expect(await axeViolations(page), 'refused rows listed').toEqual([]);
});

/** Labels whose checkbox is not on the line where their words start (the words wrapped below it as a whole). */
function checkboxesApartFromTheirWords(page: Page): Promise<string[]> {
  return page.evaluate(() =>
    [...document.querySelectorAll('main label')].flatMap((label) => {
      const box = label.querySelector('input[type="checkbox"]');
      const words = [...label.childNodes].find((n) => n.nodeType === Node.TEXT_NODE && n.textContent!.trim() !== '');
      if (!box || !words || label.getClientRects().length === 0) return [];
      const range = document.createRange();
      range.selectNodeContents(words);
      const firstLine = range.getClientRects()[0];
      const b = box.getBoundingClientRect();
      return firstLine && (firstLine.top >= b.bottom || firstLine.bottom <= b.top) ? [label.textContent!.trim()] : [];
    }),
  );
}

const BOXES = [
  'h1', '.hint', '.arcball-view', 'main input', 'main select', 'main button', 'main textarea', '.setting-legend',
  'fieldset.setting label', '.note', '.data-summary', '.data-refused li', '.timeline h2', '.timeline-position',
  '.plot-caption', '.plot-canvas',
].join(', ');

for (const { name, width, height } of VIEWPORTS) {
  test(`${name} (${width}×${height}) with a recording: every control reachable and uncovered, no overlap, no sideways scroll`, async ({ page }) => {
    test.setTimeout(60_000);
    await page.setViewportSize({ width, height });
    await openRecording(page);
    await page.locator('[name="convert.form"]').selectOption('euler'); // shows "Unwrap the angles"
    expect(await sidewaysScroll(page), 'the page scrolls sideways by').toBeLessThanOrEqual(0);
    expect(await overlappingPairs(page, BOXES)).toEqual([]);
    expect(await checkboxesApartFromTheirWords(page), 'checkboxes alone on a line, their words below').toEqual([]);
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    const stops = await tabThrough(page, 250);
    const hidden = stops.filter((s) => !s.inViewport || !s.uncovered).map((s) => `${s.what}${s.inViewport ? '' : ' out of view'}${s.uncovered ? '' : ' covered'}`);
    expect(hidden, 'controls hidden when focused').toEqual([]);
    const reached = stops.map((s) => s.what);
    for (const control of ['<input timeline.row>', '<select timeline.speed>', '<select data.form>', '<select convert.form>', '<button Download CSV>']) {
      expect(reached, `Tab reaches ${control}`).toContain(control);
    }
    expect(await sidewaysScroll(page)).toBeLessThanOrEqual(0);
  });
}

test('under a strict CSP: the worker reads, the plots are drawn and styled by uPlot’s stylesheet, no violation', async ({ page }) => {
  const CSP = "default-src 'self'; script-src 'self'; style-src 'self'";
  await page.route('**/*', async (route) => {
    const response = await route.fetch();
    await route.fulfill({ response, headers: { ...response.headers(), 'content-security-policy': CSP } });
  });
  await page.addInitScript(() => {
    const seen: string[] = [];
    (window as unknown as { __cspViolations: string[] }).__cspViolations = seen;
    document.addEventListener('securitypolicyviolation', (e) => seen.push(`${e.effectiveDirective} blocked ${e.blockedURI || '(inline)'}`));
  });
  await openRecording(page);
  // uPlot's own rules (uPlot.min.css): the overlay is absolutely placed over the canvas, the chart is min-content wide.
  const over = timelineRegion(page).locator('.u-over').first();
  expect(await over.evaluate((el) => getComputedStyle(el).position)).toBe('absolute');
  expect(await page.locator('.uplot').first().evaluate((el) => getComputedStyle(el).width)).not.toBe('0px');
  expect(await page.evaluate(() => document.querySelectorAll('style').length), 'no <style> element').toBe(0);
  expect(await page.evaluate(() => (window as unknown as { __cspViolations: string[] }).__cspViolations)).toEqual([]);
});
