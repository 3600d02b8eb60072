// WCAG 2.1 contrast, measured on the page from computed styles (not a test file: node --test runs *.test.mjs).
// `auditPage` and `focusIndicator` run inside the page (page.evaluate: self-contained, no closures over this
// module). Ratios follow WCAG's definition: (L1 + 0.05) / (L2 + 0.05) with L the relative luminance of sRGB.
// AA: 4.5:1 for text, 3:1 for large text (>= 24 px, or >= 18.66 px bold), and 3:1 for the visual boundary of
// user-interface components, graphical objects such as bars, and focus indicators (1.4.11).

/**
 * In the page: every visible text, control boundary and bar of `root` with its colours, its actual background
 * (the ancestors' background colours composited, with opacity) and its contrast ratio. Returns
 * { checked: {text, ui, bars}, failures: [{kind, what, text, fg, bg, ratio, need}] }.
 */
export function auditPage(rootSelector) {
  const parse = (c) => {
    const m = /rgba?\(([^)]+)\)/.exec(c ?? '');
    if (!m) return null;
    const p = m[1].split(/[\s,/]+/).filter(Boolean).map(Number);
    return [p[0], p[1], p[2], p.length > 3 ? p[3] : 1];
  };
  const over = (f, b) => {
    const a = f[3];
    return [f[0] * a + b[0] * (1 - a), f[1] * a + b[1] * (1 - a), f[2] * a + b[2] * (1 - a), 1];
  };
  const lum = (c) => {
    const ch = c.slice(0, 3).map((v) => {
      const s = v / 255;
      return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
    });
    return 0.2126 * ch[0] + 0.7152 * ch[1] + 0.0722 * ch[2];
  };
  const ratio = (a, b) => {
    const [l1, l2] = [lum(a), lum(b)].sort((x, y) => y - x);
    return (l1 + 0.05) / (l2 + 0.05);
  };
  const hex = (c) => `#${c.slice(0, 3).map((v) => Math.round(v).toString(16).padStart(2, '0')).join('')}`;
  // the canvas behind everything: the root element's background, else white
  const canvas = () => {
    const r = parse(getComputedStyle(document.documentElement).backgroundColor);
    const b = parse(getComputedStyle(document.body).backgroundColor);
    let c = [255, 255, 255, 1];
    if (r && r[3] > 0) c = over(r, c);
    if (b && b[3] > 0 && !(r && r[3] > 0)) c = over(b, c);
    return c;
  };
  const base = canvas();
  /** The colour behind element e (e's own background included when `own`), and the product of opacities. */
  const backdrop = (e, own = true) => {
    const layers = [];
    let opacity = 1;
    for (let x = own ? e : e.parentElement; x && x !== document.documentElement; x = x.parentElement) {
      const cs = getComputedStyle(x);
      const bg = parse(cs.backgroundColor);
      if (bg && bg[3] > 0) layers.push(bg);
      if (bg && bg[3] >= 1) break;
    }
    for (let x = e; x; x = x.parentElement) opacity *= Number(getComputedStyle(x).opacity);
    let c = base;
    for (const l of layers.reverse()) c = over(l, c);
    return { bg: c, opacity };
  };
  const visible = (e) => {
    if (!e.checkVisibility({ checkOpacity: true, checkVisibilityCSS: true })) return false;
    const r = e.getBoundingClientRect();
    if (r.width <= 1 || r.height <= 1) return false;
    for (let x = e; x; x = x.parentElement) {
      const cs = getComputedStyle(x);
      if (cs.clip && cs.clip !== 'auto' && /rect\(/.test(cs.clip)) return false; // visually hidden (KaTeX's MathML)
      if (x.hidden) return false;
    }
    return true;
  };
  const describe = (e) => {
    const id = e.id ? `#${e.id}` : '';
    const cls = typeof e.className === 'string' && e.className ? `.${e.className.trim().split(/\s+/).join('.')}` : '';
    const up = e.closest('[id]');
    return `${e.tagName.toLowerCase()}${id}${cls}${up && up !== e ? ` in #${up.id}` : ''}`;
  };
  const root = document.querySelector(rootSelector) ?? document.body;
  const failures = [];
  const checked = { text: 0, ui: 0, bars: 0 };
  const fail = (kind, e, text, fg, bg, r, need) => failures.push({ kind, what: describe(e), text: text.slice(0, 60), fg: hex(fg), bg: hex(bg), ratio: Math.round(r * 100) / 100, need });

  // text: every element with a text node of its own
  const seen = new Set();
  const walker = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    const text = n.textContent.trim();
    const e = n.parentElement;
    if (!text || !e || seen.has(e)) continue;
    seen.add(e);
    if (e.closest('option, script, style, .katex-mathml, [aria-hidden="true"]') || !visible(e)) continue;
    if (e.closest(':disabled')) continue; // inactive components are exempt (1.4.3)
    const cs = getComputedStyle(e);
    const { bg, opacity } = backdrop(e);
    const c = parse(cs.color);
    if (!c) continue;
    const fg = over([c[0], c[1], c[2], c[3] * opacity], bg);
    const size = parseFloat(cs.fontSize);
    const large = size >= 24 || (size >= 18.66 && Number(cs.fontWeight) >= 700);
    const need = large ? 3 : 4.5;
    const r = ratio(fg, bg);
    checked.text++;
    if (r < need) fail('text', e, text, fg, bg, r, need);
  }

  // components: a button's, field's or menu's boundary (its border, else its fill) against what surrounds it
  for (const e of root.querySelectorAll('button, select, input[type=search], .file-button, summary, input[type=range], input[type=checkbox], input[type=radio]')) {
    if (!visible(e) || e.disabled) continue;
    const cs = getComputedStyle(e);
    const around = backdrop(e, false).bg;
    let best = 0;
    let fgc = null;
    if (/^input$/i.test(e.tagName) && e.type !== 'search') {
      // native controls: their accent colour (set by the page) marks them
      const a = parse(cs.accentColor);
      if (!a) continue;
      fgc = a;
      best = ratio(a, around);
    } else {
      const fill = backdrop(e).bg;
      const bw = parseFloat(cs.borderTopWidth);
      const border = parse(cs.borderTopColor);
      if (bw >= 1 && border && cs.borderTopStyle !== 'none') {
        fgc = over(border, around);
        best = ratio(fgc, around);
      }
      if (ratio(fill, around) > best) {
        fgc = fill;
        best = ratio(fill, around);
      }
      if (e.tagName === 'SUMMARY') continue; // a disclosure is identified by its text and marker, checked as text
    }
    checked.ui++;
    if (best < 3) fail('component', e, e.textContent.trim() || e.getAttribute('aria-label') || e.type || '', fgc, around, best, 3);
  }

  // bars: the live bars, the phase chart's segments, progress fills, the legend's swatches
  for (const e of root.querySelectorAll('.live-fill, .seg, .progress-bar, .sw')) {
    if (!visible(e)) continue;
    const fill = parse(getComputedStyle(e).backgroundColor);
    if (!fill || fill[3] === 0) continue;
    const around = backdrop(e, false).bg;
    const r = ratio(over(fill, around), around);
    checked.bars++;
    if (r < 3) fail('bar', e, e.title || e.parentElement?.title || '', over(fill, around), around, r, 3);
  }
  return { checked, failures };
}

