// The synthetic demo as a frame source (browsers only; private to the
// package): a Scene of finger-mouse/scenes played into a canvas at its
// frame rate, whose captureStream() feeds the very same pipeline as a
// camera. Only the demo loads the scenes module.

/** @import { Scene } from './scenes.js' */

export class DemoSource {
  /**
   * Loads the scenes module and starts the demo.
   * @param {string} name
   * @param {number} width
   * @param {number} height
   * @param {number} seed
   * @param {boolean} stamp  each frame's index written into its top-left corner
   */
  static async open(name, width, height, seed, stamp) {
    const scenes = await import('./scenes.js');
    await scenes.default();
    return new DemoSource(new scenes.Scene(name, seed, width, height), stamp);
  }

  /**
   * @param {Scene} scene
   * @param {boolean} stamp
   */
  constructor(scene, stamp) {
    this.scene = scene;
    this.stamp = stamp;
    this.canvas = document.createElement('canvas');
    this.canvas.width = this.scene.width;
    this.canvas.height = this.scene.height;
    this.ctx = /** @type {CanvasRenderingContext2D} */ (this.canvas.getContext('2d'));
    this.image = new ImageData(this.scene.width, this.scene.height);
    this.index = 0;
    this.shown = 0;
    this.stream = this.canvas.captureStream(this.scene.fps);
    this.draw();
    this.timer = setInterval(() => this.draw(), 1000 / this.scene.fps);
  }

  draw() {
    this.scene.renderInto(this.index, this.image.data, this.stamp);
    this.ctx.putImageData(this.image, 0, 0);
    this.shown = this.index;
    this.index = (this.index + 1) % this.scene.len;
  }

  /** The true tip of the frame last drawn (for tests and the overlay). */
  truth() {
    return this.scene.truth(this.shown);
  }

  stop() {
    clearInterval(this.timer);
    for (const t of this.stream.getTracks()) t.stop();
    this.scene.free();
  }
}
