// The trajectory view (#trajectory): a motion of the robot (a sine sweep of every joint about the sliders'
// pose, or a point-to-point quintic between two poses set with the sliders), played in the 3D view, and each
// joint's τ(t) plotted (uPlot) with its parts stacked: H(q) q̈ (inertia), n = q̇ᵀ C q̇ (Coriolis and
// centrifugal), h_G (gravity); their sum is τ. The parts come from Model.eval at every sample (M, n, g).
// Test hook: window.symdynTrajectory = { samples: [{t, q, dq, ddq, inertia, coriolis, gravity, tau}], ... }.

import uPlot from 'uplot';
import { classroomRobot, evaluateAt, setPose } from './classroom.js';
import { fmtNumber } from './texflow.js';
import { $, el } from './dom.js';

const SAMPLES = 121;
const MAX_PLOTS = 12; // joints plotted (the first ones of a larger robot)
const COLORS = { gravity: '#2f7d32', coriolis: '#b35c00', inertia: '#1f56b8', tau: '#111' };

const T = { kind: 'sine', duration: 2, start: null, end: null, samples: [], plots: [], timer: 0, seq: 0 };

/** The motion at time t: q, q̇, q̈ per DOF. */
export function motionAt(m, t) {
  const n = m.q0.length;
  const q = new Float64Array(n);
  const dq = new Float64Array(n);
  const ddq = new Float64Array(n);
  if (m.kind === 'sine') {
    // q_i = q0_i + A_i sin(ω t), one period over the duration
    const w = (2 * Math.PI) / m.duration;
    for (let i = 0; i < n; i++) {
      q[i] = m.q0[i] + m.amp[i] * Math.sin(w * t);
      dq[i] = m.amp[i] * w * Math.cos(w * t);
      ddq[i] = -m.amp[i] * w * w * Math.sin(w * t);
    }
  } else {
    // quintic: s = 10 u³ − 15 u⁴ + 6 u⁵ (rest to rest: zero velocity and acceleration at both ends)
    const D = m.duration;
    const u = Math.min(1, Math.max(0, t / D));
    const s = u ** 3 * (10 - 15 * u + 6 * u * u);
    const ds = (30 * u * u * (1 - u) ** 2) / D;
    const dds = (60 * u * (1 - u) * (1 - 2 * u)) / (D * D);
    for (let i = 0; i < n; i++) {
      const d = m.q1[i] - m.q0[i];
      q[i] = m.q0[i] + d * s;
      dq[i] = d * ds;
      ddq[i] = d * dds;
    }
  }
  return { q, dq, ddq };
}

function motion() {
  const robot = classroomRobot();
  const n = robot.dofNames.length;
  if (T.kind === 'sine') {
    // amplitude: a quarter of each joint's range, kept inside the range about the sliders' pose
    const amp = robot.limits.map((l, i) => Math.max(0, Math.min((l.upper - l.lower) / 4, robot.q[i] - l.lower, l.upper - robot.q[i])));
    return { kind: 'sine', duration: T.duration, q0: Float64Array.from(robot.q), amp };
  }
  return { kind: 'quintic', duration: T.duration, q0: Float64Array.from(T.start ?? new Float64Array(n)), q1: Float64Array.from(T.end ?? robot.q) };
}

/** Sample the motion and evaluate the model at every sample: the parts of τ. */
async function compute() {
  const robot = classroomRobot();
  if (!robot) return;
  const seq = ++T.seq;
  const status = $('traj-status');
  if (robot.closed) {
    status.textContent = 'Trajectories are for open chains (a closed chain\'s passive joints follow its loops).';
    return;
  }
  if (robot.floating) {
    // a floating base's velocities are its twist, not the rates of its position sliders
    status.textContent = 'Trajectories are for a fixed base: untick “floating base” to plot one.';
    return;
  }
  if (T.kind === 'quintic' && !(T.start && T.end)) {
    status.textContent = 'Set the start and the end pose with the sliders first.';
    return;
  }
  const m = motion();
  const n = robot.dofNames.length;
  status.textContent = 'computing…';
  const samples = [];
  try {
    for (let k = 0; k < SAMPLES; k++) {
      const t = (m.duration * k) / (SAMPLES - 1);
      const s = motionAt(m, t);
      const r = await evaluateAt(s.q, s.dq, s.ddq);
      if (seq !== T.seq || classroomRobot() !== robot) return;
      const inertia = new Float64Array(n);
      for (let i = 0; i < n; i++) {
        let x = 0;
        for (let j = 0; j < n; j++) x += r.M[i * n + j] * s.ddq[j];
        inertia[i] = x;
      }
      samples.push({ t, q: s.q, dq: s.dq, ddq: s.ddq, inertia, coriolis: Float64Array.from(r.n), gravity: Float64Array.from(r.g), tau: Float64Array.from(r.tau) });
    }
  } catch (e) {
    status.textContent = `Could not evaluate the motion: ${e.message}`;
    return;
  }
  T.samples = samples;
  T.motion = m;
  window.symdynTrajectory = { samples, motion: m, dofNames: robot.dofNames };
  plot(robot, samples);
  status.textContent = `${SAMPLES} samples over ${m.duration} s: τ = H(q) q̈ + q̇ᵀ C q̇ + h_G, the parts stacked.`;
  $('trajectory').dataset.ready = 'true';
}

