// The trace of phase 3 for the open expression (#trace): model.trace(name) from the model worker, one li per
// identity application (the two addends compared, the identity, the addends produced and those united), the
// count of each identity, and a player (previous / play / next). Each step's addends are typeset when the step
// scrolls into the list's view (a trace can have thousands of steps).
//
// setupTrace(deps) once: deps = { call(op, args) -> Promise (the model worker), current(seq, name) -> bool (still
// the shown model and the open expression), katexReady() -> Promise<katex>, katexOptions, isCancelled(e) }.

import { roundLatex } from './texflow.js';
import { page } from './state.js';
import { $, el } from './dom.js';

const TR = page.trace; // { deps, shown: { name, total, items (the li made so far), more(n), pos, timer } }
const LI_BATCH = 200; // steps listed at once; more as the list is scrolled to its end or played

const IDENTITY_WORDS = {
  'sin^2 + cos^2 = 1': 'sin² + cos² = 1',
  'k1 sin^2 + k2 cos^2': 'k₁ sin² + k₂ cos² = k₂ + (k₁ − k₂) sin²',
  'sin(x+y)': 'sin x cos y + cos x sin y = sin(x + y)',
  'sin(x-y)': 'sin x cos y − cos x sin y = sin(x − y)',
  'cos(x+y)': 'cos x cos y − sin x sin y = cos(x + y)',
  'cos(x-y)': 'cos x cos y + sin x sin y = cos(x − y)',
  'sin sum/difference split': 'sin(x ± y) split into its products',
  'cos sum/difference split': 'cos(x ± y) split into its products',
  'sin^2 - 1 = -cos^2': 'k sin² − k = −k cos²',
  'cos^2 - 1 = -sin^2': 'k cos² − k = −k sin²',
  'product to sum': 'addends with the same other factors summed in product-to-sum form (sin a cos b = (sin(a + b) + sin(a − b))/2, …)',
};

export async function showTrace(seq, name) {
  const list = $('trace');
  const note = $('trace-note');
  const counts = $('trace-counts');
  clearInterval(TR.shown?.timer);
  TR.shown = null;
  // the box keeps its height while the new trace is computed (seconds for a long expression): the page below
  // does not move up and back, and the browser's scroll anchoring does not move the student's place
  const box = $('trace-box');
  box.style.minHeight = `${box.offsetHeight}px`;
  clearTimeout(TR.heldTimer);
  TR.heldTimer = setTimeout(() => (box.style.minHeight = ''), 20000);
  const release = () => {
    clearTimeout(TR.heldTimer);
    box.style.minHeight = '';
  };
  list.replaceChildren();
  counts.replaceChildren();
  $('trace-controls').hidden = true;
  $('trace-pos').textContent = '';
  $('trace-play').textContent = '▶ Play';
  list.dataset.name = name;
  delete list.dataset.ready;
  delete list.dataset.steps;
  note.textContent = `tracing ${name}…`;
  let r;
  try {
    r = await TR.deps.call('trace', { name });
  } catch (e) {
    if (TR.deps.isCancelled(e)) return;
    if (TR.deps.current(seq, name)) {
      note.textContent = `No trace for ${name}: ${e.message}`;
      release();
    }
    return;
  }
  if (!TR.deps.current(seq, name)) return;
  if (r?.unavailable) {
    note.textContent = 'The step-by-step trace of the identities needs a newer symdyn module (model.trace); this build has none.';
    list.dataset.ready = 'unavailable';
    release();
    return;
  }
  const steps = Array.from(r.steps ?? []);
  const cnt = r.counts instanceof Map ? Object.fromEntries(r.counts) : r.counts ?? {};
  const katex = await TR.deps.katexReady().catch(() => null);
  const tex = (t) => {
    const span = el('span', { class: 'trace-tex' });
    try {
      if (katex) katex.render(`\\displaystyle ${roundLatex(String(t))}`, span, { ...TR.deps.katexOptions, displayMode: false });
      else span.textContent = String(t);
    } catch {
      span.textContent = String(t);
    }
    return span;
  };
  const kinds = Object.entries(cnt).filter(([, k]) => k > 0);
  for (const [id, k] of kinds) counts.append(el('span', { class: 'trace-count', dataset: { identity: id } }, el('strong', { text: String(k) }), ` × ${IDENTITY_WORDS[id] ?? id}`));
  if (!steps.length) {
    note.textContent = `No identity applies to ${name}: its reduced form is its developed form${r.truncated ? '' : ''}.`;
    list.dataset.ready = 'true';
    release();
    return;
  }
  // one li per step; its addends are typeset when it scrolls into the list's view (a trace can have thousands)
  const fill = (li) => {
    if (li._filled) return;
    li._filled = true;
    const s = steps[Number(li.dataset.step) - 1];
    const cmp = el('div', { class: 'trace-line' }, el('span', { class: 'trace-label', text: 'compared ' }));
    // a product-to-sum collapse takes more than two addends: the others follow the two compared
    const taken = [...(s.compared ?? []), ...(s.also ?? [])];
    taken.forEach((c, k) => {
      if (k) cmp.append(el('span', { class: 'trace-label', text: k === taken.length - 1 ? ' and ' : ', ' }));
      cmp.append(tex(c));
    });
    li.append(cmp);
    if (s.produced?.length) {
      const p = el('div', { class: 'trace-line' }, el('span', { class: 'trace-label', text: 'produced ' }));
      s.produced.forEach((c, k) => p.append(k ? ', ' : '', tex(c)));
      li.append(p);
    }
    if (s.united?.length) {
      const u = el('div', { class: 'trace-line' }, el('span', { class: 'trace-label', text: 'united with ' }));
      s.united.forEach((c, k) => u.append(k ? ', ' : '', tex(c)));
      li.append(u);
    }
  };
  // the steps in view are typeset (a scroll of the list; one handler, no observer per step)
  let pending = 0;
  const fillVisible = () => {
    pending = 0;
    const top = list.scrollTop;
    const bottom = top + list.clientHeight + 200;
    const items = list.children;
    // items are in offsetTop order: binary search the first one in view
    let lo = 0;
    let hi = items.length - 1;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (items[mid].offsetTop - list.offsetTop + items[mid].offsetHeight < top - 200) lo = mid + 1;
      else hi = mid;
    }
    for (let i = lo; i < items.length && items[i].offsetTop - list.offsetTop <= bottom; i++) fill(items[i]);
    // the list grows as it is scrolled to its end (a trace can have thousands of steps)
    if (top + list.clientHeight > list.scrollHeight - 600) more(LI_BATCH);
  };
  list.onscroll = () => {
    if (!pending) pending = requestAnimationFrame(fillVisible);
  };
  const items = [];
  const more = (n) => {
    const from = items.length;
    const to = Math.min(steps.length, from + n);
    if (from >= to) return;
    const frag = document.createDocumentFragment();
    const pos = TR.shown?.pos ?? -1;
    for (let i = from; i < to; i++) {
      const s = steps[i];
      const li = el('li', { class: 'trace-step', dataset: { identity: s.identity, step: String(i + 1) } });
      li.append(el('div', { class: 'trace-id' }, el('span', { class: 'trace-n', text: `${i + 1}.` }), ' ', el('strong', { text: IDENTITY_WORDS[s.identity] ?? s.identity })));
      li._fill = () => fill(li);
      if (i < 8) fill(li);
      if (pos >= 0 && i > pos) li.classList.add('future');
      frag.append(li);
      items.push(li);
    }
    list.append(frag);
  };
  more(LI_BATCH);
  list.dataset.steps = String(steps.length);
  note.textContent = `${steps.length} identity application${steps.length === 1 ? '' : 's'} turned ${name} from its fully developed form into its reduced form${r.truncated ? ' (the first ones listed; the counts are complete)' : ''}. Step through them:`;
  list.dataset.ready = 'true';
  release();
  TR.shown = { name, total: steps.length, items, more, pos: -1, timer: 0 };
  $('trace-controls').hidden = false;
  traceGo(-1);
}

