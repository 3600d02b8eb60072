#!/usr/bin/env node
// Tiny static file server for the symdyn page (www/). No dependencies.
//
//   node scripts/serve.mjs [port] [root]      port from argv, else $PORT, else 8080; 0 = any free port
//   SYMDYN_SERVE_READY_FILE=F                 once listening, write the URL to F (scripts/start.sh waits on it)
//
// Tests start it in-process:
//   import { startServer } from './scripts/serve.mjs';
//   const { url, close } = await startServer({ port: 0 });
//
// Listens on 127.0.0.1 only. Serves files under root (default: www/ next to this script's parent),
// directory requests get index.html, correct MIME types (application/wasm for .wasm, needed by
// WebAssembly.instantiateStreaming), no caching so a rebuilt pkg/ is picked up at once.

import { createServer } from 'node:http';
import { createReadStream, promises as fs } from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const HERE = path.dirname(fileURLToPath(import.meta.url));
export const DEFAULT_ROOT = path.resolve(HERE, '..', 'www');

export const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.htm': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.wasm': 'application/wasm',
  '.ts': 'text/plain; charset=utf-8',
  '.txt': 'text/plain; charset=utf-8',
  '.md': 'text/plain; charset=utf-8',
  '.urdf': 'application/xml; charset=utf-8',
  '.xml': 'application/xml; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.jpeg': 'image/jpeg',
  '.gif': 'image/gif',
  '.ico': 'image/x-icon',
  '.woff': 'font/woff',
  '.woff2': 'font/woff2',
  '.ttf': 'font/ttf',
  '.otf': 'font/otf',
};

export function mimeType(file) {
  return MIME[path.extname(file).toLowerCase()] || 'application/octet-stream';
}

function send(res, status, text) {
  res.writeHead(status, { 'Content-Type': 'text/plain; charset=utf-8', 'Cache-Control': 'no-store' });
  res.end(text);
}

/**
 * Start the server. Resolves once listening.
 * @param {{port?: number, host?: string, root?: string, quiet?: boolean}} [opts]
 * @returns {Promise<{server: import('node:http').Server, url: string, port: number, close: () => Promise<void>}>}
 */
export function startServer(opts = {}) {
  const root = path.resolve(opts.root ?? DEFAULT_ROOT);
  const host = opts.host ?? '127.0.0.1';
  const port = Number(opts.port ?? 8080);

  const server = createServer(async (req, res) => {
    try {
      if (req.method !== 'GET' && req.method !== 'HEAD') {
        res.setHeader('Allow', 'GET, HEAD');
        return send(res, 405, 'method not allowed\n');
      }
      let rel;
      try {
        rel = decodeURIComponent(new URL(req.url, 'http://x').pathname);
      } catch {
        return send(res, 400, 'bad request\n');
      }
      if (rel.includes('\0')) return send(res, 400, 'bad request\n');
      let file = path.resolve(root, '.' + path.posix.normalize('/' + rel));
      if (file !== root && !file.startsWith(root + path.sep)) return send(res, 403, 'forbidden\n');
      let st;
      try {
        st = await fs.stat(file);
        if (st.isDirectory()) {
          if (!rel.endsWith('/')) {
            res.writeHead(301, { Location: rel + '/' });
            return res.end();
          }
          file = path.join(file, 'index.html');
          st = await fs.stat(file);
        }
      } catch {
        return send(res, 404, 'not found\n');
      }
      if (!st.isFile()) return send(res, 404, 'not found\n');
      res.writeHead(200, {
        'Content-Type': mimeType(file),
        'Content-Length': st.size,
        'Cache-Control': 'no-cache',
        'X-Content-Type-Options': 'nosniff',
      });
      if (req.method === 'HEAD') return res.end();
      createReadStream(file).on('error', () => res.destroy()).pipe(res);
    } catch (e) {
      if (!res.headersSent) send(res, 500, 'internal error\n');
      else res.destroy();
    }
  });

  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => {
      server.off('error', reject);
      const actual = server.address().port;
      const url = `http://${host}:${actual}/`;
      resolve({
        server,
        url,
        port: actual,
        close: () =>
          new Promise((r) => {
            server.closeAllConnections?.();
            server.close(() => r());
          }),
      });
    });
  });
}

const isMain = process.argv[1] && import.meta.url === pathToFileURL(path.resolve(process.argv[1])).href;
if (isMain) {
  const argPort = process.argv[2];
  const port = argPort !== undefined ? Number(argPort) : Number(process.env.PORT ?? 8080);
  if (!Number.isInteger(port) || port < 0 || port > 65535) {
    console.error(`serve.mjs: bad port ${JSON.stringify(argPort ?? process.env.PORT)}`);
    process.exit(2);
  }
  const root = process.argv[3] ?? DEFAULT_ROOT;
  startServer({ port, root })
    .then(async ({ url }) => {
      console.log(`symdyn page: serving ${root} at ${url}`);
      const ready = process.env.SYMDYN_SERVE_READY_FILE;
      if (ready) await fs.writeFile(ready, url + '\n');
    })
    .catch((e) => {
      console.error(`serve.mjs: ${e.message}`);
      process.exit(1);
    });
}
