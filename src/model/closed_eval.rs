//! Evaluation of a closed chain at a state: the state completed (Newton on the closure for the passive q, then
//! the velocity and acceleration constraints for the passive q' and q''), then the driven joints' P and the
//! reactions sigma from P = H q'' + C q' + h_G + B sigma with P = 0 at the passive joints (B = -J^T).

use crate::model::{Dynamics, Form, Model, State};
use crate::recursion::closure::Closure;
use crate::rules::error::{Error, Result};
use crate::rules::limits::{MAX_NEWTON, MAX_STEP_HALVINGS};
use crate::rules::numeric::{CLOSURE_TOL, SINGULAR_TOL};
use nalgebra::{DMatrix, DVector};
use serde::Serialize;

/// The closed-chain quantities at a completed state (vectors in DOF order).
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct ClosedDynamics {
    pub active: Vec<String>,
    pub q: Vec<f64>,
    pub dq: Vec<f64>,
    pub ddq: Vec<f64>,
    /// P: the driven joints' forces, zero at the passive joints.
    pub tau: Vec<f64>,
    /// B = -J^T: one row per DOF, one column per constraint row.
    #[serde(rename = "B")]
    pub b: Vec<Vec<f64>>,
    pub constraint_rows: Vec<String>,
    pub sigma: Vec<f64>,
    /// Closure residual at the completed state (largest row).
    pub residual: f64,
    /// The tree's model at the completed state.
    pub tree: Dynamics,
}

/// Solve `a x = b` (square), or None when `a` is singular.
fn solve(a: DMatrix<f64>, b: DVector<f64>) -> Option<DVector<f64>> {
    let scale = a.iter().fold(0.0f64, |s, x| s.max(x.abs()));
    let lu = a.lu();
    let u = lu.u();
    let pivots = (0..u.nrows()).map(|i| u[(i, i)].abs());
    if scale == 0.0
        || pivots
            .clone()
            .any(|p| p.is_nan() || p <= SINGULAR_TOL * scale)
    {
        return None;
    }
    lu.solve(&b)
}

impl Model {
    fn closure_ref(&self) -> Result<&Closure> {
        self.closure.as_ref().ok_or_else(|| {
            Error::Argument(format!(
                "robot \"{}\" has no loop_joint: it is a tree (use eval)",
                self.robot.name
            ))
        })
    }

    /// (residual, J row-major, bias J' q') at a state.
    fn closure_at(&self, q: &[f64], dq: &[f64]) -> (Vec<f64>, DMatrix<f64>, Vec<f64>) {
        let c = self.closure.as_ref().expect("checked");
        let n = self.dof();
        let params = &self.param_values;
        let vals = self.symbols.values(q, dq, &vec![0.0; n], params, &[]);
        let all = c.graph.eval_all(&vals);
        let pick = |ids: &[u32]| ids.iter().map(|&i| all[i as usize]).collect::<Vec<f64>>();
        let m = c.rows.len();
        (
            pick(&c.residual),
            DMatrix::from_row_slice(m, n, &pick(&c.jacobian)),
            pick(&c.bias),
        )
    }

