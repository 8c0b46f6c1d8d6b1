/**
 * MATLAB Aerospace Toolbox's angle2dcm, written out by hand from its documentation, for the tests' expected values
 * (never from the app). mathworks.com/help/aerotbx/ug/angle2dcm.html: the angles, in radians, "represent a series of
 * right-hand intrinsic passive rotations from frame A to frame B", default sequence 'ZYX' (yaw, pitch, roll), and
 * for sequence 'ABC' with angles r1, r2, r3:
 *
 *   dcm = T_C(r3)·T_B(r2)·T_A(r1)        e.g. 'ZYX': dcm = Tx(roll)·Ty(pitch)·Tz(yaw)
 *
 * with the passive (frame) elementary matrices T_a(α) = R_a(α)ᵀ below. The DCM maps a fixed vector's coordinates
 * in frame A to its coordinates in frame B: v_B = dcm·v_A.
 */

import { matTimes, type Mat9 } from './rotation';

/** The passive elementary rotations (frame turned by α, right-handed), α in radians. */
export function frameX(alpha: number): Mat9 {
  const c = Math.cos(alpha), s = Math.sin(alpha);
  return [1, 0, 0, 0, c, s, 0, -s, c];
}
export function frameY(alpha: number): Mat9 {
  const c = Math.cos(alpha), s = Math.sin(alpha);
  return [c, 0, -s, 0, 1, 0, s, 0, c];
}
export function frameZ(alpha: number): Mat9 {
  const c = Math.cos(alpha), s = Math.sin(alpha);
  return [c, s, 0, -s, c, 0, 0, 0, 1];
}

const FRAME = { X: frameX, Y: frameY, Z: frameZ } as const;

export type Angle2dcmSequence = `${'X' | 'Y' | 'Z'}${'X' | 'Y' | 'Z'}${'X' | 'Y' | 'Z'}`;

/** dcm = angle2dcm(r1, r2, r3, sequence), radians, row-major: T_C(r3)·T_B(r2)·T_A(r1). */
export function angle2dcm(r1: number, r2: number, r3: number, sequence: Angle2dcmSequence = 'ZYX'): Mat9 {
  const [a, b, c] = [...sequence] as ('X' | 'Y' | 'Z')[];
  return matTimes(FRAME[c!](r3), matTimes(FRAME[b!](r2), FRAME[a!](r1)));
}

/** The matrix as MATLAB writes a literal: "[a b c; d e f; g h i]", each entry formatted by `format`. */
export function matlabLiteral(m: Mat9, format: (x: number) => string = String): string {
  const rows = [0, 1, 2].map((i) => m.slice(3 * i, 3 * i + 3).map(format).join(' '));
  return `[${rows.join('; ')}]`;
}

/**
 * What MATLAB's default `format short` shows for a matrix whose entries are all below 1 in magnitude: 4 decimals,
 * a column of right-aligned numbers per entry, and exact zeros as a bare 0, e.g.
 *     0.7036    0.7036   -0.0998
 *    -0.7071    0.7071         0
 */
export function matlabFormatShort(m: Mat9): string {
  const entry = (x: number) => (x === 0 ? '0' : x.toFixed(4)).padStart(10);
  return [0, 1, 2].map((i) => m.slice(3 * i, 3 * i + 3).map(entry).join('')).join('\n');
}
