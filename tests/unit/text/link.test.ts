/**
 * Specification of links (src/text/link.ts): #q=w,x,y,z and the other rotation keys, each read in the link's own
 * settings (&seq=, &units=, &qorder=, &mat=); old links (no settings) mean what they meant; what cannot be read is a
 * problem, and the rest of the link still applies; written links carry the rotation as #q= in the quaternion order
 * plus the settings that differ from the defaults, and read back bit for bit. Expected rotations by hand.
 */

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { Quat } from '../../../src/math/types';
import { createRotationStore } from '../../../src/store';
import { DEFAULT_CONVENTIONS, type Conventions } from '../../../src/text/conventions';
import { formatLink, parseLink } from '../../../src/text/link';
import { rotationAngle, sequenceQuat } from '../../support/conventions';
import { DEG } from '../../support/rotation';
import { ALL_CONVENTIONS, anyConventions, anyRotation } from './helpers';

const S = Math.SQRT1_2;
const QZ90: Quat = [S, 0, 0, S];

/** A unit quaternion as the store keeps it (normalized, w ≥ 0): what the app writes links from. */
const stored = anyRotation.map((q) => {
  const store = createRotationStore();
  store.set(q);
  return store.get();
});

function expectRotation(hash: string, expected: Quat, tolerance = 1e-15): void {
  const link = parseLink(hash);
  expect(link.rotation, `${hash} gives a rotation`).toBeDefined();
  expect(rotationAngle(link.rotation!, expected), hash).toBeLessThanOrEqual(tolerance);
}

describe('old links (no settings) mean what they meant: the seed\'s conventions', () => {
  it.each<[string, Quat]>([
    ['#q=2,0,0,0', [1, 0, 0, 0]],
    ['#q=0,0,0,-3', [0, 0, 0, 1]],
    ['#q=0.7071067811865476,0,0,0.7071067811865476', QZ90], // scalar first
    ['#euler=0,0,90', QZ90], // degrees, R = Rz(ψ)·Ry(θ)·Rx(φ)
    ['#euler=30,20,10', sequenceQuat([30 * DEG, 20 * DEG, 10 * DEG], 'xyz')],
    ['#axisAngle=1,1,1,120', [0.5, 0.5, 0.5, 0.5]], // degrees
    ['#rotvec=0,1.5707963267948966,0', [S, 0, S, 0]], // radians
    ['#matrix=0,-1,0,1,0,0,0,0,1', QZ90], // R itself, row-major
    ['#matrix=-1,0,0,0,-1,0,0,0,1', [0, 0, 0, 1]],
    ['#euler=0%2C0%2C90', QZ90], // %-encoded commas
  ])('%s', (hash, expected) => {
    expectRotation(hash, expected);
    const link = parseLink(hash);
    expect(link.conventions).toEqual({});
    expect(link.problems).toEqual([]);
    expect(link.rotationRefused).toBe(false);
  });

  it.each(['', '#'])('%j is an empty link: no rotation, no settings, no problems', (hash) => {
    expect(parseLink(hash)).toEqual({ conventions: {}, params: new Map(), problems: [], rotationRefused: false });
  });
});

describe('settings: the rotation is read in the link\'s own settings, wherever they stand', () => {
  it('#euler=10,20,30&seq=XYZ&qorder=xyzw&mat=passive&units=rad (issue 8)', () => {
    const link = parseLink('#euler=10,20,30&seq=XYZ&qorder=xyzw&mat=passive&units=rad');
    expect(link.conventions).toEqual({ eulerSequence: 'XYZ', quatOrder: 'xyzw', matrixMeaning: 'passive', units: 'rad' });
    expect(link.problems).toEqual([]);
    // Intrinsic XYZ in radians: R = Rx(10)·Ry(20)·Rz(30).
    expect(rotationAngle(link.rotation!, sequenceQuat([10, 20, 30], 'XYZ'))).toBeLessThanOrEqual(1e-15);
  });

  it.each<[string, Quat]>([
    ['#seq=ZYX&euler=90,0,0', QZ90], // ψ first; the setting before the rotation
    ['#euler=90,0,0&seq=ZYX', QZ90],
    ['#euler=30,40,50&seq=ZXZ', sequenceQuat([30 * DEG, 40 * DEG, 50 * DEG], 'ZXZ')],
    ['#euler=0.5,0,0&units=rad', [Math.cos(0.25), Math.sin(0.25), 0, 0]],
    ['#q=0,0,1,1&qorder=xyzw', QZ90], // x, y, z, w
    ['#q=1,0,0,0&qorder=xyzw', [0, 1, 0, 0]], // x = 1: a half turn about x, not the identity
    ['#matrix=0,1,0,-1,0,0,0,0,1&mat=passive', QZ90], // the DCM Rᵀ
    ['#axisAngle=0,0,1,3.141592653589793&units=rad', [0, 0, 0, 1]],
    ['#rotvec=0,0,1.5707963267948966&units=deg', QZ90], // the rotation vector is always in radians
  ])('%s', (hash, expected) => {
    expectRotation(hash, expected);
    expect(parseLink(hash).problems).toEqual([]);
  });

  it('a link with settings only changes the settings', () => {
    const link = parseLink('#seq=ZYX&units=rad');
    expect(link.rotation).toBeUndefined();
    expect(link.conventions).toEqual({ eulerSequence: 'ZYX', units: 'rad' });
    expect(link.problems).toEqual([]);
    expect(link.rotationRefused).toBe(false);
  });
});

