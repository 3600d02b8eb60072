// The largest addend budget the package takes leaves the instance alive: a development that outgrows it is an
// Error, not a trap of the WebAssembly instance (whose memory is 4 GB at most), and later calls still work. The
// robot: a 50-link chain of joints each mimicking the one before by 1.0001, whose compound angles make P grow
// without end. Its own process (node --test runs each file in one), since wasm memory never shrinks.
// Run: scripts/build-wasm.sh && node --test tests/node/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { loadPackage, memoryMiB } from './helpers.mjs';

const { mod: sym, instance } = await loadPackage();
const CAP = 2e6;

function mimicChain(n) {
  const inertial = '<inertial><origin xyz="0.1 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>';
  const links = ['<link name="base"/>', ...Array.from({ length: n }, (_, i) => `<link name="l${i}">${inertial}</link>`)];
  const joints = Array.from({ length: n }, (_, i) => {
    const parent = i === 0 ? 'base' : `l${i - 1}`;
    const mimic = i === 0 ? '' : `<mimic joint="j${i - 1}" multiplier="1.0001"/>`;
    return `<joint name="j${i}" type="revolute"><parent link="${parent}"/><child link="l${i}"/><origin xyz="0.3 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="10" velocity="2"/>${mimic}</joint>`;
  });
  return `<?xml version="1.0"?>\n<robot name="mimic_chain">\n${links.join('\n')}\n${joints.join('\n')}\n</robot>\n`;
}

test('at the largest budget an endless development is an Error and the instance lives on', { timeout: 5 * 60 * 1000 }, () => {
  assert.throws(() => sym.generate(mimicChain(3), { maxAddends: CAP + 1 }), RangeError);
  const m = sym.generate(mimicChain(50), { maxAddends: CAP });
  assert.deepEqual(m.dofNames, ['j0']);
  assert.throws(() => m.develop('P1'), (e) => e instanceof Error && /size budget exceeded while developing P1/.test(e.message) && /budget 2000000/.test(e.message));
  assert.ok(memoryMiB(instance) < 4096, `wasm memory ${memoryMiB(instance)} MiB`);
  m.free();
  // the instance still answers
  const p = sym.generate(sym.bundledRobots()[0].urdf);
  assert.equal(p.dofNames.length, 6);
  assert.ok(Number.isFinite(p.eval(new Float64Array(6), new Float64Array(6), new Float64Array(6)).tau[1]));
  p.free();
});
