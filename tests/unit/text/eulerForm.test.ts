/**
 * Specification of the Euler-angle form in its 24 sequences (src/text/eulerForm.ts): angle and axis names, labels,
 * the equation and convention line, the sequences described in words (and their claims true), reading and showing
 * against an independent product of elementary rotations (tests/support/conventions.ts), the second solution, and
 * the gimbal-lock note: true near lock (Euler 30, 89.99999999, 10 does not claim φ = 0) and at exact lock, for
 * Tait–Bryan and proper sequences. Every table is hand-checkable.
 */

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { Quat } from '../../../src/math/types';
import { DEFAULT_CONVENTIONS, type Conventions } from '../../../src/text/conventions';
import {
  describeSequenceInWords,
  eulerAngleNames,
  eulerAxisNames,
  eulerEquation,
  eulerForm,
} from '../../../src/text/eulerForm';
import { readText, showText } from '../../../src/text/forms';
import { matTimes } from '../../support/rotation';
import {
  SEQUENCES,
  elementary,
  isIntrinsic,
  isProper,
  largestDifference,
  rotationAngle,
  sequenceMatrix,
  sequenceQuat,
  type Sequence,
} from '../../support/conventions';
import { DEG, UNITS, lockAngles, nearGimbalLock, normalize, randomRotation, readBackBound } from './helpers';

const AXES = 'xyz';

const inSequence = (eulerSequence: Sequence, units: Conventions['units'] = 'deg'): Conventions => ({
  ...DEFAULT_CONVENTIONS,
  eulerSequence,
  units,
});

/** The rotation of Euler angles in degrees, by hand. */
const fromDegrees = (angles: readonly number[], sequence: Sequence): Quat =>
  normalize(sequenceQuat([angles[0]! * DEG, angles[1]! * DEG, angles[2]! * DEG], sequence));

/** Wraps degrees into (−180, 180]. */
const wrapDeg = (a: number): number => {
  const r = ((a % 360) + 360) % 360;
  return r > 180 ? r - 360 : r;
};
/** How far apart two angles in degrees are, modulo 360. */
const angleGap = (a: number, b: number): number => Math.abs(wrapDeg(a - b));

