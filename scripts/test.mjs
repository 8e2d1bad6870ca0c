// `npm test`: installs what is missing (Chromium included), then runs every
// check in order, stopping at the first that fails (exit status 1):
//
//   fmt          cargo fmt --all -- --check
//   clippy       cargo clippy --workspace --all-targets -- -D warnings
//                (the lints themselves are [workspace.lints] in Cargo.toml
//                and clippy.toml)
//   clippy-wasm  cargo clippy -p finger-mouse-wasm --target wasm32-unknown-unknown --all-targets -- -D warnings
//   rust         cargo test --workspace      (native: unit, integration, doc tests)
//   doc          RUSTDOCFLAGS='-D warnings' cargo doc --workspace --no-deps
//   build        scripts/build.mjs           (pkg/ and dist/)
//   wasm         cargo test -p finger-mouse-wasm --target wasm32-unknown-unknown
//                (crates/wasm/src/tests.rs: #[wasm_bindgen_test]s, in Node
//                via wasm-bindgen-test-runner)
//   types        tsc -p tsconfig.json        (js/, www/ and extension/ type-checked
//                against the package's declarations: checkJs, strict)
//   js           node --test tests/js/**/*.test.mjs
//   e2e          node --test tests/e2e/**/*.test.mjs   (headless Chromium)
//
//   npm test                 every step
//   npm test -- wasm e2e     setup, then only the steps named (build is
//                            added when a later step needs it)

import { existsSync, readdirSync } from 'node:fs';
import path from 'node:path';
import { build } from './build.mjs';
import { setup, WASM_TARGET } from './setup.mjs';
import { ROOT, UserError, bold, elapsed, green, isEntryPoint, main, red, run } from './util.mjs';

/**
 * The crates built for wasm32: the two bindings (the main module's,
 * crates/wasm, and the scenes module's, crates/wasm-scenes) and the argument
 * checks they share (crates/wasm-convert). Their #[wasm_bindgen_test]s run in
 * Node through wasm-bindgen-test-runner; the core and the tools are tested
 * natively.
 */
const WASM_CRATE = ['-p', 'finger-mouse-wasm', '-p', 'finger-mouse-scenes-wasm', '-p', 'finger-mouse-wasm-convert'];

/** `*.test.mjs` files under tests/DIR, sorted; empty when there are none. */
export function testFiles(dir) {
  const abs = path.join(ROOT, 'tests', dir);
  if (!existsSync(abs)) return [];
  return readdirSync(abs, { recursive: true })
    .filter((f) => f.endsWith('.test.mjs'))
    .map((f) => path.join('tests', dir, f))
    .sort();
}

function nodeTest(files, extra = []) {
  if (files.length === 0) {
    console.log('(no test files)');
    return Promise.resolve();
  }
  return run(process.execPath, ['--test', '--test-reporter=spec', ...extra, ...files]);
}

const STEPS = [
  { name: 'fmt', title: 'Rust formatting', run: () => run('cargo', ['fmt', '--all', '--', '--check']) },
  { name: 'clippy', title: 'Clippy (native, all targets)', run: () => run('cargo', ['clippy', '--workspace', '--all-targets', '--', '-D', 'warnings']) },
  {
    name: 'clippy-wasm',
    title: 'Clippy (wasm32: the binding and its tests)',
    run: () => run('cargo', ['clippy', ...WASM_CRATE, '--target', WASM_TARGET, '--all-targets', '--', '-D', 'warnings']),
  },
  { name: 'rust', title: 'Rust tests (native: unit, integration, doc)', run: () => run('cargo', ['test', '--workspace']) },
  {
    name: 'doc',
    title: 'Rust docs (warnings are errors)',
    run: () => run('cargo', ['doc', '--workspace', '--no-deps'], { env: { RUSTDOCFLAGS: '-D warnings' } }),
  },
  { name: 'build', title: 'Build pkg/ and dist/', run: () => build() },
  {
    name: 'wasm',
    title: 'Rust tests in wasm32 (Node, wasm-bindgen-test-runner)',
    run: () => run('cargo', ['test', ...WASM_CRATE, '--target', WASM_TARGET]),
  },
  {
    name: 'types',
    title: 'Type check of js/, www/ and extension/ (tsc, checkJs)',
    // pkg/'s glue declarations are the build's.
    needsBuild: true,
    run: () => run(process.execPath, [path.join('node_modules', 'typescript', 'bin', 'tsc'), '-p', 'tsconfig.json']),
  },
  { name: 'js', title: 'JS tests (Node)', needsBuild: true, run: () => nodeTest(testFiles('js')) },
  {
    name: 'e2e',
    title: 'Browser tests (headless Chromium)',
    needsBuild: true,
    browser: true,
    // One Chromium at a time: the machine has two cores.
    run: () => nodeTest(testFiles('e2e'), ['--test-concurrency=1']),
  },
];

export async function test(names = []) {
  const unknown = names.filter((n) => !STEPS.some((s) => s.name === n));
  if (unknown.length) {
    throw new UserError(`unknown step ${unknown.join(', ')}; the steps are: ${STEPS.map((s) => s.name).join(' ')}`);
  }
  let chosen = names.length ? STEPS.filter((s) => names.includes(s.name)) : STEPS;
  if (chosen.some((s) => s.needsBuild) && !chosen.some((s) => s.name === 'build')) {
    chosen = STEPS.filter((s) => s.name === 'build' || chosen.includes(s));
  }
  const total = performance.now();
  console.log(bold('==> setup'));
  await setup({ browser: chosen.some((s) => s.browser) });
  for (const [i, step] of chosen.entries()) {
    console.log(`\n${bold(`==> [${i + 1}/${chosen.length}] ${step.name}: ${step.title}`)}`);
    const start = performance.now();
    try {
      await step.run();
    } catch (e) {
      console.error(red(`\n==> ${step.name} FAILED after ${elapsed(start)}`));
      throw e;
    }
    console.log(green(`==> ${step.name}: ok (${elapsed(start)})`));
  }
  console.log(`\n${bold(`==> all ${chosen.length} steps ok in ${elapsed(total)}`)}`);
}

if (isEntryPoint(import.meta.url)) {
  main(() => test(process.argv.slice(2)));
}
