/**
 * <arcball-viewer> on a course page (dist/arcball-viewer.js on a host page of the same origin): attributes,
 * the quaternion property, the rotationchange event, one store per element, the panel and readonly, immunity to the
 * page's CSS, and releasing the shared renderer on removal.
 */

import type { Locator, Page } from '@playwright/test';
import { expect, test } from './support/fixtures';
import { COS45, dragAcross, elementHostHtml, rotationDistance, serveHostPage, webglContextProblems } from './support/embedding';
import { cubeSurface } from './support/canvas';
import { cubeProblem, readCanvasPixels } from './support/pixels';

interface RecordedEvent {
  id: string;
  detail: number[];
  /** The element's quaternion property when the event arrived. */
  property: number[];
}

/** Records every rotationchange that reaches the document (it bubbles and is composed) in window.__events. */
const RECORD_EVENTS = `<script>
  window.__events = [];
  document.addEventListener('rotationchange', (event) => {
    window.__events.push({ id: event.target.id, detail: event.detail.quaternion, property: event.target.quaternion });
  });
</script>`;

async function openHost(page: Page, body: string, head = ''): Promise<void> {
  await serveHostPage(page, 'element-host.html', elementHostHtml(body, RECORD_EVENTS + head));
  await page.goto('./element-host.html');
  await page.waitForFunction(() => customElements.get('arcball-viewer') !== undefined);
}

function viewer(page: Page, id: string): Locator {
  return page.locator(`arcball-viewer#${id}`);
}

/** The element in the shadow root that carries data-quaternion (CSS locators pierce open shadow roots). */
function shadowView(page: Page, id: string): Locator {
  return viewer(page, id).locator('[data-quaternion]');
}

/** The element's cube: role application, or img when read-only (support/canvas.ts). */
function shadowCanvas(page: Page, id: string): Locator {
  return cubeSurface(viewer(page, id));
}

async function property(page: Page, id: string): Promise<number[]> {
  return page.evaluate((id) => document.querySelector<HTMLElement & { quaternion: number[] }>(`#${id}`)!.quaternion, id);
}

async function events(page: Page): Promise<RecordedEvent[]> {
  return page.evaluate(() => (window as unknown as { __events: RecordedEvent[] }).__events);
}

async function clearEvents(page: Page): Promise<void> {
  await page.evaluate(() => {
    (window as unknown as { __events: RecordedEvent[] }).__events = [];
  });
}

async function activeViews(page: Page): Promise<number> {
  return page.evaluate(() => (customElements.get('arcball-viewer') as unknown as { activeViews: number }).activeViews);
}

/** The property and the shadow root's data-quaternion agree, and both are `expected` (as a rotation, to 1e-12). */
async function expectRotation(page: Page, id: string, expected: readonly number[]): Promise<void> {
  await expect.poll(async () => rotationDistance(await property(page, id), expected)).toBeLessThan(1e-12);
  await expect(shadowView(page, id)).toHaveAttribute('data-quaternion', (await property(page, id)).join(','));
}

/** Whether the element's quaternion setter throws for `value`: the error's name and message, or null. */
async function trySetQuaternion(page: Page, id: string, value: unknown): Promise<{ name: string; message: string } | null> {
  return page.evaluate(
    ({ id, value }) => {
      const el = document.querySelector<HTMLElement & { quaternion: unknown }>(`#${id}`)!;
      // NaN does not survive serialization: it is sent as the string 'NaN' inside an array.
      const v = Array.isArray(value) ? value.map((x) => (x === 'NaN' ? NaN : x)) : value;
      try {
        el.quaternion = v;
        return null;
      } catch (error) {
        return { name: (error as Error).name, message: (error as Error).message };
      }
    },
    { id, value },
  );
}

async function nextFrame(page: Page): Promise<void> {
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
}

