/**
 * The Euler-angle form, in any of the 24 sequences (SciPy's notation; see EulerSequence in src/math/types.ts).
 * The fields euler.phi, euler.theta, euler.psi are the first, second and third angle in the order of the letters.
 * Angle names: Tait–Bryan sequences name each angle by its axis (φ about x, θ about y, ψ about z: roll, pitch, yaw);
 * proper Euler sequences name them by position (φ, θ, ψ, as Goldstein's ZXZ).
 */

import {
  EULER_SEQUENCES,
  counterpartSequence,
  describeEulerSequence,
  eulerSequenceToQuat,
  gimbalLockCombination,
  quatToEulerSequence,
  type EulerSequence,
  type Vec3,
} from '../math';
import { fromRadians, toRadians, type Conventions } from './conventions';
import type { Field, Form, FormNote } from './forms';
import { formatDisplay } from './numbers';

const AXIS_LETTERS = ['x', 'y', 'z'] as const;
const ANGLE_BY_AXIS = ['φ', 'θ', 'ψ'] as const;
const ORDINALS = ['1st', '2nd', '3rd'] as const;
const FIELD_NAMES = ['euler.phi', 'euler.theta', 'euler.psi'] as const;

/** The angles' names in letter order: ['ψ', 'θ', 'φ'] for 'ZYX', ['φ', 'θ', 'ψ'] for 'zxz'. */
export function eulerAngleNames(sequence: EulerSequence): readonly [string, string, string] {
  const { axes, proper } = describeEulerSequence(sequence);
  return proper ? ANGLE_BY_AXIS : [ANGLE_BY_AXIS[axes[0]], ANGLE_BY_AXIS[axes[1]], ANGLE_BY_AXIS[axes[2]]];
}

/** The axis each angle turns about, in letter order: fixed axes ['x', 'y', 'z'], or turned ones ['z', 'y′', 'x″']. */
export function eulerAxisNames(sequence: EulerSequence): readonly [string, string, string] {
  const { axes, intrinsic } = describeEulerSequence(sequence);
  const primes = intrinsic ? ['', '′', '″'] : ['', '', ''];
  return [0, 1, 2].map((i) => AXIS_LETTERS[axes[i]!] + primes[i]) as unknown as [string, string, string];
}

/** "R = Rz(ψ)·Ry(θ)·Rx(φ)": the product, leftmost factor applied last, for either frame. */
export function eulerEquation(sequence: EulerSequence): string {
  const { axes, intrinsic } = describeEulerSequence(sequence);
  const names = eulerAngleNames(sequence);
  const factors = [0, 1, 2].map((i) => `R${AXIS_LETTERS[axes[i]!]}(${names[i]})`);
  // Extrinsic 'abc': R = R_c(γ)·R_b(β)·R_a(α); intrinsic 'ABC': R = R_A(α)·R_B(β)·R_C(γ).
  return `R = ${(intrinsic ? factors : factors.reverse()).join('·')}`;
}

/** Where a sequence is a known source's convention, in words. Each claim is checked against that source. */
const KNOWN_USES: Partial<Record<EulerSequence, string>> = {
  // The seed's eAngles2rotM; ROS REP 103: "fixed axis roll, pitch, yaw about X, Y, Z axes respectively" (tf2 setRPY).
  xyz: 'roll, pitch, yaw about the fixed axes (the seed; ROS roll-pitch-yaw)',
  // MATLAB angle2dcm / eul2rotm default 'ZYX': "R1 is z-axis rotation (yaw), R2 is y-axis rotation (pitch), and R3 is
  // x-axis rotation (roll)", intrinsic.
  ZYX: 'yaw, pitch, roll (aerospace; MATLAB eul2rotm and angle2dcm default)',
  // three.js Euler: default order 'XYZ', "intrinsic Tait-Bryan angles".
  XYZ: "three.js Euler's default order 'XYZ'",
  // Unity Quaternion.Euler(x, y, z): "rotates z degrees around the z axis, x degrees around the x axis, and y degrees
  // around the y axis; applied in that order" (about the fixed axes).
  zxy: 'Unity Quaternion.Euler: z, then x, then y (enter the angles in that order)',
  // Goldstein, Classical Mechanics, the x-convention: φ about z, θ about the turned x′, ψ about z″.
  ZXZ: 'classical mechanics (Goldstein: precession, nutation, spin)',
};

