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

/// The rotation of quaternion (x, y, z, w), as Eigen and Pinocchio form it (exact for a unit quaternion;
/// the same arithmetic otherwise), row-major.
pub fn quaternion_matrix(x: f64, y: f64, z: f64, w: f64) -> [f64; 9] {
    let (tx, ty, tz) = (2.0 * x, 2.0 * y, 2.0 * z);
    let (twx, twy, twz) = (tx * w, ty * w, tz * w);
    let (txx, txy, txz) = (tx * x, ty * x, tz * x);
    let (tyy, tyz, tzz) = (ty * y, tz * y, tz * z);
    [
        1.0 - (tyy + tzz),
        txy - twz,
        txz + twy,
        txy + twz,
        1.0 - (txx + tzz),
        tyz - twx,
        txz - twy,
        tyz + twx,
        1.0 - (txx + tyy),
    ]
}