describe('names, labels and the equation, by sequence', () => {
  it.each<[Sequence, string[], string[], string]>([
    // Tait–Bryan angles are named by their axis (φ about x, θ about y, ψ about z), proper ones by position.
    ['xyz', ['φ', 'θ', 'ψ'], ['x', 'y', 'z'], 'R = Rz(ψ)·Ry(θ)·Rx(φ)'],
    ['ZYX', ['ψ', 'θ', 'φ'], ['z', 'y′', 'x″'], 'R = Rz(ψ)·Ry(θ)·Rx(φ)'],
    ['XYZ', ['φ', 'θ', 'ψ'], ['x', 'y′', 'z″'], 'R = Rx(φ)·Ry(θ)·Rz(ψ)'],
    ['zyx', ['ψ', 'θ', 'φ'], ['z', 'y', 'x'], 'R = Rx(φ)·Ry(θ)·Rz(ψ)'],
    ['yzx', ['θ', 'ψ', 'φ'], ['y', 'z', 'x'], 'R = Rx(φ)·Rz(ψ)·Ry(θ)'],
    ['XZY', ['φ', 'ψ', 'θ'], ['x', 'z′', 'y″'], 'R = Rx(φ)·Rz(ψ)·Ry(θ)'],
    ['zxy', ['ψ', 'φ', 'θ'], ['z', 'x', 'y'], 'R = Ry(θ)·Rx(φ)·Rz(ψ)'],
    ['zxz', ['φ', 'θ', 'ψ'], ['z', 'x', 'z'], 'R = Rz(ψ)·Rx(θ)·Rz(φ)'],
    ['ZXZ', ['φ', 'θ', 'ψ'], ['z', 'x′', 'z″'], 'R = Rz(φ)·Rx(θ)·Rz(ψ)'],
    ['ZYZ', ['φ', 'θ', 'ψ'], ['z', 'y′', 'z″'], 'R = Rz(φ)·Ry(θ)·Rz(ψ)'],
    ['xyx', ['φ', 'θ', 'ψ'], ['x', 'y', 'x'], 'R = Rx(ψ)·Ry(θ)·Rx(φ)'],
  ])('%s: angles %j about %j, %s', (sequence, names, axes, equation) => {
    expect(eulerAngleNames(sequence)).toEqual(names);
    expect(eulerAxisNames(sequence)).toEqual(axes);
    expect(eulerEquation(sequence)).toBe(equation);
    const c = inSequence(sequence);
    expect(eulerForm.fields(c).map((f) => f.label)).toEqual(names.map((n, i) => `${['1st', '2nd', '3rd'][i]}: ${n} about ${axes[i]} (°)`));
    expect(eulerForm.fields(inSequence(sequence, 'rad')).map((f) => f.label.endsWith(' (rad)'))).toEqual([true, true, true]);
    expect(eulerForm.fields(c).map((f) => f.what)).toEqual(names.map((n, i) => `${n} (about ${axes[i]})`));
    // The public names stay euler.phi, euler.theta, euler.psi: the 1st, 2nd and 3rd angle in letter order.
    expect(eulerForm.fields(c).map((f) => f.name)).toEqual(['euler.phi', 'euler.theta', 'euler.psi']);
  });

  it.each<[Sequence, string]>([
    ['xyz', 'R = Rz(ψ)·Ry(θ)·Rx(φ): turn by φ about x, then θ about y, then ψ about z, about the fixed axes.'],
    ['ZYX', 'R = Rz(ψ)·Ry(θ)·Rx(φ): turn by ψ about z, then θ about y′, then φ about x″, about the turned (body) axes.'],
    ['ZXZ', 'R = Rz(φ)·Rx(θ)·Rz(ψ): turn by φ about z, then θ about x′, then ψ about z″, about the turned (body) axes.'],
  ])('the convention line of %s is %j', (sequence, line) => {
    expect(eulerForm.convention(inSequence(sequence))).toBe(line);
  });

  it.each(SEQUENCES)('%s: the equation is the product that the form reads (checked at random angles)', (sequence) => {
    // "R = Ra(α)·Rb(β)·Rc(γ)" → multiply the named elementary rotations, with the angles the names stand for.
    const names = eulerAngleNames(sequence);
    const factors = [...eulerEquation(sequence).matchAll(/R([xyz])\((.)\)/g)].map((m) => [m[1]!, m[2]!] as const);
    expect(factors).toHaveLength(3);
    const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
    fc.assert(
      fc.property(angle, angle, angle, (a, b, g) => {
        const values = [a, b, g];
        const byName = (name: string) => values[names.indexOf(name)]!;
        const [f0, f1, f2] = factors.map(([axis, name]) => elementary(AXES.indexOf(axis) as 0 | 1 | 2, byName(name)));
        const product = matTimes(f0!, matTimes(f1!, f2!));
        const read = eulerForm.read(values, inSequence(sequence, 'rad'), [0, 0, 0]).rotation;
        expect(largestDifference(product, sequenceMatrix([a, b, g], sequence))).toBeLessThanOrEqual(1e-14);
        expect(rotationAngle(read, sequenceQuat([a, b, g], sequence))).toBeLessThanOrEqual(1e-14);
      }),
      { numRuns: 50 },
    );
  });

  it('every label names a different angle and states the unit', () => {
    for (const sequence of SEQUENCES) {
      for (const units of UNITS) {
        const labels = eulerForm.fields(inSequence(sequence, units)).map((f) => f.label);
        expect(new Set(labels).size).toBe(3);
        for (const label of labels) expect(label).toMatch(units === 'deg' ? / \(°\)$/ : / \(rad\)$/);
      }
    }
  });
});

