/**
 * Watching a rotation as a motion (issue 10 §1): "Play" turns the cube from the identity to the rotation along the
 * shortest path, and "Euler steps" shows the three turns of the Euler sequence one after another. Time is the page's
 * own clock (page.clock, paused): frames are drawn only when a test advances it, so each frame read is known.
 *
 * What the view drew in its last frame is data-shown-quaternion; data-animating="true" while it moves. The expected
 * rotations are hand arithmetic (tests/support/motion.ts): the slerp path from the identity is the turn by t·angle
 * about the rotation's own axis; stage k of the Euler steps is the product of the first k turns in the order applied.
 * An animation never changes the store: data-quaternion, the forms and the URL stay the same, bit for bit.
 */

import type { Locator, Page } from '@playwright/test';
import { applyForm, cubeCanvas } from './support/app';
import { cubeView, expect, readQuaternion, test } from './support/fixtures';
import {
  button,
  openPaused,
  shownLog,
  shownQuaternion,
  stepCaption,
  storeChanges,
  storeSnapshot,
  watchShown,
  watchStoreAttribute,
  type Quat,
} from './support/teaching';
import { axisAngleOf, axisDifference, conjugate, eulerStage, turnVector } from '../support/motion';
import { DEG, hamilton, quatAbout, rotationDistance } from '../support/rotation';

/** Play lasts this long (src/ui/motion.ts PLAY_MS); one Euler step's turn STEP_MS, a held stage STEP_HOLD_MS. */
const PLAY_MS = 1500;
const STEP_MS = 1000;
const STEP_HOLD_MS = 1000;
/** A frame is 16 ms on the clock; a drawn frame may lag the clock by up to three (first frame, draw after tick). */
const LAG_MS = 48;

const ANGLES = [30, 20, 10] as const;

async function shown(view: Locator): Promise<Quat> {
  const q = await shownQuaternion(view);
  if (!q) throw new Error('The view has no data-shown-quaternion: it draws the store’s rotation.');
  return q;
}

/** The turn between two drawn rotations: after ⊗ before* (what was turned since `before`, about world axes). */
function turnSince(after: Quat, before: readonly number[]) {
  return axisAngleOf(hamilton(after, conjugate(before as Quat)));
}

async function expectIdle(page: Page, view: Locator): Promise<void> {
  await expect(view).not.toHaveAttribute('data-animating');
  await page.clock.runFor(40); // the next frame draws the store's rotation again
  await expect(view).not.toHaveAttribute('data-shown-quaternion');
}

