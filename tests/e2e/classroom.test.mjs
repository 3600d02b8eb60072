// End-to-end test of the classroom page (issue 12) in headless Chromium with WebGL (SwiftShader): the 3D view
// draws the robot, the sliders drive the live numbers and they equal `symdyn eval` at that state, the trace of
// the planar 2R H11 has its sin^2 + cos^2 = 1 step, hostile names stay text (3D labels, sliders, trace), the
// PUMA P1 reduced form wraps inside its container, the phone layout (390 x 844) has no horizontal scroll.
// Measures page load -> first equation (planar 2R, PUMA), slider -> numbers (panda_arm), PUMA P1 reduced render.
// Needs: scripts/build-wasm.sh done (www/pkg, www/vendor), target/release/symdyn (cargo build --release),
// /usr/bin/chromium (or $SYMDYN_CHROMIUM). Screenshots in target/page-screenshots/.
// Run: node --test tests/e2e/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import path from 'node:path';
import { startServer } from '../../scripts/serve.mjs';
import { ROOT, OUT, CHROMIUM, LAUNCH_ARGS_WEBGL, LOAD_TIMEOUT, missingTools, skipMissing, relClose, ms, table } from './helpers.mjs';

const SHOTS = path.join(ROOT, 'target/page-screenshots');
const WORK = path.join(OUT, 'e2e-classroom');
const CLI = path.join(ROOT, 'target/release/symdyn');
const HOSTILE = path.join(ROOT, 'tests/data/hostile_names.urdf');
const PANDA = path.join(ROOT, 'tests/data/reference/urdf/panda_arm.urdf');
const G1 = path.join(ROOT, 'tests/data/reference/urdf/g1.urdf');

const missing = missingTools({ vendor3d: true });
if (!existsSync(CLI)) missing.push('target/release/symdyn (cargo build --release)');
for (const f of [HOSTILE, PANDA, G1]) if (!existsSync(f)) missing.push(path.relative(ROOT, f));

/** `symdyn eval ROBOT --state` at the page's state (the JSON the page used, in #live[data-state]). */
function cliEval(robot, state, name, extra = []) {
  const file = path.join(WORK, `${name}.state.json`);
  writeFileSync(file, JSON.stringify(state));
  return JSON.parse(execFileSync(CLI, ['eval', robot, '--state', file, ...extra], { encoding: 'utf8', maxBuffer: 64 << 20 }));
}

