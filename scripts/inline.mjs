// The module inliner of the extension's build (scripts/extension.mjs): one
// script from an ES module and the modules it imports, for the places where
// a module cannot be loaded. A content script is a classic script, and the
// page-world function that the service worker injects
// (chrome.scripting.executeScript's `func`) is sent as its source text, so
// it must hold everything it uses; loading a module from the extension
// instead would need it to be web-accessible, and any page could then fetch
// it and tell that the extension is installed.
//
// inline(entry) removes the entry's `import { a, b } from './x.js'` lines
// and puts, at its `// @inline-imports` line, the code of those modules and
// of the modules they import (each once, a module after the modules it
// imports), their `export` keywords removed. The inlined modules share the
// scope of that line, so inline() refuses what it cannot inline faithfully:
//
//   - an import of anything but the extension's own modules (a relative
//     path), a default, namespace, renamed or side-effect-only import, a
//     dynamic import() or import.meta in an inlined module;
//   - an export other than `export function|class|const|let NAME` in an
//     inlined module, or a destructuring declaration at its top level;
//   - an imported name that its module does not export;
//   - an import cycle;
//   - a name declared at the top level of two inlined modules, or declared
//     in the entry and at the top level of an inlined module.
//
// Top-level declarations are read as the repository's formatting writes
// them: one per statement, at the start of a line.

import { readFileSync } from 'node:fs';
import path from 'node:path';
import { UserError } from './util.mjs';

/** The line of the entry where the imported modules' code goes. */
export const MARKER = '// @inline-imports';

const IMPORT = /^import\s*\{([^}]*)\}\s*from\s*(['"])([^'"\n]+)\2[ \t]*;?[ \t]*(?:\n|$)/gm;
const NAME = /^[A-Za-z_$][\w$]*$/;
/** A declaration at the start of a line; `indented`: after any indentation too. */
const declarations = (indented) =>
  new RegExp(`^${indented ? '[ \\t]*' : ''}(export\\s+)?(?:async\\s+)?(?:function\\s*\\*?|class|const|let|var)\\s+([A-Za-z_$][\\w$]*)`, 'gm');

/**
 * The entry module `entry` (a file path) with the modules it imports
 * inlined at its `// @inline-imports` line: {code, files}, `files` the
 * paths of the modules inlined, in the order they were put in. `read(file)`
 * gives a file's source (default: from disk). Throws a UserError naming the
 * file and what cannot be inlined.
 */
export function inline(entry, read = (f) => readFileSync(f, 'utf8')) {
  const dir = path.dirname(entry);
  const name = (f) => path.relative(dir, f).split(path.sep).join('/') || path.basename(f);
  const fail = (msg) => {
    throw new UserError(`cannot inline the modules of ${name(entry)}: ${msg}`);
  };

  /** A module's source with its import lines removed, and what they imported. */
  function parse(file) {
    let source;
    try {
      source = read(file);
    } catch (e) {
      fail(`${name(file)} cannot be read (${e.code ?? e.message})`);
    }
    const imports = [];
    const body = source.replace(IMPORT, (_line, names, _quote, spec) => {
      if (!/^\.\.?\//.test(spec)) fail(`${name(file)} imports '${spec}': only the extension's own modules (a relative path) can be inlined`);
      const list = names.split(',').map((n) => n.trim()).filter(Boolean);
      for (const n of list) if (!NAME.test(n)) fail(`${name(file)} imports { ${n} } from '${spec}': a renamed import cannot be inlined`);
      imports.push({ file: path.resolve(path.dirname(file), spec), names: list, spec });
      return '';
    });
    const left = body.match(/^import\b.*$/m);
    if (left) fail(`${name(file)}: "${left[0]}": only \`import { a, b } from './module.js'\` can be inlined`);
    return { body, imports };
  }

  /** What an inlined module declares at its top level ({name: exported?}) and its body without `export`. */
  function strip(file, body) {
    if (/\bimport\s*\(|\bimport\.meta\b/.test(body)) fail(`${name(file)} uses import() or import.meta, which cannot be inlined`);
    const destructuring = body.match(/^(?:export\s+)?(?:const|let|var)\s*[{[].*$/m);
    if (destructuring) fail(`${name(file)}: "${destructuring[0]}": a destructuring declaration at the top level cannot be checked for name collisions`);
    const declared = new Map();
    for (const [, exported, n] of body.matchAll(declarations(false))) declared.set(n, Boolean(exported));
    const code = body.replace(/^export\s+(?=(?:async\s+)?(?:function|class|const|let)\b)/gm, '');
    const left = code.match(/^export\b.*$/m);
    if (left) fail(`${name(file)}: "${left[0]}": only \`export function|class|const|let NAME\` can be inlined`);
    return { code, declared };
  }

  const modules = new Map(); // file → {code, declared}, in the order they go in
  const visiting = [];
  function visit(file) {
    if (modules.has(file)) return modules.get(file);
    if (visiting.includes(file)) fail(`an import cycle: ${[...visiting.slice(visiting.indexOf(file)), file].map(name).join(' → ')}`);
    visiting.push(file);
    const { body, imports } = parse(file);
    resolve(file, imports);
    visiting.pop();
    const m = strip(file, body);
    modules.set(file, m);
    return m;
  }
  function resolve(from, imports) {
    for (const { file, names, spec } of imports) {
      const m = visit(file);
      for (const n of names) if (!m.declared.get(n)) fail(`${name(from)} imports { ${n} } from '${spec}', which does not export it`);
    }
  }

  visiting.push(entry);
  const { body, imports } = parse(entry);
  resolve(entry, imports);
  if (modules.size === 0) return { code: body, files: [] };

  const owner = new Map();
  for (const [file, { declared }] of modules) {
    for (const n of declared.keys()) {
      if (owner.has(n)) fail(`${n} is declared at the top level of both ${name(owner.get(n))} and ${name(file)} (the inlined modules share one scope): rename one`);
      owner.set(n, file);
    }
  }
  for (const [, , n] of body.matchAll(declarations(true))) {
    if (owner.has(n)) fail(`${n} is declared in ${name(entry)} and at the top level of ${name(owner.get(n))}, which is inlined into it: rename one`);
  }
  const at = body.match(new RegExp(`^[ \\t]*${MARKER}\\b.*(?:\\n|$)`, 'm'));
  if (!at) fail(`it imports modules but has no "${MARKER}" line where they go`);
  const inlined = [...modules].map(([file, m]) => `// ---- ${name(file)}, inlined by scripts/inline.mjs ----\n${m.code.replace(/\n*$/, '\n')}// ---- end of ${name(file)} ----\n`);
  // Not re-indented: a template literal's lines would change.
  return { code: body.slice(0, at.index) + inlined.join('') + body.slice(at.index + at[0].length), files: [...modules.keys()] };
}
