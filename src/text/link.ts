/**
 * The rotation and its settings in a URL fragment: #q=w,x,y,z&seq=XYZ&qorder=xyzw&mat=passive&units=rad&….
 * The rotation is written as #q= (shortest round-trip numbers, so a copied link restores it bit for bit), and read
 * from any of #q=, #euler=, #axisAngle=, #rotvec=, #matrix=, each in the link's own settings (default: the seed's
 * conventions, so old links mean what they meant). Other parameters (show=, target-…=, row=, …) are passed on raw to
 * the modules that own them.
 */

import { parseEulerSequence, type Quat } from '../math';
import { DEFAULT_CONVENTIONS, type Conventions } from './conventions';
import { ROTATION_KEYS, readRotationText, writeRotationText } from './rotationText';
import { shorten } from './numbers';

/** Longest fragment we read; anything longer is refused before it is parsed. */
const MAX_FRAGMENT_LENGTH = 4000;

interface SettingKey<K extends keyof Conventions> {
  readonly key: K;
  parse(value: string): Conventions[K];
}

function oneOf<T extends string>(values: readonly T[], what: string) {
  return (value: string): T => {
    if ((values as readonly string[]).includes(value)) return value as T;
    throw new RangeError(`${what} must be ${values.map((v) => `"${v}"`).join(' or ')}, not "${shorten(value)}".`);
  };
}

/** The settings a link may carry, by their key in the link. */
const SETTING_KEYS: { readonly [param: string]: SettingKey<keyof Conventions> } = {
  seq: { key: 'eulerSequence', parse: (v) => parseEulerSequence(v) },
  units: { key: 'units', parse: oneOf(['deg', 'rad'], 'units=') },
  qorder: { key: 'quatOrder', parse: oneOf(['wxyz', 'xyzw'], 'qorder=') },
  mat: { key: 'matrixMeaning', parse: oneOf(['active', 'passive'], 'mat=') },
};
const SETTING_PARAMS: Readonly<Record<keyof Conventions, string>> = {
  eulerSequence: 'seq',
  units: 'units',
  quatOrder: 'qorder',
  matrixMeaning: 'mat',
};

export interface LinkState {
  /** The rotation the link gives, if it gives one that can be read. */
  readonly rotation?: Quat;
  /** The settings the link gives (only those it gives, and only readable ones). */
  readonly conventions: Partial<Conventions>;
  /** The other parameters it carries that are in `otherKeys`, raw ('' for a bare key like &exercise). */
  readonly params: ReadonlyMap<string, string>;
  /** What could not be read, each a sentence for the link notice (plain text). The rest of the link still applies. */
  readonly problems: readonly string[];
  /** Whether it gave a rotation that could not be read (or the whole link could not be read). */
  readonly rotationRefused: boolean;
}

const EMPTY: LinkState = { conventions: {}, params: new Map(), problems: [], rotationRefused: false };

/**
 * Reads a location.hash ("" or "#…"). Never throws: what cannot be read is said in `problems`, and the rest applies.
 * `otherKeys`: parameter names besides the rotation and the settings that some module reads (they are not problems).
 */
export function parseLink(hash: string, otherKeys: ReadonlySet<string> = new Set()): LinkState {
  const body = hash.startsWith('#') ? hash.slice(1) : hash;
  if (body === '') return EMPTY;
  if (body.length > MAX_FRAGMENT_LENGTH) {
    return { ...EMPTY, rotationRefused: true, problems: [`The link is ${body.length} characters long after the #, which is far too long to be a rotation.`] };
  }
  let text: string;
  try {
    text = decodeURIComponent(body);
  } catch (error) {
    if (!(error instanceof URIError)) throw error;
    return { ...EMPTY, rotationRefused: true, problems: ['The link has a broken %-escape after the #, so it cannot be read.'] };
  }
  const problems: string[] = [];
  const conventions: { -readonly [K in keyof Conventions]?: Conventions[K] } = {};
  const params = new Map<string, string>();
  let rotationPart: { key: string; value: string } | undefined;
  for (const part of text.split('&')) {
    if (part === '') continue;
    const separator = part.indexOf('=');
    const key = separator < 0 ? part : part.slice(0, separator);
    const value = separator < 0 ? '' : part.slice(separator + 1);
    if (Object.hasOwn(ROTATION_KEYS, key)) {
      if (rotationPart) problems.push(`The link gives the rotation twice (#${rotationPart.key}= and ${key}=): the first is used.`);
      else rotationPart = { key, value };
    } else if (Object.hasOwn(SETTING_KEYS, key)) {
      const setting = SETTING_KEYS[key]!;
      if (setting.key in conventions) problems.push(`The link gives ${key}= twice: the last one is used.`);
      try {
        (conventions as Record<string, unknown>)[setting.key] = setting.parse(value);
      } catch (error) {
        if (!(error instanceof RangeError)) throw error;
        problems.push(`The link's ${key}= cannot be read: ${error.message}`);
      }
    } else if (otherKeys.has(key)) {
      params.set(key, value);
    } else {
      problems.push(
        `The link has "${shorten(key)}", which is not a setting ARCBALL knows (it knows ${[...Object.keys(ROTATION_KEYS), ...Object.keys(SETTING_KEYS), ...otherKeys].map((k) => `${k}=`).join(', ')}): it was ignored.`,
      );
    }
  }
  let rotation: Quat | undefined;
  let rotationRefused = false;
  if (rotationPart) {
    const { key, value } = rotationPart;
    try {
      rotation = readRotationText(ROTATION_KEYS[key]!, value, { ...DEFAULT_CONVENTIONS, ...conventions }, `#${key}=`).rotation;
    } catch (error) {
      if (!(error instanceof RangeError)) throw error;
      problems.push(error.message);
      rotationRefused = true;
    }
  } else if (problems.length > 0 && Object.keys(conventions).length === 0 && params.size === 0) {
    rotationRefused = true; // nothing in it could be read
  }
  return { ...(rotation ? { rotation } : {}), conventions, params, problems, rotationRefused };
}

/**
 * "#q=1,0,0,0": the rotation as #q= in the link's quaternion order, then the settings that differ from the defaults,
 * then `extra` parameters (already formatted values; '' writes a bare key).
 */
export function formatLink(q: Quat, c: Conventions, extra: readonly (readonly [string, string])[] = []): string {
  const parts = [`q=${writeRotationText('quat', q, c)}`];
  for (const key of Object.keys(SETTING_PARAMS) as (keyof Conventions)[]) {
    if (c[key] !== DEFAULT_CONVENTIONS[key]) parts.push(`${SETTING_PARAMS[key]}=${c[key]}`);
  }
  for (const [key, value] of extra) parts.push(value === '' ? key : `${key}=${value}`);
  return `#${parts.join('&')}`;
}
