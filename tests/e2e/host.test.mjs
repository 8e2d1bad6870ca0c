// The package on a host page that is not ours (issue 13): tests/e2e/fixtures/
// host.html imports 'finger-mouse' by name through an import map written
// from package.json's exports, under a host's own CSP, and starts
// FingerMouse on a canvas stream of a fingertip at rest (scene 'hold',
// frame 0). The resting tip holds the cursor still, so a dwell clicks where
// it is; `fm.pointer.recenter(x, y)` moves it. Each test checks the exact
// events the page sees, their order and their fields.

import assert from 'node:assert/strict';
import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { launchChromium, watchPage, watchWorkers } from './browser.mjs';
import { ROOT, pageServer, problems } from './helpers.mjs';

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
  const scenes = pkg.exports['./scenes'].default.replace(/^\.\//, '');
  const map = JSON.stringify({ imports: { 'finger-mouse': `/node_modules/finger-mouse/${entry}`, 'finger-mouse/scenes': `/node_modules/finger-mouse/${scenes}` } });
  const hash = createHash('sha256').update(map).digest('base64');
  const csp = `default-src 'self'; script-src 'self' 'wasm-unsafe-eval' 'sha256-${hash}'; style-src 'self'; media-src 'self' blob: mediastream:; object-src 'none'`;
  const html = readFileSync(path.join(FIXTURES, 'host.html'), 'utf8').replace('<!--IMPORTMAP-->', `<script type="importmap">${map}</script>`);
  const shipped = (rel) => pkg.files.some((f) => (f.endsWith('/') ? rel.startsWith(f) : rel === f));
  return pageServer(
    (url) => {
      if (url === '/') return { body: html, type: 'text/html; charset=utf-8' };
      const rel = url.startsWith('/node_modules/finger-mouse/') ? url.slice('/node_modules/finger-mouse/'.length) : null;
      if (rel !== null && !rel.includes('..') && shipped(rel)) return path.join(ROOT, rel);
      if (/^\/host\.(js|css)$/.test(url)) return path.join(FIXTURES, url.slice(1));
      return null;
    },
    { 'Content-Security-Policy': csp },
  );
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
  const workers = await watchWorkers(context, page, log);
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
    await page.evaluate(() => {
      window.fm?.stop();
      for (const t of document.querySelectorAll('finger-mouse')) t.stop();
    });
    // Every VideoFrame left unclosed is reported when it is collected.
    await workers.collectGarbage();
    await page.waitForTimeout(200);
    assert.deepEqual(problems(log), [], 'the host page (and its Workers) logged no errors');
    await page.close();
  };
  return { page, done, log, workers };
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
    // At the recentred point, its fraction kept (a float32), give or take
    // the still tip's refined estimate, which the refinement's reach along
    // the move leaves 10⁻⁵–10⁻³ page px from frame to frame (seen in CI up
    // to 0.0017); the refinement stops within 0.01 camera px of its fixed
    // point (`SETTLED`), about 0.04 page px at this gain.
    assert.ok(Math.abs(moves[0].x - Math.fround(CENTRE.x + 30)) < 0.1, `${moves[0].x}`);
    assert.ok(Math.abs(moves[0].x - Math.round(moves[0].x)) > 0.4, `${moves[0].x} keeps its fraction`);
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

/** Moves the cursor to (x, y) and waits for the controller's `n`-th click. */
async function dwellAt(page, x, y, n) {
  await page.evaluate(([px, py]) => fm.pointer.recenter(px, py), [x, y]);
  return (await clicks(page, n))[n - 1];
}

test('focus as a real click moves it: a text field, a focusable ancestor, a label to its control; a link follows, a summary opens', async () => {
  const { page, done } = await host(`
    <input id="text" ${at(150, 100)}>
    <div id="card" tabindex="0" ${at(450, 100)}><span id="inner" class="fill">card text</span></div>
    <label id="lab" for="check" ${at(750, 100)}><span id="labtext" class="fill">Agree</span></label>
    <input id="check" type="checkbox" ${at(750, 600, 20, 20)}>
    <a id="link" href="#followed" ${at(150, 400)}>Follow</a>
    <p id="plain" ${at(450, 400)}>plain text</p>
    <details id="more" ${at(750, 400)}><summary id="sum" class="fill">More</summary>inside</details>`);
  try {
    await start(page, JSON.stringify({ pointer: QUICK }));
    assert.equal((await dwellAt(page, 150, 100, 1)).target, 'text');
    assert.equal(await page.evaluate(() => document.activeElement.id), 'text', 'the text field is focused');
    // A dwell on a span inside a focusable card: the card takes focus.
    const card = await dwellAt(page, 450, 100, 2);
    assert.deepEqual([card.element, card.target], ['inner', 'card']);
    assert.equal(await page.evaluate(() => document.activeElement.id), 'card');
    // The label's text: the browser's label activation toggles and focuses the checkbox.
    const from = await page.evaluate(() => mark());
    const lab = await dwellAt(page, 750, 100, 3);
    assert.equal(lab.target, 'lab');
    await page.waitForFunction(() => document.getElementById('check').checked);
    assert.equal(await page.evaluate(() => document.activeElement.id), 'check');
    const seq = noMoves(await page.evaluate((m) => events(m), from)).filter((e) => /down|up|click|focus|blur|change|input/.test(e.type)).map((e) => `${e.type}:${e.target}`);
    assert.deepEqual(seq, [
      'pointerdown:labtext', 'mousedown:labtext', 'blur:card', 'pointerup:labtext', 'mouseup:labtext', 'click:labtext',
      // The label's activation behaviour (the browser's): the control is
      // focused and clicked, which toggles it.
      'focus:check', 'click:check', 'input:check', 'change:check',
    ]);
    // A link: its default action follows it.
    assert.equal((await dwellAt(page, 150, 400, 4)).target, 'link');
    await page.waitForFunction(() => location.hash === '#followed');
    // A summary: its default action opens the details.
    assert.equal((await dwellAt(page, 750, 390, 5)).target, 'sum');
    await page.waitForFunction(() => document.getElementById('more').open);
    // Plain text is no target: a dwell there does nothing, and focus stays.
    const before = await page.evaluate(() => mark());
    await page.evaluate(() => fm.pointer.recenter(450, 400));
    await page.waitForFunction(() => fm.pointer.state.dwellProgress === 0 && window.fmClicks.length === 5);
    await page.waitForTimeout(1200);
    assert.equal(await page.evaluate(() => fmClicks.length), 5, 'no click on plain text');
    assert.equal(await page.evaluate(() => document.activeElement.id), 'sum', 'focus stays where it was');
    const after = (await page.evaluate((m) => events(m), before)).map((e) => e.type);
    assert.ok(after.includes('pointerover') && !after.includes('pointerdown') && !after.includes('click'), after.join(' '));
  } finally {
    await done();
  }
});

