/**
 * Specification of the data worker (src/data/host.ts, the worker minus `self`; src/data/client.ts, the page's side),
 * run in process: the messages of a load, re-reading with other columns, converting, plots, cancel and failures.
 */

import { describe, expect, it, vi } from 'vitest';
import { DataJobCancelled, createDataClient, type DataWorkerLike } from '../../../src/data/client';
import { csvText } from '../../../src/data/convert';
import type { ColumnSpec, OutputSpec } from '../../../src/data/forms';
import { READ_CHUNK_BYTES, createDataHost } from '../../../src/data/host';
import type { DataRequest, DataResponse, LoadedMessage } from '../../../src/data/protocol';

vi.setConfig({ testTimeout: 60_000 });

const DEFAULTS = { sequence: 'xyz', units: 'deg' } as const;
const FILE = ['# a small log', 'time,qw,qx,qy,qz', '0,1,0,0,0', '0.5,0.7071067811865476,0,0,0.7071067811865476', '1,0,0,0,1', ''].join('\n');
const EULER: OutputSpec = { form: 'euler', sequence: 'ZYX', units: 'deg', matrixMeaning: 'active', quatSigns: 'asRead', unwrap: false };

/** A host whose replies are collected, with their transfer lists. */
function harness() {
  const messages: DataResponse[] = [];
  const transfers: Transferable[][] = [];
  let onMessage: (message: DataResponse) => void = () => {};
  const host = createDataHost((message, transfer) => {
    messages.push(message);
    transfers.push(transfer);
    onMessage(message);
  });
  return {
    host,
    messages,
    transfers,
    of: (job: number) => messages.filter((m) => m.job === job),
    types: (job: number) => messages.filter((m) => m.job === job && m.type !== 'progress').map((m) => m.type),
    onMessage: (fn: (message: DataResponse) => void) => (onMessage = fn),
    send: async (request: DataRequest) => {
      host.handle(request);
      await host.idle();
    },
  };
}

const loaded = (messages: readonly DataResponse[]): LoadedMessage => messages.find((m): m is LoadedMessage => m.type === 'loaded')!;

/** A file of n rows of rotations about z by 0.001 rad steps, with time. */
function bigFile(n: number): string {
  const lines = ['t,qw,qx,qy,qz'];
  for (let i = 0; i < n; i++) lines.push(`${i * 0.01},${Math.cos(i * 0.0005)},0,0,${Math.sin(i * 0.0005)}`);
  return `${lines.join('\n')}\n`;
}