/**
 * In the page: the focus indicator of the focused element (for the visually hidden file input: its label) —
 * outline or box-shadow, its colour against the background, and whether it is on screen.
 */
export function focusIndicator() {
  const parse = (c) => {
    const m = /rgba?\(([^)]+)\)/.exec(c ?? '');
    if (!m) return null;
    const p = m[1].split(/[\s,/]+/).filter(Boolean).map(Number);
    return [p[0], p[1], p[2], p.length > 3 ? p[3] : 1];
  };
  const lum = (c) => {
    const ch = c.slice(0, 3).map((v) => {
      const s = v / 255;
      return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
    });
    return 0.2126 * ch[0] + 0.7152 * ch[1] + 0.0722 * ch[2];
  };
  const ratio = (a, b) => {
    const [l1, l2] = [lum(a), lum(b)].sort((x, y) => y - x);
    return (l1 + 0.05) / (l2 + 0.05);
  };
  let e = document.activeElement;
  if (!e || e === document.body) return null;
  const focused = e;
  if (e.id === 'file-input') e = document.querySelector('label[for="file-input"]');
  const cs = getComputedStyle(e);
  const width = cs.outlineStyle !== 'none' ? parseFloat(cs.outlineWidth) : 0;
  const shadow = cs.boxShadow !== 'none' ? cs.boxShadow : null;
  const color = width ? parse(cs.outlineColor) : shadow ? parse(shadow) : null;
  // what the indicator is drawn on: the nearest opaque background outside the element
  let bg = [255, 255, 255, 1];
  for (let x = e.parentElement; x; x = x.parentElement) {
    const b = parse(getComputedStyle(x).backgroundColor);
    if (b && b[3] >= 1) {
      bg = b;
      break;
    }
  }
  const r = e.getBoundingClientRect();
  const id = focused.id ? `#${focused.id}` : '';
  const cls = typeof focused.className === 'string' && focused.className ? `.${focused.className.trim().split(/\s+/).join('.')}` : '';
  return {
    what: `${focused.tagName.toLowerCase()}${id}${cls}${focused.dataset?.joint ? `[data-joint=${focused.dataset.joint}]` : ''}`,
    text: (focused.textContent || focused.getAttribute('aria-label') || '').trim().slice(0, 40),
    width,
    shadow: !!shadow,
    ratio: color ? Math.round(ratio(color, bg) * 100) / 100 : 0,
    onScreen: r.bottom > 0 && r.top < innerHeight && r.right > 0 && r.left < innerWidth && r.width > 0,
  };
}
