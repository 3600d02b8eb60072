// End-to-end test of a closed chain on the page (issue 11, item 6): uploading the four-bar lists its loop, the
// constraint rows kept and dropped, the driven and passive joints, and B's expressions in the expression list.
// Needs: scripts/build-wasm.sh done, /usr/bin/chromium (or $SYMDYN_CHROMIUM). Run: node --test tests/e2e/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { startServer } from '../../scripts/serve.mjs';
import { ROOT, CHROMIUM, LAUNCH_ARGS, LOAD_TIMEOUT, missingTools } from './helpers.mjs';

const missing = missingTools();

test('closed chain: the page lists the loops and B', { timeout: 5 * 60 * 1000, skip: missing.length ? `missing: ${missing.join(', ')}` : false }, async () => {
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
