// The page's status line, error box, state (body[data-state]) and the progress of a load or a reduction.

import { $ } from './dom.js';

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

/** A load reply's joints in words: "6 joints, 6 DOF", a closed chain "3 joints, 1 DOF: 1 driven, 2 passive". */
export function jointWords(info) {
  const n = info.dofNames.length;
  const joints = `${n} joint${n === 1 ? '' : 's'}`;
  const active = info.closure?.active?.length;
  if (!active) return `${joints}, ${n} DOF`;
  return `${joints}, ${active} DOF: ${active} driven, ${info.closure.passive?.length ?? n - active} passive`;
}

export function setState(s) {
  document.body.dataset.state = s;
}

export function showStatus(text) {
  $('status').textContent = text;
}

export function showError(text) {
  const box = $('error');
  box.textContent = text;
  box.hidden = !text;
}

/** Fill a progress bar; a step without a count (or the one-step graph phase) shows a moving stripe. */
export function setBar(track, bar, frac, indeterminate) {
  track.classList.toggle('indeterminate', !!indeterminate);
  bar.style.width = indeterminate ? '' : `${(Math.min(1, Math.max(0, frac)) * 100).toFixed(1)}%`;
  track.setAttribute('aria-valuenow', String(Math.round(indeterminate ? 0 : frac * 100)));
}

export function showProgress(p) {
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
