// Helper of scripts/bench_size.sh (not meant to be run alone). Prints JSON lines.
//
//   node scripts/bench_size.mjs wasm NAME URDF N [NATIVE_C]
//       pkg/symdyn.js in this (fresh) Node process: generate(urdf) + exportModel(model, 'c') + free();
//       the first (cold) call, $WASM_WARMUP warm-up calls (default 5), then N timed calls, median;
//       memory.buffer.byteLength after them.
//       URDF is a file, or a bundled robot id (bundledRobots()). NATIVE_C: the CLI's C for the same robot,
//       compared apart from #include lines.
//
//   node scripts/bench_size.mjs page N NAME=URDF [NAME=URDF ...]
//       www/ served by `node scripts/serve.mjs 0`, headless Chromium (playwright-core, /usr/bin/chromium or
//       $SYMDYN_CHROMIUM); after the first page load, each URDF is uploaded through #file-input up to N times.
//       Times, from the input's change event (in the page): summary = the new model's download buttons are in the
//       DOM (a `#downloads button[data-target="c"]` that was not there before the upload; $PAGE_DOWNLOAD_SELECTOR
//       overrides it; when $PAGE_READY_SELECTOR is set, that selector must match too); downloads = that and, on a
//       page that marks it, `#downloads[data-ready="true"]` (the export texts are ready; a page without the
//       attribute has them when the buttons are there).
//       $PAGE_TIMEOUT_MS (default 120000) per upload; a robot whose first upload takes longer than
//       $PAGE_REPEAT_MAX_MS (default 10000) is not uploaded again.
import { readFileSync } from 'node:fs';
import { spawn } from 'node:child_process';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
};
const emit = (o) => console.log(JSON.stringify(o));

const WARMUP = Number(process.env.WASM_WARMUP ?? 5);

async function wasmMode(name, urdfArg, n, nativeC) {
  const pkg = path.join(ROOT, 'pkg');
  const tInit0 = performance.now();
  const wasm = await import(path.join(pkg, 'symdyn.js'));
  const inst = wasm.initSync({ module: readFileSync(path.join(pkg, 'symdyn_bg.wasm')) });
  const initMs = performance.now() - tInit0;
  const memory = inst?.memory ?? wasm.__wasm?.memory;
  const bundled = wasm.bundledRobots().find((r) => r.id === urdfArg);
  const urdf = bundled ? bundled.urdf : readFileSync(urdfArg, 'utf8');
  const one = () => {
    const t0 = performance.now();
    const model = wasm.generate(urdf);
    const c = wasm.exportModel(model, 'c');
    const dof = model.dof;
    model.free();
    return { ms: performance.now() - t0, c, dof };
  };
  try {
    const first = one();
    // warm-up: V8 compiles wasm lazily and tiers hot functions up in the background; on this 2-core machine
    // that takes a few calls, and the median should be of the optimised code
    for (let i = 0; i < WARMUP; i++) one();
    const ms = [];
    let last = first;
    for (let i = 0; i < n; i++) {
      last = one();
      ms.push(last.ms);
    }
    let sameC = null;
    const formsDiffer = [];
    if (nativeC) {
      const body = (t) => t.replace(/^#include "[^"\n]*"$/gm, '#include <header>');
      const nat = readFileSync(nativeC, 'utf8');
      sameC = body(nat) === body(last.c);
      // the header comment lists each function's cost and form: " *   gravity: 69/40/10 (recursive form)"
      const forms = (t) => Object.fromEntries([...t.matchAll(/^ \*   (\w+): (\S+) \(([^)]*form[^)]*)\)$/gm)].map((m) => [m[1], `${m[2]} (${m[3]})`]));
      const fw = forms(last.c);
      const fn = forms(nat);
      for (const k of new Set([...Object.keys(fw), ...Object.keys(fn)]))
        if (fw[k] !== fn[k]) formsDiffer.push(`${k}: wasm ${fw[k] ?? 'absent'}, native ${fn[k] ?? 'absent'}`);
    }
    emit({ robot: name, kind: 'wasm', ok: true, dof: last.dof, init_ms: initMs, first_ms: first.ms, ms,
      median_ms: median(ms), warmup: WARMUP, memory_bytes: memory?.buffer.byteLength ?? null, c_chars: last.c.length, same_c: sameC, forms_differ: formsDiffer,
      version: wasm.version() });
  } catch (e) {
    emit({ robot: name, kind: 'wasm', ok: false, error: String(e?.message ?? e).slice(0, 300),
      memory_bytes: memory?.buffer.byteLength ?? null });
  }
}

