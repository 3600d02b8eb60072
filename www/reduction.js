// The background reduction of a small robot (<= SMALL_DOF): a second worker develops every expression (progress
// per expression and per graph node) and reduces the model; when done it becomes the model worker and the
// counts, the phase chart, the chosen forms, the matrices and the downloads are updated. Cancel stops it.

import { trackExports } from './downloads.js';
import { updateEntries } from './expressions.js';
import { matricesOf } from './featured.js';
import { addGraphGroups } from './graphlist.js';
import { jointWords, showStatus, showProgress } from './status.js';
import { renderTiming, renderChart, renderChosen } from './summary.js';
import { T, measure, fmtMs } from './timings.js';
import { Cancelled, takeWorker, warmSpare } from './workers.js';
import { page } from './state.js';
import { $ } from './dom.js';

const workers = page.workers;
const loads = page.load;

/** Develop and reduce the shown (small) robot in the background. */
export function startReduction() {
  const seq = loads.shown.seq;
  const w = takeWorker();
  if (workers.spare === w) workers.spare = null;
  const r = { worker: w, seq, cancelled: false, t0: performance.now() };
  loads.reducer = r;
  document.body.dataset.reducing = 'true';
  showProgress({ background: true, stage: 'generate', phase: '', done: 0, total: 0 });
  const onProgress = (p) => {
    if (loads.reducer === r && !loads.job) showProgress({ ...p, background: true });
  };
  // the derivative entries stay listed (pending there: the reduction does not develop them)
  const p = w.call('load', { source: loads.shown.source, options: loads.shown.options, reduce: true, exports: true, derivatives: $('show-derivatives').checked }, onProgress);
  const end = () => {
    if (loads.reducer === r) loads.reducer = null;
    if (!loads.reducer) {
      delete document.body.dataset.reducing;
      if (!loads.job) showProgress(null);
    }
  };
  p.then(
    (info) => {
      if (r.cancelled || loads.shown?.seq !== seq) {
        w.terminate();
        return;
      }
      end();
      const ms = performance.now() - r.t0;
      measure(`load ${seq}: background development and reduction`, r.t0);
      const old = workers.model;
      workers.model = w;
      old?.retire();
      // the same robot, now developed and reduced: counts, chart, chosen forms; downloads when their texts come
      loads.shown.info = { ...info, latex: loads.shown.info.latex, timings: { ...loads.shown.info.timings, background: info.timings } };
      loads.shown.rec.reductionMs = ms;
      renderChart(info.stats, true);
      renderChosen(info.stats.chosen);
      updateEntries(info.expressions);
      matricesOf(seq);
      trackExports(seq, w, p.req, r.t0, false);
      addGraphGroups(seq, ['reduced']);
      renderTiming();
      const failed = info.expressions.filter((e) => e.status === 'not developed').length;
      T.reductions.push({ seq, label: loads.shown.label, ms, outcome: failed ? `${failed} too large` : 'done' });
      document.body.dataset.reducedSeq = String(seq);
      if (!loads.job) showStatus(`Loaded ${info.robotName} (${jointWords(info)}); developed and reduced in the background in ${fmtMs(ms)}` +
        (failed ? ` (${failed} expressions too large to develop).` : '.'));
    },
    (e) => {
      end();
      if (r.cancelled || e instanceof Cancelled) return;
      w.terminate();
      T.reductions.push({ seq, label: loads.shown?.label, ms: performance.now() - r.t0, outcome: `failed: ${e.message}` });
      if (loads.shown?.seq === seq) showStatus(`The background reduction failed (${e.message}); expressions are developed when opened.`);
    });
  p.catch(() => {}).then(() => setTimeout(warmSpare, 50));
}

/** Stop the background reduction (quiet: a new load replaces it). */
export function stopReduction(quiet) {
  if (!loads.reducer) return;
  const r = loads.reducer;
  r.cancelled = true;
  loads.reducer = null;
  r.worker.terminate();
  delete document.body.dataset.reducing;
  if (!loads.job) showProgress(null);
  T.reductions.push({ seq: r.seq, label: loads.shown?.label, ms: performance.now() - r.t0, outcome: 'cancelled' });
  if (!quiet) {
    showStatus('Background reduction stopped: expressions are developed when opened.');
    if (loads.shown) renderChart(loads.shown.info.stats, loads.shown.info.reduced);
  }
  setTimeout(warmSpare, 0);
}