test.describe('attributes', () => {
  test('quaternion="w,x,y,z" and euler="φ,θ,ψ" (degrees) set the rotation; changing them later updates it', async ({ page }) => {
    await openHost(
      page,
      `<arcball-viewer id="a" quaternion="0.5,0.5,0.5,0.5"></arcball-viewer>
       <arcball-viewer id="b" euler="0,0,90"></arcball-viewer>
       <arcball-viewer id="c" quaternion="0,0,0,-2"></arcball-viewer>
       <arcball-viewer id="d"></arcball-viewer>`,
    );
    await expect(shadowView(page, 'a')).toHaveAttribute('data-quaternion', '0.5,0.5,0.5,0.5');
    expect(await property(page, 'a')).toEqual([0.5, 0.5, 0.5, 0.5]);
    await expectRotation(page, 'b', [COS45, 0, 0, COS45]);
    // Normalized and shown with w ≥ 0 (here w = 0: the first non-zero component positive).
    await expect(shadowView(page, 'c')).toHaveAttribute('data-quaternion', '0,0,0,1');
    await expect(shadowView(page, 'd')).toHaveAttribute('data-quaternion', '1,0,0,0');

    await page.evaluate(() => document.querySelector('#a')!.setAttribute('euler', '90,0,0'));
    await expectRotation(page, 'a', [COS45, COS45, 0, 0]);
    await page.evaluate(() => document.querySelector('#a')!.setAttribute('quaternion', '1,0,0,0'));
    await expect(shadowView(page, 'a')).toHaveAttribute('data-quaternion', '1,0,0,0');
    await page.evaluate(() => document.querySelector('#b')!.setAttribute('euler', '0,90,0'));
    await expectRotation(page, 'b', [COS45, 0, COS45, 0]);
    // The others are untouched.
    await expect(shadowView(page, 'c')).toHaveAttribute('data-quaternion', '0,0,0,1');
    await expect(shadowView(page, 'd')).toHaveAttribute('data-quaternion', '1,0,0,0');
  });

  test('a bad attribute shows a notice inside the element and leaves the rotation as it was', async ({ page }) => {
    await openHost(
      page,
      `<arcball-viewer id="a" euler="0,0,90"></arcball-viewer>
       <arcball-viewer id="bad" quaternion="not,a,rotation,!"></arcball-viewer>`,
    );
    // A bad attribute in the page's HTML: the identity, and the notice.
    await expect(shadowView(page, 'bad')).toHaveAttribute('data-quaternion', '1,0,0,0');
    await expect(viewer(page, 'bad').getByRole('alert')).toBeVisible();
    await expect(viewer(page, 'bad').getByRole('alert')).toContainText('quaternion');

    await expectRotation(page, 'a', [COS45, 0, 0, COS45]);
    const before = await shadowView(page, 'a').getAttribute('data-quaternion');
    const notice = viewer(page, 'a').getByRole('alert');
    await expect(notice).toBeHidden();
    // Each attribute's bad values, then a good value of the same attribute, which clears its notice.
    const attempts: readonly { name: string; bad: readonly string[]; good: string; rotation: readonly number[] }[] = [
      { name: 'quaternion', bad: ['1,2', '0,0,0,0', '1,0,0,NaN', '<img src=x onerror="window.__pwned=1">'], good: '0,0,0,1', rotation: [0, 0, 0, 1] },
      { name: 'euler', bad: ['a,b,c', '1,2,3,4', ''], good: '0,90,0', rotation: [COS45, 0, COS45, 0] },
    ];
    let held = before!;
    for (const { name, bad, good, rotation } of attempts) {
      for (const value of bad) {
        await clearEvents(page);
        await page.evaluate(({ name, value }) => document.querySelector('#a')!.setAttribute(name, value), { name, value });
        await expect(notice, `${name}="${value}"`).toBeVisible();
        // It names the attribute and quotes (as text) what was given.
        await expect(notice).toHaveText(new RegExp(`^arcball-viewer, ${name}=".*": \\S`));
        await expect(shadowView(page, 'a')).toHaveAttribute('data-quaternion', held);
        expect(await property(page, 'a')).toEqual(held.split(',').map(Number));
        expect(await events(page)).toEqual([]);
      }
      // The notice goes when the attribute is fixed.
      await page.evaluate(({ name, good }) => document.querySelector('#a')!.setAttribute(name, good), { name, good });
      await expectRotation(page, 'a', rotation);
      await expect(notice).toBeHidden();
      held = (await shadowView(page, 'a').getAttribute('data-quaternion'))!;
    }
    // Shown as text, never as markup.
    expect(await page.evaluate(() => (window as unknown as { __pwned?: unknown }).__pwned)).toBeUndefined();
    await expect(page.locator('img')).toHaveCount(0);
    // The notice is only in the element that has the bad attribute.
    await expect(viewer(page, 'bad').getByRole('alert')).toBeVisible();
  });
});

