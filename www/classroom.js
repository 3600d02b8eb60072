// The classroom part of the page: the 3D view (#view3d), the sliders (sliders.js) and the live numbers (live.js)
// from the wasm model's eval at the sliders' state. Small robots (up to 7 DOF, generated fast): the same wasm
// model generated once more in the page when it is idle, evaluated synchronously in the slider's input handler
// (microseconds). Until then, and for big robots: a worker of its own (the eval worker: the robot generated
// again there, numeric parameters), never behind a develop in the model worker, at most one eval in flight,
// moves meanwhile coalesced into one eval of the latest state. The 3D view renders once per animation frame.
// #live[data-where] says which ('page' or 'worker').
//
// A closed chain (a model with loops): the sliders are its driven joints; each update completes the pose
// through Model.eval's closed-chain completion (closedchain.js: continuation from the last pose that closed),
// and the 3D view, the passive joints' values and the numbers show that completed pose. When the loops cannot
// close at a slider's value the page says so next to that slider and keeps the last pose that closed
// (#live[data-closure] is 'ok' or 'failed').

import { closedSpec, closedStep } from './closedchain.js';
import { buildSliders, jointLimits, clampTo, setSlider, showPassive, closureMessage, applyPreset, PRESETS, fmtJoint } from './sliders.js';
import { buildLive, showLive, refreshLiveDigits } from './live.js';
import { BASE_SLIDER_NAMES, withBaseLimits, configOf, basePose } from './floating.js';
import { page } from './state.js';
import { $, el } from './dom.js';

const MAIN_THREAD_MAX_DOF = 7; // up to this many DOF the live numbers come from a model in the page itself
const MAIN_THREAD_MAX_GENERATE_MS = 2000; // ... unless the worker took longer than this to generate it (a one-off pause when idle)

const C = page.classroom;

/** Once at start-up: c = { makeWorker, measure, timings }. */
export function initClassroom(c) {
  C.ctx = c;
  C.ctx.timings.live = [];
  $('motion-preset').replaceChildren(...Object.entries(PRESETS).map(([k, p]) => el('option', { value: k, text: p.label })));
  $('motion-preset').addEventListener('change', () => {
    applyPreset(C.robot);
    mark();
    schedule();
  });
  $('frames').addEventListener('change', (ev) => C.view?.setFrames(ev.target.checked));
  // the joint of the slider in use keeps its label in the 3D view
  $('sliders').addEventListener('focusin', (ev) => {
    const name = ev.target?.dataset?.joint;
    if (name != null) C.view?.select(name);
  });
  $('reset-pose').addEventListener('click', () => {
    const robot = C.robot;
    if (!robot) return;
    const driven = robot.closed ? robot.closed.active : robot.dofNames.map((_, i) => i);
    for (const i of driven) {
      robot.q[i] = clampTo(robot, i, 0);
      setSlider(robot, i);
    }
    robot.lastMoved = driven[0];
    mark();
    schedule();
  });
}

/**
 * A robot is shown (a load succeeded). `key` identifies the robot itself (the same robot in the other mode keeps
 * the sliders and the view). `closure`: Model.closure() (null for a tree).
 */
