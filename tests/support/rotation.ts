/**
 * Small, independent arithmetic for the tests' expected values (unit and browser): written out by hand here, not taken from
 * the app, so a test that compares the two checks the app rather than itself.
 */

export type Quat4 = readonly [number, number, number, number];
export type Mat9 = readonly [number, number, number, number, number, number, number, number, number];

export const DEG = Math.PI / 180;

/**
 * How far apart two quaternions are as rotations: the largest component difference between a and the nearer of
 * b and −b. NaN-safe: anything not 4 finite numbers gives Infinity.
 */
export function rotationDistance(a: readonly number[], b: readonly number[]): number {
  if (a.length !== 4 || b.length !== 4 || [...a, ...b].some((v) => !Number.isFinite(v))) return Infinity;
  let same = 0;
  let opposite = 0;
  for (let i = 0; i < 4; i++) {
    same = Math.max(same, Math.abs(a[i]! - b[i]!));
    opposite = Math.max(opposite, Math.abs(a[i]! + b[i]!));
  }
  return Math.min(same, opposite);
}

/** What a field shows for x: 6 decimals, trailing zeros trimmed, never "-0" (String(Number(…)) does all three). */
export function shown(x: number): string {
  return String(Number(x.toFixed(6)));
}

/** (cos(a/2), sin(a/2)·u) for a unit axis u, angle in degrees. */
export function quatAbout(axis: readonly [number, number, number], degrees: number): Quat4 {
  const half = (degrees * DEG) / 2;
  const s = Math.sin(half);
  return [Math.cos(half), axis[0] * s, axis[1] * s, axis[2] * s];
}

/** Hamilton product a ⊗ b (b first, then a). */
export function hamilton(a: Quat4, b: Quat4): Quat4 {
  const [aw, ax, ay, az] = a;
  const [bw, bx, by, bz] = b;
  return [
    aw * bw - ax * bx - ay * by - az * bz,
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
  ];
}

/** Row-major a · b. */
export function matTimes(a: Mat9, b: Mat9): Mat9 {
  const out: number[] = [];
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      let sum = 0;
      for (let k = 0; k < 3; k++) sum += a[3 * i + k]! * b[3 * k + j]!;
      out.push(sum);
    }
  }
  return out as unknown as Mat9;
}

/** The elementary rotations, angles in degrees. */
export function rotX(degrees: number): Mat9 {
  const c = Math.cos(degrees * DEG), s = Math.sin(degrees * DEG);
  return [1, 0, 0, 0, c, -s, 0, s, c];
}
export function rotY(degrees: number): Mat9 {
  const c = Math.cos(degrees * DEG), s = Math.sin(degrees * DEG);
  return [c, 0, s, 0, 1, 0, -s, 0, c];
}
export function rotZ(degrees: number): Mat9 {
  const c = Math.cos(degrees * DEG), s = Math.sin(degrees * DEG);
  return [c, -s, 0, s, c, 0, 0, 0, 1];
}

/** R = Rz(ψ)·Ry(θ)·Rx(φ), degrees. */
export function eulerMatrix(phi: number, theta: number, psi: number): Mat9 {
  return matTimes(rotZ(psi), matTimes(rotY(theta), rotX(phi)));
}
