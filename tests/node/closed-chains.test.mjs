// Closed chains through the npm package: Model.closure() lists the loops; eval completes a state from guesses
// a few degrees off and returns the driven torques Pinocchio's constrained dynamics used (fixtures of
// scripts/make_loop_fixtures.py), B equal to -J^T by central differences of the exported closure residual, and
// sigma equal to Pinocchio's multipliers; the `active` option overrides
// <transmission>; the closure outputs export; the exported regressor, run, gives Pinocchio's; Model.trace shows
// the planar 2R's sin^2 + cos^2 = 1 step.
import test from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { ROOT, compareVec, loadPackage, thrown } from './helpers.mjs';

const { mod } = await loadPackage();
const read = (p) => readFileSync(path.join(ROOT, p), 'utf8');

for (const name of ['fourbar', 'slider_crank', 'spatial', 'delta']) {
  test(`${name}: eval completes the state and gives Pinocchio's driven torques`, async () => {
    const fx = JSON.parse(read(`tests/data/fixtures/loops/${name}.json`));
    const m = mod.generate(read(`tests/data/loops/${name}.urdf`));
    try {
      const c = m.closure();
      assert.deepEqual([...c.active].sort(), [...fx.active].sort());
      assert.deepEqual(c.rows, fx.constraint_rows);
      const names = m.dofNames;
      assert.ok(fx.states.length >= 1, `${name}: fixture states`);
      const residual = mod.exportModel(m, 'js', { outputs: ['phi'] });
      const closure = await import(`data:text/javascript;base64,${Buffer.from(residual).toString('base64')}`);
      for (const st of fx.states) {
        const v = (o) => Float64Array.from(names, (j) => o[j] ?? 0);
        const r = m.eval(v(st.q_guess), v(st.dq), v(st.ddq));
        assert.ok(r.residual <= 1e-12, `residual ${r.residual}`);
        names.forEach((j, i) => assert.ok(Math.abs(r.q[i] - st.q[j]) < 1e-10, `${j}: q ${r.q[i]} vs ${st.q[j]}`));
        const scale = Math.max(1, ...Object.values(st.tau_active).map(Math.abs));
        for (const [j, want] of Object.entries(st.tau_active)) {
          const got = r.tau[names.indexOf(j)];
          assert.ok(Math.abs(got - want) <= 1e-9 * scale, `${j}: P ${got} vs ${want}`);
        }
        for (const j of c.passive) assert.equal(r.tau[names.indexOf(j)], 0);
        assert.equal(r.B.length, names.length * c.rows.length);
        assert.equal(r.sigma.length, c.rows.length);
        // B = -J^T, J by central differences of the exported closure residual phi at the closed state
        const h = 1e-6;
        const nr = c.rows.length;
        for (let j = 0; j < names.length; j++) {
          const up = Float64Array.from(r.q);
          const down = Float64Array.from(r.q);
          up[j] += h;
          down[j] -= h;
          const [pu, pd] = [closure.closure_residual(up), closure.closure_residual(down)];
          for (let k = 0; k < nr; k++) {
            const want = -(pu[k] - pd[k]) / (2 * h);
            const got = r.B[j * nr + k];
            assert.ok(Math.abs(got - want) <= 1e-6 * Math.max(1, Math.abs(want)), `${name} B[${j}][${k}] ${got} vs -dphi_${k}/dq_${j} ${want}`);
          }
        }
        // sigma is Pinocchio's multiplier in world components, row by row (rows p1 - p2, P = tau_tree - J^T sigma)
        const ls = Math.max(1, ...Object.values(st.lambda_pinocchio_world).map(Math.abs));
        c.rows.forEach((row, k) => {
          const want = st.lambda_pinocchio_world[row];
          assert.ok(Math.abs(r.sigma[k] - want) <= 1e-9 * ls, `${row}: sigma ${r.sigma[k]} vs ${want}`);
        });
      }
      const code = mod.exportModel(m, 'c', { outputs: ['Pc'] });
      assert.match(code, /_closed_inverse_dynamics\(/);
      assert.match(code, /_closure_jacobian\(/);
    } finally {
      m.free();
    }
  });
}

test('the active option overrides <transmission>, and names moving joints', () => {
  const urdf = read('tests/data/loops/fourbar.urdf');
  const m = mod.generate(urdf, { active: ['rocker'] });
  assert.deepEqual(m.closure().active, ['rocker']);
  m.free();
  assert.match(thrown(() => mod.generate(urdf, { active: ['nosuch'] })).message, /nosuch/);
  assert.match(thrown(() => mod.generate(urdf, { active: 'crank' })).message, /options\.active/);
  const tree = mod.generate(read('robots/planar2r.urdf'));
  assert.equal(tree.closure(), null);
  assert.match(thrown(() => mod.exportModel(tree, 'c', { outputs: ['B'] })).message, /closed chains/);
  tree.free();
});

test('Model.trace: the planar 2R H11 reduced by sin^2 + cos^2 = 1', () => {
  const m = mod.generate(read('robots/planar2r.urdf'));
  const t = m.trace('H11');
  assert.ok(t.steps.some((s) => s.identity === 'sin^2 + cos^2 = 1'));
  assert.equal(t.counts['sin^2 + cos^2 = 1'], 1);
  assert.equal(t.steps[0].compared.length, 2);
  // the identity joined two addends into one
  assert.ok(t.reducedAddends <= t.developedAddends - 1, `${t.developedAddends} -> ${t.reducedAddends} addends`);
  assert.match(thrown(() => m.trace('H9')).message, /H9/);
  m.free();
});

test('identification through the package: base parameters and the regressor code', async () => {
  const fx = JSON.parse(read('tests/data/fixtures/regressor/puma560.json'));
  const m = mod.generate(read('robots/puma560.urdf'));
  const b = m.baseParameters();
  assert.equal(b.rank, fx.base_rank);
  assert.equal(b.base.length, b.rank);
  assert.ok(b.base.some((p) => p.text.startsWith('ZZ1R = ZZ1')), b.base.map((p) => p.text).join('\n'));
  const code = mod.exportModel(m, 'js', { outputs: ['Y', 'Yb'] });
  m.free();
  // the exported module, run: every entry of Y is Pinocchio's (symdyn's parameter j of a body is Pinocchio's
  // symdyn_to_pinocchio_index[j] of its joint), Y theta = tau, and Y_b has one column per base parameter
  const dir = mkdtempSync(path.join(tmpdir(), 'symdyn-regressor-'));
  try {
    const file = path.join(dir, 'regressor.mjs');
    writeFileSync(file, code);
    const y = await import(pathToFileURL(file).href);
    const n = fx.dof_names.length;
    const np = fx.symdyn_param_names.length;
    const col = (j) => 10 * Math.floor(j / 10) + fx.symdyn_to_pinocchio_index[j % 10];
    assert.ok(fx.states.length >= 1, 'puma560: fixture states');
    for (const [k, st] of fx.states.entries()) {
      const Y = y.regressor(st.q, st.dq, st.ddq);
      const Yb = y.base_regressor(st.q, st.dq, st.ddq);
      // flat, row-major: n rows of np (Y) and of rank (Y_b) entries
      assert.ok(Y instanceof Float64Array && Yb instanceof Float64Array, 'Float64Arrays');
      assert.equal(Y.length, n * np);
      assert.equal(Yb.length, n * b.rank);
      for (let i = 0; i < n; i++) {
        const row = Y.subarray(i * np, (i + 1) * np);
        const want = Array.from({ length: np }, (_, j) => st.Y[i][col(j)]);
        assert.equal(compareVec(row, want, 1e-9, 1), null, `state ${k} Y row ${i}`);
        const tau = row.reduce((a, v, j) => a + v * fx.theta_symdyn[j], 0);
        assert.equal(compareVec([tau], [st.tau[i]], 1e-9, 1), null, `state ${k} (Y theta)[${i}]`);
      }
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('snapAngles: 1.5708 taken as a right angle on request', () => {
  const urdf = read('robots/puma560.urdf').replaceAll('1.5707963267948966', '1.5708');
  const plain = mod.generate(urdf);
  const snapped = mod.generate(urdf, { snapAngles: 1e-4 });
  const cost = (m) => m.stats().chosen.find((c) => c.output === 'P').recursive.mul;
  assert.ok(cost(snapped) < cost(plain), `${cost(snapped)} vs ${cost(plain)}`);
  assert.match(thrown(() => mod.generate(urdf, { snapAngles: 1 })).message, /snapAngles/);
  plain.free();
  snapped.free();
});
