/**
 * `node tests/bench/plots/run.mjs [--rows N] [--runs K]`: the plot benchmark behind the choice of uPlot (README,
 * "Plots"). Builds ./page with Vite (Chart.js, the alternative measured, is installed into a folder of its own under
 * the system's temp folder, never into the project), serves it, and runs it in headless Chromium (the e2e tests'
 * browser). Prints, per candidate, the first drawing of 1,000,000 rows × 4 curves at 600 px and the redraws at
 * other ranges (8 zooms, 8 pans), medians of K runs. A benchmark, not a test: nothing passes or fails.
 */

import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from '@playwright/test';
import { build } from 'vite';
import { resolveChromiumExecutable } from '../../e2e/support/browser';
import { serveFolders } from '../ui/serve';

const here = dirname(fileURLToPath(import.meta.url));
const CHART_JS = '4.6.1';

function argument(name: string, fallback: number): number {
  const i = process.argv.indexOf(`--${name}`);
  return i >= 0 ? Number(process.argv[i + 1]) : fallback;
}

export async function main(): Promise<void> {
  const rows = argument('rows', 1_000_000);
  const runs = argument('runs', 3);
  const deps = join(tmpdir(), 'arcball-plot-bench');
  if (!existsSync(join(deps, 'node_modules', 'chart.js', 'package.json'))) {
    mkdirSync(deps, { recursive: true });
    if (!existsSync(join(deps, 'package.json'))) writeFileSync(join(deps, 'package.json'), '{"private":true}\n');
    console.log(`Installing chart.js@${CHART_JS} into ${deps} (for this benchmark only)…`);
    execFileSync('npm', ['install', '--no-audit', '--no-fund', `chart.js@${CHART_JS}`], { cwd: deps, stdio: 'inherit' });
  }
  const outDir = join(deps, 'page-dist');
  await build({
    configFile: false,
    root: join(here, 'page'),
    base: './',
    logLevel: 'warn',
    publicDir: false,
    resolve: { alias: { 'chart.js': join(deps, 'node_modules', 'chart.js', 'dist', 'chart.js') } },
    build: { outDir, emptyOutDir: true, target: 'es2022', chunkSizeWarningLimit: 2000 },
  });
  const server = await serveFolders({ '/': outDir });
  const executablePath = resolveChromiumExecutable();
  const browser = await chromium.launch({ ...(executablePath ? { executablePath } : {}), args: ['--no-sandbox', '--enable-unsafe-swiftshader'] });
  try {
    const page = await browser.newPage({ viewport: { width: 800, height: 400 } });
    await page.goto(`${server.origin}/?rows=${rows}&runs=${runs}`);
    await page.waitForFunction(() => window.__results !== undefined || window.__error !== undefined, undefined, { timeout: 600_000, polling: 500 });
    const error = await page.evaluate(() => window.__error);
    if (error) throw new Error(`The benchmark page failed: ${error}`);
    const { results } = (await page.evaluate(() => window.__results)) as {
      results: { name: string; firstMs: number; firstWorkMs: number; redrawMs: number; redrawWorkMs: number; worstRedrawMs: number }[];
    };
    console.log(`\n${rows.toLocaleString('en-US')} rows × 4 curves, 600 × 150 px, Chromium ${browser.version()}, median of ${runs} runs (ms):\n`);
    console.log('"to pixels": until the next frame after the call; "work": the call itself (the main thread busy).\n');
    console.log('| candidate | first drawing, to pixels | first drawing, work | redraw (zoom, pan), to pixels | redraw, work | redraw to pixels, worst |');
    console.log('|---|---|---|---|---|---|');
    for (const r of results) {
      console.log(`| ${r.name} | ${r.firstMs.toFixed(0)} | ${r.firstWorkMs.toFixed(1)} | ${r.redrawMs.toFixed(1)} | ${r.redrawWorkMs.toFixed(2)} | ${r.worstRedrawMs.toFixed(0)} |`);
    }
  } finally {
    await browser.close();
    await server.close();
  }
}
