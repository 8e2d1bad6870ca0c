// Issue 29, item 6: the dwell's settings as a person sets them (time,
// radius, cool-down, sound, the cursor's size, colour and contrast), checked
// the same way for FingerMouse's options (js/options.js, js/cursor_style.js),
// the element's attributes (js/element_text.js), the page's kept settings
// (www/settings.js) and the extension's (extension/settings.js); and the
// dwell sound's Web Audio life (js/dwell_sound.js), against a recording
// AudioContext. In Node.

import assert from 'node:assert/strict';
import { test } from 'node:test';
import { SOUND_VOLUME, cursorStyleOption, readOptions, soundOption } from '../../js/options.js';
import { CURSOR_SIZES, cursorLook } from '../../js/cursor_style.js';
import { dwellAttributes } from '../../js/element_text.js';
import { DwellSound } from '../../js/dwell_sound.js';
import { DEFAULTS, cursorStyle, loadSettings, saveSettings, soundSetting } from '../../www/settings.js';
import { DEFAULT_SETTINGS, checkSettings, cursorStyleOf, pointerOptions, soundOf } from '../../extension/settings.js';

/** The FingerMouseError `f()` throws: its code and message. */
function refusal(f) {
  try {
    f();
  } catch (e) {
    return { code: e.code, message: e.message };
  }
  assert.fail('did not throw');
}

test('sound: off by default, true is the default volume, { volume } from 0 to 1; anything else names the key', () => {
  assert.equal(soundOption(undefined), null);
  assert.equal(soundOption(false), null);
  assert.deepEqual(soundOption(true), { volume: SOUND_VOLUME });
  assert.deepEqual(soundOption({}), { volume: SOUND_VOLUME });
  assert.deepEqual(soundOption({ volume: 0 }), { volume: 0 });
  assert.deepEqual(soundOption({ volume: 1 }), { volume: 1 });
  for (const [bad, name] of [[{ volume: 1.5 }, 'sound.volume'], [{ volume: -0.1 }, 'sound.volume'], [{ volume: NaN }, 'sound.volume'], [{ volume: '0.5' }, 'sound.volume'], [{ loud: 1 }, 'sound.loud'], ['on', 'sound'], [null, 'sound'], [1, 'sound']]) {
    const r = refusal(() => soundOption(bad));
    assert.equal(r.code, 'invalid-option', JSON.stringify(bad));
    assert.ok(r.message.startsWith(`${name} `), r.message);
  }
});

test('cursorStyle: named sizes or px, a #rrggbb colour, normal or high contrast; each fault named', () => {
  assert.deepEqual(cursorLook({}), { size: null, color: null, contrast: 'normal' });
  for (const [name, px] of Object.entries(CURSOR_SIZES)) assert.equal(cursorLook({ size: name }).size, px);
  assert.ok(CURSOR_SIZES.small < CURSOR_SIZES.medium && CURSOR_SIZES.medium < CURSOR_SIZES.large && CURSOR_SIZES.large < CURSOR_SIZES['x-large']);
  assert.deepEqual(cursorLook({ size: 12, color: '#FFCC00', contrast: 'high' }), { size: 12, color: '#ffcc00', contrast: 'high' });
  assert.equal(cursorLook({ size: 128 }).size, 128);
  const faults = [
    [{ size: 11 }, 'cursorStyle.size'], [{ size: 129 }, 'cursorStyle.size'], [{ size: 20.5 }, 'cursorStyle.size'], [{ size: 'huge' }, 'cursorStyle.size'], [{ size: 'toString' }, 'cursorStyle.size'],
    [{ color: 'red' }, 'cursorStyle.color'], [{ color: '#fff' }, 'cursorStyle.color'], [{ color: 0xffcc00 }, 'cursorStyle.color'],
    [{ contrast: 'max' }, 'cursorStyle.contrast'], [{ colour: '#ffcc00' }, 'cursorStyle.colour'], ['large', 'cursorStyle'],
  ];
  for (const [bad, name] of faults) {
    assert.throws(() => cursorLook(bad), (e) => e instanceof TypeError && e.message.startsWith(`${name} `), JSON.stringify(bad));
    const r = refusal(() => cursorStyleOption(bad));
    assert.equal(r.code, 'invalid-option');
    assert.ok(r.message.startsWith(`${name} `), r.message);
  }
  assert.equal(cursorStyleOption(undefined), null);
  assert.equal(cursorStyleOption(null), null);
});

