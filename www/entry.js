// One opened entry of the expression list: the expression developed in the model worker (progress and a Cancel
// button meanwhile), then its fully developed and reduced forms typeset; over the size budget the calculating
// graph stands in for it, and an expression too long to typeset is offered as a .tex file.

import { queueBackground, runBackground } from './background.js';
import { sanitizeName, fileStem, saveBlob } from './downloads.js';
import { setEntryInfo } from './expressions.js';
import { HUGE_ADDENDS, MAX_RENDER_ADDENDS, GRAPH_PREVIEW } from './limits.js';
import { cancelDevelop } from './loading.js';
import { showError, setBar } from './status.js';
import { countsText } from './summary.js';
import { katexReady, katexInto, renderTex } from './tex.js';
import { roundLatex } from './texflow.js';
import { T, measure, fmtSec } from './timings.js';
import { Cancelled, callModel } from './workers.js';
import { page } from './state.js';
import { el } from './dom.js';

const workers = page.workers;
const loads = page.load;

/** Ask the model worker to develop one expression; a progress bar and a Cancel button in the entry meanwhile. */
function developInEntry(d, name, body) {
  const w = workers.model;
  const t0 = performance.now();
  const bar = el('div', { class: 'progress-bar' });
  const track = el('div', { class: 'progress-track indeterminate', role: 'progressbar', 'aria-valuemin': '0', 'aria-valuemax': '100', 'aria-valuenow': '0' }, bar);
  const label = el('span', { class: 'dev-phase', text: `waiting for the worker to develop ${name}…` });
  const time = el('span', { class: 'dev-time' });
  const cancel = el('button', { type: 'button', class: 'cancel-develop', text: 'Cancel' });
  body.replaceChildren(el('div', { class: 'progress develop-progress' }, el('div', { class: 'progress-label' }, label, ' ', time), track, cancel));
  const tick = setInterval(() => (time.textContent = fmtSec(performance.now() - t0)), 200);
  cancel.addEventListener('click', () => {
    d._userCancelled = true;
    T.develops.push({ name, ms: performance.now() - t0, outcome: 'cancelled' });
    cancelDevelop(w, name);
  }, { once: true });
  const onProgress = (p) => {
    const frac = p.total > 0 ? p.done / p.total : 0;
    if (p.stage === 'develop') {
      label.textContent = `developing ${name}: graph node ${p.done} / ${p.total}`;
      setBar(track, bar, frac, false);
    } else if (p.done < p.total) {
      label.textContent = `reducing ${name}: developing it on the reduced model, node ${p.done} / ${p.total}`;
      setBar(track, bar, frac, false);
    } else {
      label.textContent = `reducing ${name}: trigonometric identities…`;
      setBar(track, bar, 0, true);
    }
  };
  d.dataset.developing = 'true';
  const p = w.call('expr', { name, maxLatexAddends: HUGE_ADDENDS }, onProgress);
  return p.then(
    (r) => {
      T.develops.push({ name, ms: performance.now() - t0, outcome: r.tooLarge ? 'too large' : 'developed', addends: r.info?.developed?.addends ?? null });
      return r;
    },
    (e) => {
      if (!(e instanceof Cancelled)) T.develops.push({ name, ms: performance.now() - t0, outcome: `error: ${e.message}` });
      throw e;
    }).finally(() => {
    clearInterval(tick);
    delete d.dataset.developing;
  });
}

