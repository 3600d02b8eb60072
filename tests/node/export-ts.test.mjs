// The TypeScript that exportModel writes type-checks under `tsc --strict --noUncheckedIndexedAccess` (a tree, a
// closed chain, the regressors Y and Yb, symbolic models, a floating base), and once compiled computes what the
// exported JavaScript computes.
// Needs: scripts/build-wasm.sh done, `npm ci` (typescript).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, writeFileSync, rmSync, readFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { execFileSync } from 'node:child_process';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { ROOT, loadPackage, rng, randomVec, compareVec, skipUnless } from './helpers.mjs';

const { mod: sym } = await loadPackage();
const TSC = path.join(ROOT, 'node_modules', 'typescript', 'bin', 'tsc');
const read = (p) => readFileSync(path.join(ROOT, p), 'utf8');

// name -> [make the model, exportModel options]
const CASES = {
  tree: [() => sym.reduce(sym.generate(read('robots/puma560.urdf'))), undefined],
  closed_chain: [() => sym.generate(read('tests/data/loops/fourbar.urdf')), undefined],
  spatial_chain: [() => sym.generate(read('tests/data/loops/delta.urdf')), undefined],
  regressors: [() => sym.generate(read('robots/puma560.urdf')), { outputs: ['Y', 'Yb'] }],
  motion: [() => sym.generate(read('robots/puma560.urdf')), { outputs: ['dP', 'FD'] }],
  closed_motion: [() => sym.generate(read('tests/data/loops/fourbar.urdf')), { outputs: ['dP', 'FD'] }],
  symbolic: [() => sym.reduce(sym.generate(read('robots/planar2r.urdf'), { symbolic: true })), undefined],
  symbolic_internal: [() => sym.generate(read('robots/stanford.urdf'), { symbolic: true, frames: 'internal', internalParameters: true }), undefined],
  // a free-flyer: q is the base's position and unit quaternion, then the joints (one entry more than dq)
  floating: [() => sym.generate(read('tests/data/reference/urdf/solo12.urdf'), { floatingBase: true }),
    { outputs: ['P', 'H', 'hG', 'n', 'h', 'Ag', 'dP', 'FD'] }],
};

let dir;
const shapes = {}; // name -> { dof, nparams }

before(() => {
  dir = mkdtempSync(path.join(tmpdir(), 'symdyn-export-ts-'));
  writeFileSync(path.join(dir, 'package.json'), '{ "type": "module" }\n');
  for (const [name, [make, options]] of Object.entries(CASES)) {
    const m = make();
    try {
      writeFileSync(path.join(dir, `${name}.ts`), sym.exportModel(m, 'ts', options));
      writeFileSync(path.join(dir, `${name}.mjs`), sym.exportModel(m, 'js', options));
      shapes[name] = { dof: m.dofNames.length, nparams: m.parameterNames().length, floating: !!m.floatingBase };
    } finally {
      m.free();
    }
  }
});

after(() => {
  if (dir) rmSync(dir, { recursive: true, force: true });
});

test('the exported TypeScript checks under tsc --strict --noUncheckedIndexedAccess and computes what the JavaScript does',
  { skip: skipUnless(!existsSync(TSC) && 'typescript not installed (npm ci)'), timeout: 300000 }, async () => {
    const files = Object.keys(CASES).map((n) => `${n}.ts`);
    try {
      // tsc --strict --noUncheckedIndexedAccess, emitting only when it found nothing (no lib but the language's)
      writeFileSync(path.join(dir, 'tsconfig.json'), JSON.stringify({
        compilerOptions: { strict: true, noUncheckedIndexedAccess: true, noEmitOnError: true, target: 'es2022', module: 'es2022',
          lib: ['es2022'], types: [], outDir: 'out' },
        files,
      }));
      execFileSync(process.execPath, [TSC, '-p', dir], { cwd: dir, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'], timeout: 280000 });
    } catch (e) {
      assert.fail(`tsc rejected the exported TypeScript:\n${(e.stdout ?? '').split('\n').slice(0, 30).join('\n')}${e.stderr ?? ''}`);
    }
    const r = rng(5);
    for (const name of Object.keys(CASES)) {
      const js = await import(pathToFileURL(path.join(dir, `${name}.mjs`)).href);
      const ts = await import(pathToFileURL(path.join(dir, 'out', `${name}.js`)).href);
      assert.deepEqual(Object.keys(ts).sort(), Object.keys(js).sort(), `${name}: the same exports`);
      const { dof, nparams, floating } = shapes[name];
      // a floating base's configuration: position, a unit quaternion (x y z w), the joints
      const configuration = () => {
        const q = randomVec(r, dof + 1, -2, 2);
        const norm = Math.hypot(q[3], q[4], q[5], q[6]);
        for (let k = 3; k < 7; k++) q[k] /= norm;
        return q;
      };
      assert.equal(js.NPARAMS ?? 0, nparams, `${name}: NPARAMS`);
      const text = readFileSync(path.join(dir, `${name}.mjs`), 'utf8');
      let called = 0;
      for (const [, fn, params] of text.matchAll(/^export function (\w+)\(([^)]*)\)/gm)) {
        const args = params.split(',').map((p) => p.trim()).map((p) => {
          if (p === 'params') return randomVec(r, js.NPARAMS, 0.1, 2);
          assert.ok(['q', 'dq', 'ddq', 'tau'].includes(p), `${name}.${fn}: unexpected parameter ${p}`);
          return p === 'q' && floating ? configuration() : randomVec(r, dof, -2, 2);
        });
        const a = js[fn](...args);
        const b = ts[fn](...args);
        // a Float64Array, or an object of them (closed_inverse_dynamics, inverse_dynamics_derivatives)
        const parts = (v) => (v instanceof Float64Array ? [v] : Object.values(v));
        for (const v of [a, b]) assert.ok(parts(v).every((x) => x instanceof Float64Array), `${name}.${fn} returns Float64Arrays`);
        const flat = (v) => parts(v).flatMap((x) => Array.from(x));
        assert.ok(flat(a).length > 0 && flat(a).every(Number.isFinite), `${name}.${fn} returns finite numbers`);
        assert.equal(compareVec(flat(b), flat(a), 1e-12), null, `${name}.${fn}: TypeScript and JavaScript differ`);
        called++;
      }
      assert.ok(called >= 2, `${name}: ${called} functions compared`);
      if (name.includes('chain')) assert.equal(typeof ts.closed_inverse_dynamics, 'function', `${name}: the closed-chain inverse dynamics`);
      if (name === 'regressors') assert.ok(Object.keys(ts).length >= 2, 'Y and Yb exported');
      if (name === 'floating') assert.ok(called >= 8, `floating: ${called} functions compared`);
    }
  });
