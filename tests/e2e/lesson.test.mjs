// End-to-end test of the classroom page's second round (numbers a student can trust, the state of the page,
// URDF errors, what a .tex says) in headless Chromium (WebGL through SwiftShader), at 1366 x 768:
//   - live values at the chosen digits, and a value that is zero to the model's precision shown as 0: the
//     planar 2R straight up (q1 = pi/2: the arm along gravity, h_G = 0 by hand), the PUMA 560 at rest (joint 1
//     vertical: tau1 = 0 by hand), the Panda's live H(q) (no rounding residue shown);
//   - a new robot resets the trace and the featured box (PUMA H11 traced, then Solo-12 uploaded);
//   - the status line counts joints, DOF, driven and passive joints;
//   - an empty file, a PNG renamed .urdf and a truncated URDF each get their own message;
//   - the base parameters, the glossary and the closed chain's .tex.
// Needs: scripts/build-wasm.sh done (www/pkg, www/vendor), target/release/symdyn, /usr/bin/chromium.
// Run: node --test tests/e2e/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import path from 'node:path';
import { startServer } from '../../scripts/serve.mjs';
import { ROOT, OUT, CHROMIUM, LAUNCH_ARGS_WEBGL, LOAD_TIMEOUT, STEP_TIMEOUT, missingTools, skipMissing, step, pageHelpers } from './helpers.mjs';

const WORK = path.join(OUT, 'e2e-lesson');
const CLI = path.join(ROOT, 'target/release/symdyn');
const PANDA = path.join(ROOT, 'tests/data/reference/urdf/panda_arm.urdf');
const SOLO = path.join(ROOT, 'tests/data/reference/urdf/solo12.urdf');
const G1 = path.join(ROOT, 'tests/data/reference/urdf/g1.urdf');
const FOURBAR = path.join(ROOT, 'tests/data/loops/fourbar.urdf');
const PLANAR = path.join(ROOT, 'robots/planar2r.urdf');

const missing = missingTools({ vendor3d: true });
if (!existsSync(CLI)) missing.push('target/release/symdyn (cargo build --release)');
for (const f of [PANDA, SOLO, G1, FOURBAR]) if (!existsSync(f)) missing.push(path.relative(ROOT, f));

/** `symdyn eval ROBOT --state` at a state. */
function cliEval(robot, state, name) {
  const file = path.join(WORK, `${name}.state.json`);
  writeFileSync(file, JSON.stringify(state));
  return JSON.parse(execFileSync(CLI, ['eval', robot, '--state', file], { encoding: 'utf8', maxBuffer: 64 << 20 }));
}