test('shadow DOM: hit testing pierces open shadow roots; the button inside gets the events and focus', async () => {
  const { page, done } = await host(`<div id="widget" ${centred(200, 120)}></div>`);
  try {
    await page.evaluate(() => {
      const root = document.getElementById('widget').attachShadow({ mode: 'open' });
      root.innerHTML = '<div id="wrap"><button id="inside">Inside</button></div>';
      // Through the CSSOM: the host's CSP allows no inline styles.
      Object.assign(root.getElementById('inside').style, { width: '200px', height: '120px' });
      watch(root);
    });
    await start(page, JSON.stringify({ pointer: QUICK }));
    const c = (await clicks(page, 1))[0];
    assert.deepEqual([c.element, c.target], ['inside', 'inside']);
    const seq = noMoves(await page.evaluate(() => events())).filter((e) => e.target === 'inside').map((e) => e.type);
    assert.deepEqual(seq, ['pointerover', 'pointerenter', 'mouseover', 'mouseenter', 'pointerdown', 'mousedown', 'focus', 'pointerup', 'mouseup', 'click']);
    // Enter events on the whole composed chain, the host and its shadow tree included.
    assert.deepEqual((await page.evaluate(() => events())).filter((e) => e.type === 'pointerenter').map((e) => e.target), ['html', 'body', 'stage', 'widget', 'wrap', 'inside']);
    assert.equal(await page.evaluate(() => document.getElementById('widget').shadowRoot.activeElement?.id), 'inside');
  } finally {
    await done();
  }
});

test('targets (a selector, a predicate) and click(detail) replacing the default action', async () => {
  const { page, done } = await host(`
    <div id="tile" class="clickable" ${at(200, 200)}>tile</div>
    <button id="other" ${at(600, 200)}>not a target</button>
    <div id="pred" ${at(200, 500)}>by predicate</div>`);
  try {
    await start(page, `{ pointer: ${JSON.stringify(QUICK)}, targets: '.clickable' }`);
    assert.equal((await dwellAt(page, 200, 200, 1)).target, 'tile');
    // The button is not among the targets: nothing.
    await page.evaluate(() => fm.pointer.recenter(600, 200));
    await page.waitForTimeout(1500);
    assert.equal(await page.evaluate(() => fmClicks.length), 1);
    assert.ok(!(await page.evaluate(() => events())).some((e) => e.target === 'other' && e.type === 'click'));
    await page.evaluate(() => fm.stop());
    // A predicate, and click(detail) instead of the events.
    const from = await page.evaluate(() => mark());
    await start(page, `{ pointer: ${JSON.stringify(QUICK)}, targets: (el) => el.id === 'pred', click: (d) => (window.custom = { x: d.x, y: d.y, target: d.target.id, action: d.action }) }`);
    const c = await dwellAt(page, 200, 500, 1);
    assert.equal(c.target, 'pred');
    const custom = await page.evaluate(() => window.custom);
    assert.deepEqual(pick(custom, ['target', 'action']), { target: 'pred', action: 'click' });
    assert.ok(Math.abs(custom.x - 200) < 20 && Math.abs(custom.y - 500) < 20);
    const sent = (await page.evaluate((m) => events(m), from)).filter((e) => e.target === 'pred').map((e) => e.type);
    assert.ok(sent.includes('pointerover') && !sent.includes('pointerdown') && !sent.includes('click'), `click() replaced the press and click: ${sent.join(' ')}`);
  } finally {
    await done();
  }
});

test('the click window: right click, double click and drag chosen by dwelling on it, each once, with their exact events', async () => {
  const { page, done } = await host(`
    <div id="zone" ${at(500, 450, 700, 300)}>
      <button id="a" ${at(300, 450)}>A</button>
      <button id="b" ${at(700, 450)}>B</button>
    </div>`);
  try {
    await start(page, `{ pointer: ${JSON.stringify(QUICK)}, clickWindow: true }`);
    const centreOf = (sel) => page.evaluate((s) => {
      const r = fm.clickWindow.querySelector(s).getBoundingClientRect();
      return [r.left + r.width / 2, r.top + r.height / 2];
    }, sel);
    let n = 0;
    const choose = async (action) => {
      const [x, y] = await centreOf(`[data-action="${action}"]`);
      const c = await dwellAt(page, x, y, ++n);
      assert.equal(c.action, 'click', 'a dwell on the click window is a plain click');
      assert.equal(await page.evaluate(() => fm.actions.action), action);
      assert.equal(await page.evaluate((a) => fm.clickWindow.querySelector(`[data-action="${a}"]`).getAttribute('aria-pressed'), action), 'true');
    };
    const gesture = async (x, y) => {
      const from = await page.evaluate(() => mark());
      const c = await dwellAt(page, x, y, ++n);
      const ev = noMoves(await page.evaluate((m) => events(m), from)).filter((e) => !/over|out|enter|leave|focus|blur/.test(e.type));
      return { c, ev };
    };
    const fields = (e) => `${e.type}:${e.target}:${e.button}:${e.buttons}:${e.detail}`;

    await choose('right-click');
    const right = await gesture(300, 450);
    assert.equal(right.c.action, 'right-click');
    assert.deepEqual(right.ev.map(fields), ['pointerdown:a:2:2:0', 'mousedown:a:2:2:1', 'contextmenu:a:2:2:0', 'pointerup:a:2:0:0', 'mouseup:a:2:0:1', 'auxclick:a:2:0:1']);
    assert.equal(await page.evaluate(() => fm.actions.action), 'click', 'back to a plain click after one use');

    await choose('double-click');
    const dbl = await gesture(700, 450);
    assert.equal(dbl.c.action, 'double-click');
    assert.deepEqual(dbl.ev.map(fields), [
      'pointerdown:b:0:1:0', 'mousedown:b:0:1:1', 'pointerup:b:0:0:0', 'mouseup:b:0:0:1', 'click:b:0:0:1',
      'pointerdown:b:0:1:0', 'mousedown:b:0:1:2', 'pointerup:b:0:0:0', 'mouseup:b:0:0:2', 'click:b:0:0:2',
      'dblclick:b:0:0:2',
    ]);

    await choose('drag');
    const press = await gesture(300, 450);
    assert.equal(press.c.action, 'press');
    assert.deepEqual(press.ev.map(fields), ['pointerdown:a:0:1:0', 'mousedown:a:0:1:1']);
    assert.equal(await page.evaluate(() => fm.actions.pressed), true);
    // Moving with the button held: buttons 1 on every move.
    const from = await page.evaluate(() => mark());
    const release = await gesture(700, 450);
    assert.equal(release.c.action, 'release');
    // Up to the release: the still tip's estimate may move the cursor a
    // hair after it, with no button held (buttons 0), as a mouse would.
    const sinceMark = await page.evaluate((m) => events(m), from);
    const up = sinceMark.findIndex((e) => e.type === 'pointerup');
    assert.ok(up > 0, 'the release sent a pointerup');
    const moves = sinceMark.slice(0, up).filter((e) => /move$/.test(e.type));
    assert.ok(moves.length >= 2 && moves.every((e) => e.buttons === 1), moves.map(fields).join(' '));
    // Released on B: the click goes to the nearest common ancestor of A and B.
    assert.deepEqual(release.ev.map(fields), ['pointerup:b:0:0:0', 'mouseup:b:0:0:1', 'click:zone:0:0:1']);
    assert.deepEqual(await page.evaluate(() => [fm.actions.pressed, fm.actions.action]), [false, 'click']);
  } finally {
    await done();
  }
});

