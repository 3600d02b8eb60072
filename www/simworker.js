// symdyn simulation worker ("Let go"): the robot let go from a pose under gravity, integrated with the model's own
// forward dynamics. The worker generates the robot's numeric model (wasm), exports its forward dynamics and inertia
// matrix as JavaScript (exportModel 'js', outputs FD and H) and runs that straight-line code:
// RK4 at a fixed step of 1 ms, in real time (each tick advances by the wall time since the last one, at most 50 ms),
// with viscous damping tau = -b q'. Energies: kinetic (1/2) q'^T H q'; potential V(q) = -sum of m_i g . c_i(q) over
// the links, from the pose itself (the URDF's joints, masses and centres of mass as Model.tree() gives them,
// placed by potential.js's own forward kinematics, not by the model's h_G), relative to the release pose; total K + V,
// constant without damping only if the model's forward dynamics (gravity in it) and H are those of that robot.
//
// Protocol:
//   page -> worker  {op: 'load', urdf, module?}            -> {op: 'ready', dof, exportMs} | {op: 'error', message}
//                   {op: 'start', q, dq, damping}           starts (or restarts) from (q, q'), V measured from q
//                   {op: 'pause'} | {op: 'resume'} | {op: 'damping', value}
//   worker -> page  {op: 'frame', t, q, samples: [[t, K, V, E], ...], capacity}   about every 16 ms
//                   capacity: simulated seconds per wall second the integrator achieves (its compute alone)

import init, { generate, exportModel } from './pkg/symdyn.js';
import { potentialEnergy } from './potential.js';

const DT = 1e-3; // s, the fixed step (1 kHz)
const MAX_TICK = 0.05; // s of simulation per tick at most (a tab in the background does not pile up steps)
const SAMPLE_EVERY = 10; // steps between energy samples (100 Hz)
const GRAVITY = [0, 0, -9.81]; // m/s^2, given to the model and used by the potential energy alike

let dyn = null; // the exported module: forward_dynamics, inertia_matrix
let chain = null; // the robot's joints and links (Model.tree()), for the potential energy
let state = null; // {q, dq, V0 (the release pose's potential), t, damping, running, last}
let ready = null;
let busyMs = 0;
let simulated = 0;

function post(m) {
  self.postMessage(m);
}

async function load(urdf, module) {
  await init(module ? { module_or_path: module } : undefined);
  const t0 = performance.now();
  const model = generate(urdf, { symbolic: false, gravity: GRAVITY });
  try {
    chain = model.tree();
    const code = exportModel(model, 'js', { outputs: ['FD', 'H'] });
    const url = URL.createObjectURL(new Blob([code], { type: 'text/javascript' }));
    try {
      dyn = await import(url);
    } finally {
      URL.revokeObjectURL(url);
    }
    return { dof: model.dofNames.length, exportMs: performance.now() - t0 };
  } finally {
    model.free();
  }
}

/** d/dt of (q, q'). */
function rates(q, dq, b) {
  const tau = dq.map((v) => -b * v);
  return [dq, dyn.forward_dynamics(q, dq, tau)];
}

function rk4(s) {
  const { q, dq, damping: b } = s;
  const n = q.length;
  const add = (x, k, h) => x.map((v, i) => v + h * k[i]);
  const [k1q, k1v] = rates(q, dq, b);
  const [k2q, k2v] = rates(add(q, k1q, DT / 2), add(dq, k1v, DT / 2), b);
  const [k3q, k3v] = rates(add(q, k2q, DT / 2), add(dq, k2v, DT / 2), b);
  const [k4q, k4v] = rates(add(q, k3q, DT), add(dq, k3v, DT), b);
  for (let i = 0; i < n; i++) {
    q[i] += (DT / 6) * (k1q[i] + 2 * k2q[i] + 2 * k3q[i] + k4q[i]);
    dq[i] += (DT / 6) * (k1v[i] + 2 * k2v[i] + 2 * k3v[i] + k4v[i]);
  }
  s.t += DT;
  s.steps++;
}

function energy(s) {
  const H = dyn.inertia_matrix(s.q); // flat, row-major
  const n = s.q.length;
  let k = 0;
  for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) k += s.dq[i] * H[i * n + j] * s.dq[j];
  k *= 0.5;
  const v = potentialEnergy(chain, s.q, GRAVITY) - s.V0;
  return [s.t, k, v, k + v];
}

function tick() {
  const s = state;
  if (!s || !s.running) return;
  const now = performance.now();
  const wall = Math.min(MAX_TICK, (now - s.last) / 1000);
  s.last = now;
  s.debt += wall;
  const samples = [];
  const c0 = performance.now();
  let n = 0;
  while (s.debt >= DT) {
    rk4(s);
    s.debt -= DT;
    n++;
    if (s.steps % SAMPLE_EVERY === 0) samples.push(energy(s));
  }
  busyMs += performance.now() - c0;
  simulated += n * DT;
  const bad = s.q.some((x) => !Number.isFinite(x)) || s.dq.some((x) => !Number.isFinite(x));
  if (bad) {
    s.running = false;
    post({ op: 'error', message: 'the simulation diverged (a singular pose, or a step too long for this motion)' });
    return;
  }
  post({ op: 'frame', t: s.t, q: s.q.slice(), samples, capacity: busyMs > 0 ? simulated / (busyMs / 1000) : null });
  s.timer = setTimeout(tick, 16);
}

self.onmessage = async (ev) => {
  const m = ev.data;
  try {
    if (m.op === 'load') {
      ready = load(m.urdf, m.module);
      post({ op: 'ready', ...(await ready) });
    } else if (m.op === 'start') {
      await ready;
      if (state?.timer) clearTimeout(state.timer);
      busyMs = 0;
      simulated = 0;
      state = { q: Array.from(m.q), dq: Array.from(m.dq), V0: potentialEnergy(chain, m.q, GRAVITY), t: 0, steps: 0, debt: 0, damping: m.damping, running: true, last: performance.now() };
      post({ op: 'frame', t: 0, q: state.q.slice(), samples: [energy(state)], capacity: null });
      state.timer = setTimeout(tick, 16);
    } else if (m.op === 'pause' && state) {
      state.running = false;
      clearTimeout(state.timer);
    } else if (m.op === 'resume' && state && !state.running) {
      state.running = true;
      state.last = performance.now();
      state.timer = setTimeout(tick, 16);
    } else if (m.op === 'damping' && state) {
      state.damping = m.value;
    }
  } catch (e) {
    post({ op: 'error', message: e?.message ?? String(e) });
  }
};
