/**
 * Conventions in links: a link may carry the settings after the rotation (#euler=10,20,30&seq=XYZ&qorder=xyzw&
 * mat=passive&units=rad); the rotation is read in them and they are selected. Links the app writes carry exactly the
 * settings that differ from the defaults and reopen exactly what was seen. Old links mean what they meant. A bad
 * setting shows the link notice, and the rest of the link applies. The app remembers the last settings; a link's win.
 */

import type { Page } from '@playwright/test';
import { Euler, Quaternion } from 'three';
import {
  EULER_FIELDS,
  MATRIX_FIELDS,
  allowClipboard,
  fieldOrder,
  input,
  panelSnapshot,
  radio,
  readClipboard,
  select,
  sequenceQuat,
} from './support/conventions';
import { cubeView, expect, readQuaternion, test } from './support/fixtures';
import { angle2dcm } from '../support/matlab';
import { DEG, eulerMatrix, hamilton, quatAbout, type Quat4 } from '../support/rotation';

/** The settings a link may carry, by key, as the panel's controls name them. */
const CONTROL = { seq: 'euler.sequence', units: 'units', qorder: 'quat.order', mat: 'matrix.meaning' } as const;
const DEFAULTS = { seq: 'xyz', units: 'deg', qorder: 'wxyz', mat: 'active' } as const;
type SettingKey = keyof typeof CONTROL;

/** The link notice: role alert, outside the forms. */
function linkNotice(page: Page) {
  return page.getByRole('alert').filter({ hasText: /The rest of the link was used\.|Starting from no rotation/ });
}

/** The fragment of the address bar as key → value, in order. */
function fragmentParams(url: string): [string, string][] {
  const hash = new URL(url).hash.slice(1);
  return hash.split('&').map((part) => {
    const at = part.indexOf('=');
    return at < 0 ? [part, ''] : [part.slice(0, at), part.slice(at + 1)];
  });
}

async function expectRotation(page: Page, expected: readonly number[], tolerance: number): Promise<void> {
  await expect.poll(() => readQuaternion(cubeView(page))).toBeSameRotation(expected, tolerance);
}

/** The settings controls show `settings` (the others their defaults). */
async function expectSettings(page: Page, settings: Partial<Record<SettingKey, string>>): Promise<void> {
  const want = { ...DEFAULTS, ...settings };
  await expect(select(page, CONTROL.seq)).toHaveValue(want.seq);
  for (const key of ['units', 'qorder', 'mat'] as const) await expect(radio(page, CONTROL[key], want[key])).toBeChecked();
}

/** The address bar holds #q= (in the shown quaternion order: data-quaternion reordered) and exactly these settings. */
async function expectWrittenLink(page: Page, settings: Partial<Record<SettingKey, string>>): Promise<void> {
  const held = (await cubeView(page).getAttribute('data-quaternion'))!.split(',');
  const [w, x, y, z] = held;
  const q = settings.qorder === 'xyzw' ? [x, y, z, w] : [w, x, y, z];
  const expected = [['q', q.join(',')], ...(['seq', 'units', 'qorder', 'mat'] as const).filter((k) => settings[k]).map((k) => [k, settings[k]!])];
  await expect.poll(() => fragmentParams(page.url())).toEqual(expected);
}

/** Opens `link` as a new visitor would: nothing remembered. */
async function openFresh(page: Page, link: string): Promise<void> {
  await page.goto('about:blank');
  await page.goto(`./${link}`);
  await expect(cubeView(page)).toHaveAttribute('data-quaternion', /^\S+$/);
}

test.beforeEach(async ({ page }) => {
  // Each test starts with nothing remembered (and nothing left for the next one).
  await page.goto('./');
  await page.evaluate(() => localStorage.clear());
  await page.goto('about:blank');
});

const threeXYZ = (x: number, y: number, z: number): Quat4 => {
  const q = new Quaternion().setFromEuler(new Euler(x, y, z, 'XYZ'));
  return [q.w, q.x, q.y, q.z];
};