/** No trace on the page (a new robot): the list, the counts, the player and its position, a playing timer. */
export function clearTrace() {
  clearInterval(TR.shown?.timer);
  TR.shown = null;
  const list = $('trace');
  list.replaceChildren();
  list.onscroll = null;
  delete list.dataset.ready;
  delete list.dataset.steps;
  delete list.dataset.name;
  $('trace-counts').replaceChildren();
  $('trace-note').textContent = '';
  $('trace-pos').textContent = '';
  $('trace-play').textContent = '▶ Play';
  $('trace-controls').hidden = true;
}

function traceGo(pos) {
  const st = TR.shown;
  if (!st) return;
  st.pos = Math.max(-1, Math.min(st.total - 1, pos));
  if (st.pos >= st.items.length) st.more(st.pos + 1 - st.items.length + LI_BATCH);
  st.items.forEach((li, i) => {
    li.classList.toggle('current', i === st.pos);
    li.classList.toggle('future', st.pos >= 0 && i > st.pos);
  });
  $('trace-pos').textContent = st.pos < 0 ? `${st.total} step${st.total === 1 ? '' : 's'} (all shown)` : `step ${st.pos + 1} of ${st.total}`;
  if (st.pos >= 0) {
    const li = st.items[st.pos];
    li._fill?.();
    const list = li.parentElement;
    // scroll the list only (never the page)
    if (list && (li.offsetTop < list.scrollTop || li.offsetTop + li.offsetHeight > list.scrollTop + list.clientHeight)) list.scrollTop = li.offsetTop - list.offsetTop - 8;
  }
}

export function setupTrace(d) {
  TR.deps = d;
  $('trace-prev').addEventListener('click', () => TR.shown && traceGo(TR.shown.pos <= 0 ? TR.shown.total - 1 : TR.shown.pos - 1));
  $('trace-next').addEventListener('click', () => TR.shown && traceGo(TR.shown.pos + 1 >= TR.shown.total ? 0 : TR.shown.pos + 1));
  $('trace-play').addEventListener('click', () => {
    const st = TR.shown;
    if (!st) return;
    if (st.timer) {
      clearInterval(st.timer);
      st.timer = 0;
      $('trace-play').textContent = '▶ Play';
      return;
    }
    $('trace-play').textContent = '⏸ Pause';
    if (st.pos >= st.total - 1) traceGo(-1);
    st.timer = setInterval(() => {
      if (st.pos >= st.total - 1) {
        clearInterval(st.timer);
        st.timer = 0;
        $('trace-play').textContent = '▶ Play';
        return;
      }
      traceGo(st.pos + 1);
    }, 900);
  });
}

