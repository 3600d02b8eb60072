//! The inertia matrix H(q) by the composite rigid body algorithm, as a calculating graph (the recursive form
//! of H: composite inertias of the subtrees backward, then the force of a unit acceleration of each joint
//! carried up to the root). Same frames, parameters and customisation as `newton_euler`.

use crate::expr::Symbols;
use crate::graph::{Graph, NodeId};
use crate::recursion::base_params::BaseSubstitution;
use crate::recursion::kinematics::{Builder, V};
use crate::robot::{JointKind, Robot};

/// The nodes the CRBA is given room for, per body.
const NODES_PER_BODY: usize = 224;

/// H as graph nodes, row-major n x n over the DOFs (symmetric entries share nodes), after `graph_opt`, in the
/// cheaper (`rules::cost::cheaper`, ties to R J R^T) of the two ways of turning the composite inertias
/// (`build_with`). What the rejected form approximated is not counted.
pub fn build(
    robot: &Robot,
    symbolic: bool,
    base: Option<&BaseSubstitution>,
    symbols: &mut Symbols,
) -> (Graph, Vec<NodeId>) {
    let n = robot.dofs.len();
    let [plain, plane] = [false, true].map(|in_plane| {
        crate::rules::numeric::tallied(|| {
            let (g, h) = build_with(robot, symbolic, in_plane, base, symbols);
            crate::graph::opt::optimise_candidate(g, h, symbols)
        })
    });
    let cost = |(g, h): &(Graph, Vec<NodeId>)| {
        g.counts(
            &crate::recursion::recursive::needed(crate::recursion::forms::Output::H, h, n),
            symbols,
        )
    };
    let (form, tally) = if crate::rules::cost::cheaper(cost(&plain.0), cost(&plane.0)) {
        plain
    } else {
        plane
    };
    crate::rules::numeric::note_all(tally.approximations);
    crate::rules::numeric::note_dropped(tally.dropped);
    form
}

