// Installs what building and testing need, and only what is missing:
//   - the wasm32-unknown-unknown Rust target (and rustfmt, clippy),
//   - wasm-bindgen-cli at exactly the version crates/wasm/Cargo.toml pins,
//   - the npm devDependencies (`npm ci`) when node_modules is missing or stale,
//   - with --browser: Chromium and chromedriver from Debian (apt-get) when
//     /usr/bin/chromium is missing.
// Safe to run again and again; when everything is there it takes about a second.
//
//   node scripts/setup.mjs [--browser]

import { createHash } from 'node:crypto';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import {
  ROOT,
  UserError,
  capture,
  elapsed,
  ensureCargoBinOnPath,
  isEntryPoint,
  main,
  run,
  say,
} from './util.mjs';

export const WASM_TARGET = 'wasm32-unknown-unknown';
export const CHROMIUM = process.env.CHROMIUM_PATH || '/usr/bin/chromium';
const NPM_STAMP = path.join(ROOT, 'node_modules', '.finger-mouse-lock.sha256');

/** The binding crate's manifest, which pins wasm-bindgen. */
export const BINDING_MANIFEST = path.join('crates', 'wasm', 'Cargo.toml');

/** The wasm-bindgen version pinned (`=x.y.z`) in the binding's Cargo.toml. */
export function pinnedWasmBindgenVersion() {
  const toml = readFileSync(path.join(ROOT, BINDING_MANIFEST), 'utf8');
  const m = toml.match(/^\s*wasm-bindgen\s*=\s*(?:\{[^}]*version\s*=\s*)?"=([0-9][^"]*)"/m);
  if (!m) {
    throw new UserError(
      `${BINDING_MANIFEST} must pin wasm-bindgen exactly (wasm-bindgen = "=x.y.z"): the CLI has to match it`,
    );
  }
  return m[1];
}

function checkNode() {
  const major = Number(process.versions.node.split('.')[0]);
  if (major < 20) {
    throw new UserError(`Node ${process.versions.node} is too old: finger-mouse needs Node 20 or newer`);
  }
}

async function ensureRust() {
  if (capture('cargo', ['--version']) === null) {
    throw new UserError('cargo was not found: install Rust with rustup (https://rustup.rs), then run this again');
  }
  const hasRustup = capture('rustup', ['--version']) !== null;
  const targets = hasRustup ? capture('rustup', ['target', 'list', '--installed']) : null;
  if (targets === null) {
    // No rustup (e.g. a distribution's Rust): we cannot add targets, only check.
    const sysroot = capture('rustc', ['--print', 'sysroot'])?.trim();
    if (!sysroot || !existsSync(path.join(sysroot, 'lib', 'rustlib', WASM_TARGET))) {
      throw new UserError(`the Rust target ${WASM_TARGET} is missing and rustup is not available to add it`);
    }
  } else if (!targets.split('\n').includes(WASM_TARGET)) {
    say(`adding the Rust target ${WASM_TARGET}`);
    await run('rustup', ['target', 'add', WASM_TARGET]);
  }
  if (hasRustup) {
    const components = capture('rustup', ['component', 'list', '--installed']) ?? '';
    const missing = ['rustfmt', 'clippy'].filter(
      (c) => !components.split('\n').some((line) => line.startsWith(`${c}-`) || line === c),
    );
    if (missing.length) {
      say(`adding the Rust components ${missing.join(', ')}`);
      await run('rustup', ['component', 'add', ...missing]);
    }
  }
}

