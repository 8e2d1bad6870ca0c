// The on-screen keyboard typed by dwell (issue 29): through the fake
// camera, a clip's fingertip dwells on an <input>, then on the keyboard's
// keys and suggestions to type "you are", then does the same in a
// <textarea> and a contenteditable; each ends with exactly the phrase and
// gets keydown, beforeinput, input, keyup for every press, in order.
//
// A first session reads where the test page shows each field and, once a
// field has the focus, the keyboard's keys and suggestion slots (the
// layout is the same at this viewport every time); which slot offers each
// word comes from the same WordList in Node. The clip is then rendered
// for those places (`finger-mouse synth --path`, absolute mapping: the
// camera's picture is the page), and a second session plays it: nothing
// calls the keyboard's API, the tip travels over the keys and dwells.
// Dwell is turned on only while the clip's first frames play (read off its
// frame stamp), so that the typing starts with the clip, whenever the
// tracker started.

import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { launchChromium, watchPage } from './browser.mjs';
import { ROOT, pageServer, pathClip, problems, recordFrames } from './helpers.mjs';

const VIEWPORT = { width: 800, height: 600 };
const CAMERA = { width: 352, height: 240 };
const PHRASE = 'you are';
/** The clip's frames: a stroke to each place, then the rest there. */
const MOVE = 15;
const REST = 45;
/** The wandering at the start (the tracker starts on it; no dwell clicks there). */
const IDLE = [[520, 200], [700, 200], [520, 200], [700, 200], [600, 200]];
const DWELL = { timeMs: 600, cooldownMs: 300, stableMs: 200 };

const PAGE = `<!doctype html><html lang="en"><meta charset="utf-8"><title>keyboard</title>
<style>
  body { margin: 0; font: 18px system-ui, sans-serif; }
  .f { position: absolute; box-sizing: border-box; font: inherit; border: 2px solid #333; }
</style>
<input id="input" class="f" aria-label="input" style="left: 40px; top: 20px; width: 300px; height: 44px">
<textarea id="textarea" class="f" aria-label="textarea" style="left: 400px; top: 20px; width: 300px; height: 70px"></textarea>
<div id="editable" class="f" contenteditable aria-label="editable" style="left: 40px; top: 100px; width: 300px; height: 50px"></div>
<input id="low" class="f" aria-label="low" style="left: 400px; top: 530px; width: 300px; height: 44px">
<video muted playsinline style="position: absolute; left: 0; top: 0; width: 2px; height: 2px"></video>
<script type="module">
  window.__events = { input: [], textarea: [], editable: [] };
  for (const id of Object.keys(window.__events)) {
    for (const type of ['keydown', 'beforeinput', 'input', 'keyup']) {
      document.getElementById(id).addEventListener(type, (e) => window.__events[id].push({ type, key: e.key, inputType: e.inputType, data: e.data }));
    }
  }
  const { default: init, FingerMouse } = await import('/js/index.js');
  await init();
  window.__start = async (o) => {
    const fm = await FingerMouse.start({ video: document.querySelector('video'), ...o });
    fm.addEventListener('frame', (e) => dispatchEvent(new CustomEvent('fingermouse:frame', { detail: e.detail })));
    window.__fm = fm;
  };
  window.__ready = true;
</script></html>`;

let server;
let base;
let tmp;

before(async () => {
  tmp = mkdtempSync(path.join(tmpdir(), 'finger-mouse-keyboard-'));
  server = pageServer((url) => {
    if (url === '/') return { body: PAGE, type: 'text/html' };
    if (/^\/(js|pkg|words)\/[\w./-]+$/.test(url) && !url.includes('..')) return path.join(ROOT, url);
    return null;
  });
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  base = `http://127.0.0.1:${server.address().port}/`;
});

after(async () => {
  await new Promise((r) => server?.close(r) ?? r());
  if (tmp) rmSync(tmp, { recursive: true, force: true });
});

