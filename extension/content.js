// The content script (every page, top frame; a classic script, so the DOM
// work is loaded as a module: page_driver.js). It tells the service worker
// its viewport, draws the cursor the service worker's frames place, and
// hands each frame to the page driver, which sends the events of the
// package's click model. It sees pointer states only, never the picture.
//
// The cursor lives in a closed shadow root (the page's styles cannot reach
// it) and lets every event through (pointer-events: none). Its host carries
// data-status (the pointer's status), data-frames (frames drawn on this
// page) and data-relay-ms (the median, over the last 64 frames, of the time
// from the offscreen document sending a frame's state to this script
// drawing it), for people who style or test it.

(() => {
  if (globalThis.__fingerMouseContent) return;
  globalThis.__fingerMouseContent = true;

  let host = null;
  let dot = null;
  let frames = 0;
  const RELAY_SAMPLES = 64;
  const relay = [];
  // Loaded with the first frame: a page the pointer never visits loads nothing.
  let driver = null;
  const loadDriver = () => (driver ??= import(chrome.runtime.getURL('page_driver.js')));

  const viewport = () => ({ width: Math.max(1, innerWidth), height: Math.max(1, innerHeight) });

  function makeCursor() {
    host = document.createElement('finger-mouse-cursor');
    host.setAttribute('aria-hidden', 'true');
    host.style.cssText = 'all: initial; position: fixed; left: 0; top: 0; z-index: 2147483647; pointer-events: none;';
    const root = host.attachShadow({ mode: 'closed' });
    const style = document.createElement('style');
    style.textContent = `
      .dot { position: fixed; left: 0; top: 0; width: 28px; height: 28px; margin: -14px 0 0 -14px;
        box-sizing: border-box; border-radius: 50%; border: 3px solid #fff; box-shadow: 0 0 0 3px #000;
        background: conic-gradient(rgba(255, 0, 80, .85) calc(var(--fm-dwell, 0) * 360deg), rgba(255, 0, 80, .3) 0);
        pointer-events: none; }
      .dot[data-status=lost], .dot[data-status=paused] { background: rgba(128, 128, 128, .5); border-style: dashed; }
      @media (forced-colors: active) { .dot { border-color: CanvasText; background: Highlight; } }`;
    dot = document.createElement('div');
    dot.className = 'dot';
    root.append(style, dot);
    document.documentElement.append(host);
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