test('a range slider: a click sets it from the cursor\'s place along it, a drag moves it and commits it on the release', async () => {
  // 0 to 1000 across 800 px, from x = 100 to 900.
  const { page, done } = await host(`<input id="range" type="range" min="0" max="1000" step="10" value="0" ${at(500, 350, 800, 60)}>`);
  try {
    await start(page, `{ pointer: ${JSON.stringify(QUICK)}, clickWindow: true }`);
    const value = () => page.evaluate(() => Number(document.getElementById('range').value));
    const changes = (from) => page.evaluate((m) => events(m).filter((e) => e.type === 'input' || e.type === 'change').map((e) => `${e.type}:${e.fm}`), from);
    // A plain click at x = 300: a quarter of the way (250), an input then a change.
    let from = await page.evaluate(() => mark());
    await dwellAt(page, 300, 350, 1);
    assert.equal(await value(), 250);
    assert.deepEqual(await changes(from), ['input:true', 'change:true']);
    // A drag: pressed at x = 700 (750), released at x = 418 (397.5, snapped to the step of 10: 400).
    const [wx, wy] = await page.evaluate(() => {
      const r = fm.clickWindow.querySelector('[data-action="drag"]').getBoundingClientRect();
      return [r.left + r.width / 2, r.top + r.height / 2];
    });
    await dwellAt(page, wx, wy, 2);
    from = await page.evaluate(() => mark());
    await dwellAt(page, 700, 350, 3);
    assert.equal(await value(), 750, 'the press moves the thumb there');
    assert.deepEqual(await changes(from), ['input:true'], 'no change while held');
    from = await page.evaluate(() => mark());
    await dwellAt(page, 418, 350, 4);
    assert.equal(await value(), 400, 'the moves while held take it along, snapped to the step');
    const after = await changes(from);
    assert.ok(after.length >= 2 && after.slice(0, -1).every((t) => t === 'input:true'), after.join(' '));
    assert.equal(after.at(-1), 'change:true', 'the release commits it');
  } finally {
    await done();
  }
});

test('pause and resume by dwell alone (dwellWhilePaused); a <select> steps through its options', async () => {
  const { page, done } = await host(`
    <button id="resume" ${at(200, 200)}>Resume</button>
    <button id="other" ${at(600, 200)}>Other</button>
    <select id="pick" ${at(400, 500)}><option>one</option><option disabled>two</option><option>three</option></select>`);
  try {
    await start(page, `{ pointer: ${JSON.stringify(QUICK)}, dwellWhilePaused: '#resume' }`);
    await page.evaluate(() => {
      document.getElementById('resume').addEventListener('click', () => fm.resume());
      fm.pause();
    });
    assert.equal(await page.evaluate(() => fm.state), 'paused');
    // Paused: a dwell elsewhere does nothing, and nothing hears of the cursor.
    const from = await page.evaluate(() => mark());
    await page.evaluate(() => fm.pointer.recenter(600, 200));
    await page.waitForTimeout(1200);
    assert.equal(await page.evaluate(() => fmClicks.length), 0);
    assert.deepEqual((await page.evaluate((m) => events(m), from)).filter((e) => e.target === 'other').map((e) => e.type), []);
    // The resume control still takes a dwell.
    const c = await dwellAt(page, 200, 200, 1);
    assert.equal(c.target, 'resume');
    await page.waitForFunction(() => !fm.paused && fm.state !== 'paused');
    // A select: focused, and each dwell steps to the next enabled option.
    const sel = await page.evaluate(() => mark());
    await dwellAt(page, 400, 500, 2);
    assert.deepEqual(await page.evaluate(() => [document.activeElement.id, document.getElementById('pick').value]), ['pick', 'three']);
    assert.deepEqual((await page.evaluate((m) => events(m), sel)).filter((e) => e.type === 'input' || e.type === 'change').map((e) => `${e.type}:${e.target}:${e.fm}`), ['input:pick:true', 'change:pick:true']);
  } finally {
    await done();
  }
});

