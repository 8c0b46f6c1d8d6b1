/**
 * An engineer arrives with numbers from another library and enters them in that library's convention: three.js Euler
 * angles, a ROS quaternion (x, y, z, w), a NumPy or MATLAB matrix, MATLAB's passive DCM. The expected rotations are
 * worked out in this process, by three.js itself or by hand (tests/support), never by the app.
 */

import type { Page } from '@playwright/test';
import { Euler, Quaternion } from 'three';
import { openApp } from './support/app';
import {
  EULER_FIELDS,
  MATRIX_FIELDS,
  allowClipboard,
  fieldLabels,
  fieldOrder,
  input,
  panelForm,
  pasteInto,
  radio,
  select,
  type FormName,
} from './support/conventions';
import { cubeView, expect, readQuaternion, test } from './support/fixtures';
import { angle2dcm, matlabFormatShort, matlabLiteral } from '../support/matlab';
import { DEG, eulerMatrix, hamilton, quatAbout, shown, type Mat9, type Quat4 } from '../support/rotation';

/** Waits until the app holds `expected` (±), to within `tolerance` per component. */
async function expectRotation(page: Page, expected: readonly number[], tolerance: number): Promise<void> {
  await expect.poll(() => readQuaternion(cubeView(page))).toBeSameRotation(expected, tolerance);
}

async function expectValues(page: Page, names: readonly string[], values: readonly string[]): Promise<void> {
  for (const [i, name] of names.entries()) await expect(input(page, name)).toHaveValue(values[i]!);
}

async function apply(page: Page, id: FormName): Promise<void> {
  await panelForm(page, id).getByRole('button', { name: 'Apply' }).click();
}

/** three.js's own quaternion for Euler(x, y, z, order), angles in degrees, as [w, x, y, z]. */
function threeQuaternion(xDeg: number, yDeg: number, zDeg: number, order: 'XYZ' | 'YXZ' | 'ZXY' | 'ZYX' | 'YZX' | 'XZY'): Quat4 {
  const q = new Quaternion().setFromEuler(new Euler(xDeg * DEG, yDeg * DEG, zDeg * DEG, order));
  return [q.w, q.x, q.y, q.z];
}

/** R = Rz(30°)·Ry(20°)·Rx(10°): yaw 30°, pitch 20°, roll 10° (ROS's fixed-axis roll, pitch, yaw; aerospace's ZYX). */
const YAW_PITCH_ROLL: Quat4 = hamilton(quatAbout([0, 0, 1], 30), hamilton(quatAbout([0, 1, 0], 20), quatAbout([1, 0, 0], 10)));
const YAW_PITCH_ROLL_MATRIX: Mat9 = eulerMatrix(10, 20, 30);

test.describe('three.js Euler angles', () => {
  test("XYZ (10°, 20°, 30°) typed with the sequence 'XYZ' gives three.js's own quaternion", async ({ page }) => {
    await openApp(page);
    const euler = panelForm(page, 'euler');
    await select(euler, 'euler.sequence').selectOption('XYZ');
    await expect.poll(() => fieldLabels(page, 'euler')).toEqual(['1st: φ about x (°)', '2nd: θ about y′ (°)', '3rd: ψ about z″ (°)']);
    await expect(euler.getByText('R = Rx(φ)·Ry(θ)·Rz(ψ)')).toContainText('about the turned (body) axes');

    for (const [i, value] of ['10', '20', '30'].entries()) await input(page, EULER_FIELDS[i]!).fill(value);
    await apply(page, 'euler');

    const expected = threeQuaternion(10, 20, 30, 'XYZ');
    await expectRotation(page, expected, 1e-15);
    await expectValues(page, EULER_FIELDS, ['10', '20', '30']);
    // The quaternion form in three.js's order shows three.js's numbers in the order three.js prints them.
    await radio(page, 'quat.order', 'xyzw').check();
    const [w, x, y, z] = expected;
    await expectValues(page, ['quat.x', 'quat.y', 'quat.z', 'quat.w'], [x, y, z, w].map(shown));
    await expect.poll(() => fieldOrder(page, 'quat')).toEqual(['quat.x', 'quat.y', 'quat.z', 'quat.w']);
  });

  test("typed first and the sequence chosen after, the typed numbers are read in 'XYZ' (they are kept, not replaced)", async ({ page }) => {
    await openApp(page);
    for (const [i, value] of ['10', '20', '30'].entries()) await input(page, EULER_FIELDS[i]!).fill(value);
    await select(page, 'euler.sequence').selectOption('XYZ');
    await expect.poll(() => fieldLabels(page, 'euler')).toEqual(['1st: φ about x (°)', '2nd: θ about y′ (°)', '3rd: ψ about z″ (°)']);
    await expectValues(page, EULER_FIELDS, ['10', '20', '30']);
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
    await apply(page, 'euler');
    await expectRotation(page, threeQuaternion(10, 20, 30, 'XYZ'), 1e-15);
  });

  test('the seed\'s sequence xyz gives another rotation for the same numbers (the silent mistake this feature ends)', async ({ page }) => {
    await openApp(page);
    for (const [i, value] of ['10', '20', '30'].entries()) await input(page, EULER_FIELDS[i]!).fill(value);
    await apply(page, 'euler');
    // xyz about the fixed axes is three.js's 'ZYX' with the same angle about each axis, not its 'XYZ'.
    await expectRotation(page, threeQuaternion(10, 20, 30, 'ZYX'), 1e-15);
    const q = await readQuaternion(cubeView(page));
    expect(q).not.toBeSameRotation(threeQuaternion(10, 20, 30, 'XYZ'), 1e-3);
  });

  // three.js's six orders are intrinsic; each equals the extrinsic sequence with the letters reversed.
  for (const order of ['XYZ', 'YXZ', 'ZXY', 'ZYX', 'YZX', 'XZY'] as const) {
    const byAxis = { X: 10, Y: 20, Z: 30 } as const;
    const extrinsic = [...order].reverse().join('').toLowerCase();
    test(`Euler(10°, 20°, 30°, '${order}') is '${order}' with the angles in letter order, and '${extrinsic}' with them reversed`, async ({ page }) => {
      await openApp(page);
      const expected = threeQuaternion(10, 20, 30, order);
      for (const sequence of [order, extrinsic]) {
        const letters = [...sequence.toUpperCase()] as ('X' | 'Y' | 'Z')[];
        await select(page, 'euler.sequence').selectOption(sequence);
        for (const [i, letter] of letters.entries()) await input(page, EULER_FIELDS[i]!).fill(String(byAxis[letter]));
        await apply(page, 'euler');
        await expectRotation(page, expected, 1e-15);
        await expectValues(page, EULER_FIELDS, letters.map((letter) => String(byAxis[letter])));
        await page.getByRole('button', { name: 'Reset' }).click();
        await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
      }
    });
  }
});

