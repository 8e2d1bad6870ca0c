// Issue 29, item 6: the dwell as a person sets it, in headless Chromium.
//
//   1. the page (dist/): the cool-down, the sound, its volume and the
//      cursor's size, colour and contrast set in the settings panel are
//      kept over a reload; started with the fake camera playing the "hold"
//      clip (the tip moves, then rests for 4 s), the cursor has that look,
//      the dwell's tick and click are played through Web Audio (an
//      AudioContext spy, put in before the page's scripts, records each
//      oscillator's start and the master gain), and the element's
//      `cursor-size` attribute changes the look while it runs;
//   2. the extension (dist/extension/, the same clip): its popup takes the
//      same settings, keeps them in chrome.storage.local over a reload, the
//      cursor it draws on a page has the same look, and a dwell clicks with
//      the sound in the offscreen document (its oscillators recorded there
//      through the DevTools protocol).

import assert from 'node:assert/strict';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { serve } from '../../scripts/serve.mjs';
import { launchChromium, watchPage } from './browser.mjs';
import { cursorOn, sendHtml, startSession, statusOf, until } from './extension_session.mjs';
import { ROOT, clip as writeClip, problems } from './helpers.mjs';

/** The settings set in both, as the controls take them: [control id, value]. */
const SET = [['dwell-cooldown', '1500'], ['sound', true], ['sound-volume', '80'], ['cursor-size', 'large'], ['cursor-color', '#00e5ff'], ['cursor-contrast', 'high']];
/** What they are kept as (both stores name them alike). */
const KEPT = { dwellCooldown: 1500, sound: true, soundVolume: 80, cursorSize: 'large', cursorColor: '#00e5ff', cursorContrast: 'high' };
/** The look 'large' and 'high' give (js/cursor_style.js). */
const LARGE_PX = '56px';
const HIGH_OUTLINE = '6px';
/** The tones (js/dwell_sound.js): the tick's frequency and the click's. */
const TICK_HZ = 1320;
const CLICK_HZ = 660;

let tmp;
let hold;

before(() => {
  tmp = mkdtempSync(path.join(tmpdir(), 'finger-mouse-dwell-'));
  hold = writeClip(tmp, 'hold');
});

after(() => rmSync(tmp, { recursive: true, force: true }));

/** Sets the controls of SET on `page`, each with its change event. */
async function setControls(page) {
  for (const [id, v] of SET) {
    const el = page.locator(`#${id}`);
    if (typeof v === 'boolean') await el.setChecked(v);
    else if ((await el.evaluate((e) => e.tagName)) === 'SELECT') await el.selectOption(v);
    else {
      await el.fill(v);
      await el.dispatchEvent('change');
    }
  }
}

/** The controls of SET as `page` shows them. */
const controls = (page, ids = SET.map(([id]) => id)) => page.evaluate((list) => Object.fromEntries(list.map((id) => {
  const el = /** @type {HTMLInputElement} */ (document.getElementById(id));
  return [id, el.type === 'checkbox' ? el.checked : el.value];
})), ids);

/** Records Web Audio's work in the page: each oscillator's frequency at its start, and the gain of each node connected to the destination. */
function audioSpy() {
  const log = { starts: [], master: [] };
  globalThis.__audio = log;
  const start = OscillatorNode.prototype.start;
  OscillatorNode.prototype.start = function (...a) {
    log.starts.push(this.frequency.value);
    return start.apply(this, a);
  };
  const connect = AudioNode.prototype.connect;
  AudioNode.prototype.connect = function (to, ...a) {
    if (to instanceof AudioDestinationNode && this instanceof GainNode) log.master.push(this.gain.value);
    return connect.call(this, to, ...a);
  };
}