describe('the sequences in words', () => {
  it.each<[Sequence, string]>([
    ['ZYX', 'ZYX intrinsic: yaw, pitch, roll (aerospace; MATLAB eul2rotm and angle2dcm default); the same as xyz extrinsic with the angles reversed'],
    ['xyz', 'xyz extrinsic: roll, pitch, yaw about the fixed axes (the seed; ROS roll-pitch-yaw); the same as ZYX intrinsic with the angles reversed'],
    ['yzx', 'yzx extrinsic: θ about y, then ψ about z, then φ about x; the same as XZY intrinsic with the angles reversed'],
    ['ZXZ', 'ZXZ intrinsic: classical mechanics (Goldstein: precession, nutation, spin); the same as zxz extrinsic with the angles reversed'],
    ['YXY', 'YXY intrinsic: φ about y, then θ about x′, then ψ about y″; the same as yxy extrinsic with the angles reversed'],
  ])('%s: %j', (sequence, words) => {
    expect(describeSequenceInWords(sequence)).toBe(words);
  });

  it.each(SEQUENCES)('%s: "the same as … with the angles reversed" is true', (sequence) => {
    const match = /; the same as ([xyzXYZ]{3}) (extrinsic|intrinsic) with the angles reversed$/.exec(describeSequenceInWords(sequence));
    expect(match).not.toBeNull();
    const other = match![1] as Sequence;
    expect(isIntrinsic(other)).toBe(!isIntrinsic(sequence));
    expect(describeSequenceInWords(sequence).startsWith(`${sequence} ${isIntrinsic(sequence) ? 'intrinsic' : 'extrinsic'}: `)).toBe(true);
    const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
    fc.assert(
      fc.property(angle, angle, angle, (a, b, g) => {
        expect(largestDifference(sequenceMatrix([a, b, g], sequence), sequenceMatrix([g, b, a], other))).toBeLessThanOrEqual(1e-14);
      }),
      { numRuns: 50 },
    );
  });

  it('the select offers each of the 24 by its words', () => {
    const [setting] = eulerForm.settings;
    expect(setting!.options).toEqual(SEQUENCES.map((value) => ({ value, label: describeSequenceInWords(value) })));
  });
});

