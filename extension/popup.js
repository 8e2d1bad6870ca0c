// The popup: Start / Stop / Pause, the state, "Off on this site" (the
// active tab's), the camera's picture (a preview stream of the popup's own,
// stopped when the popup closes: the tracker's picture never leaves the
// offscreen document), and the settings.

import { sentBy } from './senders.js';
import { DEFAULT_SETTINGS, loadSettings, saveSettings, siteOf } from './settings.js';

/** The page's element of that id (its HTML has each one used here). @param {string} id @returns {any} */
const $ = (id) => document.getElementById(id);
/** @type {MediaStream | null} */
let preview = null;

const TRACKER = {
  searching: 'looking for the red marker: show it to the camera',
  tracking: 'following the fingertip',
  lost: 'the marker is lost: show it to the camera again',
  reconnecting: 'the camera stopped: reconnecting',
};

function describe(s) {
  if (s.phase === 'stopped') return s.message || 'Stopped.';
  if (s.phase === 'starting') return 'Starting the camera…';
  if (s.phase === 'permission') return 'finger-mouse needs the camera: allow it in the tab that opened, and the pointer starts.';
  if (s.phase === 'error') return `Stopped: ${s.message}`;
  if (s.off) return `Off on ${new URL(s.site).host}: the pointer does nothing on this site. Uncheck "Off on this site" to turn it back on.`;
  if (s.pageRuns) return 'Standing back: this page runs a finger pointer of its own. The extension comes back when it stops.';
  if (!s.reachable) {
    return 'Paused on this page: the browser lets no extension into it (browser pages, the Web Store, other extensions’ pages; a page open since before the install needs a reload). Switch to another tab.';
  }
  if (s.paused) return 'Paused: press Resume to move the pointer again.';
  return `On: ${TRACKER[s.tracker] ?? 'starting'}.`;
}

function show(s) {
  showSite();
  const on = s.phase === 'on' || s.phase === 'starting' || s.phase === 'permission';
  const hadFocus = /** @type {HTMLButtonElement | null} */ (document.activeElement);
  $('state').textContent = describe(s);
  $('start').disabled = on;
  $('stop').disabled = !on;
  $('pause').disabled = s.phase !== 'on';
  $('pause').textContent = s.paused ? 'Resume' : 'Pause';
  $('pause').setAttribute('aria-pressed', String(Boolean(s.paused)));
  // A button that just became disabled would drop the focus to the page.
  if (hadFocus?.disabled) (on ? $('stop') : $('start')).focus();
}

async function send(type, extra = {}) {
  const s = await chrome.runtime.sendMessage({ type, ...extra });
  if (s && !s.error) show(s);
}

async function startPreview() {
  const note = $('preview-note');
  try {
    const p = await navigator.permissions.query({ name: 'camera' });
    if (p.state !== 'granted') {
      note.textContent = 'The camera picture shows here once the camera is allowed.';
      return;
    }
    preview = await navigator.mediaDevices.getUserMedia({ video: { width: 320, height: 240 }, audio: false });
    const v = $('preview');
    v.srcObject = preview;
    v.hidden = false;
    note.textContent = '';
    await v.play().catch(() => {});
  } catch (e) {
    note.textContent = `No camera picture (${/** @type {any} */ (e).name ?? e}).`;
  }
}

function stopPreview() {
  for (const t of preview?.getTracks() ?? []) t.stop();
  preview = null;
}

/** The settings' controls: [setting, the control's id, 'checked' | 'number' | 'value']. */
const FORM = /** @type {const} */ ([
  ['dwell', 'dwell', 'checked'],
  ['dwellTime', 'dwell-time', 'number'],
  ['dwellRadius', 'dwell-radius', 'number'],
  ['dwellCooldown', 'dwell-cooldown', 'number'],
  ['sound', 'sound', 'checked'],
  ['soundVolume', 'sound-volume', 'number'],
  ['cursorSize', 'cursor-size', 'value'],
  ['cursorColor', 'cursor-color', 'value'],
  ['cursorContrast', 'cursor-contrast', 'value'],
  ['confirmSubmit', 'confirm-submit', 'checked'],
  ['switchClick', 'switch-click', 'checked'],
  ['mapping', 'mapping', 'value'],
  ['mirror', 'mirror', 'checked'],
]);

async function settingsForm() {
  /** The controls showing `s` (as checkSettings left them). @param {import('./settings.js').Settings} s */
  const fill = (s) => {
    for (const [key, id, kind] of FORM) {
      if (kind === 'checked') $(id).checked = s[key];
      else $(id).value = String(s[key]);
    }
    for (const id of ['dwell-time', 'dwell-radius', 'dwell-cooldown', 'confirm-submit']) $(id).disabled = !s.dwell;
    $('sound-volume').disabled = !s.sound;
  };
  fill(await loadSettings());
  // Only the latest change's answer fills the form (an earlier one would undo a control changed since).
  let saves = 0;
  const save = async () => {
    const mine = ++saves;
    /** @type {Record<string, unknown>} */
    const changes = {};
    for (const [key, id, kind] of FORM) {
      // An emptied number is its default (checkSettings clamps the rest).
      changes[key] = kind === 'checked' ? $(id).checked : kind === 'number' ? ($(id).value === '' ? DEFAULT_SETTINGS[key] : Number($(id).value)) : $(id).value;
    }
    const next = await saveSettings(changes);
    if (mine === saves) fill(next);
  };
  for (const [, id] of FORM) $(id).addEventListener('change', save);
}

/** The active tab's site, which "Off on this site" turns off and on (null: not a web page). */
/** @type {string | null} */
let site = null;

/** "Off on this site" for the active tab (the tab the pointer follows). */
async function showSite() {
  const [tab] = await chrome.tabs.query({ active: true, lastFocusedWindow: true });
  site = siteOf(tab?.url);
  const { offSites } = await loadSettings();
  $('site-off').disabled = site === null;
  $('site-off').checked = site !== null && offSites.includes(site);
  $('site-name').textContent = site ? `(${new URL(site).host})` : '(not a web page)';
}

async function toggleSite() {
  if (site === null) return;
  const here = site;
  const { offSites } = await loadSettings();
  await saveSettings({ offSites: $('site-off').checked ? [...offSites, here] : offSites.filter((o) => o !== here) });
}

async function keys() {
  const commands = await chrome.commands.getAll();
  const key = (name) => commands.find((c) => c.name === name)?.shortcut || 'not set';
  $('keys').textContent = `Keys: ${key('toggle')} starts or stops, ${key('pause')} pauses or resumes (chrome://extensions/shortcuts changes them).`;
}

$('start').addEventListener('click', () => send('fm-start'));
$('stop').addEventListener('click', () => send('fm-stop'));
$('pause').addEventListener('click', () => send('fm-pause'));
$('site-off').addEventListener('change', toggleSite);
chrome.runtime.onMessage.addListener((m, sender) => {
  if (m.type === 'fm-status' && sentBy(sender, 'service_worker.js', { tabless: true })) show(m.status);
  return false;
});
addEventListener('pagehide', stopPreview);

send('fm-status');
settingsForm();
keys();
startPreview();
