#!/usr/bin/env node
// `npx finger-mouse`: serves the page from the installed package on
// 127.0.0.1 and prints its URL. No Rust, no build: the package ships the
// built wasm module (pkg/), the JavaScript (js/) and the page (www/), and
// this serves them as the one site that `npm run build` puts in dist/.
//
//   npx finger-mouse [--port N] [--open]

import { spawn } from 'node:child_process';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { serveForever } from '../scripts/serve.mjs';
import { UserError, main, say } from '../scripts/util.mjs';

const PACKAGE = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

const USAGE = `usage: finger-mouse [--port N] [--open]

Serves the finger-mouse page on http://127.0.0.1 and prints its URL.
Open it in a browser and point with a fingertip wrapped in red tape; with no
camera it runs its built-in demo.

  --port N   listen on port N (default: $PORT, else 8080; a busy 8080 falls
             back to a free port, a busy port asked for is an error; 0 takes
             any free port)
  --open     open the page in the default browser ($BROWSER if set)
  --help     this text
  --version  the package's version`;

/** The options of the command line; throws UserError on anything unknown. */
function parseArgs(argv) {
  const options = { port: undefined, open: false, help: false, version: false };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    const [flag, inline] = a.startsWith('--') && a.includes('=') ? [a.slice(0, a.indexOf('=')), a.slice(a.indexOf('=') + 1)] : [a, undefined];
    if (flag === '--open') options.open = true;
    else if (flag === '--help' || flag === '-h') options.help = true;
    else if (flag === '--version') options.version = true;
    else if (flag === '--port') {
      const raw = inline ?? argv[++i];
      const n = Number(raw);
      if (raw === undefined || raw === '' || !Number.isInteger(n) || n < 0 || n > 65535) {
        throw new UserError(`--port needs a port number (0–65535), not ${raw === undefined ? 'nothing' : JSON.stringify(raw)}`);
      }
      options.port = n;
    } else throw new UserError(`unknown argument ${JSON.stringify(a)}\n${USAGE}`);
  }
  return options;
}

/** The command that opens `url` in the default browser on this platform. */
function opener(url) {
  if (process.env.BROWSER) return [process.env.BROWSER, [url]];
  if (process.platform === 'darwin') return ['open', [url]];
  if (process.platform === 'win32') return ['cmd', ['/c', 'start', '""', url]];
  return ['xdg-open', [url]];
}

function open(url) {
  const [cmd, args] = opener(url);
  const child = spawn(cmd, args, { stdio: 'ignore', detached: true });
  child.on('error', (e) => say(`could not open a browser (${cmd}: ${e.code ?? e.message}); open ${url} yourself`));
  child.unref();
}

async function run(argv) {
  const options = parseArgs(argv);
  if (options.help) return console.log(USAGE);
  const pkg = JSON.parse(readFileSync(path.join(PACKAGE, 'package.json'), 'utf8'));
  if (options.version) return console.log(pkg.version);
  const mounts = {
    '/': path.join(PACKAGE, 'www'),
    '/pkg/': path.join(PACKAGE, 'pkg'),
    '/js/': path.join(PACKAGE, 'js'),
  };
  const url = await serveForever({
    mounts,
    port: options.port, // undefined: PORT, else 8080 (or a free port)
    describe: (at) => `finger-mouse ${pkg.version}: serving the page at ${at} (Ctrl+C stops it)`,
  });
  if (options.open) open(url);
}

main(() => run(process.argv.slice(2)));
