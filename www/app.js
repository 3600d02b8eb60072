// symdyn page. No framework. All text that can come from a URDF is inserted with textContent;
// the only HTML inserted is KaTeX's output for LaTeX produced (and escaped) by the Rust side.
//
// Workers: the model worker holds the Model shown on the page and answers LaTeX / export requests;
// a load runs in a separate job worker which becomes the model worker when it succeeds. Cancel
// terminates the job worker only, so the shown model stays usable. A spare worker is kept warm.
//
// Start-up (see the boot script in index.html): the wasm module is compiled once by the page and handed to
// every worker (so each worker only instantiates it, and code tiered up in one is used by all); the first
// worker is started and asked for the PUMA 560 before CSS, KaTeX and this file are loaded.
//
// Timings: window.symdynTimings = { loadToRendered, lastRobotMs, fullyRendered, marks, loads }.
//   loadToRendered  ms from navigation start until the first model's featured expression (H11) and every other
//                   open expression on screen show their first screenful (long sums: the first rows; the rest is
//                   rendered in the background, done at fullyRendered)
//   lastRobotMs     ms from the start of the last load until its expressions were listed
//   marks           [{name, start, end}] (ms since navigation start) from the page and the workers
//   loads           [{label, ms, breakdown: {phase: ms}}] per finished load

const boot = window.__symdynBoot ?? null;
window.symdynTimings = { loadToRendered: null, lastRobotMs: null, fullyRendered: null, marks: [], loads: [] };
const T = window.symdynTimings;
function measure(name, start, end = performance.now()) {
  T.marks.push({ name, start, end });
  try {
    performance.measure(name, { start, end });
  } catch {}
  return end;
}
measure('app.js evaluated', 0);

const WORKER_URL = new URL('./worker.js', import.meta.url);
const WASM_URL = new URL('./pkg/symdyn_bg.wasm', import.meta.url);
// The compiled module shared by all workers (null: each worker fetches and compiles it itself).
const wasmModule = boot?.module ?? compileWasm();
function compileWasm() {
  const slow = () => fetch(WASM_URL).then((r) => r.arrayBuffer()).then((b) => WebAssembly.compile(b));
  const p = WebAssembly.compileStreaming ? WebAssembly.compileStreaming(fetch(WASM_URL)).catch(slow) : slow();
  return p.catch(() => null);
}
const LONG_ADDENDS = 60; // collapsed by default above this many addends (developed form)
const HUGE_ADDENDS = 3000; // rendering asks for confirmation above this many
const MAX_FILE_BYTES = 32 * 1024 * 1024;

const $ = (id) => document.getElementById(id);
const el = (tag, props = {}, ...children) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(props)) {
    if (k === 'class') e.className = v;
    else if (k === 'text') e.textContent = v;
    else if (k === 'dataset') Object.assign(e.dataset, v);
    else if (k in e) e[k] = v;
    else e.setAttribute(k, v);
  }
  for (const c of children) if (c != null) e.append(c);
  return e;
};

class Cancelled extends Error {
  constructor() {
    super('cancelled');
    this.name = 'Cancelled';
  }
}

// ---------------------------------------------------------------- worker wrapper

let nextReq = 1;
let workerCount = 0;
class SymdynWorker {
  /** @param {object} [b] the boot object of index.html: adopt its worker, its buffered replies and requests -1, -2 */
  constructor(b) {
    this.id = ++workerCount;
    this.pending = new Map();
    this.dead = false;
    const workerError = (ev) => {
      ev?.preventDefault?.();
      this.fail(new Error(ev?.message ? `worker error: ${ev.message}` : 'the worker failed to start (is pkg/ built?)'));
    };
    if (b) {
      this.worker = b.worker;
      this.gate = b.gate;
      this.early = new Map([-1, -2].map((req) => [req, this.expect(req)]));
    } else {
      this.worker = new Worker(WORKER_URL, { type: 'module' });
      this.gate = wasmModule.then((module) => this.worker.postMessage({ req: 0, op: 'init', module: module ?? undefined }));
    }
    this.worker.onmessage = (ev) => this.receive(ev.data);
    this.worker.onerror = workerError;
    if (b) {
      for (const m of b.msgs.splice(0)) this.receive(m);
      if (b.error) workerError(b.error instanceof Error ? { message: b.error.message } : b.error);
    }
  }
  receive(m) {
    syncBootMarks();
    if (m.marks) for (const k of m.marks) measure(`worker ${this.id}: ${k.name}`, k.start - performance.timeOrigin, k.end - performance.timeOrigin);
    const p = this.pending.get(m.req);
    if (!p) return;
    if (m.progress) {
      p.lastProgress = m.progress;
      p.onProgress?.(m.progress);
      return;
    }
    this.pending.delete(m.req);
    if (m.result?.robotName != null) measure(`worker ${this.id}: load reply received`, performance.now());
    if (m.ok) p.resolve(m.result);
    else {
      if (m.fatal) this.dead = true;
      p.reject(new Error(m.message));
    }
  }
  expect(req) {
    const p = {};
    p.promise = new Promise((resolve, reject) => Object.assign(p, { resolve, reject }));
    p.promise.catch(() => {});
    this.pending.set(req, p);
    return p;
  }
  /** The reply to a request sent by the boot script (still pending or already arrived). */
  adopt(req, onProgress) {
    const p = this.early?.get(req);
    if (!p) return Promise.reject(new Error(`no early request ${req}`));
    p.onProgress = onProgress;
    if (p.lastProgress) onProgress?.(p.lastProgress);
    return p.promise;
  }
  call(op, args = {}, onProgress) {
    if (this.dead) return Promise.reject(new Error('the worker stopped; reload the robot'));
    const req = nextReq++;
    const p = this.expect(req);
    p.onProgress = onProgress;
    this.gate.then(() => this.worker.postMessage({ req, op, ...args }));
    return p.promise;
  }
  fail(err) {
    this.dead = true;
    for (const p of this.pending.values()) p.reject(err);
    this.pending.clear();
  }
  /** Expression LaTeX: requests made in the same task go to the worker as one message. */
  latex(name) {
    if (!this.batch) {
      const batch = (this.batch = { names: [], waiters: [] });
      queueMicrotask(() => {
        this.batch = null;
        this.call('latex', { names: batch.names }).then(
          (out) => batch.waiters.forEach((w, i) => (out[i]?.error ? w.reject(new Error(out[i].error)) : w.resolve(out[i]))),
          (e) => batch.waiters.forEach((w) => w.reject(e)));
      });
    }
    return new Promise((resolve, reject) => {
      this.batch.names.push(name);
      this.batch.waiters.push({ resolve, reject });
    });
  }
  terminate() {
    this.worker.terminate();
    this.fail(new Cancelled());
  }
}

