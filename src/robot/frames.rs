//! symdyn's own body frames, placed from the joint axes so that the model's cost does not depend on how the
//! URDF's author placed the link frames.
//!
//! Khalil–Kleinfinger's convention (modified DH, extended to trees): body k's z axis is its joint axis; its x
//! axis is the common normal from its axis to its main child's axis (the child that moves the most bodies) and
//! its origin is that normal's foot. Where the normal is not unique (parallel or coincident axes, no moving
//! child) the origin is where the parent's normal arrives and x continues the parent's normal, so that as many
//! of the transform's parameters as possible are zero. The base frame is turned like the main root body's frame
//! at q = 0 (gravity turned with it), so the first transform has no constant rotation.
//!
//! The construction uses only the axis lines (in the world, at q = 0), so two URDFs of the same mechanism get
//! the same internal frames whatever their link frames. Joint-space results are unchanged; inertial data and
//! loop anchors are moved into the new frames, and each body keeps the URDF frame's parameters and the map
//! from them (`FrameChange`) so that a symbolic model can keep the URDF's parameters.

use super::{Body, Inertia10, Mat3, Robot, Vec3};
use crate::robot::mat3::{mat_mul, mat_vec, transpose, IDENTITY};
use crate::rules::numeric::{
    note, tallied, Rule, FRAME_DIGITS, FRAME_LINE_TOL, FRAME_ROUND, GROUPED_DIGITS,
};
use serde::Serialize;

/// Which body frames the recursion uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Frames {
    /// The cheaper (P and H recursions, mul + add) of symdyn's internal frames and the URDF's link frames.
    Auto,
    /// symdyn's own frames from the joint axes (`robot::frames`).
    Internal,
    /// The URDF's link frames.
    Urdf,
}

impl Frames {
    pub fn parse(s: &str) -> Option<Frames> {
        match s {
            "auto" => Some(Frames::Auto),
            "internal" => Some(Frames::Internal),
            "urdf" => Some(Frames::Urdf),
            _ => None,
        }
    }
}

/// How a body's internal frame sits in its URDF frame, and the URDF frame's inertial parameters.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FrameChange {
    /// Pose of the internal frame in the URDF body frame.
    pub rot: Mat3,
    pub pos: Vec3,
    /// The inertial parameters about the URDF body frame.
    pub urdf_inertia: Inertia10,
    /// A symbolic model's XXk..Mk are the URDF frame's (moved into the internal frame by `parameter_map` in
    /// the graph); false: they are the internal frame's.
    pub urdf_parameters: bool,
}

impl FrameChange {
    /// The linear map from the URDF frame's ten parameters to the internal frame's: row s holds the
    /// coefficients of internal parameter s (order of `Inertia10::as_array`).
    pub fn parameter_map(&self) -> [[f64; 10]; 10] {
        parameter_map(&self.rot, &self.pos)
    }

    /// Count what `parameter_map` takes as exact (once, for the framing a model keeps: the map itself is
    /// formed each time a recursion is built).
    fn note_map(&self) {
        for t in 0..10 {
            let mut unit = [0.0; 10];
            unit[t] = 1.0;
            let moved =
                moved_inertia(&Inertia10::from_array(unit), &self.rot, &self.pos).as_array();
            for x in moved {
                note_round(x);
            }
        }
    }
}

/// The linear map from the ten parameters about a frame to those about a frame at pose (rot, pos) in it.
pub fn parameter_map(rot: &Mat3, pos: &Vec3) -> [[f64; 10]; 10] {
    let mut map = [[0.0; 10]; 10];
    for t in 0..10 {
        let mut unit = [0.0; 10];
        unit[t] = 1.0;
        let moved = moved_inertia(&Inertia10::from_array(unit), rot, pos).as_array();
        for s in 0..10 {
            map[s][t] = round(moved[s]);
        }
    }
    map
}

/// A body frame's pose in its URDF frame (the identity when it is the URDF's).
pub fn pose_in_urdf(body: &Body) -> (Mat3, Vec3) {
    body.frame
        .as_ref()
        .map_or((IDENTITY, [0.0; 3]), |f| (f.rot, f.pos))
}

