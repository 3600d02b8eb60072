// symdyn module worker: owns the wasm instance and at most one Model handle.
//
// Protocol (all messages carry `req`, a number chosen by the page):
//   page -> worker  {req, op: 'hello'}
//                   {req, op: 'load', source: {kind: 'bundled', id} | {kind: 'text', text, fileName}, options: {symbolic}}
//                   {req, op: 'latex', name, form?: 'both'}            expression LaTeX, developed and reduced
//                   {req, op: 'graph', which: 'newton_euler' | 'reduced', index}
//                   {req, op: 'export', target}
//   worker -> page  {req, progress: {stage, phase, done, total}}
//                   {req, ok: true, result}
//                   {req, ok: false, message, fatal}
// The model is replaced only when a load succeeds, so a bad file leaves the previous model usable.
// Messages are handled strictly in arrival order.

import init, { generate, reduce, exportModel, bundledRobots, version } from './pkg/symdyn.js';

const ready = init();
let model = null; // reduced Model shown by the page
let graphs = null; // { newton_euler: [{name, latex}], reduced: [...] }, filled lazily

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
    try {
      graphs[which] = model.graphEquations(which);
    } catch (e) {
      graphs[which] = [];
      graphs[which + 'Error'] = errorMessage(e);
    }
  }
  return graphs[which];
}

function load({ req, source, options }) {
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
  const t0 = performance.now();
  const developed = generate(urdf, { symbolic }, progressPoster(req, 'generate'));
  const t1 = performance.now();
  let reduced;
  try {
    reduced = reduce(developed, {}, progressPoster(req, 'reduce'));
  } finally {
    developed.free();
  }
  const t2 = performance.now();
  if (model) model.free();
  model = reduced;
  graphs = null;
  const ne = getGraph('newton_euler');
  const red = getGraph('reduced');
  const st = model.stats();
  return {
    fileName,
    robotName: model.robotName,
    dofNames: Array.from(model.dofNames),
    symbolic: model.symbolic,
    parameterNames: Array.from(model.parameterNames()),
    expressions: model.expressions().map((e) => ({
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
    graphs: {
      newton_euler: ne.map((g) => g.name),
      reduced: red.map((g) => g.name),
      errors: [graphs.newton_eulerError, graphs.reducedError].filter(Boolean),
    },
    timings: { generateMs: t1 - t0, reduceMs: t2 - t1 },
  };
}

function handle(msg) {
  const { req, op } = msg;
  switch (op) {
    case 'hello':
      return { version: version(), robots: bundledRobots().map((r) => ({ id: r.id, name: r.name })) };
    case 'load':
      return load(msg);
    case 'latex': {
      if (!model) throw new Error('no model loaded');
      return { developed: model.latex(msg.name, 'developed'), reduced: model.latex(msg.name, 'reduced') };
    }
    case 'graph': {
      if (!model) throw new Error('no model loaded');
      const g = getGraph(msg.which)[msg.index];
      if (!g) throw new Error(`no graph equation ${msg.which}[${msg.index}]`);
      return { name: g.name, latex: g.latex };
    }
    case 'export': {
      if (!model) throw new Error('no model loaded');
      return { text: exportModel(model, msg.target) };
    }
    default:
      throw new Error(`unknown request ${op}`);
  }
}

self.onmessage = async (ev) => {
  const msg = ev.data;
  try {
    await ready;
  } catch (e) {
    postMessage({ req: msg.req, ok: false, fatal: true, message: `could not start the WebAssembly module: ${errorMessage(e)}` });
    return;
  }
  try {
    postMessage({ req: msg.req, ok: true, result: handle(msg) });
  } catch (e) {
    // A wasm trap (RuntimeError) leaves the instance unusable: tell the page to drop this worker.
    const fatal = typeof WebAssembly !== 'undefined' && e instanceof WebAssembly.RuntimeError;
    postMessage({ req: msg.req, ok: false, fatal, message: errorMessage(e) });
  }
};
