/**
 * Switching a convention never changes the rotation: for every Euler sequence, quaternion order, matrix meaning,
 * unit and preset, data-quaternion stays the same string (bit for bit), and the forms re-express the rotation in
 * the new convention (checked by composing the copied full-precision values by hand, tests/e2e/support).
 */

import type { Page } from '@playwright/test';
import {
  EULER_FIELDS,
  MATRIX_FIELDS,
  SEQUENCES,
  allowClipboard,
  copyFormValues,
  fieldLabels,
  fieldOrder,
  input,
  panelForm,
  panelSnapshot,
  radio,
  select,
  sequenceQuat,
} from './support/conventions';
import { cubeView, expect, readQuaternion, test } from './support/fixtures';
import { DEG, rotationDistance } from '../support/rotation';

/**
 * Rotations to switch at: a general one, and a quarter turn about y, which is gimbal lock for exactly the Tait–Bryan
 * sequences with y in the middle (θ = 90°) and the proper ones that start and end with y (θ = 0), and has few distinct
 * angle triples (0, 90°, 0 and the like).
 */
const ROTATIONS: readonly { title: string; link: string; locked: readonly string[]; distinct: number }[] = [
  { title: 'a general rotation', link: '#euler=12.345,-67.89,101.1', locked: [], distinct: 24 },
  { title: 'a quarter turn about y', link: '#q=0.7071067811865476,0,0.7071067811865476,0', locked: ['xyz', 'zyx', 'XYZ', 'ZYX', 'yxy', 'yzy', 'YXY', 'YZY'], distinct: 5 },
];

async function open(page: Page, link: string): Promise<string> {
  await page.goto(`./${link}`);
  await expect(cubeView(page)).not.toHaveAttribute('data-quaternion', '1,0,0,0');
  await expect(input(page, 'quat.w')).not.toHaveValue('1');
  return (await cubeView(page).getAttribute('data-quaternion'))!;
}

async function expectUnchanged(page: Page, held: string): Promise<void> {
  await expect(cubeView(page), 'the rotation is unchanged, bit for bit').toHaveAttribute('data-quaternion', held);
}

