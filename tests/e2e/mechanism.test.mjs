// End-to-end test of the 3D view and the wide matrices (headless Chromium, WebGL through SwiftShader):
//   - closed loops drawn closed: the four-bar's and the slider-crank's loop-closing joints (both anchors at one
//     point once the pose is completed), the ground drawn (a plate, the slider's rail);
//   - the delta assembled outside a joint's limits is flagged, with the joint, its value and its limits;
//   - the camera frames the robot's reach: the 2R straight up and the Solo-12 are inside the canvas;
//   - "frames and names" labels do not overlap (Panda, PUMA, G1), the selected joint's label shows;
//   - wide matrices fit or show that they scroll (four-bar, Solo-12 at 1366 px); the phone's phase chart
//     keeps its bars off their labels (390 x 844).
// Needs: scripts/build-wasm.sh done, /usr/bin/chromium.  Run: node --test tests/e2e/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import path from 'node:path';
import { startServer } from '../../scripts/serve.mjs';
import { ROOT, CHROMIUM, LAUNCH_ARGS_WEBGL, LOAD_TIMEOUT, STEP_TIMEOUT, missingTools, skipMissing, step, pageHelpers } from './helpers.mjs';

const F = (p) => path.join(ROOT, p);
const FILES = {
  fourbar: F('tests/data/loops/fourbar.urdf'), slider: F('tests/data/loops/slider_crank.urdf'), delta: F('tests/data/loops/delta.urdf'),
  solo: F('tests/data/reference/urdf/solo12.urdf'), panda: F('tests/data/reference/urdf/panda_arm.urdf'), g1: F('tests/data/reference/urdf/g1.urdf'),
};
const missing = missingTools({ vendor3d: true });
for (const f of Object.values(FILES)) if (!existsSync(f)) missing.push(path.relative(ROOT, f));

