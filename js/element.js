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
// `autostart`, `inline` (laid out in the page's flow by the host instead of
// fixed at the bottom right, and not movable), `mirrored` (reflects the
// `mirrored` property: the preview, and the pointer, flipped left to right),
// `marker` (the index marker's colour: 'red', the default, 'blue', 'green' or
// 'R,G,B'), `thumb` (a second marker on the thumb: 'blue', 'green' or 'R,G,B' of its
// tape, empty for blue; absent or 'off': one marker, as before) and `clicks`
// ('dwell', 'pinch' or 'both': what clicks; the controller's default without
// it), or `click-by` (what clicks, with a switch too: 'dwell', 'pinch',
// 'switch', several apart by spaces, e.g. "dwell switch": FingerMouse's
// `clickBy`, from the next start), and the dwell's: `dwell-time`,
// `dwell-radius`, `dwell-cooldown`, `sound`, `cursor-size`, `cursor-color`
// and `cursor-contrast` (element_text.js's dwellAttributes; at once while
// running). With a thumb the preview shows both markers and the status the pinch
// (closing, pinched, held, dragging, scrolling): at once in the `gesture` part,
// and in the live region once it has held for a moment.
// Children with slot="preview" are laid over the camera picture (a host's
// overlay canvas). The `options` property is merged into FingerMouse.start()'s
// options (e.g. `{ stream }`); `statusText` replaces status texts per state;
// `controller` is the running FingerMouse; pause(), resume() and `paused`
// keep the Pause button in step; `thumb` and `clicks` reflect the attributes,
// and `gesture` is the pinch's state. Events: `statechange` (detail:
// {state}), `gesturechange` (detail: {gesture}), and the controller's
// `click` and `error`, re-dispatched on the element (an `error` with
// `starting: true` is a start() that failed).

import { FingerMouse, FingerMouseError } from './controller.js';
import { drawMarkers, markerSizes } from './markers.js';
import { DWELL_ATTRIBUTES, GESTURE_TEXT, STATUS, calibrationText, confirmText, dwellAttributes, gestureName, thumbOption } from './element_text.js';
import { drawCalibration } from './calibration_view.js';
import { movable } from './movable.js';

// Node has no HTMLElement: the class is still exported there (the same
// exports in every condition), and define() says it needs a browser.
const Base = globalThis.HTMLElement ?? class {};

const CSS = `
:host { position: fixed; right: 12px; bottom: 12px; z-index: 2147483600; display: block;
  font: 14px/1.4 system-ui, sans-serif; color: var(--fm-color, #111); }
.panel { display: flex; flex-direction: column; gap: var(--fm-gap, 6px); padding: 8px;
  background: var(--fm-background, #fff); border: 1px solid currentColor; border-radius: 8px; }
:host([inline]) { position: relative; right: auto; bottom: auto; z-index: auto; }
.preview { position: relative; width: var(--fm-preview-width, 160px); max-width: 100%; aspect-ratio: var(--fm-preview-aspect, 4 / 3);
  background: #000; cursor: move; touch-action: none; border-radius: 4px; overflow: hidden; }
:host([inline]) .preview { cursor: auto; }
.preview:focus-visible, button:focus-visible { outline: 3px solid var(--fm-accent, #0b57d0); outline-offset: 2px; }
video { width: 100%; height: 100%; object-fit: var(--fm-preview-fit, cover); display: block; }
:host([mirrored]) video { transform: scaleX(-1); }
.markers { position: absolute; inset: 0; width: 100%; height: 100%; pointer-events: none; }
::slotted([slot=preview]) { position: absolute; inset: 0; width: 100%; height: 100%; box-sizing: border-box; }
.controls { display: flex; flex-wrap: wrap; gap: var(--fm-gap, 6px); }
button { min-height: var(--fm-control-size, 48px); min-width: var(--fm-control-size, 48px); font: inherit;
  padding: 0 12px; border-radius: 6px; border: 2px solid var(--fm-accent, #0b57d0);
  background: var(--fm-background, #fff); color: inherit; }
button[aria-pressed="true"] { background: var(--fm-accent, #0b57d0); color: var(--fm-background, #fff); }
.fm-click-window { display: flex; flex-wrap: wrap; gap: var(--fm-gap, 6px); }
.gesture { margin: 0; min-height: 1.4em; font-weight: 600; }
[hidden] { display: none !important; }
`;

