// symdyn page. No framework. All text that can come from a URDF is inserted with textContent;
// the only HTML inserted is KaTeX's output for LaTeX produced (and escaped) by the Rust side.
//
// Workers: the model worker holds the Model shown on the page and answers LaTeX / export requests;
// a load runs in a separate job worker which becomes the model worker when it succeeds. Cancel
// terminates the job worker only, so the shown model stays usable. A spare worker is kept warm.

window.symdynTimings = { loadToRendered: null, lastRobotMs: null };

const WORKER_URL = new URL('./worker.js', import.meta.url);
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
class SymdynWorker {
  constructor() {
    this.worker = new Worker(WORKER_URL, { type: 'module' });
    this.pending = new Map();
    this.dead = false;
    this.worker.onmessage = (ev) => {
      const m = ev.data;
      const p = this.pending.get(m.req);
      if (!p) return;
      if (m.progress) {
        p.onProgress?.(m.progress);
        return;
      }
      this.pending.delete(m.req);
      if (m.ok) p.resolve(m.result);
      else {
        if (m.fatal) this.dead = true;
        p.reject(new Error(m.message));
      }
    };
    this.worker.onerror = (ev) => {
      ev.preventDefault?.();
      this.fail(new Error(ev.message ? `worker error: ${ev.message}` : 'the worker failed to start (is pkg/ built?)'));
    };
  }
  call(op, args = {}, onProgress) {
    if (this.dead) return Promise.reject(new Error('the worker stopped; reload the robot'));
    const req = nextReq++;
    return new Promise((resolve, reject) => {
      this.pending.set(req, { resolve, reject, onProgress });
      this.worker.postMessage({ req, op, ...args });
    });
  }
  fail(err) {
    this.dead = true;
    for (const p of this.pending.values()) p.reject(err);
    this.pending.clear();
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

async function loadRobot(source, label) {
  try {
    await loadRobotInner(source, label);
  } finally {
    markFinished();
  }
}

async function loadRobotInner(source, label) {
  cancelJob(true);
  const options = currentOptions();
  const seq = ++seqCounter;
  const t0 = performance.now();
  const worker = takeWorker();
  const myJob = { worker, seq, cancelled: false };
  job = myJob;
  setState('busy');
  showError('');
  showStatus(`Loading ${label}…`);
  showProgress({ stage: 'generate', phase: 'parse', done: 0, total: 0 });
  let info;
  try {
    info = await worker.call('load', { source, options }, (p) => {
      if (job === myJob) showProgress(p);
    });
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
  shown = { seq, info, source, options, label };
  renderModel(info);
  const ms = performance.now() - t0;
  window.symdynTimings.lastRobotMs = ms;
  $('timing').textContent =
    `generate ${fmtMs(info.timings.generateMs)}, reduce ${fmtMs(info.timings.reduceMs)}, ` +
    `listed ${fmtMs(ms)} after loading started`;
  showStatus(`Loaded ${info.robotName} (${info.dofNames.length} DOF) in ${fmtMs(ms)}.`);
  setState('ready');
  document.body.dataset.seq = String(seq);
  setTimeout(warmSpare, 50);
  if (window.symdynTimings.loadToRendered == null) {
    // The bench measures page load -> first model with H11 (or the first expression) rendered.
    const featured = document.querySelector('#expr-list details.expr[data-name="H11"]') ?? document.querySelector('#expr-list details.expr');
    if (featured) {
      featured.open = true;
      featured._visible = true;
      maybeRender(featured);
    }
    await afterVisibleRendered();
    window.symdynTimings.loadToRendered = performance.now(); // since navigation start
    document.body.dataset.firstRendered = 'true';
  }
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
  renderExpressionList(info);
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
  const stem = sanitizeName(info.robotName);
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
let observer = null;
let inflight = new Set();

function katexReady() {
  if (window.katex) return Promise.resolve(window.katex);
  return new Promise((resolve, reject) => {
    const tick = () => (window.katex ? resolve(window.katex) : document.readyState === 'complete' ? reject(new Error('KaTeX did not load (vendor/katex missing?)')) : setTimeout(tick, 20));
    tick();
  });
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
  try {
    katex.render(src, target, { displayMode: true, throwOnError: true, strict: 'ignore', trust: false, maxExpand: 100000, maxSize: 50 });
  } catch (e) {
    target.replaceChildren(el('pre', { class: 'tex-src', text: tex }), el('p', { class: 'error-inline', text: `KaTeX could not render this: ${e.message}` }));
  }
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

async function afterVisibleRendered() {
  await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  while (inflight.size) await Promise.allSettled([...inflight]);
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

function renderExpressionList(info) {
  observer?.disconnect();
  observer = new IntersectionObserver(
    (entries) => {
      for (const en of entries) {
        en.target._visible = en.isIntersecting;
        if (en.isIntersecting) maybeRender(en.target);
      }
    },
    { rootMargin: '300px 0px' });
  const list = $('expr-list');
  list.replaceChildren();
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
          const r = await worker.call('latex', { name: e.name });
          if (shown?.seq !== seq) throw new Cancelled();
          body.replaceChildren();
          const pair = el('div', { class: 'pair' });
          body.append(pair);
          const a = texBlock('developed', e.developed, pair);
          const b = texBlock('reduced', e.reduced, pair);
          await renderTex(a, r.developed);
          await renderTex(b, r.reduced);
        },
      });
      entry.dataset.name = e.name;
      g.append(entry);
      allEntries.push(entry);
    }
    frag.append(g);
  }
  const graphTitles = { newton_euler: 'Newton–Euler calculating graph (starting model)', reduced: 'Reduced calculating graph' };
  for (const which of ['newton_euler', 'reduced']) {
    const names = info.graphs[which] ?? [];
    if (!names.length) continue;
    const g = el('section', { class: 'group graph', dataset: { kind: which } }, el('h3', { text: `${graphTitles[which]} (${names.length} equations)` }));
    names.forEach((name, index) => {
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
      g.append(entry);
      allEntries.push(entry);
    });
    frag.append(g);
  }
  if (info.graphs.errors?.length) frag.append(el('p', { class: 'error-inline', text: info.graphs.errors.join('; ') }));
  list.append(frag);
  for (const e of allEntries) observer.observe(e);
  applyFilter();
}

function confirmHuge(body, addends) {
  return new Promise((resolve) => {
    const b = el('button', { type: 'button', text: `Render ${addends} addends (may take a while)` });
    b.addEventListener('click', () => resolve(), { once: true });
    body.replaceChildren(el('p', { class: 'note', text: 'This expression is very long.' }), b);
  });
}

function applyFilter() {
  const terms = $('filter').value.trim().toLowerCase().split(/\s+/).filter(Boolean);
  let shownCount = 0;
  let total = 0;
  for (const g of document.querySelectorAll('#expr-list .group')) {
    let any = false;
    for (const d of g.querySelectorAll('details.expr')) {
      total++;
      const ok = !terms.length || terms.some((t) => d.dataset.search.includes(t));
      d.hidden = !ok;
      if (ok) {
        any = true;
        shownCount++;
      }
    }
    g.hidden = !any;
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

  const first = takeWorker();
  let hello;
  try {
    hello = await first.call('hello');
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
  await loadRobot({ kind: 'bundled', id: initial.id }, initial.name);
}

main();
