/**
 * The data worker: ./host.ts on the worker's own global scope. The page starts it with
 *   new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' })
 * and talks to it with the messages of ./protocol.ts (or through ./client.ts).
 */

import { createDataHost } from './host';
import type { DataRequest, DataResponse } from './protocol';

/** The part of DedicatedWorkerGlobalScope used here (the project's types are the DOM's, not the WebWorker lib's). */
interface WorkerScope {
  postMessage(message: DataResponse, transfer: Transferable[]): void;
  addEventListener(type: 'message', listener: (event: MessageEvent<DataRequest>) => void): void;
}

const scope = self as unknown as WorkerScope;
const host = createDataHost((message, transfer) => scope.postMessage(message, transfer));
scope.addEventListener('message', (event) => host.handle(event.data));