test('start(): every option checked before the camera opens, abort and failures stop what opened, dispose, messages', async () => {
  const { page, done } = await host();
  try {
    const r = await page.evaluate(async () => {
      // A camera that counts its openings and hands out a stream whose tracks we can see.
      const opened = [];
      navigator.mediaDevices.getUserMedia = async () => {
        const s = restingStream();
        opened.push(s);
        return s;
      };
      const reject = async (options) => {
        try {
          const fm = await FingerMouse.start(options);
          fm.stop();
          return null;
        } catch (e) {
          return { code: e.name === 'FingerMouseError' ? e.code : e.name, message: e.message };
        }
      };
      const out = {};
      out.pointer = await reject({ pointer: { dwel: true } });
      out.tracker = await reject({ tracker: { particles: 0 } });
      out.top = await reject({ dwell: false });
      out.targets = await reject({ targets: '##' });
      out.window = await reject({ clickWindow: { sticky: 'yes' } });
      out.demoKey = await reject({ demo: { scene: '518', stamped: true } });
      out.demoStamp = await reject({ demo: { stamp: 'yes' } });
      out.demoShape = await reject({ demo: 'hold' });
      out.openedAfterBad = opened.length;
      // Aborted before: nothing opens.
      const before = new AbortController();
      before.abort();
      out.abortedBefore = await reject({ signal: before.signal });
      out.openedAfterAbort = opened.length;
      // Aborted while the video starts: the camera opened, and its tracks are stopped.
      const during = new AbortController();
      navigator.mediaDevices.getUserMedia = async () => {
        const s = restingStream();
        opened.push(s);
        queueMicrotask(() => during.abort());
        return s;
      };
      out.abortedDuring = await reject({ signal: during.signal });
      out.tracksAfterAbort = opened.at(-1).getTracks().map((t) => t.readyState);
      // Aborted once running: stop().
      const later = new AbortController();
      const fm = await FingerMouse.start({ signal: later.signal });
      out.running = fm.state;
      later.abort();
      out.afterAbort = [fm.state, opened.at(-1).getTracks().map((t) => t.readyState)];
      // Symbol.dispose stops too.
      const fm2 = await FingerMouse.start({});
      fm2[Symbol.dispose]();
      out.disposed = [fm2.state, opened.at(-1).getTracks().map((t) => t.readyState)];
      // Library messages are neutral, and a host replaces them by code.
      navigator.mediaDevices.getUserMedia = async () => {
        throw new DOMException('no', 'NotAllowedError');
      };
      out.neutral = await reject({});
      out.replaced = await reject({ messages: { 'permission-denied': 'Erlaube die Kamera.' } });
      out.badMessages = await reject({ messages: { 'no-such-code': 'x' } });
      return out;
    });
    assert.equal(r.pointer.code, 'invalid-option');
    assert.match(r.pointer.message, /^pointer: unknown option 'dwel': did you mean 'dwell'\?/);
    assert.equal(r.tracker.code, 'invalid-option');
    assert.match(r.tracker.message, /^tracker: .*particles/);
    assert.match(r.top.message, /^dwell is not an option of FingerMouse\.start\(\): dwell is a pointer option, e\.g\. pointer: \{ dwell: false \}/);
    assert.match(r.targets.message, /^targets = "##" is not a valid CSS selector/);
    assert.match(r.window.message, /^clickWindow: .*sticky/);
    assert.match(r.demoKey.message, /^demo\.stamped is not an option of the demo; they are scene, width, height, seed, stamp/);
    assert.match(r.demoStamp.message, /^demo\.stamp must be true or false/);
    assert.match(r.demoShape.message, /^demo must be true, false or \{ scene, width, height, seed, stamp \}/);
    assert.equal(r.openedAfterBad, 0, 'no bad option opened the camera');
    assert.equal(r.abortedBefore.code, 'AbortError');
    assert.equal(r.openedAfterAbort, 0);
    assert.equal(r.abortedDuring.code, 'AbortError');
    assert.deepEqual(r.tracksAfterAbort, ['ended'], 'the camera opened before the abort is stopped');
    assert.equal(r.running, 'searching');
    assert.deepEqual(r.afterAbort, ['stopped', ['ended']]);
    assert.deepEqual(r.disposed, ['stopped', ['ended']]);
    assert.deepEqual(r.neutral, { code: 'permission-denied', message: 'The browser was not allowed to use the camera.' });
    assert.deepEqual(r.replaced, { code: 'permission-denied', message: 'Erlaube die Kamera.' });
    assert.match(r.badMessages.message, /^messages\.no-such-code is not an error code/);
  } finally {
    await done();
  }
});

test('<finger-mouse>: the tag alone renders the preview, status and controls, operable by keyboard; a dwell clicks, pause and resume by dwell', async () => {
  const { page, done } = await host(`<finger-mouse id="tag" demo="hold" targets="button"></finger-mouse><button id="far" ${at(150, 150)}>far</button>`);
  try {
    const parts = await page.evaluate(() => [...document.getElementById('tag').shadowRoot.querySelectorAll('[part]')].map((e) => `${e.getAttribute('part')}:${e.tagName.toLowerCase()}:${e.getAttribute('role') ?? ''}`));
    assert.deepEqual(parts, ['panel:div:group', 'preview:div:img', 'markers:canvas:', 'status:p:status', 'gesture:p:', 'controls:div:', 'start:button:', 'pause:button:', 'click-window:div:']);
    // Keyboard: Tab reaches the preview, then Start; Enter starts.
    await page.keyboard.press('Tab');
    assert.equal(await page.evaluate(() => document.getElementById('tag').shadowRoot.activeElement?.getAttribute('part')), 'preview');
    // Arrow keys move the element.
    const before = await page.evaluate(() => document.getElementById('tag').getBoundingClientRect().left);
    await page.keyboard.press('ArrowLeft');
    assert.equal(await page.evaluate(() => document.getElementById('tag').getBoundingClientRect().left), before - 10);
    await page.keyboard.press('Tab');
    assert.equal(await page.evaluate(() => document.getElementById('tag').shadowRoot.activeElement?.textContent), 'Start');
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => document.getElementById('tag').controller?.state === 'tracking', null, { timeout: 15000 });
    const s = await page.evaluate(() => {
      const t = document.getElementById('tag');
      const r = t.shadowRoot;
      return { start: r.querySelector('[part=start]').textContent, pause: r.querySelector('[part=pause]').disabled, actions: [...r.querySelectorAll('[part=click-window] button')].map((b) => b.dataset.action), video: r.querySelector('video').videoWidth };
    });
    assert.deepEqual(s, { start: 'Stop', pause: false, actions: ['click', 'double-click', 'right-click', 'drag', 'scroll'], video: 640 });
    await page.waitForFunction(() => document.getElementById('tag').shadowRoot.querySelector('[part=status]').textContent.startsWith('Tracking'));
    // Stop with the mouse: the camera (here the demo) is released.
    await page.evaluate(() => document.getElementById('tag').shadowRoot.querySelector('[part=start]').click());
    assert.deepEqual(await page.evaluate(() => [document.getElementById('tag').controller, document.getElementById('tag').dataset.state]), [null, 'stopped']);
    // Again on the resting tip (the demo's moves), through `options`, started with the keyboard.
    await page.evaluate(() => {
      const t = document.getElementById('tag');
      t.removeAttribute('demo');
      t.options = { stream: restingStream() };
    });
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => document.getElementById('tag').controller?.state === 'tracking', null, { timeout: 15000 });
    // Pause by dwell: the cursor onto the pause button, a dwell there.
    const centre = (part) => page.evaluate((p) => {
      const r = document.getElementById('tag').shadowRoot.querySelector(`[part=${p}]`).getBoundingClientRect();
      return [r.left + r.width / 2, r.top + r.height / 2];
    }, part);
    await page.evaluate(() => {
      const fm = document.getElementById('tag').controller;
      window.fmClicks = [];
      fm.setPointerOptions({ dwell: { timeMs: 300, stableMs: 200, cooldownMs: 0 } });
      fm.addEventListener('click', (e) => fmClicks.push({ target: e.detail.target?.getAttribute('part') ?? e.detail.target?.id }));
    });
    const movePointer = ([x, y]) => page.evaluate(([px, py]) => document.getElementById('tag').controller.pointer.recenter(px, py), [x, y]);
    await movePointer(await centre('pause'));
    await page.waitForFunction(() => document.getElementById('tag').controller.paused, null, { timeout: 15000 });
    assert.equal(await page.evaluate(() => document.getElementById('tag').shadowRoot.querySelector('[part=pause]').getAttribute('aria-pressed')), 'true');
    // Paused: a dwell on another button does nothing; on Resume it resumes.
    await movePointer([150, 150]);
    await page.waitForTimeout(1000);
    assert.deepEqual(await page.evaluate(() => fmClicks), [{ target: 'pause' }]);
    await movePointer(await centre('pause'));
    await page.waitForFunction(() => !document.getElementById('tag').controller.paused, null, { timeout: 15000 });
    assert.deepEqual(await page.evaluate(() => fmClicks), [{ target: 'pause' }, { target: 'pause' }]);
  } finally {
    await done();
  }
});

