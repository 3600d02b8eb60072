// Issue 10: every exported function and method checks its arguments; bad calls throw a TypeError/RangeError/Error
// naming the function and the parameter, and never crash or corrupt the module. One test per reported item.
// Run: scripts/build-wasm.sh && node --test tests/node/
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { pathToFileURL } from 'node:url';
import path from 'node:path';
import { loadPackage, thrown, PKG, ROOT } from './helpers.mjs';

const { mod: sym } = await loadPackage();
const PUMA = sym.bundledRobots()[0].urdf;
const ZERO6 = () => new Float64Array(6);

/** Messages are plain: one "Error:" at most (the name JS prints), no Rust type names, no panics. */
function assertPlain(e, ...patterns) {
  assert.ok(e instanceof Error, `an Error, got ${e}`);
  assert.doesNotMatch(e.message, /Error:|Js[A-Z]\w+Options|struct |invalid type|panicked|unreachable|null pointer|memory access/);
  for (const p of patterns) assert.match(e.message, p);
}

describe('generate: urdfText of the wrong type', () => {
  const cases = [
    ['42', 42, /number 42/],
    ['{}', {}, /an object/],
    ['undefined', undefined, /undefined/],
    ['a Buffer', Buffer.from(PUMA), /Buffer.*toString\("utf8"\)/],
    ['a Uint8Array', new TextEncoder().encode(PUMA), /Uint8Array.*TextDecoder/],
    ['null', null, /null/],
    ['an array', [PUMA], /array/],
    ['a function', () => PUMA, /function/],
    ['a symbol', Symbol('x'), /symbol/],
    ['a bigint', 10n, /bigint/],
  ];
  for (const [what, value, detail] of cases) {
    test(`generate(${what}) is a TypeError naming urdfText`, () => {
      const e = thrown(() => sym.generate(value));
      assert.ok(e instanceof TypeError, `${e}`);
      assertPlain(e, /^generate: urdfText must be a string/, detail);
    });
  }

  test('alternating bad and good calls thousands of times: no crash, right results', () => {
    // the good calls generate the planar 2R (a generate of the PUMA costs ~0.1 s in wasm; the point is the
    // alternation, not the size), every 250th the PUMA
    const PLANAR = sym.bundledRobots().find((b) => b.id === 'planar2r').urdf;
    const q = Float64Array.from([0.1, -0.2, 0.3, -0.4, 0.5, -0.6]);
    const ref = sym.generate(PUMA);
    const tau0 = Array.from(ref.eval(q, q, q).tau);
    ref.free();
    const bad = [42, {}, undefined, Buffer.from('x'), null, [], 1.5, true];
    for (let i = 0; i < 2000; i++) {
      if (i % 250 === 0) {
        const m = sym.generate(PUMA);
        assert.deepEqual(Array.from(m.eval(q, q, q).tau), tau0, `iteration ${i}`);
        m.free();
      } else {
        sym.generate(PLANAR).free();
      }
      assert.throws(() => sym.generate(bad[i % bad.length]), TypeError);
    }
  });

  test('a string longer than a URDF may be is refused before it is copied', () => {
    const e = thrown(() => sym.generate('x'.repeat(17 << 20)));
    assert.ok(e instanceof RangeError, `${e}`);
    assertPlain(e, /^generate: urdfText has \d+ characters/);
  });
});

