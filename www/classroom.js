// The classroom part of the page: the 3D view (#view3d), a slider per DOF, velocity/acceleration presets or
// sliders, and the live numbers (#live-tau: tau; #live-hg: h_G; #live-H: H(q)) from the wasm model's eval at
// that state. Small robots (up to 7 DOF, generated fast): the same wasm model generated once more in the page
// when it is idle, evaluated synchronously in the slider's input handler (microseconds). Until then, and for
// big robots: a worker of its own (the eval worker: the robot generated again there, numeric parameters), never
// behind a develop in the model worker, at most one eval in flight, moves meanwhile coalesced into one eval of
// the latest state. The 3D view renders once per animation frame. #live[data-where] says which ('page' or
// 'worker').
//
// Test hooks: `#view3d canvas`; `input[type=range][data-joint="JOINT"]` one per DOF (the model's DOF names);
// `#live-tau [data-joint="JOINT"]` whose text is tau of that joint at 12 significant digits (data-value holds
// every digit); `#live` has data-evals, the number of evaluations shown.

import { fmtNumber } from './texflow.js';
import { $, el } from './dom.js';

const PRESETS = {
  rest: { label: 'at rest: q̇ = 0, q̈ = 0', dq: 0, ddq: 0 },
  swing: { label: 'moving: q̇ = 1, q̈ = 0', dq: 1, ddq: 0 },
  accel: { label: 'accelerating: q̇ = 0, q̈ = 1', dq: 0, ddq: 1 },
  both: { label: 'q̇ = 1, q̈ = 1', dq: 1, ddq: 1 },
  custom: { label: 'sliders for q̇ and q̈', dq: null, ddq: null },
};
const MAIN_THREAD_MAX_DOF = 7; // up to this many DOF the live numbers come from a model in the page itself
const MAIN_THREAD_MAX_GENERATE_MS = 2000; // ... unless the worker took longer than this to generate it (a one-off pause when idle)
const LIVE_DIGITS = 12; // the live values' text (tests compare it with `symdyn eval` within 1e-9)
const H_MAX_DOF = 30; // H(q) shown as a matrix up to this size

let ctx = null; // { makeWorker, measure, timings }
let st = null; // the robot shown: { key, dofNames, joints: Map name -> {lower, upper, kind}, q, dq, ddq, ... }
let evalWorker = null;
let local = null; // { st, model }: the same wasm model in the page (small robots): eval synchronously in the input handler
let wasmPage = null; // promise of the page's own wasm instance (the module compiled once, see index.html)
let evalLoad = null; // promise of the eval worker's load of the current robot
let evalBusy = false;
let evalDirty = false;
let inputT = null; // performance.now() of the oldest input not yet shown
let view = null; // RobotView
let viewModule = null; // promise of view3d.js
let scale = { tau: 1e-9, hg: 1e-9 };

export function initClassroom(c) {
  ctx = c;
  ctx.timings.live = [];
  $('motion-preset').replaceChildren(...Object.entries(PRESETS).map(([k, p]) => el('option', { value: k, text: p.label })));
  $('motion-preset').addEventListener('change', () => {
    applyPreset();
    schedule();
  });
  $('frames').addEventListener('change', (ev) => view?.setFrames(ev.target.checked));
  $('reset-pose').addEventListener('click', () => {
    if (!st) return;
    st.q.fill(0);
    for (let i = 0; i < st.dofNames.length; i++) st.q[i] = clampTo(st, i, 0);
    syncSliders();
    schedule();
  });
}

function clampTo(s, i, v) {
  const j = s.limits[i];
  return Math.min(j.upper, Math.max(j.lower, v));
}

/** Joint limits from the URDF text (DOMParser: names stay text); continuous and unlimited joints get ±π. */
function jointLimits(urdf, dofNames) {
  const map = new Map();
  try {
    const doc = new DOMParser().parseFromString(urdf, 'application/xml');
    for (const j of doc.querySelectorAll('robot > joint')) {
      const name = j.getAttribute('name');
      const kind = j.getAttribute('type');
      const lim = j.querySelector(':scope > limit');
      let lower = Number(lim?.getAttribute('lower'));
      let upper = Number(lim?.getAttribute('upper'));
      if (kind === 'continuous' || !lim || !Number.isFinite(lower) || !Number.isFinite(upper) || !(upper > lower)) {
        lower = kind === 'prismatic' ? -0.5 : -Math.PI;
        upper = kind === 'prismatic' ? 0.5 : Math.PI;
      }
      map.set(name, { lower, upper, kind });
    }
  } catch {}
  return dofNames.map((n) => map.get(n) ?? { lower: -Math.PI, upper: Math.PI, kind: 'revolute' });
}

