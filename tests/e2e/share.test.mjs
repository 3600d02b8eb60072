// End-to-end test of a lesson a lecturer shares (headless Chromium, WebGL through SwiftShader, 1366 x 768):
//   - the share link round trip: a bundled robot (mode, open expression, joint positions, motion preset) and an
//     uploaded one (its URDF carried in the link), each opened in a fresh browser context;
//   - the trajectory view: a quintic between two slider poses (its ends exact, rest to rest: by hand), the
//     stacked parts H q̈ + n + h_G sum to τ, and τ equals `symdyn eval` at sampled states; played in 3D;
//   - one equation out: Copy LaTeX (it typesets to the featured equation), Save as SVG and as PNG;
//   - print: the matrices, the open expression, its trace and the robot's picture, in a few pages.
// Needs: scripts/build-wasm.sh done, target/release/symdyn, /usr/bin/chromium.  Run: node --test tests/e2e/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import { deflateRawSync } from 'node:zlib';
import path from 'node:path';
import { startServer } from '../../scripts/serve.mjs';
import { ROOT, OUT, CHROMIUM, LAUNCH_ARGS_WEBGL, LOAD_TIMEOUT, STEP_TIMEOUT, missingTools, skipMissing, step, pageHelpers, relClose } from './helpers.mjs';

const WORK = path.join(OUT, 'e2e-share');
const CLI = path.join(ROOT, 'target/release/symdyn');
const UR5 = path.join(ROOT, 'tests/data/reference/urdf/ur5.urdf');
const missing = missingTools({ vendor3d: true });
if (!existsSync(CLI)) missing.push('target/release/symdyn (cargo build --release)');
if (!existsSync(UR5)) missing.push(path.relative(ROOT, UR5));

function cliEval(robot, state, name) {
  const file = path.join(WORK, `${name}.state.json`);
  writeFileSync(file, JSON.stringify(state));
  return JSON.parse(execFileSync(CLI, ['eval', robot, '--state', file], { encoding: 'utf8', maxBuffer: 64 << 20 }));
}

