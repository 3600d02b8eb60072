// What the 3D view draws besides the URDF tree (view3d.js): a closed chain's loop-closing joints (each anchor
// drawn on its link, with a link piece to it, so a closed loop is seen closed), the ground (a plate under the
// fixed base spanning the joints it carries, the rail of a prismatic joint), the robot's reach (what the camera
// frames: every pose, not only this one), and the frame labels without clutter (a label that would cover
// another is left out; the selected or hovered joint's always shows). Names from the URDF stay text.

import * as THREE from 'three';

const LOOP_COLOR = 0xd9822b;
const GROUND_COLOR = 0x5b6673;

function tuple(s) {
  const v = String(s ?? '').trim().split(/\s+/).map(Number);
  return v.length === 3 && v.every(Number.isFinite) ? v : null;
}

/**
 * The loop-closing joints of a URDF: <loop_joint> (link1/link2 with xyz) and Drake's <drake:ball_constraint>
 * (body_A with p_AP, body_B with p_BQ). [{name, ends: [{link, xyz}, {link, xyz}]}]
 */
export function loopJoints(urdf) {
  const out = [];
  let doc;
  try {
    doc = new DOMParser().parseFromString(urdf, 'application/xml');
  } catch {
    return out;
  }
  const root = doc.documentElement;
  for (const l of [...root.children].filter((c) => c.nodeName === 'loop_joint')) {
    const end = (tag) => {
      const e = [...l.children].find((c) => c.nodeName === tag);
      return e ? { link: e.getAttribute('link'), xyz: tuple(e.getAttribute('xyz')) ?? [0, 0, 0] } : null;
    };
    const a = end('link1');
    const b = end('link2');
    if (a && b) out.push({ name: l.getAttribute('name') ?? '', ends: [a, b] });
  }
  for (const c of [...root.children].filter((e) => e.nodeName === 'drake:ball_constraint')) {
    const kid = (tag) => [...c.children].find((e) => e.nodeName === tag);
    const a = kid('drake:ball_constraint_body_A')?.getAttribute('name');
    const b = kid('drake:ball_constraint_body_B')?.getAttribute('name');
    const pa = tuple(kid('drake:ball_constraint_p_AP')?.getAttribute('value'));
    const pb = tuple(kid('drake:ball_constraint_p_BQ')?.getAttribute('value'));
    if (a && b) out.push({ name: `${a}–${b}`, ends: [{ link: a, xyz: pa ?? [0, 0, 0] }, { link: b, xyz: pb ?? [0, 0, 0] }] });
  }
  return out;
}

/**
 * Add the loop-closing joints to `view` (a RobotView): on each side a link piece from the link's origin to its
 * anchor and a ring at the anchor. Returns [{name, a: Object3D, b: Object3D}] (the two anchors).
 */
export function addLoops(view, loops, capsule) {
  const linkByName = new Map([...view.realName].filter(([id]) => view.robot.links[id]).map(([id, name]) => [name, view.robot.links[id]]));
  const radius = view.size * 0.025;
  const piece = new THREE.MeshPhongMaterial({ color: 0x8a96a3, shininess: 20 });
  const pin = new THREE.MeshPhongMaterial({ color: LOOP_COLOR, shininess: 40 });
  const out = [];
  for (const l of loops) {
    const anchors = [];
    for (const e of l.ends) {
      const link = linkByName.get(e.link);
      if (!link) break;
      const p = new THREE.Vector3(...e.xyz);
      if (p.length() > 1e-6) link.add(capsule(new THREE.Vector3(), p, radius * 0.8, piece));
      const ring = new THREE.Mesh(new THREE.SphereGeometry(radius * 1.6, 16, 12), pin);
      ring.position.copy(p);
      ring.userData.loopJoint = l.name;
      link.add(ring);
      anchors.push(ring);
    }
    if (anchors.length === 2) out.push({ name: l.name, a: anchors[0], b: anchors[1] });
  }
  return out;
}