test.describe('the quaternion property', () => {
  test('get returns [w, x, y, z]; set normalizes; a bad value throws RangeError and changes nothing', async ({ page }) => {
    await openHost(page, `<arcball-viewer id="a"></arcball-viewer>`);
    await expect(shadowView(page, 'a')).toHaveAttribute('data-quaternion', '1,0,0,0');
    expect(await property(page, 'a')).toEqual([1, 0, 0, 0]);

    // A copy: changing the returned array changes nothing.
    expect(
      await page.evaluate(() => {
        const el = document.querySelector<HTMLElement & { quaternion: number[] }>('#a')!;
        const q = el.quaternion;
        q[0] = 5;
        return el.quaternion;
      }),
    ).toEqual([1, 0, 0, 0]);

    expect(await trySetQuaternion(page, 'a', [0, 3, 0, 4])).toBeNull();
    expect(await property(page, 'a')).toEqual([0, 0.6, 0, 0.8]);
    await expect(shadowView(page, 'a')).toHaveAttribute('data-quaternion', '0,0.6,0,0.8');
    expect(await trySetQuaternion(page, 'a', [2, 0, 0, 0])).toBeNull();
    expect(await property(page, 'a')).toEqual([1, 0, 0, 0]);
    expect(await trySetQuaternion(page, 'a', [-1, -1, -1, -1])).toBeNull();
    expect(await property(page, 'a')).toEqual([0.5, 0.5, 0.5, 0.5]);
    await expect(shadowView(page, 'a')).toHaveAttribute('data-quaternion', '0.5,0.5,0.5,0.5');

    await clearEvents(page);
    for (const bad of [[0, 0, 0, 0], [1, 2], 'abc', ['NaN', 0, 0, 0], [1, 0, 0, 0, 0], null, { 0: 1, 1: 0, 2: 0, 3: 0, length: 4 }]) {
      const error = await trySetQuaternion(page, 'a', bad);
      expect(error, `setting ${JSON.stringify(bad)}`).not.toBeNull();
      expect(error!.name, `setting ${JSON.stringify(bad)}: ${error!.message}`).toBe('RangeError');
      expect(error!.message.length).toBeGreaterThan(0);
      expect(await property(page, 'a')).toEqual([0.5, 0.5, 0.5, 0.5]);
    }
    await expect(shadowView(page, 'a')).toHaveAttribute('data-quaternion', '0.5,0.5,0.5,0.5');
    expect(await events(page)).toEqual([]);
    // A bad property value is the script's error, not the page author's: no notice.
    await expect(viewer(page, 'a').getByRole('alert')).toBeHidden();
  });
});

test.describe('the quaternion property, set before the element is defined', () => {
  // A course page may create the element and set its rotation in a classic script, before the deferred module
  // defines <arcball-viewer>. The value must not be lost (nor left as a plain property hiding the real one).
  test('is applied when the element upgrades', async ({ page }) => {
    await openHost(
      page,
      `<script>
         const early = document.createElement('arcball-viewer');
         early.id = 'early';
         early.quaternion = [0, 0, 0, 1];
         document.body.append(early);
       </script>`,
    );
    await expect(shadowView(page, 'early')).toHaveAttribute('data-quaternion', '0,0,0,1');
    expect(await property(page, 'early')).toEqual([0, 0, 0, 1]);
    // The setter works afterwards (it was not shadowed by an own property).
    expect(await trySetQuaternion(page, 'early', [0, 0, 0, 0])).toMatchObject({ name: 'RangeError' });
    expect(await trySetQuaternion(page, 'early', [1, 0, 0, 0])).toBeNull();
    await expect(shadowView(page, 'early')).toHaveAttribute('data-quaternion', '1,0,0,0');
  });
});

