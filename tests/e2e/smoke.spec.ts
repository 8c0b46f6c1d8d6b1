import { FORMS, cubeCanvas } from './support/app';
import { cubeView, expect, test } from './support/fixtures';

test.describe('opening the app', () => {
  test('shows the cube (an interactive control), the conventions and all five forms, starting at the identity', async ({ page }) => {
    await page.goto('./');
    await expect(cubeCanvas(page)).toBeVisible();
    await expect(page.getByRole('group', { name: 'Conventions' })).toBeVisible();
    for (const name of Object.values(FORMS)) {
      await expect(page.getByRole('form', { name, exact: true })).toBeVisible();
    }
    await expect(page.getByRole('form', { name: 'Euler angles', exact: true }).getByLabel('1st: φ about x (°)')).toHaveValue('0');
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
  });
});
