/**
 * Composing rotations (issue 10 §2): "Turn by" turns the rotation q by Δ about the fixed world axes (q ← Δ ⊗ q) or
 * about the cube's own turned axes (q ← q ⊗ Δ); ±90° buttons make "x then y" against "y then x" a two-click
 * experiment; "Invert" gives q*. Bad input gives the form's alert, marks the bad field, and changes nothing.
 * Expected values are hand arithmetic: with c = s = √½, Rx(90°) = (c, s, 0, 0), Ry(90°) = (c, 0, s, 0),
 * Rz(90°) = (c, 0, 0, s), and products of two of them have components ±½.
 */

import type { Page } from '@playwright/test';
import { cubeView, expect, readQuaternion, test } from './support/fixtures';
import { radio } from './support/conventions';
import { button, openPaused, storeSnapshot, turnForm, turnInput } from './support/teaching';
import { composeTurn, conjugate } from '../support/motion';
import { quatAbout, type Quat4 } from '../support/rotation';

const RZ90 = quatAbout([0, 0, 1], 90);

async function turn(page: Page, axis: 'x' | 'y' | 'z' | 'typed', angle: string, frame: 'world' | 'body' = 'world'): Promise<void> {
  await turnInput(page, 'turn.axis').selectOption(axis);
  await turnForm(page).locator(`input[name="turn.frame"][value="${frame}"]`).check();
  await turnInput(page, 'turn.angle').fill(angle);
  await button(turnForm(page), 'Turn').click();
}

const quick = (page: Page, sign: 'Plus' | 'Minus', axis: 'x' | 'y' | 'z') =>
  page.getByRole('button', { name: `${sign} 90° about ${axis}`, exact: true }).click();

async function expectQ(page: Page, expected: Quat4, why: string): Promise<void> {
  await expect.poll(() => readQuaternion(cubeView(page)), { message: why }).toBeSameRotation(expected, 1e-15);
}

test('world gives q ← Δ ⊗ q, body q ← q ⊗ Δ; +90° x then +90° y is not +90° y then +90° x; a typed axis; the angle in the panel’s units', async ({ page }) => {
  await openPaused(page, './#euler=0,0,90');
  const q0 = await readQuaternion(cubeView(page));
  expect(q0).toBeSameRotation(RZ90, 1e-15);
  await expect(turnForm(page)).toContainText('rotations do not commute');
  await expect(turnForm(page).locator('input[name="turn.frame"][value="world"]'), 'world by default').toBeChecked();

  await test.step('90° about x, world: Rx(90°) ⊗ Rz(90°) = (½, ½, −½, ½)', async () => {
    await turn(page, 'x', '90', 'world');
    await expectQ(page, [0.5, 0.5, -0.5, 0.5], 'world');
    await expectQ(page, composeTurn(RZ90, quatAbout([1, 0, 0], 90), 'world'), 'Δ ⊗ q');
  });
  await button(page, 'Undo').click();
  await test.step('90° about x, body: Rz(90°) ⊗ Rx(90°) = (½, ½, ½, ½)', async () => {
    await turn(page, 'x', '90', 'body');
    await expectQ(page, [0.5, 0.5, 0.5, 0.5], 'body');
    await expectQ(page, composeTurn(RZ90, quatAbout([1, 0, 0], 90), 'body'), 'q ⊗ Δ');
  });

  await test.step('the order of two turns matters', async () => {
    await turnForm(page).locator('input[name="turn.frame"][value="world"]').check();
    await button(page, 'Reset').click();
    await quick(page, 'Plus', 'x');
    await quick(page, 'Plus', 'y');
    await expectQ(page, [0.5, 0.5, 0.5, -0.5], '+90° x, then +90° y: Ry ⊗ Rx');
    await button(page, 'Reset').click();
    await quick(page, 'Plus', 'y');
    await quick(page, 'Plus', 'x');
    await expectQ(page, [0.5, 0.5, 0.5, 0.5], '+90° y, then +90° x: Rx ⊗ Ry');
    await button(page, 'Reset').click();
    await quick(page, 'Minus', 'z');
    await expectQ(page, quatAbout([0, 0, 1], -90), '−90° about z');
  });

  await test.step('a typed axis (1, 1, 0), 60°: the axis is normalized', async () => {
    await button(page, 'Reset').click();
    await turnInput(page, 'turn.axis').selectOption('x');
    await expect(turnInput(page, 'turn.x'), 'typed axis only when chosen').toBeDisabled();
    await turnInput(page, 'turn.axis').selectOption('typed');
    for (const [name, value] of [['turn.x', '1'], ['turn.y', '1'], ['turn.z', '0']] as const) {
      await expect(turnInput(page, name)).toBeEnabled();
      await turnInput(page, name).fill(value);
    }
    await turn(page, 'typed', '60');
    await expectQ(page, quatAbout([Math.SQRT1_2, Math.SQRT1_2, 0], 60), '60° about (1, 1, 0)/√2');
  });

  await test.step('with units rad, the angle is read in radians', async () => {
    await button(page, 'Reset').click();
    await radio(page, 'units', 'rad').check();
    await expect(turnForm(page).getByLabel('Turn angle (rad)')).toBeVisible();
    await turn(page, 'z', '0.5');
    await expectQ(page, [Math.cos(0.25), 0, 0, Math.sin(0.25)], '0.5 rad about z');
  });
});

