//! Interned variables: joint positions, velocities, accelerations, sin and cos of angles, symbolic parameters.

use super::angle::{Angle, AngleKey};
use super::fxhash::FxHashMap;
use serde::Serialize;

pub type VarId = u32;

/// What a variable stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
pub enum Var {
    /// q_i (only prismatic displacements appear as such; revolute angles enter through sin and cos).
    Q(u16),
    /// q'_i
    Dq(u16),
    /// q''_i
    Ddq(u16),
    /// sin of angle number `n` of the table.
    Sin(u32),
    /// cos of angle number `n` of the table.
    Cos(u32),
    /// A symbolic parameter (index into the model's parameter list).
    Param(u32),
    /// Entry `k` (row-major) of a floating base's orientation R (base to world axes) as its quaternion gives it:
    /// gravity in the base frame and the centroidal axes are linear in them, so every expression stays a
    /// polynomial; exported code computes them from the quaternion first.
    BaseRot(u8),
    /// sgn(q'_i) (-1, 0 or 1), the factor of Coulomb friction: a basic quantity of its own, computed from q'
    /// first, so that every expression stays a polynomial.
    SgnDq(u16),
    /// tau_i, the joint force the forward dynamics takes.
    Tau(u16),
}

/// The table of variables and angles of one model. Ids are stable: later phases only append.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Symbols {
    vars: Vec<Var>,
    #[serde(skip)]
    var_index: FxHashMap<Var, VarId>,
    angles: Vec<Angle>,
    #[serde(skip)]
    angle_index: FxHashMap<AngleKey, u32>,
    /// Names of the symbolic parameters (XX1 ... M6, g), in parameter order.
    pub param_names: Vec<String>,
    #[serde(skip)]
    trig_counts: TrigCounts,
}

/// What the sines and cosines of a list of trigonometric variables cost (`Graph::counts`, by the plan of
/// `graph::trig_plan`), by the list: the candidate forms of one model ask it again and again for the same
/// lists. A function of the table, which only grows, so an entry stays right; a copy of the table starts
/// empty (the copies grow apart).
#[derive(Default)]
struct TrigCounts(std::sync::Mutex<FxHashMap<Vec<VarId>, crate::rules::cost::OpCounts>>);

/// Lists kept at most; then the memo starts again.
const TRIG_COUNTS_KEPT: usize = 4096;

impl Clone for TrigCounts {
    fn clone(&self) -> TrigCounts {
        TrigCounts::default()
    }
}

impl std::fmt::Debug for TrigCounts {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("TrigCounts")
    }
}

/// Either a trigonometric variable (with its sign) or a constant, for sin/cos of an angle that may be constant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Trig {
    Var(f64, VarId),
    Const(f64),
}

impl Symbols {
    /// The cost of the sines and cosines of `vars` (in that order), `count()` the first time.
    pub fn trig_counts(
        &self,
        vars: &[VarId],
        count: impl FnOnce() -> crate::rules::cost::OpCounts,
    ) -> crate::rules::cost::OpCounts {
        let mut memo = self
            .trig_counts
            .0
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        if let Some(&c) = memo.get(vars) {
            return c;
        }
        let c = count();
        if memo.len() >= TRIG_COUNTS_KEPT {
            memo.clear();
        }
        memo.insert(vars.to_vec(), c);
        c
    }

    pub fn intern(&mut self, v: Var) -> VarId {
        let k = v;
        if let Some(&id) = self.var_index.get(&k) {
            return id;
        }
        let id = self.vars.len() as VarId;
        self.vars.push(v);
        self.var_index.insert(k, id);
        id
    }

    /// The id of a variable already interned.
    pub fn intern_lookup(&self, v: Var) -> Option<VarId> {
        self.var_index.get(&v).copied()
    }

    pub fn var(&self, id: VarId) -> &Var {
        &self.vars[id as usize]
    }

    pub fn len(&self) -> usize {
        self.vars.len()
    }

    pub fn is_empty(&self) -> bool {
        self.vars.is_empty()
    }

    pub fn angle(&self, n: u32) -> &Angle {
        &self.angles[n as usize]
    }

    /// Angles interned so far (the angle table's size).
    pub fn angle_count(&self) -> usize {
        self.angles.len()
    }

    /// Whether a canonical angle is interned already.
    pub fn knows_angle(&self, a: &Angle) -> bool {
        self.angle_index.contains_key(&a.key())
    }

    /// Whether the sine (or cosine) of a canonical angle is a variable already.
    pub fn knows_trig(&self, a: &Angle, sine: bool) -> bool {
        self.angle_index.get(&a.key()).is_some_and(|&n| {
            self.var_index
                .contains_key(&if sine { Var::Sin(n) } else { Var::Cos(n) })
        })
    }

