/**
 * Exact decimal text ↔ float64 on UTF-8 bytes, for files of a million rows. Two identities, tested bit for bit:
 *
 *   readDecimal(bytes of t) === Number(t)        for every plain decimal t (src/text/numbers.ts's syntax)
 *   bytes of formatExact(x) === writeShortest(x)  for every finite x (JavaScript's shortest round-trip decimal)
 *
 * Both do the arithmetic in double-double (≈ 106 bits: Dekker 1971, split and exact product without FMA) and use
 * the answer only where that precision provably decides it; in the rare case it does not (the exact value within
 * 2⁻³⁰ of a rounding boundary, or an exponent outside ±280), they fall back to Number() or String(), so the result is
 * always the built-in's. What is saved is the built-ins' per-number string: 2–4× faster than Number(substring) and
 * String(x) on this machine (see tests/bench/data).
 *
 * Module constants: powers of ten as double-double (hi + lo = 10^s to 2⁻¹⁰⁴ relative, computed once with BigInt and
 * checked against BigInt in the tests), and two small scratch arrays (single-threaded: never visible outside a call).
 */

// -------------------------------------------------------------------------------------------------------------------
// Tables

/** 2^27 + 1: Veltkamp's splitter for float64 (a = hi + lo, each with ≤ 26 significant bits). */
const SPLITTER = 134217729;

/** 10^0 … 10^22, exact in float64. */
const POW10 = new Float64Array(23);
for (let i = 0, p = 1; i < 23; i++, p *= 10) POW10[i] = p;

/** Range of the double-double powers of ten 10^s. Beyond ±296 lo is subnormal or hi overflows. */
const MIN_POWER = -296;
const MAX_POWER = 300;
const POWER_HI = new Float64Array(MAX_POWER - MIN_POWER + 1);
const POWER_LO = new Float64Array(MAX_POWER - MIN_POWER + 1);
/** POWER_HI split into two 26-bit halves, for the exact product. */
const POWER_HI_HI = new Float64Array(MAX_POWER - MIN_POWER + 1);
const POWER_HI_LO = new Float64Array(MAX_POWER - MIN_POWER + 1);

const bitsF64 = new Float64Array(1);
const bitsU32 = new Uint32Array(bitsF64.buffer);
/**
 * Whether the platform stores float64 little-endian (every browser and Node on x86 and ARM). Only the writer needs it
 * (writeShortest reads x's bits through bitsU32; elsewhere it falls back to String()); the reader never uses these views.
 */
const LITTLE_ENDIAN = ((): boolean => {
  bitsF64[0] = 1; // 0x3FF00000_00000000
  return bitsU32[1] === 0x3ff00000;
})();

/** 2^e for integer e in [−1074, 1023], exactly. */
const POW2 = new Float64Array(1074 + 1024);
for (let e = -1074, p = 2 ** -1074; e < 1024; e++, p *= 2) POW2[e + 1074] = p;

/** x = m · 2^e exactly, m an integer (BigInt), for finite x ≥ 0. */
function decompose(x: number): [bigint, number] {
  if (x === 0) return [0n, 0];
  let e = 0;
  // Scale into [2^52, 2^53) by exact powers of two, where x is an integer.
  while (x < 2 ** 52) {
    x *= 2;
    e--;
  }
  while (x >= 2 ** 53) {
    x /= 2;
    e++;
  }
  return [BigInt(x), e];
}

/** The float64 nearest to num/den (within 1 ulp), for BigInt num, den > 0. */
function ratioToDouble(num: bigint, den: bigint): number {
  const shift = 64 - (num.toString(2).length - den.toString(2).length);
  const q = shift >= 0 ? (num << BigInt(shift)) / den : num / (den << BigInt(-shift));
  // q · 2^−shift, scaled in steps that stay within the exact powers of two.
  let value = Number(q);
  let e = -shift;
  while (e < -1000) {
    value *= POW2[-1000 + 1074]!;
    e += 1000;
  }
  while (e > 1000) {
    value *= POW2[1000 + 1074]!;
    e -= 1000;
  }
  return value * POW2[e + 1074]!;
}

