/**
 * Turning the cube with the keyboard: focus the canvas (Tab reaches it), then arrow keys turn it about the screen
 * axes, 5° a press, 1° with Shift, composed on the left: q_new = q(axis, step) ⊗ q_old.
 */

import { axisAngleToQuat, quatMultiply, type Quat, type Vec3 } from '../../src/math';
import { cubeCanvas, expectFields, expectRotation, field, openApp } from './support/app';
import { cubeView, expect, readQuaternion, test } from './support/fixtures';
import { DEG, hamilton, quatAbout } from '../support/rotation';

const c = Math.cos(2.5 * DEG);
const s = Math.sin(2.5 * DEG);

/** The screen axis each arrow key turns about. */
const AXES: Record<string, Vec3> = {
  ArrowRight: [0, 1, 0],
  ArrowLeft: [0, -1, 0],
  ArrowUp: [-1, 0, 0],
  ArrowDown: [1, 0, 0],
};

/** The rotation after pressing `keys` in order from `start`, computed with the math core. */
function afterKeys(keys: readonly string[], start: Quat = [1, 0, 0, 0]): Quat {
  return keys.reduce<Quat>((q, key) => {
    const [shift, arrow] = key.startsWith('Shift+') ? [true, key.slice(6)] : [false, key];
    return quatMultiply(axisAngleToQuat(AXES[arrow]!, (shift ? 1 : 5) * DEG), q);
  }, start);
}

test.beforeEach(async ({ page }) => {
  await openApp(page);
});

test('Tab reaches the canvas; then ArrowRight turns 5° about +y: q = (cos 2.5°, 0, sin 2.5°, 0)', async ({ page }) => {
  const canvas = cubeCanvas(page);
  await expect(canvas).toHaveAttribute('tabindex', '0');
  let focused = false;
  for (let i = 0; i < 30 && !focused; i++) {
    await page.keyboard.press('Tab');
    focused = await canvas.evaluate((el) => el === document.activeElement);
  }
  expect(focused, 'the canvas was not reached with Tab').toBe(true);
  await expect(canvas).toBeFocused();
  await page.keyboard.press('ArrowRight');
  await expectRotation(page, [c, 0, s, 0], 1e-15);
  await expectFields(page, { euler: ['0', '5', '0'], axisAngle: ['0', '1', '0', '5'] });
});

test('each arrow key, and Shift with it, turns about its screen axis', async ({ page }) => {
  const cases = [
    ['ArrowLeft', [c, 0, -s, 0]], // about −y
    ['ArrowUp', [c, -s, 0, 0]], // about −x
    ['ArrowDown', [c, s, 0, 0]], // about +x
    ['Shift+ArrowRight', quatAbout([0, 1, 0], 1)],
    ['Shift+ArrowLeft', quatAbout([0, -1, 0], 1)],
    ['Shift+ArrowUp', quatAbout([-1, 0, 0], 1)],
    ['Shift+ArrowDown', quatAbout([1, 0, 0], 1)],
  ] as const;
  for (const [key, expected] of cases) {
    await test.step(`${key} once from the identity`, async () => {
      await page.getByRole('button', { name: 'Reset' }).click();
      await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
      await cubeCanvas(page).focus();
      await page.keyboard.press(key);
      await expectRotation(page, expected, 1e-15);
    });
  }
});

test('a sequence of arrow keys composes each turn on the left', async ({ page }) => {
  const keys = ['ArrowRight', 'ArrowRight', 'ArrowDown', 'Shift+ArrowLeft', 'ArrowUp', 'Shift+ArrowDown', 'ArrowLeft'];
  await cubeCanvas(page).focus();
  for (const key of keys) await page.keyboard.press(key);
  await expectRotation(page, afterKeys(keys), 1e-12);

  // By hand for the first three: q(x, 5°) ⊗ q(y, 10°), which differs from the other order.
  await page.getByRole('button', { name: 'Reset' }).click();
  await cubeCanvas(page).focus();
  for (const key of keys.slice(0, 3)) await page.keyboard.press(key);
  const left = hamilton(quatAbout([1, 0, 0], 5), quatAbout([0, 1, 0], 10));
  await expectRotation(page, left, 1e-12);
  expect(await readQuaternion(cubeView(page))).not.toBeSameRotation(hamilton(quatAbout([0, 1, 0], 10), quatAbout([1, 0, 0], 5)), 1e-6);
});

test('18 presses of ArrowRight add up to a quarter turn about y', async ({ page }) => {
  await cubeCanvas(page).focus();
  for (let i = 0; i < 18; i++) await page.keyboard.press('ArrowRight');
  await expectRotation(page, [Math.SQRT1_2, 0, Math.SQRT1_2, 0], 1e-12);
  await expectFields(page, { axisAngle: ['0', '1', '0', '90'], quat: ['0.707107', '0', '0.707107', '0'] });
});

test('keys turn the current rotation, wherever it came from', async ({ page }) => {
  await field(page, 'euler.psi').fill('90');
  await field(page, 'euler.psi').press('Enter');
  await expectRotation(page, quatAbout([0, 0, 1], 90), 1e-15);
  await cubeCanvas(page).focus();
  await page.keyboard.press('ArrowDown');
  await expectRotation(page, afterKeys(['ArrowDown'], quatAbout([0, 0, 1], 90)), 1e-15);
});

test('arrow keys in a text field move the caret and do not turn the cube', async ({ page }) => {
  const phi = field(page, 'euler.phi');
  await phi.fill('12');
  await phi.press('ArrowLeft');
  await phi.press('ArrowRight');
  await phi.press('ArrowUp');
  await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
  await expect(phi).toHaveValue('12');
  // A press on the canvas after that still turns it: the key handler is the canvas's.
  await cubeCanvas(page).focus();
  await page.keyboard.press('ArrowUp');
  await expectRotation(page, [c, -s, 0, 0], 1e-15);
});
