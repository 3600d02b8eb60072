// Two builds of the wasm package, timed against each other in one Node process (alternating calls, so that the
// machine's load falls on both alike): UR5, Panda arm and G1 generate + exportModel('c'), the PUMA 560's reduce.
//
//   node scripts/bench_wasm_ab.mjs A B [PAIRS]
//
// A and B: a package directory (pkg/, or wasm-bindgen's --target web output) holding symdyn.js, and the module
// symdyn_bg.wasm in it; DIR:FILE takes another .wasm file of that directory. After three warm-up rounds of both
// (a fresh instance's first calls run in V8's baseline tier), PAIRS pairs (default 15), the order alternating;
// prints the medians and the median of the pairs' ratios B/A.
import { readFileSync } from 'node:fs';
import path from 'node:path';

const root = path.resolve(new URL('..', import.meta.url).pathname);
const [argA, argB, pairsArg] = process.argv.slice(2);
if (!argA || !argB) {
  console.error('usage: node scripts/bench_wasm_ab.mjs A B [PAIRS]');
  process.exit(2);
}
const PAIRS = Number(pairsArg ?? 15);

async function load(arg, tag) {
  const [dir, file = 'symdyn_bg.wasm'] = arg.split(':');
  const abs = path.resolve(dir);
  const m = await import(`${new URL(`file://${abs}/symdyn.js`)}?${tag}`);
  m.initSync({ module: readFileSync(path.join(abs, file)) });
  return m;
}
const builds = { A: await load(argA, 'A'), B: await load(argB, 'B') };

const text = (p) => readFileSync(path.join(root, p), 'utf8');
const ur5 = text('tests/data/reference/urdf/ur5.urdf');
const panda = text('tests/data/reference/urdf/panda_arm.urdf');
const g1 = text('tests/data/reference/urdf/g1.urdf');
const puma = text('robots/puma560.urdf');
const generateC = (urdf) => (s) => {
  const m = s.generate(urdf);
  s.exportModel(m, 'c');
  m.free();
};
const cases = {
  'UR5 generate + C': generateC(ur5),
  'Panda arm generate + C': generateC(panda),
  'G1 generate + C': generateC(g1),
  'PUMA 560 reduce': (s) => {
    const m = s.generate(puma);
    s.reduce(m).free();
    m.free();
  },
};

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const h = s.length >> 1;
  return s.length % 2 ? s[h] : (s[h - 1] + s[h]) / 2;
};
for (let w = 0; w < 3; w++) for (const f of Object.values(cases)) { f(builds.A); f(builds.B); }
console.log(`${'case'.padEnd(24)} ${'A ms'.padStart(8)} ${'B ms'.padStart(8)}  B/A (median of ${PAIRS} pairs)`);
for (const [name, f] of Object.entries(cases)) {
  const t = { A: [], B: [] };
  for (let i = 0; i < PAIRS; i++) {
    for (const k of i % 2 ? ['B', 'A'] : ['A', 'B']) {
      const t0 = performance.now();
      f(builds[k]);
      t[k].push(performance.now() - t0);
    }
  }
  const ratio = median(t.A.map((a, i) => t.B[i] / a));
  console.log(`${name.padEnd(24)} ${median(t.A).toFixed(1).padStart(8)} ${median(t.B).toFixed(1).padStart(8)}  ${ratio.toFixed(3)}`);
}
console.log(`load average ${readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).join(' ')}`);
