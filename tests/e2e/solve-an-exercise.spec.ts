/**
 * A student solving a teacher's exercise (issue 10 §3): the target comes in the link (&target-q=, &target-euler= in
 * the link's sequence and units, &target-axisAngle=, &target-rotvec=, &target-matrix=) or on the element (target=,
 * target-euler=). The panel says "Distance to target: 12.3°" (the geodesic angle) and the cube's container carries
 * data-target-distance in degrees at full precision; within &tol= (degrees, default 2) a visible "Matched" status
 * appears, and the element fires targetmatch. &exercise hides the target's numbers everywhere; &hide=euler hides the
 * Euler form, so the student types the rotation in the others. Bad target, tol or hide values give the notice and
 * the rest still works.
 *
 * Expected distances are hand arithmetic: 2·atan2(‖v‖, |w|) of a* ⊗ b (tests/support/conventions.ts).
 * The panel follows a change in the next frame, and the URL 250 ms later: time is the page's clock (page.clock).
 */

import type { Locator, Page } from '@playwright/test';
import { applyForm, form } from './support/app';
import { input, panelForm, radio, type Scope } from './support/conventions';
import { elementHostHtml, serveHostPage } from './support/embedding';
import { cubeView, expect, readQuaternion, test } from './support/fixtures';
import { linkNotice, openPaused } from './support/teaching';
import { rotationAngle } from '../support/conventions';
import { axisAngleOf, eulerStage } from '../support/motion';
import { DEG, quatAbout, type Quat4 } from '../support/rotation';

const IDENTITY: Quat4 = [1, 0, 0, 0];
/** 30°, 20°, 10° in the default sequence, R = Rz(ψ)·Ry(θ)·Rx(φ). */
const R_30_20_10 = eulerStage('xyz', [30, 20, 10], 3);

const degreesBetween = (a: readonly number[], b: readonly number[]) => rotationAngle(a, b) / DEG;

const distanceText = (scope: Scope) => scope.getByText(/^Distance to target: /);
const matched = (scope: Scope) => scope.getByRole('status').filter({ hasText: /^Matched/ });

/** The distance shown (one decimal) and data-target-distance (full precision) both say `degrees`. */
async function expectDistance(scope: Scope, view: Locator, degrees: number, toleranceDeg = 2): Promise<void> {
  await expect(distanceText(scope)).toHaveText(`Distance to target: ${degrees.toFixed(1)}° (matched within ${toleranceDeg}°).`);
  await expect.poll(async () => Number(await view.getAttribute('data-target-distance')), { message: 'data-target-distance' }).toBeCloseTo(degrees, 9);
}

async function next(page: Page): Promise<void> {
  await page.clock.runFor(50); // the panel follows in the next frame
}

