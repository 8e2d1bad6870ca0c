// FingerMouse.start()'s options (browsers only; private to the package):
// every check, in two rounds, and every default. readOptions() runs before
// the wasm module is loaded (the shapes); makeParts() after it, before the
// camera opens (the values the Rust objects check themselves, by making
// them: the tracker, the pointer, the click window, the autoscroll, the
// reconnection schedule, the gestures, the keyboard). Either throws a FingerMouseError 'invalid-option'
// naming the option (a bad selector: the TypeError of targetFinder).

import { Autoscroll, ClickWindow, Keyboard, MarkerFinder, Reconnect, Switch } from './extras.js';
import { ENGLISH_WORDS } from './keyboard_view.js';
import { Gestures, HandTracker, Pointer } from './core.js';
import { targetFinder } from './targets.js';
import { cursorLook } from './cursor_style.js';
import { workerFrames } from './frame_source.js';
import { ERROR_CODES, FingerMouseError, invalid } from './errors.js';

/** @import { FingerMouseOptions } from './controller.js' */
/** @import { TrackerOptions } from './index.js' */
/** @import { Finders } from './dom_driver.js' */

/** The options as the controller reads them (and one for the tests: no requestVideoFrameCallback). */
/** @typedef {FingerMouseOptions & { noVideoFrameCallback?: boolean }} Options */

/** The thumb's marker as the frame step takes it (null: one marker). */
/** @typedef {{ color: any, box?: import('./index.js').Box }} Thumb */

/** The keys of FingerMouse.start()'s options (anything else is a typo). */
const OPTION_KEYS = new Set([
  'video', 'stream', 'canvas', 'demo', 'camera', 'width', 'height', 'mirror', 'init', 'tracker', 'pointer',
  'cursor', 'dispatch', 'reader', 'reconnect', 'wasm', 'source', 'noVideoFrameCallback', 'marker',
  'targets', 'confirm', 'click', 'clickWindow', 'keyboard', 'dwellWhilePaused', 'messages', 'signal', 'worker', 'thumb', 'clicks', 'gestures',
  'startTimeoutMs', 'clickBy', 'switch', 'scroll', 'sound', 'cursorStyle',
]);

const DEFAULT_TRACKER = Object.freeze({ method: 'adaptive', particles: 50 });
/** How long start() waits for the source's first picture before it gives up, ms (`startTimeoutMs`). */
const START_TIMEOUT_MS = 10000;
/** The keys of the `demo` option's object. */
const DEMO_KEYS = ['scene', 'width', 'height', 'seed', 'stamp'];

/**
 * The first round, before anything loads: the option keys and shapes, the
 * finders of what a dwell or a pinch acts on, and the defaults.
 * @param {Options} options
 */
