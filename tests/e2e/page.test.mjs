// The built page (dist/) in headless Chromium, served as `npm start` serves it.

import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { fileURLToPath } from 'node:url';
import { CSP, serve } from '../../scripts/serve.mjs';
import { launchChromium, watchPage } from './browser.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const axeSource = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

let server;
let context;

before(async () => {
  server = await serve({ port: 0, root: path.join(ROOT, 'dist'), quiet: true });
  context = await launchChromium();
});

after(async () => {
  await context?.close();
  await server?.close();
});

/** Opens `rel` (relative to the server root) in a new page and waits for it to settle. */
async function open(rel = '') {
  const page = await context.newPage();
  const log = watchPage(page);
  const response = await page.goto(new URL(rel, server.url).href, { waitUntil: 'load' });
  await page.waitForLoadState('networkidle');
  return { page, log, response };
}

const problems = (log, types = ['error']) => [
  ...log.errors.map((e) => `uncaught: ${e}`),
  ...log.console.filter((m) => types.includes(m.type)).map((m) => `console.${m.type}: ${m.text} (${m.location?.url})`),
  ...log.failed.map((f) => `request failed: ${f}`),
];

test('the page loads with no errors', async () => {
  const { page, log, response } = await open();
  assert.equal(response.status(), 200);
  assert.equal(await page.title(), 'finger-mouse');
  assert.ok(await page.locator('h1').isVisible(), 'the page has a visible heading');
  assert.deepEqual(problems(log), []);
  await page.close();
});

test('the page is sent with its Content-Security-Policy and COOP', async () => {
  const { page, response } = await open();
  const headers = response.headers();
  assert.equal(headers['content-security-policy'], CSP);
  assert.equal(headers['cross-origin-opener-policy'], 'same-origin');
  assert.equal(headers['content-type'], 'text/html; charset=utf-8');
  await page.close();
});

test('every request the page makes is same-origin', async () => {
  const { page, log } = await open();
  const origin = new URL(server.url).origin;
  const foreign = log.requests.filter((u) => !/^(data|blob):/.test(u) && new URL(u).origin !== origin);
  assert.deepEqual(foreign, []);
  assert.ok(log.requests.length > 0);
  await page.close();
});

test('the wasm package instantiates in the page, under the CSP', async () => {
  const { page, log } = await open();
  const result = await page.evaluate(async () => {
    const glue = await import(new URL('pkg/finger_mouse.js', location.href).href);
    const wasm = await glue.default();
    return { memory: wasm.memory instanceof WebAssembly.Memory };
  });
  assert.deepEqual(result, { memory: true });
  // wasm-bindgen warns when it has to fall back from instantiateStreaming
  // (e.g. a wrong MIME type); the CSP reports violations as console errors.
  assert.deepEqual(problems(log, ['error', 'warning']), []);
  await page.close();
});

test('axe-core finds no accessibility violations', async () => {
  const { page } = await open();
  // Evaluated through the DevTools protocol, so the page's CSP does not apply.
  await page.evaluate(axeSource);
  const violations = await page.evaluate(async () => {
    const r = await globalThis.axe.run(document, { resultTypes: ['violations'] });
    return r.violations.map((v) => `${v.id}: ${v.help} (${v.nodes.map((n) => n.target.join(' ')).join(', ')})`);
  });
  assert.deepEqual(violations, []);
  await page.close();
});
