/**
 * The `test` every browser test uses: it fails the test on any page error or console error, and gives helpers
 * to read the app's rotation exactly.
 */

import { test as base, expect as baseExpect, type Locator, type Page } from '@playwright/test';
import { rotationDistance } from '../../support/rotation';

export interface ConsoleProblems {
  /** Page errors and console errors seen so far (each a line of text). */
  readonly errors: string[];
  /** Console warnings, for tests that must also rule some of them out. */
  readonly warnings: string[];
}

export const test = base.extend<{ consoleProblems: ConsoleProblems }>({
  consoleProblems: [
    async ({ page }, use) => {
      const problems: ConsoleProblems = { errors: [], warnings: [] };
      page.on('pageerror', (error) => problems.errors.push(`page error: ${error.message}`));
      page.on('console', (message) => {
        if (message.type() === 'error') problems.errors.push(`console error: ${message.text()}`);
        if (message.type() === 'warning') problems.warnings.push(message.text());
      });
      await use(problems);
      baseExpect(problems.errors, 'the page logged errors').toEqual([]);
    },
    { auto: true },
  ],
});

/**
 * Playwright's expect, plus `toBeSameRotation(expected, tolerance = 1e-9)`: the received quaternion (4 numbers)
 * equals `expected` or `−expected` (the same rotation) to within `tolerance` in every component. Works with
 * expect.poll, e.g. `await expect.poll(() => readQuaternion(view)).toBeSameRotation([1, 0, 0, 0])`.
 */
export const expect = baseExpect.extend({
  toBeSameRotation(received: readonly number[], expected: readonly number[], tolerance = 1e-9) {
    const distance = rotationDistance(received, expected);
    const pass = distance <= tolerance;
    const show = (q: readonly number[]) => `(${q.join(', ')})`;
    return {
      name: 'toBeSameRotation',
      pass,
      expected,
      actual: received,
      message: () =>
        `expected quaternion ${show(received)} ${pass ? 'not ' : ''}to be ±${show(expected)} ` +
        `within ${tolerance} per component; the largest difference is ${distance}`,
    };
  },
});

/** The element that carries data-quaternion (the one holding the cube's canvas). */
export function cubeView(page: Page): Locator {
  return page.locator('[data-quaternion]').first();
}

/** The rotation the app holds, exactly, from data-quaternion. */
export async function readQuaternion(view: Locator): Promise<[number, number, number, number]> {
  const text = await view.getAttribute('data-quaternion');
  if (text === null) throw new Error('The cube view has no data-quaternion attribute.');
  const values = text.split(',').map(Number);
  if (values.length !== 4 || values.some((v) => !Number.isFinite(v))) {
    throw new Error(`data-quaternion is "${text}", not 4 numbers.`);
  }
  return values as [number, number, number, number];
}
