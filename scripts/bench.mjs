// `npm run bench`: runs the benchmark suites in turn.
//
//   node scripts/bench.mjs                        every suite
//   node scripts/bench.mjs native                 only the suites named
//   node scripts/bench.mjs native -- --quick      arguments after -- go to each suite
//
// A suite is { name, title, run(args) }; add one to SUITES to add a runner.

import { ROOT, UserError, bold, elapsed, ensureCargoBinOnPath, isEntryPoint, main, run } from './util.mjs';
import { benchOpenCv, openCvTable } from './bench-opencv.mjs';
import { benchWasm, nativeNs, table } from './bench-wasm.mjs';
import { build } from './build.mjs';
import { setup } from './setup.mjs';

let nativeRan = false;

export const SUITES = [
  {
    name: 'native',
    title: "per-frame cost, native (cargo bench --bench '*': benches/*.rs)",
    run: async (args) => {
      await run('cargo', ['bench', '--bench', '*', ...(args.length ? ['--', ...args] : [])], { cwd: ROOT });
      nativeRan = args.length === 0;
    },
  },
  {
    name: 'wasm',
    title: 'per-frame cost of the JS API in Node (scripts/bench-wasm.mjs), next to native',
    run: async (args) => {
      await setup();
      await build();
      // The native column: criterion's figures of benches/track.rs, made now
      // unless the native suite just made them.
      if (!nativeRan || nativeNs(50, 352, 240) === null) {
        await run('cargo', ['bench', '--bench', 'track', '--', 'adaptive'], { cwd: ROOT });
      }
      const rows = await benchWasm({ quick: args.includes('--quick') });
      console.log(`\nµs per frame (Node ${process.version}; wasm with simd128, profile wasm):\n`);
      console.log(table(rows));
    },
  },
  {
    name: 'opencv',
    title: 'track(rgba) and the zero-copy path against OpenCV.js meanShift, same frames, same run (scripts/bench-opencv.mjs)',
    run: async (args) => {
      await setup();
      await build();
      const rows = await benchOpenCv({ quick: args.includes('--quick') });
      console.log(`\nµs per frame (Node ${process.version}; 50 particles; @techstark/opencv-js):\n`);
      console.log(openCvTable(rows));
    },
  },
];

export async function bench(names = [], args = []) {
  const unknown = names.filter((n) => !SUITES.some((s) => s.name === n));
  if (unknown.length) {
    throw new UserError(`unknown suite ${unknown.join(', ')}; the suites are: ${SUITES.map((s) => s.name).join(' ')}`);
  }
  ensureCargoBinOnPath();
  for (const suite of names.length ? SUITES.filter((s) => names.includes(s.name)) : SUITES) {
    console.log(bold(`==> bench ${suite.name}: ${suite.title}`));
    const start = performance.now();
    await suite.run(args);
    console.log(bold(`==> bench ${suite.name}: done (${elapsed(start)})`));
  }
}

if (isEntryPoint(import.meta.url)) {
  const argv = process.argv.slice(2);
  const dash = argv.indexOf('--');
  main(() => (dash < 0 ? bench(argv) : bench(argv.slice(0, dash), argv.slice(dash + 1))));
}
