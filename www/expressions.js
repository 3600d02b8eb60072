// The expression list (#expr-list): one <details> entry per model expression, grouped by kind, rendered when it
// is open and on screen (an IntersectionObserver); entry.js develops and typesets an opened entry, graphlist.js
// adds the graph-equation groups, filter.js filters them.

import { whenIdle, queueBackground } from './background.js';
import { openExpression } from './entry.js';
import { setOpenExpression } from './featured.js';
import { filterTerms, matches, applyFilter, updateFilterCount } from './filter.js';
import { FIRST_ENTRIES, ENTRY_CHUNK } from './limits.js';
import { measure } from './timings.js';
import { Cancelled, callModel } from './workers.js';
import { page } from './state.js';
import { $, el } from './dom.js';

const loads = page.load;

const KIND_TITLES = {
  P: 'Joint forces P_i',
  H: 'Inertia matrix H_ij',
  C: 'Coriolis and centrifugal coefficients C_ijk',
  hG: 'Gravity terms hG_i',
  dPdq: 'Derivatives dP_i/dq_j',
  dPddq: "Derivatives dP_i/dq'_j",
};

// why an expression was not developed (ExprInfo.reason)
const REASONS = {
  budget: 'over the size budget',
  work: 'over the work limit',
  bound: "over the model's total budget",
  degree: 'degree too high',
  cancelled: 'cancelled',
};

/** One <details> entry; `load(body)` renders it when it is open and on screen (once). */
export function makeEntry({ key, title, badge, sub, open, load, group }) {
  const d = el('details', { class: 'expr', dataset: { key, search: `${key} ${title} ${group ?? ''} ${badge ?? ''}`.toLowerCase() } });
  d.open = !!open;
  d.append(
    el('summary', {},
      el('span', { class: 'expr-name', text: title }),
      badge ? el('span', { class: 'kind', text: badge }) : null,
      el('span', { class: 'expr-counts', text: sub }),
      el('span', { class: 'expr-note' })));
  const body = el('div', { class: 'expr-body' });
  d.append(body);
  d._state = 'idle'; // idle | loading | done
  d._load = load;
  d._visible = false;
  d._seq = loads.shown?.seq;
  d.addEventListener('toggle', () => maybeRender(d));
  // opened by the user (a click, Enter or Space on the summary): the open expression of the URL hash and the
  // featured box, with its trace
  d.firstChild.addEventListener('click', () => setTimeout(() => {
    if (d.open && d.dataset.name) setOpenExpression(d.dataset.name);
  }, 0));
  return d;
}

export function maybeRender(d) {
  if (d._state !== 'idle' || !d.open || d.hidden || !d.isConnected || d._seq !== loads.shown?.seq) return;
  if (!d._visible && !isOnScreen(d)) return;
  d._state = 'loading';
  d.querySelector('.expr-note').textContent = '';
  const body = d.lastChild;
  body.replaceChildren(el('p', { class: 'note', text: 'rendering…' }));
  const p = d._load(body).then(
    () => {
      d._state = 'done';
      page.list.observer?.unobserve(d);
    },
    (e) => {
      if (e instanceof Cancelled) {
        d._state = 'idle';
        if (d._userCancelled) {
          d._userCancelled = false;
          body.replaceChildren();
          d.open = false;
          d.querySelector('.expr-note').textContent = 'cancelled: open to try again';
        } else setTimeout(() => maybeRender(d), 0); // its worker was replaced: ask the current one
        return;
      }
      d._state = 'done';
      body.replaceChildren(el('p', { class: 'error-inline', text: e.message }));
    });
  page.list.inflight.add(p);
  p.finally(() => page.list.inflight.delete(p));
}

function isOnScreen(e) {
  const r = e.getBoundingClientRect();
  return r.bottom >= -200 && r.top <= innerHeight + 200;
}

/** Resolves when every open entry on screen has rendered (its first screenful) and been painted. */
export async function afterVisibleRendered() {
  for (;;) {
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    // Entries the IntersectionObserver has not reported yet (its callbacks may come after the frames).
    for (const d of document.querySelectorAll('#expr-list details.expr[open]')) if (d._state === 'idle' && !d.hidden && isOnScreen(d)) maybeRender(d);
    if (!page.list.inflight.size) return;
    while (page.list.inflight.size) await Promise.allSettled([...page.list.inflight]);
  }
}

function newObserver() {
  page.list.observer?.disconnect();
  page.list.observer = new IntersectionObserver(
    (entries) => {
      for (const en of entries) {
        en.target._visible = en.isIntersecting;
        if (en.isIntersecting) maybeRender(en.target);
      }
    },
    { rootMargin: '300px 0px' });
}

