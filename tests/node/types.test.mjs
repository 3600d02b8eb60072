// The package's types against its runtime: a TypeScript program that reads every declared field of the results
// (a tree, a closed chain, identification, a trace) and frees models with `using` is compiled with
// `tsc --strict` against pkg/symdyn.d.ts and run; it checks each field's runtime type against its declaration and
// that no result has a field its type lacks.
// Needs: scripts/build-wasm.sh done, `npm ci` (typescript, @types/node).
import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, mkdirSync, writeFileSync, rmSync, symlinkSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { execFileSync } from 'node:child_process';
import path from 'node:path';
import { ROOT, PKG, skipUnless } from './helpers.mjs';

const TSC = path.join(ROOT, 'node_modules', 'typescript', 'bin', 'tsc');

const CHECK_TS = `import { readFileSync } from 'node:fs';
import { generate, reduce, identify, bundledRobots, exportModel, Model } from 'symdyn';
import type { RobotTree, EvalResult, ClosedEval, ClosureInfo, ExprInfo, Counts, Stats, BaseParameters, Trace, GraphEquation, BundledRobot, IdentifyResult, RecordingColumns, GenerateOptions, OutputName, ExportOptions } from 'symdyn';

const problems: string[] = [];
const check = (what: string, ok: boolean): void => {
  if (!ok) problems.push(what);
};
// \`declared\` lists every key of T (the compiler checks the literal), the runtime object has no other
function onlyDeclared<T extends object>(what: string, o: T, declared: Record<keyof T, true>): void {
  for (const k of Object.keys(o)) check(\`\${what}: field \${k} is not declared\`, k in declared);
}
const isStrs = (x: unknown): boolean => Array.isArray(x) && x.every((v) => typeof v === 'string');
const isF64 = (x: unknown): boolean => x instanceof Float64Array;
const root = process.argv[2]!;
const read = (p: string): string => readFileSync(\`\${root}/\${p}\`, 'utf8');

function checkCounts(what: string, c: Counts): void {
  onlyDeclared(what, c, { addends: true, mul: true, add: true, trig: true });
  check(what, [c.addends, c.mul, c.add, c.trig].every(Number.isInteger));
}

function checkTree(what: string, tree: RobotTree): number {
  onlyDeclared(what, tree, { links: true, joints: true });
  for (const l of tree.links) {
    onlyDeclared(\`\${what} link\`, l, { name: true, visuals: true, mass: true, com: true });
    check(\`\${what} link name\`, typeof l.name === 'string');
    const mass: number = l.mass;
    check(\`\${what} link mass and centre of mass\`, Number.isFinite(mass) && mass >= 0 && isF64(l.com) && l.com.length === 3);
    for (const v of l.visuals) {
      onlyDeclared(\`\${what} visual\`, v, { kind: true, size: true, xyz: true, rpy: true });
      check(\`\${what} visual kind \${v.kind}\`, ['box', 'cylinder', 'sphere', 'mesh'].includes(v.kind));
      check(\`\${what} visual numbers\`, isF64(v.size) && isF64(v.xyz) && v.xyz.length === 3 && isF64(v.rpy) && v.rpy.length === 3);
    }
  }
  let fixed = 0;
  for (const j of tree.joints) {
    onlyDeclared(\`\${what} joint\`, j, { name: true, kind: true, parent: true, child: true, xyz: true, rpy: true, axis: true, dof: true, mimic: true });
    if (j.mimic !== null) {
      onlyDeclared(\`\${what} mimic\`, j.mimic, { joint: true, multiplier: true, offset: true });
      check(\`\${what} mimic fields\`, typeof j.mimic.joint === 'string' && Number.isFinite(j.mimic.multiplier) && Number.isFinite(j.mimic.offset));
    }
    check(\`\${what} joint strings\`, [j.name, j.parent, j.child].every((s) => typeof s === 'string'));
    check(\`\${what} joint kind \${j.kind}\`, ['revolute', 'continuous', 'prismatic', 'fixed', 'floating'].includes(j.kind));
    check(\`\${what} joint numbers\`, [j.xyz, j.rpy, j.axis].every((x) => isF64(x) && x.length === 3));
    const dof: number | null = j.dof;
    check(\`\${what} joint \${j.name}: dof is \${String(dof)}, declared number | null\`, dof === null || Number.isInteger(dof));
    if (j.kind === 'fixed') check(\`\${what} joint \${j.name}: a fixed joint has dof null\`, dof === null);
    if (j.kind === 'fixed') fixed++;
  }
  return fixed;
}

const EVAL_KEYS: Record<keyof EvalResult, true> = { tau: true, M: true, g: true, n: true, C: true, tauScale: true, gScale: true,
  active: true, q: true, dq: true, ddq: true, treeTau: true, B: true, constraintRows: true, sigma: true, residual: true, Ag: true };
const isClosed = (r: EvalResult): r is EvalResult & ClosedEval => r.sigma !== undefined;

function checkEval(what: string, r: EvalResult, n: number): void {
  onlyDeclared(what, r, EVAL_KEYS);
  check(\`\${what} tau M g n C\`, [r.tau, r.M, r.g, r.n, r.C].every(isF64) && r.tau.length === n && r.M.length === n * n);
  check(\`\${what} tauScale gScale\`, [r.tauScale, r.gScale].every(isF64) && r.tauScale.length === n && r.gScale.length === n);
}

let fixedJoints = 0;

// a floating base: q of 7 + joints (configNames), the base's velocities first (dofNames), A_G 6 x n
{
  using m = generate(read('tests/data/reference/urdf/solo12.urdf'), { floatingBase: true });
  const n: number = m.dofNames.length;
  const names: string[] = m.configNames;
  check('floating: configNames', names.length === n + 1 && names[6] === 'base_qw' && m.dofNames[0] === 'base_vx');
  check('floating: floatingBase, baseModel', m.floatingBase === true && m.baseModel === 'floating base (free-flyer root)');
  const q = new Float64Array(n + 1);
  q[6] = 1;
  const r = m.eval(q, new Float64Array(n), new Float64Array(n));
  checkEval('floating eval', r, n);
  const ag: Float64Array | undefined = r.Ag;
  check('floating eval: Ag is 6 x n', ag instanceof Float64Array && ag.length === 6 * n);
  const note: string | undefined = m.floatingBaseNote;
  check('floating: no note', note === undefined || note === null);
}

// the motion outputs by their declared names: the derivatives of P and the forward dynamics
{
  using m = generate(read('robots/planar2r.urdf'));
  const outputs: OutputName[] = ['dP', 'FD'];
  const options: ExportOptions = { outputs };
  const js: string = exportModel(m, 'js', options);
  check('exportModel outputs dP, FD', js.includes('export function inverse_dynamics_derivatives(q, dq, ddq)') &&
    js.includes('export function forward_dynamics(q, dq, tau)'));
}

// a tree: every result of a reduced model, freed by \`using\`
{
  const robots: BundledRobot[] = bundledRobots();
  for (const b of robots) onlyDeclared('BundledRobot', b, { id: true, name: true, urdf: true });
  using m = generate(robots[0]!.urdf);
  using red: Model = reduce(m);
  const n = red.dofNames.length;
  const r = red.eval(new Float64Array(n), new Float64Array(n), new Float64Array(n));
  checkEval('tree eval', r, n);
  check('a tree\\'s eval has no closed-chain fields', !isClosed(r) && r.q === undefined && r.residual === undefined);
  check('a tree has no closure', red.closure() === null);
  fixedJoints += checkTree('tree', red.tree());
  // a URDF's own floating joint (the G1's, uncommented) is a joint of kind "floating" with no DOF index
  {
    const g1 = read('tests/data/reference/urdf/g1.urdf').replace('<!-- <link name="world"></link>', '<link name="world"></link>').replace('</joint> -->', '</joint>');
    using f = generate(g1);
    const t = f.tree();
    fixedJoints += checkTree('own floating joint', t);
    check('a URDF floating joint is kind "floating"', f.floatingBase && t.joints.some((j) => j.kind === 'floating' && j.dof === null));
  }
  for (const e of red.expressions()) {
    const x: ExprInfo = e;
    onlyDeclared('ExprInfo', x, { name: true, kind: true, latexName: true, status: true, developed: true, reduced: true, reason: true, message: true });
    check(\`ExprInfo \${x.name} kind\`, ['P', 'H', 'C', 'hG', 'B', 'dPdq', 'dPddq'].includes(x.kind));
    check(\`ExprInfo \${x.name} status\`, ['developed', 'not developed', 'pending'].includes(x.status));
    if (x.developed) checkCounts(\`\${x.name} developed\`, x.developed);
    if (x.reduced) checkCounts(\`\${x.name} reduced\`, x.reduced);
    check(\`ExprInfo \${x.name}: reason and message only when not developed\`, (x.reason === undefined) === (x.status !== 'not developed'));
  }
  // the derivative entries: listed when asked for, developed and typeset by name
  const names: OutputName[] = ['dP'];
  const dp: ExprInfo[] = red.expressions(names).filter((e) => e.kind === 'dPdq' || e.kind === 'dPddq');
  check('expressions(["dP"]) lists n^2 entries of each derivative', dp.length === 2 * n * n && dp[1]!.name === 'dP1/dq2');
  const one: ExprInfo = red.develop('dP1/dq2');
  check('develop("dP1/dq2")', one.status === 'developed' && one.kind === 'dPdq' && one.reduced !== undefined);
  const tex: string = red.latex('dP1/dq2', 'reduced');
  check('latex("dP1/dq2")', tex.includes('\\\\frac{\\\\partial P_{1}}{\\\\partial q_{2}}'));
  const st: Stats = red.stats();
  onlyDeclared('Stats', st, { phases: true, newtonEuler: true, chosen: true, droppedAddends: true, approximations: true, identities: true,
    identicalExpressions: true, reductionLimited: true });
  for (const p of st.phases) {
    onlyDeclared('Stats.phases[]', p, { phase: true, label: true, counts: true });
    checkCounts(\`phase \${p.phase}\`, p.counts);
  }
  onlyDeclared('Stats.newtonEuler', st.newtonEuler, { nodes: true, mul: true, add: true, trig: true });
  for (const c of st.chosen) {
    onlyDeclared('Stats.chosen[]', c, { output: true, form: true, closed: true, recursive: true, mixed: true, inBaseParameters: true });
    check(\`chosen \${c.output} form\`, ['closed', 'recursive', 'mixed'].includes(c.form) && typeof c.inBaseParameters === 'boolean');
  }
  onlyDeclared('Stats.approximations', st.approximations, { cancelled: true, equated: true, gridded: true, rounded: true, snapped: true,
    framesSnapped: true, framesRounded: true });
  for (const l of st.reductionLimited) onlyDeclared('Stats.reductionLimited[]', l, { name: true, limit: true });
  check('Stats numbers', [st.droppedAddends, st.identities, st.identicalExpressions].every(Number.isInteger));
  const eqs: GraphEquation[] = red.graphEquations('reduced');
  for (const e of eqs.slice(0, 20)) onlyDeclared('GraphEquation', e, { name: true, latex: true });
  const bp: BaseParameters = red.baseParameters();
  onlyDeclared('BaseParameters', bp, { rank: true, standard: true, unidentifiable: true, base: true, grouping: true });
  check('BaseParameters', Number.isInteger(bp.rank) && isStrs(bp.standard) && isStrs(bp.unidentifiable) && bp.base.length === bp.rank);
  for (const b of bp.base) {
    onlyDeclared('BaseParameters.base[]', b, { name: true, text: true, terms: true, value: true, source: true });
    check(\`base \${b.name}\`, typeof b.value === 'number' && b.terms.every(([s, k]) => typeof s === 'string' && typeof k === 'number'));
  }
}

// identification from a recording (the UR5's, made from Pinocchio), with friction and motor inertia
{
  const opts: GenerateOptions = { friction: ['viscous', 'coulomb'], armature: true };
  using m = generate(read('tests/data/reference/urdf/ur5.urdf'), opts);
  const lines = read('tests/data/identify/ur5_test.csv').trim().split('\\n');
  const header = lines[0]!.split(',');
  const data: RecordingColumns = {};
  header.forEach((h, c) => { data[h] = Float64Array.from(lines.slice(1), (l) => Number(l.split(',')[c])); });
  const r: IdentifyResult = identify(m, data, { validate: data });
  onlyDeclared('IdentifyResult', r, { joints: true, samples: true, baseParameters: true, conditionNumber: true, residualRms: true,
    jointStd: true, warnings: true, validation: true });
  check('IdentifyResult numbers', typeof r.conditionNumber === 'number' && Number.isInteger(r.samples) && isF64(r.residualRms)
    && isF64(r.jointStd) && isStrs(r.warnings) && isStrs(r.joints) && r.residualRms.length === r.joints.length);
  for (const p of r.baseParameters) {
    onlyDeclared('IdentifyResult.baseParameters[]', p, { name: true, value: true, std: true, relativeStd: true });
    check(\`estimate \${p.name}\`, typeof p.name === 'string' && typeof p.value === 'number' && typeof p.std === 'number'
      && (p.relativeStd === null || typeof p.relativeStd === 'number'));
  }
  if (r.validation) {
    onlyDeclared('IdentifyResult.validation', r.validation, { tauPredicted: true, rmsError: true });
    check('validation: Float64Arrays, tauPredicted samples x joints', isF64(r.validation.rmsError) && isF64(r.validation.tauPredicted)
      && r.validation.tauPredicted.length === r.samples * r.joints.length);
  } else {
    check('identify with validate has a validation', false);
  }
}

// a trace of the planar 2R
{
  using m = reduce(generate(read('robots/planar2r.urdf')));
  const t: Trace = m.trace('H11');
  onlyDeclared('Trace', t, { name: true, steps: true, counts: true, developedAddends: true, reducedAddends: true, truncated: true, identities: true });
  check('Trace steps', t.steps.length > 0);
  check('Trace addends', Number.isInteger(t.developedAddends) && Number.isInteger(t.reducedAddends));
  for (const s of t.steps) onlyDeclared('Trace.steps[]', s, { identity: true, compared: true, also: true, produced: true, united: true });
}

// a closed chain
{
  using m = generate(read('tests/data/loops/fourbar.urdf'));
  const n = m.dofNames.length;
  const fx = JSON.parse(read('tests/data/fixtures/loops/fourbar.json')) as { states: { q_guess: Record<string, number> }[] };
  const q = Float64Array.from(m.dofNames, (j) => fx.states[0]!.q_guess[j] ?? 0);
  const r = m.eval(q, new Float64Array(n), new Float64Array(n));
  checkEval('closed-chain eval', r, n);
  if (isClosed(r)) {
    const c: ClosedEval = r;
    check('ClosedEval arrays', [c.q, c.dq, c.ddq, c.treeTau, c.B, c.sigma].every(isF64));
    check('ClosedEval names', isStrs(c.active) && isStrs(c.constraintRows) && typeof c.residual === 'number');
    check('ClosedEval B is DOF x rows', c.B.length === n * c.constraintRows.length);
  } else {
    check('a closed chain\\'s eval has the ClosedEval fields', false);
  }
  const info: ClosureInfo | null = m.closure();
  if (info) {
    onlyDeclared('ClosureInfo', info, { loops: true, rows: true, dropped: true, active: true, passive: true });
    for (const l of info.loops) onlyDeclared('ClosureInfo.loops[]', l, { name: true, kind: true, link1: true, link2: true });
    check('ClosureInfo names', [info.rows, info.dropped, info.active, info.passive].every(isStrs));
  } else {
    check('a closed chain has its closure', false);
  }
  fixedJoints += checkTree('closed chain', m.tree());
}

// \`using\` freed the model at the end of its block
let kept: Model | undefined;
{
  using m = generate(bundledRobots()[0]!.urdf);
  kept = m;
}
let freed = '';
try {
  kept.stats();
} catch (e) {
  freed = e instanceof Error ? e.message : String(e);
}
check(\`using frees the model: \${freed || 'stats() did not throw'}\`, /model was freed/.test(freed));
check('a fixed joint was seen (dof null)', fixedJoints > 0);
console.log(JSON.stringify({ problems }));
`;

