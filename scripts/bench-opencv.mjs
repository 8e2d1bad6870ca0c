// The peer half of `npm run bench` (issue 12): finger-mouse's `track(rgba)`
// and zero-copy path against OpenCV.js meanShift (`@techstark/opencv-js`, a
// dev dependency), the tracker a web developer would pick, on the same
// frames in the same run, in Node.
//
// Frames: the "518" scene at 352×240, 640×480, 1280×720 and 1920×1080,
// frames 40–69 rendered beforehand and played forwards then backwards, each
// tracker started on the truth of frame 40.
//
//   finger-mouse track(rgba)   new Tracker(…, { particles: 50 }) from the
//                              package's js/node.js; rgba is a
//                              Uint8ClampedArray (ImageData.data), copied in,
//                              the estimate object returned
//   finger-mouse zero-copy     tracker.trackBuffer() on a frame already in
//                              tracker.frameBuffer() (the untimed set stands
//                              in for VideoFrame.copyTo), x, y, lost read
//   OpenCV.js meanShift        the frame copied into a CV_8UC4 Mat, RGBA →
//                              RGB → HSV, the hue back-projection of the
//                              first window's hue histogram (saturation ≥ 60,
//                              value ≥ 32), cv.meanShift with at most 10
//                              iterations or a shift under 1 px: OpenCV's own
//                              tutorial pipeline, as the native peer ran it
//
// Each frame is timed on its own (performance.now()); the table shows the
// median and p95 per frame, the ratio of OpenCV.js's median to ours, and the
// mean distance from the truth (so that a peer that lost the tip shows).
// The three run interleaved, one pass over the clip each in turn.
//
//   node scripts/bench-opencv.mjs [--quick]

import { createRequire } from 'node:module';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { ROOT, UserError, isEntryPoint, main } from './util.mjs';

export const SIZES = [
  [352, 240],
  [640, 480],
  [1280, 720],
  [1920, 1080],
];
const FIRST = 40;
const FRAMES = 30;
const PARTICLES = 50;
/** Issue 12's goal for `track(rgba)`, µs per frame, and its ratios to OpenCV.js. */
export const GOAL_US = 25;

/**
 * `{ cv }`: the OpenCV.js module, ready. The module object is a thenable
 * that resolves to itself, so awaiting it never ends: it is required (an
 * `await import()` would adopt its `then`), polled for `cv.Mat`, and
 * returned inside an object (an async function returning it would adopt
 * its `then` as well).
 */
async function openCv() {
  let cv;
  try {
    cv = createRequire(import.meta.url)('@techstark/opencv-js');
  } catch (e) {
    throw new UserError(`@techstark/opencv-js is not installed (npm ci installs the dev dependencies): ${e.message}`);
  }
  const t0 = performance.now();
  while (!cv.Mat) {
    if (performance.now() - t0 > 60_000) throw new UserError('OpenCV.js did not finish loading in 60 s');
    await new Promise((r) => setTimeout(r, 5));
  }
  return { cv };
}

/** OpenCV.js meanShift on a hue back-projection, started on `box` of `first`. */
function openCvTracker(cv, first, w, h, box) {
  const src = new cv.Mat(h, w, cv.CV_8UC4);
  const rgb = new cv.Mat();
  const hsv = new cv.Mat();
  const back = new cv.Mat();
  const hist = new cv.Mat();
  const planes = new cv.MatVector();
  const toHsv = (rgba) => {
    src.data.set(rgba);
    cv.cvtColor(src, rgb, cv.COLOR_RGBA2RGB);
    cv.cvtColor(rgb, hsv, cv.COLOR_RGB2HSV);
  };
  toHsv(first);
  let window = new cv.Rect(box.x, box.y, box.width, box.height);
  const roi = hsv.roi(window);
  const lo = new cv.Mat(roi.rows, roi.cols, roi.type(), [0, 60, 32, 0]);
  const hi = new cv.Mat(roi.rows, roi.cols, roi.type(), [180, 255, 255, 0]);
  const mask = new cv.Mat();
  cv.inRange(roi, lo, hi, mask);
  const roiPlanes = new cv.MatVector();
  roiPlanes.push_back(roi);
  cv.calcHist(roiPlanes, [0], mask, hist, [180], [0, 180]);
  cv.normalize(hist, hist, 0, 255, cv.NORM_MINMAX);
  for (const m of [roi, lo, hi, mask, roiPlanes]) m.delete();
  planes.push_back(hsv);
  const criteria = new cv.TermCriteria(cv.TERM_CRITERIA_EPS | cv.TERM_CRITERIA_COUNT, 10, 1);
  return {
    track(rgba) {
      toHsv(rgba);
      cv.calcBackProject(planes, [0], hist, back, [0, 180], 1);
      window = cv.meanShift(back, window, criteria)[1];
      return { x: window.x + (window.width - 1) / 2, y: window.y + (window.height - 1) / 2 };
    },
    free() {
      for (const m of [src, rgb, hsv, back, hist, planes]) m.delete();
    },
  };
}

