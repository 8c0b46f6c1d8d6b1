/**
 * Playing a recording on the cube: with a time column, playback follows the time as seconds and slerps between rows
 * (checked against the hand slerp at the time shown); the slider, the row and the time, the forms and data-row follow;
 * the speed; without a time column, rows per second; a playback is one undo step; the link records the row; a click
 * in a plot seeks. Time is Playwright's clock, paused: nothing moves until the test lets time pass.
 */

import type { Page } from '@playwright/test';
import { field } from './support/app';
import { chooseFile, dataSummary, openData, timelineRegion } from './support/data';
import { cubeView, expect, readQuaternion, test } from './support/fixtures';
import { installClockAndFrameCounter, letTimePass } from './support/motion';
import { IMU_CSV, IMU_QUATERNIONS, IMU_TIMES } from '../support/dataFiles';
import type { Quat4 } from '../support/rotation';

/** Shoemake's slerp, by hand: a·sin((1−f)Ω)/sin Ω + b·sin(fΩ)/sin Ω, b taken as −b when that is shorter. */
function slerp(a: Quat4, b: Quat4, f: number): Quat4 {
  let dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const sign = dot < 0 ? -1 : 1;
  dot = Math.abs(dot);
  const omega = Math.acos(Math.min(1, dot));
  if (omega < 1e-12) return a;
  const ka = Math.sin((1 - f) * omega) / Math.sin(omega);
  const kb = (sign * Math.sin(f * omega)) / Math.sin(omega);
  return [0, 1, 2, 3].map((i) => ka * a[i]! + kb * b[i]!) as unknown as Quat4;
}

/** The time the timeline shows, as a number. */
async function shownTime(page: Page): Promise<number> {
  return Number(await timelineRegion(page).locator('output.timeline-time').textContent());
}

async function openRecording(page: Page, hash = ''): Promise<void> {
  await installClockAndFrameCounter(page);
  await openData(page, hash);
  await chooseFile(page, 'imu.csv', IMU_CSV);
  await expect(dataSummary(page)).toHaveText('4 rows read, 0 refused.');
}

const play = (page: Page) => timelineRegion(page).getByRole('button', { name: 'Play', exact: true });
const pause = (page: Page) => timelineRegion(page).getByRole('button', { name: 'Pause', exact: true });
const slider = (page: Page) => timelineRegion(page).locator('input[type="range"][name="timeline.row"]');

