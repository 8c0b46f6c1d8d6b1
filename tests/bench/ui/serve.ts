/** A static file server for the built pages: each URL prefix maps to a folder. No compression, no caching headers. */

import { createReadStream, statSync } from 'node:fs';
import { createServer } from 'node:http';
import type { AddressInfo } from 'node:net';
import { extname, join, normalize, sep } from 'node:path';

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.json': 'application/json',
  '.ico': 'image/x-icon',
  '.map': 'application/json',
};

export interface StaticServer {
  /** e.g. http://127.0.0.1:43210/ */
  readonly origin: string;
  close(): Promise<void>;
}

/** Serves `routes` ({ '/app/': '/tmp/x/app' }) on 127.0.0.1 at a free port. */
export async function serveFolders(routes: Readonly<Record<string, string>>): Promise<StaticServer> {
  const server = createServer((req, res) => {
    const path = decodeURIComponent((req.url ?? '/').split('?')[0]!);
    const prefix = Object.keys(routes).find((p) => path.startsWith(p));
    const root = prefix && routes[prefix];
    const rest = prefix ? path.slice(prefix.length) : '';
    const file = root ? normalize(join(root, rest === '' || rest.endsWith('/') ? `${rest}index.html` : rest)) : '';
    let size = -1;
    try {
      if (root && (file === root || file.startsWith(root + sep))) size = statSync(file).isFile() ? statSync(file).size : -1;
    } catch {
      size = -1; // no such file: answered with 404 below
    }
    if (size < 0) {
      res.writeHead(404, { 'content-type': 'text/plain' }).end(`not found: ${path}`);
      return;
    }
    res.writeHead(200, {
      'content-type': TYPES[extname(file)] ?? 'application/octet-stream',
      'content-length': size,
      'cache-control': 'no-store',
    });
    createReadStream(file).pipe(res);
  });
  await new Promise<void>((resolve, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', resolve);
  });
  const { port } = server.address() as AddressInfo;
  return {
    origin: `http://127.0.0.1:${port}/`,
    close: () => new Promise<void>((resolve, reject) => server.close((e) => (e ? reject(e) : resolve()))),
  };
}
