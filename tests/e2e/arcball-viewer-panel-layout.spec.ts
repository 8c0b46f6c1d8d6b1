/**
 * <arcball-viewer panel> in a course page's layout: it fits a 260 px column with every field showing its whole value
 * and nothing sticking out; a read-only panel offers no Apply and no Reset; `compact` folds the forms.
 */

import type { Locator } from '@playwright/test';
import { expect, test } from './support/fixtures';
import { openCoursePage, viewer } from './support/embedding';
import { cutOffFields, overflowingSideways } from './support/layout';

const openHost = openCoursePage;

/** The longest text each field shows (6 decimals): −179.999999 for an angle in degrees, −0.999999 for a unit value. */
const LONGEST: Readonly<Record<string, string>> = {
  'euler.phi': '-179.999999',
  'euler.theta': '-89.999999',
  'euler.psi': '-179.999999',
  'axisAngle.angle': '179.999999',
  'rotvec.x': '-3.141592',
  'rotvec.y': '-3.141592',
  'rotvec.z': '-3.141592',
};

/** Puts the longest shown value into every field of the element's panel (what a rotation can make them show). */
async function fillLongest(element: Locator): Promise<void> {
  await element.evaluate((el, longest) => {
    for (const input of el.shadowRoot!.querySelectorAll<HTMLInputElement>('form input[type="text"]')) {
      input.value = longest[input.name] ?? '-0.999999';
    }
  }, LONGEST);
}

test.describe('in a 260 px column', () => {
  for (const attributes of ['panel', 'panel compact', 'panel readonly']) {
    test(`<arcball-viewer ${attributes}> fits, and every field shows its whole value`, async ({ page }) => {
      await page.setViewportSize({ width: 800, height: 900 });
      await openHost(
        page,
        `<div id="column" style="width: 260px">
           <arcball-viewer id="v" ${attributes} euler="-179.999999,-89.999999,-179.999999"></arcball-viewer>
         </div>`,
      );
      const element = viewer(page, 'v');
      await expect(element.getByRole('form', { name: 'Euler angles', exact: true })).toBeVisible();
      // Folded forms are opened, so their fields are measured too.
      for (const fold of await element.locator('details').all()) {
        if (!(await fold.evaluate((d: HTMLDetailsElement) => d.open))) await fold.locator('summary').click();
      }
      await expect(element.locator('details:not([open])')).toHaveCount(0);
      await expect(element.locator('input[name="euler.phi"]')).toHaveValue('-179.999999');

      const box = (await element.boundingBox())!;
      expect(box.width, 'the element takes the column, not its own 520 px').toBeLessThanOrEqual(260.5);
      expect(box.width).toBeGreaterThan(250);
      // The cube is square and fills the width.
      const cube = (await element.locator('[data-quaternion]').boundingBox())!;
      expect(Math.abs(cube.width - cube.height)).toBeLessThan(1.5);
      expect(cube.width).toBeGreaterThan(240);

      expect(await cutOffFields(element), 'fields showing their shown values').toEqual([]);
      await fillLongest(element);
      expect(await cutOffFields(element), 'fields holding the longest values').toEqual([]);
      expect(await overflowingSideways(element)).toEqual([]);
      expect(await overflowingSideways(page.locator('#column'))).toEqual([]);
    });
  }
});

test('a read-only panel shows the values and Copy, but no Apply and no Reset', async ({ page }) => {
  await openHost(page, `<arcball-viewer id="ro" panel readonly euler="30,20,10"></arcball-viewer>`);
  const element = viewer(page, 'ro');
  await expect(element.getByRole('form', { name: 'Quaternion', exact: true })).toBeVisible();
  await expect(element.getByRole('form')).toHaveCount(5);
  await expect(element.getByRole('button', { name: 'Apply' })).toHaveCount(0);
  await expect(element.getByRole('button', { name: 'Reset' })).toHaveCount(0);
  await expect(element.getByRole('button', { name: /^Copy the .* at full precision$/ })).toHaveCount(5);
  for (const input of await element.locator('form input[type="text"]').all()) await expect(input).not.toBeEditable();
  await expect(element.locator('input[name="euler.phi"]')).toHaveValue('30');
});

test('compact folds the forms: the first open, the others one click away', async ({ page }) => {
  await openHost(page, `<arcball-viewer id="c" panel compact euler="30,20,10"></arcball-viewer>`);
  const element = viewer(page, 'c');
  const summaries = element.locator('details > summary');
  await expect(summaries).toHaveText(['Euler angles', 'Euler axis and angle', 'Quaternion', 'Rotation vector', 'Rotation matrix', 'Turn by']);
  await expect(element.getByRole('form', { name: 'Euler angles', exact: true })).toBeVisible();
  await expect(element.getByRole('form', { name: 'Quaternion', exact: true })).toBeHidden();
  await summaries.filter({ hasText: 'Quaternion' }).click();
  const quat = element.getByRole('form', { name: 'Quaternion', exact: true });
  await expect(quat).toBeVisible();
  // Folded or not, the forms work.
  await quat.locator('input[name="quat.w"]').fill('0');
  await quat.locator('input[name="quat.x"]').fill('1');
  await quat.locator('input[name="quat.y"]').fill('0');
  await quat.locator('input[name="quat.z"]').fill('0');
  await quat.getByRole('button', { name: 'Apply' }).click();
  await expect(element.locator('[data-quaternion]')).toHaveAttribute('data-quaternion', '0,1,0,0');
  // A full panel is much taller than a compact one.
  const compactHeight = (await element.boundingBox())!.height;
  await page.evaluate(() => document.getElementById('c')!.removeAttribute('compact'));
  await expect(element.locator('details')).toHaveCount(0);
  expect((await element.boundingBox())!.height).toBeGreaterThan(compactHeight * 1.5);
});