test('bad input gives the form’s alert and aria-invalid on the bad field, and nothing changes; Invert gives q*', async ({ page }) => {
  await openPaused(page, './#euler=30,20,10');
  const alert = turnForm(page).getByRole('alert');
  const before = await storeSnapshot(page);
  const fields = ['turn.x', 'turn.y', 'turn.z', 'turn.angle'] as const;
  const cases = [
    { what: 'a word for the angle', axis: 'x', typed: ['0', '0', '1'], angle: 'abc', bad: ['turn.angle'] },
    { what: 'an empty angle', axis: 'y', typed: ['0', '0', '1'], angle: '', bad: ['turn.angle'] },
    { what: 'a word in the typed axis', axis: 'typed', typed: ['0', 'one', '1'], angle: '30', bad: ['turn.y'] },
    { what: 'the zero axis', axis: 'typed', typed: ['0', '0', '0'], angle: '30', bad: ['turn.x', 'turn.y', 'turn.z'] },
  ] as const;
  for (const c of cases) {
    await test.step(c.what, async () => {
      await turnInput(page, 'turn.axis').selectOption(c.axis);
      if (c.axis === 'typed') for (const [i, name] of ['turn.x', 'turn.y', 'turn.z'].entries()) await turnInput(page, name).fill(c.typed[i]!);
      await turnInput(page, 'turn.angle').fill(c.angle);
      await button(turnForm(page), 'Turn').click();
      await expect(alert).toBeVisible();
      await expect(alert).not.toHaveText('');
      const alertId = await alert.getAttribute('id');
      for (const name of fields) {
        const input = turnInput(page, name);
        if ((c.bad as readonly string[]).includes(name)) {
          await expect(input, `${name} is marked`).toHaveAttribute('aria-invalid', 'true');
          await expect(input, `${name} is described by the alert`).toHaveAttribute('aria-describedby', alertId!);
        } else {
          await expect(input, `${name} is not marked`).not.toHaveAttribute('aria-invalid');
        }
      }
      await page.clock.runFor(400); // past the URL update
      expect(await storeSnapshot(page), 'nothing changed').toEqual(before);
    });
  }
  await test.step('a good Turn clears the alert and the marks', async () => {
    await turnInput(page, 'turn.axis').selectOption('z');
    await turnInput(page, 'turn.angle').fill('5');
    await button(turnForm(page), 'Turn').click();
    await expect(alert).toBeHidden();
    for (const name of fields) await expect(turnInput(page, name)).not.toHaveAttribute('aria-invalid');
    await button(page, 'Undo').click();
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', before.quaternion!);
  });

  await test.step('Invert: q ← q* = (w, −x, −y, −z), and again: q, bit for bit', async () => {
    const q = await readQuaternion(cubeView(page));
    await button(page, 'Invert').click();
    await expect.poll(() => readQuaternion(cubeView(page))).toEqual(conjugate(q));
    await button(page, 'Invert').click();
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', before.quaternion!);
  });
});
