// The page's derivative entries: the #show-derivatives toggle lists dP_i/dq_j and dP_i/dq'_j of the planar 2R
// (2 × 2 of each, in groups of their own), an opened entry is developed and reduced and typeset by KaTeX, its
// counts are the hand derivation's (dP1/dq2 = -2 k s2 q1'' - k s2 q2'' - k c2 (2 q1' q2' + q2'^2) - g m2 lc2 s12:
// five addends once reduced), the filter finds them by name, a link (expr=dP1/dq2, the share link's) opens one
// with the derivatives listed, and the toggle takes them away again.
// Headless Chromium through playwright-core.
// Needs: scripts/build-wasm.sh done (www/pkg, www/vendor/katex), /usr/bin/chromium (or $SYMDYN_CHROMIUM).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { startServer } from '../../scripts/serve.mjs';
import { CHROMIUM, LAUNCH_ARGS, LOAD_TIMEOUT, STEP_TIMEOUT, missingTools, skipMissing, pageState } from './helpers.mjs';

const missing = missingTools();

test('derivative entries: listed on request, developed, reduced and rendered', { timeout: 10 * 60 * 1000, skip: skipMissing(missing) }, async () => {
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
    assert.match(await page.textContent('#robot-name'), /planar2r/);
    // the background reduction of the small robot done (its model then answers)
    await page.waitForFunction(() => !document.body.dataset.reducing && (window.symdynTimings?.reductions?.length ?? 0) > 0,
      null, { timeout: STEP_TIMEOUT }).catch(async (e) => assert.fail(`${e.message}\n${await pageState(page)}`));
    // not listed unless asked for
    assert.equal(await page.locator('#expr-list .group[data-kind="dPdq"]').count(), 0);

    await page.check('#show-derivatives');
    const entries = (kind) => page.locator(`#expr-list .group[data-kind="${kind}"] details.expr`);
    await page.waitForFunction(() => document.querySelectorAll('#expr-list .group[data-kind="dPddq"] details.expr').length === 4,
      null, { timeout: STEP_TIMEOUT }).catch(async (e) => assert.fail(`${e.message}\n${await pageState(page)}`));
    assert.deepEqual(await entries('dPdq').evaluateAll((ds) => ds.map((d) => d.dataset.name)), ['dP1/dq1', 'dP1/dq2', 'dP2/dq1', 'dP2/dq2']);
    assert.deepEqual(await entries('dPddq').evaluateAll((ds) => ds.map((d) => d.dataset.name)), ['dP1/ddq1', 'dP1/ddq2', 'dP2/ddq1', 'dP2/ddq2']);
    assert.match(await page.textContent('#expr-list .group[data-kind="dPdq"] h3'), /dP_i\/dq_j \(4\)/);

    // opened: developed from P1, reduced, both forms typeset
    const e = page.locator('#expr-list details.expr[data-name="dP1/dq2"]');
    await e.scrollIntoViewIfNeeded();
    await e.locator('summary').click();
    await e.locator('.before .katex').first().waitFor({ timeout: STEP_TIMEOUT });
    await e.locator('.after .katex').first().waitFor({ timeout: STEP_TIMEOUT });
    assert.equal(await e.locator('.katex-error, .tex-src, .error-inline').count(), 0, 'no KaTeX errors');
    const shown = await e.locator('.after .tex').textContent(); // the equation, typeset in pieces
    assert.ok(shown.includes('∂') && shown.includes('P'), `the left-hand side is ∂P_1/∂q_2: ${shown.slice(0, 120)}`);
    // the hand derivation's five addends after the identities (sin q2, cos q2, sin(q1 + q2) terms)
    await page.waitForFunction(() => /→ 5 addends/.test(document.querySelector('#expr-list details.expr[data-name="dP1/dq2"] .expr-counts')?.textContent ?? ''),
      null, { timeout: STEP_TIMEOUT }).catch(async (x) => assert.fail(`${x.message}: ${await e.locator('.expr-counts').textContent()}`));
    assert.match(shown, /s_\{?2\}?|s2|s\s*2/, 'sin q2 as s_2');

    // the filter finds them by name
    await page.fill('#filter', 'dp1/');
    await page.waitForFunction(() => /^4 of /.test(document.getElementById('filter-count').textContent));
    await page.fill('#filter', '');

    // a link to the open entry (the share link's expr=) opens it again, derivatives listed, on a fresh page
    await page.waitForFunction(() => new URLSearchParams(location.hash.slice(1)).get('expr') === 'dP1/dq2', null, { timeout: STEP_TIMEOUT })
      .catch(async (x) => assert.fail(`${x.message}: the hash is ${await page.evaluate(() => location.hash)}`));
    const linked = await browser.newPage({ viewport: { width: 1366, height: 768 } });
    linked.on('pageerror', (x) => errors.push(x.message));
    linked.setDefaultTimeout(LOAD_TIMEOUT);
    await linked.goto(`${server.url}#robot=planar2r&mode=numeric&expr=${encodeURIComponent('dP1/dq2')}`);
    await linked.waitForSelector('body[data-first-rendered="true"]');
    await linked.waitForSelector('#featured-tex[data-name="dP1/dq2"] .katex', { timeout: STEP_TIMEOUT })
      .catch(async (x) => assert.fail(`${x.message}\n${await pageState(linked)}`));
    assert.equal(await linked.isChecked('#show-derivatives'), true, 'the link turns the derivatives on');
    assert.equal(await linked.locator('#expr-list details.expr[data-name="dP1/dq2"]').count(), 1, 'the entry is listed');
    // the same by editing the hash of an open page whose derivatives are off
    await linked.uncheck('#show-derivatives');
    await linked.waitForFunction(() => !document.querySelector('#expr-list .group[data-kind="dPdq"]'), null, { timeout: STEP_TIMEOUT });
    await linked.evaluate(() => (location.hash = '#robot=planar2r&mode=numeric&expr=dP2%2Fddq1'));
    await linked.waitForSelector('#featured-tex[data-name="dP2/ddq1"] .katex', { timeout: STEP_TIMEOUT })
      .catch(async (x) => assert.fail(`${x.message}\n${await pageState(linked)}`));
    assert.equal(await linked.isChecked('#show-derivatives'), true);
    await linked.close();

    // and the toggle takes them away
    await page.uncheck('#show-derivatives');
    await page.waitForFunction(() => !document.querySelector('#expr-list .group[data-kind="dPdq"]'), null, { timeout: STEP_TIMEOUT });
    assert.ok((await page.locator('#expr-list details.expr[data-name="H11"]').count()) === 1, 'the model expressions stay');
    assert.deepEqual(errors, [], 'no page errors');
  } finally {
    await browser.close();
    await server.close();
  }
});