/** "ZYX intrinsic: yaw, pitch, roll (aerospace…); the same as xyz extrinsic with the angles reversed". */
export function describeSequenceInWords(sequence: EulerSequence): string {
  const { intrinsic } = describeEulerSequence(sequence);
  const names = eulerAngleNames(sequence);
  const axes = eulerAxisNames(sequence);
  const counterpart = counterpartSequence(sequence);
  const what =
    KNOWN_USES[sequence] ??
    `${names[0]} about ${axes[0]}, then ${names[1]} about ${axes[1]}, then ${names[2]} about ${axes[2]}`;
  return `${sequence} ${intrinsic ? 'intrinsic' : 'extrinsic'}: ${what}; the same as ${counterpart} ${intrinsic ? 'extrinsic' : 'intrinsic'} with the angles reversed`;
}

function fields(c: Conventions): Field[] {
  const names = eulerAngleNames(c.eulerSequence);
  const axes = eulerAxisNames(c.eulerSequence);
  const unit = c.units === 'deg' ? ' (°)' : ' (rad)';
  return FIELD_NAMES.map((name, i) => ({
    name,
    label: `${ORDINALS[i]}: ${names[i]} about ${axes[i]}${unit}`,
    what: `${names[i]} (about ${axes[i]})`,
  }));
}

/** An angle as the panel shows it, with its unit: "20°" or "0.349066 rad". */
export function angleText(angleRad: number, c: Conventions): string {
  return `${formatDisplay(fromRadians(angleRad, c.units))}${c.units === 'deg' ? '°' : ' rad'}`;
}

function notes(q: Parameters<Form['show']>[0], c: Conventions): FormNote[] {
  const { solutions, gimbalLock } = quatToEulerSequence(q, c.eulerSequence);
  const names = eulerAngleNames(c.eulerSequence);
  const list = (angles: Vec3) => angles.map((a, i) => `${names[i]} = ${angleText(a, c)}`).join(', ');
  const result: FormNote[] = [{ id: 'second-solution', text: `Second solution (same rotation): ${list(solutions[1])}` }];
  if (gimbalLock) {
    const [first, middle] = solutions[0];
    const { sign, value } = gimbalLockCombination(c.eulerSequence, solutions[0]);
    const { proper } = describeEulerSequence(c.eulerSequence);
    const combination = `${names[0]} ${sign > 0 ? '+' : '−'} ${names[2]}`;
    const deg = c.units === 'deg';
    const at = proper
      ? Math.cos(middle) > 0 ? (deg ? '0°' : '0 rad') : deg ? '180°' : 'π rad'
      : Math.sin(middle) > 0 ? (deg ? '+90°' : '+π/2 rad') : deg ? '−90°' : '−π/2 rad';
    result.push({
      id: 'gimbal-lock',
      text:
        `Gimbal lock: ${names[1]} = ${at} (to within 1e-9 rad), so the first and third turns are about the same axis ` +
        `and only ${combination} = ${angleText(value, c)} is determined. It is shown with ${names[0]} = ${angleText(first, c)}; ` +
        `any ${names[0]} with ${names[2]} to match is the same rotation.`,
    });
  }
  return result;
}

export const eulerForm: Form = {
  id: 'euler',
  title: 'Euler angles',
  settings: [
    {
      key: 'eulerSequence',
      name: 'euler.sequence',
      legend: 'Sequence',
      kind: 'select',
      options: EULER_SEQUENCES.map((sequence) => ({ value: sequence, label: describeSequenceInWords(sequence) })),
    },
  ],
  fields,
  convention(c) {
    const { intrinsic } = describeEulerSequence(c.eulerSequence);
    const names = eulerAngleNames(c.eulerSequence);
    const axes = eulerAxisNames(c.eulerSequence);
    const order = `${names[0]} about ${axes[0]}, then ${names[1]} about ${axes[1]}, then ${names[2]} about ${axes[2]}`;
    return `${eulerEquation(c.eulerSequence)}: turn by ${order}, ${intrinsic ? 'about the turned (body) axes' : 'about the fixed axes'}.`;
  },
  read: ([a = 0, b = 0, g = 0], c) => ({
    rotation: eulerSequenceToQuat([toRadians(a, c.units), toRadians(b, c.units), toRadians(g, c.units)], c.eulerSequence),
  }),
  show: (q, c) => quatToEulerSequence(q, c.eulerSequence).solutions[0].map((a) => fromRadians(a, c.units)),
  notes,
};
