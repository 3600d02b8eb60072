//! An exciting trajectory for identification: per joint a finite Fourier series (Swevers' form)
//!
//! ```text
//! q(t) = q0 + sum_k a_k / (w k) sin(w k t) - b_k / (w k) cos(w k t),   w = 2 pi / period,
//! ```
//!
//! periodic, so that a recording can average periods; its coefficients chosen to minimise the condition number
//! of the base-parameter observation matrix over one period, by a (1+1) evolution strategy with the 1/5
//! success rule from a seeded start. Every candidate is kept within the bounds by scaling each joint's
//! coefficients until the series' own bounds (sum of amplitudes of q - q0, q' and q'') meet them, so the
//! trajectory is within them at every instant, not only at the samples.

use crate::identify::estimate::{observation, Recording};
use crate::identify::Identification;
use crate::model::Model;
use crate::robot::{JointKind, Robot};
use crate::rules::error::{Error, Result};
use crate::rules::rng::SplitMix;

/// Per joint: the centre q0, and the largest |q - q0|, |q'| and |q''|.
#[derive(Clone, Debug)]
pub struct Bounds {
    pub centre: Vec<f64>,
    pub position: Vec<f64>,
    pub velocity: Vec<f64>,
    pub acceleration: Vec<f64>,
}

/// The bounds without joint limits: 1 rad (0.2 m) about 0, 2 rad/s (m/s), 5 rad/s^2 (m/s^2).
const DEFAULT_POSITION: [f64; 2] = [1.0, 0.2];
const DEFAULT_VELOCITY: f64 = 2.0;
const DEFAULT_ACCELERATION: f64 = 5.0;
/// The share of a joint's position range the trajectory may use (a margin from the stops).
const RANGE_USED: f64 = 0.9;

impl Bounds {
    /// The defaults, or with `limits` the URDF's position range (about its middle) and velocity limit where it
    /// gives them.
    pub fn of(robot: &Robot, limits: bool) -> Bounds {
        let mut b = Bounds {
            centre: Vec::new(),
            position: Vec::new(),
            velocity: Vec::new(),
            acceleration: Vec::new(),
        };
        for d in &robot.dofs {
            let default = DEFAULT_POSITION[usize::from(d.kind == JointKind::Prismatic)];
            let (c, p) = match (limits, d.position_limits) {
                (true, Some((lo, hi))) => (0.5 * (lo + hi), 0.5 * RANGE_USED * (hi - lo)),
                _ => (0.0, default),
            };
            b.centre.push(c);
            b.position.push(p);
            b.velocity.push(match (limits, d.velocity_limit) {
                (true, Some(v)) => v,
                _ => DEFAULT_VELOCITY,
            });
            b.acceleration.push(DEFAULT_ACCELERATION);
        }
        b
    }
}

/// How the search runs.
#[derive(Clone, Debug)]
pub struct Settings {
    pub harmonics: usize,
    pub period: f64,
    /// Samples over one period at which the condition number is computed.
    pub samples: usize,
    /// Condition-number evaluations the search may spend.
    pub evaluations: usize,
    pub seed: u64,
}

impl Settings {
    pub fn new(harmonics: usize, period: f64) -> Settings {
        Settings {
            harmonics,
            period,
            samples: 0,
            evaluations: 1500,
            seed: 0x5eed_f00d,
        }
    }

    /// The samples of the objective: enough rows for the highest harmonic and every base parameter.
    fn sample_count(&self, dof: usize, base: usize) -> usize {
        if self.samples > 0 {
            return self.samples;
        }
        (8 * self.harmonics + 8).max(2 * base / dof.max(1) + 8)
    }
}

/// A Fourier trajectory: per joint the centre and the coefficients a_k, b_k (k = 1..harmonics).
#[derive(Clone, Debug)]
pub struct Trajectory {
    pub period: f64,
    pub centre: Vec<f64>,
    pub a: Vec<Vec<f64>>,
    pub b: Vec<Vec<f64>>,
    /// Of its observation matrix over the objective's samples.
    pub condition_number: f64,
    pub evaluations: usize,
}

impl Trajectory {
    fn omega(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.period
    }

