// What the calibration of init=auto shows over the camera picture
// (browsers only): the mask of what the marker finder takes for the tape,
// and the circle to hold the tape in. <finger-mouse>'s preview
// (js/element.js) and the page's overlay (www/overlay.js) draw it with
// drawCalibration; what it says is calibrationText (js/element_text.js).

/** @import { FingerMouseCalibration } from './index.js' */

/** The circle's ring: white over a dark edge, so that it shows on any picture. */
const RING = Object.freeze({ inner: '#ffffff', outer: 'rgba(0,0,0,0.6)' });

/** Each context's canvas the mask is put into, at the mask's size. @type {WeakMap<CanvasRenderingContext2D, HTMLCanvasElement | OffscreenCanvas>} */
const maskCanvases = new WeakMap();

/**
 * Draws `c` on `ctx`, in camera px (its transform maps them onto the
 * canvas) of a `width × height` frame: the mask scaled over the picture,
 * then the circle; `px` is one screen pixel in camera px.
 * @param {CanvasRenderingContext2D} ctx
 * @param {FingerMouseCalibration | null} c
 * @param {number} width
 * @param {number} height
 * @param {number} px
 */
export function drawCalibration(ctx, c, width, height, px) {
  if (!c) return;
  const { mask } = c;
  let canvas = maskCanvases.get(ctx);
  if (!canvas) {
    canvas = typeof OffscreenCanvas === 'function' ? new OffscreenCanvas(mask.width, mask.height) : document.createElement('canvas');
    maskCanvases.set(ctx, canvas);
  }
  if (canvas.width !== mask.width || canvas.height !== mask.height) {
    canvas.width = mask.width;
    canvas.height = mask.height;
  }
  const mctx = /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d'));
  mctx.putImageData(new ImageData(/** @type {Uint8ClampedArray<ArrayBuffer>} */ (mask.data), mask.width, mask.height), 0, 0);
  const smooth = ctx.imageSmoothingEnabled;
  ctx.imageSmoothingEnabled = false;
  ctx.drawImage(canvas, 0, 0, width, height);
  ctx.imageSmoothingEnabled = smooth;
  const circle = c.circle;
  if (!circle) return;
  ctx.beginPath();
  ctx.arc(circle.x, circle.y, circle.radius, 0, 2 * Math.PI);
  ctx.lineWidth = 5 * px;
  ctx.strokeStyle = RING.outer;
  ctx.stroke();
  ctx.lineWidth = 2.5 * px;
  ctx.strokeStyle = RING.inner;
  ctx.setLineDash([6 * px, 4 * px]);
  ctx.stroke();
  ctx.setLineDash([]);
}
