/**
 * Turning the cube by dragging it (Holroyd's arcball). The expected rotation is computed from the exact pointer
 * positions, with the math core and, for the simple cases, by hand:
 *   on the sphere (x² + y² < 1/2) m = (x, y, √(1 − x² − y²)); on the sheet m ∝ (x, y, 1/(2√(x² + y²)));
 *   a drag from the centre (m0 = (0, 0, 1)) to (x, 0) turns about +y by atan2(x, m_z).
 */

import { arcballPoint, arcballRotation, quatMultiply, quatNormalize, type Quat } from '../../src/math';
import { cubeCanvas, expectFields, expectRotation, field, openApp } from './support/app';
import { arcballCircleContrast, canvasBox, drag, type Drag } from './support/canvas';
import { cubeView, expect, test } from './support/fixtures';
import { DEG, hamilton, quatAbout, type Quat4 } from '../support/rotation';

/** The app's rotation after the drag `d`, begun at rotation `start`, with the math core. */
function afterDrag(d: Drag, start: Quat = [1, 0, 0, 0]): Quat {
  const m0 = arcballPoint(d.from.x, d.from.y, 1);
  const m1 = arcballPoint(d.to.x, d.to.y, 1);
  return quatNormalize(quatMultiply(arcballRotation(m0, m1), start));
}

/** By hand: a drag from the centre to (x, 0) turns about +y by the angle between (0, 0, 1) and m(x, 0). */
function centreToRightByHand(x: number): Quat4 {
  const mz = x * x < 0.5 ? Math.sqrt(1 - x * x) : 1 / (2 * x);
  const half = Math.atan2(x, mz) / 2;
  return [Math.cos(half), 0, Math.sin(half), 0];
}

const CENTRE = [0, 0] as const;

test.beforeEach(async ({ page }) => {
  await openApp(page);
  expect((await canvasBox(cubeCanvas(page))).radius).toBeGreaterThan(100);
});

test('from the centre to 0.5 R right or up, on the sphere: 30° about +y (face turns right) or −x (face turns up)', async ({ page }) => {
  const right = await drag(page, cubeCanvas(page), CENTRE, [0.5, 0]);
  expect(right.to.x ** 2 + right.to.y ** 2).toBeLessThan(0.5);
  // atan2(0.5, √0.75) = 30°: q = (cos 15°, 0, sin 15°, 0). Layout positions are multiples of 1/64 px, so x is 0.5
  // exactly and the hand value holds to rounding.
  expect([right.from.x, right.from.y, right.to.x, right.to.y]).toEqual([0, 0, 0.5, 0]);
  await expectRotation(page, [Math.cos(15 * DEG), 0, Math.sin(15 * DEG), 0], 1e-12);
  await expectRotation(page, centreToRightByHand(right.to.x), 1e-12);
  await expectRotation(page, afterDrag(right), 1e-12);
  await expectFields(page, { euler: ['0', '30', '0'], axisAngle: ['0', '1', '0', '30'] });

  await page.getByRole('button', { name: 'Reset' }).click();
  await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
  const up = await drag(page, cubeCanvas(page), CENTRE, [0, 0.5]);
  expect([up.to.x, up.to.y]).toEqual([0, 0.5]);
  await expectRotation(page, [Math.cos(15 * DEG), -Math.sin(15 * DEG), 0, 0], 1e-12);
  await expectRotation(page, afterDrag(up), 1e-12);
  await expectFields(page, { axisAngle: ['-1', '0', '0', '30'] });
});

test('from the centre to 0.9 R right, out on the hyperbolic sheet: atan(2x²) about +y', async ({ page }) => {
  const d = await drag(page, cubeCanvas(page), CENTRE, [0.9, 0]);
  expect(d.to.x ** 2).toBeGreaterThan(0.5);
  // m ∝ (x, 0, 1/(2x)): the angle from (0, 0, 1) is atan(2x²) ≈ atan(1.62) ≈ 58.3°.
  const angle = Math.atan(2 * d.to.x * d.to.x);
  await expectRotation(page, [Math.cos(angle / 2), 0, Math.sin(angle / 2), 0], 1e-12);
  await expectRotation(page, centreToRightByHand(d.to.x), 1e-12);
  await expectRotation(page, afterDrag(d), 1e-12);
  await expectRotation(page, quatAbout([0, 1, 0], Math.atan(1.62) / DEG), 1e-6); // x = 0.9 up to float32 rounding
});

