// Issue 9, item 5: the package loads big robots with default options and the WebAssembly instance's memory
// stays under 512 MiB (Unitree G1, 29 DOF; TIAGo dual, 101 DOF, in the same instance, one after the other);
// an over-budget reduce completes with recorded statuses instead of aborting the process.
// Run: scripts/build-wasm.sh && node --test tests/node/
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { loadPackage, readData, memoryMiB, compareVec, skipUnless } from './helpers.mjs';

const { mod: sym, instance } = await loadPackage();
const LIMIT_MIB = 512;
const ROBOTS = [
  ['g1', 29],
  ['tiago_dual', 101],
];

function checkMemory(what) {
  const mib = memoryMiB(instance);
  assert.ok(mib < LIMIT_MIB, `${what}: wasm memory ${mib.toFixed(0)} MiB >= ${LIMIT_MIB} MiB`);
  return mib;
}

describe('wasm memory with big robots (default options)', () => {
  for (const [id, dof] of ROBOTS) {
    const urdf = readData(`tests/data/reference/urdf/${id}.urdf`);
    const fixture = readData(`tests/data/reference/fixtures/${id}.json`);
    test(`${id} (${dof} DOF): generate, stats, expressions, exportModel c, eval under ${LIMIT_MIB} MiB`, { skip: skipUnless((!urdf && `tests/data/reference/urdf/${id}.urdf missing`) || (!fixture && `tests/data/reference/fixtures/${id}.json missing`)) }, () => {
      const t0 = performance.now();
      const m = sym.generate(urdf);
      const tGen = performance.now() - t0;
      checkMemory(`${id} generate`);
      assert.equal(m.dofNames.length, dof);
      const st = m.stats();
      assert.ok(st.newtonEuler.nodes > 0);
      assert.ok(st.chosen.some((c) => c.output === 'P' && c.form === 'recursive'));
      checkMemory(`${id} stats`);
      const ex = m.expressions();
      assert.equal(ex.filter((e) => e.kind === 'H').length, (dof * (dof + 1)) / 2);
      assert.equal(ex.filter((e) => e.kind === 'hG').length, dof);
      assert.ok(ex.every((e) => e.status === 'pending'), 'nothing developed by generate');
      checkMemory(`${id} expressions`);
      const t1 = performance.now();
      const c = sym.exportModel(m, 'c');
      const tC = performance.now() - t1;
      assert.match(c, new RegExp(`void ${m.fileStem}_inverse_dynamics\\(`));
      assert.match(c, new RegExp(`void ${m.fileStem}_nonlinear_effects\\(`));
      checkMemory(`${id} exportModel c`);
      // Pinocchio orders a link's children by joint name, symdyn by declaration: read the fixture by name
      const fx = JSON.parse(fixture);
      const at = m.dofNames.map((name) => fx.dof_names.indexOf(name));
      assert.ok(at.every((i) => i >= 0), 'the same DOF names');
      const vec = (v) => at.map((i) => v[i]);
      const mat = (rows) => at.flatMap((i) => at.map((j) => rows[i][j]));
      const s = fx.states[0];
      const r = m.eval(vec(s.q), vec(s.dq), vec(s.ddq));
      for (const k of ['tau', 'g', 'n']) assert.equal(compareVec(r[k], vec(s[k]), 1e-9), null, `${id} ${k} against Pinocchio`);
      assert.equal(compareVec(r.M, mat(s.M), 1e-9), null, `${id} M against Pinocchio`);
      const mib = checkMemory(`${id} eval`);
      console.log(`${id}: generate ${tGen.toFixed(0)} ms, exportModel c ${tC.toFixed(0)} ms (${(c.length / 1e6).toFixed(1)} MB of C), wasm memory ${mib.toFixed(0)} MiB`);
      m.free();
    });
  }

  const g1 = readData('tests/data/reference/urdf/g1.urdf');
  test('over-budget reduce of the G1 (maxAddends 1000) completes with recorded statuses, not a crash', { skip: skipUnless(!g1 && 'tests/data/reference/urdf/g1.urdf missing') }, () => {
    const urdf = g1;
    const m = sym.generate(urdf, { maxAddends: 1000 });
    let reports = 0;
    const r = sym.reduce(m, {}, () => {
      reports++;
    });
    assert.ok(reports > 0, 'progress reported');
    assert.equal(r.reduced, true);
    const ex = r.expressions();
    const by = {};
    for (const e of ex) {
      assert.ok(['developed', 'not developed', 'pending'].includes(e.status), e.status);
      if (e.status === 'not developed') {
        assert.ok(['budget', 'work', 'degree', 'bound'].includes(e.reason), `${e.name}: reason ${e.reason}`);
        assert.ok(e.message.length > 0);
        assert.equal(e.developed, undefined);
      } else if (e.status === 'developed') {
        assert.ok(e.developed && e.reduced, `${e.name} has counts`);
      }
      by[`${e.status}${e.reason ? ` (${e.reason})` : ''}`] = (by[`${e.status}${e.reason ? ` (${e.reason})` : ''}`] ?? 0) + 1;
    }
    assert.ok(by.developed > 0, 'some developed');
    assert.ok(Object.keys(by).some((k) => k.startsWith('not developed')), `some over budget: ${JSON.stringify(by)}`);
    // an over-budget expression: develop() throws an Error and the model stays usable
    const over = ex.find((e) => e.status === 'not developed');
    assert.throws(() => r.develop(over.name), (e) => e instanceof Error && !(e instanceof WebAssembly.RuntimeError) && e.message.includes(over.name));
    assert.throws(() => r.latex(over.name, 'reduced'), /is not developed/);
    assert.match(sym.exportModel(r, 'c'), /_inverse_dynamics\(/);
    assert.ok(r.stats().phases.length === 4);
    const mib = checkMemory('G1 reduce');
    console.log(`G1 reduce with maxAddends 1000: ${JSON.stringify(by)}; wasm memory ${mib.toFixed(0)} MiB`);
    r.free();
    m.free();
  });
});
