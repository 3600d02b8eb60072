// "Let go": the robot released from the sliders' pose (at rest) under gravity, simulated with the model's forward
// dynamics in a worker of its own (simworker.js: RK4 at 1 kHz, real time), the 3D view following it, a pause and
// a reset, a damping slider (tau = -b q'), and a live uPlot of the kinetic, potential and total energy (total
// constant without damping: the students' check that the model is right). Closed chains are not simulated (their
// pose would have to stay assembled), nor floating bases (their base's pose would have to be integrated too). A
// slider moved, or another robot loaded, stops the motion.
//
// Elements: #let-go (data-state: idle | loading | running | paused; data-capacity: simulated seconds per wall
// second of the integrator's compute), #let-go-start, #let-go-pause, #let-go-reset, #let-go-damping (with
// #let-go-damping-value), #let-go-plot, #let-go-status. Test hook: window.symdynLetGo = {t, q, samples, capacity}.

import uPlot from 'uplot';
import { page } from './state.js';
import { $ } from './dom.js';

const C = page.classroom;
const WINDOW_S = 20; // seconds of energy on the plot
const sim = { worker: null, key: null, ready: null, robot: null, plot: null, data: [[], [], [], []], all: [], drawn: 0 };
window.symdynLetGo = { t: 0, q: null, samples: sim.all, capacity: null };

function setState(s) {
  $('let-go').dataset.state = s;
  $('let-go-pause').disabled = !(s === 'running' || s === 'paused');
  $('let-go-pause').textContent = s === 'paused' ? 'Resume' : 'Pause';
  $('let-go-reset').disabled = s === 'idle';
}

const status = (text) => {
  $('let-go-status').textContent = text;
};

const jointValues = (robot, q) => Object.fromEntries(robot.dofNames.map((n, i) => [n, q[i]]));

function ensureWorker(robot) {
  if (sim.worker && sim.key === robot.key) return sim.ready;
  sim.worker?.terminate();
  sim.worker = new Worker(new URL('./simworker.js', import.meta.url), { type: 'module' });
  sim.key = robot.key;
  sim.ready = new Promise((resolve, reject) => {
    sim.worker.onmessage = (ev) => {
      const m = ev.data;
      if (m.op === 'ready') resolve(m);
      else if (m.op === 'error') {
        reject(new Error(m.message));
        fail(m.message);
      } else if (m.op === 'frame') frame(m);
    };
    sim.worker.onerror = (ev) => {
      ev.preventDefault?.();
      reject(new Error(ev.message || 'the simulation worker failed to start'));
    };
  });
  sim.ready.catch(() => {});
  Promise.resolve(window.__symdynBoot?.module ?? null).then((module) =>
    sim.worker.postMessage({ op: 'load', urdf: robot.urdf, module: module ?? undefined }));
  return sim.ready;
}

function fail(message) {
  status(`Let go: ${message}`);
  setState(sim.robot ? 'paused' : 'idle');
}

function makePlot() {
  const host = $('let-go-plot');
  host.replaceChildren();
  const width = Math.max(240, host.clientWidth || 360);
  sim.plot = new uPlot({
    width,
    height: 180,
    title: 'Energy (J)',
    scales: { x: { time: false } },
    axes: [{ label: 't (s)' }, {}],
    series: [
      { label: 't (s)' },
      { label: 'kinetic', stroke: '#1f77b4', width: 1.5 },
      { label: 'potential', stroke: '#2ca02c', width: 1.5 },
      { label: 'total', stroke: '#d62728', width: 2 },
    ],
  }, sim.data, host);
}

function frame(m) {
  const robot = sim.robot;
  // a frame posted before a pause or a reset reached the worker is not shown
  if (!robot || $('let-go').dataset.state !== 'running') return;
  if (C.robot !== robot) {
    stop();
    return;
  }
  C.view?.setJoints(jointValues(robot, m.q));
  for (const s of m.samples) {
    sim.all.push(s);
    for (let k = 0; k < 4; k++) sim.data[k].push(s[k]);
  }
  while (sim.data[0].length && sim.data[0][0] < m.t - WINDOW_S) for (const a of sim.data) a.shift();
  Object.assign(window.symdynLetGo, { t: m.t, q: m.q, capacity: m.capacity });
  if (m.capacity != null) $('let-go').dataset.capacity = String(m.capacity);
  $('let-go').dataset.t = String(m.t);
  // the plot at about 15 Hz
  const now = performance.now();
  if (sim.plot && now - sim.drawn > 66) {
    sim.drawn = now;
    sim.plot.setData(sim.data);
  }
}

function stop() {
  if (!sim.robot) return;
  sim.worker?.postMessage({ op: 'pause' });
  const robot = sim.robot;
  sim.robot = null;
  setState('idle');
  if (C.robot === robot) C.view?.setJoints(jointValues(robot, robot.good ?? robot.q));
}

async function start() {
  const robot = C.robot;
  if (!robot) return;
  if (robot.closed) {
    status('Let go simulates trees: this mechanism has loops, whose pose would have to stay closed.');
    return;
  }
  if (robot.floating) {
    // its base's pose (position and orientation) would have to be integrated with the joints
    const untick = $('floating-base')?.checked ? ' Untick “floating base” to let it go from a fixed base.' : '';
    status(`Let go simulates a robot bolted to the world, and this one has a floating base.${untick}`);
    return;
  }
  if (!robot.urdf) {
    status('Let go needs the URDF text of the robot.');
    return;
  }
  stop();
  setState('loading');
  status('Preparing the forward dynamics…');
  try {
    await ensureWorker(robot);
  } catch (e) {
    setState('idle');
    status(`Let go unavailable: ${e.message}`);
    return;
  }
  if (C.robot !== robot) return;
  sim.robot = robot;
  sim.all.length = 0;
  for (const a of sim.data) a.length = 0;
  if (!sim.plot) makePlot();
  setState('running');
  status('Released from the sliders’ pose at rest; the total energy stays constant without damping.');
  sim.worker.postMessage({ op: 'start', q: Float64Array.from(robot.q), dq: new Float64Array(robot.q.length), damping: damping() });
}

const damping = () => Number($('let-go-damping').value);

function init() {
  if (!$('let-go')) return;
  setState('idle');
  $('let-go-start').addEventListener('click', start);
  $('let-go-pause').addEventListener('click', () => {
    const s = $('let-go').dataset.state;
    if (s === 'running') {
      sim.worker?.postMessage({ op: 'pause' });
      setState('paused');
    } else if (s === 'paused') {
      sim.worker?.postMessage({ op: 'resume' });
      setState('running');
    }
  });
  $('let-go-reset').addEventListener('click', () => {
    stop();
    status('');
  });
  const showDamping = () => {
    $('let-go-damping-value').textContent = damping().toFixed(1);
  };
  showDamping();
  $('let-go-damping').addEventListener('input', () => {
    showDamping();
    sim.worker?.postMessage({ op: 'damping', value: damping() });
  });
  // a slider moved: the pose is the student's again
  $('sliders').addEventListener('input', stop, true);
}

init();
