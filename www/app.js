// symdyn page. No framework. All text that can come from a URDF is inserted with textContent;
// the only HTML inserted is KaTeX's output for LaTeX produced (and escaped) by the Rust side.
//
// Modules (ES modules, no bundler; three.js and urdf-loader through the import map of index.html):
//   app.js        loading (workers, background reduction), the summary, downloads, the expression list, the
//                 featured (open) expression, the URL hash and the student's place
//   classroom.js  the sliders, velocity/acceleration presets, live tau / h_G / H(q) (page model or eval worker)
//   view3d.js     the 3D view (three.js + urdf-loader; stand-ins, frames and names), loaded on demand
//   texflow.js    readable LaTeX: significant digits, addends wrapped at the container's width
//   trace.js      the phase-3 trace (model.trace) with its player;  matrices.js  H(q), h_G(q) as matrices
//   dom.js        DOM helpers;  worker.js  the module worker (wasm instance, one Model)
//
// Flow of a load (any size of robot):
//   1. the load worker runs `generate` only (robot, calculating graph, every output's recursion: fast for any
//      size) and replies with the summary: name, DOF list, the expression list (model.expressions(), nothing
//      developed yet), the operation counts of the recursion. The page shows all of it and every download at
//      once; that worker becomes the model worker.
//   2. right after its reply the model worker computes every export text (code of every target + LaTeX) and
//      pushes them as Blobs; a download uses them, so it never waits behind a develop in the worker.
//   3. small robots (<= SMALL_DOF): a second worker develops every expression (progress per expression and per
//      graph node) and reduces the model in the background; when done it becomes the model worker (the counts,
//      the phase chart, the chosen forms and the downloads are updated). Cancel stops it.
//   4. opening an expression develops it in the model worker (progress per graph node, a Cancel button that
//      terminates that worker and starts a fresh one regenerating the model), then renders its LaTeX; over the
//      size budget / work limit, the entry says it is too large and shows the calculating graph instead.
//
// Workers: the model worker holds the Model shown on the page and answers develop / LaTeX requests; a load runs
// in a separate job worker which becomes the model worker when it succeeds. Cancel terminates the job worker
// only, so the shown model stays usable. A spare worker is kept warm.
//
// Start-up (see the boot script in index.html): the wasm module is compiled once by the page and handed to
// every worker (so each worker only instantiates it, and code tiered up in one is used by all); the first
// worker is started and asked for the PUMA 560 before CSS, KaTeX and this file are loaded.
//
// Timings: window.symdynTimings = { loadToRendered, lastRobotMs, lastSummaryMs, lastDownloadsReadyMs,
//                                   fullyRendered, marks, loads, reductions, develops, downloads }.
//   loadToRendered  ms from navigation start until the first model's featured expression (H11) and every other
//                   open expression on screen show their first screenful
//   lastSummaryMs   ms from the start of the last load until its summary, DOF list, downloads and expression
//                   list were on the page (lastRobotMs: the same, older name)
//   lastDownloadsReadyMs  ms from the start of the last load until every export text had arrived
//   marks           [{name, start, end}] (ms since navigation start) from the page and the workers
//   loads           [{seq, label, dof, startEpoch, ms, summaryMs, paintedMs, downloadsReadyMs, breakdown}] per finished
//                   load, from the file input's change event (or the drop, the menu); paintedMs: the first frame
//                   after the summary was built
//   reductions      [{seq, label, ms, outcome}] background reductions;  develops [{name, ms, outcome}]
//   downloads       [{target, ms, waited}] from the click until the file was handed to the browser
//   firstEquation   ms from navigation start until the featured expression (the first equation) was typeset;
//                   firstEquationPainted: the first frame after it
//   live            [{ms, evalRoundTripMs, evalMs, dof}] per live update: from the slider's input event to the
//                   numbers on the page (classroom.js)

import { initClassroom, showRobot, refreshDigits } from './classroom.js';
import { renderFlow, roundLatex, setDigits } from './texflow.js';
import { setupTrace, showTrace } from './trace.js';
import { showMatrices } from './matrices.js';
import { $, el } from './dom.js';

const boot = window.__symdynBoot ?? null;
window.symdynTimings = {
  loadToRendered: null, lastRobotMs: null, lastSummaryMs: null, lastDownloadsReadyMs: null, fullyRendered: null,
  marks: [], loads: [], reductions: [], develops: [], downloads: [],
};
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
const SMALL_DOF = 7; // up to this many DOF the whole model is developed and reduced in the background
const HUGE_ADDENDS = 3000; // rendering asks for confirmation above this many
const MAX_RENDER_ADDENDS = 20000; // above this many addends an expression is offered as a .tex file, not typeset
const GRAPH_PREVIEW = 200; // graph equations shown in place of an expression too large to develop
const MAX_FILE_BYTES = 32 * 1024 * 1024;

class Cancelled extends Error {
  constructor() {
    super('cancelled');
    this.name = 'Cancelled';
  }
}

function deferred() {
  const p = {};
  p.promise = new Promise((resolve, reject) => Object.assign(p, { resolve, reject }));
  p.promise.catch(() => {});
  return p;
}

// ---------------------------------------------------------------- worker wrapper

let nextReq = 1;
let workerCount = 0;
class SymdynWorker {
  /** @param {object} [b] the boot object of index.html: adopt its worker, its buffered replies and requests -1, -2 */
  constructor(b) {
    this.id = ++workerCount;
    this.pending = new Map();
    this.events = new Map(); // req -> deferred of the event pushed after that request's reply (exports)
    this.dead = false;
    this.retiring = false;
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
    if (m.event) {
      const d = this.event(m.req);
      if (m.error) {
        if (m.fatal) this.dead = true;
        d.reject(new Error(m.error));
      } else d.resolve(m);
      return;
    }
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
    if (this.retiring && !this.pending.size) this.terminate();
  }
  expect(req) {
    const p = deferred();
    this.pending.set(req, p);
    return p;
  }
  /** The event pushed after the reply to request `req` (already arrived or still to come). */
  event(req) {
    let d = this.events.get(req);
    if (!d) this.events.set(req, (d = deferred()));
    if (this.dead) d.reject(new Cancelled());
    return d;
  }
  /** The reply to a request sent by the boot script (still pending or already arrived). */
  adopt(req, onProgress) {
    const p = this.early?.get(req);
    if (!p) return Promise.reject(new Error(`no early request ${req}`));
    p.onProgress = onProgress;
    if (p.lastProgress) onProgress?.(p.lastProgress);
    return p.promise;
  }
  /** A request; the promise has the request number as `.req`. */
  call(op, args = {}, onProgress) {
    if (this.dead) return Promise.reject(new Error('the worker stopped; reload the robot'));
    const req = nextReq++;
    const p = this.expect(req);
    p.onProgress = onProgress;
    this.gate.then(() => this.worker.postMessage({ req, op, ...args }));
    const out = p.promise;
    out.req = req;
    return out;
  }
  fail(err) {
    this.dead = true;
    for (const p of this.pending.values()) p.reject(err);
    this.pending.clear();
    for (const d of this.events.values()) d.reject(err);
  }
  terminate() {
    this.worker.terminate();
    this.fail(new Cancelled());
  }
  /** Terminate once the requests already sent have been answered. */
  retire() {
    if (!this.pending.size) this.terminate();
    else this.retiring = true;
  }
}

