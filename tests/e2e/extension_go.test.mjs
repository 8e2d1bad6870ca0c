// The extension's go toolbar (issue 29): a dwell on Back goes back a page.
// The "hold" clip's tip moves, then rests; with the absolute mapping (the
// camera's picture is the page) a first session finds where on the page the
// cursor rests and where the toolbar's Back button is, and the clip is then
// shifted, frame by frame, so that the tip rests over Back. A second session
// plays the shifted clip through the fake camera on page /b, opened from
// /a: the dwell presses Back, and the tab is on /a again. Nothing calls the
// extension's API to press it.

import assert from 'node:assert/strict';
import { closeSync, copyFileSync, mkdtempSync, openSync, readFileSync, rmSync, writeSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';
import { cursorOn, sendHtml, sleep, startSession, until, untilAttached } from './extension_session.mjs';
import { clip as writeClip } from './helpers.mjs';

const VIEWPORT = { width: 800, height: 600 };
// Each page counts nothing but where the cursor's moves land.
const PAGE = (name) => `<!doctype html><html lang="en"><meta charset="utf-8"><title>${name}</title>
<script>
  window.__at = null;
  document.addEventListener('pointermove', (e) => (window.__at = { x: e.clientX, y: e.clientY }), true);
</script><p>page ${name}</p></html>`;

const handler = (req, res) => sendHtml(res, PAGE(new URL(req.url, 'http://x').pathname.slice(1) || 'a'));

/** The extension's settings with the absolute mapping (and everything else as by default). */
async function absolute(sw) {
  await sw.evaluate(async () => {
    const { settings = {} } = await chrome.storage.local.get('settings');
    await chrome.storage.local.set({ settings: { ...settings, mapping: 'absolute' } });
  });
}

/**
 * `src` (YUV4MPEG2, C420) with every frame's picture moved by (dx, dy) px
 * (even, so that the chroma planes move by whole samples), the edges
 * repeated, written to `out`.
 */
function shiftClip(src, out, dx, dy) {
  const data = readFileSync(src);
  const headerEnd = data.indexOf(0x0a);
  const header = data.subarray(0, headerEnd).toString();
  const w = Number(/ W(\d+)/.exec(header)[1]);
  const h = Number(/ H(\d+)/.exec(header)[1]);
  const planes = [
    [w, h, dx, dy],
    [w / 2, h / 2, dx / 2, dy / 2],
    [w / 2, h / 2, dx / 2, dy / 2],
  ];
  const frameBytes = w * h * 1.5;
  const fd = openSync(out, 'w');
  writeSync(fd, data.subarray(0, headerEnd + 1));
  let at = headerEnd + 1;
  while (at < data.length) {
    const mark = data.indexOf(0x0a, at);
    writeSync(fd, data.subarray(at, mark + 1));
    at = mark + 1;
    const frame = Buffer.alloc(frameBytes);
    let offset = 0;
    for (const [pw, ph, sx, sy] of planes) {
      for (let y = 0; y < ph; y++) {
        const from = Math.min(ph - 1, Math.max(0, y - sy));
        for (let x = 0; x < pw; x++) {
          const fx = Math.min(pw - 1, Math.max(0, x - sx));
          frame[offset + y * pw + x] = data[at + offset + from * pw + fx];
        }
      }
      offset += pw * ph;
    }
    writeSync(fd, frame);
    at += frameBytes;
  }
  closeSync(fd);
}

/** Where the cursor rests on `page` (its moves the same to a pixel over a second), in the page's CSS px. */
async function restingAt(page) {
  return until(
    'the cursor to rest',
    async () => {
      const a = await page.evaluate(() => window.__at);
      await sleep(1000);
      const b = await page.evaluate(() => window.__at);
      return a && b && Math.hypot(a.x - b.x, a.y - b.y) < 1 ? b : null;
    },
    30000,
  );
}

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
    await absolute(first.sw);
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
  // Mirrored: the page's x runs against the camera's; (W − 1) / (w − 1) camera px a page px.
  const [w, h] = [640, 480];
  const target = { x: back.x + back.width / 2, y: back.y + back.height / 2 };
  const even = (v) => 2 * Math.round(v / 2);
  const dx = even(-(target.x - rest.x) * (w - 1) / (VIEWPORT.width - 1));
  const dy = even((target.y - rest.y) * (h - 1) / (VIEWPORT.height - 1));

  const second = await startSession(handler, {
    viewport: VIEWPORT,
    clip: (tmp) => {
      const file = path.join(tmp, 'hold-on-back.y4m');
      shiftClip(clipFile, file, dx, dy);
      return { file };
    },
  });
  try {
    await absolute(second.sw);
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