let modelWorker = null; // holds the displayed model
let spare = null; // warm worker with no model
let job = null; // { worker, seq, cancelled }
let seqCounter = 0;
let shown = null; // { seq, info, source, options }

function takeWorker() {
  if (spare && !spare.dead) {
    const w = spare;
    spare = null;
    return w;
  }
  return new SymdynWorker();
}
function warmSpare() {
  if (!spare || spare.dead) {
    spare = new SymdynWorker();
    spare.call('hello').catch(() => {});
  }
}

// ---------------------------------------------------------------- status, progress, errors

const PHASE_NAMES = {
  parse: 'reading URDF',
  robot: 'reading URDF',
  newton_euler: 'Newton–Euler graph',
  graph: 'calculating graph',
  develop: 'full development',
  developed: 'full development',
  analytic: 'full development',
  christoffel: 'Christoffel symbols',
  trig: 'trigonometric identities',
  unite: 'uniting addends',
  identical: 'identical expressions',
};

function setState(s) {
  document.body.dataset.state = s;
}
function showStatus(text) {
  $('status').textContent = text;
}
function showError(text) {
  const box = $('error');
  box.textContent = text;
  box.hidden = !text;
}
function showProgress(p) {
  const box = $('progress');
  if (!p) {
    box.hidden = true;
    return;
  }
  box.hidden = false;
  const phase = PHASE_NAMES[p.phase] ?? p.phase ?? '';
  $('progress-phase').textContent = `${p.stage === 'reduce' ? 'reduce' : 'generate'}: ${phase}`;
  const frac = p.total > 0 ? Math.min(1, p.done / p.total) : 0;
  $('progress-count').textContent = p.total > 0 ? `${p.done} / ${p.total}` : '';
  $('progress-bar').style.width = `${(frac * 100).toFixed(1)}%`;
  box.querySelector('[role=progressbar]').setAttribute('aria-valuenow', String(Math.round(frac * 100)));
}

// ---------------------------------------------------------------- loading

function currentOptions() {
  return { symbolic: document.querySelector('input[name=mode]:checked')?.value === 'symbolic' };
}

/** Put the robot menu and the mode switch back to what the shown model is. */
function syncControls() {
  if (!shown) return;
  $('robot-select').value = shown.source.kind === 'bundled' ? shown.source.id : '';
  const mode = shown.options.symbolic ? 'symbolic' : 'numeric';
  const r = document.querySelector(`input[name=mode][value=${mode}]`);
  if (r) r.checked = true;
}

function cancelJob(quiet) {
  if (!job) return;
  job.cancelled = true;
  job.worker.terminate();
  job = null;
  showProgress(null);
  setState(shown ? 'ready' : 'empty');
  if (!quiet) {
    syncControls();
    showStatus(shown ? `Cancelled. Still showing ${shown.info.robotName}.` : 'Cancelled.');
    markFinished();
  }
  setTimeout(warmSpare, 0);
}

let finishedLoads = 0;
/** Count finished loads in body[data-finished] (success, error or cancel) once nothing is running. */
function markFinished() {
  if (!job) document.body.dataset.finished = String(++finishedLoads);
}

async function loadRobot(source, label, early) {
  try {
    await loadRobotInner(source, label, early);
  } finally {
    markFinished();
  }
}

