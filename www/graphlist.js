// The graph-equation groups of the expression list: the Newton–Euler calculating graph (the starting model) and
// the reduced calculating graph, one entry per equation (hundreds), added in the background after the
// expressions have been rendered.

import { queueBackground, runBackground } from './background.js';
import { makeEntry } from './expressions.js';
import { filterTerms, matches, applyFilter, updateFilterCount } from './filter.js';
import { renderTex } from './tex.js';
import { measure } from './timings.js';
import { Cancelled, callModel } from './workers.js';
import { page } from './state.js';
import { $, el } from './dom.js';

const loads = page.load;

/** The graph equations (hundreds of entries) are listed after the expressions have been rendered. */
export async function addGraphGroups(seq, whichList) {
  let names;
  const t = performance.now();
  try {
    names = await callModel('graphNames', undefined, seq);
  } catch (e) {
    if (loads.shown?.seq === seq && !(e instanceof Cancelled)) $('expr-list').append(el('p', { class: 'error-inline', text: `graph equations: ${e.message}` }));
    return;
  }
  if (loads.shown?.seq !== seq) return;
  const graphTitles = { newton_euler: 'Newton–Euler calculating graph (starting model)', reduced: 'Reduced calculating graph' };
  const list = $('expr-list');
  const GRAPH_CHUNK = 100;
  for (const which of whichList) {
    const ns = names[which] ?? [];
    if (!ns.length || list.querySelector(`.group.graph[data-kind="${which}"]`)) continue;
    const g = el('section', { class: 'group graph', dataset: { kind: which } }, el('h3', { text: `${graphTitles[which]} (${ns.length} equations)` }));
    g._title = graphTitles[which];
    list.append(g);
    for (let from = 0; from < ns.length; from += GRAPH_CHUNK) queueBackground(g, () => addGraphEntries(g, which, ns, from, Math.min(ns.length, from + GRAPH_CHUNK), seq));
  }
  if (names.errors?.length) list.append(el('p', { class: 'error-inline', text: names.errors.join('; ') }));
  queueBackground(list, () => measure(`load ${seq}: graph equations listed (${whichList.join(', ')})`, t));
  applyFilter();
  runBackground();
}

function addGraphEntries(g, which, ns, from, to, seq) {
  const frag = document.createDocumentFragment();
  const allEntries = [];
  const terms = filterTerms();
  for (let index = from; index < to; index++) {
    const name = ns[index];
    const entry = makeEntry({
      key: `${which}:${name}`,
      title: name,
      badge: which === 'reduced' ? 'reduced graph' : 'NE graph',
      group: g._title,
      sub: '',
      open: false,
      load: async (body) => {
        const r = await callModel('graph', { which, index }, seq);
        if (loads.shown?.seq !== seq) throw new Cancelled();
        const tex = el('div', { class: 'tex' });
        body.replaceChildren(tex);
        await renderTex(tex, r.latex);
      },
    });
    entry.hidden = !matches(entry, terms);
    frag.append(entry);
    allEntries.push(entry);
  }
  g.append(frag);
  for (const e of allEntries) page.list.observer.observe(e);
  updateFilterCount();
}
