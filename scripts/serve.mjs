#!/usr/bin/env node
// Tiny static file server for the built site (no dependencies).
//
//   node scripts/serve.mjs [--root DIR] [--base /sub/path/] [--port N] [--csp] [--log]
//
//   --root DIR    folder to serve (default: dist/ of the repo; relative paths
//                 are taken from the current directory)
//   --base PATH   serve the site under this URL path, e.g. /course/4ws/ (default /);
//                 anything outside it is 404, as on a host where the site lives
//                 in a sub-folder
//   --port N      port (default: $PORT, else the first free port from 8080;
//                 0 lets the system choose)
//   --csp         send the strict Content-Security-Policy the page must work under:
//                 default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'
//   --log         print one line per request
//
// Listens on 127.0.0.1 only and prints
//   fourws: serving dist/ at http://127.0.0.1:PORT/
import { createServer } from 'node:http';
import { createReadStream, existsSync, statSync } from 'node:fs';
import { dirname, extname, join, normalize, relative, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

const repoRoot = resolve(dirname(fileURLToPath(import.meta.url)), '..');

export const STRICT_CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.htm': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.webmanifest': 'application/manifest+json; charset=utf-8',
  '.txt': 'text/plain; charset=utf-8',
  '.md': 'text/markdown; charset=utf-8',
  '.csv': 'text/csv; charset=utf-8',
  '.xml': 'application/xml; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.jpeg': 'image/jpeg',
  '.gif': 'image/gif',
  '.webp': 'image/webp',
  '.avif': 'image/avif',
  '.ico': 'image/x-icon',
  '.woff': 'font/woff',
  '.woff2': 'font/woff2',
  '.ttf': 'font/ttf',
  '.otf': 'font/otf',
  '.pdf': 'application/pdf',
  '.mp4': 'video/mp4',
  '.webm': 'video/webm',
};

function usage(msg) {
  if (msg) console.error(`fourws: ${msg}`);
  console.error('usage: node scripts/serve.mjs [--root DIR] [--base /sub/path/] [--port N] [--csp] [--log]');
  process.exit(2);
}

function parseArgs(argv) {
  const opts = { root: join(repoRoot, 'dist'), base: '/', port: undefined, csp: false, log: false };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    const value = () => {
      const v = a.includes('=') ? a.slice(a.indexOf('=') + 1) : argv[++i];
      if (v === undefined) usage(`${a} needs a value`);
      return v;
    };
    const name = a.split('=')[0];
    if (name === '--root') opts.root = resolve(value());
    else if (name === '--base') opts.base = value();
    else if (name === '--port') opts.port = value();
    else if (name === '--csp') opts.csp = true;
    else if (name === '--log') opts.log = true;
    else if (name === '--help' || name === '-h') usage();
    else usage(`unknown argument ${a}`);
  }
  let base = opts.base.trim();
  if (!base.startsWith('/')) base = `/${base}`;
  if (!base.endsWith('/')) base = `${base}/`;
  opts.base = base.replace(/\/{2,}/g, '/');
  return opts;
}

/** Map a URL pathname to a file below root, or a redirect / error. */
function lookup(root, base, pathname) {
  if (pathname === base.slice(0, -1) && base !== '/') return { redirect: base };
  if (!pathname.startsWith(base)) return { status: 404 };
  let rel;
  try {
    rel = decodeURIComponent(pathname.slice(base.length));
  } catch {
    return { status: 400 };
  }
  if (rel.includes('\0')) return { status: 400 };
  const file = normalize(join(root, rel));
  if (file !== root && !file.startsWith(root + sep)) return { status: 403 };
  let st;
  try {
    st = statSync(file);
  } catch {
    return { status: 404 };
  }
  if (st.isDirectory()) {
    if (!pathname.endsWith('/')) return { redirect: `${pathname}/` };
    const index = join(file, 'index.html');
    if (!existsSync(index)) return { status: 404 };
    return { file: index, size: statSync(index).size };
  }
  if (!st.isFile()) return { status: 404 };
  return { file, size: st.size };
}