describe('options', () => {
  test('unknown option keys name the key and list the valid ones', () => {
    const e = thrown(() => sym.generate(PUMA, { symbolc: true }));
    assert.ok(e instanceof TypeError);
    assertPlain(e, /^generate: unknown option "symbolc"/, /did you mean "symbolic"/, /symbolic, maxAddends, gravity, mimic/);
    assertPlain(thrown(() => sym.reduce(sym.generate(PUMA), { unite: true })), /^reduce: unknown option "unite"/, /valid options: trig, develop\)/);
    // identical expressions are always computed once (the graph shares equal nodes): no switch
    assertPlain(thrown(() => sym.reduce(sym.generate(PUMA), { identical: false })), /^reduce: unknown option "identical"/);
    const m = sym.generate(PUMA);
    assertPlain(thrown(() => sym.exportModel(m, 'c', { output: ['P'] })), /^exportModel: unknown option "output"/, /did you mean "outputs"/);
    m.free();
  });

  test('maxAddends: 1.5 is a RangeError, a string a TypeError', () => {
    for (const v of [1.5, 0, -3, NaN, Infinity, 2e6 + 1, 1e9]) {
      const e = thrown(() => sym.generate(PUMA, { maxAddends: v }));
      assert.ok(e instanceof RangeError, `${v}: ${e}`);
      assertPlain(e, /^generate: options\.maxAddends must be an integer from 1 to 2e6/);
    }
    assert.ok(thrown(() => sym.generate(PUMA, { maxAddends: '100' })) instanceof TypeError);
    sym.generate(PUMA, { maxAddends: 1000 }).free();
  });

  test('deadlineMs: a deadline of 0 ms leaves every expression "not developed" with reason "deadline"', () => {
    for (const v of [1.5, -1, NaN, Infinity, 2e12]) {
      const e = thrown(() => sym.generate(PUMA, { deadlineMs: v }));
      assert.ok(e instanceof RangeError, `${v}: ${e}`);
      assertPlain(e, /^generate: options\.deadlineMs must be an integer of milliseconds from 0 to 1e12/);
    }
    assert.ok(thrown(() => sym.generate(PUMA, { deadlineMs: '5' })) instanceof TypeError);
    const m = sym.generate(PUMA, { deadlineMs: 0 });
    const r = sym.reduce(m);
    const ex = r.expressions();
    assert.ok(ex.length > 0 && ex.every((e) => e.status === 'not developed' && e.reason === 'deadline'), JSON.stringify(ex.slice(0, 3)));
    assert.match(ex[0].message, /deadline of 0 ms reached before/);
    assert.deepEqual(r.stats().reductionLimited, []);
    // the recursion stands in: the same torques as the model without a deadline
    const free = sym.generate(PUMA);
    const q = Float64Array.from([0.1, -0.4, 0.7, 0.2, -0.3, 0.5]);
    const a = r.eval(q, q, q).tau, b = free.eval(q, q, q).tau;
    for (let i = 0; i < 6; i++) assert.ok(Math.abs(a[i] - b[i]) <= 1e-9 * Math.max(1, Math.abs(b[i])), `tau ${i}`);
    for (const x of [m, r, free]) x.free();
  });

  test('stats().approximations counts every tolerance, the internal frames included', () => {
    const r = sym.reduce(sym.generate(PUMA));
    const a = r.stats().approximations;
    assert.deepEqual(Object.keys(a).sort(), ['cancelled', 'equated', 'framesRounded', 'framesSnapped', 'gridded', 'rounded', 'snapped']);
    assert.ok(a.framesSnapped > 0, 'the PUMA in internal frames snaps residue of its frame algebra');
    r.free();
  });

  test('wrongly typed options name the key', () => {
    const cases = [
      [{ symbolic: 1 }, /options\.symbolic must be a boolean, got the number 1/],
      [{ mimic: 'yes' }, /options\.mimic must be a boolean/],
      [{ gravity: 'down' }, /options\.gravity must be a Float64Array or an array of numbers/],
      [{ gravity: [0, 0] }, /options\.gravity must have 3 entries/],
      [{ gravity: [0, 0, 'g'] }, /options\.gravity\[2\] must be a number/],
      [{ gravity: [1e308, 1e308, 0] }, /options\.gravity must have a finite length/],
      [5, /options must be an object/],
      [[], /options must be an object/],
      ['symbolic', /options must be an object/],
    ];
    for (const [o, re] of cases) assertPlain(thrown(() => sym.generate(PUMA, o)), /^generate: /, re);
    // undefined values and null options are "not given"
    sym.generate(PUMA, { symbolic: undefined }).free();
    sym.generate(PUMA, null).free();
    sym.generate(PUMA, { gravity: new Float64Array([0, 0, -9.81]) }).free();
  });

  test('reduce options are checked', () => {
    const m = sym.generate(PUMA);
    const cases = [
      [{ trig: 'no' }, TypeError, /options\.trig must be a boolean/],
      [{ develop: 'some' }, RangeError, /options\.develop must be one of "none", "default", "all"/],
      [{ develop: 3 }, TypeError, /options\.develop must be "none", "default", "all" or an array/],
      [{ develop: ['P1', 'Q7'] }, RangeError, /options\.develop\[1\] is "Q7", which names no output/],
      [{ develop: ['P', 'H11'] }, RangeError, /mixes output names/],
      [{ develop: [1] }, TypeError, /options\.develop\[0\] must be a string/],
    ];
    for (const [o, type, re] of cases) {
      const e = thrown(() => sym.reduce(m, o));
      assert.ok(e instanceof type, `${JSON.stringify(o)}: ${e}`);
      assertPlain(e, /^reduce: /, re);
    }
    const r = sym.reduce(m, { develop: ['H11', 'hG2'] });
    assert.deepEqual(r.expressions().filter((e) => e.status === 'developed').map((e) => e.name).sort(), ['H11', 'hG2']);
    r.free();
    m.free();
  });

  test('onProgress: 5 is a TypeError', () => {
    const m = sym.generate(PUMA);
    for (const [what, f] of [
      ['generate', () => sym.generate(PUMA, {}, 5)],
      ['reduce', () => sym.reduce(m, {}, 5)],
      ['Model.develop', () => m.develop('H11', 5)],
    ]) {
      const e = thrown(f);
      assert.ok(e instanceof TypeError, `${what}: ${e}`);
      assertPlain(e, new RegExp(`^${what}: onProgress must be a function, got the number 5`));
    }
    m.free();
  });
});

