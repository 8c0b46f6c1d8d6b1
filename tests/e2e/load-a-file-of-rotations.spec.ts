/**
 * Loading a file of rotations: through the file chooser, by pasting, by dropping it on the page; the guess of the
 * columns shown and corrected (a wrong quaternion order fixed by the form, two columns swapped); bad rows listed with
 * their line numbers, skipped or stopped at.
 */

import { field } from './support/app';
import { chooseFile, dataRegion, dataSummary, openData, refusedRows, timelineRegion } from './support/data';
import { cubeView, expect, readQuaternion, test } from './support/fixtures';
import { BAD_ROWS_CSV, IMU_CSV, IMU_QUATERNIONS, SCALAR_LAST_QUATERNIONS, SCALAR_LAST_TXT, S } from '../support/dataFiles';

test.describe('loading a file of rotations', () => {
  test('a small file through the file chooser: the guess, the summary, the first row on the cube and in the forms', async ({ page }) => {
    await openData(page);
    await chooseFile(page, 'imu.csv', IMU_CSV);
    const data = dataRegion(page);
    await expect(dataSummary(page)).toHaveText('4 rows read, 0 refused.');
    // The guess, shown to change: scalar-first quaternion in columns 2–5, time in column 1 ("t").
    await expect(data.locator('select[name="data.form"]')).toHaveValue('quat-wxyz');
    await expect(data.locator('select[name="data.time"]')).toHaveValue('1');
    for (const [component, column] of [['w', '1'], ['x', '2'], ['y', '3'], ['z', '4']] as const) {
      await expect(data.locator(`select[name="data.column.${component}"]`)).toHaveValue(column);
    }
    await expect(data.getByText('Time in column 1 ("t").')).toBeVisible();
    await expect(refusedRows(page)).toHaveCount(0);
    // The timeline shows row 0: the store holds its rotation.
    await expect(timelineRegion(page).locator('input[name="timeline.row"]')).toHaveValue('0');
    await expect(cubeView(page)).toHaveAttribute('data-row', '0');
    expect(await readQuaternion(cubeView(page))).toBeSameRotation(IMU_QUATERNIONS[0]!);
    await expect(field(page, 'quat.w')).toHaveValue('1');
  });

  test('pasted text with "Load", and a file dropped on the page', async ({ page }) => {
    await openData(page);
    await dataRegion(page).locator('textarea[name="data.text"]').fill(IMU_CSV);
    await dataRegion(page).getByRole('button', { name: 'Load', exact: true }).click();
    await expect(dataSummary(page)).toHaveText('4 rows read, 0 refused.');

    const transfer = await page.evaluateHandle((text) => {
      const t = new DataTransfer();
      t.items.add(new File([text], 'dropped.csv', { type: 'text/csv' }));
      return t;
    }, BAD_ROWS_CSV);
    await page.locator('body').dispatchEvent('dragover', { dataTransfer: transfer });
    await page.locator('body').dispatchEvent('drop', { dataTransfer: transfer });
    await expect(dataSummary(page)).toHaveText('3 rows read, 3 refused.');
  });

  test('a wrongly guessed quaternion order, fixed by choosing x, y, z, w', async ({ page }) => {
    await openData(page);
    await chooseFile(page, 'scalar-last.txt', SCALAR_LAST_TXT);
    const data = dataRegion(page);
    await expect(dataSummary(page)).toHaveText('2 rows read, 0 refused.');
    await expect(data.locator('select[name="data.form"]')).toHaveValue('quat-wxyz');
    await expect(data.getByText(/the names do not say which is w/)).toBeVisible();
    // Read as w, x, y, z, row 0 is 180° about z.
    expect(await readQuaternion(cubeView(page))).toBeSameRotation([0, 0, 0, 1]);

    await data.locator('select[name="data.form"]').selectOption('quat-xyzw');
    await expect(data.locator('select[name="data.column.w"]')).toHaveValue('3');
    await expect.poll(() => readQuaternion(cubeView(page))).toBeSameRotation(SCALAR_LAST_QUATERNIONS[0]!);
    await timelineRegion(page).locator('input[name="timeline.row"]').fill('1');
    await expect(cubeView(page)).toHaveAttribute('data-row', '1');
    expect(await readQuaternion(cubeView(page))).toBeSameRotation(SCALAR_LAST_QUATERNIONS[1]!);
  });

  test('two columns swapped by choosing one component’s column (the other takes its place)', async ({ page }) => {
    // Stored w, x, z, y: the header says so wrongly as w, x, y, z, row 1 is 90° about y in truth.
    const text = ['qw,qx,qy,qz', '1,0,0,0', `${S},0,0,${S}`, ''].join('\n');
    await openData(page);
    await chooseFile(page, 'swapped.csv', text);
    const data = dataRegion(page);
    await expect(dataSummary(page)).toHaveText('2 rows read, 0 refused.');
    await data.locator('select[name="data.column.y"]').selectOption('3');
    await expect(data.locator('select[name="data.column.z"]')).toHaveValue('2');
    await expect(dataSummary(page)).toHaveText('2 rows read, 0 refused.');
    await timelineRegion(page).locator('input[name="timeline.row"]').fill('1');
    await expect.poll(() => readQuaternion(cubeView(page))).toBeSameRotation([S, 0, S, 0]);
  });

  test('bad rows: each listed with its line number and the reason; skipped, or reading stops at the first', async ({ page }) => {
    await openData(page);
    await chooseFile(page, 'bad.csv', BAD_ROWS_CSV);
    await expect(dataSummary(page)).toHaveText('3 rows read, 3 refused.');
    const rows = refusedRows(page);
    await expect(rows).toHaveCount(3);
    await expect(rows.nth(0)).toHaveText(/^line 3: /);
    await expect(rows.nth(1)).toHaveText(/^line 4: .*abc/);
    await expect(rows.nth(2)).toHaveText(/^line 5: .*zero/i);
    await expect(timelineRegion(page).locator('input[name="timeline.row"]')).toHaveAttribute('max', '2');

    await dataRegion(page).getByRole('radio', { name: 'stop reading at the first' }).check();
    await expect(dataSummary(page)).toHaveText(/^1 row read, 1 refused\. Stopped at line 3: /);
    await expect(rows).toHaveCount(1);
    await expect(rows.nth(0)).toHaveText(/^line 3: /);
    await expect(timelineRegion(page).locator('input[name="timeline.row"]')).toHaveAttribute('max', '0');
  });

  test('text that is not a table: the reason, and nothing else changes', async ({ page }) => {
    await openData(page);
    await dataRegion(page).locator('textarea[name="data.text"]').fill('# only a comment\n\n');
    await dataRegion(page).getByRole('button', { name: 'Load', exact: true }).click();
    await expect(dataRegion(page).getByRole('alert')).toHaveText(/no rows of numbers/);
    await expect(timelineRegion(page)).toBeHidden();
    await expect(cubeView(page)).not.toHaveAttribute('data-row');
  });
});