    fn singular(&self, c: &Closure, what: &str) -> Error {
        let loops: Vec<String> = c
            .rows
            .iter()
            .map(|r| self.robot.loops[r.loop_index].name.clone())
            .fold(Vec::new(), |mut v, n| {
                if !v.contains(&n) {
                    v.push(n);
                }
                v
            });
        Error::Argument(format!(
            "singular configuration {what}: the constraint Jacobian of loops {} on the passive joints ({}) \
             has no inverse (the driven joints do not determine the passive ones here)",
            loops.join(", "),
            c.passive
                .iter()
                .map(|&i| self.robot.dofs[i].joint.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        ))
    }

    /// Complete a state: `s.q` has every joint (passive values are initial guesses), `s.dq` and `s.ddq` the
    /// driven joints' rates (passive entries are ignored). Returns the consistent q, q', q''.
    pub fn complete(&self, s: &State) -> Result<State> {
        let c = self.closure_ref()?;
        self.values(s, None)?; // shape and finiteness
        let (n, m) = (self.dof(), c.rows.len());
        let p = &c.passive;
        let cols =
            |j: &DMatrix<f64>, idx: &[usize]| DMatrix::from_fn(m, idx.len(), |r, k| j[(r, idx[k])]);
        let mut q = s.q.clone();
        let zero = vec![0.0; n];
        let max_abs = |r: &[f64]| r.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        // the residual and Jacobian at q, carried from the step that chose q
        let (mut res, mut j, _) = self.closure_at(&q, &zero);
        let mut worst = f64::INFINITY;
        for _ in 0..=MAX_NEWTON {
            worst = max_abs(&res);
            if !worst.is_finite() {
                break;
            }
            if worst <= CLOSURE_TOL {
                break;
            }
            let step = solve(cols(&j, p), -DVector::from_vec(res.clone()))
                .ok_or_else(|| self.singular(c, "while closing the loops"))?;
            // the full step where it lowers the residual, else halved until it does: from a guess far
            // from the loop a full step can land on any branch, and which one would hang on rounding
            let mut scale = 1.0;
            for halvings in 0..=MAX_STEP_HALVINGS {
                let mut trial = q.clone();
                for (k, &i) in p.iter().enumerate() {
                    trial[i] += scale * step[k];
                }
                let (r, jt, _) = self.closure_at(&trial, &zero);
                if halvings == MAX_STEP_HALVINGS || max_abs(&r) < worst {
                    (q, res, j) = (trial, r, jt);
                    break;
                }
                scale *= 0.5;
            }
        }
        if worst.is_nan() || worst > CLOSURE_TOL {
            let (r, v) = res.iter().enumerate().fold((0, 0.0f64), |b, (i, x)| {
                if x.abs() > b.1 {
                    (i, x.abs())
                } else {
                    b
                }
            });
            return Err(Error::Argument(format!(
                "the closure of loop \"{}\" did not converge from the given q in {MAX_NEWTON} Newton steps \
                 (row {} still {v:e}): give passive joint values closer to an assembled configuration",
                self.robot.loops[c.rows[r].loop_index].name, c.rows[r].name
            )));
        }
        // a revolute joint's angle is taken within half a turn of its guess
        for &i in p {
            if self.robot.dofs[i].kind == crate::robot::JointKind::Revolute {
                let d = q[i] - s.q[i];
                q[i] = s.q[i] + (d - std::f64::consts::TAU * (d / std::f64::consts::TAU).round());
            }
        }
        // velocities: J_p q'_p = -J_a q'_a; accelerations: J_p q''_p = -(J_a q''_a + J' q')
        let mut dq = s.dq.clone();
        let mut ddq = s.ddq.clone();
        for &i in p {
            dq[i] = 0.0;
            ddq[i] = 0.0;
        }
        let (_, j, _) = self.closure_at(&q, &zero);
        let jp = cols(&j, p);
        let rhs = -(&j * DVector::from_vec(dq.clone()));
        let v = solve(jp.clone(), rhs).ok_or_else(|| self.singular(c, "for the velocities"))?;
        for (k, &i) in p.iter().enumerate() {
            dq[i] = v[k];
        }
        let (_, _, bias) = self.closure_at(&q, &dq);
        let rhs = -(&j * DVector::from_vec(ddq.clone()) + DVector::from_vec(bias));
        let a = solve(jp, rhs).ok_or_else(|| self.singular(c, "for the accelerations"))?;
        for (k, &i) in p.iter().enumerate() {
            ddq[i] = a[k];
        }
        Ok(State { q, dq, ddq })
    }

    /// The closed-chain model at a state (completed first): P at the driven joints, sigma, B.
    pub fn eval_closed(&self, s: &State) -> Result<ClosedDynamics> {
        let c = self.closure_ref()?;
        let st = self.complete(s)?;
        let (n, m) = (self.dof(), c.rows.len());
        let tree = self.eval(&st, None, Form::Graph)?;
        let (res, j, _) = self.closure_at(&st.q, &vec![0.0; n]);
        // passive rows: 0 = tau_p - J_p^T sigma
        let jpt = DMatrix::from_fn(m, m, |r, k| j[(k, c.passive[r])]);
        let tp = DVector::from_iterator(m, c.passive.iter().map(|&i| tree.tau[i]));
        let sigma = solve(jpt, tp).ok_or_else(|| self.singular(c, "for the reactions"))?;
        let jts = j.transpose() * &sigma;
        let mut tau: Vec<f64> = (0..n).map(|i| tree.tau[i] - jts[i]).collect();
        for &i in &c.passive {
            tau[i] = 0.0;
        }
        Ok(ClosedDynamics {
            active: c
                .active
                .iter()
                .map(|&i| self.robot.dofs[i].joint.clone())
                .collect(),
            q: st.q,
            dq: st.dq,
            ddq: st.ddq,
            tau,
            b: (0..n)
                .map(|i| (0..m).map(|r| -j[(r, i)]).collect())
                .collect(),
            constraint_rows: c.rows.iter().map(|r| r.name.clone()).collect(),
            sigma: sigma.iter().copied().collect(),
            residual: res.iter().fold(0.0f64, |a, x| a.max(x.abs())),
            tree,
        })
    }
}