test.describe("Unity's Quaternion.Euler", () => {
  test('Quaternion.Euler(10, 20, 30) entered with the Unity preset (zxy: z, x, y = 30, 10, 20) gives its quaternion', async ({ page }) => {
    // docs.unity3d.com ScriptReference Quaternion.Euler: "rotates z degrees around the z axis, x degrees around the x
    // axis, and y degrees around the y axis; applied in that order": R = Ry(y)·Rx(x)·Rz(z). Unity's axes are
    // left-handed, but its quaternion formulas are the same, so the numbers carry over as they are.
    const expected = hamilton(quatAbout([0, 1, 0], 20), hamilton(quatAbout([1, 0, 0], 10), quatAbout([0, 0, 1], 30)));
    await openApp(page);
    await select(page, 'conventions.preset').selectOption('unity');
    await expect.poll(() => fieldLabels(page, 'euler')).toEqual(['1st: ψ about z (°)', '2nd: φ about x (°)', '3rd: θ about y (°)']);
    for (const [i, value] of ['30', '10', '20'].entries()) await input(page, EULER_FIELDS[i]!).fill(value);
    await apply(page, 'euler');
    await expectRotation(page, expected, 1e-15);
    const [w, x, y, z] = expected;
    await expectValues(page, ['quat.x', 'quat.y', 'quat.z', 'quat.w'], [x, y, z, w].map(shown));
    await expect.poll(() => fieldOrder(page, 'quat')).toEqual(['quat.x', 'quat.y', 'quat.z', 'quat.w']);
  });
});

