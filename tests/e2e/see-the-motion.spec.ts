/**
 * Seeing how the cube gets there: Play turns it from the identity along the shortest path, and the Euler steps show
 * the three turns one after another, each about its axis, which is drawn. Time is Playwright's clock: nothing moves
 * until a test lets time pass, so every frame read here is the same on any machine. What the view drew is read from
 * data-shown-quaternion (the rotation of its last frame) and from its pixels; the store's rotation (data-quaternion)
 * never changes.
 *
 * By hand, for the pixels: the camera is 6 units away and ±1.6 units span the smaller side, so a point at distance d
 * in the screen's plane shows d/1.6 R from the centre; the cube reaches at most 0.866 units from its centre.
 */

import type { Page } from '@playwright/test';
import { cubeCanvas } from './support/app';
import { colourIn, coloursAround, projectToR } from './support/canvas';
import { cubeView, expect, test } from './support/fixtures';
import { axisAngleOf, frameCount, installClockAndFrameCounter, letTimePass, readShownQuaternion } from './support/motion';
import { isViolet, lead, picture } from './support/pixels';
import { hamilton, quatAbout, rotationDistance, type Quat4 } from '../support/rotation';

const X = [1, 0, 0] as const;
const Y = [0, 1, 0] as const;
const Z = [0, 0, 1] as const;
const conjugate = (q: Quat4): Quat4 => [q[0], -q[1], -q[2], -q[3]];

/** Opens the app at `fragment` with the clock installed, and lets its first frame be drawn. */
async function openAt(page: Page, fragment: string): Promise<void> {
  await installClockAndFrameCounter(page);
  await page.goto(`./${fragment}`);
  await expect(cubeView(page)).toHaveAttribute('data-quaternion', /,/);
  await letTimePass(page, 100);
}

async function shown(page: Page): Promise<Quat4> {
  const q = await readShownQuaternion(cubeView(page));
  expect(q, 'data-shown-quaternion').toBeDefined();
  return q!;
}

const playButton = (page: Page) => page.getByRole('button', { name: 'Play', exact: true });
const stepButton = (page: Page, name: 'Euler steps' | 'Next step' | 'Previous step' | 'Play steps' | 'Close steps') =>
  page.getByRole('button', { name, exact: true });

/** The direction of the vector part of q ⊗ p*: the axis of the turn from p to q, as the fixed frame sees it. */
function turnAxis(q: Quat4, p: Quat4): [number, number, number] {
  return axisAngleOf(hamilton(q, conjugate(p))).axis;
}
const distance = (a: readonly number[], b: readonly number[]) => Math.hypot(...a.map((v, i) => v - b[i]!));