/// H by the CRBA. `in_plane`: a composite inertia turned about a coordinate axis is written in the double
/// angle's terms (`plane_turn`), not as R J R^T.
pub fn build_with(
    robot: &Robot,
    symbolic: bool,
    in_plane: bool,
    base: Option<&BaseSubstitution>,
    symbols: &mut Symbols,
) -> (Graph, Vec<NodeId>) {
    let n = robot.bodies.len();
    let mut b = Builder {
        // room for what the CRBA builds on the robots measured (at most about 200 nodes a body)
        g: Graph::with_capacity(NODES_PER_BODY * (n + 1)),
        s: symbols,
        base,
    };
    let mut scratch = Vec::new();
    let mut tf = Vec::with_capacity(n);
    let mut comp = Vec::with_capacity(n);
    for (k, body) in robot.bodies.iter().enumerate() {
        tf.push(b.joint_transform(body));
        comp.push(b.body_inertia(k, body, symbolic, &mut scratch));
    }
    // a floating base's composite inertia gathers the subtrees hanging from it
    let mut base_comp = robot
        .floating
        .as_ref()
        .map(|f| b.base_inertia(f, symbolic, &mut scratch));
    // composite inertias: add each subtree into its parent, expressed about the parent's origin
    for k in (0..n).rev() {
        let parent = robot.bodies[k].parent;
        if parent.is_none() && base_comp.is_none() {
            continue;
        }
        let (r, pos) = tf[k];
        let (j, ms, m) = comp[k];
        let rms = b.rot(&r, ms);
        let rjr = match plane_axis(&robot.bodies[k]).filter(|_| in_plane) {
            Some(axis) => plane_turn(&mut b, &robot.bodies[k], axis, j),
            None => congruence(&mut b, &r, &j),
        };
        let ap = b.dot(rms, pos);
        let two = b.c(2.0);
        let two_ap = b.g.mul(two, ap);
        let pp = b.dot(pos, pos);
        let mpp = b.g.mul(m, pp);
        let diag = b.g.add(two_ap, mpp);
        let mut jn = [[0 as NodeId; 3]; 3];
        for i in 0..3 {
            for c in i..3 {
                // - (a p^T + p a^T) - M p p^T, plus the diagonal (2 a.p + M |p|^2)
                let t1 = b.g.mul(rms[i], pos[c]);
                let t2 = b.g.mul(pos[i], rms[c]);
                let pc = b.g.mul(pos[i], pos[c]);
                let t3 = b.g.mul(m, pc);
                let s1 = b.g.add(t1, t2);
                let s2 = b.g.add(s1, t3);
                let mut e = b.g.sub(rjr[i][c], s2);
                if i == c {
                    e = b.g.add(e, diag);
                }
                jn[i][c] = e;
                jn[c][i] = e;
            }
        }
        let mp = b.vscale(pos, m);
        let msn = b.vadd(rms, mp);
        let (pj, pms, pm) = match parent {
            Some(p) => comp[p],
            None => base_comp.expect("checked above"),
        };
        let mut sum = [[0 as NodeId; 3]; 3];
        for i in 0..3 {
            for c in i..3 {
                let e = b.g.add(pj[i][c], jn[i][c]);
                sum[i][c] = e;
                sum[c][i] = e;
            }
        }
        let ms2 = b.vadd(pms, msn);
        let m2 = b.g.add(pm, m);
        match parent {
            Some(p) => comp[p] = (sum, ms2, m2),
            None => base_comp = Some((sum, ms2, m2)),
        }
    }
    // the force of a unit acceleration of joint k, carried up to every ancestor
    let zero = b.c(0.0);
    let mut hb = vec![vec![zero; n]; n];
    // the wrench on a floating base of each body's unit joint acceleration (force then moment, base frame)
    let mut hbase = vec![[zero; 6]; n];
    for k in 0..n {
        let axis = b.const_vec(robot.bodies[k].axis);
        let (j, ms, m) = comp[k];
        let (mut f, mut t) = match robot.bodies[k].kind {
            JointKind::Revolute => (b.cross(axis, ms), b.rot(&j, axis)),
            JointKind::Prismatic => (b.vscale(axis, m), b.cross(ms, axis)),
        };
        let mut i = k;
        loop {
            let ai = b.const_vec(robot.bodies[i].axis);
            let h = match robot.bodies[i].kind {
                JointKind::Revolute => b.dot(ai, t),
                JointKind::Prismatic => b.dot(ai, f),
            };
            hb[i][k] = h;
            hb[k][i] = h;
            let parent = robot.bodies[i].parent;
            if parent.is_none() && base_comp.is_none() {
                break;
            }
            let (r, pos) = tf[i];
            let rf = b.rot(&r, f);
            let rt = b.rot(&r, t);
            let pxf = b.cross(pos, rf);
            f = rf;
            t = b.vadd(rt, pxf);
            match parent {
                Some(p) => i = p,
                None => {
                    hbase[k] = [f[0], f[1], f[2], t[0], t[1], t[2]];
                    break;
                }
            }
        }
    }
    // bodies -> DOFs (a mimic joint adds its multiplier)
    let nd = robot.dofs.len();
    let mut h = vec![zero; nd * nd];
    for (i, bi) in robot.bodies.iter().enumerate() {
        for (k, bk) in robot.bodies.iter().enumerate() {
            if hb[i][k] == zero {
                continue;
            }
            let (di, dk) = (bi.drive.dof, bk.drive.dof);
            let w = b.scale(bi.drive.multiplier * bk.drive.multiplier, hb[i][k]);
            h[di * nd + dk] = b.g.add(h[di * nd + dk], w);
        }
    }
    if let Some((j, ms, m)) = base_comp {
        // the base's own block, the spatial inertia of the whole robot about its origin: [M 1, -[MS]x; [MS]x, J]
        for a in 0..3 {
            h[a * nd + a] = m;
            for c in 0..3 {
                h[(3 + a) * nd + 3 + c] = j[a][c];
            }
            // the upper block -[MS]x = [MS]x^T: ([MS]x)_zy = MS_a, ([MS]x)_yz = -MS_a for (a, y, z) cyclic
            let (y, z) = ((a + 1) % 3, (a + 2) % 3);
            h[y * nd + 3 + z] = ms[a];
            h[z * nd + 3 + y] = b.g.neg(ms[a]);
        }
        for (k, bk) in robot.bodies.iter().enumerate() {
            let dk = bk.drive.dof;
            for a in 0..6 {
                let w = b.scale(bk.drive.multiplier, hbase[k][a]);
                h[a * nd + dk] = b.g.add(h[a * nd + dk], w);
            }
        }
    }
    for di in 0..nd {
        for dk in 0..di {
            h[di * nd + dk] = h[dk * nd + di];
        }
    }
    (b.g, h)
}

