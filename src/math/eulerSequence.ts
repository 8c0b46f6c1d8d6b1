/**
 * The 24 Euler sequences (SciPy's notation, see EulerSequence in ./types.ts): their names, the parser, and the
 * parameters that ./euler.ts runs its one algorithm with.
 */

import type { EulerSequence } from './types';

/** An axis by index: 0 = x, 1 = y, 2 = z. */
export type Axis = 0 | 1 | 2;

/** What a sequence is, for the UI: its axes in letter order and its kind. */
export interface EulerSequenceDescription {
  /** The axis of each letter, in letter order ('zxz' → [2, 0, 2]). */
  readonly axes: readonly [Axis, Axis, Axis];
  /** Uppercase: about the body's turned axes. Lowercase (false): about the fixed axes. */
  readonly intrinsic: boolean;
  /** Proper Euler (first axis = third, e.g. 'zxz'); false for Tait–Bryan (three different axes, e.g. 'xyz'). */
  readonly proper: boolean;
}

/** The 24 sequences, in the order of issue 8: extrinsic Tait–Bryan, extrinsic proper, then the same intrinsic. */
export const EULER_SEQUENCES: readonly EulerSequence[] = Object.freeze([
  'xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx',
  'xyx', 'xzx', 'yxy', 'yzy', 'zxz', 'zyz',
  'XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX',
  'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ',
] as const);

/**
 * How ./euler.ts computes one sequence: with P = [e_i e_j e_k] the permutation matrix of the first two letters'
 * axes i, j and the remaining axis k, the entries M_rs = R[at[3r + s]] form the base matrix
 * M = Rz(ε·γ)·Ry(ε·β)·Rx(ε·α) (Tait–Bryan) or M = Rx(ε·γ)·Ry(ε·β)·Rx(ε·α) (proper), angles in letter order.
 */
export interface EulerParameters {
  readonly sequence: EulerSequence;
  readonly description: EulerSequenceDescription;
  readonly proper: boolean;
  /** ε = parity · frame: +1 for (i, j, k) cyclic (xyz, yzx, zxy), −1 anti-cyclic, times −1 for intrinsic. */
  readonly sign: 1 | -1;
  /** Where M_rs is in the row-major Mat3 R: 3·p_r + p_s (extrinsic) or 3·p_s + p_r (intrinsic, Rᵀ), p = (i, j, k). */
  readonly at: readonly number[];
  /** The inverse of `at`: R[n] = M[from[n]], M row-major. */
  readonly from: readonly number[];
  /** For each axis x, y, z, which base axis carries it: u = p[vectorFrom[u]]. */
  readonly vectorFrom: readonly number[];
}

const LETTERS = 'xyz';

function parametersOf(sequence: EulerSequence): EulerParameters {
  const lower = sequence.toLowerCase();
  const axes = [0, 1, 2].map((n) => LETTERS.indexOf(lower[n]!)) as unknown as readonly [Axis, Axis, Axis];
  const intrinsic = sequence !== lower;
  const proper = axes[0] === axes[2];
  const i = axes[0], j = axes[1];
  const k = (3 - i - j) as Axis;
  const cyclic = j === (i + 1) % 3;
  const p = [i, j, k];
  const at: number[] = [];
  for (let r = 0; r < 3; r++) for (let s = 0; s < 3; s++) at.push(intrinsic ? 3 * p[s]! + p[r]! : 3 * p[r]! + p[s]!);
  const from = [0, 1, 2, 3, 4, 5, 6, 7, 8].map((n) => at.indexOf(n));
  const vectorFrom = [0, 1, 2].map((u) => p.indexOf(u as Axis));
  return Object.freeze({
    sequence,
    description: Object.freeze({ axes: Object.freeze(axes), intrinsic, proper }),
    proper,
    sign: ((cyclic ? 1 : -1) * (intrinsic ? -1 : 1)) as 1 | -1,
    at,
    from,
    vectorFrom,
  });
}