test.describe('the rotationchange event', () => {
  test('fires on every change from any source, with detail.quaternion equal to the property', async ({ page }) => {
    await openHost(page, `<arcball-viewer id="a" panel></arcball-viewer>`);
    await expect(shadowView(page, 'a')).toHaveAttribute('data-quaternion', '1,0,0,0');

    // Attribute.
    await clearEvents(page);
    await page.evaluate(() => document.querySelector('#a')!.setAttribute('euler', '0,0,90'));
    await expect.poll(() => events(page)).toHaveLength(1);
    const fromAttribute = await property(page, 'a');
    let [event] = await events(page);
    expect(event!.id).toBe('a');
    expect(event!.detail).toEqual(await property(page, 'a'));
    expect(rotationDistance(event!.detail, [COS45, 0, 0, COS45])).toBeLessThan(1e-12);

    // Property.
    await clearEvents(page);
    await page.evaluate(() => {
      (document.querySelector('#a') as HTMLElement & { quaternion: number[] }).quaternion = [0, 1, 0, 0];
    });
    expect(await events(page)).toEqual([{ id: 'a', detail: [0, 1, 0, 0], property: [0, 1, 0, 0] }]);

    // Setting the same rotation again is not a change.
    await clearEvents(page);
    await page.evaluate(() => {
      (document.querySelector('#a') as HTMLElement & { quaternion: number[] }).quaternion = [0, -2, 0, 0];
    });
    expect(await events(page)).toEqual([]);

    // A drag: one event per change, each with the property at that moment; the last is where it ended.
    await clearEvents(page);
    await dragAcross(page, shadowCanvas(page, 'a'), 80, 40);
    await expect.poll(async () => (await events(page)).length).toBeGreaterThan(0);
    const dragEvents = await events(page);
    for (const e of dragEvents) {
      expect(e.id).toBe('a');
      expect(e.detail).toEqual(e.property);
      expect(Math.hypot(...e.detail)).toBeCloseTo(1, 12);
    }
    expect(dragEvents.at(-1)!.detail).toEqual(await property(page, 'a'));
    await expect(shadowView(page, 'a')).toHaveAttribute('data-quaternion', (await property(page, 'a')).join(','));

    // The arrow keys.
    await clearEvents(page);
    await shadowCanvas(page, 'a').focus();
    await page.keyboard.press('ArrowLeft');
    await expect.poll(() => events(page)).toHaveLength(1);
    [event] = await events(page);
    expect(event!.detail).toEqual(await property(page, 'a'));

    // A panel form.
    await clearEvents(page);
    const quat = viewer(page, 'a').getByRole('form', { name: 'Quaternion' });
    await quat.locator('input[name="quat.w"]').fill('1');
    await quat.locator('input[name="quat.x"]').fill('1');
    await quat.locator('input[name="quat.y"]').fill('1');
    await quat.locator('input[name="quat.z"]').fill('1');
    await quat.getByRole('button', { name: 'Apply' }).click();
    await expect.poll(() => events(page)).toHaveLength(1);
    expect(await events(page)).toEqual([{ id: 'a', detail: [0.5, 0.5, 0.5, 0.5], property: [0.5, 0.5, 0.5, 0.5] }]);

    // The panel's Reset: back to the rotation the attribute gave (the teacher's start), not the identity.
    await clearEvents(page);
    await viewer(page, 'a').getByRole('button', { name: 'Reset' }).click();
    await expect.poll(() => events(page)).toEqual([{ id: 'a', detail: fromAttribute, property: fromAttribute }]);
    expect(rotationDistance(fromAttribute, [COS45, 0, 0, COS45])).toBeLessThan(1e-12);
  });
});