for (let s = MIN_POWER; s <= MAX_POWER; s++) {
  const hi = Number(`1e${s}`); // correctly rounded
  const [m, e] = decompose(hi);
  // lo = 10^s − m·2^e, as num/den.
  const ten = 10n ** BigInt(Math.abs(s));
  const twoE = 1n << BigInt(Math.abs(e));
  let num: bigint;
  let den: bigint;
  if (s >= 0) {
    num = e >= 0 ? ten - m * twoE : ten * twoE - m;
    den = e >= 0 ? 1n : twoE;
  } else {
    num = e >= 0 ? 1n - m * twoE * ten : twoE - m * ten;
    den = e >= 0 ? ten : ten * twoE;
  }
  const lo = num === 0n ? 0 : num > 0n ? ratioToDouble(num, den) : -ratioToDouble(-num, den);
  const i = s - MIN_POWER;
  POWER_HI[i] = hi;
  POWER_LO[i] = lo;
  const c = SPLITTER * hi;
  POWER_HI_HI[i] = c - (c - hi);
  POWER_HI_LO[i] = hi - POWER_HI_HI[i]!;
}

/** For the tests: 10^s as [hi, lo], s in [MIN_POWER, MAX_POWER]. */
export function powerOfTenDoubleDouble(s: number): [hi: number, lo: number] {
  return [POWER_HI[s - MIN_POWER]!, POWER_LO[s - MIN_POWER]!];
}
export const POWER_RANGE = { min: MIN_POWER, max: MAX_POWER } as const;

// -------------------------------------------------------------------------------------------------------------------
// Reading

/** The bytes as a string (for the fallback; ASCII here, since scanDecimal only falls back after checking the syntax). */
function asciiText(bytes: Uint8Array, start: number, end: number): string {
  let text = '';
  for (let i = start; i < end; i++) text += String.fromCharCode(bytes[i]!);
  return text;
}

/** 1 + 2⁻³⁰: hi + lo·(1 + 2⁻³⁰) still rounding to hi means the exact value is ≥ 2⁻³⁰ half-ulps from a boundary. */
const READ_MARGIN = 1 + 2 ** -30;

/**
 * The double nearest to a double-double hi + lo (|lo| ≤ ½ulp(hi)) known to within far less than 2⁻³⁰ ulp(hi): hi,
 * unless hi + lo is within that margin of halfway to a neighbour of hi (where the error could decide it): then NaN.
 * The neighbour's side is taken into account, also below a power of two, where the gap is half as wide.
 */
export function decidedRounding(hi: number, lo: number): number {
  return hi + lo * READ_MARGIN === hi ? hi : NaN;
}

/**
 * Reads the plain decimal at the start of bytes[start, end): [+-]digits[.digits][(e|E)[+-]digits], at least one
 * mantissa digit (src/text/numbers.ts's syntax, ASCII only), as long as it goes (an 'e' not followed by digits is not
 * taken). Writes its value, exactly Number() of that text (±0, ±Infinity beyond the largest double), to out[at] and
 * returns the position after it; returns -1 if no such number starts there.
 *
 * value = D · 10^E with D the (up to 19) significant digits. D < 10^15 and |E| ≤ 22: one correctly rounded float64
 * operation (Clinger 1990). Otherwise D and 10^E as double-double, their product with relative error < 2⁻⁹⁸; its
 * rounding hi is the answer unless the exact value may lie within that error of a rounding boundary (READ_MARGIN).
 */