describe('reading and showing Euler angles in every sequence', () => {
  it.each(SEQUENCES.flatMap((s) => UNITS.map((u) => [s, u] as const)))(
    '%s (%s): read is the hand product; show gives the angles back in the stated ranges',
    (sequence, units) => {
      const c = inSequence(sequence, units);
      const unit = units === 'deg' ? DEG : 1;
      const proper = isProper(sequence);
      // Away from gimbal lock: the middle angle 0.01 rad inside its range.
      const outer = fc.double({ min: -Math.PI + 1e-9, max: Math.PI, noNaN: true });
      const middle = proper
        ? fc.double({ min: 0.01, max: Math.PI - 0.01, noNaN: true })
        : fc.double({ min: -Math.PI / 2 + 0.01, max: Math.PI / 2 - 0.01, noNaN: true });
      fc.assert(
        fc.property(outer, middle, outer, (a, b, g) => {
          const typed = [a / unit, b / unit, g / unit];
          const q = eulerForm.read(typed, c, [0, 0, 0]).rotation;
          expect(rotationAngle(q, sequenceQuat([a, b, g], sequence))).toBeLessThanOrEqual(1e-14);
          const shown = eulerForm.show(q, c);
          // Back as typed: the first solution is the one in the principal ranges,
          // where ±180° are the same angle (an outer angle a hair under 180° may come back as −180°).
          const toDeg = units === 'deg' ? 1 : 1 / DEG;
          for (const [i, angle] of shown.entries()) {
            expect(angleGap(angle * toDeg, typed[i]! * toDeg)).toBeLessThanOrEqual(1e-12 / DEG);
          }
        }),
        { numRuns: 100 },
      );
      fc.assert(
        fc.property(fc.oneof(randomRotation, nearGimbalLock(sequence)), (q) => {
          const [first, mid, last] = eulerForm.show(q, c).map((v) => v * unit) as [number, number, number];
          if (proper) {
            expect(mid).toBeGreaterThanOrEqual(0);
            expect(mid).toBeLessThanOrEqual(Math.PI);
          } else {
            expect(Math.abs(mid)).toBeLessThanOrEqual(Math.PI / 2);
          }
          for (const angle of [first, last]) {
            expect(angle).toBeGreaterThan(-Math.PI - 1e-15);
            expect(angle).toBeLessThanOrEqual(Math.PI + 1e-15);
          }
        }),
        { numRuns: 100 },
      );
    },
  );

  it.each<[Sequence, number[], string[]]>([
    // R = Rz(90°): in xyz it is ψ = 90; in ZYX, ψ comes first; in zxz it is at gimbal lock (θ = 0), shown with φ = 0.
    ['xyz', [0, 0, 90], ['0', '0', '90']],
    ['ZYX', [90, 0, 0], ['90', '0', '0']],
    ['zxz', [90, 0, 0], ['0', '0', '90']],
    // 'ZYX' [ψ, θ, φ] = [10, 20, 30] is the seed's Rz(10°)·Ry(20°)·Rx(30°).
    ['ZYX', [10, 20, 30], ['10', '20', '30']],
    ['XYZ', [30, 20, 10], ['30', '20', '10']],
    ['ZXZ', [30, 40, 50], ['30', '40', '50']],
  ])('%s: %j shows as %j', (sequence, typed, texts) => {
    const c = inSequence(sequence);
    const { rotation } = readText(eulerForm, typed.map(String), c);
    expect(rotationAngle(rotation, fromDegrees(typed, sequence))).toBeLessThanOrEqual(1e-15);
    expect(showText(eulerForm, rotation, c)).toEqual(texts);
  });

  it("'xyz' [φ, θ, ψ] and 'ZYX' [ψ, θ, φ] are the same rotation (issue 8)", () => {
    fc.assert(
      fc.property(fc.double({ min: -180, max: 180, noNaN: true }), fc.double({ min: -90, max: 90, noNaN: true }), fc.double({ min: -180, max: 180, noNaN: true }), (phi, theta, psi) => {
        const a = eulerForm.read([phi, theta, psi], inSequence('xyz'), [0, 0, 0]).rotation;
        const b = eulerForm.read([psi, theta, phi], inSequence('ZYX'), [0, 0, 0]).rotation;
        expect(rotationAngle(a, b)).toBeLessThanOrEqual(1e-15);
      }),
    );
  });
});

/** The numbers of "Second solution (same rotation): ψ = 10°, θ = 20°, φ = 30°", in order, with their names. */
function parseSecondSolution(text: string): { names: string[]; values: number[]; unit: string } {
  const match = /^Second solution \(same rotation\): (.) = (\S+?)(°| rad), (.) = (\S+?)(°| rad), (.) = (\S+?)(°| rad)$/.exec(text);
  if (!match) throw new Error(`not a second-solution note: ${text}`);
  return { names: [match[1]!, match[4]!, match[7]!], values: [match[2]!, match[5]!, match[8]!].map(Number), unit: match[3]! };
}

