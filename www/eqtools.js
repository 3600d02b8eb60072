// One equation out of the page, for slides and notes: the featured equation's "Copy LaTeX" (its LaTeX at the
// chosen digits), "Save as SVG" (the typeset equation in an SVG foreignObject with KaTeX's stylesheet and its
// fonts inlined, so the file stands alone) and "Save as PNG" (that SVG drawn on a canvas at twice its size).
// For print (print.css): the 3D view is put on paper as a picture of its canvas (a WebGL canvas prints blank).

import { roundLatex } from './texflow.js';
import { page } from './state.js';
import { $, el } from './dom.js';

let katexCss = null; // KaTeX's stylesheet with its woff2 fonts as data URLs (built once, on demand)

async function inlinedKatexCss() {
  if (katexCss) return katexCss;
  const base = new URL('./vendor/katex/', document.baseURI);
  let css = await (await fetch(new URL('katex.min.css', base))).text();
  const fonts = [...new Set([...css.matchAll(/url\((fonts\/[^)]+\.woff2)\)/g)].map((m) => m[1]))];
  const data = new Map();
  await Promise.all(fonts.map(async (f) => {
    const bytes = new Uint8Array(await (await fetch(new URL(f, base))).arrayBuffer());
    let bin = '';
    for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
    data.set(f, `data:font/woff2;base64,${btoa(bin)}`);
  }));
  // only the woff2 source of each face (the others would be fetched relative to nowhere)
  css = css.replace(/src:url\((fonts\/[^)]+\.woff2)\) format\("woff2"\)(,url\([^)]+\) format\("[^"]+"\))*/g, (m, f) => `src:url(${data.get(f)}) format("woff2")`);
  katexCss = css;
  return css;
}

const fileStem = () => (page.load.shown?.info?.fileStem ?? page.load.shown?.info?.robotName ?? 'robot').replace(/[^\w.-]+/g, '_');

function save(blob, name) {
  const a = el('a', { href: URL.createObjectURL(blob), download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
}

/** The featured equation as a standalone SVG text, with its size in CSS pixels. */
export async function equationSvg() {
  const box = $('featured-tex');
  const rect = box.getBoundingClientRect();
  const w = Math.ceil(rect.width) + 16;
  const h = Math.ceil(rect.height) + 16;
  const css = await inlinedKatexCss();
  const color = getComputedStyle(document.body).color;
  // the typeset HTML (KaTeX's output of LaTeX the Rust side escaped), serialized as XHTML
  const html = new XMLSerializer().serializeToString(box.cloneNode(true));
  const style = new XMLSerializer().serializeToString(Object.assign(document.createElement('style'), { textContent: `${css} .tex-flow{display:block} .tex-addend,.tex-lhs{display:inline-block;margin-right:.25em}` }));
  const svg = `<svg xmlns="http://www.w3.org/2000/svg" width="${w}" height="${h}" viewBox="0 0 ${w} ${h}">` +
    `<foreignObject x="8" y="8" width="${w - 16}" height="${h - 16}"><div xmlns="http://www.w3.org/1999/xhtml" style="font-size:${getComputedStyle(box).fontSize};color:${color};background:#fff">${style}${html}</div></foreignObject></svg>`;
  return { svg, w, h };
}

async function savePng() {
  const { svg, w, h } = await equationSvg();
  const img = new Image();
  // a data: URL (a blob: URL of an SVG with foreignObject taints the canvas in Chromium)
  const url = `data:image/svg+xml;charset=utf-8,${encodeURIComponent(svg)}`;
  await new Promise((resolve, reject) => {
    img.onload = resolve;
    img.onerror = () => reject(new Error('the equation could not be drawn'));
    img.src = url;
  });
  const c = document.createElement('canvas');
  c.width = w * 2;
  c.height = h * 2;
  const g = c.getContext('2d');
  g.fillStyle = '#fff';
  g.fillRect(0, 0, c.width, c.height);
  g.scale(2, 2);
  g.drawImage(img, 0, 0);
  const blob = await new Promise((resolve) => c.toBlob(resolve, 'image/png'));
  save(blob, `${fileStem()}_${$('featured-tex').dataset.name ?? 'equation'}.png`);
}

export function initEquationTools() {
  const status = el('span', { class: 'note', 'aria-live': 'polite' });
  const copy = el('button', { type: 'button', id: 'eq-copy', text: 'Copy LaTeX' });
  const svg = el('button', { type: 'button', id: 'eq-svg', text: 'Save as SVG' });
  const png = el('button', { type: 'button', id: 'eq-png', text: 'Save as PNG' });
  // where the clipboard is not available the LaTeX is shown, selected, to copy by hand
  const source = el('textarea', { class: 'eq-latex', readonly: true, rows: 3, 'aria-label': 'LaTeX of the equation', hidden: true });
  $('featured-note').after(el('div', { class: 'eq-tools' }, copy, svg, png, status), source);
  const guard = (fn) => async () => {
    if ($('featured-tex').dataset.rendered !== 'true') {
      status.textContent = 'No equation shown yet.';
      return;
    }
    try {
      await fn();
    } catch (e) {
      status.textContent = e.message;
    }
  };
  copy.addEventListener('click', guard(async () => {
    const tex = roundLatex(String($('featured-tex')._tex ?? ''));
    copy.dataset.copied = tex;
    source.value = tex;
    try {
      await navigator.clipboard.writeText(tex);
      source.hidden = true;
      status.textContent = 'LaTeX copied.';
    } catch {
      source.hidden = false;
      source.select();
      status.textContent = 'The clipboard is not available here: the LaTeX is selected below.';
    }
  }));
  svg.addEventListener('click', guard(async () => {
    const { svg: text } = await equationSvg();
    save(new Blob([text], { type: 'image/svg+xml' }), `${fileStem()}_${$('featured-tex').dataset.name ?? 'equation'}.svg`);
  }));
  png.addEventListener('click', guard(savePng));
  // print: the 3D view as a picture of its canvas, rendered just before
  window.addEventListener('beforeprint', () => {
    const view = page.classroom.view;
    const host = $('view3d-canvas');
    host.querySelector('img.print-snapshot')?.remove();
    if (!view || view.disposed) return;
    view.render();
    const img = el('img', { class: 'print-snapshot', alt: '3D view of the robot', src: view.canvas.toDataURL('image/png') });
    host.append(img);
  });
  window.addEventListener('afterprint', () => $('view3d-canvas').querySelector('img.print-snapshot')?.remove());
}
