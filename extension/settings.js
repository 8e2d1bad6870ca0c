// The extension's settings: what they are by default, how they are checked,
// kept (chrome.storage.local, key "settings") and turned into the package's
// Pointer options. Used by the service worker and the popup; the offscreen
// document (which has no chrome.storage) gets them from the service worker;
// the content script gets the cursor's look (cursorStyleOf) with each frame.

import { cursorLook, styleOfSettings } from '../js/cursor_style.js';

/**
 * @typedef {object} Settings
 * @property {boolean} dwell
 * @property {number} dwellTime
 * @property {number} dwellRadius
 * @property {number} dwellCooldown
 * @property {boolean} sound
 * @property {number} soundVolume
 * @property {'' | 'small' | 'medium' | 'large' | 'x-large'} cursorSize
 * @property {string} cursorColor
 * @property {'normal' | 'high'} cursorContrast
 * @property {boolean} confirmSubmit
 * @property {boolean} switchClick
 * @property {'relative' | 'absolute'} mapping
 * @property {boolean} mirror
 * @property {readonly string[]} offSites
 */

/** The settings a person can change in the popup. @type {Readonly<Settings>} */
export const DEFAULT_SETTINGS = Object.freeze({
  /** Click by holding the cursor still. */
  dwell: true,
  /** How long to hold still for a click, ms. */
  dwellTime: 1000,
  /** How far the cursor may wander during a dwell, page px. */
  dwellRadius: 25,
  /** The least time between two dwell clicks, ms. */
  dwellCooldown: 500,
  /** A tick as a dwell starts and a click as it fires (Web Audio, in the offscreen document), and its volume in %. */
  sound: false,
  soundVolume: 50,
  /** The cursor's look for low vision (the package's cursorStyle): its size ('' its own), colour ('#rrggbb', '' its own) and outline. */
  cursorSize: '',
  cursorColor: '',
  cursorContrast: 'normal',
  /** A submit button needs a second dwell: the first arms it ("dwell again to confirm"). */
  confirmSubmit: true,
  /** A switch or foot pedal clicks too: Space, Enter or keypad Enter on the page (not typed into a text field), judged by the package's Switch. */
  switchClick: false,
  /** 'relative' (like a mouse) or 'absolute' (the camera's picture is the page). */
  mapping: 'relative',
  /** Mirror left and right (a camera that faces the user). */
  mirror: true,
  /** The sites (origins, as siteOf gives them) where the pointer is off: nothing is injected or drawn there. */
  offSites: Object.freeze(/** @type {string[]} */ ([])),
});

export const DWELL_TIME_MIN = 300;
export const DWELL_TIME_MAX = 5000;
export const DWELL_RADIUS_MIN = 5;
export const DWELL_RADIUS_MAX = 200;
export const DWELL_COOLDOWN_MAX = 5000;

/** `v` as a whole number from `min` to `max`, or `fallback` when it is no number. */
function clamped(v, min, max, fallback) {
  const n = Number(v);
  return v !== '' && v !== null && Number.isFinite(n) ? Math.min(max, Math.max(min, Math.round(n))) : fallback;
}

/** The site of a page at `url` as the settings name it (its origin), or null for what is not a web page (browser and extension pages, files). */
export function siteOf(url) {
  try {
    const u = new URL(url);
    return u.protocol === 'http:' || u.protocol === 'https:' ? u.origin : null;
  } catch {
    return null;
  }
}

/** `s` with every unknown key dropped and every bad value replaced by its default. */
export function checkSettings(/** @type {any} */ s = {}) {
  /** @type {Settings} */
  const out = { ...DEFAULT_SETTINGS };
  if (typeof s.dwell === 'boolean') out.dwell = s.dwell;
  if (typeof s.confirmSubmit === 'boolean') out.confirmSubmit = s.confirmSubmit;
  if (typeof s.switchClick === 'boolean') out.switchClick = s.switchClick;
  out.dwellTime = clamped(s.dwellTime, DWELL_TIME_MIN, DWELL_TIME_MAX, out.dwellTime);
  out.dwellRadius = clamped(s.dwellRadius, DWELL_RADIUS_MIN, DWELL_RADIUS_MAX, out.dwellRadius);
  out.dwellCooldown = clamped(s.dwellCooldown, 0, DWELL_COOLDOWN_MAX, out.dwellCooldown);
  if (typeof s.sound === 'boolean') out.sound = s.sound;
  out.soundVolume = clamped(s.soundVolume, 0, 100, out.soundVolume);
  // The look as the package checks it: each part kept when it checks alone.
  if (['', 'small', 'medium', 'large', 'x-large'].includes(s.cursorSize)) out.cursorSize = s.cursorSize;
  if (s.cursorColor === '' || (typeof s.cursorColor === 'string' && lookChecks({ color: s.cursorColor }))) out.cursorColor = s.cursorColor.toLowerCase();
  if (s.cursorContrast === 'normal' || s.cursorContrast === 'high') out.cursorContrast = s.cursorContrast;
  if (s.mapping === 'relative' || s.mapping === 'absolute') out.mapping = s.mapping;
  if (typeof s.mirror === 'boolean') out.mirror = s.mirror;
  if (Array.isArray(s.offSites)) out.offSites = [...new Set(s.offSites.filter((o) => typeof o === 'string' && siteOf(o) === o))].sort();
  return out;
}

/** Whether the package takes `style` as a cursorStyle. */
function lookChecks(style) {
  try {
    cursorLook(style);
    return true;
  } catch {
    return false;
  }
}

/** The package's Pointer options for `settings`. */
export function pointerOptions(settings) {
  const s = checkSettings(settings);
  return { mapping: s.mapping, mirror: s.mirror, dwell: s.dwell ? { timeMs: s.dwellTime, radius: s.dwellRadius, cooldownMs: s.dwellCooldown } : false };
}

/** The package's `sound` option for `settings`. */
export function soundOf(settings) {
  const s = checkSettings(settings);
  return s.sound ? { volume: s.soundVolume / 100 } : false;
}

/** The package's `cursorStyle` for `settings` (the cursor's look, as js/cursor_style.js's cursorLook takes it). */
export function cursorStyleOf(settings) {
  return styleOfSettings(checkSettings(settings));
}

/** The settings kept in chrome.storage.local. */
export async function loadSettings() {
  const { settings } = await chrome.storage.local.get('settings');
  return checkSettings(settings);
}

/** Keeps `changes` (merged over the kept settings); returns the settings now in force. */
export async function saveSettings(changes) {
  const next = checkSettings({ ...(await loadSettings()), ...changes });
  await chrome.storage.local.set({ settings: next });
  return next;
}
