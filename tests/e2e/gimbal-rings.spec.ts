/**
 * Seeing gimbal lock: with show=gimbal the view draws three nested rings for the Euler sequence, turned by the Euler
 * angles of the drawn rotation (for intrinsic 'ABC': the outer ring about the fixed A, the middle one about the
 * turned B, the inner one about C, holding the cube; an extrinsic 'abc' is the intrinsic 'CBA'). Each ring has its
 * axis letter's colour (x red, y green, z blue).
 *
 * By hand, for the pixels: the outer ring lies in span(A, B) turned by R_A(α), the middle one in span(B, C) turned by
 * R_A(α)·R_B(β). With α = 0 the outer ring of XYZ (or XYX) lies in the xy-plane, the screen's: a circle of radius
 * 1.08 units, 1.08/1.6 = 0.675 R on screen. The middle ring (radius 0.99: 0.619 R) lies there too exactly when
 * R_y(β) takes span(y, z) (or span(y, x)) onto the xy-plane: at β = ±90° for XYZ, β = 0° or 180° for XYX — gimbal
 * lock. Elsewhere it is tilted, and only crosses that circle. The ring's pivots and the axes lie near 0°, 90°, 180°
 * and 270° around the centre, and are left out of the samples.
 */

import { cubeCanvas } from './support/app';
import { coloursAround } from './support/canvas';
import { cubeView, expect, test } from './support/fixtures';
import { lead, picture, type Picture } from './support/pixels';

const OUTER_R = 1.08 / 1.6;
const MIDDLE_R = 0.99 / 1.6;

/** The share of the ring's circle (away from the pivots and axes) in the channel's colour. */
function shareOnCircle(p: Picture, radius: number, channel: 'r' | 'g' | 'b'): number {
  const samples = coloursAround(p, radius).filter(([deg]) => Math.min(...[0, 90, 180, 270, 360].map((d) => Math.abs(deg - d))) > 15);
  return samples.filter(([, c]) => lead(c, channel) > 40).length / samples.length;
}

test.describe('gimbal rings', () => {
  // [sequence, Euler angles in it (degrees), at lock?]. zyx (extrinsic) is the intrinsic XYZ with the angles reversed.
  const CASES = [
    ['XYZ', '0,90,0', true],
    ['XYZ', '0,60,0', false],
    ['zyx', '0,90,0', true],
    ['zyx', '0,-60,0', false],
    ['XYX', '0,0,0', true],
    ['XYX', '0,60,0', false],
  ] as const;

  for (const [sequence, euler, locked] of CASES) {
    test(`${sequence} at ${euler.replaceAll(',', '°, ')}°: ${locked ? 'gimbal lock, the outer and middle rings lie in one plane' : 'the middle ring is tilted out of the outer one’s plane'}`, async ({ page }) => {
      await page.goto(`./#euler=${euler}&seq=${sequence}&show=gimbal`);
      await expect(cubeView(page)).toHaveAttribute('data-quaternion', /,/);
      const surface = cubeCanvas(page);
      // The outer ring turns about x (red), the middle about y (green), in all three sequences.
      await expect.poll(async () => shareOnCircle(await picture(surface), OUTER_R, 'r'), 'outer ring (x, red) on its circle').toBeGreaterThan(0.9);
      const middle = shareOnCircle(await picture(surface), MIDDLE_R, 'g');
      if (locked) expect(middle, 'middle ring (y, green) on its circle, in the same plane').toBeGreaterThan(0.9);
      else expect(middle, 'middle ring (y, green), tilted, only crosses the circle').toBeLessThan(0.3);
    });
  }

  test('no rings unless asked for: checking show.gimbal draws them, unchecking takes them away', async ({ page }) => {
    await page.goto('./#euler=0,90,0&seq=XYZ');
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', /,/);
    const surface = cubeCanvas(page);
    await expect.poll(async () => shareOnCircle(await picture(surface), OUTER_R, 'r')).toBeLessThan(0.05);
    await page.locator('input[name="show.gimbal"]').check();
    await expect.poll(async () => shareOnCircle(await picture(surface), OUTER_R, 'r')).toBeGreaterThan(0.9);
    await expect.poll(async () => shareOnCircle(await picture(surface), MIDDLE_R, 'g')).toBeGreaterThan(0.9);
    await page.locator('input[name="show.gimbal"]').uncheck();
    await expect.poll(async () => shareOnCircle(await picture(surface), OUTER_R, 'r')).toBeLessThan(0.05);
  });
});