const sameJSON = (a, b) => JSON.stringify(a) === JSON.stringify(b);

/** early: {worker, req, source, options, t0} when the boot script already asked that worker for this load. */
async function loadRobotInner(source, label, early) {
  cancelJob(true);
  const options = currentOptions();
  const seq = ++seqCounter;
  if (early && !(sameJSON(early.source, source) && sameJSON(early.options, options))) early = null;
  const t0 = early ? early.t0 : performance.now();
  const worker = early ? early.worker : takeWorker();
  if (spare === worker) spare = null;
  const myJob = { worker, seq, cancelled: false };
  job = myJob;
  setState('busy');
  showError('');
  showStatus(`Loading ${label}…`);
  showProgress({ stage: 'generate', phase: 'parse', done: 0, total: 0 });
  let info;
  try {
    const onProgress = (p) => {
      if (job === myJob) showProgress(p);
    };
    info = await (early ? worker.adopt(early.req, onProgress) : worker.call('load', { source, options, latex: ['H11'] }, onProgress));
  } catch (e) {
    if (myJob.cancelled || e instanceof Cancelled) return;
    job = null;
    showProgress(null);
    if (!worker.dead && !spare) spare = worker;
    else if (worker !== spare) worker.terminate();
    setState(shown ? 'ready' : 'error');
    showStatus(shown ? `Still showing ${shown.info.robotName}.` : '');
    syncControls();
    showError(`Could not load ${label}: ${e.message}`);
    return;
  }
  if (myJob.cancelled) return;
  job = null;
  showProgress(null);
  const old = modelWorker;
  modelWorker = worker;
  if (old) old.terminate();
  const tReply = measure(`load ${seq} (${label}): reply`, t0);
  pauseBackground(true);
  background.length = 0; // jobs of the previous model
  shown = { seq, info, source, options, label };
  renderModel(info);
  const tListed = performance.now();
  const ms = tListed - t0;
  measure(`load ${seq}: model and expressions listed`, tReply, tListed);
  T.lastRobotMs = ms;
  T.loads.push({ seq, label, ms, breakdown: loadBreakdown(worker, t0, tReply, tListed) });
  $('timing').textContent =
    `generate ${fmtMs(info.timings.generateMs)}, reduce ${fmtMs(info.timings.reduceMs)}, ` +
    `listed ${fmtMs(ms)} after loading started`;
  showStatus(`Loaded ${info.robotName} (${info.dofNames.length} DOF) in ${fmtMs(ms)}.`);
  setState('ready');
  document.body.dataset.seq = String(seq);
  const first = T.loadToRendered == null;
  if (first) {
    // The bench measures page load -> first model with H11 (or the first expression) rendered.
    const featured = document.querySelector('#expr-list details.expr[data-name="H11"]') ?? document.querySelector('#expr-list details.expr');
    if (featured) {
      featured.open = true;
      featured._visible = true;
      maybeRender(featured);
    }
  }
  await afterVisibleRendered();
  if (shown?.seq !== seq) return;
  measure(`load ${seq}: visible expressions rendered`, tListed);
  pauseBackground(false);
  if (first) {
    T.loadToRendered = performance.now(); // since navigation start
    document.body.dataset.firstRendered = 'true';
  }
  // Then, off the critical path: the rest of long expressions, the graph equations, a warm spare worker.
  addGraphGroups(info, seq, worker);
  setTimeout(warmSpare, 50);
  backgroundDone().then(() => {
    if (shown?.seq !== seq) return;
    const t = performance.now();
    measure(`load ${seq}: background rendering done`, tListed, t);
    if (first) T.fullyRendered = t;
  });
}

/** Where the time of one load went: the worker's phases (from its marks) and the page's steps, in ms. */
function loadBreakdown(worker, t0, tReply, tListed) {
  syncBootMarks();
  const out = {};
  const add = (k, v) => (out[k] = Math.round(((out[k] ?? 0) + v) * 10) / 10);
  const prefix = `worker ${worker.id}: `;
  let busyStart = null;
  let busyEnd = null;
  for (const m of T.marks) {
    if (m.start < t0 - 0.5 || m.end > tReply + 0.5) continue;
    if (m.name.startsWith('boot: ')) add(m.name.slice(6), m.end - m.start);
    else if (m.name === 'app.js evaluated') add('navigation -> app.js evaluated (in parallel)', m.end - m.start);
    else if (m.name.startsWith(prefix) && m.end > m.start) {
      const k = m.name.slice(prefix.length);
      add(k === 'worker evaluated' ? 'worker created -> evaluated' : k, m.end - m.start);
      if (k === 'generate') busyStart = m.start;
      if (busyStart != null) busyEnd = Math.max(busyEnd ?? 0, m.end);
    }
  }
  if (busyStart != null) {
    add('load request -> generate starts', busyStart - t0);
    add('reply transfer', tReply - busyEnd);
  }
  add('page: model summary and list', tListed - tReply);
  return out;
}