test.describe('links with settings open with them selected and the rotation read in them', () => {
  test('#euler=10,20,30&seq=XYZ&qorder=xyzw&mat=passive&units=rad', async ({ page }) => {
    await openFresh(page, '#euler=10,20,30&seq=XYZ&qorder=xyzw&mat=passive&units=rad');
    await expectSettings(page, { seq: 'XYZ', qorder: 'xyzw', mat: 'passive', units: 'rad' });
    await expectRotation(page, threeXYZ(10, 20, 30), 1e-15); // radians, three.js's own quaternion
    await expect(linkNotice(page)).toHaveCount(0);
    // Shown as given (10 rad is outside (−π, π], so it is shown as the equivalent angles).
    await expect(input(page, 'euler.theta')).not.toHaveValue('');
    await expect.poll(() => fieldOrder(page, 'quat')).toEqual(['quat.x', 'quat.y', 'quat.z', 'quat.w']);
    // Rewritten as #q= in the link's quaternion order, with its settings.
    await expectWrittenLink(page, { seq: 'XYZ', units: 'rad', qorder: 'xyzw', mat: 'passive' });
  });

  const S = Math.SQRT1_2;
  const dcm = angle2dcm(30 * DEG, 20 * DEG, 10 * DEG);
  const yawPitchRoll = hamilton(quatAbout([0, 0, 1], 30), hamilton(quatAbout([0, 1, 0], 20), quatAbout([1, 0, 0], 10)));
  const cases: { link: string; settings: Partial<Record<SettingKey, string>>; expected: Quat4 }[] = [
    { link: '#q=0,0,0.7071067811865476,0.7071067811865476&qorder=xyzw', settings: { qorder: 'xyzw' }, expected: [S, 0, 0, S] },
    { link: `#matrix=${dcm.join(',')}&mat=passive`, settings: { mat: 'passive' }, expected: yawPitchRoll },
    { link: '#euler=30,20,10&seq=ZYX', settings: { seq: 'ZYX' }, expected: yawPitchRoll },
    { link: `#euler=${[30, 20, 10].map((d) => d * DEG).join(',')}&seq=ZYX&units=rad`, settings: { seq: 'ZYX', units: 'rad' }, expected: yawPitchRoll },
    { link: '#euler=40,75,-130&seq=zxz', settings: { seq: 'zxz' }, expected: sequenceQuat('zxz', [40, 75, -130]) },
    { link: `#axisAngle=0,0,1,${Math.PI / 2}&units=rad`, settings: { units: 'rad' }, expected: [S, 0, 0, S] },
    // The settings before the rotation work as well.
    { link: '#seq=YXZ&euler=10,20,30', settings: { seq: 'YXZ' }, expected: sequenceQuat('YXZ', [10, 20, 30]) },
  ];
  for (const { link, settings, expected } of cases) {
    test(link, async ({ page }) => {
      await openFresh(page, link);
      await expectSettings(page, settings);
      await expectRotation(page, expected, 1e-15);
      await expect(linkNotice(page)).toHaveCount(0);
      await expectWrittenLink(page, settings);
    });
  }
});

test.describe('a link with settings entered into the open app', () => {
  test('applies its settings and reads its rotation in them (hashchange)', async ({ page }) => {
    await openFresh(page, '#euler=30,20,10');
    await expectWrittenLink(page, {});
    await page.evaluate(() => {
      location.hash = '#euler=10,20,30&seq=XYZ&units=rad';
    });
    await expectSettings(page, { seq: 'XYZ', units: 'rad' });
    await expectRotation(page, threeXYZ(10, 20, 30), 1e-15);
    await expectWrittenLink(page, { seq: 'XYZ', units: 'rad' });
    await expect(linkNotice(page)).toHaveCount(0);
  });
});