test.describe('switching settings keeps the rotation bit for bit', () => {
  test.beforeEach(async ({ context, baseURL }) => allowClipboard(context, baseURL));

  test('the sequence choice offers exactly the 24 sequences, xyz (the seed\'s) first and chosen', async ({ page }) => {
    await page.goto('./');
    const sequence = select(page, 'euler.sequence');
    await expect(sequence).toHaveValue('xyz');
    const options = await sequence.locator('option').evaluateAll((all) => all.map((o) => [(o as HTMLOptionElement).value, o.textContent ?? '']));
    expect(options.map(([value]) => value).sort()).toEqual([...SEQUENCES].sort());
    expect(options[0]![0]).toBe('xyz');
    // Each option says what it is in words.
    const zyx = options.find(([value]) => value === 'ZYX')![1];
    expect(zyx).toContain('ZYX intrinsic');
    expect(zyx).toContain('yaw, pitch, roll');
    expect(zyx).toContain('the same as xyz extrinsic with the angles reversed');
  });

  for (const { title, link, locked, distinct } of ROTATIONS) {
    test(`${title}: every one of the 24 sequences re-expresses it, and the rotation stays`, async ({ page }) => {
      test.slow(); // 24 sequences, each copied
      const held = await open(page, link);
      const q = await readQuaternion(cubeView(page));
      const seen = new Set<string>();
      for (const sequence of SEQUENCES) {
        await select(page, 'euler.sequence').selectOption(sequence);
        const intrinsic = sequence === sequence.toUpperCase();
        const [a, b, c] = sequence.toLowerCase();
        const primes = intrinsic ? ['', '′', '″'] : ['', '', ''];
        // The labels name the axis of each angle; the equation and the words follow the sequence.
        await expect
          .poll(() => fieldLabels(page, 'euler'))
          .toEqual([
            expect.stringMatching(new RegExp(`^1st: . about ${a}${primes[0]} \\(°\\)$`)),
            expect.stringMatching(new RegExp(`^2nd: . about ${b}${primes[1]} \\(°\\)$`)),
            expect.stringMatching(new RegExp(`^3rd: . about ${c}${primes[2]} \\(°\\)$`)),
          ]);
        const factors = [a, b, c].map((axis) => `R${axis}\\(.\\)`);
        const equation = `R = ${(intrinsic ? factors : factors.reverse()).join('·')}`;
        await expect(panelForm(page, 'euler').locator('p.convention')).toHaveText(new RegExp(`^${equation}:`));
        await expect(panelForm(page, 'euler').locator('p.convention')).toContainText(intrinsic ? 'about the turned (body) axes' : 'about the fixed axes');
        await expectUnchanged(page, held);

        // The angles shown (copied at full precision) compose, by hand, to the rotation held.
        const angles = await copyFormValues(page, 'euler');
        expect(rotationDistance(sequenceQuat(sequence, angles), q), `${sequence} ${angles.join(', ')}`).toBeLessThanOrEqual(1e-15);
        for (const [i, name] of EULER_FIELDS.entries()) await expect(input(page, name)).toHaveValue(String(Number(angles[i]!.toFixed(6))));
        seen.add(angles.map((v) => v.toFixed(6)).join());

        // The gimbal-lock notice follows the sequence; the second solution is always there.
        const lock = panelForm(page, 'euler').getByText(/^Gimbal lock:/);
        if (locked.includes(sequence)) await expect(lock).toBeVisible();
        else await expect(lock).toBeHidden();
        await expect(panelForm(page, 'euler').getByText(/^Second solution \(same rotation\):/)).toBeVisible();

        // Applying what is shown changes nothing.
        await input(page, 'euler.psi').press('Enter');
        await expectUnchanged(page, held);
      }
      // The fields really changed with the sequence.
      expect(seen.size).toBe(distinct);
    });
  }

  test('the quaternion order re-lays the fields out as x, y, z, w, each name still bound to its component', async ({ page }) => {
    const held = await open(page, ROTATIONS[0]!.link);
    const before = await panelSnapshot(page);
    await expect.poll(() => fieldOrder(page, 'quat')).toEqual(['quat.w', 'quat.x', 'quat.y', 'quat.z']);

    await radio(page, 'quat.order', 'xyzw').check();
    await expect.poll(() => fieldOrder(page, 'quat')).toEqual(['quat.x', 'quat.y', 'quat.z', 'quat.w']);
    await expect.poll(() => fieldLabels(page, 'quat')).toEqual(['x', 'y', 'z', 'w (scalar)']);
    await expect(panelForm(page, 'quat').locator('p.convention')).toContainText('scalar last: (x, y, z, w)');
    await expectUnchanged(page, held);
    for (const name of ['quat.w', 'quat.x', 'quat.y', 'quat.z']) await expect(input(page, name)).toHaveValue(before.values[name]!);
    // Copy gives them in the order shown.
    const [w, x, y, z] = held.split(',').map(Number);
    expect(await copyFormValues(page, 'quat')).toEqual([x, y, z, w]);

    await radio(page, 'quat.order', 'wxyz').check();
    await expect.poll(() => fieldOrder(page, 'quat')).toEqual(['quat.w', 'quat.x', 'quat.y', 'quat.z']);
    expect(await copyFormValues(page, 'quat')).toEqual([w, x, y, z]);
    await expectUnchanged(page, held);
  });

  test('the matrix meaning shows Rᵀ for passive and R for active', async ({ page }) => {
    const held = await open(page, ROTATIONS[0]!.link);
    const active = await copyFormValues(page, 'matrix');
    await radio(page, 'matrix.meaning', 'passive').check();
    await expect(panelForm(page, 'matrix').locator('p.convention')).toContainText('Shown: the DCM Rᵀ');
    const transposed = [0, 3, 6, 1, 4, 7, 2, 5, 8].map((k) => active[k]!);
    await expect.poll(() => copyFormValues(page, 'matrix')).toEqual(transposed);
    for (const [i, name] of MATRIX_FIELDS.entries()) await expect(input(page, name)).toHaveValue(String(Number(transposed[i]!.toFixed(6))));
    await expectUnchanged(page, held);
    await input(page, 'matrix.r11').press('Enter');
    await expectUnchanged(page, held);

    await radio(page, 'matrix.meaning', 'active').check();
    await expect(panelForm(page, 'matrix').locator('p.convention')).toContainText('Shown: R, row i, column j');
    await expect.poll(() => copyFormValues(page, 'matrix')).toEqual(active);
    await expectUnchanged(page, held);
  });

  test('the unit shows the Euler angles and the axis angle in radians or degrees; the rotation vector stays in radians', async ({ page }) => {
    const held = await open(page, ROTATIONS[0]!.link);
    const eulerDeg = await copyFormValues(page, 'euler');
    const axisAngleDeg = await copyFormValues(page, 'axisAngle');
    const rotvec = await copyFormValues(page, 'rotvec');

    await radio(page, 'units', 'rad').check();
    await expect.poll(() => fieldLabels(page, 'euler')).toEqual([
      expect.stringMatching(/\(rad\)$/),
      expect.stringMatching(/\(rad\)$/),
      expect.stringMatching(/\(rad\)$/),
    ]);
    await expect.poll(() => fieldLabels(page, 'axisAngle').then((labels) => labels[3])).toBe('Angle (rad)');
    await expectUnchanged(page, held);
    const eulerRad = await copyFormValues(page, 'euler');
    eulerRad.forEach((v, i) => expect(Math.abs(v - eulerDeg[i]! * DEG)).toBeLessThanOrEqual(4e-16 * Math.max(1, Math.abs(v))));
    const axisAngleRad = await copyFormValues(page, 'axisAngle');
    expect(axisAngleRad.slice(0, 3)).toEqual(axisAngleDeg.slice(0, 3));
    expect(Math.abs(axisAngleRad[3]! - axisAngleDeg[3]! * DEG)).toBeLessThanOrEqual(4e-16 * axisAngleRad[3]!);
    expect(await copyFormValues(page, 'rotvec')).toEqual(rotvec);

    await radio(page, 'units', 'deg').check();
    await expect.poll(() => copyFormValues(page, 'euler')).toEqual(eulerDeg);
    await expectUnchanged(page, held);
  });

  // Each preset, as its tool documents it (the sources are cited in src/text/conventions.ts).
  const PRESETS = [
    { id: 'arcball', settings: { 'euler.sequence': 'xyz', units: 'deg', 'quat.order': 'wxyz', 'matrix.meaning': 'active' } },
    { id: 'threejs', settings: { 'euler.sequence': 'XYZ', units: 'rad', 'quat.order': 'xyzw', 'matrix.meaning': 'active' } },
    { id: 'ros', settings: { 'euler.sequence': 'xyz', units: 'rad', 'quat.order': 'xyzw', 'matrix.meaning': 'active' } },
    { id: 'aerospace', settings: { 'euler.sequence': 'ZYX', units: 'rad', 'quat.order': 'wxyz', 'matrix.meaning': 'passive' } },
    { id: 'unity', settings: { 'euler.sequence': 'zxy', units: 'deg', 'quat.order': 'xyzw', 'matrix.meaning': 'active' } },
    { id: 'mechanics', settings: { 'euler.sequence': 'ZXZ', units: 'deg', 'quat.order': 'wxyz', 'matrix.meaning': 'active' } },
  ] as const;

  test('every preset sets its four settings, re-expresses the rotation and keeps it', async ({ page }) => {
    const held = await open(page, ROTATIONS[0]!.link);
    const q = await readQuaternion(cubeView(page));
    const preset = select(page, 'conventions.preset');
    await expect(preset).toHaveValue('arcball');
    const offered = await preset.locator('option').evaluateAll((all) => all.map((o) => (o as HTMLOptionElement).value));
    expect(offered).toEqual(['custom', ...PRESETS.map((p) => p.id)]);

    for (const { id, settings } of [...PRESETS].reverse()) {
      await preset.selectOption(id);
      await expect.poll(async () => (await panelSnapshot(page)).settings).toEqual({
        'conventions.preset': id,
        'code.target': 'scipy',
        ...settings,
      });
      await expectUnchanged(page, held);
      const angles = await copyFormValues(page, 'euler');
      const degrees = settings.units === 'rad' ? angles.map((a) => a / DEG) : angles;
      expect(rotationDistance(sequenceQuat(settings['euler.sequence'], degrees), q)).toBeLessThanOrEqual(1e-15);
    }
  });

  test('changing one setting of a preset makes it custom; setting them back finds the preset again', async ({ page }) => {
    const held = await open(page, ROTATIONS[0]!.link);
    const preset = select(page, 'conventions.preset');
    await preset.selectOption('threejs');
    await radio(page, 'units', 'deg').check();
    await expect(preset).toHaveValue('custom');
    await radio(page, 'units', 'rad').check();
    await expect(preset).toHaveValue('threejs');
    await expectUnchanged(page, held);
  });

  test('a tour of every setting and back to the defaults shows exactly what was shown before', async ({ page }) => {
    const held = await open(page, ROTATIONS[0]!.link);
    const before = await panelSnapshot(page);
    for (const sequence of ['ZXZ', 'yzx', 'XZY']) await select(page, 'euler.sequence').selectOption(sequence);
    await radio(page, 'quat.order', 'xyzw').check();
    await radio(page, 'matrix.meaning', 'passive').check();
    await radio(page, 'units', 'rad').check();
    await select(page, 'conventions.preset').selectOption('unity');
    await select(page, 'conventions.preset').selectOption('aerospace');
    await expect(input(page, 'matrix.r12')).not.toHaveValue(before.values['matrix.r12']!);
    await expectUnchanged(page, held);

    await select(page, 'conventions.preset').selectOption('arcball');
    await expect.poll(() => panelSnapshot(page)).toEqual(before);
    await expectUnchanged(page, held);
  });
});
