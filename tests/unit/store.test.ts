/**
 * Specification of the rotation store (src/store.ts): one unit quaternion in canonical form (w ≥ 0), with
 * get / set / listen / subscribe. Listener bookkeeping is checked with vi.fn(); the normalization invariant with
 * fast-check, against a reference that scales by the largest component first, so it is exact for every finite input.
 */

import fc from 'fast-check';
import { describe, expect, it, vi } from 'vitest';
import type { Quat } from '../../src/math/types';
import { createRotationStore, type RotationListener } from '../../src/store';
import { rotationDistance } from '../support/rotation';

const H = Math.SQRT1_2;


/**
 * q/‖q‖ for any non-zero finite q, computed so that nothing over- or underflows: divide by the largest |component|
 * first (correctly rounded, so each ratio keeps full precision and the largest is exactly ±1), then normalize
 * a vector whose norm is in [1, 2].
 */
function referenceUnit(q: Quat): Quat {
  const scale = Math.max(...q.map(Math.abs));
  const p = q.map((v) => v / scale);
  const n = Math.sqrt(p.reduce((s, v) => s + v * v, 0));
  return [p[0]! / n, p[1]! / n, p[2]! / n, p[3]! / n];
}

const euclid = (q: Quat): number => Math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);

/** w ≥ 0; when w = 0, the first non-zero of x, y, z is positive; no −0 anywhere. */
function isCanonical(q: Quat): boolean {
  if (q.some((v) => Object.is(v, -0))) return false;
  const firstNonZero = q.find((v) => v !== 0);
  return firstNonZero !== undefined && firstNonZero > 0;
}

const anyFinite = fc.double({ noNaN: true, noDefaultInfinity: true });
const nonZeroFiniteQuat = fc
  .tuple(anyFinite, anyFinite, anyFinite, anyFinite)
  .filter((q) => q.some((v) => v !== 0)) as fc.Arbitrary<Quat>;
/** Components in [−1e6, 1e6] with norm ≥ 1e-6: the magnitudes the app itself produces, and then some. */
const moderate = fc.double({ min: -1e6, max: 1e6, noNaN: true });
const moderateQuat = fc
  .tuple(moderate, moderate, moderate, moderate)
  .filter((q) => euclid(q) >= 1e-6) as fc.Arbitrary<Quat>;

describe('createRotationStore', () => {
  it('starts at the identity [1, 0, 0, 0] when no initial rotation is given', () => {
    expect(createRotationStore().get()).toEqual([1, 0, 0, 0]);
  });

  it.each<[string, Quat, Quat]>([
    ['the identity', [1, 0, 0, 0], [1, 0, 0, 0]],
    ['a scaled identity', [2, 0, 0, 0], [1, 0, 0, 0]],
    ['minus the identity', [-1, 0, 0, 0], [1, 0, 0, 0]],
    ['a negative half turn about x', [0, -3, 0, 0], [0, 1, 0, 0]],
    ['an all-negative quaternion', [-1, -1, -1, -1], [0.5, 0.5, 0.5, 0.5]],
    ['a 3-4-5 quaternion with w < 0', [-3, 0, 0, 4], [0.6, 0, 0, -0.8]],
    ['a half turn whose first non-zero is negative', [0, 0, -3, 4], [0, 0, 0.6, -0.8]],
  ])('starts at the given initial rotation, normalized and canonical: %s', (_, initial, expected) => {
    expect(createRotationStore(initial).get()).toEqual(expected);
  });

  it.each<[string, Quat]>([
    ['zero', [0, 0, 0, 0]],
    ['NaN', [1, NaN, 0, 0]],
    ['Infinity', [Infinity, 0, 0, 0]],
  ])('throws RangeError for a bad initial rotation (%s)', (_, initial) => {
    expect(() => createRotationStore(initial)).toThrow(RangeError);
  });

  it('does not alias the array it was given', () => {
    const initial: [number, number, number, number] = [0, 1, 0, 0];
    const store = createRotationStore(initial);
    initial[0] = 5;
    expect(store.get()).toEqual([0, 1, 0, 0]);
  });
});

