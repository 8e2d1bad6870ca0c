// The page's settings (www/app.js): their defaults, and keeping them in
// this browser's local storage. The pointer settings the page leaves to the
// package are null here and read from the core's own defaults once it is
// loaded (corePointerDefaults), so that the page restates no number
// (docs/results.md, "Pointer").

import { Pointer } from '../js/index.js';
import { DEFAULT_SHORTCUT_KEYS, checkShortcutKeys, isShortcutModifier } from './shortcuts.js';
import { cursorLook, styleOfSettings } from '../js/cursor_style.js';

const STORE = 'finger-mouse:settings';

/**
 * The settings (the controls' names in index.html, the package's option names where they are its).
 * @typedef {object} SettingValues
 * @property {string} camera  a deviceId, '' for the default camera
 * @property {string} resolution  'WxH'
 * @property {boolean | null} mirror  null: on for a camera facing the user, off for the demo
 * @property {'auto' | 'manual'} init
 * @property {import('../js/index.js').Method} method
 * @property {number} particles
 * @property {{ particles: boolean, window: boolean, trail: boolean, region: boolean }} overlay
 * @property {'relative' | 'absolute'} mapping
 * @property {number | null} averageFrames
 * @property {number | null} deadZone
 * @property {number} gain
 * @property {boolean | null} oneEuro
 * @property {boolean} dwell
 * @property {number} dwellTime
 * @property {number} dwellRadius
 * @property {number} dwellCooldown  least time between two dwell clicks, ms
 * @property {boolean} sound  a tick as a dwell starts, a click as it fires
 * @property {number} soundVolume  0–100 %
 * @property {'' | 'small' | 'medium' | 'large' | 'x-large'} cursorSize  '' for the page's own
 * @property {string} cursorColor  '#rrggbb', '' for the page's own
 * @property {'normal' | 'high'} cursorContrast
 * @property {string} region  'whole', a percentage, or 'custom'
 * @property {{ x: number, y: number, width: number, height: number } | null} customRegion  fractions of the frame
 * @property {string} marker  the index finger's tape: 'red', 'blue', 'green'
 * @property {string} thumb  'off', 'blue', 'green'
 * @property {string} clicks  'both', 'pinch', 'dwell'
 * @property {boolean} switch  a switch or foot pedal clicks too (Space, Enter, a gamepad button)
 * @property {boolean} shortcuts
 * @property {Record<string, string>} shortcutKeys
 * @property {string} shortcutModifier
 */
/** @typedef {SettingValues & Record<string, any>} Settings */

/** @type {Readonly<SettingValues>} */
export const DEFAULTS = Object.freeze({
  camera: '',
  resolution: '640x480',
  // null: on for a camera facing the user, off for the demo
  mirror: null,
  init: 'auto',
  method: 'adaptive',
  particles: 50,
  overlay: { particles: true, window: true, trail: true, region: true },
  mapping: 'relative',
  // null: the package's default (POINTER_DEFAULTED below).
  averageFrames: null,
  deadZone: null,
  gain: 1,
  oneEuro: null,
  dwell: true,
  dwellTime: 1000,
  dwellRadius: 25,
  dwellCooldown: 500,
  // The dwell's sound (FingerMouse's `sound`), off, and its volume in %.
  sound: false,
  soundVolume: 50,
  // The cursor's look (FingerMouse's `cursorStyle`): '' is the page's colour.
  cursorSize: '',
  cursorColor: '',
  cursorContrast: 'normal',
  region: 'whole',
  customRegion: null,
  // The tape on the index finger ('red', 'blue', 'green').
  marker: 'red',
  // A second marker on the thumb ('off', 'blue', 'green'), and what clicks
  // with it ('both', 'pinch', 'dwell'): off, everything is as with one marker.
  thumb: 'off',
  clicks: 'both',
  // A switch or foot pedal clicks too (`clickBy` with 'switch': Space,
  // Enter, keypad Enter or a gamepad button).
  switch: false,
  // Single-key shortcuts (WCAG 2.1.4): on or off, each action's key
  // (remappable, '' for none), and a modifier they may require.
  shortcuts: true,
  shortcutKeys: DEFAULT_SHORTCUT_KEYS,
  shortcutModifier: '',
});

