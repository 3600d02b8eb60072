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

test('frames: a bad value is a TypeError naming the option', () => {
  for (const bad of ['dh', 3, null]) {
    const e = thrown(() => mod.generate(urdf, { frames: bad }));
    assert.ok(e instanceof TypeError, `${bad}: ${e}`);
    assert.match(e.message, /options\.frames/);
  }
  assert.ok(thrown(() => mod.generate(urdf, { internalParameters: 'yes' })) instanceof TypeError);
});
