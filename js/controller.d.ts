// Types of js/extras.js (MarkerFinder, FittsSession, Reconnect: both entry points) and
// js/controller.js (FingerMouse: both entry points; start() needs a browser).

import type { Box, ClickSource, GestureOptions, GesturePhase, Gestures, Method, PointerOptions, PointerStatus, Pointer, Tracker, TrackerOptions } from './index.js';

/** Marker colour for `new MarkerFinder` (all 0 to 1; default: red tape). */
export interface MarkerColor {
  hue?: number;
  hueTolerance?: number;
  minSaturation?: number;
  minValue?: number;
}

/** Finds the marker in a frame: automatic and click-to-initialise (src/tracking/marker_finder.rs). */
export class MarkerFinder {
  constructor(width: number, height: number, color?: MarkerColor);
  readonly width: number;
  readonly height: number;
  /**
   * A view of the finder's frame buffer in wasm memory, the same one until
   * wasm memory grows and detaches it (byteLength 0; then a new one): call
   * it before each write. `find`, `findAt` and `startTracker` throw while
   * the view it last returned is detached. Its bytes stay frame-buffer
   * memory after `free()`, so a view kept writes into no other object.
   */
  frameBuffer(): Uint8Array;
  /** The largest compact marker region (preferring one that touches skin): the window to track, or null. */
  find(): Box | null;
  /** The marker region at (or within 12 px of) pixel (x, y), or null. */
  findAt(x: number, y: number): Box | null;
  /** A new Tracker on the frame in this finder's buffer. */
  startTracker(box: Box, options?: TrackerOptions): Tracker;
  free(): void;
}

/** Fitts' law statistics (effective-width method) of one sequence (src/fitts.rs). */
export interface FittsSummary {
  trials: number;
  errors: number;
  errorRate: number;
  movementTimeMs: number;
  width: number;
  amplitude: number;
  id: number;
  sdX: number;
  effectiveWidth: number;
  effectiveAmplitude: number;
  effectiveId: number;
  throughput: number;
}

/** How a practice selection was made: the finger pointer's dwell or pinch, or anything else (the mouse, a touch, a key). */
export type FittsSelectedBy = 'dwell' | 'pinch' | 'mouse';

export class FittsSession {
  /** A session on targets of diameter `width` px. */
  constructor(width: number);
  /** Adds a selection made `by` a dwell, a pinch or the mouse (default 'mouse': anything but the finger pointer); returns whether it hit the target. */
  addTrial(fromX: number, fromY: number, toX: number, toY: number, selectX: number, selectY: number, timeMs: number, by?: FittsSelectedBy): boolean;
  /** Whether (x, y) lies inside the target centred at (toX, toY). */
  isHit(toX: number, toY: number, x: number, y: number): boolean;
  readonly length: number;
  /** Trials made `by` one way (all without it). */
  count(by?: FittsSelectedBy): number;
  readonly width: number;
  clear(): void;
  /** The statistics of every trial, or with `by` of those made that way alone; null before two such trials. */
  summary(by?: FittsSelectedBy): FittsSummary | null;
  /** ISO 9241-411 selection order of n targets (n + 1 entries). */
  static sequence(n: number): Uint32Array;
  /** Target centres [x0, y0, x1, y1, …] on a circle; target 0 at the top, clockwise. */
  static layout(n: number, cx: number, cy: number, diameter: number): Float64Array;
  free(): void;
}

/** `new Reconnect(config)`: the reconnection schedule's parameters (src/reconnect.rs). */
export interface ReconnectOptions {
  /** Delay before the first try, ms (0 to 600000; default 500). */
  firstDelayMs?: number;
  /** Each delay is this many times the one before (1 to 10; default 2). */
  factor?: number;
  /** No delay is longer, ms (firstDelayMs to 600000; default 4000). */
  maxDelayMs?: number;
  /** Tries in all (0 to 100; 0: no reconnection; default 4). */
  attempts?: number;
}

