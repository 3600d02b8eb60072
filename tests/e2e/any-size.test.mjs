// End-to-end test of the page with robots of any size (issue 9, item 4): the summary and every download right
// after `generate`, expressions developed lazily (progress, Cancel, "too large" with the graph equations), the
// background reduction of a small robot. Headless Chromium through playwright-core.
// Needs: scripts/build-wasm.sh done (www/pkg, www/vendor/katex), /usr/bin/chromium (or $SYMDYN_CHROMIUM), gcc.
// Run: node --test tests/e2e/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import path from 'node:path';
import { startServer } from '../../scripts/serve.mjs';
import { ROOT, OUT, CHROMIUM, LAUNCH_ARGS, LOAD_TIMEOUT, missingTools, skipMissing, relClose, ms, table } from './helpers.mjs';

const WORK = path.join(OUT, 'e2e-any-size');
const URDF = (n) => path.join(ROOT, `tests/data/reference/urdf/${n}.urdf`);
const FIXTURE = (n) => JSON.parse(readFileSync(path.join(ROOT, `tests/data/reference/fixtures/${n}.json`), 'utf8'));
// G1 with the default budget (maxAddends 500000): H13_13 reaches 740,366 addends, H13_14 579,629 (over it);
// H29_29 is one addend, hG29 348 (`symdyn stats tests/data/reference/urdf/g1.urdf --json`).
const TOO_LARGE = 'H13_13';
const TOO_LARGE_TO_CANCEL = 'H13_14';
const SMALL = ['H29_29', 'hG29'];
const RUNS = 3; // uploads per robot for the timing table
const BOUND_MS = 10000; // generous: the machine is noisy; the targets (0.5 s, 1 s) are printed, not asserted

const missing = missingTools({ gcc: true });
for (const n of ['g1', 'panda_arm']) if (!existsSync(URDF(n))) missing.push(`tests/data/reference/urdf/${n}.urdf`);

