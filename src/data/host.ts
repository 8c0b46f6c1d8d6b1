/**
 * The data worker's work, apart from the worker itself (./worker.ts only connects this to `self`), so that it runs
 * and is tested in Node too: it reads a File or text in chunks, turns it into rotations, converts and plots them, and
 * reports progress; see ./protocol.ts for the messages. Between chunks it returns to the event loop, so a 'cancel'
 * is taken within one chunk (about 1–2 MB of text, or ROWS_PER_STEP rows).
 */

import { csvInSteps } from './convert';
import { requireColumnSpec, requireOutputSpec, type ColumnSpec } from './forms';
import { guessColumns } from './guess';
import { scanLayout, type TableLayout } from './layout';
import { plotDataInSteps } from './plots';
import type {
  ColumnsRequest,
  ConvertRequest,
  DataRequest,
  DataResponse,
  DataStage,
  LoadRequest,
  PlotsRequest,
} from './protocol';
import { readRotationsInSteps, summaryText, type RotationSeries } from './rotations';
import { createTableReader, type NumberTable, type RefusalMode } from './table';

export type Post = (message: DataResponse, transfer: Transferable[]) => void;

export interface DataHost {
  handle(request: DataRequest): void;
  /** Resolves once every job sent so far has ended (tests, the benchmark). */
  idle(): Promise<void>;
}

/** Bytes read at a time. */
export const READ_CHUNK_BYTES = 2 << 20;
/** Bytes the layout and the guess are taken from. */
const HEAD_BYTES = 256 << 10;
/** Least time between two progress messages of a stage. */
const PROGRESS_INTERVAL_MS = 40;

class Cancelled extends Error {}

/** Returns to the event loop (a macrotask, so a message from the page is taken first), without setTimeout's clamping. */
export function yieldToEventLoop(): Promise<void> {
  return new Promise((resolve) => {
    const channel = new MessageChannel();
    channel.port1.onmessage = () => {
      channel.port1.close();
      resolve();
    };
    channel.port2.postMessage(null);
  });
}

interface Loaded {
  readonly table: NumberTable;
  readonly layout: TableLayout;
  readonly spec: ColumnSpec;
  readonly series: RotationSeries;
  readonly timeName: string | null;
}

/** Copies whose buffers can be transferred. */
function transferable<T extends Float64Array | Uint32Array>(array: T): T {
  return array.slice() as T;
}

