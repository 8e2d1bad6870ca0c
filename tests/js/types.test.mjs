// The package's declarations where they had drifted from what the code
// does (issue 27), each checked by tsc on a small consumer of js/index.d.ts
// (a `@ts-expect-error` line fails the check when it is no error):
//
//   - FingerMouse.tracker is a Tracker or, with a thumb, a HandTracker, or in
//     a Worker a view of either (it was typed Tracker | TrackerView | null);
//   - the two-marker tracker's view has the thumb's values and the markers'
//     sizes (the Worker sent them, and the view had no getters for them);
//   - the `source` option is typed, and `thumb` takes a tape's 'R,G,B'.
//
// The whole of js/, www/ and extension/ is type-checked against these
// declarations by `npm test`'s types step (tsconfig.json).

import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const TSC = path.join(ROOT, 'node_modules', 'typescript', 'bin', 'tsc');

/** tsc (strict, no emit) on `code` as consumer.ts, importing the package as `PKG`: its errors, '' when none. */
function check(code) {
  const dir = mkdtempSync(path.join(tmpdir(), 'finger-mouse-types-'));
  try {
    writeFileSync(
      path.join(dir, 'tsconfig.json'),
      JSON.stringify({ compilerOptions: { target: 'es2022', module: 'nodenext', moduleResolution: 'nodenext', lib: ['es2022', 'dom'], strict: true, noEmit: true, types: [] }, files: ['consumer.ts'] }),
    );
    writeFileSync(path.join(dir, 'consumer.ts'), code.replaceAll('PKG', JSON.stringify(path.join(ROOT, 'js', 'index.js'))));
    try {
      execFileSync(process.execPath, [TSC, '-p', 'tsconfig.json'], { cwd: dir, encoding: 'utf8', stdio: 'pipe' });
      return '';
    } catch (e) {
      return `${e.stdout}${e.stderr}`;
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

test('FingerMouse.tracker: a Tracker, a HandTracker, or a view of either; each with what it has', () => {
  assert.equal(
    check(`import type { FingerMouse, HandTracker, HandTrackerView, Tracker, TrackerView } from PKG;
declare const fm: FingerMouse;
const t = fm.tracker;
if (t && 'thumbSize' in t) {
  // Two markers (a HandTracker, or its view in a Worker): the thumb and the markers' sizes.
  const v: [number, number, number, number, boolean] = [t.indexSize, t.thumbSize, t.thumbX, t.thumbY, t.thumbLost];
  // @ts-expect-error: a HandTracker has no particles
  t.particles();
  // @ts-expect-error: nor a method
  t.method;
}
if (t && 'particles' in t) {
  // One marker (a Tracker, or its view).
  const v: [Float32Array, string, number, number, number] = [t.particles(), t.method, t.particleCount, t.vx, t.seed];
}
// @ts-expect-error: with a thumb there is no vx
fm.tracker?.vx;
const window = fm.tracker?.window;
// The objects are assignable to their views, which the Worker's are.
const hand: HandTrackerView = null as unknown as HandTracker;
const one: TrackerView = null as unknown as Tracker;
`),
    '',
  );
});

test("the source option is typed, and the thumb takes the tape's R,G,B", () => {
  assert.equal(
    check(`import { FingerMouse, type FingerMouseOptions } from PKG;
const a: FingerMouseOptions = { source: 'demo' };
const b: FingerMouseOptions = { source: 'stream', stream: new MediaStream() };
// @ts-expect-error: not a source
const c: FingerMouseOptions = { source: 'screen' };
const d: FingerMouseOptions = { thumb: '60,120,255', clicks: 'both' };
const s: 'camera' | 'demo' | 'stream' | 'video' = (null as unknown as FingerMouse).source;
`),
    '',
  );
});

test('the dwell options: sound and cursorStyle, and their setters', () => {
  assert.equal(
    check(`import { FingerMouse, type CursorStyle, type FingerMouseOptions } from PKG;
const a: FingerMouseOptions = { sound: true, cursorStyle: { size: 'large', color: '#ffcc00', contrast: 'high' } };
const b: FingerMouseOptions = { sound: { volume: 0.3 }, cursorStyle: { size: 48 } };
// @ts-expect-error: not a contrast
const c: CursorStyle = { contrast: 'max' };
// @ts-expect-error: not a size
const d: CursorStyle = { size: 'huge' };
declare const fm: FingerMouse;
fm.setSound(false);
fm.setCursorStyle(null);
fm.setCursorStyle({ size: 'small' });
`),
    '',
  );
});

test('the check itself: an unused @ts-expect-error and a wrong type are reported', () => {
  assert.match(check("import type { FingerMouse } from PKG;\ndeclare const fm: FingerMouse;\n// @ts-expect-error\nfm.stop();\n"), /TS2578/);
  assert.match(check("import type { FingerMouse } from PKG;\ndeclare const fm: FingerMouse;\nconst n: number = fm.state;\n"), /TS2322/);
});
