/**
 * Sharing a rotation by link: the URL fragment always holds the rotation as #q=w,x,y,z (exact), a link in any of
 * the five forms opens at its rotation, a copied link restores the rotation bit for bit, and a malformed or hostile
 * link starts at the identity with a notice, without running or injecting anything.
 */

import type { Page } from '@playwright/test';
import { cubeView, expect, readQuaternion, test } from './support/fixtures';
import { COS45, dragAcross, rotationDistance } from './support/embedding';
import { cubeCanvas } from './support/app';

const IDENTITY_NOTICE_END = 'Starting from no rotation (the identity) instead.';

function form(page: Page, name: string) {
  return page.getByRole('form', { name, exact: true });
}

async function applyEuler(page: Page, phi: string, theta: string, psi: string): Promise<void> {
  const euler = form(page, 'Euler angles');
  await euler.locator('input[name="euler.phi"]').fill(phi);
  await euler.locator('input[name="euler.theta"]').fill(theta);
  await euler.locator('input[name="euler.psi"]').fill(psi);
  await euler.getByRole('button', { name: 'Apply' }).click();
}

async function dataQuaternion(page: Page): Promise<string> {
  const text = await cubeView(page).getAttribute('data-quaternion');
  if (text === null) throw new Error('The cube view has no data-quaternion attribute.');
  return text;
}

/** The URL holds exactly the rotation the view holds. */
async function expectUrlMatchesView(page: Page): Promise<void> {
  await expect
    .poll(async () => {
      const url = page.url();
      return url.slice(url.indexOf('#'));
    })
    .toBe(`#q=${await dataQuaternion(page)}`);
}

/** The link notice (role alert, outside every form). */
function linkNotice(page: Page) {
  return page.getByRole('alert').filter({ hasText: IDENTITY_NOTICE_END });
}

