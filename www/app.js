// The finger-mouse page: a thin layer over the package's <finger-mouse>
// element (js/element.js), which runs the pointer and shows the camera
// picture, the status, Pause/Resume and the click window. The page adds
// only what is its own: the overlay drawn over the picture (slotted into
// the element's preview), the Fitts practice, the settings panel, its own
// copy for the library's error codes and states, ?start, ?demo, ?stamp, ?init=,
// ?resolution=, remappable shortcuts (www/shortcuts.js), and the choice of
// a second marker on the thumb and what clicks (dwell, pinch or both),
// passed to the element. Where the tips are, where the cursor goes, when a
// dwell or a pinch clicks and the Fitts statistics are all decided in Rust
// (src/), through js/.

import init, { DEFAULT_TARGETS, FingerMouseElement, Pointer, isFingerMouseEvent, listCameras } from '../js/index.js';
import { setupPractice } from './practice.js';
import { DEFAULT_SHORTCUT_KEYS, SHORTCUT_ACTIONS, checkShortcutKeys, isShortcutModifier, keyLabel, remapShortcut, shortcutFor } from './shortcuts.js';

const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);
const STORE = 'finger-mouse:settings';

const DEFAULTS = Object.freeze({
  camera: '',
  resolution: '640x480',
  mirror: null, // null: on for a camera facing the user, off for the demo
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
  region: 'whole',
  customRegion: null,
  // A second marker on the thumb ('off', 'blue', 'green'), and what clicks
  // with it ('both', 'pinch', 'dwell'): off, everything is as with one marker.
  thumb: 'off',
  clicks: 'both',
  // Single-key shortcuts (WCAG 2.1.4): on or off, each action's key
  // (remappable, '' for none), and a modifier they may require.
  shortcuts: true,
  shortcutKeys: DEFAULT_SHORTCUT_KEYS,
  shortcutModifier: '',
});

// The pointer settings the page leaves to the package: null in DEFAULTS,
// read from the core's own defaults (`new Pointer().options`) once it is
// loaded, so that the page restates no number (docs/results.md, "Pointer").
const POINTER_DEFAULTED = ['averageFrames', 'deadZone', 'oneEuro'];
// What the page saved before it left them to the package: the thesis rule.
// Saved as they were, they are dropped (the package's defaults then apply).
const OLD_POINTER_DEFAULTS = { averageFrames: 4, deadZone: 1.5, oneEuro: false };
let corePointer = {};

function readCorePointer() {
  const p = new Pointer({});
  try {
    const o = p.options;
    return { averageFrames: o.averageFrames, deadZone: o.deadZone, oneEuro: o.oneEuro };
  } finally {
    p.free();
  }
}

function load() {
  try {
    const saved = JSON.parse(localStorage.getItem(STORE) ?? '{}');
    if (POINTER_DEFAULTED.every((k) => saved[k] === OLD_POINTER_DEFAULTS[k])) {
      for (const k of POINTER_DEFAULTED) delete saved[k];
    }
    const s = { ...structuredClone(DEFAULTS), ...saved, overlay: { ...DEFAULTS.overlay, ...(saved.overlay ?? {}) } };
    // A saved map that no longer checks (edited by hand, an older page): the defaults.
    s.shortcutKeys = checkShortcutKeys(saved.shortcutKeys ?? {}).keys ?? { ...DEFAULT_SHORTCUT_KEYS };
    if (!isShortcutModifier(s.shortcutModifier)) s.shortcutModifier = '';
    return s;
  } catch {
    return structuredClone(DEFAULTS);
  }
}

let settings = load();
if (params.has('init')) settings.init = params.get('init') === 'manual' ? 'manual' : 'auto';
// ?resolution=WxH: the camera (and demo) size asked for, so that a setup can
// be linked and tested; a size the menu lacks is added to it. A bad value is
// said once the page is up (start-up, below) and the saved size is kept.
const resolutionParam = params.has('resolution') ? readResolution(params.get('resolution')) : null;
if (resolutionParam?.value) settings.resolution = resolutionParam.value;

/** `{value: 'WxH'}` for a size of 1–8192 px a side (the tracker's limit), else `{error}`. */
function readResolution(text) {
  const m = /^(\d{1,4})x(\d{1,4})$/.exec(text ?? '');
  const [w, h] = m ? [Number(m[1]), Number(m[2])] : [0, 0];
  if (w < 1 || h < 1 || w > 8192 || h > 8192) {
    return { error: `?resolution=${text} is not allowed: it must be WIDTHxHEIGHT in pixels, each from 1 to 8192 (such as 1280x720)` };
  }
  const value = `${w}x${h}`;
  const menu = $('resolution');
  if (![...menu.options].some((o) => o.value === value)) menu.add(new Option(`${w} × ${h}`, value));
  return { value };
}

