/**
 * Typing a rotation into one form and seeing every other form follow, with the expected numbers worked out by hand.
 */

import { eulerToQuat } from '../../src/math';
import {
  IDENTITY_FIELDS,
  applyForm,
  expectFields,
  expectRotation,
  field,
  fillForm,
  form,
  openApp,
  secondSolution,
  type FieldValues,
} from './support/app';
import { cubeView, expect, test } from './support/fixtures';
import { DEG, eulerMatrix, hamilton, quatAbout, shown } from '../support/rotation';

const S = Math.SQRT1_2;

/** A quarter turn about z: R = Rz(90°). */
const QUARTER_TURN_Z: FieldValues = {
  euler: ['0', '0', '90'],
  axisAngle: ['0', '0', '1', '90'],
  quat: ['0.707107', '0', '0', '0.707107'],
  rotvec: ['0', '0', '1.570796'],
  matrix: ['0', '-1', '0', '1', '0', '0', '0', '0', '1'],
};

/** 120° about (1, 1, 1): x → y → z → x, so the matrix's columns are e2, e3, e1. */
const CYCLIC: FieldValues = {
  euler: ['90', '0', '90'], // Rz(90°)·Rx(90°)
  axisAngle: ['0.57735', '0.57735', '0.57735', '120'], // 1/√3
  quat: ['0.5', '0.5', '0.5', '0.5'], // (cos 60°, sin 60°/√3 · (1, 1, 1))
  rotvec: ['1.2092', '1.2092', '1.2092'], // (2π/3)/√3 = 1.2091996
  matrix: ['0', '0', '1', '1', '0', '0', '0', '1', '0'],
};

/** A quarter turn about x: R = Rx(90°). */
const QUARTER_TURN_X: FieldValues = {
  euler: ['90', '0', '0'],
  axisAngle: ['1', '0', '0', '90'],
  quat: ['0.707107', '0.707107', '0', '0'],
  rotvec: ['1.570796', '0', '0'],
  matrix: ['1', '0', '0', '0', '0', '-1', '0', '1', '0'],
};

/** A quarter turn about y: R = Ry(90°), which is also gimbal lock (θ = 90°, shown with φ = 0). */
const QUARTER_TURN_Y: FieldValues = {
  euler: ['0', '90', '0'],
  axisAngle: ['0', '1', '0', '90'],
  quat: ['0.707107', '0', '0.707107', '0'],
  rotvec: ['0', '1.570796', '0'],
  matrix: ['0', '0', '1', '0', '1', '0', '-1', '0', '0'],
};

/** A half turn about z: diag(−1, −1, 1). */
const HALF_TURN_Z: FieldValues = {
  euler: ['0', '0', '180'],
  axisAngle: ['0', '0', '1', '180'],
  quat: ['0', '0', '0', '1'],
  rotvec: ['0', '0', '3.141593'],
  matrix: ['-1', '0', '0', '0', '-1', '0', '0', '0', '1'],
};

test.beforeEach(async ({ page }) => {
  await openApp(page);
});

