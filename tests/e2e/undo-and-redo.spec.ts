/**
 * Undo and Redo (issue 10 §2): each of an Apply, a whole drag, a Reset, a burst of arrow keys (keys less than 500 ms
 * apart), a Turn and an Invert is one step; the buttons are disabled when there is nothing to do; Ctrl+Z,
 * Ctrl+Shift+Z and Ctrl+Y (⌘ too) work outside text fields, and in a text field stay the field's own undo; at least
 * 100 steps are kept. Undo and Redo restore each rotation exactly: data-quaternion bit for bit.
 * Time is the page's clock (page.clock, paused), so that "500 ms apart" is exact.
 */

import type { Page } from '@playwright/test';
import { applyForm, cubeCanvas, expectFields, field } from './support/app';
import { drag } from './support/canvas';
import { cubeView, expect, readQuaternion, test } from './support/fixtures';
import { button, openPaused, turnInput } from './support/teaching';
import { hamilton, quatAbout } from '../support/rotation';

/** Arrow keys less than this apart are one burst (src/scene/arcballControls.ts). */
const KEY_BURST_MS = 500;

const rotationText = (page: Page) => cubeView(page).getAttribute('data-quaternion');

test('an Apply, a whole drag, a Reset, a burst of keys, a Turn and an Invert are one step each; Undo and Redo walk them exactly', async ({ page }) => {
  await openPaused(page, './');
  const undo = button(page, 'Undo');
  const redo = button(page, 'Redo');
  await expect(undo, 'nothing to undo at the start').toBeDisabled();
  await expect(redo).toBeDisabled();

  const states = [await rotationText(page)];
  const record = async (what: string) => {
    await page.clock.runFor(KEY_BURST_MS + 100); // the step (a key burst) has ended
    const now = await rotationText(page);
    expect(now, `${what} changed the rotation`).not.toBe(states.at(-1));
    states.push(now);
    await expect(undo).toBeEnabled();
    await expect(redo).toBeDisabled();
  };

  await applyForm(page, 'euler', ['0', '0', '90']);
  await record('an Apply');
  await drag(page, cubeCanvas(page), [-0.3, -0.1], [0.3, 0.2], { steps: 8 });
  await record('a drag of 8 moves');
  await button(page, 'Reset').click();
  await record('a Reset');
  await cubeCanvas(page).focus();
  for (let i = 0; i < 4; i++) {
    await page.keyboard.press('ArrowRight');
    await page.clock.runFor(KEY_BURST_MS - 100); // less than 500 ms apart: one burst
  }
  await record('4 arrow keys, 400 ms apart');
  expect(await readQuaternion(cubeView(page))).toBeSameRotation(quatAbout([0, 1, 0], 20), 1e-15);
  await page.keyboard.press('ArrowUp'); // more than 500 ms after the last: a burst of its own
  await record('an arrow key 600 ms later');
  await page.getByRole('button', { name: 'Plus 90° about x', exact: true }).click();
  await record('a Turn');
  await button(page, 'Invert').click();
  await record('an Invert');

  for (let k = states.length - 2; k >= 0; k--) {
    await undo.click();
    await expect(cubeView(page), `Undo back to state ${k}`).toHaveAttribute('data-quaternion', states[k]!);
    await expect(redo).toBeEnabled();
  }
  await expect(undo, 'back at the start').toBeDisabled();
  await page.clock.runFor(100); // the forms follow in the next frame
  await expectFields(page, { euler: ['0', '0', '0'] });
  await undo.click({ force: true }); // a disabled button does nothing
  await expect(cubeView(page)).toHaveAttribute('data-quaternion', states[0]!);

  for (let k = 1; k < states.length; k++) {
    await redo.click();
    await expect(cubeView(page), `Redo to state ${k}`).toHaveAttribute('data-quaternion', states[k]!);
  }
  await expect(redo, 'nothing left to redo').toBeDisabled();

  await test.step('a new change after an Undo drops what could be redone', async () => {
    await undo.click();
    await expect(redo).toBeEnabled();
    await applyForm(page, 'euler', ['10', '0', '0']);
    await expect(redo).toBeDisabled();
    await undo.click();
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', states.at(-2)!);
  });
});

