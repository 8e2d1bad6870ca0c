// <finger-mouse>: the whole pointer as one tag (browsers only). Register it
// once, then put the tag on the page:
//
//   import { FingerMouseElement } from 'finger-mouse';
//   FingerMouseElement.define();            // <finger-mouse> from here on
//   <finger-mouse targets="button, a[href]"></finger-mouse>
//
// It renders, in an open shadow root, a small camera preview (movable: drag
// it, or focus it and use the arrow keys), the status (a polite live
// region, its announcements debounced so that a flickering loss does not
// chatter), Start/Stop, Pause/Resume (which a dwell can press while paused)
// and the click window. Everything is a native control with a label, and
// styleable through parts (preview, status, controls, start, pause,
// click-window) and custom properties (--fm-preview-width, --fm-gap,
// --fm-control-size, --fm-background, --fm-color, --fm-accent).
//
// Attributes: `demo` (a scene name, or empty for '518': the synthetic demo
// instead of the camera), `targets` (the selector of what a dwell acts on),
// `autostart`. The `options` property is merged into FingerMouse.start()'s
// options (e.g. `{ stream }`); `controller` is the running FingerMouse.
// Events: `statechange` (detail: {state}), and the controller's `click` and
// `error`, re-dispatched on the element.

import { FingerMouse, FingerMouseError } from './controller.js';
import { isFingerMouseEvent } from './click_model.js';

// Node has no HTMLElement: the class is still exported there (the same
// exports in every condition), and define() says it needs a browser.
const Base = globalThis.HTMLElement ?? class {};

const CSS = `
:host { position: fixed; right: 12px; bottom: 12px; z-index: 2147483600; display: block;
  font: 14px/1.4 system-ui, sans-serif; color: var(--fm-color, #111); }
.panel { display: flex; flex-direction: column; gap: var(--fm-gap, 6px); padding: 8px;
  background: var(--fm-background, #fff); border: 1px solid currentColor; border-radius: 8px; }
.preview { width: var(--fm-preview-width, 160px); aspect-ratio: 4 / 3; background: #000; cursor: move;
  touch-action: none; border-radius: 4px; overflow: hidden; }
.preview:focus-visible, button:focus-visible { outline: 3px solid var(--fm-accent, #0b57d0); outline-offset: 2px; }
video { width: 100%; height: 100%; object-fit: cover; display: block; }
.controls { display: flex; flex-wrap: wrap; gap: var(--fm-gap, 6px); }
button { min-height: var(--fm-control-size, 48px); min-width: var(--fm-control-size, 48px); font: inherit;
  padding: 0 12px; border-radius: 6px; border: 2px solid var(--fm-accent, #0b57d0);
  background: var(--fm-background, #fff); color: inherit; }
button[aria-pressed="true"] { background: var(--fm-accent, #0b57d0); color: var(--fm-background, #fff); }
.fm-click-window { display: flex; flex-wrap: wrap; gap: var(--fm-gap, 6px); }
`;

/** How long a state must hold before the status announces it, ms. */
const ANNOUNCE_AFTER_MS = 600;

const STATUS = {
  idle: 'Pointer off.',
  starting: 'Starting the camera…',
  searching: 'Looking for the marker.',
  tracking: 'Tracking: hold still on something to click it.',
  lost: 'The marker is out of sight.',
  paused: 'Paused: dwell on Resume to go on.',
  reconnecting: 'The camera went away: reconnecting…',
  stopped: 'Pointer off.',
  error: 'The pointer stopped with an error.',
};

let sheet = null;

/** The `<finger-mouse>` element. */
export class FingerMouseElement extends Base {
  /** Registers the element as `name` (default 'finger-mouse'); does nothing if that name is taken. */
  static define(name = 'finger-mouse') {
    if (typeof customElements === 'undefined') throw new FingerMouseError('unsupported', 'FingerMouseElement needs a browser (customElements).');
    if (!customElements.get(name)) customElements.define(name, FingerMouseElement);
    return FingerMouseElement;
  }

  /** Extra FingerMouse.start() options (e.g. `{ stream }`), merged over the attributes'. */
  options = {};
  #fm = null;
  #parts;
  #announced = '';
  #timer = 0;
  #starting = false;