function save() {
  try {
    localStorage.setItem(STORE, JSON.stringify(settings));
  } catch {
    // Private mode or storage off: settings then last for this visit.
  }
}

FingerMouseElement.define();
// The <finger-mouse> the page is built on (index.html).
const pointerTag = $('fm');
let fm = null;
let starting = false;
let lastSource = 'camera';
let mirrored = false;
const trail = [];
const TRAIL = 40;
const reducedMotion = matchMedia('(prefers-reduced-motion: reduce)');

// ---- announcements and status ----

// The page's copy for the element's status (a polite live region whose
// text settles before it is announced, so a flickering loss does not
// chatter); the keys named are the ones now mapped (see shortcutText).
function stateText() {
  return {
    idle: 'Idle: press Start camera or Try the demo.',
    starting: 'Starting the camera…',
    searching: 'Searching for the red marker: hold your taped finger in view, or click on it in the picture.',
    tracking: 'Tracking the fingertip.',
    lost: `Lost the marker: bring your finger back into view, or press ${shortcutText('reacquire') ?? 'the Re-acquire button'} to re-acquire.`,
    paused: `Pointer paused: dwell on Resume${shortcutText('pause') ? ` or press ${shortcutText('pause')}` : ''} to resume.`,
    reconnecting: 'The camera stopped: reconnecting…',
    stopped: 'Stopped.',
    error: 'The camera stopped.',
  };
}

/** The key (with its modifier) that does `action` now, or null when shortcuts are off or it has none. */
function shortcutText(action) {
  const k = settings.shortcutKeys[action];
  if (!settings.shortcuts || !k) return null;
  const mod = { '': '', 'alt-shift': 'Alt + Shift + ', 'ctrl-alt': 'Ctrl + Alt + ' }[settings.shortcutModifier];
  return `${mod}${keyLabel(k)}`;
}

function announce(text) {
  const live = $('live');
  live.textContent = '';
  // A fresh text node so that screen readers announce a repeated message too.
  requestAnimationFrame(() => (live.textContent = text));
}

/** The state row and body[data-state]; the element's status says it in words. */
function showState(state) {
  const st = $('st-state');
  st.textContent = state;
  st.dataset.state = state;
  document.body.dataset.state = state;
}

function showMessage(text, { retry = true, camera = true, demo = true, close = true } = {}) {
  stopCountdown();
  $('message-text').textContent = text;
  $('msg-retry').hidden = !retry;
  $('msg-camera').hidden = !camera;
  $('msg-demo').hidden = !demo;
  $('msg-close').hidden = !close;
  $('message').hidden = false;
}

function hideMessage() {
  stopCountdown();
  $('message').hidden = true;
}

// The countdown to the next try to reopen the camera: shown in the message,
// hidden from screen readers (the live region announces each try instead,
// and a changing text in the alert would be read out again and again).
let countdown = 0;
function startCountdown(at) {
  stopCountdown();
  const el = $('message-countdown');
  const tick = () => {
    const s = Math.max(0, (at - performance.now()) / 1000);
    el.textContent = s > 0 ? `Next try in ${s.toFixed(1)} s.` : 'Trying now…';
  };
  tick();
  countdown = setInterval(tick, 100);
}
function stopCountdown() {
  clearInterval(countdown);
  countdown = 0;
  $('message-countdown').textContent = '';
}

function onReconnecting(e) {
  const { attempt, attempts, delayMs, at } = e.detail;
  const secs = delayMs / 1000;
  const text = `The camera stopped (unplugged or taken by another program). Reconnecting: try ${attempt} of ${attempts}.`;
  showMessage(text, { retry: false, camera: false, demo: false, close: true });
  startCountdown(at);
  document.body.dataset.reconnect = `${attempt}/${attempts}`;
  announce(`The camera stopped. Reconnecting: try ${attempt} of ${attempts} in ${secs} ${secs === 1 ? 'second' : 'seconds'}.`);
}

function onReconnected() {
  hideMessage();
  delete document.body.dataset.error;
  document.body.dataset.reconnect = 'done';
  announce('The camera is back: tracking goes on.');
}

