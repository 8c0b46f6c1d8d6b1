/**
 * Rotations as a list of numbers in text, in a form's shown order and conventions: shared by the URL fragment, the
 * element's attributes, paste, copy and copy-as-code. Reading goes through the forms' own reading (readText), so the
 * same input means the same rotation everywhere, and the same refusals have the same words.
 */

import type { Quat } from '../math';
import type { Conventions } from './conventions';
import { formById, readText, type FormId, type ReadResult } from './forms';
import { formatExact } from './numbers';

/** The keys a link or an attribute uses for each form: #q=…, #euler=…, #axisAngle=…, #rotvec=…, #matrix=… */
export const ROTATION_KEYS: Readonly<Record<string, FormId>> = {
  q: 'quat',
  euler: 'euler',
  axisAngle: 'axisAngle',
  rotvec: 'rotvec',
  matrix: 'matrix',
};

/**
 * "a,b,c" (exactly as many comma-separated numbers as the form has fields, in its shown order under `c`) → the
 * rotation. Throws RangeError that starts with `what` (e.g. "#euler=" or "The euler attribute").
 */
export function readRotationText(id: FormId, text: string, c: Conventions, what: string): ReadResult {
  const form = formById(id);
  const parts = text.split(',');
  const count = form.fields(c).length;
  if (parts.length !== count) {
    throw new RangeError(`${what} needs ${count} comma-separated numbers, but has ${parts.length}.`);
  }
  try {
    return readText(form, parts, c);
  } catch (error) {
    if (error instanceof RangeError) throw new RangeError(`${what}: ${error.message}`);
    throw error;
  }
}

/** The rotation's values in the form's shown order under `c`, exact (shortest round-trip decimals). */
export function exactValues(id: FormId, q: Quat, c: Conventions): string[] {
  return formById(id).show(q, c).map(formatExact);
}

/** "a,b,c": exactValues joined with `separator`. */
export function writeRotationText(id: FormId, q: Quat, c: Conventions, separator = ','): string {
  return exactValues(id, q, c).join(separator);
}
