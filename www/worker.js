// symdyn module worker: owns the wasm instance and at most one Model handle.
//
// Protocol (all messages carry `req`, a number chosen by the page):
//   page -> worker  {req, op: 'init', module?: WebAssembly.Module}   first message: the module compiled once by the
//                                                                      page (shared by all workers, so their code
//                                                                      tiers up once); without it the worker fetches
//                                                                      and compiles pkg/symdyn_bg.wasm itself
//                   {req, op: 'hello'}
//                   {req, op: 'load', source: {kind: 'bundled', id} | {kind: 'text', text, fileName}, options: {symbolic},
//                         latex?: [name], exports?: boolean, reduce?: boolean}
//                        generate only (the robot, the calculating graph, the recursion of every output: fast for
//                        any size). latex: expressions developed at once whose LaTeX comes with the reply.
//                        exports: after the reply, every export target is computed and pushed as an event (below),
//                        before any later request is handled, so downloads never wait behind a long job.
//                        reduce: develop every expression of the default set (per expression, progress per graph
//                        node) and reduce the model (phases 3 and 4) before replying.
//                   {req, op: 'expr', name, maxLatexAddends}   develop one expression (progress per graph node) and,
//                        when small enough, its reduced form; result {info, latex?: {developed, reduced?}} or
//                        {info, tooLarge: true, message} when it is over the size budget / work limit
//                   {req, op: 'derivatives', on}            list the derivative entries dP1/dq2, dP1/ddq2 (pending, each
//                        developed from P_i when opened) or not: {expressions} (a load takes derivatives: on too)
//                   {req, op: 'latex', name, parts?}           {developed, reduced?} of a developed expression
//                        (parts: ['developed'] or ['reduced'] leaves the other out, null)
//                   {req, op: 'graphNames'}                    {newton_euler: [name], reduced: [name], errors: [msg]}
//                   {req, op: 'graph', which: 'newton_euler' | 'reduced', index}
//                   {req, op: 'graphSlice', which, from, to, name?}   {total, equations: [{name, latex}], own?}
//                        own: the equation named `name` (an output P_i is a variable of the Newton–Euler graph)
//                   {req, op: 'export', target, outputs?}    outputs: e.g. ['Y', 'Yb'] (the regressor code)
//                   {req, op: 'baseParameters'}            model.baseParameters(): rank, standard, unidentifiable, base
//                   {req, op: 'identify', data, validate?, friction, armature}   identify() on a numeric model of the
//                        shown robot with those joint terms (columns as Float64Arrays): the estimates, the condition
//                        number, and the torques predicted on `validate` (else on `data`), with identifyMs
//                   {req, op: 'eval', q, dq, ddq}            {tau, M, g, n, C} (Float64Array; M and C row-major)
//                   {req, op: 'evalClosed', spec, good, q, dq, ddq}   a closed chain's live update (closedchain.js
//                        closedStep: assemble, or follow from the completed pose `good`): {r, guess, error?, at?}
//                   {req, op: 'trace', name}                 model.trace(name), or {unavailable: true} without it
//                   a load with evalOnly: true makes no shadow model (the page's eval worker)
//   worker -> page  {req, progress: {stage, phase, done, total}}
//                   {req, ok: true, result, marks}
//                   {req, ok: false, message, fatal, marks}
//                   {req, event: 'exports', files: {target: Blob}, ms, marks}   after the reply to a load with exports
//   marks: [{name, start, end}] in epoch milliseconds (performance.timeOrigin + performance.now()), the worker's
//   measurements since its previous reply; the page rebases them onto its own clock (window.symdynTimings).
// The model is replaced only when a load succeeds, so a bad file leaves the previous model usable.
// Messages are handled strictly in arrival order.

import init, { generate, reduce, exportModel, identify, bundledRobots, version } from './pkg/symdyn.js';
import { closedStep } from './closedchain.js';

const EXPORT_TARGETS = {
  c: 'text/x-c',
  'c-header': 'text/x-c',
  rust: 'text/x-rust',
  js: 'text/javascript',
  ts: 'text/plain',
  python: 'text/x-python',
  numpy: 'text/x-python',
  matlab: 'text/plain',
  latex: 'application/x-tex',
};
// An expression developed on a model that is not reduced gets its reduced form (trigonometric identities) only up
// to this many addends: that step reports no progress and grows faster than linearly (300,000 addends: ~30 s).
const REDUCE_ONE_MAX_ADDENDS = 20000;

