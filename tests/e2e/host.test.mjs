// The package on a host page that is not ours (issue 13): tests/e2e/fixtures/
// host.html imports 'finger-mouse' by name through an import map written
// from package.json's exports, under a host's own CSP, and starts
// FingerMouse on a canvas stream of a fingertip at rest (scene 'hold',
// frame 0). The resting tip holds the cursor still, so a dwell clicks where
// it is; `fm.pointer.recenter(x, y)` moves it. Each test checks the exact
// events the page sees, their order and their fields.

import assert from 'node:assert/strict';
import { createHash } from 'node:crypto';
import { readFileSync, statSync } from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { launchChromium, watchPage } from './browser.mjs';
import { ROOT, problems } from './helpers.mjs';

const FIXTURES = path.join(ROOT, 'tests/e2e/fixtures');
const VIEWPORT = { width: 1000, height: 700 };
// Where the cursor starts: the page centre, Pointer::recenter's.
const CENTRE = { x: (VIEWPORT.width - 1) / 2, y: (VIEWPORT.height - 1) / 2 };
// Quick dwells for the tests that are not about the defaults.
const QUICK = { dwell: { timeMs: 300, stableMs: 200, cooldownMs: 0 } };

let server;
let base;
let context;

/**
 * A host's server: the fixture at /, the package as installed at
 * /node_modules/finger-mouse/ (only the files package.json ships), and a
 * CSP a careful host would send: its own scripts, the import map by hash,
 * and 'wasm-unsafe-eval' (docs/package.md, "Content Security Policy").
 */