test.describe('several elements', () => {
  test('each has its own rotation: changing one does not change another', async ({ page }) => {
    await openHost(
      page,
      `<arcball-viewer id="a" euler="10,20,30"></arcball-viewer>
       <arcball-viewer id="b" euler="10,20,30"></arcball-viewer>
       <arcball-viewer id="c" panel euler="10,20,30"></arcball-viewer>`,
    );
    const start = await property(page, 'a');
    expect(await property(page, 'b')).toEqual(start);
    expect(await property(page, 'c')).toEqual(start);

    await clearEvents(page);
    await page.evaluate(() => {
      (document.querySelector('#a') as HTMLElement & { quaternion: number[] }).quaternion = [0, 0, 1, 0];
    });
    expect(await property(page, 'a')).toEqual([0, 0, 1, 0]);
    expect(await property(page, 'b')).toEqual(start);
    expect(await property(page, 'c')).toEqual(start);
    expect((await events(page)).map((e) => e.id)).toEqual(['a']);

    await clearEvents(page);
    await dragAcross(page, shadowCanvas(page, 'b'), 60, 20);
    await expect.poll(() => property(page, 'b')).not.toEqual(start);
    expect(await property(page, 'a')).toEqual([0, 0, 1, 0]);
    expect(await property(page, 'c')).toEqual(start);
    expect(new Set((await events(page)).map((e) => e.id))).toEqual(new Set(['b']));

    await clearEvents(page);
    const form = viewer(page, 'c').getByRole('form', { name: 'Euler angles' });
    await form.locator('input[name="euler.phi"]').fill('0');
    await form.locator('input[name="euler.theta"]').fill('0');
    await form.locator('input[name="euler.psi"]').fill('90');
    await form.getByRole('button', { name: 'Apply' }).click();
    await expectRotation(page, 'c', [COS45, 0, 0, COS45]);
    expect(await property(page, 'a')).toEqual([0, 0, 1, 0]);
    expect((await events(page)).map((e) => e.id)).toEqual(['c']);
  });
});

