// Matrices shown as matrices (#matrices): P = H(q) q̈ + q̇ᵀ C(q) q̇ + h_G(q) with H and h_G written out. For a
// small robot whose reduced entries are short, the entries themselves; otherwise the matrix of entry names
// (each the expression of that name in the list below).

import { splitAddends, roundLatex } from './texflow.js';
import { fitWide } from './fitwide.js';
import { $, el } from './dom.js';

const MAX_DOF_WRITTEN = 3; // entries written out up to this many DOF
const MAX_ENTRY_ADDENDS = 6;

const idx = (n, i, j) => (n > 9 ? (j == null ? `${i}` : `${i}_${j}`) : j == null ? `${i}` : `${i}${j}`);
const sub = (n, i, j) => (j == null ? `{${i}}` : n > 9 ? `{${i},${j}}` : `{${i}${j}}`);

/** The right-hand side of an expression's LaTeX (its addends joined), or null when it is long. */
function rhs(tex) {
  const s = splitAddends(tex ?? '');
  if (!s || s.addends.length > MAX_ENTRY_ADDENDS) return null;
  return roundLatex(s.addends.map((a, k) => (k && /^[+-]/.test(a) ? a : a)).join(' '));
}

/**
 * Render the matrices of the shown model. deps = { call(op, args), katex: Promise<katex>, current() -> bool,
 * names: Set of expression names that are developed and reduced }.
 */
export async function showMatrices({ dofNames, expressions, call, katexReady, current }) {
  const box = $('matrices');
  if (!box) return;
  const n = dofNames.length;
  box.replaceChildren();
  delete box.dataset.written;
  if (!n || n > 12) return;
  const katex = await katexReady().catch(() => null);
  if (!katex || !current()) return;
  const byName = new Map(expressions.map((e) => [e.name, e]));
  const Hn = (i, j) => `H${idx(n, Math.min(i, j), Math.max(i, j))}`;
  let H = null;
  let g = null;
  const small = n <= MAX_DOF_WRITTEN && [...byName.values()].filter((e) => e.kind === 'H' || e.kind === 'hG')
    .every((e) => e.reduced && e.reduced.addends <= MAX_ENTRY_ADDENDS);
  if (small) {
    try {
      const cells = new Map();
      for (let i = 1; i <= n; i++) {
        for (let j = i; j <= n; j++) cells.set(Hn(i, j), rhs((await call('latex', { name: Hn(i, j) })).reduced));
        cells.set(`hG${idx(n, i)}`, rhs((await call('latex', { name: `hG${idx(n, i)}` })).reduced));
      }
      if (!current()) return;
      if ([...cells.values()].every((c) => c != null)) {
        H = [];
        g = [];
        for (let i = 1; i <= n; i++) {
          const row = [];
          for (let j = 1; j <= n; j++) row.push(cells.get(Hn(i, j)) || '0');
          H.push(row);
          g.push(cells.get(`hG${idx(n, i)}`) || '0');
        }
      }
    } catch {
      H = null;
    }
  }
  const symbolic = !H;
  if (symbolic) {
    H = [];
    g = [];
    for (let i = 1; i <= n; i++) {
      const row = [];
      for (let j = 1; j <= n; j++) row.push(`H_${sub(n, Math.min(i, j), Math.max(i, j))}`);
      H.push(row);
      g.push(`hG_${sub(n, i)}`);
    }
  }
  const mat = (rows) => `\\begin{bmatrix} ${rows.map((r) => r.join(' & ')).join(' \\\\ ')} \\end{bmatrix}`;
  const vec = (xs) => `\\begin{bmatrix} ${xs.join(' \\\\ ')} \\end{bmatrix}`;
  const pieces = [
    ['H(q) =', mat(H)],
    ['h_G(q) =', vec(g)],
  ];
  for (const [lhs, m] of pieces) {
    const div = el('div', { class: 'matrix-tex' });
    try {
      katex.render(`${lhs} ${m}`, div, { displayMode: true, throwOnError: true, strict: 'ignore', trust: false });
    } catch (e) {
      div.textContent = `${lhs} (could not typeset: ${e.message})`;
    }
    box.append(div);
    fitWide(div);
  }
  box.append(el('p', { class: 'note', text: symbolic
    ? 'Each entry is the expression of that name in the list below (H is symmetric: H_ji = H_ij).'
    : 'The reduced entries written out (H is symmetric).' }));
  box.dataset.written = symbolic ? 'names' : 'entries';
}
