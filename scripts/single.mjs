// dist/finger-mouse.html: the whole page in one file, to save and open from
// disk (file://) with no server. The page's modules and the wasm module (as
// a data: URL) are bundled by Vite into one inline module script, the
// stylesheet is inlined, and the Content-Security-Policy allows exactly those
// two inline blocks by their SHA-256 hashes: no 'unsafe-inline', nothing
// remote.
//
//   node scripts/single.mjs       (after `npm run build`; the build calls it)

import { createHash } from 'node:crypto';
import { readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { gzipSync } from 'node:zlib';
import { ROOT, UserError, isEntryPoint, main, say } from './util.mjs';

export const SINGLE = path.join(ROOT, 'dist', 'finger-mouse.html');

const sha256 = (text) => `'sha256-${createHash('sha256').update(text, 'utf8').digest('base64')}'`;

/** The one-file page's policy: its two inline blocks by hash, the wasm, data: and media. */
export function singleFileCsp(scriptHash, styleHash) {
  return [
    "default-src 'none'",
    `script-src ${scriptHash} 'wasm-unsafe-eval'`,
    `style-src ${styleHash}`,
    // The wasm module is fetched from its data: URL.
    'connect-src data:',
    'img-src data: blob:',
    'media-src blob: mediastream:',
    "object-src 'none'",
    "base-uri 'none'",
    "form-action 'none'",
  ].join('; ');
}

/**
 * wasm-bindgen's glue falls back to `new URL('…_bg.wasm', import.meta.url)`
 * when init() is given no module; js/index.js (and js/scenes.js, for the
 * demo's scenes module in pkg/scenes/) always gives it one, so the fallback
 * is dropped here instead of being inlined a second time.
 */
function dropGlueFallback() {
  return {
    name: 'finger-mouse-drop-glue-fallback',
    transform(code, id) {
      if (!/[\\/]pkg[\\/](scenes[\\/])?[^\\/]+\.js$/.test(id)) return null;
      const fallback = /module_or_path = new URL\('[\w.]+_bg\.wasm', import\.meta\.url\);/;
      if (!fallback.test(code)) return null;
      return code.replace(fallback, "throw new Error('finger-mouse: init() is given the module');");
    },
  };
}

/**
 * The one-file page runs FingerMouse on the main thread: a Worker from a
 * file:// page is refused, and a second copy of the wasm module inlined for
 * a blob: Worker would double the file. js/worker_loop.js's spawn() returns
 * null here, so the worker option 'auto' tracks on the main thread (and the
 * Worker's module is not bundled at all).
 */
function noWorker() {
  const spawn = "new Worker(new URL('./worker.js', import.meta.url), { type: 'module' })";
  return {
    name: 'finger-mouse-no-worker',
    transform(code, id) {
      if (!/[\\/]js[\\/]worker_loop\.js$/.test(id)) return null;
      if (!code.includes(spawn)) throw new UserError('js/worker_loop.js no longer starts its Worker as single.mjs expects: update noWorker()');
      return code.replace(spawn, 'null');
    },
  };
}

async function bundle(dist) {
  const { build } = await import('vite');
  const result = await build({
    root: dist,
    configFile: false,
    logLevel: 'warn',
    publicDir: false,
    plugins: [dropGlueFallback(), noWorker()],
    build: {
      write: false,
      assetsInlineLimit: () => true,
      modulePreload: false,
      rollupOptions: { input: path.join(dist, 'app.js'), output: { codeSplitting: false, format: 'es' } },
    },
  });
  const outputs = (Array.isArray(result) ? result : [result]).flatMap((o) => o.output);
  const chunks = outputs.filter((o) => o.type === 'chunk');
  const other = outputs.filter((o) => o.type !== 'chunk').map((o) => o.fileName);
  if (chunks.length !== 1 || other.length) {
    throw new UserError(`the one-file page did not bundle into one script (${chunks.length} chunks; assets ${other.join(', ') || 'none'})`);
  }
  return chunks[0].code;
}

/** Writes dist/finger-mouse.html from dist/ (index.html, app.js, style.css, js/, pkg/). */
export async function buildSingleFile(dist = path.join(ROOT, 'dist')) {
  const html = readFileSync(path.join(dist, 'index.html'), 'utf8');
  const css = readFileSync(path.join(dist, 'style.css'), 'utf8');
  const js = await bundle(dist);
  if (/<\/script/i.test(js) || /<\/style/i.test(css)) {
    throw new UserError('the one-file page cannot inline a script or stylesheet that contains </script or </style');
  }
  const style = `\n${css}`;
  const script = `\n${js}`;
  const link = '<link rel="stylesheet" href="style.css">';
  const tag = '<script type="module" src="app.js"></script>';
  const meta = /<meta http-equiv="Content-Security-Policy" content="[^"]*">/;
  for (const [what, found] of [[link, html.includes(link)], [tag, html.includes(tag)], ['the CSP <meta>', meta.test(html)]]) {
    if (!found) throw new UserError(`www/index.html has no ${what}: the one-file page cannot be made from it`);
  }
  const out = html
    .replace(meta, `<meta http-equiv="Content-Security-Policy" content="${singleFileCsp(sha256(script), sha256(style))}">`)
    .replace(link, () => `<style>${style}</style>`)
    .replace(tag, () => `<script type="module">${script}</script>`);
  writeFileSync(SINGLE, out);
  const bytes = Buffer.byteLength(out);
  say(`dist/finger-mouse.html: the page in one file, ${(bytes / 1024).toFixed(1)} KiB = ${bytes} bytes (${gzipSync(out).length} gzip)`);
}

if (isEntryPoint(import.meta.url)) main(() => buildSingleFile());
