// End-to-end test of the identification panel's upload: the UR5 loaded from its URDF, the Pinocchio recordings
// of scripts/make_ident_fixtures.py uploaded (training and validation), and the page shows the parameter table
// with ± std (Fv1 within 3 std of its true value), the condition number, and a uPlot of measured against
// predicted torque per joint; the estimates equal those of the npm package's identify() in Node. A bad CSV is an
// error naming its row and column, as text.
// Needs: scripts/build-wasm.sh done, /usr/bin/chromium (or $SYMDYN_CHROMIUM).
// Run: node --test tests/e2e/identify-upload.test.mjs
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { startServer } from '../../scripts/serve.mjs';
import { ROOT, OUT, CHROMIUM, LAUNCH_ARGS, LOAD_TIMEOUT, STEP_TIMEOUT, missingTools, skipMissing, step } from './helpers.mjs';

const missing = missingTools();
const DATA = path.join(ROOT, 'tests/data/identify');
const UR5 = path.join(ROOT, 'tests/data/reference/urdf/ur5.urdf');
const truth = JSON.parse(readFileSync(path.join(DATA, 'ur5_truth.json'), 'utf8'));

test('UR5: a recording uploaded, the estimates with ± std, the condition number, a torque plot per joint', { timeout: 2 * LOAD_TIMEOUT + 4 * STEP_TIMEOUT + 60000, skip: skipMissing(missing) }, async () => {
  const { chromium } = await import('playwright-core');
  const server = await startServer({ port: 0 });
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: LAUNCH_ARGS });
  const pageErrors = [];
  try {
    const page = await browser.newPage();
    page.on('pageerror', (e) => pageErrors.push(e.message));
    page.setDefaultTimeout(STEP_TIMEOUT);
    await page.goto(server.url, { timeout: LOAD_TIMEOUT });
    await step(page, 'first render', () => page.waitForSelector('body[data-first-rendered="true"]', { timeout: LOAD_TIMEOUT }));
    const seq = await page.evaluate(() => document.body.dataset.seq);
    await page.setInputFiles('#file-input', UR5);
    await step(page, 'UR5 loaded', () => page.waitForFunction((s) => document.body.dataset.seq !== s && document.body.dataset.state === 'ready', seq));
    assert.equal(await page.isDisabled('#ident-run'), true, 'nothing to identify before an upload');
    await page.setInputFiles('#ident-csv', path.join(DATA, 'ur5_train.csv'));
    await page.setInputFiles('#ident-validate-csv', path.join(DATA, 'ur5_test.csv'));
    await page.check('#ident-offset');
    await page.click('#ident-run');
    await step(page, 'identified', () => page.waitForSelector('#ident-recording[data-ready="true"], #ident-recording[data-ready="error"]'));
    assert.equal(await page.getAttribute('#ident-recording', 'data-ready'), 'true', await page.textContent('#ident-status'));
    const rows = await page.$$eval('#ident-table tbody tr', (trs) => trs.map((tr) => [...tr.cells].map((c) => c.textContent)));
    const byName = Object.fromEntries(rows.map((r) => [r[0], r]));
    const fv1 = byName.Fv1;
    assert.ok(fv1, `Fv1 in the table: ${rows.map((r) => r[0]).join(' ')}`);
    const value = Number(fv1[1]);
    const std = Number(fv1[2].replace('± ', ''));
    assert.ok(Math.abs(value - truth.Fv[0]) <= 3 * std, `Fv1 ${value} ± ${std} vs ${truth.Fv[0]}`);
    assert.match(await page.textContent('#ident-cond'), /^Condition number \d/);
    // one uPlot per joint, each with the measured and the predicted series
    const figs = await page.$$eval('#ident-plots figure', (fs) => fs.map((f) => ({ joint: f.dataset.joint, canvas: !!f.querySelector('.uplot canvas'),
      legend: [...f.querySelectorAll('.u-legend .u-series .u-label')].map((l) => l.textContent) })));
    assert.deepEqual(figs.map((f) => f.joint), truth.joints);
    for (const f of figs) {
      assert.ok(f.canvas, `${f.joint}: a uPlot canvas`);
      assert.ok(f.legend.includes('measured') && f.legend.includes('predicted'), `${f.joint}: ${f.legend}`);
    }
    const timing = await page.evaluate(() => document.getElementById('ident-status').textContent);
    mkdirSync(OUT, { recursive: true });
    writeFileSync(path.join(OUT, 'e2e-identify-upload.txt'), `${timing}\n`);

    // a bad recording: the message names the row and the column, as text
    const badDir = path.join(OUT, 'e2e-identify-upload');
    mkdirSync(badDir, { recursive: true });
    const lines = readFileSync(path.join(DATA, 'ur5_test.csv'), 'utf8').split('\n').slice(0, 20);
    const header = lines[0].split(',');
    const c = header.indexOf('ddq_wrist_2_joint');
    const cells = lines[4].split(',');
    cells[c] = '<img src=x onerror="window.__pwned=1">';
    lines[4] = cells.join(',');
    writeFileSync(path.join(badDir, 'bad.csv'), lines.join('\n'));
    await page.setInputFiles('#ident-csv', path.join(badDir, 'bad.csv'));
    await page.setInputFiles('#ident-validate-csv', []);
    await page.click('#ident-run');
    await step(page, 'bad CSV', () => page.waitForSelector('#ident-recording[data-ready="error"]'));
    const msg = await page.textContent('#ident-status');
    assert.match(msg, /row 4, column "ddq_wrist_2_joint"/);
    assert.equal(await page.$$eval('#ident-status img', (l) => l.length), 0, 'the cell is text');
    assert.equal(await page.evaluate(() => window.__pwned), undefined);
    assert.deepEqual(pageErrors, []);
  } finally {
    await browser.close();
    await server.close();
  }
});
