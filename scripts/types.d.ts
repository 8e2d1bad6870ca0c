// What the type check of js/, www/ and extension/ (tsconfig.json, `npm
// test`'s types step) needs beyond TypeScript's DOM library: Chromium's
// MediaStreamTrackProcessor, the extension API (untyped: the project has no
// dependency for its types), and the one Node module the Node entry points use.

/** Chromium's MediaStreamTrackProcessor (the window only): a video track's frames as a stream. */
declare class MediaStreamTrackProcessor {
  constructor(init: { track: MediaStreamTrack; maxBufferSize?: number });
  readonly readable: ReadableStream<VideoFrame>;
}

/** The extension API (chrome.runtime, chrome.tabs, …), as the extension's scripts see it. */
declare const chrome: any;

declare module 'node:fs' {
  export function readFileSync(path: string | URL): Uint8Array;
}