/** How long a state must hold before the status announces it, ms. */
const ANNOUNCE_AFTER_MS = 600;

/** @type {CSSStyleSheet | null} */
let sheet = null;

/** @import { FingerMouseElement as Declared } from './element.js' */

/** The `<finger-mouse>` element. @implements {Declared} */
export class FingerMouseElement extends Base {
  /** Registers the element as `name` (default 'finger-mouse'); does nothing if that name is taken. */
  static define(name = 'finger-mouse') {
    if (typeof customElements === 'undefined') throw new FingerMouseError('unsupported', 'FingerMouseElement needs a browser (customElements).');
    if (!customElements.get(name)) customElements.define(name, FingerMouseElement);
    return FingerMouseElement;
  }

  static observedAttributes = ['inline', 'clicks', ...DWELL_ATTRIBUTES];

  /** Extra FingerMouse.start() options (e.g. `{ stream }`), merged over the attributes'. */
  options = {};
  /** @type {Readonly<Record<string, string>>} */
  #statusText = STATUS;
  /** What the calibration last said while searching (null: nothing). @type {string | null} */
  #calibrationSaid = null;
  #state = 'idle';
  /** @type {FingerMouse | null} */
  #fm = null;
  #parts;
  #announced = '';
  #timer = 0;
  #starting = false;
  // Aborts the start() in progress (stop(), removal from the page).
  /** @type {AbortController | null} */
  #abort = null;
  /** @type {import('./element.js').FingerMouseElementGesture} */
  #gesture = 'open';
  // Paused while only a pinch clicks: the dwell is let through (clicks
  // 'both') so that Resume can be dwelt on, as the status says; 'pinch'
  // again on resuming.
  #resumeByDwell = false;
  #onFrame = (/** @type {CustomEvent} */ e) => this.#frame(e.detail);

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
    const preview = el('div', { className: 'preview' }, { part: 'preview' });
    const video = el('video', { muted: true, playsInline: true }, { 'aria-hidden': 'true' });
    // The markers, drawn over the picture (under what the host slots in).
    const markers = el('canvas', { className: 'markers' }, { part: 'markers', 'aria-hidden': 'true' });
    preview.append(video, markers, el('slot', {}, { name: 'preview' }));
    const status = el('p', { className: 'status', textContent: STATUS.idle }, { part: 'status', role: 'status' });
    // The pinch at once, for the eye; the live region says it once it holds.
    const gesture = el('p', { className: 'gesture', hidden: true }, { part: 'gesture', 'aria-hidden': 'true' });
    const controls = el('div', { className: 'controls' }, { part: 'controls' });
    const start = el('button', { type: 'button', textContent: 'Start' }, { part: 'start' });
    const pause = el('button', { type: 'button', textContent: 'Pause', disabled: true }, { part: 'pause', 'aria-pressed': 'false', 'data-fm-resume': '' });
    controls.append(start, pause);
    const clicks = el('div', { className: 'click-window' }, { part: 'click-window' });
    panel.append(preview, status, gesture, controls, clicks);
    root.append(panel);
    this.#parts = { preview, video, markers, status, gesture, start, pause, clicks };
    start.addEventListener('click', () => (this.#fm ? this.stop() : this.start()));
    pause.addEventListener('click', () => (this.paused ? this.resume() : this.pause()));
    movable(this, preview);
    this.#layout();
  }

  /** The running FingerMouse, or null. */
  get controller() {
    return this.#fm;
  }

  /** Whether the pointer is paused (false when it is not running). */
  get paused() {
    return Boolean(this.#fm?.paused);
  }

  /** Pauses the pointer (the Pause button becomes Resume, which a dwell can press). */
  pause() {
    this.#fm?.pause();
    if (this.#fm) {
      this.#pausedClicks();
      this.#show(this.#fm.state);
    }
  }

  /** Resumes the pointer. */
  resume() {
    this.#fm?.resume();
    if (this.#fm) {
      this.#pausedClicks();
      this.#show(this.#fm.state);
    }
  }

  /**
   * Whether the preview and the pointer are mirrored (left and right
   * swapped, as for a camera facing the user); reflected as the `mirrored`
   * attribute, so that a host can flip what it lays over the preview too.
   * Set while running, it changes the pointer's `mirror` option; start()
   * sets it from the controller's choice (the `mirror` option, or its
   * default: on for a camera facing the user).
   */
  get mirrored() {
    return this.hasAttribute('mirrored');
  }

  set mirrored(on) {
    this.toggleAttribute('mirrored', Boolean(on));
    this.#fm?.setPointerOptions({ mirror: Boolean(on) });
  }

  /**
   * The thumb's marker: its colour ('blue', 'green', 'R,G,B'), or false for
   * one marker; reflected as the `thumb` attribute. It takes effect at the
   * next start().
   */
  get thumb() {
    return thumbOption(this.getAttribute('thumb'));
  }

  set thumb(value) {
    if (value === false || value === null || value === undefined) this.removeAttribute('thumb');
    else if (typeof value === 'string') this.setAttribute('thumb', value);
    else throw new TypeError("thumb must be 'blue', 'green', 'R,G,B' or false");
  }

  /**
   * What clicks ('dwell', 'pinch' or 'both'; null: the controller's
   * default), reflected as the `clicks` attribute. Set while running with a
   * thumb, it changes at once.
   */
  get clicks() {
    return /** @type {import('./index.js').ClickSource | null} */ (this.getAttribute('clicks'));
  }

  /** @param {import('./index.js').ClickSource | null} value */
  set clicks(value) {
    if (value === null || value === undefined) this.removeAttribute('clicks');
    else this.setAttribute('clicks', String(value));
  }

  /** The pinch: 'open', 'closing' (the pointer held still), 'pinched', 'held', 'drag' or 'scroll'. */
  get gesture() {
    return this.#gesture;
  }

  /** The status's text for each state (a partial map merged over the element's own). */
  get statusText() {
    return this.#statusText;
  }

  set statusText(texts) {
    if (texts === null || typeof texts !== 'object') throw new TypeError('statusText must be an object of state → text');
    for (const [k, v] of Object.entries(texts)) {
      if (!(k in STATUS)) throw new TypeError(`statusText.${k}: not a state; the states are ${Object.keys(STATUS).join(', ')}`);
      if (typeof v !== 'string') throw new TypeError(`statusText.${k} must be a string`);
    }
    this.#statusText = Object.freeze({ ...STATUS, ...texts });
    this.#announced = '';
    this.#show(this.#state);
  }

  attributeChangedCallback(name) {
    if (name === 'clicks') return this.#clicksChanged();
    if (DWELL_ATTRIBUTES.includes(name)) return this.#dwellChanged(name);
    this.#layout();
  }

  /** A new `clicks` while running with a thumb goes to the gestures at once; the click window shows only when a dwell clicks. */
  #clicksChanged() {
    const g = this.#fm?.gestures;
    const clicks = /** @type {import('./index.js').ClickSource} */ (this.getAttribute('clicks'));
    if (g && ['dwell', 'pinch', 'both'].includes(clicks)) {
      this.#resumeByDwell = false;
      g.setOptions({ clicks });
      this.#pausedClicks();
    }
    this.#showClickWindow();
  }

  /**
   * A dwell attribute changed while running: the sound, the cursor's look
   * or the dwell (when it is on) at once; a value refused is an `error` event.
   * @param {string} name
   */
  #dwellChanged(name) {
    const fm = this.#fm;
    if (!fm) return;
    const o = dwellAttributes((n) => this.getAttribute(n));
    try {
      if (name === 'sound') fm.setSound(o.sound ?? false);
      else if (name.startsWith('cursor-')) fm.setCursorStyle(o.cursorStyle ?? null);
      else if (fm.pointer.options.dwell && o.pointer) fm.setPointerOptions(o.pointer);
    } catch (/** @type {any} */ e) {
      this.dispatchEvent(new CustomEvent('error', { detail: { code: e.code, fatal: false, message: e.message, error: e } }));
    }
  }

