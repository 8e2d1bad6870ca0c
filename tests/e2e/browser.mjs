// Launches the machine's headless Chromium (never a downloaded browser) for
// the e2e tests, with a fresh profile that `context.close()` deletes.
//
//   const context = await launchChromium({ fakeVideo: 'tests/fixtures/clip.y4m' });
//   const page = await context.newPage();
//   …
//   await context.close();

import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';

export const CHROMIUM = process.env.CHROMIUM_PATH || '/usr/bin/chromium';

export const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

/** Flags that make getUserMedia return frames of a .y4m file, without a prompt. */
export function fakeVideoArgs(file) {
  return [
    '--use-fake-ui-for-media-stream',
    '--use-fake-device-for-media-stream',
    `--use-file-for-fake-video-capture=${path.resolve(file)}`,
  ];
}

/**
 * A Playwright BrowserContext on headless Chromium with a new temporary
 * user-data-dir. `fakeVideo`: a .y4m file the fake webcam plays.
 * `extraArgs`: more Chromium flags. Other options go to Playwright.
 */
export async function launchChromium({ fakeVideo, extraArgs = [], ...options } = {}) {
  const userDataDir = mkdtempSync(path.join(tmpdir(), 'finger-mouse-chromium-'));
  const args = [...CHROMIUM_ARGS, ...(fakeVideo ? fakeVideoArgs(fakeVideo) : []), ...extraArgs];
  let context;
  try {
    context = await chromium.launchPersistentContext(userDataDir, {
      executablePath: CHROMIUM,
      headless: true,
      args,
      ...options,
    });
  } catch (e) {
    rmSync(userDataDir, { recursive: true, force: true });
    throw e;
  }
  // Delete the profile once Chromium has exited (not on the 'close' event,
  // which comes while Chromium may still be writing to it).
  const close = context.close.bind(context);
  context.close = async (...a) => {
    try {
      await close(...a);
    } finally {
      rmSync(userDataDir, { recursive: true, force: true, maxRetries: 10, retryDelay: 100 });
    }
  };
  return context;
}

/**
 * Records what a page says and asks for: console messages by type, uncaught
 * errors, every request's URL, and failed requests.
 */
export function watchPage(page) {
  const log = { console: [], errors: [], requests: [], failed: [] };
  page.on('console', (m) => log.console.push({ type: m.type(), text: m.text(), location: m.location() }));
  page.on('pageerror', (e) => log.errors.push(String(e)));
  page.on('request', (r) => log.requests.push(r.url()));
  page.on('requestfailed', (r) => log.failed.push(`${r.url()}: ${r.failure()?.errorText}`));
  return log;
}

/**
 * Adds what the page's dedicated Workers say to `log` (from watchPage):
 * the browser's own warnings and errors (the CDP Log domain: "A VideoFrame
 * was garbage collected without being closed", for one), which reach
 * Playwright only through a session on each Worker, as console entries
 * `{type: 'error' | 'warning', text, worker: true}`. Resolves to
 * `{collectGarbage}`, which runs a full GC in the page and every Worker
 * still alive (so that unclosed frames are reported now).
 */
export async function watchWorkers(context, page, log) {
  const cdp = await context.newCDPSession(page);
  const workers = new Map();
  let id = 0;
  cdp.on('Target.attachedToTarget', ({ sessionId, targetInfo }) => {
    if (targetInfo.type !== 'worker') return;
    const send = (method, params = {}) =>
      cdp.send('Target.sendMessageToTarget', { sessionId, message: JSON.stringify({ id: ++id, method, params }) }).catch(() => {});
    workers.set(sessionId, send);
    send('Log.enable');
  });
  cdp.on('Target.detachedFromTarget', ({ sessionId }) => workers.delete(sessionId));
  cdp.on('Target.receivedMessageFromTarget', ({ message }) => {
    const m = JSON.parse(message);
    if (m.method !== 'Log.entryAdded') return;
    const { level, text } = m.params.entry;
    if (level === 'error' || level === 'warning') log.console.push({ type: level, text, worker: true });
  });
  await cdp.send('Target.setAutoAttach', { autoAttach: true, waitForDebuggerOnStart: false, flatten: false });
  return {
    async collectGarbage() {
      await Promise.all([...workers.values()].map((send) => send('HeapProfiler.collectGarbage')));
      await cdp.send('HeapProfiler.collectGarbage');
    },
  };
}
