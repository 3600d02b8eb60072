// symdyn module worker: owns the wasm instance and at most one Model handle.
//
// Protocol (all messages carry `req`, a number chosen by the page):
//   page -> worker  {req, op: 'init', module?: WebAssembly.Module}   first message: the module compiled once by the
//                                                                      page (shared by all workers, so their code
//                                                                      tiers up once); without it the worker fetches
//                                                                      and compiles pkg/symdyn_bg.wasm itself
//                   {req, op: 'hello'}
//                   {req, op: 'load', source: {kind: 'bundled', id} | {kind: 'text', text, fileName}, options: {symbolic},
//                         latex?: [name]}                      latex: expressions whose LaTeX comes with the reply
//                   {req, op: 'latex', names: [name]}          expression LaTeX, developed and reduced, for each name
//                   {req, op: 'latex', name}                   (single name; result {developed, reduced})
//                   {req, op: 'graphNames'}                    {newton_euler: [name], reduced: [name], errors: [msg]}
//                   {req, op: 'graph', which: 'newton_euler' | 'reduced', index}
//                   {req, op: 'export', target}
//   worker -> page  {req, progress: {stage, phase, done, total}}
//                   {req, ok: true, result, marks}
//                   {req, ok: false, message, fatal, marks}
//   marks: [{name, start, end}] in epoch milliseconds (performance.timeOrigin + performance.now()), the worker's
//   measurements since its previous reply; the page rebases them onto its own clock (window.symdynTimings).
// The model is replaced only when a load succeeds, so a bad file leaves the previous model usable.
// Messages are handled strictly in arrival order.

import init, { generate, reduce, exportModel, bundledRobots, version } from './pkg/symdyn.js';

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
let model = null; // reduced Model shown by the page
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

function progressPoster(req, stage) {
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
      postMessage({ req, progress: { stage, phase, done, total } });
    }
  };
}

function counts(c) {
  return c ? { addends: c.addends, mul: c.mul, add: c.add, trig: c.trig } : null;
}

function getGraph(which) {
  graphs ??= {};
  if (!graphs[which]) {
    const t = epoch();
    try {
      graphs[which] = model.graphEquations(which);
    } catch (e) {
      graphs[which] = [];
      graphs[which + 'Error'] = errorMessage(e);
    }
    measure(`graphEquations(${which})`, t);
  }
  return graphs[which];
}

function latexOf(name) {
  return { developed: model.latex(name, 'developed'), reduced: model.latex(name, 'reduced') };
}

function load({ req, source, options, latex }) {
  let urdf;
  let fileName;
  if (source.kind === 'bundled') {
    const r = bundledRobots().find((b) => b.id === source.id);
    if (!r) throw new Error(`no bundled robot with id "${source.id}"`);
    urdf = r.urdf;
    fileName = r.name;
  } else {
    urdf = source.text;
    fileName = source.fileName;
  }
  const symbolic = !!(options && options.symbolic);
  const t0 = epoch();
  const developed = generate(urdf, { symbolic }, progressPoster(req, 'generate'));
  const t1 = measure('generate', t0);
  let reduced;
  try {
    reduced = reduce(developed, {}, progressPoster(req, 'reduce'));
  } finally {
    developed.free();
  }
  const t2 = measure('reduce', t1);
  if (model) model.free();
  model = reduced;
  graphs = null; // graph equations are asked for separately (graphNames), after the page has rendered
  const st = model.stats();
  const exprs = model.expressions();
  const known = new Set(exprs.map((e) => e.name));
  const result = {
    fileName,
    robotName: model.robotName,
    fileStem: model.fileStem,
    dofNames: Array.from(model.dofNames),
    symbolic: model.symbolic,
    parameterNames: Array.from(model.parameterNames()),
    expressions: exprs.map((e) => ({
      name: e.name,
      kind: e.kind,
      latexName: e.latexName,
      developed: counts(e.developed),
      reduced: counts(e.reduced),
    })),
    stats: {
      phases: st.phases.map((p) => ({ phase: p.phase, label: p.label, counts: counts(p.counts) })),
      newtonEuler: { ...st.newtonEuler },
      chosen: st.chosen.map((c) => ({ output: c.output, form: c.form, closed: counts(c.closed), recursive: counts(c.recursive) })),
      droppedAddends: st.droppedAddends,
    },
    latex: {},
    timings: { generateMs: t1 - t0, reduceMs: t2 - t1 },
  };
  const t3 = measure('stats+expressions', t2);
  for (const name of latex ?? []) if (known.has(name)) result.latex[name] = latexOf(name);
  if (latex?.length) measure(`latex(${latex.join(',')})`, t3);
  return result;
}

function handle(msg) {
  const { op } = msg;
  switch (op) {
    case 'init':
      return { ok: true };
    case 'hello':
      return { version: version(), robots: bundledRobots().map((r) => ({ id: r.id, name: r.name })) };
    case 'load':
      return load(msg);
    case 'latex': {
      if (!model) throw new Error('no model loaded');
      if (!Array.isArray(msg.names)) return latexOf(msg.name);
      const t = epoch();
      const out = msg.names.map((n) => {
        try {
          return latexOf(n);
        } catch (e) {
          if (typeof WebAssembly !== 'undefined' && e instanceof WebAssembly.RuntimeError) throw e;
          return { error: errorMessage(e) };
        }
      });
      measure(`latex ×${msg.names.length}`, t);
      return out;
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
    case 'export': {
      if (!model) throw new Error('no model loaded');
      const t = epoch();
      const text = exportModel(model, msg.target);
      measure(`export ${msg.target}`, t);
      return { text };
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
  try {
    reply = { req: msg.req, ok: true, result: handle(msg) };
  } catch (e) {
    // A wasm trap (RuntimeError) leaves the instance unusable: tell the page to drop this worker.
    const fatal = typeof WebAssembly !== 'undefined' && e instanceof WebAssembly.RuntimeError;
    reply = { req: msg.req, ok: false, fatal, message: errorMessage(e) };
  }
  reply.marks = takeMarks();
  postMessage(reply);
};
