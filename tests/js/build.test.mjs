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
    ['words/en.txt', 'words/README.md'].includes(f) ||
    ['scripts/serve.mjs', 'scripts/headers.mjs', 'scripts/util.mjs'].includes(f) ||
    SHIPPED.includes(f);
  assert.deepEqual(files.filter((f) => !allowed(f)), []);
  for (const f of ['package.json', 'LICENSE-MIT', 'LICENSE-APACHE', 'bin/finger-mouse.mjs', 'www/index.html', 'words/en.txt', ...SHIPPED]) {
    assert.ok(files.includes(f), `${f} is not packed`);
  }
});

// ---- the browser extension (scripts/extension.mjs) ----

const EXT = path.join(ROOT, 'dist', 'extension');
const ZIP = path.join(ROOT, 'dist', 'finger-mouse-extension.zip');
const hasUnzip = (() => {
  try {
    execFileSync('unzip', ['-v'], { stdio: 'ignore' });
    return true;
  } catch {
    return false;
  }
})();

test('dist/finger-mouse-extension.zip holds exactly dist/extension/, byte for byte, and is what writeZip makes of it', async () => {
  const { listFiles, readZip, writeZip } = await import('../../scripts/extension.mjs');
  const names = listFiles(EXT);
  const zip = readFileSync(ZIP);
  const entries = readZip(zip);
  assert.deepEqual(entries.map((e) => e.name), names);
  for (const e of entries) assert.deepEqual(e.data, readFileSync(path.join(EXT, e.name)), e.name);
  // The same files give the same bytes (fixed timestamps, sorted names).
  assert.deepEqual(writeZip(names.map((name) => ({ name, data: readFileSync(path.join(EXT, name)) }))), zip);
});

test('unzip lists the extension zip as readZip does and finds no error in it', { skip: !hasUnzip && 'unzip is not installed' }, async () => {
  const { readZip } = await import('../../scripts/extension.mjs');
  const listed = execFileSync('unzip', ['-Z1', ZIP], { encoding: 'utf8' }).trim().split('\n');
  assert.deepEqual(listed, readZip(readFileSync(ZIP)).map((e) => e.name));
  execFileSync('unzip', ['-tq', ZIP], { stdio: 'ignore' });
});