/** By sequence name. Looked up with a guard (see eulerParameters), since a plain object also has 'constructor' etc. */
const PARAMETERS: Readonly<Record<EulerSequence, EulerParameters>> = Object.freeze(
  Object.fromEntries(EULER_SEQUENCES.map((s) => [s, parametersOf(s)])) as Record<EulerSequence, EulerParameters>,
);

/** The parameters of a sequence; throws RangeError (as parseEulerSequence) for anything that is not one of the 24. */
export function eulerParameters(sequence: EulerSequence): EulerParameters {
  const p = PARAMETERS[sequence];
  // `p.sequence === sequence` rejects inherited keys such as 'constructor' and '__proto__'.
  if (p !== undefined && p.sequence === sequence) return p;
  throw notASequence(sequence);
}

/** The axes and kind of a sequence. Throws RangeError for anything that is not one of the 24. */
export function describeEulerSequence(sequence: EulerSequence): EulerSequenceDescription {
  return eulerParameters(sequence).description;
}

/**
 * The same rotation's sequence in the other frame: the letters reversed and their case swapped, the angles taken in
 * reverse order. Extrinsic 'abc' [α, β, γ] is intrinsic 'CBA' [γ, β, α], and the other way round: 'xyz' [a, b, c] =
 * 'ZYX' [c, b, a], 'ZXZ' [a, b, c] = 'zxz' [c, b, a]. Throws RangeError for anything that is not one of the 24.
 */
export function counterpartSequence(sequence: EulerSequence): EulerSequence {
  const { intrinsic } = describeEulerSequence(sequence);
  const reversed = [...sequence].reverse().join('');
  return (intrinsic ? reversed.toLowerCase() : reversed.toUpperCase()) as EulerSequence;
}

/** `text` as an EulerSequence, exactly as written (no trimming, no case folding); RangeError naming the forms otherwise. */
export function parseEulerSequence(text: string): EulerSequence {
  return eulerParameters(text as EulerSequence).sequence;
}

const VALID_FORMS =
  'An Euler sequence is three of the letters x, y, z with no letter twice in a row, all lowercase for extrinsic ' +
  "(about the fixed axes) or all uppercase for intrinsic (about the turned axes): 'xyz', 'xzy', 'yxz', 'yzx', " +
  "'zxy', 'zyx', 'xyx', 'xzx', 'yxy', 'yzy', 'zxz', 'zyz', or the same in uppercase ('XYZ' … 'ZYZ').";

/** At most this many characters of the text are quoted. */
const QUOTED_LENGTH = 24;

function notASequence(text: unknown): RangeError {
  if (typeof text !== 'string') {
    const what =
      text === undefined || text === null ? String(text) : typeof text === 'object' ? 'an object' : `the ${typeof text} ${String(text)}`;
    return new RangeError(`The Euler sequence must be text, but it is ${what}. ${VALID_FORMS}`);
  }
  const chars = Array.from(text); // by code points, so an emoji is never cut in half
  const quoted = JSON.stringify(chars.length > QUOTED_LENGTH ? `${chars.slice(0, QUOTED_LENGTH).join('')}…` : text);
  return new RangeError(`${quoted} is not an Euler sequence: ${whatIsWrong(chars)}. ${VALID_FORMS}`);
}

function whatIsWrong(chars: readonly string[]): string {
  if (chars.length === 0) return 'it is empty';
  if (chars.length !== 3) return `it has ${chars.length} characters, not 3`;
  const bad = chars.find((c) => !'xyzXYZ'.includes(c));
  if (bad !== undefined) return `${JSON.stringify(bad)} is not an axis (the axes are x, y and z)`;
  const upper = chars.filter((c) => c === c.toUpperCase()).length;
  if (upper !== 0 && upper !== 3) return 'it mixes lowercase (extrinsic) and uppercase (intrinsic) letters';
  const twice = chars.findIndex((c, n) => n > 0 && c === chars[n - 1]);
  if (twice > 0) return `it turns about ${chars[twice]!.toLowerCase()} twice in a row, which is one turn`;
  return 'it is not one of the 24';
}
