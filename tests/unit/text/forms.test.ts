/**
 * Specification of the five rotation forms (src/text/forms.ts): their public field names and how the conventions lay
 * them out, labels, convention lines and settings; hand-checked show and read values in each convention; readText's
 * errors (which fields are at fault, and in whose words); parseFormList. The round trip through the shown text is in
 * ./forms-roundtrip.test.ts, the matrix's rounding rule in ./forms-matrix.test.ts, the Euler form in
 * ./eulerForm.test.ts. Test rotations are built by hand (tests/support), not with src/math.
 */

import { describe, expect, it } from 'vitest';
import type { Quat } from '../../../src/math/types';
import { DEFAULT_CONVENTIONS, type Conventions } from '../../../src/text/conventions';
import {
  FORMS,
  FORM_IDS,
  FormInputError,
  MATRIX_FIELD_NAMES,
  formById,
  parseFormList,
  readText,
  showText,
  type FormId,
} from '../../../src/text/forms';
import { rotationAngle, sequenceQuat } from '../../support/conventions';
import { DEG, quatAbout } from '../../support/rotation';
import { ALL_CONVENTIONS, thrown } from './helpers';

const S = Math.SQRT1_2;
const PI = Math.PI;
const D = DEFAULT_CONVENTIONS;
const c = (changes: Partial<Conventions>): Conventions => ({ ...D, ...changes });

const QZ90: Quat = [S, 0, 0, S];
const QX90: Quat = [S, S, 0, 0];