test('any size: summary and downloads at once, expressions on demand', { timeout: 20 * 60 * 1000, skip: skipMissing(missing) }, async (t) => {
  const { chromium } = await import('playwright-core');
  mkdirSync(WORK, { recursive: true });
  const server = await startServer({ port: 0 });
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: LAUNCH_ARGS });
  const pageErrors = [];
  const report = { uploads: [], develops: [], downloadDuringDevelop: null, reduction: null };
  const g1 = FIXTURE('g1');
  const panda = FIXTURE('panda_arm');
  try {
    const context = await browser.newContext({ acceptDownloads: true, viewport: { width: 1400, height: 1000 } });
    const page = await context.newPage();
    page.on('pageerror', (e) => pageErrors.push(e.message));
    page.on('console', (m) => {
      if (m.type() === 'error') t.diagnostic(`console error: ${m.text()}`);
    });
    page.setDefaultTimeout(LOAD_TIMEOUT);
    await page.goto(server.url);
    await page.waitForSelector('body[data-first-rendered="true"]', { timeout: LOAD_TIMEOUT });

    /** Upload a URDF; resolves when the summary (name, DOF list, every download button) is on the page. */
    async function upload(name, robotName) {
      const seq = Number(await page.evaluate(() => document.body.dataset.seq ?? 0));
      const t0 = Date.now();
      await page.setInputFiles('#file-input', URDF(name));
      await page.waitForFunction(([s, n]) => Number(document.body.dataset.seq) > s && document.body.dataset.state === 'ready' &&
        document.getElementById('robot-name').textContent === n && document.querySelectorAll('#dof-names .dof').length > 0 &&
        document.querySelectorAll('#downloads button[data-target]').length === 9, [seq, robotName], { timeout: LOAD_TIMEOUT });
      const summaryWall = Date.now() - t0;
      await page.waitForSelector('#downloads[data-ready="true"]', { timeout: LOAD_TIMEOUT });
      const downloadsWall = Date.now() - t0;
      await page.waitForFunction(() => window.symdynTimings.loads.at(-1)?.paintedMs != null, null, { timeout: LOAD_TIMEOUT });
      const rec = await page.evaluate(() => window.symdynTimings.loads.at(-1));
      // eventDelay: from the test's setInputFiles call to the page's change event (CDP, a busy main thread)
      const r = { robot: name, summaryWall, downloadsWall, eventDelay: rec.startEpoch - t0, summaryPage: rec.summaryMs, paintedPage: rec.paintedMs, downloadsPage: rec.downloadsReadyMs, breakdown: rec.breakdown };
      report.uploads.push(r);
      return r;
    }
    const entry = (name) => page.locator(`#expr-list details.expr[data-name="${name}"]`);
    async function open(name) {
      const d = entry(name);
      await d.scrollIntoViewIfNeeded();
      if (!(await d.evaluate((x) => x.open))) await d.locator('summary').click();
      return d;
    }
    async function saveDownload(target, dir) {
      const [dl] = await Promise.all([page.waitForEvent('download'), page.locator(`#downloads button[data-target="${target}"]`).click()]);
      const file = path.join(dir, dl.suggestedFilename());
      await dl.saveAs(file);
      return file;
    }

    await t.test('upload g1.urdf: summary, 29 DOF and the downloads at once; the C compiles with -Wall -Wextra -Werror', async () => {
      const r = await upload('g1', g1.robot_name_in_urdf);
      assert.ok(r.summaryWall < BOUND_MS, `G1 summary in ${r.summaryWall} ms`);
      const dofs = await page.locator('#dof-names .dof').allTextContents();
      assert.equal(dofs.length, 29);
      g1.dof_names.forEach((n, i) => assert.ok(dofs[i].endsWith(` ${n}`), `dof ${i}: ${dofs[i]} (want ${n})`));
      // the expression list is there, nothing developed yet; P_i of a robot this size is listed, developed on demand
      assert.ok((await page.locator('#expr-list details.expr[data-name]').count()) >= 29 + 435, 'P, H and hG listed');
      assert.equal(await page.locator('#expr-list details.expr[data-status="developed"]').count(), 0, 'nothing developed at load');
      assert.equal(await page.evaluate(() => document.body.dataset.reducing), undefined, 'no background reduction for 29 DOF');
      // the C code and its header, as downloaded
      const dir = path.join(WORK, 'g1-c');
      mkdirSync(dir, { recursive: true });
      const c = await saveDownload('c', dir);
      const h = await saveDownload('c-header', dir);
      const stem = await page.evaluate(() => document.querySelector('#downloads .dl-file').textContent.replace(/_dynamics\.c$/, ''));
      assert.equal(path.basename(c), `${stem}_dynamics.c`);
      assert.equal(path.basename(h), `${stem}_dynamics.h`);
      const src = readFileSync(c, 'utf8');
      assert.ok(src.includes(`#include "${stem}_dynamics.h"`), 'the .c includes the downloaded header');
      execFileSync('gcc', ['-std=c99', '-Wall', '-Wextra', '-Werror', '-c', c, '-o', path.join(dir, 'g1.o')], { cwd: dir, stdio: 'pipe' });
      // and it computes Pinocchio's tau (state 0 of the reference data)
      const proto = readFileSync(h, 'utf8').match(/void\s+(\w*inverse_dynamics)\s*\(/);
      assert.ok(proto, 'header declares inverse_dynamics');
      const s = g1.states[0];
      const arr = (v) => `{${v.map((x) => x.toPrecision(17)).join(', ')}}`;
      writeFileSync(path.join(dir, 'driver.c'), `#include <stdio.h>
#include "${path.basename(h)}"
int main(void) {
  const double q[29] = ${arr(s.q)}, dq[29] = ${arr(s.dq)}, ddq[29] = ${arr(s.ddq)};
  double tau[29];
  ${proto[1]}(q, dq, ddq, tau);
  for (int i = 0; i < 29; i++) printf("%.17g\\n", tau[i]);
  return 0;
}
`);
      const exe = path.join(dir, 'driver');
      execFileSync('gcc', ['-std=c99', '-Wall', '-Wextra', '-Werror', '-o', exe, path.join(dir, 'driver.c'), path.join(dir, 'g1.o'), '-lm'], { cwd: dir, stdio: 'pipe' });
      const out = execFileSync(exe, { encoding: 'utf8' }).trim().split(/\s+/).map(Number);
      assert.equal(relClose(out, s.tau, 1e-9), null, 'G1 C tau vs Pinocchio');
      t.diagnostic(`G1: summary ${r.summaryWall} ms after the upload (page ${ms(r.summaryPage)}), downloads ready ${r.downloadsWall} ms; C compiles and matches Pinocchio`);
    });

    await t.test('upload -> summary with downloads, panda_arm and g1', async () => {
      for (let i = 0; i < RUNS; i++) {
        for (const [name, fx] of [['panda_arm', panda], ['g1', g1]]) {
          const r = await upload(name, fx.robot_name_in_urdf);
          assert.ok(r.summaryWall < BOUND_MS, `${name}: summary in ${r.summaryWall} ms`);
          assert.ok(r.downloadsWall < BOUND_MS, `${name}: downloads in ${r.downloadsWall} ms`);
        }
      }
    });

    await t.test(`G1: ${TOO_LARGE} is too large (the graph equations instead); ${SMALL.join(', ')} render; downloads meanwhile`, async () => {
      await upload('g1', g1.robot_name_in_urdf);
      const big = await open(TOO_LARGE);
      const t0 = Date.now();
      await big.locator('.develop-progress').waitFor({ timeout: 10000 });
      assert.equal(await big.locator('.develop-progress button.cancel-develop').count(), 1, 'a Cancel button while developing');
      // a download while the worker develops: from the export texts computed after generate, not behind the develop
      const tDl = Date.now();
      const [dl] = await Promise.all([page.waitForEvent('download'), page.locator('#downloads button[data-target="rust"]').click()]);
      const dlMs = Date.now() - tDl;
      assert.match(dl.suggestedFilename(), /_dynamics\.rs$/);
      const stillDeveloping = await big.evaluate((d) => d.dataset.developing === 'true');
      await big.locator('.too-large').waitFor({ timeout: LOAD_TIMEOUT });
      const developMs = Date.now() - t0;
      report.downloadDuringDevelop = { ms: dlMs, developMs, stillDeveloping };
      assert.ok(stillDeveloping, `the download (${dlMs} ms) came while ${TOO_LARGE} was still developing (${developMs} ms)`);
      assert.match(await big.locator('.too-large-title').textContent(), /too large to develop/i);
      const msg = await big.locator('.too-large-message').textContent();
      assert.match(msg, /budget|work limit/i, `the message says why: ${msg}`);
      assert.match(await big.locator('.expr-counts').textContent(), /too large/);
      await page.waitForFunction((n) => document.querySelector(`#expr-list details.expr[data-name="${n}"] .graph-eqs`)?.querySelectorAll('.graph-eq').length >= 200, TOO_LARGE, { timeout: 60000 });
      assert.ok((await big.locator('.graph-eq .katex').count()) >= 200, 'graph equations rendered by KaTeX');
      assert.equal(await big.locator('.graph-eq .tex-src, .graph-eq .error-inline').count(), 0, 'no KaTeX errors');
      assert.match(await big.locator('.graph-eqs-note').textContent(), /first 200 of \d+/);
      report.develops.push({ name: TOO_LARGE, ms: developMs, outcome: 'too large' });
      await page.screenshot({ path: path.join(OUT, 'e2e-g1-too-large.png') });
      for (const name of SMALL) {
        const d = await open(name);
        const t1 = Date.now();
        await d.locator('.before .katex').first().waitFor({ timeout: 60000 });
        await d.locator('.after .katex').first().waitFor({ timeout: 60000 });
        assert.equal(await d.locator('.tex-src, .error-inline').count(), 0, `${name} rendered without error`);
        assert.match(await d.locator('.expr-counts').textContent(), /addends/);
        report.develops.push({ name, ms: Date.now() - t1, outcome: 'rendered' });
      }
    });

    await t.test('cancel a develop: the busy worker is replaced, the page stays usable', async () => {
      const d = await open(TOO_LARGE_TO_CANCEL);
      await d.locator('.develop-progress button.cancel-develop').waitFor({ timeout: 10000 });
      await page.waitForTimeout(300);
      await d.locator('.develop-progress button.cancel-develop').click();
      await page.waitForFunction((n) => !document.querySelector(`#expr-list details.expr[data-name="${n}"]`).open, TOO_LARGE_TO_CANCEL, { timeout: 10000 });
      assert.match(await d.locator('.expr-note').textContent(), /cancelled/);
      assert.match(await page.locator('#status').textContent(), /Cancelled developing/);
      // the fresh worker regenerated the model: another expression develops and renders
      const small = await open('hG28');
      await small.locator('.after .katex').first().waitFor({ timeout: 60000 });
      assert.ok(await page.evaluate(() => window.symdynTimings.marks.some((m) => /model worker restarted/.test(m.name))), 'model regenerated in a fresh worker');
      // and downloads still work
      const [dl] = await Promise.all([page.waitForEvent('download'), page.locator('#downloads button[data-target="latex"]').click()]);
      assert.match(dl.suggestedFilename(), /_dynamics\.tex$/);
    });

    await t.test('panda_arm: developed and reduced in the background, progress that moves', async () => {
      await page.evaluate(() => {
        const log = (window.__progressLog = []);
        let last = '';
        window.__progressTimer = setInterval(() => {
          const box = document.getElementById('progress');
          const s = box.hidden ? 'hidden' : `${document.getElementById('progress-phase').textContent} | ${document.getElementById('progress-count').textContent} | ${document.getElementById('progress-bar').style.width}`;
          if (s !== last) log.push({ t: performance.now(), s });
          last = s;
        }, 25);
      });
      const r = await upload('panda_arm', panda.robot_name_in_urdf);
      const seq = await page.evaluate(() => document.body.dataset.seq);
      await page.waitForSelector(`body[data-reduced-seq="${seq}"]`, { timeout: LOAD_TIMEOUT });
      const log = await page.evaluate(() => {
        clearInterval(window.__progressTimer);
        return window.__progressLog;
      });
      const red = await page.evaluate(() => window.symdynTimings.reductions.at(-1));
      const steps = log.filter((x) => x.s.startsWith('background reduction'));
      let stall = { ms: 0, s: '' };
      for (let i = 0; i + 1 < log.length; i++) {
        if (log[i].s.startsWith('background reduction') && log[i + 1].t - log[i].t > stall.ms) stall = { ms: log[i + 1].t - log[i].t, s: log[i].s };
      }
      report.reduction = { robot: 'panda_arm', ms: red.ms, outcome: red.outcome, progressSteps: steps.length, longestStep: stall, summaryWall: r.summaryWall };
      assert.ok(steps.length >= 10, `the background progress moved (${steps.length} distinct states)`);
      assert.ok(steps.some((x) => /developing P1/.test(x.s)), 'per-expression development shown');
      assert.ok((await page.locator('#phase-chart .chart-row').count()) >= 4, 'phase chart after the reduction');
      assert.equal(await page.locator('#chosen tbody tr').count(), 6);
      assert.match(await entry('P1').locator('.expr-counts').textContent(), /\d+ → \d+ addends/);
      const h = await open('H11');
      await h.locator('.after .katex').first().waitFor({ timeout: 60000 });
      await h.locator('.before .katex').first().waitFor({ timeout: 60000 });
      assert.equal(await h.locator('.tex-src, .error-inline').count(), 0);
      await page.screenshot({ path: path.join(OUT, 'e2e-panda-reduced.png') });
    });

    assert.deepEqual(pageErrors, [], 'no uncaught page errors');
  } finally {
    await browser.close();
    await server.close();
    // Measurements, printed and saved; only the generous BOUND_MS is asserted (the machine may be loaded).
    const rows = [['robot', 'run', 'upload -> summary with downloads: wall (test) / page built / page painted', 'of which before the change event', 'export texts ready: wall / page', 'target']];
    const runs = {};
    for (const u of report.uploads) {
      runs[u.robot] = (runs[u.robot] ?? 0) + 1;
      rows.push([u.robot, String(runs[u.robot]), `${ms(u.summaryWall)} / ${ms(u.summaryPage)} / ${ms(u.paintedPage)}`, ms(u.eventDelay), `${ms(u.downloadsWall)} / ${ms(u.downloadsPage)}`, u.robot === 'g1' ? '< 1000 ms' : '< 500 ms']);
    }
    const lines = [table(rows)];
    for (const d of report.develops) lines.push(`  develop ${d.name}: ${ms(d.ms)} (${d.outcome})`);
    if (report.downloadDuringDevelop) {
      const x = report.downloadDuringDevelop;
      lines.push(`  download while ${TOO_LARGE} developed: ${ms(x.ms)} (develop took ${ms(x.developMs)}; still developing: ${x.stillDeveloping})`);
    }
    if (report.reduction) {
      const x = report.reduction;
      lines.push(`  background development + reduction of panda_arm: ${ms(x.ms)} (${x.outcome}); ${x.progressSteps} progress states; longest: ${ms(x.longestStep.ms)} at "${x.longestStep.s}"`);
    }
    const text = lines.join('\n');
    console.log(text);
    writeFileSync(path.join(OUT, 'e2e-any-size-timings.json'), JSON.stringify(report, null, 2) + '\n');
  }
});
