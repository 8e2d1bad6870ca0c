// The extension's service worker: starts and stops the pointer, owns the
// offscreen document (camera + tracker), and relays each frame's pointer
// state to the content script of the tab that is active now. It follows tab
// switches, window focus and navigation; on a page where no content script
// runs (browser pages, the Web Store, other extensions' pages:
// docs/extension.md), and on a site the person turned it off on (the
// settings' offSites), and on a page that runs a finger pointer of its own
// (<html data-finger-mouse>, js/presence.js: one pointer at a time), the
// pointer pauses and the popup says why. It
// injects the page-world script (page_world.js) into the page the pointer
// is on when that page's content script asks.
//
// Messages (chrome.runtime): from the popup fm-start, fm-stop, fm-pause
// {paused?}, fm-status; from the offscreen document fm-offscreen-ready,
// fm-frame {state, tracker}, fm-error {code, message}; from content scripts
// fm-ready / fm-viewport {width, height, pagePointer}, fm-go {action}
// (the go toolbar: back, forward, reload, tabs, zoom, pause and resume),
// fm-switch {code, repeat, typing, modified} or {pad, buttons} (a key or a
// gamepad's buttons on the page, answered with {click}), fm-dwell {onWindow, guard?}
// (answered with {gesture, action, pressed, armed}), fm-scroll-dwell {x, y,
// onWindow} (a dwell while the scroll takes dwells; answered with {taken}),
// fm-choose {action}
// (answered with {action, pressed, armed}) and fm-attach (answered with {channel}, once the
// page-world script listens on it); from the camera tab
// fm-camera-granted. To the offscreen document: {to: 'offscreen', type:
// fm-target | fm-settings | fm-pause | fm-stop}. To a tab: fm-hello
// (answered with its viewport), fm-frame {state (with the click window's
// {action, pressed, armed, shown}, the switch's keys, switchKeys, and the
// scroll's {dx, dy, scrolling, takesDwells, originX, originY}), sentAt},
// fm-leave, fm-cursor (answered with the
// cursor's state, for the tests and debugging: cursors()). Everything the
// popup shows goes out as fm-status.
//
// The click window's state (which action the next dwell makes, whether a
// drag holds the button) is the package's ClickWindow (Rust,
// src/pointer/click_window.rs), one for the whole browser, here: it follows
// the pointer from tab to tab, and a tab change or a pause lets go of a held
// drag. So is the Scroll action's Autoscroll: each frame's step goes to the
// page with the frame. Only the extension's own scripts reach these messages (the
// manifest has no externally_connectable), never a page's scripts, and each
// message is taken only from the sender that has a reason to send it
// (SENDERS): a content script, which runs inside web pages, cannot start or
// stop the pointer, nor pass itself off as the offscreen document; it
// pauses and resumes it only as the go toolbar's Pause and Resume (fm-go),
// which a dwell presses on the page.
// The settings in chrome.storage.local are the extension pages' and the
// service worker's only (TRUSTED_CONTEXTS).

import initWasm from '../pkg/finger_mouse.js';
import { Autoscroll, ClickWindow, Switch } from '../js/extras.js';
import { pageWorld } from './page_world.js';
import { sentBy } from './senders.js';
import { checkSettings, cursorStyleOf, loadSettings, siteOf } from './settings.js';

const OFFSCREEN = 'offscreen.html';

/**
 * phase: 'stopped' | 'starting' | 'permission' (waiting for the camera
 * permission in the camera tab) | 'on' | 'error'.
 */
