//! Numeric frame algebra on URDF values: rotations from rpy, products, transposes.

use crate::expr::symbols::{exact_cos, exact_sin};
use crate::robot::{Mat3, Vec3};

/// URDF's R = Rz(yaw) Ry(pitch) Rx(roll), with sin/cos of multiples of pi/2 exact.
pub fn rpy_matrix(rpy: Vec3) -> Mat3 {
    let (sr, cr) = (exact_sin(rpy[0]), exact_cos(rpy[0]));
    let (sp, cp) = (exact_sin(rpy[1]), exact_cos(rpy[1]));
    let (sy, cy) = (exact_sin(rpy[2]), exact_cos(rpy[2]));
    [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]
}

pub fn mat_mul(a: &Mat3, b: &Mat3) -> Mat3 {
    let mut r = [[0.0; 3]; 3];
    for (i, row) in r.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    r
}

pub fn mat_vec(a: &Mat3, v: &Vec3) -> Vec3 {
    [0, 1, 2].map(|i| a[i][0] * v[0] + a[i][1] * v[1] + a[i][2] * v[2])
}

pub fn transpose(a: &Mat3) -> Mat3 {
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| a[j][i]))
}

pub const IDENTITY: Mat3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