/// R J R^T for a symmetric J, the upper triangle computed and mirrored.
pub(crate) fn congruence(b: &mut Builder, r: &[V; 3], j: &[V; 3]) -> [V; 3] {
    let rj: [V; 3] = [0, 1, 2].map(|i| [0, 1, 2].map(|c| b.dot(r[i], [j[0][c], j[1][c], j[2][c]])));
    let mut out = [[0 as NodeId; 3]; 3];
    for i in 0..3 {
        for c in i..3 {
            out[i][c] = b.dot(rj[i], r[c]);
            out[c][i] = out[i][c];
        }
    }
    out
}

/// A revolute joint turning about a coordinate axis of its frame: (that axis k, the sign of the turn).
fn plane_axis(body: &crate::robot::Body) -> Option<(usize, f64)> {
    if body.kind != JointKind::Revolute {
        return None;
    }
    let k = (0..3).find(|&k| body.axis[k].abs() == 1.0)?;
    let others_zero = (0..3).all(|i| i == k || body.axis[i] == 0.0);
    others_zero.then_some((k, body.axis[k]))
}

/// R J R^T for R = R0 K, K the turn by the joint angle about axis k (sign σ), R0 the joint's constant rotation:
/// K J K^T first, in the plane (i, l) of the turn (i, l, k cyclic) with D = J_ii − J_ll,
///   J'_ii = J_ll + D c² − 2σ J_il s c,   J'_ll = J_ii + J_ll − J'_ii,   J'_il = σ D s c + J_il (c² − s²),
///   J'_ik = c J_ik − σ s J_lk,   J'_lk = σ s J_ik + c J_lk,   J'_kk = J_kk
/// (11 multiplications for a full J instead of 18), then R0 J' R0^T (free where R0 permutes axes).
fn plane_turn(
    b: &mut Builder,
    body: &crate::robot::Body,
    (k, sign): (usize, f64),
    j: [V; 3],
) -> [V; 3] {
    let d = body.drive;
    let angle = crate::expr::Angle::joint(d.dof as u16, d.multiplier, d.offset);
    let sin = b.s.sin(angle.clone());
    let cos = b.s.cos(angle);
    let (s0, c) = (b.trig(sin), b.trig(cos));
    let s = b.scale(sign, s0);
    let (i, l) = ((k + 1) % 3, (k + 2) % 3);
    let cc = b.g.mul(c, c);
    let ss = b.g.mul(s, s);
    let sc = b.g.mul(s, c);
    let s2 = b.g.add(sc, sc);
    let c2 = b.g.sub(cc, ss);
    let dd = b.g.sub(j[i][i], j[l][l]);
    let sum = b.g.add(j[i][i], j[l][l]);
    let t = b.g.mul(dd, cc);
    let u = b.g.mul(j[i][l], s2);
    let a = b.g.add(j[l][l], t);
    let jii = b.g.sub(a, u);
    let jll = b.g.sub(sum, jii);
    let t = b.g.mul(dd, sc);
    let u = b.g.mul(j[i][l], c2);
    let jil = b.g.add(t, u);
    let t = b.g.mul(c, j[i][k]);
    let u = b.g.mul(s, j[l][k]);
    let jik = b.g.sub(t, u);
    let t = b.g.mul(s, j[i][k]);
    let u = b.g.mul(c, j[l][k]);
    let jlk = b.g.add(t, u);
    let mut jp = [[j[k][k]; 3]; 3];
    for (x, y, v) in [
        (i, i, jii),
        (l, l, jll),
        (i, l, jil),
        (i, k, jik),
        (l, k, jlk),
    ] {
        jp[x][y] = v;
        jp[y][x] = v;
    }
    let r0: [V; 3] = [0, 1, 2].map(|x| [0, 1, 2].map(|y| b.c(body.rot[x][y])));
    congruence(b, &r0, &jp)
}
