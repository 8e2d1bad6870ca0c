// The fingertip markers drawn over the camera picture (browsers only): a
// ring on each marker seen, as large as the tracker sees it, and with a
// thumb the line between the two tips, yellow while they pinch.
// <finger-mouse>'s preview (js/element.js) and the page's overlay
// (www/overlay.js) draw them with drawMarkers.

/** @import { HandTracker, Tracker } from './index.js' */
/** @import { HandTrackerView, TrackerView } from './mirror.js' */

/** The colours: the index's ring, the thumb's by its tape, the line while pinching and while not. */
export const MARKER_COLORS = Object.freeze({
  index: '#ff4d4d',
  thumb: Object.freeze({ blue: '#4d9bff', green: '#33d17a' }),
  pinched: '#ffd400',
  open: 'rgba(255,255,255,0.6)',
});

/**
 * The markers' sizes, px (what their rings' diameters are): a two-marker
 * tracker's (or its view's) indexSize and thumbSize; one marker's window width.
 * @param {Tracker | HandTracker | TrackerView | HandTrackerView | null} tracker
 */
export function markerSizes(tracker) {
  if (!tracker) return { index: 0, thumb: 0 };
  if ('indexSize' in tracker) return { index: tracker.indexSize, thumb: tracker.thumbSize };
  return { index: tracker.window.width, thumb: 0 };
}

/**
 * Draws on `ctx`, in camera px (its transform maps them onto the canvas),
 * the line from the index tip to the thumb's, then a ring on each (the
 * index's only with `index`): a black edge under its colour, at least
 * 6 drawn px across, `px` being one drawn pixel in camera px.
 * @param {CanvasRenderingContext2D} ctx
 * @param {{ tip: { x: number, y: number } | null, thumb: { x: number, y: number } | null | undefined }} at
 * @param {{ index: number, thumb: number }} sizes  markerSizes()
 * @param {{ px: number, pinching: boolean, thumbColor: unknown, index?: boolean }} style
 */
export function drawMarkers(ctx, { tip, thumb }, sizes, { px, pinching, thumbColor, index = true }) {
  /**
   * @param {number} x
   * @param {number} y
   * @param {number} size
   * @param {string} color
   */
  const ring = (x, y, size, color) => {
    ctx.beginPath();
    ctx.arc(x, y, Math.max(6 * px, size / 2), 0, 2 * Math.PI);
    ctx.lineWidth = 3 * px;
    ctx.strokeStyle = '#000';
    ctx.stroke();
    ctx.lineWidth = 2 * px;
    ctx.strokeStyle = color;
    ctx.stroke();
  };
  if (tip && thumb) {
    ctx.beginPath();
    ctx.moveTo(tip.x, tip.y);
    ctx.lineTo(thumb.x, thumb.y);
    ctx.lineWidth = 2 * px;
    ctx.strokeStyle = pinching ? MARKER_COLORS.pinched : MARKER_COLORS.open;
    ctx.stroke();
  }
  if (tip && index) ring(tip.x, tip.y, sizes.index, MARKER_COLORS.index);
  const colors = /** @type {Record<string, string>} */ (MARKER_COLORS.thumb);
  if (thumb) ring(thumb.x, thumb.y, sizes.thumb, colors[String(thumbColor)] ?? colors.blue);
}
