// Issue 10, "must hold": every export called with wrong types (numbers, objects, undefined, Buffers, huge
// strings, Proxies, throwing getters, freed models, ...) a few thousand times in one process, interleaved with
// valid calls; every bad call throws an Error (never a trap), and the valid ones keep giving the same results.
// Run: scripts/build-wasm.sh && node --test tests/node/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { loadPackage, rng, memoryMiB } from './helpers.mjs';

const { mod: sym, instance } = await loadPackage();
const PUMA = sym.bundledRobots()[0].urdf;
const PLANAR = sym.bundledRobots().find((r) => r.id === 'planar2r')?.urdf ?? PUMA;
const CALLS = Number(process.env.SYMDYN_FUZZ_CALLS ?? 4000);

const HUGE = 'x'.repeat(17 << 20); // over the URDF size limit
const BIG = `<robot name="a">${' '.repeat(1 << 20)}`; // 1 MiB, not a URDF

function values(freed, live) {
  const revoked = Proxy.revocable({}, {});
  revoked.revoke();
  const revokedArray = Proxy.revocable([], {});
  revokedArray.revoke();
  return [
    undefined, null, 0, -1, 1.5, NaN, Infinity, -0, 2 ** 53, 10n, true, false, Symbol('s'),
    '', 'x', 'P1', 'H11', 'c', 'reduced', 'developed', 'newton_euler', HUGE, BIG, '<robot/>',
    {}, [], [1, 2, 3], [0, 0, 0, 0, 0, 0], ['P'], ['h'], [null], [Symbol('t')], new Array(1e6),
    Buffer.from(PUMA), new Uint8Array(8), new Float64Array(6), new Float32Array(6), new BigInt64Array(6),
    new DataView(new ArrayBuffer(8)), new ArrayBuffer(8), new Map([['symbolic', true]]), new Date(0), /re/,
    () => {}, () => false, () => { throw new Error('cb'); }, Object.create(null),
    { symbolic: 'yes' }, { maxAddends: -1 }, { maxAddends: 1.5 }, { gravity: [1] }, { develop: 'x' },
    { outputs: ['x'] }, { outputs: [] }, { trig: 1 }, { unknownKey: 1 }, { develop: ['P1', 'Q'] },
    { get symbolic() { throw new Error('getter'); } },
    { get maxAddends() { live.free?.(); return 10; } },
    new Proxy({}, { ownKeys() { throw new Error('trap'); } }),
    new Proxy([1, 2], { get() { throw new Error('trap'); } }),
    new Proxy(live, {}),
    revoked.proxy, revokedArray.proxy,
    Object.create(sym.Model.prototype),
    freed, live,
  ];
}

test(`${CALLS} calls of every export with wrong arguments, interleaved with valid ones`, () => {
  const r = rng(20261215);
  const pick = (a) => a[Math.floor(r(0, a.length))];
  const ref = sym.reduce(sym.generate(PUMA));
  const q = Float64Array.from([0.3, -0.7, 1.1, 0.2, -0.4, 0.9]);
  const tauRef = Array.from(ref.eval(q, q, q).tau);
  const cRef = sym.exportModel(ref, 'c');
  const freed = sym.generate(PLANAR);
  freed.free();
  let live = sym.generate(PLANAR);
  const counts = { returned: 0, TypeError: 0, RangeError: 0, Error: 0 };

  const calls = [
    (a, b, c) => sym.generate(a, b, c),
    (a, b, c) => sym.generate(PLANAR, b, c),
    (a, b, c) => sym.reduce(a, b, c),
    (a) => sym.reduce(live, { develop: 'none' }, a),
    (a, b, c) => sym.exportModel(a, b, c),
    (a, b) => sym.exportModel(live, a, b),
    (a) => sym.exportModel(live, 'c', a),
    (a, b) => live.latex(a, b),
    (a) => live.graphEquations(a),
    (a, b) => live.develop(a, b),
    (a, b, c, d) => live.eval(a, b, c, d),
    (a) => live.eval(a, [0, 0], [0, 0]),
    (a) => sym.Model.prototype.stats.call(a),
    (a) => Object.getOwnPropertyDescriptor(sym.Model.prototype, 'dofNames').get.call(a),
    (a) => sym.Model.prototype.free.call(a),
    () => sym.bundledRobots(),
    () => sym.version(),
  ];

  let pool;
  for (let i = 0; i < CALLS; i++) {
    if (i % 97 === 0) {
      // a valid round trip; the model is replaced now and then (some bad values free it)
      live.free();
      live = sym.generate(PLANAR);
      assert.deepEqual(Array.from(ref.eval(q, q, q).tau), tauRef, `call ${i}: tau changed`);
      pool = values(freed, live);
    }
    const f = pick(calls);
    const args = [pick(pool), pick(pool), pick(pool), pick(pool)];
    try {
      f(...args);
      counts.returned++;
    } catch (e) {
      assert.ok(!(e instanceof WebAssembly.RuntimeError), `call ${i} (${f}) trapped: ${e.message}`);
      assert.ok(e instanceof Error || typeof e === 'string', `call ${i} threw ${String(e)}`);
      if (e instanceof Error) {
        assert.doesNotMatch(e.message, /null pointer|memory access|unreachable|recursive use|panicked|Maximum call stack/, `call ${i} (${f})`);
        assert.ok(e.message.length < 2000, `call ${i}: message of ${e.message.length} characters`);
        counts[e.constructor.name in counts ? e.constructor.name : 'Error']++;
      }
    }
  }
  live.free();
  // the module is whole: same values, same code, a new model works
  assert.deepEqual(Array.from(ref.eval(q, q, q).tau), tauRef);
  assert.equal(sym.exportModel(ref, 'c'), cRef);
  const again = sym.reduce(sym.generate(PUMA));
  assert.deepEqual(Array.from(again.eval(q, q, q).tau), tauRef);
  again.free();
  ref.free();
  assert.ok(counts.TypeError > 0 && counts.RangeError > 0, JSON.stringify(counts));
  assert.ok(memoryMiB(instance) < 512, `memory ${memoryMiB(instance)} MiB`);
  console.log(`fuzz: ${JSON.stringify(counts)}, wasm memory ${memoryMiB(instance).toFixed(0)} MiB`);
});
