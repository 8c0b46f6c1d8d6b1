/**
 * Small files of rotations for the data tests, each with what it holds worked out by hand (not by the app), so a
 * test comparing the two checks the app.
 */

import type { Quat4 } from './rotation';

export const S = Math.SQRT1_2; // sin 45° = cos 45°

/**
 * An IMU log: a comment, a header, a time column in seconds and scalar-first quaternions.
 *   row 0, t 0:   the identity
 *   row 1, t 0.5: (½, ½, ½, ½), 120° about (1, 1, 1)/√3: R = [[0, 0, 1], [1, 0, 0], [0, 1, 0]] (x → y → z → x)
 *   row 2, t 1:   (0, 0, 0, 1), 180° about z: R = diag(−1, −1, 1)
 *   row 3, t 1.5: (cos 45°, sin 45°, 0, 0), 90° about x
 */
export const IMU_CSV = ['# an IMU log', 't,qw,qx,qy,qz', '0,1,0,0,0', '0.5,0.5,0.5,0.5,0.5', '1,0,0,0,1', `1.5,${S},${S},0,0`, ''].join('\n');

export const IMU_TIMES = [0, 0.5, 1, 1.5] as const;
export const IMU_QUATERNIONS: readonly Quat4[] = [[1, 0, 0, 0], [0.5, 0.5, 0.5, 0.5], [0, 0, 0, 1], [S, S, 0, 0]];

/**
 * The same rows as Euler angles 'xyz' in degrees, R = Rz(ψ)·Ry(θ)·Rx(φ), from the matrices above:
 * θ = −asin R31, φ = atan2(R32, R33), ψ = atan2(R21, R11).
 *   row 1: R31 = 0, R32 = 1, R33 = 0, R21 = 1, R11 = 0 → (90, 0, 90)
 *   row 2: R31 = 0, R32 = 0, R33 = 1, R21 = 0, R11 = −1 → (0, 0, 180)
 *   row 3: Rx(90°) → (90, 0, 0)
 */
export const IMU_EULER_XYZ_DEG: readonly (readonly [number, number, number])[] = [[0, 0, 0], [90, 0, 90], [0, 0, 180], [90, 0, 0]];

/**
 * Quaternions stored scalar last (x, y, z, w), no header, no time: the numbers alone cannot tell which end is w.
 *   row 0: (0, 0, 0, 1) → the identity;   row 1: (0, 0, S, S) → 90° about z, (w, x, y, z) = (S, 0, 0, S)
 * Read as w, x, y, z instead, row 0 would be 180° about z.
 */
export const SCALAR_LAST_TXT = ['0 0 0 1', `0 0 ${S} ${S}`, ''].join('\n');
export const SCALAR_LAST_QUATERNIONS: readonly Quat4[] = [[1, 0, 0, 0], [S, 0, 0, S]];

/**
 * A file with bad rows, each refused with its line number:
 *   line 1 header; line 2 ok; line 3 three numbers instead of four; line 4 "abc" is not a number; line 5 a zero
 *   quaternion; line 6 ok; line 7 a comment; line 8 ok.
 */
export const BAD_ROWS_CSV = ['qw,qx,qy,qz', '1,0,0,0', '1,0,0', '1,abc,0,0', '0,0,0,0', '0,1,0,0', '# done', '0,0,1,0', ''].join('\n');
export const BAD_ROW_LINES = [3, 4, 5] as const;

/** `rows` rows "t,qw,qx,qy,qz" at full precision: a turn about z at 1 rad/s, 100 rows a second. */
export function generatedRecording(rows: number): string {
  const lines = ['t,qw,qx,qy,qz'];
  for (let r = 0; r < rows; r++) {
    const t = r / 100;
    lines.push(`${t},${Math.cos(t / 2)},0,0,${Math.sin(t / 2)}`);
  }
  return `${lines.join('\n')}\n`;
}
