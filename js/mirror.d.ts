// Types of js/mirror.js (private to the package): what FingerMouse's Worker
// mirrors to the page. The table below is the one declaration; the views'
// types are derived from it, and tsc checks js/mirror.js's table against it
// (`npm test`'s js step).

import type { Gestures, HandTracker, Pointer, Tracker } from './index.js';

/**
 * One mirrored object: `values`, posted with each frame's state (the view
 * answers them from the last frame's); `kept`, answered by the page's own
 * copy (which checks every call and keeps the settings); `calls`, made on
 * the page's own copy and then on the Worker's.
 */
export interface Mirror<V extends readonly string[], K extends readonly string[], C extends readonly string[]> {
  readonly values: V;
  readonly kept: K;
  readonly calls: C;
}

/** The table: per mirrored object, what the Worker sends and what the page keeps. */
export interface Mirrors {
  readonly tracker: Mirror<
    readonly ['x', 'y', 'vx', 'vy', 'lost', 'reacquired', 'confidence', 'nEff', 'window', 'width', 'height', 'method', 'seed', 'particleCount', 'estimate'],
    readonly [],
    readonly []
  >;
  readonly hand: Mirror<
    readonly ['x', 'y', 'lost', 'reacquired', 'confidence', 'nEff', 'window', 'width', 'height', 'estimate', 'thumbX', 'thumbY', 'thumbLost', 'indexSize', 'thumbSize'],
    readonly [],
    readonly []
  >;
  readonly pointer: Mirror<
    readonly ['state', 'x', 'y'],
    readonly ['options', 'paused'],
    readonly ['setOptions', 'setPageSize', 'setCameraSize', 'recenter', 'pause', 'resume']
  >;
  readonly gestures: Mirror<readonly ['phase', 'button'], readonly ['options'], readonly ['setOptions']>;
}

export declare const MIRRORS: Mirrors;

/** Every member a mirror names. */
type Named<M> = M extends Mirror<infer V, infer K, infer C> ? V[number] | K[number] | C[number] : never;

/**
 * The Worker's Tracker as the page sees it (FingerMouse `worker` mode): its
 * last frame's values, read-only, and `particles()`, which returns an empty
 * array on its first call and the last frame's particles from then on.
 */
export type TrackerView = Readonly<Pick<Tracker, Named<Mirrors['tracker']>>> & {
  particles(): Float32Array;
  /** Nothing to free: the tracker is the Worker's. */
  free(): void;
};

/** The Worker's HandTracker (two markers) as the page sees it: its last frame's values, read-only. */
export type HandTrackerView = Readonly<Pick<HandTracker, Named<Mirrors['hand']>>> & {
  /** Nothing to free: the tracker is the Worker's. */
  free(): void;
};

/**
 * The Worker's Pointer as the page sees it: every call is checked by a
 * Pointer of the page's own and then made on the Worker's; `options` and
 * `paused` are current, `state`, `x` and `y` the last frame's, `update()`
 * throws (the Worker updates it).
 */
export type PointerView = Pick<Pointer, Named<Mirrors['pointer']> | 'update' | 'free'>;

/** The Worker's Gestures as the page sees it, as PointerView is the Pointer's: `phase` and `button` the last frame's. */
export type GesturesView = Pick<Gestures, Named<Mirrors['gestures']> | 'update' | 'free'>;

/** A mirrored object's values of one frame, as posted (a tracker's with its particles once asked for). */
export type Snapshot = Record<string, unknown> & { particles?: Float32Array | null };

/**
 * A view's class: `last()` gives the last frame's values (null before the
 * first), `own` is the page's own copy (none for a tracker), and
 * `post(method, args)` sends a call to the Worker's.
 */
type ViewClass<V> = new (last: () => Snapshot | null, own?: object | null, post?: (method: string, args: unknown[]) => void) => V;
export declare const TrackerView: ViewClass<TrackerView>;
export declare const HandTrackerView: ViewClass<HandTrackerView>;
export declare const PointerView: ViewClass<PointerView>;
export declare const GesturesView: ViewClass<GesturesView>;

/** The values `MIRRORS[kind]` names, read from `object` (the Worker's side: what it posts). */
export declare function mirrorValues(kind: keyof Mirrors, object: object): Snapshot;
