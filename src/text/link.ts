/**
 * The rotation in a URL fragment: written as #q=w,x,y,z (shortest round-trip numbers, so a copied link restores the
 * rotation bit for bit); read from any of #q=, #euler= (degrees), #axisAngle= (angle in degrees), #rotvec= (radians),
 * #matrix= (row-major), with the conventions of the forms.
 */

import type { Quat } from '../math';
import { formatNumberList, parseNumberList } from './numbers';
import { REPRESENTATIONS, type Representation } from './forms';

const KEYS: Readonly<Record<string, Representation['id']>> = {
  q: 'quat',
  euler: 'euler',
  axisAngle: 'axisAngle',
  rotvec: 'rotvec',
  matrix: 'matrix',
};

/** Longest fragment we read; anything longer is refused before it is parsed. */
const MAX_FRAGMENT_LENGTH = 2000;

export type FragmentResult =
  | { readonly kind: 'none' }
  | { readonly kind: 'rotation'; readonly rotation: Quat }
  | { readonly kind: 'error'; readonly message: string };

/** "#q=1,0,0,0" */
export function formatFragment(q: Quat): string {
  return `#q=${formatNumberList(q)}`;
}

/**
 * Reads a location.hash ("" or "#…"). Never throws: a malformed or hostile fragment gives kind 'error' with a
 * message for the user (plain text: show it with textContent).
 */
export function parseFragment(hash: string): FragmentResult {
  const body = hash.startsWith('#') ? hash.slice(1) : hash;
  if (body === '') return { kind: 'none' };
  if (body.length > MAX_FRAGMENT_LENGTH) {
    return { kind: 'error', message: `The link's rotation is ${body.length} characters long, which is far too long to be a rotation.` };
  }
  let text: string;
  try {
    text = decodeURIComponent(body);
  } catch (error) {
    if (!(error instanceof URIError)) throw error;
    return { kind: 'error', message: "The link's rotation has a broken %-escape, so it cannot be read." };
  }
  const separator = text.indexOf('=');
  const key = separator < 0 ? text : text.slice(0, separator);
  const id = Object.hasOwn(KEYS, key) ? KEYS[key] : undefined;
  if (!id || separator < 0) {
    return {
      kind: 'error',
      message: `The link's rotation must start with one of ${Object.keys(KEYS).map((k) => `#${k}=`).join(', ')}.`,
    };
  }
  try {
    return { kind: 'rotation', rotation: parseRotation(id, text.slice(separator + 1), `#${key}=`) };
  } catch (error) {
    if (!(error instanceof RangeError)) throw error;
    return { kind: 'error', message: error.message };
  }
}

/**
 * "1,0,0,0" in the representation's field order and conventions (angles in degrees) → the rotation.
 * Throws RangeError naming `what` (e.g. "#q=" or "The quaternion attribute").
 */
export function parseRotation(id: Representation['id'], text: string, what: string): Quat {
  const representation = REPRESENTATIONS.find((r) => r.id === id)!;
  return representation.read(parseNumberList(text, representation.fields.length, what), 'deg');
}