test.describe('in the app', () => {
  test('&target-euler= gives the distance and data-target-distance; Matched within the default 2°, not beyond', async ({ page }) => {
    await openPaused(page, './#target-euler=30,20,10');
    const view = cubeView(page);
    await expect(page.getByText(/^Target \(the ghost cube\): /), 'not an exercise: the target is named').toBeVisible();
    await expectDistance(page, view, degreesBetween(IDENTITY, R_30_20_10));
    await expect(matched(page)).toHaveCount(0);

    for (const [phi, isMatched] of [[31.5, true], [33, false], [30, true]] as const) {
      await test.step(`φ = ${phi}°: ${isMatched ? 'matched' : 'not matched'}`, async () => {
        await applyForm(page, 'euler', [String(phi), '20', '10']);
        await next(page);
        const d = degreesBetween(eulerStage('xyz', [phi, 20, 10], 3), R_30_20_10);
        expect(d <= 2, 'the hand distance').toBe(isMatched);
        await expectDistance(page, view, d);
        if (isMatched) await expect(matched(page)).toBeVisible();
        else await expect(matched(page)).toHaveCount(0);
      });
    }
  });

  test('&tol= in degrees: 1.9° is within the default 2°, 2.1° is not; with &tol=5, 4° is', async ({ page }) => {
    await openPaused(page, './#target-axisAngle=0,0,1,90');
    const view = cubeView(page);
    const cases = [
      { link: '#axisAngle=0,0,1,88.1&target-axisAngle=0,0,1,90', distance: 1.9, tol: 2, isMatched: true },
      { link: '#axisAngle=0,0,1,87.9&target-axisAngle=0,0,1,90', distance: 2.1, tol: 2, isMatched: false },
      { link: '#axisAngle=0,0,1,86&target-axisAngle=0,0,1,90&tol=5', distance: 4, tol: 5, isMatched: true },
      { link: '#axisAngle=0,0,1,84&target-axisAngle=0,0,1,90&tol=5', distance: 6, tol: 5, isMatched: false },
    ];
    for (const c of cases) {
      await test.step(c.link, async () => {
        await page.evaluate((hash) => (location.hash = hash), c.link);
        await next(page);
        await expectDistance(page, view, degreesBetween(await readQuaternion(view), quatAbout([0, 0, 1], 90)), c.tol);
        expect(Number(await view.getAttribute('data-target-distance'))).toBeCloseTo(c.distance, 9);
        if (c.isMatched) await expect(matched(page)).toBeVisible();
        else await expect(matched(page)).toHaveCount(0);
      });
    }
  });

  test('every target form, each read in the link’s own settings', async ({ page }) => {
    await openPaused(page, './');
    const view = cubeView(page);
    const h = Math.SQRT1_2;
    const cases: { link: string; target: Quat4 }[] = [
      { link: 'target-q=0.5,0.5,0.5,0.5', target: [0.5, 0.5, 0.5, 0.5] },
      { link: 'target-q=0,0,0.6,0.8&qorder=xyzw', target: [0.8, 0, 0, 0.6] },
      { link: 'target-euler=0.5,0.3,0.1&seq=XYZ&units=rad', target: eulerStage('XYZ', [0.5 / DEG, 0.3 / DEG, 0.1 / DEG], 3) },
      { link: 'target-euler=10,20,30&seq=zyx', target: eulerStage('zyx', [10, 20, 30], 3) },
      { link: 'target-axisAngle=0,0,2,90', target: [h, 0, 0, h] },
      { link: 'target-axisAngle=0,1,0,0.5&units=rad', target: [Math.cos(0.25), 0, Math.sin(0.25), 0] },
      { link: 'target-rotvec=0,0.5,0', target: [Math.cos(0.25), 0, Math.sin(0.25), 0] },
      { link: 'target-matrix=0,-1,0,1,0,0,0,0,1', target: [h, 0, 0, h] },
      { link: 'target-matrix=0,-1,0,1,0,0,0,0,1&mat=passive', target: [h, 0, 0, -h] },
    ];
    // From the identity and from Rx(90°) (a rotation vector: radians in every setting): the distance is to the
    // target, not the target's own angle. Each link is entered into the open app (hashchange), after the others.
    for (const start of ['euler=0,0,0', `rotvec=${Math.PI / 2},0,0`]) {
      for (const c of cases) {
        await test.step(`#${start}&${c.link}`, async () => {
          await page.evaluate((hash) => (location.hash = hash), `#${start}&${c.link}`);
          await next(page);
          await expect(linkNotice(page)).toHaveCount(0);
          const at = await readQuaternion(view);
          expect(at).toBeSameRotation(start.startsWith('euler=') ? IDENTITY : quatAbout([1, 0, 0], 90), 1e-15);
          await expect.poll(async () => Number(await view.getAttribute('data-target-distance'))).toBeCloseTo(degreesBetween(at, c.target), 9);
        });
      }
    }
  });

  test('the target is read in the link’s settings, not in the settings the app remembers', async ({ page }) => {
    await openPaused(page, './');
    await radio(page, 'units', 'rad').check();
    await radio(page, 'quat.order', 'xyzw').check();
    await page.goto('about:blank');
    await page.goto('./#target-euler=30,20,10');
    await expect(radio(page, 'units', 'rad'), 'the app remembers rad').toBeChecked();
    await next(page);
    await expectDistance(page, cubeView(page), degreesBetween(IDENTITY, R_30_20_10));
    await page.evaluate(() => (location.hash = '#q=1,0,0,0&target-q=0.8,0.6,0,0'));
    await next(page);
    // wxyz, as the link's default order says: 2·atan2(0.6, 0.8).
    await expect.poll(async () => Number(await cubeView(page).getAttribute('data-target-distance'))).toBeCloseTo((2 * Math.atan2(0.6, 0.8)) / DEG, 9);
  });

  test('&exercise hides the target’s numbers everywhere; without it they are shown', async ({ page }) => {
    // A target with no round numbers: q ≈ (0.92, 0.34, −0.16, 0.14).
    const target = eulerStage('xyz', [37, -23, 11], 3);
    const digits = target.map((v) => Math.abs(v).toFixed(4));
    await openPaused(page, './#target-euler=37,-23,11');
    expect(await digitsOnPage(page, digits), 'the probe finds the target’s numbers when they are shown').not.toEqual([]);

    await page.goto('about:blank');
    await page.goto('./#target-euler=37,-23,11&exercise');
    await next(page);
    await expect(page.getByText('Turn the cube to match the ghost cube (the target).')).toBeVisible();
    await expectDistance(page, cubeView(page), degreesBetween(IDENTITY, target));
    expect(await digitsOnPage(page, digits), 'the target’s numbers on the page').toEqual([]);
    await expect(page.getByRole('region', { name: 'Copy as code' }), 'no code of the target').toHaveCount(0);
  });

  test('&exercise&hide=euler: no Euler form; the student types the rotation in another form and it matches', async ({ page }) => {
    const target = eulerStage('xyz', [37, -23, 11], 3);
    await openPaused(page, './#target-euler=37,-23,11&exercise&hide=euler');
    await expect(form(page, 'euler')).toHaveCount(0);
    await expect(form(page, 'axisAngle')).toBeVisible();
    await expect(input(page, 'euler.phi')).toHaveCount(0);
    const { axis, angle } = axisAngleOf(target);
    await applyForm(page, 'axisAngle', [...axis!.map(String), String(angle / DEG)]);
    await next(page);
    await expect(matched(page)).toBeVisible();
    expect(Number(await cubeView(page).getAttribute('data-target-distance'))).toBeLessThan(1e-6);
    await page.clock.runFor(300);
    expect(await page.evaluate(() => location.hash), 'the link keeps the exercise').toMatch(/&exercise&hide=euler$/);
  });

  test('a bad target, tol or hide value gives the link notice, and the rest of the link still works', async ({ page }) => {
    await openPaused(page, './#euler=30,20,10&target-q=1,2&tol=5');
    const view = cubeView(page);
    await test.step('a bad target: no exercise, the rotation used', async () => {
      await expect(linkNotice(page)).toContainText('target-q=');
      expect(await readQuaternion(view)).toBeSameRotation(R_30_20_10, 1e-15);
      await expect(distanceText(page)).toHaveCount(0);
      await expect(view).not.toHaveAttribute('data-target-distance');
    });
    for (const [bad, says] of [['tol=-1', 'tol='], ['tol=abc', 'tol='], ['tol=200', 'tol=']] as const) {
      await test.step(`${bad}: the default tolerance`, async () => {
        await page.evaluate((hash) => (location.hash = hash), `#euler=30,20,10&target-axisAngle=0,0,1,90&${bad}`);
        await next(page);
        await expect(linkNotice(page)).toContainText(says);
        await expectDistance(page, view, degreesBetween(R_30_20_10, quatAbout([0, 0, 1], 90)), 2);
      });
    }
    await test.step('hide=spin: all five forms, and the exercise', async () => {
      await page.goto('about:blank');
      await page.goto('./#target-axisAngle=0,0,1,90&exercise&hide=spin');
      await expect(linkNotice(page)).toContainText('hide=');
      await expect(linkNotice(page)).toContainText('"spin"');
      for (const id of ['euler', 'axisAngle', 'quat', 'rotvec', 'matrix'] as const) await expect(form(page, id)).toBeVisible();
      await next(page);
      await expect(page.getByText('Turn the cube to match the ghost cube (the target).')).toBeVisible();
      await expectDistance(page, cubeView(page), 90);
    });
  });
});