test.describe('Play', () => {
  test('at the identity there is nothing to play: Play is disabled until the cube is turned', async ({ page }) => {
    await openPaused(page, './');
    await expect(button(page, 'Play')).toBeDisabled();
    await page.getByRole('application', { name: /^Cube view/ }).press('ArrowRight');
    await expect(button(page, 'Play')).toBeEnabled();
    await page.getByRole('button', { name: 'Reset' }).click();
    await expect(button(page, 'Play')).toBeDisabled();
  });

  test('frames lie on the slerp path from the identity, angle growing as t·angle; then idle; the store never changes', async ({ page }) => {
    await openPaused(page, './#euler=30,20,10');
    const view = cubeView(page);
    const q = await readQuaternion(view);
    expect(q).toBeSameRotation(eulerStage('xyz', ANGLES, 3), 1e-15);
    const { axis, angle } = axisAngleOf(q);
    const before = await storeSnapshot(page);
    expect(before.fields['euler.phi']).toBe('30');
    await watchStoreAttribute(view);

    const play = button(page, 'Play');
    await play.click();
    await expect(play).toHaveAttribute('aria-pressed', 'true');
    let now = 0;
    let lastAngle = 0;
    for (const at of [300, 600, 900, 1200, 1450]) {
      await page.clock.runFor(at - now);
      now = at;
      await expect(view, `moving at ${at} ms`).toHaveAttribute('data-animating', 'true');
      const frame = axisAngleOf(await shown(view));
      expect(axisDifference(frame.axis, axis), `the rotation's own axis at ${at} ms`).toBeLessThan(1e-12);
      expect(frame.angle, `at most t·angle at ${at} ms`).toBeLessThanOrEqual((angle * at) / PLAY_MS + 1e-12);
      expect(frame.angle, `at least t·angle, a few frames late, at ${at} ms`).toBeGreaterThanOrEqual((angle * (at - LAG_MS)) / PLAY_MS);
      expect(frame.angle, 'the angle grows').toBeGreaterThan(lastAngle);
      lastAngle = frame.angle;
      expect(await storeSnapshot(page), `the store at ${at} ms`).toEqual(before);
    }
    await page.clock.runFor(PLAY_MS + 100 - now);
    await expectIdle(page, view);
    await expect(play).toHaveAttribute('aria-pressed', 'false');
    expect(await storeSnapshot(page)).toEqual(before);
    expect(await storeChanges(page), 'data-quaternion changed during Play').toEqual([]);
  });

  test('pressing Play again, or Escape, stops it where it is, and the cube shows the rotation again', async ({ page }) => {
    await openPaused(page, './#euler=30,20,10');
    const view = cubeView(page);
    const before = await storeSnapshot(page);
    const play = button(page, 'Play');
    for (const stopBy of ['Play again', 'Escape'] as const) {
      await test.step(stopBy, async () => {
        await play.click();
        await page.clock.runFor(500);
        await expect(view).toHaveAttribute('data-animating', 'true');
        if (stopBy === 'Play again') await play.click();
        else await page.keyboard.press('Escape');
        await expectIdle(page, view);
        await expect(play).toHaveAttribute('aria-pressed', 'false');
        await watchShown(view);
        await page.clock.runFor(PLAY_MS);
        expect(await shownLog(page), 'nothing moves after the stop').toEqual([]);
        expect(await storeSnapshot(page)).toEqual(before);
      });
    }
  });
  test('a new rotation during Play (an arrow key, an Apply) stops it, and the cube shows the new rotation', async ({ page }) => {
    await openPaused(page, './#euler=30,20,10');
    const view = cubeView(page);
    const play = button(page, 'Play');
    await play.click();
    await page.clock.runFor(500);
    await cubeCanvas(page).focus();
    await page.keyboard.press('ArrowRight');
    await expectIdle(page, view);
    await expect(play).toHaveAttribute('aria-pressed', 'false');
    expect(await readQuaternion(view)).toBeSameRotation(hamilton(quatAbout([0, 1, 0], 5), eulerStage('xyz', ANGLES, 3)), 1e-15);

    await play.click();
    await page.clock.runFor(500);
    await applyForm(page, 'euler', ['0', '0', '45']);
    await expectIdle(page, view);
    expect(await readQuaternion(view)).toBeSameRotation(quatAbout([0, 0, 1], 45), 1e-15);
  });
});

