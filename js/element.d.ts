// Types of js/element.js: <finger-mouse> (both entry points; js/controller.d.ts,
// and so js/index.d.ts, re-export them).

import type { ClickSource } from './index.js';
import type { FingerMouse, FingerMouseClick, FingerMouseErrorCode, FingerMouseOptions, FingerMouseState } from './controller.js';

/** The states `<finger-mouse>`'s status names: the controller's, and 'idle' before the first start. */
export type FingerMouseElementState = FingerMouseState | 'idle';

/** The pinch as `<finger-mouse>` shows it: none, closing (the pointer held still), pinched, held (ready to scroll), a drag, a scroll. */
export type FingerMouseElementGesture = 'open' | 'closing' | 'pinched' | 'held' | 'drag' | 'scroll';

/**
 * `<finger-mouse>` (js/element.js): the camera preview (movable by drag or
 * arrow keys), the status (a debounced polite live region), Start/Stop,
 * Pause/Resume (a dwell presses it while paused) and the click window, in an
 * open shadow root. Parts: panel, preview, status, controls, start, pause,
 * click-window. Custom properties: --fm-preview-width, --fm-preview-aspect
 * (4 / 3), --fm-preview-fit (the picture's object-fit, cover), --fm-gap,
 * --fm-control-size, --fm-background, --fm-color, --fm-accent. Attributes:
 * `demo` (a scene name, or empty), `targets`, `autostart`, `inline` (laid
 * out by the host in its flow, not fixed nor movable), `mirrored` (reflects
 * the property), `marker` (the index marker's colour: 'red', 'blue',
 * 'green' or 'R,G,B'), `thumb` (a second marker: 'blue', 'green' or 'R,G,B', empty
 * for blue; absent or 'off': one marker), `clicks` ('dwell', 'pinch' or
 * 'both'), `click-by` ('dwell', 'pinch', 'switch', several apart by
 * spaces: `clickBy`) and `keyboard` (the on-screen keyboard, typed by dwell,
 * with its Keyboard button in the click window), passed to FingerMouse.start(); and the dwell's:
 * `dwell-time`, `dwell-radius`, `dwell-cooldown` (ms, page px, ms: the
 * pointer's `dwell`), `sound` (empty or 'on', 'off', or a volume from 0 to
 * 1), `cursor-size` ('small', 'medium', 'large', 'x-large' or px),
 * `cursor-color` ('#rrggbb') and `cursor-contrast` ('normal' or 'high'):
 * `cursorStyle`. Changed while running, the sound and the look change at
 * once, and the dwell when it is on (a value refused: an `error` event). The preview rings each marker seen
 * (part `markers`, a canvas over the picture), and while init=auto searches
 * the calibration's mask and circle, its words in the status; the pinch's state shows at
 * once in part `gesture` and in the status once it holds. Children with
 * `slot="preview"` are laid over the picture. Events: `statechange`
 * ({ state }), `gesturechange` ({ gesture }), and the controller's `click`
 * and `error` (with `starting: true` when start() failed).
 */
export class FingerMouseElement extends HTMLElement {
  /** Registers the element (default name 'finger-mouse'); throws in Node (needs a browser). */
  static define(name?: string): typeof FingerMouseElement;
  /** The attributes whose changes the element reacts to at once (`inline`, `clicks`, the dwell's, the sound's and the cursor's). */
  static readonly observedAttributes: string[];
  /** Custom element reactions: `autostart` starts on connecting, and removal stops. */
  attributeChangedCallback(name: string): void;
  connectedCallback(): void;
  disconnectedCallback(): void;
  /** Extra FingerMouse.start() options (e.g. `{ stream }`), merged over the attributes'. */
  options: FingerMouseOptions;
  /** The running FingerMouse, or null. */
  readonly controller: FingerMouse | null;
  /** Whether the pointer is paused (false when it is not running). */
  readonly paused: boolean;
  /** Whether the preview and the pointer are mirrored; set while running, it changes the pointer's `mirror`; start() sets it from the controller's choice. */
  mirrored: boolean;
  /** The thumb's marker colour, or false for one marker (reflects the `thumb` attribute; takes effect at the next start()). */
  get thumb(): 'blue' | 'green' | string | false;
  set thumb(value: 'blue' | 'green' | string | false | null);
  /** What clicks (reflects the `clicks` attribute; null: the controller's default). Set while running with a thumb, it changes at once; while paused a dwell is let through, so that Resume can be dwelt on. */
  get clicks(): ClickSource | null;
  set clicks(value: ClickSource | null);
  /** The pinch's state now ('open' without a thumb). */
  readonly gesture: FingerMouseElementGesture;
  /**
   * The status's text per state; set a partial map (merged over the
   * element's own texts) for a host's own copy. Throws a TypeError on an
   * unknown state or a text that is not a string.
   */
  get statusText(): Readonly<Record<FingerMouseElementState, string>>;
  set statusText(texts: Partial<Record<FingerMouseElementState, string>>);
  /** Starts the pointer; resolves to the controller, or null when it could not start (an `error` event says why). */
  start(): Promise<FingerMouse | null>;
  stop(): void;
  /** Pauses the pointer; the Pause button turns Resume (which a dwell can press). */
  pause(): void;
  resume(): void;
  addEventListener<K extends keyof FingerMouseElementEventMap>(type: K, listener: (ev: FingerMouseElementEventMap[K]) => void, options?: boolean | AddEventListenerOptions): void;
  addEventListener(type: string, listener: EventListenerOrEventListenerObject | null, options?: boolean | AddEventListenerOptions): void;
}

/** The element's own events (`click` and `error` are the controller's, re-dispatched as CustomEvents). */
export interface FingerMouseElementEventMap {
  statechange: CustomEvent<{ state: FingerMouseElementState }>;
  gesturechange: CustomEvent<{ gesture: FingerMouseElementGesture }>;
  click: CustomEvent<FingerMouseClick>;
  error: CustomEvent<{ code: FingerMouseErrorCode; fatal: boolean; message: string; error?: unknown; starting?: boolean }>;
}