describe('loading', () => {
  it.each<[string, Blob | string]>([
    ['a File (a Blob)', new Blob([FILE])],
    ['pasted text', FILE],
  ])('%s: the layout and guess, then the rotations, transferred', async (_, source) => {
    const h = harness();
    await h.send({ type: 'load', job: 1, source, onRefused: 'skip', defaults: DEFAULTS });
    expect(h.types(1)).toEqual(['layout', 'loaded']);
    const layout = h.of(1)[0]!;
    expect(layout).toMatchObject({ type: 'layout', layout: { delimiter: ',', headerLine: 2, columnCount: 5 }, guess: { spec: { form: 'quat-wxyz', columns: [1, 2, 3, 4], timeColumn: 0 } } });
    const result = loaded(h.messages);
    expect(result.summaryText).toBe('3 rows read, 0 refused.');
    expect(result.timeName).toBe('time');
    expect([...result.time!]).toEqual([0, 0.5, 1]);
    expect([...result.quaternions]).toEqual([1, 0, 0, 0, Math.SQRT1_2, 0, 0, Math.SQRT1_2, 0, 0, 0, 1]);
    expect([...result.lines]).toEqual([3, 4, 5]);
    const transfer = h.transfers[h.messages.indexOf(result)]!;
    expect(transfer).toEqual(expect.arrayContaining([result.time!.buffer, result.quaternions.buffer, result.lines.buffer]));
  });

  it('lists bad rows with their lines, or stops at the first', async () => {
    const text = 'qw,qx,qy,qz\n1,0,0,0\n0,0,0,0\n1,0,x,0\n0,1,0,0\n';
    const h = harness();
    await h.send({ type: 'load', job: 1, source: text, onRefused: 'skip', defaults: DEFAULTS });
    expect(loaded(h.messages).summary.refused.map((r) => r.line)).toEqual([3, 4]);
    expect(loaded(h.messages).summaryText).toMatch(/^2 rows read, 2 refused\./);
    await h.send({ type: 'load', job: 2, source: text, onRefused: 'stop', defaults: DEFAULTS });
    expect(loaded(h.of(2)).summaryText).toMatch(/^1 row read, 1 refused\. Stopped at line 3: The quaternion is zero/);
  });

  it('reads a file of many chunks, reporting progress with rows per second', async () => {
    const n = 120_000;
    const text = bigFile(n);
    expect(text.length).toBeGreaterThan(2 * READ_CHUNK_BYTES);
    const h = harness();
    await h.send({ type: 'load', job: 1, source: new Blob([text]), onRefused: 'skip', defaults: DEFAULTS });
    const result = loaded(h.messages);
    expect(result.summary.rowCount).toBe(n);
    expect(result.time![n - 1]).toBe((n - 1) * 0.01);
    expect(result.quaternions[4 * (n - 1) + 3]).toBe(Math.sin((n - 1) * 0.0005));
    const progress = h.messages.filter((m) => m.type === 'progress');
    expect(progress.length).toBeGreaterThan(0);
    for (const p of progress) {
      expect(p.fraction).toBeGreaterThanOrEqual(0);
      expect(p.fraction).toBeLessThanOrEqual(1);
      expect(p.rowsPerSecond).toBeGreaterThanOrEqual(0);
    }
    expect(progress.at(-1)).toMatchObject({ stage: 'columns', rowsDone: n, fraction: 1 });
  });

  it('fails with the reason when there is nothing to read, or the columns do not fit', async () => {
    const h = harness();
    await h.send({ type: 'load', job: 1, source: '# only a comment\n', onRefused: 'skip', defaults: DEFAULTS });
    expect(h.of(1)).toEqual([{ type: 'failed', job: 1, message: 'There are no rows of numbers here: only blank lines and # comments.' }]);
    const spec: ColumnSpec = { form: 'matrix', columns: [0, 1, 2, 3, 4, 5, 6, 7, 8], timeColumn: null, sequence: 'xyz', units: 'deg', matrixMeaning: 'active' };
    await h.send({ type: 'load', job: 2, source: FILE, onRefused: 'skip', defaults: DEFAULTS, spec });
    expect(h.types(2)).toEqual(['layout', 'failed']);
    expect(h.of(2).at(-1)).toMatchObject({ message: 'This form needs 9 columns, but the file has 5.' });
  });
});

describe('after loading', () => {
  it('reads the same table with other columns (x, y, z, w), without the file', async () => {
    const h = harness();
    await h.send({ type: 'load', job: 1, source: FILE, onRefused: 'skip', defaults: DEFAULTS });
    const spec: ColumnSpec = { form: 'quat-xyzw', columns: [1, 2, 3, 4], timeColumn: 0, sequence: 'xyz', units: 'deg', matrixMeaning: 'active' };
    await h.send({ type: 'columns', job: 2, spec, onRefused: 'skip' });
    const result = loaded(h.of(2));
    expect(result.spec).toEqual(spec);
    // (x, y, z, w) = (1, 0, 0, 0) is the half turn about x: w, x, y, z = 0, 1, 0, 0.
    expect([...result.quaternions.subarray(0, 4)]).toEqual([0, 1, 0, 0]);
    expect(result.readMs).toBe(0);
  });

  it('converts to CSV: the same text as csvText, with the time column under its name', async () => {
    const h = harness();
    await h.send({ type: 'load', job: 1, source: FILE, onRefused: 'skip', defaults: DEFAULTS });
    await h.send({ type: 'convert', job: 2, output: EULER });
    const converted = h.of(2).find((m) => m.type === 'converted');
    expect(converted).toBeDefined();
    if (converted?.type !== 'converted') return;
    const text = await converted.csv.text();
    const result = loaded(h.messages);
    expect(text).toBe(csvText({ rowCount: 3, time: result.time, quaternions: result.quaternions, lines: result.lines }, EULER, 'time'));
    expect(text.split('\n').slice(0, 3)).toEqual(['time,ZYX_1_z_deg,ZYX_2_y_deg,ZYX_3_x_deg', '0,0,0,0', '0.5,90,0,0']);
    expect(converted.csv.type).toBe('text/csv');
    expect(converted.byteLength).toBe(new TextEncoder().encode(text).length);
  });

  it('gives the plot curves, transferred', async () => {
    const h = harness();
    await h.send({ type: 'load', job: 1, source: FILE, onRefused: 'skip', defaults: DEFAULTS });
    await h.send({ type: 'plots', job: 2, options: { sequence: 'xyz', units: 'deg' } });
    const plots = h.of(2).find((m) => m.type === 'plots');
    if (plots?.type !== 'plots') throw new Error('no plots');
    expect([...plots.plots.x]).toEqual([0, 0.5, 1]);
    expect(plots.plots.speed[1]).toBeCloseTo(180, 12);
    expect(h.transfers[h.messages.indexOf(plots)]).toHaveLength(9);
  });

  it('without data, converting and plotting fail with a reason', async () => {
    const h = harness();
    await h.send({ type: 'convert', job: 1, output: EULER });
    await h.send({ type: 'plots', job: 2, options: { sequence: 'xyz', units: 'deg' } });
    expect(h.messages).toEqual([
      { type: 'failed', job: 1, message: 'There is no data yet: open a file or paste text first.' },
      { type: 'failed', job: 2, message: 'There is no data yet: open a file or paste text first.' },
    ]);
  });
});