describe('progress callbacks cancel', () => {
  test('an exception thrown in onProgress aborts generate, reduce and develop and propagates unchanged', () => {
    class Stop extends Error {}
    const stop = new Stop('user stopped');
    assert.equal(thrown(() => sym.generate(PUMA, {}, () => { throw stop; })), stop);
    const m = sym.generate(PUMA);
    let calls = 0;
    const e = thrown(() => sym.reduce(m, {}, () => { if (++calls === 3) throw stop; }));
    assert.equal(e, stop);
    assert.equal(calls, 3, 'no report after the throw');
    assert.equal(thrown(() => m.develop('P1', () => { throw stop; })), stop);
    // a thrown non-Error value propagates as well
    assert.equal(thrown(() => sym.generate(PUMA, {}, () => { throw 'plain'; })), 'plain');
    // the model is still usable, and P1 can be developed afterwards
    assert.equal(m.develop('P1').status, 'developed');
    m.free();
  });

  test('a RuntimeError thrown by onProgress is the caller\'s, not a trap: the module stays usable', () => {
    const mine = new WebAssembly.RuntimeError('thrown by the callback');
    assert.equal(thrown(() => sym.generate(PUMA, {}, () => { throw mine; })), mine);
    const m = sym.generate(PUMA);
    assert.equal(m.dofNames.length, 6);
    m.free();
  });

  test('returning false cancels with an Error that says so', () => {
    assertPlain(thrown(() => sym.generate(PUMA, {}, () => false)), /^generate: cancelled \(onProgress returned false\)/);
    const m = sym.generate(PUMA);
    assertPlain(thrown(() => sym.reduce(m, {}, () => false)), /^reduce: cancelled/);
    // returning anything else (undefined, true, 0) goes on
    sym.reduce(m, {}, () => 0).free();
    m.free();
  });

  test('a progress callback may free models, and may not develop the model it is reducing', () => {
    const m = sym.generate(PUMA);
    let inner;
    const r = sym.reduce(m, {}, () => {
      if (!inner) inner = thrown(() => m.develop('H11'));
      m.free(); // while reduce still uses it: released when reduce returns
    });
    assertPlain(inner, /^Model\.develop: the model is in use by a call that has not returned/);
    assert.equal(r.reduced, true);
    assertPlain(thrown(() => m.stats()), /model was freed/);
    const d = sym.generate(PUMA);
    let during;
    d.develop('P1', () => {
      during ??= thrown(() => d.stats());
    });
    assertPlain(during, /^Model\.stats: the model is being changed by its develop\(\) call/);
    d.free();
    // the module is fine afterwards
    assert.ok(sym.exportModel(r, 'c').length > 1000);
    r.free();
  });
});

