// The extension's go toolbar (issue 29): a dwell on Back goes back a page.
// The "hold" clip's tip moves, then rests; with the absolute mapping (the
// camera's picture is the page) a first session finds where on the page the
// cursor rests and where the toolbar's Back button is, and the clip is then
// shifted, frame by frame, so that the tip rests over Back. A second session
// plays the shifted clip through the fake camera on page /b, opened from
// /a: the dwell presses Back, and the tab is on /a again. Nothing calls the
// extension's API to press it.

import assert from 'node:assert/strict';
import { copyFileSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';
import { absoluteMapping, cursorOn, restingAt, sendHtml, shiftClip, shiftOnto, startSession, until, untilAttached } from './extension_session.mjs';
import { clip as writeClip } from './helpers.mjs';

const VIEWPORT = { width: 800, height: 600 };
// Each page counts nothing but where the cursor's moves land.
const PAGE = (name) => `<!doctype html><html lang="en"><meta charset="utf-8"><title>${name}</title>
<script>
  window.__at = null;
  document.addEventListener('pointermove', (e) => (window.__at = { x: e.clientX, y: e.clientY }), true);
</script><p>page ${name}</p></html>`;

const handler = (req, res) => sendHtml(res, PAGE(new URL(req.url, 'http://x').pathname.slice(1) || 'a'));

test('a dwell on the go toolbar’s Back goes back a page', async () => {
  // Where the unshifted clip's tip rests on the page, and where Back is.
  let rest;
  let back;
  const keep = mkdtempSync(path.join(tmpdir(), 'finger-mouse-go-'));
  const clipFile = path.join(keep, 'hold.y4m');
  const first = await startSession(handler, {
    viewport: VIEWPORT,
    clip: (tmp) => {
      const c = writeClip(tmp, 'hold');
      copyFileSync(c.file, clipFile);
      return c;
    },
  });
  try {
    await absoluteMapping(first.sw);
    const page = await first.openPage('/a');
    await page.bringToFront();
    await first.sw.evaluate(() => globalThis.fingerMouse.start());
    await untilAttached(first.sw, page);
    rest = await restingAt(page);
    back = (await cursorOn(first.sw, page)).goButtons.find((b) => b.action === 'back');
    assert.ok(back, 'the go toolbar shows Back');
  } finally {
    await first.close();
  }
  const [dx, dy] = shiftOnto(rest, back, VIEWPORT);

  const second = await startSession(handler, {
    viewport: VIEWPORT,
    clip: (tmp) => {
      const file = path.join(tmp, 'hold-on-back.y4m');
      shiftClip(clipFile, file, [[dx, dy]]);
      return { file };
    },
  });
  try {
    await absoluteMapping(second.sw);
    const page = await second.openPage('/a');
    await page.goto(`${second.base}/b`, { waitUntil: 'load' });
    await page.bringToFront();
    await second.sw.evaluate(() => globalThis.fingerMouse.start());
    await until('the dwell on Back to go back to /a', async () => new URL(page.url()).pathname === '/a', 40000);
    assert.equal(await page.title(), 'a');
  } finally {
    await second.close();
    rmSync(keep, { recursive: true, force: true });
  }
});