describe('cancel', () => {
  it('stops a running load at the next chunk, and keeps the data loaded before', async () => {
    const h = harness();
    await h.send({ type: 'load', job: 1, source: FILE, onRefused: 'skip', defaults: DEFAULTS });
    h.onMessage((m) => {
      if (m.job === 2 && m.type === 'progress') h.host.handle({ type: 'cancel', job: 2 });
    });
    await h.send({ type: 'load', job: 2, source: new Blob([bigFile(150_000)]), onRefused: 'skip', defaults: DEFAULTS });
    expect(h.types(2)).toEqual(['layout', 'cancelled']);
    await h.send({ type: 'convert', job: 3, output: EULER });
    const converted = h.of(3).find((m) => m.type === 'converted');
    expect(converted).toMatchObject({ rowCount: 3 });
  });

  it('of a queued job: it never starts', async () => {
    const h = harness();
    h.host.handle({ type: 'load', job: 1, source: FILE, onRefused: 'skip', defaults: DEFAULTS });
    h.host.handle({ type: 'convert', job: 2, output: EULER });
    h.host.handle({ type: 'cancel', job: 2 });
    await h.host.idle();
    expect(h.types(2)).toEqual(['cancelled']);
  });

  it('of an unknown or ended job is ignored', async () => {
    const h = harness();
    await h.send({ type: 'load', job: 1, source: FILE, onRefused: 'skip', defaults: DEFAULTS });
    const count = h.messages.length;
    await h.send({ type: 'cancel', job: 1 });
    expect(h.messages).toHaveLength(count);
  });
});

describe('the client', () => {
  /** A client wired to an in-process host, as a Worker would wire them. */
  function connected() {
    const listeners = new Set<(event: MessageEvent<DataResponse>) => void>();
    const host = createDataHost((message) => {
      for (const l of listeners) l({ data: message } as MessageEvent<DataResponse>);
    });
    const worker: DataWorkerLike = {
      postMessage: (message) => queueMicrotask(() => host.handle(message)),
      addEventListener: (_, l) => listeners.add(l),
      removeEventListener: (_, l) => listeners.delete(l),
    };
    return { client: createDataClient(worker), listeners };
  }

  it('loads with the layout and progress on the way, then converts', async () => {
    const { client } = connected();
    const onLayout = vi.fn();
    const onProgress = vi.fn();
    const result = await client.load(FILE, { onRefused: 'skip', defaults: DEFAULTS, onLayout, onProgress }).result;
    expect(result.summaryText).toBe('3 rows read, 0 refused.');
    expect(onLayout).toHaveBeenCalledOnce();
    expect(onLayout.mock.calls[0]![0]).toMatchObject({ type: 'layout', guess: { spec: { form: 'quat-wxyz' } } });
    expect(onProgress).toHaveBeenCalled();
    const converted = await client.convert(EULER).result;
    expect((await converted.csv.text()).split('\n')[1]).toBe('0,0,0,0');
    const plots = await client.plots({ sequence: 'ZYX', units: 'rad' }).result;
    expect(plots.plots.euler[0][1]).toBeCloseTo(Math.PI / 2, 15);
  });

  it('rejects with a RangeError carrying the reason, or DataJobCancelled', async () => {
    const { client } = connected();
    await expect(client.load('', { onRefused: 'skip', defaults: DEFAULTS }).result).rejects.toThrow(new RangeError('There are no rows of numbers here: only blank lines and # comments.'));
    const job = client.load(bigFile(150_000), { onRefused: 'skip', defaults: DEFAULTS, onProgress: () => job.cancel() });
    await expect(job.result).rejects.toBeInstanceOf(DataJobCancelled);
  });

  it('dispose stops listening and rejects what is pending', async () => {
    const { client, listeners } = connected();
    const job = client.load(FILE, { onRefused: 'skip', defaults: DEFAULTS });
    client.dispose();
    await expect(job.result).rejects.toBeInstanceOf(DataJobCancelled);
    expect(listeners.size).toBe(0);
  });
});