    /// q, q', q'' at time t.
    pub fn at(&self, t: f64) -> [Vec<f64>; 3] {
        let w = self.omega();
        let n = self.centre.len();
        let (mut q, mut dq, mut ddq) = (self.centre.clone(), vec![0.0; n], vec![0.0; n]);
        for i in 0..n {
            for k in 0..self.a[i].len() {
                let wk = w * (k + 1) as f64;
                let (s, c) = (wk * t).sin_cos();
                let (a, b) = (self.a[i][k], self.b[i][k]);
                q[i] += a / wk * s - b / wk * c;
                dq[i] += a * c + b * s;
                ddq[i] += -a * wk * s + b * wk * c;
            }
        }
        [q, dq, ddq]
    }

    /// `samples` states over one period (t = 0, T/samples, ...).
    pub fn states(&self, samples: usize) -> Recording {
        let mut r = Recording::default();
        for m in 0..samples {
            let [q, dq, ddq] = self.at(self.period * m as f64 / samples as f64);
            r.tau.push(vec![0.0; q.len()]);
            r.q.push(q);
            r.dq.push(dq);
            r.ddq.push(ddq);
        }
        r
    }

    /// The series' own bounds per joint: sum of amplitudes of q - q0, q' and q''.
    fn extents(&self, i: usize) -> [f64; 3] {
        let w = self.omega();
        let mut e = [0.0; 3];
        for k in 0..self.a[i].len() {
            let wk = w * (k + 1) as f64;
            let amp = self.a[i][k].hypot(self.b[i][k]);
            e[0] += amp / wk;
            e[1] += amp;
            e[2] += amp * wk;
        }
        e
    }

    /// Scales each joint's coefficients so that its extents are within the bounds (and up to them).
    fn fit(&mut self, bounds: &Bounds) {
        for i in 0..self.centre.len() {
            let e = self.extents(i);
            let limit = [
                bounds.position[i],
                bounds.velocity[i],
                bounds.acceleration[i],
            ];
            let s = (0..3)
                .filter(|&x| e[x] > 0.0)
                .map(|x| limit[x] / e[x])
                .fold(f64::INFINITY, f64::min);
            if s.is_finite() {
                for k in 0..self.a[i].len() {
                    self.a[i][k] *= s;
                    self.b[i][k] *= s;
                }
            }
        }
    }

    fn coefficients(&self) -> Vec<f64> {
        self.a
            .iter()
            .zip(&self.b)
            .flat_map(|(a, b)| a.iter().chain(b).copied())
            .collect()
    }

    fn set_coefficients(&mut self, x: &[f64]) {
        let h = self.a.first().map_or(0, |a| a.len());
        for i in 0..self.a.len() {
            self.a[i].copy_from_slice(&x[2 * h * i..2 * h * i + h]);
            self.b[i].copy_from_slice(&x[2 * h * i + h..2 * h * (i + 1)]);
        }
    }

    /// CSV: t, then q_, dq_, ddq_ per joint, `samples` rows over one period.
    pub fn csv(&self, joints: &[String], samples: usize) -> String {
        let mut s = String::from("t");
        for kind in ["q", "dq", "ddq"] {
            for j in joints {
                s += &format!(",{kind}_{j}");
            }
        }
        s.push('\n');
        for m in 0..samples {
            let t = self.period * m as f64 / samples as f64;
            let st = self.at(t);
            s += &format!("{t:?}");
            for v in &st {
                for x in v {
                    s += &format!(",{x:?}");
                }
            }
            s.push('\n');
        }
        s
    }

    /// The coefficients as JSON, per joint by name.
    pub fn coefficients_json(&self, joints: &[String]) -> serde_json::Value {
        let per: Vec<serde_json::Value> = joints
            .iter()
            .enumerate()
            .map(|(i, j)| {
                serde_json::json!({ "joint": j, "q0": self.centre[i], "a": self.a[i], "b": self.b[i] })
            })
            .collect();
        serde_json::json!({
            "period": self.period, "harmonics": self.a.first().map_or(0, |a| a.len()),
            "form": "q = q0 + sum_k a_k/(w k) sin(w k t) - b_k/(w k) cos(w k t), w = 2 pi / period",
            "condition_number": self.condition_number, "joints": per,
        })
    }
}

