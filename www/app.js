// The finger-mouse page: a thin layer over the package's <finger-mouse>
// element (js/element.js), which runs the pointer and shows the picture,
// the status, Pause/Resume and the click window. This file wires the page's
// own parts (settings.js, messages.js, overlay.js, stage.js, the shortcuts,
// practice.js) to it: ?start, ?demo, ?stamp, ?init=, ?resolution=, the
// settings' controls, a thumb marker and what clicks. Every decision about
// tips, the cursor, clicks and the Fitts statistics is Rust's, through js/.

import init, { DEFAULT_TARGETS, FingerMouseElement, isFingerMouseEvent, listCameras } from '../js/index.js';
import { setupPractice } from './practice.js';
import { shortcutFor } from './shortcuts.js';
import { setupShortcutPanel, shortcutText as keyText } from './shortcut_panel.js';
import { DEFAULTS, corePointerDefaults, cursorStyle, loadSettings, parseResolution, saveSettings, soundSetting } from './settings.js';
import { COPY, announce, hideMessage, onReconnected, onReconnecting, showMessage, stopCountdown } from './messages.js';
import { Overlay } from './overlay.js';
import { setupStage } from './stage.js';

/** @import { FingerMouse } from '../js/index.js' */
/** @import { Settings } from './settings.js' */

/** The page's element of that id (index.html has each one the page uses). @param {string} id @returns {any} */
const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);

/** The package's defaults of the pointer settings the page leaves to it (read once it is loaded). @type {Record<string, unknown>} */
let corePointer = {};
let settings = loadSettings();
if (params.has('init')) settings.init = params.get('init') === 'manual' ? 'manual' : 'auto';
// ?resolution=WxH: the camera (and demo) size asked for, so that a setup can
// be linked and tested; a size the menu lacks is added to it. A bad value is
// said once the page is up (start-up, below) and the saved size is kept.
const resolutionParam = params.has('resolution') ? readResolution(params.get('resolution')) : null;
if (resolutionParam?.value) settings.resolution = resolutionParam.value;

/** parseResolution(text), the size added to the menu if it lacks it. @param {string | null} text */
function readResolution(text) {
  const r = parseResolution(text);
  if (r.value && ![...$('resolution').options].some((o) => o.value === r.value)) $('resolution').add(new Option(r.value.replace('x', ' × '), r.value));
  return r;
}

const save = () => saveSettings(settings);

FingerMouseElement.define();
// The <finger-mouse> the page is built on (index.html).
const pointerTag = $('fm');
/** The running controller (the element's), or null. @type {FingerMouse | null} */
let fm = null;
let starting = false;
let lastSource = 'camera';
let mirrored = false;
const overlay = new Overlay($('overlay'));

// ---- announcements and status ----

// The page's copy for the element's status (a polite live region whose
// text settles before it is announced, so a flickering loss does not
// chatter); the keys named are the ones now mapped (see shortcutText).
function stateText() {
  return {
    idle: 'Idle: press Start camera or Try the demo.',
    starting: 'Starting the camera…',
    searching: `Searching for the ${settings.marker} marker: hold your taped finger in view, or click on it in the picture.`,
    tracking: 'Tracking the fingertip.',
    lost: `Lost the marker: bring your finger back into view, or press ${shortcutText('reacquire') ?? 'the Re-acquire button'} to re-acquire.`,
    paused: `Pointer paused: dwell on Resume${shortcutText('pause') ? ` or press ${shortcutText('pause')}` : ''} to resume.`,
    reconnecting: 'The camera stopped: reconnecting…',
    stopped: 'Stopped.',
    error: 'The camera stopped.',
  };
}

/** The key (with its modifier) that does `action` now, or null when shortcuts are off or it has none. */
/** @param {string} action */
// (Space, taken by the switch while it clicks, is no shortcut then.)
const shortcutText = (action) => (settings.switch && !settings.shortcutModifier && settings.shortcutKeys[action] === ' ' ? null : keyText(settings, action));

/** The state row and body[data-state]; the element's status says it in words. */
function showState(state) {
  const st = $('st-state');
  st.textContent = state;
  st.dataset.state = state;
  document.body.dataset.state = state;
}

