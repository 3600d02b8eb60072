#!/usr/bin/env node
// scripts/bench_page.mjs — the classroom page's figures (issue 12, Measure), in headless Chromium with WebGL
// (SwiftShader); prints markdown tables. A benchmark, not a test: scripts/test.sh does not run it.
//
//   node scripts/bench_page.mjs [N] [--only load,slider,p1,shots] [--www DIR]
//
//   load    page load -> the first equation painted (window.symdynTimings.firstEquationPainted, ms since
//           navigation start), planar 2R and PUMA 560 (#robot=puma560), a fresh browser context per run
//   slider  slider input -> numbers on the page for the 7-DOF Panda arm (window.symdynTimings.live: from the
//           input event to the numbers shown; the page's own model once it is there), 60 moves per run
//   p1      the PUMA 560's P1 (278 reduced addends) opened in the list once the background reduction is done:
//           click -> every addend typeset -> the next frame painted; with where the time went: the worker's
//           develop, KaTeX calls (count, ms), style recalculations and layouts (count, ms, from the DevTools
//           protocol's Performance.getMetrics), script time, and the trace's steps
//   shots   screenshots of the laptop (1366 x 768, light and dark) and phone (390 x 844) layouts, planar 2R, and of
//           the classroom with the four-bar (its crank at 1.2 rad), into docs/screenshots/ (PNG)
// N runs per figure (default 3; or $BENCH_N). --www serves another copy of the page (a 'before' of a change:
// `git archive REV www | tar -x -C DIR`, then copy www/pkg and www/vendor into DIR/www). Needs: scripts/build-wasm.sh done (www/pkg, www/vendor),
// /usr/bin/chromium (or $SYMDYN_CHROMIUM), npm ci (playwright-core). $BENCH_MARKS=1 prints the page's timing marks
// after the click (p1).
//
// Results (this 2-core machine, load average 5-7 from other builds; medians; README "The page"):
//   load -> first equation painted: planar 2R 1.0 s, PUMA 560 1.8 s
//   slider -> numbers, Panda arm: median 1.1 ms, p90 2.4 ms, max 10.8 ms (300 moves)
//   PUMA P1 reduced, click -> first screenful / every addend: 0.6-1.5 s / 1.5-1.8 s
//     (before the P1 work, same runs, --www of commit 766c64e: 1.7-2.7 s / 2.7-3.6 s)
import { mkdirSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer } from './serve.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const CHROMIUM = process.env.SYMDYN_CHROMIUM ?? '/usr/bin/chromium';
const ARGS = ['--headless', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
  '--disable-background-networking', '--disable-component-update', '--no-first-run', '--disable-quic', '--disable-sync'];
const TIMEOUT = 180000;
const PANDA = path.join(ROOT, 'tests/data/reference/urdf/panda_arm.urdf');
const SHOTS = path.join(ROOT, 'docs/screenshots');

const argv = process.argv.slice(2);
const N = Number(argv.find((a) => /^\d+$/.test(a)) ?? process.env.BENCH_N ?? 3);
const onlyArg = argv.indexOf('--only');
const wwwArg = argv.indexOf('--www');
const WWW = wwwArg >= 0 ? path.resolve(argv[wwwArg + 1]) : path.join(ROOT, 'www');
const ONLY = new Set((onlyArg >= 0 ? argv[onlyArg + 1] : 'load,slider,p1,shots').split(','));

const median = (xs) => {
  const s = xs.filter((x) => x != null && Number.isFinite(x)).sort((a, b) => a - b);
  if (!s.length) return null;
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
};
const q = (xs, p) => {
  const s = xs.filter(Number.isFinite).sort((a, b) => a - b);
  return s.length ? s[Math.min(s.length - 1, Math.floor(p * s.length))] : null;
};
const f0 = (x) => (x == null ? '—' : String(Math.round(x)));
const f1 = (x) => (x == null ? '—' : x.toFixed(1));
const range = (xs, f = f0) => {
  const s = xs.filter(Number.isFinite);
  return s.length ? `${f(median(s))} (${f(Math.min(...s))}–${f(Math.max(...s))})` : '—';
};
function table(rows) {
  const w = rows[0].map((_, i) => Math.max(...rows.map((r) => String(r[i]).length)));
  const fmt = (r) => `| ${r.map((c, i) => String(c).padEnd(w[i])).join(' | ')} |`;
  return [fmt(rows[0]), `|${w.map((n) => '-'.repeat(n + 2)).join('|')}|`, ...rows.slice(1).map(fmt)].join('\n');
}

