/**
 * A teacher writes <arcball-viewer> into a course page: the rotation in any of the link's forms (quaternion, euler,
 * axis-angle, rotvec, matrix), a property set before the script loads, two rotation attributes at once, values
 * that cannot be read (also ones with emoji), and Reset, which goes back to the teacher's rotation.
 *
 * By hand: 90° about z is q = (cos 45°, 0, 0, sin 45°) = axis-angle (0, 0, 1, 90°) = rotation vector (0, 0, π/2) =
 * R = [0, −1, 0; 1, 0, 0; 0, 0, 1]; 180° about x is q = (0, 1, 0, 0).
 */

import type { Locator, Page } from '@playwright/test';
import { expect, test } from './support/fixtures';
import { COS45, openCoursePage, viewer } from './support/embedding';
import { hamilton, quatAbout } from '../support/rotation';

const openHost = openCoursePage;

function notice(page: Page, id: string): Locator {
  return viewer(page, id).getByRole('alert').filter({ hasText: /arcball-viewer/ });
}

async function property(page: Page, id: string): Promise<number[]> {
  return page.evaluate((id) => (document.getElementById(id) as HTMLElement & { quaternion: number[] }).quaternion, id);
}

/** The element's property and its view's data-quaternion agree, and are `expected` as a rotation. */
async function expectRotation(page: Page, id: string, expected: readonly number[], tolerance = 1e-15): Promise<void> {
  await expect.poll(async () => property(page, id)).toBeSameRotation(expected, tolerance);
  await expect(viewer(page, id).locator('[data-quaternion]')).toHaveAttribute('data-quaternion', (await property(page, id)).join(','));
}

const Z90 = [COS45, 0, 0, COS45];

test('a bad .quaternion set before the script loaded is refused with a notice, and the element works', async ({ page }) => {
  // The page's own classic script runs before the module that defines the element.
  await openHost(
    page,
    `<arcball-viewer id="zero" panel></arcball-viewer>
     <arcball-viewer id="text"></arcball-viewer>
     <arcball-viewer id="good"></arcball-viewer>
     <script>
       document.getElementById('zero').quaternion = [0, 0, 0, 0];
       document.getElementById('text').quaternion = 'not a rotation';
       document.getElementById('good').quaternion = [0, 0, 0, 2];
     </script>`,
  );
  for (const id of ['zero', 'text']) {
    await expect(notice(page, id)).toBeVisible();
    await expect(notice(page, id)).toContainText('refused');
    await expectRotation(page, id, [1, 0, 0, 0], 0);
    // The property is the element's again (not a plain value left on the instance), and it works.
    await page.evaluate((id) => ((document.getElementById(id) as HTMLElement & { quaternion: number[] }).quaternion = [0, 1, 0, 0]), id);
    await expectRotation(page, id, [0, 1, 0, 0], 0);
  }
  await expectRotation(page, 'good', [0, 0, 0, 1], 0);
  await expect(notice(page, 'good')).toHaveCount(0);
  // Its panel works too.
  const euler = viewer(page, 'zero').getByRole('form', { name: 'Euler angles', exact: true });
  await euler.locator('input[name="euler.psi"]').fill('90');
  await euler.locator('input[name="euler.phi"]').fill('0');
  await euler.locator('input[name="euler.theta"]').fill('0');
  await euler.getByRole('button', { name: 'Apply' }).click();
  await expectRotation(page, 'zero', Z90);
});

test('a notice never cuts an emoji in half, whatever attribute quotes it', async ({ page }) => {
  const faces = '😀'.repeat(40);
  const elements = [0, 1, 2, 3]
    .flatMap((k) => {
      const value = 'a'.repeat(k) + faces;
      return [
        `<arcball-viewer id="e${k}" euler="${value}"></arcball-viewer>`,
        `<arcball-viewer id="q${k}" quaternion="1,0,0,${value}"></arcball-viewer>`,
        `<arcball-viewer id="s${k}" euler-sequence="${value}"></arcball-viewer>`,
        `<arcball-viewer id="f${k}" panel forms="${value}"></arcball-viewer>`,
        `<arcball-viewer id="v${k}" show="${value}"></arcball-viewer>`,
      ];
    })
    .join('\n');
  await openHost(page, elements);
  const texts = await page.evaluate(() =>
    [...document.querySelectorAll('arcball-viewer')].map((el) => ({
      id: el.id,
      text: el.shadowRoot!.querySelector('[role="alert"]:not([hidden])')?.textContent ?? null,
    })),
  );
  expect(texts).toHaveLength(20);
  for (const { id, text } of texts) {
    expect(text, `${id} shows a notice`).toContain('arcball-viewer');
    expect(text, `${id} quotes the value`).toContain('😀');
    // A lone surrogate is half an emoji.
    expect(/[\uD800-\uDBFF](?![\uDC00-\uDFFF])|(?<![\uD800-\uDBFF])[\uDC00-\uDFFF]/.test(text!), `${id}: ${text}`).toBe(false);
  }
});