test('<finger-mouse inline>: laid out by the host, not movable; a slotted overlay over the picture; mirrored, statusText, pause() and resume() from the host', async () => {
  const { page, done } = await host(`<finger-mouse id="tag" inline demo="hold"><canvas id="over" slot="preview"></canvas></finger-mouse>`);
  try {
    const layout = await page.evaluate(() => {
      const t = document.getElementById('tag');
      const preview = t.shadowRoot.querySelector('[part=preview]');
      const p = preview.getBoundingClientRect();
      const o = document.getElementById('over').getBoundingClientRect();
      return { position: getComputedStyle(t).position, tabIndex: preview.tabIndex, role: preview.getAttribute('role'), over: [o.left - p.left, o.top - p.top, o.width - p.width, o.height - p.height] };
    });
    // In the flow, the preview no keyboard stop (nothing to move), the slotted canvas exactly over it.
    assert.deepEqual(layout, { position: 'relative', tabIndex: -1, role: null, over: [0, 0, 0, 0] });
    // Arrow keys and a drag on the preview do not move it.
    const at = () => page.evaluate(() => document.getElementById('tag').getBoundingClientRect().left);
    const before = await at();
    const box = await page.evaluate(() => {
      const r = document.getElementById('tag').shadowRoot.querySelector('[part=preview]').getBoundingClientRect();
      return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
    });
    await page.mouse.move(box.x, box.y);
    await page.mouse.down();
    await page.mouse.move(box.x + 40, box.y + 30);
    await page.mouse.up();
    assert.equal(await at(), before);
    // statusText: the host's own copy, checked; unknown states are refused.
    const refused = await page.evaluate(() => {
      const t = document.getElementById('tag');
      t.statusText = { tracking: 'Following your finger.', idle: 'Not started.' };
      try {
        t.statusText = { trakcing: 'x' };
        return null;
      } catch (e) {
        return e.message;
      }
    });
    assert.match(refused, /statusText\.trakcing: not a state/);
    await page.evaluate(() => document.getElementById('tag').start());
    await page.waitForFunction(() => document.getElementById('tag').shadowRoot.querySelector('[part=status]').textContent === 'Following your finger.', null, { timeout: 15000 });
    // The demo is not mirrored; mirrored = true flips the picture and the pointer, reflected as the attribute.
    const mirror = await page.evaluate(() => {
      const t = document.getElementById('tag');
      const before = [t.mirrored, t.controller.pointer.options.mirror];
      t.mirrored = true;
      const v = t.shadowRoot.querySelector('video');
      return { before, after: [t.hasAttribute('mirrored'), t.controller.pointer.options.mirror, getComputedStyle(v).transform] };
    });
    assert.deepEqual(mirror, { before: [false, false], after: [true, true, 'matrix(-1, 0, 0, 1, 0, 0)'] });
    // pause() and resume() from the host keep the element's button in step.
    const pressed = () => page.evaluate(() => [document.getElementById('tag').paused, document.getElementById('tag').shadowRoot.querySelector('[part=pause]').getAttribute('aria-pressed')]);
    await page.evaluate(() => document.getElementById('tag').pause());
    assert.deepEqual(await pressed(), [true, 'true']);
    await page.evaluate(() => document.getElementById('tag').resume());
    assert.deepEqual(await pressed(), [false, 'false']);
  } finally {
    await done();
  }
});

test('<finger-mouse>: a start() that fails resolves to null and says why in an error event marked starting, with the host\'s copy', async () => {
  const { page, done } = await host('<finger-mouse id="tag"></finger-mouse>');
  try {
    const r = await page.evaluate(async () => {
      const t = document.getElementById('tag');
      const seen = [];
      t.addEventListener('error', (e) => seen.push({ code: e.detail.code, starting: e.detail.starting, message: e.detail.message }));
      t.options = { tracker: { particles: -1 }, messages: { 'invalid-option': 'Our settings are broken.' } };
      const c = await t.start();
      return { c, seen, state: t.dataset.state, status: t.shadowRoot.querySelector('[part=status]').textContent };
    });
    assert.deepEqual(r, { c: null, seen: [{ code: 'invalid-option', starting: true, message: 'Our settings are broken.' }], state: 'error', status: 'Our settings are broken.' });
  } finally {
    await done();
  }
});

/**
 * The resting stream (scene 'hold''s first frame: the red tip at rest,
 * centred at (273, 246) camera px, 32 px) redrawn with a blue disc over it at
 * `window.thumbAt` ({x, y}, camera px; moved by the test) on a skin-coloured
 * thumb from the hand, redrawn at 30 fps: a thumb's tape that the test brings
 * onto the index's to pinch.
 */
const THUMB_STREAM = `(async () => {
  const video = document.createElement('video');
  video.muted = true;
  video.srcObject = restingStream();
  await video.play();
  const canvas = document.createElement('canvas');
  canvas.width = 640;
  canvas.height = 480;
  const ctx = canvas.getContext('2d');
  const stream = canvas.captureStream(30);
  const draw = () => {
    ctx.drawImage(video, 0, 0);
    const t = window.thumbAt;
    // The thumb: skin from the hand to its tip, the tape on the tip.
    ctx.strokeStyle = 'rgb(205, 150, 110)';
    ctx.lineWidth = 26;
    ctx.lineCap = 'round';
    ctx.beginPath();
    ctx.moveTo(330, 360);
    ctx.lineTo(t.x, t.y);
    ctx.stroke();
    ctx.fillStyle = 'rgb(40, 80, 230)';
    ctx.beginPath();
    ctx.arc(t.x, t.y, 14, 0, 2 * Math.PI);
    ctx.fill();
  };
  const timer = setInterval(draw, 1000 / 30);
  stream.getVideoTracks()[0].addEventListener('ended', () => {
    clearInterval(timer);
    for (const track of video.srcObject.getTracks()) track.stop();
  });
  draw();
  return stream;
})()`;

