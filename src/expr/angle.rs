//! Angles: combinations of joint positions, sum_j a_j q_j + offset, kept in a canonical sign.

use serde::Serialize;

// A coefficient or offset within rounding noise of a multiple of the grid is that multiple, so that sums of
// angles built in different orders (0.1 + 0.2 and 0.3) are the same angle; other values are kept as they are.
use crate::rules::numeric::{ANGLE_GRID as GRID, ANGLE_SNAP_TOL};

/// `x` on the grid where it is within rounding noise of it, and whether that moved it.
fn snap(x: f64) -> (f64, bool) {
    let r = (x / GRID).round() * GRID;
    let r = if (x - r).abs() <= ANGLE_SNAP_TOL * x.abs().max(1.0) {
        r
    } else {
        x
    };
    let r = if r.abs() < GRID / 2.0 { 0.0 } else { r };
    (r, r != x)
}

/// `sum coef_j * q_dof_j + offset`, terms sorted by DOF, no zero coefficient, first coefficient positive
/// (or, for a constant angle, offset >= 0).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Angle {
    pub terms: Vec<(u16, f64)>,
    pub offset: f64,
}

/// The hashable identity of an angle (bit patterns; -0.0 normalised), inline for the few joints an angle has
/// (it is built for every look-up).
pub type AngleKey = (smallvec::SmallVec<[(u16, u64); 4]>, u64);

fn bits(x: f64) -> u64 {
    if x == 0.0 {
        0
    } else {
        x.to_bits()
    }
}

impl Angle {
    pub fn joint(dof: u16, multiplier: f64, offset: f64) -> Angle {
        Angle {
            terms: vec![(dof, multiplier)],
            offset,
        }
    }

    pub fn key(&self) -> AngleKey {
        (
            self.terms.iter().map(|&(d, c)| (d, bits(c))).collect(),
            bits(self.offset),
        )
    }

    pub fn is_constant(&self) -> bool {
        self.terms.is_empty()
    }

    /// self + sign * other, NOT yet canonical, and how many of its numbers were moved onto the grid.
    pub fn combine(&self, other: &Angle, sign: f64) -> (Angle, usize) {
        let mut gridded = 0;
        let mut terms: Vec<(u16, f64)> = Vec::with_capacity(self.terms.len() + other.terms.len());
        let (mut i, mut j) = (0, 0);
        while i < self.terms.len() || j < other.terms.len() {
            let take_a = j >= other.terms.len()
                || (i < self.terms.len() && self.terms[i].0 < other.terms[j].0);
            let take_b = i >= self.terms.len()
                || (j < other.terms.len() && other.terms[j].0 < self.terms[i].0);
            let (d, c) = if take_a {
                i += 1;
                self.terms[i - 1]
            } else if take_b {
                j += 1;
                (other.terms[j - 1].0, sign * other.terms[j - 1].1)
            } else {
                i += 1;
                j += 1;
                (
                    self.terms[i - 1].0,
                    self.terms[i - 1].1 + sign * other.terms[j - 1].1,
                )
            };
            let (c, moved) = snap(c);
            gridded += usize::from(moved);
            if c != 0.0 {
                terms.push((d, c));
            }
        }
        let (offset, moved) = snap(self.offset + sign * other.offset);
        (Angle { terms, offset }, gridded + usize::from(moved))
    }

    /// The canonical form and the sign s with sin(self) = s sin(canonical), cos(self) = cos(canonical).
    pub fn canonical(mut self) -> (Angle, f64) {
        let negative = match self.terms.first() {
            Some(&(_, c)) => c < 0.0,
            None => self.offset < 0.0,
        };
        if negative {
            for t in &mut self.terms {
                t.1 = -t.1;
            }
            self.offset = -self.offset;
            (self, -1.0)
        } else {
            (self, 1.0)
        }
    }

    /// Value at joint positions `q` (indexed by DOF).
    pub fn value(&self, q: &[f64]) -> f64 {
        self.terms
            .iter()
            .map(|&(d, c)| c * q[d as usize])
            .sum::<f64>()
            + self.offset
    }
}