describe('the second solution', () => {
  it.each<[Sequence, number[], string]>([
    // Tait–Bryan: (α + 180°, 180° − β, γ + 180°), wrapped into (−180°, 180°].
    ['xyz', [30, 20, 10], 'Second solution (same rotation): φ = -150°, θ = 160°, ψ = -170°'],
    ['ZYX', [10, 20, 30], 'Second solution (same rotation): ψ = -170°, θ = 160°, φ = -150°'],
    // Proper: (α + 180°, −β, γ + 180°).
    ['ZXZ', [30, 40, 50], 'Second solution (same rotation): φ = -150°, θ = -40°, ψ = -130°'],
    ['xyz', [0, 0, 0], 'Second solution (same rotation): φ = 180°, θ = 180°, ψ = 180°'],
  ])('%s %j: %j', (sequence, typed, text) => {
    const c = inSequence(sequence);
    const q = readText(eulerForm, typed.map(String), c).rotation;
    const notes = eulerForm.notes(q, c);
    expect(notes.find((n) => n.id === 'second-solution')?.text).toBe(text);
  });

  it('in radians it says rad', () => {
    const c = inSequence('xyz', 'rad');
    const q = readText(eulerForm, ['0', '0', '1.5707963267948966'], c).rotation;
    expect(eulerForm.notes(q, c)[0]!.text).toBe('Second solution (same rotation): φ = 3.141593 rad, θ = 3.141593 rad, ψ = -1.570796 rad');
  });

  it.each(SEQUENCES.flatMap((s) => UNITS.map((u) => [s, u] as const)))('%s (%s): the second solution is the same rotation, to its 6 decimals', (sequence, units) => {
    const c = inSequence(sequence, units);
    const unit = units === 'deg' ? DEG : 1;
    fc.assert(
      fc.property(fc.oneof(randomRotation, nearGimbalLock(sequence)), (q) => {
        const { names, values, unit: said } = parseSecondSolution(eulerForm.notes(q, c)[0]!.text);
        expect(names).toEqual(eulerAngleNames(sequence));
        expect(said).toBe(units === 'deg' ? '°' : ' rad');
        const second = sequenceQuat(values.map((v) => v * unit) as [number, number, number], sequence);
        expect(rotationAngle(second, q)).toBeLessThanOrEqual(readBackBound('euler', c));
      }),
      { numRuns: 100 },
    );
  });
});

interface LockNote {
  middleName: string;
  at: string;
  combination: [string, '+' | '−', string];
  value: number;
  shownName: string;
  shownValue: number;
  unit: string;
}

function parseLockNote(text: string): LockNote {
  const match =
    /^Gimbal lock: (.) = (\+90°|−90°|0°|180°|\+π\/2 rad|−π\/2 rad|0 rad|π rad) \(to within 1e-9 rad\), so the first and third turns are about the same axis and only (.) ([+−]) (.) = (\S+?)(°| rad) is determined\. It is shown with (.) = (\S+?)(°| rad); any \8 with \5 to match is the same rotation\.$/.exec(
      text,
    );
  if (!match) throw new Error(`not a gimbal-lock note: ${text}`);
  return {
    middleName: match[1]!,
    at: match[2]!,
    combination: [match[3]!, match[4] as '+' | '−', match[5]!],
    value: Number(match[6]),
    unit: match[7]!,
    shownName: match[8]!,
    shownValue: Number(match[9]),
  };
}

function lockNote(sequence: Sequence, typed: readonly string[], units: Conventions['units'] = 'deg'): { note: string | undefined; shown: string[] } {
  const c = inSequence(sequence, units);
  const q = readText(eulerForm, typed, c).rotation;
  return { note: eulerForm.notes(q, c).find((n) => n.id === 'gimbal-lock')?.text, shown: showText(eulerForm, q, c) };
}