let bootMarksCopied = 0;
function syncBootMarks() {
  const ms = boot?.marks ?? [];
  for (; bootMarksCopied < ms.length; bootMarksCopied++) measure(`boot: ${ms[bootMarksCopied].name}`, ms[bootMarksCopied].start, ms[bootMarksCopied].end);
}

function whenIdle(fn) {
  if (window.requestIdleCallback) requestIdleCallback(fn, { timeout: 300 });
  else setTimeout(fn, 30);
}

function fmtMs(ms) {
  return ms < 1000 ? `${Math.round(ms)} ms` : `${(ms / 1000).toFixed(2)} s`;
}

async function loadFile(file) {
  if (!file) return;
  try {
    await loadFileInner(file);
  } finally {
    markFinished();
  }
}

async function loadFileInner(file) {
  if (file.size > MAX_FILE_BYTES) {
    showError(`Could not load ${file.name}: the file is ${(file.size / 1048576).toFixed(1)} MB; the limit is 32 MB.`);
    return;
  }
  let text;
  try {
    text = await file.text();
  } catch (e) {
    showError(`Could not read ${file.name}: ${e.message}`);
    return;
  }
  $('robot-select').value = '';
  await loadRobot({ kind: 'text', text, fileName: file.name }, file.name);
}

// ---------------------------------------------------------------- rendering: model summary

function countsText(c) {
  if (!c) return '—';
  return `${c.addends} addends · ${c.mul} mul · ${c.add} add · ${c.trig} trig`;
}

function renderModel(info) {
  $('model').hidden = false;
  $('expressions').hidden = false;
  $('robot-name').textContent = info.robotName;
  $('robot-mode').textContent = info.symbolic ? 'symbolic parameters' : 'numeric parameters';
  const dofs = $('dof-names');
  dofs.replaceChildren();
  info.dofNames.forEach((n, i) => {
    dofs.append(el('span', { class: 'dof', text: `q${i + 1} = ${n}` }));
  });
  const hasParams = info.symbolic && info.parameterNames.length > 0;
  $('params-dt').hidden = !hasParams;
  $('param-names').hidden = !hasParams;
  $('param-names').textContent = hasParams ? info.parameterNames.join(', ') : '';
  renderChart(info.stats);
  renderChosen(info.stats.chosen);
  renderDownloads(info);
  const t = performance.now();
  renderExpressionList(info);
  measure('renderExpressionList', t);
}

function renderChart(stats) {
  const rows = stats.phases.map((p) => ({ label: p.label || p.phase, key: p.phase, ...p.counts }));
  const ne = stats.newtonEuler;
  if (ne) rows.push({ label: 'Newton–Euler graph (starting model)', key: 'newton_euler', addends: null, nodes: ne.nodes, mul: ne.mul, add: ne.add, trig: ne.trig });
  const max = Math.max(1, ...rows.map((r) => r.mul + r.add + r.trig));
  const chart = $('phase-chart');
  chart.replaceChildren();
  for (const r of rows) {
    const total = r.mul + r.add + r.trig;
    const bar = el('div', { class: 'bar', title: `${r.mul} mul, ${r.add} add, ${r.trig} trig` });
    for (const k of ['mul', 'add', 'trig']) {
      const seg = el('span', { class: `seg ${k}` });
      seg.style.width = `${((100 * r[k]) / max).toFixed(2)}%`;
      bar.append(seg);
    }
    const extra = r.addends != null ? `${r.addends} addends, ` : r.nodes != null ? `${r.nodes} nodes, ` : '';
    chart.append(
      el('div', { class: `chart-row ${r.key === 'newton_euler' ? 'ref' : ''}`, dataset: { phase: r.key } },
        el('div', { class: 'chart-label', text: r.label }),
        bar,
        el('div', { class: 'chart-num', text: `${extra}${r.mul} mul + ${r.add} add + ${r.trig} trig = ${total}` }))
    );
  }
  $('dropped').textContent = stats.droppedAddends
    ? `${stats.droppedAddends} addends were dropped as cancelled within the coefficient tolerance.`
    : '';
}

function renderChosen(chosen) {
  const tbody = $('chosen').querySelector('tbody');
  tbody.replaceChildren();
  const ops = (c) => (c ? `${c.mul} / ${c.add} / ${c.trig}` : '—');
  for (const c of chosen) {
    const tr = el('tr', { dataset: { output: c.output, form: c.form } },
      el('th', { text: c.output }),
      el('td', { class: 'form', text: c.form }),
      el('td', { class: c.form === 'closed' ? 'win' : '', text: ops(c.closed) }),
      el('td', { class: c.form === 'recursive' ? 'win' : '', text: ops(c.recursive) }));
    tbody.append(tr);
  }
}

// ---------------------------------------------------------------- downloads