const quantile = (xs, q) => {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(q * s.length))];
};

/** Times every frame of `rounds` passes of three peers, interleaved; returns the rows. */
export async function benchOpenCv({ quick = false } = {}) {
  const [mod, scenes, { cv }] = await Promise.all([
    import(pathToFileURL(path.join(ROOT, 'js/node.js')).href),
    import(pathToFileURL(path.join(ROOT, 'js/scenes-node.js')).href),
    openCv(),
  ]);
  await mod.default();
  await scenes.default();
  const rounds = quick ? 2 : 8;
  const rows = [];
  for (const [w, h] of SIZES) {
    const scene = new scenes.Scene('518', 1, w, h);
    const frames = Array.from({ length: FRAMES }, (_, i) => scene.render(FIRST + i));
    const truth = Array.from({ length: FRAMES }, (_, i) => scene.truth(FIRST + i));
    const order = [...Array(FRAMES).keys(), ...[...Array(FRAMES).keys()].reverse()].slice(1);
    const ib = scene.initialBox();
    const t = truth[0];
    const box = { x: Math.round(t.x - (ib.width - 1) / 2), y: Math.round(t.y - (ib.height - 1) / 2), width: ib.width, height: ib.height };
    scene.free();
    const options = { particles: PARTICLES, seed: 0x5eed };
    const copying = new mod.Tracker(frames[0], w, h, box, options);
    const zero = new mod.Tracker(frames[0], w, h, box, options);
    const peer = openCvTracker(cv, frames[0], w, h, box);
    const peers = {
      copy: (i) => copying.track(frames[i]),
      zero: (i) => {
        zero.frameBuffer().set(frames[i]);
        const t0 = performance.now();
        zero.trackBuffer();
        const dt = performance.now() - t0;
        return { x: zero.x, y: zero.y, dt };
      },
      opencv: (i) => peer.track(frames[i]),
    };
    const times = { copy: [], zero: [], opencv: [] };
    const error = { copy: [], zero: [], opencv: [] };
    for (let r = 0; r <= rounds; r++) {
      for (const [name, step] of Object.entries(peers)) {
        for (const i of order) {
          const t0 = performance.now();
          const e = step(i);
          const dt = e.dt ?? performance.now() - t0;
          // Round 0 warms V8, the caches and the trackers up.
          if (r > 0) {
            times[name].push(dt * 1000);
            error[name].push(Math.hypot(e.x - truth[i].x, e.y - truth[i].y));
          }
        }
      }
    }
    copying.free();
    zero.free();
    peer.free();
    const stat = (name) => ({
      median: quantile(times[name], 0.5),
      p95: quantile(times[name], 0.95),
      error: error[name].reduce((a, b) => a + b, 0) / error[name].length,
    });
    rows.push({ size: `${w}×${h}`, copy: stat('copy'), zero: stat('zero'), opencv: stat('opencv') });
  }
  return rows;
}

export function openCvTable(rows) {
  const us = (v) => (v < 100 ? v.toFixed(1) : Math.round(v).toLocaleString('en-US'));
  const lines = [
    `| frame | track(rgba) µs, median (p95) | zero-copy µs, median (p95) | OpenCV.js meanShift µs, median (p95) | OpenCV.js ÷ track(rgba) | OpenCV.js ÷ zero-copy | mean error px: track / zero-copy / OpenCV.js | track(rgba) ≤ ${GOAL_US} µs |`,
    '|---|---:|---:|---:|---:|---:|---:|---|',
  ];
  for (const r of rows) {
    const goal = r.copy.median <= GOAL_US ? 'met' : `${us(r.copy.median - GOAL_US)} µs over`;
    lines.push(
      `| ${r.size} | ${us(r.copy.median)} (${us(r.copy.p95)}) | ${us(r.zero.median)} (${us(r.zero.p95)}) | ` +
        `${us(r.opencv.median)} (${us(r.opencv.p95)}) | ${(r.opencv.median / r.copy.median).toFixed(1)}× | ` +
        `${(r.opencv.median / r.zero.median).toFixed(1)}× | ${r.copy.error.toFixed(2)} / ${r.zero.error.toFixed(2)} / ${r.opencv.error.toFixed(2)} | ${goal} |`,
    );
  }
  return lines.join('\n');
}

if (isEntryPoint(import.meta.url)) {
  main(async () => {
    const rows = await benchOpenCv({ quick: process.argv.includes('--quick') });
    console.log(openCvTable(rows));
  });
}