/// The map from the parameters about a frame at pose `about` in the body's URDF frame to those about the
/// body's frame; None when the two frames are one.
pub fn map_from(about: &(Mat3, Vec3), body: &Body) -> Option<[[f64; 10]; 10]> {
    let (r, p) = quiet_snap(relative(about, &pose_in_urdf(body)));
    (r != IDENTITY || p != [0.0; 3]).then(|| parameter_map(&r, &p))
}

/// A pose composed of snapped poses, its rounding residue removed without counting it (the poses' own
/// snapping was counted where they were placed; this only undoes the composition's floating point).
fn quiet_snap((r, p): (Mat3, Vec3)) -> (Mat3, Vec3) {
    (
        r.map(|row| row.map(round)),
        p.map(|x| {
            if x.abs() < FRAME_ROUND {
                0.0
            } else {
                digits(x)
            }
        }),
    )
}

/// A line: a point and a unit direction.
#[derive(Clone, Copy)]
struct Line {
    p: Vec3,
    a: Vec3,
}

/// Where a body's internal origin lies on its axis and where its x axis points: the convention's choice, or
/// at the centre of mass (its projection on the axis; x towards it), which can make the first moments sparse.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Choice {
    origin_at_com: bool,
    x_to_com: bool,
}

const CONVENTION: Choice = Choice {
    origin_at_com: false,
    x_to_com: false,
};

/// The robot with every body in its internal frame (the convention's choices). `keep_urdf_parameters`: record
/// each body's `FrameChange` (the symbolic model's parameters stay the URDF frame's); otherwise the internal
/// frame's parameters are the model's parameters.
pub fn internal(robot: &Robot, keep_urdf_parameters: bool) -> Robot {
    let geo = Geometry::of(robot);
    placed(
        robot,
        &geo,
        &vec![CONVENTION; robot.bodies.len()],
        keep_urdf_parameters,
    )
}

/// The robot in the frames of `choices`, with what their algebra took as exact (`Robot::frame_approximations`;
/// counted by the model only for the framing it keeps).
fn placed(robot: &Robot, geo: &Geometry, choices: &[Choice], keep_urdf_parameters: bool) -> Robot {
    let (mut r, tally) = tallied(|| {
        let r = apply(
            robot,
            geo,
            &geo.frames(robot, choices),
            keep_urdf_parameters,
        );
        for b in &r.bodies {
            if let Some(f) = b.frame.as_ref().filter(|f| f.urdf_parameters) {
                f.note_map();
            }
        }
        r
    });
    r.frame_approximations = tally.approximations;
    r
}

/// The internal frames of the convention (no centre-of-mass choice) for a robot in any of its framings, each
/// body's `FrameChange` relative to its URDF frame (composed with the one the robot's body already has), the
/// parameters the URDF frames' where the robot's are.
pub fn convention(robot: &Robot) -> Robot {
    // cleared, so that a body's new FrameChange is relative to its present frame (None: the same frame)
    let mut bare = robot.clone();
    for b in &mut bare.bodies {
        b.frame = None;
    }
    let mut out = internal(&bare, true);
    for (b, old) in out.bodies.iter_mut().zip(&robot.bodies) {
        let Some(f0) = &old.frame else {
            continue;
        };
        let (rot, pos) = match &b.frame {
            Some(f1) => quiet_snap(compose(&(f0.rot, f0.pos), &(f1.rot, f1.pos))),
            None => (f0.rot, f0.pos),
        };
        b.frame = (rot != IDENTITY || pos != [0.0; 3]).then_some(FrameChange {
            rot,
            pos,
            urdf_inertia: f0.urdf_inertia,
            urdf_parameters: f0.urdf_parameters,
        });
    }
    out
}

