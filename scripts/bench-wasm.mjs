// The wasm half of `npm run bench`: µs per frame of the JavaScript API in
// Node, on the same workload as benches/track.rs (the "518" scene scaled to
// 352×240, 640×480 and 1280×720; frames 40–99 rendered beforehand and played
// forwards then backwards; the default adaptive tracker with 50, 200 and
// 1000 particles, started on the truth of frame 40), next to the native
// criterion figures of that bench (target/criterion/track/…/estimates.json).
//
// Three ways in, each timed on its own tracker:
//
//   copy        tracker.track(rgba)      rgba is a Uint8ClampedArray in JS
//                                        (ImageData.data); copied into wasm,
//                                        estimate object returned
//   set+buffer  view.set(rgba); tracker.trackBuffer(); read x, y, lost
//                                        (the copy done by TypedArray.set)
//   zero-copy   tracker.trackBuffer(); read x, y, lost — the pixels are
//                                        already in the frame buffer (as when
//                                        VideoFrame.copyTo / gl.readPixels /
//                                        scene.renderToTracker wrote them);
//                                        the untimed view.set stands in for
//                                        that producer
//
//   node scripts/bench-wasm.mjs [--quick] [--native-from-criterion-only]

import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const ROOT = path.resolve(path.dirname(new URL(import.meta.url).pathname), '..');
const SIZES = [
  [352, 240],
  [640, 480],
  [1280, 720],
];
const PARTICLES = [50, 200, 1000];
const FRAMES = 60;

/** Native mean ns per frame from criterion's output, or null. */
export function nativeNs(particles, w, h) {
  const f = path.join(ROOT, 'target/criterion/track', `adaptive-${particles}`, `${w}x${h}`, 'new/estimates.json');
  if (!existsSync(f)) return null;
  return JSON.parse(readFileSync(f, 'utf8')).mean.point_estimate;
}

/** Runs `step(k)` for at least `minMs` and `minIter` iterations; returns µs per call. */
function time(step, { minMs, minIter, timedInside = false }) {
  // Warm-up: let V8 and the tracker settle.
  for (let k = 0; k < 30; k++) step(k);
  let iter = 0;
  let inside = 0;
  const t0 = performance.now();
  while (iter < minIter || performance.now() - t0 < minMs) {
    const dt = step(iter);
    if (timedInside) inside += dt;
    iter++;
  }
  const total = performance.now() - t0;
  return ((timedInside ? inside : total) / iter) * 1000;
}

export async function benchWasm({ quick = false } = {}) {
  const mod = await import(pathToFileURL(path.join(ROOT, 'js/node.js')).href);
  const scenes = await import(pathToFileURL(path.join(ROOT, 'js/scenes-node.js')).href);
  await mod.default();
  await scenes.default();
  const { Tracker } = mod;
  const { Scene } = scenes;
  const budget = quick ? { minMs: 150, minIter: 60 } : { minMs: 700, minIter: 240 };
  const rows = [];
  for (const [w, h] of SIZES) {
    const scene = new Scene('518', 1, w, h);
    const frames = Array.from({ length: FRAMES }, (_, i) => scene.render(40 + i));
    const order = [...Array(FRAMES).keys(), ...[...Array(FRAMES).keys()].reverse()];
    const ib = scene.initialBox();
    const t = scene.truth(40);
    const box = {
      x: Math.round(t.x - (ib.width - 1) / 2),
      y: Math.round(t.y - (ib.height - 1) / 2),
      width: ib.width,
      height: ib.height,
    };
    for (const particles of PARTICLES) {
      const make = () => new Tracker(frames[0], w, h, box, { particles, seed: 0x5eed });
      const copying = make();
      const copyUs = time((k) => copying.track(frames[order[(k + 1) % order.length]]), budget);
      copying.free();

      const setting = make();
      let view = setting.frameBuffer();
      let sink = 0;
      const setUs = time((k) => {
        if (view.byteLength === 0) view = setting.frameBuffer();
        view.set(frames[order[(k + 1) % order.length]]);
        setting.trackBuffer();
        sink += setting.x + setting.y + (setting.lost ? 1 : 0);
      }, budget);
      setting.free();

      const zero = make();
      view = zero.frameBuffer();
      const zeroUs = time(
        (k) => {
          if (view.byteLength === 0) view = zero.frameBuffer();
          view.set(frames[order[(k + 1) % order.length]]);
          const t0 = performance.now();
          zero.trackBuffer();
          sink += zero.x + zero.y + (zero.lost ? 1 : 0);
          return performance.now() - t0;
        },
        { ...budget, timedInside: true },
      );
      zero.free();
      if (Number.isNaN(sink)) console.log('(NaN estimate)');
      const ns = nativeNs(particles, w, h);
      rows.push({ size: `${w}×${h}`, particles, copyUs, setUs, zeroUs, nativeUs: ns === null ? null : ns / 1000 });
    }
    scene.free();
  }
  return rows;
}

export function table(rows) {
  const f = (v) => (v === null ? '–' : v < 100 ? v.toFixed(1) : v.toFixed(0));
  const lines = [
    '| frame | particles | native µs | wasm zero-copy µs | zero-copy / native | wasm set+trackBuffer µs | wasm track(rgba) µs |',
    '|---|---:|---:|---:|---:|---:|---:|',
  ];
  for (const r of rows) {
    const ratio = r.nativeUs ? `${(r.zeroUs / r.nativeUs).toFixed(2)}×` : '–';
    lines.push(`| ${r.size} | ${r.particles} | ${f(r.nativeUs)} | ${f(r.zeroUs)} | ${ratio} | ${f(r.setUs)} | ${f(r.copyUs)} |`);
  }
  return lines.join('\n');
}

if (process.argv[1] && path.resolve(process.argv[1]) === path.resolve(new URL(import.meta.url).pathname)) {
  const rows = await benchWasm({ quick: process.argv.includes('--quick') });
  console.log(table(rows));
}
