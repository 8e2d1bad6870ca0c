// The content script (every page, top frame, the isolated world). A content
// script is a classic script: the build (scripts/inline.mjs) puts the
// modules imported below into its function at the @inline-imports line, so
// that no file of the extension needs to be web-accessible. It sees pointer
// states only, never the picture.
//
// It adds nothing to a page until the pointer comes to it, nor while the page
// runs a finger pointer of its own (<html data-finger-mouse>, which it
// watches: the service worker then stands back). Then it draws
// the cursor and the click window, and asks the service worker (fm-attach)
// to inject the page-world script (page_world.js) into this page; the
// answer is the random event type that script listens on, which the page
// driver (page_driver.js) sends its commands to. When the pointer leaves the
// page or stops (fm-leave), the page-world script detaches and the cursor's
// host is removed: nothing of the extension stays in the page.
//
// The cursor and the click window live in a closed shadow root (the page's
// styles and scripts cannot reach them). The cursor lets every event
// through (pointer-events: none); the click window (click, double click,
// right click, drag, as eViacam's and Camera Mouse's) is on the page, not in
// the popup, because a person who points with a finger must reach it by
// dwelling, and the popup closes as soon as the page has the focus. It is
// operable by mouse and keyboard too (Tab reaches its buttons). While a
// submit button is armed by a first dwell, the cursor says "Dwell again to
// confirm", and a live region in the same root says it to a screen reader.
// The host carries nothing a page could read the pointer's state from; the
// state is the answer to fm-cursor, which only the extension can send
// ({frames drawn on this page, shown, status, relayMs: the median, over the
// last 64 frames, of the time from the offscreen document sending a frame's
// state to this script drawing it, attachMs: how long the page-world script
// took to attach, attached, confirm: {shown, said}, and the click window's
// action, pressed, armed, clickWindow}, and look: the cursor's size, colour
// and contrast as set from the settings), for tests and debugging.

import { drawCursor } from '../js/dom_driver.js';
import { cursorLook, styleCursor } from '../js/cursor_style.js';
import { attachView, connect, connected, disconnect, drive, driverState } from './page_driver.js';