/// `internal`, then each body's frame choice changed (origin and x at the centre of mass) wherever that lowers
/// `cost`, one body at a time in depth-first order (at most 3 tries per body: a bounded, greedy search).
pub fn internal_cheapest(
    robot: &Robot,
    keep_urdf_parameters: bool,
    mut cost: impl FnMut(&Robot) -> usize,
) -> Robot {
    let geo = Geometry::of(robot);
    let n = robot.bodies.len();
    let mut choices = vec![CONVENTION; n];
    let build = |c: &[Choice]| placed(robot, &geo, c, keep_urdf_parameters);
    let mut best_robot = build(&choices);
    let mut best = cost(&best_robot);
    for k in 0..n {
        if geo.com[k].is_none() {
            continue;
        }
        for (at, to) in [(true, false), (false, true), (true, true)] {
            let mut trial = choices.clone();
            trial[k] = Choice {
                origin_at_com: at,
                x_to_com: to,
            };
            let r = build(&trial);
            let c = cost(&r);
            if c < best {
                best = c;
                best_robot = r;
                choices = trial;
            }
        }
    }
    best_robot
}

/// The URDF's geometry at q = 0, in the world: body frames, joint axis lines, centres of mass.
struct Geometry {
    world: Vec<(Mat3, Vec3)>,
    lines: Vec<Line>,
    com: Vec<Option<Vec3>>,
    size: f64,
    main_child: Vec<Option<usize>>,
    main_root: Option<usize>,
}

impl Geometry {
    fn of(robot: &Robot) -> Geometry {
        let n = robot.bodies.len();
        let mut world: Vec<(Mat3, Vec3)> = Vec::with_capacity(n);
        for b in &robot.bodies {
            let (pr, pp) = b.parent.map_or((IDENTITY, [0.0; 3]), |p| world[p]);
            world.push(compose(&(pr, pp), &(b.rot, b.pos)));
        }
        let lines: Vec<Line> = (0..n)
            .map(|k| Line {
                p: world[k].1,
                a: unit(mat_vec(&world[k].0, &robot.bodies[k].axis)),
            })
            .collect();
        let com = (0..n)
            .map(|k| {
                let i = &robot.bodies[k].inertia;
                (i.m > 0.0).then(|| {
                    let c = [i.mx / i.m, i.my / i.m, i.mz / i.m];
                    add(world[k].1, mat_vec(&world[k].0, &c))
                })
            })
            .collect();
        Geometry {
            size: robot_size(&lines),
            world,
            lines,
            com,
            main_child: main_children(robot),
            main_root: main_root(robot),
        }
    }

    /// Each body's internal frame in the world at q = 0, for the given choices.
    fn frames(&self, robot: &Robot, choices: &[Choice]) -> Vec<(Mat3, Vec3)> {
        let size = self.size;
        let lines = &self.lines;
        let mut frames: Vec<(Mat3, Vec3)> = Vec::with_capacity(lines.len());
        for k in 0..lines.len() {
            let l = lines[k];
            // where the parent's normal arrives on this axis, and its direction
            let (arrive, x_in) = match robot.bodies[k].parent {
                Some(p) => {
                    let (pr, po) = frames[p];
                    let parent = Line {
                        p: po,
                        a: lines[p].a,
                    };
                    match common_normal(&parent, &l, size) {
                        Normal::Unique { from, to } => {
                            let d = sub(to, from);
                            let x = if long(norm(d), size) {
                                unit(d)
                            } else {
                                unit(cross(parent.a, l.a))
                            };
                            (to, x)
                        }
                        Normal::Parallel => {
                            let at = project(&l, po);
                            let d = sub(at, po);
                            let x = if long(norm(d), size) {
                                unit(d)
                            } else {
                                column(&pr, 0)
                            };
                            (at, x)
                        }
                    }
                }
                None => (project(&l, [0.0; 3]), [1.0, 0.0, 0.0]),
            };
            let here = Line { p: arrive, a: l.a };
            let (mut origin, mut x) = match self.main_child[k] {
                Some(c) => match common_normal(&here, &lines[c], size) {
                    Normal::Unique { from, to } => {
                        let d = sub(to, from);
                        let x = if long(norm(d), size) {
                            unit(d)
                        } else {
                            unit(cross(l.a, lines[c].a))
                        };
                        (from, x)
                    }
                    Normal::Parallel => {
                        let d = perpendicular(sub(lines[c].p, arrive), l.a);
                        if long(norm(d), size) {
                            (arrive, unit(d))
                        } else {
                            (arrive, perpendicular_unit(x_in, l.a))
                        }
                    }
                },
                None => (arrive, perpendicular_unit(x_in, l.a)),
            };
            if let Some(c) = self.com[k] {
                if choices[k].origin_at_com {
                    origin = project(&l, c);
                }
                let d = perpendicular(sub(c, origin), l.a);
                if choices[k].x_to_com && long(norm(d), size) {
                    x = unit(d);
                }
            }
            let y = cross(l.a, x);
            let rot = [0, 1, 2].map(|i| [x[i], y[i], l.a[i]]);
            frames.push((rot, origin));
        }
        frames
    }
}