/**
 * When to try a camera whose video track ended again (src/reconnect.rs):
 * 0.5 s, 1 s, 2 s, 4 s by default; a withdrawn permission or a browser
 * without cameras ends it at once. The controller uses one; it is exported
 * for embedders with their own camera code.
 */
export class Reconnect {
  constructor(config?: ReconnectOptions);
  /** The track ended: the delay before try 1 (ms), or undefined when reconnection is off. */
  start(): number | undefined;
  /** The try under way failed with this error code: the delay before the next try (ms), or undefined to give up. */
  failed(code: FingerMouseErrorCode | string): number | undefined;
  /** The camera is back: idle again. */
  succeeded(): void;
  /** The number of the try scheduled or under way (1-based), 0 when idle. */
  readonly attempt: number;
  /** Tries in all. */
  readonly attempts: number;
  /** Every delay of the schedule, in order, ms. */
  schedule(): Float64Array;
  free(): void;
}

/** What a dwell does, as chosen in the click window. */
export type ClickAction = 'click' | 'double-click' | 'right-click' | 'drag';
/** What one dwell dispatches: an action's gesture, or a drag's press and release. */
export type ClickGesture = 'click' | 'double-click' | 'right-click' | 'press' | 'release';

/**
 * Which gesture each dwell makes (src/pointer/click_window.rs): a plain click
 * until another action is chosen; a dwell on the click window itself is a
 * plain click and uses nothing up; a drag presses on one dwell and releases
 * on the next, wherever it is; not sticky (default), a used action returns
 * to 'click'. FingerMouse holds one (`fm.actions`).
 */
export class ClickWindow {
  constructor(options?: { sticky?: boolean });
  readonly action: ClickAction;
  readonly sticky: boolean;
  /** Whether a drag holds the button (the next dwell releases it). */
  readonly pressed: boolean;
  /** Chooses the next dwells' action; false (nothing changes) while a drag holds the button. */
  choose(action: ClickAction): boolean;
  /** A dwell completed, on the click window or elsewhere: its gesture. */
  dwell(onWindow: boolean): ClickGesture;
  /** Lets go of a held button without a dwell; whether one was held. */
  cancel(): boolean;
  free(): void;
}

/** What `click(detail)` and the `click` event get. */
export interface FingerMouseClick {
  /** The cursor, client px. */
  x: number;
  y: number;
  /** The target acted on: the nearest of the hit element and its composed ancestors that `targets` accepts (null with `dispatch: false`). */
  target: Element | null;
  /** The deepest element under the cursor (through open shadow roots). */
  element: Element | null;
  action: ClickGesture;
  /** 'pinch' for a pinch's click, press or release (absent for a dwell). */
  source?: 'pinch';
}

/** The thumb's marker colour: a preset, 'R,G,B' of the tape, or a colour range. */
export type ThumbColor = 'blue' | 'green' | string | MarkerColor;

export type FingerMouseState = 'starting' | 'searching' | 'tracking' | 'lost' | 'paused' | 'reconnecting' | 'stopped' | 'error';
export type FingerMouseErrorCode =
  | 'permission-denied'
  | 'no-camera'
  | 'camera-busy'
  | 'track-ended'
  | 'resolution-changed'
  | 'unsupported'
  | 'tracker'
  | 'invalid-option';

