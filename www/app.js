// symdyn page: start-up and the page's events. No framework, no bundler: ES modules by role (three.js and
// urdf-loader through the import map of index.html). All text that can come from a URDF is inserted with
// textContent; the only HTML inserted is KaTeX's output for LaTeX produced (and escaped) by the Rust side.
//
// Modules:
//   state.js        the page's mutable state, one object with a part per role
//   workers.js      the module workers (worker.js: wasm instance, one Model): requests, the model worker, a spare
//   loading.js      loading a robot (bundled, file, drop), the model worker's restart after a cancel
//   reduction.js    the background development and reduction of a small robot
//   summary.js      the model summary, its loops, the operations per phase, the chosen forms
//   downloads.js    the code and LaTeX downloads;  identification.js  the base parameters, the regressor download
//   expressions.js  the expression list; entry.js one opened entry; graphlist.js the graph equations;
//   filter.js       the list's filter
//   featured.js     the open expression near the top, the matrices (matrices.js), the trace (trace.js)
//   place.js        the student's place (scroll, open entries) and the URL hash
//   settings.js     the mode switch and the significant digits (texflow.js: readable LaTeX)
//   tex.js          KaTeX typesetting;  background.js  the idle-time queue;  status.js  status and progress
//   timings.js      window.symdynTimings;  limits.js  the page's size limits;  dom.js  DOM helpers
//   classroom.js    the sliders (sliders.js), live numbers (live.js), closed chains (closedchain.js) and the 3D
//                   view (view3d.js, loaded on demand; view3d_mechanism.js: loops, ground, reach, labels)
//   letgo.js        the robot let go (simworker.js; potential.js: a pose's potential energy), its energy plot
//   trajectory.js   a motion's τ(t) and its parts (uPlot);  share.js  the lesson's link;  fitwide.js  wide
//                   matrices;  eqtools.js  one equation as LaTeX, SVG, PNG, and the picture for print.css
// A new robot dispatches 'symdyn:robot' on document (loading.js): what is derived from a robot resets there.
//
// Start-up (see the boot script in index.html): the wasm module is compiled once by the page and handed to
// every worker (so each worker only instantiates it, and code tiered up in one is used by all); the first
// worker is started and asked for the robot of the URL hash (else the planar 2R) before CSS, KaTeX and these
// modules are loaded.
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

import { initClassroom } from './classroom.js';
import { initEquationTools } from './eqtools.js';
import { initShare, sharedRobot } from './share.js';
import { initTrajectory } from './trajectory.js';
import './letgo.js';
import { applyFilter } from './filter.js';
import { toggleDerivatives } from './expressions.js';
import { cancelClicked, loadRobot, loadFile } from './loading.js';
import { onHashChange } from './place.js';
import { rerenderDigits } from './settings.js';
import { setState, showStatus, showError } from './status.js';
import { katexReady, KATEX_OPTIONS, warmKatex } from './tex.js';
import { boot, T, measure } from './timings.js';
import { setupTrace } from './trace.js';
import { Cancelled, SymdynWorker, takeWorker } from './workers.js';
import { page } from './state.js';
import { $, el } from './dom.js';

const workers = page.workers;
const loads = page.load;

/** A URDF file dropped anywhere on the page is loaded. */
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
  page.place.openExpr = page.place.pendingExpr = boot?.hash?.expr ?? 'H11';
  setupDrop();
  setupTrace({
    call: (op, args) => workers.model.call(op, args),
    current: (seq, name) => loads.shown?.seq === seq && page.place.openExpr === name,
    katexReady,
    katexOptions: KATEX_OPTIONS,
    isCancelled: (e) => e instanceof Cancelled,
  });
  initClassroom({ makeWorker: () => new SymdynWorker(), measure, timings: T });
  initTrajectory();
  initShare();
  initEquationTools();
  $('digits').addEventListener('change', rerenderDigits);
  window.addEventListener('hashchange', onHashChange);
  if (boot?.hash?.mode === 'symbolic') document.querySelector('input[name=mode][value=symbolic]').checked = true;
  // a link to a derivative entry: the list shows the derivatives (the boot script loaded them already)
  if (boot?.hash?.derivatives) $('show-derivatives').checked = true;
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
      if (loads.shown) loadRobot(loads.shown.source, loads.shown.label); // the same robot: its place is kept (savePlace)
    });
  }
  $('show-derivatives').addEventListener('change', () => toggleDerivatives().catch((e) => {
    if (!(e instanceof Cancelled)) showError(`Could not list the derivatives: ${e.message}`);
  }));
  $('floating-base').addEventListener('change', () => {
    if (loads.shown) loadRobot(loads.shown.source, loads.shown.label);
  });
  const select = $('robot-select');
  select.addEventListener('change', () => {
    const opt = select.selectedOptions[0];
    if (opt && opt.value) loadRobot({ kind: 'bundled', id: opt.value }, opt.textContent);
  });

  // The boot script (index.html) started the first worker and asked it for 'hello' and the first robot.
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
  workers.spare = first; // loadRobot takes it
  $('version').textContent = `symdyn ${hello.version}`;
  select.replaceChildren(el('option', { value: '', text: '(uploaded file)', disabled: true }));
  for (const r of hello.robots) {
    select.append(el('option', { value: r.id, text: r.name }));
    if (r.urdf) loads.bundledUrdf.set(r.id, r.urdf);
  }
  select.disabled = false;
  // the robot of the URL hash, else the planar 2R: the first robot a newcomer sees
  const initial = hello.robots.find((r) => r.id === boot?.hash?.robot) ?? hello.robots.find((r) => r.id === 'planar2r') ?? hello.robots[0];
  if (!initial) {
    setState('empty');
    showStatus('Open or drop a URDF file.');
    return;
  }
  // a shared link to an uploaded robot: its URDF from the link or this browser's storage
  const shared = await sharedRobot();
  if (shared?.source) {
    select.value = '';
    await loadRobot(shared.source, shared.source.fileName);
    return;
  }
  select.value = initial.id;
  const e = early && boot.early;
  await loadRobot({ kind: 'bundled', id: initial.id }, initial.name,
    e ? { worker: early, req: e.req, source: e.source, options: e.options, t0: 0 } : undefined);
  // a link whose uploaded robot cannot be had: said over the robot shown instead
  if (shared?.error) showError(shared.error);
}

main();