/// The robot with its bodies in `frames` (world poses at q = 0).
fn apply(
    robot: &Robot,
    geo: &Geometry,
    frames: &[(Mat3, Vec3)],
    keep_urdf_parameters: bool,
) -> Robot {
    let n = robot.bodies.len();
    let mut out = robot.clone();
    if n == 0 {
        return out;
    }
    // the base frame: turned like the main root body's frame, at the world origin
    // (a floating base's frame is the base link's: its coordinates mean that frame)
    let base_rot = match geo.main_root {
        Some(r) if robot.floating.is_none() => snap_rotation(frames[r].0),
        _ => IDENTITY,
    };
    let base = (base_rot, [0.0; 3]);
    out.base_rot = mat_mul(&robot.base_rot, &base_rot);
    out.gravity = snap_vec(mat_vec(&transpose(&base_rot), &robot.gravity));
    for k in 0..n {
        let old = &robot.bodies[k];
        let parent = old.parent.map_or(base, |p| frames[p]);
        let (rot, pos) = relative(&parent, &frames[k]);
        // the internal frame in the URDF body frame
        let (crot, cpos) = relative(&geo.world[k], &frames[k]);
        let (crot, cpos) = (snap_rotation(crot), snap_vec(cpos));
        let b = &mut out.bodies[k];
        b.rot = snap_rotation(rot);
        b.pos = snap_vec(pos);
        b.axis = [0.0, 0.0, 1.0];
        if crot != IDENTITY || cpos != [0.0; 3] {
            b.inertia = snap_inertia(moved_inertia(&old.inertia, &crot, &cpos));
            b.frame = Some(FrameChange {
                rot: crot,
                pos: cpos,
                urdf_inertia: old.parameters(),
                urdf_parameters: keep_urdf_parameters,
            });
        }
        // loop anchors on this body move with its frame
        for lp in out.loops.iter_mut() {
            for an in [&mut lp.a, &mut lp.b] {
                if an.body == Some(k) {
                    let (r, p) = relative(&(crot, cpos), &(an.rot, an.pos));
                    an.rot = snap_rotation(r);
                    an.pos = snap_vec(p);
                }
            }
        }
    }
    out
}

/// Inertial parameters about a frame at pose (r, p) in the current frame, in its axes:
/// J' = R^T (J + M(|p|^2 1 - p p^T) - 2 (MS.p) 1 + MS p^T + p MS^T) R, MS' = R^T (MS - M p).
pub fn moved_inertia(i: &Inertia10, r: &Mat3, p: &Vec3) -> Inertia10 {
    let j = i.tensor();
    let ms = [i.mx, i.my, i.mz];
    let pp: f64 = p.iter().map(|x| x * x).sum();
    let msp: f64 = (0..3).map(|k| ms[k] * p[k]).sum();
    let mut a = [[0.0; 3]; 3];
    for u in 0..3 {
        for v in 0..3 {
            let d = if u == v { 1.0 } else { 0.0 };
            a[u][v] = j[u][v] + i.m * (d * pp - p[u] * p[v]) - 2.0 * msp * d
                + ms[u] * p[v]
                + p[u] * ms[v];
        }
    }
    let rt = transpose(r);
    let jn = mat_mul(&mat_mul(&rt, &a), r);
    let msn = mat_vec(&rt, &[0, 1, 2].map(|k| ms[k] - i.m * p[k]));
    Inertia10 {
        xx: jn[0][0],
        xy: jn[0][1],
        xz: jn[0][2],
        yy: jn[1][1],
        yz: jn[1][2],
        zz: jn[2][2],
        mx: msn[0],
        my: msn[1],
        mz: msn[2],
        m: i.m,
    }
}

