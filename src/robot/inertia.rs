//! The ten standard inertial parameters of a body and how links merge into one.

use super::{Mat3, Vec3};
use crate::rules::numeric::PHYSICAL_TOL;
use serde::Serialize;

/// Inertia about the body-frame origin (XX..ZZ), first moments (MX, MY, MZ = mass * centre of mass), mass.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Inertia10 {
    pub xx: f64,
    pub xy: f64,
    pub xz: f64,
    pub yy: f64,
    pub yz: f64,
    pub zz: f64,
    pub mx: f64,
    pub my: f64,
    pub mz: f64,
    pub m: f64,
}

/// Names of the ten parameters, in the order of `Inertia10::as_array`.
pub const PARAM_NAMES: [&str; 10] = ["XX", "XY", "XZ", "YY", "YZ", "ZZ", "MX", "MY", "MZ", "M"];

impl Inertia10 {
    pub fn as_array(&self) -> [f64; 10] {
        [
            self.xx, self.xy, self.xz, self.yy, self.yz, self.zz, self.mx, self.my, self.mz, self.m,
        ]
    }

    pub fn from_array(a: [f64; 10]) -> Inertia10 {
        Inertia10 {
            xx: a[0],
            xy: a[1],
            xz: a[2],
            yy: a[3],
            yz: a[4],
            zz: a[5],
            mx: a[6],
            my: a[7],
            mz: a[8],
            m: a[9],
        }
    }

    /// A body of mass m with centre of mass c and inertia `ic` about the centre (both in body axes).
    pub fn from_com(m: f64, c: Vec3, ic: Mat3) -> Inertia10 {
        let c2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        // parallel axis theorem: J_origin = I_c + m (|c|^2 1 - c c^T)
        let j = |a: usize, b: usize| ic[a][b] + m * (if a == b { c2 } else { 0.0 } - c[a] * c[b]);
        Inertia10 {
            xx: j(0, 0),
            xy: j(0, 1),
            xz: j(0, 2),
            yy: j(1, 1),
            yz: j(1, 2),
            zz: j(2, 2),
            mx: m * c[0],
            my: m * c[1],
            mz: m * c[2],
            m,
        }
    }

    pub fn plus(&self, o: &Inertia10) -> Inertia10 {
        let (a, b) = (self.as_array(), o.as_array());
        Inertia10::from_array(std::array::from_fn(|i| a[i] + b[i]))
    }

    pub fn is_zero(&self) -> bool {
        self.as_array().iter().all(|&x| x == 0.0)
    }

    /// Inertia tensor about the origin as a matrix.
    pub fn tensor(&self) -> Mat3 {
        [
            [self.xx, self.xy, self.xz],
            [self.xy, self.yy, self.yz],
            [self.xz, self.yz, self.zz],
        ]
    }
}

/// The rotational inertia about the centre of mass of a link: an error when it is not positive semi-definite
/// (no body has it); `Some(warning)` when its principal moments break the triangle inequality (a + b >= c), as
/// textbook data that give only the moment that matters do (Corke's PUMA 560 link 1: Izz alone).
pub fn check_physical(link: &str, ic: &[[f64; 3]; 3]) -> crate::Result<Option<String>> {
    let m = nalgebra::Matrix3::from_fn(|i, j| ic[i][j]);
    let e = m.symmetric_eigen().eigenvalues;
    let (a, b, c) = (e[0], e[1], e[2]);
    let scale = a.abs().max(b.abs()).max(c.abs());
    let tol = PHYSICAL_TOL * scale;
    if a.min(b).min(c) < -tol {
        return Err(crate::Error::Inertia {
            link: link.to_string(),
            reason: format!(
                "a principal moment is negative (principal moments {a:e}, {b:e}, {c:e})"
            ),
        });
    }
    for (x, y, z) in [(a, b, c), (b, c, a), (c, a, b)] {
        if x + y < z - tol {
            return Ok(Some(format!(
                "link \"{link}\": principal moments {a:e}, {b:e}, {c:e} break the triangle inequality \
                 ({x:e} + {y:e} < {z:e}): no rigid body has this inertia"
            )));
        }
    }
    Ok(None)
}