let statusAt = 0;
function showStatus(d) {
  if (d.time - statusAt < 250) return;
  statusAt = d.time;
  $('st-fps').textContent = `${fm.fps.toFixed(0)} fps, ${d.width}×${d.height}`;
  $('st-track').textContent = `${d.trackMs.toFixed(2)} ms`;
  $('st-conf').textContent = d.tip ? d.confidence.toFixed(2) : '–';
  $('st-neff').textContent = d.tip && fm.tracker?.particleCount ? d.nEff.toFixed(1) : '–';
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
    dwell: s.dwell ? { timeMs: s.dwellTime, radius: s.dwellRadius } : false,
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
  region: ['region', 'value'],
  thumb: ['thumb', 'value'],
  clicks: ['clicks', 'value'],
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
  $('dwell-time').disabled = $('dwell-radius').disabled = !settings.dwell;
  $('particles').disabled = settings.method === 'mean-shift';
  $('clicks').disabled = settings.thumb === 'off';
}

/** The element's two-marker options from the settings: the thumb's colour (or none) and what clicks. */
function applyHand() {
  const on = settings.thumb !== 'off';
  pointerTag.thumb = on ? settings.thumb : false;
  pointerTag.clicks = on ? settings.clicks : null;
}

function applyPointer() {
  if (!fm) return;
  try {
    fm.setPointerOptions(pointerOptions());
  } catch (e) {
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
    } catch (e) {
      settings[key] = before;
      showMessage(`That tracking setting is not allowed: ${e.message}`, { retry: false, camera: false, demo: false });
    }
    if (key === 'region' && v === 'custom' && !settings.customRegion) settings.customRegion = { x: 0.15, y: 0.15, width: 0.7, height: 0.7 };
    if (key === 'init' && v === 'auto' && fm && !fm.tracker) fm.reacquire();
    if (key === 'resolution' && fm && fm.source === 'camera') restart();
    // A new thumb marker needs a new tracker (a restart); what clicks changes at once.
    if (key === 'clicks') applyHand();
    if (key === 'thumb' && fm) restart();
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
    if (!settings.overlay.trail) trail.length = 0;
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

// The page's own copy for the library's error codes: the library's texts are
// neutral (they cannot know this page has a demo or a Re-acquire button).
const AND_THE_DEMO = 'Retry, pick another camera, or try the demo.';
const COPY = {
  'permission-denied': 'The browser was not allowed to use the camera. Allow camera access for this page (the camera icon in the address bar), then retry, or try the demo.',
  'no-camera': (e) =>
    e.cause?.name === 'OverconstrainedError'
      ? 'The chosen camera cannot deliver that picture: pick another camera or resolution, or try the demo.'
      : 'No camera was found. Plug one in and retry, or try the demo.',
  'camera-busy': (e) => `${e.message} ${/busy/.test(e.message) ? 'Close it and retry, pick another camera, or try the demo.' : AND_THE_DEMO}`,
  unsupported: (e) => `${e.message} Try the demo.`,
  // The fatal end of the track (the non-fatal notes say what happens next).
  'track-ended': (e) => (e.fatal === false ? e.message : `${e.message} ${AND_THE_DEMO}`),
  tracker: (e) => (e.message.startsWith('No marker') ? 'No red marker there: click on the tape, or drag a box round it.' : `${e.message} Press Re-acquire to start again.`),
};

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
  fm.addEventListener('frame', onFrame);
  fm.addEventListener('reconnecting', onReconnecting);
  fm.addEventListener('reconnected', onReconnected);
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
  trail.length = 0;
  document.body.classList.remove('running');
  $('btn-stop').disabled = true;
  clearOverlay();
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

const overlay = $('overlay');
const octx = overlay.getContext('2d');

function clearOverlay() {
  octx.clearRect(0, 0, overlay.width, overlay.height);
}

function onFrame(e) {
  const d = e.detail;
  dispatchEvent(new CustomEvent('fingermouse:frame', { detail: d }));
  showStatus(d);
  if (d.tip && settings.overlay.trail && !reducedMotion.matches) {
    trail.push(d.tip.x, d.tip.y);
    if (trail.length > TRAIL * 2) trail.splice(0, 2);
  }
  draw(d);
}

function draw(d) {
  if (overlay.width !== d.width || overlay.height !== d.height) {
    overlay.width = d.width;
    overlay.height = d.height;
  }
  clearOverlay();
  const scale = Math.max(1, d.width / 640);
  const ov = settings.overlay;
  const region = regionBox();
  if (ov.region && region) {
    octx.setLineDash([10 * scale, 6 * scale]);
    octx.lineWidth = 3 * scale;
    octx.strokeStyle = editingRegion ? '#ffd400' : '#00e5ff';
    octx.strokeRect(region.x, region.y, region.width, region.height);
    octx.setLineDash([]);
  }
  const t = fm?.tracker;
  if (t && ov.particles && t.particleCount) {
    const p = t.particles();
    octx.fillStyle = '#ffd400';
    const r = 2 * scale;
    for (let i = 0; i < p.length; i += 3) octx.fillRect(p[i] - r / 2, p[i + 1] - r / 2, r, r);
  }
  if (ov.trail && trail.length > 2) {
    octx.strokeStyle = '#00ff66';
    octx.lineWidth = 3 * scale;
    octx.beginPath();
    octx.moveTo(trail[0], trail[1]);
    for (let i = 2; i < trail.length; i += 2) octx.lineTo(trail[i], trail[i + 1]);
    octx.stroke();
  }
  if (t && ov.window) {
    const w = t.window;
    octx.lineWidth = 3 * scale;
    octx.strokeStyle = d.tip ? '#ffffff' : '#ff3b3b';
    octx.strokeRect(w.x, w.y, w.width, w.height);
    octx.strokeStyle = '#000000';
    octx.lineWidth = 1 * scale;
    octx.strokeRect(w.x - 2 * scale, w.y - 2 * scale, w.width + 4 * scale, w.height + 4 * scale);
  }
  if (d.gesture) drawThumb(d, t, scale);
  if (drag?.box) {
    const b = drag.box;
    octx.setLineDash([6 * scale, 4 * scale]);
    octx.lineWidth = 2 * scale;
    octx.strokeStyle = '#ffffff';
    octx.strokeRect(b.x, b.y, b.width, b.height);
    octx.setLineDash([]);
  }
}

// The thumb's ring (its tape's colour, the marker's size) and, when both
// tips are seen, the line between them: yellow while they pinch.
const THUMB_RING = { blue: '#4d9bff', green: '#33d17a' };
function drawThumb(d, t, scale) {
  const thumb = d.gesture.thumb;
  if (!thumb) return;
  if (d.tip) {
    octx.lineWidth = 2 * scale;
    octx.strokeStyle = pointerTag.gesture === 'open' ? 'rgba(255, 255, 255, 0.7)' : '#ffd400';
    octx.beginPath();
    octx.moveTo(d.tip.x, d.tip.y);
    octx.lineTo(thumb.x, thumb.y);
    octx.stroke();
  }
  const r = Math.max(8 * scale, (t?.thumbSize ?? 0) / 2);
  for (const [color, width] of [['#000000', 5], [THUMB_RING[settings.thumb] ?? THUMB_RING.blue, 3]]) {
    octx.lineWidth = width * scale;
    octx.strokeStyle = color;
    octx.beginPath();
    octx.arc(thumb.x, thumb.y, r, 0, 2 * Math.PI);
    octx.stroke();
  }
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

let drag = null;
let editingRegion = false;

function cameraPoint(e) {
  const r = overlay.getBoundingClientRect();
  const w = fm?.width || overlay.width;
  const h = fm?.height || overlay.height;
  let x = ((e.clientX - r.left) / r.width) * w;
  const y = ((e.clientY - r.top) / r.height) * h;
  if (mirrored) x = w - x;
  return { x, y };
}

const boxOf = (a, b) => ({ x: Math.min(a.x, b.x), y: Math.min(a.y, b.y), width: Math.abs(a.x - b.x), height: Math.abs(a.y - b.y) });

const stage = $('stage');
stage.addEventListener('pointerdown', (e) => {
  if (!fm || isFingerMouseEvent(e) || e.button !== 0) return;
  const p = cameraPoint(e);
  const region = regionBox();
  const inside = region && p.x >= region.x && p.x <= region.x + region.width && p.y >= region.y && p.y <= region.y + region.height;
  drag = { start: p, box: null, move: editingRegion && inside ? region : null };
  stage.setPointerCapture(e.pointerId);
  e.preventDefault();
});
stage.addEventListener('pointermove', (e) => {
  if (!drag || isFingerMouseEvent(e)) return;
  const p = cameraPoint(e);
  if (drag.move) {
    const r = drag.move;
    setCustomRegion({ x: r.x + p.x - drag.start.x, y: r.y + p.y - drag.start.y, width: r.width, height: r.height });
  } else if (Math.hypot(p.x - drag.start.x, p.y - drag.start.y) > 4) {
    drag.box = boxOf(drag.start, p);
  }
});
stage.addEventListener('pointerup', (e) => {
  if (!drag || isFingerMouseEvent(e)) return;
  const d = drag;
  drag = null;
  if (!fm || d.move) return;
  if (editingRegion) {
    if (d.box && d.box.width > 20 && d.box.height > 20) setCustomRegion(d.box);
    return;
  }
  if (d.box && d.box.width >= 4 && d.box.height >= 4) fm.initBox(d.box);
  else fm.initAt(d.start.x, d.start.y);
});
stage.addEventListener('pointercancel', () => (drag = null));

function setCustomRegion(r) {
  const w = fm.width;
  const h = fm.height;
  const width = Math.min(r.width, w);
  const height = Math.min(r.height, h);
  const x = Math.max(0, Math.min(w - width, r.x));
  const y = Math.max(0, Math.min(h - height, r.y));
  settings.customRegion = { x: x / w, y: y / h, width: width / w, height: height / h };
  settings.region = 'custom';
  $('region').value = 'custom';
  save();
  applyPointer();
}

function toggleRegionEdit(on = !editingRegion) {
  editingRegion = on;
  $('btn-region').setAttribute('aria-pressed', String(on));
  stage.classList.toggle('editing', on);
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
  showShortcuts();
  toggleRegionEdit(false);
  if (fm) {
    setMirror(fm.source === 'demo' ? false : true);
    fm.setTrackerOptions(trackerOptions());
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
  if (e.key === 'Escape' && editingRegion && !e.ctrlKey && !e.metaKey && !e.altKey) return toggleRegionEdit(false);
  if (!settings.shortcuts) return;
  const action = shortcutFor(e, settings.shortcutKeys, settings.shortcutModifier);
  if (!action) return;
  const t = e.composedPath()[0];
  const typing = t instanceof HTMLInputElement || t instanceof HTMLSelectElement || t instanceof HTMLTextAreaElement || t?.isContentEditable;
  // Without a modifier a key typed into a field is the field's, and the
  // space bar on a button or link presses it.
  if (!settings.shortcutModifier && typing) return;
  const onButton = t instanceof HTMLButtonElement || t instanceof HTMLAnchorElement;
  if (!settings.shortcutModifier && settings.shortcutKeys[action] === ' ' && onButton) return;
  e.preventDefault();
  SHORTCUT_DO[action]();
});

/** Shows the keys now mapped: the fields, the key list, the button labels, the status texts. */
function showShortcuts() {
  const on = settings.shortcuts;
  for (const action of Object.keys(SHORTCUT_ACTIONS)) {
    $(`key-${action}`).value = keyLabel(settings.shortcutKeys[action]);
    $(`key-${action}`).disabled = !on;
    $(`kbd-${action}`).textContent = shortcutText(action) ?? 'none';
  }
  $('key-modifier').value = settings.shortcutModifier;
  $('key-modifier').disabled = !on;
  const r = shortcutText('reacquire');
  $('btn-reacquire').textContent = r ? `Re-acquire (${r})` : 'Re-acquire';
  pointerTag.statusText = stateText();
}

function shortcutError(text) {
  $('key-error').textContent = text;
}

for (const action of Object.keys(SHORTCUT_ACTIONS)) {
  $(`key-${action}`).addEventListener('change', (e) => {
    const r = remapShortcut(settings.shortcutKeys, action, e.target.value);
    if (r.error) {
      // Refused: the field goes back to the key in use, and the alert says why.
      shortcutError(`Not changed: ${r.error}.`);
    } else {
      shortcutError('');
      settings.shortcutKeys = r.keys;
      save();
    }
    showShortcuts();
  });
}
$('key-modifier').addEventListener('change', (e) => {
  settings.shortcutModifier = isShortcutModifier(e.target.value) ? e.target.value : '';
  shortcutError('');
  save();
  showShortcuts();
});
$('shortcuts').addEventListener('change', showShortcuts);
$('keys-reset').addEventListener('click', () => {
  settings.shortcutKeys = { ...DEFAULT_SHORTCUT_KEYS };
  settings.shortcutModifier = '';
  shortcutError('');
  save();
  showShortcuts();
  announce('The shortcut keys are back to Space, R and D.');
});

// ---- practice: the Fitts' law task (practice.js) ----

setupPractice({ announce, pointer: pointerTag });

// ---- start-up ----

toControls();
showShortcuts();
showState('idle');
if (resolutionParam?.error) showMessage(resolutionParam.error, { retry: false, camera: false, demo: false });
addEventListener('pagehide', stop);
await init();
corePointer = readCorePointer();
toControls();
refreshCameras();
if (params.has('demo')) start(true);
else if (params.has('start')) start(false);
// For scripts and tests: the running controller (the element's).
Object.defineProperty(globalThis, 'fingerMouse', { get: () => pointerTag.controller, configurable: true });