/** The ground: a plate under the root link spanning the joints it carries, and the rail of each prismatic joint. */
export function addGround(view) {
  const robot = view.robot;
  const material = new THREE.MeshPhongMaterial({ color: GROUND_COLOR, shininess: 5 });
  const size = view.size;
  // the plate: in the root's frame, around its joints' origins
  const box = new THREE.Box3().expandByPoint(new THREE.Vector3());
  for (const j of robot.children.filter((c) => c.isURDFJoint)) box.expandByPoint(j.position);
  const s = box.getSize(new THREE.Vector3());
  const c = box.getCenter(new THREE.Vector3());
  const plate = new THREE.Mesh(new THREE.BoxGeometry(Math.max(s.x, 0) + size * 0.2, Math.max(s.y, 0) + size * 0.2, size * 0.012), material);
  plate.position.set(c.x, c.y, box.min.z - size * 0.04);
  plate.userData.ground = true;
  robot.add(plate);
  let rails = 0;
  for (const j of Object.values(robot.joints)) {
    if (j.jointType !== 'prismatic') continue;
    const lo = Number.isFinite(j.limit?.lower) && j.limit.upper > j.limit.lower ? j.limit.lower : -0.5;
    const hi = Number.isFinite(j.limit?.upper) && j.limit.upper > j.limit.lower ? j.limit.upper : 0.5;
    const axis = new THREE.Vector3(...(j.axis?.toArray?.() ?? [1, 0, 0])).normalize();
    // in the parent's frame: the joint's origin (its position and rotation) carries the axis
    const a = axis.clone().multiplyScalar(lo).applyQuaternion(j.quaternion).add(j.position);
    const b = axis.clone().multiplyScalar(hi).applyQuaternion(j.quaternion).add(j.position);
    const len = a.distanceTo(b);
    const rail = new THREE.Mesh(new THREE.CylinderGeometry(size * 0.008, size * 0.008, len, 8), material);
    rail.position.copy(a).add(b).multiplyScalar(0.5);
    rail.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), b.clone().sub(a).normalize());
    rail.userData.ground = true;
    j.parent.add(rail);
    rails++;
  }
  return { plate, rails };
}

/**
 * The robot's reach: a sphere about the root's origin holding every pose (each link's path from the root,
 * joint offsets and prismatic strokes added up, plus what the link itself reaches: its stand-ins, visuals and
 * loop pieces). In the scene's coordinates.
 */
export function reachSphere(view) {
  const robot = view.robot;
  view.root.updateMatrixWorld(true);
  const own = (link) => {
    // how far the link's own drawing reaches from its origin (children that are not joints)
    let r = 0;
    const origin = link.getWorldPosition(new THREE.Vector3());
    link.traverse((o) => {
      if (o === link || o.isURDFJoint) return;
      // stop at child joints: traverse visits them, skip their subtrees by checking the ancestry
      let up = o.parent;
      while (up && up !== link) {
        if (up.isURDFJoint) return;
        up = up.parent;
      }
      if (o.isMesh) {
        o.geometry.computeBoundingSphere();
        // in the scene: urdf-loader scales unit shapes to the URDF's sizes (applyMatrix4 takes the largest scale)
        const bs = o.geometry.boundingSphere.clone().applyMatrix4(o.matrixWorld);
        r = Math.max(r, bs.center.distanceTo(origin) + bs.radius);
      }
    });
    return r;
  };
  let reach = 0;
  const walk = (link, d) => {
    reach = Math.max(reach, d + own(link));
    for (const j of link.children.filter((c) => c.isURDFJoint)) {
      let dj = d + j.position.length();
      if (j.jointType === 'prismatic') dj += Math.max(Math.abs(j.limit?.lower ?? 0.5), Math.abs(j.limit?.upper ?? 0.5));
      for (const child of j.children.filter((c) => c.isURDFLink)) walk(child, dj);
    }
  };
  walk(robot, 0);
  const center = robot.getWorldPosition(new THREE.Vector3());
  return { center, radius: Math.max(0.15, reach) };
}

/**
 * Place the labels without clutter: the selected joint's first, then joints, then links, each left out where it
 * would cover a label already placed. items: [{obj, label, kind, name}]; project(obj) -> {x, y, off}.
 */
export function placeLabels(items, project, selected, hovered) {
  const placed = [];
  const rank = (it) => (it.name === selected || it.name === hovered ? 0 : it.kind === 'joint' ? 1 : 2);
  const order = items.map((it, k) => [rank(it), k, it]).sort((a, b) => a[0] - b[0] || a[1] - b[1]).map((x) => x[2]);
  for (const it of order) {
    const p = project(it.obj);
    it.label.classList.toggle('selected', rank(it) === 0);
    if (p.off) {
      it.label.style.visibility = 'hidden';
      it.label.dataset.shown = 'false';
      continue;
    }
    // measured once laid out (a label's size does not change)
    if (!it.w) it.w = it.label.offsetWidth;
    if (!it.h) it.h = it.label.offsetHeight;
    const wl = it.w || 60;
    const hl = it.h || 14;
    const r = { x0: p.x, y0: p.y, x1: p.x + wl, y1: p.y + hl };
    const hit = placed.some((q) => r.x0 < q.x1 && q.x0 < r.x1 && r.y0 < q.y1 && q.y0 < r.y1);
    const show = rank(it) === 0 || !hit;
    it.label.style.visibility = show ? '' : 'hidden';
    it.label.dataset.shown = String(show);
    it.label.style.transform = `translate(${p.x}px, ${p.y}px)`;
    if (show) placed.push(r);
  }
}