export interface FingerMouseOptions {
  /** A <video> to play into (the page's own, to show the picture), or a MediaStream to use. */
  video?: HTMLVideoElement | MediaStream;
  /** A MediaStream to use instead of opening the camera. */
  stream?: MediaStream;
  /** The work canvas frames are drawn into when VideoFrame.copyTo is unavailable. */
  canvas?: HTMLCanvasElement;
  /**
   * The synthetic demo instead of a camera ('518' by default), through the
   * same pipeline. `stamp: true` writes each frame's index into the
   * picture's top-left corner (a row of black and white blocks), so that a
   * test can tell which frame every tip came from and score it against
   * that frame's `Scene.truth(i)`.
   */
  demo?: boolean | { scene?: string; width?: number; height?: number; seed?: number; stamp?: boolean };
  /** Camera constraints (default: the user-facing camera at width × height). */
  camera?: { deviceId?: string; facingMode?: string; width?: number; height?: number };
  /** Requested frame size (default 640 × 480). */
  width?: number;
  height?: number;
  /** Mirror x (default: on for a user-facing camera, off for the demo). */
  mirror?: boolean;
  /** 'auto' (default): find the marker by itself; 'manual': wait for initAt/initBox. */
  init?: 'auto' | 'manual';
  tracker?: TrackerOptions;
  /**
   * Pointer options over the package's defaults (`new Pointer()`'s: no
   * averaging, no dead zone, one-euro smoothing), with dwell clicking on
   * (its defaults; `dwell: false` turns it off); `mirror` defaults as
   * above, the page size is the window's and the camera size the stream's.
   */
  pointer?: PointerOptions;
  /** The cursor element (default: one is made), or false for none. */
  cursor?: HTMLElement | false;
  /** Send pointer and mouse events and dwell gestures to the element under the cursor (default true; see docs/package.md, "Click model"). */
  dispatch?: boolean;
  /** Force the canvas reader (default: VideoFrame.copyTo where available). */
  reader?: 'canvas';
  /**
   * Where frames are read and tracked and the pointer is updated: 'auto'
   * (default) in a Worker where the browser can (Worker and VideoFrame;
   * frames from a MediaStreamTrackProcessor where it has one, otherwise a
   * VideoFrame of the <video> per frame), and on the main thread elsewhere
   * or when the Worker cannot start (e.g. the one-file page from file://);
   * true: in a Worker or not at all (start() rejects with 'unsupported',
   * before the camera opens where the browser lacks Worker or VideoFrame);
   * false: on the main thread. Only the DOM work (the cursor, hit tests,
   * events) is on the main thread either way.
   */
  worker?: 'auto' | boolean;
  /**
   * When the camera's track ends (unplugged, taken by another program): try
   * getUserMedia again with the same constraints on this schedule (default
   * 0.5 s, 1 s, 2 s, 4 s), or false to fail at once. Only for a camera the
   * controller opened; a given stream or video fails at once.
   */
  reconnect?: ReconnectOptions | false;
  /** Where the wasm module comes from (see init). */
  wasm?: string | URL | Response | BufferSource | WebAssembly.Module;
  /**
   * What a dwell may act on: a CSS selector or a predicate, tested on the
   * element under the cursor and its composed ancestors (the nearest that
   * passes is the target). Default DEFAULT_TARGETS: buttons, links, form
   * controls, labels, summary, ARIA widget roles, [tabindex],
   * contenteditable, [onclick] and elements with an `onclick` handler
   * (listeners added with addEventListener cannot be known). A dwell
   * elsewhere does nothing.
   */
  targets?: string | ((element: Element) => boolean);
  /** Called instead of sending the gesture's events (hover and move events still go). */
  click?: (detail: FingerMouseClick) => void;
  /** An on-screen click window (click, double click, right click, drag), fixed at the top right or in `container`. */
  clickWindow?: boolean | { sticky?: boolean; container?: HTMLElement };
  /** A selector of a resume control: while paused the cursor still dwells, but clicks only on it. */
  dwellWhilePaused?: string;
  /** The host's own text for error codes (start()'s rejections and `error` events). */
  messages?: Partial<Record<FingerMouseErrorCode, string | ((error: { code: FingerMouseErrorCode; message: string }) => string)>>;
  /** Aborting it rejects a pending start() (AbortError) and stops a running controller. */
  signal?: AbortSignal;
  /**
   * A second marker on the thumb (default false: one marker, dwell clicks):
   * its colour ('blue', 'green', …), or { color, box } with the thumb's box
   * on the first frame (otherwise it is found by its colour). With it, a
   * pinch presses, drags, clicks and scrolls (docs/package.md, "Gestures").
   */
  thumb?: 'blue' | 'green' | false | { color?: ThumbColor; box?: Box };
  /** What clicks: 'dwell' (default without a thumb), 'pinch' (default with one) or 'both'. */
  clicks?: ClickSource;
  /** Gesture thresholds over the defaults (needs `thumb`). */
  gestures?: Omit<GestureOptions, 'clicks'>;
}

