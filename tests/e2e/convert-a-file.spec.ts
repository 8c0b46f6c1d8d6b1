/**
 * Converting a whole file and downloading it as CSV (a real download): the header names the columns, the time column
 * keeps its name and its numbers as written, the rows keep their order, every number is the hand value (shortest
 * round-trip decimals, so 1e-12 is far more than they may differ by); quaternion signs made continuous; Euler angles
 * unwrapped.
 */

import { readFile } from 'node:fs/promises';
import type { Page } from '@playwright/test';
import { chooseFile, dataRegion, dataSummary, openData } from './support/data';
import { expect, test } from './support/fixtures';
import { IMU_CSV, IMU_EULER_XYZ_DEG, IMU_QUATERNIONS } from '../support/dataFiles';

/** Clicks "Download CSV" and returns the file's name and its lines. */
async function downloadCsv(page: Page): Promise<{ name: string; lines: string[] }> {
  const download = page.waitForEvent('download');
  await dataRegion(page).getByRole('button', { name: 'Download CSV' }).click();
  const file = await download;
  const text = await readFile((await file.path())!, 'utf8');
  return { name: file.suggestedFilename(), lines: text.trimEnd().split('\n') };
}

const numbers = (line: string) => line.split(',').map(Number);

function expectClose(actual: readonly number[], expected: readonly number[], what: string): void {
  expect(actual.length, what).toBe(expected.length);
  actual.forEach((a, i) => expect(Math.abs(a - expected[i]!), `${what}, column ${i + 1}: ${a} vs ${expected[i]}`).toBeLessThanOrEqual(1e-12));
}

test.describe('converting a file', () => {
  test('to Euler angles xyz in degrees: header, time kept, rows in order, the hand values', async ({ page }) => {
    await openData(page);
    await chooseFile(page, 'imu.csv', IMU_CSV);
    await expect(dataSummary(page)).toHaveText('4 rows read, 0 refused.');
    const convert = dataRegion(page).getByRole('group', { name: 'Convert' });
    await convert.locator('select[name="convert.form"]').selectOption('euler');
    await convert.locator('select[name="convert.sequence"]').selectOption('xyz');
    await convert.getByRole('radio', { name: 'degrees' }).check();
    const { name, lines } = await downloadCsv(page);
    expect(name).toBe('imu-euler-xyz-deg.csv');
    expect(lines[0]).toBe('t,xyz_1_x_deg,xyz_2_y_deg,xyz_3_z_deg');
    expect(lines.slice(1).map((l) => l.split(',')[0])).toEqual(['0', '0.5', '1', '1.5']);
    lines.slice(1).forEach((line, r) => expectClose(numbers(line).slice(1), IMU_EULER_XYZ_DEG[r]!, `row ${r}`));
    await expect(convert.getByRole('status')).toHaveText(/^4 rows converted .* saved as imu-euler-xyz-deg\.csv\.$/);
  });

  test('to quaternions x, y, z, w and to a passive matrix (the DCM Rᵀ)', async ({ page }) => {
    await openData(page);
    await chooseFile(page, 'imu.csv', IMU_CSV);
    await expect(dataSummary(page)).toHaveText('4 rows read, 0 refused.');
    const convert = dataRegion(page).getByRole('group', { name: 'Convert' });
    await convert.locator('select[name="convert.form"]').selectOption('quat-xyzw');
    let { lines } = await downloadCsv(page);
    expect(lines[0]).toBe('t,qx,qy,qz,qw');
    lines.slice(1).forEach((line, r) => {
      const [w, x, y, z] = IMU_QUATERNIONS[r]!;
      expectClose(numbers(line).slice(1), [x, y, z, w], `row ${r}`);
    });

    await convert.locator('select[name="convert.form"]').selectOption('matrix');
    await convert.locator('select[name="convert.matrixMeaning"]').selectOption('passive');
    ({ lines } = await downloadCsv(page));
    expect(lines[0]).toBe('t,dcm11,dcm12,dcm13,dcm21,dcm22,dcm23,dcm31,dcm32,dcm33');
    // Row 1: R = [[0, 0, 1], [1, 0, 0], [0, 1, 0]], so Rᵀ = [[0, 1, 0], [0, 0, 1], [1, 0, 0]].
    expectClose(numbers(lines[2]!).slice(1), [0, 1, 0, 0, 0, 1, 1, 0, 0], 'row 1');
  });

  test('quaternion signs made continuous; Euler angles unwrapped across ±180°', async ({ page }) => {
    await openData(page);
    // Row 1 is stored as −q: (−0.6, 0, 0, −0.8) is the same rotation as (0.6, 0, 0, 0.8), 106.26° about z.
    await chooseFile(page, 'flip.csv', 'qw,qx,qy,qz\n1,0,0,0\n-0.6,0,0,-0.8\n');
    await expect(dataSummary(page)).toHaveText('2 rows read, 0 refused.');
    const convert = dataRegion(page).getByRole('group', { name: 'Convert' });
    await convert.locator('select[name="convert.form"]').selectOption('quat-wxyz');
    let { lines } = await downloadCsv(page);
    expect(lines[0]).toBe('qw,qx,qy,qz');
    expectClose(numbers(lines[2]!), [-0.6, 0, 0, -0.8], 'as stored');
    await convert.locator('select[name="convert.signs"]').selectOption('continuous');
    ({ lines } = await downloadCsv(page));
    expectClose(numbers(lines[2]!), [0.6, 0, 0, 0.8], 'continuous');

    // Yaw 170°, then −170° (= 190°): unwrapped, 190°.
    await dataRegion(page).locator('textarea[name="data.text"]').fill('roll,pitch,yaw\n0,0,170\n0,0,-170\n');
    await dataRegion(page).getByRole('button', { name: 'Load', exact: true }).click();
    await expect(dataSummary(page)).toHaveText('2 rows read, 0 refused.');
    await expect(dataRegion(page).locator('select[name="data.form"]')).toHaveValue('euler');
    await convert.locator('select[name="convert.form"]').selectOption('euler');
    await convert.locator('select[name="convert.sequence"]').selectOption('xyz');
    ({ lines } = await downloadCsv(page));
    expect(Math.abs(numbers(lines[2]!)[2]! - -170)).toBeLessThanOrEqual(1e-12);
    await convert.locator('input[name="convert.unwrap"]').check();
    ({ lines } = await downloadCsv(page));
    expect(lines[0]).toBe('xyz_1_x_deg,xyz_2_y_deg,xyz_3_z_deg');
    expectClose(numbers(lines[1]!), [0, 0, 170], 'row 0');
    expectClose(numbers(lines[2]!), [0, 0, 190], 'row 1, unwrapped');
  });
});