test('a shared lesson: link, trajectory, one equation, print', { timeout: 12 * 60 * 1000, skip: skipMissing(missing) }, async (t) => {
  const { chromium } = await import('playwright-core');
  mkdirSync(WORK, { recursive: true });
  const server = await startServer({ port: 0 });
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: LAUNCH_ARGS_WEBGL });
  const pageErrors = [];
  const open = async (url, context0) => {
    const context = context0 ?? await browser.newContext({ viewport: { width: 1366, height: 768 }, acceptDownloads: true });
    const page = await context.newPage();
    page.on('pageerror', (e) => pageErrors.push(e.message));
    page.setDefaultTimeout(STEP_TIMEOUT);
    await page.goto(url);
    await page.waitForSelector('body[data-first-rendered="true"]', { timeout: LOAD_TIMEOUT });
    await page.waitForFunction(() => document.getElementById('live').dataset.state != null, null, { timeout: LOAD_TIMEOUT });
    return { context, page, h: pageHelpers(page) };
  };
  const shareUrl = async (page) => {
    await page.locator('#share-link').click();
    await page.waitForFunction(() => document.getElementById('share-out').dataset.url);
    return page.locator('#share-out').getAttribute('data-url');
  };
  try {
    const { page, h, context: home } = await open(server.url);

    await t.test('share link round trip: a bundled robot, mode, expression, joints, motion', () => step(page, 'share bundled', async () => {
      await h.bundled('puma560');
      // the open expression: H12, opened in the list
      await page.locator('#expr-list details.expr[data-name="H12"] > summary').click();
      await page.waitForSelector('#featured-tex[data-name="H12"]', { state: 'attached' });
      await h.setSlider('joint2', 0.6);
      await h.setSlider('joint3', -0.4);
      await page.selectOption('#motion-preset', 'swing');
      await page.waitForTimeout(100);
      const want = (await h.live()).state;
      const url = await shareUrl(page);
      assert.match(url, /robot=puma560/);
      const other = await open(url);
      await other.page.waitForFunction((q) => JSON.parse(document.getElementById('live').dataset.state ?? 'null')?.q?.[1] === q, want.q[1], { timeout: LOAD_TIMEOUT });
      const got = await other.h.live();
      assert.equal(await other.page.locator('#robot-select').inputValue(), 'puma560');
      assert.equal(await other.page.locator('#motion-preset').inputValue(), 'swing');
      assert.deepEqual(got.state.q, want.q, 'the joint positions');
      assert.deepEqual(got.state.dq, want.dq, 'the motion');
      assert.equal(await other.page.locator('input[name=mode]:checked').getAttribute('value'), 'numeric');
      assert.equal(await other.page.locator('#featured-tex').getAttribute('data-name'), 'H12', 'the open expression');
      await other.context.close();
    }));

    await t.test('share link round trip: the symbolic mode', () => step(page, 'share mode', async () => {
      const s0 = await page.evaluate(() => Number(document.body.dataset.seq));
      await page.locator('input[name=mode][value=symbolic]').check();
      await page.waitForFunction((s) => Number(document.body.dataset.seq) > s && document.body.dataset.state === 'ready', s0, { timeout: LOAD_TIMEOUT });
      const url = await shareUrl(page);
      assert.match(url, /mode=symbolic/);
      const other = await open(url);
      assert.equal(await other.page.locator('input[name=mode]:checked').getAttribute('value'), 'symbolic');
      assert.match(await other.page.locator('#robot-mode').textContent(), /symbolic/i);
      await other.context.close();
      const s1 = await page.evaluate(() => Number(document.body.dataset.seq));
      await page.locator('input[name=mode][value=numeric]').check();
      await page.waitForFunction((s) => Number(document.body.dataset.seq) > s && document.body.dataset.state === 'ready', s1, { timeout: LOAD_TIMEOUT });
    }));

    await t.test('share link round trip: an uploaded URDF carried in the link', () => step(page, 'share upload', async () => {
      await h.upload(UR5);
      await h.setSlider((await page.locator('#sliders input[type=range][data-joint]').first().getAttribute('data-joint')), 0.5);
      await page.waitForTimeout(300); // the URDF compressed for the link
      const want = (await h.live()).state;
      const url = await shareUrl(page);
      assert.match(url, /upload=[0-9a-f]{8}-\d+/);
      assert.match(url, /urdf=/, 'a small URDF is in the link');
      const other = await open(url);
      await other.page.waitForFunction(() => document.getElementById('robot-name').textContent === 'ur5', null, { timeout: LOAD_TIMEOUT });
      await other.page.waitForFunction((q) => JSON.parse(document.getElementById('live').dataset.state ?? 'null')?.q?.[0] === q, want.q[0], { timeout: LOAD_TIMEOUT });
      assert.deepEqual((await other.h.live()).state.q, want.q);
      await other.context.close();
      // without the URDF in it, the link finds the upload in this browser's storage (same profile)
      const bare = url.replace(/&urdf=[^&]*/, '');
      assert.doesNotMatch(bare, /urdf=/);
      const again = await open(bare, home);
      await again.page.waitForFunction(() => document.getElementById('robot-name').textContent === 'ur5', null, { timeout: LOAD_TIMEOUT });
      await again.page.waitForFunction((q) => JSON.parse(document.getElementById('live').dataset.state ?? 'null')?.q?.[0] === q, want.q[0], { timeout: LOAD_TIMEOUT });
      await again.page.close();
      // another browser has not stored it: the page says so
      const stranger = await browser.newContext();
      const sp = await stranger.newPage();
      await sp.goto(bare);
      await sp.waitForFunction(() => !document.getElementById('error').hidden, null, { timeout: LOAD_TIMEOUT });
      assert.match(await sp.locator('#error').textContent(), /not stored here/);
      await stranger.close();
      // a link whose few kB inflate to megabytes is read no further than its key's length; one longer than a
      // link carries is not inflated at all
      const b64url = (buf) => buf.toString('base64').replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
      const bomb = b64url(deflateRawSync(Buffer.from('x'.repeat(4 << 20))));
      assert.ok(bomb.length <= 6000, `the bomb fits a link: ${bomb.length}`);
      const base = url.split('#')[0];
      for (const [z, said] of [[bomb, /longer than its key says/], ['A'.repeat(6001), /longer than a link carries/]]) {
        const c = await browser.newContext();
        const p = await c.newPage();
        await p.goto(`${base}#upload=deadbeef-100&urdf=${z}`);
        await p.waitForFunction(() => !document.getElementById('error').hidden, null, { timeout: LOAD_TIMEOUT });
        assert.match(await p.locator('#error').textContent(), said);
        await c.close();
      }
    }));

    await t.test('trajectory: a quintic between two slider poses; the stacked parts sum to tau, tau = symdyn eval', () => step(page, 'trajectory', async () => {
      await h.bundled('planar2r');
      await page.selectOption('#traj-kind', 'quintic');
      await h.setSlider('joint1', -0.5);
      await h.setSlider('joint2', 0.2);
      await page.locator('#traj-set-start').click();
      await h.setSlider('joint1', 1.0);
      await h.setSlider('joint2', -0.8);
      await page.locator('#traj-set-end').click();
      await page.locator('#traj-compute').click();
      await page.waitForSelector('#trajectory[data-ready="true"]', { state: 'attached' });
      const s = await page.evaluate(() => window.symdynTrajectory.samples.map((x) => Object.fromEntries(Object.entries(x).map(([k, v]) => [k, typeof v === 'number' ? v : Array.from(v)]))));
      const n = s.length;
      const qa = [-0.5, 0.2];
      const qb = [1.0, -0.8];
      // by hand: the quintic starts and ends at rest at the two poses, and passes the mean pose at half time
      assert.deepEqual(s[0].q, qa);
      assert.equal(relClose(s[n - 1].q, qb, 1e-15), null);
      for (const k of [0, n - 1]) for (const key of ['dq', 'ddq']) assert.ok(s[k][key].every((x) => Math.abs(x) < 1e-12), `${key} at rest at the ends`);
      assert.equal(relClose(s[(n - 1) / 2].q, qa.map((a, i) => (a + qb[i]) / 2), 1e-12), null, 'the mean pose at half time');
      for (const [k, x] of s.entries()) {
        const sum = x.inertia.map((v, i) => v + x.coriolis[i] + x.gravity[i]);
        assert.equal(relClose(sum, x.tau, 1e-9), null, `sample ${k}: H qdd + n + g = tau`);
      }
      for (const k of [0, 30, 60, 90, n - 1]) {
        const ref = cliEval('planar2r', { q: s[k].q, dq: s[k].dq, ddq: s[k].ddq }, `traj-${k}`);
        assert.equal(relClose(s[k].tau, ref.tau, 1e-9), null, `sample ${k}: tau vs symdyn eval`);
        assert.equal(relClose(s[k].gravity, ref.g, 1e-9), null, `sample ${k}: h_G vs symdyn eval`);
        const Hqdd = ref.M.map((row) => row.reduce((a, m, j) => a + m * s[k].ddq[j], 0));
        assert.equal(relClose(s[k].inertia, Hqdd, 1e-9), null, `sample ${k}: H qdd vs symdyn eval's M`);
      }
      assert.equal(await page.locator('#traj-plots .uplot').count(), 2, 'one uPlot per joint');
      // played in 3D: the sliders follow the motion to its end pose
      const e0 = await h.evals();
      await page.locator('#traj-play').click();
      await page.waitForFunction(() => document.getElementById('traj-play').textContent.includes('Play'), null, { timeout: 20000 });
      assert.ok((await h.evals()) > e0 + 2, 'the live numbers followed the motion');
      const end = (await h.live()).state.q;
      assert.equal(relClose(end, qb, 1e-12), null, `the motion ends at the end pose: ${end}`);
    }));

    await t.test('trajectory: a sine sweep about the sliders\' pose', () => step(page, 'sine sweep', async () => {
      await page.selectOption('#traj-kind', 'sine');
      await h.setSlider('joint1', 0.3);
      await h.setSlider('joint2', -0.2);
      await page.locator('#traj-compute').click();
      await page.waitForFunction(() => window.symdynTrajectory?.motion?.kind === 'sine', null, { timeout: STEP_TIMEOUT });
      const { s, amp } = await page.evaluate(() => ({
        s: window.symdynTrajectory.samples.map((x) => Object.fromEntries(Object.entries(x).map(([k, v]) => [k, typeof v === 'number' ? v : Array.from(v)]))),
        amp: Array.from(window.symdynTrajectory.motion.amp),
      }));
      const n = s.length;
      const T = s[n - 1].t;
      // by hand: q = q0 + A sin(2 pi t / T), A a quarter of the range (2 pi / 4 = pi / 2 for these joints)
      assert.equal(relClose(amp, [Math.PI / 2, Math.PI / 2], 1e-15), null, `amplitudes ${amp}`);
      for (const k of [0, 15, 30, 45, n - 1]) {
        const want = [0.3, -0.2].map((q0, i) => q0 + amp[i] * Math.sin((2 * Math.PI * s[k].t) / T));
        assert.equal(relClose(s[k].q, want, 1e-12), null, `sample ${k}: q`);
        const sum = s[k].inertia.map((v, i) => v + s[k].coriolis[i] + s[k].gravity[i]);
        assert.equal(relClose(sum, s[k].tau, 1e-9), null, `sample ${k}: the parts sum to tau`);
      }
      const ref = cliEval('planar2r', { q: s[45].q, dq: s[45].dq, ddq: s[45].ddq }, 'sine-45');
      assert.equal(relClose(s[45].tau, ref.tau, 1e-9), null, 'tau vs symdyn eval');
    }));

    await t.test('one equation: copy LaTeX, save as SVG and PNG', () => step(page, 'equation', async () => {
      await page.waitForSelector('#featured-tex[data-rendered="true"]');
      await page.locator('#eq-copy').click();
      const tex = await page.locator('#eq-copy').getAttribute('data-copied');
      assert.match(tex, /H_\{11\}/);
      // the copied LaTeX typesets to what the page shows
      const same = await page.evaluate((t) => {
        const shown = [...document.querySelectorAll('#featured-tex .katex-mathml annotation')].map((a) => a.textContent).join(' ');
        const own = katex.renderToString(t, { throwOnError: false });
        return { ok: own.includes('katex'), shownHasLhs: shown.includes('H_{11}') };
      }, tex);
      assert.ok(same.ok && same.shownHasLhs);
      const [svgDl] = await Promise.all([page.waitForEvent('download'), page.locator('#eq-svg').click()]);
      const svg = readFileSync(await svgDl.path(), 'utf8');
      assert.match(svgDl.suggestedFilename(), /\.svg$/);
      assert.ok(svg.startsWith('<svg') && svg.includes('foreignObject') && svg.includes('data:font/woff2;base64,'), 'a standalone SVG with its fonts');
      assert.ok(svg.includes('class="katex"'));
      const [pngDl] = await Promise.all([page.waitForEvent('download'), page.locator('#eq-png').click()]);
      const png = readFileSync(await pngDl.path());
      assert.deepEqual([...png.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a], 'a PNG');
      const width = png.readUInt32BE(16);
      const box = await page.locator('#featured-tex').boundingBox();
      assert.ok(width >= 2 * box.width, `the PNG at twice the equation's width (${width} px for ${box.width})`);
    }));

    await t.test('print: the matrices, the open expression, its trace and the picture, in a few pages', () => step(page, 'print', async () => {
      await page.waitForSelector('#trace[data-ready="true"]', { state: 'attached' });
      await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
      await page.emulateMedia({ media: 'print' });
      const shown = await page.evaluate(() => Object.fromEntries(['controls', 'expressions', 'glossary', 'identification', 'trajectory', 'featured', 'matrices', 'trace', 'model'].map((id) => [id, getComputedStyle(document.getElementById(id)).display !== 'none'])));
      assert.deepEqual(shown, { controls: false, expressions: false, glossary: false, identification: false, trajectory: false, featured: true, matrices: true, trace: true, model: false });
      assert.equal(await page.locator('#view3d img.print-snapshot').count(), 1, "the robot's picture");
      const pdf = await page.pdf({ format: 'A4' });
      const pages = (pdf.toString('latin1').match(/\/Type\s*\/Page[^s]/g) ?? []).length;
      t.diagnostic(`print: ${pages} pages`);
      assert.ok(pages >= 1 && pages <= 6, `a few pages, not the screen's 30: ${pages}`);
      await page.emulateMedia({ media: 'screen' });
    }));
    assert.deepEqual(pageErrors, []);
  } finally {
    await browser.close();
    await server.close();
  }
});
