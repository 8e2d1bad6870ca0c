// Pause and resume the extension with the pointer alone (issue 29): a dwell
// on the go toolbar's Pause pauses (the cursor still shows; a dwell on the
// page's button then clicks nothing), a dwell on its Resume (the same
// button, saying Resume) resumes, and a dwell on the page's button clicks
// again. As in extension_go.test.mjs, a first session finds where the
// "hold" clip's tip rests on the page (absolute mapping) and where Pause
// is; the second plays the clip four times over, shifted so that the tip
// rests on Pause, on the page's button, on Pause (Resume), on the button.
// Nothing calls the extension's API to pause or resume.

import assert from 'node:assert/strict';
import { copyFileSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';
import { absoluteMapping, cursorOn, restingAt, sendHtml, shiftClip, shiftOnto, startSession, statusOf, until, untilAttached } from './extension_session.mjs';
import { clip as writeClip } from './helpers.mjs';

const VIEWPORT = { width: 800, height: 600 };

/** The page: where the cursor's moves land (window.__at), and, once known, a 200 × 200 px button centred on `at` counting its clicks (window.__clicks). */
const page = (at) => `<!doctype html><html lang="en"><meta charset="utf-8"><title>pause</title>
<script>
  window.__at = null;
  window.__clicks = 0;
  document.addEventListener('pointermove', (e) => (window.__at = { x: e.clientX, y: e.clientY }), true);
</script>
${at ? `<button id="target" style="position: fixed; left: ${at.x - 100}px; top: ${at.y - 100}px; width: 200px; height: 200px" onclick="window.__clicks++">Target</button>` : ''}
</html>`;

test('a dwell on the go toolbar’s Pause pauses the extension, a dwell on Resume resumes it', { timeout: 180_000 }, async () => {
  let rest;
  let pause;
  const keep = mkdtempSync(path.join(tmpdir(), 'finger-mouse-pause-'));
  const clipFile = path.join(keep, 'hold.y4m');
  const first = await startSession((req, res) => sendHtml(res, page(null)), {
    viewport: VIEWPORT,
    clip: (tmp) => {
      const c = writeClip(tmp, 'hold');
      copyFileSync(c.file, clipFile);
      return c;
    },
  });
  try {
    await absoluteMapping(first.sw);
    const tab = await first.openPage('/');
    await tab.bringToFront();
    await first.sw.evaluate(() => globalThis.fingerMouse.start());
    await untilAttached(first.sw, tab);
    rest = await restingAt(tab);
    pause = (await cursorOn(first.sw, tab)).goButtons.find((b) => b.action === 'pause');
    assert.ok(pause, 'the go toolbar shows Pause');
  } finally {
    await first.close();
  }
  const onPause = shiftOnto(rest, pause, VIEWPORT);

  const second = await startSession((req, res) => sendHtml(res, page(rest)), {
    viewport: VIEWPORT,
    clip: (tmp) => {
      const file = path.join(tmp, 'hold-pause-resume.y4m');
      shiftClip(clipFile, file, [onPause, [0, 0], onPause, [0, 0]]);
      return { file };
    },
  });
  try {
    await absoluteMapping(second.sw);
    const tab = await second.openPage('/');
    await tab.bringToFront();
    await second.sw.evaluate(() => globalThis.fingerMouse.start());
    await untilAttached(second.sw, tab, 1);
    // The dwell on Pause: paused, the cursor still drawn, saying so, and Pause says Resume.
    const paused = await until('a dwell on Pause to pause the pointer', async () => {
      const s = await statusOf(second.sw);
      return s.paused ? { frames: s.frames, clicks: await tab.evaluate(() => window.__clicks) } : null;
    }, 60000);
    const c = await cursorOn(second.sw, tab);
    assert.equal(c.shown, true, 'the cursor still shows');
    assert.equal(c.goButtons.some((b) => b.action === 'pause'), true);
    await until('the cursor to show paused', async () => (await cursorOn(second.sw, tab)).status === 'paused');
    // The tip rests on the page's button for 4 s (a whole clip later), then on Resume.
    const resumed = await until('a dwell on Resume to resume the pointer', async () => {
      const s = await statusOf(second.sw);
      return s.paused ? null : { frames: s.frames, clicks: await tab.evaluate(() => window.__clicks) };
    }, 60000);
    assert.ok(resumed.frames - paused.frames >= 200, `paused for a whole clip, its rest on the button included (${resumed.frames - paused.frames} frames)`);
    assert.equal(resumed.clicks, paused.clicks, 'no click while paused');
    // Running again: the next rest on the button clicks it.
    await until('a dwell on the button to click it', async () => (await tab.evaluate(() => window.__clicks)) > resumed.clicks, 60000);
    assert.equal((await statusOf(second.sw)).paused, false);
  } finally {
    await second.close();
    rmSync(keep, { recursive: true, force: true });
  }
});
