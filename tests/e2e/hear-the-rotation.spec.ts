/**
 * A screen-reader user hears the rotation once a change settles: after a drag ends, after an Apply, after a burst of
 * arrow keys, the page's polite live region says it once, in words ("turned 90° about the axis (0, 0, 1)"), and never
 * on every pointer move. Time is the page's own clock (page.clock), advanced past the settle delay: no sleeps.
 *
 * The words by hand: a rotation by angle α about the unit axis u is q = (cos α/2, sin α/2·u), so
 *   Euler (0, 0, 90)          → 90° about (0, 0, 1);
 *   5 × ArrowRight (5° each about the screen's +y) → 25° about (0, 1, 0).
 */

import type { Page } from '@playwright/test';
import { applyForm, cubeCanvas, openApp } from './support/app';
import { announcements, clearAnnouncements, politeRegions, recordAnnouncements } from './support/announcements';
import { cubeView, expect, readQuaternion, test } from './support/fixtures';

/** Longer than the app's settle delay (600 ms) plus the live region's own 50 ms. */
const SETTLED_MS = 1_000;

/** "turned 12.3° about the axis (0.1, −0.2, 0.97)" worked out from q: angle to 0.1°, axis to 2 decimals. */
function inWords([w, x, y, z]: readonly number[]): string {
  const s = Math.hypot(x!, y!, z!);
  const angle = (2 * Math.atan2(s, Math.abs(w!)) * 180) / Math.PI;
  const sign = w! < 0 ? -1 : 1;
  const fixed = (v: number, d: number) => String(Number(v.toFixed(d))).replace('-', '\u2212');
  if (fixed(angle, 1) === '0') return 'not turned (the identity)';
  return `turned ${fixed(angle, 1)}° about the axis (${[x!, y!, z!].map((c) => fixed((sign * c) / s, 2)).join(', ')})`;
}

async function openWithClock(page: Page): Promise<void> {
  await recordAnnouncements(page);
  await page.clock.install();
  await openApp(page);
  expect(await politeRegions(page), 'the page has one polite live region').toBe(1);
  await page.clock.runFor(SETTLED_MS);
  await clearAnnouncements(page);
}

test.describe('the rotation is said once a change settles', () => {
  test('after an Apply: once, in words, and not before the change settles', async ({ page }) => {
    await openWithClock(page);
    await applyForm(page, 'euler', ['0', '0', '90']);
    await page.clock.runFor(300);
    expect(await announcements(page), 'said before the change settled').toEqual([]);
    await page.clock.runFor(SETTLED_MS);
    expect(await announcements(page)).toEqual(['Rotation: turned 90° about the axis (0, 0, 1).']);
    // Nothing more while nothing changes.
    await page.clock.runFor(5 * SETTLED_MS);
    expect(await announcements(page)).toHaveLength(1);
  });

  test('after a burst of arrow keys: once, for where the burst ended', async ({ page }) => {
    await openWithClock(page);
    await cubeCanvas(page).focus();
    for (let i = 0; i < 5; i++) {
      await page.keyboard.press('ArrowRight');
      await page.clock.runFor(150); // a key every 150 ms: one burst
    }
    expect(await announcements(page), 'said during the burst').toEqual([]);
    await page.clock.runFor(SETTLED_MS);
    expect(await announcements(page)).toEqual(['Rotation: turned 25° about the axis (0, 1, 0).']);
  });

  test('after a drag ends, not on its pointer moves, even when the drag pauses', async ({ page }) => {
    await openWithClock(page);
    const canvas = cubeCanvas(page);
    const box = (await canvas.boundingBox())!;
    const cx = box.x + box.width / 2;
    const cy = box.y + box.height / 2;
    await page.mouse.move(cx - 40, cy - 10);
    await page.mouse.down();
    for (let i = 1; i <= 20; i++) {
      await page.mouse.move(cx - 40 + 4 * i, cy - 10 + i);
      // A pause longer than the settle delay halfway through: the drag is still under way.
      await page.clock.runFor(i === 10 ? 2 * SETTLED_MS : 16);
    }
    expect(await readQuaternion(cubeView(page))).not.toEqual([1, 0, 0, 0]);
    expect(await announcements(page), 'said during the drag').toEqual([]);
    await page.mouse.up();
    await page.clock.runFor(SETTLED_MS);
    const q = await readQuaternion(cubeView(page));
    expect(await announcements(page)).toEqual([`Rotation: ${inWords(q)}.`]);
  });
});
