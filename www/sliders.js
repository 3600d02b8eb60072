// The joint sliders of the classroom (#sliders: q; #motion-sliders: q̇ and q̈), the velocity/acceleration
// presets, and for a closed chain the passive joints' read-back values and the message shown next to a slider
// when the loops cannot close there. Test hooks: one `input[type=range][data-joint="JOINT"]` per DOF (for a
// closed chain: per driven joint); `[data-passive-joint="JOINT"]` per passive joint, its data-value the
// completed angle (every digit); `.closure-msg[data-for-joint="JOINT"]` the message next to a slider.

import { $, el } from './dom.js';

export const PRESETS = {
  rest: { label: 'at rest: q̇ = 0, q̈ = 0', dq: 0, ddq: 0 },
  swing: { label: 'moving: q̇ = 1, q̈ = 0', dq: 1, ddq: 0 },
  accel: { label: 'accelerating: q̇ = 0, q̈ = 1', dq: 0, ddq: 1 },
  both: { label: 'q̇ = 1, q̈ = 1', dq: 1, ddq: 1 },
  custom: { label: 'sliders for q̇ and q̈', dq: null, ddq: null },
};

export function clampTo(robot, i, v) {
  const j = robot.limits[i];
  return Math.min(j.upper, Math.max(j.lower, v));
}

/** Joint limits from the URDF text (DOMParser: names stay text); continuous and unlimited joints get ±π. */
export function jointLimits(urdf, dofNames) {
  const map = new Map();
  try {
    const doc = new DOMParser().parseFromString(urdf, 'application/xml');
    for (const j of doc.querySelectorAll('robot > joint')) {
      const name = j.getAttribute('name');
      const kind = j.getAttribute('type');
      const lim = j.querySelector(':scope > limit');
      let lower = Number(lim?.getAttribute('lower'));
      let upper = Number(lim?.getAttribute('upper'));
      // limited: the URDF gives the range (a pose outside it is flagged); otherwise the sliders' own range
      let limited = true;
      if (kind === 'continuous' || !lim || !Number.isFinite(lower) || !Number.isFinite(upper) || !(upper > lower)) {
        lower = kind === 'prismatic' ? -0.5 : -Math.PI;
        upper = kind === 'prismatic' ? 0.5 : Math.PI;
        limited = false;
      }
      map.set(name, { lower, upper, kind, limited });
    }
  } catch {}
  return dofNames.map((n) => map.get(n) ?? { lower: -Math.PI, upper: Math.PI, kind: 'revolute' });
}

const unitOf = (robot, i) => (robot.limits[i].kind === 'prismatic' ? 'm' : 'rad');
export const fmtJoint = (robot, i, v) => `${v.toFixed(3)} ${unitOf(robot, i)}`;

/**
 * Build the sliders of `robot` (a slider per DOF; a closed chain: per driven joint, and a read-back row per
 * passive joint). `changed(i)` is called after the input of DOF i changed robot.q / dq / ddq.
 */