test.describe('links written by the app', () => {
  test('carry exactly the settings that differ from the defaults, as they change', async ({ page }) => {
    await openFresh(page, '#euler=30,20,10');
    await expectWrittenLink(page, {});
    await select(page, CONTROL.seq).selectOption('ZXZ');
    await expectWrittenLink(page, { seq: 'ZXZ' });
    await radio(page, CONTROL.qorder, 'xyzw').check();
    await expectWrittenLink(page, { seq: 'ZXZ', qorder: 'xyzw' });
    await radio(page, CONTROL.units, 'rad').check();
    await expectWrittenLink(page, { seq: 'ZXZ', units: 'rad', qorder: 'xyzw' });
    await radio(page, CONTROL.mat, 'passive').check();
    await expectWrittenLink(page, { seq: 'ZXZ', units: 'rad', qorder: 'xyzw', mat: 'passive' });
    await radio(page, CONTROL.qorder, 'wxyz').check();
    await expectWrittenLink(page, { seq: 'ZXZ', units: 'rad', mat: 'passive' });
    await select(page, 'conventions.preset').selectOption('arcball');
    await expectWrittenLink(page, {});
  });

  test('the embed\'s "Open full view" carries the settings too', async ({ page }) => {
    await openFresh(page, '?embed#euler=10,20,30&seq=XYZ&units=rad');
    const fullView = page.getByRole('link', { name: /Open full view/ });
    await expect(fullView).toBeVisible();
    await expect.poll(async () => fragmentParams((await fullView.evaluate((a) => (a as HTMLAnchorElement).href)))).toEqual([
      ['q', (await cubeView(page).getAttribute('data-quaternion'))!],
      ['seq', 'XYZ'],
      ['units', 'rad'],
    ]);
    expect(new URL(await fullView.evaluate((a) => (a as HTMLAnchorElement).href)).search).toBe('');
  });

  const SEEN: { title: string; change: (page: Page) => Promise<void> }[] = [
    {
      title: 'ZXZ, x, y, z, w, passive, radians',
      change: async (page) => {
        await select(page, CONTROL.seq).selectOption('ZXZ');
        await radio(page, CONTROL.qorder, 'xyzw').check();
        await radio(page, CONTROL.mat, 'passive').check();
        await radio(page, CONTROL.units, 'rad').check();
      },
    },
    { title: 'the three.js preset', change: (page) => select(page, 'conventions.preset').selectOption('threejs').then(() => {}) },
    { title: 'the Unity preset', change: (page) => select(page, 'conventions.preset').selectOption('unity').then(() => {}) },
    { title: 'yzx alone', change: (page) => select(page, CONTROL.seq).selectOption('yzx').then(() => {}) },
  ];
  for (const { title, change } of SEEN) {
    test(`"Copy link" after choosing ${title} reopens exactly what was seen`, async ({ page, context, baseURL }) => {
      await allowClipboard(context, baseURL);
      await openFresh(page, '#q=0.3,-0.2,0.8,0.45');
      await change(page);
      await expect.poll(() => fragmentParams(page.url()).length).toBeGreaterThan(1);
      await page.getByRole('button', { name: 'Copy link' }).click();
      await expect(page.getByRole('status').filter({ hasText: 'Link copied' })).toBeVisible();
      const link = await readClipboard(page);
      // The address bar follows at most every 250 ms (browsers throttle replaceState); the copied link is current.
      await expect.poll(() => new URL(page.url()).hash).toBe(new URL(link).hash);
      const seen = await panelSnapshot(page);
      const held = await cubeView(page).getAttribute('data-quaternion');

      // Another visitor: nothing remembered.
      await page.evaluate(() => localStorage.clear());
      await page.goto('about:blank');
      await page.goto(link);
      await expect(cubeView(page)).toHaveAttribute('data-quaternion', held!);
      await expect.poll(() => panelSnapshot(page)).toEqual(seen);
      await expect(linkNotice(page)).toHaveCount(0);
    });
  }
});

test.describe('old links (no settings) mean what they meant', () => {
  const OLD: { link: string; expected: Quat4 }[] = [
    { link: '#q=0.5,0.5,0.5,0.5', expected: [0.5, 0.5, 0.5, 0.5] }, // scalar first
    { link: '#euler=30,20,10', expected: hamilton(quatAbout([0, 0, 1], 10), hamilton(quatAbout([0, 1, 0], 20), quatAbout([1, 0, 0], 30))) },
    { link: `#matrix=${eulerMatrix(30, 20, 10).join(',')}`, expected: hamilton(quatAbout([0, 0, 1], 10), hamilton(quatAbout([0, 1, 0], 20), quatAbout([1, 0, 0], 30))) },
    { link: '#axisAngle=0,0,1,90', expected: quatAbout([0, 0, 1], 90) }, // degrees
    { link: '#rotvec=0,0,1.5707963267948966', expected: quatAbout([0, 0, 1], 90) }, // radians
  ];
  for (const { link, expected } of OLD) {
    test(`${link}: the seed's conventions, with nothing remembered`, async ({ page }) => {
      await openFresh(page, link);
      await expectRotation(page, expected, 1e-15);
      await expectSettings(page, {});
      await expectWrittenLink(page, {});
    });

    test(`${link}: still the seed's conventions when other settings are remembered`, async ({ page }) => {
      await openFresh(page, '');
      await select(page, 'conventions.preset').selectOption('aerospace'); // ZYX, radians, passive
      await radio(page, CONTROL.qorder, 'xyzw').check();
      await expect.poll(() => page.evaluate(() => localStorage.length)).toBeGreaterThan(0);
      await openFresh(page, link);
      await expectRotation(page, expected, 1e-15);
      // Shown in the remembered settings.
      await expectSettings(page, { seq: 'ZYX', units: 'rad', qorder: 'xyzw', mat: 'passive' });
      await expect(linkNotice(page)).toHaveCount(0);
    });
  }
});