/** A clip of the tip visiting `points` ([[x, y], frames, hold], page px) through the CLI, at the camera's size; its file. */
const renderClip = (name, points) =>
  pathClip(path.join(tmp, `${name}.y4m`), points.map(([[x, y], frames, hold]) => ({ at: { x, y }, frames, hold })), { camera: CAMERA, viewport: VIEWPORT, stamp: true });

/** The page on a fake camera playing `clip`, FingerMouse started with the keyboard and absolute mapping, dwell off. */
async function open(clip, extra = {}) {
  const context = await launchChromium({ fakeVideo: clip, viewport: VIEWPORT });
  const page = await context.newPage();
  const log = watchPage(page);
  await page.addInitScript(recordFrames);
  await page.goto(base, { waitUntil: 'load' });
  await page.waitForFunction(() => window.__ready, null, { timeout: 30_000 });
  await page.evaluate(
    (o) => window.__start(o),
    { ...CAMERA, keyboard: true, mirror: false, init: 'auto', pointer: { mapping: 'absolute', dwell: false }, ...extra },
  );
  return { context, page, log };
}

/** The centre of a rect. */
const centre = (r) => [r.x + r.width / 2, r.y + r.height / 2];

/** With `id` focused (by script): the field's rect, the keyboard's, its placement, its keys' by label, its suggestion slots' and words. */
async function layoutFor(page, id) {
  await page.evaluate((i) => document.getElementById(i).focus(), id);
  await page.waitForFunction(() => window.__fm.keyboard && !window.__fm.keyboard.hidden && document.querySelector('.fm-keyboard-suggestion:not([disabled])'), null, { timeout: 10_000 });
  return page.evaluate((i) => {
    const rect = (el) => {
      const r = el.getBoundingClientRect();
      return { x: r.x, y: r.y, width: r.width, height: r.height, bottom: r.bottom };
    };
    const kb = window.__fm.keyboard;
    const keys = {};
    for (const b of kb.querySelectorAll('button[data-index]')) keys[b.dataset.key === 'char' ? b.textContent : b.dataset.key] = rect(b);
    const slots = [...kb.querySelectorAll('.fm-keyboard-suggestion')].map((b) => ({ ...rect(b), word: b.textContent }));
    return { field: rect(document.getElementById(i)), keyboard: rect(kb), placement: kb.dataset.placement, keys, slots };
  }, id);
}

