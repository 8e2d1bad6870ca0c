// Types of js/controller.js (FingerMouse: both entry points; start() needs a
// browser), and through it of js/extras.js (extras.d.ts: MarkerFinder,
// FittsSession, Reconnect, ClickWindow), js/element.js (element.d.ts:
// <finger-mouse>) and the Worker's views (mirror.d.ts).

import type { Box, ClickSource, GestureOptions, GesturePhase, Gestures, HandTracker, Method, PointerOptions, PointerStatus, Pointer, Tracker, TrackerOptions } from './index.js';
import type { Autoscroll, AutoscrollOptions, CalibrationCircle, CalibrationVerdict, ClickGesture, ClickWindow, MarkerColor, MarkerColorOption, ReconnectOptions, SwitchOptions } from './extras.js';
import type { HandTrackerView, TrackerView } from './mirror.js';

export * from './extras.js';
export * from './element.js';
export type { HandTrackerView, TrackerView } from './mirror.js';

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
  /** 'pinch' for a pinch's click, press or release, 'switch' for a switch press's (absent for a dwell). */
  source?: 'pinch' | 'switch';
}

/** A way to click (`clickBy`): a dwell, a pinch (with a thumb marker), a switch (a key, a gamepad button). */
export type ClickBy = 'dwell' | 'pinch' | 'switch';

/** The cursor's look (FingerMouseOptions.cursorStyle). */
export interface CursorStyle {
  /** Across, with the outline: 'small' (24 px), 'medium' (36 px), 'large' (56 px), 'x-large' (80 px), or px from 12 to 128 (default: the cursor's own, 34 px for the one made here). */
  size?: 'small' | 'medium' | 'large' | 'x-large' | number;
  /** Its fill, '#rrggbb' (default: the cursor's own). */
  color?: string;
  /** 'high': a thick black-and-white outline (default 'normal'). */
  contrast?: 'normal' | 'high';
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
  | 'invalid-option'
  | 'word-list';

/** The `keyboard` option's object. */
export interface KeyboardOptions {
  /** How many words are suggested (0 to 10, default 3). */
  suggestions?: number;
  /** The word list's URL (default: the package's English list), or false: no prediction. */
  words?: string | URL | false;
  /** Where the keyboard is shown (default: fixed along the viewport's bottom or top). */
  container?: HTMLElement;
}

/** What `FingerMouse.source` says the frames come from. */
export type FingerMouseSource = 'camera' | 'demo' | 'stream' | 'video';

export interface FingerMouseOptions {
  /** What `fm.source` reports (default 'camera'; 'demo' while the demo plays); 'demo' plays the demo, as `demo: true` does. */
  source?: FingerMouseSource;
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
  /**
   * 'auto' (default): find the marker by itself, once the view is safe to
   * start on (one region of the tape's colour, seen moving), or after the
   * person held the tape in the circle the `frame` event's `calibration`
   * shows; 'manual': wait for initAt/initBox.
   */
  init?: 'auto' | 'manual';
  /** The index marker's colour (default 'red'): 'blue', 'green', a tape's 'R,G,B', or a range. */
  marker?: MarkerColorOption;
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
  /**
   * The cursor's look, for low vision: set on the cursor as custom
   * properties (--fm-cursor-size, --fm-cursor-color, --fm-cursor-outline)
   * and `data-contrast`, which the cursor made here follows (a host's own
   * cursor may read them in its CSS).
   */
  cursorStyle?: CursorStyle;
  /**
   * Sound (Web Audio, default off): a short tick as a dwell starts and a
   * click as it fires; true is `{ volume: 0.5 }`.
   */
  sound?: boolean | { volume?: number };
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
   * passes is the target). Default DEFAULT_TARGETS, what a mouse user can
   * click: buttons, links, form controls, labels, summary, ARIA widget
   * roles, a tabindex of 0 or more, contenteditable, and the element under
   * the cursor itself when it has an `onclick` handler (not its ancestors:
   * a handler on the body would make the whole page a target; listeners
   * added with addEventListener cannot be known). A dwell elsewhere does
   * nothing. A pinch acts anywhere, as a mouse button does, unless
   * `targets` is given: then it acts only on targets too.
   */
  targets?: string | ((element: Element) => boolean);
  /**
   * What needs a second dwell to act (a selector or a predicate, like
   * `targets`; default none): the first dwell on it only arms it (a
   * `confirm` event, the cursor's data-action 'confirm'), the next dwell on
   * the same element acts, and a dwell on anything else disarms it.
   * CONFIRM_TARGETS is a form's submit buttons.
   */
  confirm?: string | ((element: Element) => boolean);
  /**
   * Called instead of sending the gesture's events, for dwells and pinches
   * alike (hover and move events still go).
   */
  click?: (detail: FingerMouseClick) => void;
  /**
   * How long start() waits for the source's first picture, ms (default
   * 10000): a camera or stream that gives none rejects with 'camera-busy'.
   */
  startTimeoutMs?: number;
  /** An on-screen click window (click, double click, right click, drag, scroll), fixed at the top right or in `container`. */
  clickWindow?: boolean | { sticky?: boolean; container?: HTMLElement };
  /**
   * The click window's Scroll and the scroll zones (Autoscroll's options,
   * page px and ms): the dead zone, the speed per px beyond it and its cap,
   * how long a return to the origin ends a scroll, and the zones at the
   * viewport's top and bottom (`edge` px, default 0: none) with how long
   * the cursor rests there first (docs/package.md, "Scrolling").
   */
  scroll?: AutoscrollOptions;
  /**
   * An on-screen keyboard, typed by dwell (or whatever clicks its keys),
   * shown while a text field (`<input>`, `<textarea>`, an editable element)
   * has the focus, or opened from the click window's Keyboard button; along
   * the bottom of the viewport, or the top when the field would be covered,
   * or in `container`. `suggestions` (0 to 10, default 3): the words
   * suggested; `words`: the word list's URL (`word count` lines; default
   * the package's English list, words/en.txt), or false for no prediction.
   * Default false.
   */
  keyboard?: boolean | KeyboardOptions;
  /** A selector of a resume control: while paused the cursor still dwells, but clicks only on it. */
  dwellWhilePaused?: string;
  /** The host's own text for error codes (start()'s rejections and `error` events). */
  messages?: Partial<Record<FingerMouseErrorCode, string | ((error: { code: FingerMouseErrorCode; message: string }) => string)>>;
  /** Aborting it rejects a pending start() (AbortError) and stops a running controller. */
  signal?: AbortSignal;
  /**
   * A second marker on the thumb (default false: one marker, dwell clicks):
   * its colour ('blue', 'green', or 'R,G,B' of the tape), or { color, box } with the thumb's box
   * on the first frame (otherwise it is found by its colour). With it, a
   * pinch presses, drags, clicks and scrolls (docs/package.md, "Gestures").
   */
  thumb?: 'blue' | 'green' | string | false | { color?: ThumbColor; box?: Box };
  /** What clicks: 'dwell' (default without a thumb), 'pinch' (default with one) or 'both'. `clickBy` says it with the switch too. */
  clicks?: ClickSource;
  /**
   * What clicks, one or more of 'dwell', 'pinch' (needs `thumb`) and
   * 'switch' (a key or a gamepad button: a switch interface, a foot pedal;
   * `switch` says which). Default: `clicks`' choice (dwell without a
   * thumb). Without 'dwell' a dwell clicks nothing (and without 'pinch'
   * either the pointer does not dwell: `pointer.dwell` must not turn it
   * on); give `clickBy` or `clicks`, not both. A switch press clicks where
   * the cursor is, as a dwell there would (the click window's action too).
   */
  clickBy?: ClickBy | ClickBy[];
  /** Which keys and gamepads the switch is (with 'switch' in `clickBy`). */
  switch?: SwitchOptions;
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
  /**
   * While init=auto searches: what the calibration saw (its verdict), the
   * circle to hold the tape in (null until asked for), and the mask of the
   * tape's colour (RGBA, `width × height`, to draw scaled over the picture);
   * null while tracking.
   */
  calibration: FingerMouseCalibration | null;
}