describe('FORMS', () => {
  it('lists the five forms in order: euler, axisAngle, quat, rotvec, matrix', () => {
    expect(FORMS.map((f) => f.id)).toEqual(['euler', 'axisAngle', 'quat', 'rotvec', 'matrix']);
    expect(FORM_IDS).toEqual(['euler', 'axisAngle', 'quat', 'rotvec', 'matrix']);
    for (const id of FORM_IDS) expect(formById(id).id).toBe(id);
  });

  it.each<[FormId, string]>([
    ['euler', 'Euler angles'],
    ['axisAngle', 'Euler axis and angle'],
    ['quat', 'Quaternion'],
    ['rotvec', 'Rotation vector'],
    ['matrix', 'Rotation matrix'],
  ])('%s is titled %j (the form\'s accessible name)', (id, title) => {
    expect(formById(id).title).toBe(title);
  });

  it.each<[FormId, Partial<Conventions>, string[]]>([
    ['euler', {}, ['euler.phi', 'euler.theta', 'euler.psi']],
    ['euler', { eulerSequence: 'ZYX' }, ['euler.phi', 'euler.theta', 'euler.psi']],
    ['axisAngle', {}, ['axisAngle.x', 'axisAngle.y', 'axisAngle.z', 'axisAngle.angle']],
    ['quat', {}, ['quat.w', 'quat.x', 'quat.y', 'quat.z']],
    // Laid out x, y, z, w: each name stays bound to its component.
    ['quat', { quatOrder: 'xyzw' }, ['quat.x', 'quat.y', 'quat.z', 'quat.w']],
    ['rotvec', {}, ['rotvec.x', 'rotvec.y', 'rotvec.z']],
    ['matrix', {}, ['matrix.r11', 'matrix.r12', 'matrix.r13', 'matrix.r21', 'matrix.r22', 'matrix.r23', 'matrix.r31', 'matrix.r32', 'matrix.r33']],
    ['matrix', { matrixMeaning: 'passive' }, MATRIX_FIELD_NAMES],
  ])('%s in %j has the fields %j, in that order', (id, changes, names) => {
    expect(formById(id).fields(c(changes)).map((f) => f.name)).toEqual(names);
  });

  it.each<[FormId, Partial<Conventions>, string[]]>([
    ['euler', {}, ['1st: φ about x (°)', '2nd: θ about y (°)', '3rd: ψ about z (°)']],
    ['euler', { units: 'rad' }, ['1st: φ about x (rad)', '2nd: θ about y (rad)', '3rd: ψ about z (rad)']],
    ['axisAngle', {}, ['Axis x', 'Axis y', 'Axis z', 'Angle (°)']],
    ['axisAngle', { units: 'rad' }, ['Axis x', 'Axis y', 'Axis z', 'Angle (rad)']],
    ['quat', {}, ['w (scalar)', 'x', 'y', 'z']],
    ['quat', { quatOrder: 'xyzw' }, ['x', 'y', 'z', 'w (scalar)']],
    // Always radians, whatever the unit.
    ['rotvec', { units: 'deg' }, ['v x', 'v y', 'v z']],
    ['matrix', {}, ['r11', 'r12', 'r13', 'r21', 'r22', 'r23', 'r31', 'r32', 'r33']],
  ])('%s in %j is labelled %j', (id, changes, labels) => {
    expect(formById(id).fields(c(changes)).map((f) => f.label)).toEqual(labels);
  });

  it('field names are unique across all forms, in every convention, and every label and title is non-empty', () => {
    for (const conventions of ALL_CONVENTIONS) {
      const names = FORMS.flatMap((f) => f.fields(conventions).map((field) => field.name));
      expect(new Set(names).size).toBe(names.length);
      expect(names).toHaveLength(3 + 4 + 4 + 3 + 9);
      for (const form of FORMS) {
        for (const field of form.fields(conventions)) {
          expect(field.label.trim()).not.toBe('');
          expect(field.what.trim()).not.toBe('');
        }
        expect(form.convention(conventions).trim()).not.toBe('');
      }
    }
  });

  it.each<[FormId, string, string, readonly string[]]>([
    ['euler', 'eulerSequence', 'euler.sequence', ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx', 'xyx', 'xzx', 'yxy', 'yzy', 'zxz', 'zyz', 'XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ']],
    ['quat', 'quatOrder', 'quat.order', ['wxyz', 'xyzw']],
    ['matrix', 'matrixMeaning', 'matrix.meaning', ['active', 'passive']],
  ])('%s offers the setting %s as %s with exactly the values %j', (id, key, name, values) => {
    const { settings } = formById(id);
    expect(settings).toHaveLength(1);
    expect(settings[0]!.key).toBe(key);
    expect(settings[0]!.name).toBe(name);
    expect(settings[0]!.options.map((o) => o.value)).toEqual(values);
    for (const option of settings[0]!.options) expect(option.label.trim()).not.toBe('');
  });

  it('the axis-angle and rotation-vector forms offer no settings of their own', () => {
    expect(formById('axisAngle').settings).toEqual([]);
    expect(formById('rotvec').settings).toEqual([]);
  });
});

describe('convention lines say the convention in use', () => {
  it.each<[FormId, Partial<Conventions>, readonly string[]]>([
    ['euler', {}, ['R = Rz(ψ)·Ry(θ)·Rx(φ)', 'about the fixed axes']],
    ['euler', { eulerSequence: 'XYZ' }, ['R = Rx(φ)·Ry(θ)·Rz(ψ)', 'about the turned (body) axes']],
    ['axisAngle', {}, ['Right-handed', '[0, 180°]']],
    ['axisAngle', { units: 'rad' }, ['[0, π]']],
    ['quat', {}, ['q = w + x·i + y·j + z·k', 'scalar first: (w, x, y, z)', 'w ≥ 0']],
    ['quat', { quatOrder: 'xyzw' }, ['scalar last: (x, y, z, w)']],
    ['rotvec', { units: 'deg' }, ['radians (always)']],
    ['matrix', {}, ['Shown: R,', 'v′ = R·v', 'determinant +1']],
    ['matrix', { matrixMeaning: 'passive' }, ['Shown: the DCM Rᵀ', 'v_body = Rᵀ·v', 'angle2dcm']],
  ])('%s in %j says %j', (id, changes, parts) => {
    const text = formById(id).convention(c(changes));
    for (const part of parts) expect(text).toContain(part);
  });

  it('the quaternion line does not claim scalar first when the order is x, y, z, w', () => {
    expect(formById('quat').convention(c({ quatOrder: 'xyzw' }))).not.toContain('scalar first');
    expect(formById('matrix').convention(c({ matrixMeaning: 'passive' }))).not.toContain('Shown: R,');
  });
});

describe('show: hand-checked values, in each convention', () => {
  it.each<[FormId, string, Partial<Conventions>, Quat, number[]]>([
    ['euler', '90° about z', {}, QZ90, [0, 0, 90]],
    ['euler', '90° about z', { units: 'rad' }, QZ90, [0, 0, PI / 2]],
    // 'ZYX' [ψ, θ, φ]: the yaw comes first.
    ['euler', '90° about z', { eulerSequence: 'ZYX' }, QZ90, [90, 0, 0]],
    ['euler', 'φ = 10°, θ = 20°, ψ = 30°', {}, sequenceQuat([10 * DEG, 20 * DEG, 30 * DEG], 'xyz'), [10, 20, 30]],
    ['euler', 'the same rotation in ZYX', { eulerSequence: 'ZYX' }, sequenceQuat([10 * DEG, 20 * DEG, 30 * DEG], 'xyz'), [30, 20, 10]],
    ['axisAngle', 'identity (axis x by convention)', {}, [1, 0, 0, 0], [1, 0, 0, 0]],
    ['axisAngle', '90° about z', {}, QZ90, [0, 0, 1, 90]],
    ['axisAngle', '90° about z', { units: 'rad' }, QZ90, [0, 0, 1, PI / 2]],
    ['axisAngle', '−90° about z is +90° about −z', {}, quatAbout([0, 0, 1], -90), [0, 0, -1, 90]],
    ['quat', '90° about z', {}, QZ90, [S, 0, 0, S]],
    ['quat', '90° about z, scalar last', { quatOrder: 'xyzw' }, QZ90, [0, 0, S, S]],
    ['quat', '90° about x, scalar last', { quatOrder: 'xyzw' }, QX90, [S, 0, 0, S]],
    ['rotvec', '90° about z, in radians whatever the unit', { units: 'deg' }, QZ90, [0, 0, PI / 2]],
    ['rotvec', 'half turn about y', {}, [0, 0, 1, 0], [0, PI, 0]],
    // Row-major, turning column vectors: column 1 is the image of x, here y.
    ['matrix', '90° about z', {}, QZ90, [0, -1, 0, 1, 0, 0, 0, 0, 1]],
    ['matrix', '90° about z, passive: Rᵀ', { matrixMeaning: 'passive' }, QZ90, [0, 1, 0, -1, 0, 0, 0, 0, 1]],
    ['matrix', '90° about x', {}, QX90, [1, 0, 0, 0, 0, -1, 0, 1, 0]],
  ])('%s of %s in %j is %j', (id, _, changes, q, expected) => {
    const shown = formById(id).show(q, c(changes));
    expect(shown).toHaveLength(expected.length);
    shown.forEach((v, i) => expect(Math.abs(v - expected[i]!), `entry ${i} of ${JSON.stringify(shown)}`).toBeLessThanOrEqual(1e-12));
  });

  it.each<[FormId, Partial<Conventions>, Quat, string[]]>([
    ['euler', {}, QZ90, ['0', '0', '90']],
    ['quat', {}, QZ90, ['0.707107', '0', '0', '0.707107']],
    ['quat', { quatOrder: 'xyzw' }, [0.5, -0.5, 0.5, -0.5], ['-0.5', '0.5', '-0.5', '0.5']],
    ['rotvec', {}, QZ90, ['0', '0', '1.570796']],
    ['matrix', {}, quatAbout([0, 0, 1], 30), ['0.866025', '-0.5', '0', '0.5', '0.866025', '0', '0', '0', '1']],
  ])('showText: %s in %j shows %j (6 decimals, trimmed, never "-0")', (id, changes, q, texts) => {
    expect(showText(formById(id), q, c(changes))).toEqual(texts);
  });
});

describe('read: hand-checked values, in each convention', () => {
  it.each<[FormId, string, Partial<Conventions>, number[], Quat]>([
    ['euler', '[0, 0, 90]°', {}, [0, 0, 90], QZ90],
    ['euler', '[0, 0, π/2] rad', { units: 'rad' }, [0, 0, PI / 2], QZ90],
    ['euler', '[90, 0, 0] in ZYX (ψ first)', { eulerSequence: 'ZYX' }, [90, 0, 0], QZ90],
    ['euler', '[360, 0, 0]° (a full turn)', {}, [360, 0, 0], [1, 0, 0, 0]],
    ['axisAngle', '(0, 0, 5), 90° (the axis is normalized)', {}, [0, 0, 5, 90], QZ90],
    ['axisAngle', '(0, 0, −1), −90°', {}, [0, 0, -1, -90], QZ90],
    ['axisAngle', 'a zero axis with angle 0', {}, [0, 0, 0, 0], [1, 0, 0, 0]],
    ['quat', '[2, 0, 0, 0]', {}, [2, 0, 0, 0], [1, 0, 0, 0]],
    ['quat', '[1, 1, 1, 1]', {}, [1, 1, 1, 1], [0.5, 0.5, 0.5, 0.5]],
    // x, y, z, w: [1, 0, 0, 0] is x = 1, a half turn about x; [0, 0, 1, 1] is 90° about z.
    ['quat', '[1, 0, 0, 0] scalar last', { quatOrder: 'xyzw' }, [1, 0, 0, 0], [0, 1, 0, 0]],
    ['quat', '[0, 0, 1, 1] scalar last', { quatOrder: 'xyzw' }, [0, 0, 1, 1], QZ90],
    ['rotvec', '(0, 0, π/2) in degrees mode (always radians)', { units: 'deg' }, [0, 0, PI / 2], QZ90],
    ['rotvec', '(0, 0, 2π) (a full turn)', {}, [0, 0, 2 * PI], [1, 0, 0, 0]],
    ['matrix', 'Rz(90°)', {}, [0, -1, 0, 1, 0, 0, 0, 0, 1], QZ90],
    ['matrix', 'Rz(90°)ᵀ as the DCM', { matrixMeaning: 'passive' }, [0, 1, 0, -1, 0, 0, 0, 0, 1], QZ90],
    ['matrix', 'Rz(90°) read as a DCM is Rz(−90°)', { matrixMeaning: 'passive' }, [0, -1, 0, 1, 0, 0, 0, 0, 1], quatAbout([0, 0, 1], -90)],
  ])('%s read of %s in %j', (id, _, changes, values, expected) => {
    const result = formById(id).read(values, c(changes), values.map(() => 0));
    expect(rotationAngle(result.rotation, expected)).toBeLessThanOrEqual(1e-15);
  });

  it('quat read of [2, 0, 0, 0] is exactly [1, 0, 0, 0]; of a unit quaternion, exactly itself (bit for bit)', () => {
    expect(formById('quat').read([2, 0, 0, 0], D, [0, 0, 0, 0]).rotation).toEqual([1, 0, 0, 0]);
    const q: Quat = [0.9515485246437885, 0.03813457647485015, 0.18930785741199999, 0.2392983377447303];
    expect(formById('quat').read([...q], D, [16, 17, 17, 16]).rotation).toEqual(q);
    expect(formById('quat').read([q[1], q[2], q[3], q[0]], c({ quatOrder: 'xyzw' }), [17, 17, 16, 16]).rotation).toEqual(q);
  });

  it('readText reads the typed text with the field\'s own parsing: spaces, a unicode minus, exponents', () => {
    const { rotation } = readText(formById('euler'), [' 0 ', '0', '\u221290'], D);
    expect(rotationAngle(rotation, quatAbout([0, 0, 1], -90))).toBeLessThanOrEqual(1e-15);
    expect(readText(formById('quat'), ['7.071067811865476e-1', '0', '0', '.7071067811865476'], D).rotation).toEqual([
      0.7071067811865476, 0, 0, 0.7071067811865476,
    ]);
  });
});

describe('readText: errors name the fields at fault, in the form\'s words', () => {
  it.each<[FormId, Partial<Conventions>, string[], number[], string]>([
    ['euler', {}, ['', '20', '10'], [0], 'φ (about x) is empty: enter a number.'],
    ['euler', {}, ['30', 'abc', '10'], [1], 'θ (about y) is "abc", which is not a number. Use digits, a point and an optional exponent, like -0.5 or 1e-3.'],
    // In 'ZYX' the 2nd field is θ about the turned y′.
    ['euler', { eulerSequence: 'ZYX' }, ['30', '', '10'], [1], 'θ (about y′) is empty: enter a number.'],
    ['axisAngle', {}, ['0x1', '0', '0', '90'], [0], 'Axis x is "0x1", which is not a number. Use digits, a point and an optional exponent, like -0.5 or 1e-3.'],
    ['axisAngle', {}, ['1', '0', '0', 'Infinity'], [3], 'The angle is "Infinity", which is not a number. Use digits, a point and an optional exponent, like -0.5 or 1e-3.'],
    // Scalar last: the 1st field is x, the 4th is w.
    ['quat', { quatOrder: 'xyzw' }, ['0', '0', '0', ''], [3], 'w is empty: enter a number.'],
    ['rotvec', {}, ['0', '1e999', '0'], [1], 'v y is too large: it must be a finite number.'],
    ['matrix', {}, ['1', '0', '0', '0', '1', '0', '0', '0', 'x'], [8], 'r33 is "x", which is not a number. Use digits, a point and an optional exponent, like -0.5 or 1e-3.'],
  ])('%s in %j, typed %j: fields %j, %j', (id, changes, texts, fields, message) => {
    const error = thrown(() => readText(formById(id), texts, c(changes)));
    expect(error).toBeInstanceOf(FormInputError);
    expect(error).toBeInstanceOf(RangeError);
    expect(error.name).toBe('RangeError');
    expect((error as FormInputError).fields).toEqual(fields);
    expect(error.message).toBe(message);
    expect((error as FormInputError).repair).toBeUndefined();
  });

  it.each<[FormId, string[], RegExp]>([
    ['quat', ['0', '0', '0', '0'], /quaternion is zero/i],
    ['axisAngle', ['0', '0', '0', '30'], /axis is \(0, 0, 0\)/],
  ])('%s typed %j: the core\'s refusal, with every field at fault', (id, texts, message) => {
    const error = thrown(() => readText(formById(id), texts, D));
    expect(error).toBeInstanceOf(FormInputError);
    expect(error.message).toMatch(message);
    expect((error as FormInputError).fields).toEqual(texts.map((_, i) => i));
  });

  it('the wrong number of texts is refused with every field at fault', () => {
    const error = thrown(() => readText(formById('quat'), ['1', '0', '0'], D));
    expect(error).toBeInstanceOf(FormInputError);
    expect(error.message).toBe('Quaternion needs 4 numbers, but has 3.');
    expect((error as FormInputError).fields).toEqual([0, 1, 2, 3]);
  });

  it('the first bad field is named when several are bad', () => {
    const error = thrown(() => readText(formById('rotvec'), ['0', 'a', 'b'], D)) as FormInputError;
    expect(error.fields).toEqual([1]);
    expect(error.message).toMatch(/^v y is "a"/);
  });
});

describe('parseFormList', () => {
  it.each<[string, FormId[]]>([
    ['euler,quat', ['euler', 'quat']],
    [' matrix , euler ', ['matrix', 'euler']],
    ['euler,axisAngle,quat,rotvec,matrix', ['euler', 'axisAngle', 'quat', 'rotvec', 'matrix']],
    ['quat,', ['quat']],
  ])('%j is %j', (text, ids) => {
    expect(parseFormList(text, '?forms=')).toEqual(ids);
  });

  it.each<[string, RegExp]>([
    ['', /^\?forms= names no forms: give some of euler, axisAngle, quat, rotvec, matrix\.$/],
    [' , ', /names no forms/],
    ['euler,quaternion', /^\?forms= has "quaternion", which is not a form: use euler, axisAngle, quat, rotvec, matrix\.$/],
    ['Euler', /has "Euler", which is not a form/],
    ['quat,quat', /^\?forms= names a form twice\.$/],
    // Quoted short: 24 characters and …, never an emoji cut in half.
    [`${'x'.repeat(100)}`, /^\?forms= has "x{24}…", which is not a form/],
    [`${'😀'.repeat(30)}`, /^\?forms= has "(😀){24}…", which is not a form/u],
  ])('%j is refused: %s', (text, message) => {
    const error = thrown(() => parseFormList(text, '?forms='));
    expect(error).toBeInstanceOf(RangeError);
    expect(error.message).toMatch(message);
  });
});