/**
 * A robot is shown (a load succeeded). `key` identifies the robot itself (the same robot in the other mode keeps
 * the sliders and the view).
 */
export function showRobot({ key, source, urdf, dofNames, robotName, deferHeavy, generateMs }) {
  $('classroom').hidden = false;
  if (st && st.key === key && st.dofNames.join('\n') === dofNames.join('\n')) return;
  const n = dofNames.length;
  if (local) {
    local.model.free();
    local = null;
  }
  st = { key, source, urdf, dofNames, robotName, generateMs, limits: jointLimits(urdf ?? '', dofNames), q: new Float64Array(n), dq: new Float64Array(n), ddq: new Float64Array(n) };
  for (let i = 0; i < n; i++) st.q[i] = clampTo(st, i, 0);
  scale = { tau: 1e-9, hg: 1e-9 };
  buildSliders();
  buildLive();
  applyPreset();
  // the eval worker and the 3D view: after the first equation is on screen
  const heavy = () => {
    if (!st || st.key !== key) return;
    startEval();
    startView();
  };
  if (deferHeavy) deferHeavy.then(heavy);
  else heavy();
}

function buildSliders() {
  const box = $('sliders');
  box.replaceChildren();
  const motion = $('motion-sliders');
  motion.replaceChildren();
  st.dofNames.forEach((name, i) => {
    const lim = st.limits[i];
    const unit = lim.kind === 'prismatic' ? 'm' : 'rad';
    const id = `q-slider-${i}`;
    const input = el('input', { type: 'range', id, min: String(lim.lower), max: String(lim.upper), step: 'any', value: String(st.q[i]) });
    input.dataset.joint = name;
    input.dataset.index = String(i);
    const out = el('output', { class: 'slider-value', htmlFor: id, text: `${st.q[i].toFixed(3)} ${unit}` });
    input.addEventListener('input', () => {
      st.q[i] = Number(input.value);
      out.textContent = `${st.q[i].toFixed(3)} ${unit}`;
      mark();
      schedule();
    });
    box.append(el('div', { class: 'slider-row' },
      el('label', { htmlFor: id }, el('span', { class: 'q-sym', text: `q${i + 1}` }), ' ', el('span', { class: 'joint-name', text: name })),
      input, out));
    // q̇ and q̈ sliders (shown with the "sliders" preset); data-joint-dq / data-joint-ddq, not data-joint
    for (const [arr, key, sym, max] of [[st.dq, 'dq', 'q̇', 3], [st.ddq, 'ddq', 'q̈', 10]]) {
      const mid = `${key}-slider-${i}`;
      const mi = el('input', { type: 'range', id: mid, min: String(-max), max: String(max), step: 'any', value: '0' });
      mi.dataset[key === 'dq' ? 'jointDq' : 'jointDdq'] = name;
      const mo = el('output', { class: 'slider-value', htmlFor: mid, text: '0' });
      mi.addEventListener('input', () => {
        arr[i] = Number(mi.value);
        mo.textContent = arr[i].toFixed(2);
        mark();
        schedule();
      });
      motion.append(el('div', { class: 'slider-row' }, el('label', { htmlFor: mid }, el('span', { class: 'q-sym', text: `${sym}${i + 1}` }), ' ', el('span', { class: 'joint-name', text: name })), mi, mo));
    }
  });
}

function syncSliders() {
  for (const input of $('sliders').querySelectorAll('input[type=range]')) {
    const i = Number(input.dataset.index);
    input.value = String(st.q[i]);
    input.dispatchEvent(new Event('input'));
  }
}

function applyPreset() {
  if (!st) return;
  const p = PRESETS[$('motion-preset').value] ?? PRESETS.rest;
  const custom = p.dq == null;
  $('motion-sliders').hidden = !custom;
  if (!custom) {
    st.dq.fill(p.dq);
    st.ddq.fill(p.ddq);
  } else {
    for (const mi of $('motion-sliders').querySelectorAll('input[type=range]')) {
      const i = st.dofNames.indexOf(mi.dataset.jointDq ?? mi.dataset.jointDdq);
      (mi.dataset.jointDq != null ? st.dq : st.ddq)[i] = Number(mi.value);
    }
  }
  mark();
}

