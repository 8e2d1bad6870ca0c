// scripts/serve.mjs: the static server `npm start` and the e2e tests use.

import assert from 'node:assert/strict';
import { mkdirSync, mkdtempSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import http from 'node:http';
import net from 'node:net';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { spawn } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { headersFile } from '../../scripts/headers.mjs';
import { CSP, DEFAULT_PORT, PERMISSIONS_POLICY, hostIsOurs, parseTarget, serve } from '../../scripts/serve.mjs';
import { singleFileCsp } from '../../scripts/single.mjs';
import { UserError } from '../../scripts/util.mjs';

const REPO = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');

let dir;
let root;
let server;

before(async () => {
  dir = mkdtempSync(path.join(tmpdir(), 'finger-mouse-serve-'));
  root = path.join(dir, 'site');
  mkdirSync(path.join(root, 'pkg'), { recursive: true });
  mkdirSync(path.join(root, 'empty'));
  writeFileSync(path.join(root, 'index.html'), '<!doctype html><title>t</title>');
  writeFileSync(path.join(root, 'pkg', 'm.wasm'), Buffer.from([0, 97, 115, 109, 1, 0, 0, 0]));
  writeFileSync(path.join(root, 'pkg', 'm.js'), 'export {};');
  writeFileSync(path.join(root, 'a.mjs'), 'export {};');
  writeFileSync(path.join(root, 'clip.y4m'), 'YUV4MPEG2 W2 H2 F30:1\n');
  writeFileSync(path.join(dir, 'secret.txt'), 'secret');
  symlinkSync(path.join(dir, 'secret.txt'), path.join(root, 'link.txt'));
  server = await serve({ port: 0, root, quiet: true });
});

after(async () => {
  await server?.close();
  rmSync(dir, { recursive: true, force: true });
});

/** A raw request (fetch would normalise `..` away before sending). */
function request(rawPath, method = 'GET', headers = {}) {
  const { port } = new URL(server.url);
  return new Promise((resolve, reject) => {
    const req = http.request({ host: '127.0.0.1', port, path: rawPath, method, headers }, (res) => {
      let body = '';
      res.on('data', (c) => (body += c));
      res.on('end', () => resolve({ status: res.statusCode, headers: res.headers, body }));
    });
    req.on('error', reject);
    req.end();
  });
}

test('binds to 127.0.0.1 and reports its URL', () => {
  assert.match(server.url, /^http:\/\/127\.0\.0\.1:\d+\/$/);
});

test('serves index.html with the security headers', async () => {
  const r = await request('/');
  assert.equal(r.status, 200);
  assert.equal(r.headers['content-type'], 'text/html; charset=utf-8');
  assert.equal(r.headers['content-security-policy'], CSP);
  assert.equal(r.headers['cross-origin-opener-policy'], 'same-origin');
  assert.equal(r.headers['cache-control'], 'no-store');
  assert.equal(r.headers['permissions-policy'], PERMISSIONS_POLICY);
  assert.match(r.headers['permissions-policy'], /(^|, )camera=\(self\)(,|$)/);
  assert.match(r.headers['content-security-policy'], /frame-ancestors 'self'/);
  assert.match(r.body, /<title>t<\/title>/);
});

test('errors carry the security headers too', async () => {
  const r = await request('/missing.js');
  assert.equal(r.status, 404);
  assert.equal(r.headers['content-security-policy'], CSP);
  assert.equal(r.headers['permissions-policy'], PERMISSIONS_POLICY);
});

test('sends the right MIME types', async () => {
  const types = {
    '/pkg/m.wasm': 'application/wasm',
    '/pkg/m.js': 'text/javascript; charset=utf-8',
    '/a.mjs': 'text/javascript; charset=utf-8',
    '/clip.y4m': 'video/x-yuv4mpeg',
  };
  for (const [p, type] of Object.entries(types)) {
    const r = await request(p);
    assert.equal(r.status, 200, p);
    assert.equal(r.headers['content-type'], type, p);
  }
});

test('never serves files outside the root', async () => {
  for (const p of ['/../secret.txt', '/pkg/../../secret.txt', '/%2e%2e/secret.txt', '/..%2fsecret.txt', '/link.txt', '/..\\secret.txt', '/%00']) {
    const r = await request(p);
    assert.ok([400, 404].includes(r.status), `${p} gave ${r.status}`);
    assert.doesNotMatch(r.body, /secret/, p);
  }
});

test('lists no folders and redirects folders to their trailing slash', async () => {
  assert.equal((await request('/empty/')).status, 404);
  const r = await request('/pkg');
  assert.equal(r.status, 301);
  assert.equal(r.headers.location, '/pkg/');
  const q = await request('/pkg?start&init=1,2,3,4');
  assert.equal(q.headers.location, '/pkg/?start&init=1,2,3,4');
  assert.equal((await request('/missing.js')).status, 404);
});

test('no redirect ever leaves this server', async () => {
  // Each of these decodes to a path that names a folder, or would, through
  // an encoded slash or backslash, a doubled slash or a scheme-relative URL.
  const hostile = [
    '/%2Fpkg', '/%2fpkg', '//pkg', '///pkg', '/%5Cpkg', '/%5cpkg', '/\\pkg', '/.%2F%2Fpkg',
    '//evil.example/pkg', '/%2F%2Fevil.example', '/pkg/..//evil.example', '/%252Fpkg',
  ];
  for (const p of hostile) {
    const r = await request(p);
    const location = r.headers.location;
    if (location !== undefined) {
      assert.match(location, /^\/[^/\\]/, `${p} redirected to ${location}`);
      const resolved = new URL(location, server.url);
      assert.equal(resolved.origin, new URL(server.url).origin, `${p} redirected off-site to ${location}`);
    } else {
      assert.ok([400, 404].includes(r.status), `${p} gave ${r.status}`);
    }
  }
});

test('refuses a Host header that is not its own (DNS rebinding)', async () => {
  const r = await request('/', 'GET', { Host: 'attacker.example' });
  assert.equal(r.status, 421);
  assert.doesNotMatch(r.body, /<title>/);
  const port = new URL(server.url).port;
  assert.equal((await request('/', 'GET', { Host: `localhost:${port}` })).status, 200);
});

test('parseTarget keeps the path as sent and refuses what is not a plain path', () => {
  assert.deepEqual(parseTarget('/a%20b/c?x=1#f'), { raw: '/a%20b/c', query: '?x=1', decoded: '/a b/c' });
  assert.deepEqual(parseTarget('/p#frag?no'), { raw: '/p', query: '', decoded: '/p' });
  for (const t of ['pkg', '*', 'http://evil.example/', '//evil', '/a//b', '/%2F', '/%5c', '/%00', '/%E0%A4%A']) {
    assert.equal(parseTarget(t), null, t);
  }
});

test("the static hosts' _headers file carries the same headers", () => {
  const text = headersFile();
  assert.match(text, /^\/\*$/m);
  assert.ok(text.includes(`  Content-Security-Policy: ${CSP}\n`));
  assert.ok(text.includes(`  Permissions-Policy: ${PERMISSIONS_POLICY}\n`));
  assert.ok(text.includes('  Cross-Origin-Opener-Policy: same-origin\n'));
});

test('answers HEAD without a body and refuses other methods', async () => {
  const head = await request('/pkg/m.wasm', 'HEAD');
  assert.equal(head.status, 200);
  assert.equal(head.headers['content-length'], '8');
  assert.equal(head.body, '');
  const post = await request('/', 'POST');
  assert.equal(post.status, 405);
  assert.equal(post.headers.allow, 'GET, HEAD');
});

/** A TCP server on 127.0.0.1:`port` (0: any), or null when that port is taken already. */
async function occupy(port = 0) {
  const blocker = net.createServer();
  try {
    await new Promise((resolve, reject) => {
      blocker.once('error', reject);
      blocker.listen(port, '127.0.0.1', resolve);
    });
  } catch (e) {
    if (e.code === 'EADDRINUSE') return null;
    throw e;
  }
  return { port: blocker.address().port, close: () => new Promise((resolve) => blocker.close(resolve)) };
}

test('a busy port that was asked for is an error that says so (issue 28)', async () => {
  const blocker = await occupy();
  try {
    // A server that listened elsewhere instead is closed, so that the test
    // fails rather than hangs.
    const served = serve({ port: blocker.port, root, quiet: true }).then(async (s) => {
      await s.close();
      return s;
    });
    await assert.rejects(served, (e) => {
      assert.ok(e instanceof UserError, String(e));
      assert.match(e.message, new RegExp(`^port ${blocker.port} is busy: something else listens on 127\\.0\\.0\\.1:${blocker.port}\\. Stop it, or ask for another port`));
      return true;
    });
  } finally {
    await blocker.close();
  }
});

test('only the default port, when busy, falls back to a free one', async () => {
  // Busy, by this test or by something else on the machine.
  const blocker = await occupy(DEFAULT_PORT);
  const other = await serve({ root, quiet: true });
  try {
    assert.notEqual(other.port, DEFAULT_PORT);
    assert.equal((await fetch(other.url)).status, 200);
  } finally {
    await other.close();
    await blocker?.close();
  }
});

/** Runs `node args…` with `env` added; resolves to its exit status and stderr once it exits (or is killed after 10 s). */
function runNode(args, env = {}) {
  return new Promise((resolve) => {
    const child = spawn(process.execPath, args, { cwd: REPO, env: { ...process.env, ...env }, stdio: ['ignore', 'pipe', 'pipe'] });
    let stderr = '';
    child.stderr.on('data', (c) => (stderr += c));
    const timer = setTimeout(() => child.kill(), 10_000);
    child.on('exit', (code) => {
      clearTimeout(timer);
      resolve({ code, stderr });
    });
  });
}

test('npx finger-mouse and npm start refuse a busy --port or PORT rather than serve elsewhere', async () => {
  const blocker = await occupy();
  try {
    const busy = new RegExp(`finger-mouse: error: port ${blocker.port} is busy`);
    const bin = await runNode(['bin/finger-mouse.mjs', '--port', String(blocker.port)]);
    assert.equal(bin.code, 1, bin.stderr);
    assert.match(bin.stderr, busy);
    const env = await runNode(['bin/finger-mouse.mjs'], { PORT: String(blocker.port) });
    assert.equal(env.code, 1, env.stderr);
    assert.match(env.stderr, busy);
    const script = await runNode(['scripts/serve.mjs', root], { PORT: String(blocker.port) });
    assert.equal(script.code, 1, script.stderr);
    assert.match(script.stderr, busy);
  } finally {
    await blocker.close();
  }
});

test('a port-less Host is its own when the port is http\'s default, 80 (issue 28)', () => {
  for (const host of ['127.0.0.1', 'localhost', '[::1]', '127.0.0.1:80', 'localhost:80']) {
    assert.equal(hostIsOurs(host, 80), true, host);
  }
  for (const host of ['127.0.0.1', 'localhost', '127.0.0.1:80', 'attacker.example', 'attacker.example:8080', undefined, '']) {
    assert.equal(hostIsOurs(host, 8080), false, `${host} for 8080`);
  }
  for (const host of ['attacker.example', '127.0.0.2', 'localhost:8080', '127.0.0.1.attacker.example']) {
    assert.equal(hostIsOurs(host, 80), false, `${host} for 80`);
  }
  assert.equal(hostIsOurs('127.0.0.1:8080', 8080), true);
});

test('served on port 80, a request with a port-less Host is answered (where port 80 can be had)', async (t) => {
  let on80;
  try {
    on80 = await serve({ port: 80, root, quiet: true });
  } catch (e) {
    return t.skip(`port 80 cannot be had here: ${e.code ?? e.message}`);
  }
  try {
    const get = (host) =>
      new Promise((resolve, reject) => {
        const req = http.request({ host: '127.0.0.1', port: 80, path: '/', headers: { Host: host } }, (res) => {
          res.resume();
          res.on('end', () => resolve(res.statusCode));
        });
        req.on('error', reject);
        req.end();
      });
    assert.equal(on80.url, 'http://127.0.0.1:80/');
    assert.equal(await get('127.0.0.1'), 200);
    assert.equal(await get('localhost'), 200);
    assert.equal(await get('attacker.example'), 421);
  } finally {
    await on80.close();
  }
});

test('the CSP lets no form be submitted, the server\'s and the one-file page\'s (issue 28)', () => {
  assert.match(CSP, /(^|; )form-action 'none'(;|$)/);
  assert.match(singleFileCsp("'sha256-a'", "'sha256-b'"), /(^|; )form-action 'none'(;|$)/);
  assert.match(headersFile(), /Content-Security-Policy: .*form-action 'none'/);
});