test('FingerMouse.start() options: sound and cursorStyle are read before anything loads', () => {
  const r = readOptions({ sound: { volume: 0.25 }, cursorStyle: { size: 'large', contrast: 'high' } });
  assert.deepEqual(r.sound, { volume: 0.25 });
  assert.deepEqual(r.look, { size: CURSOR_SIZES.large, color: null, contrast: 'high' });
  assert.equal(readOptions({}).sound, null);
  assert.equal(readOptions({}).look, null);
  assert.match(refusal(() => readOptions({ cursorStyle: { size: 1000 } })).message, /^cursorStyle\.size must be/);
  assert.match(refusal(() => readOptions({ sound: 'loud' })).message, /^sound must be true, false or \{ volume \}/);
});

test('<finger-mouse> attributes: the same options, left for FingerMouse.start() to check', () => {
  const attrs = (a) => dwellAttributes((n) => a[n] ?? null);
  assert.deepEqual(attrs({}), {});
  assert.deepEqual(attrs({ 'dwell-time': '800', 'dwell-radius': '40', 'dwell-cooldown': '0' }), { pointer: { dwell: { timeMs: 800, radius: 40, cooldownMs: 0 } } });
  assert.deepEqual(attrs({ sound: '' }), { sound: true });
  assert.deepEqual(attrs({ sound: 'on' }), { sound: true });
  assert.deepEqual(attrs({ sound: 'off' }), { sound: false });
  assert.deepEqual(attrs({ sound: '0.3' }), { sound: { volume: 0.3 } });
  assert.deepEqual(attrs({ 'cursor-size': '48', 'cursor-color': '#00e5ff', 'cursor-contrast': 'high' }), { cursorStyle: { size: 48, color: '#00e5ff', contrast: 'high' } });
  assert.deepEqual(attrs({ 'cursor-size': 'large' }), { cursorStyle: { size: 'large' } });
  // What does not read is refused by the options' checks, by name.
  assert.ok(Number.isNaN(attrs({ 'dwell-time': '' }).pointer?.dwell.timeMs));
  assert.match(refusal(() => soundOption(attrs({ sound: 'loud' }).sound)).message, /^sound\.volume /);
  assert.match(refusal(() => cursorStyleOption(attrs({ 'cursor-color': 'blue' }).cursorStyle)).message, /^cursorStyle\.color /);
});

test('the page keeps the dwell settings in local storage; what no longer checks is its default', () => {
  /** @type {Map<string, string>} */
  const store = new Map();
  globalThis.localStorage = /** @type {any} */ ({ getItem: (k) => store.get(k) ?? null, setItem: (k, v) => store.set(k, String(v)) });
  try {
    assert.deepEqual(soundSetting(DEFAULTS), false);
    assert.deepEqual(cursorStyle(DEFAULTS), { contrast: 'normal' });
    const s = loadSettings();
    Object.assign(s, { dwellCooldown: 1500, sound: true, soundVolume: 80, cursorSize: 'large', cursorColor: '#00e5ff', cursorContrast: 'high' });
    saveSettings(s);
    const back = loadSettings();
    assert.deepEqual([back.dwellCooldown, back.sound, back.soundVolume, back.cursorSize, back.cursorColor, back.cursorContrast], [1500, true, 80, 'large', '#00e5ff', 'high']);
    assert.deepEqual(soundSetting(back), { volume: 0.8 });
    assert.deepEqual(cursorLook(cursorStyle(back)), { size: CURSOR_SIZES.large, color: '#00e5ff', contrast: 'high' });
    saveSettings({ ...back, sound: 'yes', soundVolume: 400, cursorColor: 'teal' });
    const fixed = loadSettings();
    assert.deepEqual([fixed.sound, fixed.soundVolume, fixed.cursorSize, fixed.cursorColor, fixed.cursorContrast], [DEFAULTS.sound, DEFAULTS.soundVolume, DEFAULTS.cursorSize, DEFAULTS.cursorColor, DEFAULTS.cursorContrast]);
  } finally {
    delete globalThis.localStorage;
  }
});

test('the extension: the same settings, clamped or defaulted, and the same options made of them', () => {
  // The page's and the extension's dwell settings are the same ones, with the same defaults.
  const KEYS = ['dwellTime', 'dwellRadius', 'dwellCooldown', 'sound', 'soundVolume', 'cursorSize', 'cursorColor', 'cursorContrast'];
  for (const k of KEYS) assert.deepEqual(DEFAULT_SETTINGS[k], DEFAULTS[k], k);
  const s = checkSettings({ dwellRadius: 40, dwellCooldown: 1500, sound: true, soundVolume: 80, cursorSize: 'large', cursorColor: '#00E5FF', cursorContrast: 'high' });
  assert.deepEqual(pointerOptions(s).dwell, { timeMs: 1000, radius: 40, cooldownMs: 1500 });
  assert.deepEqual(soundOf(s), { volume: 0.8 });
  assert.deepEqual(cursorStyleOf(s), { contrast: 'high', size: 'large', color: '#00e5ff' });
  // The page's options from the same values are the extension's.
  assert.deepEqual(soundOf(s), soundSetting({ ...DEFAULTS, ...s }));
  assert.deepEqual(cursorStyleOf(s), cursorStyle({ ...DEFAULTS, ...s }));
  const clamped = checkSettings({ dwellRadius: 1, dwellCooldown: 1e9, soundVolume: -5 });
  assert.deepEqual([clamped.dwellRadius, clamped.dwellCooldown, clamped.soundVolume], [5, 5000, 0]);
  const wrong = checkSettings({ dwellRadius: 'far', dwellCooldown: '', sound: 1, soundVolume: null, cursorSize: 'huge', cursorColor: 'red', cursorContrast: 'max' });
  for (const k of KEYS) assert.deepEqual(wrong[k], DEFAULT_SETTINGS[k], k);
  assert.equal(soundOf(wrong), false);
});