test('classroom page: 3D view, live numbers, trace, readable output, phone layout', { timeout: 10 * 60 * 1000, skip: skipMissing(missing) }, async (t) => {
  const { chromium } = await import('playwright-core');
  mkdirSync(WORK, { recursive: true });
  mkdirSync(SHOTS, { recursive: true });
  const server = await startServer({ port: 0 });
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: LAUNCH_ARGS_WEBGL });
  const report = {};
  const pageErrors = [];
  try {
    const context = await browser.newContext({ viewport: { width: 1366, height: 900 } });
    const page = await context.newPage();
    page.on('pageerror', (e) => pageErrors.push(e.message));
    page.on('console', (m) => {
      if (m.type() === 'error') t.diagnostic(`console error: ${m.text()}`);
    });
    page.setDefaultTimeout(Math.min(LOAD_TIMEOUT, 120000));

    /** ms from navigation start until the featured equation is typeset (and the wall time of the test). */
    async function firstEquation(url) {
      const t0 = Date.now();
      await page.goto(url);
      await page.waitForSelector('#featured-tex[data-rendered="true"] .katex', { timeout: Math.min(LOAD_TIMEOUT, 120000) });
      await page.waitForFunction(() => window.symdynTimings.firstEquationPainted != null);
      const pageMs = await page.evaluate(() => window.symdynTimings.firstEquationPainted);
      const box = await page.locator('#featured-tex').boundingBox();
      return { pageMs, wallMs: Date.now() - t0, top: box.y, bottom: box.y + box.height };
    }
    const liveTexts = () => page.evaluate(() => [...document.querySelectorAll('#live-tau [data-joint]')].map((e) => [e.dataset.joint, e.textContent, e.dataset.value]));
    const evals = () => page.evaluate(() => Number(document.getElementById('live').dataset.evals ?? 0));
    async function setSlider(joint, value) {
      const before = await evals();
      await page.locator(`#sliders input[type=range][data-joint="${joint.replace(/["\\]/g, '\\$&')}"]`).evaluate((input, v) => {
        input.value = String(v);
        input.dispatchEvent(new Event('input', { bubbles: true }));
      }, value);
      await page.waitForFunction((b) => Number(document.getElementById('live').dataset.evals ?? 0) > b, before);
      // the last eval is of the last state
      await page.waitForTimeout(50);
    }
    async function compareWithCli(robot, name, extra) {
      const state = JSON.parse(await page.evaluate(() => document.getElementById('live').dataset.state));
      const ref = cliEval(robot, state, name, extra);
      const texts = await liveTexts();
      assert.deepEqual(texts.map((x) => x[0]), ref.dof_names, 'one #live-tau entry per DOF, in the DOF order');
      // data-value holds every digit; the text is that value at the chosen digits (6) or 0
      const tau = texts.map((x) => Number(x[2]));
      const d = relClose(tau, ref.tau, 1e-9);
      assert.equal(d, null, `${name}: #live-tau value vs symdyn eval: ${d}\n page ${tau}\n cli  ${ref.tau}`);
      const shown = texts.map((x) => Number(x[1]));
      assert.equal(relClose(shown, ref.tau, 5e-6), null, `${name}: #live-tau text at 6 digits vs symdyn eval: ${shown} vs ${ref.tau}`);
      const g = await page.evaluate(() => [...document.querySelectorAll('#live-hg [data-joint]')].map((e) => Number(e.dataset.value)));
      assert.equal(relClose(g, ref.g, 1e-9), null, `${name}: h_G vs symdyn eval`);
      const M = await page.evaluate(() => [...document.querySelectorAll('#live-H td')].map((e) => Number(e.dataset.value)));
      if (M.length) assert.equal(relClose(M, ref.M.flat(), 1e-9), null, `${name}: H vs symdyn eval`);
      return state;
    }

    await t.test('planar 2R first: the first equation on the first screen, the robot drawn', async () => {
      const r = await firstEquation(server.url);
      report.firstEquationPlanar2r = r;
      assert.equal(await page.locator('#robot-select').inputValue(), 'planar2r', 'the planar 2R is the first robot');
      assert.ok(r.bottom <= 900, `the first equation is on the first screen (bottom at ${Math.round(r.bottom)} px)`);
      assert.match(await page.evaluate(() => location.hash), /robot=planar2r/);
      await page.waitForSelector('#view3d[data-ready="true"]');
      await page.waitForFunction(() => Number(document.getElementById('view3d-canvas').dataset.rendered) > 0);
      const drawn = await page.evaluate(() => window.symdynView.sample());
      assert.ok(drawn.diff > 0.005 * drawn.total, `the canvas draws the robot: ${drawn.diff} of ${drawn.total} pixels differ from the background`);
      assert.equal(await page.locator('#sliders input[type=range][data-joint]').count(), 2, 'one slider per DOF');
      // keyboard: the first Tab shows the skip link, Enter moves to the equations
      await page.evaluate(() => document.activeElement?.blur());
      await page.keyboard.press('Tab');
      const skip = await page.evaluate(() => ({ cls: document.activeElement.className, top: document.activeElement.getBoundingClientRect().top }));
      assert.equal(skip.cls, 'skip-link', 'the first Tab stop is the skip link');
      assert.ok(skip.top >= 0, 'the focused skip link is on screen');
      await page.keyboard.press('Enter');
      assert.equal(await page.evaluate(() => document.activeElement.id), 'featured', 'the skip link moves the focus to the equations');
      await page.screenshot({ path: path.join(SHOTS, 'laptop-planar2r.png') });
    });

    await t.test('planar 2R: a slider changes #live-tau, equal to symdyn eval (rest, then a velocity/acceleration preset)', async () => {
      await page.waitForFunction(() => Number(document.getElementById('live').dataset.evals ?? 0) > 0);
      const before = await liveTexts();
      await setSlider('joint1', 0.7);
      await setSlider('joint2', -1.1);
      const after = await liveTexts();
      assert.notDeepEqual(after, before, '#live-tau changed');
      await compareWithCli('planar2r', 'planar2r-rest');
      const e0 = await evals();
      await page.selectOption('#motion-preset', 'both');
      await page.waitForFunction((b) => Number(document.getElementById('live').dataset.evals ?? 0) > b, e0);
      await page.waitForTimeout(50);
      const s = await compareWithCli('planar2r', 'planar2r-moving');
      assert.deepEqual(s.dq, [1, 1]);
      // keyboard: a focused slider moves with the arrow keys
      const e1 = await evals();
      await page.locator('#sliders input[data-joint="joint2"]').focus();
      await page.keyboard.press('ArrowRight');
      await page.waitForFunction((b) => Number(document.getElementById('live').dataset.evals ?? 0) > b, e1);
      await page.waitForTimeout(50);
      await compareWithCli('planar2r', 'planar2r-keyboard');
      await page.selectOption('#motion-preset', 'rest');
    });

    await t.test('planar 2R H11: the trace has a sin^2 + cos^2 = 1 step, playable', async () => {
      await page.waitForSelector('#trace[data-ready]', { state: 'attached' });
      const ready = await page.locator('#trace').getAttribute('data-ready');
      assert.equal(ready, 'true', `the trace is there (${await page.locator('#trace-note').textContent()})`);
      assert.equal(await page.locator('#trace').getAttribute('data-name'), 'H11');
      const ids = await page.locator('#trace li').evaluateAll((ls) => ls.map((l) => l.dataset.identity));
      assert.ok(ids.includes('sin^2 + cos^2 = 1'), `a sin^2 + cos^2 = 1 step: ${ids}`);
      assert.ok((await page.locator('#trace li .katex').count()) > 0, 'addends typeset');
      assert.match(await page.locator('#trace-counts').textContent(), /sin² \+ cos² = 1/);
      // H(q) and h_G(q) shown as matrices, their reduced entries written out once the model is reduced
      await page.waitForSelector('#matrices[data-written="entries"] .katex', { state: 'attached' });
      assert.match(await page.locator('#matrices .katex-mathml annotation').first().textContent(), /bmatrix/);
      await page.locator('#trace-next').click();
      assert.equal(await page.locator('#trace li.current').count(), 1, 'one current step');
    });

    await t.test('hostile names: text in the 3D labels, sliders and trace', async () => {
      const seq = await page.evaluate(() => document.body.dataset.seq);
      await page.setInputFiles('#file-input', HOSTILE);
      await page.waitForFunction((s) => document.body.dataset.seq !== s && document.body.dataset.state === 'ready', seq);
      const dofs = await page.evaluate(() => [...document.querySelectorAll('#dof-names .dof')].map((d) => d.textContent.replace(/^q\d+ = /, '')));
      const sliders = await page.locator('#sliders input[type=range][data-joint]').evaluateAll((is) => is.map((i) => i.dataset.joint));
      assert.deepEqual(sliders, dofs, 'a slider per DOF, named by the joint');
      const labels = await page.locator('#sliders .joint-name').allTextContents();
      assert.deepEqual(labels, dofs, 'slider labels are the names as text');
      await page.waitForSelector('#view3d[data-ready="true"]');
      await page.locator('#frames').check();
      const l3 = await page.locator('#view3d .label3d.joint').allTextContents();
      for (const n of dofs) assert.ok(l3.includes(n), `3D label ${JSON.stringify(n)} as text`);
      await page.waitForFunction(() => Number(document.getElementById('live').dataset.evals ?? 0) > 0);
      await setSlider(dofs[1], 0.5);
      await page.waitForSelector('#trace[data-ready]', { state: 'attached' });
      assert.equal(await page.locator('main img, main script, #trace img, #view3d img').count(), 0, 'no element injected');
      assert.equal(await page.evaluate(() => window.__pwned), undefined);
      await page.screenshot({ path: path.join(SHOTS, 'laptop-hostile-frames.png') });
      await page.locator('#frames').uncheck();
    });

    await t.test('panda_arm: slider -> numbers within a frame; equal to symdyn eval', async () => {
      const seq = await page.evaluate(() => document.body.dataset.seq);
      await page.setInputFiles('#file-input', PANDA);
      await page.waitForFunction((s) => document.body.dataset.seq !== s && document.body.dataset.state === 'ready', seq);
      await page.waitForFunction(() => Number(document.getElementById('live').dataset.evals ?? 0) > 0);
      // small robot: the live model in the page (generated when idle); big ones use the eval worker
      await page.waitForSelector('#live[data-where="page"]', { state: 'attached' });
      report.pandaPageGenerateMs = await page.evaluate(() => {
        const m = window.symdynTimings.marks.filter((x) => x.name === 'page: live model generated').at(-1);
        return m ? m.end - m.start : null;
      });
      const joint = await page.locator('#sliders input[type=range][data-joint]').nth(1).getAttribute('data-joint');
      await page.evaluate(() => (window.symdynTimings.live.length = 0));
      // a drag: 40 moves, one per animation frame
      await page.locator(`#sliders input[data-joint="${joint}"]`).evaluate(async (input) => {
        const lo = Number(input.min);
        const hi = Number(input.max);
        for (let k = 0; k < 40; k++) {
          input.value = String(lo + ((hi - lo) * k) / 39);
          input.dispatchEvent(new Event('input', { bubbles: true }));
          await new Promise((r) => requestAnimationFrame(r));
        }
      });
      await page.waitForTimeout(200);
      const lat = (await page.evaluate(() => window.symdynTimings.live.map((x) => x.ms))).sort((a, b) => a - b);
      report.pandaLatency = { n: lat.length, median: lat[lat.length >> 1], p90: lat[Math.floor(lat.length * 0.9)], max: lat.at(-1) };
      assert.ok(lat.length >= 10, `numbers updated while dragging (${lat.length} updates for 40 moves)`);
      await compareWithCli(PANDA, 'panda');
    });

    await t.test('G1 (29 DOF): live numbers from the eval worker, equal to symdyn eval (graph)', async () => {
      const seq = await page.evaluate(() => document.body.dataset.seq);
      await page.setInputFiles('#file-input', G1);
      await page.waitForFunction((s) => document.body.dataset.seq !== s && document.body.dataset.state === 'ready', seq);
      assert.equal(await page.locator('#sliders input[type=range][data-joint]').count(), 29);
      await page.waitForFunction(() => Number(document.getElementById('live').dataset.evals ?? 0) > 0);
      assert.equal(await page.locator('#live').getAttribute('data-where'), 'worker');
      const joints = await page.locator('#sliders input[type=range][data-joint]').evaluateAll((is) => is.map((i) => i.dataset.joint));
      await setSlider(joints[3], 0.4);
      await setSlider(joints[15], -0.3);
      await page.selectOption('#motion-preset', 'both');
      await page.waitForTimeout(300);
      await compareWithCli(G1, 'g1', ['--from', 'graph']);
      await page.selectOption('#motion-preset', 'rest');
    });

    await t.test('PUMA 560: the first equation at load; P1 reduced wraps inside its container', async () => {
      await page.goto('about:blank');
      report.firstEquationPuma = await firstEquation(`${server.url}#robot=puma560`);
      assert.equal(await page.locator('#robot-select').inputValue(), 'puma560');
      const d = page.locator('#expr-list details.expr[data-name="P1"]');
      await d.scrollIntoViewIfNeeded();
      const t0 = Date.now();
      await d.locator('summary').click();
      await d.locator('.after .tex-flow').waitFor({ timeout: Math.min(LOAD_TIMEOUT, 120000) });
      await page.waitForFunction(() => {
        const f = document.querySelector('#expr-list details.expr[data-name="P1"] .after .tex-flow');
        return f && f.querySelectorAll('.tex-addend').length === Number(f.dataset.addends);
      }, null, { timeout: Math.min(LOAD_TIMEOUT, 120000) });
      report.pumaP1ReducedMs = Date.now() - t0;
      const o = await d.locator('.after .tex').evaluate((box) => {
        const r = box.getBoundingClientRect();
        const bad = [...box.querySelectorAll('.tex-addend')].filter((a) => a.getBoundingClientRect().right > r.right + 1);
        return { addends: box.querySelectorAll('.tex-addend').length, bad: bad.length, scroll: box.scrollWidth - box.clientWidth };
      });
      assert.ok(o.addends > 10, `P1 reduced rendered (${o.addends} addends)`);
      assert.equal(o.bad, 0, `no addend overflows its container (${o.bad} of ${o.addends})`);
      assert.ok(o.scroll <= 1, `the container has no horizontal overflow (${o.scroll} px)`);
      // coefficients at 6 significant digits by default
      const text = await d.locator('.after .tex-flow .katex-mathml annotation').allTextContents();
      const sig = (m) => m.replace('.', '').replace(/^0+/, '').length;
      const long = (text.join(' ').match(/\d+\.\d+/g) ?? []).filter((m) => sig(m) > 6);
      assert.equal(long.length, 0, `6 significant digits: ${long.slice(0, 3)}`);
      // the developed form (thousands of addends) is typeset on request, its LaTeX fetched then
      const btn = d.locator('.before button.render-developed');
      const developed = Number(/Render the (\d+) developed addends/.exec(await btn.textContent())?.[1]);
      assert.ok(developed > 3000, `P1's developed form is offered on request (${developed} addends)`);
      await btn.click();
      await d.locator(`.before .tex-flow[data-addends="${developed}"] .tex-addend`).first().waitFor({ timeout: Math.min(LOAD_TIMEOUT, 120000) });
      report.hashAfterOpen = await page.evaluate(() => location.hash);
      assert.match(report.hashAfterOpen, /expr=P1/, 'the open expression is in the URL hash');
      await page.screenshot({ path: path.join(SHOTS, 'laptop-puma560-p1.png') });
      // the mode switch keeps the place: the scroll position and P1 open
      const y0 = await page.evaluate(() => window.scrollY);
      const seq = await page.evaluate(() => document.body.dataset.seq);
      // switched without scrolling the page to the radio button (a sticky toolbar, the keyboard)
      await page.evaluate(() => {
        const r = document.querySelector('input[name=mode][value=symbolic]');
        r.checked = true;
        r.dispatchEvent(new Event('change', { bubbles: true }));
      });
      await page.waitForFunction((s) => document.body.dataset.seq !== s && document.body.dataset.state === 'ready', seq);
      assert.ok(await page.locator('#expr-list details.expr[data-name="P1"]').evaluate((x) => x.open), 'P1 still open');
      const y1 = await page.evaluate(() => window.scrollY);
      assert.ok(Math.abs(y1 - y0) < 200, `scroll kept: ${y0} -> ${y1}`);
      assert.match(await page.evaluate(() => location.hash), /mode=symbolic/);
    });

    await t.test('a link edited on the open page: the URL hash picks robot, mode and expression', async () => {
      await page.evaluate(() => (location.hash = '#robot=planar2r&mode=numeric&expr=H12'));
      await page.waitForFunction(() => document.getElementById('robot-name').textContent === 'planar2r' && document.body.dataset.state === 'ready');
      await page.waitForSelector('#featured-tex[data-name="H12"][data-rendered="true"] .katex');
      assert.equal(await page.locator('input[name=mode]:checked').getAttribute('value'), 'numeric');
      await page.waitForSelector('#trace[data-name="H12"][data-ready]', { state: 'attached' });
    });

    await t.test('phone, 390 x 844: no horizontal scroll, the first equation on the first screen', async () => {
      const phone = await browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 2, isMobile: true, hasTouch: true });
      const p = await phone.newPage();
      p.on('pageerror', (e) => pageErrors.push(`phone: ${e.message}`));
      await p.goto(server.url);
      await p.waitForSelector('#featured-tex[data-rendered="true"] .katex', { timeout: Math.min(LOAD_TIMEOUT, 120000) });
      await p.waitForSelector('body[data-first-rendered="true"]', { timeout: Math.min(LOAD_TIMEOUT, 120000) });
      await p.waitForSelector('#view3d[data-ready="true"]', { timeout: Math.min(LOAD_TIMEOUT, 120000) });
      await p.waitForTimeout(300);
      const w = await p.evaluate(() => ({ scroll: document.documentElement.scrollWidth, client: document.documentElement.clientWidth, body: document.body.scrollWidth }));
      assert.ok(w.scroll <= 390 && w.body <= 390, `no horizontal scroll at 390 px: ${JSON.stringify(w)}`);
      const box = await p.locator('#featured-tex').boundingBox();
      report.phoneFirstEquationBottom = box.y + box.height;
      assert.ok(box.y + box.height <= 844, `the first equation on the first phone screen (bottom ${Math.round(box.y + box.height)} px)`);
      await p.screenshot({ path: path.join(SHOTS, 'phone-planar2r.png') });
      await p.screenshot({ path: path.join(SHOTS, 'phone-planar2r-full.png'), fullPage: true });
      await phone.close();
    });

    assert.deepEqual(pageErrors, [], 'no uncaught page errors');
  } finally {
    await browser.close();
    await server.close();
    const L = report.pandaLatency;
    const rows = [['measurement', 'value', 'target'],
      ['page load -> first equation painted, planar 2R (page / wall)', `${ms(report.firstEquationPlanar2r?.pageMs)} / ${ms(report.firstEquationPlanar2r?.wallMs)}`, 'first screen'],
      ['page load -> first equation painted, PUMA 560 (page / wall)', `${ms(report.firstEquationPuma?.pageMs)} / ${ms(report.firstEquationPuma?.wallMs)}`, 'first screen'],
      ['slider -> numbers, panda_arm (median / p90 / max)', L ? `${L.median?.toFixed(1)} / ${L.p90?.toFixed(1)} / ${L.max?.toFixed(1)} ms (${L.n} updates)` : '—', '< 16 ms'],
      ['PUMA P1 reduced rendered (click -> every addend)', ms(report.pumaP1ReducedMs), ''],
      ['panda_arm live model generated in the page (once, when idle)', ms(report.pandaPageGenerateMs), ''],
    ];
    const text = table(rows);
    console.log(text);
    t.diagnostic(text);
    writeFileSync(path.join(OUT, 'e2e-classroom-timings.json'), JSON.stringify(report, null, 2) + '\n');
  }
});