export function readOptions(options) {
  if (options === null || typeof options !== 'object') throw invalid('options', 'must be an object');
  for (const k of Object.keys(options)) {
    if (OPTION_KEYS.has(k)) continue;
    const hint = k === 'dwell' ? ': dwell is a pointer option, e.g. pointer: { dwell: false }' : `; the options are ${[...OPTION_KEYS].filter((o) => o !== 'noVideoFrameCallback').join(', ')}`;
    throw invalid(k, `is not an option of FingerMouse.start()${hint}`);
  }
  /** @type {Options & { init: 'auto' | 'manual', dispatch: boolean }} */
  const o = { init: 'auto', dispatch: true, ...options };
  /** @type {TrackerOptions} */
  const trackerOptions = { ...DEFAULT_TRACKER, ...(options.tracker ?? {}) };
  /** @type {'videoframe' | 'canvas'} */
  const reader = options.reader === 'canvas' || typeof VideoFrame !== 'function' ? 'canvas' : 'videoframe';
  if (o.init !== 'auto' && o.init !== 'manual') throw invalid('init', "must be 'auto' or 'manual'");
  const target = targetFinder(o.targets);
  /** @type {Finders} */
  const finders = {
    target,
    // A pinch is a deliberate press, as a mouse button's: it acts anywhere
    // unless the host narrowed `targets` (the default targets keep a dwell,
    // which comes by itself, off what cannot be clicked).
    pinchTarget: o.targets === undefined || o.targets === null ? (el) => el : target,
    guarded: targetFinder(o.confirm, 'confirm', null),
    resume: null,
  };
  if (o.click !== undefined && typeof o.click !== 'function') throw invalid('click', 'must be a function (detail) => void');
  if (o.dwellWhilePaused !== undefined) {
    if (typeof o.dwellWhilePaused !== 'string') throw invalid('dwellWhilePaused', 'must be a CSS selector string');
    finders.resume = targetFinder(o.dwellWhilePaused, 'dwellWhilePaused');
  }
  if (o.messages !== undefined && (o.messages === null || typeof o.messages !== 'object')) throw invalid('messages', 'must be an object of error code → text or (error) => text');
  for (const [code, m] of Object.entries(o.messages ?? {})) {
    if (!ERROR_CODES.includes(code)) throw invalid(`messages.${code}`, `is not an error code; the codes are ${ERROR_CODES.join(', ')}`);
    if (typeof m !== 'string' && typeof m !== 'function') throw invalid(`messages.${code}`, 'must be a string or a function (error) => string');
  }
  if (o.signal !== undefined && !(o.signal instanceof AbortSignal)) throw invalid('signal', 'must be an AbortSignal');
  if (![undefined, 'auto', true, false].includes(o.worker)) throw invalid('worker', "must be 'auto', true or false");
  const startTimeoutMs = o.startTimeoutMs ?? START_TIMEOUT_MS;
  if (typeof startTimeoutMs !== 'number' || !(startTimeoutMs > 0 && startTimeoutMs <= 600000)) throw invalid('startTimeoutMs', 'must be a time in ms greater than 0 and at most 600000');
  clickByOption(o);
  const thumb = thumbOption(o.thumb, o.clicks, o.gestures);
  const sound = soundOption(o.sound);
  const look = cursorStyleOption(o.cursorStyle);
  return { o, trackerOptions, reader, finders, startTimeoutMs, thumb, sound, look };
}

/** The dwell sound's volume when `sound: true`. */
export const SOUND_VOLUME = 0.5;

/**
 * The `sound` option (false, true, or { volume } with volume from 0 to 1)
 * as { volume }, or null: no sound (the default).
 * @param {unknown} sound
 * @returns {{ volume: number } | null}
 */
export function soundOption(sound) {
  if (sound === undefined || sound === false) return null;
  if (sound === true) return { volume: SOUND_VOLUME };
  if (sound === null || typeof sound !== 'object') throw invalid('sound', 'must be true, false or { volume }');
  for (const k of Object.keys(sound)) if (k !== 'volume') throw invalid(`sound.${k}`, 'is not an option of the sound; the option is volume');
  const { volume = SOUND_VOLUME } = /** @type {{ volume?: unknown }} */ (sound);
  if (typeof volume !== 'number' || !(volume >= 0 && volume <= 1)) throw invalid('sound.volume', 'must be a number from 0 (silent) to 1');
  return { volume };
}

/**
 * The `cursorStyle` option ({ size, color, contrast }) as the cursor's
 * look, or null (undefined or null: the cursor's own look).
 * @param {unknown} style
 */
export function cursorStyleOption(style) {
  return style === undefined || style === null ? null : wrapType(() => cursorLook(style));
}

/**
 * `check()`, its TypeError turned into an 'invalid-option' (the message names the option).
 * @template T
 * @param {() => T} check
 * @returns {T}
 */
function wrapType(check) {
  try {
    return check();
  } catch (e) {
    throw new FingerMouseError('invalid-option', /** @type {Error} */ (e).message, e);
  }
}

/**
 * The second round, once the wasm module is loaded and before the camera
 * opens: the frame size and the elements given, then the Rust objects
 * made from their options (each one's own message, prefixed with the
 * option's name). Every pointer setting not given in `pointer` is the
 * core's default (PointerConfig::new: no averaging, no dead zone, the tuned
 * one-euro filter), dwell clicking aside: on, with its defaults, unless
 * `pointer: { dwell: false }`. Mirroring is settled once the source is known.
 * @param {Options} o
 * @param {TrackerOptions} trackerOptions
 * @param {Thumb | null} thumb
 */
