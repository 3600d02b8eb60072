//! The numeric policy, in one place: every tolerance symdyn applies to numbers, with what it means. The model
//! is exact in its structure (which addends exist) and f64 in its coefficients; these say where f64 rounding
//! is taken for an exact zero, an exact equality or an exact right angle.

/// An addend whose coefficient, after like addends are united, is at most this times the largest contribution
/// to it has cancelled (rounding residue of an exact zero): it is dropped and counted (`Poly::dropped`).
pub const CANCEL_TOL: f64 = 1e-11;

/// Two coefficients of an identity pair are equal (or opposite) when they differ by at most this, relative to
/// the larger; the identity then removes an addend (otherwise the unequal-coefficient form applies).
pub const COEF_EQ_TOL: f64 = 1e-10;

/// Two nodes of a calculating graph are the same polynomial when their values at random states differ by at
/// most this times the size of what was summed to reach them (`value_numbering`: rounding of evaluation,
/// which is far smaller, is all the difference an equal pair shows; residue of an exact zero is taken for it).
pub const VALUE_EQ_TOL: f64 = 1e-12;

/// A closed form built level by level (`reduce::levels`) takes a coefficient for a combination of others when
/// what is left is at most this times its largest coefficient (rounding of the elimination), and a combination's
/// weight within this of +-1 for +-1; every such build is checked against its polynomials before it competes.
pub const LINEAR_COMBINATION_TOL: f64 = 1e-12;

/// A numeric model's recursions in base parameters compete with its own (`Model::recursive_forms`) only when
/// the grouping is exact to this (the largest relative residual of Y - Y_b G over the states it is found
/// over, `identify::base_substitution`): the rules' groupings show ~1e-15, rounding; a least-squares grouping
/// near ill-conditioning shows more.
pub const BASE_EXACT_TOL: f64 = 1e-10;

/// Numbers a grouping into base parameters computes (sums of products of the URDF's numbers) are rounded to this
/// many significant digits (a relative change of at most 5e-15, the last bits of a double): the floating point of
/// 0.1 + 0.2 goes, the value stays (12 digits, as the frames' numbers, moved the PUMA's tau by 2.5e-11).
pub const GROUPED_DIGITS: usize = 15;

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

/// A URDF axis shorter than this is no direction (refused); one within `UNIT_AXIS_TOL` of length 1 is kept as
/// written, others are normalised.
pub const ZERO_AXIS_TOL: f64 = 1e-12;
pub const UNIT_AXIS_TOL: f64 = 1e-15;

/// A floating base's quaternion further than this from norm 1 is refused by `eval` (the rotation the exported
/// code forms from it is only a rotation for a unit quaternion).
pub const UNIT_QUATERNION_TOL: f64 = 1e-6;

/// Why a base quaternion (x, y, z, w) is refused: its norm (scaled, so that large entries do not overflow)
/// further than `UNIT_QUATERNION_TOL` from 1. None for a unit quaternion.
pub fn quaternion_refusal(xyzw: [f64; 4]) -> Option<String> {
    let big = xyzw.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let norm = if big > 0.0 && big.is_finite() {
        big * xyzw
            .iter()
            .map(|v| (v / big) * (v / big))
            .sum::<f64>()
            .sqrt()
    } else {
        big
    };
    ((norm - 1.0).abs() > UNIT_QUATERNION_TOL || !norm.is_finite()).then(|| {
        format!("the base quaternion (x y z w: q[3..7], the state's base.quaternion) has norm {norm:e}, not 1")
    })
}

/// A coefficient this close to +-1 is written without its number (LaTeX of the base parameters' definitions).
pub const UNIT_COEF_TOL: f64 = 1e-12;

/// An rpy angle within this of a multiple of pi/2 is that multiple (URDFs write 1.57079632679): its sine and
/// cosine are exactly 0 or +-1, which is what makes the model customised.
pub const RIGHT_ANGLE_TOL: f64 = 1e-9;

/// An rpy angle within this (but not within `RIGHT_ANGLE_TOL`) of a multiple of pi/2 is reported as probably
/// meant to be one (1.5708, 1.570796): it is not snapped unless asked for (`--snap-angles TOL`).
pub const NEAR_RIGHT_ANGLE: f64 = 1e-3;

/// A coefficient or offset of a compound angle within this (relative, at least absolute) of a grid point is
/// taken onto it (`ANGLE_GRID`): rounding of a few additions, far below the grid's spacing.
pub const ANGLE_SNAP_TOL: f64 = 1e-15;

/// The smallest extent (metres) a robot's scale-free tolerances are measured against, so that a robot whose
/// frames all sit at the origin still has a scale (`FRAME_LINE_TOL`).
pub const MIN_ROBOT_SIZE: f64 = 1e-3;

