// Identification (#identification): the base parameters of the shown robot (Model.baseParameters(): by
// Gautier-Khalil's closed-form grouping rules, then the numerical rank of the regressor, each a combination of
// standard parameters with its URDF value and where its definition comes from)
// and a download of the regressor Y and the base regressor Y_b as code in a chosen language
// (exportModel(model, target, { outputs: ['Y', 'Yb'] }): functions `regressor` and `base_regressor`).
// Identification from a recording (#ident-recording): a CSV uploaded (and optionally a second one to validate
// on), parsed here into Float64Array columns, identified in the model worker (identify() on a numeric model of
// the shown robot with the chosen friction and motor inertia); the estimates with ± std, the condition number
// and, per joint, a uPlot of the measured torque against the predicted one.
// Every text goes in with textContent (dom.js `el`), like everything else that derives from a URDF.

import { saveBlob, fileStem, TARGETS } from './downloads.js';
import { showError } from './status.js';
import { Cancelled, callModel } from './workers.js';
import { page } from './state.js';
import { $, el } from './dom.js';
import uPlot from 'uplot';

const loads = page.load;

/** Robots up to this many DOF get their base parameters computed at once; larger ones on request. */
const AUTO_DOF = 12;

/** The languages the regressor downloads in (the code targets; the C source's include names its header). */
const CODE_TARGETS = TARGETS.filter((t) => t.target !== 'latex');

/** File name of the regressor download in target `t`. */
function regressorFile(t) {
  return fileStem() + t.suffix.replace('_dynamics', '_regressor');
}

/** The section for a newly shown model `info`: its base parameters (now, or on request) and the download. */
export function renderIdentification(info) {
  const box = $('identification');
  if (!box) return;
  const list = $('base-params');
  const count = $('base-count');
  list.replaceChildren();
  box.dataset.ready = 'false';
  const seq = loads.shown?.seq;
  const compute = $('base-compute');
  const run = () => {
    compute.hidden = true;
    count.textContent = 'Computing the base parameters…';
    showBaseParameters(seq);
  };
  compute.onclick = run;
  if (info.dofNames.length <= AUTO_DOF) run();
  else {
    count.textContent = `${info.dofNames.length} DOF: the rank of the regressor takes a moment.`;
    compute.hidden = false;
  }
  const select = $('regressor-lang');
  if (!select.options.length) {
    for (const t of CODE_TARGETS) select.append(el('option', { value: t.target, text: t.label }));
  }
  $('regressor-download').onclick = () => downloadRegressor(CODE_TARGETS.find((t) => t.target === select.value));
  renderRecording(info, seq);
}

/** Most samples a plot draws (every k-th sample beyond). */
const PLOT_POINTS = 4000;

/** The recording part for the shown model: the upload, the options, the result of the last run. */
function renderRecording(info, seq) {
  const box = $('ident-recording');
  if (!box) return;
  const run = $('ident-run');
  const status = $('ident-status');
  const table = $('ident-table');
  const plots = $('ident-plots');
  for (const p of plots.querySelectorAll('figure')) p._plot?.destroy();
  plots.replaceChildren();
  table.hidden = true;
  table.tBodies[0].replaceChildren();
  status.textContent = '';
  box.dataset.ready = 'idle';
  const closed = !!info.closure;
  const file = $('ident-csv');
  const ready = () => {
    run.disabled = closed || !file.files?.length;
  };
  file.onchange = ready;
  ready();
  if (closed) status.textContent = 'Identification is for open chains: this robot has loop joints.';
  run.onclick = () => identifyRecording(info, seq);
}

/** Columns of a CSV recording for `joints` (kinds q, dq, ddq, tau) as Float64Arrays; throws naming the row and the column. */
export function parseRecording(text, joints, what) {
  const lines = text.split(/\r?\n/).filter((l) => l.trim() !== '');
  if (!lines.length) throw new Error(`${what}: empty file (expected a header naming q_<joint>, dq_<joint>, ddq_<joint>, tau_<joint>)`);
  const header = lines[0].split(',').map((c) => c.trim().replace(/^"|"$/g, ''));
  const rows = lines.length - 1;
  if (!rows) throw new Error(`${what}: no data rows after the header`);
  const columns = {};
  const wanted = [];
  for (const kind of ['q', 'dq', 'ddq', 'tau']) {
    for (const j of joints) {
      const name = `${kind}_${j}`;
      const at = header.indexOf(name);
      if (at < 0) throw new Error(`${what}: no column "${name}" in the header (the robot's joints are ${joints.join(', ')})`);
      columns[name] = new Float64Array(rows);
      wanted.push([name, at]);
    }
  }
  for (let r = 0; r < rows; r++) {
    const cells = lines[r + 1].split(',');
    for (const [name, at] of wanted) {
      const cell = (cells[at] ?? '').trim();
      if (cell === '') throw new Error(`${what}: row ${r + 1}, column "${name}": the value is missing`);
      const x = Number(cell);
      if (!Number.isFinite(x)) throw new Error(`${what}: row ${r + 1}, column "${name}": "${cell.slice(0, 40)}" is not a finite number`);
      columns[name][r] = x;
    }
  }
  return { columns, rows };
}