export function showRobot({ key, source, urdf, dofNames, robotName, deferHeavy, generateMs, closure, floating }) {
  $('classroom').hidden = false;
  const old = C.robot;
  if (old && old.key === key && old.dofNames.join('\n') === dofNames.join('\n')) return;
  const n = dofNames.length;
  if (C.local) {
    C.local.model.free();
    C.local = null;
  }
  const limits = floating ? withBaseLimits(jointLimits(urdf ?? '', dofNames)) : jointLimits(urdf ?? '', dofNames);
  const robot = {
    key, source, urdf, dofNames, robotName, generateMs, limits, floating: !!floating,
    // a floating base's position sliders are not its velocity coordinates: their own names
    sliderNames: floating ? [...BASE_SLIDER_NAMES, ...dofNames.slice(BASE_SLIDER_NAMES.length)] : dofNames,
    q: new Float64Array(n), dq: new Float64Array(n), ddq: new Float64Array(n),
    closed: closure?.active?.length ? closedSpec(dofNames, closure, limits) : null,
    good: null, // a closed chain: the last completed q (the pose on the screen)
    lastMoved: null, // a closed chain: the driven joint moved last (where a closure failure is said)
  };
  C.robot = robot;
  for (let i = 0; i < n; i++) robot.q[i] = clampTo(robot, i, 0);
  C.scale = { tau: 1e-9, hg: 1e-9 };
  const live = $('live');
  delete live.dataset.closure;
  delete live.dataset.state;
  buildSliders(robot, (i) => {
    robot.lastMoved = i;
    C.view?.select(robot.dofNames[i]);
    mark();
    schedule();
  });
  buildLive(robot);
  applyPreset(robot);
  mark();
  // the eval worker and the 3D view: after the first equation is on screen
  const heavy = () => {
    if (C.robot !== robot) return;
    startEval();
    startView();
  };
  if (deferHeavy) deferHeavy.then(heavy);
  else heavy();
}

function mark() {
  C.inputT ??= performance.now();
}

/** Joint values by name for the 3D view. */
const jointValues = (robot, q) => Object.fromEntries(robot.dofNames.map((n, i) => [n, q[i]]));

/** The state changed: show it (at once with the page's model, else through the eval worker). */
function schedule() {
  const robot = C.robot;
  if (!robot) return;
  // a tree moves at once; a closed chain when its pose is completed
  if (C.view && !robot.closed) {
    C.view.setJoints(jointValues(robot, robot.q));
    C.view.setBase?.(basePose(robot, robot.q));
  }
  if (C.local?.robot === robot) {
    runLocal();
    return;
  }
  // throttled: at most one eval in flight (a reply takes well under a frame); moves meanwhile are coalesced
  // into one eval of the latest state when the reply comes
  if (C.evalBusy) {
    C.evalDirty = true;
    return;
  }
  runEval();
}

/** Small robots: the model generated once more in the page (when idle), so a slider move is evaluated at once. */
function startLocal() {
  const mine = C.robot;
  if (!mine.urdf || mine.dofNames.length > MAIN_THREAD_MAX_DOF || !(mine.generateMs <= MAIN_THREAD_MAX_GENERATE_MS)) return;
  C.wasmPage ??= import('./pkg/symdyn.js').then(async (m) => {
    const module = await (window.__symdynBoot?.module ?? null);
    await m.default(module ? { module_or_path: module } : undefined);
    return m;
  });
  C.wasmPage.then((m) => new Promise((resolve) => (window.requestIdleCallback ?? setTimeout)(() => resolve(m), { timeout: 1000 }))).then((m) => {
    if (C.robot !== mine) return;
    const t = performance.now();
    const model = m.generate(mine.urdf, { symbolic: false, floatingBase: mine.floating });
    C.ctx.measure('page: live model generated', t);
    if (C.robot !== mine || model.dofNames.join('\n') !== mine.dofNames.join('\n')) {
      model.free();
      return;
    }
    C.local = { robot: mine, model };
    $('live').dataset.where = 'page';
  }).catch((e) => C.ctx.measure(`page: live model unavailable (${e.message})`, performance.now()));
}

/** The state handed to Model.eval (copies: the sliders may move before the numbers are shown). */
const snapshot = (robot) => ({ q: configOf(robot, robot.q), dq: Float64Array.from(robot.dq), ddq: Float64Array.from(robot.ddq) });

function record(t0, rec) {
  if (t0 == null) return;
  C.ctx.timings.live.push({ ms: performance.now() - t0, ...rec });
  if (C.ctx.timings.live.length > 500) C.ctx.timings.live.shift();
}