/// Rounding allowed in the physical checks of a link's inertia (positive semi-definite, triangle inequality),
/// relative to the largest principal moment: URDF inertias are written with a few digits.
pub const PHYSICAL_TOL: f64 = 1e-9;

/// A loop's constraint entry is identically zero when its developed and reduced coefficients are all below
/// this, or (over the symbolic budget) its values at random states are (`recursion::closure`): rounding of
/// an exact zero, far below any real coefficient of the URDF's numbers.
pub const VANISH_TOL: f64 = 1e-12;

/// The residual of a loop row that cannot move is a constant; above this (metres or radians) the loop can
/// never close, below it it is the rounding of a closed loop's anchors.
pub const CONSTANT_ROW_TOL: f64 = 1e-9;

/// A closed chain's Newton iteration has reached the closure when every residual row is this small (metres,
/// or radians for rotation rows): a few ulps of the robot's size, the accuracy f64 allows.
pub const CLOSURE_TOL: f64 = 1e-13;

/// A pivot this small relative to the largest makes a closed chain's passive Jacobian singular (the
/// constraint solve would amplify rounding beyond use).
pub const SINGULAR_TOL: f64 = 1e-10;

/// A closed form built level by level (`reduce::levels`) passes its check when it differs from its
/// polynomials at random states by at most this times the size of their sum: evaluation rounding passes,
/// a wrong combination does not.
pub const LEVELS_CHECK_TOL: f64 = 1e-9;
/// How far, relative to its largest coefficient, a level's coefficient may be from the combination of the
/// next level's targets that replaces it (`reduce::levels`): rounding only.
pub const LEVELS_COMBINATION_TOL: f64 = 1e-10;
/// How much larger than the coefficient the weighted targets of its combination may be (`reduce::levels`):
/// beyond it their sum cancels digits the coefficient needs.
pub const LEVELS_COMBINATION_GROWTH: f64 = 1e4;

/// A regressor column is zero (its parameter unidentifiable) when its norm is at most this times the
/// largest, and independent of the kept ones when its normalised residual is above the square root of this:
/// the regressor's rounding lies far below both, any real dependence far above.
pub const RANK_TOL: f64 = 1e-8;

/// Coefficients of a grouping into base parameters this small (relative to the columns' norms) are rounding.
pub const GROUPING_COEF_TOL: f64 = 1e-10;

/// A dependent column must be its grouping's combination of the kept columns to this (relative residual over
/// the stacked states); above it the grouping would not be exact and is refused.
pub const GROUPING_TOL: f64 = 1e-7;

/// A coefficient of a definition written in the URDF frames' parameters this much below the definition's
/// largest is the frames' rounding (the maps carry 12 digits), and one this close to +-1 is +-1.
pub const MAP_TOL: f64 = 1e-12;

/// The multiple of pi/2 nearest to `x` and the distance to it.
pub fn nearest_right_angle(x: f64) -> (f64, f64) {
    let k = (x / std::f64::consts::FRAC_PI_2).round();
    let r = k * std::f64::consts::FRAC_PI_2;
    (r, (x - r).abs())
}

/// Which tolerance a number was taken exact by (one counter each in `Approximations`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rule {
    /// `CANCEL_TOL`: a coefficient that was rounding residue taken for 0 (not an exact 0).
    Cancelled,
    /// `COEF_EQ_TOL`: two different coefficients taken as equal or opposite, or one taken for 0, by an identity.
    Equated,
    /// `ANGLE_GRID`: a compound angle's coefficient or offset moved onto the grid.
    Gridded,
    /// `ROUND_ZERO`: a non-zero constant written into a calculating graph as 0.
    Rounded,
    /// `RIGHT_ANGLE_TOL` or `--snap-angles`: an angle that is not a multiple of pi/2 in f64 taken as one.
    Snapped,
    /// `FRAME_LINE_TOL` or `FRAME_ROUND`: in the internal frames' algebra, axes that are not parallel taken as
    /// parallel, a common normal that is not zero taken as zero, a rotation entry or position that is not 0 or
    /// +-1 taken as one.
    FrameSnapped,
    /// `FRAME_DIGITS`: a number of the internal frames' algebra changed by rounding to 12 significant digits.
    FrameRounded,
}

