//! The derivatives of P and the forward dynamics at numbers, from the same graphs the export writes
//! (`recursion::motion`, built on the model's chosen forms, or on its recursions for a graph-only model).

use crate::expr::Symbols;
use crate::model::{Model, State};
use crate::recursion::forms::{Output, OutputCode};
use crate::recursion::recursive::{recursive_all, Source};
use crate::rules::error::{Error, Result};

/// dP/dq and dP/dq' at a state (n x n each, entry [i][j] = dP_i/dx_j).
#[derive(Clone, Debug, PartialEq)]
pub struct Derivatives {
    pub dtau_dq: Vec<Vec<f64>>,
    pub dtau_ddq: Vec<Vec<f64>>,
}

impl Model {
    /// The values of `symbols` (the model's and what a motion code added) at a state, checked as `values`
    /// checks it (a floating base's q: position, quaternion, then the joints).
    fn values_with(
        &self,
        symbols: &Symbols,
        s: &State,
        tau: &[f64],
        params: &[f64],
    ) -> Result<Vec<f64>> {
        self.values(s, Some(params))?;
        if self.robot.floating.is_none() {
            return Ok(symbols.values_with_tau(&s.q, &s.dq, &s.ddq, tau, params, &[]));
        }
        let [x, y, z, w] = [s.q[3], s.q[4], s.q[5], s.q[6]];
        let rot = crate::robot::mat3::quaternion_matrix(x, y, z, w);
        let mut q = vec![0.0; self.dof()];
        q[crate::robot::BASE_DOFS..].copy_from_slice(&s.q[crate::robot::BASE_DOFS + 1..]);
        Ok(symbols.values_with_tau(&q, &s.dq, &s.ddq, tau, params, &rot))
    }

    /// The code of `Output::DP` or `Output::FD` and the symbols it reads (the model's, with the variables it
    /// added: tau, the sines and cosines the chain rule asked for).
    pub fn motion_code(&self, out: Output) -> Result<(OutputCode, Symbols)> {
        let mut symbols = self.symbols.clone();
        if let Some(c) = self.outputs.iter().find(|c| c.output == out) {
            return Ok((c.clone(), symbols));
        }
        let own;
        let codes = if self.outputs.iter().any(|c| c.output == Output::P) {
            &self.outputs
        } else {
            own = recursive_all(&mut Source {
                robot: &self.robot,
                symbolic: self.options.symbolic,
                base: self.base.as_deref(),
                symbols: &mut symbols,
            });
            &own
        };
        let n = self.dof();
        let tree = crate::recursion::aba::Tree {
            robots: self.framings().collect(),
            symbolic: self.options.symbolic,
            base: self.base.as_deref(),
        };
        let code = match out {
            Output::DP => crate::recursion::motion::derivatives_code(
                codes,
                &[(&tree, false)],
                &mut symbols,
                n,
                self.robot.floating.is_some(),
            ),
            Output::FD => {
                let friction = crate::recursion::joint_terms::friction(
                    &self.robot,
                    &mut symbols,
                    self.options.symbolic,
                    self.base.as_deref(),
                );
                crate::recursion::motion::forward_dynamics_code(
                    codes,
                    self.closure.as_ref(),
                    Some(&tree),
                    friction.as_ref(),
                    &mut symbols,
                )
            }
            _ => None,
        };
        code.map(|c| (c, symbols)).ok_or_else(|| {
            Error::Argument(format!(
                "output {} is not the derivatives of P (dP) or the forward dynamics (FD)",
                out.name()
            ))
        })
    }

    /// dP/dq and dP/dq' at a state.
    pub fn eval_derivatives(&self, s: &State, params: Option<&[f64]>) -> Result<Derivatives> {
        let params = params.unwrap_or(&self.param_values);
        self.values(s, Some(params))?;
        let (code, symbols) = self.motion_code(Output::DP)?;
        let v = self.values_with(&symbols, s, &[], params)?;
        let x = code.graph.eval(&code.nodes, &v);
        let n = self.dof();
        let rows = |block: usize| -> Vec<Vec<f64>> {
            (0..n)
                .map(|i| (0..n).map(|j| x[block * n * n + i * n + j]).collect())
                .collect()
        };
        Ok(Derivatives {
            dtau_dq: rows(0),
            dtau_ddq: rows(1),
        })
    }

    /// The forward dynamics q'' at (q, q', tau). A closed chain's state must be assembled (see `complete`),
    /// and its tau is read at the driven joints only.
    pub fn forward_dynamics(
        &self,
        q: &[f64],
        dq: &[f64],
        tau: &[f64],
        params: Option<&[f64]>,
    ) -> Result<Vec<f64>> {
        let params = params.unwrap_or(&self.param_values);
        let n = self.dof();
        let s = State {
            q: q.to_vec(),
            dq: dq.to_vec(),
            ddq: vec![0.0; n],
        };
        if tau.len() != n {
            return Err(Error::Argument(format!(
                "tau has {} entries, the model has {n} DOF",
                tau.len()
            )));
        }
        if let Some(i) = tau.iter().position(|x| !x.is_finite()) {
            return Err(Error::Argument(format!("tau[{i}] is not a finite number")));
        }
        let (code, symbols) = self.motion_code(Output::FD)?;
        let v = self.values_with(&symbols, &s, tau, params)?;
        let ddq = code.graph.eval(&code.nodes, &v);
        if let Some(i) = ddq.iter().position(|x| !x.is_finite()) {
            // with no forces at all the accelerations are finite: it is tau's size, not the inertia matrix
            let at_rest = self.values_with(&symbols, &s, &vec![0.0; n], params)?;
            if code
                .graph
                .eval(&code.nodes, &at_rest)
                .iter()
                .all(|x| x.is_finite())
            {
                return Err(Error::Argument(format!(
                    "the forward dynamics overflows double precision at this state (ddq[{i}] = {}): tau's \
                     values are too large",
                    ddq[i]
                )));
            }
            return Err(Error::Argument(format!(
                "the forward dynamics is not defined at this state (ddq[{i}] = {}): the inertia matrix{} is \
                 singular there",
                ddq[i],
                if self.closure.is_some() {
                    " or the constraint Jacobian"
                } else {
                    ""
                }
            )));
        }
        Ok(ddq)
    }
}