test('a phrase is typed by dwell into an input, a textarea and a contenteditable, with the events of a keyboard', { timeout: 300_000 }, async () => {
  // Which slot offers each word, from the same word list.
  const { default: init, WordList } = await import('../../js/node.js');
  await init();
  const list = new WordList(readFileSync(path.join(ROOT, 'words/en.txt'), 'utf8'));
  const slotOf = (before, word) => {
    const i = list.predict(before, 3).findIndex((s) => s.word === word);
    assert.ok(i >= 0, `"${word}" is suggested after "${before}"`);
    return i;
  };
  const you = slotOf('', 'you');
  const are = slotOf('you a', 'are');
  list.free();

  // Where the page shows the fields, the keys and the slots.
  const layouts = {};
  {
    const { context, page, log } = await open(renderClip('rest', [[[600, 200], 0, 30]]), { clickWindow: true });
    try {
      for (const id of ['input', 'textarea', 'editable', 'low']) layouts[id] = await layoutFor(page, id);
      // The focus leaving the field closes it; a bad option is refused before the camera opens.
      await page.evaluate(() => document.activeElement.blur());
      assert.equal(await page.evaluate(() => window.__fm.keyboard.hidden), true, 'closed on blur');
      // The click window's Keyboard button opens it again (for the last field) and closes it.
      await page.click('[data-command=keyboard]');
      assert.equal(await page.evaluate(() => window.__fm.keyboard.hidden), false, 'opened from the click window');
      await page.click('[data-command=keyboard]');
      assert.equal(await page.evaluate(() => window.__fm.keyboard.hidden), true, 'closed from the click window');
      const refused = await page.evaluate(async () => {
        const { FingerMouse } = await import('/js/index.js');
        const out = [];
        for (const keyboard of [1, { suggestions: 11 }, { words: 3 }, { container: 'x' }, { sugestions: 3 }]) {
          try {
            (await FingerMouse.start({ demo: true, keyboard })).stop();
            out.push('started');
          } catch (e) {
            out.push(`${e.code}: ${e.message}`);
          }
        }
        return out;
      });
      assert.deepEqual(refused, [
        'invalid-option: keyboard must be true, false or { suggestions, words, container }',
        'invalid-option: keyboard.suggestions must be a whole number from 0 to 10',
        "invalid-option: keyboard.words must be the word list's URL (a string or a URL) or false",
        'invalid-option: keyboard.container must be an HTMLElement',
        'invalid-option: keyboard.sugestions is not an option of the keyboard; they are suggestions, words, container',
      ]);
      assert.deepEqual(problems(log), []);
    } finally {
      await context.close();
    }
  }
  for (const [id, l] of Object.entries(layouts)) {
    // The keyboard never covers the field: at the bottom for the fields above, at the top for the one below.
    assert.equal(l.placement, id === 'low' ? 'top' : 'bottom', id);
    assert.ok(l.keyboard.bottom <= l.field.y || l.keyboard.y >= l.field.bottom, `${id}: the keyboard leaves the field uncovered: ${JSON.stringify(l)}`);
  }
  assert.equal(layouts.input.slots[you].word, 'you', 'the page suggests what the list does');

  // The clip: wander, then per field a dwell on it, on "you", on a, on "are", on backspace; then rest.
  const points = IDLE.map((p, i) => [p, i === 0 ? 0 : MOVE, 8]);
  for (const id of ['input', 'textarea', 'editable']) {
    const l = layouts[id];
    for (const at of [l.field, l.slots[you], l.keys.a, l.slots[are], l.keys.backspace]) points.push([centre(at), MOVE, REST]);
  }
  points.push([[600, 200], MOVE, 240]);
  const idleFrames = IDLE.length * (MOVE + 8) - MOVE;
  const { context, page, log } = await open(renderClip('typing', points));
  try {
    await page.waitForFunction(() => window.__fm.state === 'tracking', null, { timeout: 60_000, polling: 100 });
    // Dwell on while the clip's wandering plays (its first frames, on this or a later loop).
    await page.waitForFunction((end) => {
      const f = window.__frames.at(-1);
      return f && f.stamp !== null && f.stamp > 2 && f.stamp < end && f.state === 'tracking';
    }, idleFrames - 20, { timeout: 120_000, polling: 30 });
    await page.evaluate((dwell) => window.__fm.setPointerOptions({ dwell }), DWELL);
    await page.waitForFunction((phrase) => document.getElementById('editable').textContent === phrase, PHRASE, { timeout: 120_000, polling: 100 });
    await page.evaluate(() => window.__fm.setPointerOptions({ dwell: false }));
    const got = await page.evaluate(() => ({
      input: document.getElementById('input').value,
      textarea: document.getElementById('textarea').value,
      editable: document.getElementById('editable').textContent,
      events: window.__events,
    }));
    for (const id of ['input', 'textarea', 'editable']) {
      assert.equal(got[id], PHRASE, `${id} holds exactly the phrase`);
      const events = got.events[id];
      const presses = [
        { key: 'Unidentified', inputType: 'insertText', data: 'you ' },
        { key: 'a', inputType: 'insertText', data: 'a' },
        { key: 'Unidentified', inputType: 'insertText', data: 're ' },
        { key: 'Backspace', inputType: 'deleteContentBackward', data: null },
      ];
      const want = presses.flatMap((p) => [
        { type: 'keydown', key: p.key },
        { type: 'beforeinput', inputType: p.inputType, data: p.data },
        { type: 'input', inputType: p.inputType, data: p.data },
        { type: 'keyup', key: p.key },
      ]);
      const seen = events.map((e) => (e.type.startsWith('key') ? { type: e.type, key: e.key } : { type: e.type, inputType: e.inputType, data: e.data }));
      assert.deepEqual(seen, want, `${id}: the events of each press, in order`);
    }
    assert.deepEqual(problems(log), []);
  } finally {
    await context.close();
  }
});
