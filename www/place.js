// Keeping the student's place: the scroll position and the open entries across a mode switch, a new robot or
// the filter; the URL hash (#robot=…&mode=…&expr=…) holds robot, mode and the open expression, so a lecturer
// can share a link, and a hash edited on the open page shows what it names.

import { toggleDerivatives } from './expressions.js';
import { showFeatured } from './featured.js';
import { loadRobot } from './loading.js';
import { page } from './state.js';
import { $ } from './dom.js';

const loads = page.load;

/** Scroll position and open entries, so a mode switch, a new robot or the filter keeps the student's place. */
export function savePlace() {
  const open = [...document.querySelectorAll('#expr-list details.expr[open]')].map((d) => d.dataset.name).filter(Boolean);
  return {
    y: window.scrollY,
    open,
    listHeight: $('expressions').offsetHeight,
    identHeight: $('identification').offsetHeight,
    pageHeight: document.documentElement.scrollHeight,
  };
}

/** Back to a place from savePlace(), in the new list. */
export function restorePlace(place) {
  // the new list keeps the old one's height until its open entries have rendered again, so the scroll position
  // stays where it was
  const section = $('expressions');
  section.style.minHeight = `${place.listHeight}px`;
  // the base parameters below the list refill later; keeping their height keeps the page from getting shorter
  // than the place (the browser would clamp the scroll position)
  const ident = $('identification');
  ident.style.minHeight = `${place.identHeight}px`;
  // and the whole page its height, for the parts above the list that refill later (the browser would clamp
  // the scroll position to a page shorter for a moment, and never give it back)
  document.body.style.minHeight = `${place.pageHeight}px`;
  clearTimeout(page.place.minHeightTimer);
  page.place.minHeightTimer = setTimeout(() => {
    section.style.minHeight = '';
    ident.style.minHeight = '';
    document.body.style.minHeight = '';
  }, 20000);
  for (const name of place.open) {
    const d = page.list.entries.get(name);
    if (d && !d.open) d.open = true;
  }
  const y = place.y;
  window.scrollTo(0, y);
  requestAnimationFrame(() => window.scrollTo(0, y));
}

/** The shown robot, mode and open expression into the URL hash (no history entry). */
export function writeHash() {
  if (!loads.shown) return;
  const h = new URLSearchParams();
  if (loads.shown.source.kind === 'bundled') h.set('robot', loads.shown.source.id);
  h.set('mode', loads.shown.options.symbolic ? 'symbolic' : 'numeric');
  if (page.place.openExpr) h.set('expr', page.place.openExpr);
  page.place.hashExtras?.(h); // the lesson's parts (share.js): an uploaded robot, joint positions, motion
  const text = `#${h.toString()}`;
  if (location.hash !== text) history.replaceState(null, '', text);
}

/** A link edited or followed on the open page (#robot=…&mode=…&expr=…): show what it names. */
export function onHashChange() {
  if (!loads.shown) return;
  const h = new URLSearchParams(location.hash.slice(1));
  const mode = h.get('mode') === 'symbolic' ? 'symbolic' : 'numeric';
  const robot = h.get('robot');
  const expr = h.get('expr');
  if (expr && EXPR_NAME.test(expr)) page.place.openExpr = page.place.pendingExpr = expr;
  // a derivative entry is in the list only with the derivatives shown
  const derivative = !!expr && EXPR_NAME.test(expr) && expr.startsWith('dP') && !$('show-derivatives').checked;
  if (derivative) $('show-derivatives').checked = true;
  const radio = document.querySelector(`input[name=mode][value=${mode}]`);
  const sameMode = (mode === 'symbolic') === !!loads.shown.options.symbolic;
  const option = robot ? [...$('robot-select').options].find((o) => o.value === robot) : null;
  const sameRobot = !option || (loads.shown.source.kind === 'bundled' && loads.shown.source.id === robot);
  if (!sameMode) radio.checked = true;
  if (!sameRobot || !sameMode) {
    const source = option ? { kind: 'bundled', id: option.value } : loads.shown.source;
    if (option) $('robot-select').value = option.value;
    loadRobot(source, option ? option.textContent : loads.shown.label);
  } else if (derivative) {
    page.place.pendingExpr = null;
    toggleDerivatives().then(() => showFeatured(loads.shown.seq, null), () => {});
  } else {
    page.place.pendingExpr = null;
    showFeatured(loads.shown.seq, null);
  }
}

/** The names a link's expr= may give: an expression (H12, C1_2_3, hG2) or a derivative entry (dP1/dq2, dP1/ddq2). */
export const EXPR_NAME = /^(?:[A-Za-z]{1,2}[0-9_]{1,12}|dP[0-9]{1,4}\/dd?q[0-9]{1,4})$/;