let modelWorker = null; // holds the displayed model
let spare = null; // warm worker with no model
let job = null; // { worker, seq, cancelled }: a load in progress
let reducer = null; // { worker, seq, cancelled, t0 }: the background reduction of a small robot
let seqCounter = 0;
let shown = null; // { seq, info, source, options, label, t0, rec }
let exportsState = null; // { seq, files: {target: Blob | {error}} | null, promise }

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
  'recursive forms': 'recursive forms of the outputs',
  newton_euler: 'Newton–Euler graph',
  graph: 'reduced calculating graph',
  develop: 'developing',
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

/** Fill a progress bar; a step without a count (or the one-step graph phase) shows a moving stripe. */
function setBar(track, bar, frac, indeterminate) {
  track.classList.toggle('indeterminate', !!indeterminate);
  bar.style.width = indeterminate ? '' : `${(Math.min(1, Math.max(0, frac)) * 100).toFixed(1)}%`;
  track.setAttribute('aria-valuenow', String(Math.round(indeterminate ? 0 : frac * 100)));
}

function showProgress(p) {
  const box = $('progress');
  if (!p) {
    box.hidden = true;
    return;
  }
  box.hidden = false;
  let label;
  let count = '';
  let frac = p.total > 0 ? p.done / p.total : 0;
  let indeterminate = !(p.total > 1) && !(p.done >= p.total && p.total > 0);
  const phase = PHASE_NAMES[p.phase] ?? p.phase ?? '';
  if (p.background) {
    if (p.stage === 'reduce' && p.phase === 'develop') {
      label = `background reduction: developing ${p.expr ?? ''}`;
      count = `${Math.min(p.exprTotal, Math.floor(p.done) + 1)} / ${p.exprTotal} expressions`;
      indeterminate = false;
    } else if (p.stage === 'reduce') {
      label = `background reduction: ${phase}`;
      count = p.total > 1 ? `${p.done} / ${p.total}` : '';
      if (p.phase === 'graph') indeterminate = p.done < p.total;
    } else {
      label = `background reduction: generate (${phase})`;
      indeterminate = true;
    }
  } else {
    label = `${p.stage === 'reduce' ? 'reduce' : 'generate'}: ${phase}`;
    count = p.total > 0 ? `${p.done} / ${p.total}` : '';
  }
  $('progress-phase').textContent = label;
  $('progress-count').textContent = count;
  setBar(box.querySelector('[role=progressbar]'), $('progress-bar'), frac, indeterminate);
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

/** The Cancel button: the load in progress, else the background reduction. */
function cancelClicked() {
  if (job) cancelJob(false);
  else if (reducer) stopReduction(false);
}

let finishedLoads = 0;
/** Count finished loads in body[data-finished] (success, error or cancel) once nothing is running. */
function markFinished() {
  if (!job) document.body.dataset.finished = String(++finishedLoads);
}

/** tStart: when the user asked for it (the file input's change event, the drop), default now. */
async function loadRobot(source, label, early, tStart) {
  try {
    await loadRobotInner(source, label, early, tStart);
  } finally {
    markFinished();
  }
}

const sameJSON = (a, b) => JSON.stringify(a) === JSON.stringify(b);

/** early: {worker, req, source, options, t0} when the boot script already asked that worker for this load. */
async function loadRobotInner(source, label, early, tStart) {
  cancelJob(true);
  stopReduction(true);
  const options = currentOptions();
  const seq = ++seqCounter;
  if (early && !(sameJSON(early.source, source) && sameJSON(early.options, options))) early = null;
  const t0 = early ? early.t0 : tStart ?? performance.now();
  const worker = early ? early.worker : takeWorker();
  if (spare === worker) spare = null;
  const myJob = { worker, seq, cancelled: false };
  job = myJob;
  setState('busy');
  showError('');
  showStatus(`Loading ${label}…`);
  showProgress({ stage: 'generate', phase: 'parse', done: 0, total: 0 });
  const featured = T.loadToRendered == null ? openExpr : null; // the first model shows its featured expression (H11) at once
  let info;
  let req;
  try {
    const onProgress = (p) => {
      if (job === myJob) showProgress(p);
    };
    let p;
    if (early) {
      p = worker.adopt(early.req, onProgress);
      req = early.req;
    } else {
      p = worker.call('load', { source, options, exports: true, latex: featured ? [featured] : undefined }, onProgress);
      req = p.req;
    }
    info = await p;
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
  const rec = { seq, label, dof: info.dofNames.length, startEpoch: performance.timeOrigin + t0, ms: null, summaryMs: null, paintedMs: null, downloadsReadyMs: null, breakdown: null };
  const place = shown ? savePlace() : null; // a mode switch or a new robot keeps the scroll and the open entries
  shown = { seq, info, source, options, label, t0, rec };
  exportsState = trackExports(seq, worker, req, t0, true);
  renderModel(info);
  const tListed = performance.now();
  const firstEq = deferred();
  showRobot({
    key: JSON.stringify(source.kind === 'bundled' ? source : { kind: 'text', name: source.fileName, n: source.text.length, h: hashText(source.text) }),
    source, urdf: source.kind === 'bundled' ? bundledUrdf.get(source.id) : source.text, dofNames: info.dofNames, robotName: info.robotName,
    generateMs: info.timings?.generateMs,
    deferHeavy: T.loadToRendered == null ? firstEq.promise : null,
  });
  if (place) restorePlace(place);
  else if (!info.expressions.some((e) => e.name === openExpr)) openExpr = info.expressions.find((e) => e.kind === 'H')?.name ?? info.expressions[0]?.name ?? null;
  writeHash();
  showFeatured(seq, info.latex?.[openExpr] ? { info: info.expressions.find((e) => e.name === openExpr), latex: info.latex[openExpr] } : null, true).then(() => firstEq.resolve());
  firstEq.promise.then(() => matricesOf(seq));
  const ms = tListed - t0;
  measure(`load ${seq}: summary, downloads and expressions listed`, tReply, tListed);
  T.lastRobotMs = T.lastSummaryMs = ms;
  Object.assign(rec, { ms, summaryMs: ms, breakdown: loadBreakdown(worker, t0, tReply, tListed) });
  T.loads.push(rec);
  renderTiming();
  showStatus(`Loaded ${info.robotName} (${info.dofNames.length} DOF) in ${fmtMs(ms)}.`);
  setState('ready');
  document.body.dataset.seq = String(seq);
  // the summary on screen: the first frame after it was built (style, layout and paint included)
  requestAnimationFrame(() => setTimeout(() => {
    if (shown?.seq !== seq) return;
    rec.paintedMs = measure(`load ${seq}: summary painted`, tListed) - t0;
  }, 0));
  const first = T.loadToRendered == null;
  if (first && featured && info.latex?.[featured]) {
    const entry = document.querySelector(`#expr-list details.expr[data-name="${featured}"]`);
    if (entry) {
      entry.open = true;
      entry._visible = true;
      maybeRender(entry);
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
  firstEq.resolve();
  // Then, off the critical path: the graph equations, the background reduction of a small robot, a spare.
  addGraphGroups(seq, info.reduced ? ['newton_euler', 'reduced'] : ['newton_euler']);
  if (!info.reduced && info.dofNames.length <= SMALL_DOF) startReduction();
  setTimeout(warmSpare, 50);
  backgroundDone().then(() => {
    if (shown?.seq !== seq) return;
    const t = performance.now();
    measure(`load ${seq}: background rendering done`, tListed, t);
    if (first) T.fullyRendered = t;
  });
}

/** The export texts (Blobs) the worker pushes after its load reply; `adopt` makes them the downloads at once. */
function trackExports(seq, worker, req, t0, adopt) {
  const st = { seq, files: null, promise: null };
  st.promise = worker.event(req).promise.then((m) => {
    st.files = m.files;
    if (shown?.seq !== seq) return m.files;
    if (!adopt) exportsState = st;
    const ms = performance.now() - t0;
    measure(`load ${seq}: export texts received`, t0);
    if (adopt) {
      shown.rec.downloadsReadyMs = ms;
      T.lastDownloadsReadyMs = ms;
      renderTiming();
    }
    $('downloads').dataset.ready = 'true';
    return m.files;
  });
  st.promise.catch(() => {}); // a replaced worker: download() asks the model worker instead
  return st;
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
    else if (m.name.startsWith('file ') && m.name.endsWith(' read')) add('page: read the file', m.end - m.start);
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
  add('page: summary, downloads and list', tListed - tReply);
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

function renderTiming() {
  if (!shown) return;
  const { info, rec } = shown;
  const parts = [`generate ${fmtMs(info.timings.generateMs)}`, `summary shown ${fmtMs(rec.summaryMs)} after loading started`];
  if (rec.downloadsReadyMs != null) parts.push(`downloads ready after ${fmtMs(rec.downloadsReadyMs)}`);
  if (rec.reductionMs != null) parts.push(`background development and reduction ${fmtMs(rec.reductionMs)}`);
  $('timing').textContent = parts.join('; ');
}

// ---------------------------------------------------------------- background reduction (small robots)

function startReduction() {
  const seq = shown.seq;
  const w = takeWorker();
  if (spare === w) spare = null;
  const r = { worker: w, seq, cancelled: false, t0: performance.now() };
  reducer = r;
  document.body.dataset.reducing = 'true';
  showProgress({ background: true, stage: 'generate', phase: '', done: 0, total: 0 });
  const onProgress = (p) => {
    if (reducer === r && !job) showProgress({ ...p, background: true });
  };
  const p = w.call('load', { source: shown.source, options: shown.options, reduce: true, exports: true }, onProgress);
  const end = () => {
    if (reducer === r) reducer = null;
    if (!reducer) {
      delete document.body.dataset.reducing;
      if (!job) showProgress(null);
    }
  };
  p.then(
    (info) => {
      if (r.cancelled || shown?.seq !== seq) {
        w.terminate();
        return;
      }
      end();
      const ms = performance.now() - r.t0;
      measure(`load ${seq}: background development and reduction`, r.t0);
      const old = modelWorker;
      modelWorker = w;
      old?.retire();
      // the same robot, now developed and reduced: counts, chart, chosen forms; downloads when their texts come
      shown.info = { ...info, latex: shown.info.latex, timings: { ...shown.info.timings, background: info.timings } };
      shown.rec.reductionMs = ms;
      renderChart(info.stats, true);
      renderChosen(info.stats.chosen);
      updateEntries(info.expressions);
      matricesOf(seq);
      trackExports(seq, w, p.req, r.t0, false);
      addGraphGroups(seq, ['reduced']);
      renderTiming();
      const failed = info.expressions.filter((e) => e.status === 'not developed').length;
      T.reductions.push({ seq, label: shown.label, ms, outcome: failed ? `${failed} too large` : 'done' });
      document.body.dataset.reducedSeq = String(seq);
      if (!job) showStatus(`Loaded ${info.robotName} (${info.dofNames.length} DOF); developed and reduced in the background in ${fmtMs(ms)}` +
        (failed ? ` (${failed} expressions too large to develop).` : '.'));
    },
    (e) => {
      end();
      if (r.cancelled || e instanceof Cancelled) return;
      w.terminate();
      T.reductions.push({ seq, label: shown?.label, ms: performance.now() - r.t0, outcome: `failed: ${e.message}` });
      if (shown?.seq === seq) showStatus(`The background reduction failed (${e.message}); expressions are developed when opened.`);
    });
  p.catch(() => {}).then(() => setTimeout(warmSpare, 50));
}

function stopReduction(quiet) {
  if (!reducer) return;
  const r = reducer;
  r.cancelled = true;
  reducer = null;
  r.worker.terminate();
  delete document.body.dataset.reducing;
  if (!job) showProgress(null);
  T.reductions.push({ seq: r.seq, label: shown?.label, ms: performance.now() - r.t0, outcome: 'cancelled' });
  if (!quiet) {
    showStatus('Background reduction stopped: expressions are developed when opened.');
    if (shown) renderChart(shown.info.stats, shown.info.reduced);
  }
  setTimeout(warmSpare, 0);
}

// ---------------------------------------------------------------- the model worker: restart after a cancel

/** Terminate the busy model worker and start a fresh one that regenerates the shown model. */
function restartModelWorker() {
  const old = modelWorker;
  const fresh = takeWorker();
  if (spare === fresh) spare = null;
  modelWorker = fresh; // before old.terminate(): requests it rejects are asked again of the fresh worker
  const seq = shown.seq;
  const t = performance.now();
  // the export texts come again only if the replaced worker had not delivered them yet
  const needExports = !exportsState?.files;
  const p = fresh.call('load', { source: shown.source, options: shown.options, exports: needExports });
  if (needExports) trackExports(seq, fresh, p.req, t, false);
  p.then(
    () => measure(`load ${seq}: model worker restarted (model regenerated)`, t),
    (e) => {
      if (!(e instanceof Cancelled) && shown?.seq === seq) showError(`Could not restart the model worker: ${e.message}`);
    });
  old?.terminate();
  setTimeout(warmSpare, 50);
}

function cancelDevelop(w, name) {
  showStatus(`Cancelled developing ${name}.`);
  if (w === modelWorker) restartModelWorker();
  else w.terminate(); // a retired worker (the reduced model has replaced it)
}

async function loadFile(file, tStart = performance.now()) {
  if (!file) return;
  try {
    await loadFileInner(file, tStart);
  } finally {
    markFinished();
  }
}

async function loadFileInner(file, tStart) {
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
  measure(`file ${file.name} read`, tStart);
  await loadRobot({ kind: 'text', text, fileName: file.name }, file.name, undefined, tStart);
}

// ---------------------------------------------------------------- rendering: model summary

function countsText(c) {
  if (!c) return '—';
  return `${c.addends} addends · ${c.mul} mul · ${c.add} add · ${c.trig} trig`;
}

/** The loops of a closed chain (names from the URDF, shown as text): kind, the two links, the constraint rows
 * kept and dropped, and the driven and passive joints; B's expressions are in the expression list. */
function renderLoops(c) {
  const has = !!(c && c.loops && c.loops.length);
  $('loops-dt').hidden = !has;
  const dd = $('loops');
  dd.hidden = !has;
  dd.replaceChildren();
  if (!has) return;
  const list = el('ul', { class: 'loops' });
  for (const l of c.loops) {
    list.append(el('li', { text: `${l.name}: ${l.kind} loop joining ${l.link1} and ${l.link2}` }));
  }
  dd.append(list);
  const rows = `constraint rows: ${c.rows.join(', ')}` + (c.dropped.length ? ` (identically zero, dropped: ${c.dropped.join(', ')})` : '');
  dd.append(el('p', { text: rows }));
  dd.append(el('p', { text: `driven: ${c.active.join(', ')}; passive: ${c.passive.join(', ')}. P = H q'' + q'ᵀ C q' + h_G + B σ with P = 0 at the passive joints; B = −Jᵀ (expressions B_ir below).` }));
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
  renderLoops(info.closure);
  renderDownloads(info);
  renderChart(info.stats, info.reduced);
  renderChosen(info.stats.chosen);
  const t = performance.now();
  renderExpressionList(info);
  measure('renderExpressionList', t);
}

function renderChart(stats, reduced) {
  // Before the reduction the model has only the recursion (nothing developed): show that row alone.
  const phases = reduced ? stats.phases : [];
  const rows = phases.map((p) => ({ label: p.label || p.phase, key: p.phase, ...p.counts }));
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
  const notes = [];
  if (!reduced) notes.push('Nothing is developed yet: an expression is developed when you open it' +
    (reducer ? '; this robot is being developed and reduced in the background.' : '.'));
  if (stats.droppedAddends) notes.push(`${stats.droppedAddends} addends were dropped as cancelled within the coefficient tolerance.`);
  $('dropped').textContent = notes.join(' ');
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

function fileStem() {
  return shown ? shown.info.fileStem || sanitizeName(shown.info.robotName) : 'robot';
}

function renderDownloads(info) {
  const box = $('downloads');
  box.replaceChildren();
  box.dataset.ready = 'false';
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

function saveBlob(blob, fileName) {
  const url = URL.createObjectURL(blob);
  const a = el('a', { href: url, download: fileName });
  a.style.display = 'none';
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 30000);
}

async function download(t, fileName, button) {
  if (!shown) return;
  const t0 = performance.now();
  button.disabled = true;
  let waited = false;
  try {
    let blob = null;
    const st = exportsState;
    if (st && st.seq === shown.seq) {
      let files = st.files;
      if (!files) {
        waited = true;
        files = await st.promise.catch((e) => {
          if (e instanceof Cancelled) return null; // that worker was replaced: ask the model worker
          throw e;
        });
      }
      const f = files?.[t.target];
      if (f && f.error) throw new Error(f.error);
      if (f instanceof Blob) blob = f;
    }
    if (!blob) {
      waited = true;
      const { text } = await modelWorker.call('export', { target: t.target });
      blob = new Blob([text], { type: `${t.mime};charset=utf-8` });
    }
    saveBlob(blob, fileName);
    T.downloads.push({ target: t.target, ms: performance.now() - t0, waited });
  } catch (e) {
    if (!(e instanceof Cancelled)) showError(`Export to ${t.label} failed: ${e.message}`);
  } finally {
    button.disabled = false;
  }
}

// ---------------------------------------------------------------- expressions list (lazy development and KaTeX)

const KIND_TITLES = {
  P: 'Joint forces P_i',
  H: 'Inertia matrix H_ij',
  C: 'Coriolis and centrifugal coefficients C_ijk',
  hG: 'Gravity terms hG_i',
};
const REASONS = {
  budget: 'over the size budget',
  work: 'over the work limit',
  bound: "over the model's total budget",
  degree: 'degree too high',
  cancelled: 'cancelled',
};
const FIRST_ROWS = 8; // rows of a long aligned sum rendered at once (KaTeX output is costly to lay out); the rest in the background
const CHUNK_ROWS = 12; // rows per background KaTeX call
let observer = null;
let inflight = new Set();
let entryMap = new Map(); // expression name -> its <details> in the shown list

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

async function renderTex(target, rawTex) {
  target._tex = rawTex; // kept for a change of the digits (rerenderDigits)
  target.classList.add('tex-rendered');
  const tex = roundLatex(rawTex);
  // Alignment markers need an environment; the Rust side normally provides \begin{aligned}.
  const src = /(^|[^\\])&|\\\\/.test(tex) && !/\\begin\{/.test(tex) ? `\\begin{aligned}${tex}\\end{aligned}` : tex;
  let katex;
  try {
    katex = await katexReady();
  } catch (e) {
    target.replaceChildren(el('pre', { class: 'tex-src', text: tex }), el('p', { class: 'error-inline', text: e.message }));
    return;
  }
  // a sum of addends: one inline block per addend, wrapped at the container's width (texflow.js)
  // the rest of a long sum right after the first screenful, a chunk per task (ahead of the background queue,
  // which holds graph entries)
  let chain = Promise.resolve();
  const later = (run) => {
    chain = chain.then(() => new Promise((resolve) => setTimeout(() => {
      if (target.isConnected) run();
      resolve();
    }, 0)));
  };
  try {
    if (renderFlow(katex, target, rawTex, { schedule: later, first: 60, chunk: 40 })) return;
  } catch (e) {
    target.replaceChildren(el('pre', { class: 'tex-src', text: tex }), el('p', { class: 'error-inline', text: `KaTeX could not render this: ${e.message}` }));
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

function makeEntry({ key, title, badge, sub, open, load, group }) {
  const d = el('details', { class: 'expr', dataset: { key, search: `${key} ${title} ${group ?? ''} ${badge ?? ''}`.toLowerCase() } });
  d.open = !!open;
  d.append(
    el('summary', {},
      el('span', { class: 'expr-name', text: title }),
      badge ? el('span', { class: 'kind', text: badge }) : null,
      el('span', { class: 'expr-counts', text: sub }),
      el('span', { class: 'expr-note' })));
  const body = el('div', { class: 'expr-body' });
  d.append(body);
  d._state = 'idle'; // idle | loading | done
  d._load = load;
  d._visible = false;
  d._seq = shown?.seq;
  d.addEventListener('toggle', () => maybeRender(d));
  // opened by the user (a click, Enter or Space on the summary): the open expression of the URL hash and the
  // featured box, with its trace
  d.firstChild.addEventListener('click', () => setTimeout(() => {
    if (d.open && d.dataset.name) setOpenExpression(d.dataset.name);
  }, 0));
  return d;
}

function maybeRender(d) {
  if (d._state !== 'idle' || !d.open || d.hidden || !d.isConnected || d._seq !== shown?.seq) return;
  if (!d._visible && !isOnScreen(d)) return;
  d._state = 'loading';
  d.querySelector('.expr-note').textContent = '';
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
        if (d._userCancelled) {
          d._userCancelled = false;
          body.replaceChildren();
          d.open = false;
          d.querySelector('.expr-note').textContent = 'cancelled: open to try again';
        } else setTimeout(() => maybeRender(d), 0); // its worker was replaced: ask the current one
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

/** The line under an expression's name: its counts once developed, else what opening it does. */
function exprSub(e) {
  if (e.status === 'not developed') return `too large to develop (${REASONS[e.reason] ?? e.reason ?? 'over a limit'})`;
  if (e.status !== 'developed' || !e.developed) {
    return e.onDemand ? 'not developed yet (above 12 DOF, P_i only when asked): open to develop' : 'not developed yet: open to develop';
  }
  const d = e.developed;
  const r = e.reduced;
  return r ? `${d.addends} → ${r.addends} addends, ${d.mul} → ${r.mul} mul` : `${d.addends} addends, ${d.mul} mul (developed)`;
}

function setEntryInfo(d, info) {
  d._info = info;
  d.dataset.status = info.status;
  d.querySelector('.expr-counts').textContent = exprSub(info);
}

/** New counts for the shown entries (the background reduction has finished). */
function updateEntries(exprs) {
  for (const e of exprs) {
    const d = entryMap.get(e.name);
    if (!d) continue;
    // an entry that came from the shadow model (developed and reduced alone) keeps its reduced counts if the
    // full reduction has none for it
    setEntryInfo(d, e.reduced || !d._info?.reduced ? e : { ...e, reduced: d._info.reduced });
  }
}

const FIRST_ENTRIES = 600; // expression entries built with the summary; the rest (a 101-DOF robot has 5353) in the background
const ENTRY_CHUNK = 400; // entries per background step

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
  entryMap = new Map();
  const groups = new Map();
  for (const e of info.expressions) {
    if (!groups.has(e.kind)) groups.set(e.kind, []);
    groups.get(e.kind).push(e);
  }
  const frag = document.createDocumentFragment();
  const todo = []; // [section, expression info] in list order
  for (const [kind, exprs] of groups) {
    const g = el('section', { class: 'group', dataset: { kind } }, el('h3', { text: `${KIND_TITLES[kind] ?? kind} (${exprs.length})` }));
    for (const e of exprs) todo.push([g, e]);
    frag.append(g);
  }
  const build = (from, to) => {
    const made = [];
    for (const [g, e] of todo.slice(from, to)) {
      const latest = shown?.info.expressions === info.expressions ? e : shown?.info.expressions.find((x) => x.name === e.name) ?? e;
      const entry = makeEntry({ key: e.name, title: e.name, badge: e.kind, sub: exprSub(latest), open: false, group: KIND_TITLES[e.kind], load: (body) => openExpression(entry, e.name, body) });
      entry.dataset.name = e.name;
      setEntryInfo(entry, latest);
      entryMap.set(e.name, entry);
      g.append(entry);
      made.push(entry);
    }
    return made;
  };
  const first = build(0, FIRST_ENTRIES);
  t = measure('list built', t);
  list.append(frag);
  for (const e of first) observer.observe(e);
  t = measure('list appended', t);
  applyFilter();
  measure('list filtered', t);
  for (let from = FIRST_ENTRIES; from < todo.length; from += ENTRY_CHUNK) {
    background.push({
      target: list,
      run: () => {
        const terms = filterTerms();
        for (const e of build(from, from + ENTRY_CHUNK)) {
          e.hidden = !matches(e, terms);
          observer.observe(e);
        }
        updateFilterCount(terms);
      },
    });
  }
}

function fmtSec(ms) {
  return `${(ms / 1000).toFixed(1)} s`;
}

/** Ask the model worker to develop one expression; a progress bar and a Cancel button in the entry meanwhile. */
function developInEntry(d, name, body) {
  const w = modelWorker;
  const t0 = performance.now();
  const bar = el('div', { class: 'progress-bar' });
  const track = el('div', { class: 'progress-track indeterminate', role: 'progressbar', 'aria-valuemin': '0', 'aria-valuemax': '100', 'aria-valuenow': '0' }, bar);
  const label = el('span', { class: 'dev-phase', text: `waiting for the worker to develop ${name}…` });
  const time = el('span', { class: 'dev-time' });
  const cancel = el('button', { type: 'button', class: 'cancel-develop', text: 'Cancel' });
  body.replaceChildren(el('div', { class: 'progress develop-progress' }, el('div', { class: 'progress-label' }, label, ' ', time), track, cancel));
  const tick = setInterval(() => (time.textContent = fmtSec(performance.now() - t0)), 200);
  cancel.addEventListener('click', () => {
    d._userCancelled = true;
    T.develops.push({ name, ms: performance.now() - t0, outcome: 'cancelled' });
    cancelDevelop(w, name);
  }, { once: true });
  const onProgress = (p) => {
    const frac = p.total > 0 ? p.done / p.total : 0;
    if (p.stage === 'develop') {
      label.textContent = `developing ${name}: graph node ${p.done} / ${p.total}`;
      setBar(track, bar, frac, false);
    } else if (p.done < p.total) {
      label.textContent = `reducing ${name}: developing it on the reduced model, node ${p.done} / ${p.total}`;
      setBar(track, bar, frac, false);
    } else {
      label.textContent = `reducing ${name}: trigonometric identities…`;
      setBar(track, bar, 0, true);
    }
  };
  d.dataset.developing = 'true';
  const p = w.call('expr', { name, maxLatexAddends: HUGE_ADDENDS }, onProgress);
  return p.then(
    (r) => {
      T.develops.push({ name, ms: performance.now() - t0, outcome: r.tooLarge ? 'too large' : 'developed', addends: r.info?.developed?.addends ?? null });
      return r;
    },
    (e) => {
      if (!(e instanceof Cancelled)) T.develops.push({ name, ms: performance.now() - t0, outcome: `error: ${e.message}` });
      throw e;
    }).finally(() => {
    clearInterval(tick);
    delete d.dataset.developing;
  });
}

async function openExpression(d, name, body) {
  const seq = shown.seq;
  const info = shown.info;
  let r = null;
  if (info.latex?.[name]) {
    // LaTeX that came with the load reply (the featured H11)
    r = { info: info.expressions.find((e) => e.name === name) ?? d._info, latex: info.latex[name] };
    delete info.latex[name];
  } else r = await developInEntry(d, name, body);
  if (shown?.seq !== seq) throw new Cancelled();
  setEntryInfo(d, r.info);
  if (r.tooLarge) return renderTooLarge(d, name, body, r.message, seq);
  const addends = Math.max(r.info.developed?.addends ?? 0, r.info.reduced?.addends ?? 0);
  let latex = r.latex;
  const reducedAddends = r.info.reduced?.addends ?? 0;
  const developedAddends = r.info.developed?.addends ?? 0;
  if (!latex) {
    // long: the reduced form (usually far shorter) is shown at once, the developed one when asked
    if (addends > MAX_RENDER_ADDENDS && !(r.info.reduced && reducedAddends <= MAX_RENDER_ADDENDS)) return renderTooLong(name, body, r.info);
    body.replaceChildren(el('p', { class: 'note', text: 'fetching the LaTeX…' }));
    latex = await modelWorker.call('latex', { name });
    if (shown?.seq !== seq) throw new Cancelled();
  }
  body.replaceChildren();
  const pair = el('div', { class: 'pair' });
  body.append(pair);
  const a = texBlock('developed', r.info.developed, pair);
  const b = texBlock('reduced', r.info.reduced, pair);
  const t = performance.now();
  if (latex.reduced) {
    await renderTex(b, latex.reduced);
  } else {
    b.append(el('p', { class: 'note', text: (r.info.developed?.addends ?? 0) > 20000
      ? 'Not reduced here: it is too long to reduce on its own in the page.'
      : 'The reduced form comes with the reduction of the whole model.' }));
  }
  measure(`KaTeX ${name} reduced`, t);
  if (developedAddends > MAX_RENDER_ADDENDS) {
    a.append(el('p', { class: 'note', text: `${developedAddends} addends: too long to typeset here (the LaTeX download has it).` }));
    return;
  }
  if (developedAddends > HUGE_ADDENDS) {
    // on request only (the entry counts as rendered: a load never waits for this click)
    const btn = el('button', { type: 'button', class: 'render-developed', text: `Render the ${developedAddends} developed addends (may take a while)` });
    btn.addEventListener('click', () => renderTex(a, latex.developed), { once: true });
    a.append(btn);
    return;
  }
  await renderTex(a, latex.developed);
  measure(`KaTeX ${name}`, t);
}

/** Over the size budget / work limit: say so, with the message, and show the calculating graph instead. */
async function renderTooLarge(d, name, body, message, seq) {
  d.dataset.status = 'not developed';
  const eqs = el('div', { class: 'graph-eqs' });
  const note = el('p', { class: 'note graph-eqs-note', text: 'loading the graph equations…' });
  body.replaceChildren(
    el('div', { class: 'too-large', role: 'status' },
      el('p', { class: 'too-large-title', text: `${name} is too large to develop.` }),
      el('p', { class: 'too-large-message', text: message })),
    el('h4', { text: 'Its graph form stands in for it (in the code and the LaTeX downloads too): the Newton–Euler calculating graph' }),
    note, eqs);
  const g = await modelWorker.call('graphSlice', { which: 'newton_euler', from: 0, to: GRAPH_PREVIEW, name });
  if (shown?.seq !== seq) throw new Cancelled();
  const list = g.own ? [g.own, ...g.equations.filter((e) => e.name !== g.own.name)] : g.equations;
  note.textContent = g.total > g.equations.length
    ? `The first ${g.equations.length} of ${g.total} equations${g.own ? ` (and ${g.own.name} itself first)` : ''}; ` +
      'all of them are listed under “Newton–Euler calculating graph” below the expressions.'
    : `All ${g.total} equations${g.own ? ` (${g.own.name} itself first)` : ''}.`;
  const katex = await katexReady();
  const CHUNK = 25;
  const chunk = (from) => () => {
    const frag = document.createDocumentFragment();
    for (const e of list.slice(from, from + CHUNK)) {
      const div = el('div', { class: 'graph-eq', dataset: { name: e.name } });
      katexInto(katex, div, roundLatex(e.latex), e.latex);
      frag.append(div);
    }
    eqs.append(frag);
  };
  chunk(0)();
  for (let from = CHUNK; from < list.length; from += CHUNK) background.push({ target: eqs, run: chunk(from) });
  runBackground();
}

/** Developed, but too long to typeset: offer its LaTeX as a file. */
function renderTooLong(name, body, info) {
  const b = el('button', { type: 'button', class: 'tex-download', text: `Download ${name} as LaTeX (.tex)` });
  b.addEventListener('click', async () => {
    b.disabled = true;
    try {
      const r = await modelWorker.call('latex', { name });
      const text = r.reduced ? `% ${name}, fully developed\n${r.developed}\n\n% ${name}, reduced\n${r.reduced}\n` : `% ${name}, fully developed\n${r.developed}\n`;
      saveBlob(new Blob([text], { type: 'application/x-tex;charset=utf-8' }), `${fileStem()}_${sanitizeName(name)}.tex`);
    } catch (e) {
      if (!(e instanceof Cancelled)) showError(`LaTeX of ${name}: ${e.message}`);
    } finally {
      b.disabled = false;
    }
  });
  body.replaceChildren(
    el('p', { class: 'note', text: `${name} is developed (${countsText(info.developed)}) but too long to typeset here.` }), b);
}

/** The graph equations (hundreds of entries) are listed after the expressions have been rendered. */
async function addGraphGroups(seq, whichList) {
  let names;
  const t = performance.now();
  try {
    names = await modelWorker.call('graphNames');
  } catch (e) {
    if (shown?.seq === seq && !(e instanceof Cancelled)) $('expr-list').append(el('p', { class: 'error-inline', text: `graph equations: ${e.message}` }));
    return;
  }
  if (shown?.seq !== seq) return;
  const graphTitles = { newton_euler: 'Newton–Euler calculating graph (starting model)', reduced: 'Reduced calculating graph' };
  const list = $('expr-list');
  const GRAPH_CHUNK = 100;
  for (const which of whichList) {
    const ns = names[which] ?? [];
    if (!ns.length || list.querySelector(`.group.graph[data-kind="${which}"]`)) continue;
    const g = el('section', { class: 'group graph', dataset: { kind: which } }, el('h3', { text: `${graphTitles[which]} (${ns.length} equations)` }));
    g._title = graphTitles[which];
    list.append(g);
    for (let from = 0; from < ns.length; from += GRAPH_CHUNK) background.push({ target: g, run: () => addGraphEntries(g, which, ns, from, Math.min(ns.length, from + GRAPH_CHUNK), seq) });
  }
  if (names.errors?.length) list.append(el('p', { class: 'error-inline', text: names.errors.join('; ') }));
  background.push({ target: list, run: () => measure(`load ${seq}: graph equations listed (${whichList.join(', ')})`, t) });
  applyFilter();
  runBackground();
}

function addGraphEntries(g, which, ns, from, to, seq) {
  const frag = document.createDocumentFragment();
  const allEntries = [];
  const terms = filterTerms();
  for (let index = from; index < to; index++) {
    const name = ns[index];
    const entry = makeEntry({
      key: `${which}:${name}`,
      title: name,
      badge: which === 'reduced' ? 'reduced graph' : 'NE graph',
      group: g._title,
      sub: '',
      open: false,
      load: async (body) => {
        const r = await modelWorker.call('graph', { which, index });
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
  g.append(frag);
  for (const e of allEntries) observer.observe(e);
  updateFilterCount();
}

function confirmHuge(body, addends) {
  if (addends <= HUGE_ADDENDS) return Promise.resolve();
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


// ---------------------------------------------------------------- the student's place, the URL hash, the featured expression

let openExpr = boot?.hash?.expr ?? 'H11'; // the open expression: in the hash, the featured box and the trace
const bundledUrdf = new Map(); // bundled robot id -> URDF text (for the 3D view)

function hashText(t) {
  let h = 0;
  for (let i = 0; i < t.length; i += Math.max(1, t.length >> 12)) h = (h * 31 + t.charCodeAt(i)) | 0;
  return h;
}

/** Scroll position and open entries, so a mode switch, a new robot or the filter keeps the student's place. */
function savePlace() {
  const open = [...document.querySelectorAll('#expr-list details.expr[open]')].map((d) => d.dataset.name).filter(Boolean);
  return { y: window.scrollY, open, listHeight: $('expressions').offsetHeight };
}
let placeTimer = 0;
function restorePlace(place) {
  // the new list keeps the old one's height until its open entries have rendered again, so the scroll position
  // stays where it was
  const section = $('expressions');
  section.style.minHeight = `${place.listHeight}px`;
  clearTimeout(placeTimer);
  placeTimer = setTimeout(() => (section.style.minHeight = ''), 20000);
  for (const name of place.open) {
    const d = entryMap.get(name);
    if (d && !d.open) d.open = true;
  }
  const y = place.y;
  window.scrollTo(0, y);
  requestAnimationFrame(() => window.scrollTo(0, y));
}

function writeHash() {
  if (!shown) return;
  const h = new URLSearchParams();
  if (shown.source.kind === 'bundled') h.set('robot', shown.source.id);
  h.set('mode', shown.options.symbolic ? 'symbolic' : 'numeric');
  if (openExpr) h.set('expr', openExpr);
  const text = `#${h.toString()}`;
  if (location.hash !== text) history.replaceState(null, '', text);
}

/** A link edited or followed on the open page (#robot=…&mode=…&expr=…): show what it names. */
function onHashChange() {
  if (!shown) return;
  const h = new URLSearchParams(location.hash.slice(1));
  const mode = h.get('mode') === 'symbolic' ? 'symbolic' : 'numeric';
  const robot = h.get('robot');
  const expr = h.get('expr');
  if (expr && /^[A-Za-z]{1,2}[0-9_]{1,12}$/.test(expr)) openExpr = expr;
  const radio = document.querySelector(`input[name=mode][value=${mode}]`);
  const sameMode = (mode === 'symbolic') === !!shown.options.symbolic;
  const option = robot ? [...$('robot-select').options].find((o) => o.value === robot) : null;
  const sameRobot = !option || (shown.source.kind === 'bundled' && shown.source.id === robot);
  if (!sameMode) radio.checked = true;
  if (!sameRobot || !sameMode) {
    const source = option ? { kind: 'bundled', id: option.value } : shown.source;
    if (option) $('robot-select').value = option.value;
    loadRobot(source, option ? option.textContent : shown.label);
  } else showFeatured(shown.seq, null);
}

/** H(q) and h_G(q) as matrices (their entries written out for a small reduced robot). */
function matricesOf(seq) {
  if (shown?.seq !== seq) return;
  showMatrices({
    dofNames: shown.info.dofNames,
    expressions: shown.info.expressions,
    call: (op, args) => modelWorker.call(op, args),
    katexReady,
    current: () => shown?.seq === seq,
  }).catch(() => {});
}

function setOpenExpression(name) {
  if (!shown || name === openExpr) return;
  openExpr = name;
  writeHash();
  showFeatured(shown.seq, null);
}

const FEATURED_MAX_ADDENDS = 400;
const FEATURED_REDUCED_MAX = 60; // a longer expression opened in the list is not typeset a second time up here
const KIND_WORDS = { P: 'joint force', H: 'inertia matrix entry', C: 'Coriolis/centrifugal coefficient', hG: 'gravity term' };

/** The open expression near the top of the page (the first equation on the first screen), then its trace. */
async function showFeatured(seq, given, auto = false) {
  const name = openExpr;
  const box = $('featured-tex');
  const note = $('featured-note');
  if (!name || !shown) return;
  const info0 = shown.info.expressions.find((e) => e.name === name);
  $('featured-title').textContent = `${name}: ${KIND_WORDS[info0?.kind] ?? 'expression'} of ${shown.info.robotName}`;
  box.dataset.name = name;
  let r = given;
  if (!r && auto && (shown.info.dofNames.length > SMALL_DOF || info0?.status === 'not developed')) {
    // a big robot: nothing is developed unasked (the model worker stays free for what the student opens)
    box.replaceChildren();
    delete box.dataset.rendered;
    note.textContent = `Open any expression below to show it here with the identities that reduced it.`;
    $('trace').replaceChildren();
    $('trace-counts').replaceChildren();
    $('trace-controls').hidden = true;
    $('trace-note').textContent = '';
    return;
  }
  try {
    if (!r) {
      box.replaceChildren(el('p', { class: 'note', text: `developing ${name}…` }));
      note.textContent = '';
      r = await modelWorker.call('expr', { name, maxLatexAddends: FEATURED_MAX_ADDENDS });
    }
    if (shown?.seq !== seq || openExpr !== name) return;
    if (!r.tooLarge && !r.latex && r.info?.reduced && r.info.reduced.addends <= FEATURED_REDUCED_MAX) {
      // a long developed form with a short reduced one: the reduced one is shown
      const l = await modelWorker.call('latex', { name });
      if (shown?.seq !== seq || openExpr !== name) return;
      r = { ...r, latex: l };
    }
    if (r.tooLarge) {
      box.replaceChildren();
      note.textContent = `${name} is too large to develop; its entry below shows the calculating graph instead.`;
    } else if (!r.latex || (given == null && (r.info?.reduced?.addends ?? r.info?.developed?.addends ?? 0) > FEATURED_REDUCED_MAX && !auto)) {
      box.replaceChildren();
      note.textContent = `${name} is long (${r.info?.developed?.addends ?? '?'} addends developed${r.info?.reduced ? `, ${r.info.reduced.addends} reduced` : ''}): it is shown in its entry in the list below; how it was reduced is here.`;
    } else {
      const reduced = r.latex.reduced;
      await renderTex(box, reduced ?? r.latex.developed);
      const d = r.info?.developed;
      const red = r.info?.reduced;
      note.textContent = reduced
        ? `Reduced form (${d?.addends ?? '?'} addends fully developed → ${red?.addends ?? '?'} reduced). Open any expression below to show it here.`
        : 'Fully developed form. Open any expression below to show it here.';
      box.dataset.rendered = 'true';
      // ms from navigation start to the first equation typeset (the featured expression of the first load)
      if (T.firstEquation == null) {
        T.firstEquation = measure('first equation typeset', 0);
        requestAnimationFrame(() => setTimeout(() => (T.firstEquationPainted = measure('first equation painted', 0)), 0));
      }
    }
  } catch (e) {
    if (e instanceof Cancelled) return;
    box.replaceChildren(el('p', { class: 'error-inline', text: e.message }));
  }
  if (shown?.seq === seq && openExpr === name && !r?.tooLarge && (r?.info?.developed?.addends ?? 0) <= TRACE_MAX_ADDENDS) showTrace(seq, name);
  else if (shown?.seq === seq && openExpr === name) {
    $('trace').replaceChildren();
    $('trace-counts').replaceChildren();
    $('trace-controls').hidden = true;
    $('trace-note').textContent = `${name} is too long to trace here.`;
  }
}
const TRACE_MAX_ADDENDS = 20000;

/** The digits selector: every rendered expression again at the new precision. */
function rerenderDigits() {
  setDigits($('digits').value);
  refreshDigits();
  for (const t of document.querySelectorAll('.tex-rendered')) if (t._tex && t.isConnected) renderTex(t, t._tex);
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
    loadFile(ev.dataTransfer.files[0], performance.now());
  });
}

async function main() {
  setupDrop();
  setupTrace({
    call: (op, args) => modelWorker.call(op, args),
    current: (seq, name) => shown?.seq === seq && openExpr === name,
    katexReady,
    katexOptions: KATEX_OPTIONS,
    isCancelled: (e) => e instanceof Cancelled,
  });
  initClassroom({ makeWorker: () => new SymdynWorker(), measure, timings: T });
  $('digits').addEventListener('change', rerenderDigits);
  window.addEventListener('hashchange', onHashChange);
  if (boot?.hash?.mode === 'symbolic') document.querySelector('input[name=mode][value=symbolic]').checked = true;
  $('cancel').addEventListener('click', cancelClicked);
  $('file-input').addEventListener('change', (ev) => {
    const f = ev.target.files?.[0];
    ev.target.value = '';
    loadFile(f, performance.now());
  });
  let filterTimer = 0;
  $('filter').addEventListener('input', () => {
    clearTimeout(filterTimer);
    filterTimer = setTimeout(applyFilter, 80);
  });
  for (const r of document.querySelectorAll('input[name=mode]')) {
    r.addEventListener('change', () => {
      if (shown) loadRobot(shown.source, shown.label); // the same robot: its place is kept (savePlace)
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
  for (const r of hello.robots) {
    select.append(el('option', { value: r.id, text: r.name }));
    if (r.urdf) bundledUrdf.set(r.id, r.urdf);
  }
  select.disabled = false;
  // the robot of the URL hash, else the planar 2R: the first robot a newcomer sees
  const initial = hello.robots.find((r) => r.id === boot?.hash?.robot) ?? hello.robots.find((r) => r.id === 'planar2r') ?? hello.robots[0];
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
