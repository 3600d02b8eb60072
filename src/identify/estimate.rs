//! Identification from a recording: the base parameters by weighted least squares on the base regressor Y_b
//! evaluated at each sample (Gautier's weights: each joint's rows divided by the standard deviation of its
//! residual in a first ordinary fit), their covariance and standard deviations, the condition number of the
//! observation matrix, the residual per joint, and the prediction on a second recording.

use crate::identify::Identification;
use crate::model::Model;
use crate::rules::error::{quoted, Error, Result};
use nalgebra::{DMatrix, DVector};
use serde::Serialize;

/// A recorded trajectory: per sample, q, q', q'' and the measured joint forces, each in DOF order.
#[derive(Clone, Debug, Default)]
pub struct Recording {
    pub q: Vec<Vec<f64>>,
    pub dq: Vec<Vec<f64>>,
    pub ddq: Vec<Vec<f64>>,
    pub tau: Vec<Vec<f64>>,
}

impl Recording {
    pub fn len(&self) -> usize {
        self.q.len()
    }

    pub fn is_empty(&self) -> bool {
        self.q.is_empty()
    }
}

/// Above this relative standard deviation (%) a parameter is reported as poorly excited.
pub const POOR_RELATIVE_STD: f64 = 10.0;
/// Above this condition number of the observation matrix the trajectory is reported as poorly exciting.
pub const POOR_CONDITION: f64 = 1e4;

/// One estimated base parameter.
#[derive(Clone, Debug, Serialize)]
pub struct Estimate {
    pub name: String,
    pub value: f64,
    /// Standard deviation of the estimate.
    pub std: f64,
    /// 100 std / |value| (%).
    pub relative_std: f64,
}

/// The prediction on a validation recording.
#[derive(Clone, Debug, Serialize)]
pub struct Validation {
    /// A row per sample, a value per DOF.
    pub tau_predicted: Vec<Vec<f64>>,
    /// RMS of measured minus predicted, per DOF.
    pub rms_error: Vec<f64>,
}

/// The result of `estimate`.
#[derive(Clone, Debug, Serialize)]
pub struct Estimation {
    /// The DOF names, the order of every per-joint list.
    pub joints: Vec<String>,
    pub samples: usize,
    pub base_parameters: Vec<Estimate>,
    /// Of the (unweighted) observation matrix: largest over smallest singular value.
    pub condition_number: f64,
    /// RMS of the residual of the weighted fit, per DOF.
    pub residual_rms: Vec<f64>,
    /// Gautier's weights' standard deviations, per DOF (from the ordinary fit).
    pub joint_std: Vec<f64>,
    /// Covariance of the estimates (row-major, base-parameter order).
    #[serde(skip)]
    pub covariance: Vec<f64>,
    pub warnings: Vec<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub validation: Option<Validation>,
}

/// Y_b stacked over the samples of `rec` (rows: sample by sample, DOF by DOF) and the measured forces.
pub fn observation(
    model: &Model,
    id: &Identification,
    rec: &Recording,
) -> Result<(DMatrix<f64>, DVector<f64>)> {
    let n = model.dof();
    let nb = id.base.len();
    let code = &id.base_regressor;
    let (g, nodes) = (&code.graph, &code.nodes);
    if nodes.len() != n * nb {
        return Err(Error::Argument(
            "internal: the base regressor's shape is not DOF x base parameters".into(),
        ));
    }
    let rows = n * rec.len();
    let mut w = DMatrix::<f64>::zeros(rows, nb);
    let mut y = DVector::<f64>::zeros(rows);
    for k in 0..rec.len() {
        let vals =
            model
                .symbols
                .values(&rec.q[k], &rec.dq[k], &rec.ddq[k], &model.param_values, &[]);
        let e = g.eval(nodes, &vals);
        for i in 0..n {
            for j in 0..nb {
                w[(k * n + i, j)] = e[i * nb + j];
            }
            y[k * n + i] = rec.tau[k][i];
        }
    }
    Ok((w, y))
}

/// The condition number of `a` from its QR factor R (the same singular values, from an nb x nb matrix).
pub fn condition(r: &DMatrix<f64>) -> f64 {
    let sv = r.singular_values();
    let (smax, smin) = sv
        .iter()
        .fold((0.0f64, f64::INFINITY), |(a, b), &s| (a.max(s), b.min(s)));
    if smin > 0.0 && smax.is_finite() {
        smax / smin
    } else {
        f64::INFINITY
    }
}

/// Least squares min |a x - b| by Householder QR (Q applied to b, never formed), with (R^T R)^-1 (the unscaled
/// covariance) and R; None when R is singular.
type Fit = (DVector<f64>, DMatrix<f64>, DMatrix<f64>);