export function makeParts(o, trackerOptions, thumb) {
  const width = o.width ?? 640;
  const height = o.height ?? 480;
  for (const [k, v] of /** @type {[string, number][]} */ ([['width', width], ['height', height]])) {
    if (!Number.isInteger(v) || v < 2 || v > 8192) throw invalid(k, 'must be a whole number of pixels from 2 to 8192');
  }
  if (o.video !== undefined && !(o.video instanceof HTMLVideoElement || o.video instanceof MediaStream)) throw invalid('video', 'must be an HTMLVideoElement or a MediaStream');
  if (o.stream !== undefined && !(o.stream instanceof MediaStream)) throw invalid('stream', 'must be a MediaStream');
  if (o.cursor !== undefined && o.cursor !== false && !(o.cursor instanceof HTMLElement)) throw invalid('cursor', 'must be an HTMLElement or false');
  if (o.canvas !== undefined && !(o.canvas instanceof HTMLCanvasElement)) throw invalid('canvas', 'must be an HTMLCanvasElement');
  checkDemo(o.demo);
  if (o.worker === true && !workerFrames()) throw new FingerMouseError('unsupported', 'worker: true, but this browser cannot track in a Worker (it needs Worker and VideoFrame); leave `worker` out to track on the main thread here.');
  wrap('tracker', () => checkTracker(trackerOptions));
  if (o.marker !== undefined) wrap('marker', () => new MarkerFinder(16, 16, o.marker).free());
  // What was made is freed again when a later option is refused.
  /** @type {{ free(): void }[]} */
  const made = [];
  /** @type {<T extends { free(): void }>(name: string, make: () => T) => T} */
  const keep = (name, make) => {
    const part = wrap(name, make);
    made.push(part);
    return part;
  };
  try {
    const reconnect = o.reconnect === false ? null : keep('reconnect', () => new Reconnect(/** @type {import('./extras.js').ReconnectOptions | undefined} */ (o.reconnect)));
    const cw = o.clickWindow;
    const actions = keep('clickWindow', () => new ClickWindow(typeof cw === 'object' && cw !== null ? { sticky: cw.sticky ?? false } : undefined));
    if (o.scroll !== undefined && (o.scroll === null || typeof o.scroll !== 'object')) throw invalid('scroll', 'must be an object of scroll options: { deadZone, speed, maxSpeed, returnMs, edge, edgeMs }');
    const scroller = keep('scroll', () => new Autoscroll(o.scroll));
    if (cw !== undefined && typeof cw !== 'boolean' && (cw === null || typeof cw !== 'object')) throw invalid('clickWindow', 'must be true, false or { sticky, container }');
    if (typeof cw === 'object' && cw?.container !== undefined && !(cw.container instanceof HTMLElement)) throw invalid('clickWindow.container', 'must be an HTMLElement');
    const keyboard = o.keyboard === undefined || o.keyboard === false ? null : keyboardOptions(o.keyboard, keep);
    /** @type {Gestures | null} */
    let gestures = null;
    if (thumb) {
      wrap('thumb', () => checkHand(trackerOptions, thumb));
      gestures = keep('gestures', () => new Gestures({ ...(o.gestures ?? {}), clicks: o.clicks ?? 'pinch' }));
    }
    const keys = o.clickBy?.includes('switch') ? keep('switch', () => new Switch(o.switch)) : null;
    const pointer = keep('pointer', () => new Pointer({
      dwell: true,
      ...(o.pointer ?? {}),
      pageWidth: Math.max(1, innerWidth),
      pageHeight: Math.max(1, innerHeight),
    }));
    return { width, height, reconnect, actions, scroller, gestures, pointer, switch: keys, keyboard };
  } catch (e) {
    for (const part of made) part.free();
    throw e;
  }
}

/** The keys of the `keyboard` option's object. */
const KEYBOARD_KEYS = ['suggestions', 'words', 'container'];

