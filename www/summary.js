// The summary of the shown model (#model): name, mode, DOF list, symbolic parameters, a closed chain's loops,
// the timing line, the operations per phase (the bars) and the form export chose per output.

import { fmtMs } from './timings.js';
import { page } from './state.js';
import { $, el } from './dom.js';

const loads = page.load;

/** The timing line of the shown model (generate, summary, downloads, background reduction). */
export function renderTiming() {
  if (!loads.shown) return;
  const { info, rec } = loads.shown;
  const parts = [`generate ${fmtMs(info.timings.generateMs)}`, `summary shown ${fmtMs(rec.summaryMs)} after loading started`];
  if (rec.downloadsReadyMs != null) parts.push(`downloads ready after ${fmtMs(rec.downloadsReadyMs)}`);
  if (rec.reductionMs != null) parts.push(`background development and reduction ${fmtMs(rec.reductionMs)}`);
  $('timing').textContent = parts.join('; ');
}

export function countsText(c) {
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

/** The summary of a model (the downloads and the expression list are built by their own modules). */
export function renderModel(info) {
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
  renderChart(info.stats, info.reduced);
  renderChosen(info.stats.chosen);
}

/** Operations per phase as bars (mul, add, trig), the Newton–Euler graph as the reference row. */
export function renderChart(stats, reduced) {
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
    (loads.reducer ? '; this robot is being developed and reduced in the background.' : '.'));
  if (stats.droppedAddends) notes.push(`${stats.droppedAddends} addends were dropped as cancelled within the coefficient tolerance.`);
  $('dropped').textContent = notes.join(' ');
}

export function renderChosen(chosen) {
  const tbody = $('chosen').querySelector('tbody');
  tbody.replaceChildren();
  const ops = (c) => (c ? `${c.mul} / ${c.add} / ${c.trig}` : '—');
  for (const c of chosen) {
    const tr = el('tr', { dataset: { output: c.output, form: c.form } },
      el('th', { text: c.output }),
      // mixed: some entries from the closed form, the others from the recursion, at its own cost
      el('td', { class: c.form === 'mixed' ? 'form win' : 'form', text: c.form === 'mixed' ? `mixed: ${ops(c.mixed)}` : c.form }),
      el('td', { class: c.form === 'closed' ? 'win' : '', text: ops(c.closed) }),
      // a recursion may be computed through the base parameters (the same function; a symbolic model computes them first)
      el('td', {
        class: c.form === 'recursive' ? 'win' : '',
        text: ops(c.recursive) + (c.inBaseParameters ? ' (base parameters)' : ''),
        title: c.inBaseParameters ? 'computed through the base parameters: the grouped inertial parameters are zero there' : '',
      }));
    tbody.append(tr);
  }
}
