/**
 * Where the renderer main thread waits for pixels: a Chromium trace of one drag round, reduced to the time spent in
 * GLES2::ReadPixels (the main thread blocked until the GPU process has drawn and copied the pixels back), split by
 * who asked: the page's script (e.g. drawImage of a WebGL canvas into a 2D canvas) or the compositor's commit (with
 * software compositing, as here with --disable-gpu, Chromium itself reads every WebGL canvas frame back to show it).
 * The trace is browser-wide; only the page being dragged is drawing while it runs.
 */

import type { Browser, Page } from '@playwright/test';

interface TraceEvent {
  name: string;
  ph: string;
  pid: number;
  tid: number;
  ts: number;
  dur?: number;
  args?: { name?: string };
}

export interface ReadbackTrace {
  /** ms of ReadPixels on renderer main threads, in all. */
  readPixelsMs: number;
  /** ms of it inside a compositor Commit (the browser's own readback). */
  inCommitMs: number;
}

/** GLES2::ReadPixels is in "gpu"; the main thread's Commit in "disabled-by-default-devtools.timeline". */
const CATEGORIES = ['toplevel', 'gpu', 'devtools.timeline', 'disabled-by-default-devtools.timeline'];

/** Starts a trace of the renderer main thread's readbacks; `stop` ends it and sums them. */
export async function startReadbackTrace(browser: Browser, page: Page): Promise<{ stop(): Promise<ReadbackTrace> }> {
  await browser.startTracing(page, { categories: CATEGORIES });
  return { stop: async () => summarize(await browser.stopTracing()) };
}

function summarize(buffer: Buffer): ReadbackTrace {
  const { traceEvents } = JSON.parse(buffer.toString('utf8')) as { traceEvents: TraceEvent[] };
  const mainThreads = new Set(
    traceEvents
      .filter((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain')
      .map((e) => `${e.pid}:${e.tid}`),
  );
  const onMain = (e: TraceEvent) => e.ph === 'X' && e.dur !== undefined && mainThreads.has(`${e.pid}:${e.tid}`);
  const commits = traceEvents.filter((e) => onMain(e) && e.name === 'Commit');
  const reads = traceEvents.filter((e) => onMain(e) && e.name === 'GLES2::ReadPixels');
  if (mainThreads.size === 0) throw new Error('The trace has no CrRendererMain thread: did the categories change?');
  let readPixelsUs = 0;
  let inCommitUs = 0;
  for (const read of reads) {
    readPixelsUs += read.dur!;
    const inCommit = commits.some(
      (c) => c.pid === read.pid && c.tid === read.tid && c.ts <= read.ts && read.ts + read.dur! <= c.ts + c.dur!,
    );
    if (inCommit) inCommitUs += read.dur!;
  }
  return { readPixelsMs: readPixelsUs / 1000, inCommitMs: inCommitUs / 1000 };
}
