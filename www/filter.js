// The filter of the expression list (#filter): entries whose name, kind or group title contains any of the
// typed words; groups without a match are hidden, and #filter-count says how many are shown.

import { $ } from './dom.js';

/** The filter's words, lower case. */
export function filterTerms() {
  return $('filter').value.trim().toLowerCase().split(/\s+/).filter(Boolean);
}

/** Whether entry d matches (an entry's data-search holds its name, kind and group title). */
export function matches(d, terms) {
  return !terms.length || terms.some((t) => d.dataset.search.includes(t));
}

export function applyFilter() {
  const terms = filterTerms();
  for (const d of document.querySelectorAll('#expr-list details.expr')) d.hidden = !matches(d, terms);
  updateFilterCount(terms);
}

/** Hide groups without a matching entry, show "k of n"; graph groups still being filled count as they are. */
export function updateFilterCount(terms = filterTerms()) {
  let shownCount = 0;
  let total = 0;
  for (const g of document.querySelectorAll('#expr-list .group')) {
    const ds = g.querySelectorAll('details.expr');
    let any = false;
    for (const d of ds) {
      total++;
      if (!d.hidden) {
        any = true;
        shownCount++;
      }
    }
    g.hidden = !any && (ds.length > 0 || terms.length > 0);
  }
  $('filter-count').textContent = terms.length ? `${shownCount} of ${total}` : `${total} entries`;
}