export const TARGETS = [
  { target: 'c', label: 'C source', suffix: '_dynamics.c', mime: 'text/x-c' },
  { target: 'c-header', label: 'C header', suffix: '_dynamics.h', mime: 'text/x-c' },
  { target: 'rust', label: 'Rust', suffix: '_dynamics.rs', mime: 'text/x-rust' },
  { target: 'js', label: 'JavaScript', suffix: '_dynamics.js', mime: 'text/javascript' },
  { target: 'ts', label: 'TypeScript', suffix: '_dynamics.ts', mime: 'text/plain' },
  { target: 'python', label: 'Python', suffix: '_dynamics.py', mime: 'text/x-python' },
  { target: 'numpy', label: 'NumPy', suffix: '_dynamics_numpy.py', mime: 'text/x-python' },
  { target: 'matlab', label: 'MATLAB / Octave', suffix: '_dynamics.m', mime: 'text/plain' },
  { target: 'latex', label: 'LaTeX', suffix: '_dynamics.tex', mime: 'application/x-tex' },
];

/** File-name stem from a robot name: letters, digits and _ only, never empty, not starting with a digit. */
export function sanitizeName(name) {
  let s = String(name ?? '').normalize('NFKD').replace(/[^A-Za-z0-9_]+/g, '_').replace(/_+/g, '_').replace(/^_+|_+$/g, '');
  if (!s) s = 'robot';
  if (/^[0-9]/.test(s)) s = 'robot_' + s;
  return s.slice(0, 64);
}

function renderDownloads(info) {
  const box = $('downloads');
  box.replaceChildren();
  // the same identifier the generated code uses (its #include and function names), when the module gives it
  const stem = info.fileStem || sanitizeName(info.robotName);
  for (const t of TARGETS) {
    const fileName = stem + t.suffix;
    const b = el('button', { type: 'button', class: 'download', dataset: { target: t.target }, title: fileName },
      el('span', { class: 'dl-label', text: t.label }), el('span', { class: 'dl-file', text: fileName }));
    b.addEventListener('click', () => download(t, fileName, b));
    box.append(b);
  }
}

async function download(t, fileName, button) {
  if (!modelWorker) return;
  button.disabled = true;
  try {
    const { text } = await modelWorker.call('export', { target: t.target });
    const url = URL.createObjectURL(new Blob([text], { type: `${t.mime};charset=utf-8` }));
    const a = el('a', { href: url, download: fileName });
    a.style.display = 'none';
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 30000);
  } catch (e) {
    if (!(e instanceof Cancelled)) showError(`Export to ${t.label} failed: ${e.message}`);
  } finally {
    button.disabled = false;
  }
}

// ---------------------------------------------------------------- expressions list (lazy KaTeX)

const KIND_TITLES = {
  P: 'Joint forces P_i',
  H: 'Inertia matrix H_ij',
  C: 'Coriolis and centrifugal coefficients C_ijk',
  hG: 'Gravity terms hG_i',
};
const FIRST_ROWS = 8; // rows of a long aligned sum rendered at once (KaTeX output is costly to lay out); the rest in the background
const CHUNK_ROWS = 12; // rows per background KaTeX call
let observer = null;
let inflight = new Set();

function katexReady() {
  if (window.katex) return Promise.resolve(window.katex);
  return new Promise((resolve, reject) => {
    const tick = () => (window.katex ? resolve(window.katex) : document.readyState === 'complete' ? reject(new Error('KaTeX did not load (vendor/katex missing?)')) : setTimeout(tick, 20));
    tick();
  });
}

const KATEX_OPTIONS = { displayMode: true, throwOnError: true, strict: 'ignore', trust: false, maxExpand: 100000, maxSize: 50 };

/** While the worker computes the first model the page is idle: run KaTeX once on a typical sum so its code is
 * compiled by the JS engine before the first real expression arrives. */
function warmKatex() {
  katexReady().then((katex) => {
    const t = performance.now();
    const row = '- 0.0010965653999999998 s_{2} c_{2} s_{3}^{2} c_{4} c_{5}^{2} s_{6}^{2} + 5.8 \\cdot 10^{-5} \\cos\\left(q_{2} - q_{3}\\right) \\dot{q}_{1}';
    try {
      for (let i = 0; i < 3; i++) katex.renderToString(`\\begin{aligned}H_{11} ={} & ${row} \\\\\n & ${row}\\end{aligned}`, KATEX_OPTIONS);
    } catch {}
    measure('KaTeX warm-up', t);
  }, () => {});
}