test.describe('Euler steps', () => {
  test("extrinsic 'xyz': stage 0 is the identity; Next step turns about x, then y (fixed axes), and holds each stage; Previous step; Play steps; Escape", async ({ page }) => {
    await openPaused(page, './#euler=30,20,10');
    const view = cubeView(page);
    const q = await readQuaternion(view);
    const before = await storeSnapshot(page);
    await watchStoreAttribute(view);
    const stages = ([0, 1, 2, 3] as const).map((k) => eulerStage('xyz', ANGLES, k));

    const open = button(page, 'Euler steps');
    await open.click();
    await expect(open).toHaveAttribute('aria-expanded', 'true');
    await page.clock.runFor(40);
    expect(await shown(view), 'stage 0').toEqual([1, 0, 0, 0]);
    await expect(view).not.toHaveAttribute('data-animating');
    await expect(stepCaption(page)).toHaveText('Stage 0 of 3: no turn yet (the identity). Next step turns by the first angle.');
    await expect(button(page, 'Previous step')).toBeDisabled();

    await test.step('Next step: φ = 30° about x, animated, then held at Rx(φ)', async () => {
      await button(page, 'Next step').click();
      await expect(stepCaption(page)).toHaveText('Step 1 of 3: φ = 30° about x (fixed axis).');
      await page.clock.runFor(STEP_MS / 2);
      await expect(view).toHaveAttribute('data-animating', 'true');
      const mid = axisAngleOf(await shown(view));
      expect(axisDifference(mid.axis, [1, 0, 0])).toBeLessThan(1e-12);
      expect(mid.angle / DEG).toBeGreaterThan(10);
      expect(mid.angle / DEG).toBeLessThan(20);
      await page.clock.runFor(STEP_MS / 2 + 100);
      await expect(view).not.toHaveAttribute('data-animating');
      expect(await shown(view)).toBeSameRotation(stages[1]!, 1e-15);
      await page.clock.runFor(3 * STEP_MS);
      expect(await shown(view), 'held').toBeSameRotation(stages[1]!, 1e-15);
    });

    await test.step('Next step: θ = 20° about the fixed y, then held at Ry(θ)·Rx(φ)', async () => {
      await button(page, 'Next step').click();
      await expect(stepCaption(page)).toHaveText('Step 2 of 3: θ = 20° about y (fixed axis).');
      await page.clock.runFor(STEP_MS / 2);
      await expect(view).toHaveAttribute('data-animating', 'true');
      const mid = turnSince(await shown(view), stages[1]!);
      expect(axisDifference(mid.axis, [0, 1, 0]), 'turning about the world y').toBeLessThan(1e-12);
      expect(mid.angle / DEG).toBeGreaterThan(20 / 3);
      expect(mid.angle / DEG).toBeLessThan(20 * (2 / 3));
      await page.clock.runFor(STEP_MS / 2 + 100);
      await expect(view).not.toHaveAttribute('data-animating');
      expect(await shown(view)).toBeSameRotation(stages[2]!, 1e-15);
    });

    await test.step('Previous step: back to stage 1 at once', async () => {
      await button(page, 'Previous step').click();
      await expect(stepCaption(page)).toHaveText('Step 1 of 3: φ = 30° about x (fixed axis).');
      await page.clock.runFor(40);
      await expect(view).not.toHaveAttribute('data-animating');
      expect(await shown(view)).toBeSameRotation(stages[1]!, 1e-15);
    });

    await test.step('Play steps: turns 2 and 3 one after the other, ending at R', async () => {
      await button(page, 'Play steps').click();
      await page.clock.runFor(STEP_MS / 2);
      await expect(stepCaption(page)).toHaveText('Step 2 of 3: θ = 20° about y (fixed axis).');
      expect(axisDifference(turnSince(await shown(view), stages[1]!).axis, [0, 1, 0])).toBeLessThan(1e-12);
      await page.clock.runFor(STEP_MS);
      await expect(stepCaption(page)).toHaveText('Step 3 of 3: ψ = 10° about z (fixed axis): this is the rotation.');
      await expect(view).toHaveAttribute('data-animating', 'true');
      expect(axisDifference(turnSince(await shown(view), stages[2]!).axis, [0, 0, 1]), 'turning about the world z').toBeLessThan(1e-12);
      await page.clock.runFor(STEP_MS);
      await expect(view).not.toHaveAttribute('data-animating');
      expect(await shown(view)).toBeSameRotation(stages[3]!, 1e-15);
      expect(await shown(view), 'stage 3 is the rotation').toBeSameRotation(q, 1e-15);
      await expect(button(page, 'Next step')).toBeDisabled();
    });

    await page.keyboard.press('Escape');
    await expect(open).toHaveAttribute('aria-expanded', 'false');
    await expect(button(page, 'Next step')).toBeHidden();
    await expectIdle(page, view);
    expect(await storeSnapshot(page)).toEqual(before);
    expect(await storeChanges(page), 'data-quaternion changed during the steps').toEqual([]);
  });

  test("intrinsic 'XYZ' (a link's seq=XYZ): stage 2 is Rx(α)·Ry(β), turned about the cube's own turned y; Close steps", async ({ page }) => {
    await openPaused(page, './#euler=30,20,10&seq=XYZ');
    const view = cubeView(page);
    expect(await readQuaternion(view)).toBeSameRotation(eulerStage('XYZ', ANGLES, 3), 1e-15);
    const stages = ([0, 1, 2, 3] as const).map((k) => eulerStage('XYZ', ANGLES, k));
    // Not the extrinsic product: the order matters.
    expect(Math.abs(stages[2]![3] - eulerStage('xyz', ANGLES, 2)[3])).toBeGreaterThan(0.05);

    await button(page, 'Euler steps').click();
    await button(page, 'Next step').click();
    await expect(stepCaption(page)).toHaveText('Step 1 of 3: φ = 30° about x (the cube’s turned axis).');
    await page.clock.runFor(STEP_MS + 100);
    expect(await shown(view)).toBeSameRotation(stages[1]!, 1e-15);

    await button(page, 'Next step').click();
    await expect(stepCaption(page)).toHaveText('Step 2 of 3: θ = 20° about y′ (the cube’s turned axis).');
    await page.clock.runFor(STEP_MS / 2);
    const mid = turnSince(await shown(view), stages[1]!);
    // The cube's y after Rx(30°): (0, cos 30°, sin 30°).
    const turnedY = turnVector(stages[1]!, [0, 1, 0]);
    expect(axisDifference(turnedY, [0, Math.cos(30 * DEG), Math.sin(30 * DEG)])).toBeLessThan(1e-15);
    expect(axisDifference(mid.axis, turnedY), 'turning about the turned y′').toBeLessThan(1e-12);
    await page.clock.runFor(STEP_MS / 2 + 100);
    expect(await shown(view)).toBeSameRotation(stages[2]!, 1e-15);

    await button(page, 'Close steps').click();
    await expect(button(page, 'Euler steps')).toHaveAttribute('aria-expanded', 'false');
    await expectIdle(page, view);
  });
});

