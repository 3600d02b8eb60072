// The page with a floating base: the toggle floats an uploaded Solo-12 (the note says it was modelled fixed),
// six base sliders appear, the live τ starts with the base's wrench (at rest: the robot's weight, m g, the
// masses summed from the URDF text), and turning the base by its roll slider turns that force in the base
// frame (0, m g sin φ, m g cos φ). Headless Chromium through playwright-core.
// Needs: scripts/build-wasm.sh done (www/pkg, www/vendor/katex), /usr/bin/chromium (or $SYMDYN_CHROMIUM).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { startServer } from '../../scripts/serve.mjs';
import { ROOT, CHROMIUM, LAUNCH_ARGS, LOAD_TIMEOUT, missingTools, skipMissing } from './helpers.mjs';

const URDF = path.join(ROOT, 'tests/data/reference/urdf/solo12.urdf');
const missing = missingTools();
const mass = [...readFileSync(URDF, 'utf8').matchAll(/<mass\s+value="([^"]+)"/g)].reduce((s, m) => s + Number(m[1]), 0);

test('floating base: the toggle, the base sliders and the base wrench', { timeout: 10 * 60 * 1000, skip: skipMissing(missing) }, async () => {
  const { chromium } = await import('playwright-core');
  const server = await startServer({ port: 0 });
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: LAUNCH_ARGS });
  const errors = [];
  try {
    const page = await browser.newPage({ viewport: { width: 1366, height: 768 } });
    page.on('pageerror', (e) => errors.push(e.message));
    page.setDefaultTimeout(LOAD_TIMEOUT);
    await page.goto(server.url);
    await page.waitForSelector('body[data-first-rendered="true"]');
    const loaded = async (seq, dof) => page.waitForFunction(([s, n]) => Number(document.body.dataset.seq) > s &&
      document.body.dataset.state === 'ready' && document.querySelectorAll('#live-tau [data-joint]').length === n, [seq, dof]);
    const seq = () => page.evaluate(() => Number(document.body.dataset.seq ?? 0));

    let s = await seq();
    await page.setInputFiles('#file-input', URDF);
    await loaded(s, 12);
    assert.match(await page.textContent('#base-note'), /fixed base.*floating base/s, 'a fixed Solo-12 gets the note');

    s = await seq();
    await page.check('#floating-base');
    await loaded(s, 18);
    assert.match(await page.textContent('#base-note'), /floating base \(free-flyer root\)/);
    const sliders = await page.$$eval('input[type=range][data-joint]', (els) => els.map((e) => e.dataset.joint));
    assert.deepEqual(sliders.slice(0, 6), ['base_x', 'base_y', 'base_z', 'base_roll', 'base_pitch', 'base_yaw']);
    const live = await page.$$eval('#live-tau [data-joint]', (els) => els.map((e) => e.dataset.joint));
    assert.deepEqual(live.slice(0, 6), ['base_vx', 'base_vy', 'base_vz', 'base_wx', 'base_wy', 'base_wz']);
    // Let go refuses a floating base, saying why, and does not start
    await page.click('#let-go-start');
    await page.waitForFunction(() => /floating base/.test(document.getElementById('let-go-status').textContent));
    assert.equal(await page.getAttribute('#let-go', 'data-state'), 'idle', 'no simulation started');

    // at rest (the default preset), level: the base force is the weight, upward
    const tau = async () => {
      await page.waitForFunction(() => document.querySelector('#live-tau [data-joint="base_vz"]')?.dataset.value != null);
      return page.$$eval('#live-tau [data-joint]', (els) => els.slice(0, 3).map((e) => Number(e.dataset.value)));
    };
    const close = (a, b) => Math.abs(a - b) <= 1e-9 * mass * 9.81;
    let f = await tau();
    assert.ok(close(f[0], 0) && close(f[1], 0) && close(f[2], mass * 9.81), `level: ${f} against m g = ${mass * 9.81}`);

    // roll the base by 0.5 rad: gravity turns in the base frame
    const evals = await page.evaluate(() => Number(document.getElementById('live').dataset.evals));
    await page.$eval('input[type=range][data-joint="base_roll"]', (e) => {
      e.value = '0.5';
      e.dispatchEvent(new Event('input', { bubbles: true }));
    });
    await page.waitForFunction((n) => Number(document.getElementById('live').dataset.evals) > n &&
      JSON.parse(document.getElementById('live').dataset.state).q[3] !== 0, evals);
    await page.waitForFunction(() => Math.abs(JSON.parse(document.getElementById('live').dataset.state).q[3] - Math.sin(0.25)) < 1e-12);
    f = await tau();
    const w = mass * 9.81;
    assert.ok(close(f[0], 0) && close(f[1], w * Math.sin(0.5)) && close(f[2], w * Math.cos(0.5)), `rolled: ${f}`);
    assert.deepEqual(errors, [], 'no page errors');
  } finally {
    await browser.close();
    await server.close();
  }
});
