import { cubeView, expect, test } from './support/fixtures';

test.describe('opening the app', () => {
  test('shows the cube canvas and all five forms, starting at the identity', async ({ page }) => {
    await page.goto('./');
    await expect(page.getByRole('img', { name: /cube view/i })).toBeVisible();
    for (const name of ['Euler angles', 'Euler axis and angle', 'Quaternion', 'Rotation vector', 'Rotation matrix']) {
      await expect(page.getByRole('form', { name })).toBeVisible();
    }
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
  });
});
