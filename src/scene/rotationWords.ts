/**
 * The rotation in words, for the cube's accessible description: "turned 45° about the axis (0, 0, 1)", with the angle
 * in [0°, 180°] to 0.1° and the unit axis to 2 decimals (what can be followed by ear; the forms have the digits), and
 * "−" (minus sign, read as "minus") for negatives.
 */

import { quatToAxisAngle, type Quat } from '../math';
import { formatDisplay } from '../text/numbers';

export function rotationInWords(q: Quat): string {
  const { axis, angle } = quatToAxisAngle(q);
  const degrees = formatDisplay((angle * 180) / Math.PI, 1);
  if (degrees === '0') return 'not turned (the identity)';
  const components = axis.map((c) => formatDisplay(c, 2).replace('-', '\u2212'));
  return `turned ${degrees}° about the axis (${components.join(', ')})`;
}
