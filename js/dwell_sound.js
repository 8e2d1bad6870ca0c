// The dwell's sound (browsers only; private to the package): a short tick
// as a dwell starts and a lower click as it fires, as Web Audio tones (no
// audio files). The AudioContext is made on the first person's press or
// key on the page, or on the first tone, whichever comes first (a browser
// may keep it suspended until a gesture: it is resumed then, and before
// each tone), and closed by close(). The master gain is made once; a
// tone's oscillator and envelope are made per tone (Web Audio's source
// nodes play once), never per frame.

/** The tones: [frequency Hz, length s, loudness 0..1 before the volume]. */
const TONES = Object.freeze({ tick: [1320, 0.03, 0.5], click: [660, 0.09, 1] });

/** The Web Audio tones of the dwell. */
export class DwellSound {
  /** @type {AudioContext | null} */
  #ctx = null;
  /** @type {GainNode | null} */
  #gain = null;
  #volume;
  #closed = false;
  #unlock = (/** @type {Event} */ e) => {
    if (e.isTrusted) this.#context();
  };

  /** @param {number} volume  0..1 (checked by js/options.js) */
  constructor(volume) {
    this.#volume = volume;
    for (const type of ['pointerdown', 'keydown']) globalThis.addEventListener?.(type, this.#unlock, { capture: true, passive: true });
  }

  /** A dwell started. */
  tick() {
    this.#tone(TONES.tick);
  }

  /** A dwell fired. */
  click() {
    this.#tone(TONES.click);
  }

  /** Stops listening and closes the AudioContext. */
  close() {
    this.#closed = true;
    for (const type of ['pointerdown', 'keydown']) globalThis.removeEventListener?.(type, this.#unlock, { capture: true });
    this.#ctx?.close().catch(() => {});
    this.#ctx = null;
    this.#gain = null;
  }

  /** The AudioContext (made at the first call, resumed when suspended), or null without Web Audio. */
  #context() {
    if (this.#closed) return null;
    if (!this.#ctx) {
      const Context = globalThis.AudioContext ?? /** @type {any} */ (globalThis).webkitAudioContext;
      if (typeof Context !== 'function') return null;
      try {
        this.#ctx = /** @type {AudioContext} */ (new Context());
      } catch {
        return null;
      }
      this.#gain = this.#ctx.createGain();
      this.#gain.gain.value = this.#volume;
      this.#gain.connect(this.#ctx.destination);
    }
    if (this.#ctx.state === 'suspended') this.#ctx.resume().catch(() => {});
    return this.#ctx;
  }

  /** Plays one tone: a sine with a quick attack and decay. @param {readonly number[]} tone */
  #tone([freq, length, level]) {
    const ctx = this.#context();
    if (!ctx || !this.#gain || this.#volume === 0) return;
    const t = ctx.currentTime;
    const osc = ctx.createOscillator();
    const env = ctx.createGain();
    osc.frequency.value = freq;
    env.gain.setValueAtTime(0.0001, t);
    env.gain.exponentialRampToValueAtTime(level, t + 0.005);
    env.gain.exponentialRampToValueAtTime(0.0001, t + length);
    osc.connect(env).connect(this.#gain);
    osc.start(t);
    osc.stop(t + length + 0.01);
  }
}
