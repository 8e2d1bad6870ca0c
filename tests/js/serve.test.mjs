// scripts/serve.mjs: the static server `npm start` and the e2e tests use.

import assert from 'node:assert/strict';
import { mkdirSync, mkdtempSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import http from 'node:http';
import net from 'node:net';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { headersFile } from '../../scripts/headers.mjs';
import { CSP, PERMISSIONS_POLICY, parseTarget, serve } from '../../scripts/serve.mjs';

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

test('falls back to a free port when the asked-for one is busy', async () => {
  const blocker = net.createServer();
  await new Promise((resolve) => blocker.listen(0, '127.0.0.1', resolve));
  const busy = blocker.address().port;
  const other = await serve({ port: busy, root, quiet: true });
  try {
    assert.notEqual(other.port, busy);
    assert.equal((await fetch(other.url)).status, 200);
  } finally {
    await other.close();
    await new Promise((resolve) => blocker.close(resolve));
  }
});
