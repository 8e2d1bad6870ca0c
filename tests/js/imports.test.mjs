// The source tree's imports (issue 27): every import of js/, www/ and
// extension/ names a file that exists in the source tree (www/ and
// extension/ reach the package as ../js/… and ../pkg/…, which the build
// rewrites for dist/: scripts/layout.mjs), and no module imports itself
// through others: there is no import cycle.

import assert from 'node:assert/strict';
import { existsSync, readFileSync, readdirSync } from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';
import { distImports } from '../../scripts/layout.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const FOLDERS = ['js', 'www', 'extension'];
/** pkg/ is built; its glue is a file of the build, not of the source tree. */
const BUILT = path.join(ROOT, 'pkg');

/** Static imports and re-exports, and dynamic import()s of a literal path (JSDoc's @import is a type, not an import). */
const SPECIFIERS = /^\s*(?:import|export)\s[^'"]*?\bfrom\s*['"]([^'"]+)['"]|^\s*import\s*['"]([^'"]+)['"]|\bimport\(\s*['"]([^'"]+)['"]\s*\)/gm;

/** `code` without its comments (JSDoc's `import('…')` types are no imports). */
const uncommented = (code) => code.replace(/\/\*[\s\S]*?\*\//g, '').replace(/(^|[^:'"])\/\/.*$/gm, '$1');

/** The relative imports of the module at `file`, as files. */
function importsOf(file) {
  const code = uncommented(readFileSync(file, 'utf8'));
  return [...code.matchAll(SPECIFIERS)]
    .map((m) => m[1] ?? m[2] ?? m[3])
    .filter((spec) => spec.startsWith('.'))
    .map((spec) => path.resolve(path.dirname(file), spec));
}

/** Every .js module of the folders, with its imports. */
function graph() {
  const modules = new Map();
  for (const folder of FOLDERS) {
    for (const f of readdirSync(path.join(ROOT, folder))) {
      if (f.endsWith('.js')) modules.set(path.join(ROOT, folder, f), null);
    }
  }
  for (const file of modules.keys()) modules.set(file, importsOf(file));
  return modules;
}

/** The cycles of `modules` (each as the files around it, the first repeated at the end). */
function cycles(modules) {
  const found = [];
  const state = new Map(); // file → 'open' | 'done'
  const stack = [];
  const visit = (file) => {
    if (state.get(file) === 'done' || !modules.has(file)) return;
    if (state.get(file) === 'open') {
      found.push([...stack.slice(stack.indexOf(file)), file]);
      return;
    }
    state.set(file, 'open');
    stack.push(file);
    for (const next of modules.get(file)) visit(next);
    stack.pop();
    state.set(file, 'done');
  };
  for (const file of modules.keys()) visit(file);
  return found;
}

const rel = (f) => path.relative(ROOT, f);

test('every import of js/, www/ and extension/ names a file of the source tree', () => {
  const missing = [];
  for (const [file, imports] of graph()) {
    for (const target of imports) {
      if (!target.startsWith(BUILT + path.sep) && !existsSync(target)) missing.push(`${rel(file)} → ${rel(target)}`);
    }
  }
  assert.deepEqual(missing, []);
});

test('no import cycle in js/, www/ and extension/', () => {
  assert.deepEqual(cycles(graph()).map((c) => c.map(rel).join(' → ')), []);
});

test('the cycle finder finds a cycle, and the imports finder every kind of import', () => {
  const a = path.join(ROOT, 'js', 'a.js');
  const b = path.join(ROOT, 'js', 'b.js');
  const c = path.join(ROOT, 'js', 'c.js');
  assert.deepEqual(cycles(new Map([[a, [b]], [b, [c]], [c, [a]]])).map((x) => x.map(rel)), [['js/a.js', 'js/b.js', 'js/c.js', 'js/a.js']]);
  assert.deepEqual(cycles(new Map([[a, [b]], [b, [c]], [c, []]])), []);
  const code = "import x, { y } from './one.js';\nexport * from '../two.js';\nimport './three.js';\nconst s = await import('./four.js');\n/** @import { T } from './five.js' */\n/** @param {import('./six.js').U} u */\n// import z from './seven.js';\nimport { z } from 'node:fs';\n";
  const specs = [...uncommented(code).matchAll(SPECIFIERS)].map((m) => m[1] ?? m[2] ?? m[3]);
  assert.deepEqual(specs, ['./one.js', '../two.js', './three.js', './four.js', 'node:fs']);
});

test("dist/'s layout: www/ and extension/ import ../js/ and ../pkg/ as ./js/ and ./pkg/ there", () => {
  assert.equal(distImports("import a from '../js/index.js';\nimport b from \"../pkg/finger_mouse.js\";\nconst s = import('../js/scenes.js');\nimport c from './practice.js';\n"), "import a from './js/index.js';\nimport b from \"./pkg/finger_mouse.js\";\nconst s = import('./js/scenes.js');\nimport c from './practice.js';\n");
  for (const [dist, source] of [['dist/app.js', 'www/app.js'], ['dist/extension/offscreen.js', 'extension/offscreen.js'], ['dist/extension/service_worker.js', 'extension/service_worker.js']]) {
    const built = readFileSync(path.join(ROOT, dist), 'utf8');
    assert.equal(built, distImports(readFileSync(path.join(ROOT, source), 'utf8')), dist);
    assert.doesNotMatch(built, /from\s*['"]\.\.\//, dist);
  }
});