function runLocal() {
  const robot = C.robot;
  const t0 = C.inputT ?? performance.now();
  C.inputT = null;
  const s = snapshot(robot);
  try {
    const t = performance.now();
    if (robot.closed) {
      const out = closedStep(C.local.model, robot.closed, robot.good, s.q, s.dq, s.ddq);
      const evalMs = performance.now() - t;
      showClosed(robot, out, s);
      record(t0, { evalRoundTripMs: 0, evalMs, dof: s.q.length, where: 'page' });
      return;
    }
    const r = C.local.model.eval(s.q, s.dq, s.ddq);
    const evalMs = performance.now() - t;
    showLive(robot, r, s);
    record(t0, { evalRoundTripMs: 0, evalMs, dof: s.q.length, where: 'page' });
    $('live-status').textContent = '';
  } catch (e) {
    $('live-status').textContent = `Live numbers: ${e.message}`;
  }
}

function startEval() {
  startLocal();
  $('live').dataset.where = 'worker';
  if (!C.evalWorker || C.evalWorker.dead) C.evalWorker = C.ctx.makeWorker();
  const mine = C.robot;
  const t = performance.now();
  C.evalLoad = C.evalWorker.call('load', { source: mine.source, options: { symbolic: false, floatingBase: mine.floating }, evalOnly: true });
  C.evalLoad.then(() => {
    C.ctx.measure('eval worker: robot generated', t);
    if (C.robot === mine) schedule();
  }, (e) => {
    if (C.robot === mine) $('live-status').textContent = `Live numbers unavailable: ${e.message}`;
  });
}

async function runEval() {
  const robot = C.robot;
  if (!robot || !C.evalLoad) return;
  C.evalBusy = true;
  C.evalDirty = false;
  const s = snapshot(robot);
  const t0 = C.inputT;
  C.inputT = null;
  try {
    await C.evalLoad;
    if (C.robot !== robot) return;
    const t = performance.now();
    if (robot.closed) {
      const out = await C.evalWorker.call('evalClosed', { spec: robot.closed, good: robot.good, q: s.q, dq: s.dq, ddq: s.ddq });
      if (C.robot !== robot) return;
      showClosed(robot, out, s);
      record(t0, { evalRoundTripMs: performance.now() - t, evalMs: out.evalMs, dof: s.q.length });
      return;
    }
    const r = await C.evalWorker.call('eval', { q: s.q, dq: s.dq, ddq: s.ddq });
    if (C.robot !== robot) return;
    showLive(robot, r, s);
    record(t0, { evalRoundTripMs: performance.now() - t, evalMs: r.evalMs, dof: s.q.length });
    $('live-status').textContent = '';
  } catch (e) {
    if (C.robot === robot) $('live-status').textContent = `Live numbers: ${e.message}`;
  } finally {
    C.evalBusy = false;
    if (C.robot === robot && C.evalDirty) schedule();
  }
}

/**
 * A closed chain's update: out = closedStep(...) ({r, guess} of the last pose that closed, and error/at when the
 * target did not close). The completed pose goes to the view, the passive joints and the numbers; a failure is
 * said next to the slider moved last, and the last good pose stays.
 */