export function scanDecimal(bytes: Uint8Array, start: number, end: number, out: Float64Array, at: number): number {
  let i = start;
  let negative = false;
  const first = bytes[i];
  if (first === 45 /* - */) {
    negative = true;
    i++;
  } else if (first === 43 /* + */) {
    i++;
  }
  // D = a · 10^(taken − 9) + b: a holds the first 9 significant digits, b the next 10; beyond 19, only counted.
  let a = 0, b = 0, taken = 0, extra = 0, digit = 0;
  const mantissaStart = i;
  while (i < end && bytes[i] === 48) i++;
  while (i < end && taken < 9 && (digit = bytes[i]! - 48) >= 0 && digit <= 9) {
    a = a * 10 + digit;
    taken++;
    i++;
  }
  while (i < end && taken < 19 && (digit = bytes[i]! - 48) >= 0 && digit <= 9) {
    b = b * 10 + digit;
    taken++;
    i++;
  }
  while (i < end && (digit = bytes[i]! - 48) >= 0 && digit <= 9) {
    extra++;
    i++;
  }
  let mantissaDigits = i - mantissaStart;
  let fractionDigits = 0;
  if (i < end && bytes[i] === 46 /* . */) {
    i++;
    const fractionStart = i;
    if (taken === 0) while (i < end && bytes[i] === 48) i++;
    while (i < end && taken < 9 && (digit = bytes[i]! - 48) >= 0 && digit <= 9) {
      a = a * 10 + digit;
      taken++;
      i++;
    }
    while (i < end && taken < 19 && (digit = bytes[i]! - 48) >= 0 && digit <= 9) {
      b = b * 10 + digit;
      taken++;
      i++;
    }
    const takenEnd = i;
    while (i < end && (digit = bytes[i]! - 48) >= 0 && digit <= 9) i++;
    // Fraction digits beyond the 19 taken are dropped (the value goes to the fallback anyway).
    fractionDigits = takenEnd - fractionStart;
    extra += i - takenEnd;
    mantissaDigits += i - fractionStart;
  }
  if (mantissaDigits === 0) return -1;
  let exponent = 0;
  if (i < end && (bytes[i]! | 32) === 101 /* e */) {
    let j = i + 1;
    let exponentNegative = false;
    if (j < end && (bytes[j] === 45 || bytes[j] === 43)) {
      exponentNegative = bytes[j] === 45;
      j++;
    }
    const exponentStart = j;
    while (j < end && (digit = bytes[j]! - 48) >= 0 && digit <= 9) {
      if (exponent < 1e6) exponent = exponent * 10 + digit;
      j++;
    }
    if (j > exponentStart) {
      i = j;
      if (exponentNegative) exponent = -exponent;
    }
  }
  if (taken === 0) {
    out[at] = negative ? -0 : 0;
    return i;
  }
  if (extra > 0) {
    out[at] = Number(asciiText(bytes, start, i));
    return i;
  }
  const bDigits = taken > 9 ? taken - 9 : 0;
  const e10 = exponent - fractionDigits;
  if (bDigits <= 6 && e10 >= -22 && e10 <= 22) {
    const d = bDigits === 0 ? a : a * POW10[bDigits]! + b; // < 10^15: exact
    const value = e10 >= 0 ? d * POW10[e10]! : d / POW10[-e10]!;
    out[at] = negative ? -value : value;
    return i;
  }
  if (e10 < -280 || e10 > 260) {
    out[at] = Number(asciiText(bytes, start, i));
    return i;
  }

  // D as double-double: a·10^bDigits exactly (Dekker's product), plus b (Knuth's two-sum).
  let dHi: number, dLo: number;
  if (bDigits === 0) {
    dHi = a;
    dLo = 0;
  } else {
    const scale = POW10[bDigits]!;
    const p = a * scale;
    let c = SPLITTER * a;
    const aHi = c - (c - a), aLo = a - aHi;
    c = SPLITTER * scale;
    const sHi = c - (c - scale), sLo = scale - sHi;
    const pErr = aHi * sHi - p + aHi * sLo + aLo * sHi + aLo * sLo;
    const sum = p + b;
    const bVirtual = sum - p;
    const sumErr = p - (sum - bVirtual) + (b - bVirtual);
    const lo = sumErr + pErr;
    dHi = sum + lo;
    dLo = lo - (dHi - sum);
  }
  // D · 10^E.
  const k = e10 - MIN_POWER;
  const pHi = POWER_HI[k]!;
  const p = dHi * pHi;
  const c = SPLITTER * dHi;
  const xHi = c - (c - dHi), xLo = dHi - xHi;
  const yHi = POWER_HI_HI[k]!, yLo = POWER_HI_LO[k]!;
  const pErr = xHi * yHi - p + xHi * yLo + xLo * yHi + xLo * yLo + (dHi * POWER_LO[k]! + dLo * pHi);
  const hi = p + pErr;
  const lo = pErr - (hi - p);
  if (decidedRounding(hi, lo) !== hi || !(hi > 1e-280 && hi < 1e280)) {
    out[at] = Number(asciiText(bytes, start, i));
    return i;
  }
  out[at] = negative ? -hi : hi;
  return i;
}