describe('set', () => {
  it.each<[Quat, Quat]>([
    [[2, 0, 0, 0], [1, 0, 0, 0]],
    [[0, -1, 0, 0], [0, 1, 0, 0]],
    [[0, 0, 0, -2], [0, 0, 0, 1]],
    [[0, 0, -7, 0], [0, 0, 1, 0]],
    [[-1, -1, -1, -1], [0.5, 0.5, 0.5, 0.5]],
    [[3, 0, 4, 0], [0.6, 0, 0.8, 0]],
    [[-3, 0, -4, 0], [0.6, 0, 0.8, 0]],
    [[0, 0, -3, 4], [0, 0, 0.6, -0.8]],
    [[0, 3, -4, 0], [0, 0.6, -0.8, 0]],
    [[-0, -0, -0, -1], [0, 0, 0, 1]],
  ])('set(%j) stores %j (normalized, w ≥ 0, first non-zero positive, no −0)', (q, expected) => {
    const store = createRotationStore();
    store.set(q);
    expect(store.get()).toEqual(expected);
    expect(isCanonical(store.get())).toBe(true);
  });

  it('set([-1, 0, 0, 0]) on the identity keeps the identity and does not notify', () => {
    const store = createRotationStore();
    const listener = vi.fn<RotationListener>();
    store.listen(listener);
    store.set([-1, 0, 0, 0]);
    expect(store.get()).toEqual([1, 0, 0, 0]);
    expect(listener).not.toHaveBeenCalled();
  });

  it('keeps its own copy of the quaternion it was given', () => {
    const store = createRotationStore();
    const q: [number, number, number, number] = [0, 0, 1, 0];
    store.set(q);
    q[3] = 9;
    expect(store.get()).toEqual([0, 0, 1, 0]);
  });

  describe('bad input throws RangeError and changes nothing', () => {
    it.each<[string, Quat]>([
      ['the zero quaternion', [0, 0, 0, 0]],
      ['minus zero everywhere', [-0, -0, -0, -0]],
      ['NaN in w', [NaN, 0, 0, 0]],
      ['NaN in z', [1, 0, 0, NaN]],
      ['Infinity in x', [1, Infinity, 0, 0]],
      ['-Infinity in y', [0, 0, -Infinity, 1]],
      ['all Infinity', [Infinity, Infinity, Infinity, Infinity]],
    ])('%s', (_, bad) => {
      const store = createRotationStore([0, 1, 0, 0]);
      const listener = vi.fn<RotationListener>();
      store.listen(listener);
      expect(() => store.set(bad)).toThrow(RangeError);
      expect(store.get()).toEqual([0, 1, 0, 0]);
      expect(listener).not.toHaveBeenCalled();
    });
  });

  describe('extreme magnitudes still give a unit quaternion', () => {
    // Non-zero finite quaternions whose norm over- or underflows float64: the norm itself is not representable
    // (or has only a few significant bits), but q/‖q‖ is.
    it.each<[string, Quat, Quat]>([
      ['four components of 1e308 (‖q‖ = 2e308 overflows)', [1e308, 1e308, 1e308, 1e308], [0.5, 0.5, 0.5, 0.5]],
      ['two components of MAX_VALUE', [Number.MAX_VALUE, Number.MAX_VALUE, 0, 0], [H, H, 0, 0]],
      ['the largest component alone', [0, 0, -Number.MAX_VALUE, 0], [0, 0, 1, 0]],
      ['the smallest subnormal alone', [Number.MIN_VALUE, 0, 0, 0], [1, 0, 0, 0]],
      ['two smallest subnormals (‖q‖ rounds to MIN_VALUE)', [Number.MIN_VALUE, Number.MIN_VALUE, 0, 0], [H, H, 0, 0]],
      ['two subnormals of different size', [1e-320, 3e-321, 0, 0], referenceUnit([1e-320, 3e-321, 0, 0])],
    ])('%s', (_, q, expected) => {
      const store = createRotationStore();
      store.set(q);
      const got = store.get();
      expect(Math.abs(euclid(got) - 1)).toBeLessThanOrEqual(1e-15);
      expect(rotationDistance(got, expected)).toBeLessThanOrEqual(1e-15);
    });
  });
});