function barRow(kind, name, i) {
  const fill = el('span', { class: 'live-fill' });
  const num = el('span', { class: 'live-num', text: '…' });
  num.dataset.joint = name;
  return {
    row: el('div', { class: `live-row ${kind}` },
      el('span', { class: 'live-name' }, el('span', { class: 'q-sym', text: `${kind === 'tau' ? 'τ' : 'hG'}${i + 1}` }), ' ', el('span', { class: 'joint-name', text: name })),
      el('span', { class: 'live-bar', 'aria-hidden': 'true' }, el('span', { class: 'live-zero' }), fill),
      num),
    fill,
    num,
  };
}

function buildLive() {
  const tau = $('live-tau');
  const hg = $('live-hg');
  st.rows = { tau: [], hg: [] };
  tau.replaceChildren();
  hg.replaceChildren();
  st.dofNames.forEach((name, i) => {
    const a = barRow('tau', name, i);
    tau.append(a.row);
    st.rows.tau.push(a);
    const b = barRow('hg', name, i);
    hg.append(b.row);
    st.rows.hg.push(b);
  });
  const H = $('live-H');
  H.replaceChildren();
  st.cells = null;
  const n = st.dofNames.length;
  if (n > H_MAX_DOF) {
    H.append(el('p', { class: 'note', text: `H(q) is ${n}×${n}: too large to show here; its entries are the expressions H_ij below.` }));
    return;
  }
  const table = el('table', { class: 'matrix', 'aria-label': 'H(q) at the sliders’ position' });
  const tbody = el('tbody');
  st.cells = [];
  for (let r = 0; r < n; r++) {
    const tr = el('tr');
    for (let c = 0; c < n; c++) {
      const td = el('td', { text: '…' });
      td.dataset.row = String(r + 1);
      td.dataset.col = String(c + 1);
      tr.append(td);
      st.cells.push(td);
    }
    tbody.append(tr);
  }
  table.append(tbody);
  H.append(el('div', { class: 'matrix-wrap' }, table));
}

function mark() {
  inputT ??= performance.now();
}

function schedule() {
  if (!st) return;
  if (view) view.setJoints(Object.fromEntries(st.dofNames.map((n, i) => [n, st.q[i]])));
  if (local?.st === st) {
    runLocal();
    return;
  }
  // throttled: at most one eval in flight (a reply takes well under a frame); moves meanwhile are coalesced
  // into one eval of the latest state when the reply comes
  if (evalBusy) {
    evalDirty = true;
    return;
  }
  runEval();
}

/** Small robots: the model generated once more in the page (when idle), so a slider move is evaluated at once. */
function startLocal() {
  const mine = st;
  if (!st.urdf || st.dofNames.length > MAIN_THREAD_MAX_DOF || !(st.generateMs <= MAIN_THREAD_MAX_GENERATE_MS)) return;
  wasmPage ??= import('./pkg/symdyn.js').then(async (m) => {
    const module = await (window.__symdynBoot?.module ?? null);
    await m.default(module ? { module_or_path: module } : undefined);
    return m;
  });
  wasmPage.then((m) => new Promise((resolve) => (window.requestIdleCallback ?? setTimeout)(() => resolve(m), { timeout: 1000 }))).then((m) => {
    if (st !== mine) return;
    const t = performance.now();
    const model = m.generate(mine.urdf, { symbolic: false });
    ctx.measure('page: live model generated', t);
    if (st !== mine || model.dofNames.join('\n') !== mine.dofNames.join('\n')) {
      model.free();
      return;
    }
    local = { st: mine, model };
    $('live').dataset.where = 'page';
  }).catch((e) => ctx.measure(`page: live model unavailable (${e.message})`, performance.now()));
}

function runLocal() {
  const t0 = inputT ?? performance.now();
  inputT = null;
  const q = Array.from(st.q);
  const dq = Array.from(st.dq);
  const ddq = Array.from(st.ddq);
  try {
    const t = performance.now();
    const r = local.model.eval(st.q, st.dq, st.ddq);
    const evalMs = performance.now() - t;
    showLive(r, q, dq, ddq);
    const now = performance.now();
    ctx.timings.live.push({ ms: now - t0, evalRoundTripMs: 0, evalMs, dof: q.length, where: 'page' });
    if (ctx.timings.live.length > 500) ctx.timings.live.shift();
    $('live-status').textContent = '';
  } catch (e) {
    $('live-status').textContent = `Live numbers: ${e.message}`;
  }
}

function startEval() {
  startLocal();
  $('live').dataset.where = 'worker';
  if (!evalWorker || evalWorker.dead) evalWorker = ctx.makeWorker();
  const mine = st;
  const t = performance.now();
  evalLoad = evalWorker.call('load', { source: st.source, options: { symbolic: false }, evalOnly: true });
  evalLoad.then(() => {
    ctx.measure('eval worker: robot generated', t);
    if (st === mine) schedule();
  }, (e) => {
    if (st === mine) $('live-status').textContent = `Live numbers unavailable: ${e.message}`;
  });
}