test('Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y and ⌘Z outside text fields; in a text field Ctrl+Z stays the field’s own undo', async ({ page }) => {
  await openPaused(page, './');
  await applyForm(page, 'euler', ['0', '0', '90']);
  const first = await rotationText(page);
  await applyForm(page, 'euler', ['0', '90', '0']);
  const second = await rotationText(page);
  const expectAt = (text: string | null, why: string) => expect(cubeView(page), why).toHaveAttribute('data-quaternion', text!);

  await cubeCanvas(page).focus();
  await page.keyboard.press('Control+z');
  await expectAt(first, 'Ctrl+Z on the cube undoes');
  await page.keyboard.press('Control+Shift+Z');
  await expectAt(second, 'Ctrl+Shift+Z redoes');
  await page.keyboard.press('Control+z');
  await page.keyboard.press('Control+y');
  await expectAt(second, 'Ctrl+Y redoes');
  await page.keyboard.press('Meta+z');
  await expectAt(first, '⌘Z undoes');
  await page.keyboard.press('Meta+Shift+Z');
  await expectAt(second, '⌘⇧Z redoes');
  await button(page, 'Play').focus(); // a button is not a text field
  await page.keyboard.press('Control+z');
  await expectAt(first, 'Ctrl+Z on a button undoes');
  await page.keyboard.press('Control+y');
  await expectAt(second, 'and Ctrl+Y redoes');

  for (const name of ['euler.phi', 'turn.angle']) {
    await test.step(`in ${name}, Ctrl+Z takes back the typing, not the rotation`, async () => {
      const input = name === 'euler.phi' ? field(page, name) : turnInput(page, name);
      const before = await input.inputValue();
      await input.click();
      await input.press('End');
      await input.pressSequentially('12');
      await expect(input).toHaveValue(`${before}12`);
      await page.keyboard.press('Control+z');
      await expect(input, 'the field’s own undo').toHaveValue(before);
      await page.keyboard.press('Control+Shift+Z');
      await expect(input, 'the field’s own redo').toHaveValue(`${before}12`);
      await page.keyboard.press('Control+z');
      await page.clock.runFor(100);
      await expectAt(second, 'the rotation stays');
    });
  }
});

test('Ctrl+Z in the middle of a burst of keys, then more keys: those keys are a step of their own', async ({ page }) => {
  await openPaused(page, './');
  await cubeCanvas(page).focus();
  await page.keyboard.press('ArrowRight');
  await page.clock.runFor(100);
  await page.keyboard.press('Control+z');
  await expect(cubeView(page), 'the key undone').toHaveAttribute('data-quaternion', '1,0,0,0');
  await page.clock.runFor(100);
  await page.keyboard.press('ArrowLeft'); // 200 ms after the first key: the same burst, by the clock
  await page.clock.runFor(KEY_BURST_MS + 100);
  expect(await readQuaternion(cubeView(page))).toBeSameRotation(quatAbout([0, 1, 0], -5), 1e-15);
  await expect(button(page, 'Undo'), 'the key after the Undo can be undone').toBeEnabled();
  await expect(button(page, 'Redo'), 'a change after an Undo drops what could be redone').toBeDisabled();
  await button(page, 'Undo').click();
  await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
  await button(page, 'Redo').click();
  expect(await readQuaternion(cubeView(page))).toBeSameRotation(quatAbout([0, 1, 0], -5), 1e-15);
});

test('at least 100 steps are kept, back to the link’s rotation and no further', async ({ page }) => {
  test.slow(); // 2 × 105 key presses on a loaded machine
  await openPaused(page, './#euler=0,0,90');
  const start = await rotationText(page);
  await expect(button(page, 'Undo'), 'the link’s rotation is the start').toBeDisabled();
  await turnInput(page, 'turn.axis').selectOption('x');
  const angle = turnInput(page, 'turn.angle');
  await angle.fill('1');
  const STEPS = 105;
  for (let i = 0; i < STEPS; i++) await angle.press('Enter'); // Turn 1° about the world x, 105 times
  const afterTurns = await readQuaternion(cubeView(page));
  expect(afterTurns, 'Rx(105°) ⊗ Rz(90°)').toBeSameRotation(hamilton(quatAbout([1, 0, 0], STEPS), quatAbout([0, 0, 1], 90)), 1e-13);
  await cubeCanvas(page).focus();
  for (let i = 0; i < STEPS - 1; i++) await page.keyboard.press('Control+z');
  await expect(button(page, 'Undo'), 'one step left').toBeEnabled();
  await page.keyboard.press('Control+z');
  await expect(cubeView(page)).toHaveAttribute('data-quaternion', start!);
  await expect(button(page, 'Undo'), 'all 105 undone').toBeDisabled();
});
