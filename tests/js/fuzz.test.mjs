// A short run of scripts/fuzz-wasm.mjs (issue 28): seeded random calls
// across every class and method of the wasm API end in a return or a typed
// error, never in a panic, a trap, a poisoned object or an exception through
// wasm; and every method and accessor of every class is called. The long
// run (10 M calls) and its result: docs/development.md.

import assert from 'node:assert/strict';
import { test } from 'node:test';
import { Fuzz, fuzz, report } from '../../scripts/fuzz-wasm.mjs';

test('30,000 random calls across the wasm API: no panic, trap, poisoned object or exception through wasm', async () => {
  const s = await fuzz({ calls: 30_000, seed: 28 });
  const text = report(s, 28);
  assert.equal(s.panics + s.traps + s.poisoned + s.throughWasm + s.harness, 0, text);
  assert.ok(s.calls >= 30_000);
  assert.ok(s.returned > s.calls / 2, `most calls return: ${text}`);
  assert.ok(s.typed.size > 10, `errors of many kinds: ${text}`);
  // Every member of every class, and every constructor, was called.
  const fm = await import('../../js/node.js');
  const scenes = await import('../../js/scenes-node.js');
  const f = new Fuzz(fm, scenes, 1);
  const missing = [];
  for (const [name, cls] of Object.entries(f.classes)) {
    if (!s.called.has(`new ${name}`)) missing.push(`new ${name}`);
    for (const key of f.members(Object.create(cls.prototype)).keys()) {
      if (!s.called.has(`${name}.${key}`)) missing.push(`${name}.${key}`);
    }
  }
  for (const fn of ['names', 'sequence', 'layout', 'wasmMemory']) if (!s.called.has(fn)) missing.push(fn);
  assert.deepEqual(missing, [], 'members never called');
});
