// Helpers shared by the browser tests (app.test.mjs, faults.test.mjs): clips
// from the CLI, the console/error check, and matching tips to a clip's truth.

import { execFileSync } from 'node:child_process';
import { readFileSync, statSync } from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { launchChromium, watchPage } from './browser.mjs';

export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');

/**
 * Writes scene `name` at 640×480 into `dir` as a .y4m clip with its truth,
 * through the CLI: a named scene, or with `hand` a two-marker one
 * (`synth --hand`), with `seed` if given. By default each frame's index is
 * stamped into its top-left corner (`finger-mouse synth --stamp`), so that
 * recordFrames() can tell which clip frame every tip came from. Returns the
 * clip's file and its truth file's fields (`truth`, and a hand scene's
 * `thumb`, `pressed`, …).
 */
export function clip(dir, name, { hand = false, seed, stamp = true } = {}) {
  const base = `${name.replace('/', '-')}${seed === undefined ? '' : `-${seed}`}`;
  const out = path.join(dir, `${base}.y4m`);
  const truth = path.join(dir, `${base}.json`);
  const args = ['run', '--release', '--quiet', '--', 'synth', hand ? '--hand' : '--scene', name, '--size', '640x480', '--out', out, '--truth', truth];
  if (stamp) args.push('--stamp');
  if (seed !== undefined) args.push('--seed', String(seed));
  execFileSync('cargo', args, { cwd: ROOT, stdio: ['ignore', 'ignore', 'inherit'] });
  return { file: out, ...JSON.parse(readFileSync(truth, 'utf8')) };
}

/**
 * Writes a clip into `out` of scene 'hold''s look at `camera`'s size whose
 * tip visits `steps`, each `{ at, frames, hold }`: `at` a viewport point
 * of a `viewport`-sized page, taken to camera px as the absolute mapping
 * (unmirrored) takes the frame's (w − 1) px onto the page's (W − 1); the
 * tip goes there in `frames` (the first step is the start: 0), then rests
 * `hold` frames (`finger-mouse synth --path`). `stamp`: each frame's index
 * in its corner. Returns `out`.
 */
export function pathClip(out, steps, { camera, viewport, stamp = false }) {
  const toCamera = ({ x, y }) => [(x * (camera.width - 1)) / (viewport.width - 1), (y * (camera.height - 1)) / (viewport.height - 1)];
  const spec = steps.map(({ at, frames = 0, hold = 0 }) => [...toCamera(at).map((v) => v.toFixed(1)), frames, hold].join(',')).join(';');
  const args = ['run', '--release', '--quiet', '--', 'synth', '--scene', 'hold', '--size', `${camera.width}x${camera.height}`, '--out', out, '--path', spec];
  if (stamp) args.push('--stamp');
  execFileSync('cargo', args, { cwd: ROOT, stdio: ['ignore', 'ignore', 'inherit'] });
  return out;
}

const TYPES = { '.js': 'text/javascript', '.css': 'text/css', '.wasm': 'application/wasm', '.html': 'text/html' };

/**
 * A test page's HTTP server: `resolve(pathname)` gives the file to send,
 * or `{ body, type }`, or null (404); `headers` go with every answer.
 */
export function pageServer(resolve, headers = {}) {
  return http.createServer((req, res) => {
    const url = new URL(req.url, 'http://x').pathname;
    if (url === '/favicon.ico') {
      res.writeHead(204);
      return res.end();
    }
    const got = resolve(url);
    if (got && typeof got === 'object') {
      res.writeHead(200, { 'Content-Type': got.type, ...headers });
      return res.end(got.body);
    }
    if (!got || !statSync(got, { throwIfNoEntry: false })?.isFile()) {
      res.writeHead(404);
      return res.end();
    }
    res.writeHead(200, { 'Content-Type': TYPES[path.extname(got)] ?? 'application/octet-stream', ...headers });
    res.end(readFileSync(got));
  });
}

/** What went wrong in a page watched by watchPage(): uncaught errors, console errors, failed requests. */
export const problems = (log) => [
  ...log.errors.map((e) => `uncaught: ${e}`),
  ...log.console
    .filter((m) => m.type === 'error' || /VideoFrame was garbage collected/.test(m.text))
    .map((m) => `${m.worker ? 'worker ' : ''}console.${m.type}: ${m.text}`),
  ...log.failed.map((f) => `request failed: ${f}`),
];

export const median = (a) => [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)];
export const quantile = (a, q) => [...a].sort((x, y) => x - y)[Math.min(a.length - 1, Math.floor(q * a.length))];