/**
 * Checks the `keyboard` option (true or { suggestions, words, container })
 * and makes its Keyboard (with `keep`, so that a later refusal frees it).
 * @param {unknown} k
 * @param {<T extends { free(): void }>(name: string, make: () => T) => T} keep
 */
function keyboardOptions(k, keep) {
  if (k !== true && (k === null || typeof k !== 'object')) throw invalid('keyboard', 'must be true, false or { suggestions, words, container }');
  const given = /** @type {import('./controller.js').KeyboardOptions} */ (k === true ? {} : k);
  for (const key of Object.keys(given)) {
    if (!KEYBOARD_KEYS.includes(key)) throw invalid(`keyboard.${key}`, `is not an option of the keyboard; they are ${KEYBOARD_KEYS.join(', ')}`);
  }
  const { suggestions = 3, words = ENGLISH_WORDS, container } = given;
  if (!Number.isInteger(suggestions) || suggestions < 0 || suggestions > 10) throw invalid('keyboard.suggestions', 'must be a whole number from 0 to 10');
  if (words !== false && typeof words !== 'string' && !(words instanceof URL)) throw invalid('keyboard.words', "must be the word list's URL (a string or a URL) or false");
  if (typeof words === 'string' && !URL.canParse(words, location.href)) throw invalid('keyboard.words', `= '${words}' is not a URL`);
  if (container !== undefined && !(container instanceof HTMLElement)) throw invalid('keyboard.container', 'must be an HTMLElement');
  const keyboard = keep('keyboard', () => new Keyboard());
  /** @type {URL | false} */
  const url = words === false ? false : new URL(words, location.href);
  return { keyboard, suggestions, words: url, container };
}

/**
 * `make()`, its error turned into an 'invalid-option' that names `name`.
 * @template T
 * @param {string} name
 * @param {() => T} make
 * @returns {T}
 */
function wrap(name, make) {
  try {
    return make();
  } catch (e) {
    throw new FingerMouseError('invalid-option', `${name}: ${/** @type {Error} */ (e).message}`, e);
  }
}

/**
 * Checks the `demo` option's shape: true, false, or an object of DEMO_KEYS
 * with `stamp` a boolean (the scene module checks the scene, size and seed).
 * @param {unknown} demo
 */
function checkDemo(demo) {
  if (demo === undefined || typeof demo === 'boolean') return;
  if (demo === null || typeof demo !== 'object') throw invalid('demo', 'must be true, false or { scene, width, height, seed, stamp }');
  for (const k of Object.keys(demo)) {
    if (!DEMO_KEYS.includes(k)) throw invalid(`demo.${k}`, `is not an option of the demo; they are ${DEMO_KEYS.join(', ')}`);
  }
  const stamp = /** @type {{ stamp?: unknown }} */ (demo).stamp;
  if (stamp !== undefined && typeof stamp !== 'boolean') throw invalid('demo.stamp', 'must be true or false');
}

/**
 * Throws the Tracker's own message when `options` would not make a tracker.
 * @param {TrackerOptions} options
 */
export function checkTracker(options) {
  const probe = new MarkerFinder(16, 16);
  try {
    probe.startTracker({ x: 4, y: 4, width: 8, height: 8 }, options).free();
  } finally {
    probe.free();
  }
}

/** The ways to click `clickBy` names. */
const CLICK_BY = ['dwell', 'pinch', 'switch'];

/**
 * `clickBy` (one of CLICK_BY or a list of them) folded into the options
 * that say it: `clicks` (dwell, pinch or both, with a thumb) and the
 * pointer's `dwell` (off without 'dwell'); `o.clickBy` becomes the list
 * (makeParts makes the Switch when it has 'switch'). Refuses `clicks` beside it, a pointer
 * dwell it leaves out, and `switch` without it.
 * @param {Options & { dispatch: boolean }} o
 */