test('<finger-mouse thumb clicks>: two markers ringed in the preview, the pinch shown in words, a pinch clicks a button; clicks changes at once', async () => {
  const { page, done } = await host(`<finger-mouse id="tag" thumb="blue" clicks="pinch" targets="button"></finger-mouse><button id="b" ${centred(300, 200)}>pinch me</button>`);
  try {
    const typed = await page.evaluate(() => {
      const t = document.getElementById('tag');
      const before = [t.thumb, t.clicks, t.gesture];
      t.thumb = 'green';
      const green = t.getAttribute('thumb');
      t.thumb = false;
      const off = [t.hasAttribute('thumb'), t.thumb];
      t.thumb = '';
      const empty = t.thumb;
      t.setAttribute('thumb', 'off');
      const offWord = t.thumb;
      t.thumb = 'blue';
      return { before, green, off, empty, offWord };
    });
    assert.deepEqual(typed, { before: ['blue', 'pinch', 'open'], green: 'green', off: [false, false], empty: 'blue', offWord: false });
    await page.evaluate(`(async () => {
      window.thumbAt = { x: 360, y: 246 };
      window.thumbStream = await ${THUMB_STREAM};
    })()`);
    await page.evaluate(async () => {
      const t = document.getElementById('tag');
      window.seen = { gestures: [], clicks: [], domClicks: 0 };
      t.addEventListener('gesturechange', (e) => seen.gestures.push(e.detail.gesture));
      t.addEventListener('click', (e) => seen.clicks.push({ action: e.detail.action, source: e.detail.source ?? 'dwell', target: e.detail.target?.id || e.detail.target?.getAttribute('part') || null }));
      document.getElementById('b').addEventListener('click', () => seen.domClicks++);
      t.options = { stream: window.thumbStream, pointer: { dwell: { timeMs: 300, stableMs: 200, cooldownMs: 0 } } };
      const fm = await t.start();
      fm.addEventListener('frame', (e) => (window.fmLastFrame = e.detail));
    });
    // Both markers seen: the thumb found by its colour (no box given).
    await page.waitForFunction(() => window.fmLastFrame?.gesture?.thumb, null, { timeout: 15000, polling: 100 });
    const ready = await page.evaluate(() => {
      const t = document.getElementById('tag');
      const d = window.fmLastFrame;
      const tr = t.controller.tracker;
      return {
        gestures: Boolean(t.controller.gestures),
        clicks: t.controller.gestures.options.clicks,
        windowHidden: t.shadowRoot.querySelector('[part=click-window]').hidden,
        thumb: [Math.round(d.gesture.thumb.x), Math.round(d.gesture.thumb.y)],
        tip: Boolean(d.tip),
        // The rings' sizes, as the preview draws them: the Worker's two-marker tracker, through its view.
        worker: t.controller.worker,
        sizes: [tr.indexSize, tr.thumbSize, tr.window.width],
        thumbAt: [Math.round(tr.thumbX), Math.round(tr.thumbY), tr.thumbLost],
      };
    });
    assert.equal(ready.gestures, true);
    // In a Worker (the default here) the view has the markers' sizes and the thumb: the rings are the markers' size, not the fallback's.
    assert.equal(ready.worker, true);
    assert.ok(ready.sizes.every((n) => Number.isFinite(n) && n > 6), `ring sizes ${JSON.stringify(ready.sizes)}`);
    // The index's size is its tape's chord along the line to the thumb (issue 28): at most its window's diagonal.
    assert.ok(ready.sizes[0] <= Math.SQRT2 * ready.sizes[2] + 1e-3, `the index's size ${ready.sizes[0]} against its window ${ready.sizes[2]}`);
    assert.ok(Math.abs(ready.thumbAt[0] - ready.thumb[0]) <= 1 && Math.abs(ready.thumbAt[1] - ready.thumb[1]) <= 1 && ready.thumbAt[2] === false, `thumb ${JSON.stringify(ready.thumbAt)}`);
    assert.equal(ready.clicks, 'pinch');
    // Only a pinch clicks: the click window (what a dwell does) is hidden.
    assert.equal(ready.windowHidden, true);
    assert.ok(Math.abs(ready.thumb[0] - 360) <= 4 && Math.abs(ready.thumb[1] - 246) <= 4, `thumb at ${ready.thumb}`);
    // The preview rings both markers: the index's red and the thumb's blue are drawn on the markers canvas.
    const rings = await page.evaluate(() => {
      const c = document.getElementById('tag').shadowRoot.querySelector('[part=markers]');
      const px = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let red = 0;
      let blue = 0;
      for (let i = 0; i < px.length; i += 4) {
        if (px[i + 3] < 200) continue;
        if (px[i] > 200 && px[i + 1] < 120 && px[i + 2] < 120) red++;
        if (px[i + 2] > 200 && px[i] < 120) blue++;
      }
      return { red, blue, hidden: c.getAttribute('aria-hidden') };
    });
    assert.ok(rings.red > 20 && rings.blue > 20, `rings drawn: ${JSON.stringify(rings)}`);
    assert.equal(rings.hidden, 'true');
    // The dwell does not click (clicks: 'pinch'): the cursor rests on the button for 1.5 s.
    await page.waitForTimeout(1500);
    assert.equal(await page.evaluate(() => seen.domClicks), 0);
    // Pinch: the thumb's tape against the index's (centres 29 px apart, about their size), held, then apart.
    await page.evaluate(() => (window.thumbAt = { x: 302, y: 248 }));
    await page.waitForFunction(() => document.getElementById('tag').gesture === 'pinched', null, { timeout: 10000, polling: 20 });
    const during = await page.evaluate(() => {
      const t = document.getElementById('tag');
      const g = t.shadowRoot.querySelector('[part=gesture]');
      return { data: t.dataset.gesture, text: g.textContent, hidden: g.hidden, aria: g.getAttribute('aria-hidden') };
    });
    assert.deepEqual(during, { data: 'pinched', text: 'Pinched: open to click, move to drag.', hidden: false, aria: 'true' });
    // Opened at once (a quick pinch): a click on the button under the cursor.
    await page.evaluate(() => (window.thumbAt = { x: 360, y: 246 }));
    await page.waitForFunction(() => seen.domClicks === 1 && document.getElementById('tag').gesture === 'open', null, { timeout: 10000, polling: 20 });
    const after = await page.evaluate(() => ({ clicks: seen.clicks, gestures: seen.gestures, gestureHidden: document.getElementById('tag').shadowRoot.querySelector('[part=gesture]').hidden }));
    assert.deepEqual(after.clicks, [{ action: 'click', source: 'pinch', target: 'b' }]);
    assert.equal(after.gestures.at(-1), 'open');
    assert.ok(after.gestures.includes('pinched'), `gestures: ${after.gestures}`);
    assert.equal(after.gestureHidden, true);
    // A pinch held still is ready to scroll: the status says so once it has held (the live region); opened unmoved, it still clicks, as a mouse button held and let go does.
    const clicksBefore = await page.evaluate(() => seen.clicks.length);
    await page.evaluate(() => (window.thumbAt = { x: 302, y: 248 }));
    await page.waitForFunction(() => document.getElementById('tag').shadowRoot.querySelector('[part=status]').textContent.endsWith('Held: move up or down to scroll, sideways to drag, open to click.'), null, { timeout: 10000 });
    assert.equal(await page.evaluate(() => document.getElementById('tag').dataset.gesture), 'held');
    await page.evaluate(() => (window.thumbAt = { x: 360, y: 246 }));
    await page.waitForFunction(() => seen.domClicks === 2 && document.getElementById('tag').gesture === 'open', null, { timeout: 10000, polling: 20 });
    assert.deepEqual(await page.evaluate((n) => seen.clicks.slice(n), clicksBefore), [{ action: 'click', source: 'pinch', target: 'b' }]);
    assert.ok(await page.evaluate(() => seen.gestures.includes('held')));
    // Paused by a pinch on Pause, it resumes by a dwell on Resume, as the
    // status says, though only a pinch clicks: the element lets the dwell
    // through while paused ('both'), and it is 'pinch' again on resuming.
    const pauseAt = (dx) => page.evaluate((d) => {
      const t = document.getElementById('tag');
      const r = t.shadowRoot.querySelector('[part=pause]').getBoundingClientRect();
      t.controller.pointer.recenter(r.left + r.width / 2 + d, r.top + r.height / 2);
    }, dx);
    await pauseAt(0);
    await page.waitForTimeout(300);
    await page.evaluate(() => (window.thumbAt = { x: 302, y: 248 }));
    await page.waitForFunction(() => document.getElementById('tag').gesture === 'pinched', null, { timeout: 10000, polling: 20 });
    await page.evaluate(() => (window.thumbAt = { x: 360, y: 246 }));
    await page.waitForFunction(() => document.getElementById('tag').paused, null, { timeout: 10000, polling: 20 });
    const paused = await page.evaluate(() => {
      const t = document.getElementById('tag');
      return { clicks: t.controller.gestures.options.clicks, attr: t.clicks, windowHidden: t.shadowRoot.querySelector('[part=click-window]').hidden, last: seen.clicks.at(-1) };
    });
    assert.deepEqual(paused, { clicks: 'both', attr: 'pinch', windowHidden: true, last: { action: 'click', source: 'pinch', target: 'pause' } });
    // (The dwell at the spot was spent while only a pinch clicked: the cursor moves a little on Resume, as a hand does.)
    await pauseAt(8);
    await page.waitForFunction(() => !document.getElementById('tag').paused, null, { timeout: 10000, polling: 20 });
    assert.deepEqual(await page.evaluate(() => [document.getElementById('tag').controller.gestures.options.clicks, seen.clicks.at(-1).source]), ['pinch', 'dwell']);
    // Back on the button for what follows.
    await page.evaluate(([x, y]) => document.getElementById('tag').controller.pointer.recenter(x, y), [CENTRE.x, CENTRE.y]);
    // clicks = 'both' while running: the gestures take it at once, the click window is back, and a dwell clicks again.
    const both = await page.evaluate(() => {
      const t = document.getElementById('tag');
      t.clicks = 'both';
      return [t.controller.gestures.options.clicks, t.shadowRoot.querySelector('[part=click-window]').hidden];
    });
    assert.deepEqual(both, ['both', false]);
    // (The dwell that 'pinch' dropped has been spent: the cursor moves on the button for a new one.)
    await page.evaluate(([x, y]) => document.getElementById('tag').controller.pointer.recenter(x, y), [CENTRE.x + 60, CENTRE.y]);
    await page.waitForFunction(() => seen.domClicks >= 3, null, { timeout: 10000 });
    assert.equal(await page.evaluate(() => seen.clicks.filter((c) => c.target === 'b').at(-1).source), 'dwell');
  } finally {
    await done();
  }
});