test.describe('playing a recording', () => {
  test('with a time column: real time, slerped between rows; the row, the time, the forms and data-row follow', async ({ page }) => {
    await openRecording(page);
    const view = cubeView(page);
    await play(page).click();
    await letTimePass(page, 250);
    // Between row 0 (t 0) and row 1 (t 0.5): row 0 is shown, the cube slerped by the time shown.
    const t1 = await shownTime(page);
    expect(Math.abs(t1 - 0.25)).toBeLessThanOrEqual(0.017);
    await expect(view).toHaveAttribute('data-row', '0');
    await expect(slider(page)).toHaveValue('0');
    expect(await readQuaternion(view)).toBeSameRotation(slerp(IMU_QUATERNIONS[0]!, IMU_QUATERNIONS[1]!, t1 / 0.5), 1e-6);

    await letTimePass(page, 500);
    const t2 = await shownTime(page);
    expect(t2).toBeGreaterThan(0.5);
    expect(t2).toBeLessThan(1);
    await expect(view).toHaveAttribute('data-row', '1');
    expect(await readQuaternion(view)).toBeSameRotation(slerp(IMU_QUATERNIONS[1]!, IMU_QUATERNIONS[2]!, (t2 - 0.5) / 0.5), 1e-6);

    // To the end (t 1.5): the last row exactly, and the playback stops.
    await letTimePass(page, 1000);
    await expect(view).toHaveAttribute('data-row', '3');
    await expect(slider(page)).toHaveValue('3');
    expect(await readQuaternion(view)).toBeSameRotation(IMU_QUATERNIONS[3]!);
    await expect(timelineRegion(page).locator('output.timeline-time')).toHaveText(String(IMU_TIMES[3]));
    await expect(pause(page)).toBeDisabled();
    await expect(play(page)).toBeEnabled();
    // Every form shows that row: 90° about x.
    await expect(field(page, 'euler.phi')).toHaveValue('90');
    await expect(field(page, 'quat.x')).toHaveValue('0.707107');
  });

  test('Pause holds the row; 4× goes four times as far; the slider seeks', async ({ page }) => {
    await openRecording(page);
    await timelineRegion(page).locator('select[name="timeline.speed"]').selectOption('4');
    await play(page).click();
    await letTimePass(page, 200);
    await pause(page).click();
    const t = await shownTime(page);
    // 200 ms at 4× is 0.8 s of the recording (within a frame: 16 ms × 4).
    expect(Math.abs(t - 0.8)).toBeLessThanOrEqual(0.065);
    await expect(cubeView(page)).toHaveAttribute('data-row', '1');
    await letTimePass(page, 500);
    expect(await shownTime(page)).toBe(t);

    await slider(page).fill('2');
    await expect(cubeView(page)).toHaveAttribute('data-row', '2');
    expect(await readQuaternion(cubeView(page))).toBeSameRotation(IMU_QUATERNIONS[2]!);
    await letTimePass(page, 20); // the panel shows the store once per animation frame
    await expect(field(page, 'quat.z')).toHaveValue('1');
  });

  test('without a time column: the chosen rows per second, each row exactly', async ({ page }) => {
    await installClockAndFrameCounter(page);
    await openData(page);
    await chooseFile(page, 'rows.csv', IMU_CSV.replace(/^t,/m, 'n,').replace(/^([\d.]+),/gm, ''));
    await expect(dataSummary(page)).toHaveText('4 rows read, 0 refused.');
    await expect(page.locator('select[name="data.time"]')).toHaveValue('none');
    const rate = timelineRegion(page).locator('input[name="timeline.rate"]');
    await rate.fill('2');
    await rate.dispatchEvent('change');
    await play(page).click();
    await letTimePass(page, 1100);
    // 1.1 s at 2 rows per second: row 2.
    await expect(cubeView(page)).toHaveAttribute('data-row', '2');
    expect(await readQuaternion(cubeView(page))).toBeSameRotation(IMU_QUATERNIONS[2]!);
  });

  test('a whole playback is one undo step; turning the cube otherwise leaves the timeline', async ({ page }) => {
    await openRecording(page);
    await slider(page).fill('1');
    await expect(cubeView(page)).toHaveAttribute('data-row', '1');
    await play(page).click();
    await letTimePass(page, 1200);
    await expect(cubeView(page)).toHaveAttribute('data-row', '3');
    await page.getByRole('button', { name: 'Undo' }).click();
    // Back to before the playback: row 1's rotation, and the timeline no longer claims a row.
    expect(await readQuaternion(cubeView(page))).toBeSameRotation(IMU_QUATERNIONS[1]!);
    await expect(cubeView(page)).not.toHaveAttribute('data-row');
    await expect(timelineRegion(page).getByText(/shows no row of the data now/)).toBeVisible();
    await page.getByRole('button', { name: 'Redo' }).click();
    expect(await readQuaternion(cubeView(page))).toBeSameRotation(IMU_QUATERNIONS[3]!);
  });

  test('the link records the row, not the data; a link with &row= shows that row once the file is loaded', async ({ page }) => {
    await openRecording(page);
    await slider(page).fill('2');
    await letTimePass(page, 300);
    // location.href, not page.url(): Playwright may learn of a replaceState a moment late.
    await expect.poll(() => page.evaluate(() => location.hash)).toMatch(/&row=2(&|$)/);
    expect(await page.evaluate(() => location.hash)).not.toMatch(/qw|0\.5,0\.5/);

    // A link with a row, while the data is loaded: that row (its rotation wins over the link's q).
    await page.goto('./#q=1,0,0,0&row=1');
    await expect(cubeView(page)).toHaveAttribute('data-row', '1');
    expect(await readQuaternion(cubeView(page))).toBeSameRotation(IMU_QUATERNIONS[1]!);

    // Opened afresh, the row waits for the data.
    await page.goto('./?opened-again#q=1,0,0,0&row=3');
    await dataRegionOpen(page);
    expect(new URL(page.url()).hash).toMatch(/&row=3(&|$)/);
    await chooseFile(page, 'imu.csv', IMU_CSV);
    await expect(cubeView(page)).toHaveAttribute('data-row', '3');
    expect(await readQuaternion(cubeView(page))).toBeSameRotation(IMU_QUATERNIONS[3]!);
  });

  test('a click in a plot seeks to the row nearest that time', async ({ page }) => {
    await openRecording(page);
    const plot = timelineRegion(page).locator('.plot .u-over').first();
    await expect(plot).toBeVisible();
    const box = (await plot.boundingBox())!;
    // The x axis spans t 0 … 1.5: two thirds of the way across is t 1, row 2.
    await plot.click({ position: { x: (box.width * 2) / 3, y: box.height / 2 } });
    await expect(cubeView(page)).toHaveAttribute('data-row', '2');
    expect(await readQuaternion(cubeView(page))).toBeSameRotation(IMU_QUATERNIONS[2]!);
    // The cursor line is drawn where the playback is.
    const cursor = timelineRegion(page).locator('.plot-cursor').first();
    await expect(cursor).toBeVisible();
    const line = (await cursor.boundingBox())!;
    expect(Math.abs(line.x - (box.x + (box.width * 2) / 3))).toBeLessThan(3);
  });
});

async function dataRegionOpen(page: Page): Promise<void> {
  await page.getByRole('region', { name: 'Data' }).getByRole('button', { name: /^Data: open a file/ }).click();
  await expect(page.locator('input[name="data.file"]')).toBeVisible();
}