test.describe('the URL fragment follows the rotation', () => {
  test('after each change the URL ends with #q= and exactly data-quaternion, without adding history entries', async ({ page }) => {
    await page.goto('./');
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
    const historyLength = await page.evaluate(() => history.length);

    await applyEuler(page, '12.345', '-67.89', '101.1');
    await expect(cubeView(page)).not.toHaveAttribute('data-quaternion', '1,0,0,0');
    await expectUrlMatchesView(page);
    // Shortest round-trip numbers: each one reads back as itself and is what String() gives.
    const text = await dataQuaternion(page);
    for (const part of text.split(',')) expect(String(Number(part))).toBe(part);

    const quat = form(page, 'Quaternion');
    await quat.locator('input[name="quat.w"]').fill('1');
    await quat.locator('input[name="quat.x"]').fill('2');
    await quat.locator('input[name="quat.y"]').fill('3');
    await quat.locator('input[name="quat.z"]').fill('4');
    await quat.getByRole('button', { name: 'Apply' }).click();
    await expect(cubeView(page)).not.toHaveAttribute('data-quaternion', text);
    await expectUrlMatchesView(page);

    const beforeDrag = await dataQuaternion(page);
    await dragAcross(page, cubeCanvas(page), 80, 40);
    await expect(cubeView(page)).not.toHaveAttribute('data-quaternion', beforeDrag);
    await expectUrlMatchesView(page);

    const beforeKeys = await dataQuaternion(page);
    await cubeCanvas(page).focus();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Shift+ArrowUp');
    await expect(cubeView(page)).not.toHaveAttribute('data-quaternion', beforeKeys);
    await expectUrlMatchesView(page);

    await page.getByRole('button', { name: 'Reset' }).click();
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
    await expect(page).toHaveURL(/#q=1,0,0,0$/);

    // replaceState, never pushState: the back button still leaves the app.
    expect(await page.evaluate(() => history.length)).toBe(historyLength);
  });
});

test.describe('opening a link sets the starting rotation', () => {
  const cases: { fragment: string; expected: readonly number[]; exact?: string }[] = [
    { fragment: '#q=2,0,0,0', expected: [1, 0, 0, 0], exact: '1,0,0,0' },
    { fragment: '#q=0,0,0,-3', expected: [0, 0, 0, 1], exact: '0,0,0,1' },
    { fragment: '#euler=0,0,90', expected: [COS45, 0, 0, COS45] },
    { fragment: '#axisAngle=1,1,1,120', expected: [0.5, 0.5, 0.5, 0.5] },
    { fragment: '#rotvec=0,1.5707963267948966,0', expected: [COS45, 0, COS45, 0] },
    { fragment: '#rotvec=0,0,0', expected: [1, 0, 0, 0], exact: '1,0,0,0' },
    { fragment: '#matrix=-1,0,0,0,-1,0,0,0,1', expected: [0, 0, 0, 1] },
  ];
  for (const { fragment, expected, exact } of cases) {
    test(`${fragment}`, async ({ page }) => {
      await page.goto(`./${fragment}`);
      await expect(form(page, 'Quaternion')).toBeVisible();
      if (exact) await expect(cubeView(page)).toHaveAttribute('data-quaternion', exact);
      await expect.poll(async () => rotationDistance(await readQuaternion(cubeView(page)), expected)).toBeLessThan(1e-12);
      // Shown with w ≥ 0 whatever sign the link used.
      expect((await readQuaternion(cubeView(page)))[0]).toBeGreaterThanOrEqual(0);
      // The fragment is rewritten to the #q= form of the same rotation; no notice.
      await expectUrlMatchesView(page);
      await expect(linkNotice(page)).toHaveCount(0);
    });
  }

  test('#euler=0,0,90 shows (cos 45°, 0, 0, sin 45°) in the quaternion form', async ({ page }) => {
    await page.goto('./#euler=0,0,90');
    const quat = form(page, 'Quaternion');
    await expect(quat.locator('input[name="quat.w"]')).toHaveValue('0.707107');
    await expect(quat.locator('input[name="quat.x"]')).toHaveValue('0');
    await expect(quat.locator('input[name="quat.y"]')).toHaveValue('0');
    await expect(quat.locator('input[name="quat.z"]')).toHaveValue('0.707107');
    const euler = form(page, 'Euler angles');
    await expect(euler.locator('input[name="euler.phi"]')).toHaveValue('0');
    await expect(euler.locator('input[name="euler.theta"]')).toHaveValue('0');
    await expect(euler.locator('input[name="euler.psi"]')).toHaveValue('90');
  });

  test('#axisAngle=1,1,1,120 shows q = (0.5, 0.5, 0.5, 0.5) and the matrix that cycles the axes', async ({ page }) => {
    await page.goto('./#axisAngle=1,1,1,120');
    const quat = form(page, 'Quaternion');
    for (const c of ['w', 'x', 'y', 'z']) await expect(quat.locator(`input[name="quat.${c}"]`)).toHaveValue('0.5');
    const matrix = form(page, 'Rotation matrix');
    const expected = ['0', '0', '1', '1', '0', '0', '0', '1', '0'];
    const names = ['11', '12', '13', '21', '22', '23', '31', '32', '33'];
    for (const [i, ij] of names.entries()) await expect(matrix.locator(`input[name="matrix.r${ij}"]`)).toHaveValue(expected[i]!);
  });

  test('changing the hash later applies it (hashchange), and clears an earlier notice', async ({ page }) => {
    await page.goto('./#foo=1');
    await expect(linkNotice(page)).toBeVisible();
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');

    await page.evaluate(() => (location.hash = '#euler=0,0,90'));
    await expect.poll(async () => rotationDistance(await readQuaternion(cubeView(page)), [COS45, 0, 0, COS45])).toBeLessThan(1e-12);
    await expect(form(page, 'Quaternion').locator('input[name="quat.z"]')).toHaveValue('0.707107');
    await expect(linkNotice(page)).toHaveCount(0);
    await expectUrlMatchesView(page);

    await page.evaluate(() => (location.hash = '#axisAngle=1,1,1,120'));
    await expect.poll(async () => rotationDistance(await readQuaternion(cubeView(page)), [0.5, 0.5, 0.5, 0.5])).toBeLessThan(1e-12);
    await expectUrlMatchesView(page);
  });

  test('a bad hash set later never leaves a notice claiming the identity while another rotation shows', async ({ page }) => {
    await page.goto('./#euler=0,0,90');
    await expect.poll(async () => rotationDistance(await readQuaternion(cubeView(page)), [COS45, 0, 0, COS45])).toBeLessThan(1e-12);
    await page.evaluate(() => (location.hash = '#foo=1'));
    await expect(page.getByRole('alert')).toBeVisible();
    // Either the app went back to the identity, as the notice says, or the notice does not say so.
    await expect
      .poll(async () => {
        const q = await cubeView(page).getAttribute('data-quaternion');
        const claimsIdentity = (await linkNotice(page).count()) > 0;
        return claimsIdentity && q !== '1,0,0,0' ? `the notice says "identity" but the cube is at ${q}` : 'consistent';
      })
      .toBe('consistent');
    await expectUrlMatchesView(page);
  });
});

test.describe('a copied link restores the rotation bit for bit', () => {
  // One after another in one worker, so no two tests use a clipboard at once.
  test.describe.configure({ mode: 'default' });
  test.beforeEach(async ({ context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  });

  async function copyAndReopen(page: Page): Promise<void> {
    const original = await dataQuaternion(page);
    await page.getByRole('button', { name: 'Copy link' }).click();
    await expect(page.getByRole('status').filter({ hasText: 'Link copied' })).toHaveText(/^Link copied/);
    const copied = await page.evaluate(() => navigator.clipboard.readText());
    // The address bar follows within an update interval (location.href, not page.url(): Playwright may learn of a
    // replaceState a moment late).
    await expect.poll(() => page.evaluate(() => location.href)).toBe(copied);
    expect(copied.endsWith(`#q=${original}`)).toBe(true);

    const other = await page.context().newPage();
    const otherErrors: string[] = [];
    other.on('pageerror', (e) => otherErrors.push(`page error: ${e.message}`));
    other.on('console', (m) => {
      if (m.type() === 'error') otherErrors.push(`console error: ${m.text()}`);
    });
    await other.goto(copied);
    await expect(cubeView(other)).toHaveAttribute('data-quaternion', original);
    await expect(other.getByRole('alert').filter({ hasText: IDENTITY_NOTICE_END })).toHaveCount(0);
    expect(other.url()).toBe(copied);
    await other.close();
    expect(otherErrors, 'the reopened page logged errors').toEqual([]);
  }

  test('when the clipboard refuses, the status says so and the link is shown selected, to copy by hand', async ({ page }) => {
    await page.addInitScript(() => {
      Object.defineProperty(navigator, 'clipboard', {
        value: { writeText: () => Promise.reject(new DOMException('Write permission denied.', 'NotAllowedError')) },
      });
    });
    await page.goto('./#euler=1,2,3');
    await expect(cubeView(page)).not.toHaveAttribute('data-quaternion', '1,0,0,0');
    const fallback = page.getByRole('textbox', { name: 'Link to this rotation' });
    await expect(fallback).toBeHidden();
    await page.getByRole('button', { name: 'Copy link' }).click();
    const status = page.getByRole('status').filter({ hasText: 'Could not copy' });
    await expect(status).toContainText('Write permission denied.');
    await expect(status).toContainText('The link is selected in the field');
    // The link itself, exactly the address of this rotation, focused and selected whole.
    await expect(fallback).toBeVisible();
    await expect(fallback).toBeFocused();
    await expect(fallback).toHaveValue(await page.evaluate(() => location.href));
    const [start, end, length] = await fallback.evaluate((el: HTMLInputElement) => [el.selectionStart, el.selectionEnd, el.value.length]);
    expect([start, end]).toEqual([0, length]);
    expect(await fallback.inputValue()).toMatch(/#q=[-0-9.e,]+$/);
  });

  test('after an awkward Euler rotation (12.345, -67.89, 101.1)', async ({ page }) => {
    await page.goto('./');
    await applyEuler(page, '12.345', '-67.89', '101.1');
    await expect(cubeView(page)).not.toHaveAttribute('data-quaternion', '1,0,0,0');
    await copyAndReopen(page);
  });

  test('after a drag', async ({ page }) => {
    await page.goto('./');
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
    await dragAcross(page, cubeCanvas(page), 97, -43);
    await expect(cubeView(page)).not.toHaveAttribute('data-quaternion', '1,0,0,0');
    await copyAndReopen(page);
  });

  test('a unit quaternion whose naive normalization would change its bits is kept exactly', async ({ page }) => {
    // A unit quaternion (to rounding) for which sqrt(w²+x²+y²+z²) is not exactly 1, so dividing by the norm would
    // change some of its bits: the app must keep it as it is.
    let chosen: number[] | undefined;
    for (let k = 1; k < 500 && !chosen; k++) {
      const angle = k * 0.1234567;
      const axis = [Math.sin(k), Math.cos(3 * k), 0.5 + (k % 7)];
      const n = Math.hypot(axis[0]!, axis[1]!, axis[2]!);
      const s = Math.sin(angle / 2);
      const q = [Math.abs(Math.cos(angle / 2)), (axis[0]! / n) * s, (axis[1]! / n) * s, (axis[2]! / n) * s];
      const norm = Math.sqrt(q.reduce((sum, v) => sum + v * v, 0));
      if (q[0]! > 0 && norm !== 1 && Math.abs(norm - 1) <= 2 * Number.EPSILON && q.some((v) => v / norm !== v)) chosen = q;
    }
    if (!chosen) throw new Error('No suitable quaternion found.');
    const text = chosen.map(String).join(',');
    await page.goto(`./#q=${text}`);
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', text);
    await expect(page).toHaveURL(new RegExp(`#q=${text.replace(/[.+-]/g, '\\$&')}$`));
    await expect(linkNotice(page)).toHaveCount(0);
  });
});

test.describe('malformed and hostile links start at the identity with a notice', () => {
  const hostile: { name: string; fragment: string; noticeShows?: string }[] = [
    { name: 'wrong count', fragment: '#q=1,0,0' },
    { name: 'not numbers', fragment: '#euler=a,b,c' },
    { name: 'zero quaternion', fragment: '#q=0,0,0,0' },
    { name: 'not a rotation matrix', fragment: '#matrix=1,2,3,4,5,6,7,8,9' },
    { name: 'unknown key', fragment: '#foo=1' },
    { name: 'no key', fragment: '#1,0,0,0' },
    { name: 'Infinity', fragment: '#q=Infinity,0,0,0' },
    { name: 'markup, raw', fragment: '#q=<img src=x onerror="window.__pwned=1">' },
    { name: 'markup, URL-encoded', fragment: `#q=${encodeURIComponent('<img src=x onerror="window.__pwned=1">')}` },
    {
      name: 'markup in a number, shown as text',
      fragment: '#q=<img src=x onerror=window.__pwned=1>,0,0,0',
      noticeShows: '<img src=x',
    },
    { name: 'script', fragment: '#euler=<script>window.__pwned=1</script>' },
    {
      name: 'script in a number, URL-encoded',
      fragment: `#euler=${encodeURIComponent('<script>window.__pwned=1</script>')},0,0`,
      noticeShows: '<script>',
    },
    { name: 'broken %-escape', fragment: '#q=%E0%A4%A' },
    { name: '100 kB of junk', fragment: `#${'x'.repeat(100_000)}` },
    { name: '100 kB of numbers', fragment: `#q=${'1,'.repeat(50_000)}` },
  ];

  for (const { name, fragment, noticeShows } of hostile) {
    test(name, async ({ page }) => {
      await page.goto(`./${fragment}`);
      await expect(form(page, 'Quaternion')).toBeVisible();
      await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
      await expect(form(page, 'Quaternion').locator('input[name="quat.w"]')).toHaveValue('1');

      const notice = linkNotice(page);
      await expect(notice).toBeVisible();
      await expect(notice).toHaveText(/Starting from no rotation \(the identity\) instead\.$/);
      expect(await notice.evaluate((el) => el.closest('form') === null)).toBe(true);
      // A notice the user can read: not the whole 100 kB back.
      expect((await notice.textContent())!.length).toBeLessThan(500);
      if (noticeShows) await expect(notice).toContainText(noticeShows);

      // Nothing injected, nothing run.
      expect(await page.evaluate(() => (window as unknown as { __pwned?: unknown }).__pwned)).toBeUndefined();
      await expect(page.locator('img')).toHaveCount(0);
      // The page's own scripts all come from files; none was made from the link.
      await expect(page.locator('script:not([src])')).toHaveCount(0);
      await expect(page.locator('script', { hasText: '__pwned' })).toHaveCount(0);
      await expect(notice.locator('*')).toHaveCount(0);

      // The fragment now says what is shown.
      await expect(page).toHaveURL(/#q=1,0,0,0$/);
      // The app works on: a form still applies.
      await applyEuler(page, '0', '0', '90');
      await expect.poll(async () => rotationDistance(await readQuaternion(cubeView(page)), [COS45, 0, 0, COS45])).toBeLessThan(1e-12);
    });
  }
});
