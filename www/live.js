// The live numbers of the classroom: #live-tau (τ = P), #live-hg (h_G) per joint as bars and numbers, and
// #live-H (H(q)) as a matrix, at the state the sliders set. Test hooks: `#live-tau [data-joint="JOINT"]` whose
// text is τ of that joint at the chosen significant digits (#digits; data-value holds every digit, data-scale
// the magnitude it is measured against); `#live` has data-evals (the number of evaluations shown) and
// data-state (the {q, dq, ddq} given to Model.eval for the numbers shown).
//
// A value that is zero to the model's precision is shown as 0: |x| at most CANCEL_TOL (rules/numeric.rs, the
// tolerance phase 3 drops cancelled addends at) times the magnitude of what it is made of. For τ and h_G that
// magnitude is Model.eval's tauScale / gScale (the recursion in absolute values, sines and cosines as 1); for
// H_ij it is sqrt(H_ii H_jj), which bounds |H_ij| (H is positive definite).

import { fmtNumber } from './texflow.js';
import { page } from './state.js';
import { fitWide } from './fitwide.js';
import { $, el } from './dom.js';

export const CANCEL_TOL = 1e-11;
const H_MAX_DOF = 30; // H(q) shown as a matrix up to this size

function barRow(kind, name, i, passive) {
  const fill = el('span', { class: 'live-fill' });
  const num = el('span', { class: 'live-num', text: '…' });
  num.dataset.joint = name;
  const label = el('span', { class: 'live-name' }, el('span', { class: 'q-sym', text: `${kind === 'tau' ? 'τ' : 'hG'}${i + 1}` }), ' ', el('span', { class: 'joint-name', text: name }));
  return {
    row: el('div', { class: `live-row ${kind}${passive ? ' passive' : ''}` },
      label,
      el('span', { class: 'live-bar', 'aria-hidden': 'true' }, el('span', { class: 'live-zero' }), fill),
      num),
    fill,
    num,
  };
}

/** A live value's text: 0 when it is zero to the model's precision against `scale`, else at the chosen digits. */
export function fmtLive(x, scale) {
  if (Number.isFinite(x) && Number.isFinite(scale) && Math.abs(x) <= CANCEL_TOL * scale) return '0';
  return fmtNumber(x);
}

function showValue(node, x, scale) {
  node.dataset.value = String(x);
  node.dataset.scale = String(scale);
  node.textContent = fmtLive(x, scale);
}

/** Rows for τ and h_G and the cells of H(q) for `robot` (numbers come with showLive). */
export function buildLive(robot) {
  const tau = $('live-tau');
  const hg = $('live-hg');
  robot.rows = { tau: [], hg: [] };
  tau.replaceChildren();
  hg.replaceChildren();
  const passive = new Set(robot.closed?.passive ?? []);
  // τ at a passive joint is 0 by definition (no actuator): said under the bars, the rows marked
  const note = $('live-tau-note');
  note.hidden = !passive.size;
  note.textContent = passive.size ? `τ = 0 at the passive joints (${[...passive].map((i) => robot.dofNames[i]).join(', ')}, in italics): they have no actuator; the loop closure carries their load (σ).` : '';
  robot.dofNames.forEach((name, i) => {
    const a = barRow('tau', name, i, passive.has(i));
    tau.append(a.row);
    robot.rows.tau.push(a);
    const b = barRow('hg', name, i, passive.has(i));
    hg.append(b.row);
    robot.rows.hg.push(b);
  });
  const H = $('live-H');
  H.replaceChildren();
  robot.cells = null;
  const n = robot.dofNames.length;
  if (n > H_MAX_DOF) {
    H.append(el('p', { class: 'note', text: `H(q) is ${n}×${n}: too large to show here; its entries are the expressions H_ij below.` }));
    return;
  }
  const table = el('table', { class: 'matrix', 'aria-label': 'H(q) at the sliders’ position' });
  const tbody = el('tbody');
  robot.cells = [];
  for (let r = 0; r < n; r++) {
    const tr = el('tr');
    for (let c = 0; c < n; c++) {
      const td = el('td', { text: '…' });
      td.dataset.row = String(r + 1);
      td.dataset.col = String(c + 1);
      tr.append(td);
      robot.cells.push(td);
    }
    tbody.append(tr);
  }
  table.append(tbody);
  const wrap = el('div', { class: 'matrix-wrap' }, table);
  H.append(wrap);
  robot.matrixWrap = wrap;
}

function setBar(row, v, s) {
  const f = Math.min(1, Math.abs(v) / s) * 50;
  row.fill.style.width = `${f}%`;
  row.fill.style.left = v >= 0 ? '50%' : `${50 - f}%`;
  row.fill.classList.toggle('neg', v < 0);
}

/** The numbers of an eval result r ({tau, g, M}) at `state` ({q, dq, ddq}: what Model.eval was given). */
export function showLive(robot, r, state) {
  const scale = page.classroom.scale;
  const n = robot.dofNames.length;
  let mt = 0;
  let mg = 0;
  for (let i = 0; i < n; i++) {
    mt = Math.max(mt, Math.abs(r.tau[i]));
    mg = Math.max(mg, Math.abs(r.g[i]));
  }
  // bars on a common scale that only grows (so a bar's length means the same while dragging)
  scale.tau = Math.max(scale.tau, mt, mg);
  scale.hg = scale.tau;
  // without a scale (an older module) a value is only rounded
  const ts = r.tauScale ?? [];
  const gs = r.gScale ?? [];
  for (let i = 0; i < n; i++) {
    const a = robot.rows.tau[i];
    showValue(a.num, r.tau[i], ts[i] ?? 0);
    setBar(a, Math.abs(r.tau[i]) <= CANCEL_TOL * (ts[i] ?? 0) ? 0 : r.tau[i], scale.tau);
    const b = robot.rows.hg[i];
    showValue(b.num, r.g[i], gs[i] ?? 0);
    setBar(b, Math.abs(r.g[i]) <= CANCEL_TOL * (gs[i] ?? 0) ? 0 : r.g[i], scale.hg);
  }
  if (robot.cells) {
    for (let k = 0; k < robot.cells.length; k++) {
      const i = Math.floor(k / n);
      const j = k % n;
      showValue(robot.cells[k], r.M[k], Math.sqrt(Math.abs(r.M[i * n + i] * r.M[j * n + j])));
    }
  }
  // the first numbers set the matrix's width
  if (robot.matrixWrap && !robot.matrixWrap.dataset.fit) fitWide(robot.matrixWrap);
  const live = $('live');
  live.dataset.evals = String((Number(live.dataset.evals) || 0) + 1);
  live.dataset.state = JSON.stringify({ q: Array.from(state.q), dq: Array.from(state.dq), ddq: Array.from(state.ddq) });
}

/** Digits changed: every live value follows. */
export function refreshLiveDigits(robot) {
  if (!robot) return;
  const nodes = [...(robot.cells ?? []), ...(robot.rows?.tau ?? []).map((a) => a.num), ...(robot.rows?.hg ?? []).map((a) => a.num)];
  for (const node of nodes) if (node.dataset.value != null) node.textContent = fmtLive(Number(node.dataset.value), Number(node.dataset.scale));
}
