// A floating base in the classroom: its six sliders (position x, y, z in m; roll, pitch, yaw in rad, turned
// as Rz(yaw) Ry(pitch) Rx(roll)), the configuration Model.eval takes (position, unit quaternion x y z w, then
// the joints), and the base's pose for the 3D view. The base's velocities and accelerations are its twist in
// its own frame (the dq/ddq sliders named base_vx ... base_wz), its τ the wrench on it (force, moment).

export const BASE_DOFS = 6;
export const BASE_SLIDER_NAMES = ['base_x', 'base_y', 'base_z', 'base_roll', 'base_pitch', 'base_yaw'];

/** The base's slider ranges in place of limits[0..6] (the joints' limits follow). */
export function withBaseLimits(limits) {
  const lin = { lower: -1, upper: 1, kind: 'prismatic' };
  const ang = { lower: -Math.PI, upper: Math.PI, kind: 'revolute' };
  return [lin, lin, lin, ang, ang, ang, ...limits.slice(BASE_DOFS)];
}

/** Unit quaternion [x, y, z, w] of Rz(yaw) Ry(pitch) Rx(roll). */
export function rpyQuaternion(roll, pitch, yaw) {
  const [cr, sr] = [Math.cos(roll / 2), Math.sin(roll / 2)];
  const [cp, sp] = [Math.cos(pitch / 2), Math.sin(pitch / 2)];
  const [cy, sy] = [Math.cos(yaw / 2), Math.sin(yaw / 2)];
  return [
    sr * cp * cy - cr * sp * sy,
    cr * sp * cy + sr * cp * sy,
    cr * cp * sy - sr * sp * cy,
    cr * cp * cy + sr * sp * sy,
  ];
}

/** The configuration of slider values `q` (one per DOF): unchanged for a fixed base. */
export function configOf(robot, q) {
  if (!robot.floating) return Float64Array.from(q);
  const out = new Float64Array(q.length + 1);
  out.set(q.subarray ? q.subarray(0, 3) : q.slice(0, 3), 0);
  out.set(rpyQuaternion(q[3], q[4], q[5]), 3);
  out.set(q.subarray ? q.subarray(BASE_DOFS) : q.slice(BASE_DOFS), 7);
  return out;
}

/** The base's pose for the 3D view ({position, quaternion}), or null for a fixed base. */
export function basePose(robot, q) {
  if (!robot.floating) return null;
  return { position: [q[0], q[1], q[2]], quaternion: rpyQuaternion(q[3], q[4], q[5]) };
}
