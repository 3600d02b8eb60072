// symdyn in Node (wasm package, pkg/) against the native CLI, same pipeline:
//   generate + reduce + export C (source and header), as `symdyn export ROBOT --lang c [--symbolic] -o x.c` does.
//
//   node scripts/bench_wasm.mjs [N]        (N timed repetitions each, default 7; scripts/bench_wasm.sh runs it)
//
// native: wall time of N runs of the CLI (process start, file writes included), median; the wall time of
//         `symdyn help` (process start alone) is printed for scale.
// wasm:   in this one Node process: the first (cold) call, one warm-up, then N calls, median. Module compile +
//         instantiation (initSync) is reported apart.
import { readFileSync, mkdtempSync, rmSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { tmpdir } from 'node:os';
import path from 'node:path';

const root = new URL('..', import.meta.url);
const rootPath = path.resolve(new URL('.', root).pathname);
const N = Number(process.argv[2] ?? process.env.BENCH_N ?? 7);
const bin = process.env.SYMDYN_BIN ?? path.join(rootPath, 'target/release/symdyn');

const pkgUrl = new URL('pkg/', root);
const tInit0 = performance.now();
const wasm = await import(new URL('symdyn.js', pkgUrl));
wasm.initSync({ module: readFileSync(new URL('symdyn_bg.wasm', pkgUrl)) });
const tInit = performance.now() - tInit0;

const cases = [
  { robot: 'puma560', mode: 'symbolic', cli: 'puma560', urdf: () => wasm.bundledRobots().find((r) => r.id === 'puma560').urdf },
  { robot: 'ur5', mode: 'numeric', cli: path.join(rootPath, 'tests/data/reference/urdf/ur5.urdf'),
    urdf: () => readFileSync(path.join(rootPath, 'tests/data/reference/urdf/ur5.urdf'), 'utf8') },
];

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
};

function pipelineWasm(urdf, symbolic) {
  const t0 = performance.now();
  const developed = wasm.generate(urdf, { symbolic });
  const reduced = wasm.reduce(developed);
  developed.free();
  const c = wasm.exportModel(reduced, 'c');
  const h = wasm.exportModel(reduced, 'c-header');
  reduced.free();
  const ms = performance.now() - t0;
  return { ms, chars: c.length + h.length, c };
}

const dir = mkdtempSync(path.join(tmpdir(), 'symdyn-bench-wasm-'));
function runNative(args) {
  const t0 = performance.now();
  const r = spawnSync(bin, args, { encoding: 'utf8' });
  const ms = performance.now() - t0;
  if (r.status !== 0) throw new Error(`${bin} ${args.join(' ')}: exit ${r.status}: ${r.stderr}`);
  return ms;
}

const nullProc = [];
for (let i = 0; i < N; i++) nullProc.push(runNative(['help']));

const rows = [];
for (const k of cases) {
  const urdf = k.urdf();
  const symbolic = k.mode === 'symbolic';
  // native
  const out = path.join(dir, `${k.robot}.c`);
  // --develop all: develop and reduce every expression, as wasm's generate + reduce does (the CLI's export
  // alone develops h_G only, so its header would list fewer closed forms)
  const args = ['export', k.cli, '--lang', 'c', '--develop', 'all', ...(symbolic ? ['--symbolic'] : []), '-o', out];
  const nat = [];
  runNative(args); // warm-up (page cache)
  for (let i = 0; i < N; i++) nat.push(runNative(args));
  const nativeC = readFileSync(out, 'utf8');
  // wasm
  const cold = pipelineWasm(urdf, symbolic);
  pipelineWasm(urdf, symbolic); // warm-up
  const warm = [];
  let last;
  for (let i = 0; i < N; i++) {
    last = pipelineWasm(urdf, symbolic);
    warm.push(last.ms);
  }
  // the CLI names the header after -o; compare the code apart from #include lines
  const body = (t) => t.replace(/^#include "[^"\n]*"$/gm, '#include <header>');
  const same = body(last.c) === body(nativeC) ? 'identical' : 'DIFFERENT';
  rows.push({ ...k, native: median(nat), nativeMin: Math.min(...nat), cold: cold.ms, wasm: median(warm), wasmMin: Math.min(...warm), same });
}
rmSync(dir, { recursive: true, force: true });

const f = (x) => x.toFixed(1);
console.log(`symdyn ${wasm.version()}: generate + reduce + export C (+ header); N=${N}, median; Node ${process.version}`);
console.log(`load average: ${readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).join(' ')} (${(await import('node:os')).cpus().length} cores)`);
console.log(`wasm module compile + instantiate (initSync): ${f(tInit)} ms; native process start (symdyn help): ${f(median(nullProc))} ms`);
const head = ['robot', 'mode', 'native ms', 'wasm ms', 'ratio', 'wasm cold ms', 'native min', 'wasm min', 'C code'];
const w = [8, 9, 10, 9, 7, 13, 11, 9, 10];
const line = (cells) => cells.map((c, i) => (i < 2 ? String(c).padEnd(w[i]) : String(c).padStart(w[i]))).join(' ');
console.log(line(head));
for (const r of rows)
  console.log(line([r.robot, r.mode, f(r.native), f(r.wasm), (r.wasm / r.native).toFixed(2) + 'x', f(r.cold), f(r.nativeMin), f(r.wasmMin), r.same]));
console.log('(native: wall time of the whole CLI process from Node spawnSync; ratio = wasm / native; C code: wasm C output vs native x.c apart from the #include line;');
console.log(' DIFFERENT means pkg/ and target/release/symdyn were built from different sources)');
