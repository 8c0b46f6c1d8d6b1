/**
 * Vector helpers of the core, for finite components (not checked: callers validate).
 * Both keep full precision where the sum of squares would over- or underflow.
 */

/**
 * Euclidean length of the 4 numbers, without overflow or underflow for any finite input.
 * Precondition: finite components (not checked: callers validate).
 */
export function norm4(w: number, x: number, y: number, z: number): number {
  const sumSquares = w * w + x * x + y * y + z * z;
  // Fast path; outside it squares over- or underflow, so scale by the largest component first.
  if (sumSquares > 1e-290 && sumSquares < 1e290) return Math.sqrt(sumSquares);
  const scale = Math.max(Math.abs(w), Math.abs(x), Math.abs(y), Math.abs(z));
  if (scale === 0) return 0;
  const a = w / scale;
  const b = x / scale;
  const c = y / scale;
  const d = z / scale;
  return scale * Math.sqrt(a * a + b * b + c * c + d * d);
}

/**
 * sign · (w, x, y, z) / ‖(w, x, y, z)‖, correct to rounding for any finite input that is not all 0 (not checked),
 * including huge and subnormal components, where ‖·‖ itself is not representable or has few digits.
 * Never returns −0 (so equal results print the same).
 */
export function unit4(w: number, x: number, y: number, z: number, sign: 1 | -1 = 1): [number, number, number, number] {
  const sumSquares = w * w + x * x + y * y + z * z;
  if (!(sumSquares > 1e-290 && sumSquares < 1e290)) {
    // Divide by the largest magnitude first: the largest becomes ±1 and the norm lies in [1, 2].
    const scale = Math.max(Math.abs(w), Math.abs(x), Math.abs(y), Math.abs(z));
    w /= scale;
    x /= scale;
    y /= scale;
    z /= scale;
    const n = sign * Math.sqrt(w * w + x * x + y * y + z * z);
    return [w / n + 0, x / n + 0, y / n + 0, z / n + 0];
  }
  const n = sign * Math.sqrt(sumSquares);
  return [w / n + 0, x / n + 0, y / n + 0, z / n + 0];
}
