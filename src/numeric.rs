//! The numeric policy, in one place: every tolerance symdyn applies to numbers, with what it means. The model
//! is exact in its structure (which addends exist) and f64 in its coefficients; these say where f64 rounding
//! is taken for an exact zero, an exact equality or an exact right angle.

/// An addend whose coefficient, after like addends are united, is at most this times the largest contribution
/// to it has cancelled (rounding residue of an exact zero): it is dropped and counted (`Poly::dropped`).
pub const CANCEL_TOL: f64 = 1e-11;

/// Two coefficients of an identity pair are equal (or opposite) when they differ by at most this, relative to
/// the larger; the identity then removes an addend (otherwise the unequal-coefficient form applies).
pub const COEF_EQ_TOL: f64 = 1e-10;

/// Coefficients and offsets of compound angles are kept on this grid (0.1 + 0.2 is 0.3), so angles that are
/// equal in exact arithmetic are one variable.
pub const ANGLE_GRID: f64 = 1e-12;

/// An entry of a constant rotation matrix this small in absolute value is an exact zero (rotation entries are
/// at most 1 in magnitude, so this is relative too).
pub const ROUND_ZERO: f64 = 1e-15;

/// Two joint axes are parallel when the sine of their angle is below this, and a common normal this short
/// (relative to the robot's size) has length zero: where symdyn's internal frames take the convention's
/// special cases (`robot::frames`).
pub const FRAME_LINE_TOL: f64 = 1e-9;

/// Entries of internal-frame rotations and positions within this of 0 or +-1 (positions: of 0, in metres) are
/// those values: rounding residue of the frame algebra.
pub const FRAME_ROUND: f64 = 1e-12;

/// Numbers the internal frames' algebra computes (rotation entries, positions, moved inertial parameters)
/// are rounded to this many significant digits (a relative change below 5e-13), so that values equal in exact
/// arithmetic are one constant of the graph whichever frames the URDF used.
pub const FRAME_DIGITS: usize = 12;

/// An rpy angle within this of a multiple of pi/2 is that multiple (URDFs write 1.57079632679): its sine and
/// cosine are exactly 0 or +-1, which is what makes the model customised.
pub const RIGHT_ANGLE_TOL: f64 = 1e-9;

/// An rpy angle within this (but not within `RIGHT_ANGLE_TOL`) of a multiple of pi/2 is reported as probably
/// meant to be one (1.5708, 1.570796): it is not snapped unless asked for (`--snap-angles TOL`).
pub const NEAR_RIGHT_ANGLE: f64 = 1e-3;

/// The multiple of pi/2 nearest to `x` and the distance to it.
pub fn nearest_right_angle(x: f64) -> (f64, f64) {
    let k = (x / std::f64::consts::FRAC_PI_2).round();
    let r = k * std::f64::consts::FRAC_PI_2;
    (r, (x - r).abs())
}