describe('listen', () => {
  it('is not called at subscription', () => {
    const store = createRotationStore();
    const listener = vi.fn<RotationListener>();
    store.listen(listener);
    expect(listener).not.toHaveBeenCalled();
  });

  it('is called once per change, with the new (normalized, canonical) value', () => {
    const store = createRotationStore();
    const listener = vi.fn<RotationListener>();
    store.listen(listener);
    store.set([0, 0, 0, -2]);
    store.set([0, 3, 4, 0]);
    expect(listener.mock.calls).toEqual([[[0, 0, 0, 1]], [[0, 0.6, 0.8, 0]]]);
  });

  it('sees get() already updated when it is called', () => {
    const store = createRotationStore();
    const seen: Quat[] = [];
    store.listen(() => seen.push(store.get()));
    store.set([0, 1, 0, 0]);
    expect(seen).toEqual([[0, 1, 0, 0]]);
  });

  it.each<[string, Quat]>([
    ['the same value', [0.6, 0.8, 0, 0]],
    ['−q', [-0.6, -0.8, 0, 0]],
    ['4·q (a positive multiple, exact in float64)', [2.4, 3.2, 0, 0]],
    ['−0.5·q', [-0.3, -0.4, 0, 0]],
  ])('is not called when nothing changed: %s', (_, again) => {
    const store = createRotationStore([0.6, 0.8, 0, 0]);
    const listener = vi.fn<RotationListener>();
    store.listen(listener);
    store.set(again);
    expect(listener).not.toHaveBeenCalled();
  });

  it('stops being called after unsubscribe; unsubscribing twice is harmless', () => {
    const store = createRotationStore();
    const listener = vi.fn<RotationListener>();
    const other = vi.fn<RotationListener>();
    const unsubscribe = store.listen(listener);
    store.listen(other);
    store.set([0, 1, 0, 0]);
    unsubscribe();
    store.set([0, 0, 1, 0]);
    expect(() => unsubscribe()).not.toThrow();
    store.set([0, 0, 0, 1]);
    expect(listener).toHaveBeenCalledTimes(1);
    expect(other).toHaveBeenCalledTimes(3);
  });

  it('calls the same function listened twice twice per change, and needs two unsubscribes', () => {
    const store = createRotationStore();
    const listener = vi.fn<RotationListener>();
    const first = store.listen(listener);
    const second = store.listen(listener);
    store.set([0, 1, 0, 0]);
    expect(listener).toHaveBeenCalledTimes(2);
    first();
    first(); // a second call of the same unsubscribe must not remove the other registration
    store.set([0, 0, 1, 0]);
    expect(listener).toHaveBeenCalledTimes(3);
    second();
    store.set([0, 0, 0, 1]);
    expect(listener).toHaveBeenCalledTimes(3);
  });

  it('a listener that unsubscribes itself during notification does not stop the others in that round', () => {
    const store = createRotationStore();
    const order: string[] = [];
    const unsubscribeA = store.listen(() => {
      order.push('a');
      unsubscribeA();
    });
    store.listen(() => order.push('b'));
    store.listen(() => order.push('c'));
    store.set([0, 1, 0, 0]);
    expect(order).toEqual(['a', 'b', 'c']);
    store.set([0, 0, 1, 0]);
    expect(order).toEqual(['a', 'b', 'c', 'b', 'c']);
  });

  it('calls listeners in the order they were added', () => {
    const store = createRotationStore();
    const order: number[] = [];
    for (let i = 0; i < 5; i++) store.listen(() => order.push(i));
    store.set([0, 1, 0, 0]);
    expect(order).toEqual([0, 1, 2, 3, 4]);
  });
});

