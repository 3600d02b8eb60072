// Access (issue 12, deliverable 6): WCAG AA contrast of the page's text, controls and bars against their actual
// background (computed styles, tests/e2e/wcag.mjs), in every colour scheme the page has, in the states a student
// sees (a reduced robot with an expression open and its trace playing, the 3D labels, an error, a closed chain
// that cannot close, a progress bar); and the keyboard path: the skip link is the first Tab stop and every
// control shows a focus indicator (at least 2 px, 3:1 against its background) on screen when it has the focus.
// Needs: scripts/build-wasm.sh done (www/pkg, www/vendor), /usr/bin/chromium (or $SYMDYN_CHROMIUM).
// Run: node --test tests/e2e/contrast.test.mjs
import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { startServer } from '../../scripts/serve.mjs';
import { ROOT, CHROMIUM, LAUNCH_ARGS_WEBGL, LOAD_TIMEOUT, STEP_TIMEOUT, missingTools, skipMissing, step, table } from './helpers.mjs';
import { auditPage, focusIndicator } from './wcag.mjs';

const missing = missingTools({ vendor3d: true });
const BAD = path.join(ROOT, 'tests/data/bad/missing_child.urdf');
const SPATIAL = path.join(ROOT, 'tests/data/loops/spatial.urdf');

function report(t, label, r) {
  t.diagnostic(`${label}: ${r.checked.text} texts, ${r.checked.ui} controls, ${r.checked.bars} bars checked`);
  if (r.failures.length) {
    t.diagnostic(`\n${table([['kind', 'element', 'text', 'fg', 'bg', 'ratio', 'need'], ...r.failures.map((f) => [f.kind, f.what, JSON.stringify(f.text), f.fg, f.bg, f.ratio, f.need])])}`);
  }
}