test.describe('panel and readonly', () => {
  test('`panel` shows the forms inside the element, at its rotation, and they work', async ({ page }) => {
    await openHost(page, `<arcball-viewer id="p" panel euler="0,45,0"></arcball-viewer><arcball-viewer id="plain"></arcball-viewer>`);
    const p = viewer(page, 'p');
    for (const name of ['Euler angles', 'Euler axis and angle', 'Quaternion', 'Rotation vector', 'Rotation matrix']) {
      await expect(p.getByRole('form', { name, exact: true })).toBeVisible();
    }
    await expect(viewer(page, 'plain').getByRole('form')).toHaveCount(0);
    // Only the element with `panel` has forms (page.getByRole pierces the shadow roots too).
    expect(await page.getByRole('form').count()).toBe(await p.getByRole('form').count());
    await expect(p.getByRole('form', { name: 'Euler angles' }).locator('input[name="euler.theta"]')).toHaveValue('45');
    await expect(p.getByRole('form', { name: 'Quaternion' }).locator('input[name="quat.y"]')).toHaveValue('0.382683');

    const axisAngle = p.getByRole('form', { name: 'Euler axis and angle' });
    await axisAngle.locator('input[name="axisAngle.x"]').fill('1');
    await axisAngle.locator('input[name="axisAngle.y"]').fill('1');
    await axisAngle.locator('input[name="axisAngle.z"]').fill('1');
    await axisAngle.locator('input[name="axisAngle.angle"]').fill('120');
    await axisAngle.getByRole('button', { name: 'Apply' }).click();
    await expectRotation(page, 'p', [0.5, 0.5, 0.5, 0.5]);
    await expect(p.getByRole('form', { name: 'Quaternion' }).locator('input[name="quat.w"]')).toHaveValue('0.5');
    // A bad entry shows the form's own alert inside the element and changes nothing.
    const quat = p.getByRole('form', { name: 'Quaternion' });
    await quat.locator('input[name="quat.w"]').fill('abc');
    await quat.getByRole('button', { name: 'Apply' }).click();
    await expect(quat.getByRole('alert')).toBeVisible();
    await expectRotation(page, 'p', [0.5, 0.5, 0.5, 0.5]);

    // The forms follow a drag.
    await dragAcross(page, shadowCanvas(page, 'p'), 60, 0);
    await expect(p.getByRole('form', { name: 'Euler axis and angle' }).locator('input[name="axisAngle.angle"]')).not.toHaveValue('120');
    // The plain one never moved.
    await expect(shadowView(page, 'plain')).toHaveAttribute('data-quaternion', '1,0,0,0');

    // `panel` added later shows the forms at the element's rotation; removed, they go; the rotation stays.
    await page.evaluate(() => {
      const el = document.querySelector('#plain') as HTMLElement & { quaternion: number[] };
      el.quaternion = [0, 0, 0, 1];
      el.setAttribute('panel', '');
    });
    const plainQuat = viewer(page, 'plain').getByRole('form', { name: 'Quaternion' });
    await expect(plainQuat).toBeVisible();
    await expect(plainQuat.locator('input[name="quat.z"]')).toHaveValue('1');
    await page.evaluate(() => document.querySelector('#plain')!.removeAttribute('panel'));
    await expect(viewer(page, 'plain').getByRole('form')).toHaveCount(0);
    await expect(shadowView(page, 'plain')).toHaveAttribute('data-quaternion', '0,0,0,1');
    expect(await activeViews(page)).toBe(2);
  });

  test('`readonly` disables dragging and the keys; adding and removing it later takes effect', async ({ page }) => {
    await openHost(page, `<arcball-viewer id="r" readonly euler="30,20,10"></arcball-viewer>`);
    const view = shadowView(page, 'r');
    await expect(view).toHaveAttribute('data-quaternion', /./);
    const before = (await view.getAttribute('data-quaternion'))!;
    await clearEvents(page);
    await dragAcross(page, shadowCanvas(page, 'r'), 100, 50);
    await shadowCanvas(page, 'r').focus();
    await page.keyboard.press('ArrowRight');
    await nextFrame(page);
    await expect(view).toHaveAttribute('data-quaternion', before);
    expect(await events(page)).toEqual([]);

    await page.evaluate(() => document.querySelector('#r')!.removeAttribute('readonly'));
    await expect(shadowView(page, 'r')).toHaveAttribute('data-quaternion', before);
    await dragAcross(page, shadowCanvas(page, 'r'), 100, 50);
    await expect(shadowView(page, 'r')).not.toHaveAttribute('data-quaternion', before);
    expect(await activeViews(page)).toBe(1);

    await page.evaluate(() => document.querySelector('#r')!.setAttribute('readonly', ''));
    const after = (await shadowView(page, 'r').getAttribute('data-quaternion'))!;
    await dragAcross(page, shadowCanvas(page, 'r'), -100, 50);
    await nextFrame(page);
    await expect(shadowView(page, 'r')).toHaveAttribute('data-quaternion', after);
    // Remounting for the attribute does not leak a hold on the shared renderer.
    expect(await activeViews(page)).toBe(1);
  });

  test('`readonly panel`: the forms show the rotation, and offer no Apply and no Reset', async ({ page }) => {
    await openHost(page, `<arcball-viewer id="rp" readonly panel quaternion="0,0,0,1"></arcball-viewer>`);
    const rp = viewer(page, 'rp');
    const quat = rp.getByRole('form', { name: 'Quaternion' });
    await expect(quat.locator('input[name="quat.z"]')).toHaveValue('1');
    await expect(quat.locator('input[name="quat.z"]')).not.toBeEditable();
    await expect(rp.getByRole('button', { name: 'Apply' })).toHaveCount(0);
    await expect(rp.getByRole('button', { name: 'Reset' })).toHaveCount(0);
    await expect(rp.getByRole('img', { name: /^Cube view \(read-only\)/ })).toBeVisible();
  });
});