const status = {
  phase: 'stopped',
  paused: false,
  tabId: null,
  reachable: false,
  viewport: null,
  /** The site of the pointer's page (its origin, or null), and whether the person turned the pointer off there. */
  site: null,
  off: false,
  /** Whether the pointer's page runs a finger pointer of its own (`<html data-finger-mouse>`): the extension stands back there. */
  pageRuns: false,
  tracker: null,
  message: '',
  frames: 0,
};
/** The offscreen document's answer to fm-stop: its camera tracks' readyState. */
let lastStop = null;
/** The last frame's pointer state. */
let lastState = null;
let permissionTab = null;
/** The click window (loaded with the wasm module on the first use). */
/** @type {Promise<ClickWindow> | null} */
let clickWindow = null;
/** The wasm module, loaded once (for the click window, the scroll and the switch). @type {Promise<unknown> | null} */
let wasm = null;
const loadWasm = () => (wasm ??= initWasm());
const loadClickWindow = () => (clickWindow ??= loadWasm().then(() => {
  scroller = new Autoscroll();
  return new ClickWindow();
}));
/** The click window's Scroll (made with the click window): begun on a dwell's 'scroll', stepped on every frame. @type {Autoscroll | null} */
let scroller = null;
/** The last frame's time (its sentAt, ms since the epoch): the scroll's clock. */
let lastFrameAt = 0;
/**
 * The switch (settings.switchClick): the package's Switch, which judges the
 * keys and gamepad buttons the pointer's page reports (fm-switch); made
 * with the wasm module once the settings turn it on, freed when they turn
 * it off. `switchKeys`: its keys, which each frame tells the page (null:
 * off), so that the page keeps them from itself at once.
 */
/** @type {Switch | null} */
let switchClick = null;
/** @type {'any' | string[] | null} */
let switchKeys = null;
async function useSwitch(on) {
  if (!on) {
    switchClick?.free();
    switchClick = switchKeys = null;
    return;
  }
  if (switchClick) return;
  await loadWasm();
  switchClick ??= new Switch();
  switchKeys = switchClick.keys;
}

/**
 * A key (or a gamepad's buttons) on the pointer's page: whether it clicks
 * now ({click}), by the Switch's rules; the page sends the click through
 * its click window as a dwell's (fm-dwell).
 */
function switchPress(m) {
  if (!switchClick) return { click: false };
  const t = performance.now();
  if (m.pad !== undefined) return { click: switchClick.gamepadButtons(m.pad, m.buttons, t) };
  return { click: switchClick.keyDown(m.code, m.repeat, m.typing, m.modified, t) === 'click' };
}

/** The click window's state as the content script shows it; the defaults until it is loaded. */
let actions = { action: 'click', pressed: false, armed: false };
/** The settings in force, kept up to date from chrome.storage.local; settingsLoaded resolves once they are read. */
let settings = checkSettings();
/** The cursor's look from the settings, sent with each frame (content scripts have no chrome.storage: see setAccessLevel). */
let cursorStyle = cursorStyleOf(settings);
const settingsLoaded = loadSettings().then(
  (s) => {
    cursorStyle = cursorStyleOf(s);
    return (settings = s);
  },
  () => settings,
);
settingsLoaded.then((s) => useSwitch(s.switchClick)).catch((e) => console.error('finger-mouse: switch:', e));
// Content scripts may read and write chrome.storage.local unless told
// otherwise; they have no use for it. (Set on every start of the worker;
// onStartup makes it start with the browser.)
chrome.storage.local.setAccessLevel({ accessLevel: 'TRUSTED_CONTEXTS' }).catch((e) => console.error('finger-mouse: storage access level:', e));
chrome.runtime.onStartup.addListener(() => {});

/** The click window's state as the content script shows it: the action, whether a drag holds the button, whether a guarded target is armed. */
const stateOf = (w) => ({ action: w.action, pressed: w.pressed, armed: w.armed !== undefined });

/**
 * A dwell completed, on the click window or not: the gesture it makes
 * (ClickWindow.dwell). `guard`: the content script's key of the submit
 * button dwelt on; with "Confirm submit buttons" on, the first dwell on it
 * only arms it ('confirm') and a second one on the same key clicks.
 */
async function dwell(onWindow, guard) {
  const w = await loadClickWindow();
  const key = settings.confirmSubmit && Number.isSafeInteger(guard) && guard > 0 ? guard : undefined;
  const gesture = w.dwell(Boolean(onWindow), key);
  // The scroll begins where the pointer is (no button).
  const at = /** @type {{ x: number, y: number } | null} */ (lastState);
  if (gesture === 'scroll' && at) scroller?.begin(at.x, at.y, lastFrameAt);
  actions = stateOf(w);
  return { gesture, ...actions };
}

/** A dwell while the scroll takes dwells (fm-scroll-dwell): whether it takes this one at (x, y), on the click window or not (Autoscroll.dwell). */
function scrollDwell(x, y, onWindow) {
  return { taken: Boolean(scroller?.dwell(Number(x), Number(y), Boolean(onWindow))) };
}

