/**
 * The gimbal-lock notice tells the truth about what the Euler form shows, also just inside the lock threshold
 * (|cos θ| ≤ 1e-9; θ = 89.99999999° has |cos θ| = sin(1e-8°) ≈ 1.7e-10), and a screen reader hears it when it appears.
 *
 * By hand (see gimbal-lock.spec.ts): at θ = +90° only φ − ψ is determined, at θ = −90° only φ + ψ; so
 * (30, ±89.99999999, 10) has φ − ψ = 20° and φ + ψ = 40°, to within 1e-8°.
 */

import type { Page } from '@playwright/test';
import { applyForm, field, form, openApp } from './support/app';
import { announcements, clearAnnouncements, recordAnnouncements } from './support/announcements';
import { expect, test } from './support/fixtures';

function gimbalNotice(page: Page) {
  return form(page, 'euler').getByText(/^Gimbal lock/);
}

/** A number in the notice after `before` ("shown with φ = " → the number), in degrees. */
function numberAfter(text: string, before: string): number {
  const at = text.indexOf(before);
  expect(at, `the notice says "${before}…": ${text}`).toBeGreaterThanOrEqual(0);
  const match = /^[-−]?\d+(\.\d+)?/.exec(text.slice(at + before.length));
  expect(match, `a number after "${before}" in: ${text}`).not.toBeNull();
  return Number(match![0].replace('−', '-'));
}

test.describe('the notice says what the form shows', () => {
  for (const { theta, combination, value } of [
    { theta: '89.99999999', combination: 'φ − ψ', value: 20 },
    { theta: '-89.99999999', combination: 'φ + ψ', value: 40 },
    { theta: '90', combination: 'φ − ψ', value: 20 },
  ]) {
    test(`Euler (30, ${theta}, 10): ${combination} = ${value}°, and the φ it names is the φ shown`, async ({ page }) => {
      await openApp(page);
      await applyForm(page, 'euler', ['30', theta, '10']);
      const notice = gimbalNotice(page);
      await expect(notice).toBeVisible();
      const text = (await notice.textContent())!;
      const phi = Number(await field(page, 'euler.phi').inputValue());
      const psi = Number(await field(page, 'euler.psi').inputValue());
      expect(numberAfter(text, 'shown with φ = '), `the notice: ${text}`).toBe(phi);
      expect(numberAfter(text, `${combination} = `)).toBeCloseTo(value, 6);
      // The fields themselves keep the combination.
      expect(combination === 'φ − ψ' ? phi - psi : phi + psi).toBeCloseTo(value, 5);
      expect(text).not.toContain(combination === 'φ − ψ' ? 'φ + ψ' : 'φ − ψ');
    });
  }
});

test('the notice is said in the polite live region when it appears, once, and not again while it stays', async ({ page }) => {
  await recordAnnouncements(page);
  await page.clock.install();
  await openApp(page);
  await page.clock.runFor(1_000);
  await clearAnnouncements(page);

  await applyForm(page, 'euler', ['30', '89.99999999', '10']);
  await page.clock.runFor(2_000);
  const text = (await gimbalNotice(page).textContent())!;
  const said = await announcements(page);
  expect(said.filter((s) => s.startsWith('Gimbal lock')), `said: ${JSON.stringify(said)}`).toEqual([text]);

  // Still in the lock (another φ − ψ): the notice stays, and is not said again.
  await clearAnnouncements(page);
  await applyForm(page, 'euler', ['40', '90', '10']);
  await page.clock.runFor(2_000);
  await expect(gimbalNotice(page)).toContainText('φ − ψ = 30°');
  expect((await announcements(page)).filter((s) => s.includes('Gimbal'))).toEqual([]);

  // Out of the lock: nothing about it; back in: said again, once.
  await clearAnnouncements(page);
  await applyForm(page, 'euler', ['30', '45', '10']);
  await page.clock.runFor(2_000);
  await expect(gimbalNotice(page)).toBeHidden();
  expect((await announcements(page)).filter((s) => s.includes('Gimbal'))).toEqual([]);
  await applyForm(page, 'euler', ['0', '-90', '0']);
  await page.clock.runFor(2_000);
  await expect(gimbalNotice(page)).toBeVisible();
  expect((await announcements(page)).filter((s) => s.startsWith('Gimbal lock'))).toEqual([await gimbalNotice(page).textContent()]);
});