function clickByOption(o) {
  if (o.clickBy === undefined) {
    if (o.switch !== undefined) throw invalid('switch', "needs clickBy to include 'switch', e.g. clickBy: ['dwell', 'switch']");
    return false;
  }
  const list = typeof o.clickBy === 'string' ? [o.clickBy] : o.clickBy;
  const must = "must be 'dwell', 'pinch', 'switch' or a list of them, e.g. ['dwell', 'switch']";
  if (!Array.isArray(list) || list.length === 0) throw invalid('clickBy', must);
  for (const way of list) {
    if (!CLICK_BY.includes(way)) throw invalid('clickBy', `${must}; ${JSON.stringify(way)} is none of them`);
  }
  if (new Set(list).size !== list.length) throw invalid('clickBy', 'names a way to click twice');
  if (o.clicks !== undefined) throw invalid('clicks', "and clickBy say the same: give clickBy alone (clicks: 'both' is clickBy: ['dwell', 'pinch'])");
  const dwell = list.includes('dwell');
  const pinch = list.includes('pinch');
  if (pinch && (o.thumb === undefined || o.thumb === false || o.thumb === null)) throw invalid('clickBy', "'pinch' needs a second marker: give the thumb option too");
  // Without 'dwell' the pointer's dwell clicks nothing: the gestures drop
  // it ('pinch'), or, with no pinch either, the pointer does not dwell.
  const pointerDwell = o.pointer?.dwell;
  if (!dwell && !pinch && pointerDwell !== undefined && pointerDwell !== false) throw invalid('pointer.dwell', "turns the dwell on, but clickBy has no 'dwell'");
  if (dwell && pointerDwell === false) throw invalid('pointer.dwell', "= false turns the dwell off, but clickBy has 'dwell'");
  if (!list.includes('switch') && o.switch !== undefined) throw invalid('switch', "needs clickBy to include 'switch'");
  o.clickBy = [...list];
  if (pinch) o.clicks = dwell ? 'both' : 'pinch';
  else if (o.thumb !== undefined && o.thumb !== false && o.thumb !== null) o.clicks = 'dwell';
  if (!dwell && !pinch) o.pointer = { ...o.pointer, dwell: false };
}

/**
 * The `thumb` option as {color, box} (null: one marker, no gestures),
 * checked with `clicks` and `gestures`: 'blue', 'green', false, or
 * { color: 'blue' | 'green' | 'R,G,B' | {hue, …}, box: {x, y, width, height} }.
 * @param {unknown} thumb
 * @param {unknown} clicks
 * @param {unknown} gestures
 * @returns {Thumb | null}
 */
function thumbOption(thumb, clicks, gestures) {
  const CLICKS = ['dwell', 'pinch', 'both'];
  if (clicks !== undefined && !CLICKS.includes(/** @type {string} */ (clicks))) throw invalid('clicks', "must be 'dwell', 'pinch' or 'both'");
  if (thumb === undefined || thumb === false || thumb === null) {
    if (clicks !== undefined && clicks !== 'dwell') throw invalid('clicks', `= '${clicks}' needs a second marker: give the thumb option too`);
    if (gestures !== undefined) throw invalid('gestures', 'needs a second marker: give the thumb option too');
    return null;
  }
  if (gestures !== undefined && (gestures === null || typeof gestures !== 'object')) throw invalid('gestures', 'must be an object of gesture options');
  if (thumb === true) return { color: 'blue' };
  if (typeof thumb === 'string') return { color: thumb };
  if (typeof thumb !== 'object') throw invalid('thumb', "must be 'blue', 'green', false or { color, box }");
  for (const k of Object.keys(thumb)) if (k !== 'color' && k !== 'box') throw invalid(`thumb.${k}`, 'is not an option of thumb; the options are color, box');
  const t = /** @type {{ color?: unknown, box?: any }} */ (thumb);
  return { color: t.color ?? 'blue', box: t.box };
}

/**
 * Throws the HandTracker's own message when the tracker options and thumb would not make one.
 * @param {TrackerOptions} options
 * @param {Thumb} thumb
 */
function checkHand(options, thumb) {
  const probe = new MarkerFinder(32, 32);
  try {
    const box = thumb.box ? { x: 0, y: 0, width: 8, height: 8 } : null;
    new HandTracker(probe.frameBuffer(), 32, 32, { x: 16, y: 16, width: 8, height: 8 }, box, options, { thumbColor: thumb.color }).free();
  } finally {
    probe.free();
  }
}