const oneValue = new Float64Array(1);

/**
 * The number in bytes[start, end) if all of them are one plain decimal (see scanDecimal), else NaN: exactly Number()
 * of that text.
 */
export function readDecimal(bytes: Uint8Array, start: number, end: number): number {
  return scanDecimal(bytes, start, end, oneValue, 0) === end ? oneValue[0]! : NaN;
}

// -------------------------------------------------------------------------------------------------------------------
// Writing

/** Enough room for any formatExact(x): "-0.0000012345678901234567" has 25 characters. */
export const MAX_SHORTEST_LENGTH = 25;

/** "00" … "99" as ASCII pairs. */
const DIGIT_PAIRS = new Uint8Array(200);
for (let i = 0; i < 100; i++) {
  DIGIT_PAIRS[2 * i] = 48 + Math.floor(i / 10);
  DIGIT_PAIRS[2 * i + 1] = 48 + (i % 10);
}

/** Margin, in units of the 17th significant digit, below which a decision falls back to String(x). */
const WRITE_MARGIN = 1e-6;

/**
 * Whether a decimal at `distance` from X lies inside the interval of half-width u around X (1), outside it (−1), or
 * too near its edge to tell from numbers known to ~1e-12 (0: then String(x) decides). Units of the 17th digit.
 */
export function sideOfInterval(distance: number, u: number): 1 | 0 | -1 {
  return distance < u - WRITE_MARGIN ? 1 : distance > u + WRITE_MARGIN ? -1 : 0;
}
const LOG10_2 = 0.3010299956639812;

function writeAscii(text: string, out: Uint8Array, pos: number): number {
  for (let i = 0; i < text.length; i++) out[pos++] = text.charCodeAt(i);
  return pos;
}

/**
 * The 8 decimal digits of the integer v in [0, 10^8), as ASCII, into d[at … at + 8). Quotients by multiplying with
 * the reciprocal: v·10⁻⁴ is off by < 3e-12 and its fraction is a multiple of 10⁻⁴, so adding 1e-9 before truncating
 * gives the exact quotient (likewise for 100, with 1e-6); a division would cost several times more.
 */
function put8(v: number, d: Uint8Array, at: number): void {
  const q = (v * 1e-4 + 1e-9) | 0;
  const r = v - q * 10000;
  let hi = (q * 0.01 + 1e-6) | 0;
  let lo = q - hi * 100;
  d[at] = DIGIT_PAIRS[2 * hi]!;
  d[at + 1] = DIGIT_PAIRS[2 * hi + 1]!;
  d[at + 2] = DIGIT_PAIRS[2 * lo]!;
  d[at + 3] = DIGIT_PAIRS[2 * lo + 1]!;
  hi = (r * 0.01 + 1e-6) | 0;
  lo = r - hi * 100;
  d[at + 4] = DIGIT_PAIRS[2 * hi]!;
  d[at + 5] = DIGIT_PAIRS[2 * hi + 1]!;
  d[at + 6] = DIGIT_PAIRS[2 * lo]!;
  d[at + 7] = DIGIT_PAIRS[2 * lo + 1]!;
}