async function ensureWasmBindgen() {
  const want = pinnedWasmBindgenVersion();
  const version = (tool) => capture(tool, ['--version'])?.trim().split(/\s+/)[1] ?? null;
  const have = version('wasm-bindgen');
  const runner = version('wasm-bindgen-test-runner');
  if (have === want && runner === want) return;
  say(
    have
      ? `wasm-bindgen ${have} found but ${BINDING_MANIFEST} pins ${want}: installing wasm-bindgen-cli ${want}`
      : `installing wasm-bindgen-cli ${want} (takes a few minutes, once)`,
  );
  await run('cargo', ['install', 'wasm-bindgen-cli', '--version', want]);
  ensureCargoBinOnPath();
  if (version('wasm-bindgen') !== want) {
    throw new UserError(
      `installed wasm-bindgen-cli ${want}, but \`wasm-bindgen --version\` on PATH still says ${version('wasm-bindgen')}: ` +
        'another wasm-bindgen comes earlier on PATH',
    );
  }
}

function lockHash() {
  const lock = path.join(ROOT, 'package-lock.json');
  return existsSync(lock) ? createHash('sha256').update(readFileSync(lock)).digest('hex') : null;
}

async function ensureNodeModules() {
  const hash = lockHash();
  const stamp = existsSync(NPM_STAMP) ? readFileSync(NPM_STAMP, 'utf8').trim() : null;
  if (hash && stamp === hash && existsSync(path.join(ROOT, 'node_modules'))) return;
  if (hash) {
    say(existsSync(path.join(ROOT, 'node_modules')) ? 'package-lock.json changed: npm ci' : 'installing npm devDependencies: npm ci');
    await run('npm', ['ci', '--no-audit', '--no-fund']);
  } else {
    say('no package-lock.json: npm install');
    await run('npm', ['install', '--no-audit', '--no-fund']);
  }
  writeFileSync(NPM_STAMP, `${lockHash()}\n`);
}

async function ensureChromium() {
  if (existsSync(CHROMIUM)) return;
  if (process.env.CHROMIUM_PATH) {
    throw new UserError(`CHROMIUM_PATH is set to ${CHROMIUM}, which does not exist`);
  }
  const packages = ['chromium', 'chromium-driver'];
  const isRoot = process.getuid?.() === 0;
  const sudo = !isRoot && capture('sudo', ['-n', 'true']) !== null;
  if ((!isRoot && !sudo) || capture('apt-get', ['--version']) === null) {
    throw new UserError(
      `Chromium is needed for the browser tests and ${CHROMIUM} is missing. ` +
        `Install it (Debian/Ubuntu: sudo apt-get install -y ${packages.join(' ')}), ` +
        'or set CHROMIUM_PATH to a Chromium binary',
    );
  }
  const apt = (args) =>
    sudo
      ? run('sudo', ['-n', 'env', 'DEBIAN_FRONTEND=noninteractive', 'apt-get', ...args])
      : run('apt-get', args, { env: { DEBIAN_FRONTEND: 'noninteractive' } });
  say(`installing ${packages.join(' ')} with apt-get (about a minute, once)`);
  try {
    await apt(['install', '-y', ...packages]);
  } catch {
    say('apt-get install failed; updating the package lists and trying again');
    await apt(['update']);
    await apt(['install', '-y', ...packages]);
  }
  if (!existsSync(CHROMIUM)) throw new UserError(`apt-get installed ${packages.join(' ')} but ${CHROMIUM} is still missing`);
}

/**
 * Makes sure every tool the build (and, with `browser`, the browser tests)
 * needs is installed. Prints each step it takes; silent when nothing is missing.
 */
export async function setup({ browser = false } = {}) {
  const start = performance.now();
  checkNode();
  ensureCargoBinOnPath();
  await ensureRust();
  await ensureWasmBindgen();
  await ensureNodeModules();
  if (browser) await ensureChromium();
  say(`setup: everything needed is installed (${elapsed(start)})`);
}

if (isEntryPoint(import.meta.url)) {
  const args = process.argv.slice(2);
  const unknown = args.filter((a) => a !== '--browser');
  if (unknown.length) {
    console.error(`usage: node scripts/setup.mjs [--browser]   (unknown: ${unknown.join(' ')})`);
    process.exit(2);
  }
  main(() => setup({ browser: args.includes('--browser') }));
}
