/** Builds the two pages bench:ui compares, each into a folder of its own (never dist/). */

import { spawn } from 'node:child_process';
import { mkdirSync, symlinkSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';

const here = dirname(fileURLToPath(import.meta.url));
export const REPO_ROOT = resolve(here, '../../..');

/** Runs a command; resolves with its output, rejects with it when the exit status is not 0. */
function run(command: string, args: readonly string[], cwd: string, env: NodeJS.ProcessEnv = process.env): Promise<string> {
  return new Promise((resolvePromise, reject) => {
    const child = spawn(command, args, { cwd, env, stdio: ['ignore', 'pipe', 'pipe'] });
    let output = '';
    child.stdout.on('data', (chunk: Buffer) => (output += chunk.toString()));
    child.stderr.on('data', (chunk: Buffer) => (output += chunk.toString()));
    child.once('error', reject);
    child.once('close', (code) =>
      code === 0 ? resolvePromise(output) : reject(new Error(`${command} ${args.join(' ')} failed (exit ${code}):\n${output}`)),
    );
  });
}

/**
 * `npm run build:app` with ARCBALL_OUT_DIR=outDir: the app exactly as shipped, from the working tree; or, with
 * `ref`, from that commit (`git archive` into `scratch`, sharing this checkout's node_modules), e.g. to compare a
 * change with HEAD or to measure while the working tree does not build.
 */
export async function buildApp(outDir: string, { ref, scratch }: { ref?: string; scratch: string }): Promise<void> {
  let cwd = REPO_ROOT;
  if (ref) {
    cwd = join(scratch, 'source');
    mkdirSync(cwd, { recursive: true });
    await run('sh', ['-c', 'git -C "$1" archive --format=tar "$2" | tar -x -C "$3"', 'sh', REPO_ROOT, ref, cwd], REPO_ROOT);
    symlinkSync(join(REPO_ROOT, 'node_modules'), join(cwd, 'node_modules'), 'dir');
  }
  await run('npm', ['run', 'build:app'], cwd, { ...process.env, ARCBALL_OUT_DIR: outDir });
}

/** The bare three.js page (./bare), built by Vite like the app: minified, es2022, relative base. */
export async function buildBare(outDir: string): Promise<void> {
  await build({
    configFile: false,
    root: join(here, 'bare'),
    base: './',
    logLevel: 'warn',
    publicDir: false,
    mode: 'production',
    build: { outDir, emptyOutDir: true, target: 'es2022', chunkSizeWarningLimit: 1000 },
  });
}
