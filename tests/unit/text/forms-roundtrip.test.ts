/**
 * Specification: what a form shows reads back as the rotation it shows, through the real formatting and parsing
 * (showText → readText), for every form and every convention (24 sequences × deg/rad × wxyz/xyzw × active/passive),
 * over many random rotations and each hard class. The bound is what 6 shown decimals allow, worked out per form in
 * ./helpers.ts (readBackBound); the distance is the rotation angle between the two, computed by hand
 * (tests/support/conventions.ts).
 */

import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import type { Quat } from '../../../src/math/types';
import type { Conventions } from '../../../src/text/conventions';
import { FORMS, readText, showText, type FormId } from '../../../src/text/forms';
import { rotationAngle, sequenceQuat, type Sequence } from '../../support/conventions';
import { ALL_CONVENTIONS, SPECIAL, WorstLog, anyRotation, nearGimbalLock, normalize, readBackBound } from './helpers';

const log = new WorstLog();
afterAll(() => console.log(`Read-back of the shown 6 decimals, rotation angle (rad):\n  ${log.lines().join('\n  ')}`));

const describeConventions = (c: Conventions) => `${c.eulerSequence} ${c.units} ${c.quatOrder} ${c.matrixMeaning}`;

/** At most 6 decimals, no trailing zeros, no "-0", no exponent (every shown value here is below 1e21). */
const SHOWN = /^-?(0|[1-9]\d*)(\.\d{0,5}[1-9])?$/;

function checkReadBack(id: FormId, q: Quat, c: Conventions): void {
  const form = FORMS.find((f) => f.id === id)!;
  const texts = showText(form, q, c);
  expect(texts).toHaveLength(form.fields(c).length);
  for (const text of texts) expect(text).toMatch(SHOWN);
  expect(texts).not.toContain('-0');
  const { rotation } = readText(form, texts, c);
  const angle = rotationAngle(rotation, q);
  const bound = readBackBound(id, c);
  log.record(id === 'euler' || id === 'axisAngle' ? `${id} (${c.units})` : id, angle, bound);
  expect(angle, `${id} (${describeConventions(c)}) shows ${texts.join(', ')}`).toBeLessThanOrEqual(bound);
}

for (const form of FORMS) {
  describe(`${form.id}: showText → readText gives back the rotation shown, to what 6 decimals allow`, () => {
    it.each(SPECIAL.flatMap(([name, q]) => ALL_CONVENTIONS.filter((_, i) => i % 7 === 0).map((c) => [name, q, c] as const)))(
      '%s, in %s',
      (_, q, c) => checkReadBack(form.id, q, c),
    );

    it.each(ALL_CONVENTIONS.map((c) => [describeConventions(c), c] as const))('random rotations, in %s', (_, c) => {
      // Near gimbal lock of the sequence shown, where the Euler angles are least well determined.
      const rotations = fc.oneof(anyRotation, nearGimbalLock(c.eulerSequence as Sequence));
      fc.assert(
        fc.property(rotations, fc.boolean(), (q, negate) => {
          checkReadBack(form.id, negate ? [-q[0], -q[1], -q[2], -q[3]] : q, c);
        }),
        { numRuns: 60 },
      );
    });
  });
}

describe('the read-back bound is tight enough to catch a wrong convention', () => {
  // The same text read in another convention gives another rotation (unless the two agree for that rotation):
  // so the bound above would catch a form that showed in one convention and read in another.
  it.each<[FormId, Partial<Conventions>, Partial<Conventions>]>([
    ['euler', { eulerSequence: 'xyz' }, { eulerSequence: 'XYZ' }],
    ['euler', { units: 'deg' }, { units: 'rad' }],
    ['quat', { quatOrder: 'wxyz' }, { quatOrder: 'xyzw' }],
    ['matrix', { matrixMeaning: 'active' }, { matrixMeaning: 'passive' }],
    ['axisAngle', { units: 'deg' }, { units: 'rad' }],
  ])('%s shown in %j and read in %j is another rotation', (id, shownIn, readIn) => {
    const form = FORMS.find((f) => f.id === id)!;
    const base = ALL_CONVENTIONS[0]!;
    // Turns of 0.2 … 1.3 rad about three different axes: no coordinate axis, no half turn, no identity.
    const turn = fc.double({ min: 0.2, max: 1.3, noNaN: true });
    const generic = fc.tuple(turn, turn, turn).map((angles) => normalize(sequenceQuat(angles, 'xyz')));
    fc.assert(
      fc.property(generic, (q) => {
        const texts = showText(form, q, { ...base, ...shownIn });
        const readAs = { ...base, ...readIn };
        let angle = Infinity;
        try {
          angle = rotationAngle(readText(form, texts, readAs).rotation, q);
        } catch (error) {
          if (!(error instanceof RangeError)) throw error;
        }
        expect(angle).toBeGreaterThan(readBackBound(id, readAs));
      }),
      { numRuns: 200 },
    );
  });
});