  /** What the gestures click by as the host chose it ('pinch' while paused too). */
  #clicks() {
    const g = this.#fm?.gestures;
    return this.#resumeByDwell ? 'pinch' : g?.options.clicks ?? null;
  }

  /**
   * A paused pointer (the Pause button, pause(), or the controller's own
   * pause()) sends only a dwell on Resume; with pinch clicks alone no dwell
   * would click, so the dwell is let through until it resumes.
   */
  #pausedClicks() {
    const g = this.#fm?.gestures;
    if (!g || !this.#fm) return;
    const paused = this.#fm.paused;
    if (paused && !this.#resumeByDwell && g.options.clicks === 'pinch') {
      g.setOptions({ clicks: 'both' });
      this.#resumeByDwell = true;
    } else if (!paused && this.#resumeByDwell) {
      g.setOptions({ clicks: 'pinch' });
      this.#resumeByDwell = false;
    }
  }

  /** The click window chooses what a dwell does: hidden when only a pinch clicks. */
  #showClickWindow() {
    this.#parts.clicks.hidden = this.#clicks() === 'pinch';
  }

  /** Fixed and movable (a preview the keyboard reaches), or inline in the host's layout. */
  #layout() {
    const { preview } = this.#parts;
    if (this.hasAttribute('inline')) {
      preview.removeAttribute('tabindex');
      preview.removeAttribute('role');
      preview.removeAttribute('aria-label');
    } else {
      preview.tabIndex = 0;
      preview.setAttribute('role', 'img');
      preview.setAttribute('aria-label', 'Camera preview (arrow keys move it)');
    }
  }

  connectedCallback() {
    if (this.hasAttribute('autostart') && !this.#fm) this.start();
  }

  disconnectedCallback() {
    this.stop();
  }

  /**
   * Starts the pointer (the camera, or the demo with the `demo` attribute);
   * resolves to the controller, or to null when it failed or stop() (or
   * the element's removal) came first: a start in progress is aborted, and
   * no camera stays on.
   */
  async start() {
    if (this.#fm || this.#starting) return this.#fm;
    this.#starting = true;
    const abort = new AbortController();
    this.#abort = abort;
    const p = this.#parts;
    this.#show('starting');
    const demo = this.getAttribute('demo');
    const given = this.options?.signal;
    const signal = given instanceof AbortSignal ? AbortSignal.any([abort.signal, given]) : abort.signal;
    try {
      this.#fm = await FingerMouse.start({
        video: p.video,
        ...(demo !== null ? { demo: { scene: demo || '518' } } : {}),
        ...(this.hasAttribute('targets') ? { targets: /** @type {string} */ (this.getAttribute('targets')) } : {}),
        ...(this.thumb ? { thumb: this.thumb } : {}),
        ...(this.getAttribute('marker') ? { marker: /** @type {string} */ (this.getAttribute('marker')) } : {}),
        ...(this.hasAttribute('clicks') ? { clicks: /** @type {import('./index.js').ClickSource} */ (this.getAttribute('clicks')) } : {}),
        ...(this.hasAttribute('click-by') ? { clickBy: /** @type {import('./controller.js').ClickBy[]} */ ((this.getAttribute('click-by') ?? '').split(/[\s,]+/).filter(Boolean)) } : {}),
        clickWindow: { container: p.clicks },
        ...(this.hasAttribute('keyboard') ? { keyboard: true } : {}),
        ...dwellAttributes((n) => this.getAttribute(n)),
        dwellWhilePaused: '[data-fm-resume]',
        ...this.options,
        signal,
      });
    } catch (/** @type {any} */ e) {
      if (abort.signal.aborted) {
        // Stopped (or removed) while starting: nothing is on, and that is no error.
        this.#show('stopped');
        return null;
      }
      this.#show('error', e.message);
      this.dispatchEvent(new CustomEvent('error', { detail: { code: e.code, fatal: true, starting: true, message: e.message, error: e } }));
      return null;
    } finally {
      this.#starting = false;
      if (this.#abort === abort) this.#abort = null;
    }
    const fm = /** @type {FingerMouse} */ (this.#fm);
    fm.addEventListener('state', (e) => {
      this.#calibrationSaid = null;
      this.#pausedClicks();
      this.#show(e.detail.state);
    });
    fm.addEventListener('frame', this.#onFrame);
    for (const type of ['click', 'confirm', 'error']) fm.addEventListener(type, (e) => this.dispatchEvent(new CustomEvent(type, { detail: /** @type {CustomEvent} */ (e).detail })));
    // A guarded control (the `confirm` option) armed by a dwell: said at once.
    fm.addEventListener('confirm', (e) => this.#say(confirmText(e.detail.target)));
    p.start.textContent = 'Stop';
    p.pause.disabled = false;
    this.toggleAttribute('mirrored', Boolean(fm.pointer.options.mirror));
    this.#showClickWindow();
    this.#show(fm.state);
    return fm;
  }

  /** Stops the pointer and releases the camera; a start() in progress is aborted. */
  stop() {
    this.#abort?.abort(new DOMException('The pointer was stopped while starting.', 'AbortError'));
    this.#abort = null;
    const fm = this.#fm;
    if (!fm) return;
    this.#fm = null;
    fm.stop();
    const p = this.#parts;
    p.start.textContent = 'Start';
    p.pause.disabled = true;
    p.clicks.hidden = false;
    this.#resumeByDwell = false;
    this.#setGesture('open');
    const m = p.markers;
    m.getContext('2d')?.clearRect(0, 0, m.width, m.height);
    this.#show('stopped');
  }

  /** One frame: the markers (and the calibration) drawn over the picture, the pinch's state, what the calibration says. */
  #frame(d) {
    this.#setGesture(gestureName(d.gesture));
    this.#draw(d);
    const said = calibrationText(d.calibration, this.mirrored);
    if (said === this.#calibrationSaid) return;
    this.#calibrationSaid = said;
    if (this.#state === 'searching') this.#show('searching', said ?? undefined);
  }

  /** A new pinch state: the `gesture` part at once, the live status after it settles, `gesturechange`. */
  #setGesture(name) {
    if (name === this.#gesture) return;
    this.#gesture = name;
    const p = this.#parts;
    p.gesture.textContent = GESTURE_TEXT[name] ?? '';
    p.gesture.hidden = !p.gesture.textContent;
    if (name === 'open') delete this.dataset.gesture;
    else this.dataset.gesture = name;
    this.dispatchEvent(new CustomEvent('gesturechange', { detail: { gesture: name } }));
    this.#show(this.#state);
  }

  /**
   * Draws a ring on each marker seen, in the preview's CSS px (mapped as the
   * picture is fitted: the video's object-fit), the thumb's joined to the
   * index's by a line that turns yellow while they pinch.
   */
  #draw(d) {
    const c = this.#parts.markers;
    const w = c.clientWidth;
    const h = c.clientHeight;
    if (!(w > 0 && h > 0 && d.width > 0 && d.height > 0)) return;
    const dpr = globalThis.devicePixelRatio || 1;
    if (c.width !== Math.round(w * dpr) || c.height !== Math.round(h * dpr)) {
      c.width = Math.round(w * dpr);
      c.height = Math.round(h * dpr);
    }
    const ctx = c.getContext('2d');
    if (!ctx) return;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, c.width, c.height);
    const fit = getComputedStyle(this.#parts.video).objectFit;
    const sx0 = w / d.width;
    const sy0 = h / d.height;
    const cover = Math.max(sx0, sy0);
    const contain = Math.min(sx0, sy0);
    const [sx, sy] = fit === 'fill' ? [sx0, sy0] : fit === 'contain' ? [contain, contain] : [cover, cover];
    const mirror = this.mirrored ? -1 : 1;
    // Camera px → canvas px: scaled, centred, flipped with the picture.
    ctx.setTransform(mirror * sx * dpr, 0, 0, sy * dpr, (w / 2 + (mirror * -d.width * sx) / 2) * dpr, ((h - d.height * sy) / 2) * dpr);
    const at = { tip: d.tip, thumb: d.gesture?.thumb };
    drawMarkers(ctx, at, markerSizes(this.#fm?.tracker ?? null), { px: 1 / Math.min(sx, sy), pinching: this.#gesture !== 'open', thumbColor: this.thumb });
    drawCalibration(ctx, d.calibration, d.width, d.height, 1 / Math.min(sx, sy));
  }

  /**
   * Shows a state: the pause button at once (and `statechange` when the
   * state changed), the status text once it has held for a moment.
   */
  #show(state, base = this.#statusText[state] ?? state) {
    const g = state === 'tracking' ? GESTURE_TEXT[this.#gesture] : '';
    const text = g ? `${base} ${g}` : base;
    const p = this.#parts;
    const changed = state !== this.#state;
    this.#state = state;
    const paused = Boolean(this.#fm?.paused);
    p.pause.textContent = paused ? 'Resume' : 'Pause';
    p.pause.setAttribute('aria-pressed', String(paused));
    this.dataset.state = state;
    if (changed) this.dispatchEvent(new CustomEvent('statechange', { detail: { state } }));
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

  /** Says `text` in the live status at once (until the next state settles). */
  #say(text) {
    clearTimeout(this.#timer);
    this.#announced = text;
    this.#parts.status.textContent = text;
  }
}
