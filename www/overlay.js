// The page's overlay over the camera picture (www/app.js), in camera px:
// the valid region, the particles, the trail, the tracking window, the
// thumb's ring (js/markers.js, as <finger-mouse>'s preview draws it), a
// box being dragged round the tape, and while init=auto searches the mask
// of the tape's colour and the circle (js/calibration_view.js).

import { drawMarkers, markerSizes } from '../js/markers.js';
import { drawCalibration } from '../js/calibration_view.js';

/** @import { FingerMouseFrame, HandTracker, HandTrackerView, Tracker, TrackerView } from '../js/index.js' */

/** The tips the trail keeps. */
const TRAIL = 40;
const reducedMotion = matchMedia('(prefers-reduced-motion: reduce)');

/**
 * What the overlay shows of one frame besides the frame event's detail.
 * @typedef {object} OverlayView
 * @property {{ particles: boolean, window: boolean, trail: boolean, region: boolean }} show  the overlay settings
 * @property {{ x: number, y: number, width: number, height: number } | null} region  the valid region
 * @property {boolean} editing  the region is being edited
 * @property {Tracker | HandTracker | TrackerView | HandTrackerView | null} tracker
 * @property {{ x: number, y: number, width: number, height: number } | null} box  a box being dragged round the tape
 * @property {boolean} pinching  the pinch is not open
 * @property {string} thumbColor  the thumb's tape ('blue', 'green')
 */

export class Overlay {
  /** @type {number[]} x, y of the last tips */
  #trail = [];

  /** @param {HTMLCanvasElement} canvas */
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d'));
  }

  clear() {
    this.ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
  }

  /** Forgets the trail. */
  clearTrail() {
    this.#trail.length = 0;
  }

  /**
   * The trail follows `tip` (not while the person asks for reduced motion).
   * @param {{ x: number, y: number } | null} tip
   */
  follow(tip) {
    if (!tip || reducedMotion.matches) return;
    this.#trail.push(tip.x, tip.y);
    if (this.#trail.length > TRAIL * 2) this.#trail.splice(0, 2);
  }

  /**
   * Draws frame `d` with what `v` says.
   * @param {FingerMouseFrame} d
   * @param {OverlayView} v
   */
  draw(d, v) {
    const { canvas, ctx } = this;
    if (canvas.width !== d.width || canvas.height !== d.height) {
      canvas.width = d.width;
      canvas.height = d.height;
    }
    this.clear();
    const scale = Math.max(1, d.width / 640);
    const ov = v.show;
    if (ov.region && v.region) {
      ctx.setLineDash([10 * scale, 6 * scale]);
      ctx.lineWidth = 3 * scale;
      ctx.strokeStyle = v.editing ? '#ffd400' : '#00e5ff';
      ctx.strokeRect(v.region.x, v.region.y, v.region.width, v.region.height);
      ctx.setLineDash([]);
    }
    drawCalibration(ctx, d.calibration, d.width, d.height, scale);
    const t = v.tracker;
    if (t && ov.particles && 'particles' in t && t.particleCount) {
      const p = t.particles();
      ctx.fillStyle = '#ffd400';
      const r = 2 * scale;
      for (let i = 0; i < p.length; i += 3) ctx.fillRect(p[i] - r / 2, p[i + 1] - r / 2, r, r);
    }
    const trail = this.#trail;
    if (ov.trail && trail.length > 2) {
      ctx.strokeStyle = '#00ff66';
      ctx.lineWidth = 3 * scale;
      ctx.beginPath();
      ctx.moveTo(trail[0], trail[1]);
      for (let i = 2; i < trail.length; i += 2) ctx.lineTo(trail[i], trail[i + 1]);
      ctx.stroke();
    }
    if (t && ov.window) {
      const w = t.window;
      ctx.lineWidth = 3 * scale;
      ctx.strokeStyle = d.tip ? '#ffffff' : '#ff3b3b';
      ctx.strokeRect(w.x, w.y, w.width, w.height);
      ctx.strokeStyle = '#000000';
      ctx.lineWidth = 1 * scale;
      ctx.strokeRect(w.x - 2 * scale, w.y - 2 * scale, w.width + 4 * scale, w.height + 4 * scale);
    }
    // The thumb's ring and the line to it; the index has its window.
    if (d.gesture) drawMarkers(ctx, { tip: d.tip, thumb: d.gesture.thumb }, markerSizes(t), { px: 1.5 * scale, pinching: v.pinching, thumbColor: v.thumbColor, index: false });
    if (v.box) {
      const b = v.box;
      ctx.setLineDash([6 * scale, 4 * scale]);
      ctx.lineWidth = 2 * scale;
      ctx.strokeStyle = '#ffffff';
      ctx.strokeRect(b.x, b.y, b.width, b.height);
      ctx.setLineDash([]);
    }
  }
}
