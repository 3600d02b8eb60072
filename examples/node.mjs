// Generate, reduce and export the PUMA 560 from Node with the symdyn npm package.
//
//   scripts/build-wasm.sh          (builds pkg/)
//   node examples/node.mjs [lines] (prints statistics and the first lines of the C code; default 40)
//
// In your own project (symdyn is not on the npm registry yet: `npm pack pkg/` in this repository, then
// `npm install /path/to/symdyn-0.1.0.tgz`, or `npm install /path/to/symdyn/pkg`), no init call is needed in Node:
//   import { generate, reduce, exportModel, bundledRobots } from 'symdyn';
// (here the package is imported by path: pkg/symdyn.node.js is what `'symdyn'` resolves to in Node.)
const { generate, reduce, exportModel, bundledRobots, version } = await import(new URL('../pkg/symdyn.node.js', import.meta.url));

const lines = Number(process.argv[2] ?? 40);
const puma = bundledRobots().find((r) => r.id === 'puma560');
if (!puma) throw new Error('the bundled robots do not include puma560');

let lastPhase = '';
const progress = (stage) => (p) => {
  if (p.phase !== lastPhase) {
    lastPhase = p.phase;
    process.stderr.write(`  ${stage}: ${p.phase}\n`);
  }
};

console.log(`symdyn ${version()}: ${puma.name}`);
let t = performance.now();
const developed = generate(puma.urdf, {}, progress('generate'));
const tGen = performance.now() - t;
t = performance.now();
const model = reduce(developed, {}, progress('reduce'));
const tRed = performance.now() - t;
developed.free();

console.log(`robot ${model.robotName}, ${model.dofNames.length} DOF: ${model.dofNames.join(', ')}`);
console.log(`generate ${tGen.toFixed(0)} ms, reduce ${tRed.toFixed(0)} ms\n`);

const st = model.stats();
const row = (label, c) =>
  `${label.padEnd(34)} ${String(c.addends ?? '').padStart(8)} ${String(c.mul).padStart(8)} ${String(c.add).padStart(8)} ${String(c.trig).padStart(6)}`;
console.log(row('phase', { addends: 'addends', mul: 'mul', add: 'add', trig: 'trig' }));
for (const p of st.phases) console.log(row(p.label || p.phase, p.counts));
console.log(row(`Newton-Euler graph (${st.newtonEuler.nodes} nodes)`, { ...st.newtonEuler, addends: '' }));
if (st.droppedAddends) console.log(`(${st.droppedAddends} addends dropped as cancelled)`);
console.log('\nform chosen by export:');
for (const c of st.chosen) {
  const ops = (k) => (k ? `${k.mul} mul ${k.add} add` : 'n/a');
  console.log(`  ${c.output.padEnd(3)} ${c.form.padEnd(9)} closed ${ops(c.closed)}, recursive ${ops(c.recursive)}`);
}

const h11 = model.expressions().find((e) => e.name === 'H11');
if (h11) console.log(`\nH11: ${h11.developed.addends} addends developed -> ${h11.reduced.addends} reduced`);

const c = exportModel(model, 'c');
const h = exportModel(model, 'c-header');
const proto = h.match(/void\s+\w*inverse_dynamics\w*\s*\([^)]*\)/);
if (proto) console.log(`C entry point: ${proto[0]};`);
console.log(`\n--- C code (${c.length} chars), first ${lines} lines ---`);
console.log(c.split('\n').slice(0, lines).join('\n'));
model.free();
