/**
 * `npm run bench`: each function of the rotation math core against the call a user would make instead, in one process.
 *
 * The pairs (./pairs.ts, with src/math, gl-matrix and three.js) are first bundled by Vite into one module, as in the
 * shipped app; see ./bundle.ts for why importing them through Vitest would distort the timings. Then:
 *
 * 1. Vitest benchmarks, one describe per pair (ours, then theirs): Vitest prints hz and per-iteration times for both
 *    and "… x faster than …". One iteration = POOL_SIZE (1024) calls over the pooled inputs.
 * 2. A summary table (afterAll), from the interleaved loop in ./measure.ts: median ns per call of ours and theirs,
 *    their ratio, and the ratio of Vitest's own medians from step 1 as a cross-check.
 *
 * Both sides are checked to compute the same rotations first (see ./pairs.ts), so a mismatch fails the run.
 */
import { afterAll, bench, describe } from 'vitest';
import { loadBundledPairs } from './bundle';
import { DEFAULT_OPTIONS, formatTable, getSink, measurePair, type Row } from './measure';

const bundled = await loadBundledPairs();
const { PAIRS, POOL_SIZE, checkAllPairs } = bundled.pairs;

checkAllPairs();

/** Per bench: Vitest's default is 500 ms + 100 ms warm-up; 28 benches × 0.4 s keeps step 1 near 12 s. */
const BENCH_OPTIONS = { time: 300, warmupTime: 100 } as const;

let sink = 0;

const suiteName = (i: number): string => `${i + 1}. ${PAIRS[i]!.name} (${POOL_SIZE} calls per iteration)`;
const OURS_PREFIX = 'ours:   ';
const THEIRS_PREFIX = 'theirs: ';

PAIRS.forEach((pair, i) => {
  describe(suiteName(i), () => {
    bench(`${OURS_PREFIX}${pair.ours.label}`, () => {
      sink += pair.ours.run();
    }, BENCH_OPTIONS);
    bench(`${THEIRS_PREFIX}${pair.theirs.label}`, () => {
      sink += pair.theirs.run();
    }, BENCH_OPTIONS);
  });
});

// Vitest 4 hooks take (context, suite); the context must be written as a destructuring pattern.
afterAll(({}, file) => {
  // Vitest's medians (ms per iteration) from step 1, by suite name.
  const vitestRatio = (i: number): number | undefined => {
    const suite = file.tasks.find((t) => t.name === suiteName(i));
    if (suite?.type !== 'suite') return undefined;
    const median = (prefix: string): number | undefined =>
      suite.tasks.find((t) => t.name.startsWith(prefix))?.result?.benchmark?.median;
    const ours = median(OURS_PREFIX), theirs = median(THEIRS_PREFIX);
    return ours && theirs ? ours / theirs : undefined;
  };

  const options = { ...DEFAULT_OPTIONS, callsPerRun: POOL_SIZE };
  const rows: Row[] = PAIRS.map((pair, i) => ({
    name: pair.name,
    theirsLabel: pair.theirs.label,
    ...measurePair(pair.ours, pair.theirs, options),
    vitestRatio: vitestRatio(i),
  }));

  const notes = PAIRS.flatMap((p, i) => (p.note ? [`  ${i + 1}. ${p.name}: ${p.note}`] : []));
  console.log(
    [
      '',
      'Rotation math core vs gl-matrix 3.4 (Float64Array) and three.js, all bundled by Vite into one module',
      `(${(bundled.bytes / 1024).toFixed(0)} kB, built in ${bundled.ms.toFixed(0)} ms), Node ${process.versions.node} (V8 ${process.versions.v8}).`,
      `ns per call: median (25th–75th percentile) of interleaved batches of ${options.runsPerBatch * POOL_SIZE} calls.`,
      'ours/theirs = ratio of the medians (> 1: ours is slower). "vitest ratio" = the same ratio from the Vitest',
      'benchmarks above, which time one side after the other (less robust on a busy machine).',
      '',
      formatTable(rows).replace(/^/gm, '  '),
      '',
      'What differs in the work done:',
      ...notes,
      '',
      `(checksum of all results, which keeps them live: ${(sink + getSink()).toExponential(6)})`,
      '',
    ].join('\n'),
  );
}, 180_000);