test.describe("the page's CSS cannot break it", () => {
  test('host rules that hide canvases, forms and inputs do not reach inside the element', async ({ page }) => {
    await openHost(
      page,
      `<canvas id="host-canvas" width="10" height="10"></canvas>
       <arcball-viewer id="a" euler="20,30,0"></arcball-viewer>
       <arcball-viewer id="p" panel></arcball-viewer>`,
      `<style>
         canvas, form, input, p, div, fieldset, button { display: none !important; }
         canvas { visibility: hidden !important; opacity: 0 !important; width: 0 !important; height: 0 !important; }
         [hidden] { display: block !important; }
         [data-quaternion] { display: none !important; }
       </style>`,
    );
    // The rules do apply to the page's own canvas...
    await expect(page.locator('#host-canvas')).toBeHidden();
    // ...but not to the cube inside the shadow root.
    for (const id of ['a', 'p']) {
      const canvas = shadowCanvas(page, id);
      await expect(canvas).toBeVisible();
      const box = (await canvas.boundingBox())!;
      expect(box.width).toBeGreaterThan(100);
      expect(box.height).toBeGreaterThan(100);
      await expect.poll(async () => cubeProblem(await readCanvasPixels(canvas)), `#${id} shows the cube`).toBe('');
    }
    await expect(viewer(page, 'p').getByRole('form', { name: 'Quaternion' })).toBeVisible();
    await expect(viewer(page, 'p').locator('input[name="quat.w"]')).toBeVisible();
    // The hidden notice stays hidden (the page's [hidden] rule does not reach it).
    await expect(viewer(page, 'a').getByRole('alert')).toBeHidden();
  });
});

test.describe('removal', () => {
  test('each removed element releases the shared renderer; with none left, no WebGL context is held', async ({ page, consoleProblems }) => {
    await openHost(
      page,
      `<arcball-viewer id="a"></arcball-viewer><arcball-viewer id="b" panel></arcball-viewer><arcball-viewer id="c"></arcball-viewer>`,
    );
    for (const id of ['a', 'b', 'c']) await expect(shadowView(page, id)).toHaveAttribute('data-quaternion', '1,0,0,0');
    expect(await activeViews(page)).toBe(3);

    // Where #a's cube was, for a drag after it is gone.
    const box = (await shadowCanvas(page, 'a').boundingBox())!;
    const removed = await page.evaluate(() => {
      const el = document.querySelector('#a')!;
      el.remove();
      (window as unknown as { __removed: Element }).__removed = el;
      return el.shadowRoot!.querySelector('canvas') === null && el.shadowRoot!.querySelector('[data-quaternion]') === null;
    });
    expect(removed).toBe(true);
    expect(await activeViews(page)).toBe(2);

    // A drag where it was reaches no cube of the removed element.
    await clearEvents(page);
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2 + 20, { steps: 5 });
    await page.mouse.up();
    expect((await events(page)).filter((e) => e.id === 'a')).toEqual([]);

    await page.evaluate(() => document.querySelector('#b')!.remove());
    expect(await activeViews(page)).toBe(1);
    await page.evaluate(() => document.querySelector('#c')!.remove());
    expect(await activeViews(page)).toBe(0);

    // Put back, it holds the renderer again and shows its cube at the rotation it kept.
    await page.evaluate(() => {
      const el = (window as unknown as { __removed: HTMLElement & { quaternion: number[] } }).__removed;
      el.quaternion = [0, 0, 0, 1];
      document.body.append(el);
    });
    expect(await activeViews(page)).toBe(1);
    await expect(shadowView(page, 'a')).toHaveAttribute('data-quaternion', '0,0,0,1');
    await expect.poll(async () => cubeProblem(await readCanvasPixels(shadowCanvas(page, 'a')))).toBe('');
    await page.evaluate(() => document.querySelector('#a')!.remove());
    expect(await activeViews(page)).toBe(0);
    // Releasing the context on purpose is not reported as a lost context.
    expect(webglContextProblems([...consoleProblems.warnings, ...consoleProblems.errors])).toEqual([]);
  });
});
