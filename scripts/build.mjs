// Builds the two wasm modules into pkg/ and the static site into dist/.
//
//   1. cargo build -p finger-mouse-wasm -p finger-mouse-scenes-wasm --profile wasm
//      --target wasm32-unknown-unknown (Cargo.toml's [profile.wasm]:
//      release with panic = "abort", the core at opt-level 3 for speed and
//      the rest for size; FINGER_MOUSE_WASM_PROFILE=release builds with the
//      release profile instead, for comparing size and speed)
//   2. wasm-bindgen --target web, for each module: the main one
//      (crates/wasm: tracker, pointer, marker finder, Fitts, reconnect) to
//      pkg/finger_mouse*, the scenes (crates/wasm-scenes, loaded only by the
//      demo and the tests: `finger-mouse/scenes`) to pkg/scenes/finger_mouse_scenes*
//   3. wasm-opt -Oz (binaryen from node_modules) on each *_bg.wasm
//   4. dist/ = www/* + pkg/ + js/ (when present), so the page imports
//      ./pkg/… and ./js/… with relative URLs and works from any static host
//      (www/ imports them as ../js/…, which resolve in the source tree:
//      layout.mjs rewrites them);
//      dist/_headers carries the server's headers for static hosts
//      (headers.mjs)
//   5. dist/finger-mouse.html: the page in one file (single.mjs)
//   6. dist/extension/ and dist/finger-mouse-extension.zip: the browser
//      extension (extension.mjs)
//
// Steps 2–3 are skipped for a module whose compiled wasm, the tool versions
// and the flags are the same as last time (recorded in its .build-stamp.json).
//
//   node scripts/build.mjs          setup (no browser), then build
//   node scripts/build.mjs --pack   the same, then check that every file
//                                   package.json points to exists (prepack)

