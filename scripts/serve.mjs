// A small static file server for dist/, with no dependencies.
//
// Bound to 127.0.0.1 only. Port: PORT, else 8080; when 8080, the default, is
// busy it takes a free one, while a port asked for (PORT, --port) that is
// busy is an error (issue 28: a page bookmarked at that port must not be
// served by something else while this one listens elsewhere). Sends the page's headers (headers.mjs: CSP,
// Permissions-Policy, COOP, …), never caches, never lists folders, and never
// serves a file outside its root (no `..`, no symlinks pointing out).
// Hostile requests are refused before any file is looked at: a path that is
// not a plain absolute path (`//host`, an encoded `/` or `\`, a NUL, an empty
// segment), and a Host header other than this server's own (DNS rebinding).
// A folder's redirect to its trailing slash is built from the path as it was
// sent, so it can only ever point back into this server.
//
//   node scripts/serve.mjs [ROOT]      (ROOT defaults to dist/)
//
// Tests use `serve({ port: 0, root })`, which resolves to `{ url, port, close }`;
// bin/finger-mouse.mjs (`npx finger-mouse`) serves the package's own www/,
// pkg/ and js/ as one site with `serve({ mounts })`.

import { createReadStream } from 'node:fs';
import { realpath, stat } from 'node:fs/promises';
import http from 'node:http';
import path from 'node:path';
import { SECURITY_HEADERS } from './headers.mjs';
import { ROOT, UserError, isEntryPoint, main, say } from './util.mjs';

export const HOST = '127.0.0.1';
export const DEFAULT_PORT = 8080;

export { CSP, PERMISSIONS_POLICY, SECURITY_HEADERS } from './headers.mjs';

export const MIME_TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.wasm': 'application/wasm',
  '.txt': 'text/plain; charset=utf-8',
  '.md': 'text/markdown; charset=utf-8',
  '.ts': 'text/plain; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.jpeg': 'image/jpeg',
  '.gif': 'image/gif',
  '.webp': 'image/webp',
  '.ico': 'image/x-icon',
  '.webm': 'video/webm',
  '.mp4': 'video/mp4',
  '.y4m': 'video/x-yuv4mpeg',
  '.woff2': 'font/woff2',
  '.webmanifest': 'application/manifest+json',
};

function send(res, status, text, extra = {}) {
  res.writeHead(status, { ...SECURITY_HEADERS, 'Content-Type': 'text/plain; charset=utf-8', ...extra });
  res.end(res.req.method === 'HEAD' ? undefined : `${text}\n`);
}

/**
 * The path of a request target, checked: `{ raw, query, decoded }`, or null
 * when it is not a plain absolute path. `raw` keeps the percent-encoding it
 * was sent with; `decoded` is what names the file.
 */
