// End-to-end test of the static page (www/) in headless Chromium through playwright-core.
// Needs: scripts/build-wasm.sh done (www/pkg, www/vendor/katex), /usr/bin/chromium (or $SYMDYN_CHROMIUM), gcc.
// Run: node --test tests/e2e/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, mkdirSync, readFileSync, writeFileSync, copyFileSync, readdirSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer } from '../../scripts/serve.mjs';
import { missingTools, skipMissing, skipUnless } from './helpers.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const OUT = path.join(ROOT, 'test-output');
const WORK = path.join(OUT, 'e2e');
const CHROMIUM = process.env.SYMDYN_CHROMIUM ?? '/usr/bin/chromium';
const UR5_URDF = path.join(ROOT, 'tests/data/reference/urdf/ur5.urdf');
const UR5_FIXTURE = path.join(ROOT, 'tests/data/reference/fixtures/ur5.json');
const LOAD_TIMEOUT = Number(process.env.SYMDYN_E2E_TIMEOUT_MS ?? 300000);

const LAUNCH_ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--no-first-run', '--disable-quic', '--disable-sync'];

const MALFORMED_INLINE = `<?xml version="1.0"?>
<robot name="broken">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
`;

function relClose(a, b, rel = 1e-9) {
  let scale = 1e-9;
  for (const x of b) scale = Math.max(scale, Math.abs(x));
  for (let i = 0; i < b.length; i++) {
    if (!(Math.abs(a[i] - b[i]) <= rel * scale)) return `entry ${i}: ${a[i]} vs ${b[i]}`;
  }
  return a.length === b.length ? null : `length ${a.length} vs ${b.length}`;
}

const ms = (x) => (x == null || Number.isNaN(x) ? '—' : `${Math.round(x)} ms`);

/** The two measured timings (window.symdynTimings, wall clock of the test) and where the time went. */
function timingTable(tm) {
  const rows = [
    ['measurement', 'page (symdynTimings)', 'wall (test)', 'target'],
    ['page load -> PUMA 560 rendered', ms(tm.loadToRendered), ms(tm.loadToPumaRenderedWallMs), '< 1000 ms'],
    ['upload ur5.urdf -> expressions listed', ms(tm.ur5LastRobotMs), ms(tm.dropUr5ToListedWallMs), '< 1000 ms'],
  ];
  const w = rows[0].map((_, i) => Math.max(...rows.map((r) => r[i].length)));
  const fmt = (r) => `| ${r.map((c, i) => c.padEnd(w[i])).join(' | ')} |`;
  const out = [fmt(rows[0]), `|${w.map((n) => '-'.repeat(n + 2)).join('|')}|`, ...rows.slice(1).map(fmt)];
  for (const [title, b] of [['PUMA 560 (from navigation start)', tm.pumaBreakdown], ['ur5 (from the upload)', tm.ur5Breakdown]]) {
    if (!b) continue;
    out.push(`  breakdown, ${title}:`);
    for (const [k, v] of Object.entries(b)) out.push(`    ${k.padEnd(48)} ${ms(v).padStart(8)}`);
  }
  if (tm.fullyRendered != null) out.push(`  PUMA 560 long expressions fully rendered (background) at ${ms(tm.fullyRendered)}`);
  return out.join('\n');
}

function hasGcc() {
  try {
    execFileSync('gcc', ['--version'], { stdio: 'ignore' });
    return true;
  } catch {
    return false;
  }
}

// CI sets SYMDYN_REQUIRE_TOOLS: there a missing piece (pkg, KaTeX, chromium, playwright-core, the UR5 files,
// gcc) fails the test instead of skipping it (skipUnless)
const missing = missingTools();

