// FingerMouse's errors (browsers and Node): the codes, the error class, the
// camera's refusals mapped onto them, and the host's own text for each code
// (the `messages` option), applied in one place.

/** Error codes of `error` events and of rejected `start()` promises. */
export const ERROR_CODES = Object.freeze([
  'permission-denied',
  'no-camera',
  'camera-busy',
  'track-ended',
  'resolution-changed',
  'unsupported',
  'tracker',
  'invalid-option',
  'word-list',
]);

/** An Error with a `code` from ERROR_CODES. */
export class FingerMouseError extends Error {
  /**
   * @param {import('./controller.js').FingerMouseErrorCode} code
   * @param {string} message
   * @param {unknown} [cause]
   */
  constructor(code, message, cause) {
    super(message, cause ? { cause } : undefined);
    this.name = 'FingerMouseError';
    this.code = code;
  }
}

/**
 * A FingerMouseError 'invalid-option' that names the option.
 * @param {string} name
 * @param {string} text
 */
export function invalid(name, text) {
  return new FingerMouseError('invalid-option', `${name} ${text}`);
}

/**
 * Maps a getUserMedia rejection onto a code and a message a person can act on.
 * @param {any} e
 */
export function cameraError(e) {
  const name = e?.name ?? '';
  if (name === 'NotAllowedError' || name === 'SecurityError' || name === 'PermissionDeniedError') {
    return new FingerMouseError(
      'permission-denied',
      'The browser was not allowed to use the camera.',
      e,
    );
  }
  if (name === 'NotFoundError' || name === 'DevicesNotFoundError' || name === 'OverconstrainedError') {
    return new FingerMouseError(
      'no-camera',
      name === 'OverconstrainedError'
        ? 'The chosen camera cannot deliver the requested picture.'
        : 'No camera was found.',
      e,
    );
  }
  if (name === 'NotReadableError' || name === 'TrackStartError' || name === 'AbortError') {
    return new FingerMouseError(
      'camera-busy',
      'The camera is busy: another program or tab may be using it.',
      e,
    );
  }
  if (name === 'TypeError' && !navigator.mediaDevices) {
    return new FingerMouseError('unsupported', 'This browser offers no camera here (a secure https:// or localhost page is needed).', e);
  }
  return new FingerMouseError('camera-busy', `The camera could not be started (${name || e}).`, e);
}

/**
 * The host's text for `code` (the `messages` option: a text, or a function
 * of the error or event detail), or undefined when it gave none.
 * @param {Record<string, string | ((e: any) => string)> | undefined} messages
 * @param {any} e  an error or an `error` event's detail
 * @returns {string | undefined}
 */
export function hostText(messages, e) {
  const m = messages?.[e?.code];
  const text = typeof m === 'function' ? m(e) : m;
  return typeof text === 'string' ? text : undefined;
}
