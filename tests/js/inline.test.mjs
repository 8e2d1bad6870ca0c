// scripts/inline.mjs, the module inliner of the extension's build: what it
// makes of a few modules, and what it refuses, each with its message.

import assert from 'node:assert/strict';
import path from 'node:path';
import { test } from 'node:test';
import vm from 'node:vm';
import { MARKER, inline } from '../../scripts/inline.mjs';

const DIR = path.resolve('/virtual/ext');
/** inline() over in-memory files ({'name.js': source}, names relative to DIR); the entry is main.js. */
function run(files) {
  const read = (f) => {
    const key = path.relative(DIR, f).split(path.sep).join('/');
    if (!(key in files)) throw Object.assign(new Error('no such file'), { code: 'ENOENT' });
    return files[key];
  };
  return inline(path.join(DIR, 'main.js'), read);
}

const LIB = {
  'js/a.js': `import { base } from './b.js';\n\nexport const A = base + 1;\nexport function twice(x) {\n  return 2 * x;\n}\nconst hidden = 'not exported';\nexport class Box {\n  #v = hidden;\n  get v() {\n    return this.#v;\n  }\n}\n`,
  'js/b.js': 'export const base = 40;\nexport function template() {\n  return `two\n  lines`;\n}\n',
  'c.js': "import { twice } from './js/a.js';\nimport { base } from './js/b.js';\n\nexport function four() {\n  return twice(base) / 20;\n}\n",
};

test('inline: every module once, after the modules it imports, at the marker, without import or export', () => {
  const entry = `import { A, Box } from './js/a.js';\nimport { four } from './c.js';\nimport { template } from './js/b.js';\n\nexport function main() {\n  'use strict';\n  ${MARKER}\n  return [A, four(), new Box().v, template()];\n}\n`;
  const { code, files } = run({ ...LIB, 'main.js': entry });
  assert.deepEqual(files.map((f) => path.relative(DIR, f)), ['js/b.js', 'js/a.js', 'c.js']);
  assert.doesNotMatch(code, /^\s*import\b/m);
  assert.equal(code.match(/^export\b/gm).length, 1, 'the entry keeps its own export');
  assert.equal(code.match(/export const base/g), null);
  assert.equal(code.match(/const base = 40/g).length, 1, 'b.js once, though two modules import it');
  assert.ok(code.indexOf('const base') < code.indexOf('const A') && code.indexOf('const A') < code.indexOf('function four'));
  // The inlined function is whole: its source alone (as executeScript sends a func) runs.
  const source = code.replace(/^export /m, '');
  const result = vm.runInNewContext(`${source}\nmain();`);
  assert.deepEqual([...result], [41, 4, 'not exported', 'two\n  lines']);
});

test('inline: an entry that imports nothing is returned as it is; one that imports needs the marker', () => {
  assert.deepEqual(run({ 'main.js': 'const x = 1;\n' }), { code: 'const x = 1;\n', files: [] });
  assert.throws(() => run({ ...LIB, 'main.js': "import { base } from './js/b.js';\nbase;\n" }), /main\.js: it imports modules but has no "\/\/ @inline-imports" line/);
});

test('inline refuses what it cannot inline, naming the file and why', () => {
  const entry = (imports, body = '') => ({ 'main.js': `${imports}\n${MARKER}\n${body}` });
  const cases = [
    [entry("import { x } from 'some-package';"), /main\.js imports 'some-package': only the extension's own modules/],
    [entry("import x from './x.js';"), /"import x from '.\/x\.js';": only `import \{ a, b \}/],
    [entry("import * as x from './x.js';"), /"import \* as x from/],
    [entry("import './x.js';"), /"import '.\/x\.js';"/],
    [entry("import { x as y } from './x.js';", 'y;'), /imports \{ x as y \} from '.\/x\.js': a renamed import/],
    [{ ...entry("import { x } from './x.js';"), 'x.js': "export const x = 1;\nconst m = import('./y.js');\n" }, /x\.js uses import\(\) or import\.meta/],
    [{ ...entry("import { x } from './x.js';"), 'x.js': 'export const x = import.meta.url;\n' }, /x\.js uses import\(\) or import\.meta/],
    [{ ...entry("import { x } from './x.js';"), 'x.js': 'export const x = 1;\nexport default x;\n' }, /x\.js: "export default x;": only `export function\|class\|const\|let NAME`/],
    [{ ...entry("import { x } from './x.js';"), 'x.js': 'const x = 1;\nexport { x };\n' }, /x\.js: "export \{ x \};"/],
    [{ ...entry("import { x } from './x.js';"), 'x.js': "export * from './y.js';\nexport const x = 1;\n" }, /x\.js: "export \* from/],
    [{ ...entry("import { x } from './x.js';"), 'x.js': 'export const { x, y } = { x: 1, y: 2 };\n' }, /x\.js: "export const \{ x, y \} = .*": a destructuring declaration/],
    [{ ...entry("import { x } from './x.js';"), 'x.js': 'const x = 1;\n' }, /main\.js imports \{ x \} from '.\/x\.js', which does not export it/],
    [{ ...entry("import { x } from './x.js';"), 'x.js': "import { y } from './y.js';\nexport const x = y;\n", 'y.js': "import { x } from './x.js';\nexport const y = x;\n" }, /an import cycle: x\.js → y\.js → x\.js/],
    [{ ...entry("import { x } from './x.js';\nimport { y } from './y.js';"), 'x.js': 'export const x = 1;\nfunction helper() {}\n', 'y.js': 'export const y = 2;\nfunction helper() {}\n' }, /helper is declared at the top level of both x\.js and y\.js \(the inlined modules share one scope\): rename one/],
    [{ ...entry("import { x } from './x.js';", 'function f() {\n  const helper = 3;\n}\n'), 'x.js': 'export const x = 1;\nfunction helper() {}\n' }, /helper is declared in main\.js and at the top level of x\.js, which is inlined into it: rename one/],
    [entry("import { x } from './missing.js';"), /missing\.js cannot be read \(ENOENT\)/],
  ];
  for (const [files, message] of cases) assert.throws(() => run(files), (e) => e.constructor.name === 'UserError' && /^cannot inline the modules of main\.js: /.test(e.message) && message.test(e.message), String(message));
});
