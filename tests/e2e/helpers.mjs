// Helpers shared by the browser tests (app.test.mjs, faults.test.mjs): clips
// from the CLI, the console/error check, and matching tips to a clip's truth.

import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');

/** Writes scene `name` at 640×480 into `dir` as a .y4m clip with its truth, through the CLI. */
export function clip(dir, name) {
  const out = path.join(dir, `${name}.y4m`);
  const truth = path.join(dir, `${name}.json`);
  execFileSync('cargo', ['run', '--release', '--quiet', '--', 'synth', '--scene', name, '--size', '640x480', '--out', out, '--truth', truth], {
    cwd: ROOT,
    stdio: ['ignore', 'ignore', 'inherit'],
  });
  const t = JSON.parse(readFileSync(truth, 'utf8'));
  return { file: out, truth: t.truth };
}

/** What went wrong in a page watched by watchPage(): uncaught errors, console errors, failed requests. */
export const problems = (log) => [
  ...log.errors.map((e) => `uncaught: ${e}`),
  ...log.console.filter((m) => m.type === 'error').map((m) => `console.error: ${m.text}`),
  ...log.failed.map((f) => `request failed: ${f}`),
];

/**
 * Matches each tip to the truth of a looping clip: the first tip to the
 * nearest truth point anywhere, each next one to the nearest within ±12
 * frames of the previous match + 1 (the fake camera's frame index is not
 * exposed, and frames may be dropped or repeated), anywhere again when that
 * is more than 6 px off (sync lost). Returns the errors, px.
 */
export function matchToTruth(tips, truth) {
  const n = truth.length;
  const dist = (p, i) => {
    const t = truth[((i % n) + n) % n];
    return t ? Math.hypot(p.x - t[0], p.y - t[1]) : Infinity;
  };
  const errors = [];
  let at = -1;
  for (const p of tips) {
    let best = Infinity;
    let bi = at;
    const [lo, hi] = at < 0 ? [0, n - 1] : [at - 11, at + 13];
    for (let i = lo; i <= hi; i++) {
      const d = dist(p, i);
      if (d < best) [best, bi] = [d, i];
    }
    if (best > 6 && at >= 0) {
      // Lost sync (dropped or repeated camera frames, the path crossing
      // itself): match anywhere on the loop again.
      for (let i = 0; i < n; i++) {
        const d = dist(p, i);
        if (d < best) [best, bi] = [d, i];
      }
    }
    at = bi;
    errors.push(best);
  }
  return errors;
}

export const median = (a) => [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)];
export const quantile = (a, q) => [...a].sort((x, y) => x - y)[Math.min(a.length - 1, Math.floor(q * a.length))];

/** An init script: every 'fingermouse:frame' of the page, summarised, in window.__frames. */
export function recordFrames() {
  window.__frames = [];
  window.__clicks = [];
  addEventListener('fingermouse:frame', (e) => {
    const d = e.detail;
    window.__frames.push({ tip: d.tip, pointer: { x: d.pointer.x, y: d.pointer.y, status: d.pointer.status }, state: d.state, pf: d.presentedFrames, t: d.time, w: d.width, h: d.height });
  });
}

/** Waits until the page has collected `n` frames with a tip. */
export async function framesWithTip(page, n, timeout = 20000) {
  await page.waitForFunction((k) => window.__frames.filter((f) => f.tip).length >= k, n, { timeout, polling: 100 });
  return page.evaluate(() => window.__frames);
}