test('lesson page: numbers, state, status, errors, words', { timeout: 12 * 60 * 1000, skip: skipMissing(missing) }, async (t) => {
  const { chromium } = await import('playwright-core');
  mkdirSync(WORK, { recursive: true });
  const server = await startServer({ port: 0 });
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: LAUNCH_ARGS_WEBGL });
  const pageErrors = [];
  try {
    const context = await browser.newContext({ viewport: { width: 1366, height: 768 }, acceptDownloads: true });
    const page = await context.newPage();
    page.on('pageerror', (e) => pageErrors.push(e.message));
    page.setDefaultTimeout(STEP_TIMEOUT);
    const h = pageHelpers(page);
    await page.goto(server.url);
    await page.waitForSelector('body[data-first-rendered="true"]', { timeout: LOAD_TIMEOUT });
    await page.waitForFunction(() => document.getElementById('live').dataset.state != null);

    await t.test('planar 2R straight up: tau and h_G are 0, against a scale of at least the horizontal torque', () => step(page, '2R up', async () => {
      await h.setSlider('joint1', Math.PI / 2);
      await h.setSlider('joint2', 0);
      const r = await h.live();
      assert.ok(Math.abs(r.state.q[0] - Math.PI / 2) < 1e-12 && r.state.q[1] === 0, `straight up: ${r.state.q}`);
      // by hand: g (m1 l1/2 + m2 (l1 + l2/2)) = 9.81 (1.2 * 0.25 + 0.8 * 0.7) = 8.4366 N m horizontal; 0 straight up
      for (const k of ['tau', 'g']) {
        for (const [i, x] of r[k].entries()) {
          assert.equal(x.text, '0', `${k}${i + 1} straight up reads 0 (value ${x.value}, scale ${x.scale})`);
          assert.ok(Math.abs(x.value) <= 1e-11 * x.scale, `${k}${i + 1}: ${x.value} is rounding against ${x.scale}`);
        }
      }
      assert.ok(r.g[0].scale >= 8.4366 * (1 - 1e-9), `the scale of hG1 (${r.g[0].scale}) is at least the horizontal arm's torque`);
    }));

    await t.test('planar 2R at a general pose: 6 significant digits, then 4, each the CLI value rounded', () => step(page, '2R digits', async () => {
      await h.setSlider('joint1', 0.7);
      await h.setSlider('joint2', -1.1);
      const r = await h.live();
      const ref = cliEval('planar2r', r.state, 'planar2r-digits');
      const round = (x, d) => String(Number(x.toPrecision(d)));
      assert.deepEqual(r.tau.map((x) => x.text), ref.tau.map((x) => round(x, 6)), 'tau at 6 significant digits');
      assert.deepEqual(r.g.map((x) => x.text), ref.g.map((x) => round(x, 6)));
      // one line each (no wrapped number)
      const lines = await page.evaluate(() => [...document.querySelectorAll('#live-tau [data-joint], #live-hg [data-joint]')].map((e) => {
        const range = document.createRange();
        range.selectNodeContents(e);
        return new Set([...range.getClientRects()].map((b) => Math.round(b.top))).size;
      }));
      assert.ok(lines.every((n) => n === 1), `every live number on one line: ${lines}`);
      await page.selectOption('#digits', '4');
      const r4 = await h.live();
      assert.deepEqual(r4.tau.map((x) => x.text), ref.tau.map((x) => round(x, 4)), 'tau at 4 significant digits');
      assert.deepEqual(r4.H.map((x) => x.text), ref.M.flat().map((x) => round(x, 4)), 'H(q) at 4 significant digits');
      await page.selectOption('#digits', '6');
    }));

    await t.test('PUMA 560 at rest: tau1 = 0 (joint 1 is vertical)', () => step(page, 'PUMA rest', async () => {
      await h.bundled('puma560');
      const r = await h.live();
      assert.ok(r.state.q.every((x) => x === 0) && r.state.dq.every((x) => x === 0), 'the zero pose at rest');
      const ref = cliEval('puma560', r.state, 'puma-rest');
      assert.ok(Math.abs(ref.tau[0]) < 1e-12, `symdyn eval: tau1 ${ref.tau[0]} is rounding`);
      assert.equal(r.tau[0].text, '0', `tau1 reads 0 (value ${r.tau[0].value})`);
      assert.equal(r.g[0].text, '0');
      // the others: the CLI's at 6 digits (or 0 where they are rounding too)
      for (let i = 1; i < 6; i++) {
        const want = Math.abs(ref.tau[i]) <= 1e-11 * r.tau[i].scale ? '0' : String(Number(ref.tau[i].toPrecision(6)));
        assert.equal(r.tau[i].text, want, `tau${i + 1}`);
      }
    }));

    await t.test('a new robot resets the trace: PUMA H11 traced, then Solo-12 uploaded', () => step(page, 'stale trace', async () => {
      await page.waitForSelector('#trace[data-ready="true"][data-name="H11"]', { state: 'attached', timeout: LOAD_TIMEOUT });
      const steps = Number(await page.locator('#trace').getAttribute('data-steps'));
      assert.ok(steps > 1, `the PUMA's H11 has a trace (${steps} steps)`);
      assert.equal(await page.locator('#trace-pos').textContent(), `${steps} steps (all shown)`);
      await page.locator('#trace-next').click();
      assert.equal(await page.locator('#trace-pos').textContent(), `step 1 of ${steps}`);
      await h.upload(SOLO);
      assert.equal(await page.locator('#robot-name').textContent(), 'solo');
      const s = await page.evaluate(() => ({
        controlsHidden: document.getElementById('trace-controls').hidden,
        pos: document.getElementById('trace-pos').textContent,
        items: document.querySelectorAll('#trace li').length,
        counts: document.getElementById('trace-counts').textContent,
        title: document.getElementById('featured-title').textContent,
        featured: document.getElementById('featured-tex').textContent,
      }));
      assert.equal(s.controlsHidden, true, 'no player without a trace');
      assert.equal(s.pos, '', 'no "249 steps" left');
      assert.equal(s.items, 0, 'no steps of the PUMA');
      assert.equal(s.counts, '');
      assert.doesNotMatch(s.title, /puma/i, `the featured title is not the PUMA's: ${s.title}`);
      assert.equal(s.featured, '', 'no PUMA equation in the featured box');
      const sliders = await page.locator('#sliders input[type=range][data-joint]').count();
      assert.equal(sliders, 12, 'the Solo-12 sliders');
    }));

    await t.test('the status line: joints, DOF, driven and passive', () => step(page, 'status', async () => {
      assert.match(await page.locator('#status').textContent(), /^Loaded solo \(12 joints, 12 DOF\) in /);
      await h.upload(FOURBAR);
      assert.match(await page.locator('#status').textContent(), /^Loaded fourbar \(3 joints, 1 DOF: 1 driven, 2 passive\)[ ;]/);
    }));

    await t.test("the four-bar's .tex: B sigma in the headline, the driven and passive joints", () => step(page, 'fourbar tex', async () => {
      const [dl] = await Promise.all([page.waitForEvent('download'), page.locator('#downloads button[data-target="latex"]').click()]);
      const tex = readFileSync(await dl.path(), 'utf8');
      assert.ok(tex.includes('+ B(q)\\,\\sigma$'), 'the headline has + B sigma');
      assert.ok(tex.includes('\\texttt{crank} (revolute, driven)'), 'crank driven');
      assert.ok(tex.includes('\\texttt{coupler} (revolute, passive)') && tex.includes('\\texttt{rocker} (revolute, passive)'));
    }));

    await t.test('glossary: B, sigma, driven, passive', () => step(page, 'glossary', async () => {
      const terms = await page.locator('#glossary dt').allTextContents();
      for (const want of ['driven, passive', 'σ', 'B(q), Bij']) assert.ok(terms.includes(want), `glossary has ${want}: ${terms}`);
    }));

    await t.test('URDF errors: empty file, not XML (binary), XML ending early at line N', () => step(page, 'errors', async () => {
      const empty = path.join(WORK, 'empty.urdf');
      writeFileSync(empty, '');
      const png = path.join(WORK, 'picture.urdf');
      writeFileSync(png, Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 0x0d, 0x49, 0x48, 0x44, 0x52]));
      const lines = readFileSync(PLANAR, 'utf8').split('\n');
      const n = 1 + lines.findIndex((l) => l.includes('</link>'));
      const cut = path.join(WORK, 'cut.urdf');
      writeFileSync(cut, lines.slice(0, n).join('\n'));
      for (const [file, want] of [[empty, 'malformed URDF: the file is empty'], [png, 'malformed URDF: not XML: the file is binary'], [cut, `malformed URDF: the XML ends early at line ${n}`]]) {
        await h.upload(file, { expectError: true });
        const msg = await page.locator('#error').textContent();
        assert.ok(msg.includes(want), `${path.basename(file)}: ${msg}`);
        assert.doesNotMatch(msg, /No elements found/);
      }
    }));

    await t.test('base parameters: no "X = X = value" rows', () => step(page, 'base parameters', async () => {
      await h.bundled('planar2r');
      await page.waitForSelector('#identification[data-ready="true"]', { state: 'attached', timeout: LOAD_TIMEOUT });
      const rows = await page.locator('#base-params li').allTextContents();
      assert.ok(rows.length > 0);
      for (const r of rows) assert.doesNotMatch(r, /^(\w+) = \1\b/, `row ${r}`);
      assert.ok(rows.some((r) => /^MY1 = 0$/.test(r)), `MY1 reads "MY1 = 0": ${rows}`);
    }));

    await t.test("Panda: the live H(q) shows no rounding residue, the G1's .tex no CLI flag", () => step(page, 'Panda H', async () => {
      await h.upload(PANDA);
      const r = await h.live();
      const n = Math.sqrt(r.H.length);
      assert.equal(n, 7);
      for (const [k, x] of r.H.entries()) {
        const i = Math.floor(k / n);
        const j = k % n;
        const bound = Math.sqrt(Math.abs(r.H[i * n + i].value * r.H[j * n + j].value));
        if (Math.abs(x.value) <= 1e-11 * bound) assert.equal(x.text, '0', `H${i + 1}${j + 1} = ${x.value} is rounding`);
        else assert.equal(x.text, String(Number(x.value.toPrecision(6))), `H${i + 1}${j + 1}`);
        assert.doesNotMatch(x.text, /e-1\d/, `H${i + 1}${j + 1} text ${x.text}`);
      }
      await h.upload(G1);
      await page.waitForFunction(() => !document.querySelector('#downloads button[data-target="latex"]')?.disabled, null, { timeout: LOAD_TIMEOUT });
      const [dl] = await Promise.all([page.waitForEvent('download', { timeout: LOAD_TIMEOUT }), page.locator('#downloads button[data-target="latex"]').click()]);
      const tex = readFileSync(await dl.path(), 'utf8');
      assert.doesNotMatch(tex, /--max-addends/, 'no CLI flag in a .tex made on the page');
    }));

    assert.deepEqual(pageErrors, []);
  } finally {
    await browser.close();
    await server.close();
  }
});
