// What scripts/build.mjs made (pkg/, dist/) and what `npm pack` would ship.
// Runs after the build step of `npm test`.

import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';
import { fileURLToPath, pathToFileURL } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const pkgJson = JSON.parse(readFileSync(path.join(ROOT, 'package.json'), 'utf8'));

const SHIPPED = [
  'pkg/finger_mouse_bg.wasm',
  'pkg/finger_mouse.js',
  'pkg/finger_mouse.d.ts',
  'pkg/scenes/finger_mouse_scenes_bg.wasm',
  'pkg/scenes/finger_mouse_scenes.js',
  'pkg/scenes/finger_mouse_scenes.d.ts',
];

test('the wasm-opt output of both modules instantiates in Node', async () => {
  for (const base of ['pkg/finger_mouse', 'pkg/scenes/finger_mouse_scenes']) {
    const bytes = readFileSync(path.join(ROOT, `${base}_bg.wasm`));
    const glue = await import(pathToFileURL(path.join(ROOT, `${base}.js`)).href);
    const exports = glue.initSync({ module: bytes });
    assert.ok(exports.memory instanceof WebAssembly.Memory, base);
  }
});

test('the main module does not carry the scene renderer', async () => {
  const exports = WebAssembly.Module.exports(new WebAssembly.Module(readFileSync(path.join(ROOT, 'pkg/finger_mouse_bg.wasm'))));
  assert.ok(exports.some((e) => e.name.startsWith('tracker_')));
  assert.deepEqual(exports.filter((e) => e.name.startsWith('scene_')), []);
});

test('dist/ holds the page and the package files it imports', () => {
  for (const f of ['index.html', '_headers', 'finger-mouse.html', ...SHIPPED]) {
    assert.ok(existsSync(path.join(ROOT, 'dist', f)), `dist/${f} is missing`);
  }
  assert.deepEqual(
    readFileSync(path.join(ROOT, 'dist/pkg/finger_mouse_bg.wasm')),
    readFileSync(path.join(ROOT, 'pkg/finger_mouse_bg.wasm')),
  );
  if (existsSync(path.join(ROOT, 'js'))) assert.ok(existsSync(path.join(ROOT, 'dist/js')));
});

test('the npm package has no runtime dependencies', () => {
  assert.equal(pkgJson.dependencies, undefined);
  assert.equal(pkgJson.peerDependencies, undefined);
  assert.equal(pkgJson.optionalDependencies, undefined);
});

test('npm pack would ship only the consumer package', () => {
  // --ignore-scripts: prepack would run the build again.
  const out = execFileSync('npm', ['pack', '--dry-run', '--json', '--ignore-scripts'], {
    cwd: ROOT,
    encoding: 'utf8',
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  const files = JSON.parse(out)[0].files.map((f) => f.path);
  const allowed = (f) =>
    f === 'package.json' ||
    f === 'README.md' ||
    /^LICEN[CS]E/.test(f) ||
    f.startsWith('js/') ||
    f.startsWith('bin/') ||
    f.startsWith('www/') ||
    ['scripts/serve.mjs', 'scripts/headers.mjs', 'scripts/util.mjs'].includes(f) ||
    SHIPPED.includes(f);
  assert.deepEqual(files.filter((f) => !allowed(f)), []);
  for (const f of ['package.json', 'LICENSE-MIT', 'LICENSE-APACHE', 'bin/finger-mouse.mjs', 'www/index.html', ...SHIPPED]) {
    assert.ok(files.includes(f), `${f} is not packed`);
  }
});