describe('what cannot be read is a problem, and the rest of the link still applies', () => {
  it('an unknown setting: ignored, said, and the rotation applies', () => {
    const link = parseLink('#euler=0,0,90&foo=1');
    expect(rotationAngle(link.rotation!, QZ90)).toBeLessThanOrEqual(1e-15);
    expect(link.problems).toHaveLength(1);
    expect(link.problems[0]).toMatch(/^The link has "foo", which is not a setting ARCBALL knows \(it knows q=, euler=, axisAngle=, rotvec=, matrix=, seq=, units=, qorder=, mat=\): it was ignored\.$/);
    expect(link.rotationRefused).toBe(false);
  });

  it.each<[string, string, RegExp, Partial<Conventions>]>([
    ['#euler=0,0,90&units=grad', 'units', /^The link's units= cannot be read: units= must be "deg" or "rad", not "grad"\.$/, {}],
    ['#euler=0,0,90&qorder=XYZW&mat=passive', 'qorder', /^The link's qorder= cannot be read: qorder= must be "wxyz" or "xyzw", not "XYZW"\.$/, { matrixMeaning: 'passive' }],
    ['#euler=0,0,90&mat=Active&units=deg', 'mat', /^The link's mat= cannot be read: mat= must be "active" or "passive", not "Active"\.$/, { units: 'deg' }],
    ['#euler=0,0,90&seq=xyy&qorder=xyzw', 'seq', /^The link's seq= cannot be read: "xyy" is not an Euler sequence: it turns about y twice in a row/, { quatOrder: 'xyzw' }],
    ['#euler=0,0,90&seq=', 'seq', /^The link's seq= cannot be read: "" is not an Euler sequence: it is empty/, {}],
  ])('%s: a bad %s value is said; the other settings apply; the rotation is read in the defaults', (hash, _, problem, conventions) => {
    const link = parseLink(hash);
    expect(link.problems).toHaveLength(1);
    expect(link.problems[0]).toMatch(problem);
    expect(link.conventions).toEqual(conventions);
    // 'xyz' in degrees, as if the bad value were not there.
    expect(rotationAngle(link.rotation!, QZ90)).toBeLessThanOrEqual(1e-15);
    expect(link.rotationRefused).toBe(false);
  });

  it('an unreadable rotation is refused, and its good settings still apply', () => {
    const link = parseLink('#euler=a,b,c&units=rad');
    expect(link.rotation).toBeUndefined();
    expect(link.rotationRefused).toBe(true);
    expect(link.conventions).toEqual({ units: 'rad' });
    expect(link.problems).toEqual(['#euler=: φ (about x) is "a", which is not a number. Use digits, a point and an optional exponent, like -0.5 or 1e-3.']);
  });

  it('a mirror in a link is refused as a reflection', () => {
    const link = parseLink('#matrix=1,0,0,0,1,0,0,0,-1');
    expect(link.rotationRefused).toBe(true);
    expect(link.problems[0]).toMatch(/^#matrix=: This matrix is a reflection/);
  });

  it('a setting given twice: the last is used, and it is said', () => {
    const link = parseLink('#euler=90,0,0&seq=XYZ&seq=ZYX');
    expect(link.conventions).toEqual({ eulerSequence: 'ZYX' });
    expect(rotationAngle(link.rotation!, QZ90)).toBeLessThanOrEqual(1e-15); // read in ZYX: ψ first
    expect(link.problems).toEqual(['The link gives seq= twice: the last one is used.']);
  });

  it('the rotation given twice: the first is used, and it is said', () => {
    const link = parseLink('#q=1,0,0,0&euler=0,0,90');
    expect(link.rotation).toEqual([1, 0, 0, 0]);
    expect(link.problems).toEqual(['The link gives the rotation twice (#q= and euler=): the first is used.']);
  });

  it('a setting given twice: the last is used, and it is said', () => {
    const link = parseLink('#q=1,0,0,0&seq=XYZ&seq=ZYX');
    expect(link.conventions).toEqual({ eulerSequence: 'ZYX' });
    expect(link.problems).toEqual(['The link gives seq= twice: the last one is used.']);
  });

  it.each<[string, RegExp]>([
    ['#foo=1', /"foo", which is not a setting/],
    ['#1,0,0,0', /"1,0,0,0", which is not a setting/],
    ['#q=1,0,0', /^#q= needs 4 comma-separated numbers, but has 3\.$/],
    ['#q=0,0,0,0', /^#q=: The quaternion is zero/],
    ['#q=%E0%A4%A', /^The link has a broken %-escape after the #, so it cannot be read\.$/],
    [`#${'x'.repeat(4001)}`, /^The link is 4001 characters long after the #, which is far too long to be a rotation\.$/],
  ])('%s: nothing readable, so the rotation is refused', (hash, problem) => {
    const link = parseLink(hash);
    expect(link.rotation).toBeUndefined();
    expect(link.rotationRefused).toBe(true);
    expect(link.problems).toHaveLength(1);
    expect(link.problems[0]).toMatch(problem);
  });

  it('what the link says is quoted short (24 characters and …), as text', () => {
    const link = parseLink(`#${'<script>alert(1)</script>'.repeat(10)}=1`);
    expect(link.problems[0]).toContain('"<script>alert(1)</script…"');
    expect(link.problems[0]!.length).toBeLessThan(300);
  });

  it('a fragment of exactly 4000 characters is still read', () => {
    const hash = `#q=1,0,0,0&${'a'.repeat(4000 - 'q=1,0,0,0&'.length)}`;
    const link = parseLink(hash);
    expect(link.rotation).toEqual([1, 0, 0, 0]);
    expect(link.problems[0]).toMatch(/which is not a setting/);
  });

  it('parameters that some module reads are passed on raw, and are not problems', () => {
    const link = parseLink('#q=1,0,0,0&show=matrix&exercise', new Set(['show', 'exercise']));
    expect(link.params).toEqual(new Map([['show', 'matrix'], ['exercise', '']]));
    expect(link.problems).toEqual([]);
    // Unknown to a reader that does not know them.
    expect(parseLink('#q=1,0,0,0&show=matrix').problems).toHaveLength(1);
  });
});

describe('formatLink: #q= in the quaternion order, then the settings that differ from the defaults', () => {
  const Q: Quat = [0.7071067811865476, 0, 0, 0.7071067811865476];

  it.each<[Quat, Partial<Conventions>, string]>([
    [[1, 0, 0, 0], {}, '#q=1,0,0,0'],
    [Q, {}, '#q=0.7071067811865476,0,0,0.7071067811865476'],
    [Q, { quatOrder: 'xyzw' }, '#q=0,0,0.7071067811865476,0.7071067811865476&qorder=xyzw'],
    [[1, 0, 0, 0], { eulerSequence: 'XYZ', units: 'rad', quatOrder: 'xyzw', matrixMeaning: 'passive' }, '#q=0,0,0,1&seq=XYZ&units=rad&qorder=xyzw&mat=passive'],
    [[1, 0, 0, 0], { eulerSequence: 'ZXZ' }, '#q=1,0,0,0&seq=ZXZ'],
    [[1, -0, 0, -0], {}, '#q=1,0,0,0'],
  ])('%j in %j is %s', (q, changes, hash) => {
    expect(formatLink(q, { ...DEFAULT_CONVENTIONS, ...changes })).toBe(hash);
  });

  it('appends other parameters, a bare key for an empty value', () => {
    expect(formatLink([1, 0, 0, 0], DEFAULT_CONVENTIONS, [['show', 'matrix'], ['exercise', '']])).toBe('#q=1,0,0,0&show=matrix&exercise');
  });

  it.each(ALL_CONVENTIONS.map((conventions) => [Object.values(conventions).join(' '), conventions] as const))(
    'property: a written link reads back bit for bit, with its settings (%s)',
    (_, conventions) => {
      fc.assert(
        fc.property(stored, (q) => {
          const hash = formatLink(q, conventions);
          const link = parseLink(hash);
          expect(link.problems).toEqual([]);
          expect(link.rotation!.map(String)).toEqual(q.map(String));
          link.rotation!.forEach((v, i) => expect(Object.is(v, q[i])).toBe(true));
          expect({ ...DEFAULT_CONVENTIONS, ...link.conventions }).toEqual(conventions);
          // Only what differs from the defaults is written.
          for (const [key, value] of Object.entries(link.conventions)) {
            expect(value).not.toBe(DEFAULT_CONVENTIONS[key as keyof Conventions]);
          }
        }),
        { numRuns: 40 },
      );
    },
  );

  it('property: with other parameters too', () => {
    fc.assert(
      fc.property(stored, anyConventions, fc.stringMatching(/^[a-z0-9,.-]{0,12}$/), (q, conventions, value) => {
        const link = parseLink(formatLink(q, conventions, [['show', value]]), new Set(['show']));
        expect(link.rotation!.map(String)).toEqual(q.map(String));
        expect(link.params.get('show')).toBe(value);
        expect(link.problems).toEqual([]);
      }),
      { numRuns: 500 },
    );
  });
});