let statusAt = 0;
/** The figures of frame `d` in the status row, four times a second. @param {import('../js/index.js').FingerMouseFrame} d */
function showStatus(d) {
  if (!fm) return;
  if (d.time - statusAt < 250) return;
  statusAt = d.time;
  $('st-fps').textContent = `${fm.fps.toFixed(0)} fps, ${d.width}×${d.height}`;
  $('st-track').textContent = `${d.trackMs.toFixed(2)} ms`;
  $('st-conf').textContent = d.tip ? d.confidence.toFixed(2) : '–';
  const t = fm.tracker;
  // The particle filter's N_eff (not mean shift's, nor two markers').
  $('st-neff').textContent = d.tip && t && 'particleCount' in t && t.particleCount ? d.nEff.toFixed(1) : '–';
}

// ---- settings ↔ controls ----

function pointerOptions() {
  const s = settings;
  // The package's default where the page has none of its own (a boolean
  // oneEuro switches the filter; the default is its parameters or null).
  const own = (k) => s[k] ?? corePointer[k];
  return {
    mapping: s.mapping,
    averageFrames: own('averageFrames'),
    deadZone: own('deadZone'),
    gain: s.gain,
    oneEuro: own('oneEuro'),
    dwell: s.dwell ? { timeMs: s.dwellTime, radius: s.dwellRadius, cooldownMs: s.dwellCooldown } : false,
    validRegion: regionBox(),
    mirror: mirrored,
  };
}

function regionBox() {
  const w = fm?.width || 640;
  const h = fm?.height || 480;
  if (settings.region === 'custom' && settings.customRegion) {
    const r = settings.customRegion; // fractions of the frame
    return { x: r.x * w, y: r.y * h, width: r.width * w, height: r.height * h };
  }
  const pct = Number(settings.region);
  if (!pct) return null;
  const f = (1 - pct / 100) / 2;
  return { x: w * f, y: h * f, width: (w * pct) / 100, height: (h * pct) / 100 };
}

function trackerOptions() {
  return { method: settings.method, particles: settings.particles };
}

const fields = {
  resolution: ['resolution', 'value'],
  init: ['init', 'value'],
  method: ['method', 'value'],
  particles: ['particles', 'number'],
  mapping: ['mapping', 'value'],
  averageFrames: ['average', 'number'],
  deadZone: ['deadzone', 'number'],
  gain: ['gain', 'number'],
  oneEuro: ['oneeuro', 'checked'],
  dwell: ['dwell', 'checked'],
  dwellTime: ['dwell-time', 'number'],
  dwellRadius: ['dwell-radius', 'number'],
  dwellCooldown: ['dwell-cooldown', 'number'],
  sound: ['sound', 'checked'],
  soundVolume: ['sound-volume', 'number'],
  cursorSize: ['cursor-size', 'value'],
  cursorColor: ['cursor-color', 'value'],
  cursorContrast: ['cursor-contrast', 'value'],
  region: ['region', 'value'],
  marker: ['marker', 'value'],
  thumb: ['thumb', 'value'],
  clicks: ['clicks', 'value'],
  switch: ['switch', 'checked'],
  shortcuts: ['shortcuts', 'checked'],
};

function toControls() {
  for (const [key, [id, kind]] of Object.entries(fields)) {
    const el = $(id);
    const v = settings[key] ?? corePointer[key];
    if (kind === 'checked') el.checked = Boolean(v);
    else el.value = v === undefined ? '' : String(v);
  }
  for (const k of Object.keys(settings.overlay)) $(`ov-${k}`).checked = settings.overlay[k];
  $('mirror').checked = settings.mirror ?? true;
  $('dwell-time').disabled = $('dwell-radius').disabled = $('dwell-cooldown').disabled = !settings.dwell;
  $('sound-volume').disabled = !settings.sound;
  $('particles').disabled = settings.method === 'mean-shift';
  $('clicks').disabled = settings.thumb === 'off';
}

/** The element's marker options from the settings: the index's tape, the thumb's colour (or none) and what clicks. */
function applyHand() {
  const on = settings.thumb !== 'off';
  pointerTag.setAttribute('marker', settings.marker);
  pointerTag.thumb = on ? settings.thumb : false;
  pointerTag.clicks = on && !settings.switch ? settings.clicks : null;
  // With a switch, what clicks is said as the element's `click-by`
  // (FingerMouse's clickBy): the dwell (unless only a pinch clicks), the
  // pinch (with a thumb, unless only the dwell clicks), and the switch.
  if (!settings.switch) return pointerTag.removeAttribute('click-by');
  const dwell = settings.dwell && (!on || settings.clicks !== 'pinch');
  const pinch = on && settings.clicks !== 'dwell';
  pointerTag.setAttribute('click-by', [dwell && 'dwell', pinch && 'pinch', 'switch'].filter(Boolean).join(' '));
}

