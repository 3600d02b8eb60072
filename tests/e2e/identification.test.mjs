// End-to-end test of identification on the page (issue 15, deliverable 4): the planar 2R that loads first lists
// its base parameters, as many as the hand derivation gives with gravity in its plane (6: ZZ1R = ZZ1 + l1^2 M2,
// MX1R = MX1 + l1 M2, MY1, ZZ2, MX2, MY2 with l1 = 0.5), each as text; the regressor download in C is code
// with `regressor` and `base_regressor` functions whose source and header (both downloaded from the page)
// compile and give Pinocchio's torques as Y theta and Y_b theta_b (tests/data/fixtures/regressor/planar2r.json).
// Needs: scripts/build-wasm.sh done, /usr/bin/chromium (or $SYMDYN_CHROMIUM), gcc.
// Run: node --test tests/e2e/identification.test.mjs
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import path from 'node:path';
import { startServer } from '../../scripts/serve.mjs';
import { ROOT, OUT, CHROMIUM, LAUNCH_ARGS, LOAD_TIMEOUT, STEP_TIMEOUT, missingTools, skipMissing, step } from './helpers.mjs';

const missing = missingTools({ gcc: true });
const WORK = path.join(OUT, 'e2e-identification');
// the hand derivation (tests/identification.rs checks the same formulas on the library)
// a standard parameter that is its own base parameter is listed by its name alone ("MY1", its row "MY1 = 0")
const HAND = ['ZZ1R = ZZ1 + 0.25 M2', 'MX1R = MX1 + 0.5 M2', 'MY1', 'ZZ2', 'MX2', 'MY2'];

// every wait is bounded (the page's load and first render by LOAD_TIMEOUT, each later step by STEP_TIMEOUT), and
// the test's timeout is their sum and a minute for the browser and gcc: a hang fails in its step, with the page's
// state, never by the test's timeout
test('planar 2R: the base parameters listed, the regressor downloaded as C that computes tau', { timeout: 2 * LOAD_TIMEOUT + 3 * STEP_TIMEOUT + 60000, skip: skipMissing(missing) }, async () => {
  const { chromium } = await import('playwright-core');
  const server = await startServer({ port: 0 });
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: LAUNCH_ARGS });
  const pageErrors = [];
  try {
    const page = await browser.newPage({ acceptDownloads: true });
    page.on('pageerror', (e) => pageErrors.push(e.message));
    page.setDefaultTimeout(STEP_TIMEOUT);
    await page.goto(server.url, { timeout: LOAD_TIMEOUT });
    await step(page, 'first render', () => page.waitForSelector('body[data-first-rendered="true"]', { timeout: LOAD_TIMEOUT }));
    assert.equal(await page.textContent('#robot-name'), 'planar2r');
    await step(page, 'base parameters', () => page.waitForSelector('#identification[data-ready="true"], #identification[data-ready="error"]'));
    assert.equal(await page.getAttribute('#identification', 'data-ready'), 'true', await page.textContent('#base-count'));
    const items = await page.$$eval('#base-params li code', (l) => l.map((x) => x.textContent));
    assert.deepEqual(items, HAND);
    assert.match(await page.textContent('#base-count'), /^6 base parameters of 20 standard ones/);
    // set as text: no element inside a definition
    assert.equal(await page.$$eval('#base-params li code *', (l) => l.length), 0);

    mkdirSync(WORK, { recursive: true });
    const fetch = (target) => step(page, `regressor download (${target})`, async () => {
      await page.selectOption('#regressor-lang', target);
      const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#regressor-download')]);
      const file = path.join(WORK, dl.suggestedFilename());
      await dl.saveAs(file);
      return file;
    });
    const c = await fetch('c');
    const h = await fetch('c-header');
    assert.equal(path.basename(c), 'planar2r_regressor.c');
    assert.equal(path.basename(h), 'planar2r_regressor.h');
    const src = readFileSync(c, 'utf8');
    assert.match(src, /void planar2r_regressor\(const double q\[2\], const double dq\[2\], const double ddq\[2\], double Y\[40\]\)/);
    assert.match(src, /void planar2r_base_regressor\(/);
    assert.match(src, /#include "planar2r_regressor\.h"/);

    const fx = JSON.parse(readFileSync(path.join(ROOT, 'tests/data/fixtures/regressor/planar2r.json'), 'utf8'));
    const st = fx.states[0];
    const base = await page.evaluate(() => [...document.querySelectorAll('#base-params li')].map((li) => li.dataset.name));
    assert.equal(base.length, 6);
    // theta_b from the fixture's theta by the hand formulas (ZZ1 + 0.25 M2, MX1 + 0.5 M2, then the kept ones)
    const th = Object.fromEntries(fx.symdyn_param_names.map((n, i) => [n, fx.theta_symdyn[i]]));
    const tb = [th.ZZ1 + 0.25 * th.M2, th.MX1 + 0.5 * th.M2, th.MY1, th.ZZ2, th.MX2, th.MY2];
    const list = (v) => v.map((x) => x.toPrecision(17)).join(', ');
    writeFileSync(path.join(WORK, 'main.c'), `#include <stdio.h>
#include "planar2r_regressor.h"
int main(void) {
  const double q[2] = {${list(st.q)}}, dq[2] = {${list(st.dq)}}, ddq[2] = {${list(st.ddq)}};
  const double th[20] = {${list(fx.theta_symdyn)}}, tb[6] = {${list(tb)}};
  double Y[40], Yb[12];
  planar2r_regressor(q, dq, ddq, Y);
  planar2r_base_regressor(q, dq, ddq, Yb);
  for (int i = 0; i < 2; i++) {
    double t = 0, u = 0;
    for (int j = 0; j < 20; j++) t += Y[i * 20 + j] * th[j];
    for (int j = 0; j < 6; j++) u += Yb[i * 6 + j] * tb[j];
    printf("%.17g %.17g\\n", t, u);
  }
  return 0;
}
`);
    execFileSync('gcc', ['-std=c99', '-Wall', '-Wextra', '-Werror', '-pedantic', 'planar2r_regressor.c', 'main.c', '-o', 'main', '-lm'], { cwd: WORK });
    const out = execFileSync(path.join(WORK, 'main'), { encoding: 'utf8' }).trim().split('\n');
    out.forEach((line, i) => {
      const [t, u] = line.split(' ').map(Number);
      const tol = 1e-9 * Math.max(1, Math.abs(st.tau[i]));
      assert.ok(Math.abs(t - st.tau[i]) <= tol, `Y theta [${i}]: ${t} vs Pinocchio ${st.tau[i]}`);
      assert.ok(Math.abs(u - st.tau[i]) <= tol, `Y_b theta_b [${i}]: ${u} vs Pinocchio ${st.tau[i]}`);
    });
    assert.deepEqual(pageErrors, []);
  } finally {
    await browser.close();
    await server.close();
  }
});
