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
/** Whether the platform stores float64 little-endian (every browser and Node on x86 and ARM); else the fast paths are off. */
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

/** The bytes as a string (for the fallback; ASCII here, since readDecimal only falls back after checking the syntax). */
function asciiText(bytes: Uint8Array, start: number, end: number): string {
  let text = '';
  for (let i = start; i < end; i++) text += String.fromCharCode(bytes[i]!);
  return text;
}

/** 1 + 2⁻³⁰: hi + lo·(1 + 2⁻³⁰) still rounding to hi means the exact value is ≥ 2⁻³⁰ half-ulps from a boundary. */
const READ_MARGIN = 1 + 2 ** -30;

/**
 * The number in bytes[start, end) if they are a plain decimal, [+-]digits[.digits][(e|E)[+-]digits] with at least one
 * mantissa digit (src/text/numbers.ts's syntax, ASCII only), else NaN. Exactly Number() of that text: ±0, and ±Infinity
 * beyond the largest double (which the caller refuses).
 *
 * value = D · 10^E with D the (up to 19) significant digits. D < 10^15 and |E| ≤ 22: one correctly rounded float64
 * operation (Clinger 1990). Otherwise D and 10^E as double-double, their product with relative error < 2⁻⁹⁸; its
 * rounding hi is the answer unless the exact value may lie within that error of a rounding boundary (READ_MARGIN).
 */