function applyPointer() {
  if (!fm) return;
  try {
    fm.setPointerOptions(pointerOptions());
  } catch (/** @type {any} */ e) {
    showMessage(`That pointer setting is not allowed: ${e.message}`, { retry: false, camera: false, demo: false });
  }
}

function onControl(key, id, kind) {
  const el = $(id);
  el.addEventListener('change', () => {
    let v = kind === 'checked' ? el.checked : kind === 'number' ? Number(el.value) : el.value;
    if (kind === 'number' && !Number.isFinite(v)) return toControls();
    if (kind === 'number') v = Math.min(Number(el.max || Infinity), Math.max(Number(el.min || -Infinity), v));
    const before = settings[key];
    settings[key] = v;
    try {
      if (key === 'method' || key === 'particles') fm?.setTrackerOptions(trackerOptions());
    } catch (/** @type {any} */ e) {
      settings[key] = before;
      showMessage(`That tracking setting is not allowed: ${e.message}`, { retry: false, camera: false, demo: false });
    }
    if (key === 'region' && v === 'custom' && !settings.customRegion) settings.customRegion = { x: 0.15, y: 0.15, width: 0.7, height: 0.7 };
    if (key === 'init' && v === 'auto' && fm && !fm.tracker) fm.reacquire();
    // The sound and the cursor's look change at once.
    if ((key === 'sound' || key === 'soundVolume') && fm) fm.setSound(soundSetting(settings));
    if (key.startsWith('cursor') && fm) fm.setCursorStyle(cursorStyle(settings));
    if (key === 'resolution' && fm && fm.source === 'camera') restart();
    // A new marker (the index's or the thumb's) needs a new tracker (a restart); what clicks changes at once.
    if (key === 'clicks' || key === 'marker' || key === 'switch') applyHand();
    if (key === 'switch') pointerTag.statusText = stateText();
    // The switch (and, with it, what clicks) is taken at a start.
    if ((key === 'thumb' || key === 'marker' || key === 'switch' || (settings.switch && (key === 'clicks' || key === 'dwell'))) && fm) restart();
    save();
    toControls();
    applyPointer();
  });
}

for (const [key, [id, kind]] of Object.entries(fields)) onControl(key, id, kind);
for (const k of Object.keys(DEFAULTS.overlay)) {
  $(`ov-${k}`).addEventListener('change', (e) => {
    settings.overlay[k] = e.target.checked;
    save();
    if (!settings.overlay.trail) overlay.clearTrail();
  });
}
$('mirror').addEventListener('change', (e) => {
  settings.mirror = e.target.checked;
  save();
  setMirror(e.target.checked);
});
$('camera').addEventListener('change', (e) => {
  settings.camera = e.target.value;
  save();
  if (fm && fm.source === 'camera') restart();
});

function setMirror(on) {
  mirrored = on;
  // The element flips its picture (and sets the pointer's mirror); the
  // page's CSS flips the overlay with it (finger-mouse[mirrored]).
  pointerTag.mirrored = on;
  applyPointer();
}

// ---- starting and stopping ----

async function start(demo = false) {
  if (starting) return;
  starting = true;
  hideMessage();
  stop();
  lastSource = demo ? 'demo' : 'camera';
  const [w, h] = settings.resolution.split('x').map(Number);
  mirrored = settings.mirror ?? !demo;
  pointerTag.options = {
    cursor: $('cursor'),
    // ?stamp: the demo writes each frame's index into its corner (tests).
    demo: demo ? { scene: params.get('scene') ?? '518', width: w, height: h, stamp: params.has('stamp') } : false,
    camera: demo ? undefined : { deviceId: settings.camera || undefined, width: w, height: h },
    width: w,
    height: h,
    init: settings.init,
    tracker: trackerOptions(),
    pointer: pointerOptions(),
    // What is interactive, and the practice area (its targets are plain circles).
    targets: `${DEFAULT_TARGETS}, #fitts-area`,
    messages: COPY,
    sound: soundSetting(settings),
    cursorStyle: cursorStyle(settings),
  };
  applyHand();
  // Resolves to null when it could not start: the element's `error` event
  // (starting: true, below) has said why.
  const c = await pointerTag.start();
  starting = false;
  if (!c) return;
  fm = c;
  delete document.body.dataset.error;
  $('mirror').checked = mirrored;
  document.body.classList.add('running');
  $('btn-stop').disabled = false;
  c.addEventListener('frame', onFrame);
  c.addEventListener('reconnecting', onReconnecting);
  c.addEventListener('reconnected', onReconnected);
  showGesture(pointerTag.gesture);
  applyPointer();
  refreshCameras();
}

