/**
 * Specification of rotations as comma-separated text (src/text/rotationText.ts), shared by links, the element's
 * attributes, paste and copy: read through the forms' own reading, in the given conventions, with errors that start
 * with what was being read; written as shortest round-trip decimals that read back as the same rotation.
 */

import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import type { Quat } from '../../../src/math/types';
import { createRotationStore } from '../../../src/store';
import { DEFAULT_CONVENTIONS, type Conventions } from '../../../src/text/conventions';
import { FORM_IDS, formById, type FormId } from '../../../src/text/forms';
import { ROTATION_KEYS, exactValues, readRotationText, writeRotationText } from '../../../src/text/rotationText';
import { angle2dcm, formatShort, rotationAngle, sequenceQuat } from '../../support/conventions';
import { DEG } from '../../support/rotation';
import { WorstLog, anyConventions, anyRotation, thrown } from './helpers';

const S = Math.SQRT1_2;
const D = DEFAULT_CONVENTIONS;
const c = (changes: Partial<Conventions>): Conventions => ({ ...D, ...changes });

const log = new WorstLog();
afterAll(() => console.log(`Exact text read back, rotation angle (rad):\n  ${log.lines().join('\n  ')}`));

/** A unit quaternion as the store keeps it (normalized, w ≥ 0): what links and attributes are written from. */
const stored = anyRotation.map((q) => {
  const store = createRotationStore();
  store.set(q);
  return store.get();
});

describe('ROTATION_KEYS', () => {
  it('are the link and attribute keys of the five forms', () => {
    expect(ROTATION_KEYS).toEqual({ q: 'quat', euler: 'euler', axisAngle: 'axisAngle', rotvec: 'rotvec', matrix: 'matrix' });
  });
});

