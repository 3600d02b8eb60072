// Identification through the npm package: a model generated with `baseParams` has the base parameters
// (ZZ1R ..., g) as its parameters and gives Pinocchio's torques (tests/data/fixtures/regressor, made by
// scripts/make_regressor_fixtures.py) at their URDF values; exportModel's `baseParams` writes the code in them
// and that code, run in Node, computes the same torques.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, mkdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { ROOT, loadPackage, thrown } from './helpers.mjs';

const { mod } = await loadPackage();
const read = (p) => readFileSync(path.join(ROOT, p), 'utf8');

function close(what, got, want) {
  const tol = 1e-9 * Math.max(1, Math.abs(want));
  assert.ok(Math.abs(got - want) <= tol, `${what}: ${got} vs ${want}`);
}

test('generate with baseParams: base parameters as the parameters, Pinocchio torques', () => {
  const fx = JSON.parse(read('tests/data/fixtures/regressor/puma560.json'));
  const urdf = read('robots/puma560.urdf');
  const m = mod.generate(urdf, { symbolic: true, baseParams: true });
  const std = mod.generate(urdf);
  try {
    assert.equal(m.baseParams, true);
    assert.equal(std.baseParams, false);
    const b = std.baseParameters();
    assert.equal(b.rank, fx.base_rank);
    assert.deepEqual(m.parameterNames(), [...b.base.map((p) => p.name), 'g']);
    const values = m.parameterValues();
    b.base.forEach((p, k) => close(`theta_b ${p.name}`, values[k], p.value));
    for (const [k, st] of fx.states.entries()) {
      const r = m.eval(st.q, st.dq, st.ddq);
      st.tau.forEach((t, i) => close(`state ${k} tau[${i}]`, r.tau[i], t));
    }
    assert.match(thrown(() => mod.generate(urdf, { baseParams: 1 })).message, /baseParams must be a boolean/);
  } finally {
    m.free();
    std.free();
  }
});

test('exportModel with baseParams: JS code in base parameters computes the torques', async () => {
  const fx = JSON.parse(read('tests/data/fixtures/regressor/planar2r.json'));
  const m = mod.generate(read('robots/planar2r.urdf'), { symbolic: true });
  try {
    const code = mod.exportModel(m, 'js', { outputs: ['P'], baseParams: true });
    assert.match(code, /symbolic base parameters/);
    assert.match(code, /ZZ1R = ZZ1 \+ 0\.25 M2/);
    const dir = path.join(ROOT, 'target/node-tests/base-params');
    mkdirSync(dir, { recursive: true });
    const file = path.join(dir, 'planar2r.mjs');
    writeFileSync(file, code);
    const d = await import(pathToFileURL(file).href);
    const base = m.baseParameters();
    const params = [...base.base.map((p) => p.value), 9.81];
    for (const [k, st] of fx.states.entries()) {
      const tau = d.inverse_dynamics(st.q, st.dq, st.ddq, params);
      st.tau.forEach((t, i) => close(`state ${k} tau[${i}]`, tau[i], t));
    }
  } finally {
    m.free();
  }
});

test('grouping: the closed-form rules by default, the rank alone on request, the same count', () => {
  const fx = JSON.parse(read('tests/data/fixtures/regressor/puma560.json'));
  const urdf = read('robots/puma560.urdf');
  const rules = mod.generate(urdf);
  const rank = mod.generate(urdf, { grouping: 'rank' });
  try {
    const a = rules.baseParameters();
    const b = rank.baseParameters();
    assert.equal(a.grouping, 'rules');
    assert.equal(b.grouping, 'rank');
    assert.equal(a.rank, fx.base_rank);
    assert.equal(b.rank, fx.base_rank);
    assert.ok(a.base.every((p) => p.source === 'rules'), a.base.map((p) => `${p.text} ${p.source}`).join('\n'));
    assert.ok(b.base.every((p) => p.source === 'rank'));
    // the book's ZZR2 for the PUMA: ZZ2 + d3^2 (M3 + M4 + M5 + M6), d3 = 0.4318
    const zz2 = a.base.find((p) => p.name === 'ZZ2R');
    assert.deepEqual(zz2.terms.map((t) => t[0]), ['ZZ2', 'M3', 'M4', 'M5', 'M6']);
    zz2.terms.slice(1).forEach((t) => close(`ZZ2R ${t[0]}`, t[1], 0.4318 ** 2));
    assert.match(thrown(() => mod.generate(urdf, { grouping: 'khalil' })).message, /grouping must be "rules" or "rank"/);
  } finally {
    rules.free();
    rank.free();
  }
});
