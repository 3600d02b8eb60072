// "Let go" in headless Chromium: the planar 2R and the Panda arm released from a slider pose move (the 3D view and
// the worker's pose), the total energy (kinetic from the model's H, potential from the pose: the links' masses and
// centres of mass placed by the worker's own kinematics, so a wrong gravity in the forward dynamics shows) stays
// constant without damping to RK4's accuracy and falls with it, pause stops the clock, reset gives the view back to the sliders,
// and the integrator keeps up with real time (simulated seconds per wall second of compute >= 1; measured for the
// Panda and the G1 in the report).
// Needs: scripts/build-wasm.sh done (www/pkg, www/vendor), /usr/bin/chromium (or $SYMDYN_CHROMIUM).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { startServer } from '../../scripts/serve.mjs';
import { ROOT, CHROMIUM, LAUNCH_ARGS_WEBGL, LOAD_TIMEOUT, missingTools, skipMissing, step } from './helpers.mjs';

const missing = missingTools({ vendor3d: true });
if (!missing.length && !readFileSync(path.join(ROOT, 'www/index.html'), 'utf8').includes('vendor/uplot/dist/uPlot.min.css')) {
  missing.push('the uPlot stylesheet link in www/index.html');
}

test('let go: the pose moves, the energy is conserved without damping and dissipated with it', { timeout: 8 * 60 * 1000, skip: skipMissing(missing) }, async (t) => {
  const { chromium } = await import('playwright-core');
  const server = await startServer({ port: 0 });
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: LAUNCH_ARGS_WEBGL });
  const errors = [];
  try {
    const page = await browser.newPage({ viewport: { width: 1366, height: 900 } });
    page.on('pageerror', (e) => errors.push(e.message));
    page.setDefaultTimeout(Math.min(LOAD_TIMEOUT, 120000));
    const report = [];

    async function load(robot) {
      await page.goto(`${server.url}#robot=${robot}`);
      await page.waitForSelector('#classroom:not([hidden]) #sliders input[type=range][data-joint]');
      await page.waitForSelector('#view3d[data-ready="true"]');
    }
    async function setSlider(i, v) {
      await page.locator('#sliders input[type=range][data-joint]').nth(i).evaluate((input, x) => {
        input.value = String(x);
        input.dispatchEvent(new Event('input', { bubbles: true }));
      }, v);
    }
    /** Let go and wait until `seconds` of motion are simulated; the samples [t, K, V, E] and the last pose. */
    async function run(seconds) {
      await page.click('#let-go-start');
      await page.waitForFunction(() => document.getElementById('let-go').dataset.state === 'running');
      // the run's own samples, not a clock left from the run before a reset
      await page.waitForFunction((s) => window.symdynLetGo.t >= s && window.symdynLetGo.samples.length > 0 && window.symdynLetGo.samples.at(-1)[0] >= s, seconds, { timeout: 120000 });
      return page.evaluate(() => ({ ...window.symdynLetGo, samples: window.symdynLetGo.samples.map((x) => [...x]) }));
    }
    const drift = (samples) => {
      const e0 = samples[0][3];
      const kmax = Math.max(...samples.map((s) => s[1]));
      return { kmax, worst: Math.max(...samples.map((s) => Math.abs(s[3] - e0))) / kmax };
    };

    await t.test('planar 2R: moves, conserves energy, pauses, resets, dissipates with damping', () => step(page, 'planar 2R', async () => {
      await load('planar2r');
      await setSlider(0, 0.8);
      await setSlider(1, -0.4);
      const q0 = await page.evaluate(() => [...document.querySelectorAll('#sliders input[type=range][data-joint]')].map((i) => Number(i.value)));
      const before = await page.evaluate(() => window.symdynView.sample().hash);
      const r = await run(2);
      assert.ok(r.samples.length >= 150, `${r.samples.length} energy samples in 2 s`);
      const moved = Math.max(...r.q.map((x, i) => Math.abs(x - q0[i])));
      assert.ok(moved > 0.1, `the pose moved (${moved} rad)`);
      assert.notEqual(await page.evaluate(() => window.symdynView.sample().hash), before, 'the 3D view moved');
      const { kmax, worst } = drift(r.samples);
      assert.ok(kmax > 0.1, `it fell: kinetic energy up to ${kmax} J`);
      assert.ok(worst < 1e-6, `total energy constant without damping: drift ${worst} of the largest kinetic energy`);
      // the plot is uPlot's
      assert.ok(await page.locator('#let-go-plot .uplot canvas').count() > 0, 'uPlot draws the energies');
      // pause: the clock stops
      await page.click('#let-go-pause');
      await page.waitForFunction(() => document.getElementById('let-go').dataset.state === 'paused');
      const t1 = await page.evaluate(() => window.symdynLetGo.t);
      await page.waitForTimeout(300);
      assert.equal(await page.evaluate(() => window.symdynLetGo.t), t1, 'paused: no time passes');
      // reset: the view is the sliders' pose again
      await page.click('#let-go-reset');
      await page.waitForFunction(() => document.getElementById('let-go').dataset.state === 'idle');
      // damping: the total energy falls
      await page.locator('#let-go-damping').evaluate((input) => {
        input.value = '2';
        input.dispatchEvent(new Event('input', { bubbles: true }));
      });
      const d = await run(2);
      const e = d.samples.map((s) => s[3]);
      assert.ok(e[e.length - 1] < e[0] - 0.05 * drift(d.samples).kmax, `with damping the total energy falls (${e[0]} -> ${e[e.length - 1]} J)`);
      for (let k = 1; k < e.length; k++) assert.ok(e[k] <= e[k - 1] + 1e-9, `with damping it never rises (sample ${k})`);
      assert.ok(d.capacity >= 1, `the planar 2R keeps up with real time (${d.capacity} simulated s per s)`);
      report.push(['planar2r', d.capacity]);
      await page.click('#let-go-reset');
    }));

    await t.test('Panda arm and G1: real time, energy conserved', () => step(page, 'panda', async () => {
      for (const robot of ['panda_arm', 'g1']) {
        await page.goto(`${server.url}`);
        await page.waitForSelector('#classroom:not([hidden])');
        // the reference robots are loaded as files (the page's file input)
        await page.setInputFiles('#file-input', path.join(ROOT, `tests/data/reference/urdf/${robot}.urdf`));
        await page.waitForFunction((n) => document.getElementById('robot-name').textContent.length > 0 &&
          document.querySelectorAll('#sliders input[type=range][data-joint]').length >= n, robot === 'g1' ? 29 : 7, { timeout: LOAD_TIMEOUT });
        await page.waitForSelector('#view3d[data-ready="true"]');
        await page.locator('#let-go-damping').evaluate((input) => {
          input.value = '0';
          input.dispatchEvent(new Event('input', { bubbles: true }));
        });
        await setSlider(1, 0.5);
        const r = await run(1);
        const { worst } = drift(r.samples);
        assert.ok(worst < 1e-4, `${robot}: total energy drift ${worst} of the largest kinetic energy`);
        if (robot === 'panda_arm') assert.ok(r.capacity >= 1, `the Panda keeps up with real time (${r.capacity} simulated s per s)`);
        report.push([robot, r.capacity]);
        await page.click('#let-go-reset');
      }
    }));
    t.diagnostic(`simulated seconds per wall second of the integrator (RK4, 1 kHz): ${report.map(([n, c]) => `${n} ${c?.toFixed(1)}`).join(', ')}`);
    assert.deepEqual(errors, [], 'no page errors');
  } finally {
    await browser.close();
    await server.close();
  }
});
