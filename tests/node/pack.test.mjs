// Issue 10: the package as a user gets it. `npm pack` of pkg/, installed (offline) into a scratch ESM project:
//   - Node: `import { generate } from 'symdyn'` with no init call; `await init()` and `initSync()` also work;
//     `require('symdyn')` too;
//   - TypeScript 5 `--strict` compiles typical usage (and rejects misuse) under moduleResolution nodenext and
//     bundler;
//   - the README's esbuild recipe (browser platform, `--loader:.wasm=file`) runs in headless Chromium, the page
//     outside the bundle's folder.
// Needs: scripts/build-wasm.sh done, `npm ci` (typescript, esbuild, playwright-core); Chromium for the last test.
// Run: node --test tests/node/
import { test, describe, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, writeFileSync, rmSync, existsSync, readFileSync, readdirSync, mkdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { execFileSync } from 'node:child_process';
import path from 'node:path';
import { ROOT, PKG, loadPackage, compareVec, skipUnless } from './helpers.mjs';

const { mod: sym } = await loadPackage();
const NPM = process.platform === 'win32' ? 'npm.cmd' : 'npm';
const BIN = path.join(ROOT, 'node_modules', '.bin');
const CHROMIUM = process.env.SYMDYN_CHROMIUM ?? '/usr/bin/chromium';
const Q = [0.3, -0.7, 1.1, 0.2, -0.4, 0.9];

let dir;
let tarball;
let packed;

function run(cmd, args, opts = {}) {
  try {
    return execFileSync(cmd, args, { cwd: dir, encoding: 'utf8', timeout: 300000, stdio: ['ignore', 'pipe', 'pipe'], ...opts });
  } catch (e) {
    throw new Error(`${cmd} ${args.join(' ')} failed (exit ${e.status}):\n${e.stdout ?? ''}\n${e.stderr ?? ''}`);
  }
}

before(() => {
  dir = mkdtempSync(path.join(tmpdir(), 'symdyn-pack-'));
  const out = run(NPM, ['pack', PKG, '--json', '--pack-destination', dir], { env: { ...process.env, npm_config_loglevel: 'error' } });
  packed = JSON.parse(out)[0];
  tarball = path.join(dir, packed.filename);
  writeFileSync(path.join(dir, 'package.json'), JSON.stringify({ name: 'scratch', private: true, type: 'module', dependencies: { symdyn: `file:./${packed.filename}` } }, null, 2));
  run(NPM, ['install', '--offline', '--no-audit', '--no-fund', '--loglevel=error']);
});

after(() => {
  if (dir) rmSync(dir, { recursive: true, force: true });
});

describe('npm pack', () => {
  test('the tarball holds the package files, README and licences, nothing else', () => {
    assert.ok(existsSync(tarball));
    const files = packed.files.map((f) => f.path).sort();
    assert.deepEqual(files, ['LICENSE-APACHE', 'LICENSE-MIT', 'README.md', 'package.json', 'symdyn.d.ts', 'symdyn.js', 'symdyn.node.js',
      'symdyn_bg.wasm', 'symdyn_bg.wasm.d.ts', 'symdyn_glue.js'].sort());
    const wasm = packed.files.find((f) => f.path === 'symdyn_bg.wasm');
    console.log(`tarball ${packed.filename}: ${(packed.size / 1024).toFixed(0)} KiB packed, ${(packed.unpackedSize / 1024).toFixed(0)} KiB unpacked; symdyn_bg.wasm ${(wasm.size / 1024).toFixed(0)} KiB`);
  });
});

describe('Node, from the installed tarball', () => {
  test("`import { generate } from 'symdyn'` works with no init call", () => {
    writeFileSync(path.join(dir, 'plain.mjs'), `import { generate, reduce, exportModel, bundledRobots, version } from 'symdyn';
const m = generate(bundledRobots()[0].urdf);
const r = reduce(m);
const c = exportModel(r, 'c');
const tau = Array.from(r.eval(${JSON.stringify(Q)}, ${JSON.stringify(Q)}, ${JSON.stringify(Q)}).tau);
console.log(JSON.stringify({ version: version(), dofs: r.dofNames, c: c.length, tau }));
m.free(); r.free();
`);
    const res = JSON.parse(run(process.execPath, ['plain.mjs']).trim());
    assert.equal(res.version, sym.version());
    assert.equal(res.dofs.length, 6);
    assert.ok(res.c > 1000);
    const m = sym.generate(sym.bundledRobots()[0].urdf);
    assert.equal(compareVec(res.tau, m.eval(Q, Q, Q).tau, 1e-12), null);
    m.free();
  });

  test('`await init()` and `initSync()` work in Node too (and return the instance with its memory)', () => {
    writeFileSync(path.join(dir, 'init.mjs'), `import init, { initSync, generate, bundledRobots } from 'symdyn';
const a = await init();
const b = initSync();
const m = generate(bundledRobots()[0].urdf);
console.log(JSON.stringify({ same: a === b, memory: a.memory instanceof WebAssembly.Memory, bytes: a.memory.buffer.byteLength, dofs: m.dofNames.length }));
`);
    const res = JSON.parse(run(process.execPath, ['init.mjs']).trim());
    assert.deepEqual({ ...res, bytes: res.bytes > 0 }, { same: true, memory: true, bytes: true, dofs: 6 });
  });

  test("CommonJS: `require('symdyn')` works with no init call (the Node versions engines.node claims)", () => {
    writeFileSync(path.join(dir, 'plain.cjs'), `const { generate, bundledRobots, version } = require('symdyn');
const m = generate(bundledRobots()[0].urdf);
console.log(JSON.stringify({ version: version(), dofs: m.dofNames.length }));
m.free();
`);
    const res = JSON.parse(run(process.execPath, ['plain.cjs']).trim());
    assert.deepEqual(res, { version: sym.version(), dofs: 6 });
    const installed = JSON.parse(readFileSync(path.join(dir, 'node_modules', 'symdyn', 'package.json'), 'utf8'));
    assert.equal(installed.engines.node, '^20.19.0 || >=22.12.0');
    const [major, minor] = process.versions.node.split('.').map(Number);
    assert.ok((major === 20 && minor >= 19) || (major === 22 && minor >= 12) || major > 22, `this Node (${process.version}) is one engines.node covers`);
  });

  test('the browser entry is reachable as symdyn/symdyn.js and the wasm as symdyn/symdyn_bg.wasm', () => {
    writeFileSync(path.join(dir, 'resolve.mjs'), `console.log(JSON.stringify([import.meta.resolve('symdyn'), import.meta.resolve('symdyn/symdyn.js'), import.meta.resolve('symdyn/symdyn_bg.wasm')]));`);
    const [node, browser, wasm] = JSON.parse(run(process.execPath, ['resolve.mjs']).trim());
    assert.match(node, /symdyn\.node\.js$/);
    assert.match(browser, /symdyn\/symdyn\.js$/);
    assert.match(wasm, /symdyn_bg\.wasm$/);
  });
});

const USAGE_TS = `import init, { initSync, generate, reduce, exportModel, bundledRobots, version, Model } from 'symdyn';
import wasmUrl from 'symdyn/symdyn_bg.wasm';
import type { GenerateOptions, ReduceOptions, ExprInfo, Stats, EvalResult, Progress, Target, OutputName, RobotTree, InitOutput } from 'symdyn';

declare const urdf: string;

export async function usage(): Promise<string> {
  const url: string = wasmUrl;
  const instance: InitOutput = await init({ module_or_path: url });
  const bytes: number = instance.memory.buffer.byteLength + initSync().memory.buffer.byteLength;
  const m: Model = generate(urdf);
  const opts: GenerateOptions = { symbolic: true, maxAddends: 10000, gravity: [0, 0, -9.81], mimic: false };
  const m2 = generate(urdf, opts, (p: Progress) => p.done < p.total);
  const m3 = generate(urdf, undefined, () => {});
  const r = reduce(m);
  const ro: ReduceOptions = { trig: false, develop: ['P', 'h'] };
  const r2 = reduce(m2, ro, (p) => { if (p.phase === 'stop') return false; });
  const r3 = reduce(m3, { develop: 'none' });
  const c: string = exportModel(r, 'c');
  const outputs: OutputName[] = ['P', 'H', 'hG', 'n', 'C', 'h'];
  const targets: Target[] = ['latex', 'c', 'c-header', 'rust', 'js', 'ts', 'python', 'numpy', 'matlab'];
  const h: string = exportModel(r, targets[1], { outputs });
  const ex: ExprInfo[] = r.expressions();
  const addends: number = ex.map((e) => e.reduced?.addends ?? e.developed?.addends ?? 0).reduce((a, b) => a + b, 0);
  const status: 'developed' | 'not developed' | 'pending' = ex[0].status;
  const info: ExprInfo = m.develop('H11', (p) => { void p.phase; });
  const tex: string = r.latex('H11', 'developed') + r.latex('H11', 'reduced');
  const eqs = r.graphEquations('newton_euler').concat(r.graphEquations('reduced'));
  const st: Stats = r.stats();
  const nle = st.chosen.find((x) => x.output === 'h');
  const e: EvalResult = r.eval(new Float64Array(6), [0, 0, 0, 0, 0, 0], new Float64Array(6));
  const e2: EvalResult = r.eval(new Float64Array(6), new Float64Array(6), new Float64Array(6), r.parameterValues());
  const tree: RobotTree = r.tree();
  const kinds: ('revolute' | 'continuous' | 'prismatic' | 'fixed' | 'floating')[] = tree.joints.map((j) => j.kind);
  const robots = bundledRobots().map((b) => b.id + b.name + b.urdf.length);
  const flags: boolean[] = [r.reduced, r.symbolic];
  const names: string[] = [...r.dofNames, ...r.parameterNames(), r.robotName, r.fileStem, version()];
  for (const x of [m, m2, m3, r, r2, r3]) x.free();

  // misuse the types reject
  // @ts-expect-error unknown target
  exportModel(r, 'cobol');
  // @ts-expect-error unknown output
  exportModel(r, 'c', { outputs: ['x'] });
  // @ts-expect-error unknown option key
  generate(urdf, { symbolc: true });
  // @ts-expect-error maxAddends is a number
  generate(urdf, { maxAddends: '1000' });
  // @ts-expect-error onProgress is a function
  generate(urdf, {}, 5);
  // @ts-expect-error form is "developed" or "reduced"
  r.latex('H11', 'reducd');
  // @ts-expect-error which graph
  r.graphEquations('newton');
  // @ts-expect-error develop: none, default, all or names
  reduce(m, { develop: 'some' });
  // @ts-expect-error no start()
  import('symdyn').then((s) => s.start());
  // @ts-expect-error reduced may be undefined
  const n: number = ex[0].reduced.addends;

  return [c, h, tex, String(addends), status, info.name, String(eqs.length), String(nle?.form), String(e.tau[0] + e2.M[0]),
    kinds.join(), robots.join(), String(flags), names.join(), String(bytes), String(n)].join('\\n');
}
`;

describe('TypeScript 5 --strict', () => {
  // a web project (lib dom), a bundler project, a Node project (@types/node, no dom) and bare ES2022
  const configs = {
    'nodenext, lib dom': { module: 'nodenext', moduleResolution: 'nodenext', lib: ['es2022', 'dom'], types: [] },
    'bundler, lib dom': { module: 'esnext', moduleResolution: 'bundler', lib: ['es2022', 'dom'], types: [] },
    'nodenext, @types/node without dom': { module: 'nodenext', moduleResolution: 'nodenext', lib: ['es2022'], types: ['node'], typeRoots: [path.join(ROOT, 'node_modules', '@types')] },
    'bundler, bare es2022': { module: 'esnext', moduleResolution: 'bundler', lib: ['es2022'], types: [] },
  };
  for (const [name, options] of Object.entries(configs)) {
    test(`typical usage compiles and misuse is rejected (${name})`, { skip: skipUnless(!existsSync(path.join(BIN, 'tsc')) && 'typescript not installed (npm ci)') }, () => {
      const sub = path.join(dir, `ts-${name.replace(/\W+/g, "-")}`);
      mkdirSync(sub, { recursive: true });
      writeFileSync(path.join(sub, 'usage.ts'), USAGE_TS);
      writeFileSync(path.join(sub, 'tsconfig.json'), JSON.stringify({
        compilerOptions: { target: 'es2022', strict: true, noEmit: true, skipLibCheck: false, ...options },
        files: ['usage.ts'],
      }, null, 2));
      run(process.execPath, [path.join(ROOT, 'node_modules', 'typescript', 'bin', 'tsc'), '-p', sub, '--noEmit', '--strict']);
    });
  }
});

describe('esbuild bundle in Chromium', () => {
  const skip = skipUnless(!existsSync(path.join(BIN, 'esbuild')) ? 'esbuild not installed (npm ci)' : !existsSync(CHROMIUM) && `no Chromium at ${CHROMIUM}`);
  test("the README's esbuild recipe: a browser bundle (--loader:.wasm=file) in dist/, the page outside it, computes the same tau", { skip, timeout: 240000 }, async () => {
    // the recipe as the package's README writes it
    const readme = readFileSync(path.join(PKG, 'README.md'), 'utf8');
    const recipe = readme.match(/```js\n\s*(import init, \{ generate \} from 'symdyn';\n\s*import wasmUrl from 'symdyn\/symdyn_bg\.wasm';[^`]*?)```/)?.[1];
    assert.ok(recipe, 'README.md has the esbuild recipe');
    const command = readme.match(/`(esbuild app\.js [^`]*)`/)?.[1];
    assert.ok(command, 'README.md has the esbuild command');
    const web = path.join(dir, 'web');
    mkdirSync(web, { recursive: true });
    writeFileSync(path.join(dir, 'app.js'), `${recipe.replace(/^\s+/gm, '')}
import { reduce, exportModel, bundledRobots } from 'symdyn';
try {
  const m = generate(bundledRobots()[0].urdf);
  const r = reduce(m);
  let bad = '';
  try { generate(42); } catch (e) { bad = e.constructor.name + ': ' + e.message; }
  window.result = { dofs: r.dofNames.length, c: exportModel(r, 'c').length, tau: Array.from(r.eval(${JSON.stringify(Q)}, ${JSON.stringify(Q)}, ${JSON.stringify(Q)}).tau), bad };
} catch (e) {
  window.result = { error: String(e && e.stack || e) };
}
`);
    const args = command.split(/\s+/).slice(1).map((a) => (a === '--outdir=dist' ? `--outdir=${path.join(web, 'dist')}` : a));
    assert.ok(args.includes('--loader:.wasm=file') && args.some((a) => a.startsWith('--outdir=')), `the command: ${command}`);
    run(path.join(BIN, 'esbuild'), [...args, '--log-level=warning']);
    const emitted = readdirSync(path.join(web, 'dist'));
    assert.ok(emitted.some((f) => f.endsWith('.wasm')), `esbuild emitted the wasm: ${emitted.join(', ')}`);
    const bundle = readFileSync(path.join(web, 'dist', 'app.js'), 'utf8');
    assert.doesNotMatch(bundle, /from\s*["']node:|require\(["']node:|symdyn\.node\.js/, 'the browser bundle imports nothing of Node');
    // the page one folder above the bundle: the wasm URL is resolved against the bundle, not the page
    writeFileSync(path.join(web, 'index.html'), '<!doctype html><meta charset="utf-8"><script type="module" src="./dist/app.js"></script>');
    const { startServer } = await import('../../scripts/serve.mjs');
    const server = await startServer({ port: 0, root: web });
    const { chromium } = await import('playwright-core');
    const browser = await chromium.launch({ executablePath: CHROMIUM, args: ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run'] });
    try {
      const page = await browser.newPage();
      const errors = [];
      page.on('pageerror', (e) => errors.push(e.message));
      const notFound = [];
      page.on('response', (r) => { if (r.status() >= 400) notFound.push(`${r.status()} ${r.url()}`); });
      await page.goto(server.url);
      await page.waitForFunction(() => window.result, null, { timeout: 180000 });
      const res = await page.evaluate(() => window.result);
      assert.equal(res.error, undefined, res.error);
      assert.deepEqual(errors, []);
      assert.deepEqual(notFound.filter((u) => !/favicon/.test(u)), [], 'every request found');
      assert.equal(res.dofs, 6);
      assert.ok(res.c > 1000);
      assert.match(res.bad, /^TypeError: generate: urdfText must be a string/);
      const m = sym.generate(sym.bundledRobots()[0].urdf);
      assert.equal(compareVec(res.tau, m.eval(Q, Q, Q).tau, 1e-12), null);
      m.free();
    } finally {
      await browser.close();
      await server.close();
    }
  });
});