fn least_squares(a: DMatrix<f64>, b: &DVector<f64>) -> Option<Fit> {
    let nb = a.ncols();
    let qr = a.qr();
    let r = qr.r();
    let mut qtb = b.clone();
    qr.q_tr_mul(&mut qtb);
    let x = r.solve_upper_triangular(&qtb.rows(0, nb).into_owned())?;
    let rinv = r.solve_upper_triangular(&DMatrix::identity(nb, nb))?;
    let cov = &rinv * rinv.transpose();
    Some((x, cov, r))
}

/// Identification from a recording is for open chains: checked before any data is read (a fixed base is
/// `identify`'s own check).
pub fn check_model(model: &Model) -> Result<()> {
    if model.closure.is_some() {
        return Err(Error::Argument(
            "identify: identification is for open chains (the model has loop joints)".into(),
        ));
    }
    Ok(())
}

/// Weighted least squares of the base parameters from `train`, and the prediction on `validate`.
pub fn estimate(
    model: &Model,
    id: &Identification,
    train: &Recording,
    validate: Option<&Recording>,
) -> Result<Estimation> {
    let n = model.dof();
    let nb = id.base.len();
    if train.len() * n <= nb {
        return Err(Error::Argument(format!(
            "identify: {} samples of {n} joints give {} equations for {nb} base parameters; record more samples",
            train.len(),
            train.len() * n
        )));
    }
    let (w, y) = observation(model, id, train)?;
    if !w.iter().chain(y.iter()).all(|x| x.is_finite()) {
        return Err(Error::Argument(
            "identify: the regressor or the torques are not finite at some sample".into(),
        ));
    }
    let first = least_squares(w.clone(), &y);
    let condition_number = first.as_ref().map_or(f64::INFINITY, |f| condition(&f.2));
    let singular = || {
        Error::Argument(format!(
            "identify: the recording does not excite every base parameter (the observation matrix is singular, \
             condition number {condition_number:.3e}); use a richer trajectory (symdyn excite)"
        ))
    };
    if !(condition_number.is_finite() && condition_number < 1e15) {
        return Err(singular());
    }
    // the ordinary fit: each joint's residual standard deviation (its rows less the parameters they see)
    let (x0, _, _) = first.ok_or_else(singular)?;
    let r0 = &y - &w * &x0;
    let samples = train.len();
    let mut joint_std = vec![0.0; n];
    for (i, sd) in joint_std.iter_mut().enumerate() {
        let seen = (0..nb)
            .filter(|&j| (0..samples).any(|k| w[(k * n + i, j)] != 0.0))
            .count();
        let ss: f64 = (0..samples).map(|k| r0[k * n + i].powi(2)).sum();
        let dof = samples.saturating_sub(seen).max(1);
        *sd = (ss / dof as f64).sqrt();
    }
    if let Some(i) = joint_std.iter().position(|s| !s.is_finite()) {
        return Err(Error::Argument(format!(
            "identify: the fit's residuals at joint {} overflow double precision: the recording's values \
             are too large (largest |tau| {:e})",
            model.dof_names()[i],
            y.iter().fold(0.0f64, |m, v| m.max(v.abs()))
        )));
    }
    // Gautier's weights; a joint fitted exactly keeps weight 1 relative to the smallest positive std
    let floor = joint_std
        .iter()
        .copied()
        .filter(|&s| s > 0.0)
        .fold(f64::INFINITY, f64::min);
    let floor = if floor.is_finite() { floor } else { 1.0 };
    let weight: Vec<f64> = joint_std.iter().map(|&s| 1.0 / s.max(floor)).collect();
    let mut ww = w.clone();
    let mut yw = y.clone();
    for k in 0..samples {
        for i in 0..n {
            let r = k * n + i;
            ww.row_mut(r).scale_mut(weight[i]);
            yw[r] *= weight[i];
        }
    }
    let (x, cov, _) = least_squares(ww.clone(), &yw).ok_or_else(singular)?;
    let rw = &yw - &ww * &x;
    // the weighted residual's variance scales the covariance (about 1 when the weights are right)
    let s2 = rw.norm_squared() / (samples * n - nb) as f64;
    let cov = cov * s2;
    let r = &y - &w * &x;
    let residual_rms: Vec<f64> = (0..n)
        .map(|i| ((0..samples).map(|k| r[k * n + i].powi(2)).sum::<f64>() / samples as f64).sqrt())
        .collect();
    let mut warnings = Vec::new();
    if condition_number > POOR_CONDITION {
        warnings.push(format!(
            "the condition number of the observation matrix is {condition_number:.3e} (above {POOR_CONDITION:e}): \
             the trajectory excites the parameters poorly (symdyn excite finds a better one)"
        ));
    }
    let base_parameters: Vec<Estimate> = id
        .base
        .iter()
        .enumerate()
        .map(|(k, b)| {
            let std = cov[(k, k)].max(0.0).sqrt();
            let value = x[k];
            let relative_std = if value != 0.0 {
                100.0 * std / value.abs()
            } else {
                f64::INFINITY
            };
            if relative_std > POOR_RELATIVE_STD {
                warnings.push(format!(
                    "{} is poorly identified: relative standard deviation {relative_std:.3}% (above {POOR_RELATIVE_STD}%)",
                    b.name
                ));
            }
            Estimate {
                name: b.name.clone(),
                value,
                std,
                relative_std,
            }
        })
        .collect();
    let validation = match validate {
        None => None,
        Some(v) => {
            let (wv, yv) = observation(model, id, v)?;
            let p = &wv * &x;
            let m = v.len();
            let tau_predicted = (0..m)
                .map(|k| (0..n).map(|i| p[k * n + i]).collect())
                .collect();
            let rms_error = (0..n)
                .map(|i| {
                    let ss: f64 = (0..m).map(|k| (yv[k * n + i] - p[k * n + i]).powi(2)).sum();
                    (ss / m.max(1) as f64).sqrt()
                })
                .collect();
            Some(Validation {
                tau_predicted,
                rms_error,
            })
        }
    };
    Ok(Estimation {
        joints: model.dof_names(),
        samples,
        base_parameters,
        condition_number,
        residual_rms,
        joint_std,
        covariance: cov.transpose().iter().copied().collect(),
        warnings,
        validation,
    })
}

