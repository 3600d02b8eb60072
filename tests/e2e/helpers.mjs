// Shared by the page tests (tests/e2e/*.test.mjs): what they need, the browser, the server.
// Not a test file itself (node --test runs *.test.mjs only).
import { existsSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
export const OUT = path.join(ROOT, 'test-output');
export const CHROMIUM = process.env.SYMDYN_CHROMIUM ?? '/usr/bin/chromium';
export const LOAD_TIMEOUT = Number(process.env.SYMDYN_E2E_TIMEOUT_MS ?? 300000);
export const LAUNCH_ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--no-first-run', '--disable-quic', '--disable-sync'];
/** With WebGL2 on the CPU (SwiftShader through ANGLE), for the 3D view. */
export const LAUNCH_ARGS_WEBGL = ['--headless', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
  '--ignore-gpu-blocklist', '--disable-background-networking', '--disable-component-update', '--no-first-run',
  '--disable-quic', '--disable-sync'];

function resolves(spec) {
  try {
    import.meta.resolve(spec);
    return true;
  } catch {
    return false;
  }
}

/** What the page tests cannot run without; a test's `skip: skipMissing(missing)` fails on it in CI. */
export function missingTools({ gcc = false, vendor3d = false } = {}) {
  const missing = [];
  if (vendor3d && !existsSync(path.join(ROOT, 'www/vendor/three/build/three.module.js'))) missing.push('www/vendor/three (run scripts/build-wasm.sh or scripts/vendor-page.sh)');
  if (vendor3d && !existsSync(path.join(ROOT, 'www/vendor/urdf-loader/src/URDFLoader.js'))) missing.push('www/vendor/urdf-loader (run scripts/vendor-page.sh)');
  if (!existsSync(path.join(ROOT, 'www/pkg/symdyn_bg.wasm'))) missing.push('www/pkg (run scripts/build-wasm.sh)');
  if (!existsSync(path.join(ROOT, 'www/vendor/katex/katex.min.js'))) missing.push('www/vendor/katex (run scripts/build-wasm.sh)');
  if (!existsSync(CHROMIUM)) missing.push(`chromium at ${CHROMIUM}`);
  if (!resolves('playwright-core')) missing.push('the npm package playwright-core (npm ci)');
  if (gcc && !hasGcc()) missing.push('gcc');
  return missing;
}

export function hasGcc() {
  try {
    execFileSync('gcc', ['--version'], { stdio: 'ignore' });
    return true;
  } catch {
    return false;
  }
}

/** Largest relative difference description, or null when a and b agree within rel (of b's largest entry). */
export function relClose(a, b, rel = 1e-9) {
  let scale = 1e-9;
  for (const x of b) scale = Math.max(scale, Math.abs(x));
  for (let i = 0; i < b.length; i++) {
    if (!(Math.abs(a[i] - b[i]) <= rel * scale)) return `entry ${i}: ${a[i]} vs ${b[i]}`;
  }
  return a.length === b.length ? null : `length ${a.length} vs ${b.length}`;
}

export const ms = (x) => (x == null || Number.isNaN(x) ? '—' : `${Math.round(x)} ms`);

/** A markdown-ish table of rows (arrays of strings), the first row the header. */
export function table(rows) {
  const w = rows[0].map((_, i) => Math.max(...rows.map((r) => String(r[i]).length)));
  const fmt = (r) => `| ${r.map((c, i) => String(c).padEnd(w[i])).join(' | ')} |`;
  return [fmt(rows[0]), `|${w.map((n) => '-'.repeat(n + 2)).join('|')}|`, ...rows.slice(1).map(fmt)].join('\n');
}

/** A step's wait once the page has rendered: short enough that a hang fails with `pageState` before the test's
 * own timeout cancels it silently. */
export const STEP_TIMEOUT = Math.min(LOAD_TIMEOUT, 90000);

/** What the page shows of its state (body data, status line, error box, identification), for a failure message. */
export async function pageState(page) {
  let timer;
  const late = new Promise((resolve) => (timer = setTimeout(() => resolve('(page state unavailable: the page did not answer in 5 s)'), 5000)));
  try {
    return await Promise.race([late, page.evaluate(() => {
      const text = (id) => document.getElementById(id)?.textContent?.trim().slice(0, 300) ?? '(none)';
      return JSON.stringify({
        body: { ...document.body.dataset },
        status: text('status'),
        error: document.getElementById('error')?.hidden ? '' : text('error'),
        identification: { ...(document.getElementById('identification')?.dataset ?? {}) },
        baseCount: text('base-count'),
      });
    })]);
  } catch (e) {
    return `(page state unavailable: ${e.message})`;
  } finally {
    clearTimeout(timer);
  }
}

/** Run `fn`; on failure the error message gets the page's state and where it failed (`what`). */
export async function step(page, what, fn) {
  try {
    return await fn();
  } catch (e) {
    e.message = `${what}: ${e.message}\npage state: ${await pageState(page)}`;
    throw e;
  }
}

/** SYMDYN_REQUIRE_TOOLS set (not to 0): CI, where nothing may be skipped. */
export const REQUIRE_TOOLS = !['', '0'].includes(process.env.SYMDYN_REQUIRE_TOOLS ?? '');

/**
 * A test's `skip` option: `reason` (a string) when it cannot run, false when it can. With SYMDYN_REQUIRE_TOOLS
 * set (CI) a reason throws instead, so the test fails rather than skip.
 */
export function skipUnless(reason) {
  if (!reason) return false;
  if (REQUIRE_TOOLS) throw new Error(`e2e test cannot run (SYMDYN_REQUIRE_TOOLS is set): ${reason}`);
  return reason;
}

/** `skipUnless` of a list of what is missing. */
export const skipMissing = (missing) => skipUnless(missing.length > 0 && `missing: ${missing.join(', ')}`);

/** The classroom's helpers (sliders, loads, live numbers), shared by the page tests. */
export function pageHelpers(page) {
  const evals = () => page.evaluate(() => Number(document.getElementById('live').dataset.evals ?? 0));
  const seq = () => page.evaluate(() => Number(document.body.dataset.seq ?? 0));
  return {
    evals,
    /** Set a slider by joint name and wait for the numbers of that state. */
    async setSlider(joint, value) {
      const before = await evals();
      await page.locator(`#sliders input[type=range][data-joint="${joint.replace(/["\\]/g, '\\$&')}"]`).evaluate((input, v) => {
        input.value = String(v);
        input.dispatchEvent(new Event('input', { bubbles: true }));
      }, value);
      await page.waitForFunction((b) => Number(document.getElementById('live').dataset.evals ?? 0) > b, before);
      await page.waitForTimeout(50);
    },
    /** Load a bundled robot from the menu and wait for its first live numbers. */
    async bundled(id) {
      const s0 = await seq();
      await page.selectOption('#robot-select', id);
      await page.waitForFunction((s) => Number(document.body.dataset.seq ?? 0) > s && document.body.dataset.state === 'ready', s0, { timeout: LOAD_TIMEOUT });
      await page.waitForFunction(() => document.getElementById('live').dataset.state != null, null, { timeout: STEP_TIMEOUT });
    },
    /** Upload a URDF file and wait until it is shown (or its error). */
    async upload(file, { expectError = false } = {}) {
      const before = await page.evaluate(() => ({ finished: Number(document.body.dataset.finished ?? 0), seq: Number(document.body.dataset.seq ?? 0) }));
      await page.setInputFiles('#file-input', file);
      if (expectError) {
        // a refused file: the error box, once the load has finished
        await page.waitForFunction((b) => Number(document.body.dataset.finished ?? 0) > b.finished && !document.getElementById('error').hidden, before, { timeout: LOAD_TIMEOUT });
        return;
      }
      // shown: a later load on the page (body[data-seq]), then its first live numbers
      await page.waitForFunction((b) => Number(document.body.dataset.seq ?? 0) > b.seq && document.body.dataset.state === 'ready', before, { timeout: LOAD_TIMEOUT });
      await page.waitForFunction(() => document.getElementById('live').dataset.state != null, null, { timeout: STEP_TIMEOUT });
    },
    live: () => page.evaluate(() => {
      const read = (sel) => [...document.querySelectorAll(sel)].map((e) => ({ text: e.textContent, value: Number(e.dataset.value), scale: Number(e.dataset.scale) }));
      return { tau: read('#live-tau [data-joint]'), g: read('#live-hg [data-joint]'), H: read('#live-H td'), state: JSON.parse(document.getElementById('live').dataset.state) };
    }),
  };
}