async function runEval() {
  if (!st || !evalLoad) return;
  const mine = st;
  evalBusy = true;
  evalDirty = false;
  const q = Array.from(st.q);
  const dq = Array.from(st.dq);
  const ddq = Array.from(st.ddq);
  const t0 = inputT;
  inputT = null;
  let r;
  try {
    await evalLoad;
    if (st !== mine) return;
    const t = performance.now();
    r = await evalWorker.call('eval', { q, dq, ddq });
    if (st !== mine) return;
    showLive(r, q, dq, ddq);
    const now = performance.now();
    if (t0 != null) {
      const rec = { ms: now - t0, evalRoundTripMs: now - t, evalMs: r.evalMs, dof: q.length };
      ctx.timings.live.push(rec);
      if (ctx.timings.live.length > 500) ctx.timings.live.shift();
    }
    $('live-status').textContent = '';
  } catch (e) {
    if (st === mine) $('live-status').textContent = `Live numbers: ${e.message}`;
  } finally {
    if (st === mine) {
      evalBusy = false;
      if (evalDirty) schedule();
    } else evalBusy = false;
  }
}

function setBar(row, v, s) {
  const f = Math.min(1, Math.abs(v) / s) * 50;
  row.fill.style.width = `${f}%`;
  row.fill.style.left = v >= 0 ? '50%' : `${50 - f}%`;
  row.fill.classList.toggle('neg', v < 0);
}

function showLive(r, q, dq, ddq) {
  const n = st.dofNames.length;
  let mt = 0;
  let mg = 0;
  for (let i = 0; i < n; i++) {
    mt = Math.max(mt, Math.abs(r.tau[i]));
    mg = Math.max(mg, Math.abs(r.g[i]));
  }
  // bars on a common scale that only grows (so a bar's length means the same while dragging)
  scale.tau = Math.max(scale.tau, mt, mg);
  scale.hg = scale.tau;
  for (let i = 0; i < n; i++) {
    const a = st.rows.tau[i];
    a.num.textContent = fmtNumber(r.tau[i], LIVE_DIGITS);
    a.num.dataset.value = String(r.tau[i]);
    setBar(a, r.tau[i], scale.tau);
    const b = st.rows.hg[i];
    b.num.textContent = fmtNumber(r.g[i], LIVE_DIGITS);
    b.num.dataset.value = String(r.g[i]);
    setBar(b, r.g[i], scale.hg);
  }
  if (st.cells) {
    for (let k = 0; k < st.cells.length; k++) {
      st.cells[k].textContent = fmtNumber(r.M[k]);
      st.cells[k].dataset.value = String(r.M[k]);
    }
  }
  const live = $('live');
  live.dataset.evals = String((Number(live.dataset.evals) || 0) + 1);
  live.dataset.state = JSON.stringify({ q, dq, ddq });
}

/** Digits changed: the matrix follows (tau and h_G keep 12 digits). */
export function refreshDigits() {
  if (!st?.cells) return;
  for (const td of st.cells) if (td.dataset.value != null) td.textContent = fmtNumber(Number(td.dataset.value));
}

function startView() {
  const host = $('view3d-canvas');
  const note = $('view3d-note');
  view?.dispose();
  view = null;
  delete $('view3d').dataset.ready;
  delete host.dataset.rendered;
  if (!st.urdf) {
    note.textContent = 'No URDF text for the 3D view.';
    return;
  }
  viewModule ??= import('./view3d.js');
  const mine = st;
  viewModule.then((m) => {
    if (st !== mine) return;
    if (!m.webglAvailable()) {
      note.textContent = 'This browser has no WebGL: the 3D view is off (the sliders and live numbers still work).';
      return;
    }
    try {
      view = new m.RobotView(host, st.urdf);
      window.symdynView = view; // test hook: symdynView.sample()
      view.setFrames($('frames').checked);
      view.setJoints(Object.fromEntries(st.dofNames.map((n, i) => [n, st.q[i]])));
      note.textContent = view.standIns ? `Links without drawable geometry (meshes are not loaded) are drawn as grey capsules (${view.standIns}).` : '';
      $('view3d').dataset.ready = 'true';
    } catch (e) {
      note.textContent = `3D view unavailable: ${e.message}`;
    }
  }, (e) => {
    note.textContent = `3D view unavailable: ${e.message}`;
  });
}