describe('readRotationText', () => {
  it.each<[FormId, string, Partial<Conventions>, Quat]>([
    ['euler', '0,0,90', {}, [S, 0, 0, S]],
    ['euler', '30,20,10', {}, sequenceQuat([30 * DEG, 20 * DEG, 10 * DEG], 'xyz')],
    ['euler', '30,20,10', { eulerSequence: 'ZXZ' }, sequenceQuat([30 * DEG, 20 * DEG, 10 * DEG], 'ZXZ')],
    ['euler', '0.5,0,0', { units: 'rad' }, [Math.cos(0.25), Math.sin(0.25), 0, 0]],
    ['quat', '0,0,0.7071067811865476,0.7071067811865476', { quatOrder: 'xyzw' }, [S, 0, 0, S]],
    ['quat', ' 1 , 0 , 0 , 1 ', {}, [S, 0, 0, S]],
    ['axisAngle', '1,1,1,120', {}, [0.5, 0.5, 0.5, 0.5]],
    ['rotvec', '0,0,1.5707963267948966', { units: 'deg' }, [S, 0, 0, S]],
    ['matrix', '0,1,0,-1,0,0,0,0,1', { matrixMeaning: 'passive' }, [S, 0, 0, S]],
  ])('%s %j in %j', (id, text, changes, expected) => {
    const { rotation } = readRotationText(id, text, c(changes), '#x=');
    expect(rotationAngle(rotation, expected)).toBeLessThanOrEqual(1e-15);
  });

  it('passes on the form\'s note: a MATLAB-printed DCM is accepted as rounded input', () => {
    const text = angle2dcm(0.7854, 0.1, 0).map(formatShort).join(',');
    const result = readRotationText('matrix', text, c({ matrixMeaning: 'passive' }), 'The matrix attribute');
    expect(result.note).toMatch(/^Rounded input: made orthonormal, largest change /);
  });

  it.each<[FormId, string, Partial<Conventions>, string]>([
    ['euler', '1,2,3,4', {}, 'The euler attribute needs 3 comma-separated numbers, but has 4.'],
    ['euler', '', {}, 'The euler attribute needs 3 comma-separated numbers, but has 1.'],
    ['quat', '1;0;0;0', {}, 'The euler attribute needs 4 comma-separated numbers, but has 1.'],
    ['euler', 'a,0,0', {}, 'The euler attribute: φ (about x) is "a", which is not a number. Use digits, a point and an optional exponent, like -0.5 or 1e-3.'],
    ['euler', '0,,0', { eulerSequence: 'ZYX' }, 'The euler attribute: θ (about y′) is empty: enter a number.'],
    ['quat', '0,0,0,0', {}, 'The euler attribute: The quaternion is zero (all four components are 0): it has no direction, so it describes no rotation. Make at least one component non-zero.'],
  ])('%s %j in %j is refused: %j', (id, text, changes, message) => {
    const error = thrown(() => readRotationText(id, text, c(changes), 'The euler attribute'));
    expect(error).toBeInstanceOf(RangeError);
    expect(error.message).toBe(message);
  });

  it('a mirror matrix is refused as a reflection', () => {
    const error = thrown(() => readRotationText('matrix', '1,0,0,0,1,0,0,0,-1', D, '#matrix='));
    expect(error.message).toMatch(/^#matrix=: This matrix is a reflection/);
  });
});

describe('exactValues and writeRotationText', () => {
  it.each<[FormId, Partial<Conventions>, Quat, string]>([
    ['quat', {}, [1, 0, 0, 0], '1,0,0,0'],
    ['quat', { quatOrder: 'xyzw' }, [0.7071067811865476, 0, 0, 0.7071067811865476], '0,0,0.7071067811865476,0.7071067811865476'],
    ['quat', {}, [0.5, -0, 0.5, -0.5], '0.5,0,0.5,-0.5'],
    ['matrix', {}, [1, 0, 0, 0], '1,0,0,0,1,0,0,0,1'],
    ['euler', {}, [1, 0, 0, 0], '0,0,0'],
    ['rotvec', {}, [0, 0, 0, 1], '0,0,3.141592653589793'],
  ])('%s in %j of %j is %j', (id, changes, q, text) => {
    expect(writeRotationText(id, q, c(changes))).toBe(text);
  });

  it('takes a separator (for copying: "a, b, c")', () => {
    expect(writeRotationText('quat', [1, 0, 0, 0], D, ', ')).toBe('1, 0, 0, 0');
  });

  it('property: each value is the shortest decimal that reads back as exactly the value shown, never "-0"', () => {
    fc.assert(
      fc.property(stored, anyConventions, fc.constantFrom(...FORM_IDS), (q, conventions, id) => {
        const texts = exactValues(id, q, conventions);
        const values = formById(id).show(q, conventions);
        expect(texts).toHaveLength(values.length);
        texts.forEach((text, i) => {
          expect(text).not.toBe('-0');
          expect(Number(text)).toBe(values[i]! + 0);
          expect(String(Number(text))).toBe(text);
        });
      }),
      { numRuns: 2000 },
    );
  });

  it('property: a quaternion written and read back is the same, bit for bit, in either order', () => {
    fc.assert(
      fc.property(stored, anyConventions, (q, conventions) => {
        const { rotation } = readRotationText('quat', writeRotationText('quat', q, conventions), conventions, '#q=');
        expect(rotation.map(String)).toEqual(q.map(String));
        rotation.forEach((v, i) => expect(Object.is(v, q[i])).toBe(true));
      }),
      { numRuns: 2000 },
    );
  });

  it.each(FORM_IDS)('property: %s written exactly and read back is the same rotation, to float64 rounding', (id) => {
    fc.assert(
      fc.property(stored, anyConventions, (q, conventions) => {
        const { rotation } = readRotationText(id, writeRotationText(id, q, conventions), conventions, 'the text');
        const angle = rotationAngle(rotation, q);
        log.record(id, angle, 1e-14);
        expect(angle).toBeLessThanOrEqual(1e-14);
      }),
      { numRuns: 2000 },
    );
  });
});
