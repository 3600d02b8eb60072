//! Gautier–Khalil's grouping rules in closed form (Gautier & Khalil 1990; Khalil & Dombre, "Modeling,
//! identification and control of robots", ch. 12), on body frames whose z axis is the joint axis (symdyn's
//! internal frames: modified DH, Khalil–Kleinfinger for trees). Each rule is exact: its coefficients are the
//! frames' constants (d_j, r_j, alpha_j), no tolerance is involved.
//!
//! - Revolute joint j: the part of body j that a rotation about z_j leaves unchanged, a point mass M_j at the
//!   origin, a first moment MZ_j along z_j and the inertia YY_j (1 - z z^T), moves like a body fixed to the
//!   parent; so YY_j, MZ_j and M_j are grouped: XXR_j = XX_j - YY_j, and the parent's ten parameters receive
//!   that part moved into its frame (in MDH: XXR_{j-1} = XX_{j-1} + YY_j + 2 r_j MZ_j + r_j^2 M_j,
//!   MXR_{j-1} = MX_{j-1} + d_j M_j, MR_{j-1} = M_{j-1} + M_j, ...).
//! - Prismatic joint j: body j turns with its parent, so its inertia tensor XX_j .. ZZ_j moves to the parent,
//!   rotated (the parent's J += R J_j R^T).
//!
//! Joints are taken from the leaves to the base, so what a body received is grouped on with its own
//! parameters; what a body on the fixed base would pass on has no effect at all. The particular rules near the
//! base (a first axis along gravity, parallel first axes, ...) are not written here: the numerical rank of what
//! the rules leave completes the set (`identification`).

use crate::robot::frames::moved_inertia;
use crate::robot::mat3::{mat_vec, transpose};
use crate::robot::{Inertia10, JointKind, Robot};
use std::collections::BTreeMap;

/// Parameter order within a body (`Inertia10::as_array`).
const XX: usize = 0;
const YY: usize = 3;
const ZZ: usize = 5;
const MZ: usize = 8;
const M: usize = 9;

/// A parameter's grouped definition: (original parameter index, coefficient).
pub type Definition = BTreeMap<usize, f64>;

/// What the general rules give, over the parameters about the frames they ran in (10 per body, in order).
#[derive(Clone, Debug)]
pub struct Rules {
    /// For each parameter: its grouped definition (itself with coefficient 1 plus grouped parameters), or None
    /// when the rules grouped it into others.
    pub defs: Vec<Option<Definition>>,
}

impl Rules {
    /// The parameters the rules keep, in parameter order.
    pub fn survivors(&self) -> Vec<usize> {
        (0..self.defs.len())
            .filter(|&x| self.defs[x].is_some())
            .collect()
    }
}

/// The grouping rules on `robot`, or None when a body's frame does not have z along its joint axis (the rules
/// are written for such frames).
pub fn group(robot: &Robot) -> Option<Rules> {
    if robot.bodies.iter().any(|b| b.axis != [0.0, 0.0, 1.0]) {
        return None;
    }
    let np = 10 * robot.bodies.len();
    let mut defs: Vec<Option<Definition>> =
        (0..np).map(|x| Some(BTreeMap::from([(x, 1.0)]))).collect();
    for j in (0..robot.bodies.len()).rev() {
        let b = &robot.bodies[j];
        // the part of body j that is passed on, as (unit parameter vector in body j's frame, its definition)
        let mut passed: Vec<([f64; 10], Definition)> = Vec::new();
        match b.kind {
            JointKind::Revolute => {
                let yy = defs[10 * j + YY].take()?;
                let mz = defs[10 * j + MZ].take()?;
                let m = defs[10 * j + M].take()?;
                // XXR_j = XX_j - YY_j: YY_j (1 - z z^T) leaves with the rest
                let xx = defs[10 * j + XX].as_mut()?;
                add_scaled(xx, &yy, -1.0);
                passed.push((unit(&[XX, YY]), yy));
                passed.push((unit(&[MZ]), mz));
                passed.push((unit(&[M]), m));
            }
            JointKind::Prismatic => {
                for s in XX..=ZZ {
                    let d = defs[10 * j + s].take()?;
                    passed.push((unit(&[s]), d));
                }
            }
        }
        let Some(p) = b.parent else {
            // fixed to the base: no effect
            continue;
        };
        // the parent's frame in body j's frame (the passed part does not depend on q_j)
        let rt = transpose(&b.rot);
        let back = mat_vec(&rt, &b.pos).map(|x| -x);
        for (u, d) in passed {
            let moved = moved_inertia(&Inertia10::from_array(u), &rt, &back).as_array();
            for (s, &c) in moved.iter().enumerate() {
                if c != 0.0 {
                    add_scaled(defs[10 * p + s].as_mut()?, &d, c);
                }
            }
        }
    }
    Some(Rules { defs })
}

/// A parameter vector with ones at `at`.
fn unit(at: &[usize]) -> [f64; 10] {
    let mut u = [0.0; 10];
    for &s in at {
        u[s] = 1.0;
    }
    u
}

fn add_scaled(to: &mut Definition, d: &Definition, k: f64) {
    for (&x, &c) in d {
        let v = to.entry(x).or_insert(0.0);
        *v += k * c;
        if *v == 0.0 {
            to.remove(&x);
        }
    }
}