test.describe('a ROS quaternion (x, y, z, w), pasted', () => {
  test.beforeEach(async ({ context, baseURL }) => allowClipboard(context, baseURL));

  const [w, x, y, z] = YAW_PITCH_ROLL;
  // As `ros2 topic echo` prints a geometry_msgs/msg/Quaternion, and as a Python list of its fields.
  const pastes = {
    'ros2 topic echo': `x: ${x}\ny: ${y}\nz: ${z}\nw: ${w}\n`,
    'a Python list': `[${x}, ${y}, ${z}, ${w}]`,
  };
  for (const [source, text] of Object.entries(pastes)) {
    test(`from ${source}, in the order x, y, z, w, gives the rotation once applied`, async ({ page }) => {
      await openApp(page);
      await radio(page, 'quat.order', 'xyzw').check();
      await expect.poll(() => fieldLabels(page, 'quat')).toEqual(['x', 'y', 'z', 'w (scalar)']);

      await pasteInto(page, input(page, 'quat.x'), text);
      // Filled in the order shown, exactly as pasted, and not applied yet.
      await expectValues(page, ['quat.x', 'quat.y', 'quat.z', 'quat.w'], [x, y, z, w].map(String));
      await expect(panelForm(page, 'quat').getByRole('status')).toContainText('press Apply');
      await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');

      await input(page, 'quat.w').press('Enter');
      await expectRotation(page, YAW_PITCH_ROLL, 1e-15);
      // ROS's roll, pitch, yaw (fixed axes x, y, z, radians) read back from the ROS preset.
      await select(page, 'conventions.preset').selectOption('ros');
      await expectValues(page, EULER_FIELDS, [10, 20, 30].map((d) => shown(d * DEG)));
    });
  }

  test('pasted in the wrong order (w first) it is another rotation: the order setting is what makes it right', async ({ page }) => {
    await openApp(page);
    await pasteInto(page, input(page, 'quat.w'), pastes['a Python list']);
    await input(page, 'quat.w').press('Enter');
    await expect(cubeView(page)).not.toHaveAttribute('data-quaternion', '1,0,0,0');
    const q = await readQuaternion(cubeView(page));
    expect(q).toBeSameRotation([x, y, z, w], 1e-15);
    expect(q).not.toBeSameRotation(YAW_PITCH_ROLL, 1e-3);
  });
});

test.describe('pasting the wrong count of numbers', () => {
  test.beforeEach(async ({ context, baseURL }) => allowClipboard(context, baseURL));

  const cases: { id: FormName; into: string; text: string; count: number; takes: number }[] = [
    { id: 'quat', into: 'quat.x', text: '[0.1, 0.2, 0.3]', count: 3, takes: 4 },
    { id: 'euler', into: 'euler.theta', text: '1 2 3 4 5 6 7 8 9', count: 9, takes: 3 },
    { id: 'matrix', into: 'matrix.r22', text: '[[0.1, 0.2, 0.3], [0.4, 0.5, 0.6]]', count: 6, takes: 9 },
    { id: 'axisAngle', into: 'axisAngle.angle', text: '0, 0, 1', count: 3, takes: 4 },
    { id: 'rotvec', into: 'rotvec.y', text: '0.1, 0.2', count: 2, takes: 3 },
  ];
  for (const { id, into, text, count, takes } of cases) {
    test(`${count} numbers into the ${id} form (it takes ${takes}) give its alert and fill nothing`, async ({ page }) => {
      await openApp(page);
      const before = await panelForm(page, id).locator('input[type="text"]').evaluateAll((all) => all.map((i) => (i as HTMLInputElement).value));
      await pasteInto(page, input(page, into), text);
      const alert = panelForm(page, id).getByRole('alert');
      await expect(alert).toContainText(`has ${count} numbers`);
      await expect(alert).toContainText(`takes ${takes}`);
      await expect(alert).toContainText('nothing was filled in');
      await expect
        .poll(() => panelForm(page, id).locator('input[type="text"]').evaluateAll((all) => all.map((i) => (i as HTMLInputElement).value)))
        .toEqual(before);
      await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
    });
  }

  test('one number is an ordinary paste into that field (so the paste above really was refused)', async ({ page }) => {
    await openApp(page);
    await input(page, 'quat.x').fill('');
    await pasteInto(page, input(page, 'quat.x'), '0.25');
    await expect(input(page, 'quat.x')).toHaveValue('0.25');
    await expect(panelForm(page, 'quat').getByRole('alert')).toBeHidden();
  });

  test('a right paste after a wrong one clears the alert and fills the form', async ({ page }) => {
    await openApp(page);
    await pasteInto(page, input(page, 'quat.x'), '1, 2, 3');
    await expect(panelForm(page, 'quat').getByRole('alert')).toBeVisible();
    await pasteInto(page, input(page, 'quat.x'), '0.5, 0.5, 0.5, 0.5');
    await expect(panelForm(page, 'quat').getByRole('alert')).toBeHidden();
    await expectValues(page, ['quat.w', 'quat.x', 'quat.y', 'quat.z'], ['0.5', '0.5', '0.5', '0.5']);
  });
});

test.describe('a NumPy or MATLAB matrix, pasted', () => {
  test.beforeEach(async ({ context, baseURL }) => allowClipboard(context, baseURL));

  const m = YAW_PITCH_ROLL_MATRIX;
  const rows = [0, 1, 2].map((i) => m.slice(3 * i, 3 * i + 3));
  const pastes = {
    "NumPy's [[a, b, c], [d, e, f], [g, h, i]]": `[${rows.map((row) => `[${row.join(', ')}]`).join(', ')}]`,
    "MATLAB's [a b c; d e f; g h i]": matlabLiteral(m),
  };
  for (const [source, text] of Object.entries(pastes)) {
    test(`${source} fills the matrix row by row, and applies as R = Rz(30°)·Ry(20°)·Rx(10°)`, async ({ page }) => {
      await openApp(page);
      await pasteInto(page, input(page, 'matrix.r23'), text);
      await expectValues(page, MATRIX_FIELDS, m.map(String));
      await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
      await apply(page, 'matrix');
      await expectRotation(page, YAW_PITCH_ROLL, 1e-15);
      await expectValues(page, EULER_FIELDS, ['10', '20', '30']);
    });
  }
});