describe('free', () => {
  test('a second free() is a no-op; any use after free says "model was freed"', () => {
    const m = sym.generate(PUMA);
    m.free();
    m.free();
    m[Symbol.dispose]?.();
    const uses = {
      'Model.stats': () => m.stats(),
      'Model.expressions': () => m.expressions(),
      'Model.dofNames': () => m.dofNames,
      'Model.robotName': () => m.robotName,
      'Model.latex': () => m.latex('H11', 'developed'),
      'Model.develop': () => m.develop('H11'),
      'Model.eval': () => m.eval(ZERO6(), ZERO6(), ZERO6()),
      'Model.tree': () => m.tree(),
      reduce: () => sym.reduce(m),
      exportModel: () => sym.exportModel(m, 'c'),
    };
    for (const [fn, use] of Object.entries(uses)) {
      const e = thrown(use);
      assertPlain(e, new RegExp(`^${fn.replace('.', '\\.')}: model was freed`));
    }
  });

  test('something else than a Model where one belongs is a TypeError', () => {
    for (const v of [42, {}, undefined, null, 'model']) {
      assertPlain(thrown(() => sym.reduce(v)), /^reduce: model must be a Model/);
      assertPlain(thrown(() => sym.exportModel(v, 'c')), /^exportModel: model must be a Model/);
    }
    const m = sym.generate(PUMA);
    assertPlain(thrown(() => m.stats.call({})), /^Model\.stats: this must be a Model/);
    m.free();
  });
});

