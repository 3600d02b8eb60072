// Loading a robot (any size): a bundled one, a file (the file input, a drop) or the one the boot script asked
// for. Flow of a load:
//   1. the load worker runs `generate` only (robot, calculating graph, every output's recursion: fast for any
//      size) and replies with the summary: name, DOF list, the expression list (model.expressions(), nothing
//      developed yet), the operation counts of the recursion. The page shows all of it and every download at
//      once; that worker becomes the model worker.
//   2. right after its reply the model worker computes every export text (code of every target + LaTeX) and
//      pushes them as Blobs (downloads.js).
//   3. small robots (<= SMALL_DOF): a second worker develops every expression and reduces the model in the
//      background (reduction.js); when done it becomes the model worker. Cancel stops it.
//   4. opening an expression develops it in the model worker (entry.js; a Cancel button in the entry terminates
//      that worker and starts a fresh one regenerating the model: restartModelWorker).

import { pauseBackground, backgroundDone, clearBackground } from './background.js';
import { showRobot } from './classroom.js';
import { renderDownloads, trackExports } from './downloads.js';
import { renderIdentification } from './identification.js';
import { maybeRender, afterVisibleRendered, renderExpressionList } from './expressions.js';
import { clearFeatured, matricesOf, showFeatured } from './featured.js';
import { addGraphGroups } from './graphlist.js';
import { SMALL_DOF, MAX_FILE_BYTES } from './limits.js';
import { savePlace, restorePlace, writeHash } from './place.js';
import { startReduction, stopReduction } from './reduction.js';
import { currentOptions } from './settings.js';
import { jointWords, setState, showStatus, showError, showProgress } from './status.js';
import { renderTiming, renderModel } from './summary.js';
import { T, measure, syncBootMarks, fmtMs } from './timings.js';
import { Cancelled, deferred, takeWorker, warmSpare } from './workers.js';
import { page } from './state.js';
import { $ } from './dom.js';

const workers = page.workers;
const loads = page.load;

/** Put the robot menu and the mode switch back to what the shown model is. */
function syncControls() {
  if (!loads.shown) return;
  $('robot-select').value = loads.shown.source.kind === 'bundled' ? loads.shown.source.id : '';
  const mode = loads.shown.options.symbolic ? 'symbolic' : 'numeric';
  const r = document.querySelector(`input[name=mode][value=${mode}]`);
  if (r) r.checked = true;
}

/** Stop the load in progress (quiet: a new load replaces it). */
function cancelJob(quiet) {
  if (!loads.job) return;
  loads.job.cancelled = true;
  loads.job.worker.terminate();
  loads.job = null;
  showProgress(null);
  setState(loads.shown ? 'ready' : 'empty');
  if (!quiet) {
    syncControls();
    showStatus(loads.shown ? `Cancelled. Still showing ${loads.shown.info.robotName}.` : 'Cancelled.');
    markFinished();
  }
  setTimeout(warmSpare, 0);
}

/** The Cancel button: the load in progress, else the background reduction. */
export function cancelClicked() {
  if (loads.job) cancelJob(false);
  else if (loads.reducer) stopReduction(false);
}

/** Count finished loads in body[data-finished] (success, error or cancel) once nothing is running. */
function markFinished() {
  if (!loads.job) document.body.dataset.finished = String(++loads.finished);
}