    /// Intern a canonical angle (the caller canonicalises).
    pub fn intern_angle(&mut self, a: Angle) -> u32 {
        let k = a.key();
        if let Some(&n) = self.angle_index.get(&k) {
            return n;
        }
        let n = self.angles.len() as u32;
        self.angles.push(a);
        self.angle_index.insert(k, n);
        n
    }

    /// sin of any angle: a signed variable, or a constant when the angle has no joint term.
    pub fn sin(&mut self, a: Angle) -> Trig {
        let (a, sign) = a.canonical();
        if a.is_constant() {
            return Trig::Const(exact_sin(a.offset));
        }
        let n = self.intern_angle(a);
        Trig::Var(sign, self.intern(Var::Sin(n)))
    }

    /// cos of any angle.
    pub fn cos(&mut self, a: Angle) -> Trig {
        let (a, _) = a.canonical();
        if a.is_constant() {
            return Trig::Const(exact_cos(a.offset));
        }
        let n = self.intern_angle(a);
        Trig::Var(1.0, self.intern(Var::Cos(n)))
    }

    /// The angle of a sin/cos variable, and whether it is a sine.
    pub fn trig_of(&self, id: VarId) -> Option<(u32, bool)> {
        match *self.var(id) {
            Var::Sin(n) => Some((n, true)),
            Var::Cos(n) => Some((n, false)),
            _ => None,
        }
    }

    /// Numeric value of every variable at a state (q, dq, ddq by DOF; params by parameter index; a floating
    /// base's orientation row-major, empty for a fixed base).
    pub fn values(
        &self,
        q: &[f64],
        dq: &[f64],
        ddq: &[f64],
        params: &[f64],
        base_rot: &[f64],
    ) -> Vec<f64> {
        self.values_with_tau(q, dq, ddq, &[], params, base_rot)
    }

    /// `values` with the joint forces of the forward dynamics (a tau not given is NaN).
    pub fn values_with_tau(
        &self,
        q: &[f64],
        dq: &[f64],
        ddq: &[f64],
        tau: &[f64],
        params: &[f64],
        base_rot: &[f64],
    ) -> Vec<f64> {
        self.vars
            .iter()
            .map(|v| match *v {
                Var::Q(i) => q[i as usize],
                Var::Dq(i) => dq[i as usize],
                Var::Ddq(i) => ddq[i as usize],
                Var::Sin(n) => self.angles[n as usize].value(q).sin(),
                Var::Cos(n) => self.angles[n as usize].value(q).cos(),
                Var::Param(p) => params.get(p as usize).copied().unwrap_or(f64::NAN),
                Var::BaseRot(k) => base_rot.get(k as usize).copied().unwrap_or(f64::NAN),
                Var::SgnDq(i) => sgn(dq[i as usize]),
                Var::Tau(i) => tau.get(i as usize).copied().unwrap_or(f64::NAN),
            })
            .collect()
    }
}

/// The sign of a rate: -1, 0 or 1 (0 at 0 and -0, so that a joint at rest has no Coulomb friction).
pub fn sgn(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

pub use crate::rules::numeric::RIGHT_ANGLE_TOL;

/// The multiple of pi/2 that x is within RIGHT_ANGLE_TOL of (counted as snapped unless x is that multiple's
/// f64 exactly).
fn quarter_turns(x: f64) -> Option<i64> {
    let k = (x / std::f64::consts::FRAC_PI_2).round();
    let d = (x - k * std::f64::consts::FRAC_PI_2).abs();
    let near = d <= RIGHT_ANGLE_TOL && k.abs() < 1e12;
    if near && d != 0.0 {
        crate::rules::numeric::note(crate::rules::numeric::Rule::Snapped, 1);
    }
    near.then_some(k as i64)
}

/// sin x, exactly 0 or +-1 when x is (within RIGHT_ANGLE_TOL) a multiple of pi/2.
pub fn exact_sin(x: f64) -> f64 {
    match quarter_turns(x) {
        Some(k) => [0.0, 1.0, 0.0, -1.0][k.rem_euclid(4) as usize],
        None => x.sin(),
    }
}

/// cos x, exactly 0 or +-1 when x is (within RIGHT_ANGLE_TOL) a multiple of pi/2.
pub fn exact_cos(x: f64) -> f64 {
    match quarter_turns(x) {
        Some(k) => [1.0, 0.0, -1.0, 0.0][k.rem_euclid(4) as usize],
        None => x.cos(),
    }
}