/** The line under an expression's name: its counts once developed, else what opening it does. */
function exprSub(e) {
  if (e.status === 'not developed') return `too large to develop (${REASONS[e.reason] ?? e.reason ?? 'over a limit'})`;
  if (e.status !== 'developed' || !e.developed) {
    return e.onDemand ? 'not developed yet (above 12 DOF, P_i only when asked): open to develop' : 'not developed yet: open to develop';
  }
  const d = e.developed;
  const r = e.reduced;
  return r ? `${d.addends} → ${r.addends} addends, ${d.mul} → ${r.mul} mul` : `${d.addends} addends, ${d.mul} mul (developed)`;
}

/** An entry's expression info (its counts line and data-status). */
export function setEntryInfo(d, info) {
  d._info = info;
  d.dataset.status = info.status;
  d.querySelector('.expr-counts').textContent = exprSub(info);
}

/** New counts for the shown entries (the background reduction has finished). */
export function updateEntries(exprs) {
  for (const e of exprs) {
    const d = page.list.entries.get(e.name);
    if (!d) continue;
    // a derivative entry developed when opened is pending in the reduced model (which did not develop it)
    if (e.status === 'pending' && d._info?.status === 'developed') continue;
    // an entry that came from the shadow model (developed and reduced alone) keeps its reduced counts if the
    // full reduction has none for it
    setEntryInfo(d, e.reduced || !d._info?.reduced ? e : { ...e, reduced: d._info.reduced });
  }
}

/** The list of a new model: its first entries now, the rest in the background (a 101-DOF robot has 5353). */
export function renderExpressionList(info) {
  newObserver();
  let t = performance.now();
  // Removing the previous model's entries (tens of thousands of KaTeX nodes) takes long: hide them now and
  // take them out of the document when the page is idle.
  const old = $('expr-list');
  const list = el('div', { id: 'expr-list' });
  old.removeAttribute('id');
  old.hidden = true;
  old.before(list);
  whenIdle(() => old.remove());
  t = measure('list swapped', t);
  page.list.entries = new Map();
  const groups = new Map();
  for (const e of info.expressions) {
    if (!groups.has(e.kind)) groups.set(e.kind, []);
    groups.get(e.kind).push(e);
  }
  const frag = document.createDocumentFragment();
  const todo = []; // [section, expression info] in list order
  for (const [kind, exprs] of groups) {
    const g = el('section', { class: 'group', dataset: { kind } }, el('h3', { text: `${KIND_TITLES[kind] ?? kind} (${exprs.length})` }));
    for (const e of exprs) todo.push([g, e]);
    frag.append(g);
  }
  const build = (from, to) => {
    const made = [];
    for (const [g, e] of todo.slice(from, to)) {
      const latest = loads.shown?.info.expressions === info.expressions ? e : loads.shown?.info.expressions.find((x) => x.name === e.name) ?? e;
      const entry = makeEntry({ key: e.name, title: e.name, badge: e.kind, sub: exprSub(latest), open: false, group: KIND_TITLES[e.kind], load: (body) => openExpression(entry, e.name, body) });
      entry.dataset.name = e.name;
      setEntryInfo(entry, latest);
      page.list.entries.set(e.name, entry);
      g.append(entry);
      made.push(entry);
    }
    return made;
  };
  const first = build(0, FIRST_ENTRIES);
  t = measure('list built', t);
  list.append(frag);
  for (const e of first) page.list.observer.observe(e);
  t = measure('list appended', t);
  applyFilter();
  measure('list filtered', t);
  for (let from = FIRST_ENTRIES; from < todo.length; from += ENTRY_CHUNK) {
    queueBackground(list, () => {
      const terms = filterTerms();
      for (const e of build(from, from + ENTRY_CHUNK)) {
        e.hidden = !matches(e, terms);
        page.list.observer.observe(e);
      }
      updateFilterCount(terms);
    });
  }
}

/** The derivative entries dP_i/dq_j and dP_i/dq'_j listed or not (#show-derivatives): the model worker lists them
 * (pending, each developed from P_i when opened) and the list is drawn again. */
export async function toggleDerivatives() {
  const shown = loads.shown;
  if (!shown) return;
  const r = await callModel('derivatives', { on: $('show-derivatives').checked }, shown.seq);
  if (loads.shown !== shown) return;
  shown.info.expressions = r.expressions;
  renderExpressionList(shown.info);
}