pointerTag.addEventListener('statechange', (e) => showState(e.detail.state));
pointerTag.addEventListener('error', (e) => {
  const d = e.detail;
  if (d.starting) {
    // start() failed: nothing is left open; the page is idle again.
    showState('idle');
    const code = d.code ?? 'camera-busy';
    showMessage(d.message, { retry: true, camera: code !== 'unsupported', demo: true, close: true });
    document.body.dataset.error = code;
    $('msg-demo').focus();
    return;
  }
  document.body.dataset.error = d.code;
  if (d.fatal) {
    delete document.body.dataset.reconnect;
    showMessage(d.message);
    $('msg-retry').focus();
  } else {
    showMessage(d.message, { retry: false, camera: d.code === 'resolution-changed', demo: false });
  }
});

function stop() {
  if (!fm) return;
  pointerTag.stop();
  fm = null;
  stopCountdown();
  delete document.body.dataset.reconnect;
  overlay.clearTrail();
  document.body.classList.remove('running');
  $('btn-stop').disabled = true;
  overlay.clear();
  showGesture('open');
}

function restart() {
  start(lastSource === 'demo');
}

async function refreshCameras() {
  const select = $('camera');
  const cams = await listCameras().catch(() => []);
  const keep = settings.camera;
  select.replaceChildren(new Option('Default camera', ''));
  for (const c of cams) select.append(new Option(c.label, c.deviceId));
  select.value = cams.some((c) => c.deviceId === keep) ? keep : '';
}

// ---- per frame: page event, overlay, status ----

function onFrame(e) {
  const d = e.detail;
  dispatchEvent(new CustomEvent('fingermouse:frame', { detail: d }));
  showStatus(d);
  if (settings.overlay.trail) overlay.follow(d.tip);
  overlay.draw(d, {
    show: settings.overlay,
    region: regionBox(),
    editing: stage.editing,
    tracker: fm?.tracker ?? null,
    box: stage.box,
    pinching: pointerTag.gesture !== 'open',
    thumbColor: settings.thumb,
  });
}

// The pinch in the state row, in words (the element's status says it too, once it holds).
const GESTURE_WORDS = { open: 'open', closing: 'closing', pinched: 'pinched', held: 'held', drag: 'dragging', scroll: 'scrolling' };
function showGesture(name) {
  const el = $('st-gesture');
  const on = Boolean(fm?.gestures);
  const key = on ? name : 'off';
  el.textContent = on ? GESTURE_WORDS[name] ?? name : 'off';
  el.dataset.gesture = key;
  document.body.dataset.gesture = key;
}
pointerTag.addEventListener('gesturechange', (e) => showGesture(e.detail.gesture));

// ---- the stage: click on the tape, drag a box, edit the valid region ----

const stage = setupStage({
  stage: $('stage'),
  overlay: overlay.canvas,
  controller: () => fm,
  mirrored: () => mirrored,
  region: regionBox,
  setRegion: (r) => {
    const w = /** @type {FingerMouse} */ (fm).width;
    const h = /** @type {FingerMouse} */ (fm).height;
    settings.customRegion = { x: r.x / w, y: r.y / h, width: r.width / w, height: r.height / h };
    settings.region = 'custom';
    $('region').value = 'custom';
    save();
    applyPointer();
  },
});

/** Starts or ends editing the valid region (a drag moves it or draws a new one). */
function toggleRegionEdit(on = !stage.editing) {
  stage.editing = on;
  $('btn-region').setAttribute('aria-pressed', String(on));
  if (on) {
    settings.overlay.region = true;
    $('ov-region').checked = true;
  }
}

// ---- buttons and keys ----

