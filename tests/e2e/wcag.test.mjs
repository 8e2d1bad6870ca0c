// The page for the people it is for (issue 13, item 8): single-key
// shortcuts that can be turned off or remapped, with a modifier if wanted
// (WCAG 2.1.4), no reset by a single dwell,
// state announcements that do not chatter, no sideways scrolling at 390 px
// (WCAG 1.4.10), and a first screen in plain words.

import assert from 'node:assert/strict';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { serve } from '../../scripts/serve.mjs';
import { launchChromium, watchPage } from './browser.mjs';
import { ROOT, problems } from './helpers.mjs';

let server;
let context;

before(async () => {
  server = await serve({ port: 0, root: path.join(ROOT, 'dist'), quiet: true });
  context = await launchChromium({ viewport: { width: 390, height: 844 } });
});

after(async () => {
  await context?.close();
  await server?.close();
});

async function open(rel = '') {
  const page = await context.newPage();
  const log = watchPage(page);
  // Every text the live regions say, in order, from the page's first script
  // on: the page's own (#live) and the status of its <finger-mouse>.
  await page.addInitScript(() => {
    window.said = [];
    addEventListener('DOMContentLoaded', () => {
      for (const live of [document.getElementById('live'), document.getElementById('fm').shadowRoot.querySelector('[part=status]')]) {
        new MutationObserver(() => live.textContent && said.push(live.textContent)).observe(live, { childList: true, characterData: true, subtree: true });
      }
    });
  });
  await page.goto(new URL(rel, server.url).href, { waitUntil: 'load' });
  if (!rel.includes('demo')) await page.waitForFunction(() => document.getElementById('st-state').textContent === 'idle');
  const done = async () => {
    assert.deepEqual(problems(log), []);
    await page.close();
  };
  return { page, done };
}

test('390 px wide: no sideways scrolling; the first screen has no tracker jargon before the advanced settings', async () => {
  const { page, done } = await open();
  try {
    const r = await page.evaluate(() => ({
      scroll: document.documentElement.scrollWidth,
      client: document.documentElement.clientWidth,
      // What is shown (innerText skips a closed <details>), up to the practice.
      text: [document.querySelector('header'), document.getElementById('intro'), document.querySelector('.workspace')].map((e) => e.innerText).join('\n'),
      advancedOpen: document.querySelector('details.advanced').open,
    }));
    assert.ok(r.scroll <= r.client, `the page is ${r.scroll} px wide in a ${r.client} px viewport`);
    assert.equal(r.advancedOpen, false);
    for (const jargon of [/N\s*eff/i, /\bAR\b/, /particle/i, /autoregress/i]) assert.doesNotMatch(r.text, jargon);
    await page.locator('details.advanced > summary').click();
    assert.match(await page.locator('.workspace').innerText(), /Adaptive AR particle filter/);
  } finally {
    await done();
  }
});

test('single-key shortcuts can be turned off, and the choice is kept', async () => {
  const { page, done } = await open();
  try {
    await page.locator('#shortcuts').uncheck();
    await page.locator('h1').click();
    await page.keyboard.press('d');
    await page.waitForTimeout(500);
    assert.equal(await page.locator('#st-state').textContent(), 'idle', 'D does nothing with shortcuts off');
    await page.reload();
    await page.waitForFunction(() => document.getElementById('st-state').textContent === 'idle');
    assert.equal(await page.locator('#shortcuts').isChecked(), false, 'kept across a reload');
    await page.locator('#shortcuts').check();
    await page.locator('h1').click();
    await page.keyboard.press('d');
    await page.waitForFunction(() => ['searching', 'tracking'].includes(document.getElementById('st-state').textContent));
  } finally {
    await page.evaluate(() => globalThis.fingerMouse?.stop());
    await done();
  }
});