/**
 * Writes formatExact(x) (String(x), with −0 as "0") as ASCII at out[pos …] and returns the position after it.
 * Precondition: x finite, and MAX_SHORTEST_LENGTH bytes of room (all of which it may use as scratch).
 *
 * Steele & White / Grisu's question, answered in double-double: X = x·10^s in [10^16, 10^17) (to < 2⁻⁹⁸ relative),
 * u = ½ulp(x)·10^s the half-width of the interval of decimals that read back as x. The shortest decimal is the
 * multiple of the largest power 10^j within u of X (the nearest such multiple; u > 0.55, so j = 0 always works:
 * 17 digits). Each comparison is decided only with a margin of WRITE_MARGIN (the error is < 1e-12); inside it, and
 * for powers of two (whose interval is lopsided) and |x| outside [1e-280, 1e280), it is String(x).
 */
export function writeShortest(x: number, out: Uint8Array, pos: number): number {
  if (x === 0) {
    out[pos] = 48;
    return pos + 1;
  }
  const start = pos;
  const original = x;
  if (x < 0) {
    out[pos++] = 45;
    x = -x;
  }
  if (x < 9007199254740992 && Math.floor(x) === x) {
    // An integer below 2^53: its digits, as String() writes it; written backwards, then turned around.
    let v = x, end = pos;
    while (v > 0) {
      const q = Math.floor(v / 10);
      out[end++] = 48 + (v - q * 10);
      v = q;
    }
    for (let i = pos, k = end - 1; i < k; i++, k--) {
      const t = out[i]!;
      out[i] = out[k]!;
      out[k] = t;
    }
    return end;
  }
  if (!(x >= 1e-280 && x < 1e280) || !LITTLE_ENDIAN) return writeAscii(String(original), out, start);
  bitsF64[0] = x;
  const highWord = bitsU32[1]!;
  if ((highWord & 0xfffff) === 0 && bitsU32[0] === 0) return writeAscii(String(original), out, start);
  const biasedExponent = highWord >>> 20;
  const halfUlp = POW2[biasedExponent - 1023 - 53 + 1074]!;

  // X = x · 10^(16 − k), k = floor(log10 x), adjusted until X ∈ [10^16, 10^17).
  let k = Math.floor((biasedExponent - 1023) * LOG10_2);
  // The estimate from the binary exponent can be one too small; one comparison saves a second product.
  if (x >= POWER_HI[k + 1 - MIN_POWER]!) k++;
  const c = SPLITTER * x;
  const xHi = c - (c - x), xLo = x - xHi;
  let bigHi: number, bigLo: number, pHi: number;
  for (;;) {
    const i = 16 - k - MIN_POWER;
    pHi = POWER_HI[i]!;
    const p = x * pHi;
    const yHi = POWER_HI_HI[i]!, yLo = POWER_HI_LO[i]!;
    const pErr = xHi * yHi - p + xHi * yLo + xLo * yHi + xLo * yLo + x * POWER_LO[i]!;
    bigHi = p + pErr;
    bigLo = pErr - (bigHi - p);
    if (bigHi < 1e16) k--;
    else if (bigHi >= 1e17) k++;
    else break;
  }
  // Just below 10^16 (x next to a power of ten): the integer part would have 16 digits.
  if (bigHi === 1e16 && bigLo < 0) return writeAscii(String(original), out, start);
  const u = halfUlp * pHi;

  // X = high · 10^8 + low + fraction: high has 9 digits, low 8, fraction ∈ [0, 1).
  const loFloor = Math.floor(bigLo);
  const fraction = bigLo - loFloor;
  let highD = Math.floor(bigHi / 1e8);
  let lowD = bigHi - highD * 1e8 + loFloor;
  if (lowD < 0) {
    lowD += 1e8;
    highD--;
  } else if (lowD >= 1e8) {
    lowD -= 1e8;
    highD++;
  }
  const high = highD | 0, low = lowD | 0;

  // Where the digits go: JavaScript writes 0.d₁d₂… · 10^n (Number::toString) as d₁…dₙ.dₙ₊₁… for 0 < n ≤ 21,
  // 0.00…d₁d₂… for −6 < n ≤ 0, and d₁.d₂…e±(n−1) otherwise. The 17 digits are written once, at `at`: one place to
  // the right of where the first goes (it, or the integer part, moves left to make room for the point), or after
  // "0.00…".
  const n = k + 1;
  const plain = 0 < n && n <= 21;
  const small = -6 < n && n <= 0;
  const at = small ? pos + 2 - n : pos + 1;
  const d0 = (high * 1e-8 + 1e-9) | 0;
  out[at] = 48 + d0;
  put8(high - d0 * 1e8, out, at + 1);
  put8(low, out, at + 9);

  // The largest j such that a multiple of 10^j lies within u of X, from the digits: below, X's distance to the
  // multiple of 10^j under it (its last j digits and the fraction); above, to the one over it (Infinity if > 10^8).
  let j = 0, bestBelow = fraction, bestAbove = 1 - fraction;
  let tail = 0; // the last jj digits, for jj ≤ 8
  let scale = 1; // 10^jj
  let zeros = true, nines = true; // digits 17 − jj … 8 of high, for jj > 8
  for (let jj = 1; jj <= 16; jj++) {
    const digit = out[at + 17 - jj]! - 48;
    let below: number, above: number;
    if (jj <= 8) {
      tail += digit * scale;
      scale *= 10;
      below = tail + fraction;
      above = scale - below;
    } else {
      zeros = zeros && digit === 0;
      nines = nines && digit === 9;
      below = zeros ? low + fraction : Infinity;
      above = nines ? 1e8 - low - fraction : Infinity;
    }
    const side = sideOfInterval(below < above ? below : above, u);
    if (side === 1) {
      j = jj;
      bestBelow = below;
      bestAbove = above;
    } else if (side === -1) {
      break;
    } else {
      return writeAscii(String(original), out, start);
    }
  }
  // Two multiples equally near: String() takes the even one; leave that to it.
  if (Math.abs(bestBelow - bestAbove) <= WRITE_MARGIN) return writeAscii(String(original), out, start);

  // Round to the nearer multiple of 10^j: drop the last j digits, adding 1 to the digit before them if above.
  let count = 17 - j;
  if (bestAbove < bestBelow) {
    let i = at + count - 1;
    while (i >= at && out[i] === 57) out[i--] = 48;
    // 99…9 + 1 = 10^17 (x just below a power of ten) would move every digit: rare, String() does it.
    if (i < at) return writeAscii(String(original), out, start);
    out[i]!++;
  }
  while (count > 1 && out[at + count - 1] === 48) count--;

  if (plain) {
    const integerDigits = count < n ? count : n;
    for (let i = 0; i < integerDigits; i++) out[pos + i] = out[at + i]!;
    if (count <= n) {
      for (let i = count; i < n; i++) out[pos + i] = 48;
      return pos + n;
    }
    out[pos + n] = 46;
    return pos + count + 1;
  }
  if (small) {
    out[pos] = 48;
    out[pos + 1] = 46;
    for (let i = 0; i < -n; i++) out[pos + 2 + i] = 48;
    return at + count;
  }
  {
    out[pos] = out[at]!;
    if (count > 1) {
      out[pos + 1] = 46;
      pos = at + count;
    } else {
      pos++;
    }
    out[pos++] = 101;
    let e = n - 1;
    if (e < 0) {
      out[pos++] = 45;
      e = -e;
    } else {
      out[pos++] = 43;
    }
    if (e >= 100) {
      out[pos++] = 48 + ((e / 100) | 0);
      e %= 100;
      out[pos++] = 48 + ((e / 10) | 0);
      out[pos++] = 48 + (e % 10);
    } else if (e >= 10) {
      out[pos++] = 48 + ((e / 10) | 0);
      out[pos++] = 48 + (e % 10);
    } else {
      out[pos++] = 48 + e;
    }
  }
  return pos;
}