/** One uPlot per joint: gravity, + Coriolis, + inertia stacked as bands; τ drawn over them. */
function plot(robot, samples) {
  for (const p of T.plots) p.destroy();
  T.plots = [];
  const box = $('traj-plots');
  box.replaceChildren();
  const t = samples.map((s) => s.t);
  const width = Math.max(240, Math.min(560, box.clientWidth || 480));
  robot.dofNames.slice(0, MAX_PLOTS).forEach((name, i) => {
    const g = samples.map((s) => s.gravity[i]);
    const gc = samples.map((s) => s.gravity[i] + s.coriolis[i]);
    const gci = samples.map((s) => s.gravity[i] + s.coriolis[i] + s.inertia[i]);
    const tau = samples.map((s) => s.tau[i]);
    const host = el('figure', { class: 'traj-plot' }, el('figcaption', {}, el('span', { class: 'q-sym', text: `τ${i + 1}` }), ' ', el('span', { class: 'joint-name', text: name })));
    host.dataset.joint = name;
    box.append(host);
    const fill = (c) => `${c}55`;
    const opts = {
      width,
      height: 170,
      scales: { x: { time: false } },
      axes: [{ label: 't (s)' }, { label: robot.limits[i].kind === 'prismatic' ? 'N' : 'N m', values: (u, v) => v.map((x) => fmtNumber(x, 3)) }],
      series: [
        {},
        { label: 'gravity h_G', stroke: COLORS.gravity, fill: fill(COLORS.gravity), value: (u, v) => (v == null ? '' : fmtNumber(v, 4)) },
        { label: '+ Coriolis q̇ᵀCq̇', stroke: COLORS.coriolis, value: (u, v) => (v == null ? '' : fmtNumber(v, 4)) },
        { label: '+ inertia H q̈', stroke: COLORS.inertia, value: (u, v) => (v == null ? '' : fmtNumber(v, 4)) },
        { label: 'τ', stroke: COLORS.tau, width: 2, dash: [4, 3], value: (u, v) => (v == null ? '' : fmtNumber(v, 4)) },
      ],
      // the band between two cumulative sums is that part
      bands: [{ series: [2, 1], fill: fill(COLORS.coriolis) }, { series: [3, 2], fill: fill(COLORS.inertia) }],
    };
    T.plots.push(new uPlot(opts, [t, g, gc, gci, tau], host));
  });
  if (robot.dofNames.length > MAX_PLOTS) box.append(el('p', { class: 'note', text: `The first ${MAX_PLOTS} joints of ${robot.dofNames.length} are plotted.` }));
}

/** Play the motion in the 3D view (and the live numbers): real time, once. */
function play() {
  const button = $('traj-play');
  if (T.timer) {
    cancelAnimationFrame(T.timer);
    T.timer = 0;
    button.textContent = '▶ Play in 3D';
    return;
  }
  if (!T.samples.length) return;
  const m = T.motion;
  const t0 = performance.now();
  button.textContent = '⏸ Stop';
  const frame = () => {
    const t = (performance.now() - t0) / 1000;
    const s = motionAt(m, Math.min(t, m.duration));
    setPose(s.q, s.dq, s.ddq);
    $('traj-time').textContent = `t = ${Math.min(t, m.duration).toFixed(2)} s`;
    if (t < m.duration) T.timer = requestAnimationFrame(frame);
    else {
      T.timer = 0;
      button.textContent = '▶ Play in 3D';
    }
  };
  T.timer = requestAnimationFrame(frame);
}

/** The trajectory's settings, for a shared link: {kind, duration, start, end}. */
export function trajectorySettings() {
  return { kind: T.kind, duration: T.duration, start: T.start && Array.from(T.start), end: T.end && Array.from(T.end) };
}

/** Settings from a shared link; computed when complete. */
export function applyTrajectorySettings(s) {
  if (!s) return;
  if (s.kind === 'sine' || s.kind === 'quintic') T.kind = s.kind;
  if (Number.isFinite(s.duration) && s.duration > 0 && s.duration <= 60) T.duration = s.duration;
  T.start = s.start ? Float64Array.from(s.start) : null;
  T.end = s.end ? Float64Array.from(s.end) : null;
  syncControls();
}

function syncControls() {
  $('traj-kind').value = T.kind;
  $('traj-duration').value = String(T.duration);
  $('traj-quintic').hidden = T.kind !== 'quintic';
  const robot = classroomRobot();
  const pose = (q) => (q && robot ? robot.dofNames.map((_, i) => fmtNumber(q[i], 3)).join(', ') : 'not set');
  $('traj-start-pose').textContent = pose(T.start);
  $('traj-end-pose').textContent = pose(T.end);
}

/** A new robot: nothing of the previous one's motion stays. */
function reset() {
  if (T.timer) cancelAnimationFrame(T.timer);
  T.timer = 0;
  T.seq++;
  T.start = null;
  T.end = null;
  T.samples = [];
  for (const p of T.plots) p.destroy();
  T.plots = [];
  $('traj-plots').replaceChildren();
  $('traj-status').textContent = '';
  $('traj-time').textContent = '';
  $('traj-play').textContent = '▶ Play in 3D';
  delete $('trajectory').dataset.ready;
  delete window.symdynTrajectory;
  syncControls();
}

export function initTrajectory() {
  $('traj-kind').addEventListener('change', (ev) => {
    T.kind = ev.target.value;
    syncControls();
  });
  $('traj-duration').addEventListener('change', (ev) => {
    const d = Number(ev.target.value);
    T.duration = Number.isFinite(d) && d > 0 ? Math.min(60, d) : 2;
  });
  $('traj-set-start').addEventListener('click', () => {
    T.start = Float64Array.from(classroomRobot()?.q ?? []);
    syncControls();
  });
  $('traj-set-end').addEventListener('click', () => {
    T.end = Float64Array.from(classroomRobot()?.q ?? []);
    syncControls();
  });
  $('traj-compute').addEventListener('click', compute);
  $('traj-play').addEventListener('click', play);
  document.addEventListener('symdyn:robot', reset);
  syncControls();
}
