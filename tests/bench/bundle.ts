/**
 * Loads ./pairs.ts (with src/math, gl-matrix and three.js) as ONE module bundled by Vite, the way the app ships.
 *
 * Why not just `import './pairs'`: Vitest runs every project file through Vite's SSR transform, which turns each
 * cross-module reference (`quatMultiply(...)`, `quat.multiply(...)`, and inside src/math e.g. `requireQuat(...)`) into
 * a property read on an import object (`__vite_ssr_import_3__.requireQuat(...)`, a getter). Measured on this machine,
 * that costs 8–20 ns per call, more than most of the functions themselves, and it falls unevenly: our core is
 * transformed (every internal call across its modules pays), while gl-matrix and three.js are loaded natively from
 * node_modules. A production bundle (Rolldown, scope-hoisted) has none of it: calls are plain function calls.
 * So the pairs are bundled here with Vite's own build() (same toolchain as `npm run build`), written to a temporary
 * file and imported; inside that single module every call is direct, for both sides alike.
 */
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { build, type Rolldown } from 'vite';

type PairsModule = typeof import('./pairs');

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, '../..');

export interface Bundled {
  readonly pairs: PairsModule;
  /** Size of the bundle in bytes, for the log. */
  readonly bytes: number;
  /** How long bundling and loading took, in ms. */
  readonly ms: number;
}

export async function loadBundledPairs(): Promise<Bundled> {
  const start = performance.now();
  const result = await build({
    configFile: false,
    root,
    logLevel: 'warn',
    publicDir: false,
    mode: 'production',
    build: {
      write: false,
      target: 'es2022',
      minify: false,
      sourcemap: false,
      lib: { entry: join(here, 'pairs.ts'), formats: ['es'], fileName: 'pairs' },
    },
  });
  const outputs = (Array.isArray(result) ? result : [result]) as Rolldown.RolldownOutput[];
  const chunks = outputs.flatMap((o) => o.output).filter((c): c is Rolldown.OutputChunk => c.type === 'chunk');
  if (chunks.length !== 1) throw new Error(`Expected the bench bundle to be one chunk, but it has ${chunks.length}.`);
  const code = chunks[0]!.code;

  const dir = mkdtempSync(join(tmpdir(), 'arcball-bench-'));
  try {
    const file = join(dir, 'pairs.mjs');
    writeFileSync(file, code);
    const pairs = (await import(/* @vite-ignore */ pathToFileURL(file).href)) as PairsModule;
    return { pairs, bytes: code.length, ms: performance.now() - start };
  } finally {
    // Once evaluated, the module no longer needs its file.
    rmSync(dir, { recursive: true, force: true });
  }
}