function showClosed(robot, out, s) {
  const live = $('live');
  const first = !robot.good;
  if (out.r) {
    robot.good = Float64Array.from(out.r.q);
    showLive(robot, out.r, { q: out.guess, dq: s.dq, ddq: s.ddq });
    showPassive(robot, robot.good);
    C.view?.setJoints(jointValues(robot, robot.good));
    if (first) {
      C.view?.fit(); // framed on the closed pose, not the tree's zero pose
      // the first pose that closed may have moved the driven joints from where the sliders were
      for (const i of robot.closed.active) {
        robot.q[i] = robot.good[i];
        setSlider(robot, i);
      }
    }
  }
  $('live-status').textContent = '';
  if (!out.error) {
    live.dataset.closure = 'ok';
    closureMessage(robot, null, null);
    return;
  }
  live.dataset.closure = 'failed';
  const i = robot.lastMoved ?? robot.closed.active[0];
  const name = robot.dofNames[i];
  if (!robot.good) {
    closureMessage(robot, i, `The loops do not close near this pose, so there is nothing to show: ${out.error}`);
    return;
  }
  // the driven joint asked for, and where on the way there the loops stopped closing
  const stop = out.at && Math.abs(out.at[i] - s.q[i]) > 1e-12 ? ` (they stop closing between ${fmtJoint(robot, i, robot.good[i])} and ${fmtJoint(robot, i, out.at[i])})` : '';
  closureMessage(robot, i, `The loops cannot close at ${name} = ${fmtJoint(robot, i, s.q[i])}${stop}; showing the last pose that closes ` +
    `(${name} = ${fmtJoint(robot, i, robot.good[i])}). ${out.error}`);
}

/** Digits changed: the matrix follows (tau and h_G keep 12 digits). */
export function refreshDigits() {
  refreshLiveDigits(C.robot);
}

function startView() {
  const host = $('view3d-canvas');
  const note = $('view3d-note');
  const robot = C.robot;
  C.view?.dispose();
  C.view = null;
  delete $('view3d').dataset.ready;
  delete host.dataset.rendered;
  if (!robot.urdf) {
    note.textContent = 'No URDF text for the 3D view.';
    return;
  }
  C.viewModule ??= import('./view3d.js');
  C.viewModule.then((m) => {
    if (C.robot !== robot) return;
    if (!m.webglAvailable()) {
      note.textContent = 'This browser has no WebGL: the 3D view is off (the sliders and live numbers still work).';
      return;
    }
    try {
      const view = new m.RobotView(host, robot.urdf);
      C.view = view;
      window.symdynView = view; // test hook: symdynView.sample()
      view.setFrames($('frames').checked);
      // a closed chain shows its completed pose (none yet: the tree at the sliders until the first completion)
      view.setJoints(jointValues(robot, robot.good ?? robot.q));
      if (robot.good) view.fit();
      note.textContent = view.standIns ? `Links without drawable geometry (meshes are not loaded) are drawn as grey capsules (${view.standIns}).` : '';
      $('view3d').dataset.ready = 'true';
    } catch (e) {
      note.textContent = `3D view unavailable: ${e.message}`;
    }
  }, (e) => {
    note.textContent = `3D view unavailable: ${e.message}`;
  });
}

/** The robot shown in the classroom (null before the first load): {dofNames, limits, q, dq, ddq, closed, ...}. */
export function classroomRobot() {
  return C.robot;
}

/** Put the sliders (q, and q̇ q̈ through the custom preset when given) at a state and show it. */
export function setPose(q, dq, ddq) {
  const robot = C.robot;
  if (!robot) return;
  const driven = robot.closed ? robot.closed.active : robot.dofNames.map((_, i) => i);
  for (const i of driven) {
    if (!Number.isFinite(q?.[i])) continue;
    robot.q[i] = clampTo(robot, i, q[i]);
    setSlider(robot, i);
  }
  if (dq && ddq) {
    for (let i = 0; i < robot.dq.length; i++) {
      robot.dq[i] = Number.isFinite(dq[i]) ? dq[i] : 0;
      robot.ddq[i] = Number.isFinite(ddq[i]) ? ddq[i] : 0;
    }
  }
  robot.lastMoved = driven[0];
  mark();
  schedule();
}

/** Model.eval at a state with the classroom's model (the page's own when ready, else the eval worker's). */
export async function evaluateAt(q, dq, ddq) {
  const robot = C.robot;
  const config = configOf(robot, q);
  if (C.local?.robot === robot) return C.local.model.eval(config, dq, ddq);
  if (!C.evalLoad) throw new Error('the live model is not loaded yet');
  await C.evalLoad;
  return C.evalWorker.call('eval', { q: config, dq, ddq });
}