async function identifyRecording(info, seq) {
  const box = $('ident-recording');
  const status = $('ident-status');
  const run = $('ident-run');
  const joints = info.dofNames;
  const read = async (input) => {
    const f = input.files?.[0];
    return f ? parseRecording(await f.text(), joints, f.name) : null;
  };
  run.disabled = true;
  box.dataset.ready = 'running';
  status.textContent = 'Identifying…';
  try {
    const train = await read($('ident-csv'));
    const test = await read($('ident-validate-csv'));
    const friction = ['viscous', 'coulomb', 'offset'].filter((k) => $(`ident-${k}`).checked);
    const r = await callModel('identify', {
      data: train.columns,
      validate: test?.columns,
      friction: friction.length ? friction : ['none'],
      armature: $('ident-armature').checked,
    }, seq);
    if (loads.shown?.seq !== seq) return;
    showEstimates(r, test ? test : train, !!test);
    box.dataset.ready = 'true';
  } catch (e) {
    if (e instanceof Cancelled || loads.shown?.seq !== seq) return;
    status.textContent = `Identification failed: ${e.message}`;
    box.dataset.ready = 'error';
  } finally {
    run.disabled = !$('ident-csv').files?.length;
  }
}

function showEstimates(r, shown, validated) {
  const status = $('ident-status');
  const cond = Number(r.conditionNumber.toPrecision(4));
  status.replaceChildren(
    el('span', { id: 'ident-cond', text: `Condition number ${cond}` }),
    `; ${r.samples} samples, ${r.baseParameters.length} base parameters, in ${Math.round(r.identifyMs)} ms.`,
    ...r.warnings.slice(0, 3).map((w) => el('span', { class: 'note', text: ` ${w}.` })),
    r.warnings.length > 3 ? el('span', { class: 'note', text: ` (${r.warnings.length - 3} more warnings)` }) : null,
  );
  const table = $('ident-table');
  table.tBodies[0].replaceChildren(
    ...r.baseParameters.map((p) =>
      el('tr', { class: p.relativeStd === null || p.relativeStd > 10 ? 'poor' : '', dataset: { name: p.name } },
        el('td', {}, el('code', { text: p.name })),
        el('td', { text: formatValue(p.value) }),
        el('td', { text: `± ${formatValue(p.std)}` }),
        el('td', { text: p.relativeStd === null ? '–' : p.relativeStd.toFixed(2) }))),
  );
  table.hidden = false;
  const plots = $('ident-plots');
  for (const p of plots.querySelectorAll('figure')) p._plot?.destroy();
  plots.replaceChildren();
  const predicted = r.validation.tauPredicted; // flat, row-major: a row per sample, a column per joint
  const nj = r.joints.length;
  const step = Math.max(1, Math.ceil(shown.rows / PLOT_POINTS));
  const idx = [];
  for (let k = 0; k < shown.rows; k += step) idx.push(k);
  const x = Float64Array.from(idx);
  r.joints.forEach((joint, j) => {
    const measured = shown.columns[`tau_${joint}`];
    const fig = el('figure', { dataset: { joint } },
      el('figcaption', { text: `${joint}: measured and predicted torque (${validated ? 'validation' : 'training'} samples; RMS error ${formatValue(r.validation.rmsError[j])})` }));
    plots.append(fig);
    const data = [x, Float64Array.from(idx, (k) => measured[k]), Float64Array.from(idx, (k) => predicted[k * nj + j])];
    fig._plot = new uPlot({
      width: 420,
      height: 200,
      scales: { x: { time: false } },
      axes: [{ label: 'sample' }, { label: 'torque' }],
      series: [{ label: 'sample' }, { label: 'measured', stroke: '#888' }, { label: 'predicted', stroke: '#c0392b' }],
    }, data, fig);
  });
}

async function showBaseParameters(seq) {
  const box = $('identification');
  let b;
  try {
    b = await callModel('baseParameters', undefined, seq);
  } catch (e) {
    if (loads.shown?.seq !== seq) return; // another robot is shown now: its own request is under way
    $('base-count').textContent = `The base parameters could not be computed: ${e.message}`;
    box.dataset.ready = 'error';
    return;
  }
  if (loads.shown?.seq !== seq) return;
  $('base-count').textContent =
    `${b.rank} base parameters of ${b.standard.length} standard ones (${howFound(b)})` +
    (b.unidentifiable.length ? `; not identifiable: ${b.unidentifiable.join(' ')}` : '') + '.';
  const list = $('base-params');
  list.replaceChildren(
    ...b.base.map((p) =>
      // a parameter that is its own base parameter reads "MY1 = 0", not "MY1 = MY1 = 0"
      el('li', { dataset: { name: p.name, source: p.source ?? 'rank' } }, el('code', { text: p.text === `${p.name} = ${p.name}` ? p.name : p.text }),
        el('span', { class: 'base-value', text: ` = ${formatValue(p.value)}${p.source === 'rank' && b.grouping === 'rules' ? ' (completed by the rank)' : ''}` })),
    ),
  );
  box.dataset.ready = 'true';
}

function howFound(b) {
  const rank = 'numerical rank of the regressor over 200 random states';
  return b.grouping === 'rules' ? `Gautier–Khalil's grouping rules in closed form, then the ${rank}` : rank;
}

function formatValue(v) {
  return Number.isFinite(v) ? Number(v.toPrecision(6)).toString() : String(v);
}

async function downloadRegressor(t) {
  if (!loads.shown || !t) return;
  const button = $('regressor-download');
  button.disabled = true;
  try {
    let { text } = await callModel('export', { target: t.target, outputs: ['Y', 'Yb'] });
    if (t.target === 'c') {
      // the source includes the header under the name the header download gets
      const stem = fileStem();
      text = text.replace(`#include "${stem}_dynamics.h"`, `#include "${stem}_regressor.h"`);
    }
    saveBlob(new Blob([text], { type: `${t.mime};charset=utf-8` }), regressorFile(t));
  } catch (e) {
    if (!(e instanceof Cancelled)) showError(`Export of the regressor to ${t.label} failed: ${e.message}`);
  } finally {
    button.disabled = false;
  }
}