/** Develop (unless its LaTeX came with the load) and typeset the expression of entry d into body. */
export async function openExpression(d, name, body) {
  const seq = loads.shown.seq;
  const info = loads.shown.info;
  let r = null;
  if (info.latex?.[name]) {
    // LaTeX that came with the load reply (the featured H11)
    r = { info: info.expressions.find((e) => e.name === name) ?? d._info, latex: info.latex[name] };
    delete info.latex[name];
  } else r = await developInEntry(d, name, body);
  if (loads.shown?.seq !== seq) throw new Cancelled();
  setEntryInfo(d, r.info);
  if (r.tooLarge) return renderTooLarge(d, name, body, r.message, seq);
  const addends = Math.max(r.info.developed?.addends ?? 0, r.info.reduced?.addends ?? 0);
  let latex = r.latex;
  const reducedAddends = r.info.reduced?.addends ?? 0;
  const developedAddends = r.info.developed?.addends ?? 0;
  if (!latex) {
    // long: the reduced form (usually far shorter) is shown at once, the developed one when asked
    if (addends > MAX_RENDER_ADDENDS && !(r.info.reduced && reducedAddends <= MAX_RENDER_ADDENDS)) return renderTooLong(name, body, r.info);
    body.replaceChildren(el('p', { class: 'note', text: 'fetching the LaTeX…' }));
    // a developed form typeset on request only is fetched then (the PUMA's P1: thousands of addends, ~0.4 MB)
    latex = await callModel('latex', { name, parts: developedAddends > HUGE_ADDENDS ? ['reduced'] : ['developed', 'reduced'] }, seq);
    if (loads.shown?.seq !== seq) throw new Cancelled();
  }
  body.replaceChildren();
  const pair = el('div', { class: 'pair' });
  body.append(pair);
  const a = texBlock('developed', r.info.developed, pair);
  const b = texBlock('reduced', r.info.reduced, pair);
  const t = performance.now();
  if (latex.reduced) {
    await renderTex(b, latex.reduced);
  } else {
    b.append(el('p', { class: 'note', text: (r.info.developed?.addends ?? 0) > 20000
      ? 'Not reduced here: it is too long to reduce on its own in the page.'
      : 'The reduced form comes with the reduction of the whole model.' }));
  }
  measure(`KaTeX ${name} reduced`, t);
  if (developedAddends > MAX_RENDER_ADDENDS) {
    a.append(el('p', { class: 'note', text: `${developedAddends} addends: too long to typeset here (the LaTeX download has it).` }));
    return;
  }
  if (developedAddends > HUGE_ADDENDS) {
    // on request only (the entry counts as rendered: a load never waits for this click)
    const btn = el('button', { type: 'button', class: 'render-developed', text: `Render the ${developedAddends} developed addends (may take a while)` });
    btn.addEventListener('click', async () => {
      btn.disabled = true;
      try {
        const developed = latex.developed ?? (await callModel('latex', { name, parts: ['developed'] })).developed;
        await renderTex(a, developed);
      } catch (e) {
        if (!(e instanceof Cancelled)) a.replaceChildren(el('p', { class: 'error-inline', text: e.message }));
      }
    }, { once: true });
    a.append(btn);
    return;
  }
  await renderTex(a, latex.developed);
  measure(`KaTeX ${name}`, t);
}

/** Over the size budget / work limit: say so, with the message, and show the calculating graph instead. */
async function renderTooLarge(d, name, body, message, seq) {
  d.dataset.status = 'not developed';
  const eqs = el('div', { class: 'graph-eqs' });
  const note = el('p', { class: 'note graph-eqs-note', text: 'loading the graph equations…' });
  body.replaceChildren(
    el('div', { class: 'too-large', role: 'status' },
      el('p', { class: 'too-large-title', text: `${name} is too large to develop.` }),
      el('p', { class: 'too-large-message', text: message })),
    el('h4', { text: 'Its graph form stands in for it (in the code and the LaTeX downloads too): the Newton–Euler calculating graph' }),
    note, eqs);
  const g = await callModel('graphSlice', { which: 'newton_euler', from: 0, to: GRAPH_PREVIEW, name }, seq);
  if (loads.shown?.seq !== seq) throw new Cancelled();
  const list = g.own ? [g.own, ...g.equations.filter((e) => e.name !== g.own.name)] : g.equations;
  note.textContent = g.total > g.equations.length
    ? `The first ${g.equations.length} of ${g.total} equations${g.own ? ` (and ${g.own.name} itself first)` : ''}; ` +
      'all of them are listed under “Newton–Euler calculating graph” below the expressions.'
    : `All ${g.total} equations${g.own ? ` (${g.own.name} itself first)` : ''}.`;
  const katex = await katexReady();
  const CHUNK = 25;
  const chunk = (from) => () => {
    const frag = document.createDocumentFragment();
    for (const e of list.slice(from, from + CHUNK)) {
      const div = el('div', { class: 'graph-eq', dataset: { name: e.name } });
      katexInto(katex, div, roundLatex(e.latex), e.latex);
      frag.append(div);
    }
    eqs.append(frag);
  };
  chunk(0)();
  for (let from = CHUNK; from < list.length; from += CHUNK) queueBackground(eqs, chunk(from));
  runBackground();
}

/** Developed, but too long to typeset: offer its LaTeX as a file. */
function renderTooLong(name, body, info) {
  const b = el('button', { type: 'button', class: 'tex-download', text: `Download ${name} as LaTeX (.tex)` });
  b.addEventListener('click', async () => {
    b.disabled = true;
    try {
      const r = await callModel('latex', { name });
      const text = r.reduced ? `% ${name}, fully developed\n${r.developed}\n\n% ${name}, reduced\n${r.reduced}\n` : `% ${name}, fully developed\n${r.developed}\n`;
      saveBlob(new Blob([text], { type: 'application/x-tex;charset=utf-8' }), `${fileStem()}_${sanitizeName(name)}.tex`);
    } catch (e) {
      if (!(e instanceof Cancelled)) showError(`LaTeX of ${name}: ${e.message}`);
    } finally {
      b.disabled = false;
    }
  });
  body.replaceChildren(
    el('p', { class: 'note', text: `${name} is developed (${countsText(info.developed)}) but too long to typeset here.` }), b);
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