export function readDecimal(bytes: Uint8Array, start: number, end: number): number {
  let i = start;
  let negative = false;
  const first = bytes[i];
  if (first === 45 /* - */) {
    negative = true;
    i++;
  } else if (first === 43 /* + */) {
    i++;
  }
  // D = a · 10^bDigits + b: a holds the first 9 significant digits, b the next 10.
  let a = 0, b = 0, aDigits = 0, bDigits = 0, digits = 0, significant = 0, fractionDigits = 0;
  let tooLong = false;
  for (; i < end; i++) {
    const d = bytes[i]! - 48;
    if (d < 0 || d > 9) break;
    digits++;
    if (significant === 0 && d === 0) continue;
    significant++;
    if (aDigits < 9) {
      a = a * 10 + d;
      aDigits++;
    } else if (bDigits < 10) {
      b = b * 10 + d;
      bDigits++;
    } else {
      tooLong = true;
    }
  }
  if (i < end && bytes[i] === 46 /* . */) {
    i++;
    for (; i < end; i++) {
      const d = bytes[i]! - 48;
      if (d < 0 || d > 9) break;
      digits++;
      fractionDigits++;
      if (significant === 0 && d === 0) continue;
      significant++;
      if (aDigits < 9) {
        a = a * 10 + d;
        aDigits++;
      } else if (bDigits < 10) {
        b = b * 10 + d;
        bDigits++;
      } else {
        tooLong = true;
      }
    }
  }
  if (digits === 0) return NaN;
  let exponent = 0;
  if (i < end && (bytes[i]! | 32) === 101 /* e */) {
    i++;
    let exponentNegative = false;
    if (i < end && (bytes[i] === 45 || bytes[i] === 43)) {
      exponentNegative = bytes[i] === 45;
      i++;
    }
    let exponentDigits = 0;
    for (; i < end; i++) {
      const d = bytes[i]! - 48;
      if (d < 0 || d > 9) break;
      exponentDigits++;
      if (exponent < 1e6) exponent = exponent * 10 + d;
    }
    if (exponentDigits === 0) return NaN;
    if (exponentNegative) exponent = -exponent;
  }
  if (i !== end) return NaN;
  if (significant === 0) return negative ? -0 : 0;
  if (tooLong || !LITTLE_ENDIAN) return Number(asciiText(bytes, start, end));

  const e10 = exponent - fractionDigits;
  if (bDigits <= 6 && e10 >= -22 && e10 <= 22) {
    const d = bDigits === 0 ? a : a * POW10[bDigits]! + b; // < 10^15: exact
    const value = e10 >= 0 ? d * POW10[e10]! : d / POW10[-e10]!;
    return negative ? -value : value;
  }
  if (e10 < -280 || e10 > 260) return Number(asciiText(bytes, start, end));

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
  if (hi + lo * READ_MARGIN !== hi || !(hi > 1e-280 && hi < 1e280)) return Number(asciiText(bytes, start, end));
  return negative ? -hi : hi;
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
/** Scratch: the 17 significant digits (ASCII) of the number being written. */
const digitsScratch = new Uint8Array(20);

/** Margin, in units of the 17th significant digit, below which a decision falls back to String(x). */
const WRITE_MARGIN = 1e-6;
const LOG10_2 = 0.3010299956639812;

function writeAscii(text: string, out: Uint8Array, pos: number): number {
  for (let i = 0; i < text.length; i++) out[pos++] = text.charCodeAt(i);
  return pos;
}

/** The 8 decimal digits of the integer v in [0, 10^8), as ASCII, into d[at … at + 8). */
function put8(v: number, d: Uint8Array, at: number): void {
  const q = (v / 10000) | 0;
  const r = v - q * 10000;
  let hi = (q / 100) | 0;
  let lo = q - hi * 100;
  d[at] = DIGIT_PAIRS[2 * hi]!;
  d[at + 1] = DIGIT_PAIRS[2 * hi + 1]!;
  d[at + 2] = DIGIT_PAIRS[2 * lo]!;
  d[at + 3] = DIGIT_PAIRS[2 * lo + 1]!;
  hi = (r / 100) | 0;
  lo = r - hi * 100;
  d[at + 4] = DIGIT_PAIRS[2 * hi]!;
  d[at + 5] = DIGIT_PAIRS[2 * hi + 1]!;
  d[at + 6] = DIGIT_PAIRS[2 * lo]!;
  d[at + 7] = DIGIT_PAIRS[2 * lo + 1]!;
}

/**
 * Writes formatExact(x) (String(x), with −0 as "0") as ASCII at out[pos …] and returns the position after it.
 * Precondition: x finite, and MAX_SHORTEST_LENGTH bytes of room.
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
  const d = digitsScratch;
  if (x < 9007199254740992 && Math.floor(x) === x) {
    // An integer below 2^53: its digits, as String() writes it.
    let n = x, length = 0;
    while (n > 0) {
      const q = Math.floor(n / 10);
      d[length++] = 48 + (n - q * 10);
      n = q;
    }
    for (let i = length - 1; i >= 0; i--) out[pos++] = d[i]!;
    return pos;
  }
  if (!(x >= 1e-280 && x < 1e280) || !LITTLE_ENDIAN) return writeAscii(String(original), out, start);
  bitsF64[0] = x;
  const highWord = bitsU32[1]!;
  if ((highWord & 0xfffff) === 0 && bitsU32[0] === 0) return writeAscii(String(original), out, start);
  const biasedExponent = highWord >>> 20;
  const halfUlp = POW2[biasedExponent - 1023 - 53 + 1074]!;

  // X = x · 10^(16 − k), k = floor(log10 x), adjusted until X ∈ [10^16, 10^17).
  let k = Math.floor((biasedExponent - 1023) * LOG10_2);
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

  // The largest j such that a multiple of 10^j lies within u of X. dBelow, dAbove: X's distances to the multiples
  // of 10^j below and above it (Infinity where more than 10^8).
  let j = 0, bestBelow = fraction, bestAbove = 1 - fraction, bestRemainder = 0;
  let m = 1;
  for (let jj = 1; jj <= 16; jj++) {
    let dBelow: number, dAbove: number, remainder: number;
    if (jj <= 8) {
      m *= 10;
      remainder = low % m;
      dBelow = remainder + fraction;
      dAbove = m - dBelow;
    } else {
      m = jj === 9 ? 10 : m * 10;
      remainder = high % m;
      dBelow = remainder === 0 ? low + fraction : Infinity;
      dAbove = remainder === m - 1 ? 1e8 - low - fraction : Infinity;
    }
    const nearest = dBelow < dAbove ? dBelow : dAbove;
    if (nearest < u - WRITE_MARGIN) {
      j = jj;
      bestBelow = dBelow;
      bestAbove = dAbove;
      bestRemainder = remainder;
    } else if (nearest > u + WRITE_MARGIN) {
      break;
    } else {
      return writeAscii(String(original), out, start);
    }
  }
  // Two multiples equally near: String() takes the even one; leave that to it.
  if (Math.abs(bestBelow - bestAbove) <= WRITE_MARGIN) return writeAscii(String(original), out, start);
  const below = bestBelow < bestAbove;
  let high2 = high, low2: number;
  if (j <= 8) {
    low2 = below ? low - bestRemainder : low - bestRemainder + POW10[j]!;
    if (low2 >= 1e8) {
      low2 -= 1e8;
      high2++;
    }
  } else {
    low2 = 0;
    high2 = below ? high - bestRemainder : high - bestRemainder + POW10[j - 8]!;
  }

  // The digits d[0 … count), value = 0.d₁d₂… · 10^n (JavaScript's Number::toString notation).
  let n = k + 1, count: number;
  if (high2 === 1e9) {
    d[0] = 49;
    count = 1;
    n = k + 2;
  } else {
    const top = (high2 / 1e8) | 0;
    d[0] = 48 + top;
    put8(high2 - top * 1e8, d, 1);
    put8(low2, d, 9);
    count = 17;
    while (d[count - 1] === 48) count--;
  }
  if (count <= n && n <= 21) {
    for (let i = 0; i < count; i++) out[pos++] = d[i]!;
    for (let i = count; i < n; i++) out[pos++] = 48;
  } else if (0 < n && n <= 21) {
    for (let i = 0; i < n; i++) out[pos++] = d[i]!;
    out[pos++] = 46;
    for (let i = n; i < count; i++) out[pos++] = d[i]!;
  } else if (-6 < n && n <= 0) {
    out[pos++] = 48;
    out[pos++] = 46;
    for (let i = 0; i < -n; i++) out[pos++] = 48;
    for (let i = 0; i < count; i++) out[pos++] = d[i]!;
  } else {
    out[pos++] = d[0]!;
    if (count > 1) {
      out[pos++] = 46;
      for (let i = 1; i < count; i++) out[pos++] = d[i]!;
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
