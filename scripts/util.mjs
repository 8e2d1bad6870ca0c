// Helpers shared by the project scripts. Node built-ins only: these run before
// `npm ci` has installed anything.

import { spawn, spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { homedir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

/** The repository root (the folder holding package.json). */
export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

/** True under CI (`CI=true`, as CI sets it): no colour, no prompts. */
export const IS_CI = /^(1|true|yes)$/i.test(process.env.CI ?? '');

const useColour = process.stdout.isTTY && !IS_CI && !process.env.NO_COLOR;
const paint = (code) => (s) => (useColour ? `\x1b[${code}m${s}\x1b[0m` : s);
export const bold = paint('1');
export const dim = paint('2');
export const red = paint('31');
export const green = paint('32');

/** Prints one line, prefixed so it is clear which tool said it. */
export function say(msg) {
  console.log(`finger-mouse: ${msg}`);
}

/** An error whose message is meant for a person, printed without a stack. */
export class UserError extends Error {}

/**
 * Puts cargo's bin folder on PATH for this process and its children, so that
 * a freshly `cargo install`ed wasm-bindgen is found even when the shell that
 * started us does not have ~/.cargo/bin on PATH.
 */
export function ensureCargoBinOnPath() {
  const bin = path.join(process.env.CARGO_HOME || path.join(homedir(), '.cargo'), 'bin');
  const parts = (process.env.PATH ?? '').split(path.delimiter);
  if (existsSync(bin) && !parts.includes(bin)) {
    process.env.PATH = [bin, ...parts].join(path.delimiter);
  }
}

/** Formats a command line for printing. */
export function showCommand(cmd, args, env = {}) {
  const q = (a) => (/^[\w@%+=:,./-]+$/.test(a) ? a : `'${a.replaceAll("'", "'\\''")}'`);
  const envPart = Object.entries(env).map(([k, v]) => `${k}=${q(String(v))} `).join('');
  return envPart + [cmd, ...args].map(q).join(' ');
}

/**
 * Runs a command with inherited stdout/stderr (no stdin), printing it first.
 * Resolves when it exits 0; rejects with a UserError naming it otherwise.
 */
export function run(cmd, args, { cwd = ROOT, env = {}, quiet = false } = {}) {
  if (!quiet) console.log(dim(`$ ${showCommand(cmd, args, env)}`));
  return new Promise((resolve, reject) => {
    const child = spawn(cmd, args, {
      cwd,
      env: { ...process.env, ...env },
      stdio: ['ignore', 'inherit', 'inherit'],
    });
    child.on('error', (e) => {
      reject(
        new UserError(
          e.code === 'ENOENT'
            ? `\`${cmd}\` was not found on PATH (needed for: ${showCommand(cmd, args)})`
            : `could not start \`${cmd}\`: ${e.message}`,
        ),
      );
    });
    child.on('exit', (code, signal) => {
      if (code === 0) resolve();
      else
        reject(
          new UserError(
            `\`${showCommand(cmd, args)}\` ${signal ? `was killed by ${signal}` : `exited with status ${code}`}`,
          ),
        );
    });
  });
}

/** Runs a command and returns its stdout, or null when it cannot run or fails. */
export function capture(cmd, args, { cwd = ROOT } = {}) {
  const r = spawnSync(cmd, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
  if (r.error || r.status !== 0) return null;
  return r.stdout;
}

/** Seconds since `start` (a `performance.now()` value), for printing. */
export function elapsed(start) {
  return `${((performance.now() - start) / 1000).toFixed(1)}s`;
}

/**
 * Runs `main` as a script's entry point: prints a UserError as one line,
 * anything else with its stack, and exits non-zero on failure.
 */
export function main(fn) {
  fn().catch((e) => {
    if (e instanceof UserError) console.error(red(`finger-mouse: error: ${e.message}`));
    else console.error(e);
    process.exit(1);
  });
}

/** True when this module was run directly as `node scripts/NAME.mjs`. */
export function isEntryPoint(metaUrl) {
  return process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(metaUrl);
}
