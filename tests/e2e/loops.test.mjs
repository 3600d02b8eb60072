// End-to-end test of closed chains on the page. Issue 11, item 6: uploading the four-bar lists its loop, the
// constraint rows kept and dropped, the driven and passive joints, and B's expressions in the expression list.
// Issue 12, deliverable 1: in the classroom the sliders are the driven joints; moving one completes the pose
// through the wasm model's closed-chain completion, and the passive joints read back from the page, the live
// numbers and the 3D view are that completed pose (checked against `symdyn eval` at the state the page used);
// where the loops cannot close the page says so next to the slider and keeps the last pose that closed.
// Needs: scripts/build-wasm.sh done, target/release/symdyn, /usr/bin/chromium (or $SYMDYN_CHROMIUM).
// Run: node --test tests/e2e/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import path from 'node:path';
import { startServer } from '../../scripts/serve.mjs';
import { ROOT, OUT, CHROMIUM, LAUNCH_ARGS, LAUNCH_ARGS_WEBGL, LOAD_TIMEOUT, missingTools, skipMissing, relClose } from './helpers.mjs';

const missing = missingTools();
const CLI = path.join(ROOT, 'target/release/symdyn');
const WORK = path.join(OUT, 'e2e-loops');
const missing3d = missingTools({ vendor3d: true });
if (!existsSync(CLI)) missing3d.push('target/release/symdyn (cargo build --release)');
const LOOPS = (name) => path.join(ROOT, 'tests/data/loops', `${name}.urdf`);

test('closed chain: the page lists the loops and B', { timeout: 5 * 60 * 1000, skip: skipMissing(missing) }, async () => {
  const { chromium } = await import('playwright-core');
  const server = await startServer({ port: 0 });
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: LAUNCH_ARGS });
  const pageErrors = [];
  try {
    const page = await browser.newPage();
    page.on('pageerror', (e) => pageErrors.push(e.message));
    page.setDefaultTimeout(LOAD_TIMEOUT);
    await page.goto(server.url);
    await page.waitForSelector('body[data-first-rendered="true"]', { timeout: LOAD_TIMEOUT });
    await page.setInputFiles('#file-input', path.join(ROOT, 'tests/data/loops/fourbar.urdf'));
    await page.waitForFunction(() => document.getElementById('robot-name').textContent === 'fourbar' &&
      !document.getElementById('loops').hidden, null, { timeout: LOAD_TIMEOUT });
    const text = await page.textContent('#loops');
    assert.match(text, /close: revolute loop joining coupler_tip and rocker/);
    assert.match(text, /constraint rows: close\.x, close\.z/);
    assert.match(text, /dropped: close\.y, close\.u, close\.v/);
    assert.match(text, /driven: crank; passive: coupler, rocker/);
    // B's expressions are listed with the others
    await page.waitForFunction(() => document.body.textContent.includes('B11') || document.body.textContent.includes('B_{11}'), null, { timeout: LOAD_TIMEOUT });
    // a tree hides it again
    await page.setInputFiles('#file-input', path.join(ROOT, 'tests/data/reference/urdf/ur5.urdf'));
    await page.waitForFunction(() => document.getElementById('robot-name').textContent === 'ur5', null, { timeout: LOAD_TIMEOUT });
    assert.equal(await page.isHidden('#loops'), true);
    assert.deepEqual(pageErrors, []);
  } finally {
    await browser.close();
    await server.close();
  }
});

/** `symdyn eval URDF --state` at the state the page gave Model.eval (#live[data-state]). */
function cliEval(urdf, state, name) {
  mkdirSync(WORK, { recursive: true });
  const file = path.join(WORK, `${name}.state.json`);
  writeFileSync(file, JSON.stringify(state));
  return JSON.parse(execFileSync(CLI, ['eval', urdf, '--state', file], { encoding: 'utf8', maxBuffer: 64 << 20 }));
}