/** A recording stand-in for Web Audio: the contexts made, their resumes and closes, and each oscillator's start. */
function fakeAudio() {
  const log = { contexts: 0, resumes: 0, closes: 0, starts: /** @type {number[]} */ ([]), gain: NaN };
  const param = () => ({ value: 0, setValueAtTime() {}, exponentialRampToValueAtTime() {} });
  const node = () => ({ gain: param(), connect: (n) => n });
  class FakeContext {
    state = 'suspended';
    currentTime = 0;
    destination = {};
    constructor() {
      log.contexts++;
    }
    createGain() {
      const g = node();
      queueMicrotask(() => (log.gain = Number.isNaN(log.gain) ? g.gain.value : log.gain));
      return g;
    }
    createOscillator() {
      const f = param();
      return { frequency: f, connect: (n) => n, start: () => log.starts.push(f.value), stop() {} };
    }
    resume() {
      log.resumes++;
      this.state = 'running';
      return Promise.resolve();
    }
    close() {
      log.closes++;
      return Promise.resolve();
    }
  }
  return { log, FakeContext };
}

test('DwellSound: one AudioContext, made at the first tone, resumed when suspended, closed by close()', async () => {
  const { log, FakeContext } = fakeAudio();
  globalThis.AudioContext = /** @type {any} */ (FakeContext);
  try {
    const sound = new DwellSound(0.4);
    assert.equal(log.contexts, 0, 'nothing made before a tone');
    sound.tick();
    sound.click();
    sound.tick();
    assert.equal(log.contexts, 1);
    assert.equal(log.resumes, 1, 'resumed once, while suspended');
    assert.equal(log.starts.length, 3);
    assert.ok(log.starts[0] > log.starts[1], 'the tick is higher than the click');
    assert.equal(log.starts[0], log.starts[2]);
    await Promise.resolve();
    assert.equal(log.gain, 0.4, 'the volume is the master gain');
    sound.close();
    assert.equal(log.closes, 1);
    sound.click();
    assert.equal(log.contexts, 1, 'closed: no new context');
    assert.equal(log.starts.length, 3);
    // Silent at volume 0, and no Web Audio at all is no error.
    const silent = new DwellSound(0);
    silent.click();
    assert.equal(log.starts.length, 3);
    silent.close();
    delete globalThis.AudioContext;
    const none = new DwellSound(1);
    none.click();
    none.close();
  } finally {
    delete globalThis.AudioContext;
  }
});

test('DomDriver: a tick as a dwell ring starts to fill, a click as it fires, nothing while it fills or rests', async () => {
  const { DomDriver } = await import('../../js/dom_driver.js');
  const heard = [];
  const sound = /** @type {any} */ ({ tick: () => heard.push('tick'), click: () => heard.push('click'), close: () => heard.push('close') });
  const actions = /** @type {any} */ ({ action: 'click', pressed: false, armed: undefined, dwell: () => 'click', choose: () => true, cancel: () => false });
  const finders = { target: (el) => el, pinchTarget: (el) => el, guarded: () => null, resume: null };
  const page = /** @type {any} */ ({ move: () => null, perform() {}, leave() {}, hover: null, pressed: false });
  const driver = new DomDriver({ actions, finders, page, dispatch: false, sound });
  const frame = (dwellProgress, click = false) => driver.frame(/** @type {any} */ ({ x: 1, y: 1, moved: false, status: 'still', dwellProgress, click }), null, false, 0);
  for (const p of [0, 0, 0.1, 0.4, 0.9]) frame(p);
  frame(1, true);
  for (const p of [0, 0, 0.2, 0.6]) frame(p);
  // A dwell given up (the ring empties) and begun again ticks again.
  frame(0);
  frame(0.1);
  assert.deepEqual(heard, ['tick', 'click', 'tick', 'tick']);
  driver.restyle({ sound: null });
  assert.deepEqual(heard.at(-1), 'close', 'a new sound closes the old one');
  frame(0.5);
  frame(1, true);
  assert.equal(heard.length, 5, 'silent without a sound');
});