const epoch = () => performance.timeOrigin + performance.now();
let marks = [];
function measure(name, start, end = epoch()) {
  marks.push({ name, start, end });
  try {
    performance.measure(`worker:${name}`, { start: start - performance.timeOrigin, end: end - performance.timeOrigin });
  } catch {}
  return end;
}
function takeMarks() {
  const m = marks;
  marks = [];
  return m;
}
const workerStart = epoch();
measure('worker evaluated', performance.timeOrigin, workerStart);

let ready = null; // init promise, made by the first message
let shownUrdf = null; // the URDF text of the shown model (identification builds its own model of it)
let model = null; // the Model shown by the page: generated only, or reduced (load with reduce)
let shadow = null; // reduce(model, {develop: 'none'}) of a generated-only model: develop there also reduces
let infos = null; // Map name -> ExprInfo (the default set and whatever was developed since)
let graphs = null; // { newton_euler: [{name, latex}], reduced: [...] }, filled lazily

function startWasm(module) {
  const t = epoch();
  return init(module ? { module_or_path: module } : undefined).then(() => {
    measure(module ? 'wasm instantiate (shared module)' : 'wasm fetch+compile+instantiate', t);
  });
}

function errorMessage(e) {
  if (e instanceof Error) return e.message || String(e);
  return String(e);
}
const isTrap = (e) => typeof WebAssembly !== 'undefined' && e instanceof WebAssembly.RuntimeError;

/** A throttled progress callback: at most one message per 40 ms, always the first and the last of a phase. */
function progressPoster(req, stage, extra) {
  let last = 0;
  let lastPhase = '';
  return (p) => {
    const now = performance.now();
    const phase = p && p.phase != null ? String(p.phase) : '';
    const done = Number(p && p.done) || 0;
    const total = Number(p && p.total) || 0;
    if (phase !== lastPhase || done >= total || now - last > 40) {
      last = now;
      lastPhase = phase;
      postMessage({ req, progress: { stage, phase, done, total, ...(extra ? extra() : null) } });
    }
  };
}

function counts(c) {
  return c ? { addends: c.addends, mul: c.mul, add: c.add, trig: c.trig } : null;
}
function plainInfo(e) {
  const o = { name: e.name, kind: e.kind, latexName: e.latexName, status: e.status, developed: counts(e.developed), reduced: counts(e.reduced) };
  if (e.reason) o.reason = e.reason;
  if (e.message) o.message = e.message;
  return o;
}
// Above 12 DOF the default set has no P_i (each is about as large as the C row it contains): the page lists
// them anyway, developed only when opened; their state is kept here until the model reports it.
let extraP = null; // Map name -> ExprInfo of those P_i
// Whether the list has the derivative entries dP_i/dq_j and dP_i/dq'_j (#show-derivatives); never developed by
// the background reduction, each when opened.
let derivatives = false;
const isDerivative = (e) => e.kind === 'dPdq' || e.kind === 'dPddq';

function refreshInfos() {
  const list = model.expressions(derivatives ? ['dP'] : undefined).filter((e) => derivatives || !isDerivative(e)).map(plainInfo);
  if (!extraP) {
    extraP = new Map();
    if (!list.some((e) => e.kind === 'P')) {
      for (let i = 1; i <= model.dofNames.length; i++) {
        extraP.set(`P${i}`, { name: `P${i}`, kind: 'P', latexName: `P_{${i}}`, status: 'pending', developed: null, reduced: null, onDemand: true });
      }
    }
  }
  infos = new Map();
  const byName = new Map(list.map((e) => [e.name, e]));
  for (const [name, e] of extraP) infos.set(name, byName.get(name) ? { ...byName.get(name), onDemand: true } : e);
  for (const e of list) if (!infos.has(e.name)) infos.set(e.name, e);
}
function setInfo(name, info) {
  if (extraP.has(name)) extraP.set(name, (info = { ...info, onDemand: true }));
  infos.set(name, info);
  return info;
}

function getGraph(which) {
  graphs ??= {};
  if (!graphs[which]) {
    const t = epoch();
    try {
      graphs[which] = which === 'reduced' && !model.reduced ? [] : model.graphEquations(which);
    } catch (e) {
      graphs[which] = [];
      graphs[which + 'Error'] = errorMessage(e);
    }
    measure(`graphEquations(${which})`, t);
  }
  return graphs[which];
}