export function parseTarget(target) {
  const q = target.search(/[?#]/);
  const raw = q < 0 ? target : target.slice(0, q);
  const query = q < 0 || target[q] === '#' ? '' : target.slice(q).split('#')[0];
  // Not "//host…" (a scheme-relative URL), no backslash, no encoded '/', '\'
  // or NUL (which would change how the path splits once decoded): so the
  // decoded path has no '/', '\' or NUL that the raw one lacks.
  if (!raw.startsWith('/') || raw.includes('//') || raw.includes('\\')) return null;
  if (/%(2f|5c|00)/i.test(raw)) return null;
  let decoded;
  try {
    decoded = decodeURIComponent(raw);
  } catch {
    return null;
  }
  return { raw, query, decoded };
}

/** The port a browser leaves out of `Host` (the scheme's default: this server speaks http only). */
export const HTTP_PORT = 80;

/**
 * Whether the Host header names this server: 127.0.0.1, localhost or
 * [::1] with its port, or without one when the port is http's default,
 * which browsers leave out (issue 28: with PORT=80 every request was
 * refused with 421).
 */
export function hostIsOurs(host, port) {
  const names = [HOST, 'localhost', '[::1]'];
  return names.some((name) => host === `${name}:${port}` || (port === HTTP_PORT && host === name));
}

/**
 * The mount that serves `pathname` and the path inside it: the longest
 * prefix wins. `{ redirect: true }` when the path names a mount without
 * its trailing slash.
 */
function mountFor(mounts, pathname) {
  for (const m of mounts) {
    if (pathname.startsWith(m.prefix)) return { mount: m, inner: pathname.slice(m.prefix.length - 1) };
    if (`${pathname}/` === m.prefix) return { redirect: true };
  }
  return null;
}

async function handle(mounts, port, req, res) {
  if (req.method !== 'GET' && req.method !== 'HEAD') {
    return send(res, 405, 'method not allowed', { Allow: 'GET, HEAD' });
  }
  if (!hostIsOurs(req.headers.host, port)) return send(res, 421, 'misdirected request: unknown Host');
  const target = parseTarget(req.url);
  if (!target) return send(res, 400, 'bad request');
  // `..` and `.` resolved first, as a browser would, so that a mount is
  // chosen for the path the request really names.
  const pathname = path.posix.normalize(target.decoded);
  // So that relative URLs in dir/index.html resolve inside dir/; built from
  // the path as sent, which parseTarget checked starts with one '/'.
  const moved = () => send(res, 301, 'moved', { Location: `${target.raw}/${target.query}` });
  const found = mountFor(mounts, pathname);
  if (!found) return send(res, 404, 'not found');
  if (found.redirect) return moved();
  const rootReal = found.mount.dir;
  // Resolve against the mount's folder; anything that climbs out is not found.
  const wanted = path.join(rootReal, found.inner);
  let file;
  try {
    file = await realpath(wanted);
  } catch {
    return send(res, 404, 'not found');
  }
  if (file !== rootReal && !file.startsWith(rootReal + path.sep)) return send(res, 404, 'not found');
  let info = await stat(file);
  if (info.isDirectory()) {
    if (!pathname.endsWith('/')) return moved();
    file = path.join(file, 'index.html');
    try {
      file = await realpath(file);
      info = await stat(file);
    } catch {
      return send(res, 404, 'not found'); // no directory listings
    }
    if (!file.startsWith(rootReal + path.sep) || !info.isFile()) return send(res, 404, 'not found');
  } else if (!info.isFile()) {
    return send(res, 404, 'not found');
  }
  const type = MIME_TYPES[path.extname(file).toLowerCase()] ?? 'application/octet-stream';
  res.writeHead(200, { ...SECURITY_HEADERS, 'Content-Type': type, 'Content-Length': info.size });
  if (req.method === 'HEAD') return res.end();
  createReadStream(file)
    .on('error', () => res.destroy())
    .pipe(res);
}

function listen(server, port) {
  return new Promise((resolve, reject) => {
    const onError = (e) => {
      server.off('listening', onListening);
      reject(e);
    };
    const onListening = () => {
      server.off('error', onError);
      resolve(server.address().port);
    };
    server.once('error', onError);
    server.once('listening', onListening);
    server.listen(port, HOST);
  });
}

/**
 * Serves `root` on 127.0.0.1, or a site put together from `mounts`: an
 * object from URL prefix (ending in `/`) to folder, such as
 * `{ '/': 'www', '/pkg/': 'pkg' }` (what `npx finger-mouse` serves from the
 * installed package). `port` 0 takes a free port; left out, 8080, or a free
 * one when 8080 is busy; any other port given that is busy is an error (a
 * UserError saying so). Resolves to `{ url, port, close }`.
 */
export async function serve({ port, root = path.join(ROOT, 'dist'), mounts, quiet = false } = {}) {
  const list = [];
  for (const [prefix, dir] of Object.entries(mounts ?? { '/': root })) {
    if (!prefix.startsWith('/') || !prefix.endsWith('/')) throw new Error(`mount prefix ${prefix} must start and end with /`);
    try {
      list.push({ prefix, dir: await realpath(dir) });
    } catch {
      const hint = mounts ? 'the package is incomplete: reinstall it' : 'run `npm run build` first';
      throw new UserError(`cannot serve ${dir}: it does not exist (${hint})`);
    }
  }
  list.sort((a, b) => b.prefix.length - a.prefix.length);
  let actual;
  const server = http.createServer((req, res) => {
    handle(list, actual, req, res).catch(() => {
      if (!res.headersSent) send(res, 500, 'internal error');
      else res.destroy();
    });
  });
  try {
    actual = await listen(server, port ?? DEFAULT_PORT);
  } catch (e) {
    if (e.code !== 'EADDRINUSE') throw e;
    if (port !== undefined) {
      throw new UserError(
        `port ${port} is busy: something else listens on ${HOST}:${port}. Stop it, or ask for another port (PORT=N or --port N; 0 takes any free port)`,
      );
    }
    actual = await listen(server, 0);
    if (!quiet) say(`port ${DEFAULT_PORT} is busy; using ${actual} instead`);
  }
  const url = `http://${HOST}:${actual}/`;
  const close = () =>
    new Promise((resolve) => {
      server.close(() => resolve());
      server.closeAllConnections();
    });
  return { url, port: actual, close };
}

/** Port from the PORT environment variable; undefined (the default port, which may fall back) without one. */
export function portFromEnv() {
  const raw = process.env.PORT;
  if (raw === undefined || raw === '') return undefined;
  const n = Number(raw);
  if (!Number.isInteger(n) || n < 0 || n > 65535) throw new UserError(`PORT=${raw} is not a port number (0–65535)`);
  return n;
}

/**
 * Serves until SIGINT/SIGTERM, printing the URL: `root` (default dist/), or
 * `mounts` as serve() takes them, on `port` (default: PORT, else 8080 or a
 * free port when 8080 is busy).
 * `describe(url)` is the line printed (default "serving ROOT/ at URL").
 * Resolves to the URL once listening.
 */
export async function serveForever({ root = path.join(ROOT, 'dist'), mounts, port = portFromEnv(), describe } = {}) {
  const { url } = await serve({ port, root, mounts });
  say(describe ? describe(url) : `serving ${path.relative(ROOT, root) || '.'}/ at ${url}`);
  // Exit at once: the OS closes the sockets, and nothing is left to flush.
  const stop = () => process.exit(0);
  process.once('SIGINT', stop);
  process.once('SIGTERM', stop);
  return url;
}

if (isEntryPoint(import.meta.url)) {
  main(() => serveForever(process.argv[2] ? { root: path.resolve(process.argv[2]) } : {}));
}
