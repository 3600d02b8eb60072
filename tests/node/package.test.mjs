// Tests of the built npm package pkg/ used the way a user would (ESM, `import ... from 'symdyn'` in Node).
// Run: scripts/build-wasm.sh && node --test tests/node/
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, writeFileSync, rmSync, existsSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { execFileSync } from 'node:child_process';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { loadPackage, rng, randomVec, compareVec, flat, TARGETS, readData, PKG, ROOT, skipUnless } from './helpers.mjs';

const { mod: sym, meta } = await loadPackage();
const robots = sym.bundledRobots();
const OUTPUTS = ['tau', 'M', 'g', 'n', 'C'];

function evalAll(model, q, dq, ddq, params) {
  const r = params ? model.eval(q, dq, ddq, params) : model.eval(q, dq, ddq);
  const out = {};
  for (const k of OUTPUTS) out[k] = Array.from(r[k]);
  return out;
}

function assertSameValues(a, b, what) {
  for (const k of OUTPUTS) {
    const d = compareVec(a[k], b[k], 1e-9);
    assert.equal(d, null, `${what}: ${k} differs: ${d}`);
  }
}

describe('package layout', () => {
  test('package.json: ES module, a "node" entry that loads the wasm, types, files, metadata', () => {
    assert.equal(meta.type, 'module');
    const dot = meta.exports['.'];
    assert.equal(dot.node, './symdyn.node.js', 'exports["."].node');
    assert.equal(dot.default, './symdyn.js', 'exports["."].default');
    assert.equal(Object.keys(dot)[0], 'types', 'types first');
    assert.ok(meta.exports['./symdyn_bg.wasm'], 'exports wasm');
    assert.ok(meta.types && existsSync(path.join(PKG, meta.types)), 'types file exists');
    for (const f of ['symdyn_bg.wasm', 'symdyn.js', 'symdyn.node.js', 'symdyn_glue.js', 'symdyn.d.ts', 'README.md', 'LICENSE-MIT', 'LICENSE-APACHE']) {
      assert.ok(meta.files.includes(f), `files has ${f}`);
      assert.ok(existsSync(path.join(PKG, f)), `pkg/${f} exists`);
    }
    assert.equal(meta.license, 'MIT OR Apache-2.0');
    assert.ok(meta.engines?.node, 'engines.node');
    assert.ok(meta.keywords?.length > 0, 'keywords');
    assert.doesNotMatch(JSON.stringify(meta), /example\.invalid/, 'no placeholder addresses');
    const readme = readFileSync(path.join(PKG, 'README.md'), 'utf8');
    assert.doesNotMatch(readme, /npm install symdyn\b/, 'not on the registry: no `npm install symdyn`');
    assert.match(readme, /npm pack pkg\//, 'README says how to install it today');
    assert.match(readme, /new URL\(wasmUrl, import\.meta\.url\)/, 'the esbuild recipe resolves the URL against the bundle');
    assert.match(readme, /--loader:\.wasm=file/, 'README documents the esbuild loader');
    assert.doesNotMatch(readme, /cargo build/, 'the JS README, not the repository\'s');
  });

  test('the module exports only the documented API (no start())', () => {
    assert.deepEqual(Object.keys(sym).sort(), ['Model', 'bundledRobots', 'default', 'exportModel', 'generate', 'identify', 'initSync', 'reduce', 'version']);
    const dts = readFileSync(path.join(PKG, 'symdyn.d.ts'), 'utf8');
    assert.doesNotMatch(dts, /\bstart\(/);
    assert.doesNotMatch(dts, /urdf_text|on_progress/, 'camelCase parameters');
  });
});

describe('examples', () => {
  test('examples/node.mjs runs and prints the C entry point', { skip: skipUnless(process.env.SYMDYN_PKG && 'SYMDYN_PKG set: the example imports pkg/') }, () => {
    const out = execFileSync(process.execPath, [path.join(ROOT, 'examples', 'node.mjs'), '3'], { encoding: 'utf8', timeout: 120000, stdio: ['ignore', 'pipe', 'pipe'] });
    assert.match(out, /C entry point: void puma560_inverse_dynamics\(/);
  });
});

describe('API surface', () => {
  test('version() and bundledRobots()', () => {
    assert.match(sym.version(), /^\d+\.\d+\.\d+/);
    assert.ok(robots.length >= 1, 'at least one bundled robot');
    assert.equal(robots[0].id, 'puma560', 'PUMA 560 first');
    const ids = new Set();
    for (const r of robots) {
      assert.equal(typeof r.id, 'string');
      assert.equal(typeof r.name, 'string');
      assert.match(r.urdf, /<robot[\s>]/);
      assert.ok(!ids.has(r.id), `duplicate id ${r.id}`);
      ids.add(r.id);
    }
  });
});

for (const robot of robots) {
  describe(`bundled robot ${robot.id}`, () => {
    let developed;
    let reduced;

    test('generate', () => {
      const phases = new Set();
      developed = sym.generate(robot.urdf, {}, (p) => {
        assert.equal(typeof p.phase, 'string');
        phases.add(p.phase);
      });
      assert.equal(developed.reduced, false);
      assert.equal(developed.symbolic, false);
      assert.equal(typeof developed.robotName, 'string');
      const dofs = developed.dofNames;
      assert.ok(Array.isArray(dofs) && dofs.length > 0, 'dofNames');
      for (const d of dofs) assert.equal(typeof d, 'string');
      assert.equal(new Set(dofs).size, dofs.length, 'dofNames unique');
      assert.deepEqual(developed.parameterNames(), []);
      const ex = developed.expressions();
      const n = dofs.length;
      const count = (k) => ex.filter((e) => e.kind === k).length;
      assert.equal(count('P'), n);
      assert.equal(count('H'), (n * (n + 1)) / 2);
      assert.equal(count('hG'), n);
      assert.ok(count('C') > 0);
      assert.equal(new Set(ex.map((e) => e.name)).size, ex.length, 'expression names unique');
      const order = ['P', 'H', 'C', 'hG'];
      for (let i = 1; i < ex.length; i++) assert.ok(order.indexOf(ex[i - 1].kind) <= order.indexOf(ex[i].kind), 'order P, H, C, hG');
      for (const e of ex) assert.ok(e.reduced == null, 'reduced counts null before reduce');
      assert.ok(ex.some((e) => e.name === 'H11'));
    });

    test('reduce keeps the input valid and gives the same values', () => {
      const phases = [];
      reduced = sym.reduce(developed, {}, (p) => phases.push(p.phase));
      assert.equal(reduced.reduced, true);
      assert.equal(developed.reduced, false, 'input unchanged');
      assert.deepEqual(reduced.dofNames, developed.dofNames);
      const n = reduced.dofNames.length;
      const r = rng(1234 + n);
      for (let s = 0; s < 3; s++) {
        const q = randomVec(r, n, -Math.PI, Math.PI);
        const dq = randomVec(r, n, -2, 2);
        const ddq = randomVec(r, n, -2, 2);
        const a = evalAll(developed, q, dq, ddq);
        const b = evalAll(reduced, q, dq, ddq);
        assert.equal(a.tau.length, n);
        assert.equal(a.M.length, n * n);
        assertSameValues(b, a, `state ${s}`);
        // tau = M ddq + n + g (the model's own consistency)
        const tau = a.tau.map((_, i) => a.M.slice(i * n, i * n + n).reduce((acc, m, j) => acc + m * ddq[j], 0) + a.n[i] + a.g[i]);
        assert.equal(compareVec(tau, a.tau, 1e-9), null, 'tau = M ddq + n + g');
      }
    });

    test('statistics, LaTeX and graph equations', () => {
      const st = reduced.stats();
      assert.deepEqual(st.phases.map((p) => p.phase), ['developed', 'trig', 'identical', 'graph']);
      for (const p of st.phases) for (const k of ['addends', 'mul', 'add', 'trig']) assert.ok(Number.isInteger(p.counts[k]) && p.counts[k] >= 0, `${p.phase}.${k}`);
      assert.ok(st.chosen.length > 0);
      for (const c of st.chosen) assert.ok(['closed', 'recursive', 'mixed'].includes(c.form));
      assert.ok(st.newtonEuler.nodes > 0);
      const ex = reduced.expressions();
      for (const e of ex) assert.ok(e.reduced, `${e.name} has reduced counts`);
      for (const name of ['H11', ex[0].name]) {
        const dev = reduced.latex(name, 'developed');
        const red = reduced.latex(name, 'reduced');
        assert.ok(typeof dev === 'string' && dev.length > 0);
        assert.ok(typeof red === 'string' && red.length > 0);
      }
      assert.throws(() => reduced.latex('NoSuchExpression', 'reduced'), Error);
      for (const which of ['newton_euler', 'reduced']) {
        const g = reduced.graphEquations(which);
        assert.ok(Array.isArray(g));
        for (const e of g.slice(0, 20)) assert.ok(typeof e.name === 'string' && typeof e.latex === 'string');
      }
    });

    for (const target of TARGETS) {
      test(`exportModel ${target}`, () => {
        const text = sym.exportModel(reduced, target);
        assert.equal(typeof text, 'string');
        assert.ok(text.length > 50, 'non-trivial output');
        assert.doesNotMatch(text, /\bundefined\b|\bNaN\b/);
        if (target === 'c-header') assert.match(text, /inverse_dynamics/);
      });
    }

    test('exported JavaScript module computes the same tau', async () => {
      const text = sym.exportModel(reduced, 'js');
      const dir = mkdtempSync(path.join(tmpdir(), 'symdyn-js-'));
      try {
        const file = path.join(dir, 'model.mjs');
        writeFileSync(file, text);
        let m;
        try {
          m = await import(pathToFileURL(file).href);
        } catch (e) {
          assert.fail(`exported js is not an importable ES module: ${e.message}`);
        }
        const name = 'inverse_dynamics';
        assert.equal(typeof m[name], 'function', `${name} among exports ${Object.keys(m).join(', ')}`);
        const n = reduced.dofNames.length;
        const r = rng(99);
        const q = randomVec(r, n, -3, 3), dq = randomVec(r, n), ddq = randomVec(r, n);
        const out = m[name](q, dq, ddq);
        assert.ok(out instanceof Float64Array && out.length === n, `${name} returns ${n} torques as a Float64Array: ${out}`);
        const ref = Array.from(reduced.eval(q, dq, ddq).tau);
        assert.equal(compareVec(out, ref, 1e-9), null, `${name} tau`);
      } finally {
        rmSync(dir, { recursive: true, force: true });
      }
    });
  });
}

describe('symbolic parameters', () => {
  test('puma560 symbolic: parameterNames and reduced == developed at random parameters', () => {
    const m = sym.generate(robots[0].urdf, { symbolic: true });
    assert.equal(m.symbolic, true);
    const names = m.parameterNames();
    assert.ok(names.length > 0, 'has parameters');
    const red = sym.reduce(m);
    const n = m.dofNames.length;
    const r = rng(7);
    const params = randomVec(r, names.length, 0.1, 2);
    const q = randomVec(r, n, -3, 3), dq = randomVec(r, n), ddq = randomVec(r, n);
    assertSameValues(evalAll(red, q, dq, ddq, params), evalAll(m, q, dq, ddq, params), 'symbolic');
    for (const t of ['latex', 'c', 'python']) assert.ok(sym.exportModel(red, t).length > 0);
    // the symbolic model at the robot's own parameter values equals the numeric model
    const values = Float64Array.from(red.parameterValues());
    assert.equal(values.length, names.length);
    const num = sym.generate(robots[0].urdf);
    assertSameValues(evalAll(red, q, dq, ddq, values), evalAll(num, q, dq, ddq), 'symbolic at parameterValues() vs numeric');
    num.free();
    m.free();
    red.free();
  });
});

describe('errors', () => {
  const BAD = {
    empty: '',
    'not XML': 'this is not a robot',
    'unclosed tag': '<robot name="x"><link name="a">',
    'joint to a missing link': `<robot name="x"><link name="base"/>
      <joint name="j_missing" type="revolute"><parent link="base"/><child link="nowhere_link"/><axis xyz="0 0 1"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>`,
    'bad number': `<robot name="x"><link name="base"/><link name="l1"><inertial><mass value="abc"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
      <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>`,
  };
  for (const [what, text] of Object.entries(BAD)) {
    test(`bad URDF (${what}) throws an Error with a useful message`, () => {
      let err;
      try {
        sym.generate(text);
      } catch (e) {
        err = e;
      }
      assert.ok(err instanceof Error, `throws an Error (got ${err})`);
      assert.ok(err.message.length >= 10, `message says something: ${JSON.stringify(err.message)}`);
      assert.doesNotMatch(err.message, /unreachable|RuntimeError|panicked/i, 'not a panic');
      if (what === 'joint to a missing link') assert.match(err.message, /nowhere_link|j_missing/, 'names the place');
      if (what === 'bad number') assert.match(err.message, /mass|abc|l1/, 'names the place');
    });
  }
  test('the module still works after errors', () => {
    const m = sym.generate(robots[0].urdf);
    const red = sym.reduce(m);
    assert.ok(red.dofNames.length > 0);
    assert.ok(sym.exportModel(red, 'c').length > 0);
    m.free();
    red.free();
  });
  test('unknown export target throws an Error', () => {
    const m = sym.generate(robots[0].urdf);
    assert.throws(() => sym.exportModel(m, 'cobol'), Error);
    m.free();
  });
});

describe('UR5 against Pinocchio', () => {
  const urdf = readData('tests/data/reference/urdf/ur5.urdf');
  const fixtureText = readData('tests/data/reference/fixtures/ur5.json');
  test('dofNames and tau, M, g, C, n at the fixture states', () => {
    assert.ok(urdf && fixtureText, 'tests/data/reference/ ur5 files present');
    const fx = JSON.parse(fixtureText);
    const m = sym.generate(urdf);
    assert.deepEqual(m.dofNames, fx.dof_names);
    const red = sym.reduce(m);
    for (const [i, s] of fx.states.entries()) {
      const q = Float64Array.from(s.q), dq = Float64Array.from(s.dq), ddq = Float64Array.from(s.ddq);
      for (const [label, model] of [['developed', m], ['reduced', red]]) {
        const r = model.eval(q, dq, ddq);
        for (const k of ['tau', 'M', 'g', 'C', 'n']) {
          const d = compareVec(r[k], flat(s[k]), 1e-9);
          assert.equal(d, null, `state ${i} ${label} ${k}: ${d}`);
        }
      }
    }
    m.free();
    red.free();
  });
});

describe('recursions in base parameters', () => {
  test('stats say which recursions are computed through the base parameters, and the C header names them', () => {
    const urdf = robots.find((b) => b.id === 'puma560').urdf;
    const numeric = sym.generate(urdf);
    // a symbolic model keeps its parameters and computes its base parameters from them first
    const symbolic = sym.generate(urdf, { symbolic: true });
    for (const [m, whose] of [[numeric, "the URDF's"], [symbolic, "params'"]]) {
      const p = m.stats().chosen.find((c) => c.output === 'P');
      assert.equal(p.inBaseParameters, true, JSON.stringify(p));
      const line = sym.exportModel(m, 'c').split('\n').find((l) => l.includes('Computed through the base parameters'));
      assert.ok(line && line.includes(`(${whose} inertial parameters grouped`) && line.includes('inverse_dynamics'), line);
    }
    numeric.free();
    symbolic.free();
  });
});