(() => {
  'use strict';
  // @inline-imports

  // The cursor's parts, made on the pointer's first frame here (null while it is elsewhere).
  /** @type {HTMLElement | null} */
  let host = null;
  /** @type {ShadowRoot | null} */
  let root = null;
  /** @type {any} */
  let dot = null;
  /** @type {HTMLElement | null} */
  let clicks = null;
  /** @type {any} */
  let confirm = null;
  /** @type {any} */
  let live = null;
  let frames = 0;
  /** The look last given to the cursor (restyle). */
  let styled = '';
  /** @type {string | null} */
  let status = null;
  const RELAY_SAMPLES = 64;
  /** @type {number[]} */
  const relay = [];
  /** @type {number | null} */
  let attachMs = null;
  /** The pending fm-attach, and when a failed one may be asked again. */
  let attaching = false;
  let retryAt = 0;
  /** Counts the pointer's visits to this page: an attach answered after the visit ended is detached at once. */
  let visit = 0;

  /** The viewport, and whether the page runs a finger pointer of its own (js/presence.js's attribute): then the extension stands back. */
  const viewport = () => ({ width: Math.max(1, innerWidth), height: Math.max(1, innerHeight), pagePointer: document.documentElement.hasAttribute('data-finger-mouse') });

  function makeCursor() {
    host = document.createElement('finger-mouse-cursor');
    host.style.cssText = 'all: initial; position: fixed; left: 0; top: 0; z-index: 2147483647; pointer-events: none;';
    root = host.attachShadow({ mode: 'closed' });
    const style = document.createElement('style');
    style.textContent = `
      .dot { --size: var(--fm-cursor-size, 28px); --line: var(--fm-cursor-outline, 3px); --color: var(--fm-cursor-color, #ff0050);
        position: fixed; left: 0; top: 0; width: var(--size); height: var(--size); margin: calc(var(--size) / -2) 0 0 calc(var(--size) / -2);
        box-sizing: border-box; border-radius: 50%; border: var(--line) solid #fff; box-shadow: 0 0 0 var(--line) #000;
        background: conic-gradient(color-mix(in srgb, var(--color) 85%, transparent) calc(var(--fm-dwell, 0) * 360deg), color-mix(in srgb, var(--color) 30%, transparent) 0);
        pointer-events: none; }
      .dot[data-status=lost], .dot[data-status=paused] { background: rgba(128, 128, 128, .5); border-style: dashed; }
      .confirm { position: absolute; left: 30px; top: -8px; white-space: nowrap; font: bold 16px/1.2 system-ui, sans-serif;
        color: #fff; background: #000; border: 2px solid #fff; border-radius: 6px; padding: 4px 8px; }
      .confirm[hidden] { display: none; }
      .live { position: fixed; width: 1px; height: 1px; overflow: hidden; clip-path: inset(50%); white-space: nowrap; }
      .clicks { position: fixed; top: 8px; right: 8px; pointer-events: none; font: 16px/1.2 system-ui, sans-serif; }
      .clicks[hidden] { display: none; }
      .fm-click-window, .fm-go-window { display: flex; gap: 6px; padding: 6px; background: #fff; border: 2px solid #000; border-radius: 8px; pointer-events: auto; }
      .fm-go-window { margin-top: 6px; flex-wrap: wrap; max-width: 320px; }
      .fm-click-action { min-width: 64px; min-height: 48px; font: inherit; color: #000; background: #fff;
        border: 2px solid #0b57d0; border-radius: 6px; padding: 0 10px; cursor: pointer; }
      .fm-click-action[aria-pressed=true] { background: #0b57d0; color: #fff; }
      .fm-click-window[data-pressed=true] .fm-click-action[data-action=drag] { outline: 3px dashed #d00; outline-offset: 2px; }
      .fm-click-action:focus-visible { outline: 3px solid #000; outline-offset: 2px; }
      @media (forced-colors: active) { .dot { border-color: CanvasText; background: Highlight; }
        .fm-click-action[aria-pressed=true] { background: Highlight; color: HighlightText; } }`;
    dot = document.createElement('div');
    dot.className = 'dot';
    dot.setAttribute('aria-hidden', 'true');
    // A submit button armed by a first dwell: said beside the cursor, and to a screen reader.
    confirm = document.createElement('div');
    confirm.className = 'confirm';
    confirm.textContent = 'Dwell again to confirm';
    confirm.hidden = true;
    dot.append(confirm);
    live = document.createElement('div');
    live.className = 'live';
    live.setAttribute('role', 'status');
    live.setAttribute('aria-live', 'polite');
    clicks = document.createElement('div');
    clicks.className = 'clicks';
    root.append(style, dot, live, clicks);
    document.documentElement.append(host);
    attachView({ root, host, container: clicks }, showArmed);
    styled = '';
  }

  /**
   * The cursor's look (the settings' cursorStyle, which each frame carries
   * from the service worker: content scripts have no chrome.storage), set
   * when it changed; the cursor's own look if it does not check.
   * @param {any} style
   */
  function restyle(style) {
    const key = `${style?.size}|${style?.color}|${style?.contrast}`;
    if (!dot || key === styled) return;
    styled = key;
    let look;
    try {
      look = cursorLook(style ?? {});
    } catch {
      look = cursorLook({});
    }
    styleCursor(dot, look);
  }

  /** A submit button armed or not (the page driver's state, as soon as it changes): said beside the cursor and in the live region. */
  function showArmed(armed) {
    if (!confirm || confirm.hidden !== armed) return;
    confirm.hidden = !armed;
    live.textContent = armed ? confirm.textContent : '';
  }

  function draw(s, sentAt) {
    // Made on the first frame, and again if the page removed it.
    if (!host?.isConnected) makeCursor();
    status = s.status;
    drawCursor(dot, s, s.status);
    restyle(s.cursorStyle);
    relay[++frames % RELAY_SAMPLES] = performance.timeOrigin + performance.now() - sentAt;
  }

  /** Asks the service worker for the page-world script (at most one request at a time, a failed one again after a second). */
  function askToAttach() {
    if (attaching || performance.now() < retryAt) return;
    attaching = true;
    const mine = visit;
    const t0 = performance.now();
    chrome.runtime
      .sendMessage({ type: 'fm-attach' })
      .then((a) => {
        if (typeof a?.channel !== 'string') throw new Error(a?.error ?? 'no answer from the service worker');
        connect(a.channel);
        attachMs = performance.now() - t0;
        // The pointer left while the script was injected: detach it again.
        if (mine !== visit) disconnect();
      })
      .catch(() => {
        retryAt = performance.now() + 1000;
      })
      .finally(() => {
        attaching = false;
      });
  }

  /** The pointer left this page: the page-world script detaches, and the cursor's host goes. */
  function depart() {
    visit++;
    if (connected()) disconnect();
    host?.remove();
    host = root = dot = clicks = confirm = live = null;
  }

  function cursorState() {
    const sorted = relay.filter(Number.isFinite).sort((p, q) => p - q);
    return {
      href: location.href,
      frames,
      shown: Boolean(host?.isConnected),
      status,
      relayMs: sorted.length ? sorted[sorted.length >> 1] : null,
      attachMs,
      attached: connected(),
      confirm: confirm ? { shown: !confirm.hidden, said: live.textContent } : null,
      look: dot ? { size: dot.style.getPropertyValue('--fm-cursor-size'), color: dot.style.getPropertyValue('--fm-cursor-color'), contrast: dot.dataset.contrast ?? null } : null,
      ...driverState(),
    };
  }

  chrome.runtime.onMessage.addListener((m, _sender, reply) => {
    if (m.type === 'fm-hello') reply(viewport());
    else if (m.type === 'fm-frame') {
      draw(m.state, m.sentAt);
      if (!connected()) askToAttach();
      drive(m.state);
    } else if (m.type === 'fm-leave') depart();
    else if (m.type === 'fm-cursor') reply(cursorState());
    return false;
  });
  const sendViewport = () => chrome.runtime.sendMessage({ type: 'fm-viewport', ...viewport() }).catch(() => {});
  addEventListener('resize', sendViewport);
  // The page's own pointer starting or stopping (only read, never written).
  new MutationObserver(sendViewport).observe(document.documentElement, { attributes: true, attributeFilter: ['data-finger-mouse'] });
  chrome.runtime.sendMessage({ type: 'fm-ready', ...viewport() }).catch(() => {});
})();