test.describe('typing a rotation into one form updates every other form', () => {
  test('Euler angles (0, 0, 90°) are a quarter turn about z', async ({ page }) => {
    await applyForm(page, 'euler', ['0', '0', '90']);
    await expectRotation(page, [S, 0, 0, S], 1e-15);
    await expectFields(page, QUARTER_TURN_Z);
  });

  test('Euler angles (30, 20, 10) show back as typed, and the other forms agree with Rz·Ry·Rx', async ({ page }) => {
    await applyForm(page, 'euler', ['30', '20', '10']);
    await expectFields(page, { euler: ['30', '20', '10'] });
    // R = Rz(10°)·Ry(20°)·Rx(30°), multiplied out here; q = qz ⊗ qy ⊗ qx.
    const q = hamilton(quatAbout([0, 0, 1], 10), hamilton(quatAbout([0, 1, 0], 20), quatAbout([1, 0, 0], 30)));
    await expectRotation(page, q, 1e-12);
    // The math core agrees with the hand-written product to rounding.
    await expectRotation(page, eulerToQuat({ phi: 30 * DEG, theta: 20 * DEG, psi: 10 * DEG }), 1e-15);
    const [w, x, y, z] = q;
    const sinHalf = Math.hypot(x, y, z);
    const angle = 2 * Math.atan2(sinHalf, w);
    await expectFields(page, {
      quat: q.map(shown),
      matrix: eulerMatrix(30, 20, 10).map(shown),
      axisAngle: [...[x, y, z].map((c) => shown(c / sinHalf)), shown(angle / DEG)],
      rotvec: [x, y, z].map((c) => shown((c / sinHalf) * angle)),
    });
    // The other branch: (φ + 180°, 180° − θ, ψ + 180°), wrapped into (−180°, 180°].
    await expect(secondSolution(page)).toHaveText('Second solution (same rotation): φ = -150°, θ = 160°, ψ = -170°');
    // A plain note, not a live region: a screen reader is not told it again on every change (issue 7).
    await expect(secondSolution(page)).not.toHaveAttribute('aria-live');
    await expect(form(page, 'euler').getByRole('status').filter({ hasText: 'Second solution' })).toHaveCount(0);
  });

  test('axis (1, 1, 1) and 120° permute the axes cyclically', async ({ page }) => {
    await applyForm(page, 'axisAngle', ['1', '1', '1', '120']);
    await expectRotation(page, [0.5, 0.5, 0.5, 0.5], 1e-15);
    await expectFields(page, CYCLIC);
  });

  test('a quaternion is normalized on apply: (1, 1, 0, 0) is a quarter turn about x', async ({ page }) => {
    await applyForm(page, 'quat', ['1', '1', '0', '0']);
    await expectRotation(page, [S, S, 0, 0], 1e-15);
    await expectFields(page, QUARTER_TURN_X);
  });

  test('a quaternion with w < 0 is shown as the same rotation with w > 0', async ({ page }) => {
    await applyForm(page, 'quat', ['-1', '-1', '-1', '-1']);
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', '0.5,0.5,0.5,0.5');
    await expectFields(page, CYCLIC);
  });

  test('the quaternion (2, 0, 0, 0) is the identity, and the form shows it normalized', async ({ page }) => {
    // At the identity already: the rotation does not change, but the form still shows the normalized values.
    await applyForm(page, 'quat', ['2', '0', '0', '0']);
    await expectFields(page, { quat: ['1', '0', '0', '0'] });
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
    // From another rotation: back to the identity everywhere.
    await applyForm(page, 'euler', ['0', '0', '90']);
    await expectFields(page, { quat: QUARTER_TURN_Z.quat! });
    await applyForm(page, 'quat', ['2', '0', '0', '0']);
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', '1,0,0,0');
    await expectFields(page, IDENTITY_FIELDS);
  });

  test('the rotation vector (0, π/2, 0) is a quarter turn about y', async ({ page }) => {
    await applyForm(page, 'rotvec', ['0', '1.5707963267948966', '0']);
    await expectRotation(page, [S, 0, S, 0], 1e-15);
    await expectFields(page, QUARTER_TURN_Y);
  });

  test('the matrix diag(−1, −1, 1) is a half turn about z', async ({ page }) => {
    await applyForm(page, 'matrix', ['-1', '0', '0', '0', '-1', '0', '0', '0', '1']);
    await expect(cubeView(page)).toHaveAttribute('data-quaternion', '0,0,0,1');
    await expectFields(page, HALF_TURN_Z);
  });
});

test.describe('Enter applies the form it is typed in', () => {
  test('Enter in the axis-angle form or in the matrix applies that form', async ({ page }) => {
    await fillForm(page, 'axisAngle', ['0', '0', '2', '90']);
    await field(page, 'axisAngle.angle').press('Enter');
    await expectRotation(page, [S, 0, 0, S], 1e-15);
    await expectFields(page, QUARTER_TURN_Z);

    await fillForm(page, 'matrix', ['1', '0', '0', '0', '0', '-1', '0', '1', '0']);
    await field(page, 'matrix.r22').press('Enter');
    await expectRotation(page, [S, S, 0, 0], 1e-15);
    await expectFields(page, QUARTER_TURN_X);
  });

  test('Enter in an Euler field applies only the Euler form, not what is typed in another form', async ({ page }) => {
    await fillForm(page, 'quat', ['0', '1', '0', '0']); // typed but not applied
    await fillForm(page, 'euler', ['0', '0', '90']);
    await field(page, 'euler.phi').press('Enter');
    await expectRotation(page, [S, 0, 0, S], 1e-15);
    await expectFields(page, QUARTER_TURN_Z);
  });
});

test('a minus sign copied from text (U+2212) and spaces around a number are accepted', async ({ page }) => {
  await applyForm(page, 'euler', ['  0 ', '0', '\u221290']);
  await expectRotation(page, quatAbout([0, 0, 1], -90), 1e-15);
  await expectFields(page, { euler: ['0', '0', '-90'], axisAngle: ['0', '0', '-1', '90'] });
});