test.describe("MATLAB's passive DCM from angle2dcm", () => {
  const [yaw, pitch, roll] = [30 * DEG, 20 * DEG, 10 * DEG];
  const dcm = angle2dcm(yaw, pitch, roll); // 'ZYX', radians, as MATLAB takes them

  test('the hand-written angle2dcm reproduces the example in its documentation', () => {
    // mathworks.com/help/aerotbx/ug/angle2dcm.html: dcm = angle2dcm(0.7854, 0.1, 0), shown to 4 decimals.
    const documented = [0.7036, 0.7036, -0.0998, -0.7071, 0.7071, 0, 0.0706, 0.0706, 0.995];
    angle2dcm(0.7854, 0.1, 0).forEach((v, i) => expect(Math.abs(v - documented[i]!)).toBeLessThanOrEqual(0.5e-4 + 1e-12));
    // And the YXZ example there: angle2dcm(0.1, 0, 0.7854, 'YXZ') (pitch, roll, yaw).
    const documentedYXZ = [0.7036, 0.7071, -0.0706, -0.7036, 0.7071, 0.0706, 0.0998, 0, 0.995];
    angle2dcm(0.1, 0, 0.7854, 'YXZ').forEach((v, i) => expect(Math.abs(v - documentedYXZ[i]!)).toBeLessThanOrEqual(0.5e-4 + 1e-12));
  });

  test('angle2dcm(30°, 20°, 10°) entered as passive is yaw 30°, pitch 20°, roll 10°, and the ZYX Euler form shows 30, 20, 10', async ({ page }) => {
    await openApp(page);
    await radio(page, 'matrix.meaning', 'passive').check();
    await expect(panelForm(page, 'matrix').getByText('Shown: the DCM Rᵀ')).toBeVisible();
    await select(page, 'euler.sequence').selectOption('ZYX');

    for (const [i, name] of MATRIX_FIELDS.entries()) await input(page, name).fill(String(dcm[i]));
    await apply(page, 'matrix');

    // The DCM is Rᵀ for the active R = Rz(yaw)·Ry(pitch)·Rx(roll).
    await expectRotation(page, YAW_PITCH_ROLL, 1e-15);
    await expect.poll(() => fieldLabels(page, 'euler')).toEqual(['1st: ψ about z (°)', '2nd: θ about y′ (°)', '3rd: φ about x″ (°)']);
    await expectValues(page, EULER_FIELDS, ['30', '20', '10']);
    await expectValues(page, MATRIX_FIELDS, dcm.map(shown));
    // The active matrix is its transpose.
    await radio(page, 'matrix.meaning', 'active').check();
    await expectValues(page, MATRIX_FIELDS, [0, 3, 6, 1, 4, 7, 2, 5, 8].map((k) => shown(dcm[k]!)));
  });

  test("the aerospace preset reads the same DCM, and shows yaw, pitch, roll in radians, as MATLAB's dcm2angle gives them", async ({ page }) => {
    await openApp(page);
    await select(page, 'conventions.preset').selectOption('aerospace');
    await expect(radio(page, 'matrix.meaning', 'passive')).toBeChecked();
    await expect(radio(page, 'units', 'rad')).toBeChecked();
    await expect(select(page, 'euler.sequence')).toHaveValue('ZYX');
    for (const [i, name] of MATRIX_FIELDS.entries()) await input(page, name).fill(String(dcm[i]));
    await apply(page, 'matrix');
    await expectRotation(page, YAW_PITCH_ROLL, 1e-15);
    await expectValues(page, EULER_FIELDS, [yaw, pitch, roll].map(shown));
  });

  test("pasted as MATLAB's format short shows it (4 decimals), it is taken as rounded and gives the rotation to 1e-4", async ({ page, context, baseURL }) => {
    await allowClipboard(context, baseURL);
    await openApp(page);
    await radio(page, 'matrix.meaning', 'passive').check();
    await pasteInto(page, input(page, 'matrix.r11'), matlabFormatShort(dcm));
    await expectValues(page, MATRIX_FIELDS, dcm.map((v) => v.toFixed(4)));
    await apply(page, 'matrix');
    await expect(panelForm(page, 'matrix').getByRole('status')).toContainText('Rounded input');
    await expectRotation(page, YAW_PITCH_ROLL, 1e-4);
    await expect.poll(() => readQuaternion(cubeView(page))).not.toBeSameRotation(YAW_PITCH_ROLL, 1e-15);
  });
});
