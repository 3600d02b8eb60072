// Typesetting with KaTeX (vendored, loaded by index.html): an expression's LaTeX rendered into an element, as
// addends that wrap at the container's width (texflow.js) or, for other shapes, whole or in chunks of rows.
// The only HTML the page inserts is KaTeX's output for LaTeX produced (and escaped) by the Rust side.

import { queueBackground, runBackground } from './background.js';
import { FIRST_ROWS, CHUNK_ROWS } from './limits.js';
import { renderFlow, roundLatex } from './texflow.js';
import { measure } from './timings.js';
import { el } from './dom.js';

/** KaTeX once its script has run (it is loaded with defer). */
export function katexReady() {
  if (window.katex) return Promise.resolve(window.katex);
  return new Promise((resolve, reject) => {
    const tick = () => (window.katex ? resolve(window.katex) : document.readyState === 'complete' ? reject(new Error('KaTeX did not load (vendor/katex missing?)')) : setTimeout(tick, 20));
    tick();
  });
}

export const KATEX_OPTIONS = { displayMode: true, throwOnError: true, strict: 'ignore', trust: false, maxExpand: 100000, maxSize: 50 };

/** While the worker computes the first model the page is idle: run KaTeX once on a typical sum so its code is
 * compiled by the JS engine before the first real expression arrives. */
export function warmKatex() {
  katexReady().then((katex) => {
    const t = performance.now();
    const row = '- 0.0010965653999999998 s_{2} c_{2} s_{3}^{2} c_{4} c_{5}^{2} s_{6}^{2} + 5.8 \\cdot 10^{-5} \\cos\\left(q_{2} - q_{3}\\right) \\dot{q}_{1}';
    try {
      for (let i = 0; i < 3; i++) katex.renderToString(`\\begin{aligned}H_{11} ={} & ${row} \\\\\n & ${row}\\end{aligned}`, KATEX_OPTIONS);
    } catch {}
    measure('KaTeX warm-up', t);
  }, () => {});
}

/** Top-level rows of `\begin{aligned} lhs & row \\ & row ... \end{aligned}`, or null when it is not that simple shape. */
function alignedRows(tex) {
  const m = /^\s*\\begin\{aligned\}([\s\S]*)\\end\{aligned\}\s*$/.exec(tex);
  if (!m || /\\begin\{/.test(m[1])) return null;
  const rows = m[1].split(/\\\\\s*\n/);
  for (const r of rows) {
    let depth = 0;
    for (let i = 0; i < r.length; i++) {
      const c = r[i];
      if (c === '\\') i++;
      else if (c === '{') depth++;
      else if (c === '}' && --depth < 0) return null;
    }
    if (depth !== 0) return null;
    if ((r.match(/\\left\b/g) ?? []).length !== (r.match(/\\right\b/g) ?? []).length) return null;
  }
  const amp = rows[0].search(/(^|[^\\])&/);
  if (amp < 0) return null;
  const lhs = rows[0].slice(0, rows[0][amp] === '&' ? amp : amp + 1);
  return { rows, lhs };
}

export function katexInto(katex, target, src, tex) {
  try {
    katex.render(src, target, KATEX_OPTIONS);
  } catch (e) {
    target.replaceChildren(el('pre', { class: 'tex-src', text: tex }), el('p', { class: 'error-inline', text: `KaTeX could not render this: ${e.message}` }));
  }
}

/** Typeset rawTex into target (at the chosen significant digits; kept for a change of them). Returns when the
 * first screenful is in; target._complete when all of it is. */
export async function renderTex(target, rawTex) {
  target._tex = rawTex; // kept for a change of the digits (rerenderDigits)
  target.classList.add('tex-rendered');
  const tex = roundLatex(rawTex);
  // Alignment markers need an environment; the Rust side normally provides \begin{aligned}.
  const src = /(^|[^\\])&|\\\\/.test(tex) && !/\\begin\{/.test(tex) ? `\\begin{aligned}${tex}\\end{aligned}` : tex;
  let katex;
  try {
    katex = await katexReady();
  } catch (e) {
    target.replaceChildren(el('pre', { class: 'tex-src', text: tex }), el('p', { class: 'error-inline', text: e.message }));
    return;
  }
  // a sum of addends: one inline block per addend, wrapped at the container's width (texflow.js); the rest of a
  // long sum in slices, one per task (ahead of the background queue, which holds graph entries), the first after
  // a frame has been painted (so the first screenful, and the page's first equation, are on screen before it);
  // target._complete resolves when the last slice is in
  let chain = Promise.resolve();
  let slices = 0;
  const later = (run) => {
    const afterFrame = slices++ === 0;
    chain = chain.then(() => new Promise((resolve) => {
      const go = () => setTimeout(() => {
        try {
          if (target.isConnected) run();
        } catch (e) {
          target.append(el('p', { class: 'error-inline', text: `KaTeX could not render the rest of this: ${e.message}` }));
        }
        resolve();
      }, 0);
      // two frames: a timer posted in the first frame's callbacks (the first-equation-painted mark) runs first
      if (afterFrame) requestAnimationFrame(() => requestAnimationFrame(go));
      else go();
    }));
    target._complete = chain;
  };
  target._complete = chain;
  try {
    if (renderFlow(katex, target, rawTex, { schedule: later, first: 60 })) return;
  } catch (e) {
    target.replaceChildren(el('pre', { class: 'tex-src', text: tex }), el('p', { class: 'error-inline', text: `KaTeX could not render this: ${e.message}` }));
    return;
  }
  const split = src.length > 4000 ? alignedRows(src) : null;
  if (!split || split.rows.length <= FIRST_ROWS + 4) {
    katexInto(katex, target, src, tex);
    return;
  }
  // A long sum: the first rows now, the others in chunks later; continuation chunks put a \phantom of the
  // left-hand side before their first '&' so that every chunk aligns on the same column.
  const { rows, lhs } = split;
  target.replaceChildren();
  const chunk = (from, to) => {
    const div = el('div', { class: from ? 'tex-chunk cont' : 'tex-chunk' });
    target.append(div);
    let body = rows.slice(from, to).join(' \\\\\n');
    if (from) body = `\\phantom{${lhs}}${body}`;
    return () => katexInto(katex, div, `\\begin{aligned}${body}\\end{aligned}`, tex);
  };
  chunk(0, FIRST_ROWS)();
  for (let from = FIRST_ROWS; from < rows.length; from += CHUNK_ROWS) {
    const run = chunk(from, from + CHUNK_ROWS);
    queueBackground(target, run);
  }
  runBackground();
}

/** Resolves when every typesetting in `el` (renderTex, its later slices included) is complete. */
export async function typesetComplete(el) {
  for (;;) {
    const pending = [...(el?.querySelectorAll('.tex-rendered') ?? [])].map((t) => t._complete).filter(Boolean);
    if (!pending.length) return;
    await Promise.allSettled(pending);
    // a slice may have scheduled another: done when nothing changed
    const again = [...el.querySelectorAll('.tex-rendered')].map((t) => t._complete).filter(Boolean);
    if (again.every((p, i) => p === pending[i]) && again.length === pending.length) return;
  }
}
