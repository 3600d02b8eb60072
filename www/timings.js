// Timings of the page, for the tests and the bench scripts: window.symdynTimings (fields described in app.js)
// and measure(), which records a mark there and in the browser's performance timeline.

import { page } from './state.js';

/** The boot object of index.html (its worker, the compiled module, early replies and marks); null without it. */
export const boot = window.__symdynBoot ?? null;

window.symdynTimings = {
  loadToRendered: null, lastRobotMs: null, lastSummaryMs: null, lastDownloadsReadyMs: null, fullyRendered: null,
  marks: [], loads: [], reductions: [], develops: [], downloads: [],
};
export const T = window.symdynTimings;

export function measure(name, start, end = performance.now()) {
  T.marks.push({ name, start, end });
  try {
    performance.measure(name, { start, end });
  } catch {}
  return end;
}
measure('app.js evaluated', 0);

/** The boot script's marks, copied into T.marks (once each). */
export function syncBootMarks() {
  const ms = boot?.marks ?? [];
  const t = page.timings;
  for (; t.bootMarksCopied < ms.length; t.bootMarksCopied++) measure(`boot: ${ms[t.bootMarksCopied].name}`, ms[t.bootMarksCopied].start, ms[t.bootMarksCopied].end);
}

export function fmtMs(ms) {
  return ms < 1000 ? `${Math.round(ms)} ms` : `${(ms / 1000).toFixed(2)} s`;
}
export function fmtSec(ms) {
  return `${(ms / 1000).toFixed(1)} s`;
}