test('the page: the dwell settings are kept, the cursor has their look, and a dwell ticks and clicks', async () => {
  const server = await serve({ port: 0, root: path.join(ROOT, 'dist'), quiet: true });
  const context = await launchChromium({ fakeVideo: hold.file, viewport: { width: 1280, height: 720 } });
  try {
    const page = await context.newPage();
    const log = watchPage(page);
    await page.addInitScript(audioSpy);
    await page.goto(server.url, { waitUntil: 'load' });
    assert.equal(await page.locator('#sound').isChecked(), false, 'the sound is off by default');
    await setControls(page);
    await page.reload({ waitUntil: 'load' });
    assert.deepEqual(await controls(page), Object.fromEntries(SET), 'kept over a reload');
    const saved = await page.evaluate(() => JSON.parse(localStorage.getItem('finger-mouse:settings') ?? '{}'));
    for (const [k, v] of Object.entries(KEPT)) assert.deepEqual(saved[k], v, k);

    await page.locator('#btn-start').click();
    await until('the pointer to start', () => page.evaluate(() => document.body.classList.contains('running')));
    const look = () => page.evaluate(() => {
      const c = /** @type {HTMLElement} */ (document.getElementById('cursor'));
      const cs = getComputedStyle(c);
      return { width: cs.width, outline: cs.borderTopWidth, color: c.style.getPropertyValue('--fm-cursor-color'), contrast: c.dataset.contrast, ring: getComputedStyle(c.querySelector('.fm-dwell')).backgroundImage };
    });
    const l = await look();
    assert.equal(l.width, LARGE_PX);
    assert.equal(l.outline, HIGH_OUTLINE);
    assert.equal(l.color, '#00e5ff');
    assert.equal(l.contrast, 'high');
    assert.match(l.ring, /rgb\(0, 229, 255\)/, 'the dwell ring is drawn in the colour');

    // The clip's rest: the ring fills (a tick), the dwell fires (a click).
    await until('a dwell to tick and click', () => page.evaluate(([tick, click]) => globalThis.__audio.starts.includes(tick) && globalThis.__audio.starts.includes(click), [TICK_HZ, CLICK_HZ]), 30000);
    const audio = await page.evaluate(() => globalThis.__audio);
    assert.equal(audio.master.length, 1, 'one master gain');
    assert.ok(Math.abs(audio.master[0] - 0.8) < 1e-6, `the master gain at the volume set: ${audio.master[0]}`);
    assert.ok(audio.starts.every((f) => f === TICK_HZ || f === CLICK_HZ), `only the two tones: ${audio.starts}`);

    // The element's attribute, while it runs: the look at once.
    await page.evaluate(() => document.getElementById('fm').setAttribute('cursor-size', 'small'));
    assert.equal((await look()).width, '24px');
    // Sound off: nothing more plays.
    await page.locator('#sound').setChecked(false);
    const n = (await page.evaluate(() => globalThis.__audio.starts.length));
    await page.waitForTimeout(2500);
    assert.equal(await page.evaluate(() => globalThis.__audio.starts.length), n, 'silent with the sound off');
    assert.deepEqual(problems(log), []);
  } finally {
    await context.close();
    await server.close();
  }
});

/**
 * Evaluates `expression` in the extension's offscreen document (where the
 * pointer, and so the sound, runs), through `page`'s DevTools session: its
 * value.
 */
async function inOffscreen(context, page, expression) {
  const cdp = await context.newCDPSession(page);
  try {
    const { targetInfos } = await cdp.send('Target.getTargets');
    const off = targetInfos.find((t) => t.url.endsWith('/offscreen.html'));
    assert.ok(off, 'an offscreen document');
    const { sessionId } = await cdp.send('Target.attachToTarget', { targetId: off.targetId, flatten: false });
    const answer = new Promise((resolve) => cdp.on('Target.receivedMessageFromTarget', (e) => {
      const m = JSON.parse(e.message);
      if (m.id === 1) resolve(m);
    }));
    await cdp.send('Target.sendMessageToTarget', { sessionId, message: JSON.stringify({ id: 1, method: 'Runtime.evaluate', params: { expression, returnByValue: true } }) });
    const m = /** @type {any} */ (await answer);
    if (m.result?.exceptionDetails) throw new Error(`in the offscreen document: ${m.result.exceptionDetails.text}`);
    return m.result?.result?.value;
  } finally {
    await cdp.detach();
  }
}

test('the extension: the popup takes the same settings, keeps them, the cursor on a page has their look, and a dwell plays the sound', async () => {
  const session = await startSession((_req, res) => sendHtml(res, '<!doctype html><html lang="en"><meta charset="utf-8"><title>look</title><p>look</p></html>'), { clip: () => hold });
  try {
    const { sw } = session;
    const popup = await session.openPopup();
    await setControls(popup);
    await until('the settings to be kept', () =>
      sw.evaluate(async (kept) => {
        const { settings } = await chrome.storage.local.get('settings');
        return Object.entries(kept).every(([k, v]) => settings?.[k] === v);
      }, KEPT),
    );
    await popup.reload({ waitUntil: 'load' });
    assert.deepEqual(await controls(popup), Object.fromEntries(SET), 'kept over a reload');
    await popup.getByRole('button', { name: /^Start/ }).click();
    await until('the camera to start', async () => (await statusOf(sw)).phase === 'on');
    const page = await session.openPage('/look');
    await page.bringToFront();
    await until('the cursor on the page', async () => (await cursorOn(sw, page)).frames >= 5);
    await until('the cursor to have the look', async () => {
      const c = await cursorOn(sw, page);
      return c.look?.size === `${LARGE_PX}` && c.look.color === '#00e5ff' && c.look.contrast === 'high';
    });
    // Changed in the popup, it changes on the page at once.
    await popup.locator('#cursor-size').selectOption('x-large');
    await until('the new size on the page', async () => (await cursorOn(sw, page)).look?.size === '80px');
    // The sound plays in the offscreen document: its tones from the next dwell on.
    await inOffscreen(session.context, page, `(() => {
      const log = (globalThis.__tones = []);
      const start = OscillatorNode.prototype.start;
      OscillatorNode.prototype.start = function (...a) { log.push(this.frequency.value); return start.apply(this, a); };
    })()`);
    await until('a dwell to click in the offscreen document', async () => (await inOffscreen(session.context, page, 'globalThis.__tones')).includes(CLICK_HZ), 30000);
    const tones = await inOffscreen(session.context, page, 'globalThis.__tones');
    assert.ok(tones.every((f) => f === TICK_HZ || f === CLICK_HZ), `only the two tones: ${tones}`);
  } finally {
    await session.close();
  }
});