// The pointer settings the page leaves to the package.
const POINTER_DEFAULTED = ['averageFrames', 'deadZone', 'oneEuro'];
// What the page saved before it left them to the package: the thesis rule.
// Saved as they were, they are dropped (the package's defaults then apply).
/** @type {Record<string, unknown>} */
const OLD_POINTER_DEFAULTS = { averageFrames: 4, deadZone: 1.5, oneEuro: false };

/** The package's own defaults of the settings the page leaves to it (`new Pointer().options`); needs init(). */
export function corePointerDefaults() {
  const p = new Pointer({});
  try {
    const o = p.options;
    return { averageFrames: o.averageFrames, deadZone: o.deadZone, oneEuro: o.oneEuro };
  } finally {
    p.free();
  }
}

/** The settings saved in this browser over the defaults (the defaults when none are, or they do not read). @returns {Settings} */
export function loadSettings() {
  try {
    const saved = JSON.parse(localStorage.getItem(STORE) ?? '{}');
    if (POINTER_DEFAULTED.every((k) => saved[k] === OLD_POINTER_DEFAULTS[k])) {
      for (const k of POINTER_DEFAULTED) delete saved[k];
    }
    const s = { ...structuredClone(DEFAULTS), ...saved, overlay: { ...DEFAULTS.overlay, ...(saved.overlay ?? {}) } };
    // A saved map that no longer checks (edited by hand, an older page): the defaults.
    s.shortcutKeys = checkShortcutKeys(saved.shortcutKeys ?? {}).keys ?? { ...DEFAULT_SHORTCUT_KEYS };
    if (!isShortcutModifier(s.shortcutModifier)) s.shortcutModifier = '';
    // A saved look or sound that no longer checks: the defaults.
    try {
      cursorLook(cursorStyle(s));
    } catch {
      for (const k of ['cursorSize', 'cursorColor', 'cursorContrast']) s[k] = DEFAULTS[k];
    }
    if (typeof s.sound !== 'boolean') s.sound = DEFAULTS.sound;
    if (!(Number.isFinite(s.soundVolume) && s.soundVolume >= 0 && s.soundVolume <= 100)) s.soundVolume = DEFAULTS.soundVolume;
    return s;
  } catch {
    return structuredClone(DEFAULTS);
  }
}

/** The settings' cursor look as FingerMouse's `cursorStyle`. @param {SettingValues} s */
export function cursorStyle(s) {
  return /** @type {import('../js/index.js').CursorStyle} */ (styleOfSettings(s));
}

/** The settings' sound as FingerMouse's `sound`. @param {SettingValues} s */
export function soundSetting(s) {
  return s.sound ? { volume: s.soundVolume / 100 } : false;
}

/** Keeps `settings` in this browser. @param {Settings} settings */
export function saveSettings(settings) {
  try {
    localStorage.setItem(STORE, JSON.stringify(settings));
  } catch {
    // Private mode or storage off: settings then last for this visit.
  }
}

/**
 * A camera size as `?resolution=` gives it: `{value: 'WxH'}` for 1–8192 px a
 * side (the tracker's limit), else `{error}`, the message the page shows.
 * @param {string | null} text
 * @returns {{ value?: string, error?: string }}
 */
export function parseResolution(text) {
  const m = /^(\d{1,4})x(\d{1,4})$/.exec(text ?? '');
  const [w, h] = m ? [Number(m[1]), Number(m[2])] : [0, 0];
  if (w < 1 || h < 1 || w > 8192 || h > 8192) {
    return { error: `?resolution=${text} is not allowed: it must be WIDTHxHEIGHT in pixels, each from 1 to 8192 (such as 1280x720)` };
  }
  return { value: `${w}x${h}` };
}
