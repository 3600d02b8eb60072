// The potential energy of a robot's pose from its URDF data alone (Model.tree(): joints, masses, centres of mass),
// by forward kinematics of its own: the "Let go" worker's check of the model's forward dynamics (a total energy
// K + V that stays constant), so it does not use the model's gravity vector.

const mat = (a, b) => [0, 1, 2].map((i) => [0, 1, 2].map((j) => a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j]));
const IDENTITY = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
const apply = (r, v) => [0, 1, 2].map((i) => r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2]);

/** The URDF's rotation of an rpy triple: Rz(yaw) Ry(pitch) Rx(roll). */
function rpyMatrix([r, p, y]) {
  const [cr, sr, cp, sp, cy, sy] = [Math.cos(r), Math.sin(r), Math.cos(p), Math.sin(p), Math.cos(y), Math.sin(y)];
  return [
    [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
    [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
    [-sp, cp * sr, cp * cr],
  ];
}

/** A rotation by `angle` about the unit vector of `axis` (Rodrigues). */
function axisAngle(axis, angle) {
  const len = Math.hypot(axis[0], axis[1], axis[2]);
  const [x, y, z] = [axis[0] / len, axis[1] / len, axis[2] / len];
  const [c, s] = [Math.cos(angle), Math.sin(angle)];
  const t = 1 - c;
  return [
    [c + x * x * t, x * y * t - z * s, x * z * t + y * s],
    [y * x * t + z * s, c + y * y * t, y * z * t - x * s],
    [z * x * t - y * s, z * y * t + x * s, c + z * z * t],
  ];
}

/** V(q) = -sum_i m_i g . c_i(q) of a robot `tree` (Model.tree()) at the positions `q` (its DOF order) under
 * `gravity`: every link placed from the root through its joints (a mimic joint at its multiple of the joint it
 * follows), its centre of mass in the world. */
export function potentialEnergy(chain, q, gravity) {
  const position = new Map();
  const at = (j) => {
    if (j.dof !== null) return q[j.dof];
    if (!j.mimic) return 0;
    if (!position.has(j.name)) {
      const src = chain.joints.find((k) => k.name === j.mimic.joint);
      position.set(j.name, j.mimic.multiplier * (src ? at(src) : 0) + j.mimic.offset);
    }
    return position.get(j.name);
  };
  const children = new Set(chain.joints.map((j) => j.child));
  const pose = new Map(chain.links.filter((l) => !children.has(l.name)).map((l) => [l.name, { r: IDENTITY, p: [0, 0, 0] }]));
  // joints come parent before child (depth-first from the root)
  for (const j of chain.joints) {
    const parent = pose.get(j.parent);
    if (!parent) continue;
    let r = mat(parent.r, rpyMatrix(j.rpy));
    let p = apply(parent.r, j.xyz).map((x, i) => x + parent.p[i]);
    if (j.kind === 'revolute' || j.kind === 'continuous') r = mat(r, axisAngle(j.axis, at(j)));
    else if (j.kind === 'prismatic') {
      const len = Math.hypot(j.axis[0], j.axis[1], j.axis[2]);
      p = apply(r, j.axis).map((x, i) => p[i] + (at(j) * x) / len);
    }
    pose.set(j.child, { r, p });
  }
  let v = 0;
  for (const l of chain.links) {
    const x = pose.get(l.name);
    if (!x || l.mass === 0) continue;
    const c = apply(x.r, l.com).map((y, i) => y + x.p[i]);
    v -= l.mass * (gravity[0] * c[0] + gravity[1] * c[1] + gravity[2] * c[2]);
  }
  return v;
}
