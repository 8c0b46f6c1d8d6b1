/**
 * The page's side of the data worker: each request as a job with a promise of its result, progress callbacks and
 * cancel. See ./protocol.ts for what each message means.
 */

import type { ColumnSpec, OutputSpec } from './forms';
import type { GuessDefaults } from './guess';
import type { TableLayout } from './layout';
import type { PlotOptions } from './plots';
import type {
  ConvertedMessage,
  DataRequest,
  DataResponse,
  LayoutMessage,
  LoadedMessage,
  PlotsMessage,
  ProgressMessage,
} from './protocol';
import type { RefusalMode } from './table';

/** What the client needs of a Worker (a Worker is one; tests pass an in-process stand-in). */
export interface DataWorkerLike {
  postMessage(message: DataRequest, transfer: Transferable[]): void;
  addEventListener(type: 'message', listener: (event: MessageEvent<DataResponse>) => void): void;
  removeEventListener(type: 'message', listener: (event: MessageEvent<DataResponse>) => void): void;
}

/** The reason a job's promise is rejected when it was cancelled (by cancel() or dispose()). */
export class DataJobCancelled extends Error {
  override readonly name = 'DataJobCancelled';
  constructor() {
    super('Cancelled.');
  }
}

export interface DataJob<T> {
  readonly job: number;
  /** The result; rejects with DataJobCancelled, or with a RangeError whose message is for the user. */
  readonly result: Promise<T>;
  cancel(): void;
}

export interface JobCallbacks {
  onProgress?(progress: ProgressMessage): void;
}

export interface LoadOptions extends JobCallbacks {
  readonly onRefused: RefusalMode;
  readonly defaults: GuessDefaults;
  readonly spec?: ColumnSpec;
  readonly layout?: TableLayout;
  /** The layout and the guess, as soon as the first lines are read (before the rows). */
  onLayout?(layout: LayoutMessage): void;
}

export interface DataClient {
  load(source: Blob | string, options: LoadOptions): DataJob<LoadedMessage>;
  /** The last table again, with other columns. */
  columns(spec: ColumnSpec, onRefused: RefusalMode, callbacks?: JobCallbacks): DataJob<LoadedMessage>;
  convert(output: OutputSpec, callbacks?: JobCallbacks): DataJob<ConvertedMessage>;
  plots(options: PlotOptions, callbacks?: JobCallbacks): DataJob<PlotsMessage>;
  /** Stops listening; jobs not yet ended reject with DataJobCancelled. The caller terminates the worker. */
  dispose(): void;
}

/** The data worker, as Vite bundles it (a separate chunk, loaded when this is called). */
export function startDataWorker(): Worker {
  return new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' });
}

interface Pending {
  readonly expect: DataResponse['type'];
  resolve(message: DataResponse): void;
  reject(error: Error): void;
  onProgress?: ((progress: ProgressMessage) => void) | undefined;
  onLayout?: ((layout: LayoutMessage) => void) | undefined;
}

export function createDataClient(worker: DataWorkerLike): DataClient {
  let nextJob = 1;
  const pending = new Map<number, Pending>();

  const listener = (event: MessageEvent<DataResponse>): void => {
    const message = event.data;
    const entry = pending.get(message.job);
    if (!entry) return;
    switch (message.type) {
      case 'progress':
        entry.onProgress?.(message);
        return;
      case 'layout':
        entry.onLayout?.(message);
        return;
      case 'cancelled':
        pending.delete(message.job);
        entry.reject(new DataJobCancelled());
        return;
      case 'failed':
        pending.delete(message.job);
        entry.reject(new RangeError(message.message));
        return;
    }
    pending.delete(message.job);
    if (message.type === entry.expect) entry.resolve(message);
    else entry.reject(new Error(`The data worker answered job ${message.job} with '${message.type}' instead of '${entry.expect}'.`));
  };
  worker.addEventListener('message', listener);

  function start<T extends DataResponse>(
    expect: T['type'],
    request: (job: number) => DataRequest,
    callbacks: JobCallbacks & { onLayout?: (layout: LayoutMessage) => void } = {},
  ): DataJob<T> {
    const job = nextJob++;
    const result = new Promise<T>((resolve, reject) => {
      pending.set(job, {
        expect,
        resolve: resolve as (message: DataResponse) => void,
        reject,
        onProgress: callbacks.onProgress?.bind(callbacks),
        onLayout: callbacks.onLayout?.bind(callbacks),
      });
    });
    worker.postMessage(request(job), []);
    return { job, result, cancel: () => worker.postMessage({ type: 'cancel', job }, []) };
  }

  return {
    load: (source, options) =>
      start<LoadedMessage>(
        'loaded',
        (job) => ({
          type: 'load',
          job,
          source,
          onRefused: options.onRefused,
          defaults: options.defaults,
          ...(options.spec ? { spec: options.spec } : {}),
          ...(options.layout ? { layout: options.layout } : {}),
        }),
        options,
      ),
    columns: (spec, onRefused, callbacks) => start<LoadedMessage>('loaded', (job) => ({ type: 'columns', job, spec, onRefused }), callbacks),
    convert: (output, callbacks) => start<ConvertedMessage>('converted', (job) => ({ type: 'convert', job, output }), callbacks),
    plots: (options, callbacks) => start<PlotsMessage>('plots', (job) => ({ type: 'plots', job, options }), callbacks),
    dispose: () => {
      worker.removeEventListener('message', listener);
      for (const [job, entry] of pending) {
        worker.postMessage({ type: 'cancel', job }, []);
        entry.reject(new DataJobCancelled());
      }
      pending.clear();
    },
  };
}
