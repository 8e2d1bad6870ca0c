// `npx finger-mouse` as a person without Rust gets it: `npm pack`, then, in
// a clean folder, `npx ./finger-mouse-VERSION.tgz --port 0` (npx unpacks the
// tarball and runs its bin) with every folder that holds cargo or rustc
// taken off PATH and npm offline. It must print its URL, and the page it
// serves must run the demo in headless Chromium, with the same headers as
// `npm start`'s server.

import assert from 'node:assert/strict';
import { execFileSync, spawn, spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { CSP, PERMISSIONS_POLICY } from '../../scripts/serve.mjs';
import { launchChromium, watchPage } from './browser.mjs';
import { ROOT, problems } from './helpers.mjs';

let dir;
let server;
let url;
let context;
let stdout = '';

/** PATH without any folder that holds a Rust toolchain. */
const pathWithoutRust = () =>
  (process.env.PATH ?? '')
    .split(path.delimiter)
    .filter((d) => d && !['cargo', 'rustc', 'rustup'].some((exe) => existsSync(path.join(d, exe))))
    .join(path.delimiter);

before(async () => {
  dir = mkdtempSync(path.join(tmpdir(), 'finger-mouse-npx-'));
  const env = { ...process.env, npm_config_update_notifier: 'false' };
  const sh = (args, cwd) => execFileSync('npm', args, { cwd, env, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
  // --ignore-scripts: prepack would build again; the build step ran already.
  const packed = JSON.parse(sh(['pack', '--json', '--ignore-scripts', '--pack-destination', dir], ROOT));
  const tarball = `./${packed[0].filename}`;
  // npx's cache in the folder too, so that nothing from an earlier run is used.
  const noRust = { ...env, PATH: pathWithoutRust(), PORT: '', npm_config_cache: path.join(dir, 'npm-cache'), npm_config_offline: 'true' };
  assert.equal(spawnSync('cargo', ['--version'], { env: noRust }).error?.code, 'ENOENT', 'cargo is still on PATH');
  // Its own process group, so that the server npx starts goes with it.
  server = spawn('npx', ['--yes', tarball, '--port', '0'], { cwd: dir, env: noRust, stdio: ['ignore', 'pipe', 'inherit'], detached: true });
  url = await new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`no URL within 30 s; printed: ${stdout}`)), 30000);
    server.stdout.on('data', (chunk) => {
      stdout += chunk;
      const m = stdout.match(/http:\/\/127\.0\.0\.1:\d+\//);
      if (m) {
        clearTimeout(timer);
        resolve(m[0]);
      }
    });
    server.on('exit', (code) => reject(new Error(`npx finger-mouse exited with ${code}; printed: ${stdout}`)));
  });
  context = await launchChromium();
});

after(async () => {
  await context?.close();
  if (server?.exitCode === null) {
    try {
      process.kill(-server.pid, 'SIGTERM');
    } catch {}
  }
  if (dir) rmSync(dir, { recursive: true, force: true });
});

test('npx ./finger-mouse-VERSION.tgz prints the URL of the page it serves', () => {
  assert.match(stdout, /serving the page at http:\/\/127\.0\.0\.1:\d+\//);
});

test('the page it serves runs the demo, with the same headers as npm start', async () => {
  const page = await context.newPage();
  const log = watchPage(page);
  try {
    const response = await page.goto(new URL('?demo', url).href, { waitUntil: 'load' });
    assert.equal(response.status(), 200);
    assert.equal(response.headers()['content-security-policy'], CSP);
    assert.equal(response.headers()['permissions-policy'], PERMISSIONS_POLICY);
    await page.waitForFunction(() => document.querySelector('#st-state')?.textContent === 'tracking', null, { timeout: 20000 });
    const wasm = await page.evaluate(async () => (await fetch('pkg/finger_mouse_bg.wasm')).headers.get('content-type'));
    assert.equal(wasm, 'application/wasm');
    assert.deepEqual(problems(log), []);
  } finally {
    await page.close();
  }
});
