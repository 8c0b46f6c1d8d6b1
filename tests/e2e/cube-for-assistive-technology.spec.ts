/**
 * What assistive technology is told about the cube, read from Chromium's own accessibility tree (the Chrome DevTools
 * Protocol's Accessibility domain): an interactive control operated with the arrow keys (role application, described
 * as a "3D rotation control"), not an image, whose description says the current rotation in words and follows it.
 * Read-only cubes are images with the same description. Also in ?embed and in an <arcball-viewer> without a panel.
 */

import type { Page } from '@playwright/test';
import { cubeCanvas } from './support/app';
import { cubeSurface } from './support/canvas';
import { cubeView, expect, test } from './support/fixtures';
import { dragAcross, elementHostHtml, serveHostPage } from './support/embedding';

interface AxCube {
  role: string;
  name: string;
  description: string;
  roleDescription: string | undefined;
  focusable: boolean;
}

interface AxValue {
  value?: unknown;
}
interface AxNode {
  ignored: boolean;
  role?: AxValue;
  name?: AxValue;
  description?: AxValue;
  properties?: { name: string; value: AxValue }[];
}

/** Every node of the page's accessibility tree named "Cube view…", as Chromium exposes it. */
async function axCubes(page: Page): Promise<AxCube[]> {
  const cdp = await page.context().newCDPSession(page);
  try {
    const { nodes } = (await cdp.send('Accessibility.getFullAXTree')) as { nodes: AxNode[] };
    return nodes
      .filter((n) => !n.ignored && String(n.name?.value ?? '').startsWith('Cube view'))
      .map((n) => {
        const property = (name: string) => n.properties?.find((p) => p.name === name)?.value.value;
        const roleDescription = property('roledescription');
        return {
          role: String(n.role?.value),
          name: String(n.name?.value),
          description: String(n.description?.value ?? ''),
          roleDescription: roleDescription === undefined ? undefined : String(roleDescription),
          focusable: property('focusable') === true,
        };
      });
  } finally {
    await cdp.detach();
  }
}

const HELP = 'Drag to turn it, or use the arrow keys: 5° a press, 1° with Shift.';

test('the app: an interactive control, with the rotation in words, updated as it turns', async ({ page }) => {
  await page.goto('./#axisAngle=0,0,1,45');
  await expect(cubeView(page)).toHaveAttribute('data-quaternion', /^0\.92/);
  await expect
    .poll(() => axCubes(page))
    .toEqual([
      {
        role: 'application',
        name: 'Cube view',
        description: `turned 45° about the axis (0, 0, 1). ${HELP}`,
        roleDescription: '3D rotation control',
        focusable: true,
      },
    ]);
  expect(await cubeCanvas(page).ariaSnapshot()).toBe('- application "Cube view"');

  // A key press: 45° about z, then 5° about +y.
  await cubeCanvas(page).press('ArrowRight');
  await expect.poll(async () => (await axCubes(page))[0]?.description).toMatch(/^turned 45\.\d° about the axis \(0\.\d+, 0\.\d+, 0\.99\)\. /);
  // Reset: not turned.
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect.poll(async () => (await axCubes(page))[0]?.description).toBe(`not turned (the identity). ${HELP}`);
  // A drag.
  await dragAcross(page, cubeCanvas(page), 80, 0);
  await expect.poll(async () => (await axCubes(page))[0]?.description).toMatch(/^turned \d+(\.\d)?° about the axis \(0, 1, 0\)\. /);
});

test('?embed and ?embed&readonly say it too; the read-only cube is an image', async ({ page }) => {
  await page.goto('./?embed#q=0,0,0,1');
  await expect.poll(() => axCubes(page)).toEqual([
    expect.objectContaining({ role: 'application', description: `turned 180° about the axis (0, 0, 1). ${HELP}` }),
  ]);
  await page.goto('./?embed&readonly#q=0,0,0,1');
  await page.reload(); // a new document (only the hash differs from the last one otherwise)
  await expect.poll(() => axCubes(page)).toEqual([
    {
      role: 'image',
      name: 'Cube view (read-only)',
      description: 'turned 180° about the axis (0, 0, 1). It shows the rotation, and cannot be turned here.',
      roleDescription: undefined,
      focusable: false,
    },
  ]);
});

test('an <arcball-viewer> without a panel says its rotation, and follows its property', async ({ page }) => {
  await serveHostPage(page, 'ax-host.html', elementHostHtml('<arcball-viewer id="a" euler="90,0,0"></arcball-viewer>'));
  await page.goto('./ax-host.html');
  await expect.poll(() => axCubes(page)).toEqual([
    expect.objectContaining({ role: 'application', description: `turned 90° about the axis (1, 0, 0). ${HELP}` }),
  ]);
  await page.evaluate(() => {
    (document.querySelector('#a') as HTMLElement & { quaternion: number[] }).quaternion = [0.5, 0.5, 0.5, 0.5];
  });
  await expect
    .poll(async () => (await axCubes(page))[0]?.description)
    .toBe(`turned 120° about the axis (0.58, 0.58, 0.58). ${HELP}`);
  await expect(cubeSurface(page.locator('#a'))).toHaveAccessibleDescription(/^turned 120°/);
});