/** Develop every expression of the default set, one at a time (progress per expression and per graph node). */
function developAll(req) {
  const names = [...infos.values()].filter((e) => e.status === 'pending' && !isDerivative(e)).map((e) => e.name);
  let i = 0;
  let current = '';
  const post = progressPoster(req, 'reduce', () => ({ expr: current, exprDone: i, exprTotal: names.length }));
  for (; i < names.length; i++) {
    current = names[i];
    post({ phase: 'develop', done: i, total: names.length });
    try {
      model.develop(current, (p) => post({ phase: 'develop', done: i + (p.total > 0 ? p.done / p.total : 0), total: names.length }));
    } catch (e) {
      if (isTrap(e)) throw e;
      // over the size budget or the work limit: recorded in the model, the graph form stands in
    }
  }
  post({ phase: 'develop', done: names.length, total: names.length });
}

function sourceText(source) {
  if (source.kind === 'bundled') {
    const r = bundledRobots().find((b) => b.id === source.id);
    if (!r) throw new Error(`no bundled robot with id "${source.id}"`);
    return { urdf: r.urdf, fileName: r.name };
  }
  return { urdf: source.text, fileName: source.fileName };
}

function summary(fileName, timings) {
  const st = model.stats();
  return {
    fileName,
    robotName: model.robotName,
    fileStem: model.fileStem,
    dofNames: Array.from(model.dofNames),
    symbolic: model.symbolic,
    reduced: model.reduced,
    floatingBase: model.floatingBase,
    baseModel: model.baseModel,
    floatingBaseNote: model.floatingBaseNote ?? null,
    parameterNames: Array.from(model.parameterNames()),
    // a closed chain's loops, rows and driven joints (null for a tree)
    closure: typeof model.closure === 'function' ? model.closure() : null,
    expressions: [...infos.values()],
    stats: {
      phases: st.phases.map((p) => ({ phase: p.phase, label: p.label, counts: counts(p.counts) })),
      newtonEuler: { ...st.newtonEuler },
      chosen: st.chosen.map((c) => ({ output: c.output, form: c.form, closed: counts(c.closed), recursive: counts(c.recursive), mixed: counts(c.mixed) })),
      droppedAddends: st.droppedAddends,
      identities: st.identities,
      identicalExpressions: st.identicalExpressions,
    },
    latex: {},
    timings,
  };
}

function load(msg) {
  const { req, source, options, latex } = msg;
  const { urdf, fileName } = sourceText(source);
  const symbolic = !!(options && options.symbolic);
  const floatingBase = !!(options && options.floatingBase);
  const t0 = epoch();
  let m = generate(urdf, { symbolic, floatingBase }, progressPoster(req, 'generate'));
  const t1 = measure('generate', t0);
  const timings = { generateMs: t1 - t0 };
  // Adopt the new model only now (a bad file leaves the previous one usable).
  if (shadow) shadow.free();
  if (model) model.free();
  shadow = null;
  model = m;
  shownUrdf = urdf;
  graphs = null;
  extraP = null;
  derivatives = !!msg.derivatives;
  refreshInfos();
  let t = measure('expressions', t1);
  if (msg.reduce) {
    developAll(req);
    t = measure('develop every expression', t);
    timings.developMs = t - t1;
    const r = reduce(model, { develop: 'none' }, progressPoster(req, 'reduce'));
    model.free();
    model = r;
    refreshInfos();
    const t2 = measure('reduce', t);
    timings.reduceMs = t2 - t;
    t = t2;
  }
  const result = summary(fileName, timings);
  if (latex?.length) ensureShadow();
  for (const name of latex ?? []) {
    if (!infos.has(name)) continue;
    const r = expr({ req, name, maxLatexAddends: 3000 });
    if (r.latex) result.latex[name] = r.latex;
    result.expressions = [...infos.values()];
  }
  if (latex?.length) measure(`latex(${latex.join(',')})`, t);
  afterReply = () => {
    if (msg.exports) pushExports(req);
    if (!msg.evalOnly) ensureShadow();
  };
  return result;
}

/** The shadow of a generated-only model, made while nothing is developed yet (so making it reduces nothing). */
function ensureShadow() {
  if (shadow || !model || model.reduced) return;
  const t = epoch();
  shadow = reduce(model, { develop: 'none' });
  measure('shadow (reduce, develop none)', t);
}

// The model's messages name the CLI's option for a larger budget; a file made here says what the page offers.
const CLI_BUDGET = /raise (?:it with )?--max-addends or the option maxAddends/g;
const PAGE_BUDGET = 'the page develops within this budget; the expression\'s entry on the page shows its calculating graph, which the exported code computes';
const pageWords = (text) => text.replace(CLI_BUDGET, PAGE_BUDGET);