test.describe('Play', () => {
  test('each frame turns about the rotation’s own axis, by an angle growing at constant speed; the store never changes', async ({ page }) => {
    // 120° about (1, 2, 2)/3: Play takes 1.5 s, so 160 ms (10 frames) turn it 120° · 160/1500 = 12.8° further.
    await openAt(page, '#axisAngle=1,2,2,120');
    const view = cubeView(page);
    const stored = await view.getAttribute('data-quaternion');
    const axis = [1 / 3, 2 / 3, 2 / 3] as const;
    await playButton(page).click();
    const angles: number[] = [];
    for (let i = 0; i < 8; i++) {
      await letTimePass(page, 160);
      await expect(view).toHaveAttribute('data-animating', 'true');
      const frame = axisAngleOf(await shown(page));
      expect(distance(frame.axis, axis), `frame ${i}: axis (${frame.axis.join(', ')})`).toBeLessThan(1e-12);
      angles.push(frame.angleDeg);
      expect(await view.getAttribute('data-quaternion'), 'the store keeps its rotation').toBe(stored);
    }
    for (let i = 1; i < angles.length; i++) expect(angles[i]! - angles[i - 1]!, `from frame ${i - 1} to ${i}`).toBeCloseTo(12.8, 6);
    expect(angles.at(-1)!).toBeLessThan(120);

    await letTimePass(page, 1000);
    await expect(view).not.toHaveAttribute('data-animating');
    await expect(view).not.toHaveAttribute('data-shown-quaternion');
    expect(await view.getAttribute('data-quaternion')).toBe(stored);
  });

  test('the axis is drawn through the cube and the angle swept so far as an arc about it, while it plays', async ({ page }) => {
    // 90° about z, which points at the viewer: the axis shows end-on at the centre, and the arc (radius 1) lies in
    // the screen's plane on the circle of 1/1.6 = 0.625 R.
    await openAt(page, '#axisAngle=0,0,1,90');
    const surface = cubeCanvas(page);
    const violetDegrees = async () => coloursAround(await picture(surface), 0.625).filter(([, c]) => isViolet(c)).length;
    expect(await violetDegrees(), 'before Play').toBe(0);

    await playButton(page).click();
    await letTimePass(page, 750);
    const half = axisAngleOf(await shown(page)).angleDeg;
    expect(half).toBeGreaterThan(30);
    expect(half).toBeLessThan(60);
    const p = await picture(surface);
    expect(isViolet(colourIn(p, 0, 0, 2)), 'the axis’ arrowhead, end-on at the centre').toBe(true);
    // The arc spans the angle drawn (give or take its arrowhead's tip and the spokes' width).
    expect(Math.abs((await violetDegrees()) - half), `violet degrees of the circle against ${half}°`).toBeLessThanOrEqual(5);

    await letTimePass(page, 300);
    const later = axisAngleOf(await shown(page)).angleDeg;
    expect(later).toBeGreaterThan(half + 10);
    expect(Math.abs((await violetDegrees()) - later)).toBeLessThanOrEqual(5);

    // Done: the store's rotation again, and (show.axis being off) no axis.
    await letTimePass(page, 1000);
    await expect(cubeView(page)).not.toHaveAttribute('data-shown-quaternion');
    expect(await violetDegrees(), 'after Play').toBe(0);
  });

  test('Escape stops it where it is; the store’s rotation is drawn again', async ({ page }) => {
    await openAt(page, '#axisAngle=0,1,0,150');
    const stored = await cubeView(page).getAttribute('data-quaternion');
    await playButton(page).click();
    await letTimePass(page, 400);
    await expect(cubeView(page)).toHaveAttribute('data-animating', 'true');
    await page.keyboard.press('Escape');
    await letTimePass(page, 50);
    await expect(cubeView(page)).not.toHaveAttribute('data-animating');
    await expect(cubeView(page)).not.toHaveAttribute('data-shown-quaternion');
    expect(await cubeView(page).getAttribute('data-quaternion')).toBe(stored);
  });
});