/**
 * The scroll's step for the frame `state` at `t` (ms): what the content
 * script scrolls by, and whether it takes dwells; null before the click
 * window is loaded. No scroll zones here (the page's option only).
 */
function scrollStep(state, t) {
  if (!scroller) return null;
  const seen = state.status === 'tracking' || state.status === 'still';
  const viewport = /** @type {{ height: number } | null} */ (status.viewport);
  scroller.update(seen ? state.x : NaN, seen ? state.y : NaN, t, viewport?.height ?? NaN, false);
  return { dx: scroller.stepX, dy: scroller.stepY, scrolling: scroller.scrolling, takesDwells: scroller.takesDwells, originX: scroller.originX, originY: scroller.originY };
}

async function choose(action) {
  const w = await loadClickWindow();
  try {
    w.choose(action);
  } catch {
    // Not an action: nothing changes.
  }
  actions = stateOf(w);
  return actions;
}

/** Lets go of a held drag (the page driver sends the release where the pointer was) and disarms a guarded target. */
function cancelDrag() {
  if (!clickWindow) return;
  clickWindow.then((w) => {
    w.cancel();
    scroller?.cancel();
    actions = stateOf(w);
  });
}

/**
 * Injects the page-world script into the sender's document (the pointer's
 * page, frame 0) with a new random channel, which only that page's content
 * script gets (as the answer to its fm-attach).
 */
async function attachPageWorld(sender) {
  const channel = crypto.randomUUID();
  await chrome.scripting.executeScript({
    target: { tabId: sender.tab.id, documentIds: [sender.documentId] },
    world: 'MAIN',
    injectImmediately: true,
    func: pageWorld,
    args: [channel],
  });
  return { channel };
}

/** The state of each tab's cursor, as its content script answers fm-cursor (tabs without one are left out). */
async function cursors() {
  const tabs = await chrome.tabs.query({});
  const states = await Promise.all(tabs.map((t) => chrome.tabs.sendMessage(t.id, { type: 'fm-cursor' }, { frameId: 0 }).then((c) => ({ tabId: t.id, ...c }), () => null)));
  return states.filter(Boolean);
}

// For the tests and for debugging from the service worker's console.
globalThis.fingerMouse = {
  cursors,
  status,
  get lastStop() {
    return lastStop;
  },
  get lastState() {
    return lastState;
  },
  get actions() {
    return actions;
  },
  /** Whether the click window's Scroll runs. */
  get scrolling() {
    return Boolean(scroller?.scrolling);
  },
  start,
  stop,
  setPaused,
  command,
  choose,
};

function broadcast() {
  const { frames: _f, ...s } = status;
  chrome.runtime.sendMessage({ type: 'fm-status', status: s }).catch(() => {});
}

function set(changes) {
  Object.assign(status, changes);
  chrome.storage.session.set({ running: status.phase === 'on' || status.phase === 'starting', paused: status.paused }).catch(() => {});
  broadcast();
}

/** Whether the pointer is running (or its camera opening): only then are tabs followed. */
const running = () => status.phase === 'starting' || status.phase === 'on';

const toOffscreen = (msg) => chrome.runtime.sendMessage({ to: 'offscreen', ...msg }).catch(() => {});

async function hasOffscreen() {
  const contexts = await chrome.runtime.getContexts({ contextTypes: ['OFFSCREEN_DOCUMENT'] });
  return contexts.length > 0;
}

/** Opens the camera in the offscreen document (it asks for its settings with fm-offscreen-ready). */
async function start() {
  if (running()) return;
  set({ phase: 'starting', message: '', tracker: null });
  await followActiveTab();
  // One left over (a service worker restarted mid-start) would never ask
  // for its settings again: start afresh.
  if (await hasOffscreen()) await chrome.offscreen.closeDocument().catch(() => {});
  await chrome.offscreen.createDocument({
    url: OFFSCREEN,
    reasons: ['USER_MEDIA'],
    justification: 'The camera picture is tracked here to move the pointer; it never leaves this document.',
  });
}