export interface FingerMouseFrame {
  /** The fingertip, camera px (null while searching or lost). */
  tip: { x: number; y: number } | null;
  pointer: { x: number; y: number; status: PointerStatus; dwellProgress: number; click: boolean };
  /** With a thumb: the pinch's phase, whether the cursor is frozen, the button, the markers' ratio and the thumb (camera px, null while lost). */
  gesture: { phase: GesturePhase; frozen: boolean; button: boolean; ratio: number; thumb: { x: number; y: number } | null } | null;
  state: FingerMouseState;
  confidence: number;
  nEff: number;
  presentedFrames: number;
  mediaTime: number;
  /** ms in the tracker (or the finder). */
  trackMs: number;
  /**
   * ms from the frame's arrival (the video frame callback; in a Worker, the
   * frame read from the track, or the callback that made the VideoFrame)
   * to the pointer update applied on the main thread (cursor moved, DOM
   * events sent).
   */
  latencyMs: number;
  width: number;
  height: number;
  time: number;
}

/** The Worker's tracker as the page sees it (FingerMouse `worker` mode): its last frame's values. */
export type TrackerView = Pick<
  Tracker,
  'x' | 'y' | 'vx' | 'vy' | 'lost' | 'reacquired' | 'confidence' | 'nEff' | 'window' | 'width' | 'height' | 'method' | 'seed' | 'particleCount' | 'estimate' | 'free'
> & {
  /** The last frame's particles (sent from the first call on, which returns an empty array). */
  particles(): Float32Array;
};

export interface FingerMouseEventMap {
  frame: CustomEvent<FingerMouseFrame>;
  /** A dwell made a gesture (not sent when the dwell was off every target). */
  click: CustomEvent<FingerMouseClick>;
  lost: CustomEvent<{ x: number; y: number; reacquired: boolean }>;
  found: CustomEvent<{ x: number; y: number; reacquired: boolean; box?: Box }>;
  state: CustomEvent<{ state: FingerMouseState; from: FingerMouseState }>;
  error: CustomEvent<{ code: FingerMouseErrorCode; fatal: boolean; message: string; error?: unknown }>;
  /** A try to reopen the camera is scheduled: try `attempt` of `attempts` in `delayMs` (at `at`, performance.now() time). */
  reconnecting: CustomEvent<{ attempt: number; attempts: number; delayMs: number; at: number; code?: FingerMouseErrorCode }>;
  /** The camera is back (try `attempt`); the loop goes on with the same tracker and pointer. */
  reconnected: CustomEvent<{ attempt: number; attempts: number }>;
  /** The page was hidden (the loop and the pointer pause) or shown again (they resume). */
  visibility: CustomEvent<{ hidden: boolean }>;
  /** A pinch held still then moved sent a wheel event of `deltaY` page px at the cursor. */
  scroll: CustomEvent<{ x: number; y: number; deltaY: number; element: Element | null }>;
}

export class FingerMouseError extends Error {
  readonly code: FingerMouseErrorCode;
}

