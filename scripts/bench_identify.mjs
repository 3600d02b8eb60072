// The time identify() takes in Node with the WebAssembly package (pkg/), per recording (URDF:CSV): parsing the
// CSV into Float64Array columns, generate with friction and motor inertia, identify; median of N runs.
// Run by scripts/bench_identify.sh.
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const meta = JSON.parse(readFileSync(path.join(ROOT, 'pkg/package.json'), 'utf8'));
const mod = await import(pathToFileURL(path.join(ROOT, 'pkg', meta.exports['.'].node)).href);
const [n = '3', ...specs] = process.argv.slice(2);
const median = (v) => v.sort((a, b) => a - b)[Math.floor(v.length / 2)];
console.log('| recording | samples | parse CSV | generate | identify | total |');
console.log('|---|---|---|---|---|---|');
for (const spec of specs) {
  const [urdfPath, csvPath] = spec.split(':');
  const urdf = readFileSync(urdfPath, 'utf8');
  const text = readFileSync(csvPath, 'utf8');
  const tp = [], tg = [], ti = [];
  let samples = 0;
  for (let k = 0; k < Number(n); k++) {
    const t0 = performance.now();
    const lines = text.trim().split('\n');
    const header = lines[0].split(',');
    const cols = header.map(() => new Float64Array(lines.length - 1));
    for (let r = 1; r < lines.length; r++) {
      const cells = lines[r].split(',');
      for (let c = 0; c < cells.length; c++) cols[c][r - 1] = Number(cells[c]);
    }
    const data = Object.fromEntries(header.map((h, c) => [h, cols[c]]));
    const t1 = performance.now();
    const m = mod.generate(urdf, { friction: ['viscous', 'coulomb', 'offset'], armature: true });
    const t2 = performance.now();
    const r = mod.identify(m, data);
    const t3 = performance.now();
    m.free();
    samples = r.samples;
    tp.push(t1 - t0); tg.push(t2 - t1); ti.push(t3 - t2);
  }
  const [p, g, i] = [median(tp), median(tg), median(ti)];
  console.log(`| ${path.basename(csvPath, '.csv')} | ${samples} | ${p.toFixed(0)} ms | ${g.toFixed(0)} ms | ${i.toFixed(0)} ms | ${(p + g + i).toFixed(0)} ms |`);
}