function togglePause() {
  if (pointerTag.paused) pointerTag.resume();
  else pointerTag.pause();
}

$('btn-start').addEventListener('click', () => start(false));
$('btn-demo').addEventListener('click', () => start(true));
$('btn-stop').addEventListener('click', () => {
  stop();
  $('btn-start').focus();
});
$('btn-reacquire').addEventListener('click', () => fm?.reacquire());
$('btn-recenter').addEventListener('click', () => fm?.pointer.recenter());
$('btn-region').addEventListener('click', () => toggleRegionEdit());
// A dwell never resets at once: the first dwell arms the button for a few
// seconds, a second one confirms (the mouse and the keyboard reset at once).
let resetArmed = 0;
$('btn-reset').addEventListener('click', (e) => {
  const button = $('btn-reset');
  if (isFingerMouseEvent(e) && !resetArmed) {
    button.textContent = 'Dwell again to reset all settings';
    announce('Dwell on the button again within 5 seconds to reset all settings.');
    resetArmed = setTimeout(() => {
      resetArmed = 0;
      button.textContent = 'Reset all settings to defaults';
    }, 5000);
    return;
  }
  clearTimeout(resetArmed);
  resetArmed = 0;
  button.textContent = 'Reset all settings to defaults';
  const hadThumb = settings.thumb !== 'off';
  settings = structuredClone(DEFAULTS);
  save();
  toControls();
  shortcutPanel.show();
  toggleRegionEdit(false);
  if (fm) {
    setMirror(fm.source === 'demo' ? false : true);
    fm.setTrackerOptions(trackerOptions());
    fm.setSound(soundSetting(settings));
    fm.setCursorStyle(cursorStyle(settings));
    if (hadThumb) restart();
  }
  announce('All settings are back to their defaults.');
});
$('msg-retry').addEventListener('click', () => start(lastSource === 'demo'));
$('msg-demo').addEventListener('click', () => start(true));
$('msg-close').addEventListener('click', hideMessage);
$('msg-camera').addEventListener('click', async () => {
  hideMessage();
  await refreshCameras();
  $('camera').focus();
});

// ---- shortcuts: on or off, remapped, with or without a modifier ----

const SHORTCUT_DO = {
  pause: togglePause,
  reacquire: () => fm?.reacquire(),
  demo: () => start(true),
};

addEventListener('keydown', (e) => {
  if (e.key === 'Escape' && stage.editing && !e.ctrlKey && !e.metaKey && !e.altKey) return toggleRegionEdit(false);
  if (!settings.shortcuts) return;
  const action = shortcutFor(e, settings.shortcutKeys, settings.shortcutModifier);
  if (!action) return;
  const t = /** @type {any} */ (e.composedPath()[0]);
  const typing = t instanceof HTMLInputElement || t instanceof HTMLSelectElement || t instanceof HTMLTextAreaElement || t?.isContentEditable;
  // Without a modifier a key typed into a field is the field's, and the
  // space bar on a button or link presses it.
  if (!settings.shortcutModifier && typing) return;
  const onButton = t instanceof HTMLButtonElement || t instanceof HTMLAnchorElement;
  if (!settings.shortcutModifier && settings.shortcutKeys[action] === ' ' && onButton) return;
  e.preventDefault();
  SHORTCUT_DO[action]();
});

const shortcutPanel = setupShortcutPanel({
  settings: () => settings,
  save,
  announce,
  // The keys in the Re-acquire button's label and in the status texts.
  shown: () => {
    const r = shortcutText('reacquire');
    $('btn-reacquire').textContent = r ? `Re-acquire (${r})` : 'Re-acquire';
    pointerTag.statusText = stateText();
  },
});

// ---- practice: the Fitts' law task (practice.js) ----

setupPractice({ announce, pointer: pointerTag });

// ---- start-up ----

toControls();
shortcutPanel.show();
showState('idle');
if (resolutionParam?.error) showMessage(resolutionParam.error, { retry: false, camera: false, demo: false });
addEventListener('pagehide', stop);
await init();
corePointer = corePointerDefaults();
toControls();
refreshCameras();
if (params.has('demo')) start(true);
else if (params.has('start')) start(false);
// For scripts and tests: the running controller (the element's).
Object.defineProperty(globalThis, 'fingerMouse', { get: () => pointerTag.controller, configurable: true });