async function firstEquation(browser, url) {
  const ctx = await browser.newContext({ viewport: { width: 1366, height: 768 } });
  const page = await ctx.newPage();
  await page.goto(url);
  await page.waitForSelector('#featured-tex[data-rendered="true"] .katex', { timeout: TIMEOUT });
  await page.waitForFunction(() => window.symdynTimings.firstEquationPainted != null, null, { timeout: TIMEOUT });
  const ms = await page.evaluate(() => window.symdynTimings.firstEquationPainted);
  await ctx.close();
  return ms;
}

async function sliderLatency(browser, url) {
  const ctx = await browser.newContext({ viewport: { width: 1366, height: 768 } });
  const page = await ctx.newPage();
  await page.goto(url);
  await page.waitForSelector('body[data-first-rendered="true"]', { timeout: TIMEOUT });
  const seq = await page.evaluate(() => document.body.dataset.seq);
  await page.setInputFiles('#file-input', PANDA);
  await page.waitForFunction((s) => document.body.dataset.seq !== s && document.body.dataset.state === 'ready', seq, { timeout: TIMEOUT });
  // the page's own model (small robots): generated when the page is idle
  await page.waitForFunction(() => document.getElementById('live').dataset.where === 'page', null, { timeout: TIMEOUT });
  const joint = await page.evaluate(() => document.querySelector('#sliders input[type=range][data-joint]').dataset.joint);
  await page.evaluate(() => (window.symdynTimings.live.length = 0));
  for (let k = 0; k < 60; k++) {
    await page.locator(`#sliders input[data-joint="${joint}"]`).evaluate((i, v) => {
      i.value = String(v);
      i.dispatchEvent(new Event('input', { bubbles: true }));
    }, -1 + (2 * k) / 59);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));
  }
  const live = await page.evaluate(() => window.symdynTimings.live.map((l) => l.ms));
  await ctx.close();
  return live;
}