/**
 * An init script: every 'fingermouse:frame' of the page, summarised, in
 * window.__frames. Each record has `stamp`, the index of the clip frame the
 * page's <video> showed when the frame was tracked (read from the blocks
 * `finger-mouse synth --stamp` writes, as crates/scenes/src/frame_stamp.rs
 * lays them out; null for an unstamped source).
 */
export function recordFrames() {
  window.__frames = [];
  window.__clicks = [];
  const BLOCKS = 12;
  let ctx = null;
  // The frame event is dispatched inside the video frame callback, so the
  // <video> still shows the frame that was tracked.
  const stamp = () => {
    // The controller's <video> (on our page, inside <finger-mouse>'s shadow root).
    const v = globalThis.fingerMouse?.video ?? document.querySelector('video');
    if (!v || !v.videoWidth) return null;
    const side = Math.max(2, Math.floor(v.videoWidth / 80));
    const w = side * BLOCKS;
    ctx ??= new OffscreenCanvas(1, 1).getContext('2d', { willReadFrequently: true });
    if (ctx.canvas.width !== w || ctx.canvas.height !== side) [ctx.canvas.width, ctx.canvas.height] = [w, side];
    ctx.drawImage(v, 0, 0, w, side, 0, 0, w, side);
    const d = ctx.getImageData(0, 0, w, side).data;
    const bright = (b) => {
      const i = (Math.floor(side / 2) * w + b * side + Math.floor(side / 2)) * 4;
      return (d[i] + d[i + 1] + d[i + 2]) / 3 > 128;
    };
    if (!bright(0) || bright(1)) return null;
    let n = 0;
    for (let b = 2; b < BLOCKS; b++) if (bright(b)) n |= 1 << (b - 2);
    return n;
  };
  addEventListener('fingermouse:frame', (e) => {
    const d = e.detail;
    window.__frames.push({
      tip: d.tip,
      pointer: { x: d.pointer.x, y: d.pointer.y, status: d.pointer.status },
      state: d.state,
      pf: d.presentedFrames,
      mt: d.mediaTime,
      t: d.time,
      w: d.width,
      h: d.height,
      // window.__stampOff: no stamp read (a test that tells frames apart by
      // their media time, and times the main thread without our reading).
      stamp: window.__stampOff ? null : stamp(),
    });
  });
}

/**
 * The truth of the clip frame a page frame came from (by its stamp):
 * `[x, y]`, null where the clip has no tip, undefined without a stamp.
 */
export function truthOf(f, truth) {
  return f.stamp === null ? undefined : truth[f.stamp % truth.length];
}

/**
 * The error (px) of each tip against the exact truth of the frame it came
 * from, `truth[f.stamp]` of a stamped clip (`scale` maps the tip back to
 * the clip's pixels when the page ran at another resolution). Frames
 * without a tip, or whose truth is out of view, are skipped; `unknown`
 * counts tips whose frame could not be told (no stamp read).
 */
export function errorsByFrame(frames, truth, scale = (p) => p) {
  const errors = [];
  let unknown = 0;
  for (const f of frames) {
    if (!f.tip) continue;
    const t = truthOf(f, truth);
    if (t === undefined) {
      unknown++;
      continue;
    }
    if (t === null) continue;
    const p = scale(f.tip);
    errors.push(Math.hypot(p.x - t[0], p.y - t[1]));
  }
  return { errors, unknown };
}

/** Waits until the page has collected `n` frames with a tip. */
export async function framesWithTip(page, n, timeout = 20000) {
  await page.waitForFunction((k) => window.__frames.filter((f) => f.tip).length >= k, n, { timeout, polling: 100 });
  return page.evaluate(() => window.__frames);
}

/** The page in one file (dist/finger-mouse.html), as `npm run build` writes it. */
export const ONE_FILE = path.join(ROOT, 'dist', 'finger-mouse.html');

/**
 * Opens the one-file page from file:// with `?start&init=auto`, the fake
 * camera playing `clip` (a stamped clip()), waits for `count` frames with a
 * tip, and scores each against its own frame's truth: errorsByFrame()'s
 * `errors` and `unknown`, and the page's watchPage() `log`.
 */
export async function tipsOnOneFile(clip, count) {
  const context = await launchChromium({ fakeVideo: clip.file, viewport: { width: 1280, height: 800 } });
  try {
    const page = await context.newPage();
    const log = watchPage(page);
    await page.addInitScript(recordFrames);
    await page.goto(`${pathToFileURL(ONE_FILE).href}?start&init=auto`, { waitUntil: 'load' });
    const frames = await framesWithTip(page, count);
    return { ...errorsByFrame(frames, clip.truth), log };
  } finally {
    await context.close();
  }
}
