// One convention for every JS user: each list of numbers the package returns is a Float64Array (vectors; matrices
// flat and row-major, as the C), each field name is camelCase. The results of every function and Model member
// (a tree, a reduced and a symbolic model, a closed chain, a floating base, identification) and of every function
// of the exported JavaScript are walked; a new export or member that this walk does not call fails it too, so
// that whatever is added is held to the same rule.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { ROOT, loadPackage, rng, randomVec } from './helpers.mjs';

const { mod } = await loadPackage();
const read = (p) => readFileSync(path.join(ROOT, p), 'utf8');

// Objects whose keys are data, not field names (Trace.counts: identity formulas).
const DATA_KEYS = new Set(['trace.counts']);
// An exported function's two results are named as the C function's output arguments (the interface).
const OUTPUT_ARGUMENTS = new Set(['inverse_dynamics_derivatives.dtau_dq', 'inverse_dynamics_derivatives.dtau_ddq']);
const FIELD = /^[A-Za-z][A-Za-z0-9]*$/;

/** Every breach of the convention in `v`; `where` for the message, `key` the path of field names (no indices). */
function breaches(where, key, v, out = []) {
  if (v === null || typeof v !== 'object') return out;
  if (ArrayBuffer.isView(v)) {
    if (!(v instanceof Float64Array)) out.push(`${where}: a ${v.constructor.name}, not a Float64Array`);
    return out;
  }
  if (Array.isArray(v)) {
    if (v.length > 0 && v.every((x) => typeof x === 'number')) out.push(`${where}: an Array of numbers, not a Float64Array`);
    v.forEach((x, i) => breaches(`${where}[${i}]`, key, x, out));
    return out;
  }
  if (v instanceof Map) {
    out.push(`${where}: a Map, not a plain object`);
    return out;
  }
  for (const [k, x] of Object.entries(v)) {
    if (!DATA_KEYS.has(key) && !FIELD.test(k) && !OUTPUT_ARGUMENTS.has(`${key}.${k}`)) out.push(`${where}.${k}: not a camelCase field name`);
    breaches(`${where}.${k}`, `${key}.${k}`, x, out);
  }
  return out;
}

const called = new Set(); // the exports and Model members this walk has called
const problems = [];
function walk(what, name, v) {
  called.add(name);
  problems.push(...breaches(`${what} ${name}`, name, v));
  return v;
}

/** Every Model member, with arguments that make it return (H11, cheap in every model, to develop and trace). */
function walkModel(what, m, q) {
  for (const g of ['robotName', 'fileStem', 'dofNames', 'configNames', 'floatingBase', 'baseModel', 'floatingBaseNote', 'symbolic',
    'reduced', 'baseParams']) walk(what, g, m[g]);
  walk(what, 'parameterNames', m.parameterNames());
  walk(what, 'parameterValues', m.parameterValues());
  const h11 = walk(what, 'expressions', m.expressions()).find((e) => e.kind === 'H').name;
  walk(what, 'develop', m.develop(h11, (p) => void walk(what, 'develop progress', p)));
  walk(what, 'latex', m.latex(h11, 'developed'));
  walk(what, 'graphEquations', m.graphEquations('newton_euler'));
  walk(what, 'stats', m.stats());
  const n = m.dofNames.length;
  const r = rng(3);
  walk(what, 'eval', m.eval(q ?? randomVec(r, n), randomVec(r, n), randomVec(r, n)));
  walk(what, 'closure', m.closure());
  walk(what, 'tree', m.tree());
  if (!m.floatingBase && !m.closure()) walk(what, 'baseParameters', m.baseParameters());
  walk(what, 'trace', m.trace(h11));
}

