/**
 * `npm run bench:data`: bundles ./bench.ts (with src/data and src/math) into one ES module for Node with Vite, the
 * toolchain of `npm run build`, then runs it. One bundle, as the app ships the worker: Vitest's per-module transform
 * would add a property read to every cross-module call (see tests/bench/bundle.ts).
 */
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { build } from 'vite';

const here = dirname(fileURLToPath(import.meta.url));
const result = await build({
  configFile: false,
  root: resolve(here, '../../..'),
  logLevel: 'warn',
  publicDir: false,
  mode: 'production',
  build: { write: false, ssr: join(here, 'bench.ts'), target: 'node20', minify: false, sourcemap: false },
});
const outputs = Array.isArray(result) ? result : [result];
const chunks = outputs.flatMap((o) => o.output).filter((c) => c.type === 'chunk');
if (chunks.length !== 1) throw new Error(`Expected the benchmark bundle to be one chunk, but it has ${chunks.length}.`);

const dir = mkdtempSync(join(tmpdir(), 'arcball-bench-data-bundle-'));
const file = join(dir, 'bench.mjs');
// The bundle finds scipy_bench.py next to itself.
writeFileSync(file, chunks[0].code.replaceAll('import.meta.url', JSON.stringify(pathToFileURL(join(here, 'bench.ts')).href)));
try {
  const bench = await import(pathToFileURL(file).href);
  await bench.main();
} finally {
  rmSync(dir, { recursive: true, force: true });
}
