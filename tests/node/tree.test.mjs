// Model.tree(): each link's mass and centre of mass and each mimic joint's drive as the URDF writes them, and the
// page's potential energy from them (www/potential.js, the "Let go" energy check): by hand on the planar 2R, and
// its gradient by central differences against the model's gravity vector h_G (Pinocchio's on these robots, in
// tests/pinocchio.rs) on arms, a mimic tree with prismatic and continuous joints, and the Panda with its fingers.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { ROOT, loadPackage, rng, randomVec } from './helpers.mjs';
import { potentialEnergy } from '../../www/potential.js';

const { mod } = await loadPackage();
const read = (p) => readFileSync(path.join(ROOT, p), 'utf8');
const GRAVITY = [0, 0, -9.81];

test('tree: masses, centres of mass and mimic drives as the URDF writes them', () => {
  const m = mod.generate(read('robots/planar2r.urdf'));
  try {
    const t = m.tree();
    const link = (name) => t.links.find((l) => l.name === name);
    assert.equal(link('link1').mass, 1.2);
    assert.deepEqual([...link('link1').com], [0.25, 0, 0]);
    assert.equal(link('link2').mass, 0.8);
    assert.deepEqual([...link('link2').com], [0.2, 0, 0]);
    assert.ok(t.joints.every((j) => j.mimic === null), 'no mimic joint');
  } finally {
    m.free();
  }
  // stress_mimic.urdf: <mimic joint="j1" multiplier="0.5" offset="0.1"/> on j7
  const s = mod.generate(read('tests/data/stress_mimic.urdf'));
  try {
    const j7 = s.tree().joints.find((j) => j.name === 'j7');
    assert.deepEqual(j7.mimic, { joint: 'j1', multiplier: 0.5, offset: 0.1 });
    assert.equal(j7.dof, null);
  } finally {
    s.free();
  }
  // with mimic joints as DOF of their own there is no drive
  const n = mod.generate(read('tests/data/stress_mimic.urdf'), { mimic: false });
  try {
    assert.ok(n.tree().joints.every((j) => j.mimic === null));
  } finally {
    n.free();
  }
});

test('potential energy: the planar 2R by hand', () => {
  const m = mod.generate(read('robots/planar2r.urdf'));
  try {
    const t = m.tree();
    const r = rng(7);
    for (let k = 0; k < 20; k++) {
      const [q1, q2] = randomVec(r, 2, -3, 3);
      // the base turns the links' plane upright: heights 0.25 sin q1 and 0.5 sin q1 + 0.2 sin(q1 + q2)
      const want = 9.81 * (1.2 * 0.25 * Math.sin(q1) + 0.8 * (0.5 * Math.sin(q1) + 0.2 * Math.sin(q1 + q2)));
      const got = potentialEnergy(t, [q1, q2], GRAVITY);
      assert.ok(Math.abs(got - want) < 1e-12, `q = (${q1}, ${q2}): ${got} against ${want}`);
    }
  } finally {
    m.free();
  }
});

test('potential energy: its gradient is the model gravity vector', () => {
  const robots = [
    ['tests/data/reference/urdf/ur5.urdf', {}],
    ['tests/data/reference/urdf/iiwa.urdf', {}],
    ['tests/data/reference/urdf/panda.urdf', {}],
    ['tests/data/stress_mimic.urdf', {}],
    ['tests/data/stress_mimic.urdf', { mimic: false }],
  ];
  for (const [file, options] of robots) {
    const m = mod.generate(read(file), { ...options, gravity: GRAVITY });
    try {
      const t = m.tree();
      const n = m.dofNames.length;
      const r = rng(11);
      for (let k = 0; k < 5; k++) {
        const q = randomVec(r, n, -1.5, 1.5);
        const g = m.eval(Float64Array.from(q), new Float64Array(n), new Float64Array(n)).g;
        const h = 1e-6;
        const scale = Math.max(1, ...Array.from(g, Math.abs));
        for (let i = 0; i < n; i++) {
          const up = q.slice();
          const down = q.slice();
          up[i] += h;
          down[i] -= h;
          const d = (potentialEnergy(t, up, GRAVITY) - potentialEnergy(t, down, GRAVITY)) / (2 * h);
          assert.ok(Math.abs(d - g[i]) < 1e-6 * scale, `${file} ${JSON.stringify(options)} state ${k}: dV/dq${i + 1} = ${d} against h_G ${g[i]}`);
        }
      }
    } finally {
      m.free();
    }
  }
});