test('static page end to end', { timeout: 20 * 60 * 1000, skip: skipMissing(missing) }, async (t) => {
  const { chromium } = await import('playwright-core');
  mkdirSync(WORK, { recursive: true });
  const server = await startServer({ port: 0 });
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: LAUNCH_ARGS });
  const timings = {};
  const pageErrors = [];
  const requests = [];
  try {
    const context = await browser.newContext({ acceptDownloads: true, viewport: { width: 1400, height: 1000 } });
    const page = await context.newPage();
    page.on('pageerror', (e) => pageErrors.push(e.message));
    page.on('console', (m) => {
      if (m.type() === 'error') t.diagnostic(`console error: ${m.text()}`);
    });
    page.on('request', (r) => requests.push(r.url()));
    page.setDefaultTimeout(LOAD_TIMEOUT);

    const robotName = () => page.locator('#robot-name').textContent();
    const finished = () => page.evaluate(() => Number(document.body.dataset.finished ?? 0));
    const waitFinished = (before) =>
      page.waitForFunction((b) => Number(document.body.dataset.finished ?? 0) > b && document.body.dataset.state !== 'busy', before, { timeout: LOAD_TIMEOUT });
    const waitRendered = async (scope) => {
      await scope.locator('.katex, .tex-src, .error-inline').first().waitFor({ timeout: 60000 });
      assert.equal(await scope.locator('.tex-src, .error-inline').count(), 0, `KaTeX rendered without error: ${await scope.locator('.tex-src, .error-inline').allTextContents()}`);
    };
    const waitReady = (name) =>
      page.waitForFunction(
        (n) => document.body.dataset.state === 'ready' && document.getElementById('robot-name').textContent === n,
        name, { timeout: LOAD_TIMEOUT });

    await t.test('PUMA 560 is shown at once with H11 rendered before and after', async () => {
      const t0 = Date.now();
      // the planar 2R is the first robot a newcomer sees; the URL hash picks the PUMA 560 (a lecturer's link)
      await page.goto(`${server.url}#robot=puma560`);
      await page.waitForSelector('body[data-first-rendered="true"]', { timeout: LOAD_TIMEOUT });
      timings.loadToPumaRenderedWallMs = Date.now() - t0;
      assert.equal(await page.locator('#robot-select').inputValue(), 'puma560');
      assert.match(await robotName(), /puma/i);
      const h11 = page.locator('#expr-list details.expr[data-name="H11"]');
      await h11.scrollIntoViewIfNeeded();
      if (!(await h11.evaluate((d) => d.open))) await h11.locator('summary').click();
      await waitRendered(h11.locator('.before'));
      await waitRendered(h11.locator('.after'));
      assert.ok((await h11.locator('.before .katex').count()) >= 1, 'H11 developed rendered by KaTeX');
      assert.ok((await h11.locator('.after .katex').count()) >= 1, 'H11 reduced rendered by KaTeX');
      assert.equal(await h11.locator('.katex-error, .tex-src').count(), 0, 'no KaTeX errors in H11');
      const st = await page.evaluate(() => window.symdynTimings);
      timings.loadToRendered = st.loadToRendered;
      timings.pumaListedMs = st.lastRobotMs;
      timings.pumaBreakdown = st.loads?.[0]?.breakdown ?? null;
      assert.ok(st.loadToRendered > 0 && st.lastRobotMs > 0, 'symdynTimings recorded');
      // phase chart and chosen forms: the PUMA 560 (6 DOF) is developed and reduced in the background
      await page.waitForSelector('body[data-reduced-seq]', { timeout: LOAD_TIMEOUT });
      assert.equal(await page.locator('#phase-chart .chart-row').count() >= 4, true);
      assert.ok((await page.locator('#chosen tbody tr').count()) >= 1);
      await page.screenshot({ path: path.join(OUT, 'e2e-puma560.png') });
    });

    const fx = existsSync(UR5_FIXTURE) ? JSON.parse(readFileSync(UR5_FIXTURE, 'utf8')) : null;
    const ur5Name = fx?.robot_name_in_urdf ?? 'ur5';
    const haveUr5 = existsSync(UR5_URDF) && fx;

    await t.test('upload ur5.urdf via the file input', { skip: skipUnless(!haveUr5 && 'tests/data/reference ur5 files missing') }, async () => {
      const f0 = await finished();
      const t1 = Date.now();
      await page.setInputFiles('#file-input', UR5_URDF);
      await waitFinished(f0);
      await waitReady(ur5Name);
      timings.dropUr5ToListedWallMs = Date.now() - t1;
      const st = await page.evaluate(() => window.symdynTimings);
      timings.ur5LastRobotMs = st.lastRobotMs;
      timings.ur5Breakdown = st.loads?.at(-1)?.breakdown ?? null;
      const dofs = await page.locator('#dof-names .dof').allTextContents();
      assert.equal(dofs.length, fx.dof_names.length);
      fx.dof_names.forEach((n, i) => assert.ok(dofs[i].endsWith(n), `dof ${i}: ${dofs[i]}`));
      assert.ok((await page.locator('#expr-list details.expr').count()) > 20);
    });

    await t.test('open an expression, filter', { skip: skipUnless(!haveUr5 && 'tests/data/reference ur5 files missing') }, async () => {
      await page.fill('#filter', 'C2');
      // the filter applies after its 80 ms debounce, and a list still being filled in the background takes it
      // chunk by chunk: wait until the shown entries are the matching ones (a page that never filters times out)
      await page.waitForFunction(() => /of/.test(document.getElementById('filter-count').textContent)
        && [...document.querySelectorAll('#expr-list .group:not(.graph) details.expr:not([hidden])')].every((d) => /c2/i.test(d.dataset.name)));
      const visible = page.locator('#expr-list .group:not(.graph) details.expr:not([hidden])');
      assert.ok((await visible.count()) > 0, 'filter leaves C2.. entries');
      for (const name of await visible.evaluateAll((ds) => ds.map((d) => d.dataset.name))) assert.match(name, /c2/i);
      const entry = visible.first();
      if (!(await entry.evaluate((d) => d.open))) await entry.locator('summary').click();
      await entry.scrollIntoViewIfNeeded();
      await waitRendered(entry.locator('.after'));
      await page.fill('#filter', '');
      // a graph equation (closed by default) renders when opened
      const g = page.locator('#expr-list .group.graph details.expr').first();
      if (await g.count()) {
        await g.scrollIntoViewIfNeeded();
        if (!(await g.evaluate((d) => d.open))) await g.locator('summary').click();
        await waitRendered(g);
      }
      await page.screenshot({ path: path.join(OUT, 'e2e-ur5.png') });
    });

    await t.test('download the C code and check it against Pinocchio with gcc', { skip: skipUnless((!haveUr5 && 'tests/data/reference ur5 files missing') || (!hasGcc() && 'gcc not found')) }, async () => {
      const cdir = path.join(WORK, 'c');
      mkdirSync(cdir, { recursive: true });
      const saved = {};
      for (const target of ['c', 'c-header']) {
        const btn = page.locator(`#downloads button[data-target="${target}"]`);
        const [dl] = await Promise.all([page.waitForEvent('download'), btn.click()]);
        const name = dl.suggestedFilename();
        assert.equal(name, `${ur5Name}_dynamics.${target === 'c' ? 'c' : 'h'}`);
        await dl.saveAs(path.join(cdir, name));
        saved[target] = path.join(cdir, name);
      }
      const src = readFileSync(saved.c, 'utf8');
      const header = readFileSync(saved['c-header'], 'utf8');
      // The .c may include its header under another name: put the header there too.
      for (const m of src.matchAll(/#include\s+"([^"]+)"/g)) {
        const inc = path.join(cdir, m[1]);
        if (!existsSync(inc)) copyFileSync(saved['c-header'], inc);
      }
      const proto = header.match(/void\s+(\w*inverse_dynamics\w*)\s*\(([^)]*)\)/);
      assert.ok(proto, 'header declares an inverse_dynamics function');
      const fn = proto[1];
      const n = fx.dof_names.length;
      const s = fx.states[0];
      const arr = (v) => `{${v.map((x) => x.toPrecision(17)).join(', ')}}`;
      writeFileSync(path.join(cdir, 'driver.c'), `#include <stdio.h>
#include "${path.basename(saved['c-header'])}"
int main(void) {
  const double q[${n}] = ${arr(s.q)};
  const double dq[${n}] = ${arr(s.dq)};
  const double ddq[${n}] = ${arr(s.ddq)};
  double tau[${n}];
  ${fn}(q, dq, ddq, tau);
  for (int i = 0; i < ${n}; i++) printf("%.17g\\n", tau[i]);
  return 0;
}
`);
      const exe = path.join(cdir, 'driver');
      execFileSync('gcc', ['-std=c99', '-O2', '-Wall', '-Wextra', '-Werror', '-o', exe, path.join(cdir, 'driver.c'), saved.c, '-lm'], { cwd: cdir, stdio: 'pipe' });
      const out = execFileSync(exe, { encoding: 'utf8' }).trim().split(/\s+/).map(Number);
      const d = relClose(out, s.tau, 1e-9);
      assert.equal(d, null, `C tau vs Pinocchio: ${d}\n got ${out}\n ref ${s.tau}`);
      t.diagnostic(`C ${fn}: tau matches Pinocchio at state 0`);
    });

    await t.test('a malformed URDF shows the error and keeps the previous model', async () => {
      const before = await robotName();
      const bad = existsSync(path.join(ROOT, 'tests/data/bad/malformed.urdf'))
        ? path.join(ROOT, 'tests/data/bad/malformed.urdf')
        : (writeFileSync(path.join(WORK, 'malformed.urdf'), MALFORMED_INLINE), path.join(WORK, 'malformed.urdf'));
      const f0 = await finished();
      await page.setInputFiles('#file-input', bad);
      await waitFinished(f0);
      await page.locator('#error').waitFor({ state: 'visible' });
      assert.equal(await page.evaluate(() => document.body.dataset.state), 'ready');
      const msg = await page.locator('#error').textContent();
      assert.match(msg, /malformed\.urdf/);
      assert.ok(msg.length > 'Could not load malformed.urdf: '.length + 5, `error says something: ${msg}`);
      t.diagnostic(`error shown: ${msg}`);
      assert.equal(await robotName(), before, 'previous model still shown');
      assert.ok((await page.locator('#expr-list details.expr').count()) > 0);
      // the previous model still answers requests (export)
      const [dl] = await Promise.all([page.waitForEvent('download'), page.locator('#downloads button[data-target="latex"]').click()]);
      assert.match(dl.suggestedFilename(), /_dynamics\.tex$/);
    });

    await t.test('hostile names are shown as text, never as HTML', async () => {
      const file = path.join(ROOT, 'tests/data/hostile_names.urdf');
      const seqBefore = await page.evaluate(() => document.body.dataset.seq);
      const f0 = await finished();
      await page.setInputFiles('#file-input', file);
      await waitFinished(f0);
      const loaded = (await page.evaluate(() => document.body.dataset.seq)) !== seqBefore;
      assert.ok(loaded, `the hostile-names robot loads (it is valid): ${await page.locator('#error').textContent()}`);
      // render everything lazily renderable in view, then look for injected elements
      await page.evaluate(() => window.scrollTo(0, document.body.scrollHeight));
      await page.waitForTimeout(800);
      await page.evaluate(() => window.scrollTo(0, 0));
      await page.waitForTimeout(300);
      assert.equal(await page.locator('img').count(), 0, 'no img element created');
      assert.equal(await page.locator('main script, #expr-list script').count(), 0, 'no script element created');
      assert.equal(await page.evaluate(() => window.__pwned), undefined, 'no injected handler ran');
      assert.ok(!requests.some((u) => new URL(u).pathname === '/x'), 'no request for img src=x');
      if (loaded) {
        const name = await robotName();
        // the URDF's robot name is `</title><script>alert("robot")</script>`: it must show as that text
        assert.equal(name, '</title><script>alert("robot")</script>', 'the name shown as its text');
        const files = await page.locator('#downloads .dl-file').allTextContents();
        for (const f of files) assert.match(f, /^[A-Za-z0-9_]+\.[a-z]+$/, `sanitised file name ${f}`);
      }
      await page.screenshot({ path: path.join(OUT, 'e2e-hostile.png') });
    });

    await t.test('cancel keeps the page usable', async () => {
      const before = await robotName();
      const f0 = await finished();
      // choosing a robot and clicking Cancel in one task of the page: the load worker's reply cannot come in
      // between, so the load is still running when the click lands
      const seen = await page.evaluate(() => {
        const select = document.getElementById('robot-select');
        select.value = 'puma560';
        select.dispatchEvent(new Event('change', { bubbles: true }));
        const button = document.getElementById('cancel');
        const busy = {
          state: document.body.dataset.state,
          progressShown: !document.getElementById('progress').hidden,
          buttonVisible: button.checkVisibility({ checkOpacity: true, checkVisibilityCSS: true }),
          buttonEnabled: !button.disabled,
        };
        button.click();
        return { busy, afterClick: document.body.dataset.state, status: document.getElementById('status').textContent };
      });
      assert.deepEqual(seen.busy, { state: 'busy', progressShown: true, buttonVisible: true, buttonEnabled: true }, 'Cancel shown while loading');
      assert.equal(seen.afterClick, 'ready', 'the click cancelled the load at once');
      await waitFinished(f0);
      assert.equal(await page.evaluate(() => document.body.dataset.state), 'ready');
      assert.match(await page.locator('#status').textContent(), /^Cancelled\. Still showing /, 'the status says it was cancelled');
      assert.equal(await page.locator('#progress').isHidden(), true, 'the progress bar is gone');
      assert.equal(await robotName(), before, 'the robot shown before is still shown');
      assert.equal(await page.locator('#robot-select').inputValue(), '', 'the menu is back to the shown (uploaded) robot');
      await page.screenshot({ path: path.join(OUT, 'e2e-final.png'), fullPage: false });
    });

    assert.deepEqual(pageErrors, [], 'no uncaught page errors');
    timings.fullyRendered = await page.evaluate(() => window.symdynTimings.fullyRendered).catch(() => null);
    timings.marks = await page.evaluate(() => window.symdynTimings.marks).catch(() => null);
  } finally {
    await browser.close();
    await server.close();
    // Timings are measurements, printed and saved, never asserted (the machine may be loaded).
    const line = `e2e timings: load->PUMA rendered ${Math.round(timings.loadToPumaRenderedWallMs ?? NaN)} ms wall ` +
      `(page: ${Math.round(timings.loadToRendered ?? NaN)} ms), upload ur5->listed ${Math.round(timings.dropUr5ToListedWallMs ?? NaN)} ms wall ` +
      `(page: ${Math.round(timings.ur5LastRobotMs ?? NaN)} ms)`;
    console.log(line);
    t.diagnostic(line);
    console.log(timingTable(timings));
    writeFileSync(path.join(OUT, 'e2e-timings.json'), JSON.stringify(timings, null, 2) + '\n');
  }
});
