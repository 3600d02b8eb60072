//! STATE.json: `q`, `dq`, `ddq`, each an array in DOF order or an object keyed by joint name.

use crate::model::{Model, State};
use crate::rules::error::{Error, Result};
use serde_json::Value;

pub fn parse(text: &str, model: &Model) -> Result<State> {
    let v: Value =
        serde_json::from_str(text).map_err(|e| Error::Argument(format!("state JSON: {e}")))?;
    let names = model.dof_names();
    let field = |key: &str| -> Result<Vec<f64>> {
        match v.get(key) {
            None => Ok(vec![0.0; names.len()]),
            Some(Value::Array(a)) => {
                if a.len() != names.len() {
                    return Err(Error::Argument(format!(
                        "state \"{key}\": {} entries, the model has {} DOF ({})",
                        a.len(),
                        names.len(),
                        names.join(", ")
                    )));
                }
                a.iter()
                    .enumerate()
                    .map(|(i, x)| {
                        x.as_f64().ok_or_else(|| {
                            Error::Argument(format!("state \"{key}\"[{i}] is not a number"))
                        })
                    })
                    .collect()
            }
            Some(Value::Object(o)) => {
                for k in o.keys() {
                    if !names.contains(k) {
                        return Err(Error::Argument(format!(
                            "state \"{key}\": no DOF named \"{k}\" (DOFs: {})",
                            names.join(", ")
                        )));
                    }
                }
                names
                    .iter()
                    .map(|n| match o.get(n) {
                        None => Ok(0.0),
                        Some(x) => x.as_f64().ok_or_else(|| {
                            Error::Argument(format!("state \"{key}\".\"{n}\" is not a number"))
                        }),
                    })
                    .collect()
            }
            Some(_) => Err(Error::Argument(format!(
                "state \"{key}\" must be an array or an object keyed by joint name"
            ))),
        }
    };
    Ok(State {
        q: field("q")?,
        dq: field("dq")?,
        ddq: field("ddq")?,
    })
}
