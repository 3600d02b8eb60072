// Downloads (#downloads): a button per export target (code in every language and the LaTeX document). The
// worker pushes every export text after its load reply (trackExports); a click uses them, so a download never
// waits behind a develop in the worker; without them it asks the model worker.

import { showError } from './status.js';
import { renderTiming } from './summary.js';
import { T, measure } from './timings.js';
import { Cancelled, callModel } from './workers.js';
import { page } from './state.js';
import { $, el } from './dom.js';

const loads = page.load;

/** The export texts (Blobs) the worker pushes after its load reply; `adopt` makes them the downloads at once. */
export function trackExports(seq, worker, req, t0, adopt) {
  const st = { seq, files: null, promise: null };
  st.promise = worker.event(req).promise.then((m) => {
    st.files = m.files;
    if (loads.shown?.seq !== seq) return m.files;
    if (!adopt) loads.exports = st;
    const ms = performance.now() - t0;
    measure(`load ${seq}: export texts received`, t0);
    if (adopt) {
      loads.shown.rec.downloadsReadyMs = ms;
      T.lastDownloadsReadyMs = ms;
      renderTiming();
    }
    $('downloads').dataset.ready = 'true';
    return m.files;
  });
  st.promise.catch(() => {}); // a replaced worker: download() asks the model worker instead
  return st;
}

export const TARGETS = [
  { target: 'c', label: 'C source', suffix: '_dynamics.c', mime: 'text/x-c' },
  { target: 'c-header', label: 'C header', suffix: '_dynamics.h', mime: 'text/x-c' },
  { target: 'rust', label: 'Rust', suffix: '_dynamics.rs', mime: 'text/x-rust' },
  { target: 'js', label: 'JavaScript', suffix: '_dynamics.js', mime: 'text/javascript' },
  { target: 'ts', label: 'TypeScript', suffix: '_dynamics.ts', mime: 'text/plain' },
  { target: 'python', label: 'Python', suffix: '_dynamics.py', mime: 'text/x-python' },
  { target: 'numpy', label: 'NumPy', suffix: '_dynamics_numpy.py', mime: 'text/x-python' },
  { target: 'matlab', label: 'MATLAB / Octave', suffix: '_dynamics.m', mime: 'text/plain' },
  { target: 'latex', label: 'LaTeX', suffix: '_dynamics.tex', mime: 'application/x-tex' },
];

/** File-name stem from a robot name: letters, digits and _ only, never empty, not starting with a digit. */
export function sanitizeName(name) {
  let s = String(name ?? '').normalize('NFKD').replace(/[^A-Za-z0-9_]+/g, '_').replace(/_+/g, '_').replace(/^_+|_+$/g, '');
  if (!s) s = 'robot';
  if (/^[0-9]/.test(s)) s = 'robot_' + s;
  return s.slice(0, 64);
}

/** The file-name stem of the shown model (the identifier its generated code uses). */
export function fileStem() {
  return loads.shown ? loads.shown.info.fileStem || sanitizeName(loads.shown.info.robotName) : 'robot';
}

/** A download button per target for the model `info`. */
export function renderDownloads(info) {
  const box = $('downloads');
  box.replaceChildren();
  box.dataset.ready = 'false';
  // the same identifier the generated code uses (its #include and function names), when the module gives it
  const stem = info.fileStem || sanitizeName(info.robotName);
  for (const t of TARGETS) {
    const fileName = stem + t.suffix;
    const b = el('button', { type: 'button', class: 'download', dataset: { target: t.target }, title: fileName },
      el('span', { class: 'dl-label', text: t.label }), el('span', { class: 'dl-file', text: fileName }));
    b.addEventListener('click', () => download(t, fileName, b));
    box.append(b);
  }
}

/** Hand a Blob to the browser as a file download. */
export function saveBlob(blob, fileName) {
  const url = URL.createObjectURL(blob);
  const a = el('a', { href: url, download: fileName });
  a.style.display = 'none';
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 30000);
}

async function download(t, fileName, button) {
  if (!loads.shown) return;
  const seq = loads.shown.seq; // the robot whose code is asked for (another may be shown by the time it comes)
  const t0 = performance.now();
  button.disabled = true;
  let waited = false;
  try {
    let blob = null;
    const st = loads.exports;
    if (st && st.seq === loads.shown.seq) {
      let files = st.files;
      if (!files) {
        waited = true;
        files = await st.promise.catch((e) => {
          if (e instanceof Cancelled) return null; // that worker was replaced: ask the model worker
          throw e;
        });
      }
      const f = files?.[t.target];
      if (f && f.error) throw new Error(f.error);
      if (f instanceof Blob) blob = f;
    }
    if (!blob) {
      waited = true;
      const { text } = await callModel('export', { target: t.target }, seq);
      blob = new Blob([text], { type: `${t.mime};charset=utf-8` });
    }
    saveBlob(blob, fileName);
    T.downloads.push({ target: t.target, ms: performance.now() - t0, waited });
  } catch (e) {
    if (!(e instanceof Cancelled)) showError(`Export to ${t.label} failed: ${e.message}`);
  } finally {
    button.disabled = false;
  }
}
