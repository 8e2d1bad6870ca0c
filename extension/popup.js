// The popup: Start / Stop / Pause, the state, "Off on this site" (the
// active tab's), the camera's picture (a preview stream of the popup's own,
// stopped when the popup closes: the tracker's picture never leaves the
// offscreen document), and the settings.

import { sentBy } from './senders.js';
import { DEFAULT_SETTINGS, DWELL_TIME_MAX, DWELL_TIME_MIN, loadSettings, saveSettings, siteOf } from './settings.js';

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

async function settingsForm() {
  const s = await loadSettings();
  $('dwell').checked = s.dwell;
  $('dwell-time').value = s.dwellTime;
  $('dwell-time').min = DWELL_TIME_MIN;
  $('dwell-time').max = DWELL_TIME_MAX;
  $('dwell-time').disabled = !s.dwell;
  $('confirm-submit').checked = s.confirmSubmit;
  $('confirm-submit').disabled = !s.dwell;
  $('switch-click').checked = s.switchClick;
  $('mapping').value = s.mapping;
  $('mirror').checked = s.mirror;
  const save = async () => {
    const next = await saveSettings({
      dwell: $('dwell').checked,
      dwellTime: Number($('dwell-time').value || DEFAULT_SETTINGS.dwellTime),
      confirmSubmit: $('confirm-submit').checked,
      switchClick: $('switch-click').checked,
      mapping: $('mapping').value,
      mirror: $('mirror').checked,
    });
    $('dwell-time').value = next.dwellTime;
    $('dwell-time').disabled = !next.dwell;
    $('confirm-submit').disabled = !next.dwell;
  };
  for (const id of ['dwell', 'dwell-time', 'confirm-submit', 'switch-click', 'mapping', 'mirror']) $(id).addEventListener('change', save);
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