test('the default targets are what a mouse user can click: no negative tabindex, no onclick but the element\'s own', async () => {
  const { page, done } = await host(`
    <main id="main" tabindex="-1" ${at(300, 350, 500, 500)}>a page's main, focusable by script only</main>
    <div id="neg" tabindex="-1" ${at(800, 200)}>scripted focus only</div>
    <div id="own" ${at(800, 500)}>its own click handler</div>`);
  try {
    // A click handler on the body (as many pages have, for analytics or to
    // close menus) and one on #own itself, set through the DOM (the host's
    // CSP runs no inline handlers).
    await page.evaluate(() => {
      document.body.onclick = () => {};
      document.getElementById('own').onclick = () => (window.ownClicked = true);
    });
    await start(page, JSON.stringify({ pointer: QUICK }));
    for (const [x, y] of [[300, 350], [800, 200]]) {
      await page.evaluate(([px, py]) => fm.pointer.recenter(px, py), [x, y]);
      await page.waitForTimeout(1200);
    }
    assert.equal(await page.evaluate(() => fmClicks.length), 0, 'no dwell acts on a tabindex=-1 element or under the body\'s handler');
    const c = await dwellAt(page, 800, 500, 1);
    assert.deepEqual([c.target, c.element], ['own', 'own']);
    assert.equal(await page.evaluate(() => window.ownClicked), true);
  } finally {
    await done();
  }
});

