// Body frames through the npm package (issue 13): the `frames` option. The PUMA 560 re-framed at random
// (tests/data/reframed, scripts/make_reframed_robots.py) gives Pinocchio's torques for the original robot in
// every choice of frames, and its exported inverse dynamics costs far less in symdyn's frames than in the URDF's.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { ROOT, loadPackage, thrown } from './helpers.mjs';

const { mod } = await loadPackage();
const read = (p) => readFileSync(path.join(ROOT, p), 'utf8');
const urdf = read('tests/data/reframed/puma560.urdf');
const fx = JSON.parse(read('tests/data/fixtures/puma560.json'));

const counts = (code) => {
  const m = code.match(/inverse_dynamics: (\d+)\/(\d+)/);
  assert.ok(m, 'count line of inverse_dynamics');
  return Number(m[1]) + Number(m[2]);
};

test('frames: the same torques in every choice, fewer operations in symdyn frames', () => {
  const cost = {};
  for (const frames of ['auto', 'internal', 'urdf']) {
    const m = mod.generate(urdf, { frames });
    try {
      for (const st of fx.states) {
        const r = m.eval(Float64Array.from(st.q), Float64Array.from(st.dq), Float64Array.from(st.ddq));
        const scale = Math.max(1, ...st.tau.map(Math.abs));
        st.tau.forEach((t, i) => assert.ok(Math.abs(r.tau[i] - t) <= 1e-9 * scale, `${frames} tau[${i}] ${r.tau[i]} vs ${t}`));
      }
      cost[frames] = counts(mod.exportModel(m, 'c', { outputs: ['P'] }));
    } finally {
      m.free();
    }
  }
  assert.ok(cost.auto * 1.5 < cost.urdf, `auto ${cost.auto} against the URDF frames' ${cost.urdf}`);
  assert.ok(cost.auto <= cost.internal, `auto ${cost.auto} against internal ${cost.internal}`);
});

test('frames: an unknown name is a RangeError, a value not a string a TypeError, both naming the option', () => {
  for (const [bad, type] of [['dh', RangeError], [3, TypeError], [null, TypeError]]) {
    const e = thrown(() => mod.generate(urdf, { frames: bad }));
    assert.ok(e instanceof type, `${bad}: ${e}`);
    assert.match(e.message, /options\.frames/);
  }
  assert.ok(thrown(() => mod.generate(urdf, { internalParameters: 'yes' })) instanceof TypeError);
});

test('frames: internal parameters from the URDF values by the exported map give the same torques', async () => {
  // a symbolic model in internal parameters takes the internal frames' values; `theta` (exported with it)
  // computes them from the URDF frames' values, which a model in URDF-frame parameters reports
  const internal = mod.generate(urdf, { symbolic: true, internalParameters: true });
  const inUrdf = mod.generate(urdf, { symbolic: true });
  try {
    const code = mod.exportModel(internal, 'js');
    assert.match(code, /export function internal_parameters\(params\)/);
    const d = await import(`data:text/javascript;base64,${Buffer.from(code).toString('base64')}`);
    const theta = d.internal_parameters(Array.from(inUrdf.parameterValues()));
    for (const st of fx.states) {
      const tau = d.inverse_dynamics(st.q, st.dq, st.ddq, theta);
      const scale = Math.max(1, ...st.tau.map(Math.abs));
      st.tau.forEach((t, i) => assert.ok(Math.abs(tau[i] - t) <= 1e-9 * scale, `tau[${i}] ${tau[i]} vs ${t}`));
    }
    // the map is not the identity: the URDF values themselves give other torques
    const wrong = d.inverse_dynamics(fx.states[0].q, fx.states[0].dq, fx.states[0].ddq, Array.from(inUrdf.parameterValues()));
    assert.ok(wrong.some((x, i) => Math.abs(x - fx.states[0].tau[i]) > 1e-6), 'URDF values differ from the internal ones');
    // a numeric model has no map to export
    const numeric = mod.generate(urdf);
    try {
      assert.match(thrown(() => mod.exportModel(numeric, 'c', { outputs: ['theta'] })).message, /internal parameters/);
    } finally {
      numeric.free();
    }
  } finally {
    internal.free();
    inUrdf.free();
  }
});