test('a drag that starts on the sheet and crosses the sphere follows the math core', async ({ page }) => {
  const d = await drag(page, cubeCanvas(page), [-0.8, 0.35], [0.3, -0.55], { steps: 10 });
  await expectRotation(page, afterDrag(d), 1e-12);
});

test('the drag keeps turning when the pointer leaves the canvas (pointer capture)', async ({ page }) => {
  const d = await drag(page, cubeCanvas(page), CENTRE, [1.5, 0]); // right of the canvas, over the panel
  expect(d.to.px).toBeGreaterThan(d.box.left + d.box.width);
  await expectRotation(page, [Math.cos(Math.atan(4.5) / 2), 0, Math.sin(Math.atan(4.5) / 2), 0], 1e-6);
  await expectRotation(page, afterDrag(d), 1e-12);
});

test('two drags compose: the second starts from the first one’s rotation', async ({ page }) => {
  const first = await drag(page, cubeCanvas(page), CENTRE, [0.5, 0]);
  const afterFirst = afterDrag(first);
  await expectRotation(page, afterFirst, 1e-12);
  const second = await drag(page, cubeCanvas(page), CENTRE, [0, 0.5]);
  // By hand: q(−x, 30°) ⊗ q(y, 30°) = (c², −sc, sc, −s²) with c = cos 15°, s = sin 15°.
  const c = Math.cos(15 * DEG);
  const s = Math.sin(15 * DEG);
  await expectRotation(page, [c * c, -s * c, s * c, -s * s], 1e-12);
  await expectRotation(page, hamilton(quatAbout([-1, 0, 0], 30), quatAbout([0, 1, 0], 30)), 1e-12);
  await expectRotation(page, afterDrag(second, afterFirst), 1e-12);
});

test('a drag is measured from where it started: going out and back leaves no rotation', async ({ page }) => {
  const out = await drag(page, cubeCanvas(page), CENTRE, [0.6, -0.4], { steps: 8, release: false });
  await expectRotation(page, afterDrag(out), 1e-12);
  await page.mouse.move(out.from.px, out.from.py, { steps: 8 });
  await page.mouse.up();
  await expectRotation(page, [1, 0, 0, 0], 1e-15);
});

test('a drag after a typed rotation turns from that rotation', async ({ page }) => {
  await field(page, 'euler.phi').fill('40');
  await field(page, 'euler.phi').press('Enter');
  const typed = quatAbout([1, 0, 0], 40);
  await expectRotation(page, typed, 1e-15);
  const d = await drag(page, cubeCanvas(page), [0.1, 0.2], [-0.3, -0.1]);
  await expectRotation(page, afterDrag(d, typed), 1e-12);
});

test('while dragging the arcball circle is drawn; after the drag it is not', async ({ page }) => {
  const canvas = cubeCanvas(page);
  await expect.poll(() => arcballCircleContrast(canvas)).toBeLessThan(5);
  const d = await drag(page, canvas, CENTRE, [0.2, 0.1], { release: false });
  await expect.poll(() => arcballCircleContrast(canvas)).toBeGreaterThan(40);
  await page.mouse.up();
  await expect.poll(() => arcballCircleContrast(canvas)).toBeLessThan(5);
  await expectRotation(page, afterDrag(d), 1e-12);
});

test.describe('the forms during a drag', () => {
  test('the forms in the window follow every move; those out of it catch up when the drag ends', async ({ page }) => {
    await page.setViewportSize({ width: 1280, height: 720 });
    await openApp(page);
    const euler = field(page, 'euler.theta'); // a sideways drag turns about the screen's y
    const matrix = field(page, 'matrix.r11');
    // On a desktop the Euler form is beside the cube and the matrix form below the window.
    await expect(euler).toBeInViewport();
    await expect(matrix).not.toBeInViewport();
    await drag(page, cubeCanvas(page), [-0.3, 0], [0.3, 0], { release: false });
    await expect(cubeView(page)).not.toHaveAttribute('data-quaternion', '1,0,0,0');
    await expect(euler).not.toHaveValue('0');
    await expect(matrix).toHaveValue('1'); // not rendered for nobody
    await page.mouse.up();
    await expect(matrix).not.toHaveValue('1');
    // A turn about the screen's y: r11 = cos(angle), the Euler form's second angle the same turn.
    const q = (await cubeView(page).getAttribute('data-quaternion'))!.split(',').map(Number);
    const r11 = 1 - 2 * (q[2]! ** 2 + q[3]! ** 2);
    await expect(matrix).toHaveValue(String(Number(r11.toFixed(6))));
  });
});