/** Stops the camera (its tracks end) and closes the offscreen document. */
async function stop() {
  if (await hasOffscreen()) {
    lastStop = (await chrome.runtime.sendMessage({ to: 'offscreen', type: 'fm-stop' }).catch(() => null)) ?? { tracks: [] };
    await chrome.offscreen.closeDocument().catch(() => {});
  }
  leaveTab(status.tabId);
  set({ phase: 'stopped', tracker: null, message: '', tabId: null, reachable: false, viewport: null, site: null, off: false, pageRuns: false });
}

function setPaused(paused) {
  if (paused) cancelDrag();
  set({ paused });
  toOffscreen({ type: 'fm-pause', paused });
}

function leaveTab(tabId) {
  cancelDrag();
  if (tabId !== null) chrome.tabs.sendMessage(tabId, { type: 'fm-leave' }).catch(() => {});
}

/** The pointer's page is now tab `tabId`'s (reachable when its content script answers and its site is not off). */
async function target(tabId) {
  // The same page, still reached or still off (a window got the focus back): nothing changes.
  if (tabId === status.tabId && (status.reachable || status.off || status.pageRuns)) return;
  if (tabId !== status.tabId) leaveTab(status.tabId);
  set({ tabId, reachable: false, viewport: null, site: null, off: false, pageRuns: false });
  toOffscreen({ type: 'fm-target', reachable: false });
  if (tabId !== null) await hello(tabId);
}

/**
 * Asks tab `tabId`'s content script for its viewport: reached when it
 * answers; when none does (the document went away), unreachable until the
 * next document's content script says fm-ready. On a site where the
 * pointer is off it asks nothing.
 */
async function hello(tabId) {
  const tab = await chrome.tabs.get(tabId).catch(() => null);
  if (status.tabId !== tabId || (await offOn(tabId, tab?.url))) return;
  const viewport = await chrome.tabs.sendMessage(tabId, { type: 'fm-hello' }, { frameId: 0 }).catch(() => null);
  if (status.tabId !== tabId) return;
  if (viewport) reached(tabId, viewport);
  else unreachable();
}

/**
 * Whether the person turned the pointer off on the site of `url`, tab
 * `tabId`'s page (the settings' offSites). If so the pointer leaves that
 * page (its page-world script detaches, its cursor goes), pauses, and sends
 * nothing there; the popup says so.
 */
async function offOn(tabId, url) {
  const site = siteOf(url);
  await settingsLoaded;
  const off = site !== null && settings.offSites.includes(site);
  if (off && !status.off) leaveTab(tabId);
  set({ site, off, ...(off && { reachable: false }) });
  if (off) toOffscreen({ type: 'fm-target', reachable: false });
  return off;
}

/** The pointer's page's content script said its viewport (fm-ready, fm-viewport): reached, unless its site is off. */
async function reachedFrom(sender, viewport) {
  if (!(await offOn(sender.tab.id, sender.url)) && status.tabId === sender.tab.id) reached(sender.tab.id, viewport);
}

function unreachable() {
  if (!status.reachable) return;
  set({ reachable: false });
  toOffscreen({ type: 'fm-target', reachable: false });
}

/**
 * Tab `tabId`'s content script answered with its viewport: reached, unless
 * the page runs a finger pointer of its own; then the extension stands back
 * (its cursor and page-world script leave, no frame goes there) until the
 * content script says the page's pointer stopped.
 */
function reached(tabId, { width, height, pagePointer }) {
  if (pagePointer) {
    if (!status.pageRuns) leaveTab(tabId);
    set({ reachable: false, viewport: null, pageRuns: true });
    toOffscreen({ type: 'fm-target', reachable: false });
    return;
  }
  const viewport = { width, height };
  set({ reachable: true, viewport, pageRuns: false });
  toOffscreen({ type: 'fm-target', reachable: true, viewport, tabId });
}

async function followActiveTab() {
  const [tab] = await chrome.tabs.query({ active: true, lastFocusedWindow: true });
  await target(tab?.id ?? null);
}

async function openPermissionTab() {
  await chrome.offscreen.closeDocument().catch(() => {});
  set({ phase: 'permission', message: '' });
  const tab = await chrome.tabs.create({ url: 'camera.html' });
  permissionTab = tab.id;
}

/** Chromium's zoom levels, as its menu steps through them. */
const ZOOM_LEVELS = [0.25, 0.33, 0.5, 0.67, 0.75, 0.8, 0.9, 1, 1.1, 1.25, 1.5, 1.75, 2, 2.5, 3, 4, 5];

