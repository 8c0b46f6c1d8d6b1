/**
 * Copy as code: the engineer picks a library, presses Copy, and pastes a snippet that is what the page shows, carries
 * the exact rotation, and runs: the copied three.js and gl-matrix snippets are executed here in Node and must
 * reproduce data-quaternion to 1e-15 per component (up to sign).
 */

import { spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import type { Page } from '@playwright/test';
import { openApp } from './support/app';
import { allowClipboard, input, panelForm, radio, readClipboard, select } from './support/conventions';
import { cubeView, expect, readQuaternion, test } from './support/fixtures';
import { rotationDistance } from '../support/rotation';

const TARGETS = ['scipy', 'numpy', 'matlab', 'threejs', 'glmatrix', 'eigen', 'ros2', 'unity'] as const;
type Target = (typeof TARGETS)[number];

/** Snippets run inside the project, so that 'three' and 'gl-matrix' resolve from its node_modules. */
const CACHE = resolve(import.meta.dirname, '../../node_modules/.cache');

function codeSection(page: Page) {
  return page.getByRole('region', { name: 'Copy as code' });
}

async function dataQuaternionText(page: Page): Promise<string[]> {
  const text = await cubeView(page).getAttribute('data-quaternion');
  if (text === null) throw new Error('The cube view has no data-quaternion attribute.');
  return text.split(',');
}

/** Picks `target`, presses Copy, and returns the clipboard once it holds the copy (and what the <pre> shows). */
async function copyCode(page: Page, target: Target): Promise<{ copied: string; shown: string }> {
  const section = codeSection(page);
  await select(section, 'code.target').selectOption(target);
  const sentinel = `(not copied yet: ${target})`;
  await page.evaluate((text) => navigator.clipboard.writeText(text), sentinel);
  await section.getByRole('button', { name: 'Copy the code' }).click();
  await expect.poll(() => readClipboard(page), { message: `the ${target} code reaches the clipboard` }).not.toBe(sentinel);
  await expect(section.getByRole('status')).toContainText('Copied the');
  const shown = await section.locator('pre').textContent();
  return { copied: await readClipboard(page), shown: shown ?? '' };
}

/** Runs an ES module snippet in Node, followed by `report` (which writes JSON to stdout); returns what it wrote. */
function runInNode(snippet: string, report: string): unknown {
  mkdirSync(CACHE, { recursive: true });
  const dir = mkdtempSync(join(CACHE, 'arcball-e2e-code-'));
  try {
    const file = join(dir, 'snippet.mjs');
    writeFileSync(file, `${snippet}\n${report}\n`);
    const run = spawnSync(process.execPath, [file], { encoding: 'utf8' });
    if (run.status !== 0) throw new Error(`The copied snippet did not run:\n${run.stderr}\n--- snippet ---\n${snippet}`);
    return JSON.parse(run.stdout);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

interface Setup {
  readonly title: string;
  /** A link that opens the rotation (and settings) to copy. */
  readonly link: string;
  /** The Euler sequence expected in the three.js snippet's Euler, or null where three.js has none. */
  readonly threeOrder: string | null;
}

const SETUPS: readonly Setup[] = [
  { title: 'the seed\'s conventions, 30°, 20°, 10° (xyz)', link: '#euler=30,20,10', threeOrder: 'ZYX' },
  { title: "three.js's conventions (XYZ, radians, x, y, z, w)", link: '#euler=0.1,-1.2,2.9&seq=XYZ&units=rad&qorder=xyzw', threeOrder: 'XYZ' },
  { title: 'a proper Euler sequence (ZXZ), passive matrices', link: '#euler=40,75,-130&seq=ZXZ&mat=passive', threeOrder: null },
  { title: 'a tiny rotation (1e-7° about an axis)', link: '#axisAngle=0.48,-0.6,0.64,1e-7', threeOrder: 'ZYX' },
];

test.describe('every target is copied as shown', () => {
  test.beforeEach(async ({ context, baseURL }) => allowClipboard(context, baseURL));

  test('the library choice offers exactly the eight targets', async ({ page }) => {
    await openApp(page);
    const values = await select(codeSection(page), 'code.target')
      .locator('option')
      .evaluateAll((options) => options.map((o) => (o as HTMLOptionElement).value));
    expect(values).toEqual([...TARGETS]);
  });

  for (const setup of SETUPS) {
    test(`${setup.title}: each copy equals the <pre>, states its convention and carries the exact numbers`, async ({ page }) => {
      await page.goto(`./${setup.link}`);
      await expect(cubeView(page)).not.toHaveAttribute('data-quaternion', '1,0,0,0');
      const [w, x, y, z] = await dataQuaternionText(page);
      for (const target of TARGETS) {
        const { copied, shown } = await copyCode(page, target);
        expect(copied, `${target}: the clipboard holds what the page shows`).toBe(shown);
        expect(copied, `${target} states its convention`).toMatch(/scalar (first|last)|active rotation matrix/);
        // Shortest round-trip numbers, in the library's own order.
        const expected: Partial<Record<Target, string>> = {
          scipy: `from_quat([${x}, ${y}, ${z}, ${w}])`,
          matlab: `q = [${w} ${x} ${y} ${z}];`,
          threejs: `new THREE.Quaternion(${x}, ${y}, ${z}, ${w})`,
          glmatrix: `quat.fromValues(${x}, ${y}, ${z}, ${w})`,
          eigen: `Eigen::Quaterniond q(${w}, ${x}, ${y}, ${z})`,
          ros2: `Quaternion(x=${x}, y=${y}, z=${z}, w=${w})`,
          unity: `new Quaternion(${x}f, ${y}f, ${z}f, ${w}f)`,
        };
        if (expected[target]) expect(copied, `${target} carries data-quaternion exactly`).toContain(expected[target]);
      }
    });
  }

  test('the snippet follows the rotation and the settings', async ({ page }) => {
    await openApp(page);
    const pre = codeSection(page).locator('pre');
    await select(codeSection(page), 'code.target').selectOption('scipy');
    await expect(pre).toContainText("from_euler('xyz', [0, 0, 0], degrees=True)");
    await select(page, 'euler.sequence').selectOption('ZYX');
    await radio(page, 'units', 'rad').check();
    await expect(pre).toContainText("from_euler('ZYX', [0, 0, 0])");
    await input(page, 'euler.theta').fill('0.5');
    await panelForm(page, 'euler').getByRole('button', { name: 'Apply' }).click();
    // The angle read back from the rotation: 0.5 to the last bit or two (0.5000000000000001 here).
    const pitch = async () => Number(/from_euler\('ZYX', \[0, ([^,]+), 0\]\)/.exec((await pre.textContent()) ?? '')?.[1]);
    await expect.poll(async () => Math.abs((await pitch()) - 0.5)).toBeLessThanOrEqual(2e-16);
  });
});

test.describe('the copied snippets run', () => {
  test.beforeEach(async ({ context, baseURL }) => allowClipboard(context, baseURL));

  for (const setup of SETUPS) {
    test(`${setup.title}: the copied three.js snippet reproduces data-quaternion to 1e-15 in Node`, async ({ page }) => {
      await page.goto(`./${setup.link}`);
      await expect(cubeView(page)).not.toHaveAttribute('data-quaternion', '1,0,0,0');
      const held = await readQuaternion(cubeView(page));
      const { copied } = await copyCode(page, 'threejs');
      if (setup.threeOrder) expect(copied).toContain(`'${setup.threeOrder}');`);
      else expect(copied).not.toContain('new THREE.Euler');
      const result = runInNode(
        copied,
        [
          "const fromEuler = typeof e === 'undefined' ? null : new THREE.Quaternion().setFromEuler(e);",
          'const wxyz = (p) => [p.w, p.x, p.y, p.z];',
          'process.stdout.write(JSON.stringify({ q: wxyz(q), e: fromEuler && wxyz(fromEuler) }));',
        ].join('\n'),
      ) as { q: number[]; e: number[] | null };
      expect(rotationDistance(result.q, held)).toBeLessThanOrEqual(1e-15);
      if (setup.threeOrder) expect(rotationDistance(result.e!, held)).toBeLessThanOrEqual(1e-15);
      else expect(result.e).toBeNull();
    });

    test(`${setup.title}: the copied gl-matrix snippet (float64) reproduces data-quaternion to 1e-15 in Node`, async ({ page }) => {
      await page.goto(`./${setup.link}`);
      await expect(cubeView(page)).not.toHaveAttribute('data-quaternion', '1,0,0,0');
      const held = await readQuaternion(cubeView(page));
      const { copied } = await copyCode(page, 'glmatrix');
      const result = runInNode(
        copied,
        [
          'const wxyz = (p) => [p[3], p[0], p[1], p[2]];',
          "process.stdout.write(JSON.stringify({ q: wxyz(q), e: typeof e === 'undefined' ? null : wxyz(e), float64: Array.isArray(q) }));",
        ].join('\n'),
      ) as { q: number[]; e: number[] | null; float64: boolean };
      expect(result.float64, 'gl-matrix uses plain (float64) arrays').toBe(true);
      expect(rotationDistance(result.q, held)).toBeLessThanOrEqual(1e-15);
      if (setup.threeOrder) expect(rotationDistance(result.e!, held)).toBeLessThanOrEqual(1e-15);
      else expect(result.e).toBeNull();
    });
  }
});