describe('subscribe', () => {
  it('is called at once with the current value, and again on each change', () => {
    const store = createRotationStore([0, 0, -5, 0]);
    const listener = vi.fn<RotationListener>();
    store.subscribe(listener);
    expect(listener.mock.calls).toEqual([[[0, 0, 1, 0]]]);
    store.set([2, 0, 0, 0]);
    expect(listener.mock.calls).toEqual([[[0, 0, 1, 0]], [[1, 0, 0, 0]]]);
  });

  it('is not called again when nothing changed (same value or −q)', () => {
    const store = createRotationStore();
    const listener = vi.fn<RotationListener>();
    store.subscribe(listener);
    store.set([1, 0, 0, 0]);
    store.set([-1, 0, 0, 0]);
    expect(listener).toHaveBeenCalledTimes(1);
  });

  it('stops after unsubscribe; unsubscribing twice is harmless', () => {
    const store = createRotationStore();
    const listener = vi.fn<RotationListener>();
    const unsubscribe = store.subscribe(listener);
    unsubscribe();
    expect(() => unsubscribe()).not.toThrow();
    store.set([0, 1, 0, 0]);
    expect(listener).toHaveBeenCalledTimes(1);
  });

  it('calls the same function subscribed twice twice per change, and needs two unsubscribes', () => {
    const store = createRotationStore();
    const listener = vi.fn<RotationListener>();
    const first = store.subscribe(listener);
    const second = store.subscribe(listener);
    expect(listener).toHaveBeenCalledTimes(2);
    store.set([0, 1, 0, 0]);
    expect(listener).toHaveBeenCalledTimes(4);
    first();
    store.set([0, 0, 1, 0]);
    expect(listener).toHaveBeenCalledTimes(5);
    second();
    store.set([0, 0, 0, 1]);
    expect(listener).toHaveBeenCalledTimes(5);
  });
});

describe('independence', () => {
  it('two stores do not share state or listeners (no global singleton)', () => {
    const a = createRotationStore();
    const b = createRotationStore();
    const onA = vi.fn<RotationListener>();
    const onB = vi.fn<RotationListener>();
    a.listen(onA);
    b.listen(onB);
    a.set([0, 1, 0, 0]);
    expect(a.get()).toEqual([0, 1, 0, 0]);
    expect(b.get()).toEqual([1, 0, 0, 0]);
    expect(onA).toHaveBeenCalledTimes(1);
    expect(onB).not.toHaveBeenCalled();
    b.set([0, 0, 1, 0]);
    expect(a.get()).toEqual([0, 1, 0, 0]);
    expect(onA).toHaveBeenCalledTimes(1);
  });
});

describe('properties', () => {
  const checkInvariant = (q: Quat): void => {
    const store = createRotationStore();
    store.set(q);
    const got = store.get();
    expect(Math.abs(euclid(got) - 1)).toBeLessThanOrEqual(1e-15);
    expect(got[0]).toBeGreaterThanOrEqual(0);
    expect(isCanonical(got)).toBe(true);
    expect(rotationDistance(got, referenceUnit(q))).toBeLessThanOrEqual(1e-15);
  };

  it('for moderate q, after set(q) get() is unit, canonical and the same rotation as q', () => {
    fc.assert(fc.property(moderateQuat, checkInvariant), { numRuns: 2000 });
  });

  it('for any non-zero finite q, after set(q) get() is unit, canonical and the same rotation as q', () => {
    fc.assert(fc.property(nonZeroFiniteQuat, checkInvariant), { numRuns: 2000 });
  });

  it('set(c·q) for c = ±2^k (exact) after set(q) does not notify', () => {
    fc.assert(
      fc.property(moderateQuat, fc.integer({ min: -20, max: 20 }), fc.boolean(), (q, k, negate) => {
        const store = createRotationStore();
        store.set(q);
        const listener = vi.fn<RotationListener>();
        store.listen(listener);
        const c = (negate ? -1 : 1) * 2 ** k;
        const scaled: Quat = [c * q[0], c * q[1], c * q[2], c * q[3]];
        // Scaling by a power of 2 is exact unless a component is (or becomes) subnormal.
        fc.pre(scaled.every((v, i) => v / c === q[i]));
        store.set(scaled);
        expect(listener).not.toHaveBeenCalled();
      }),
    );
  });

  it('notifies exactly when get() changes, with the new value (model-based)', () => {
    const pool: Quat[] = [[1, 0, 0, 0], [-1, 0, 0, 0], [0, 1, 0, 0], [0, -2, 0, 0], [H, 0, 0, H], [-1, 0, 0, -1]];
    fc.assert(
      fc.property(fc.array(fc.constantFrom(...pool), { maxLength: 20 }), (sequence) => {
        const store = createRotationStore();
        const received: Quat[] = [];
        store.listen((q) => received.push(q));
        const expected: Quat[] = [];
        for (const q of sequence) {
          const before = store.get();
          store.set(q);
          const after = store.get();
          if (!before.every((v, i) => v === after[i])) expected.push(after);
        }
        expect(received).toEqual(expected);
      }),
    );
  });
});
