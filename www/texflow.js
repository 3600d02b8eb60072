// Readable LaTeX for the page: coefficients at a chosen number of significant digits, and long sums broken at
// the container's width. The Rust side writes an expression as
//   \begin{aligned} LHS ={} & a_1 + a_2 + a_3 + a_4 \\ & - a_5 ... \end{aligned}
// (four addends a row). Here it is cut into its addends and each is typeset on its own (inline KaTeX in
// \displaystyle) as an inline block: the browser wraps them at the container's width, so no row is wider than
// its container at any width (a phone included), and a row never hides addends to the right.

import { page } from './state.js';

/** Significant digits of displayed coefficients (page.settings.digits): 6 by default; 0 = full precision. */
export function getDigits() {
  return page.settings.digits;
}
export function setDigits(d) {
  page.settings.digits = Math.max(0, Math.min(17, Math.round(Number(d) || 0)));
}

/** A number written by the Rust side (decimal notation) at `d` significant digits, LaTeX. */
export function roundNumber(text, d = getDigits()) {
  if (!d) return text;
  const x = Number(text);
  if (!Number.isFinite(x)) return text;
  let s = x.toPrecision(d);
  let exp = '';
  const e = s.indexOf('e');
  if (e >= 0) {
    exp = s.slice(e + 1).replace(/^\+/, '');
    s = s.slice(0, e);
  }
  if (s.includes('.')) s = s.replace(/0+$/, '').replace(/\.$/, '');
  return exp ? `${s} \\cdot 10^{${exp}}` : s;
}

/** Every decimal number of a LaTeX string at `d` significant digits (integers, indices, are left alone). */
export function roundLatex(tex, d = getDigits()) {
  if (!d) return tex;
  return tex.replace(/(?<![\w.])\d+\.\d+(?![\w.])/g, (m) => roundNumber(m, d));
}

/** A number for the page's text (live values): `d` significant digits, no trailing zeros. */
export function fmtNumber(x, d = getDigits()) {
  if (!Number.isFinite(x)) return String(x);
  if (x === 0) return '0';
  if (!d) return String(x);
  return String(Number(x.toPrecision(d)));
}

/** Split `\begin{aligned} LHS ={} & ... \end{aligned}` into {lhs, addends} (each addend with its sign), or null. */
export function splitAddends(tex) {
  const m = /^\s*\\begin\{aligned\}([\s\S]*)\\end\{aligned\}\s*$/.exec(tex);
  let lhs;
  let body;
  if (m) {
    if (/\\begin\{/.test(m[1])) return null;
    const rows = m[1].split(/\\\\\s*\n?/);
    const first = rows[0];
    const amp = first.indexOf('&');
    if (amp < 0) return null;
    lhs = first.slice(0, amp).replace(/=\s*\{\}\s*$/, '').replace(/=\s*$/, '').trim();
    body = [first.slice(amp + 1), ...rows.slice(1).map((r) => r.replace(/^\s*&\s*(\\quad)?/, ''))].join(' ');
  } else {
    // a short expression on one line: LHS = a_1 + a_2
    if (/\\begin\{|\\\\|&/.test(tex)) return null;
    const eq = tex.indexOf(' = ');
    if (eq < 0 || tex.indexOf(' = ', eq + 1) >= 0) return null;
    lhs = tex.slice(0, eq).trim();
    body = tex.slice(eq + 3);
  }
  const addends = [];
  let depth = 0;
  let start = 0;
  const s = body;
  for (let i = 0; i < s.length; i++) {
    const c = s[i];
    if (c === '\\') {
      if (s.startsWith('\\left', i) && !/[a-zA-Z]/.test(s[i + 5] ?? '')) depth++;
      else if (s.startsWith('\\right', i) && !/[a-zA-Z]/.test(s[i + 6] ?? '')) depth--;
      i++;
      continue;
    }
    if (c === '{') depth++;
    else if (c === '}') depth--;
    else if (depth === 0 && (c === '+' || c === '-') && s[i - 1] === ' ' && s[i + 1] === ' ' && s.slice(start, i).trim()) {
      addends.push(s.slice(start, i).trim());
      start = i;
    }
    if (depth < 0) return null;
  }
  if (depth !== 0) return null;
  if (s.slice(start).trim()) addends.push(s.slice(start).trim());
  if (!addends.length) return null;
  return { lhs, addends };
}

const INLINE = { displayMode: false, throwOnError: true, strict: 'ignore', trust: false, maxExpand: 100000, maxSize: 50 };

/** HTML of one piece (KaTeX output only: the LaTeX comes from the Rust side, which escapes names). */
export function pieceHtml(katex, tex) {
  return katex.renderToString(`\\displaystyle ${tex}`, INLINE);
}

/**
 * Render an expression as addends that wrap at the container's width. Returns false when the LaTeX is not the
 * aligned-sum shape (the caller renders it whole). The first `first` addends (a screenful) now; the rest by
 * `schedule(fn)` (a later task) in slices of up to `sliceMs` of typesetting each, every slice inserted at once.
 * Each insertion costs a style, layout and paint of the page (~50-170 ms for the PUMA's page in SwiftShader,
 * far more than typesetting 40 addends), so the rest comes in as few insertions as the slice allows.
 */
export function renderFlow(katex, target, tex, { first = 60, sliceMs = 250, schedule } = {}) {
  const split = splitAddends(tex);
  if (!split) return false;
  const { lhs, addends } = split;
  const box = document.createElement('div');
  box.className = 'tex-flow';
  box.dataset.addends = String(addends.length);
  const head = document.createElement('span');
  head.className = 'tex-lhs';
  head.innerHTML = pieceHtml(katex, `${roundLatex(lhs)} =`);
  box.append(head);
  target.replaceChildren(box);
  // after the first addend a sign is binary ({} + a): KaTeX spaces it as in the whole sum
  const piece = (k) => {
    const a = addends[k];
    return `<span class="tex-addend">${pieceHtml(katex, roundLatex(k > 0 && /^[+-]/.test(a) ? `{}${a}` : a))}</span> `;
  };
  let next = 0;
  const add = (budgetMs, upTo) => {
    if (!box.isConnected && next) return;
    const t = performance.now();
    let html = '';
    while (next < upTo && (performance.now() - t < budgetMs || !html)) html += piece(next++);
    box.insertAdjacentHTML('beforeend', html);
    if (next < addends.length) {
      if (schedule) schedule(() => add(sliceMs, addends.length));
      else add(Infinity, addends.length);
    }
  };
  add(Infinity, Math.min(first, addends.length));
  return true;
}