/** `node scripts/serve.mjs 0`; resolves with its URL once it listens. */
function startServer() {
  const child = spawn(process.execPath, [path.join(ROOT, 'scripts/serve.mjs'), '0'], { cwd: ROOT, stdio: ['ignore', 'pipe', 'inherit'] });
  return new Promise((resolve, reject) => {
    let out = '';
    const timer = setTimeout(() => reject(new Error(`serve.mjs printed no URL: ${out}`)), 20000);
    child.stdout.on('data', (b) => {
      out += b;
      const m = out.match(/(http:\/\/\S+)/);
      if (m) {
        clearTimeout(timer);
        resolve({ url: m[1], close: () => child.kill() });
      }
    });
    child.on('exit', (code) => reject(new Error(`serve.mjs exited (${code}): ${out}`)));
  });
}

async function pageMode(n, pairs) {
  const { chromium } = await import('playwright-core');
  const CHROMIUM = process.env.SYMDYN_CHROMIUM ?? '/usr/bin/chromium';
  const TIMEOUT = Number(process.env.PAGE_TIMEOUT_MS ?? 120000);
  const REPEAT_MAX = Number(process.env.PAGE_REPEAT_MAX_MS ?? 10000);
  const DL_SEL = process.env.PAGE_DOWNLOAD_SELECTOR || '#downloads button[data-target="c"]';
  const READY_SEL = process.env.PAGE_READY_SELECTOR || '';
  const server = await startServer();
  const browser = await chromium.launch({
    executablePath: CHROMIUM,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--no-first-run'],
  });
  emit({ kind: 'meta', chromium: browser.version(),
    page_ready: `a new \`${DL_SEL}\`${READY_SEL ? ` and \`${READY_SEL}\`` : ''} in the DOM (summary) and ` +
      '`#downloads[data-ready="true"]` where the page sets that attribute (downloads)' });
  const pageErrors = [];
  let page;
  const open = async () => {
    if (page) await page.close().catch(() => {});
    page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
    page.on('pageerror', (e) => pageErrors.push(e.message));
    await page.addInitScript(() => {
      // capture phase on document: runs before the page's own change handler
      document.addEventListener('change', (e) => {
        if (e.target?.id === 'file-input') window.__benchT0 = performance.now();
      }, true);
    });
    const t0 = Date.now();
    await page.goto(server.url);
    await page.waitForFunction((sel) => document.querySelector(sel) && document.body.dataset.state !== 'busy', DL_SEL,
      { timeout: 300000 });
    const ms = Date.now() - t0;
    // the first load ends (body[data-finished]) after its expressions are rendered; let it end and settle
    await page.waitForFunction(() => document.body.dataset.finished != null && document.body.dataset.state !== 'busy',
      null, { timeout: 60000 }).catch(() => {});
    await page.waitForTimeout(500);
    return ms;
  };
  const firstLoadMs = await open();
  emit({ kind: 'meta', page_first_load_ms: firstLoadMs });

  for (const pair of pairs) {
    const eq = pair.indexOf('=');
    const name = pair.slice(0, eq);
    const file = path.resolve(ROOT, pair.slice(eq + 1));
    const ms = [];
    const pageMs = [];
    const summaryMs = [];
    let marked = false;
    let status = null;
    let error = '';
    for (let i = 0; i < n; i++) {
      // Arm: mark the downloads shown now as old, observe the DOM for the new model's downloads.
      const f0 = await page.evaluate(({ dl, ready }) => {
        for (const b of document.querySelectorAll(dl)) b.__benchOld = true;
        window.__benchT0 = null;
        window.__benchT1 = null; // summary: the new model's download buttons are on the page
        window.__benchT2 = null; // and their texts are ready (#downloads[data-ready="true"], where the page marks it)
        window.__benchObs?.disconnect();
        const summary = () => [...document.querySelectorAll(dl)].some((b) => !b.__benchOld) && (!ready || document.querySelector(ready));
        const downloads = () => {
          const box = document.querySelector('#downloads');
          return !box || !box.hasAttribute('data-ready') || box.dataset.ready === 'true';
        };
        const obs = new MutationObserver(() => {
          if (window.__benchT0 == null) return;
          if (window.__benchT1 == null && summary()) window.__benchT1 = performance.now();
          if (window.__benchT1 != null && downloads()) {
            window.__benchT2 = performance.now();
            obs.disconnect();
          }
        });
        obs.observe(document, { subtree: true, childList: true, attributes: true, characterData: true });
        window.__benchObs = obs;
        return document.body.dataset.finished ?? '';
      }, { dl: DL_SEL, ready: READY_SEL });
      await page.setInputFiles('#file-input', file);
      let outcome;
      const deadline = Date.now() + TIMEOUT;
      for (let f = f0; ;) {
        try {
          outcome = await page.waitForFunction((f) => {
            if (window.__benchT2 != null) return 'ok';
            // a load that ended (error or cancel) without new downloads
            if ((document.body.dataset.finished ?? '') !== f && document.body.dataset.state !== 'busy') return 'ended';
            return false;
          }, f, { timeout: Math.max(1, deadline - Date.now()), polling: 50 }).then((h) => h.jsonValue());
        } catch {
          outcome = 'timeout';
        }
        if (outcome !== 'ended') break;
        // ended with an error shown: done; else the count moved for another reason (an earlier load): wait on
        error = ((await page.locator('#error:not([hidden])').textContent({ timeout: 1000 }).catch(() => '')) ?? '').trim();
        if (error) break;
        f = await page.evaluate(() => document.body.dataset.finished ?? '');
      }
      if (outcome === 'ok') {
        const r = await page.evaluate(() => ({ ms: window.__benchT2 - window.__benchT0, summary: window.__benchT1 - window.__benchT0,
          marked: document.querySelector('#downloads')?.hasAttribute('data-ready') ?? false }));
        ms.push(r.ms);
        summaryMs.push(r.summary);
        marked = r.marked;
        // wait for the load to end (a page may keep working after the summary), so runs do not overlap
        await page.waitForFunction((f) => (document.body.dataset.finished ?? '') !== f && document.body.dataset.state !== 'busy',
          f0, { timeout: TIMEOUT, polling: 100 }).catch(() => {});
        const r2 = await page.evaluate(() => window.symdynTimings?.lastDownloadsReadyMs ?? window.symdynTimings?.lastRobotMs ?? null);
        if (r2 != null) pageMs.push(r2);
        await page.waitForTimeout(300);
        if (i === 0 && r.ms > REPEAT_MAX && n > 1) {
          status = `not repeated: the first upload took over ${REPEAT_MAX} ms`;
          break;
        }
      } else if (outcome === 'ended') {
        status = 'error';
        error = error.slice(0, 300);
        break;
      } else {
        status = `timeout > ${TIMEOUT} ms`;
        const txt = (sel) => page.locator(sel).textContent({ timeout: 1000 }).catch(() => '').then((t) => (t ?? '').trim());
        error = `progress shown: ${await txt('#progress-phase')} ${await txt('#progress-count')}`.trim();
        await open(); // a fresh page for the next robot
        break;
      }
    }
    if (ms.length) {
      emit({ robot: name, kind: 'page', ok: true, runs: ms.length, ms, median_ms: median(ms), first_ms: ms[0],
        summary_ms: summaryMs, summary_median_ms: median(summaryMs), downloads_marked: marked, page_own_ms: pageMs,
        ...(status ? { stopped: error ? `${status}: ${error}` : status } : {}) });
    } else {
      emit({ robot: name, kind: 'page', ok: false, status: status ?? 'failed', error });
    }
  }
  if (pageErrors.length) emit({ kind: 'meta', page_errors: pageErrors.slice(0, 50) });
  await browser.close();
  server.close();
}

const [mode, ...args] = process.argv.slice(2);
if (mode === 'wasm' && args.length >= 3) {
  await wasmMode(args[0], args[1], Number(args[2]), args[3]);
} else if (mode === 'page' && args.length >= 2) {
  await pageMode(Number(args[0]), args.slice(1));
} else {
  console.error('usage: node scripts/bench_size.mjs wasm NAME URDF N [NATIVE_C] | page N NAME=URDF ...');
  process.exit(2);
}