/// How many numbers were taken for an exact zero, an exact equality or an exact right angle, by tolerance.
/// Exact zeros and equalities are not counted: only where a tolerance decided.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct Approximations {
    /// Addends whose coefficient, after like addends were united (developing, or an identity's product
    /// meeting an addend already there), was non-zero rounding residue and was dropped (`CANCEL_TOL`).
    pub cancelled: usize,
    /// Identity applications that took unequal coefficients as equal or opposite, and parts of a
    /// sum/difference split dropped as negligible (`COEF_EQ_TOL`).
    pub equated: usize,
    /// Compound-angle coefficients and offsets that were moved onto the grid (`ANGLE_GRID`).
    pub gridded: usize,
    /// Non-zero constants written into a calculating graph as 0, each time (`ROUND_ZERO`).
    pub rounded: usize,
    /// Angles taken as a multiple of pi/2 that are not one in f64: rpy angles within `--snap-angles`, sines
    /// and cosines of constant angles within `RIGHT_ANGLE_TOL` (`RIGHT_ANGLE_TOL`).
    pub snapped: usize,
    /// Numbers of the internal frames taken as exact: near-parallel axes as parallel, near-zero normals as
    /// zero, rotation entries and positions within `FRAME_ROUND` of 0 or +-1 as those (`FRAME_LINE_TOL`,
    /// `FRAME_ROUND`), in the framing the model keeps.
    pub frames_snapped: usize,
    /// Numbers of the internal frames (rotations, positions, moved inertial parameters, the parameter map)
    /// changed by rounding to `FRAME_DIGITS` significant digits, in the framing the model keeps.
    pub frames_rounded: usize,
}

impl Approximations {
    pub fn plus(self, o: Approximations) -> Approximations {
        Approximations {
            cancelled: self.cancelled + o.cancelled,
            equated: self.equated + o.equated,
            gridded: self.gridded + o.gridded,
            rounded: self.rounded + o.rounded,
            snapped: self.snapped + o.snapped,
            frames_snapped: self.frames_snapped + o.frames_snapped,
            frames_rounded: self.frames_rounded + o.frames_rounded,
        }
    }

    fn count(&mut self, rule: Rule, n: usize) {
        let c = match rule {
            Rule::Cancelled => &mut self.cancelled,
            Rule::Equated => &mut self.equated,
            Rule::Gridded => &mut self.gridded,
            Rule::Rounded => &mut self.rounded,
            Rule::Snapped => &mut self.snapped,
            Rule::FrameSnapped => &mut self.frames_snapped,
            Rule::FrameRounded => &mut self.frames_rounded,
        };
        *c += n;
    }
}

/// What one piece of work dropped and approximated: a model adds up the tallies of the work it keeps.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct Tally {
    /// Addends dropped as cancelled while developing, exact cancellations included (each where it
    /// happened, once, however many expressions share the intermediate).
    pub dropped: usize,
    pub approximations: Approximations,
}

impl Tally {
    pub fn plus(self, o: Tally) -> Tally {
        Tally {
            dropped: self.dropped + o.dropped,
            approximations: self.approximations.plus(o.approximations),
        }
    }
}

// The numbers are decided deep in arithmetic that knows no model (polynomial sums, angle sums, rotation
// entries), so they are counted on the thread and collected by `tallied` around the work a model keeps.
thread_local! {
    static TALLY: std::cell::Cell<Tally> = const {
        std::cell::Cell::new(Tally {
            dropped: 0,
            approximations: Approximations {
                cancelled: 0,
                equated: 0,
                gridded: 0,
                rounded: 0,
                snapped: 0,
                frames_snapped: 0,
                frames_rounded: 0,
            },
        })
    };
}

/// Count `n` numbers taken exact by `rule`.
pub fn note(rule: Rule, n: usize) {
    if n > 0 {
        TALLY.with(|t| {
            let mut v = t.get();
            v.approximations.count(rule, n);
            t.set(v);
        });
    }
}

/// Count what an earlier, separately tallied piece of work approximated (the internal frames of the robot
/// a model keeps: computed once per framing tried, counted for the one kept).
pub fn note_all(a: Approximations) {
    TALLY.with(|t| {
        let mut v = t.get();
        v.approximations = v.approximations.plus(a);
        t.set(v);
    });
}

/// Count `n` addends dropped as cancelled (exactly or within `CANCEL_TOL`) while developing.
pub fn note_dropped(n: usize) {
    if n > 0 {
        TALLY.with(|t| {
            let mut v = t.get();
            v.dropped += n;
            t.set(v);
        });
    }
}

/// Run `f` and return what it counted. The innermost `tallied` takes the counts of its work (an enclosing one
/// does not see them again), so each number is counted once, by the work that keeps its result.
pub fn tallied<R>(f: impl FnOnce() -> R) -> (R, Tally) {
    let outer = TALLY.with(|t| t.replace(Tally::default()));
    let r = f();
    let inner = TALLY.with(|t| t.replace(outer));
    (r, inner)
}