export function buildSliders(robot, changed) {
  const box = $('sliders');
  box.replaceChildren();
  const motion = $('motion-sliders');
  motion.replaceChildren();
  robot.sliderRows = new Map();
  robot.passiveOut = new Map();
  const driven = robot.closed ? robot.closed.active : robot.dofNames.map((_, i) => i);
  for (const i of driven) {
    const name = robot.sliderNames?.[i] ?? robot.dofNames[i];
    const lim = robot.limits[i];
    const id = `q-slider-${i}`;
    const input = el('input', { type: 'range', id, min: String(lim.lower), max: String(lim.upper), step: 'any', value: String(robot.q[i]) });
    input.dataset.joint = name;
    input.dataset.index = String(i);
    const out = el('output', { class: 'slider-value', htmlFor: id, text: fmtJoint(robot, i, robot.q[i]) });
    const msg = el('p', { class: 'closure-msg', role: 'status', hidden: true });
    msg.dataset.forJoint = name;
    input.addEventListener('input', () => {
      robot.q[i] = Number(input.value);
      out.textContent = fmtJoint(robot, i, robot.q[i]);
      changed(i);
    });
    const row = el('div', { class: 'slider-row' },
      el('label', { htmlFor: id }, el('span', { class: 'q-sym', text: `q${i + 1}` }), ' ', el('span', { class: 'joint-name', text: name })),
      input, out, msg);
    box.append(row);
    robot.sliderRows.set(i, { input, out, msg });
    // q̇ and q̈ sliders (shown with the "sliders" preset); data-joint-dq / data-joint-ddq, not data-joint
    for (const [arr, key, sym, max] of [[robot.dq, 'dq', 'q̇', 3], [robot.ddq, 'ddq', 'q̈', 10]]) {
      const mid = `${key}-slider-${i}`;
      const mi = el('input', { type: 'range', id: mid, min: String(-max), max: String(max), step: 'any', value: '0' });
      const vname = robot.dofNames[i];
      mi.dataset[key === 'dq' ? 'jointDq' : 'jointDdq'] = vname;
      const mo = el('output', { class: 'slider-value', htmlFor: mid, text: '0' });
      mi.addEventListener('input', () => {
        arr[i] = Number(mi.value);
        mo.textContent = arr[i].toFixed(2);
        changed(i);
      });
      motion.append(el('div', { class: 'slider-row' }, el('label', { htmlFor: mid }, el('span', { class: 'q-sym', text: `${sym}${i + 1}` }), ' ', el('span', { class: 'joint-name', text: vname })), mi, mo));
    }
  }
  if (!robot.closed?.passive.length) return;
  // the passive joints: where the loop closure puts them (read back from the completion)
  const list = el('div', { class: 'passive-list' }, el('p', { class: 'passive-title', text: 'Passive joints (moved by the loop closure)' }));
  for (const i of robot.closed.passive) {
    const name = robot.dofNames[i];
    const out = el('output', { class: 'slider-value passive-value', text: '…' });
    out.dataset.passiveJoint = name;
    list.append(el('div', { class: 'slider-row passive-row' },
      el('span', { class: 'passive-label' }, el('span', { class: 'q-sym', text: `q${i + 1}` }), ' ', el('span', { class: 'joint-name', text: name })),
      out));
    robot.passiveOut.set(i, out);
  }
  robot.limitMsg = el('p', { class: 'limit-msg', role: 'status', hidden: true });
  list.append(robot.limitMsg);
  box.append(list);
}

/** Put a slider (and its text) at robot.q[i] without an input event. */
export function setSlider(robot, i) {
  const s = robot.sliderRows?.get(i);
  if (!s) return;
  s.input.value = String(robot.q[i]);
  s.out.textContent = fmtJoint(robot, i, robot.q[i]);
}

/** The passive joints' values of a completed pose. */
export function showPassive(robot, q) {
  const outside = [];
  for (const [i, out] of robot.passiveOut ?? []) {
    out.textContent = fmtJoint(robot, i, q[i]);
    out.dataset.value = String(q[i]);
    const l = robot.limits[i];
    const bad = l.limited && (q[i] < l.lower - 1e-9 || q[i] > l.upper + 1e-9);
    out.classList.toggle('outside-limits', bad);
    if (bad) out.dataset.outsideLimits = 'true';
    else delete out.dataset.outsideLimits;
    if (bad) outside.push(`${robot.dofNames[i]} = ${fmtJoint(robot, i, q[i])} (limits ${l.lower.toFixed(3)} to ${l.upper.toFixed(3)})`);
  }
  // the loop closure may put a passive joint where the URDF's limits do not allow it: said, not hidden
  if (robot.limitMsg) {
    robot.limitMsg.hidden = !outside.length;
    robot.limitMsg.textContent = outside.length ? `This pose is outside the joint limits: ${outside.join('; ')}.` : '';
  }
}

/** The message next to slider i (a loop that cannot close there), or none anywhere (text null). */
export function closureMessage(robot, i, text) {
  for (const [k, s] of robot.sliderRows ?? []) {
    const on = text != null && k === i;
    s.msg.hidden = !on;
    s.msg.textContent = on ? text : '';
    if (on) s.input.setAttribute('aria-invalid', 'true');
    else s.input.removeAttribute('aria-invalid');
  }
}

/** The preset's q̇ and q̈ (or the motion sliders' values) into robot.dq and robot.ddq. */
export function applyPreset(robot) {
  if (!robot) return;
  const p = PRESETS[$('motion-preset').value] ?? PRESETS.rest;
  const custom = p.dq == null;
  $('motion-sliders').hidden = !custom;
  if (!custom) {
    robot.dq.fill(p.dq);
    robot.ddq.fill(p.ddq);
  } else {
    for (const mi of $('motion-sliders').querySelectorAll('input[type=range]')) {
      const i = robot.dofNames.indexOf(mi.dataset.jointDq ?? mi.dataset.jointDdq);
      (mi.dataset.jointDq != null ? robot.dq : robot.ddq)[i] = Number(mi.value);
    }
  }
}