test.describe('Euler steps', () => {
  /** Opens the steps and checks every stage, and every frame of each turn, against `stages` (by hand). */
  async function stepThrough(page: Page, stages: readonly Quat4[], turnAxes: readonly (readonly number[])[]): Promise<void> {
    const view = cubeView(page);
    await stepButton(page, 'Euler steps').click();
    await letTimePass(page, 50);
    expect(await shown(page), 'stage 0 is the identity').toBeSameRotation([1, 0, 0, 0], 0);
    for (let k = 1; k <= 3; k++) {
      await stepButton(page, 'Next step').click();
      await letTimePass(page, 400); // partway through the turn
      await expect(view).toHaveAttribute('data-animating', 'true');
      const during = await shown(page);
      expect(rotationDistance(during, stages[k - 1]!), `step ${k} has begun`).toBeGreaterThan(1e-3);
      expect(rotationDistance(during, stages[k]!), `step ${k} is not done`).toBeGreaterThan(1e-3);
      expect(distance(turnAxis(during, stages[k - 1]!), turnAxes[k - 1]!), `step ${k} turns about its axis`).toBeLessThan(1e-9);
      await letTimePass(page, 800);
      await expect(view).not.toHaveAttribute('data-animating');
      expect(await shown(page), `stage ${k}, held`).toBeSameRotation(stages[k]!, 1e-12);
    }
    // Stage 3 is the rotation itself; Previous step goes back at once, without turning.
    const [w, x, y, z] = (await view.getAttribute('data-quaternion'))!.split(',').map(Number);
    expect(stages[3]!).toBeSameRotation([w!, x!, y!, z!], 1e-12);
    await stepButton(page, 'Previous step').click();
    await letTimePass(page, 50);
    await expect(view).not.toHaveAttribute('data-animating');
    expect(await shown(page), 'back to stage 2').toBeSameRotation(stages[2]!, 1e-12);
    await stepButton(page, 'Close steps').click();
    await letTimePass(page, 50);
    await expect(view).not.toHaveAttribute('data-shown-quaternion');
  }

  test('extrinsic xyz (φ, θ, ψ = 30°, 20°, 10°): Rx(φ), then Ry(θ)·Rx(φ), then R, each turn about a fixed axis', async ({ page }) => {
    await openAt(page, '#euler=30,20,10');
    const s1 = quatAbout(X, 30);
    const s2 = hamilton(quatAbout(Y, 20), s1);
    const s3 = hamilton(quatAbout(Z, 10), s2);
    await stepThrough(page, [[1, 0, 0, 0], s1, s2, s3], [X, Y, Z]);
  });

  test('intrinsic XYZ (α, β, γ = 30°, 20°, 10°): Rx(α), then Rx(α)·Ry(β), then R, each about the cube’s turned axis', async ({ page }) => {
    await openAt(page, '#euler=30,20,10&seq=XYZ');
    const s1 = quatAbout(X, 30);
    const s2 = hamilton(s1, quatAbout(Y, 20));
    const s3 = hamilton(s2, quatAbout(Z, 10));
    // The fixed frame sees turn 2 about Rx(30°)·y = (0, cos 30°, sin 30°), turn 3 about s2·z.
    const yTurned = [0, Math.cos(Math.PI / 6), Math.sin(Math.PI / 6)];
    const zTurned = hamilton(hamilton(s2, [0, 0, 0, 1]), conjugate(s2)).slice(1);
    await stepThrough(page, [[1, 0, 0, 0], s1, s2, s3], [X, yTurned, zTurned]);
  });

  // Both turn 90° about z first, then 20° about y. Fixed: y stays y, and its rod reaches (0, −1.05) → (0, −0.656 R).
  // Turned: Rz(90°) takes y to −x, so the rod lies along x and reaches (−0.656 R, 0). Nothing else is drawn there.
  for (const [sequence, fixed] of [['zyx', true], ['ZYX', false]] as const) {
    test(`the step’s axis is drawn in its letter’s colour: ${sequence}’s second turn is about ${fixed ? 'the fixed y' : 'the cube’s turned y′'}`, async ({ page }) => {
      await openAt(page, `#euler=90,20,0&seq=${sequence}`);
      await stepButton(page, 'Euler steps').click();
      const green = (p: Awaited<ReturnType<typeof picture>>, at: [number, number]) => lead(colourIn(p, at[0], at[1], 1), 'g') > 40;
      const below = projectToR([0, -1.05, 0]);
      const left = projectToR([-1.05, 0, 0]);
      await stepButton(page, 'Next step').click();
      await letTimePass(page, 1200);
      const first = await picture(cubeCanvas(page)); // the turn about z, seen end-on
      expect(green(first, below) || green(first, left), 'stage 1: no green rod yet').toBe(false);
      await stepButton(page, 'Next step').click();
      await letTimePass(page, 1200);
      const second = await picture(cubeCanvas(page));
      expect(green(second, below), 'green below the centre').toBe(fixed);
      expect(green(second, left), 'green left of the centre').toBe(!fixed);
    });
  }
});

test.describe('drawing on demand', () => {
  test('after Play and after Play steps, an idle page asks for no frames', async ({ page }) => {
    await openAt(page, '#euler=30,20,10');
    await playButton(page).click();
    await letTimePass(page, 2000);
    await expect(cubeView(page)).not.toHaveAttribute('data-animating');
    const afterPlay = await frameCount(page);
    expect(afterPlay.pending).toBe(0);
    await letTimePass(page, 2000);
    expect(await frameCount(page)).toEqual(afterPlay);

    await stepButton(page, 'Euler steps').click();
    await stepButton(page, 'Play steps').click();
    await letTimePass(page, 4000);
    await expect(cubeView(page)).not.toHaveAttribute('data-animating');
    await expect(cubeView(page)).toHaveAttribute('data-shown-quaternion', /,/); // stage 3, held
    const afterSteps = await frameCount(page);
    expect(afterSteps.ran).toBeGreaterThan(afterPlay.ran + 100); // it did animate (3 turns of 1 s at 16 ms a frame)
    expect(afterSteps.pending).toBe(0);
    await letTimePass(page, 2000);
    expect(await frameCount(page)).toEqual(afterSteps);
  });
});
