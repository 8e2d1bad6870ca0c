// The package as a consumer gets it: `npm pack` (after the build step), the
// tarball installed offline into a fresh project in a temporary folder, then
//
//   1. a plain Node ESM script imports 'finger-mouse' and 'finger-mouse/scenes'
//      and tracks a synthetic scene within 2 px mean error;
//   2. tsc --noEmit type-checks a consumer .ts file against the shipped types
//      (the repository's typescript, run on the temporary project);
//   3. a Vite production build of a one-file page that imports the package
//      succeeds and ships the .wasm (the repository's vite).

import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { fileURLToPath } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const BIN = path.join(ROOT, 'node_modules', '.bin');
let dir;

const sh = (cmd, args, cwd = dir) =>
  execFileSync(cmd, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'], env: { ...process.env, npm_config_update_notifier: 'false' } });

before(() => {
  dir = mkdtempSync(path.join(tmpdir(), 'finger-mouse-consumer-'));
  // --ignore-scripts: prepack would build again; the build step ran already.
  const packed = JSON.parse(sh('npm', ['pack', '--json', '--ignore-scripts', '--pack-destination', dir], ROOT));
  const tarball = path.join(dir, packed[0].filename);
  writeFileSync(path.join(dir, 'package.json'), JSON.stringify({ name: 'consumer', private: true, type: 'module' }));
  // The tarball has no dependencies: nothing is fetched.
  sh('npm', ['install', '--offline', '--no-audit', '--no-fund', '--ignore-scripts', tarball]);
});

after(() => rmSync(dir, { recursive: true, force: true }));

test('a plain Node ESM script imports the package and tracks a scene within 2 px', () => {
  writeFileSync(
    path.join(dir, 'track.mjs'),
    `import init, { Tracker } from 'finger-mouse';
import initScenes, { Scene } from 'finger-mouse/scenes';
await init();
await initScenes();
const scene = new Scene('circle-fast', 3);
const frame = scene.render(0);
const tracker = new Tracker(frame, scene.width, scene.height, scene.initialBox(), { seed: 1 });
let sum = 0, n = 0;
for (let i = 1; i < scene.len; i++) {
  scene.renderInto(i, frame);
  const e = tracker.track(frame);
  const t = scene.truth(i);
  if (t && !e.lost) { sum += Math.hypot(e.x - t.x, e.y - t.y); n++; }
}
console.log(JSON.stringify({ mean: sum / n, n, frames: scene.len }));
`,
  );
  const out = JSON.parse(sh(process.execPath, ['track.mjs']));
  assert.ok(out.n > out.frames * 0.8, `tracked ${out.n} of ${out.frames} frames`);
  assert.ok(out.mean < 2, `mean error ${out.mean} px`);
});

test('tsc --noEmit type-checks a consumer against the shipped types', () => {
  writeFileSync(
    path.join(dir, 'tsconfig.json'),
    JSON.stringify({
      compilerOptions: {
        target: 'es2022',
        module: 'nodenext',
        moduleResolution: 'nodenext',
        lib: ['es2022', 'dom'],
        strict: true,
        noEmit: true,
        types: [],
      },
      files: ['consumer.ts'],
    }),
  );
  writeFileSync(
    path.join(dir, 'consumer.ts'),
    `import init, { Tracker, Pointer, wasmMemory, type Estimate, type PointerState } from 'finger-mouse';
import initScenes, { Scene, type SceneName } from 'finger-mouse/scenes';

export async function main(image: ImageData): Promise<number> {
  await init();
  const tracker = new Tracker(image.data, image.width, image.height, { x: 1, y: 2, width: 20, height: 20 }, {
    method: 'adaptive',
    particles: 50,
    seed: 1n,
    meanShift: { epsilon: 0.1 },
  });
  const e: Estimate = tracker.track(image.data);
  let view: Uint8Array = tracker.frameBuffer();
  if (view.byteLength === 0 || view.buffer !== wasmMemory().buffer) view = tracker.frameBuffer();
  view.set(image.data);
  tracker.trackBuffer();
  const p = new Pointer({ cameraWidth: image.width, dwell: { timeMs: 800 }, oneEuro: true, validRegion: null });
  const s: PointerState = p.update(tracker.lost ? NaN : tracker.x, tracker.y, performance.now());
  p.setOptions({ mirror: true });
  await initScenes();
  const name: SceneName = '518';
  const scene = new Scene(name, 1);
  scene.renderInto(0, tracker.frameBuffer());
  const triples: Float32Array = tracker.particles();
  // @ts-expect-error: a misspelled option is a type error too
  new Tracker(image.data, 1, 1, { x: 0, y: 0, width: 3, height: 3 }, { partciles: 5 });
  // @ts-expect-error: methods are a closed set
  new Tracker(image.data, 1, 1, { x: 0, y: 0, width: 3, height: 3 }, { method: 'kalman' });
  const status: 'tracking' | 'still' | 'lost' | 'paused' | 'outside-region' = s.status;
  tracker.free();
  return e.x + triples.length + status.length + (s.click ? 1 : 0);
}
`,
  );
  try {
    sh(path.join(BIN, 'tsc'), ['-p', 'tsconfig.json']);
  } catch (e) {
    assert.fail(`tsc failed:\n${e.stdout}${e.stderr}`);
  }
});

test('a Vite production build of a consumer page succeeds and ships the wasm', () => {
  writeFileSync(
    path.join(dir, 'index.html'),
    `<!doctype html><html><head><meta charset="utf-8"><title>consumer</title></head>
<body><canvas id="c"></canvas><script type="module" src="./main.js"></script></body></html>
`,
  );
  writeFileSync(
    path.join(dir, 'main.js'),
    `import init, { Tracker } from 'finger-mouse';
import initScenes, { Scene } from 'finger-mouse/scenes';
await init();
await initScenes();
const scene = new Scene('518', 1);
const t = new Tracker(scene.render(0), scene.width, scene.height, scene.initialBox());
document.title = String(t.track(scene.render(1)).x);
`,
  );
  try {
    sh(process.execPath, [path.join(ROOT, 'node_modules', 'vite', 'bin', 'vite.js'), 'build', '--logLevel', 'warn']);
  } catch (e) {
    assert.fail(`vite build failed:\n${e.stdout}${e.stderr}`);
  }
  const assets = readdirSync(path.join(dir, 'dist', 'assets'));
  const wasm = assets.filter((f) => f.endsWith('.wasm'));
  assert.equal(wasm.length, 2, `the main and the scenes module in dist/assets: ${assets}`);
  const js = assets.filter((f) => f.endsWith('.js')).map((f) => readFileSync(path.join(dir, 'dist', 'assets', f), 'utf8'));
  assert.ok(js.some((s) => s.includes('.wasm')), 'the bundle refers to the wasm asset');
  assert.ok(!js.some((s) => s.includes('node:fs')), 'the browser bundle does not import node:fs');
});
