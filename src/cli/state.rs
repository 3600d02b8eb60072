//! STATE.json: `q`, `dq`, `ddq`, each an array in DOF order or an object keyed by joint name; for a floating
//! base, the joints' and `"base": {"position": [x, y, z], "quaternion": [x, y, z, w], "velocity": [vx, vy,
//! vz, wx, wy, wz], "acceleration": [6]}` (base frame, Pinocchio's free-flyer conventions). `tau` instead of
//! `ddq` asks for the forward dynamics (the joints' forces; a floating base takes none).

use crate::model::{Model, State};
use crate::rules::error::{quoted, quoted_list, Error, Result};
use serde_json::Value;

/// The keys a state may have.
const STATE_KEYS: [&str; 5] = ["q", "dq", "ddq", "tau", "base"];

/// The state's JSON: an object of the known keys, each given once (serde_json's map would keep the last of
/// two silently, and take a misspelt key for a missing one).
fn document(text: &str) -> Result<Value> {
    struct Keys(Vec<String>);
    impl<'de> serde::Deserialize<'de> for Keys {
        fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
            struct V;
            impl<'de> serde::de::Visitor<'de> for V {
                type Value = Keys;
                fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                    f.write_str("an object with q, dq, ddq (or tau) and, for a floating base, base")
                }
                fn visit_map<A: serde::de::MapAccess<'de>>(
                    self,
                    mut m: A,
                ) -> std::result::Result<Keys, A::Error> {
                    let mut keys = Vec::new();
                    while let Some(k) = m.next_key::<String>()? {
                        m.next_value::<serde::de::IgnoredAny>()?;
                        keys.push(k);
                    }
                    Ok(Keys(keys))
                }
            }
            d.deserialize_map(V)
        }
    }
    let Keys(keys) =
        serde_json::from_str(text).map_err(|e| Error::Argument(format!("state JSON: {e}")))?;
    for (i, k) in keys.iter().enumerate() {
        if !STATE_KEYS.contains(&k.as_str()) {
            return Err(Error::Argument(format!(
                "state: unknown key {} (keys: {})",
                quoted(k),
                STATE_KEYS.join(", ")
            )));
        }
        if keys[..i].contains(k) {
            return Err(Error::Argument(format!(
                "state: key {} given twice",
                quoted(k)
            )));
        }
    }
    serde_json::from_str(text).map_err(|e| Error::Argument(format!("state JSON: {e}")))
}

pub fn parse(text: &str, model: &Model) -> Result<State> {
    let v = document(text)?;
    let names: Vec<String> = model
        .dof_names()
        .into_iter()
        .skip(model.robot.base_dofs())
        .collect();
    let field = |key: &str| -> Result<Vec<f64>> {
        match v.get(key) {
            None => Ok(vec![0.0; names.len()]),
            Some(Value::Array(a)) => {
                if a.len() != names.len() {
                    return Err(Error::Argument(format!(
                        "state \"{key}\": {} entries, the model has {} DOF ({})",
                        a.len(),
                        names.len(),
                        quoted_list(&names)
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
                            quoted_list(&names)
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
    let (q, dq, ddq) = (field("q")?, field("dq")?, field("ddq")?);
    if model.robot.floating.is_none() {
        if v.get("base").is_some() {
            return Err(Error::Argument(
                "state \"base\": the model has a fixed base (pass --floating-base to float it)"
                    .into(),
            ));
        }
        return Ok(State { q, dq, ddq });
    }
    let base = v.get("base");
    if let Some(b) = base {
        let Value::Object(o) = b else {
            return Err(Error::Argument(
                "state \"base\" must be an object with position, quaternion, velocity, acceleration".into(),
            ));
        };
        const KEYS: [&str; 4] = ["position", "quaternion", "velocity", "acceleration"];
        if let Some(k) = o.keys().find(|k| !KEYS.contains(&k.as_str())) {
            return Err(Error::Argument(format!(
                "state \"base\": unknown field \"{k}\" (fields: {})",
                KEYS.join(", ")
            )));
        }
    }
    let base_field = |key: &str, default: &[f64]| -> Result<Vec<f64>> {
        let Some(x) = base.and_then(|b| b.get(key)) else {
            return Ok(default.to_vec());
        };
        let a = x
            .as_array()
            .filter(|a| a.len() == default.len())
            .ok_or_else(|| {
                Error::Argument(format!(
                    "state \"base\".\"{key}\" must be an array of {} numbers",
                    default.len()
                ))
            })?;
        a.iter()
            .enumerate()
            .map(|(i, x)| {
                x.as_f64().ok_or_else(|| {
                    Error::Argument(format!("state \"base\".\"{key}\"[{i}] is not a number"))
                })
            })
            .collect()
    };
    let cat = |a: Vec<f64>, b: Vec<f64>, c: Vec<f64>| [a, b, c].concat();
    Ok(State {
        q: cat(
            base_field("position", &[0.0; 3])?,
            base_field("quaternion", &[0.0, 0.0, 0.0, 1.0])?,
            q,
        ),
        dq: cat(base_field("velocity", &[0.0; 6])?, Vec::new(), dq),
        ddq: cat(base_field("acceleration", &[0.0; 6])?, Vec::new(), ddq),
    })
}

/// The state's joint forces `tau` in DOF order, when it gives them instead of `ddq` (the forward dynamics'
/// input; the entries of a floating base are zero: it is not driven).
pub fn parse_tau(text: &str, model: &Model) -> Result<Option<Vec<f64>>> {
    let v = document(text)?;
    let Some(tau) = v.get("tau") else {
        return Ok(None);
    };
    if v.get("ddq").is_some() {
        return Err(Error::Argument(
            "state: give either \"ddq\" (the inverse dynamics) or \"tau\" (the forward dynamics), not both"
                .into(),
        ));
    }
    if v.pointer("/base/acceleration").is_some() {
        return Err(Error::Argument(
            "state: \"tau\" (the forward dynamics) gives the base's acceleration; leave \"base\".\"acceleration\" out"
                .into(),
        ));
    }
    // read as the accelerations are (same shapes and messages), then named as what it is
    let mut as_ddq = v.clone();
    as_ddq["ddq"] = tau.clone();
    match parse(&as_ddq.to_string(), model) {
        Ok(s) => Ok(Some(s.ddq)),
        Err(Error::Argument(m)) => Err(Error::Argument(m.replace("\"ddq\"", "\"tau\""))),
        Err(e) => Err(e),
    }
}
