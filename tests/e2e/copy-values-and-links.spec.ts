/**
 * Copying out: "Copy link" and each form's "Copy" (its values at full precision, comma-separated, in the shown
 * order), with a clipboard and without one. On plain-http course sites navigator.clipboard is undefined: then
 * nothing throws, and the text is shown selected in a field, ready to copy by hand. What a copy said goes when the
 * rotation changes.
 *
 * The expected values come from data-quaternion (the exact rotation) by hand: R(q) is the textbook formula, and each
 * copied number must round to what its field shows.
 */

import type { Page } from '@playwright/test';
import { applyForm, FIELDS, FORM_IDS, field, form, type FormId } from './support/app';
import { cubeView, expect, readQuaternion, test } from './support/fixtures';
import { eulerMatrix, shown, type Mat9 } from '../support/rotation';

declare global {
  interface Window {
    __copied?: string[];
  }
}

/** R(q) for a unit quaternion [w, x, y, z], row-major: R·v = q ⊗ (0, v) ⊗ q*. */
function quatMatrix([w, x, y, z]: readonly number[]): Mat9 {
  return [
    1 - 2 * (y! * y! + z! * z!), 2 * (x! * y! - w! * z!), 2 * (x! * z! + w! * y!),
    2 * (x! * y! + w! * z!), 1 - 2 * (x! * x! + z! * z!), 2 * (y! * z! - w! * x!),
    2 * (x! * z! - w! * y!), 2 * (y! * z! + w! * x!), 1 - 2 * (x! * x! + y! * y!),
  ];
}

const largestDifference = (a: readonly number[], b: readonly number[]) => Math.max(...a.map((v, i) => Math.abs(v - b[i]!)));

/** A page with no navigator.clipboard at all, as on a plain-http site. */
async function withoutClipboard(page: Page): Promise<void> {
  await page.addInitScript(() => {
    Object.defineProperty(Navigator.prototype, 'clipboard', { get: () => undefined, configurable: true });
  });
}

/** A clipboard that records what is written (so parallel tests never share the system clipboard). */
async function withRecordingClipboard(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const copied: string[] = [];
    window.__copied = copied;
    Object.defineProperty(Navigator.prototype, 'clipboard', {
      get: () => ({ writeText: async (text: string) => void copied.push(text) }),
      configurable: true,
    });
  });
}

function copyButton(page: Page, id: FormId) {
  return form(page, id).getByRole('button', { name: /^Copy the .* at full precision$/ });
}

/** The copied numbers are the rotation at full precision, each rounding to what its field shows. */
async function expectFullPrecision(page: Page, id: FormId, text: string): Promise<void> {
  expect(text, `${id}: comma-separated`).toMatch(/^[^,\s]+(, [^,\s]+)+$/);
  const values = text.split(', ').map(Number);
  expect(values).toHaveLength(FIELDS[id].length);
  const fields = await Promise.all(FIELDS[id].map((name) => field(page, name).inputValue()));
  expect(values.map(shown), `${id}: each copied number rounds to its field`).toEqual(fields);
  expect(values.some((v) => String(v).replace(/^-?\d*\.?/, '').length > 6), `${id}: more digits than shown`).toBe(true);
  const q = await readQuaternion(cubeView(page));
  const R = quatMatrix(q);
  if (id === 'quat') expect(values).toEqual(q); // w, x, y, z, bit for bit
  if (id === 'matrix') expect(largestDifference(values, R)).toBeLessThan(1e-15);
  if (id === 'euler') expect(largestDifference(eulerMatrix(values[0]!, values[1]!, values[2]!), R)).toBeLessThan(1e-14);
  if (id === 'axisAngle' || id === 'rotvec') {
    const [x, y, z] = values as [number, number, number];
    const angleRad = id === 'rotvec' ? Math.hypot(x, y, z) : (values[3]! * Math.PI) / 180;
    const n = Math.hypot(x, y, z);
    // cos(angle/2) = w, and the axis is along (x, y, z) of q.
    expect(Math.abs(Math.cos(angleRad / 2) - q[0])).toBeLessThan(1e-14);
    expect(largestDifference([x / n, y / n, z / n], q.slice(1).map((v) => v / Math.sin(angleRad / 2)))).toBeLessThan(1e-13);
  }
}

