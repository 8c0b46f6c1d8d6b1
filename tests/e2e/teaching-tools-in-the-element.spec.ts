/**
 * The teaching tools inside <arcball-viewer panel> on a course page (issue 10: "all of it works in the app and in
 * the element"): Play, Euler steps, Undo and its shortcuts, Turn by and Invert act on their own element only, and
 * Escape and Ctrl+Z are heard inside it, not from the page around it. A read-only element still plays, but offers no
 * Undo and no turning. Time is the page's clock (page.clock, paused).
 */

import { elementHostHtml, serveHostPage } from './support/embedding';
import { cubeSurface } from './support/canvas';
import { expect, test } from './support/fixtures';
import { button, openPaused, shownQuaternion, stepCaption, turnForm, turnInput } from './support/teaching';
import { composeTurn, eulerStage } from '../support/motion';
import { quatAbout } from '../support/rotation';

test('Play, Euler steps, Undo, Ctrl+Z, Turn and Invert each act on their own element; Escape and Ctrl+Z are heard inside it', async ({ page }) => {
  await serveHostPage(
    page,
    'tools-host.html',
    elementHostHtml(`
      <arcball-viewer id="a" panel euler="30,20,10"></arcball-viewer>
      <arcball-viewer id="b" panel euler="0,0,90"></arcball-viewer>
      <arcball-viewer id="ro" panel readonly euler="30,20,10"></arcball-viewer>`),
  );
  await openPaused(page, './tools-host.html');
  const a = page.locator('arcball-viewer#a');
  const b = page.locator('arcball-viewer#b');
  const viewA = a.locator('[data-quaternion]');
  const viewB = b.locator('[data-quaternion]');
  const startA = (await viewA.getAttribute('data-quaternion'))!;
  const startB = (await viewB.getAttribute('data-quaternion'))!;
  const R = eulerStage('xyz', [30, 20, 10], 3);

  await test.step('Play in a, stopped by Escape inside a', async () => {
    await button(a, 'Play').click();
    await page.clock.runFor(500);
    await expect(viewA).toHaveAttribute('data-animating', 'true');
    await expect(viewB).not.toHaveAttribute('data-animating');
    await page.keyboard.press('Escape'); // focus is on a's Play button
    await page.clock.runFor(40);
    await expect(viewA).not.toHaveAttribute('data-animating');
    await expect(viewA).not.toHaveAttribute('data-shown-quaternion');
  });

  await test.step('Euler steps in a: stage 1 is Rx(30°); b draws its own rotation', async () => {
    await button(a, 'Euler steps').click();
    await button(a, 'Next step').click();
    await page.clock.runFor(1_100);
    expect((await shownQuaternion(viewA))!).toBeSameRotation(quatAbout([1, 0, 0], 30), 1e-15);
    await expect(stepCaption(a)).toHaveText('Step 1 of 3: φ = 30° about x (fixed axis).');
    await expect(viewB).not.toHaveAttribute('data-shown-quaternion');
    await button(a, 'Close steps').click();
  });

  await test.step('Turn and Invert in a; Undo in a only; Ctrl+Z inside a, not from the page', async () => {
    await expect(button(a, 'Undo')).toBeDisabled();
    await button(a, 'Plus 90° about x').click();
    const turned = composeTurn(R, quatAbout([1, 0, 0], 90), 'world');
    const readA = async () => (await viewA.getAttribute('data-quaternion'))!.split(',').map(Number);
    expect(await readA()).toBeSameRotation(turned, 1e-15);
    await button(a, 'Invert').click();
    expect(await readA()).toBeSameRotation([turned[0], -turned[1], -turned[2], -turned[3]], 1e-15);
    await expect(button(a, 'Undo')).toBeEnabled();
    await expect(button(b, 'Undo'), 'b has nothing to undo').toBeDisabled();

    await page.locator('body').click({ position: { x: 2, y: 2 } });
    await page.keyboard.press('Control+z');
    expect(await readA(), 'Ctrl+Z on the page outside does not reach the element').toBeSameRotation([turned[0], -turned[1], -turned[2], -turned[3]], 1e-15);
    await cubeSurface(a).focus();
    await page.keyboard.press('Control+z');
    expect(await readA(), 'Ctrl+Z inside a undoes the Invert').toBeSameRotation(turned, 1e-15);
    await button(a, 'Undo').click();
    await expect(viewA).toHaveAttribute('data-quaternion', startA);
    await expect(viewB).toHaveAttribute('data-quaternion', startB);
  });

  await test.step('read-only: Play works; no Undo or Redo; Turn by is disabled', async () => {
    const ro = page.locator('arcball-viewer#ro');
    await expect(button(ro, 'Undo')).toHaveCount(0);
    await expect(button(ro, 'Redo')).toHaveCount(0);
    await expect(button(turnForm(ro), 'Turn')).toBeDisabled();
    await expect(button(turnForm(ro), 'Invert')).toBeDisabled();
    await expect(turnInput(ro, 'turn.angle')).toBeDisabled();
    await expect(button(ro, 'Plus 90° about x')).toBeDisabled();
    await button(ro, 'Play').click();
    await page.clock.runFor(500);
    await expect(ro.locator('[data-quaternion]')).toHaveAttribute('data-animating', 'true');
    await page.clock.runFor(1_200);
    await expect(ro.locator('[data-quaternion]')).not.toHaveAttribute('data-animating');
  });
});