/** The controller: camera (or demo) → tracker → pointer → cursor and DOM events. */
export class FingerMouse extends EventTarget {
  /**
   * Checks every option, then opens the source and starts; rejects with a
   * FingerMouseError ('invalid-option' before anything opens;
   * permission-denied, no-camera, camera-busy, unsupported — also in Node,
   * where it needs a browser), or the signal's reason when aborted.
   */
  static start(options?: FingerMouseOptions): Promise<FingerMouse>;
  readonly state: FingerMouseState;
  readonly source: 'camera' | 'demo' | string;
  readonly video: HTMLVideoElement;
  readonly stream: MediaStream | null;
  readonly width: number;
  readonly height: number;
  /** The tracker (null while searching); in a Worker, a read-only view of the Worker's, as of the last frame. */
  readonly tracker: Tracker | TrackerView | null;
  /**
   * The pointer. In a Worker, a view: its calls are checked here and go to
   * the Worker's Pointer, `options` and `paused` are current, `state`, `x`
   * and `y` the last frame's, and `update()` throws.
   */
  readonly pointer: Pointer;
  /** Whether frames are tracked in a Worker (the `worker` option, as start() settled it). */
  readonly worker: boolean;
  /** The wasm Gestures (null without a thumb). */
  readonly gestures: Gestures | null;
  readonly cursor: HTMLElement | null;
  /** The dwell action state (the click window's). */
  readonly actions: ClickWindow | null;
  /** The on-screen click window's element, or null. */
  readonly clickWindow: HTMLElement | null;
  readonly fps: number;
  /** Whether pause() paused the pointer (state may be 'reconnecting' meanwhile). */
  readonly paused: boolean;
  /** Whether the page is hidden: the loop and the pointer wait until it is shown. */
  readonly hidden: boolean;
  readonly reader: 'videoframe' | 'canvas';
  readonly trackerOptions: TrackerOptions & { method: Method };
  demoTruth(): { x: number; y: number } | null;
  latency(): { count: number; median: number; p95: number; trackMedian: number; trackP95: number; readMedian: number; driveMedian: number };
  reacquire(): void;
  initAt(x: number, y: number): void;
  initBox(box: Box): void;
  setTrackerOptions(options: TrackerOptions): void;
  setPointerOptions(options: PointerOptions): void;
  pause(): void;
  resume(): void;
  stop(): void;
  /** stop(), for `using`. */
  [Symbol.dispose](): void;
  /** stop(), for `await using`. */
  [Symbol.asyncDispose](): Promise<void>;
  addEventListener<K extends keyof FingerMouseEventMap>(type: K, listener: (ev: FingerMouseEventMap[K]) => void, options?: boolean | AddEventListenerOptions): void;
  addEventListener(type: string, listener: EventListenerOrEventListenerObject | null, options?: boolean | AddEventListenerOptions): void;
}

export const ERROR_CODES: readonly FingerMouseErrorCode[];
export function cameraError(e: unknown): FingerMouseError;
/** Whether an event was sent by a FingerMouse cursor (not the mouse). */
export function isFingerMouseEvent(e: Event): boolean;
/** The selector of what a dwell acts on by default (the `targets` option). */
export const DEFAULT_TARGETS: string;
/** The deepest element at client (x, y), through open shadow roots. */
export function elementAt(x: number, y: number, root?: Document | ShadowRoot): Element | null;

declare global {
  // Declared for TypeScript libs older than esnext.disposable (as @types/node does).
  interface SymbolConstructor {
    readonly dispose: unique symbol;
    readonly asyncDispose: unique symbol;
  }
}
/** The video inputs (labels appear once camera permission is given). */
export function listCameras(): Promise<{ deviceId: string; label: string }[]>;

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
 * the property), `thumb` (a second marker: 'blue', 'green' or 'R,G,B', empty
 * for blue; absent or 'off': one marker) and `clicks` ('dwell', 'pinch' or
 * 'both'), passed to FingerMouse.start(). The preview rings each marker seen
 * (part `markers`, a canvas over the picture); the pinch's state shows at
 * once in part `gesture` and in the status once it holds. Children with
 * `slot="preview"` are laid over the picture. Events: `statechange`
 * ({ state }), `gesturechange` ({ gesture }), and the controller's `click`
 * and `error` (with `starting: true` when start() failed).
 */
export class FingerMouseElement extends HTMLElement {
  /** Registers the element (default name 'finger-mouse'); throws in Node (needs a browser). */
  static define(name?: string): typeof FingerMouseElement;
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
