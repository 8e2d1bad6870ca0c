// `npm run bench`: runs the benchmark suites in turn.
//
//   node scripts/bench.mjs                        every suite
//   node scripts/bench.mjs native                 only the suites named
//   node scripts/bench.mjs native -- --quick      arguments after -- go to each suite
//
// A suite is { name, title, run(args) }; add one to SUITES to add a runner.

import { ROOT, UserError, bold, elapsed, ensureCargoBinOnPath, isEntryPoint, main, run } from './util.mjs';

export const SUITES = [
  {
    name: 'native',
    title: "per-frame cost, native (cargo bench --bench '*': benches/*.rs)",
    run: (args) => run('cargo', ['bench', '--bench', '*', ...(args.length ? ['--', ...args] : [])], { cwd: ROOT }),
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