test('closed chains in the classroom: the driven sliders move the passive joints through the completion', { timeout: 8 * 60 * 1000, skip: skipMissing(missing3d) }, async (t) => {
  const { chromium } = await import('playwright-core');
  const server = await startServer({ port: 0 });
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: LAUNCH_ARGS_WEBGL });
  const pageErrors = [];
  try {
    const page = await browser.newPage({ viewport: { width: 1366, height: 900 } });
    page.on('pageerror', (e) => pageErrors.push(e.message));
    page.setDefaultTimeout(Math.min(LOAD_TIMEOUT, 120000));
    await page.goto(server.url);
    await page.waitForSelector('body[data-first-rendered="true"]', { timeout: LOAD_TIMEOUT });

    const evals = () => page.evaluate(() => Number(document.getElementById('live').dataset.evals ?? 0));
    const read = () => page.evaluate(() => ({
      state: JSON.parse(document.getElementById('live').dataset.state),
      closure: document.getElementById('live').dataset.closure,
      passive: Object.fromEntries([...document.querySelectorAll('#sliders [data-passive-joint]')].map((o) => [o.dataset.passiveJoint, Number(o.dataset.value)])),
      tau: [...document.querySelectorAll('#live-tau [data-joint]')].map((e) => Number(e.dataset.value)),
      g: [...document.querySelectorAll('#live-hg [data-joint]')].map((e) => Number(e.dataset.value)),
      sliders: [...document.querySelectorAll('#sliders input[type=range][data-joint]')].map((i) => i.dataset.joint),
    }));
    async function open(name) {
      const seq = await page.evaluate(() => document.body.dataset.seq);
      await page.setInputFiles('#file-input', LOOPS(name));
      await page.waitForFunction((s) => document.body.dataset.seq !== s && document.body.dataset.state === 'ready', seq);
      assert.equal(await page.textContent('#robot-name'), name);
      await page.waitForFunction(() => document.getElementById('live').dataset.closure === 'ok', null, { timeout: 60000 });
    }
    async function setSlider(joint, value) {
      const before = await evals();
      await page.locator(`#sliders input[type=range][data-joint="${joint}"]`).evaluate((input, v) => {
        input.value = String(v);
        input.dispatchEvent(new Event('input', { bubbles: true }));
      }, value);
      await page.waitForFunction((b) => Number(document.getElementById('live').dataset.evals ?? 0) > b || document.getElementById('live').dataset.closure === 'failed', before);
      await page.waitForTimeout(100);
    }
    /** The page's pose and numbers equal `symdyn eval` at the state the page gave Model.eval. */
    function checkAgainstCli(urdfName, r, label) {
      const ref = cliEval(LOOPS(urdfName), r.state, label);
      const dof = ref.dof_names;
      const passive = dof.filter((n) => !ref.active.includes(n));
      assert.deepEqual(r.sliders, ref.active, `${label}: the sliders are the driven joints`);
      assert.deepEqual(Object.keys(r.passive), passive, `${label}: a read-back per passive joint`);
      const pagePassive = passive.map((n) => r.passive[n]);
      const cliPassive = passive.map((n) => ref.q[dof.indexOf(n)]);
      assert.equal(relClose(pagePassive, cliPassive, 1e-9), null, `${label}: passive joints vs symdyn eval\n page ${pagePassive}\n cli  ${cliPassive}`);
      // (the CLI reads JSON numbers to within an ulp: serde_json without float_roundtrip)
      for (const n of ref.active) assert.ok(Math.abs(r.state.q[dof.indexOf(n)] - ref.q[dof.indexOf(n)]) <= 1e-12, `${label}: driven ${n} as given`);
      assert.equal(relClose(r.tau, ref.tau, 1e-9), null, `${label}: #live-tau vs symdyn eval`);
      assert.equal(relClose(r.g, ref.g, 1e-9), null, `${label}: #live-hg vs symdyn eval`);
      return ref;
    }

    await t.test('four-bar: moving the crank moves coupler and rocker (= symdyn eval), and the picture', async () => {
      await open('fourbar');
      await page.waitForSelector('#view3d[data-ready="true"]');
      await page.waitForFunction(() => Number(document.getElementById('view3d-canvas').dataset.rendered) > 0);
      const r0 = await read();
      checkAgainstCli('fourbar', r0, 'fourbar-start');
      await page.waitForTimeout(100);
      const px0 = await page.evaluate(() => window.symdynView.sample());
      assert.ok(px0.diff > 0.002 * px0.total, `the four-bar is drawn: ${px0.diff} of ${px0.total} pixels`);
      await setSlider('crank', 1.2);
      const r1 = await read();
      assert.equal(r1.closure, 'ok');
      const ref = checkAgainstCli('fourbar', r1, 'fourbar-1.2');
      assert.ok(Math.abs(ref.q[0] - 1.2) < 1e-12);
      for (const n of ['coupler', 'rocker']) assert.ok(Math.abs(r1.passive[n] - r0.passive[n]) > 0.05, `${n} moved: ${r0.passive[n]} -> ${r1.passive[n]}`);
      await page.waitForTimeout(100);
      const px1 = await page.evaluate(() => window.symdynView.sample());
      assert.notEqual(px1.hash, px0.hash, 'the canvas pixels changed');
      // the 3D view draws the closed pose: the loop's two anchors coincide, also past -π (crank at 2.5 rad turns
      // the coupler to about -3.8 rad, outside its URDF limits)
      for (const v of [1.2, 2.5, -2]) {
        await setSlider('crank', v);
        const gap = await page.evaluate(() => {
          const a = window.symdynView.linkPoint('coupler_tip', [0.02, 0, 0]);
          const b = window.symdynView.linkPoint('rocker', [0.25, 0, 0]);
          return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
        });
        assert.ok(gap < 1e-9, `crank ${v}: the loop is closed in the 3D view (anchors ${gap} m apart)`);
        checkAgainstCli('fourbar', await read(), `fourbar-view-${v}`);
      }
      // a velocity preset: the passive rates come from the completion too
      const e0 = await evals();
      await page.selectOption('#motion-preset', 'both');
      await page.waitForFunction((b) => Number(document.getElementById('live').dataset.evals ?? 0) > b, e0);
      await page.waitForTimeout(100);
      const r2 = await read();
      const ref2 = checkAgainstCli('fourbar', r2, 'fourbar-moving');
      assert.ok(ref2.tau[0] !== ref.tau[0], 'the crank torque changed with q̇, q̈');
      await page.selectOption('#motion-preset', 'rest');
    });

    for (const name of ['slider_crank', 'spatial', 'delta']) {
      await t.test(`${name}: assembles, and a driven slider moves it (= symdyn eval)`, async () => {
        await open(name);
        const r0 = await read();
        const ref0 = checkAgainstCli(name, r0, `${name}-start`);
        const j = r0.sliders[0];
        await setSlider(j, ref0.q[ref0.dof_names.indexOf(j)] + 0.1);
        const r1 = await read();
        assert.equal(r1.closure, 'ok', `${name}: ${await page.textContent('#sliders')}`);
        checkAgainstCli(name, r1, `${name}-moved`);
        assert.notDeepEqual(r1.passive, r0.passive, 'the passive joints moved');
      });
    }

    await t.test('spatial: where the loop cannot close the page says so at the slider and keeps the last pose', async () => {
      await open('spatial');
      const r0 = await read();
      await setSlider('a_yaw', 3);
      await page.waitForFunction(() => document.getElementById('live').dataset.closure === 'failed');
      const msg = page.locator('#sliders .closure-msg[data-for-joint="a_yaw"]');
      assert.equal(await msg.isVisible(), true, 'the message is shown next to the slider');
      assert.match(await msg.textContent(), /cannot close at a_yaw = 3\.000 rad \(they stop closing between [-0-9.]+ rad and [-0-9.]+ rad\); showing the last pose that closes/);
      const r1 = await read();
      // the pose on the page is one that closes: the numbers and passive joints still agree with symdyn eval there
      checkAgainstCli('spatial', r1, 'spatial-failed');
      assert.ok(r1.state.q[0] < 3, `the last good pose (a_yaw = ${r1.state.q[0]}) is not the one asked for`);
      assert.ok(r1.state.q[0] >= r0.state.q[0] - 1e-12, 'it lies on the way there');
      // back to a pose that closes: the message goes
      await setSlider('a_yaw', r1.state.q[0] - 0.05);
      await page.waitForFunction(() => document.getElementById('live').dataset.closure === 'ok');
      assert.equal(await msg.isHidden(), true);
      checkAgainstCli('spatial', await read(), 'spatial-back');
    });
    assert.deepEqual(pageErrors, []);
  } finally {
    await browser.close();
    await server.close();
  }
});