async function pumaP1(browser, url) {
  const ctx = await browser.newContext({ viewport: { width: 1366, height: 768 } });
  const page = await ctx.newPage();
  const cdp = await ctx.newCDPSession(page);
  await cdp.send('Performance.enable');
  await page.goto(`${url}#robot=puma560&mode=numeric&expr=H11`);
  await page.waitForSelector('body[data-first-rendered="true"]', { timeout: TIMEOUT });
  await page.waitForFunction(() => document.body.dataset.reducedSeq === document.body.dataset.seq, null, { timeout: TIMEOUT });
  // the background rendering settled: 1 s without a long task
  await page.evaluate(() => new Promise((resolve) => {
    let last = performance.now();
    new PerformanceObserver((l) => (last = Math.max(last, ...l.getEntries().map((e) => e.startTime + e.duration)))).observe({ type: 'longtask', buffered: true });
    const tick = () => (performance.now() - last > 1000 ? resolve() : setTimeout(tick, 100));
    tick();
  }));
  await page.evaluate(() => {
    const c = (window.__katexCalls = { n: 0, ms: 0 });
    for (const k of ['render', 'renderToString']) {
      const f = window.katex[k];
      window.katex[k] = function (...a) {
        const t = performance.now();
        try {
          return f.apply(this, a);
        } finally {
          c.n++;
          c.ms += performance.now() - t;
        }
      };
    }
  });
  const d = page.locator('#expr-list details.expr[data-name="P1"]');
  await d.scrollIntoViewIfNeeded();
  // the scroll's frames done: two frames and 500 ms without a long task
  await page.evaluate(() => new Promise((resolve) => {
    let last = performance.now();
    new PerformanceObserver((l) => (last = Math.max(last, ...l.getEntries().map((e) => e.startTime + e.duration)))).observe({ type: 'longtask' });
    requestAnimationFrame(() => requestAnimationFrame(() => {
      const tick = () => (performance.now() - last > 500 ? resolve() : setTimeout(tick, 50));
      tick();
    }));
  }));
  const metrics = async () => Object.fromEntries((await cdp.send('Performance.getMetrics')).metrics.map((m) => [m.name, m.value]));
  const m0 = await metrics();
  const t0 = await page.evaluate(() => performance.now());
  await d.locator('summary').click();
  await page.waitForFunction(() => document.querySelector('#expr-list details.expr[data-name="P1"] .after .tex-flow .tex-addend'), null, { timeout: TIMEOUT, polling: 'raf' });
  const tFirst = await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => setTimeout(() => r(performance.now()), 0))));
  await page.waitForFunction(() => {
    const f = document.querySelector('#expr-list details.expr[data-name="P1"] .after .tex-flow');
    return f && f.querySelectorAll('.tex-addend').length === Number(f.dataset.addends);
  }, null, { timeout: TIMEOUT, polling: 'raf' });
  const tAll = await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => setTimeout(() => r(performance.now()), 0))));
  // the trace of P1 (the open expression) comes after the reduced form; wait for it too
  await page.waitForSelector('#trace[data-name="P1"][data-ready]', { state: 'attached', timeout: TIMEOUT });
  const tTrace = await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => setTimeout(() => r(performance.now()), 0))));
  const m1 = await metrics();
  if (process.env.BENCH_MARKS) console.log((await page.evaluate((t) => window.symdynTimings.marks.filter((m) => m.end >= t).map((m) => `${Math.round(m.start - t)}..${Math.round(m.end - t)} ${m.name}`), t0)).join('\n'));
  const info = await page.evaluate(() => ({
    katex: window.__katexCalls,
    develop: window.symdynTimings.develops.filter((x) => x.name === 'P1').map((x) => x.ms)[0] ?? null,
    addends: Number(document.querySelector('#expr-list details.expr[data-name="P1"] .after .tex-flow').dataset.addends),
    steps: Number(document.getElementById('trace').dataset.steps ?? 0),
    stepsListed: document.querySelectorAll('#trace li').length,
    nodes: document.getElementsByTagName('*').length,
  }));
  await ctx.close();
  const dm = (k) => (m1[k] ?? 0) - (m0[k] ?? 0);
  return {
    ms: tAll - t0,
    firstMs: tFirst - t0,
    traceMs: tTrace - t0,
    developMs: info.develop,
    katexCalls: info.katex.n,
    katexMs: info.katex.ms,
    layouts: dm('LayoutCount'),
    layoutMs: dm('LayoutDuration') * 1000,
    styles: dm('RecalcStyleCount'),
    styleMs: dm('RecalcStyleDuration') * 1000,
    scriptMs: dm('ScriptDuration') * 1000,
    taskMs: dm('TaskDuration') * 1000,
    addends: info.addends,
    steps: info.steps,
    stepsListed: info.stepsListed,
    nodes: info.nodes,
  };
}