test.describe('without a clipboard (navigator.clipboard undefined)', () => {
  test('Copy link never throws, shows the link selected in a field, and what it said clears on the next change', async ({ page }) => {
    await withoutClipboard(page);
    await page.goto('./#euler=12.345,-67.89,101.1');
    expect(await page.evaluate(() => navigator.clipboard)).toBeUndefined();
    await expect(cubeView(page)).not.toHaveAttribute('data-quaternion', '1,0,0,0');
    await page.getByRole('button', { name: 'Copy link' }).click();

    const status = page.locator('#copy-status');
    await expect(status).toContainText('Could not copy');
    const linkField = page.getByRole('textbox', { name: 'Link to this rotation' });
    await expect(linkField).toBeVisible();
    await expect(linkField).toBeFocused();
    const link = await linkField.inputValue();
    expect(link.endsWith(`#q=${await cubeView(page).getAttribute('data-quaternion')}`)).toBe(true);
    await expect.poll(() => page.evaluate(() => location.href)).toBe(link);
    // Selected whole: Ctrl+C copies it.
    expect(await linkField.evaluate((el: HTMLInputElement) => [el.selectionStart, el.selectionEnd])).toEqual([0, link.length]);

    await applyForm(page, 'euler', ['1', '2', '3']);
    await expect(status).toHaveText('');
    await expect(linkField).toBeHidden();
  });

  test("each form's Copy shows its exact values selected in a field", async ({ page }) => {
    await withoutClipboard(page);
    await page.goto('./#euler=12.345,-67.89,101.1');
    await expect(cubeView(page)).not.toHaveAttribute('data-quaternion', '1,0,0,0');
    for (const id of FORM_IDS) {
      await copyButton(page, id).click();
      await expect(form(page, id).getByRole('status')).toContainText('Could not copy');
      const exact = form(page, id).getByRole('textbox', { name: /exact values$/ });
      await expect(exact).toBeVisible();
      await expect(exact).toBeFocused();
      const text = await exact.inputValue();
      expect(await exact.evaluate((el: HTMLInputElement) => [el.selectionStart, el.selectionEnd])).toEqual([0, text.length]);
      await expectFullPrecision(page, id, text);
    }
    await applyForm(page, 'euler', ['1', '2', '3']);
    for (const id of FORM_IDS) {
      await expect(form(page, id).getByRole('status')).toBeHidden();
      await expect(form(page, id).getByRole('textbox', { name: /exact values$/ })).toBeHidden();
    }
  });
});

test("with a clipboard, each form's Copy writes its exact values, comma-separated in the shown order", async ({ page }) => {
  await withRecordingClipboard(page);
  await page.goto('./#euler=12.345,-67.89,101.1');
  await expect(cubeView(page)).not.toHaveAttribute('data-quaternion', '1,0,0,0');
  for (const id of FORM_IDS) {
    await copyButton(page, id).click();
    await expect(form(page, id).getByRole('status')).toContainText('Copied at full precision');
    const copied = await page.evaluate(() => window.__copied!.at(-1)!);
    await expect(form(page, id).getByRole('status')).toContainText(copied);
    await expectFullPrecision(page, id, copied);
  }
  expect(await page.evaluate(() => window.__copied!.length)).toBe(FORM_IDS.length);

  // Scalar last: the shown order is x, y, z, w, and so is the copy.
  await form(page, 'quat').getByRole('radio', { name: /^x, y, z, w/ }).check();
  await expect(form(page, 'quat').getByRole('textbox').first()).toHaveAttribute('name', 'quat.x');
  await copyButton(page, 'quat').click();
  const [w, x, y, z] = await readQuaternion(cubeView(page));
  await expect.poll(() => page.evaluate(() => window.__copied!.at(-1))).toBe([x, y, z, w].join(', '));
});
