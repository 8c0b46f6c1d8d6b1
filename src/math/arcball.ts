import { norm4 } from './vector';
import type { Quat, Vec3 } from './types';
import { requireFinite, requireVec3 } from './validate';

/**
 * Holroyd's arcball point m(x, y) for a ball of radius r (the seed's my_MouseClickFcn):
 * on the sphere (x, y, √(r² − x² − y²)) where x² + y² < r²/2; outside, the hyperbolic sheet z = r²/(2√(x² + y²)),
 * scaled back to length r. The two meet at x² + y² = r²/2, so a drag never jumps. Every point has z > 0.
 * Preconditions: finite x, y and r > 0 (RangeError otherwise).
 */
export function arcballPoint(x: number, y: number, r: number): Vec3 {
  requireFinite(x, 'The arcball x');
  requireFinite(y, 'The arcball y');
  requireFinite(r, 'The arcball radius');
  if (!(r > 0)) throw new RangeError(`The arcball radius must be positive, but it is ${r}.`);
  if (!(r > 1e-100 && r < 1e100)) {
    // r² would over- or underflow; the point scales with (x, y, r), so work in units of the largest.
    const s = Math.max(Math.abs(x), Math.abs(y), r);
    const [px, py, pz] = holroydPoint(x / s, y / s, r / s);
    return [px * s, py * s, pz * s];
  }
  return holroydPoint(x, y, r);
}

function holroydPoint(x: number, y: number, r: number): Vec3 {
  const d2 = x * x + y * y;
  const r2 = r * r;
  if (d2 < r2 / 2) return [x, y, Math.sqrt(r2 - d2)];
  const z = r2 / (2 * Math.sqrt(d2));
  const k = r / norm4(0, x, y, z);
  return [k * x, k * y, k * z];
}

/**
 * The unit quaternion of the shortest rotation taking the direction of m0 to that of m1 (the seed's my_MouseMoveFcn):
 * about m0 × m1, by the angle between them. Built from half angles with no trigonometry:
 * q ∝ (‖m0‖‖m1‖ + m0·m1, m0 × m1), where the scalar part is taken as ‖m0 × m1‖²/(‖m0‖‖m1‖ − m0·m1) when m0·m1 < 0, so
 * neither near-0 nor near-π angles lose digits (as acos would).
 * Degenerate cases: parallel vectors give the identity; opposite vectors give a half turn about an axis ⟂ m0.
 * Preconditions: finite, non-zero m0 and m1 (RangeError otherwise).
 */
export function arcballRotation(m0: Vec3, m1: Vec3): Quat {
  requireVec3(m0, 'The arcball start point');
  requireVec3(m1, 'The arcball end point');
  let ax = m0[0], ay = m0[1], az = m0[2];
  let bx = m1[0], by = m1[1], bz = m1[2];
  let a2 = ax * ax + ay * ay + az * az;
  let b2 = bx * bx + by * by + bz * bz;
  if (!(a2 > 1e-140 && a2 < 1e140 && b2 > 1e-140 && b2 < 1e140)) {
    // Far from unit length, the products below would over- or underflow: make both unit first.
    const n0 = norm4(0, ax, ay, az);
    const n1 = norm4(0, bx, by, bz);
    if (n0 === 0 || n1 === 0) throw new RangeError('An arcball point is (0, 0, 0), which has no direction.');
    ax /= n0; ay /= n0; az /= n0;
    bx /= n1; by /= n1; bz /= n1;
    a2 = ax * ax + ay * ay + az * az;
    b2 = bx * bx + by * by + bz * bz;
  }
  const lengths = Math.sqrt(a2 * b2); // ‖m0‖‖m1‖
  const dot = ax * bx + ay * by + az * bz;
  const cx = ay * bz - az * by;
  const cy = az * bx - ax * bz;
  const cz = ax * by - ay * bx;
  const cross2 = cx * cx + cy * cy + cz * cz;
  if (cross2 === 0 && dot < 0) return halfTurnPerpendicularTo(ax, ay, az);
  const w = dot >= 0 ? lengths + dot : cross2 / (lengths - dot);
  const n = norm4(w, cx, cy, cz);
  return [w / n, cx / n, cy / n, cz / n];
}

/** A half turn about a unit axis perpendicular to (x, y, z), chosen against the smallest component. */
function halfTurnPerpendicularTo(x: number, y: number, z: number): Quat {
  const ax = Math.abs(x), ay = Math.abs(y), az = Math.abs(z);
  // (x, y, z) × e, with e the basis vector least aligned with it.
  const [px, py, pz] = ax <= ay && ax <= az ? [0, z, -y] : ay <= az ? [-z, 0, x] : [y, -x, 0];
  const n = norm4(0, px, py, pz);
  return [0, px / n, py / n, pz / n];
}