async function screenshots(browser, url) {
  mkdirSync(SHOTS, { recursive: true });
  const out = [];
  for (const [name, viewport, extra] of [['laptop-1366x768', { width: 1366, height: 768 }, {}], ['phone-390x844', { width: 390, height: 844 }, { isMobile: true, hasTouch: true }],
    ['laptop-dark-1366x768', { width: 1366, height: 768 }, { colorScheme: 'dark' }]]) {
    const ctx = await browser.newContext({ viewport, deviceScaleFactor: 1, ...extra });
    const page = await ctx.newPage();
    await page.goto(url);
    await page.waitForSelector('body[data-first-rendered="true"]', { timeout: TIMEOUT });
    await page.waitForSelector('#view3d[data-ready="true"]', { timeout: TIMEOUT });
    await page.waitForFunction(() => Number(document.getElementById('live').dataset.evals ?? 0) > 0, null, { timeout: TIMEOUT });
    await page.waitForFunction(() => document.body.dataset.reducedSeq === document.body.dataset.seq, null, { timeout: TIMEOUT });
    await page.waitForTimeout(500);
    const file = path.join(SHOTS, `${name}.png`);
    await page.screenshot({ path: file });
    out.push(path.relative(ROOT, file));
    if (name === 'laptop-1366x768') {
      // a closed chain: the four-bar's crank moved, its passive joints completed
      const seq = await page.evaluate(() => document.body.dataset.seq);
      await page.setInputFiles('#file-input', path.join(ROOT, 'tests/data/loops/fourbar.urdf'));
      await page.waitForFunction((s) => document.body.dataset.seq !== s && document.getElementById('live').dataset.closure === 'ok', seq, { timeout: TIMEOUT });
      await page.waitForSelector('#view3d[data-ready="true"]', { timeout: TIMEOUT });
      await page.locator('#sliders input[data-joint="crank"]').evaluate((i) => {
        i.value = '1.2';
        i.dispatchEvent(new Event('input', { bubbles: true }));
      });
      await page.waitForTimeout(800);
      await page.locator('#classroom').scrollIntoViewIfNeeded();
      const f2 = path.join(SHOTS, 'laptop-fourbar.png');
      await page.locator('#classroom').screenshot({ path: f2 });
      out.push(path.relative(ROOT, f2));
    }
    await ctx.close();
  }
  return out;
}

async function main() {
  const { chromium } = await import('playwright-core');
  const server = await startServer({ port: 0, root: WWW });
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: ARGS });
  const url = server.url;
  try {
    if (ONLY.has('load')) {
      const planar = [];
      const puma = [];
      for (let k = 0; k < N; k++) {
        planar.push(await firstEquation(browser, url));
        puma.push(await firstEquation(browser, `${url}#robot=puma560&mode=numeric&expr=H11`));
      }
      console.log(`\nPage load -> first equation painted (ms since navigation start; median (min–max) of ${N}):\n`);
      console.log(table([['robot', 'ms'], ['planar 2R (H11)', range(planar)], ['PUMA 560 (H11)', range(puma)]]));
    }
    if (ONLY.has('slider')) {
      const all = [];
      for (let k = 0; k < N; k++) all.push(...(await sliderLatency(browser, url)));
      console.log(`\nSlider -> numbers, Panda arm (7 DOF), ${all.length} moves over ${N} runs (ms; target 16 ms, one frame):\n`);
      console.log(table([['median', 'p90', 'max'], [f1(median(all)), f1(q(all, 0.9)), f1(Math.max(...all))]]));
    }
    if (ONLY.has('p1')) {
      const runs = [];
      for (let k = 0; k < N; k++) runs.push(await pumaP1(browser, url));
      const col = (k, f = f0) => range(runs.map((r) => r[k]), f);
      console.log(`\nPUMA 560 P1 reduced (${runs[0].addends} addends), click -> every addend painted; median (min–max) of ${N}:\n`);
      console.log(table([
        ['figure', 'value'],
        ['click -> the first screenful painted, ms', col('firstMs')],
        ['click -> every addend painted, ms', col('ms')],
        ['click -> the trace listed too, ms', col('traceMs')],
        ['develop in the worker (lookup after the background reduction), ms', col('developMs')],
        ['KaTeX calls / ms', `${col('katexCalls')} / ${col('katexMs')}`],
        ['style recalculations / ms', `${col('styles')} / ${col('styleMs')}`],
        ['layouts / ms', `${col('layouts')} / ${col('layoutMs')}`],
        ['script ms (main thread)', col('scriptMs')],
        ['main-thread task ms', col('taskMs')],
        ['trace steps (listed at once)', `${col('steps')} (${col('stepsListed')})`],
        ['DOM elements after', col('nodes')],
      ]));
    }
    if (ONLY.has('shots')) {
      const files = await screenshots(browser, url);
      console.log(`\nScreenshots: ${files.join(', ')}`);
    }
  } finally {
    await browser.close();
    await server.close();
  }
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
