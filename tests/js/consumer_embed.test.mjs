// The embedding API as a consumer gets it (issue 13, items 4 and 6): the
// packed package installed into a fresh project, then FingerMouse and
// <finger-mouse> imported by name in Node (start() rejects: it needs a
// browser), type-checked by tsc against the shipped types (with an older
// lib, without esnext.disposable, too), and bundled by Vite with the element
// registered and the wasm shipped.

import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { fileURLToPath } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const project = mkdtempSync(path.join(tmpdir(), 'finger-mouse-embed-'));
const run = (file, args) => execFileSync(file, args, { cwd: project, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
const put = (name, text) => writeFileSync(path.join(project, name), text);

before(() => {
  // Packed without scripts (the build step ran), installed offline: nothing is fetched.
  const [{ filename }] = JSON.parse(execFileSync('npm', ['pack', '--json', '--ignore-scripts', '--pack-destination', project], { cwd: ROOT, encoding: 'utf8' }));
  put('package.json', JSON.stringify({ name: 'embedder', private: true, type: 'module' }));
  run('npm', ['install', '--offline', '--no-audit', '--no-fund', '--ignore-scripts', path.join(project, filename)]);
});

after(() => rmSync(project, { recursive: true, force: true }));

test('Node: FingerMouse and FingerMouseElement import by name; start() and define() say they need a browser', () => {
  put(
    'ssr.mjs',
    `import { FingerMouse, FingerMouseElement, FingerMouseError, DEFAULT_TARGETS } from 'finger-mouse';
const out = { targets: DEFAULT_TARGETS.includes('button') };
try { await FingerMouse.start({ targets: 'button' }); } catch (e) { out.start = [e instanceof FingerMouseError, e.code, e.message]; }
try { FingerMouseElement.define(); } catch (e) { out.define = [e.code, e.message]; }
console.log(JSON.stringify(out));
`,
  );
  const out = JSON.parse(run(process.execPath, ['ssr.mjs']));
  assert.equal(out.targets, true);
  assert.deepEqual(out.start.slice(0, 2), [true, 'unsupported']);
  assert.match(out.start[2], /^FingerMouse needs a browser/);
  assert.deepEqual(out.define, ['unsupported', 'FingerMouseElement needs a browser (customElements).']);
});

test('TypeScript: the embedding options, events, the element and dispose type-check (lib es2022 and esnext)', () => {
  put(
    'embed.ts',
    `import { FingerMouse, FingerMouseElement, ClickWindow, type FingerMouseClick, type ClickGesture } from 'finger-mouse';
export async function embed(): Promise<ClickGesture | null> {
  FingerMouseElement.define();
  const el = document.querySelector('finger-mouse') as FingerMouseElement;
  el.options = { pointer: { dwell: { timeMs: 800 } } };
  const fm = await FingerMouse.start({
    targets: (e: Element) => e.matches('.clickable'),
    click: (d: FingerMouseClick) => console.log(d.target, d.action),
    clickWindow: { sticky: true },
    dwellWhilePaused: '#resume',
    messages: { 'permission-denied': 'Allow the camera.', 'no-camera': (e) => e.message },
    signal: new AbortController().signal,
  });
  let last: ClickGesture | null = null;
  fm.addEventListener('click', (e) => (last = e.detail.action));
  // @ts-expect-error: actions are a closed set
  new ClickWindow().choose('triple');
  // @ts-expect-error: dwell is a pointer option
  void FingerMouse.start({ dwell: false });
  fm[Symbol.dispose]();
  await fm[Symbol.asyncDispose]();
  return last;
}
`,
  );
  for (const lib of [['es2022', 'dom'], ['esnext', 'dom']]) {
    put('tsconfig.json', JSON.stringify({ compilerOptions: { target: 'es2022', module: 'nodenext', moduleResolution: 'nodenext', lib, strict: true, noEmit: true, types: [] }, files: ['embed.ts'] }));
    try {
      run(path.join(ROOT, 'node_modules', '.bin', 'tsc'), ['-p', 'tsconfig.json']);
    } catch (e) {
      assert.fail(`tsc (lib ${lib}) failed:\n${e.stdout}${e.stderr}`);
    }
  }
});

test('Vite: a page that registers <finger-mouse> builds, with the element and the wasm in the bundle', () => {
  put('index.html', '<!doctype html><html><head><meta charset="utf-8"><title>embed</title></head><body><finger-mouse></finger-mouse><script type="module" src="./embed.js"></script></body></html>\n');
  put('embed.js', "import { FingerMouseElement } from 'finger-mouse';\nFingerMouseElement.define();\n");
  try {
    run(process.execPath, [path.join(ROOT, 'node_modules', 'vite', 'bin', 'vite.js'), 'build', '--logLevel', 'warn']);
  } catch (e) {
    assert.fail(`vite build failed:\n${e.stdout}${e.stderr}`);
  }
  const dir = path.join(project, 'dist', 'assets');
  const assets = readdirSync(dir);
  assert.ok(assets.some((f) => f.endsWith('.wasm')), `no .wasm in dist/assets: ${assets}`);
  // FingerMouse's Worker (js/worker.js) is emitted as a chunk of its own.
  assert.ok(assets.some((f) => /^worker-.*\.js$/.test(f)), `no worker-*.js in dist/assets: ${assets}`);
  const js = assets.filter((f) => f.endsWith('.js')).map((f) => readFileSync(path.join(dir, f), 'utf8')).join('\n');
  assert.ok(js.includes('finger-mouse') && js.includes('customElements'), 'the bundle registers the element');
  assert.ok(!js.includes('node:fs'), 'the browser bundle does not import node:fs');
});
