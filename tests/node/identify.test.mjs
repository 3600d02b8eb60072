// identify(model, data, options) through the npm package, on the UR5 recordings made from Pinocchio
// (scripts/make_ident_fixtures.py: rnea + known motor inertia and friction + noise): the estimates of the true
// friction within their standard deviations, the prediction on the second recording at the noise level, the
// same estimates as the native `symdyn identify`; bad columns and options are TypeErrors and RangeErrors naming
// the column, a model with friction options has them as its parameters.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import path from 'node:path';
import { ROOT, loadPackage, thrown, skipUnless } from './helpers.mjs';

const { mod } = await loadPackage();
const read = (p) => readFileSync(path.join(ROOT, p), 'utf8');
const URDF = read('tests/data/reference/urdf/ur5.urdf');
const truth = JSON.parse(read('tests/data/identify/ur5_truth.json'));

function columns(file) {
  const lines = read(file).trim().split('\n');
  const header = lines[0].split(',');
  const rows = lines.slice(1).map((l) => l.split(',').map(Number));
  return Object.fromEntries(header.map((h, c) => [h, Float64Array.from(rows, (r) => r[c])]));
}
const train = columns('tests/data/identify/ur5_train.csv');
const testData = columns('tests/data/identify/ur5_test.csv');

test('identify: friction recovered, prediction at the noise level', () => {
  const m = mod.generate(URDF, { friction: ['viscous', 'coulomb', 'offset'], armature: true });
  try {
    assert.ok(m.parameterNames().length === 0, 'a numeric model');
    const r = mod.identify(m, train, { validate: testData });
    assert.deepEqual(r.joints, truth.joints);
    assert.equal(r.samples, truth.samples);
    for (const kind of ['Fv', 'Fc']) {
      truth[kind].forEach((want, j) => {
        const p = r.baseParameters.find((b) => b.name === `${kind}${j + 1}`);
        assert.ok(p, `${kind}${j + 1}`);
        assert.ok(Math.abs(p.value - want) <= 3 * p.std, `${p.name}: ${p.value} vs ${want} ± ${p.std}`);
      });
    }
    assert.ok(r.conditionNumber > 1 && Number.isFinite(r.conditionNumber));
    // flat, row-major: a row per validation sample, a column per joint
    assert.ok(r.validation.tauPredicted instanceof Float64Array && r.validation.rmsError instanceof Float64Array);
    assert.equal(r.validation.tauPredicted.length, truth.test_samples * truth.joints.length);
    r.validation.rmsError.forEach((e, j) => {
      const ratio = e / truth.sigma[j];
      assert.ok(ratio > 0.85 && ratio < 1.2, `joint ${j}: ${e} vs noise ${truth.sigma[j]}`);
    });
  } finally {
    m.free();
  }
});

// The test command builds the release binary (cargo test --release) before the node tests; a debug build will do.
const BIN = ['release', 'debug'].map((p) => path.join(ROOT, 'target', p, 'symdyn')).find((b) => existsSync(b));
test('identify gives the native command\'s estimates', { skip: skipUnless(!BIN && 'target/{release,debug}/symdyn not built (cargo build)') }, () => {
  const m = mod.generate(URDF, { friction: ['viscous', 'coulomb'] });
  try {
    const r = mod.identify(m, train);
    assert.equal(r.validation, null);
    const out = execFileSync(BIN, ['identify', path.join(ROOT, 'tests/data/reference/urdf/ur5.urdf'), '--data',
      path.join(ROOT, 'tests/data/identify/ur5_train.csv'), '--friction', 'viscous,coulomb'], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] });
    const native = JSON.parse(out);
    assert.equal(r.baseParameters.length, native.base_parameters.length);
    r.baseParameters.forEach((p, k) => {
      const q = native.base_parameters[k];
      assert.equal(p.name, q.name);
      assert.ok(Math.abs(p.value - q.value) <= 1e-9 * (1 + Math.abs(q.value)), `${p.name}`);
      assert.ok(Math.abs(p.std - q.std) <= 1e-9 * (1 + q.std), `${p.name} std`);
    });
    assert.ok(Math.abs(r.conditionNumber - native.condition_number) <= 1e-9 * native.condition_number);
  } finally {
    m.free();
  }
});

test('generate: friction and armature options are checked; symbolic parameters after g', () => {
  let e = thrown(() => mod.generate(URDF, { friction: 'viscous' }));
  assert.ok(e instanceof TypeError && /options\.friction must be an array/.test(e.message), e.message);
  e = thrown(() => mod.generate(URDF, { friction: ['sticky'] }));
  assert.ok(e instanceof RangeError && /sticky/.test(e.message), e.message);
  e = thrown(() => mod.generate(URDF, { armature: 1 }));
  assert.ok(e instanceof TypeError && /options\.armature must be a boolean/.test(e.message), e.message);
  const m = mod.generate(URDF, { symbolic: true, friction: ['coulomb'], armature: true });
  try {
    const names = m.parameterNames();
    const g = names.indexOf('g');
    assert.deepEqual(names.slice(g + 1, g + 5), ['Ia1', 'Fc1', 'Ia2', 'Fc2']);
  } finally {
    m.free();
  }
});

test('identify: bad data are errors naming the column', () => {
  const m = mod.generate(URDF, { friction: ['viscous'] });
  try {
    const { tau_elbow_joint: _, ...missing } = train;
    let e = thrown(() => mod.identify(m, missing));
    assert.ok(e instanceof TypeError && /no column "tau_elbow_joint"/.test(e.message), e.message);
    e = thrown(() => mod.identify(m, { ...train, dq_wrist_1_joint: train.dq_wrist_1_joint.subarray(1) }));
    assert.ok(e instanceof RangeError && /dq_wrist_1_joint/.test(e.message) && /one entry per sample/.test(e.message), e.message);
    const bad = Float64Array.from(train.q_shoulder_pan_joint);
    bad[5] = NaN;
    e = thrown(() => mod.identify(m, { ...train, q_shoulder_pan_joint: bad }));
    assert.ok(e instanceof RangeError && /q_shoulder_pan_joint.*\[5\] must be a finite number, got NaN/.test(e.message), e.message);
    e = thrown(() => mod.identify(m, train, { validation: train }));
    assert.ok(e instanceof TypeError && /validation/.test(e.message), e.message);
    e = thrown(() => mod.identify(m, [1, 2, 3]));
    assert.ok(e instanceof TypeError && /data must be an object of columns/.test(e.message), e.message);
    const few = Object.fromEntries(Object.entries(train).map(([k, v]) => [k, v.subarray(0, 2)]));
    e = thrown(() => mod.identify(m, few));
    assert.ok(e instanceof Error && /record more samples/.test(e.message), e.message);
  } finally {
    m.free();
  }
});