/** Every export target as a Blob, pushed to the page right after the load reply. */
function pushExports(req) {
  const t0 = epoch();
  const files = {};
  for (const [target, mime] of Object.entries(EXPORT_TARGETS)) {
    const t = epoch();
    try {
      files[target] = new Blob([pageWords(exportModel(model, target))], { type: `${mime};charset=utf-8` });
    } catch (e) {
      if (isTrap(e)) throw e;
      files[target] = { error: errorMessage(e) };
    }
    measure(`export ${target}`, t);
  }
  const end = measure('every export', t0);
  postMessage({ req, event: 'exports', files, ms: end - t0, marks: takeMarks() });
}

const TOO_LARGE = /budget|work limit|too large|bound/i;

function expr({ req, name, maxLatexAddends }) {
  if (!model) throw new Error('no model loaded');
  let info = infos.get(name);
  if (!info) throw new Error(`no expression named "${name}"`);
  if (info.status === 'pending') {
    const t = epoch();
    try {
      info = setInfo(name, plainInfo(model.develop(name, progressPoster(req, 'develop'))));
    } catch (e) {
      if (isTrap(e)) throw e;
      const message = errorMessage(e);
      const fresh = model.expressions().find((x) => x.name === name);
      if (fresh) info = setInfo(name, plainInfo(fresh));
      measure(`develop ${name} (failed)`, t);
      if (info.status === 'not developed' || TOO_LARGE.test(message)) {
        if (info.status !== 'not developed') {
          const reason = /work limit/i.test(message) ? 'work' : /bound/i.test(message) ? 'bound' : 'budget';
          info = setInfo(name, { ...info, status: 'not developed', reason, message });
        }
        return { info, tooLarge: true, message: info.message ?? message };
      }
      throw e;
    }
    measure(`develop ${name}`, t);
  }
  if (info.status === 'not developed') return { info, tooLarge: true, message: info.message ?? 'over the size budget' };
  const addends = info.developed?.addends ?? 0;
  let reducedFrom = info.reduced ? model : null;
  if (!info.reduced && !model.reduced && addends <= REDUCE_ONE_MAX_ADDENDS) {
    // the reduced form of this expression alone, on the shadow (a reduced model with nothing developed)
    const t = epoch();
    try {
      ensureShadow();
      const r = shadow.develop(name, progressPoster(req, 'reduce'));
      if (r.reduced) {
        info = setInfo(name, { ...info, reduced: counts(r.reduced) });
        reducedFrom = shadow;
      }
    } catch (e) {
      if (isTrap(e)) throw e;
    }
    measure(`reduce ${name}`, t);
  } else if (info.reduced && !model.reduced && shadow) reducedFrom = shadow;
  const out = { info };
  if (addends <= (maxLatexAddends ?? 3000)) {
    const t = epoch();
    out.latex = latexOf(name, reducedFrom);
    measure(`latex ${name}`, t);
  }
  return out;
}

/** {developed, reduced} LaTeX of an expression; `parts` leaves out what the page will not typeset (null). */
function latexOf(name, reducedFrom, parts = ['developed', 'reduced']) {
  const info = infos.get(name);
  if (reducedFrom === undefined) reducedFrom = info?.reduced ? (model.reduced ? model : shadow) : null;
  return {
    developed: parts.includes('developed') ? model.latex(name, 'developed') : null,
    reduced: reducedFrom && parts.includes('reduced') ? reducedFrom.latex(name, 'reduced') : null,
  };
}

let afterReply = null;