test('confirm: a guarded target acts on the second dwell on it; the first arms it and a dwell elsewhere disarms it', async () => {
  const { page, done } = await host(`
    <form id="form"><input id="name" ${at(200, 150)}><button id="send" ${at(200, 450)}>Send</button></form>
    <button id="other" ${at(700, 450)}>Other</button>`);
  try {
    await page.evaluate(() => {
      window.submits = 0;
      document.getElementById('form').addEventListener('submit', (e) => {
        e.preventDefault();
        window.submits++;
      });
    });
    await start(page, `{ pointer: ${JSON.stringify(QUICK)}, confirm: 'form button' }`);
    await page.evaluate(() => {
      window.fmConfirms = [];
      fm.addEventListener('confirm', (e) => fmConfirms.push(e.detail.target.id));
    });
    const confirms = (k) => page.waitForFunction((n) => window.fmConfirms.length >= n, k, { timeout: 15000, polling: 50 });
    const away = async () => {
      await page.evaluate(() => fm.pointer.recenter(450, 650));
      await page.waitForTimeout(400);
    };
    // The first dwell on Send arms it: no click, no submit, the cursor says so.
    await page.evaluate(() => fm.pointer.recenter(200, 450));
    await confirms(1);
    assert.deepEqual(await page.evaluate(() => [fmClicks.length, window.submits, fm.actions.armed !== undefined]), [0, 0, true]);
    await page.waitForFunction(() => document.querySelector('.fm-cursor').dataset.action === 'confirm');
    assert.ok(!(await page.evaluate(() => events())).some((e) => e.target === 'send' && e.type === 'pointerdown'), 'nothing pressed');
    // Away (a plain spot: no dwell there) and back: the second dwell on it submits, once.
    await away();
    const c = await dwellAt(page, 200, 450, 1);
    assert.deepEqual([c.target, c.action], ['send', 'click']);
    await page.waitForFunction(() => window.submits === 1);
    assert.equal(await page.evaluate(() => fm.actions.armed), undefined);
    // Armed again, then a dwell on another target: that one acts, and Send is disarmed.
    await away();
    await page.evaluate(() => fm.pointer.recenter(200, 450));
    await confirms(2);
    assert.equal((await dwellAt(page, 700, 450, 2)).target, 'other');
    assert.equal(await page.evaluate(() => fm.actions.armed), undefined, 'a dwell elsewhere disarms');
    await page.evaluate(() => fm.pointer.recenter(200, 450));
    await confirms(3);
    assert.deepEqual(await page.evaluate(() => [fmClicks.length, window.submits]), [2, 1], 'the next dwell on Send arms it again');
    // An ordinary target is not guarded: the text field acts at once.
    await away();
    assert.equal((await dwellAt(page, 200, 150, 3)).target, 'name');
    assert.deepEqual(await page.evaluate(() => fmConfirms), ['send', 'send', 'send']);
  } finally {
    await done();
  }
});

test('stopping while starting releases the camera: <finger-mouse> removed during the permission prompt, FingerMouse aborted or on a stream that never plays', async () => {
  const { page, done } = await host('');
  try {
    const out = await page.evaluate(async () => {
      const wait = (ms) => new Promise((r) => setTimeout(r, ms));
      // A camera whose permission prompt takes 600 ms; every stream it gave is kept.
      const given = [];
      navigator.mediaDevices.getUserMedia = () => new Promise((r) => setTimeout(() => {
        const s = restingStream();
        given.push(s);
        r(s);
      }, 600));
      const live = () => given.flatMap((s) => s.getTracks()).filter((t) => t.readyState === 'live').length;
      const r = {};
      // 1. The tag, removed while the prompt is up.
      const el = document.createElement('finger-mouse');
      document.body.append(el);
      const errors = [];
      el.addEventListener('error', (e) => errors.push(e.detail.code));
      const started = el.start();
      await wait(150);
      el.remove();
      r.elementResult = await started;
      await wait(300);
      r.elementLive = live();
      r.elementController = el.controller;
      r.elementErrors = errors;
      r.elementStatus = el.shadowRoot?.querySelector('[part~=status]')?.textContent ?? null;
      // 2. stop() on the tag while starting, then a start that runs.
      const el2 = document.createElement('finger-mouse');
      el2.setAttribute('inline', '');
      document.body.append(el2);
      const s2 = el2.start();
      await wait(100);
      el2.stop();
      r.stopResult = await s2;
      r.stopLive = live();
      // 3. FingerMouse.start aborted while its camera is opening.
      const ac = new AbortController();
      const p = FingerMouse.start({ signal: ac.signal, cursor: false });
      setTimeout(() => ac.abort(new Error('aborted by the host')), 100);
      r.aborted = await p.then(() => 'resolved', (e) => e.message);
      await wait(700);
      r.abortedLive = live();
      // 4. A stream that never gives a frame (a canvas captured at 0 fps, never drawn):
      //    start() fails after startTimeoutMs, and a signal aborted meanwhile ends the wait at once.
      const mute = () => document.createElement('canvas').captureStream(0);
      let t0 = performance.now();
      r.never = await FingerMouse.start({ stream: mute(), cursor: false, startTimeoutMs: 800 }).then(() => 'resolved', (e) => `${e.code}: ${e.message}`);
      r.neverMs = performance.now() - t0;
      const ac2 = new AbortController();
      t0 = performance.now();
      setTimeout(() => ac2.abort(new Error('gave up')), 200);
      r.neverAborted = await FingerMouse.start({ stream: mute(), cursor: false, signal: ac2.signal }).then(() => 'resolved', (e) => e.message);
      r.neverAbortedMs = performance.now() - t0;
      // 5. The camera of its own that never plays: its track is stopped too.
      navigator.mediaDevices.getUserMedia = async () => {
        const s = mute();
        given.push(s);
        return s;
      };
      r.ownNever = await FingerMouse.start({ cursor: false, startTimeoutMs: 500 }).then(() => 'resolved', (e) => e.code);
      r.ownNeverLive = live();
      return r;
    });
    assert.equal(out.elementResult, null);
    assert.equal(out.elementLive, 0, 'no live camera track after the tag was removed during the prompt');
    assert.equal(out.elementController, null);
    assert.deepEqual(out.elementErrors, [], 'a stop is no error');
    assert.equal(out.stopResult, null);
    assert.equal(out.stopLive, 0);
    assert.equal(out.aborted, 'aborted by the host');
    assert.equal(out.abortedLive, 0, 'the stream that came after the abort was stopped');
    assert.match(out.never, /^camera-busy: The video source gave no picture within 0.8 s/);
    assert.ok(out.neverMs >= 750 && out.neverMs < 3000, `gave up after ${out.neverMs} ms`);
    assert.equal(out.neverAborted, 'gave up');
    assert.ok(out.neverAbortedMs < 1000, `the abort ended the wait at once (${out.neverAbortedMs} ms)`);
    assert.equal(out.ownNever, 'camera-busy');
    assert.equal(out.ownNeverLive, 0, 'the camera of its own that never played was stopped');
  } finally {
    await done();
  }
});

test('every VideoFrame is closed: start and stop in a Worker, again and again, leave none to the garbage collector', { timeout: 120_000 }, async () => {
  const { page, done, log, workers } = await host('');
  try {
    // A moving tip, so that the Worker searches, tracks and reads regions,
    // stopped at different points of its work; collected after each.
    for (let k = 0; k < 10; k++) {
      const worker = await page.evaluate(async (ms) => {
        const stream = movingStream();
        const fm = await FingerMouse.start({ stream, cursor: false, worker: true });
        await new Promise((r) => setTimeout(r, ms));
        fm.stop();
        stream.stop();
        return fm.worker;
      }, 200 + ((k * 397) % 1400));
      assert.equal(worker, true);
      await workers.collectGarbage();
    }
    await page.waitForTimeout(500);
    await workers.collectGarbage();
    await page.waitForTimeout(500);
    assert.deepEqual(problems(log), []);
  } finally {
    await done();
  }
});