export function createStaticServer({ root, base = '/', csp = false, log = false }) {
  const absRoot = resolve(root);
  return createServer((req, res) => {
    const started = Date.now();
    const done = (status) => {
      if (log) console.log(`${req.method} ${req.url} ${status} ${Date.now() - started}ms`);
    };
    res.setHeader('X-Content-Type-Options', 'nosniff');
    res.setHeader('Cache-Control', 'no-store');
    if (csp) res.setHeader('Content-Security-Policy', STRICT_CSP);
    if (req.method !== 'GET' && req.method !== 'HEAD') {
      res.writeHead(405, { Allow: 'GET, HEAD', 'Content-Type': 'text/plain; charset=utf-8' });
      res.end('method not allowed\n');
      return done(405);
    }
    let url;
    try {
      url = new URL(req.url, 'http://127.0.0.1');
    } catch {
      res.writeHead(400).end();
      return done(400);
    }
    const hit = lookup(absRoot, base, url.pathname);
    if (hit.redirect) {
      res.writeHead(301, { Location: hit.redirect + url.search });
      res.end();
      return done(301);
    }
    if (hit.status) {
      res.writeHead(hit.status, { 'Content-Type': 'text/plain; charset=utf-8' });
      res.end(`${hit.status} ${url.pathname}\n`);
      return done(hit.status);
    }
    const type = MIME[extname(hit.file).toLowerCase()] ?? 'application/octet-stream';
    res.writeHead(200, { 'Content-Type': type, 'Content-Length': hit.size });
    if (req.method === 'HEAD') {
      res.end();
      return done(200);
    }
    const stream = createReadStream(hit.file);
    stream.on('error', () => res.destroy());
    stream.pipe(res);
    res.on('finish', () => done(200));
  });
}

function listen(server, port) {
  return new Promise((resolvePort, reject) => {
    const onError = (err) => {
      server.off('listening', onListening);
      reject(err);
    };
    const onListening = () => {
      server.off('error', onError);
      resolvePort(server.address().port);
    };
    server.once('error', onError);
    server.once('listening', onListening);
    server.listen(port, '127.0.0.1');
  });
}

async function main() {
  const opts = parseArgs(process.argv.slice(2));
  if (!existsSync(opts.root) || !statSync(opts.root).isDirectory()) {
    console.error(`fourws: ERROR: ${opts.root} is not a folder (run npm run build first)`);
    process.exit(1);
  }
  const server = createStaticServer(opts);
  const requested = opts.port ?? process.env.PORT;
  let port;
  if (requested !== undefined && requested !== '') {
    const n = Number(requested);
    if (!Number.isInteger(n) || n < 0 || n > 65535) usage(`bad port "${requested}"`);
    try {
      port = await listen(server, n);
    } catch (err) {
      console.error(`fourws: ERROR: cannot listen on 127.0.0.1:${n}: ${err.code ?? err.message}`);
      process.exit(1);
    }
  } else {
    for (let n = 8080; n < 8180 && port === undefined; n++) {
      try {
        port = await listen(server, n);
      } catch (err) {
        if (err.code !== 'EADDRINUSE') {
          console.error(`fourws: ERROR: cannot listen on 127.0.0.1:${n}: ${err.code ?? err.message}`);
          process.exit(1);
        }
      }
    }
    if (port === undefined) {
      console.error('fourws: ERROR: no free port in 8080-8179 on 127.0.0.1 (set PORT=...)');
      process.exit(1);
    }
  }
  const shown = relative(process.cwd(), opts.root) || '.';
  const label = shown.startsWith('..') ? opts.root : shown;
  console.log(`fourws: serving ${label}${label.endsWith('/') ? '' : '/'} at http://127.0.0.1:${port}${opts.base}${opts.csp ? ' (strict CSP)' : ''}`);
  const stop = () => {
    server.close(() => process.exit(0));
    server.closeAllConnections?.();
    setTimeout(() => process.exit(0), 1000).unref();
  };
  process.on('SIGINT', stop);
  process.on('SIGTERM', stop);
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  main();
}