enum Normal {
    /// The feet of the common normal on the first and second line.
    Unique { from: Vec3, to: Vec3 },
    /// Parallel (or coincident) lines, or lines so nearly parallel that the normal lies far outside the robot.
    Parallel,
}

fn common_normal(l1: &Line, l2: &Line, size: f64) -> Normal {
    let c = cross(l1.a, l2.a);
    let s2: f64 = c.iter().map(|x| x * x).sum();
    if s2.sqrt() < FRAME_LINE_TOL {
        note(Rule::FrameSnapped, usize::from(s2 != 0.0));
        return Normal::Parallel;
    }
    // closest points p1 + t1 a1, p2 + t2 a2
    let w = sub(l1.p, l2.p);
    let b = dot(l1.a, l2.a);
    let (d, e) = (dot(l1.a, w), dot(l2.a, w));
    let t1 = (b * e - d) / s2;
    let t2 = (e - b * d) / s2;
    // a normal far outside the robot (nearly parallel axes) would put huge numbers in the model
    if t1.abs() > 10.0 * size || t2.abs() > 10.0 * size {
        return Normal::Parallel;
    }
    Normal::Unique {
        from: add(l1.p, scale(l1.a, t1)),
        to: add(l2.p, scale(l2.a, t2)),
    }
}

/// Each body's main child: the moving child that moves the most bodies (the first of equals).
fn main_children(robot: &Robot) -> Vec<Option<usize>> {
    let below = subtree_sizes(robot);
    let mut out: Vec<Option<usize>> = vec![None; robot.bodies.len()];
    for (k, b) in robot.bodies.iter().enumerate() {
        if let Some(p) = b.parent {
            if out[p].is_none_or(|c| below[k] > below[c]) {
                out[p] = Some(k);
            }
        }
    }
    out
}

fn main_root(robot: &Robot) -> Option<usize> {
    let below = subtree_sizes(robot);
    let mut best: Option<usize> = None;
    for (k, b) in robot.bodies.iter().enumerate() {
        if b.parent.is_none() && best.is_none_or(|r| below[k] > below[r]) {
            best = Some(k);
        }
    }
    best
}

fn subtree_sizes(robot: &Robot) -> Vec<usize> {
    let mut below = vec![1usize; robot.bodies.len()];
    for k in (0..robot.bodies.len()).rev() {
        if let Some(p) = robot.bodies[k].parent {
            below[p] += below[k];
        }
    }
    below
}

/// The robot's extent (for scale-free tolerances), at least 1 m's worth of nothing.
fn robot_size(lines: &[Line]) -> f64 {
    lines
        .iter()
        .map(|l| norm(l.p))
        .fold(0.0, f64::max)
        .max(crate::rules::numeric::MIN_ROBOT_SIZE)
}

impl Body {
    /// The values of the parameters a symbolic model of this body uses (the URDF frame's unless the model asked
    /// for the internal frames' parameters).
    pub fn parameters(&self) -> Inertia10 {
        match &self.frame {
            Some(f) if f.urdf_parameters => f.urdf_inertia,
            _ => self.inertia,
        }
    }
}

fn compose(a: &(Mat3, Vec3), b: &(Mat3, Vec3)) -> (Mat3, Vec3) {
    (mat_mul(&a.0, &b.0), add(a.1, mat_vec(&a.0, &b.1)))
}

/// b in a's frame: a^-1 b.
fn relative(a: &(Mat3, Vec3), b: &(Mat3, Vec3)) -> (Mat3, Vec3) {
    let at = transpose(&a.0);
    (mat_mul(&at, &b.0), mat_vec(&at, &sub(b.1, a.1)))
}

/// `x` within `FRAME_ROUND` of 0 or +-1 taken as that, otherwise to `FRAME_DIGITS` digits.
fn round(x: f64) -> f64 {
    round_rule(x).0
}