test.describe('a bad setting shows the link notice, and the rest of the link applies', () => {
  const BAD: { link: string; says: RegExp; settings: Partial<Record<SettingKey, string>>; expected: Quat4 }[] = [
    { link: '#euler=10,20,30&seq=XYZ&colour=red', says: /"colour"/, settings: { seq: 'XYZ' }, expected: threeXYZ(10 * DEG, 20 * DEG, 30 * DEG) },
    { link: '#euler=10,20,30&seq=xyy', says: /seq=/, settings: {}, expected: sequenceQuat('xyz', [10, 20, 30]) },
    { link: '#euler=10,20,30&seq=', says: /seq=/, settings: {}, expected: sequenceQuat('xyz', [10, 20, 30]) },
    { link: '#q=0,0,0.6,0.8&qorder=zwxy&mat=passive', says: /qorder=.*"zwxy"/, settings: { mat: 'passive' }, expected: [0, 0, 0.6, 0.8] },
    { link: '#euler=90,0,0&units=grad', says: /units=.*"grad"/, settings: {}, expected: quatAbout([1, 0, 0], 90) },
    { link: '#euler=30,20,10&mat=sideways&seq=ZYX', says: /mat=.*"sideways"/, settings: { seq: 'ZYX' }, expected: sequenceQuat('ZYX', [30, 20, 10]) },
  ];
  for (const { link, says, settings, expected } of BAD) {
    test(link, async ({ page }) => {
      await openFresh(page, link);
      const notice = linkNotice(page);
      await expect(notice).toBeVisible();
      await expect(notice).toHaveText(says);
      await expect(notice).toContainText('The rest of the link was used.');
      await expectSettings(page, settings);
      await expectRotation(page, expected, 1e-15);
      // The address bar keeps what was used, without the bad part.
      await expectWrittenLink(page, settings);
    });
  }

  test('a bad rotation with good settings keeps the settings and starts at the identity', async ({ page }) => {
    await openFresh(page, '#euler=10,20&seq=ZXZ');
    await expect(linkNotice(page)).toContainText('#euler= needs 3 comma-separated numbers, but has 2.');
    await expect(linkNotice(page)).toContainText('Starting from no rotation (the identity) instead.');
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
    await expectSettings(page, { seq: 'ZXZ' });
  });
});

test.describe('the app remembers the last settings; a link\'s settings win', () => {
  test('settings chosen are there again on the next visit, with no link', async ({ page }) => {
    await openFresh(page, '');
    await select(page, CONTROL.seq).selectOption('ZYX');
    await radio(page, CONTROL.qorder, 'xyzw').check();
    await radio(page, CONTROL.units, 'rad').check();
    await expect.poll(() => page.evaluate(() => localStorage.length)).toBeGreaterThan(0);
    await page.goto('about:blank');
    await page.goto('./');
    await expectSettings(page, { seq: 'ZYX', qorder: 'xyzw', units: 'rad' });
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
    await expectWrittenLink(page, { seq: 'ZYX', units: 'rad', qorder: 'xyzw' });
  });

  test("a link's settings win over the remembered ones; those it does not give stay", async ({ page }) => {
    await openFresh(page, '');
    await select(page, CONTROL.seq).selectOption('ZYX');
    await radio(page, CONTROL.qorder, 'xyzw').check();
    await expect.poll(() => page.evaluate(() => localStorage.length)).toBeGreaterThan(0);

    await openFresh(page, '#euler=30,20,10&seq=ZXZ');
    await expectSettings(page, { seq: 'ZXZ', qorder: 'xyzw' });
    await expectRotation(page, sequenceQuat('ZXZ', [30, 20, 10]), 1e-15);
    // The last settings used are the ones remembered.
    await page.goto('about:blank');
    await page.goto('./');
    await expectSettings(page, { seq: 'ZXZ', qorder: 'xyzw' });
  });

  test('back at the defaults, nothing is carried into links', async ({ page }) => {
    await openFresh(page, '');
    await radio(page, CONTROL.mat, 'passive').check();
    await expectWrittenLink(page, { mat: 'passive' });
    await radio(page, CONTROL.mat, 'active').check();
    await expectWrittenLink(page, {});
    await page.goto('about:blank');
    await page.goto('./#euler=0,0,90');
    await expectSettings(page, {});
    await expectWrittenLink(page, {});
    for (const [i, value] of ['0', '0', '90'].entries()) await expect(input(page, EULER_FIELDS[i]!)).toHaveValue(value);
    await expect(input(page, MATRIX_FIELDS[1]!)).toHaveValue('-1');
  });

  test("an embedded view's settings are not remembered: they do not change the app's on that site", async ({ page }) => {
    await openFresh(page, '?embed#euler=30,20,10&seq=ZYX&units=rad');
    await expect(cubeView(page)).not.toHaveAttribute('data-quaternion', '1,0,0,0');
    // The embed writes its link as usual, but nothing into localStorage.
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('seq=ZYX');
    expect(await page.evaluate(() => localStorage.length)).toBe(0);
    await openFresh(page, '');
    await expectSettings(page, {});
  });
});