let dir;
after(() => {
  if (dir) rmSync(dir, { recursive: true, force: true });
});

test('the declared types match the runtime results (tsc --strict, then run; `using` frees)', { skip: skipUnless(!existsSync(TSC) && 'typescript not installed (npm ci)'), timeout: 240000 }, () => {
  dir = mkdtempSync(path.join(tmpdir(), 'symdyn-types-'));
  mkdirSync(path.join(dir, 'node_modules'));
  symlinkSync(PKG, path.join(dir, 'node_modules', 'symdyn'), 'dir');
  writeFileSync(path.join(dir, 'package.json'), '{ "type": "module" }\n');
  writeFileSync(path.join(dir, 'check.ts'), CHECK_TS);
  writeFileSync(path.join(dir, 'tsconfig.json'), JSON.stringify({
    compilerOptions: { strict: true, noUncheckedIndexedAccess: true, skipLibCheck: false, noEmitOnError: true, target: 'es2022',
      module: 'nodenext', moduleResolution: 'nodenext', lib: ['es2022', 'esnext.disposable'], types: ['node'],
      typeRoots: [path.join(ROOT, 'node_modules', '@types')], outDir: 'out' },
    files: ['check.ts'],
  }));
  try {
    execFileSync(process.execPath, [TSC, '-p', dir], { cwd: dir, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'], timeout: 200000 });
  } catch (e) {
    assert.fail(`tsc rejected the program against symdyn.d.ts:\n${e.stdout ?? ''}${e.stderr ?? ''}`);
  }
  const out = execFileSync(process.execPath, [path.join(dir, 'out', 'check.js'), ROOT], { cwd: dir, encoding: 'utf8', timeout: 200000 });
  const { problems } = JSON.parse(out.trim().split('\n').at(-1));
  assert.deepEqual(problems, []);
});