/** The `frame` event's `calibration`. */
export interface FingerMouseCalibration extends CalibrationVerdict {
  circle: CalibrationCircle | null;
  mask: { width: number; height: number; data: Uint8ClampedArray };
}

export interface FingerMouseEventMap {
  frame: CustomEvent<FingerMouseFrame>;
  /** A dwell made a gesture (not sent when the dwell was off every target). */
  click: CustomEvent<FingerMouseClick>;
  /** A dwell armed a guarded control (the `confirm` option): the next dwell on `target` acts. */
  confirm: CustomEvent<{ x: number; y: number; target: Element; element: Element | null }>;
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
  /** A pinch's wheel step, or the autoscroll's (`source` 'dwell': the click window's Scroll; 'edge': a scroll zone; with its deltaX). */
  scroll: CustomEvent<{ x: number; y: number; deltaY: number; deltaX?: number; source?: 'dwell' | 'edge'; element: Element | null }>;
}

export class FingerMouseError extends Error {
  constructor(code: FingerMouseErrorCode, message: string, cause?: unknown);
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
  /** Where the frames come from: the `source` option, 'demo' while the demo plays, else 'camera'. */
  readonly source: FingerMouseSource;
  readonly video: HTMLVideoElement;
  readonly stream: MediaStream | null;
  readonly width: number;
  readonly height: number;
  /**
   * The tracker (null while searching): a Tracker, or with a thumb a
   * HandTracker; in a Worker, a read-only view of the Worker's (TrackerView,
   * HandTrackerView), as of the last frame.
   */
  readonly tracker: Tracker | HandTracker | TrackerView | HandTrackerView | null;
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
  /** A new `cursorStyle` from now on (null: the cursor's own look); throws 'invalid-option' as start() does. */
  setCursorStyle(style: CursorStyle | null): void;
  /** A new `sound` from now on (false: silent); throws 'invalid-option' as start() does. */
  setSound(sound: boolean | { volume?: number }): void;
  /** The dwell action state (the click window's). */
  readonly actions: ClickWindow | null;
  /** The click window's Scroll and the scroll zones (the `scroll` option). */
  readonly autoscroll: Autoscroll | null;
  /** The on-screen click window's element, or null. */
  readonly clickWindow: HTMLElement | null;
  /** The on-screen keyboard's element (null: no `keyboard` option). */
  readonly keyboard: HTMLElement | null;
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
/**
 * Whether an event says it was sent by a FingerMouse cursor (not the mouse):
 * an untrusted event with the cursor's own `fingerMouse` property. A hint,
 * not proof: any script of the page can make such an event.
 */
export function isFingerMouseEvent(e: Event): boolean;
/** The selector of what a dwell acts on by default (the `targets` option). */
export const DEFAULT_TARGETS: string;
/** The selector of a form's submit buttons (for the `confirm` option; the extension's default). */
export const CONFIRM_TARGETS: string;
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