/**
 * Which of `probes` occur in any text (hidden or not), attribute value or field value: of the whole page (a Page), or
 * inside an element's shadow root (a Locator).
 */
async function digitsOnPage(scope: Page | Locator, probes: readonly string[]): Promise<string[]> {
  const root = 'goto' in scope ? scope.locator('html') : scope;
  const text = await root.evaluate((el, inShadow) => {
    const parts: string[] = [];
    const walk = (node: Node) => {
      if (node instanceof Element) {
        for (const a of node.attributes) parts.push(a.value);
        if (node instanceof HTMLInputElement || node instanceof HTMLTextAreaElement) parts.push(node.value);
        if (node.shadowRoot) walk(node.shadowRoot);
      } else if (node.nodeType === Node.TEXT_NODE) {
        parts.push(node.textContent ?? '');
      }
      for (const child of node.childNodes) walk(child);
    };
    walk(inShadow ? el.shadowRoot! : el);
    return parts.join('\n');
  }, !('goto' in scope));
  return probes.filter((p) => text.includes(p));
}

test.describe('in the element', () => {
  test('target-euler and tol: the distance, Matched, and a targetmatch event each time it comes within tol', async ({ page }) => {
    await serveHostPage(
      page,
      'exercise-host.html',
      elementHostHtml(`
        <arcball-viewer id="ex" panel target-euler="30,20,10" tol="3"></arcball-viewer>
        <arcball-viewer id="bare" target="0.5,0.5,0.5,0.5"></arcball-viewer>
        <arcball-viewer id="seq" euler-sequence="XYZ" units="rad" target-euler="0.5,0.3,0.1"></arcball-viewer>`),
    );
    await page.addInitScript(() => {
      const matches: { id: string; quaternion: number[]; distanceDeg: number }[] = [];
      (window as unknown as { __matches: typeof matches }).__matches = matches;
      document.addEventListener('targetmatch', (event) => {
        const { quaternion, distanceDeg } = (event as CustomEvent).detail;
        matches.push({ id: (event.target as HTMLElement).id, quaternion, distanceDeg });
      });
    });
    await page.goto('./exercise-host.html');
    const matches = () => page.evaluate(() => (window as unknown as { __matches: { id: string; quaternion: number[]; distanceDeg: number }[] }).__matches);
    const ex = page.locator('arcball-viewer#ex');
    const view = ex.locator('[data-quaternion]');
    await expect(view).toHaveAttribute('data-quaternion', '1,0,0,0');
    await expectDistance(ex, view, degreesBetween(IDENTITY, R_30_20_10), 3);

    const steps = [
      { phi: 32.5, isMatched: true, events: 1 },
      { phi: 40, isMatched: false, events: 1 },
      { phi: 30, isMatched: true, events: 2 },
      { phi: 31, isMatched: true, events: 2 }, // still within: no new event
    ];
    for (const s of steps) {
      await test.step(`φ = ${s.phi}°`, async () => {
        for (const [i, v] of [s.phi, 20, 10].entries()) await input(ex, ['euler.phi', 'euler.theta', 'euler.psi'][i]!).fill(String(v));
        await panelForm(ex, 'euler').getByRole('button', { name: 'Apply' }).click();
        const d = degreesBetween(eulerStage('xyz', [s.phi, 20, 10], 3), R_30_20_10);
        await expectDistance(ex, view, d, 3);
        if (s.isMatched) await expect(matched(ex)).toBeVisible();
        else await expect(matched(ex)).toHaveCount(0);
        await expect.poll(async () => (await matches()).filter((m) => m.id === 'ex').length, { message: 'targetmatch events' }).toBe(s.events);
      });
    }
    const last = (await matches()).filter((m) => m.id === 'ex').at(-1)!;
    expect(last.quaternion).toBeSameRotation(R_30_20_10, 1e-12);
    expect(last.distanceDeg).toBeLessThan(1e-6);

    await test.step('without a panel: the distance on the container, and targetmatch when set to the target', async () => {
      const bare = page.locator('arcball-viewer#bare');
      await expect.poll(async () => Number(await bare.locator('[data-quaternion]').getAttribute('data-target-distance'))).toBeCloseTo(120, 9);
      await bare.evaluate((el) => ((el as HTMLElement & { quaternion: number[] }).quaternion = [0.5, 0.5, 0.5, 0.5]));
      await expect.poll(async () => (await matches()).filter((m) => m.id === 'bare').length).toBe(1);
    });
    await test.step('target-euler in the element’s euler-sequence and units', async () => {
      const seq = page.locator('arcball-viewer#seq [data-quaternion]');
      const target = eulerStage('XYZ', [0.5 / DEG, 0.3 / DEG, 0.1 / DEG], 3);
      await expect.poll(async () => Number(await seq.getAttribute('data-target-distance'))).toBeCloseTo(degreesBetween(IDENTITY, target), 9);
    });
  });

  test('exercise and hide="euler" in the element; bad target, tol and hide values give its notice and the rest works', async ({ page }) => {
    const target = eulerStage('xyz', [37, -23, 11], 3);
    await serveHostPage(
      page,
      'exercise-element.html',
      elementHostHtml(`
        <arcball-viewer id="shown" panel target-euler="37,-23,11"></arcball-viewer>
        <arcball-viewer id="ex" panel exercise hide="euler" target-euler="37,-23,11"></arcball-viewer>
        <arcball-viewer id="bad" panel euler="30,20,10" target="1,2" tol="0" hide="spin"></arcball-viewer>`),
    );
    await page.goto('./exercise-element.html');
    const viewer = (id: string) => page.locator(`arcball-viewer#${id}`);
    await expect(viewer('ex').locator('[data-quaternion]')).toHaveAttribute('data-target-distance', /\d/);
    const digits = target.map((v) => Math.abs(v).toFixed(4));
    expect(await digitsOnPage(viewer('shown'), digits), 'the probe finds the numbers when they are shown').not.toEqual([]);

    const ex = viewer('ex');
    await expect(ex.getByText('Turn the cube to match the ghost cube (the target).')).toBeVisible();
    expect(await digitsOnPage(ex, digits), 'the target’s numbers in the element').toEqual([]);
    await expect(panelForm(ex, 'euler')).toHaveCount(0);
    const { axis, angle } = axisAngleOf(target);
    const values = [...axis!.map(String), String(angle / DEG)];
    for (const [i, name] of ['axisAngle.x', 'axisAngle.y', 'axisAngle.z', 'axisAngle.angle'].entries()) await input(ex, name).fill(values[i]!);
    await panelForm(ex, 'axisAngle').getByRole('button', { name: 'Apply' }).click();
    await expect(matched(ex)).toBeVisible();

    const bad = viewer('bad');
    const notice = bad.getByRole('alert').filter({ hasText: /arcball-viewer/ });
    await expect(notice).toContainText('target');
    await expect(notice).toContainText('tol');
    await expect(notice).toContainText('hide');
    const q = (await bad.locator('[data-quaternion]').getAttribute('data-quaternion'))!.split(',').map(Number);
    expect(q, 'the euler attribute applies').toBeSameRotation(R_30_20_10, 1e-15);
    for (const id of ['euler', 'axisAngle', 'quat', 'rotvec', 'matrix'] as const) await expect(panelForm(bad, id)).toBeVisible();
    await expect(distanceText(bad), 'no target, no distance').toHaveCount(0);
    await test.step('a good target set later: the exercise works, and the notice says only what is still wrong', async () => {
      await bad.evaluate((el) => el.setAttribute('target', '1,0,0,0'));
      await expect(notice).not.toContainText('The target');
      await expect(notice).toContainText('tol');
      await expectDistance(bad, bad.locator('[data-quaternion]'), degreesBetween(R_30_20_10, IDENTITY), 2);
    });
  });
});