describe('the gimbal-lock note', () => {
  it.each<[Sequence, string[], string]>([
    // Rz(ψ)·Ry(90°)·Rx(φ) = Rz(ψ − φ)·Ry(90°): only φ − ψ = 20°; shown with φ = 0.
    ['xyz', ['30', '90', '10'], 'Gimbal lock: θ = +90° (to within 1e-9 rad), so the first and third turns are about the same axis and only φ − ψ = 20° is determined. It is shown with φ = 0°; any φ with ψ to match is the same rotation.'],
    // Rz(ψ)·Ry(−90°)·Rx(φ) = Rz(ψ + φ)·Ry(−90°): only φ + ψ = 40°.
    ['xyz', ['30', '-90', '10'], 'Gimbal lock: θ = −90° (to within 1e-9 rad), so the first and third turns are about the same axis and only φ + ψ = 40° is determined. It is shown with φ = 0°; any φ with ψ to match is the same rotation.'],
    // Rz(30°)·Ry(90°)·Rx(10°) = Rz(30° − 10°)·Ry(90°): ψ − φ = 20°, and ψ (the first angle) is shown as 0.
    ['ZYX', ['30', '90', '10'], 'Gimbal lock: θ = +90° (to within 1e-9 rad), so the first and third turns are about the same axis and only ψ − φ = 20° is determined. It is shown with ψ = 0°; any ψ with φ to match is the same rotation.'],
    // Rx(φ)·Ry(90°)·Rz(ψ) = Rx(φ)·Rx(ψ)·Ry(90°) (Ry(90°) turns z into x): φ + ψ = 40°.
    ['XYZ', ['30', '90', '10'], 'Gimbal lock: θ = +90° (to within 1e-9 rad), so the first and third turns are about the same axis and only φ + ψ = 40° is determined. It is shown with φ = 0°; any φ with ψ to match is the same rotation.'],
    // Proper: Rz(φ)·Rx(0)·Rz(ψ) = Rz(φ + ψ).
    ['ZXZ', ['30', '0', '10'], 'Gimbal lock: θ = 0° (to within 1e-9 rad), so the first and third turns are about the same axis and only φ + ψ = 40° is determined. It is shown with φ = 0°; any φ with ψ to match is the same rotation.'],
    // Rz(φ)·Rx(180°)·Rz(ψ) = Rz(φ − ψ)·Rx(180°).
    ['ZXZ', ['30', '180', '10'], 'Gimbal lock: θ = 180° (to within 1e-9 rad), so the first and third turns are about the same axis and only φ − ψ = 20° is determined. It is shown with φ = 0°; any φ with ψ to match is the same rotation.'],
    // Extrinsic: Rz(ψ)·Rx(180°)·Rz(φ) = Rz(ψ − φ)·Rx(180°): φ − ψ = 20° again.
    ['zxz', ['30', '180', '10'], 'Gimbal lock: θ = 180° (to within 1e-9 rad), so the first and third turns are about the same axis and only φ − ψ = 20° is determined. It is shown with φ = 0°; any φ with ψ to match is the same rotation.'],
    ['yxy', ['30', '0', '10'], 'Gimbal lock: θ = 0° (to within 1e-9 rad), so the first and third turns are about the same axis and only φ + ψ = 40° is determined. It is shown with φ = 0°; any φ with ψ to match is the same rotation.'],
  ])('exactly at lock: %s %j', (sequence, typed, text) => {
    const { note, shown } = lockNote(sequence, typed);
    expect(note).toBe(text);
    expect(shown[0]).toBe('0');
  });

  it.each<[Sequence, string[], string]>([
    // 1e-8° from the lock: cos θ = 1.7e-10 ≤ 1e-9, so it is gimbal lock, but φ is still carried (to ~1e-5°).
    ['xyz', ['30', '89.99999999', '10'], 'φ − ψ'],
    ['xyz', ['30', '-89.99999999', '10'], 'φ + ψ'],
    ['ZYX', ['30', '89.99999999', '10'], 'ψ − φ'],
    ['ZXZ', ['30', '0.00000001', '10'], 'φ + ψ'],
    ['ZXZ', ['30', '179.99999999', '10'], 'φ − ψ'],
  ])('near lock: %s %j says what is shown, not "= 0"', (sequence, typed, combination) => {
    const { note, shown } = lockNote(sequence, typed);
    expect(note).toBeDefined();
    const parsed = parseLockNote(note!);
    expect(`${parsed.combination[0]} ${parsed.combination[1]} ${parsed.combination[2]}`).toBe(combination);
    expect(parsed.value).toBeCloseTo(combination.includes('+') ? 40 : 20, 4);
    // The first angle is not 0 here: the note must not say so, and it names the value in the field.
    expect(shown[0]).not.toBe('0');
    expect(Math.abs(Number(shown[0]) - 30)).toBeLessThan(1e-3);
    expect(note).not.toMatch(/shown with . = 0°/);
    expect(`${parsed.shownValue}`).toBe(shown[0]);
  });

  it.each<[Sequence, string[]]>([
    ['xyz', ['30', '89.99999', '10']], // 1e-5° away: cos θ = 1.7e-7 > 1e-9
    ['xyz', ['30', '89', '10']],
    ['ZXZ', ['30', '0.00001', '10']],
    ['ZXZ', ['30', '90', '10']],
  ])('no note away from lock: %s %j', (sequence, typed) => {
    expect(lockNote(sequence, typed).note).toBeUndefined();
  });

  it.each(SEQUENCES.flatMap((s) => UNITS.map((u) => [s, u] as const)))(
    '%s (%s): at lock the note names the combination the rotation still determines, its value, and the angle shown',
    (sequence, units) => {
      const c = inSequence(sequence, units);
      const unit = units === 'deg' ? DEG : 1;
      const names = eulerAngleNames(sequence);
      const lock = fc.constantFrom(...lockAngles(sequence));
      const outer = fc.double({ min: -3, max: 3, noNaN: true });
      fc.assert(
        fc.property(outer, lock, fc.oneof(fc.constant(0), fc.double({ min: -1e-10, max: 1e-10, noNaN: true })), outer, (a, beta, d, g) => {
          // By hand, which combination is determined: turning the first angle by t and the third by ∓t.
          const at = (x: number, y: number) => sequenceMatrix([x, beta, y], sequence);
          const sign = largestDifference(at(a + 0.3, g - 0.3), at(a, g)) < 1e-12 ? 1 : -1;
          expect(largestDifference(at(a + 0.3, g + 0.3 * (sign === 1 ? -1 : 1)), at(a, g))).toBeLessThan(1e-12);

          const q = normalize(sequenceQuat([a, beta + d, g], sequence));
          const notes = eulerForm.notes(q, c);
          const note = notes.find((n) => n.id === 'gimbal-lock');
          expect(note, `${sequence} at β = ${beta + d}`).toBeDefined();
          const parsed = parseLockNote(note!.text);
          expect(parsed.middleName).toBe(names[1]);
          // In the panel's own unit.
          const lockAt = isProper(sequence) ? (beta === 0 ? ['0°', '0 rad'] : ['180°', 'π rad']) : beta > 0 ? ['+90°', '+π/2 rad'] : ['−90°', '−π/2 rad'];
          expect(parsed.at).toBe(units === 'deg' ? lockAt[0] : lockAt[1]);
          expect(parsed.combination).toEqual([names[0], sign === 1 ? '+' : '−', names[2]]);
          expect(parsed.unit).toBe(units === 'deg' ? '°' : ' rad');
          expect(angleGap((parsed.value * unit) / DEG, (a + sign * g) / DEG)).toBeLessThanOrEqual(1e-4);
          // "It is shown with φ = …": exactly what the first field shows.
          const shown = showText(eulerForm, q, c);
          expect(parsed.shownName).toBe(names[0]);
          expect(`${parsed.shownValue}`).toBe(shown[0]);
          // And the combination of what is shown is the value said.
          const [first, , last] = shown.map(Number) as [number, number, number];
          expect(angleGap(((first + sign * last) * unit) / DEG, (parsed.value * unit) / DEG)).toBeLessThanOrEqual(1e-4);
        }),
        { numRuns: 60 },
      );
    },
  );
});
