/**
 * Specification of "Copy as code" (src/text/code.ts): every snippet states its library's convention, uses
 * shortest round-trip numbers, and — for three.js and gl-matrix in Node, and SciPy in Debian's python3-scipy
 * (SciPy 1.10) — runs as it is and reproduces the rotation to ≤ 1e-15 per quaternion component (up to sign).
 */

import { spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { EULER_SEQUENCES, type EulerSequence, type Quat } from '../../../src/math';
import { CODE_TARGETS, rotationAsCode, type CodeTarget } from '../../../src/text/code';
import { DEFAULT_CONVENTIONS, type Conventions } from '../../../src/text/conventions';
import { hamilton, quatAbout, rotationDistance } from '../../support/rotation';

/** Rotations with something to get wrong: general ones, tiny and half turns, and gimbal lock of the seed's sequence. */
const ROTATIONS: readonly [string, Quat][] = [
  ['30° about x, then 20° about y, then 10° about z', hamilton(quatAbout([0, 0, 1], 10), hamilton(quatAbout([0, 1, 0], 20), quatAbout([1, 0, 0], 30)))],
  ['123.4° about (0.48, −0.6, 0.64)', quatAbout([0.48, -0.6, 0.64], 123.4)],
  ['1e-7° about z', quatAbout([0, 0, 1], 1e-7)],
  ['a half turn about (0, 0.6, 0.8)', [0, 0, 0.6, 0.8]],
  ['θ = 90° (gimbal lock of xyz)', hamilton(quatAbout([0, 1, 0], 90), quatAbout([1, 0, 0], 25))],
];

const root = resolve(import.meta.dirname, '../../..');
const work = (() => {
  const cache = join(root, 'node_modules', '.cache');
  mkdirSync(cache, { recursive: true });
  return mkdtempSync(join(cache, 'arcball-snippets-')); // inside the project, so 'three' and 'gl-matrix' resolve
})();
afterAll(() => rmSync(work, { recursive: true, force: true }));

const conventions = (eulerSequence: EulerSequence, units: Conventions['units']): Conventions => ({
  ...DEFAULT_CONVENTIONS,
  eulerSequence,
  units,
});

interface JsCase {
  readonly title: string;
  readonly q: Quat;
  readonly snippet: string;
}

/**
 * Runs each snippet as its own ES module in one Node process; each is followed by one line that reports its
 * quaternions as [w, x, y, z]: `q`, and `e` (the one built from the Euler angles) where the snippet has one.
 */
function runJs(cases: readonly JsCase[], report: string): { q: number[]; e: number[] | null }[] {
  const files = cases.map((c, i) => {
    const file = join(work, `snippet-${i}-${Math.random().toString(36).slice(2)}.mjs`);
    writeFileSync(file, `${c.snippet}\n${report}\n`);
    return pathToFileURL(file).href;
  });
  const runner = join(work, `run-${Math.random().toString(36).slice(2)}.mjs`);
  writeFileSync(
    runner,
    `globalThis.__out = [];\nfor (const f of ${JSON.stringify(files)}) await import(f);\nprocess.stdout.write(JSON.stringify(globalThis.__out));\n`,
  );
  const run = spawnSync(process.execPath, [runner], { encoding: 'utf8' });
  if (run.status !== 0) throw new Error(`The snippets did not run:\n${run.stderr}`);
  return JSON.parse(run.stdout) as { q: number[]; e: number[] | null }[];
}

function cases(target: CodeTarget): JsCase[] {
  const out: JsCase[] = [];
  for (const sequence of EULER_SEQUENCES) {
    for (const [title, raw] of ROTATIONS) {
      const n = Math.hypot(...raw);
      const q = raw.map((v) => v / n) as unknown as Quat;
      const canonical = (q[0] < 0 ? q.map((v) => -v) : q) as unknown as Quat;
      const units = sequence === sequence.toLowerCase() ? 'deg' : 'rad';
      out.push({ title: `${title}, '${sequence}' in ${units}`, q: canonical, snippet: rotationAsCode(target, canonical, conventions(sequence, units)) });
    }
  }
  return out;
}

const PROPER = (s: EulerSequence) => s[0]!.toLowerCase() === s[2]!.toLowerCase();

describe('every snippet', () => {
  it.each(CODE_TARGETS.map((t) => t.value))('%s: states its quaternion or matrix convention and uses exact numbers', (target) => {
    const q = ROTATIONS[1]![1];
    const n = Math.hypot(...q);
    const unit = q.map((v) => v / n) as unknown as Quat;
    const text = rotationAsCode(target, unit, DEFAULT_CONVENTIONS);
    expect(text).toMatch(/scalar (first|last)|active rotation matrix/);
    // Shortest round-trip numbers: each component appears with all its digits.
    const shown = target === 'numpy' || target === 'matlab' ? [] : unit;
    for (const v of shown) expect(text).toContain(String(Math.abs(v)).slice(0, 17));
  });
});

describe('three.js snippets run in Node and give the rotation', () => {
  const all = cases('threejs');
  const results = runJs(
    all,
    "globalThis.__out.push({ q: [q.w, q.x, q.y, q.z], e: typeof e === 'undefined' ? null : ((p) => [p.w, p.x, p.y, p.z])(new THREE.Quaternion().setFromEuler(e)) });",
  );
  it.each(all.map((c, i) => [c.title, c, results[i]!] as const))('%s', (_, c, result) => {
    expect(rotationDistance(result.q, c.q)).toBeLessThanOrEqual(1e-15);
    const sequence = c.title.match(/'(\w+)'/)![1] as EulerSequence;
    if (PROPER(sequence)) expect(result.e).toBeNull();
    else expect(rotationDistance(result.e!, c.q)).toBeLessThanOrEqual(1e-15);
  });
});

describe('gl-matrix snippets run in Node (float64 arrays) and give the rotation', () => {
  const all = cases('glmatrix');
  const results = runJs(
    all,
    "globalThis.__out.push({ q: [q[3], q[0], q[1], q[2]], e: typeof e === 'undefined' ? null : [e[3], e[0], e[1], e[2]] });",
  );
  it.each(all.map((c, i) => [c.title, c, results[i]!] as const))('%s', (_, c, result) => {
    expect(rotationDistance(result.q, c.q)).toBeLessThanOrEqual(1e-15);
    const sequence = c.title.match(/'(\w+)'/)![1] as EulerSequence;
    if (PROPER(sequence)) expect(result.e).toBeNull();
    else expect(rotationDistance(result.e!, c.q)).toBeLessThanOrEqual(1e-15);
  });
});

describe("SciPy snippets run with Debian's python3-scipy and give the rotation", () => {
  const python = '/usr/bin/python3';
  const all = cases('scipy');
  const program = [
    'import json, sys',
    'out = []',
    `for source in json.load(sys.stdin):`,
    '    scope = {}',
    '    exec(source, scope)',
    '    r, same = scope["r"].as_quat(), scope["same"].as_quat()',
    '    out.append({"q": [float(same[3]), *map(float, same[:3])], "e": [float(r[3]), *map(float, r[:3])]})',
    'print(json.dumps(out))',
  ].join('\n');
  const run = spawnSync(python, ['-c', program], { input: JSON.stringify(all.map((c) => c.snippet.replace(/^print\(.*$/m, ''))), encoding: 'utf8' });

  it('python3 with SciPy is there (.ci/run installs python3-scipy; on Debian: apt-get install python3-scipy)', () => {
    expect(run.error ?? run.stderr).toBeFalsy();
    expect(run.status).toBe(0);
  });

  const results = run.status === 0 ? (JSON.parse(run.stdout) as { q: number[]; e: number[] }[]) : [];
  it.each(all.map((c, i) => [c.title, c, i] as const))('%s', (_, c, i) => {
    const result = results[i];
    expect(result, 'SciPy ran this snippet').toBeDefined();
    expect(rotationDistance(result!.q, c.q)).toBeLessThanOrEqual(1e-15);
    expect(rotationDistance(result!.e, c.q)).toBeLessThanOrEqual(1e-15);
  });
});