  constructor() {
    super();
    const root = this.attachShadow({ mode: 'open' });
    // A constructed sheet: allowed under a CSP without 'unsafe-inline'.
    sheet ??= new CSSStyleSheet();
    if (!sheet.cssRules.length) sheet.replaceSync(CSS);
    root.adoptedStyleSheets = [sheet];
    const el = (tag, props = {}, attrs = {}) => {
      const e = Object.assign(document.createElement(tag), props);
      for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
      return e;
    };
    const panel = el('div', { className: 'panel' }, { part: 'panel', role: 'group', 'aria-label': 'Finger pointer' });
    const preview = el('div', { className: 'preview', tabIndex: 0 }, { part: 'preview', role: 'img', 'aria-label': 'Camera preview (arrow keys move it)' });
    const video = el('video', { muted: true, playsInline: true }, { 'aria-hidden': 'true' });
    preview.append(video);
    const status = el('p', { className: 'status', textContent: STATUS.idle }, { part: 'status', role: 'status' });
    const controls = el('div', { className: 'controls' }, { part: 'controls' });
    const start = el('button', { type: 'button', textContent: 'Start' }, { part: 'start' });
    const pause = el('button', { type: 'button', textContent: 'Pause', disabled: true }, { part: 'pause', 'aria-pressed': 'false', 'data-fm-resume': '' });
    controls.append(start, pause);
    const clicks = el('div', { className: 'click-window' }, { part: 'click-window' });
    panel.append(preview, status, controls, clicks);
    root.append(panel);
    this.#parts = { preview, video, status, start, pause, clicks };
    start.addEventListener('click', () => (this.#fm ? this.stop() : this.start()));
    pause.addEventListener('click', () => {
      const fm = this.#fm;
      if (!fm) return;
      if (fm.paused) fm.resume();
      else fm.pause();
      this.#show(fm.state);
    });
    this.#movable(preview);
  }

  /** The running FingerMouse, or null. */
  get controller() {
    return this.#fm;
  }

  connectedCallback() {
    if (this.hasAttribute('autostart') && !this.#fm) this.start();
  }

  disconnectedCallback() {
    this.stop();
  }

  /** Starts the pointer (the camera, or the demo with the `demo` attribute); resolves to the controller. */
  async start() {
    if (this.#fm || this.#starting) return this.#fm;
    this.#starting = true;
    const p = this.#parts;
    this.#show('starting');
    const demo = this.getAttribute('demo');
    try {
      this.#fm = await FingerMouse.start({
        video: p.video,
        ...(demo !== null ? { demo: { scene: demo || '518' } } : {}),
        ...(this.hasAttribute('targets') ? { targets: this.getAttribute('targets') } : {}),
        clickWindow: { container: p.clicks },
        dwellWhilePaused: '[data-fm-resume]',
        ...this.options,
      });
    } catch (e) {
      this.#show('error', e.message);
      this.dispatchEvent(new CustomEvent('error', { detail: { code: e.code, fatal: true, message: e.message, error: e } }));
      return null;
    } finally {
      this.#starting = false;
    }
    const fm = this.#fm;
    fm.addEventListener('state', (e) => this.#show(e.detail.state));
    for (const type of ['click', 'error']) fm.addEventListener(type, (e) => this.dispatchEvent(new CustomEvent(type, { detail: e.detail })));
    p.start.textContent = 'Stop';
    p.pause.disabled = false;
    this.#show(fm.state);
    return fm;
  }

  /** Stops the pointer and releases the camera. */
  stop() {
    const fm = this.#fm;
    if (!fm) return;
    this.#fm = null;
    fm.stop();
    const p = this.#parts;
    p.start.textContent = 'Start';
    p.pause.disabled = true;
    this.#show('stopped');
  }

  /** Shows a state: the pause button at once, the status text once it has held for a moment. */
  #show(state, text = STATUS[state] ?? state) {
    const p = this.#parts;
    const paused = Boolean(this.#fm?.paused);
    p.pause.textContent = paused ? 'Resume' : 'Pause';
    p.pause.setAttribute('aria-pressed', String(paused));
    this.dataset.state = state;
    this.dispatchEvent(new CustomEvent('statechange', { detail: { state } }));
    clearTimeout(this.#timer);
    const settle = () => {
      if (this.#announced === text) return;
      this.#announced = text;
      p.status.textContent = text;
    };
    // Starting, stopping and errors are said at once; tracking states settle first.
    if (['starting', 'stopped', 'error', 'paused'].includes(state)) settle();
    else this.#timer = setTimeout(settle, ANNOUNCE_AFTER_MS);
  }

  /** Moves the element by dragging the preview with a mouse or pen, or with the arrow keys on it. */
  #movable(handle) {
    const move = (dx, dy) => {
      const r = this.getBoundingClientRect();
      const x = Math.min(Math.max(0, r.left + dx), innerWidth - r.width);
      const y = Math.min(Math.max(0, r.top + dy), innerHeight - r.height);
      Object.assign(this.style, { left: `${x}px`, top: `${y}px`, right: 'auto', bottom: 'auto' });
    };
    handle.addEventListener('keydown', (e) => {
      const step = e.shiftKey ? 50 : 10;
      const d = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, -step], ArrowDown: [0, step] }[e.key];
      if (!d) return;
      e.preventDefault();
      move(...d);
    });
    handle.addEventListener('pointerdown', (e) => {
      // The finger cursor's own events do not drag the preview.
      if (isFingerMouseEvent(e) || e.button !== 0) return;
      let last = [e.clientX, e.clientY];
      const onMove = (m) => {
        move(m.clientX - last[0], m.clientY - last[1]);
        last = [m.clientX, m.clientY];
      };
      const onUp = () => {
        removeEventListener('pointermove', onMove);
        removeEventListener('pointerup', onUp);
      };
      addEventListener('pointermove', onMove);
      addEventListener('pointerup', onUp);
    });
  }
}