fn round_rule(x: f64) -> (f64, Rule) {
    let r = x.round();
    if (x - r).abs() < FRAME_ROUND && r.abs() <= 1.0 {
        (r, Rule::FrameSnapped)
    } else {
        (digits(x), Rule::FrameRounded)
    }
}

/// `round`, counting the number when it changes it.
fn note_round(x: f64) -> f64 {
    let (y, rule) = round_rule(x);
    note(rule, usize::from(y != x));
    y
}

/// `x` within `tol` of 0 taken as 0, otherwise to `FRAME_DIGITS` digits; counted when changed.
fn note_small(x: f64, tol: f64) -> f64 {
    let (y, rule) = if x.abs() < tol {
        (0.0, Rule::FrameSnapped)
    } else {
        (digits(x), Rule::FrameRounded)
    };
    note(rule, usize::from(y != x));
    y
}

/// Whether a length `d` counts as non-zero (`FRAME_LINE_TOL` times `size`); a non-zero length taken as zero is
/// counted.
fn long(d: f64, size: f64) -> bool {
    let long = d > FRAME_LINE_TOL * size;
    note(Rule::FrameSnapped, usize::from(!long && d != 0.0));
    long
}

/// `x` to `FRAME_DIGITS` significant digits: values equal in exact arithmetic but reached by different frame
/// algebra (0.0003 and 0.00030000000000000165) become one constant, which the graph then shares.
fn digits(x: f64) -> f64 {
    significant(x, FRAME_DIGITS)
}

/// `x` to `d` significant digits.
fn significant(x: f64, d: usize) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    format!("{:.*e}", d - 1, x).parse().unwrap_or(x)
}

fn snap_rotation(r: Mat3) -> Mat3 {
    r.map(|row| row.map(note_round))
}

fn snap_vec(v: Vec3) -> Vec3 {
    v.map(|x| note_small(x, FRAME_ROUND))
}

/// A body's ten parameters computed through frame maps or groupings (a numeric model in base parameters): the
/// rounding residue of exact zeros removed, relative to the body's largest (`FRAME_ROUND`), and the others
/// rounded to `GROUPED_DIGITS`, not counted (like `quiet_snap`: the numbers they are composed of were counted
/// where they were placed). An exact zero of the grouping (XX2 - YY2 of a symmetric body, moved by a turned
/// frame) is then a zero of the graph whichever frames the URDF used, and 0.30000000000000004 is 0.3.
pub fn snap_parameters(a: [f64; 10]) -> [f64; 10] {
    let big = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    a.map(|x| {
        if x.abs() < FRAME_ROUND * big {
            0.0
        } else {
            significant(x, GROUPED_DIGITS)
        }
    })
}

fn snap_inertia(i: Inertia10) -> Inertia10 {
    // rounding residue of exact zeros, relative to the body's largest parameter
    let a = i.as_array();
    let big = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    Inertia10::from_array(a.map(|x| note_small(x, FRAME_ROUND * big)))
}

fn column(r: &Mat3, j: usize) -> Vec3 {
    [r[0][j], r[1][j], r[2][j]]
}

fn project(l: &Line, p: Vec3) -> Vec3 {
    add(l.p, scale(l.a, dot(sub(p, l.p), l.a)))
}

fn perpendicular(v: Vec3, a: Vec3) -> Vec3 {
    sub(v, scale(a, dot(v, a)))
}

/// v made perpendicular to a and unit; some perpendicular when v is along a.
fn perpendicular_unit(v: Vec3, a: Vec3) -> Vec3 {
    let p = perpendicular(v, a);
    if long(norm(p), 1.0) {
        return unit(p);
    }
    let other = if a[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    unit(perpendicular(other, a))
}

fn add(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn sub(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn scale(a: Vec3, k: f64) -> Vec3 {
    a.map(|x| x * k)
}

fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm(a: Vec3) -> f64 {
    dot(a, a).sqrt()
}

fn unit(a: Vec3) -> Vec3 {
    scale(a, 1.0 / norm(a))
}
