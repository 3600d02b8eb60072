// The featured box near the top (#featured): the open expression (the first equation on the first screen), the
// model as matrices (matrices.js) and how the open expression was reduced (the phase-3 trace, trace.js).

import { SMALL_DOF, FEATURED_MAX_ADDENDS, FEATURED_REDUCED_MAX, TRACE_MAX_ADDENDS } from './limits.js';
import { showMatrices } from './matrices.js';
import { writeHash } from './place.js';
import { katexReady, renderTex, typesetComplete } from './tex.js';
import { T, measure } from './timings.js';
import { clearTrace, showTrace } from './trace.js';
import { Cancelled } from './workers.js';
import { page } from './state.js';
import { $, el } from './dom.js';

const workers = page.workers;
const loads = page.load;

/** H(q) and h_G(q) as matrices (their entries written out for a small reduced robot). */
export function matricesOf(seq) {
  if (loads.shown?.seq !== seq) return;
  showMatrices({
    dofNames: loads.shown.info.dofNames,
    expressions: loads.shown.info.expressions,
    call: (op, args) => workers.model.call(op, args),
    katexReady,
    current: () => loads.shown?.seq === seq,
  }).catch(() => {});
}

/** A new robot: nothing of the previous one stays in the featured box (its equation, matrices, trace). */
export function clearFeatured() {
  const box = $('featured-tex');
  box.replaceChildren();
  delete box.dataset.rendered;
  delete box.dataset.name;
  $('featured-title').textContent = 'Equation';
  $('featured-note').textContent = '';
  const m = $('matrices');
  m.replaceChildren();
  delete m.dataset.written;
  clearTrace();
}

/** The student opened an expression in the list: it becomes the open one (hash, featured box, trace). */
export function setOpenExpression(name) {
  if (!loads.shown || name === page.place.openExpr) return;
  page.place.openExpr = name;
  writeHash();
  showFeatured(loads.shown.seq, null);
}

const KIND_WORDS = { P: 'joint force', H: 'inertia matrix entry', C: 'Coriolis/centrifugal coefficient', hG: 'gravity term' };

/** The open expression near the top of the page (the first equation on the first screen), then its trace. */
export async function showFeatured(seq, given, auto = false) {
  const name = page.place.openExpr;
  const box = $('featured-tex');
  const note = $('featured-note');
  if (!name || !loads.shown) return;
  const info0 = loads.shown.info.expressions.find((e) => e.name === name);
  $('featured-title').textContent = `${name}: ${KIND_WORDS[info0?.kind] ?? 'expression'} of ${loads.shown.info.robotName}`;
  box.dataset.name = name;
  let r = given;
  if (!r && auto && (loads.shown.info.dofNames.length > SMALL_DOF || info0?.status === 'not developed')) {
    // a big robot: nothing is developed unasked (the model worker stays free for what the student opens)
    box.replaceChildren();
    delete box.dataset.rendered;
    note.textContent = `Open any expression below to show it here with the identities that reduced it.`;
    clearTrace();
    return;
  }
  try {
    if (!r) {
      box.replaceChildren(el('p', { class: 'note', text: `developing ${name}…` }));
      note.textContent = '';
      r = await workers.model.call('expr', { name, maxLatexAddends: FEATURED_MAX_ADDENDS });
    }
    if (loads.shown?.seq !== seq || page.place.openExpr !== name) return;
    if (!r.tooLarge && !r.latex && r.info?.reduced && r.info.reduced.addends <= FEATURED_REDUCED_MAX) {
      // a long developed form with a short reduced one: the reduced one is shown
      const l = await workers.model.call('latex', { name, parts: ['reduced'] });
      if (loads.shown?.seq !== seq || page.place.openExpr !== name) return;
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
  const current = () => loads.shown?.seq === seq && page.place.openExpr === name;
  if (current() && !r?.tooLarge && (r?.info?.developed?.addends ?? 0) <= TRACE_MAX_ADDENDS) {
    // an expression opened in the list is typeset there first: the trace wants the main thread too, and its
    // reply is large (2,748 steps for the PUMA's P1)
    const entry = page.list.entries.get(name);
    if (entry?.open) {
      await Promise.allSettled([...page.list.inflight]);
      await typesetComplete(entry);
      if (!current()) return;
    }
    showTrace(seq, name);
  } else if (loads.shown?.seq === seq && page.place.openExpr === name) {
    clearTrace();
    $('trace-note').textContent = `${name} is too long to trace here.`;
  }
}