/// The condition number of the base-parameter observation matrix of `t` at `samples` instants.
pub fn condition_number(
    model: &Model,
    id: &Identification,
    t: &Trajectory,
    samples: usize,
) -> Result<f64> {
    let (w, _) = observation(model, id, &t.states(samples))?;
    Ok(crate::identify::estimate::condition(&w.qr().r()))
}

fn check(settings: &Settings, model: &Model) -> Result<()> {
    if settings.harmonics == 0 || !(settings.period.is_finite() && settings.period > 0.0) {
        return Err(Error::Argument(format!(
            "excite: harmonics must be at least 1 and the period positive (got {} and {})",
            settings.harmonics, settings.period
        )));
    }
    if model.closure.is_some() {
        return Err(Error::Argument(
            "excite: the trajectory is for open chains (the robot has loop joints)".into(),
        ));
    }
    Ok(())
}

/// A random trajectory within the bounds: coefficients uniform in [-1, 1], fitted to the bounds.
pub fn random(model: &Model, settings: &Settings, bounds: &Bounds, seed: u64) -> Trajectory {
    let n = model.dof();
    let h = settings.harmonics;
    let mut rng = SplitMix(seed);
    let mut t = Trajectory {
        period: settings.period,
        centre: bounds.centre.clone(),
        a: (0..n)
            .map(|_| (0..h).map(|_| rng.range(-1.0, 1.0)).collect())
            .collect(),
        b: (0..n)
            .map(|_| (0..h).map(|_| rng.range(-1.0, 1.0)).collect())
            .collect(),
        condition_number: f64::INFINITY,
        evaluations: 0,
    };
    t.fit(bounds);
    t
}

/// The trajectory of least condition number found within `settings.evaluations` evaluations.
pub fn optimise(
    model: &Model,
    id: &Identification,
    settings: &Settings,
    bounds: &Bounds,
) -> Result<Trajectory> {
    check(settings, model)?;
    let samples = settings.sample_count(model.dof(), id.base.len());
    let cost =
        |t: &Trajectory| -> Result<f64> { Ok(condition_number(model, id, t, samples)?.ln()) };
    let mut rng = SplitMix(settings.seed ^ 0x9e37_79b9);
    // the best of a few random starts
    let starts = 8.min(settings.evaluations.max(1));
    let mut best = random(model, settings, bounds, settings.seed);
    let mut fbest = cost(&best)?;
    for s in 1..starts {
        let t = random(
            model,
            settings,
            bounds,
            settings.seed.wrapping_add(s as u64),
        );
        let f = cost(&t)?;
        if f < fbest {
            best = t;
            fbest = f;
        }
    }
    let mut evaluations = starts;
    // (1+1)-ES in the coefficients relative to the largest, with the 1/5 rule
    let mut x = best.coefficients();
    let mut sigma = 0.3;
    let mut trial = best.clone();
    while evaluations < settings.evaluations {
        let scale = x.iter().fold(0.0f64, |a, v| a.max(v.abs())).max(1e-12);
        let y: Vec<f64> = x
            .iter()
            .map(|&v| v + sigma * scale * gaussian(&mut rng))
            .collect();
        trial.set_coefficients(&y);
        trial.fit(bounds);
        let f = cost(&trial)?;
        evaluations += 1;
        if f < fbest {
            fbest = f;
            best = trial.clone();
            x = best.coefficients();
            sigma *= 1.5;
        } else {
            sigma *= 1.5f64.powf(-0.25);
        }
        sigma = sigma.clamp(1e-4, 1.0);
    }
    best.condition_number = fbest.exp();
    best.evaluations = evaluations;
    if !best.condition_number.is_finite() {
        return Err(Error::Argument(
            "excite: no trajectory within the bounds excites every base parameter".into(),
        ));
    }
    Ok(best)
}

/// A standard normal draw (Box-Muller).
fn gaussian(rng: &mut SplitMix) -> f64 {
    let u = rng.unit().max(1e-300);
    let v = rng.unit();
    (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
}