export function createDataHost(post: Post): DataHost {
  let loaded: Loaded | null = null;
  let queue: Promise<void> = Promise.resolve();
  const cancelled = new Set<number>();
  let running: { job: number; controller: AbortController } | null = null;

  function handle(request: DataRequest): void {
    if (request.type === 'cancel') {
      if (running?.job === request.job) running.controller.abort();
      else cancelled.add(request.job);
      return;
    }
    queue = queue.then(() => run(request));
  }

  async function run(request: Exclude<DataRequest, { type: 'cancel' }>): Promise<void> {
    const job = request.job;
    if (cancelled.delete(job)) {
      post({ type: 'cancelled', job }, []);
      return;
    }
    const controller = new AbortController();
    running = { job, controller };
    const context = new JobContext(job, controller.signal, post);
    try {
      switch (request.type) {
        case 'load':
          loaded = await load(request, context);
          break;
        case 'columns':
          loaded = await columns(request, context);
          break;
        case 'convert':
          await convert(request, context);
          break;
        case 'plots':
          await plots(request, context);
          break;
      }
    } catch (error) {
      if (error instanceof Cancelled) {
        post({ type: 'cancelled', job }, []);
      } else if (error instanceof RangeError) {
        post({ type: 'failed', job, message: error.message }, []);
      } else {
        post({ type: 'failed', job, message: `Something went wrong inside the data worker: ${String(error)}` }, []);
        // Not the user's input: a bug. Surface it (an uncaught error), without stopping the queue.
        setTimeout(() => {
          throw error;
        });
      }
    } finally {
      running = null;
    }
  }

  async function load(request: LoadRequest, context: JobContext): Promise<Loaded> {
    const start = performance.now();
    const source = typeof request.source === 'string' ? new TextEncoder().encode(request.source) : request.source;
    const size = source instanceof Uint8Array ? source.length : source.size;
    const bytes = async (from: number, length: number): Promise<Uint8Array> =>
      source instanceof Uint8Array
        ? source.subarray(from, Math.min(size, from + length))
        : new Uint8Array(await source.slice(from, Math.min(size, from + length)).arrayBuffer());

    const head = await bytes(0, HEAD_BYTES);
    context.check();
    const scanned = scanLayout(new TextDecoder().decode(head), head.length === size);
    const layout = request.layout ?? scanned.layout;
    const guess = request.layout
      ? guessColumns(layout, new Float64Array(0), 0, request.defaults)
      : guessColumns(layout, scanned.sample, scanned.sampleRows, request.defaults);
    post({ type: 'layout', job: context.job, layout, guess }, []);
    const spec = request.spec ?? guess.spec;
    requireColumnSpec(spec, layout.columnCount);

    let headLines = 0;
    for (let i = 0; i < head.length; i++) if (head[i] === 10) headLines++;
    const expectedRows = headLines > 0 ? Math.ceil((size / head.length) * headLines * 1.02) + 16 : 1024;
    const reader = createTableReader(layout, { onRefused: request.onRefused, expectedRows });
    context.startStage('read');
    for (let offset = 0; offset < size && !reader.stopped; offset += READ_CHUNK_BYTES) {
      const chunk = await bytes(offset, READ_CHUNK_BYTES);
      if (source instanceof Uint8Array) await yieldToEventLoop();
      context.check();
      reader.push(chunk);
      context.progress(reader.rowCount, Math.min(1, (offset + chunk.length) / size));
    }
    const table = reader.finish();
    const readMs = performance.now() - start;
    return readColumns(table, layout, spec, request.onRefused, context, readMs);
  }

  async function columns(request: ColumnsRequest, context: JobContext): Promise<Loaded> {
    const data = requireLoaded();
    return readColumns(data.table, data.layout, request.spec, request.onRefused, context, 0);
  }

  async function readColumns(
    table: NumberTable,
    layout: TableLayout,
    spec: ColumnSpec,
    mode: RefusalMode,
    context: JobContext,
    readMs: number,
  ): Promise<Loaded> {
    const start = performance.now();
    context.startStage('columns');
    const { series, summary } = await context.steps(readRotationsInSteps(table, spec, mode), table.rowCount);
    const timeName = spec.timeColumn === null ? null : (layout.names?.[spec.timeColumn] ?? null);
    const time = series.time === null ? null : transferable(series.time);
    const quaternions = transferable(series.quaternions);
    const lines = transferable(series.lines);
    post(
      {
        type: 'loaded',
        job: context.job,
        layout,
        spec,
        summary,
        summaryText: summaryText(summary),
        timeName,
        time,
        quaternions,
        lines,
        readMs,
        columnsMs: performance.now() - start,
      },
      [quaternions.buffer, lines.buffer, ...(time ? [time.buffer] : [])],
    );
    return { table, layout, spec, series, timeName };
  }

  function requireLoaded(): Loaded {
    if (loaded === null) throw new RangeError('There is no data yet: open a file or paste text first.');
    return loaded;
  }

  async function convert(request: ConvertRequest, context: JobContext): Promise<void> {
    const data = requireLoaded();
    requireOutputSpec(request.output);
    const start = performance.now();
    context.startStage('convert');
    const csv = await context.steps(csvInSteps(data.series, request.output, data.timeName ?? 't'), data.series.rowCount);
    post(
      {
        type: 'converted',
        job: context.job,
        csv: new Blob([...csv.parts] as BlobPart[], { type: 'text/csv' }),
        byteLength: csv.byteLength,
        rowCount: csv.rowCount,
        gimbalLockRows: csv.gimbalLockRows,
        ms: performance.now() - start,
      },
      [],
    );
  }

  async function plots(request: PlotsRequest, context: JobContext): Promise<void> {
    const data = requireLoaded();
    const start = performance.now();
    context.startStage('plots');
    const result = await context.steps(plotDataInSteps(data.series, request.options), data.series.rowCount);
    const buffers = [result.x, ...result.quaternion, ...result.euler, result.speed].map((a) => a.buffer);
    post({ type: 'plots', job: context.job, plots: result, ms: performance.now() - start }, buffers);
  }

  return {
    handle,
    idle: async () => {
      let seen: Promise<void> | undefined;
      while (seen !== queue) {
        seen = queue;
        await queue;
      }
    },
  };
}

/** One job's cancel signal and progress reporting. */
class JobContext {
  private stage: DataStage = 'read';
  private stageStart = 0;
  private lastProgress = -Infinity;

  constructor(
    readonly job: number,
    private readonly signal: AbortSignal,
    private readonly post: Post,
  ) {}

  check(): void {
    if (this.signal.aborted) throw new Cancelled();
  }

  startStage(stage: DataStage): void {
    this.stage = stage;
    this.stageStart = performance.now();
    this.lastProgress = -Infinity;
  }

  progress(rowsDone: number, fraction: number, force = false): void {
    const now = performance.now();
    if (!force && now - this.lastProgress < PROGRESS_INTERVAL_MS) return;
    this.lastProgress = now;
    const seconds = (now - this.stageStart) / 1000;
    const rowsPerSecond = seconds > 0 ? rowsDone / seconds : 0;
    this.post({ type: 'progress', job: this.job, stage: this.stage, rowsDone, fraction, rowsPerSecond }, []);
  }

  /** Runs a stepped computation, yielding to the event loop and reporting progress between steps. */
  async steps<T>(steps: Generator<number, T, void>, total: number): Promise<T> {
    for (;;) {
      this.check();
      const step = steps.next();
      if (step.done) {
        this.progress(total, 1, true);
        return step.value;
      }
      this.progress(step.value, total > 0 ? step.value / total : 1);
      await yieldToEventLoop();
    }
  }
}
