/**
 * A careful side-by-side timing loop for the summary table, independent of Vitest's own (sequential) benchmarks.
 *
 * For one pair: warm both sides up together, then take many rounds; in each round time one batch of ours and one
 * batch of theirs, back to back, alternating which goes first. On a shared, noisy machine both sides thus see the
 * same conditions, and the medians discard batches hit by a GC pause, a context switch or a timer interrupt.
 */
import type { Side } from './pairs';

export interface Stats {
  /** Median ns per call over the batches. */
  readonly median: number;
  /** 25th and 75th percentiles of ns per call: the spread. */
  readonly p25: number;
  readonly p75: number;
  readonly batches: number;
}

export interface MeasureOptions {
  /** Calls in one run() of a side (the pool size). */
  readonly callsPerRun: number;
  /** run()s per timed batch, so one batch lasts tens of microseconds, far above the timer's resolution. */
  readonly runsPerBatch: number;
  /** Warm-up: both sides alternately for at least this long (and at least minWarmupRuns each), untimed. */
  readonly warmupMs: number;
  readonly minWarmupRuns: number;
  /** Timed rounds: until this much time has passed, but at least minRounds and at most maxRounds. */
  readonly budgetMs: number;
  readonly minRounds: number;
  readonly maxRounds: number;
}

export const DEFAULT_OPTIONS: MeasureOptions = {
  callsPerRun: 1024,
  runsPerBatch: 4,
  warmupMs: 150,
  minWarmupRuns: 200,
  budgetMs: 700,
  minRounds: 100,
  maxRounds: 20_000,
};

/** Results are added here and printed at the end, so the JIT cannot drop the work. */
let sink = 0;
export const getSink = (): number => sink;

function quantile(sorted: readonly number[], q: number): number {
  const pos = (sorted.length - 1) * q;
  const lo = Math.floor(pos);
  const hi = Math.ceil(pos);
  return sorted[lo]! + (sorted[hi]! - sorted[lo]!) * (pos - lo);
}

function stats(nsPerCall: number[]): Stats {
  const sorted = nsPerCall.slice().sort((a, b) => a - b);
  return { median: quantile(sorted, 0.5), p25: quantile(sorted, 0.25), p75: quantile(sorted, 0.75), batches: sorted.length };
}

/** ns per call of one batch of `side`. */
function timeBatch(side: Side, runs: number, callsPerRun: number): number {
  let s = 0;
  const t0 = performance.now();
  for (let k = 0; k < runs; k++) s += side.run();
  const t1 = performance.now();
  sink += s;
  return ((t1 - t0) * 1e6) / (runs * callsPerRun);
}

export function measurePair(ours: Side, theirs: Side, options: MeasureOptions = DEFAULT_OPTIONS): { ours: Stats; theirs: Stats } {
  const { callsPerRun, runsPerBatch, warmupMs, minWarmupRuns, budgetMs, minRounds, maxRounds } = options;

  const warmupEnd = performance.now() + warmupMs;
  for (let k = 0; k < minWarmupRuns || performance.now() < warmupEnd; k++) {
    sink += ours.run();
    sink += theirs.run();
  }

  const oursNs: number[] = [];
  const theirsNs: number[] = [];
  const end = performance.now() + budgetMs;
  for (let round = 0; round < maxRounds && (round < minRounds || performance.now() < end); round++) {
    if (round % 2 === 0) {
      oursNs.push(timeBatch(ours, runsPerBatch, callsPerRun));
      theirsNs.push(timeBatch(theirs, runsPerBatch, callsPerRun));
    } else {
      theirsNs.push(timeBatch(theirs, runsPerBatch, callsPerRun));
      oursNs.push(timeBatch(ours, runsPerBatch, callsPerRun));
    }
  }
  return { ours: stats(oursNs), theirs: stats(theirsNs) };
}

export interface Row {
  readonly name: string;
  readonly theirsLabel: string;
  readonly ours: Stats;
  readonly theirs: Stats;
  /** ours/theirs from Vitest's own (sequential) medians, as a cross-check; undefined if not available. */
  readonly vitestRatio: number | undefined;
}

const fmtNs = (s: Stats): string => `${s.median.toFixed(1)} (${s.p25.toFixed(1)}–${s.p75.toFixed(1)})`;

/** The summary table as text (plain ASCII columns, readable in any terminal or CI log). */
export function formatTable(rows: readonly Row[]): string {
  const header = ['ours', 'vs (theirs)', 'ours ns/call', 'theirs ns/call', 'ours/theirs', 'vitest ratio'];
  const body = rows.map((r) => [
    r.name,
    r.theirsLabel,
    fmtNs(r.ours),
    fmtNs(r.theirs),
    `${(r.ours.median / r.theirs.median).toFixed(2)}×`,
    r.vitestRatio === undefined ? '–' : `${r.vitestRatio.toFixed(2)}×`,
  ]);
  const widths = header.map((h, c) => Math.max(h.length, ...body.map((row) => row[c]!.length)));
  const numeric = [false, false, true, true, true, true];
  const line = (cells: readonly string[]): string =>
    cells.map((cell, c) => (numeric[c] ? cell.padStart(widths[c]!) : cell.padEnd(widths[c]!))).join('  ').trimEnd();
  return [line(header), widths.map((w) => '-'.repeat(w)).join('  '), ...body.map(line)].join('\n');
}