/**
 * The go toolbar's `action` on tab `tabId` (the pointer's page): back,
 * forward, reload, the previous or next tab of its window (round), the
 * next zoom level out or in, or pause and resume (the toolbar's Pause,
 * which says Resume while paused: the one control a dwell presses then). Resolves with {action}; rejects where the
 * browser cannot (no page to go back to).
 * @param {number} tabId
 * @param {string} action
 */
async function go(tabId, action) {
  if (action === 'back') await chrome.tabs.goBack(tabId);
  else if (action === 'forward') await chrome.tabs.goForward(tabId);
  else if (action === 'reload') await chrome.tabs.reload(tabId);
  else if (action === 'previous-tab' || action === 'next-tab') {
    const tab = await chrome.tabs.get(tabId);
    const tabs = await chrome.tabs.query({ windowId: tab.windowId });
    const i = tabs.findIndex((t) => t.id === tabId);
    const next = tabs[(i + (action === 'next-tab' ? 1 : tabs.length - 1)) % tabs.length];
    if (next?.id !== undefined) await chrome.tabs.update(next.id, { active: true });
  } else if (action === 'pause' || action === 'resume') {
    setPaused(action === 'pause');
  } else if (action === 'zoom-in' || action === 'zoom-out') {
    const now = await chrome.tabs.getZoom(tabId);
    const level = action === 'zoom-in' ? ZOOM_LEVELS.find((z) => z > now + 1e-3) : ZOOM_LEVELS.findLast((z) => z < now - 1e-3);
    if (level !== undefined) await chrome.tabs.setZoom(tabId, level);
  } else throw new Error(`fm-go: no action ${action}`);
  return { action };
}

function onFrame({ state, tracker, sentAt }) {
  if (status.phase !== 'on') return;
  status.frames++;
  lastState = state;
  lastFrameAt = sentAt;
  if (tracker !== status.tracker) set({ tracker });
  const tabId = status.tabId;
  if (!status.reachable || tabId === null) return;
  const scroll = scrollStep(state, sentAt);
  chrome.tabs.sendMessage(tabId, { type: 'fm-frame', state: { ...state, actions: { ...actions, shown: settings.dwell }, switchKeys, scroll, cursorStyle }, sentAt }).catch(() => {
    // The page went away (navigation, closed) or never had our script.
    if (status.tabId === tabId) unreachable();
  });
}

const fromPopup = (s) => sentBy(s, 'popup.html');
const fromOffscreen = (s) => sentBy(s, OFFSCREEN, { tabless: true });
const fromCameraTab = (s) => sentBy(s, 'camera.html');
/** The content script of the page the pointer is on (its top frame), while the pointer runs. */
const fromPointerPage = (s) => s.id === chrome.runtime.id && running() && s.frameId === 0 && s.tab?.id === status.tabId;
/** …and reaches it (not on a site where it is off). */
const fromReachedPage = (s) => fromPointerPage(s) && status.reachable;

/**
 * Who may send each message; a message from anyone else is answered with
 * an error and does nothing. (The keyboard commands come from
 * chrome.commands, here.)
 */
const SENDERS = {
  'fm-start': fromPopup,
  'fm-stop': fromPopup,
  'fm-pause': fromPopup,
  'fm-status': fromPopup,
  'fm-camera-granted': fromCameraTab,
  'fm-offscreen-ready': fromOffscreen,
  'fm-started': fromOffscreen,
  'fm-frame': fromOffscreen,
  'fm-error': fromOffscreen,
  'fm-ready': fromPointerPage,
  'fm-viewport': fromPointerPage,
  'fm-dwell': fromReachedPage,
  'fm-scroll-dwell': fromReachedPage,
  'fm-choose': fromReachedPage,
  'fm-attach': fromReachedPage,
  'fm-go': fromReachedPage,
  'fm-switch': fromReachedPage,
};

