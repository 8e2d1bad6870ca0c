// dist/finger-mouse.html, the page in one file, opened from a file:// URL
// as a person who saved it would open it: no server. The fake camera plays a
// stamped clip, and each tip is scored against its own frame's truth.

import assert from 'node:assert/strict';
import { createHash } from 'node:crypto';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { ONE_FILE as FILE, clip as writeClip, median, problems, tipsOnOneFile } from './helpers.mjs';

let tmp;
let clip;

before(() => {
  tmp = mkdtempSync(path.join(tmpdir(), 'finger-mouse-single-'));
  clip = writeClip(tmp, '518');
});

after(() => rmSync(tmp, { recursive: true, force: true }));

const sha256 = (text) => `'sha256-${createHash('sha256').update(text, 'utf8').digest('base64')}'`;

test('the one file inlines everything, and its CSP allows exactly its inline blocks by hash', () => {
  const html = readFileSync(FILE, 'utf8');
  const csp = html.match(/<meta http-equiv="Content-Security-Policy" content="([^"]*)">/)[1];
  assert.doesNotMatch(csp, /'unsafe-inline'|'unsafe-eval'|https?:|\*/);
  const scripts = [...html.matchAll(/<script type="module">([\s\S]*?)<\/script>/g)].map((m) => m[1]);
  const styles = [...html.matchAll(/<style>([\s\S]*?)<\/style>/g)].map((m) => m[1]);
  assert.equal(scripts.length, 1);
  assert.equal(styles.length, 1);
  assert.match(csp, new RegExp(`script-src ${sha256(scripts[0]).replace(/[+/=]/g, '\\$&')} 'wasm-unsafe-eval'`));
  assert.match(csp, new RegExp(`style-src ${sha256(styles[0]).replace(/[+/=]/g, '\\$&')}(;|$)`));
  // Nothing left to fetch from beside the file.
  assert.doesNotMatch(html, /<script[^>]* src=|<link[^>]* rel="stylesheet"/);
  // The main module, and the scenes module the demo loads (finger-mouse/scenes).
  assert.equal((html.match(/data:application\/wasm;base64,/g) ?? []).length, 2, 'each wasm module is inlined once');
});

test('opened from file:// with a camera, it tracks the tip, and fetches nothing but data: and blob: URLs', async () => {
  const { errors, unknown, log } = await tipsOnOneFile(clip, 90);
  const med = median(errors);
  console.log(`# one file from file://: ${errors.length} tips, median error ${med.toFixed(2)} px (each against its own frame's truth)`);
  assert.equal(unknown, 0, 'every tracked frame carries its stamp');
  assert.ok(errors.length >= 60, `${errors.length} tips scored`);
  assert.ok(med <= 1, `median error ${med} px > 1 px`);
  const foreign = log.requests.filter((u) => !/^(data|blob|file):/.test(u));
  assert.deepEqual(foreign, []);
  assert.ok(log.requests.some((u) => u.startsWith('file:')));
  assert.deepEqual(problems(log), []);
});