import { createHash } from 'node:crypto';
import { cpSync, existsSync, mkdirSync, readFileSync, readdirSync, renameSync, rmSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { gzipSync } from 'node:zlib';
import { buildExtension } from './extension.mjs';
import { headersFile } from './headers.mjs';
import { rewriteImports } from './layout.mjs';
import { buildSingleFile } from './single.mjs';
import { setup, WASM_TARGET } from './setup.mjs';
import { ROOT, UserError, capture, elapsed, isEntryPoint, main, run, say } from './util.mjs';

/** The Cargo profile of the wasm build. */
export const WASM_PROFILE = process.env.FINGER_MOUSE_WASM_PROFILE || 'wasm';
export const PKG = path.join(ROOT, 'pkg');
export const DIST = path.join(ROOT, 'dist');
const WWW = path.join(ROOT, 'www');
const JS = path.join(ROOT, 'js');
const STAMP_NAME = '.build-stamp.json';

/**
 * The two modules: Cargo package, library (file) name, and the folder of pkg/
 * their wasm-bindgen output goes to. The main module must stay within
 * MAIN_BUDGET bytes raw (issue 12's goal); the build says how far off it is.
 */
export const MODULES = [
  { pkg: 'finger-mouse-wasm', lib: 'finger_mouse', out: PKG },
  { pkg: 'finger-mouse-scenes-wasm', lib: 'finger_mouse_scenes', out: path.join(PKG, 'scenes') },
];
const MAIN_BUDGET = 100 * 1024;
const WASM_OPT = path.join(ROOT, 'node_modules', 'binaryen', 'bin', 'wasm-opt');

/**
 * The wasm features rustc's wasm32-unknown-unknown target turns on by default
 * (`rustc --print cfg --target wasm32-unknown-unknown`) and wasm-bindgen's
 * output uses: memory.copy/fill, trunc_sat, reference-typed tables,
 * multivalue returns. Passed explicitly so wasm-opt does not depend on the
 * module's target_features section (which it strips from the output).
 */
export const WASM_OPT_FEATURES = [
  '--enable-bulk-memory',
  '--enable-bulk-memory-opt',
  '--enable-nontrapping-float-to-int',
  '--enable-sign-ext',
  '--enable-mutable-globals',
  '--enable-reference-types',
  '--enable-multivalue',
  // .cargo/config.toml turns on simd128 for wasm32.
  '--enable-simd',
];
const WASM_OPT_ARGS = ['-Oz', ...WASM_OPT_FEATURES, '--strip-debug', '--strip-producers', '--strip-target-features'];

const kib = (n) => (n < 10 * 1024 ? `${n} bytes` : `${(n / 1024).toFixed(1)} KiB`);
const sha256 = (buf) => createHash('sha256').update(buf).digest('hex');

/** wasm-bindgen and wasm-opt for one compiled module, unless it is unchanged; returns the optimised bytes. */
async function bindAndOptimise({ lib, out }) {
  const raw = readFileSync(path.join(ROOT, 'target', WASM_TARGET, WASM_PROFILE, `${lib}.wasm`));
  const stampFile = path.join(out, STAMP_NAME);
  const stamp = {
    profile: WASM_PROFILE,
    wasm: sha256(raw),
    wasmBindgen: capture('wasm-bindgen', ['--version'])?.trim(),
    wasmOpt: capture(process.execPath, [WASM_OPT, '--version'])?.trim(),
    wasmOptArgs: WASM_OPT_ARGS,
  };
  const bg = path.join(out, `${lib}_bg.wasm`);
  const outputs = [bg, `${lib}.js`, `${lib}.d.ts`].map((f) => path.resolve(out, f));
  const previous = existsSync(stampFile) ? readFileSync(stampFile, 'utf8') : null;
  const name = path.relative(ROOT, bg);
  if (previous === JSON.stringify(stamp) && outputs.every(existsSync)) {
    say(`${name} is up to date with the compiled module: skipping wasm-bindgen and wasm-opt`);
  } else {
    for (const f of [...outputs, path.join(out, `${lib}_bg.wasm.d.ts`), stampFile]) rmSync(f, { force: true });
    const rawFile = path.relative(ROOT, path.join(ROOT, 'target', WASM_TARGET, WASM_PROFILE, `${lib}.wasm`));
    await run('wasm-bindgen', ['--target', 'web', '--out-dir', path.relative(ROOT, out), rawFile]);
    const tmp = `${bg}.opt`;
    await run(process.execPath, [path.relative(ROOT, WASM_OPT), name, ...WASM_OPT_ARGS, '-o', path.relative(ROOT, tmp)]);
    renameSync(tmp, bg);
    writeFileSync(stampFile, JSON.stringify(stamp));
  }
  const opt = readFileSync(bg);
  if (!WebAssembly.validate(opt)) throw new UserError(`${name} does not validate after wasm-opt`);
  say(
    `${name}: ${kib(opt.length)} = ${opt.length} bytes raw, ` +
      `${gzipSync(opt, { level: 9 }).length} bytes gzip -9 (profile ${WASM_PROFILE}); ` +
      `before wasm-bindgen and wasm-opt: ${kib(raw.length)}`,
  );
  return opt;
}

async function buildPkg() {
  await run('cargo', ['build', ...MODULES.flatMap((m) => ['-p', m.pkg]), '--profile', WASM_PROFILE, '--target', WASM_TARGET]);
  mkdirSync(path.join(PKG, 'scenes'), { recursive: true });
  const main = await bindAndOptimise(MODULES[0]);
  await bindAndOptimise(MODULES[1]);
  if (main.length > MAIN_BUDGET) {
    say(
      `pkg/finger_mouse_bg.wasm is ${main.length - MAIN_BUDGET} bytes over the ${MAIN_BUDGET}-byte goal ` +
        '(issue 12; docs/package.md says where the bytes go)',
    );
  }
}

function buildDist() {
  if (!existsSync(WWW)) throw new UserError('www/ is missing: it holds the web page that dist/ is made from');
  rmSync(DIST, { recursive: true, force: true });
  mkdirSync(DIST, { recursive: true });
  cpSync(WWW, DIST, { recursive: true });
  rewriteImports(DIST);
  const skip = new Set([STAMP_NAME]);
  cpSync(PKG, path.join(DIST, 'pkg'), { recursive: true, filter: (src) => !skip.has(path.basename(src)) });
  if (existsSync(JS)) cpSync(JS, path.join(DIST, 'js'), { recursive: true });
  writeFileSync(path.join(DIST, '_headers'), headersFile());
  const count = readdirSync(DIST, { recursive: true }).length;
  say(`dist/: the static site (${count} files and folders) from www/, pkg/${existsSync(JS) ? ', js/' : ''}`);
}

/** Every file that package.json's exports, types and files name must exist. */
export function checkPackageFiles() {
  const pkg = JSON.parse(readFileSync(path.join(ROOT, 'package.json'), 'utf8'));
  const targets = new Set([pkg.types]);
  const walk = (v) => (typeof v === 'string' ? targets.add(v) : v && Object.values(v).forEach(walk));
  walk(pkg.exports);
  for (const f of pkg.files) if (!f.endsWith('/')) targets.add(f);
  const missing = [...targets].filter((f) => f && !existsSync(path.join(ROOT, f)));
  if (missing.length) {
    throw new UserError(`package.json points to files that do not exist: ${missing.join(', ')}; the package would be broken`);
  }
}

/** Builds pkg/ and dist/. Assumes setup() has run. */
export async function build() {
  const start = performance.now();
  await buildPkg();
  buildDist();
  await buildSingleFile(DIST);
  buildExtension();
  say(`build: done (${elapsed(start)})`);
}

if (isEntryPoint(import.meta.url)) {
  const args = process.argv.slice(2);
  if (args.some((a) => a !== '--pack')) {
    console.error('usage: node scripts/build.mjs [--pack]');
    process.exit(2);
  }
  main(async () => {
    await setup();
    await build();
    if (args.includes('--pack')) checkPackageFiles();
  });
}