chrome.runtime.onMessage.addListener((m, sender, reply) => {
  if (m.to === 'offscreen' || !Object.hasOwn(SENDERS, m.type)) return false;
  if (!SENDERS[m.type](sender)) {
    reply({ error: `${m.type} is not taken from ${sender.url ?? 'this sender'}` });
    return false;
  }
  switch (m.type) {
    case 'fm-start':
      start().then(() => reply(status), (e) => reply({ error: String(e) }));
      return true;
    case 'fm-stop':
      stop().then(() => reply(status));
      return true;
    case 'fm-pause':
      setPaused(m.paused ?? !status.paused);
      reply(status);
      return false;
    case 'fm-status':
      reply(status);
      return false;
    case 'fm-offscreen-ready':
      settingsLoaded.then(() => reply({ settings, paused: status.paused, reachable: status.reachable, viewport: status.viewport }));
      return true;
    case 'fm-started':
      set({ phase: 'on', message: '' });
      return false;
    case 'fm-frame':
      onFrame(m);
      return false;
    case 'fm-error':
      if (m.code === 'permission-denied' && status.phase === 'starting') openPermissionTab();
      else chrome.offscreen.closeDocument().catch(() => {}).then(() => set({ phase: 'error', message: m.message }));
      return false;
    case 'fm-camera-granted':
      if (status.phase === 'permission') {
        set({ phase: 'stopped' });
        start();
      }
      return false;
    case 'fm-dwell':
    case 'fm-choose':
    case 'fm-attach':
      (m.type === 'fm-dwell' ? dwell(m.onWindow, m.guard) : m.type === 'fm-choose' ? choose(m.action) : attachPageWorld(sender)).then(reply, (e) =>
        reply({ error: String(e) }),
      );
      return true;
    case 'fm-scroll-dwell':
      reply(scrollDwell(m.x, m.y, m.onWindow));
      return false;
    case 'fm-ready':
    case 'fm-viewport':
      reachedFrom(sender, m);
      return false;
    case 'fm-go':
      go(sender.tab.id, m.action).then(reply, (e) => reply({ error: String(e) }));
      return true;
    case 'fm-switch':
      try {
        reply(switchPress(m));
      } catch (e) {
        reply({ error: String(e) });
      }
      return false;
    default:
      return false;
  }
});

chrome.tabs.onActivated.addListener(({ tabId }) => {
  if (running()) target(tabId);
});
chrome.windows.onFocusChanged.addListener((windowId) => {
  if (running() && windowId !== chrome.windows.WINDOW_ID_NONE) followActiveTab();
});
chrome.tabs.onUpdated.addListener((tabId, info) => {
  // The pointer's tab loads or has loaded: a navigation to a new document
  // (whose content script says fm-ready when it runs), or one within the
  // same document (history.pushState, replaceState, a hash change), for
  // which Chromium sends the same 'loading' and 'complete' and the content
  // script stays. Either way it is asked again. (Updates without a status,
  // such as a title changing, do not move the page.)
  if (running() && tabId === status.tabId && info.status) hello(tabId);
});
chrome.tabs.onRemoved.addListener((tabId) => {
  if (tabId === status.tabId) set({ tabId: null, reachable: false });
  if (tabId === permissionTab) {
    permissionTab = null;
    if (status.phase === 'permission') set({ phase: 'stopped', message: 'The camera was not allowed: finger-mouse needs it to see the fingertip.' });
  }
});
chrome.storage.onChanged.addListener((changes, area) => {
  if (area !== 'local' || !changes.settings) return;
  const before = settings;
  settings = checkSettings(changes.settings.newValue);
  cursorStyle = cursorStyleOf(settings);
  toOffscreen({ type: 'fm-settings', settings });
  useSwitch(settings.switchClick).catch((e) => console.error('finger-mouse: switch:', e));
  // A site turned off or on: the pointer's page is looked at again.
  if (running() && status.tabId !== null && String(before.offSites) !== String(settings.offSites)) hello(status.tabId);
});
/** A keyboard command (manifest `commands`): 'toggle' starts or stops, 'pause' pauses or resumes. */
function command(name) {
  if (name === 'toggle') return status.phase === 'stopped' || status.phase === 'error' ? start() : stop();
  if (name === 'pause' && status.phase === 'on') setPaused(!status.paused);
  return undefined;
}
chrome.commands.onCommand.addListener(command);

// A service worker that was stopped and started again while the offscreen
// document ran: take the pointer up again where it was.
(async () => {
  const { running, paused } = await chrome.storage.session.get(['running', 'paused']);
  if (running && (await hasOffscreen())) {
    set({ phase: 'on', paused: Boolean(paused) });
    await followActiveTab();
  }
})();