test('3D view and wide matrices', { timeout: 12 * 60 * 1000, skip: skipMissing(missing) }, async (t) => {
  const { chromium } = await import('playwright-core');
  const server = await startServer({ port: 0 });
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: LAUNCH_ARGS_WEBGL });
  const pageErrors = [];
  try {
    const page = await browser.newPage({ viewport: { width: 1366, height: 768 } });
    page.on('pageerror', (e) => pageErrors.push(e.message));
    page.setDefaultTimeout(STEP_TIMEOUT);
    const h = pageHelpers(page);
    await page.goto(server.url);
    await page.waitForSelector('body[data-first-rendered="true"]', { timeout: LOAD_TIMEOUT });
    const viewReady = () => page.waitForFunction(() => document.getElementById('view3d').dataset.ready === 'true' && window.symdynView && !window.symdynView.disposed, null, { timeout: LOAD_TIMEOUT });
    const inView = async (what) => {
      await page.waitForTimeout(100);
      const corners = await page.evaluate(() => window.symdynView.poseCorners());
      for (const [x, y] of corners) assert.ok(Math.abs(x) <= 1 && Math.abs(y) <= 1, `${what}: a corner of the robot's box at (${x.toFixed(3)}, ${y.toFixed(3)}) is outside the canvas`);
    };

    await t.test('the camera frames the reach: the 2R straight up, the Solo-12', () => step(page, 'reach', async () => {
      await viewReady();
      await h.setSlider('joint1', Math.PI / 2);
      await inView('2R straight up');
      await h.setSlider('joint1', -Math.PI / 2);
      await inView('2R straight down');
      await h.upload(FILES.solo);
      await viewReady();
      await inView('Solo-12');
    }));

    for (const [name, file] of [['fourbar', FILES.fourbar], ['slider_crank', FILES.slider]]) {
      await t.test(`${name}: the loop-closing joint drawn closed, the ground drawn`, () => step(page, name, async () => {
        await h.upload(file);
        await viewReady();
        await page.waitForFunction(() => document.getElementById('live').dataset.closure === 'ok', null, { timeout: STEP_TIMEOUT });
        await page.waitForTimeout(100);
        const gaps = await page.evaluate(() => window.symdynView.loopGaps());
        assert.equal(gaps.length, 1, `one loop-closing joint drawn: ${JSON.stringify(gaps)}`);
        assert.ok(gaps[0].gap < 1e-6, `${name}: the two anchors of ${gaps[0].name} meet (gap ${gaps[0].gap} m)`);
        const ground = await page.evaluate(() => window.symdynView.ground);
        assert.ok(ground.plate, 'a ground plate');
        if (name === 'slider_crank') assert.equal(ground.rails, 1, "the slider's rail");
        await inView(name);
      }));
    }

    await t.test('the delta assembled outside a joint limit is flagged', () => step(page, 'delta limits', async () => {
      await h.upload(FILES.delta);
      await page.waitForFunction(() => document.getElementById('live').dataset.closure === 'ok', null, { timeout: STEP_TIMEOUT });
      const r = await page.evaluate(() => ({
        outside: [...document.querySelectorAll('[data-passive-joint][data-outside-limits="true"]')].map((o) => [o.dataset.passiveJoint, Number(o.dataset.value)]),
        msg: document.querySelector('.limit-msg')?.textContent ?? '',
        hidden: document.querySelector('.limit-msg')?.hidden,
      }));
      // the URDF's limits, read here from the file: a passive joint past them is named with its value
      const urdf = (await import('node:fs')).readFileSync(FILES.delta, 'utf8');
      const limitOf = (j) => {
        const m = new RegExp(`<joint name="${j}"[\\s\\S]*?<limit lower="([^"]+)" upper="([^"]+)"`).exec(urdf);
        return m ? [Number(m[1]), Number(m[2])] : null;
      };
      const passive = await page.evaluate(() => [...document.querySelectorAll('[data-passive-joint]')].map((o) => [o.dataset.passiveJoint, Number(o.dataset.value)]));
      const expected = passive.filter(([j, q]) => {
        const l = limitOf(j);
        return l && (q < l[0] - 1e-9 || q > l[1] + 1e-9);
      });
      assert.deepEqual(r.outside, expected, 'the flagged joints are those past their URDF limits');
      if (expected.length) {
        assert.equal(r.hidden, false);
        for (const [j] of expected) assert.ok(r.msg.includes(j), `the message names ${j}: ${r.msg}`);
        assert.match(r.msg, /outside the joint limits/);
      }
      t.diagnostic(`delta: ${r.msg || 'inside its limits'}`);
    }));

    for (const [name, load] of [['puma560', () => h.bundled('puma560')], ['panda', () => h.upload(FILES.panda)], ['g1', () => h.upload(FILES.g1)]]) {
      await t.test(`${name}: frame labels do not overlap; the selected joint's label shows`, () => step(page, `${name} labels`, async () => {
        await load();
        await viewReady();
        if (!(await page.locator('#frames').isChecked())) await page.locator('#frames').check();
        const first = await page.locator('#sliders input[type=range][data-joint]').first().getAttribute('data-joint');
        await page.locator('#sliders input[type=range][data-joint]').first().focus();
        await page.evaluate(() => window.symdynView.render());
        const r = await page.evaluate(() => [...document.querySelectorAll('.label3d')].filter((l) => !l.hidden && l.dataset.shown === 'true')
          .map((l) => ({ text: l.textContent, selected: l.classList.contains('selected'), box: l.getBoundingClientRect().toJSON() })));
        assert.ok(r.length > 1, `labels shown: ${r.length}`);
        const sel = r.filter((x) => x.selected);
        assert.ok(sel.some((x) => x.text === first), `the focused slider's joint ${first} is labelled`);
        const others = r.filter((x) => !x.selected);
        for (let a = 0; a < others.length; a++) for (let b = a + 1; b < others.length; b++) {
          const p = others[a].box;
          const q = others[b].box;
          const overlap = p.left < q.right - 0.5 && q.left < p.right - 0.5 && p.top < q.bottom - 0.5 && q.top < p.bottom - 0.5;
          assert.ok(!overlap, `labels ${others[a].text} and ${others[b].text} overlap`);
        }
        await page.locator('#frames').uncheck();
      }));
    }

    await t.test('wide matrices fit or show that they scroll (four-bar, Solo-12)', () => step(page, 'wide matrices', async () => {
      for (const file of [FILES.fourbar, FILES.solo]) {
        await h.upload(file);
        await page.waitForSelector('#matrices .matrix-tex .katex', { state: 'attached', timeout: LOAD_TIMEOUT });
        await page.waitForTimeout(200);
        const boxes = await page.evaluate(() => [...document.querySelectorAll('#matrices .matrix-tex, #live-H .matrix-wrap')].map((b) => ({
          fits: b.scrollWidth <= b.clientWidth + 1, fit: b.dataset.fit, hint: b.nextElementSibling?.classList.contains('scroll-hint') && !b.nextElementSibling.hidden,
        })));
        assert.ok(boxes.length >= 2);
        for (const [k, b] of boxes.entries()) {
          assert.ok(b.fits || (b.fit === 'scrolls' && b.hint), `${path.basename(file)} matrix ${k}: neither fits nor says it scrolls (${JSON.stringify(b)})`);
        }
      }
    }));

    await t.test('phone: the phase chart keeps its bars off their labels', () => step(page, 'phone chart', async () => {
      await page.setViewportSize({ width: 390, height: 844 });
      await page.waitForTimeout(200);
      const rows = await page.evaluate(() => [...document.querySelectorAll('#phase-chart .chart-row')].map((r) => {
        const box = (s) => r.querySelector(s).getBoundingClientRect();
        return { label: box('.chart-label').toJSON(), bar: box('.bar').toJSON(), num: box('.chart-num').toJSON() };
      }));
      assert.ok(rows.length > 0);
      const apart = (p, q) => p.bottom <= q.top + 0.5 || q.bottom <= p.top + 0.5 || p.right <= q.left + 0.5 || q.right <= p.left + 0.5;
      for (const r of rows) {
        assert.ok(apart(r.label, r.bar), `bar over its label: ${JSON.stringify(r)}`);
        assert.ok(apart(r.num, r.bar), `bar over its numbers: ${JSON.stringify(r)}`);
      }
      assert.ok(await page.evaluate(() => document.documentElement.scrollWidth <= 390), 'no horizontal scroll on the phone');
    }));
    assert.deepEqual(pageErrors, []);
  } finally {
    await browser.close();
    await server.close();
  }
});
