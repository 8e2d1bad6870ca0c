// The import paths of www/ and extension/ as dist/ lays the files out. In
// the source tree those folders import the package's modules and the wasm
// glue as siblings of theirs (`../js/index.js`, `../pkg/finger_mouse.js`),
// which resolve there, so that the type checker (tsconfig.json) and any
// editor follow them; dist/ and dist/extension/ put js/ and pkg/ inside the
// site (`./js/index.js`), so that it can be served from any folder of a
// host. The build (build.mjs for the page, extension.mjs for the extension)
// rewrites them with distImports() as it copies the files.

import { readFileSync, readdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';

/** An import specifier naming the source tree's js/ or pkg/ from a sibling folder. */
const SIBLING = /(\bfrom\s*|\bimport\s*\(\s*)(['"])\.\.\/(js|pkg)\//g;

/** `code` with its `../js/…` and `../pkg/…` imports made `./js/…` and `./pkg/…`. */
export function distImports(code) {
  return code.replace(SIBLING, (_m, head, quote, folder) => `${head}${quote}./${folder}/`);
}

/** Rewrites (in place) the imports of every .js file directly in `dir` with distImports(). */
export function rewriteImports(dir) {
  for (const f of readdirSync(dir)) {
    if (!f.endsWith('.js')) continue;
    const file = path.join(dir, f);
    const code = readFileSync(file, 'utf8');
    const out = distImports(code);
    if (out !== code) writeFileSync(file, out);
  }
}
