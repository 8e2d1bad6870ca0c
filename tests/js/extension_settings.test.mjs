// extension/settings.js: the extension's settings as they are checked
// before they are kept or used (the popup writes them, the service worker
// and the offscreen document read them), in Node.

import assert from 'node:assert/strict';
import { test } from 'node:test';
import { DEFAULT_SETTINGS, checkSettings, pointerOptions, siteOf } from '../../extension/settings.js';

test('siteOf: the origin of a web page, null for anything else', () => {
  assert.equal(siteOf('https://mail.example.org/inbox?x=1#top'), 'https://mail.example.org');
  assert.equal(siteOf('http://127.0.0.1:8080/a'), 'http://127.0.0.1:8080');
  assert.equal(siteOf('https://example.org:443/'), 'https://example.org');
  for (const url of ['chrome://version', 'chrome-extension://abc/popup.html', 'file:///home/a.html', 'about:blank', 'not a url', undefined, null]) assert.equal(siteOf(url), null, String(url));
});

test('checkSettings: the defaults for what is missing or wrong; offSites only origins, once each, sorted', () => {
  assert.deepEqual(checkSettings(), { ...DEFAULT_SETTINGS, offSites: [] });
  assert.deepEqual(checkSettings({ dwell: 'yes', dwellTime: 1e9, mapping: 'sideways', mirror: 0, extra: 1 }), { ...DEFAULT_SETTINGS, dwellTime: 5000, offSites: [] });
  const s = checkSettings({ offSites: ['https://b.example', 'https://a.example', 'https://b.example', 'https://a.example/path', 'file:///x', 'null', 7, null] });
  assert.deepEqual(s.offSites, ['https://a.example', 'https://b.example']);
  assert.deepEqual(checkSettings({ offSites: 'https://a.example' }).offSites, []);
  // The pointer's options do not carry the sites.
  assert.deepEqual(pointerOptions(s), { mapping: 'relative', mirror: true, dwell: { timeMs: 1000, radius: 25, cooldownMs: 500 } });
});