/** Every function of the exported JavaScript, called: a Float64Array or an object of them, camelCase. */
async function walkExport(what, m, options) {
  const code = walk(what, 'exportModel', mod.exportModel(m, 'js', options));
  const d = await import(`data:text/javascript;base64,${Buffer.from(code).toString('base64')}`);
  const r = rng(7);
  let functions = 0;
  for (const [, fn, params] of code.matchAll(/^export function (\w+)\(([^)]*)\)/gm)) {
    const args = params.split(',').map((p) => p.trim()).map((p) => {
      if (p === 'params') return Array.from(randomVec(r, d.NPARAMS, 0.1, 2));
      return Array.from(randomVec(r, p === 'q' ? m.configNames.length : m.dofNames.length));
    });
    const v = d[fn](...args);
    const parts = v instanceof Float64Array ? [v] : Object.values(v);
    if (!(v instanceof Float64Array)) problems.push(...breaches(`${what} exported ${fn}()`, fn, v));
    if (!parts.length || !parts.every((x) => x instanceof Float64Array)) {
      problems.push(`${what} exported ${fn}(): returns ${Object.prototype.toString.call(v)}, not Float64Arrays`);
    }
    functions++;
  }
  assert.ok(functions >= 2, `${what}: ${functions} exported functions called`);
}

test('every result of the package and of the exported JavaScript: Float64Arrays and camelCase fields', async () => {
  walk('module', 'version', mod.version());
  const robots = walk('module', 'bundledRobots', mod.bundledRobots());
  const puma = mod.generate(robots.find((b) => b.id === 'puma560').urdf, {}, (p) => void walk('puma560', 'generate progress', p));
  called.add('generate');
  const reduced = mod.reduce(puma, {}, (p) => void walk('puma560', 'reduce progress', p));
  called.add('reduce');
  const symbolic = mod.generate(read('robots/planar2r.urdf'), { symbolic: true });
  const chain = mod.generate(read('tests/data/loops/fourbar.urdf'));
  const floating = mod.generate(read('tests/data/reference/urdf/solo12.urdf'), { floatingBase: true });
  const ur5 = mod.generate(read('tests/data/reference/urdf/ur5.urdf'), { friction: ['viscous', 'coulomb'], armature: true });
  try {
    for (const [what, m] of [['puma560', puma], ['puma560 reduced', reduced], ['planar2r symbolic', symbolic]]) walkModel(what, m);
    // a closed chain at a pose Newton closes (the fixture's guess); a floating base at its identity quaternion
    const fx = JSON.parse(read('tests/data/fixtures/loops/fourbar.json'));
    walkModel('fourbar', chain, Float64Array.from(chain.dofNames, (j) => fx.states[0].q_guess[j] ?? 0));
    const q = new Float64Array(floating.configNames.length);
    q[6] = 1;
    walkModel('solo12', floating, q);
    await walkExport('puma560 reduced', reduced);
    await walkExport('puma560 motion, regressors', puma, { outputs: ['dP', 'FD', 'Y', 'Yb'] });
    await walkExport('planar2r symbolic', symbolic);
    await walkExport('fourbar', chain, { outputs: ['P', 'H', 'B', 'phi', 'J', 'Pc', 'dP', 'FD'] });
    await walkExport('solo12', floating);
    // a recording of the UR5 (made from Pinocchio), predicted on itself
    const lines = read('tests/data/identify/ur5_test.csv').trim().split('\n');
    const header = lines[0].split(',');
    const data = {};
    header.forEach((h, c) => { data[h] = Float64Array.from(lines.slice(1), (l) => Number(l.split(',')[c])); });
    const id = walk('ur5', 'identify', mod.identify(ur5, data, { validate: data }));
    if (id.validation.tauPredicted.length !== id.samples * id.joints.length) problems.push('identify: tauPredicted is not samples x joints, flat');
  } finally {
    for (const m of [puma, reduced, symbolic, chain, floating, ur5]) m.free();
  }
  called.add('free');
  assert.deepEqual(problems, []);
  // whatever the package exports is in this walk (init and initSync load it; the Model class is walked member by member)
  const members = Object.getOwnPropertyNames(mod.Model.prototype).filter((k) => !['constructor', '__destroy_into_raw'].includes(k));
  const exported = Object.keys(mod).filter((k) => !['default', 'initSync', 'Model'].includes(k));
  const unwalked = [...exported, ...members].filter((k) => !called.has(k));
  assert.deepEqual(unwalked, [], 'exports or Model members this test does not call: add them to the walk');
});