/** Top-level rows of `\begin{aligned} lhs & row \\ & row ... \end{aligned}`, or null when it is not that simple shape. */
function alignedRows(tex) {
  const m = /^\s*\\begin\{aligned\}([\s\S]*)\\end\{aligned\}\s*$/.exec(tex);
  if (!m || /\\begin\{/.test(m[1])) return null;
  const rows = m[1].split(/\\\\\s*\n/);
  for (const r of rows) {
    let depth = 0;
    for (let i = 0; i < r.length; i++) {
      const c = r[i];
      if (c === '\\') i++;
      else if (c === '{') depth++;
      else if (c === '}' && --depth < 0) return null;
    }
    if (depth !== 0) return null;
    if ((r.match(/\\left\b/g) ?? []).length !== (r.match(/\\right\b/g) ?? []).length) return null;
  }
  const amp = rows[0].search(/(^|[^\\])&/);
  if (amp < 0) return null;
  const lhs = rows[0].slice(0, rows[0][amp] === '&' ? amp : amp + 1);
  return { rows, lhs };
}

// Background queue (rest of long sums, graph-equation entries), one job per idle period so the page stays
// responsive. Paused while a load waits for its visible expressions, so they are painted first.
const background = [];
let backgroundRunning = false;
let backgroundWaiters = [];
let backgroundPaused = false;
function runBackground() {
  if (backgroundRunning || backgroundPaused) return;
  backgroundRunning = true;
  const step = () => {
    if (backgroundPaused) {
      backgroundRunning = false;
      return;
    }
    const job = background.shift();
    if (!job) {
      backgroundRunning = false;
      backgroundWaiters.splice(0).forEach((r) => r());
      return;
    }
    if (!job.target || job.target.isConnected) job.run();
    whenIdle(step);
  };
  whenIdle(step);
}
function pauseBackground(paused) {
  backgroundPaused = paused;
  if (!paused) runBackground();
}
function backgroundDone() {
  return new Promise((r) => {
    backgroundWaiters.push(r);
    if (!backgroundRunning && !background.length) r();
    else runBackground();
  });
}

function katexInto(katex, target, src, tex) {
  try {
    katex.render(src, target, KATEX_OPTIONS);
  } catch (e) {
    target.replaceChildren(el('pre', { class: 'tex-src', text: tex }), el('p', { class: 'error-inline', text: `KaTeX could not render this: ${e.message}` }));
  }
}

async function renderTex(target, tex) {
  // Alignment markers need an environment; the Rust side normally provides \begin{aligned}.
  const src = /(^|[^\\])&|\\\\/.test(tex) && !/\\begin\{/.test(tex) ? `\\begin{aligned}${tex}\\end{aligned}` : tex;
  let katex;
  try {
    katex = await katexReady();
  } catch (e) {
    target.replaceChildren(el('pre', { class: 'tex-src', text: tex }), el('p', { class: 'error-inline', text: e.message }));
    return;
  }
  const split = src.length > 4000 ? alignedRows(src) : null;
  if (!split || split.rows.length <= FIRST_ROWS + 4) {
    katexInto(katex, target, src, tex);
    return;
  }
  // A long sum: the first rows now, the others in chunks later; continuation chunks put a \phantom of the
  // left-hand side before their first '&' so that every chunk aligns on the same column.
  const { rows, lhs } = split;
  target.replaceChildren();
  const chunk = (from, to) => {
    const div = el('div', { class: from ? 'tex-chunk cont' : 'tex-chunk' });
    target.append(div);
    let body = rows.slice(from, to).join(' \\\\\n');
    if (from) body = `\\phantom{${lhs}}${body}`;
    return () => katexInto(katex, div, `\\begin{aligned}${body}\\end{aligned}`, tex);
  };
  chunk(0, FIRST_ROWS)();
  for (let from = FIRST_ROWS; from < rows.length; from += CHUNK_ROWS) {
    const run = chunk(from, from + CHUNK_ROWS);
    background.push({ target, run });
  }
  runBackground();
}

function makeEntry({ key, title, badge, sub, addends, load }) {
  const d = el('details', { class: 'expr', dataset: { key, search: `${key} ${title}`.toLowerCase() } });
  const long = addends > LONG_ADDENDS;
  d.open = !long;
  if (long) d.classList.add('long');
  d.append(
    el('summary', {},
      el('span', { class: 'expr-name', text: title }),
      badge ? el('span', { class: 'kind', text: badge }) : null,
      el('span', { class: 'expr-counts', text: sub })));
  const body = el('div', { class: 'expr-body' });
  d.append(body);
  d._state = 'idle'; // idle | loading | done
  d._load = load;
  d._visible = false;
  d.addEventListener('toggle', () => maybeRender(d));
  return d;
}

function maybeRender(d) {
  if (d._state !== 'idle' || !d.open || d.hidden) return;
  if (!d._visible && !isOnScreen(d)) return;
  d._state = 'loading';
  const body = d.lastChild;
  body.replaceChildren(el('p', { class: 'note', text: 'rendering…' }));
  const p = d._load(body).then(
    () => {
      d._state = 'done';
      observer?.unobserve(d);
    },
    (e) => {
      if (e instanceof Cancelled) {
        d._state = 'idle';
        return;
      }
      d._state = 'done';
      body.replaceChildren(el('p', { class: 'error-inline', text: e.message }));
    });
  inflight.add(p);
  p.finally(() => inflight.delete(p));
}

function isOnScreen(e) {
  const r = e.getBoundingClientRect();
  return r.bottom >= -200 && r.top <= innerHeight + 200;
}

/** Resolves when every open entry on screen has rendered (its first screenful) and been painted. */
async function afterVisibleRendered() {
  for (;;) {
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    // Entries the IntersectionObserver has not reported yet (its callbacks may come after the frames).
    for (const d of document.querySelectorAll('#expr-list details.expr[open]')) if (d._state === 'idle' && !d.hidden && isOnScreen(d)) maybeRender(d);
    if (!inflight.size) return;
    while (inflight.size) await Promise.allSettled([...inflight]);
  }
}

function texBlock(label, counts, target) {
  const box = el('section', { class: label === 'developed' ? 'before' : 'after' },
    el('h4', { text: label === 'developed' ? 'fully developed' : 'reduced' }),
    el('div', { class: 'counts', text: countsText(counts) }));
  const tex = el('div', { class: 'tex' });
  box.append(tex);
  target.append(box);
  return tex;
}

function newObserver() {
  observer?.disconnect();
  observer = new IntersectionObserver(
    (entries) => {
      for (const en of entries) {
        en.target._visible = en.isIntersecting;
        if (en.isIntersecting) maybeRender(en.target);
      }
    },
    { rootMargin: '300px 0px' });
}

function renderExpressionList(info) {
  newObserver();
  let t = performance.now();
  // Removing the previous model's entries (tens of thousands of KaTeX nodes) takes long: hide them now and
  // take them out of the document when the page is idle.
  const old = $('expr-list');
  const list = el('div', { id: 'expr-list' });
  old.removeAttribute('id');
  old.hidden = true;
  old.before(list);
  whenIdle(() => old.remove());
  t = measure('list swapped', t);
  const seq = shown.seq;
  const worker = modelWorker;
  const groups = new Map();
  for (const e of info.expressions) {
    if (!groups.has(e.kind)) groups.set(e.kind, []);
    groups.get(e.kind).push(e);
  }
  const frag = document.createDocumentFragment();
  const allEntries = [];
  for (const [kind, exprs] of groups) {
    const g = el('section', { class: 'group', dataset: { kind } }, el('h3', { text: `${KIND_TITLES[kind] ?? kind} (${exprs.length})` }));
    for (const e of exprs) {
      const addends = Math.max(e.developed?.addends ?? 0, e.reduced?.addends ?? 0);
      const sub = `${e.developed?.addends ?? '?'} → ${e.reduced?.addends ?? '?'} addends, ${e.developed?.mul ?? '?'} → ${e.reduced?.mul ?? '?'} mul`;
      const entry = makeEntry({
        key: e.name,
        title: e.name,
        badge: e.kind,
        sub,
        addends,
        load: async (body) => {
          if (addends > HUGE_ADDENDS) await confirmHuge(body, addends);
          // LaTeX that came with the load reply (the featured H11), else one batched request per task.
          const r = info.latex?.[e.name] ?? (await worker.latex(e.name));
          if (info.latex) delete info.latex[e.name];
          if (shown?.seq !== seq) throw new Cancelled();
          body.replaceChildren();
          const pair = el('div', { class: 'pair' });
          body.append(pair);
          const a = texBlock('developed', e.developed, pair);
          const b = texBlock('reduced', e.reduced, pair);
          const t = performance.now();
          await renderTex(b, r.reduced);
          await renderTex(a, r.developed);
          measure(`KaTeX ${e.name}`, t);
        },
      });
      entry.dataset.name = e.name;
      g.append(entry);
      allEntries.push(entry);
    }
    frag.append(g);
  }
  t = measure('list built', t);
  list.append(frag);
  for (const e of allEntries) observer.observe(e);
  t = measure('list appended', t);
  applyFilter();
  measure('list filtered', t);
}

/** The graph equations (hundreds of entries) are listed after the expressions have been rendered. */
async function addGraphGroups(info, seq, worker) {
  let names;
  const t = performance.now();
  try {
    names = await worker.call('graphNames');
  } catch (e) {
    if (shown?.seq === seq && !(e instanceof Cancelled)) $('expr-list').append(el('p', { class: 'error-inline', text: `graph equations: ${e.message}` }));
    return;
  }
  if (shown?.seq !== seq) return;
  const graphTitles = { newton_euler: 'Newton–Euler calculating graph (starting model)', reduced: 'Reduced calculating graph' };
  const list = $('expr-list');
  const GRAPH_CHUNK = 100;
  for (const which of ['newton_euler', 'reduced']) {
    const ns = names[which] ?? [];
    if (!ns.length) continue;
    const g = el('section', { class: 'group graph', dataset: { kind: which } }, el('h3', { text: `${graphTitles[which]} (${ns.length} equations)` }));
    list.append(g);
    for (let from = 0; from < ns.length; from += GRAPH_CHUNK) background.push({ target: g, run: () => addGraphEntries(g, which, ns, from, Math.min(ns.length, from + GRAPH_CHUNK), seq, worker) });
  }
  if (names.errors?.length) list.append(el('p', { class: 'error-inline', text: names.errors.join('; ') }));
  background.push({ target: list, run: () => measure(`load ${seq}: graph equations listed`, t) });
  applyFilter();
  runBackground();
}

function addGraphEntries(g, which, ns, from, to, seq, worker) {
  const frag = document.createDocumentFragment();
  const allEntries = [];
  const terms = filterTerms();
  for (let index = from; index < to; index++) {
    const name = ns[index];
    {
      const entry = makeEntry({
        key: `${which}:${name}`,
        title: name,
        badge: which === 'reduced' ? 'reduced graph' : 'NE graph',
        sub: '',
        addends: 0,
        load: async (body) => {
          const r = await worker.call('graph', { which, index });
          if (shown?.seq !== seq) throw new Cancelled();
          const tex = el('div', { class: 'tex' });
          body.replaceChildren(tex);
          await renderTex(tex, r.latex);
        },
      });
      entry.hidden = !matches(entry, terms);
      frag.append(entry);
      allEntries.push(entry);
    }
  }
  g.append(frag);
  for (const e of allEntries) observer.observe(e);
  updateFilterCount();
}

function confirmHuge(body, addends) {
  return new Promise((resolve) => {
    const b = el('button', { type: 'button', text: `Render ${addends} addends (may take a while)` });
    b.addEventListener('click', () => resolve(), { once: true });
    body.replaceChildren(el('p', { class: 'note', text: 'This expression is very long.' }), b);
  });
}

function filterTerms() {
  return $('filter').value.trim().toLowerCase().split(/\s+/).filter(Boolean);
}
function matches(d, terms) {
  return !terms.length || terms.some((t) => d.dataset.search.includes(t));
}
function applyFilter() {
  const terms = filterTerms();
  for (const d of document.querySelectorAll('#expr-list details.expr')) d.hidden = !matches(d, terms);
  updateFilterCount(terms);
}
/** Hide groups without a matching entry, show "k of n"; graph groups still being filled count as they are. */
function updateFilterCount(terms = filterTerms()) {
  let shownCount = 0;
  let total = 0;
  for (const g of document.querySelectorAll('#expr-list .group')) {
    const ds = g.querySelectorAll('details.expr');
    let any = false;
    for (const d of ds) {
      total++;
      if (!d.hidden) {
        any = true;
        shownCount++;
      }
    }
    g.hidden = !any && (ds.length > 0 || terms.length > 0);
  }
  $('filter-count').textContent = terms.length ? `${shownCount} of ${total}` : `${total} entries`;
}

// ---------------------------------------------------------------- wiring

function setupDrop() {
  let depth = 0;
  const overlay = $('drop-overlay');
  const hasFiles = (ev) => [...(ev.dataTransfer?.types ?? [])].includes('Files');
  document.addEventListener('dragenter', (ev) => {
    if (!hasFiles(ev)) return;
    ev.preventDefault();
    depth++;
    overlay.classList.add('on');
  });
  document.addEventListener('dragover', (ev) => {
    if (!hasFiles(ev)) return;
    ev.preventDefault();
    ev.dataTransfer.dropEffect = 'copy';
  });
  document.addEventListener('dragleave', () => {
    depth = Math.max(0, depth - 1);
    if (!depth) overlay.classList.remove('on');
  });
  document.addEventListener('drop', (ev) => {
    if (!hasFiles(ev)) return;
    ev.preventDefault();
    depth = 0;
    overlay.classList.remove('on');
    loadFile(ev.dataTransfer.files[0]);
  });
}

async function main() {
  setupDrop();
  $('cancel').addEventListener('click', () => cancelJob(false));
  $('file-input').addEventListener('change', (ev) => {
    const f = ev.target.files?.[0];
    ev.target.value = '';
    loadFile(f);
  });
  let filterTimer = 0;
  $('filter').addEventListener('input', () => {
    clearTimeout(filterTimer);
    filterTimer = setTimeout(applyFilter, 80);
  });
  for (const r of document.querySelectorAll('input[name=mode]')) {
    r.addEventListener('change', () => {
      if (shown) loadRobot(shown.source, shown.label);
    });
  }
  const select = $('robot-select');
  select.addEventListener('change', () => {
    const opt = select.selectedOptions[0];
    if (opt && opt.value) loadRobot({ kind: 'bundled', id: opt.value }, opt.textContent);
  });

  // The boot script (index.html) started the first worker and asked it for 'hello' and the PUMA 560.
  const early = boot?.worker ? new SymdynWorker(boot) : null;
  const first = early ?? takeWorker();
  warmKatex();
  let hello;
  try {
    hello = await (early ? early.adopt(-1) : first.call('hello'));
    measure('hello answered', 0);
  } catch (e) {
    setState('error');
    showError(`symdyn could not start: ${e.message}`);
    return;
  }
  spare = first; // loadRobot takes it
  $('version').textContent = `symdyn ${hello.version}`;
  select.replaceChildren(el('option', { value: '', text: '(uploaded file)', disabled: true }));
  for (const r of hello.robots) select.append(el('option', { value: r.id, text: r.name }));
  select.disabled = false;
  const initial = hello.robots.find((r) => r.id === 'puma560') ?? hello.robots[0];
  if (!initial) {
    setState('empty');
    showStatus('Open or drop a URDF file.');
    return;
  }
  select.value = initial.id;
  const e = early && boot.early;
  await loadRobot({ kind: 'bundled', id: initial.id }, initial.name,
    e ? { worker: early, req: e.req, source: e.source, options: e.options, t0: 0 } : undefined);
}

main();