function handle(msg) {
  const { op } = msg;
  switch (op) {
    case 'init':
      return { ok: true };
    case 'hello':
      // the URDF text too: the page's 3D view draws the bundled robots from it
      return { version: version(), robots: bundledRobots().map((r) => ({ id: r.id, name: r.name, urdf: r.urdf })) };
    case 'load':
      return load(msg);
    case 'expr':
      return expr(msg);
    case 'derivatives': {
      if (!model) throw new Error('no model loaded');
      derivatives = !!msg.on;
      const before = infos;
      refreshInfos();
      for (const [name, e] of before) if (infos.has(name)) infos.set(name, e); // keeps counts from the shadow
      return { expressions: [...infos.values()] };
    }
    case 'latex': {
      if (!model) throw new Error('no model loaded');
      return latexOf(msg.name, undefined, msg.parts);
    }
    case 'graphNames': {
      if (!model) throw new Error('no model loaded');
      const ne = getGraph('newton_euler');
      const red = getGraph('reduced');
      return {
        newton_euler: ne.map((g) => g.name),
        reduced: red.map((g) => g.name),
        errors: [graphs.newton_eulerError, graphs.reducedError].filter(Boolean),
      };
    }
    case 'graph': {
      if (!model) throw new Error('no model loaded');
      const g = getGraph(msg.which)[msg.index];
      if (!g) throw new Error(`no graph equation ${msg.which}[${msg.index}]`);
      return { name: g.name, latex: g.latex };
    }
    case 'graphSlice': {
      if (!model) throw new Error('no model loaded');
      const all = getGraph(msg.which);
      const err = graphs[msg.which + 'Error'];
      if (err) throw new Error(err);
      const own = msg.name ? all.find((g) => g.name === msg.name) : undefined;
      return { total: all.length, equations: all.slice(msg.from ?? 0, msg.to ?? all.length), own };
    }
    case 'eval': {
      // the live numbers at the sliders' state: tau, M (row-major), g, n, C as Float64Arrays
      if (!model) throw new Error('no model loaded');
      const t = performance.now();
      const r = model.eval(Float64Array.from(msg.q), Float64Array.from(msg.dq), Float64Array.from(msg.ddq));
      return { tau: r.tau, M: r.M, g: r.g, n: r.n, C: r.C, Ag: r.Ag, tauScale: r.tauScale, gScale: r.gScale, evalMs: performance.now() - t };
    }
    case 'evalClosed': {
      // a closed chain's live numbers at its completed pose (never throws for a loop that cannot close)
      if (!model) throw new Error('no model loaded');
      const t = performance.now();
      const out = closedStep(model, msg.spec, msg.good, Float64Array.from(msg.q), Float64Array.from(msg.dq), Float64Array.from(msg.ddq));
      return { ...out, evalMs: performance.now() - t };
    }
    case 'trace': {
      // phase 3 replayed on one expression (model.trace, when the module has it)
      if (!model) throw new Error('no model loaded');
      if (typeof model.trace !== 'function') return { unavailable: true };
      const t = epoch();
      const r = model.trace(msg.name);
      measure(`trace ${msg.name}`, t);
      return r;
    }
    case 'export': {
      if (!model) throw new Error('no model loaded');
      const t = epoch();
      const text = pageWords(exportModel(model, msg.target, msg.outputs ? { outputs: msg.outputs } : undefined));
      measure(`export ${msg.target}${msg.outputs ? ` (${msg.outputs.join(',')})` : ''}`, t);
      return { text };
    }
    case 'identify': {
      // a numeric model of the shown robot with the chosen friction and motor inertia, then the estimates
      if (!shownUrdf) throw new Error('no model loaded');
      const t = epoch();
      const m = generate(shownUrdf, { friction: msg.friction, armature: msg.armature });
      try {
        const t1 = epoch();
        const r = identify(m, msg.data, { validate: msg.validate ?? msg.data });
        measure('identify', t1);
        return { ...r, identifyMs: epoch() - t1, generateMs: t1 - t };
      } finally {
        m.free();
      }
    }
    case 'baseParameters': {
      if (!model) throw new Error('no model loaded');
      const t = epoch();
      const b = model.baseParameters();
      measure('baseParameters', t);
      return b;
    }
    default:
      throw new Error(`unknown request ${op}`);
  }
}

self.onmessage = async (ev) => {
  const msg = ev.data;
  ready ??= startWasm(msg.op === 'init' ? msg.module : undefined);
  try {
    await ready;
  } catch (e) {
    postMessage({ req: msg.req, ok: false, fatal: true, message: `could not start the WebAssembly module: ${errorMessage(e)}`, marks: takeMarks() });
    return;
  }
  let reply;
  afterReply = null;
  try {
    reply = { req: msg.req, ok: true, result: handle(msg) };
  } catch (e) {
    // A wasm trap (RuntimeError) leaves the instance unusable: tell the page to drop this worker.
    reply = { req: msg.req, ok: false, fatal: isTrap(e), message: errorMessage(e) };
    afterReply = null;
  }
  reply.marks = takeMarks();
  postMessage(reply);
  const after = afterReply;
  afterReply = null;
  if (after) {
    try {
      after();
    } catch (e) {
      postMessage({ req: msg.req, event: 'exports', error: errorMessage(e), fatal: isTrap(e), marks: takeMarks() });
    }
  }
};