/** tStart: when the user asked for it (the file input's change event, the drop), default now. */
export async function loadRobot(source, label, early, tStart) {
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
  const seq = ++loads.seq;
  if (early && !(sameJSON(early.source, source) && sameJSON(early.options, options))) early = null;
  const t0 = early ? early.t0 : tStart ?? performance.now();
  const worker = early ? early.worker : takeWorker();
  if (workers.spare === worker) workers.spare = null;
  const myJob = { worker, seq, cancelled: false };
  loads.job = myJob;
  setState('busy');
  showError('');
  showStatus(`Loading ${label}…`);
  showProgress({ stage: 'generate', phase: 'parse', done: 0, total: 0 });
  const featured = T.loadToRendered == null ? page.place.openExpr : null; // the first model shows its featured expression (H11) at once
  let info;
  let req;
  try {
    const onProgress = (p) => {
      if (loads.job === myJob) showProgress(p);
    };
    let p;
    if (early) {
      p = worker.adopt(early.req, onProgress);
      req = early.req;
    } else {
      p = worker.call('load', { source, options, exports: true, latex: featured ? [featured] : undefined, derivatives: $('show-derivatives').checked }, onProgress);
      req = p.req;
    }
    info = await p;
  } catch (e) {
    if (myJob.cancelled || e instanceof Cancelled) return;
    loads.job = null;
    showProgress(null);
    if (!worker.dead && !workers.spare) workers.spare = worker;
    else if (worker !== workers.spare) worker.terminate();
    setState(loads.shown ? 'ready' : 'error');
    showStatus(loads.shown ? `Still showing ${loads.shown.info.robotName}.` : '');
    syncControls();
    showError(`Could not load ${label}: ${e.message}`);
    return;
  }
  if (myJob.cancelled) return;
  loads.job = null;
  showProgress(null);
  const old = workers.model;
  workers.model = worker;
  if (old) old.terminate();
  const tReply = measure(`load ${seq} (${label}): reply`, t0);
  pauseBackground(true);
  clearBackground(); // tasks of the previous model
  const rec = { seq, label, dof: info.dofNames.length, startEpoch: performance.timeOrigin + t0, ms: null, summaryMs: null, paintedMs: null, downloadsReadyMs: null, breakdown: null };
  const place = loads.shown ? savePlace() : null; // a mode switch or a new robot keeps the scroll and the open entries
  const key = robotKey(source);
  // another robot, or the same one with other joints (a floating base toggled): derived state resets
  const changed = !loads.shown || robotKey(loads.shown.source) !== key || loads.shown.info.dofNames.join('\n') !== info.dofNames.join('\n');
  loads.shown = { seq, info, source, options, label, t0, rec };
  if (changed) {
    // a new robot: nothing derived from the previous one stays (its trace, featured expression, matrices;
    // the classroom's sliders and numbers are rebuilt by showRobot); the open expression is the link's, else
    // the first H of the new robot
    clearFeatured();
    const wanted = page.place.pendingExpr;
    page.place.pendingExpr = null;
    page.place.openExpr = wanted && info.expressions.some((e) => e.name === wanted) ? wanted : null;
    document.dispatchEvent(new CustomEvent('symdyn:robot', { detail: { seq, info, source } }));
  }
  loads.exports = trackExports(seq, worker, req, t0, true);
  renderModel(info);
  // which base model, and for a fixed base not bolted to a link named world, the toggle that floats it
  $('base-note').textContent = info.floatingBaseNote ? `Modelled with a fixed base (root link bolted to the world); a legged or humanoid robot: tick “floating base”.` : `Modelled with a ${info.baseModel ?? 'fixed base'}.`;
  renderDownloads(info);
  renderIdentification(info);
  const tList = performance.now();
  renderExpressionList(info);
  measure('renderExpressionList', tList);
  const tListed = performance.now();
  const firstEq = deferred();
  showRobot({
    key,
    source, urdf: source.kind === 'bundled' ? loads.bundledUrdf.get(source.id) : source.text, dofNames: info.dofNames, robotName: info.robotName,
    generateMs: info.timings?.generateMs, closure: info.closure, floating: !!info.floatingBase,
    deferHeavy: T.loadToRendered == null ? firstEq.promise : null,
  });
  // a mode switch keeps the open entries; a new robot only the scroll (its entries are another robot's)
  if (place) restorePlace(changed ? { ...place, open: [] } : place);
  if (!info.expressions.some((e) => e.name === page.place.openExpr)) page.place.openExpr = info.expressions.find((e) => e.kind === 'H')?.name ?? info.expressions[0]?.name ?? null;
  writeHash();
  showFeatured(seq, info.latex?.[page.place.openExpr] ? { info: info.expressions.find((e) => e.name === page.place.openExpr), latex: info.latex[page.place.openExpr] } : null, true).then(() => firstEq.resolve());
  firstEq.promise.then(() => matricesOf(seq));
  const ms = tListed - t0;
  measure(`load ${seq}: summary, downloads and expressions listed`, tReply, tListed);
  T.lastRobotMs = T.lastSummaryMs = ms;
  Object.assign(rec, { ms, summaryMs: ms, breakdown: loadBreakdown(worker, t0, tReply, tListed) });
  T.loads.push(rec);
  renderTiming();
  showStatus(`Loaded ${info.robotName} (${jointWords(info)}) in ${fmtMs(ms)}.`);
  setState('ready');
  document.body.dataset.seq = String(seq);
  // the summary on screen: the first frame after it was built (style, layout and paint included)
  requestAnimationFrame(() => setTimeout(() => {
    if (loads.shown?.seq !== seq) return;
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
  if (loads.shown?.seq !== seq) return;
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
    if (loads.shown?.seq !== seq) return;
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

/** Terminate the busy model worker and start a fresh one that regenerates the shown model. */
function restartModelWorker() {
  const old = workers.model;
  const fresh = takeWorker();
  if (workers.spare === fresh) workers.spare = null;
  workers.model = fresh; // before old.terminate(): requests it rejects are asked again of the fresh worker
  const seq = loads.shown.seq;
  const t = performance.now();
  // the export texts come again only if the replaced worker had not delivered them yet
  const needExports = !loads.exports?.files;
  const p = fresh.call('load', { source: loads.shown.source, options: loads.shown.options, exports: needExports });
  if (needExports) trackExports(seq, fresh, p.req, t, false);
  p.then(
    () => measure(`load ${seq}: model worker restarted (model regenerated)`, t),
    (e) => {
      if (!(e instanceof Cancelled) && loads.shown?.seq === seq) showError(`Could not restart the model worker: ${e.message}`);
    });
  old?.terminate();
  setTimeout(warmSpare, 50);
}

/** The Cancel button of an entry being developed in worker w. */
export function cancelDevelop(w, name) {
  showStatus(`Cancelled developing ${name}.`);
  if (w === workers.model) restartModelWorker();
  else w.terminate(); // a retired worker (the reduced model has replaced it)
}

/** A URDF file from the file input or a drop. */
export async function loadFile(file, tStart = performance.now()) {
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

/** What identifies the robot itself (the same robot in the other mode has the same key). */
export function robotKey(source) {
  return JSON.stringify(source.kind === 'bundled' ? source : { kind: 'text', name: source.fileName, n: source.text.length, h: hashText(source.text) });
}

/** A cheap fingerprint of a URDF text (the classroom keeps its sliders for the same robot). */
function hashText(t) {
  let h = 0;
  for (let i = 0; i < t.length; i += Math.max(1, t.length >> 12)) h = (h * 31 + t.charCodeAt(i)) | 0;
  return h;
}
