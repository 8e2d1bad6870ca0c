// The extension's settings: what they are by default, how they are checked,
// kept (chrome.storage.local, key "settings") and turned into the package's
// Pointer options. Used by the service worker and the popup; the offscreen
// document (which has no chrome.storage) gets them from the service worker.

/**
 * @typedef {object} Settings
 * @property {boolean} dwell
 * @property {number} dwellTime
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
  const t = Number(s.dwellTime);
  if (Number.isFinite(t)) out.dwellTime = Math.min(DWELL_TIME_MAX, Math.max(DWELL_TIME_MIN, Math.round(t)));
  if (s.mapping === 'relative' || s.mapping === 'absolute') out.mapping = s.mapping;
  if (typeof s.mirror === 'boolean') out.mirror = s.mirror;
  if (Array.isArray(s.offSites)) out.offSites = [...new Set(s.offSites.filter((o) => typeof o === 'string' && siteOf(o) === o))].sort();
  return out;
}

/** The package's Pointer options for `settings`. */
export function pointerOptions(settings) {
  const s = checkSettings(settings);
  return { mapping: s.mapping, mirror: s.mirror, dwell: s.dwell ? { timeMs: s.dwellTime } : false };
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