test('writeZip: stored and deflated entries, an empty file, a UTF-8 name; readZip and unzip read them back', async () => {
  const { readZip, writeZip } = await import('../../scripts/extension.mjs');
  const { randomBytes } = await import('node:crypto');
  const files = [
    { name: 'empty.txt', data: Buffer.alloc(0) },
    { name: 'a/b/repeat.txt', data: Buffer.from('finger '.repeat(1000)) },
    { name: 'noise.bin', data: randomBytes(4096) }, // incompressible: stored
    { name: 'dossier/é—ü.txt', data: Buffer.from('ünïcödé') },
  ];
  const zip = writeZip(files);
  assert.deepEqual(readZip(zip), files);
  // Method field of each local header: deflated where that is smaller (the repeats), else stored.
  const methods = [];
  for (let p = 0; zip.readUInt32LE(p) === 0x04034b50; p += 30 + zip.readUInt16LE(p + 26) + zip.readUInt32LE(p + 18)) methods.push(zip.readUInt16LE(p + 8));
  assert.deepEqual(methods, [0, 8, 0, 0]);
  const bad = Buffer.from(zip);
  bad[30 + 'empty.txt'.length + 30 + 'a/b/repeat.txt'.length + 5] ^= 0xff; // inside the deflated repeats
  assert.throws(() => readZip(bad), /CRC-32|invalid|incorrect/i);
  if (hasUnzip) {
    const { mkdtempSync, rmSync, writeFileSync } = await import('node:fs');
    const { tmpdir } = await import('node:os');
    const dir = mkdtempSync(path.join(tmpdir(), 'finger-mouse-zip-'));
    try {
      writeFileSync(path.join(dir, 't.zip'), zip);
      for (const f of files) assert.deepEqual(execFileSync('unzip', ['-p', path.join(dir, 't.zip'), f.name]), f.data, f.name);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  }
});

test('the extension: Manifest V3, the fewest permissions, nothing web-accessible, nothing remote, every file it names present', () => {
  const m = JSON.parse(readFileSync(path.join(EXT, 'manifest.json'), 'utf8'));
  assert.equal(m.manifest_version, 3);
  assert.equal(m.version, pkgJson.version);
  assert.deepEqual(m.permissions, ['offscreen', 'scripting', 'storage']);
  // executeScript (the page-world script) needs it; the content script's match gives the same install warning.
  assert.deepEqual(m.host_permissions, ['<all_urls>']);
  assert.equal(m.optional_permissions, undefined);
  assert.equal(m.web_accessible_resources, undefined, 'a page could fetch a web-accessible file and tell the extension is installed');
  assert.equal(m.externally_connectable, undefined);
  assert.deepEqual(m.content_scripts.map((c) => [c.js, c.world ?? 'ISOLATED', c.all_frames]), [[['content.js'], 'ISOLATED', false]]);
  assert.equal(m.content_security_policy.extension_pages, "script-src 'self' 'wasm-unsafe-eval'; object-src 'self'");
  const named = [
    m.background.service_worker,
    m.action.default_popup,
    ...m.content_scripts.flatMap((c) => c.js),
    ...Object.values(m.icons),
    ...Object.values(m.action.default_icon),
    'offscreen.html',
    'camera.html',
    'js/index.js',
    'pkg/finger_mouse.js',
    'pkg/finger_mouse_bg.wasm',
  ];
  for (const f of named) assert.ok(existsSync(path.join(EXT, f)), `dist/extension/${f} is missing`);
  // No page or script of the extension loads anything from outside it.
  for (const f of named.filter((n) => /\.(html|js)$/.test(n))) {
    const text = readFileSync(path.join(EXT, f), 'utf8');
    assert.doesNotMatch(text, /<script[^>]+src="(https?:)?\/\/|import\s*\(?\s*['"]https?:|from\s+['"]https?:/, f);
  }
  assert.deepEqual(readFileSync(path.join(EXT, 'pkg/finger_mouse_bg.wasm')), readFileSync(path.join(ROOT, 'pkg/finger_mouse_bg.wasm')));
});

test('the extension: the content script is one classic script and the page-world function holds all it uses (scripts/inline.mjs)', async () => {
  const { INLINED } = await import('../../scripts/extension.mjs');
  const vm = await import('node:vm');
  for (const f of INLINED) assert.doesNotMatch(readFileSync(path.join(EXT, f), 'utf8'), /^\s*import\b|\bimport\s*\(|chrome\.runtime\.getURL/m, f);
  // A classic script: it compiles as one, and says 'use strict' inside its function.
  const content = readFileSync(path.join(EXT, 'content.js'), 'utf8');
  new vm.Script(content, { filename: 'content.js' });
  assert.match(content, /^\(\(\) => \{\n {2}'use strict';\n/m);
  // executeScript sends the function as its source: it compiles alone, with the click model in it.
  const { pageWorld } = await import(pathToFileURL(path.join(EXT, 'page_world.js')).href);
  assert.equal(typeof pageWorld, 'function');
  new vm.Script(`(${pageWorld})`, { filename: 'pageWorld' });
  assert.match(String(pageWorld), /class ClickModel\b/);
  // The extension's own modules that were inlined are not shipped as files.
  assert.equal(existsSync(path.join(EXT, 'page_driver.js')), false);
});

test('the extension icons: valid PNGs of their sizes, the red dot in the middle, the corners transparent', async () => {
  const { ICON_SIZES } = await import('../../scripts/extension.mjs');
  const { crc32, inflateSync } = await import('node:zlib');
  const m = JSON.parse(readFileSync(path.join(EXT, 'manifest.json'), 'utf8'));
  assert.deepEqual(Object.keys(m.icons).map(Number), ICON_SIZES);
  assert.ok(ICON_SIZES.includes(128), 'the store needs a 128 px icon');
  for (const n of ICON_SIZES) {
    const png = readFileSync(path.join(EXT, m.icons[n]));
    assert.deepEqual([...png.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
    const chunks = {};
    for (let p = 8; p < png.length; ) {
      const len = png.readUInt32BE(p);
      const type = png.toString('latin1', p + 4, p + 8);
      assert.equal(crc32(png.subarray(p + 4, p + 8 + len)), png.readUInt32BE(p + 8 + len), `${n}: ${type} CRC`);
      chunks[type] = png.subarray(p + 8, p + 8 + len);
      p += 12 + len;
    }
    assert.deepEqual(Object.keys(chunks), ['IHDR', 'IDAT', 'IEND']);
    assert.deepEqual([chunks.IHDR.readUInt32BE(0), chunks.IHDR.readUInt32BE(4), chunks.IHDR[8], chunks.IHDR[9]], [n, n, 8, 6]);
    const rows = inflateSync(chunks.IDAT);
    assert.equal(rows.length, (n * 4 + 1) * n);
    const px = (x, y) => [...rows.subarray(y * (n * 4 + 1) + 1 + x * 4, y * (n * 4 + 1) + 5 + x * 4)];
    assert.deepEqual(px(n >> 1, n >> 1), [255, 0, 80, 255], `${n}: the middle`);
    assert.equal(px(0, 0)[3], 0, `${n}: a corner`);
  }
});
