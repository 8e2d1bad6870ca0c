// The content script (every page, top frame, the isolated world; a classic
// script, so the DOM work is loaded as a module: page_driver.js). It tells
// the service worker its viewport, draws the cursor and the click window,
// and hands each frame to the page driver, which decides what the pointer
// does and has the page-world script (page_world.js) send the events of
// the package's click model. It sees pointer states only, never the picture.
//
// The cursor and the click window live in a closed shadow root (the page's
// styles and scripts cannot reach them). The cursor lets every event
// through (pointer-events: none); the click window (click, double click,
// right click, drag, as eViacam's and Camera Mouse's) is on the page, not in
// the popup, because a person who points with a finger must reach it by
// dwelling, and the popup closes as soon as the page has the focus. It is
// operable by mouse and keyboard too (Tab reaches its buttons). The host
// carries data-status (the pointer's status), data-frames (frames drawn on
// this page), data-relay-ms (the median, over the last 64 frames, of the
// time from the offscreen document sending a frame's state to this script
// drawing it), and data-action / data-pressed / data-click-window (the
// click window's state, and whether it is shown: only with dwell on), for
// people who style or test it.

(() => {
  if (globalThis.__fingerMouseContent) return;
  globalThis.__fingerMouseContent = true;

  let host = null;
  let root = null;
  let dot = null;
  let clicks = null;
  let frames = 0;
  const RELAY_SAMPLES = 64;
  const relay = [];
  // Loaded with the first frame: a page the pointer never visits loads nothing.
  let driver = null;
  const loadDriver = () =>
    (driver ??= import(chrome.runtime.getURL('page_driver.js')).then((d) => {
      d.attach({ root, host, container: clicks });
      return d;
    }));

  const viewport = () => ({ width: Math.max(1, innerWidth), height: Math.max(1, innerHeight) });

  function makeCursor() {
    host = document.createElement('finger-mouse-cursor');
    host.style.cssText = 'all: initial; position: fixed; left: 0; top: 0; z-index: 2147483647; pointer-events: none;';
    root = host.attachShadow({ mode: 'closed' });
    const style = document.createElement('style');
    style.textContent = `
      .dot { position: fixed; left: 0; top: 0; width: 28px; height: 28px; margin: -14px 0 0 -14px;
        box-sizing: border-box; border-radius: 50%; border: 3px solid #fff; box-shadow: 0 0 0 3px #000;
        background: conic-gradient(rgba(255, 0, 80, .85) calc(var(--fm-dwell, 0) * 360deg), rgba(255, 0, 80, .3) 0);
        pointer-events: none; }
      .dot[data-status=lost], .dot[data-status=paused] { background: rgba(128, 128, 128, .5); border-style: dashed; }
      .clicks { position: fixed; top: 8px; right: 8px; pointer-events: auto; font: 16px/1.2 system-ui, sans-serif; }
      .clicks[hidden] { display: none; }
      .fm-click-window { display: flex; gap: 6px; padding: 6px; background: #fff; border: 2px solid #000; border-radius: 8px; }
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
    clicks = document.createElement('div');
    clicks.className = 'clicks';
    root.append(style, dot, clicks);
    document.documentElement.append(host);
    // A page that removed the host: the driver's click window goes into the new one.
    if (driver) driver.then((d) => d.attach({ root, host, container: clicks }));
  }

  function draw(s, sentAt) {
    if (!host?.isConnected) makeCursor();
    host.hidden = false;
    dot.style.transform = `translate(${s.x}px, ${s.y}px)`;
    dot.style.setProperty('--fm-dwell', String(s.dwellProgress));
    dot.dataset.status = s.status;
    host.dataset.status = s.status;
    host.dataset.frames = String(++frames);
    relay[frames % RELAY_SAMPLES] = performance.timeOrigin + performance.now() - sentAt;
    const sorted = relay.filter(Number.isFinite).sort((p, q) => p - q);
    host.dataset.relayMs = sorted.length ? sorted[sorted.length >> 1].toFixed(2) : '';
  }

  async function leave() {
    if (host) host.hidden = true;
    if (driver) (await driver).leave();
  }

  chrome.runtime.onMessage.addListener((m, _sender, reply) => {
    if (m.type === 'fm-hello') reply(viewport());
    else if (m.type === 'fm-frame') {
      draw(m.state, m.sentAt);
      loadDriver().then((d) => d.drive(m.state));
    } else if (m.type === 'fm-leave') leave();
    return false;
  });
  addEventListener('resize', () => chrome.runtime.sendMessage({ type: 'fm-viewport', ...viewport() }).catch(() => {}));
  chrome.runtime.sendMessage({ type: 'fm-ready', ...viewport() }).catch(() => {});
})();
