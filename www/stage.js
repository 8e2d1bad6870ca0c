// The stage under the picture (www/app.js): a click on the tape starts
// tracking there, a box dragged round it starts tracking on the box, and
// while the valid region is edited a drag moves it or draws a new one.
// The mouse's (or a pen's) events only: the finger cursor's are ignored.

import { isFingerMouseEvent } from '../js/index.js';

/** @import { FingerMouse } from '../js/index.js' */

/** @typedef {{ x: number, y: number, width: number, height: number }} Rect */

/**
 * @param {{ x: number, y: number }} a
 * @param {{ x: number, y: number }} b
 * @returns {Rect}
 */
const boxOf = (a, b) => ({ x: Math.min(a.x, b.x), y: Math.min(a.y, b.y), width: Math.abs(a.x - b.x), height: Math.abs(a.y - b.y) });

/**
 * Listens on `stage` over the overlay canvas `overlay` (camera px).
 * @param {object} p
 * @param {HTMLElement} p.stage
 * @param {HTMLCanvasElement} p.overlay
 * @param {() => FingerMouse | null} p.controller  the running controller
 * @param {() => boolean} p.mirrored
 * @param {() => Rect | null} p.region  the valid region, camera px
 * @param {(r: Rect) => void} p.setRegion  a new valid region (camera px, inside the frame)
 */
export function setupStage({ stage, overlay, controller, mirrored, region, setRegion }) {
  /** @type {{ start: { x: number, y: number }, box: Rect | null, move: Rect | null } | null} */
  let drag = null;
  let editing = false;

  /** @param {PointerEvent} e */
  const cameraPoint = (e) => {
    const r = overlay.getBoundingClientRect();
    const fm = controller();
    const w = fm?.width || overlay.width;
    const h = fm?.height || overlay.height;
    let x = ((e.clientX - r.left) / r.width) * w;
    const y = ((e.clientY - r.top) / r.height) * h;
    if (mirrored()) x = w - x;
    return { x, y };
  };

  /** The region moved or drawn, kept inside the frame. @param {Rect} r */
  const place = (r) => {
    const fm = /** @type {FingerMouse} */ (controller());
    const w = fm.width;
    const h = fm.height;
    const width = Math.min(r.width, w);
    const height = Math.min(r.height, h);
    setRegion({ x: Math.max(0, Math.min(w - width, r.x)), y: Math.max(0, Math.min(h - height, r.y)), width, height });
  };

  stage.addEventListener('pointerdown', (e) => {
    if (!controller() || isFingerMouseEvent(e) || e.button !== 0) return;
    const p = cameraPoint(e);
    const r = region();
    const inside = r && p.x >= r.x && p.x <= r.x + r.width && p.y >= r.y && p.y <= r.y + r.height;
    drag = { start: p, box: null, move: editing && inside ? r : null };
    stage.setPointerCapture(e.pointerId);
    e.preventDefault();
  });
  stage.addEventListener('pointermove', (e) => {
    if (!drag || isFingerMouseEvent(e)) return;
    const p = cameraPoint(e);
    if (drag.move) {
      const r = drag.move;
      place({ x: r.x + p.x - drag.start.x, y: r.y + p.y - drag.start.y, width: r.width, height: r.height });
    } else if (Math.hypot(p.x - drag.start.x, p.y - drag.start.y) > 4) {
      drag.box = boxOf(drag.start, p);
    }
  });
  stage.addEventListener('pointerup', (e) => {
    if (!drag || isFingerMouseEvent(e)) return;
    const d = drag;
    drag = null;
    const fm = controller();
    if (!fm || d.move) return;
    if (editing) {
      if (d.box && d.box.width > 20 && d.box.height > 20) place(d.box);
      return;
    }
    if (d.box && d.box.width >= 4 && d.box.height >= 4) fm.initBox(d.box);
    else fm.initAt(d.start.x, d.start.y);
  });
  stage.addEventListener('pointercancel', () => (drag = null));

  return {
    /** The box being dragged round the tape (camera px), or null. */
    get box() {
      return drag?.box ?? null;
    },
    /** Whether the valid region is being edited. */
    get editing() {
      return editing;
    },
    /** @param {boolean} on */
    set editing(on) {
      editing = on;
      stage.classList.toggle('editing', on);
    },
  };
}