test('euler and quaternion both in the HTML: a notice says which one wins; one changed later wins', async ({ page }) => {
  await openHost(page, `<arcball-viewer id="both" euler="0,0,90" quaternion="0,1,0,0"></arcball-viewer>`);
  await expectRotation(page, 'both', [0, 1, 0, 0], 0);
  await expect(notice(page, 'both')).toBeVisible();
  await expect(notice(page, 'both')).toContainText('quaternion is used');
  await expect(notice(page, 'both')).toContainText('euler ignored');
  await page.evaluate(() => document.getElementById('both')!.setAttribute('euler', '0,0,90'));
  await expectRotation(page, 'both', Z90);
  await expect(notice(page, 'both')).toHaveCount(0);
});

test('a bad rotation attribute, then another rotation attribute that is good: the rotation follows and the old notice goes', async ({ page }) => {
  await openHost(page, `<arcball-viewer id="a" euler="0,0,90"></arcball-viewer>`);
  await expectRotation(page, 'a', Z90);
  await page.evaluate(() => document.getElementById('a')!.setAttribute('quaternion', '0,0,0,0'));
  await expect(notice(page, 'a')).toContainText('quaternion="0,0,0,0"');
  await expectRotation(page, 'a', Z90);
  await page.evaluate(() => document.getElementById('a')!.setAttribute('euler', '0,90,0'));
  await expectRotation(page, 'a', quatAbout([0, 1, 0], 90));
  await expect(notice(page, 'a')).toHaveCount(0);
});

test('axis-angle="x,y,z,angleDeg", rotvec and matrix set the rotation, as the link does, and later changes too', async ({ page }) => {
  await openHost(
    page,
    `<arcball-viewer id="aa" axis-angle="0,0,1,90"></arcball-viewer>
     <arcball-viewer id="aarad" axis-angle="0,0,2,1.5707963267948966" units="rad"></arcball-viewer>
     <arcball-viewer id="rv" rotvec="0,0,1.5707963267948966"></arcball-viewer>
     <arcball-viewer id="m" matrix="0,-1,0,1,0,0,0,0,1"></arcball-viewer>
     <arcball-viewer id="mround" matrix="0.8660,-0.5000,0,0.5000,0.8660,0,0,0,1.0000"></arcball-viewer>`,
  );
  for (const id of ['aa', 'aarad', 'rv', 'm']) {
    await expectRotation(page, id, Z90);
    await expect(notice(page, id), id).toHaveCount(0);
  }
  // MATLAB's format short: a rotation rounded to 4 decimals is accepted here too.
  await expectRotation(page, 'mround', quatAbout([0, 0, 1], 30), 5e-5);
  await page.evaluate(() => {
    document.getElementById('aa')!.setAttribute('axis-angle', '1,0,0,180');
    document.getElementById('rv')!.setAttribute('rotvec', '3.141592653589793,0,0');
    document.getElementById('m')!.setAttribute('matrix', '1,0,0,0,-1,0,0,0,-1');
  });
  for (const id of ['aa', 'rv', 'm']) await expectRotation(page, id, [0, 1, 0, 0]);
  // A mirror is refused, and changes nothing.
  await page.evaluate(() => document.getElementById('m')!.setAttribute('matrix', '1,0,0,0,1,0,0,0,-1'));
  await expect(notice(page, 'm')).toContainText('reflection');
  await expectRotation(page, 'm', [0, 1, 0, 0]);
});

test("Reset in an element returns to its given rotation; the app's Reset stays the identity", async ({ page }) => {
  await openHost(page, `<arcball-viewer id="t" panel euler="30,20,10"></arcball-viewer>`);
  const given = hamilton(quatAbout([0, 0, 1], 10), hamilton(quatAbout([0, 1, 0], 20), quatAbout([1, 0, 0], 30)));
  await expectRotation(page, 't', given, 1e-15);
  const quat = viewer(page, 't').getByRole('form', { name: 'Quaternion', exact: true });
  for (const [name, value] of [['quat.w', '0'], ['quat.x', '0'], ['quat.y', '1'], ['quat.z', '0']]) {
    await quat.locator(`input[name="${name}"]`).fill(value!);
  }
  await quat.getByRole('button', { name: 'Apply' }).click();
  await expectRotation(page, 't', [0, 0, 1, 0], 0);
  await viewer(page, 't').getByRole('button', { name: 'Reset' }).click();
  await expectRotation(page, 't', given, 1e-15);
  // The teacher changes the start: Reset goes there.
  await page.evaluate(() => document.getElementById('t')!.setAttribute('axis-angle', '0,0,1,90'));
  await expectRotation(page, 't', Z90);
  await page.evaluate(() => ((document.getElementById('t') as HTMLElement & { quaternion: number[] }).quaternion = [0, 1, 0, 0]));
  await viewer(page, 't').getByRole('button', { name: 'Reset' }).click();
  await expectRotation(page, 't', Z90);

  // The app opened at a link's rotation: Reset is the identity.
  await page.goto('./#euler=30,20,10');
  const view = page.locator('[data-quaternion]').first();
  await expect(view).not.toHaveAttribute('data-quaternion', '1,0,0,0');
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect(view).toHaveAttribute('data-quaternion', '1,0,0,0');
});