test('shortcuts can be remapped, a key on two actions is refused with a message, a modifier can be required; all kept', async () => {
  const { page, done } = await open();
  const state = () => page.locator('#st-state').textContent();
  const press = async (key) => {
    await page.locator('h1').click();
    await page.keyboard.press(key);
  };
  try {
    // D → G: D does nothing, G starts the demo.
    await page.locator('#key-demo').fill('g');
    await page.locator('#key-demo').dispatchEvent('change');
    assert.equal(await page.locator('#key-demo').inputValue(), 'G');
    assert.equal(await page.locator('#kbd-demo').textContent(), 'G');
    await press('d');
    await page.waitForTimeout(500);
    assert.equal(await state(), 'idle', 'D is no longer a shortcut');
    // A conflict: G for re-acquire too is refused, with a message, and the field goes back.
    await page.locator('#key-reacquire').fill('G');
    await page.locator('#key-reacquire').dispatchEvent('change');
    assert.match(await page.locator('#key-error').textContent(), /^Not changed: G is already the key for "Start the demo"/);
    assert.equal(await page.locator('#key-error').getAttribute('role'), 'alert');
    assert.equal(await page.locator('#key-reacquire').inputValue(), 'R');
    assert.equal(await page.locator('#btn-reacquire').textContent(), 'Re-acquire (R)');
    // Alt + Shift required: plain G does nothing; Alt+Shift+G starts the demo.
    await page.locator('#key-modifier').selectOption('alt-shift');
    assert.equal(await page.locator('#kbd-demo').textContent(), 'Alt + Shift + G');
    assert.equal(await page.locator('#key-error').textContent(), '');
    await page.reload();
    await page.waitForFunction(() => document.getElementById('st-state').textContent === 'idle');
    assert.deepEqual(
      [await page.locator('#key-demo').inputValue(), await page.locator('#key-modifier').inputValue()],
      ['G', 'alt-shift'],
      'kept across a reload',
    );
    await press('g');
    await page.waitForTimeout(500);
    assert.equal(await state(), 'idle', 'plain G does nothing with the modifier required');
    await press('Alt+Shift+G');
    await page.waitForFunction(() => ['searching', 'tracking'].includes(document.getElementById('st-state').textContent));
    // Back to the defaults with one button.
    await page.locator('#keys-reset').click();
    assert.deepEqual(
      [await page.locator('#key-pause').inputValue(), await page.locator('#key-reacquire').inputValue(), await page.locator('#key-demo').inputValue(), await page.locator('#key-modifier').inputValue()],
      ['Space', 'R', 'D', ''],
    );
  } finally {
    await page.evaluate(() => globalThis.fingerMouse?.stop());
    await done();
  }
});

test('a dwell never resets the settings at once: a second dwell confirms; the mouse resets at once', async () => {
  const { page, done } = await open();
  try {
    await page.locator('#gain').fill('2');
    await page.locator('#gain').dispatchEvent('change');
    // A click as the finger cursor sends it: marked, as isFingerMouseEvent reads.
    const dwell = () => page.evaluate(() => {
      const e = new PointerEvent('click', { bubbles: true, cancelable: true });
      Object.defineProperty(e, 'fingerMouse', { value: true });
      document.getElementById('btn-reset').dispatchEvent(e);
    });
    await dwell();
    assert.equal(await page.locator('#gain').inputValue(), '2', 'one dwell does not reset');
    assert.equal(await page.locator('#btn-reset').textContent(), 'Dwell again to reset all settings');
    await dwell();
    assert.equal(await page.locator('#gain').inputValue(), '1', 'the second dwell resets');
    await page.locator('#gain').fill('3');
    await page.locator('#gain').dispatchEvent('change');
    await page.locator('#btn-reset').click();
    assert.equal(await page.locator('#gain').inputValue(), '1', 'the mouse resets at once');
  } finally {
    await done();
  }
});

test('state announcements settle: a flickering loss is not announced, a state that holds is, once', async () => {
  const { page, done } = await open('?demo');
  try {
    await page.waitForFunction(() => globalThis.fingerMouse?.state === 'tracking');
    await page.waitForFunction(() => said.includes('Tracking the fingertip.'));
    const said = await page.evaluate(async () => {
      const fm = globalThis.fingerMouse;
      said.length = 0;
      const flip = (state, from) => fm.dispatchEvent(new CustomEvent('state', { detail: { state, from } }));
      for (let i = 0; i < 5; i++) {
        flip('lost', 'tracking');
        await new Promise((r) => setTimeout(r, 100));
        flip('tracking', 'lost');
        await new Promise((r) => setTimeout(r, 100));
      }
      flip('lost', 'tracking');
      await new Promise((r) => setTimeout(r, 1500));
      fm.stop();
      return said;
    });
    assert.deepEqual(said.slice(0, 1), ['Lost the marker: bring your finger back into view, or press R to re-acquire.']);
    assert.equal(said.filter((t) => t.startsWith('Tracking')).length, 0, `no chatter: ${said.join(' | ')}`);
  } finally {
    await done();
  }
});