test('contrast (WCAG AA) and the keyboard path', { timeout: 8 * 60 * 1000, skip: skipMissing(missing) }, async (t) => {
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
    await page.waitForFunction(() => document.body.dataset.reducedSeq === document.body.dataset.seq);
    await page.waitForSelector('#view3d[data-ready="true"]');
    await page.waitForSelector('#trace[data-ready="true"]');
    await page.waitForFunction(() => Number(document.getElementById('live').dataset.evals ?? 0) > 0);
    // the schemes the page styles: light, and dark when a stylesheet has prefers-color-scheme: dark rules
    const schemes = await page.evaluate(() => {
      const dark = [...document.styleSheets].some((s) => {
        try {
          return [...s.cssRules].some((r) => r.media && /prefers-color-scheme:\s*dark/.test(r.media.mediaText));
        } catch {
          return false;
        }
      });
      return dark ? ['light', 'dark'] : ['light'];
    });
    t.diagnostic(`colour schemes: ${schemes.join(', ')}`);

    for (const scheme of schemes) {
      await t.test(`${scheme}: text 4.5:1 (large 3:1), controls, bars and focus 3:1`, async () => {
        await page.emulateMedia({ colorScheme: scheme });
        // a student's view: an expression open, a trace step current, the 3D labels on
        await page.locator('#frames').check();
        // (the second scheme's page kept the student's place: P1 may be open already; it is brought into view as
        // the first scheme's click does, since an open entry typesets when it scrolls into view)
        if (!(await page.locator('#expr-list details.expr[data-name="P1"]').evaluate((d) => d.open))) await page.locator('#expr-list details.expr[data-name="P1"] > summary').click();
        else await page.locator('#expr-list details.expr[data-name="P1"]').scrollIntoViewIfNeeded();
        await page.waitForSelector('#expr-list details.expr[data-name="P1"] .katex');
        await page.waitForSelector('#trace[data-name="P1"][data-ready="true"]');
        await page.locator('#trace-next').click();
        assert.ok(await page.locator('#trace li.future').count() > 0, 'steps not played yet are shown');
        // a progress bar (the same styles as during a load)
        await page.evaluate(() => {
          document.getElementById('progress').hidden = false;
          document.getElementById('progress-bar').style.width = '40%';
        });
        const all = await page.evaluate(auditPage, 'body');
        report(t, `${scheme}, planar 2R`, all);
        await page.evaluate(() => (document.getElementById('progress').hidden = true));
        await page.locator('#frames').uncheck();
        // an error message
        const seq = await page.evaluate(() => document.body.dataset.finished);
        await page.setInputFiles('#file-input', BAD);
        await page.waitForFunction((s) => document.body.dataset.finished !== s, seq);
        assert.equal(await page.isVisible('#error'), true, 'the bad URDF shows an error');
        const err = await page.evaluate(auditPage, '#controls');
        report(t, `${scheme}, error`, err);
        // a closed chain that cannot close at the slider's value
        const s2 = await page.evaluate(() => document.body.dataset.seq);
        await page.setInputFiles('#file-input', SPATIAL);
        await page.waitForFunction((s) => document.body.dataset.seq !== s && document.getElementById('live').dataset.closure === 'ok', s2);
        await page.locator('#sliders input[data-joint="a_yaw"]').evaluate((i) => {
          i.value = '3';
          i.dispatchEvent(new Event('input', { bubbles: true }));
        });
        await page.waitForFunction(() => document.getElementById('live').dataset.closure === 'failed');
        const closed = await page.evaluate(auditPage, '#classroom');
        report(t, `${scheme}, closed chain`, closed);
        const failures = [...all.failures, ...err.failures, ...closed.failures];
        assert.ok(all.checked.text > 100 && all.checked.ui > 15 && all.checked.bars > 10, `enough was checked: ${JSON.stringify(all.checked)}`);
        assert.deepEqual(failures.map((f) => `${f.kind} ${f.what} ${JSON.stringify(f.text)}: ${f.ratio} < ${f.need}`), [], 'every contrast meets AA');
        // back to the planar 2R for the next scheme / the keyboard test
        const s3 = await page.evaluate(() => document.body.dataset.seq);
        await page.selectOption('#robot-select', 'planar2r');
        await page.waitForFunction((s) => document.body.dataset.seq !== s && document.body.dataset.state === 'ready', s3);
        // the next scheme starts from the state the first one had: the background reduction done
        await page.waitForFunction(() => document.body.dataset.reducedSeq === document.body.dataset.seq);
        await page.waitForSelector('#trace[data-ready="true"]');
      });
    }

    await t.test('keyboard: the skip link first, then every control with a visible focus indicator', async () => {
      await page.emulateMedia({ colorScheme: 'light' });
      // a fresh page: Tab starts from the top
      await page.goto(server.url);
      await page.waitForSelector('body[data-first-rendered="true"]', { timeout: LOAD_TIMEOUT });
      await page.waitForFunction(() => document.body.dataset.reducedSeq === document.body.dataset.seq);
      await page.waitForSelector('#view3d[data-ready="true"]');
      // the base parameters arrive last and lengthen the list above the regressor's controls: a control
      // focused before they arrive would be moved off screen under the check
      await step(page, 'base parameters', () => page.waitForSelector('#identification[data-ready="true"], #identification[data-ready="error"]', { timeout: STEP_TIMEOUT }));
      assert.equal(await page.getAttribute('#identification', 'data-ready'), 'true', await page.textContent('#base-count'));
      const stops = [];
      for (let k = 0; k < 600; k++) {
        await page.keyboard.press('Tab');
        const f = await page.evaluate(focusIndicator);
        if (!f) break;
        if (stops.length && f.what === stops[0].what) break; // wrapped around
        stops.push(f);
      }
      t.diagnostic(`${stops.length} tab stops`);
      assert.equal(stops[0]?.what, 'a.skip-link', 'the skip link is the first Tab stop');
      const kinds = new Set(stops.map((s) => s.what.replace(/[#.[].*$/, '')));
      for (const k of ['select', 'input', 'button', 'summary', 'canvas']) assert.ok(kinds.has(k), `the Tab path reaches a ${k}`);
      assert.ok(stops.some((s) => s.what === 'input#file-input'), 'the Tab path reaches Open URDF…');
      assert.ok(stops.some((s) => /data-joint=/.test(s.what)), 'the Tab path reaches the joint sliders');
      const bad = stops.filter((s) => !(s.width >= 2 || s.shadow) || s.ratio < 3 || !s.onScreen);
      if (bad.length) t.diagnostic(`\n${table([['element', 'text', 'outline px', 'ratio', 'on screen'], ...bad.map((s) => [s.what, JSON.stringify(s.text), s.width, s.ratio, s.onScreen])])}`);
      assert.deepEqual(bad.map((s) => s.what), [], 'every focused control shows an indicator of 2 px or more at 3:1, on screen');
    });
    assert.deepEqual(pageErrors, []);
  } finally {
    await browser.close();
    await server.close();
  }
});