test('with prefers-reduced-motion, Play jumps to the end, and the Euler steps still go one stage at a time, without turning', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await openPaused(page, './#euler=30,20,10');
  const view = cubeView(page);
  const before = await storeSnapshot(page);
  const stages = ([0, 1, 2, 3] as const).map((k) => eulerStage('xyz', ANGLES, k));
  await watchShown(view);

  await test.step('Play: no frame between the identity and the rotation', async () => {
    await button(page, 'Play').click();
    await page.clock.runFor(100);
    await expectIdle(page, view);
    await expect(button(page, 'Play')).toHaveAttribute('aria-pressed', 'false');
    await page.clock.runFor(PLAY_MS);
    const drawnOrMoving = (await shownLog(page)).filter((entry) => entry.shown !== null || entry.animating !== null);
    expect(drawnOrMoving, 'nothing drawn but the rotation itself, nothing moving').toEqual([]);
  });

  const expectHeld = async (k: 1 | 2 | 3) => {
    await page.clock.runFor(40);
    expect(await shown(view), `stage ${k}`).toBeSameRotation(stages[k]!, 1e-15);
  };
  await test.step('Next step and Previous step jump from stage to stage', async () => {
    await button(page, 'Euler steps').click();
    await button(page, 'Next step').click();
    await expectHeld(1);
    await button(page, 'Next step').click();
    await expectHeld(2);
    await button(page, 'Previous step').click();
    await expectHeld(1);
  });

  await test.step('Play steps: stage 2 at once, held, then stage 3', async () => {
    await button(page, 'Play steps').click();
    await expectHeld(2);
    await page.clock.runFor(STEP_HOLD_MS - 200);
    await expectHeld(2);
    await page.clock.runFor(200);
    await expectHeld(3);
    await expect(stepCaption(page)).toHaveText('Step 3 of 3: ψ = 10° about z (fixed axis): this is the rotation.');
  });

  const log = await shownLog(page);
  expect(log.filter((entry) => entry.animating !== null), 'never moving').toEqual([]);
  for (const { shown: text } of log) {
    if (text === null) continue;
    const drawn = text.split(',').map(Number);
    expect(stages.some((stage) => rotationDistance(drawn, stage) < 1e-15), `only whole stages drawn: ${text}`).toBe(true);
  }
  expect(await storeSnapshot(page)).toEqual(before);
});