function hostServer() {
  const pkg = JSON.parse(readFileSync(path.join(ROOT, 'package.json'), 'utf8'));
  const entry = pkg.exports['.'].default.replace(/^\.\//, '');
  const map = JSON.stringify({ imports: { 'finger-mouse': `/node_modules/finger-mouse/${entry}` } });
  const hash = createHash('sha256').update(map).digest('base64');
  const csp = `default-src 'self'; script-src 'self' 'wasm-unsafe-eval' 'sha256-${hash}'; style-src 'self'; media-src 'self' blob: mediastream:; object-src 'none'`;
  const html = readFileSync(path.join(FIXTURES, 'host.html'), 'utf8').replace('<!--IMPORTMAP-->', `<script type="importmap">${map}</script>`);
  const shipped = (rel) => pkg.files.some((f) => (f.endsWith('/') ? rel.startsWith(f) : rel === f));
  const types = { '.js': 'text/javascript', '.css': 'text/css', '.wasm': 'application/wasm', '.html': 'text/html' };
  return http.createServer((req, res) => {
    const url = new URL(req.url, 'http://x').pathname;
    let file = null;
    if (url === '/favicon.ico') {
      res.writeHead(204);
      return res.end();
    }
    if (url === '/') {
      res.writeHead(200, { 'Content-Type': 'text/html; charset=utf-8', 'Content-Security-Policy': csp });
      return res.end(html);
    }
    const rel = url.startsWith('/node_modules/finger-mouse/') ? url.slice('/node_modules/finger-mouse/'.length) : null;
    if (rel !== null && !rel.includes('..') && shipped(rel)) file = path.join(ROOT, rel);
    else if (/^\/host\.(js|css)$/.test(url)) file = path.join(FIXTURES, url.slice(1));
    if (!file || !statSync(file, { throwIfNoEntry: false })?.isFile()) {
      res.writeHead(404);
      return res.end();
    }
    res.writeHead(200, { 'Content-Type': types[path.extname(file)] ?? 'application/octet-stream', 'Content-Security-Policy': csp });
    res.end(readFileSync(file));
  });
}

before(async () => {
  server = hostServer();
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  base = `http://127.0.0.1:${server.address().port}/`;
  context = await launchChromium({ viewport: VIEWPORT });
});

after(async () => {
  await context?.close();
  await new Promise((r) => server?.close(r) ?? r());
});

/**
 * A fresh host page, ready (the package initialised); `html` goes into
 * #stage. Elements are placed by `data-box="x y width height"` (CSS px; the
 * host's CSP allows no style attributes), applied through the CSSOM.
 */
async function host(html = '') {
  const page = await context.newPage();
  const log = watchPage(page);
  await page.goto(base);
  await page.waitForFunction(() => window.hostReady === true);
  await page.evaluate((h) => {
    document.getElementById('stage').innerHTML = h;
    for (const el of document.querySelectorAll('[data-box]')) {
      const [x, y, w, hh] = el.dataset.box.split(' ').map(Number);
      Object.assign(el.style, { left: `${x}px`, top: `${y}px`, width: `${w}px`, height: `${hh}px` });
    }
  }, html);
  const done = async () => {
    await page.evaluate(() => window.fm?.stop());
    assert.deepEqual(problems(log), [], 'the host page logged no errors');
    await page.close();
  };
  return { page, done };
}

/** Starts FingerMouse on the resting stream with `options` (a JS expression), recording its clicks. */
async function start(page, options = '{}') {
  await page.evaluate(`(async () => {
    window.fmClicks = [];
    window.fm = await FingerMouse.start({ stream: restingStream(), ...(${options}) });
    fm.addEventListener('click', (e) => fmClicks.push({ ...e.detail, target: e.detail.target?.id ?? null, element: e.detail.element?.id ?? null }));
  })()`);
}

/** Waits for the controller's `n`-th click (its `click` event), then returns the events the page saw since `from`. */
async function clicks(page, n, timeout = 15000) {
  await page.waitForFunction((k) => window.fmClicks.length >= k, n, { timeout, polling: 50 });
  return page.evaluate(() => fmClicks);
}

/** A box of w × h centred on (x, y), as host() places it. */
const at = (x, y, w = 160, h = 100) => `data-box="${x - w / 2} ${y - h / 2} ${w} ${h}"`;
const centred = (w, h) => at(CENTRE.x, CENTRE.y, w, h);

const pick = (e, keys) => Object.fromEntries(keys.map((k) => [k, e[k]]));
const noMoves = (events) => events.filter((e) => !/move$/.test(e.type));

test('defaults: dwell is on, and a dwell on a button sends the whole mouse sequence with the exact fields', async () => {
  const { page, done } = await host(`<button id="b" class="box" ${centred(160, 100)}>Press</button>`);
  try {
    // No options but the stream: the README's first example.
    await start(page);
    const [c] = await clicks(page, 1);
    assert.equal(c.target, 'b');
    assert.equal(c.action, 'click');
    const all = await page.evaluate(() => events());
    const onButton = noMoves(all).filter((e) => e.target === 'b').map((e) => e.type);
    assert.deepEqual(onButton, [
      'pointerover', 'pointerenter', 'mouseover', 'mouseenter',
      'pointerdown', 'mousedown', 'focus', 'pointerup', 'mouseup', 'click',
    ]);
    // Enter events go to every element newly under the cursor, outermost first.
    assert.deepEqual(all.filter((e) => e.type === 'pointerenter').map((e) => e.target), ['html', 'body', 'stage', 'b']);
    assert.deepEqual(all.filter((e) => e.type === 'mouseenter').map((e) => e.target), ['html', 'body', 'stage', 'b']);
    const by = (type) => all.find((e) => e.type === type && e.target === 'b');
    const common = { fm: true, trusted: false };
    // At the cursor: the page centre, give or take the tracker's noise; the
    // press and its click at the same point (Chromium keeps fractions on
    // pointer events, and truncates them on mouse events and click).
    for (const e of all.filter((e) => e.target === 'b' && e.type !== 'focus')) {
      assert.ok(Math.abs(e.x - CENTRE.x) < 40 && Math.abs(e.y - CENTRE.y) < 40, `${e.type} at (${e.x}, ${e.y})`);
    }
    const down = by('pointerdown');
    for (const t of ['mousedown', 'mouseup', 'click']) assert.deepEqual(pick(by(t), ['x', 'y']), { x: Math.floor(down.x), y: Math.floor(down.y) }, t);
    const pointer = { ...common, cls: 'PointerEvent', pointerId: 1, pointerType: 'mouse', isPrimary: true };
    const keys = Object.keys(pointer);
    assert.deepEqual(pick(by('pointerover'), [...keys, 'button', 'buttons', 'bubbles', 'composed']), { ...pointer, button: -1, buttons: 0, bubbles: true, composed: true });
    assert.deepEqual(pick(by('pointerenter'), [...keys, 'button', 'buttons', 'bubbles']), { ...pointer, button: -1, buttons: 0, bubbles: false });
    assert.deepEqual(pick(by('pointerdown'), [...keys, 'button', 'buttons', 'bubbles', 'composed']), { ...pointer, button: 0, buttons: 1, bubbles: true, composed: true });
    assert.deepEqual(pick(by('pointerup'), [...keys, 'button', 'buttons']), { ...pointer, button: 0, buttons: 0 });
    assert.deepEqual(pick(by('click'), [...keys, 'button', 'buttons', 'detail']), { ...pointer, button: 0, buttons: 0, detail: 1 });
    const mkeys = Object.keys(common);
    assert.deepEqual(pick(by('mouseover'), [...mkeys, 'cls', 'button', 'buttons']), { ...common, cls: 'MouseEvent', button: 0, buttons: 0 });
    assert.deepEqual(pick(by('mousedown'), [...mkeys, 'cls', 'button', 'buttons', 'detail']), { ...common, cls: 'MouseEvent', button: 0, buttons: 1, detail: 1 });
    assert.deepEqual(pick(by('mouseup'), [...mkeys, 'cls', 'button', 'buttons', 'detail']), { ...common, cls: 'MouseEvent', button: 0, buttons: 0, detail: 1 });
    assert.equal(await page.evaluate(() => document.activeElement.id), 'b', 'the button has focus');
    // Moving: pointermove (button −1) and mousemove (button 0), buttons 0.
    const mark = await page.evaluate(() => mark());
    await page.evaluate(({ x, y }) => fm.pointer.recenter(x + 30, y + 10), CENTRE);
    await page.waitForFunction((m) => events(m).some((e) => e.type === 'mousemove'), mark);
    const moves = (await page.evaluate((m) => events(m), mark)).filter((e) => /move$/.test(e.type));
    assert.deepEqual(pick(moves[0], ['type', 'target', 'button', 'buttons', 'pointerType', 'isPrimary', 'fm']), { type: 'pointermove', target: 'b', button: -1, buttons: 0, pointerType: 'mouse', isPrimary: true, fm: true });
    assert.deepEqual(pick(moves[1], ['type', 'target', 'button', 'buttons', 'fm']), { type: 'mousemove', target: 'b', button: 0, buttons: 0, fm: true });
    assert.equal(moves[0].x, Math.fround(CENTRE.x + 30));
    // Leaving: the cursor goes off the button onto the page.
    const left = await page.evaluate(() => mark());
    await page.evaluate(() => fm.pointer.recenter(20, 20));
    await page.waitForFunction((m) => events(m).some((e) => e.type === 'mouseleave'), left);
    const leave = noMoves(await page.evaluate((m) => events(m), left)).map((e) => `${e.type}:${e.target}:${e.related}`);
    assert.deepEqual(leave.slice(0, 6), ['pointerout:b:stage', 'pointerleave:b:stage', 'mouseout:b:stage', 'mouseleave:b:stage', 'pointerover:stage:b', 'mouseover:stage:b']);
  } finally {
    await done();
  }
});