/// A recording from CSV text: a header row naming `q_<joint>`, `dq_<joint>`, `ddq_<joint>` and `tau_<joint>`
/// for every DOF (any order, other columns ignored), then one row per sample. `what` names the file in errors;
/// `need_tau` false reads a trajectory without forces.
pub fn read_csv(text: &str, joints: &[String], what: &str, need_tau: bool) -> Result<Recording> {
    let bad = |msg: String| Error::Argument(format!("{what}: {msg}"));
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let Some((_, header)) = lines.next() else {
        return Err(bad("empty file (expected a header row naming q_<joint>, dq_<joint>, ddq_<joint>, tau_<joint>)".into()));
    };
    // a spreadsheet's UTF-8 byte-order mark is no part of the first column's name
    let names: Vec<&str> = header
        .trim_start_matches('\u{feff}')
        .split(',')
        .map(|c| c.trim().trim_matches('"'))
        .collect();
    let kinds: &[&str] = if need_tau {
        &["q", "dq", "ddq", "tau"]
    } else {
        &["q", "dq", "ddq"]
    };
    // column of each (kind, DOF)
    let mut col = vec![vec![0usize; joints.len()]; kinds.len()];
    for (a, kind) in kinds.iter().enumerate() {
        for (j, joint) in joints.iter().enumerate() {
            let want = format!("{kind}_{joint}");
            let found: Vec<usize> = (0..names.len()).filter(|&c| names[c] == want).collect();
            col[a][j] = match found.as_slice() {
                [c] => *c,
                [] => {
                    return Err(bad(format!(
                        "no column {} in the header (the robot's joints are {})",
                        quoted(&want),
                        crate::rules::error::quoted_list(joints)
                    )))
                }
                _ => {
                    return Err(bad(format!(
                        "column {} appears twice in the header",
                        quoted(&want)
                    )))
                }
            };
        }
    }
    let mut rec = Recording::default();
    for (line, text) in lines {
        let cells: Vec<&str> = text.split(',').map(str::trim).collect();
        let mut rows: Vec<Vec<f64>> = Vec::with_capacity(kinds.len());
        for (a, _) in kinds.iter().enumerate() {
            let mut row = Vec::with_capacity(joints.len());
            for j in 0..joints.len() {
                let c = col[a][j];
                let name = names[c];
                let cell = cells.get(c).copied().unwrap_or("");
                if cell.is_empty() {
                    return Err(bad(format!(
                        "row {} (line {}), column {}: the value is missing",
                        rec.len() + 1,
                        line + 1,
                        quoted(name)
                    )));
                }
                match cell.parse::<f64>() {
                    Ok(x) if x.is_finite() => row.push(x),
                    _ => {
                        return Err(bad(format!(
                            "row {} (line {}), column {}: {} is not a finite number",
                            rec.len() + 1,
                            line + 1,
                            quoted(name),
                            quoted(&cell.escape_debug().to_string())
                        )))
                    }
                }
            }
            rows.push(row);
        }
        let mut rows = rows.into_iter();
        rec.q.push(rows.next().unwrap_or_default());
        rec.dq.push(rows.next().unwrap_or_default());
        rec.ddq.push(rows.next().unwrap_or_default());
        rec.tau
            .push(rows.next().unwrap_or_else(|| vec![0.0; joints.len()]));
    }
    if rec.is_empty() {
        return Err(bad("no data rows after the header".into()));
    }
    Ok(rec)
}