describe('exportModel', () => {
  const FUNCS = {
    P: 'inverse_dynamics',
    H: 'inertia_matrix',
    hG: 'gravity',
    n: 'coriolis',
    C: 'christoffel',
    h: 'nonlinear_effects',
  };
  const m = sym.generate(PUMA);
  for (const [out, fn] of Object.entries(FUNCS)) {
    test(`outputs ['${out}'] exports ${fn} alone`, () => {
      const c = sym.exportModel(m, 'c', { outputs: [out] });
      const defined = [...c.matchAll(/^void (\w+)\(/gm)].map((x) => x[1].replace(/^puma560_/, ''));
      assert.deepEqual(defined, [fn]);
    });
  }
  test('output names are exact (HG, N, x are errors) and the list is not empty', () => {
    for (const bad of ['HG', 'N', 'x', 'hg']) {
      const e = thrown(() => sym.exportModel(m, 'c', { outputs: [bad] }));
      assert.ok(e instanceof RangeError, `${bad}: ${e}`);
      assertPlain(e, /^exportModel: options\.outputs\[0\] must be one of "P", "H", "hG", "n", "C", "h"/);
    }
    assert.ok(thrown(() => sym.exportModel(m, 'c', { outputs: [] })) instanceof RangeError);
    assert.ok(thrown(() => sym.exportModel(m, 'c', { outputs: 'P' })) instanceof TypeError);
  });
  test('targets are checked: unknown (RangeError), wrong type (TypeError), missing', () => {
    assertPlain(thrown(() => sym.exportModel(m, 'cobol')), /^exportModel: target must be one of "latex", "c"/);
    assert.ok(thrown(() => sym.exportModel(m, 'cobol')) instanceof RangeError);
    assert.ok(thrown(() => sym.exportModel(m, 42)) instanceof TypeError);
    assert.ok(thrown(() => sym.exportModel(m)) instanceof TypeError);
  });
});

describe('Model methods', () => {
  test("expressions(outputs) lists the derivative entries; bad outputs and names are refused, naming them", () => {
    const PLANAR = sym.bundledRobots().find((b) => b.id === 'planar2r').urdf;
    const m = sym.generate(PLANAR);
    assert.equal(m.expressions().filter((e) => e.kind.startsWith('dP')).length, 0, 'not listed unless asked for');
    const listed = m.expressions(['dP']).filter((e) => e.kind.startsWith('dP'));
    assert.deepEqual(listed.map((e) => e.name), ['dP1/dq1', 'dP1/dq2', 'dP2/dq1', 'dP2/dq2', 'dP1/ddq1', 'dP1/ddq2', 'dP2/ddq1', 'dP2/ddq2']);
    assert.ok(listed.every((e) => e.status === 'pending'));
    assert.equal(listed[5].latexName, '\\frac{\\partial P_{1}}{\\partial \\dot{q}_{2}}');
    const e1 = thrown(() => m.expressions('dP'));
    assert.ok(e1 instanceof TypeError, `${e1}`);
    assertPlain(e1, /^Model\.expressions: outputs must be an array of output names/);
    const e2 = thrown(() => m.expressions(['dQ']));
    assert.ok(e2 instanceof RangeError, `${e2}`);
    assertPlain(e2, /^Model\.expressions: outputs\[0\] is "dQ", which names no output/);
    const e3 = thrown(() => m.develop('dP1/dq3'));
    assert.ok(e3 instanceof RangeError, `${e3}`);
    assertPlain(e3, /no expression named "dP1\/dq3"/, /dP1\/dq2/);
    // dP2/dq'1 = 2 m2 l1 lc2 sin(q2) q1' (robots/planar2r.urdf: m2 0.8, l1 0.5, lc2 0.2), one addend
    const info = m.develop('dP2/ddq1');
    assert.equal(info.developed.addends, 1);
    assert.match(m.latex('dP2/ddq1', 'developed'), /^\\frac\{\\partial P_\{2\}\}\{\\partial \\dot\{q\}_\{1\}\} = 0\.16 s_\{2\} \\dot\{q\}_\{1\}$/);
    m.free();
  });

  test("latex('P1', 'reduced') on an unreduced model says to reduce first", () => {
    const m = sym.generate(PUMA);
    m.develop('P1');
    const e = thrown(() => m.latex('P1', 'reduced'));
    assertPlain(e, /^Model\.latex: this model is not reduced/, /call reduce\(model\) first/);
    assert.match(m.latex('P1', 'developed'), /P_\{1\}/);
    assertPlain(thrown(() => m.latex('P2', 'developed')), /P2 is not developed yet: call model\.develop\("P2"\) first/);
    assertPlain(thrown(() => m.graphEquations('reduced')), /not reduced/);
    const r = sym.reduce(m);
    assert.match(r.latex('P1', 'reduced'), /P_\{1\}/);
    r.free();
    m.free();
  });

  test('generate: a name option outside its set is a RangeError, not a string a TypeError', () => {
    const cases = [
      [{ frames: 'bogus' }, RangeError, /^generate: options\.frames must be "auto", "internal" or "urdf", got the string "bogus"/],
      [{ frames: 1 }, TypeError, /^generate: options\.frames must be a string \("auto", "internal" or "urdf"\), got the number 1/],
      [{ grouping: 'ranks' }, RangeError, /^generate: options\.grouping must be "rules" or "rank", got the string "ranks"/],
      [{ grouping: null }, TypeError, /^generate: options\.grouping must be a string/],
    ];
    for (const [options, type, re] of cases) {
      const e = thrown(() => sym.generate(PUMA, options));
      assert.ok(e instanceof type, `${JSON.stringify(options)}: ${e}`);
      assertPlain(e, re);
    }
  });

  test('string arguments from closed sets, and names of expressions, are checked', () => {
    const m = sym.generate(PUMA);
    const cases = [
      [() => m.latex('H11', 'reduce'), RangeError, /^Model\.latex: form must be one of "developed", "reduced", got the string "reduce" \(did you mean "reduced"\?\)/],
      [() => m.latex('H11'), TypeError, /^Model\.latex: form must be one of/],
      [() => m.latex(11, 'developed'), TypeError, /^Model\.latex: name must be a string/],
      [() => m.latex('H21', 'developed'), RangeError, /^Model\.latex: no expression named "H21" in this 6-DOF model/],
      [() => m.develop('P7'), RangeError, /^Model\.develop: no expression named "P7"/],
      [() => m.graphEquations('newton'), RangeError, /^Model\.graphEquations: which must be one of "newton_euler", "reduced"/],
      [() => m.graphEquations(), TypeError, /^Model\.graphEquations: which must be one of/],
    ];
    for (const [f, type, re] of cases) {
      const e = thrown(f);
      assert.ok(e instanceof type, `${f}: ${e}`);
      assertPlain(e, re);
    }
    m.free();
  });

  test('eval checks its vectors', () => {
    const m = sym.generate(PUMA);
    const z = ZERO6();
    const cases = [
      [() => m.eval(1, z, z), TypeError, /^Model\.eval: q must be a Float64Array or an array of numbers, got the number 1/],
      [() => m.eval(z, 'x', z), TypeError, /^Model\.eval: dq must be/],
      [() => m.eval(z, z, [0, 0, 0, 0, 0, '1']), TypeError, /^Model\.eval: ddq\[5\] must be a number/],
      [() => m.eval([1], z, z), RangeError, /^Model\.eval: q has 1 entry; the model has 6 DOF/],
      [() => m.eval(z, z, Float64Array.of(0, 0, 0, 0, 0, NaN)), RangeError, /^Model\.eval: ddq\[5\] must be a finite number, got NaN/],
      [() => m.eval(z, z, z, [1]), RangeError, /^Model\.eval: params has 1 entry; the model has 0 parameters/],
      [() => m.eval(), TypeError, /^Model\.eval: q must be/],
      [() => m.eval(new Float32Array(6), z, z), TypeError, /^Model\.eval: q must be a Float64Array or an array of numbers, got a Float32Array \(single precision: pass a Float64Array or an array\)/],
      [() => m.eval(z, new Int32Array(6), z), TypeError, /^Model\.eval: dq must be a Float64Array or an array of numbers, got an Int32Array$/],
      [() => m.eval(z, z, z, new Float32Array(0)), TypeError, /^Model\.eval: params must be a Float64Array/],
    ];
    for (const [f, type, re] of cases) {
      const e = thrown(f);
      assert.ok(e instanceof type, `${f}: ${e}`);
      assertPlain(e, re);
    }
    assert.equal(m.eval([0, 0, 0, 0, 0, 0], z, z).tau.length, 6, 'plain arrays work');
    assert.equal(m.eval(z, z, z, null).tau.length, 6, 'null params work');
    class F64 extends Float64Array {}
    assert.equal(m.eval(new F64(6), z, z).tau.length, 6, 'a subclass of Float64Array works');
    m.free();
  });
});

describe('loading', () => {
  function runScript(code) {
    return execFileSync(process.execPath, ['--input-type=module', '-e', code], { encoding: 'utf8', timeout: 120000 });
  }
  const browserEntry = pathToFileURL(path.join(PKG, 'symdyn.js')).href;

  test('the browser entry before init() says to call init()', () => {
    const out = runScript(`import { generate, bundledRobots } from ${JSON.stringify(browserEntry)};
try { bundledRobots(); } catch (e) { console.log(e.constructor.name + ': ' + e.message); }`);
    assert.match(out, /^Error: bundledRobots: the WebAssembly module is not loaded: call `await init\(\)`/);
  });

  test('await init() and initSync() without arguments work in Node with the browser entry too', () => {
    const out = runScript(`import init, { initSync, bundledRobots } from ${JSON.stringify(browserEntry)};
const a = await init();
const b = initSync();
console.log(a === b, a.memory instanceof WebAssembly.Memory, bundledRobots()[0].id);`);
    assert.equal(out.trim(), 'true true puma560');
  });
});

test('a floating base quaternion off norm 1 is a RangeError (its norm not overflowing); a core message names its function once', async () => {
  const m = sym.generate(PUMA, { floatingBase: true });
  const [nq, nv] = [m.configNames.length, m.dofNames.length];
  const zero = () => new Float64Array(nv);
  const q = new Float64Array(nq);
  q[6] = 2; // w
  let e = thrown(() => m.eval(q, zero(), zero()));
  assert.ok(e instanceof RangeError, `${e}`);
  assertPlain(e, /^Model\.eval: the base quaternion \(x y z w: q\[3\.\.7\]/, /has norm 2e0, not 1/);
  q[6] = 1e200;
  q[3] = 1e200;
  e = thrown(() => m.eval(q, zero(), zero()));
  assert.ok(e instanceof RangeError, `${e}`);
  assertPlain(e, /has norm 1\.41421356\d*e200, not 1/);
  q[3] = 0;
  q[6] = 1;
  assert.ok(Number.isFinite(m.eval(q, zero(), zero()).tau[0]), 'a unit quaternion evaluates');
  m.free();
  const { readFile } = await import('node:fs/promises');
  const loop = sym.generate(await readFile(path.join(ROOT, 'tests/data/loops/fourbar.urdf'), 'utf8'));
  e = thrown(() => sym.identify(loop, {}));
  assertPlain(e, /^identify: identification is for open chains/);
  assert.doesNotMatch(e.message, /identify: identify:/);
  loop.free();
});
