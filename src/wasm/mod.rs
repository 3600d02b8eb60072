//! The JavaScript interface (wasm-bindgen): the only module that knows about `JsValue`. A thin shell over
//! `generate`, `reduce` and `export`; the contract is docs/wasm-api.md.
//!
//! Every argument but a `Model` arrives as a `JsValue` and is checked here, type first, then value: nothing a
//! caller passes reaches the glue's memory copies unchecked (a number where a string belongs used to corrupt
//! the allocator). A wrong type is a `TypeError`, a value outside its set or range a `RangeError`, each naming
//! the function and the parameter; a failure of the model itself is an `Error`. The package's entry module
//! (`npm/symdyn.js`) adds what only JS can see: a `Model` that was freed or is not one, loading the module, an
//! instance that trapped.

mod checks;
mod model_api;

use crate::export::{self, ExportOptions, Target};
use crate::expr::analytic;
use crate::model::{self, Options};
use crate::reduce::{self, Output, ReduceOptions};
use crate::Selection;
use checks::*;
use js_sys::{ArrayBuffer, JsString, Object};
use serde::Serialize;
use wasm_bindgen::prelude::*;

#[wasm_bindgen(typescript_custom_section)]
const TS_TYPES: &'static str = include_str!("types.d.ts");

// ---- the API ------------------------------------------------------------------------------------------------

const GENERATE_KEYS: [&str; 14] = [
    "symbolic",
    "maxAddends",
    "gravity",
    "mimic",
    "active",
    "snapAngles",
    "frames",
    "internalParameters",
    "baseParams",
    "deadlineMs",
    "grouping",
    "floatingBase",
    "friction",
    "armature",
];
const IDENTIFY_KEYS: [&str; 1] = ["validate"];
const REDUCE_KEYS: [&str; 2] = ["trig", "develop"];
const EXPORT_KEYS: [&str; 2] = ["outputs", "baseParams"];
const TARGETS: [&str; 9] = [
    "latex", "c", "c-header", "rust", "js", "ts", "python", "numpy", "matlab",
];
/// The largest addend budget in WebAssembly: a development's peak memory grows with its budget, and past this
/// one it could outgrow what a wasm32 instance can hold, which traps the instance for every later call
/// (docs/benchmarks.md, WebAssembly).
const MAX_ADDENDS_LIMIT: f64 = 2e6;

fn output_names() -> Vec<&'static str> {
    Output::ALL
        .iter()
        .chain(Output::CLOSURE.iter())
        .chain(Output::IDENTIFICATION.iter())
        .chain(Output::PARAMETERS.iter())
        .chain(Output::FLOATING.iter())
        .chain(Output::MOTION.iter())
        .map(|o| o.name())
        .collect()
}

/// A model kept in WebAssembly memory: the robot, its calculating graph and every output's recursion, the
/// expressions developed so far and, after `reduce`, their reduced forms. Call `free()` when done with it
/// (a second `free()` does nothing; any other use of a freed model throws "model was freed").
#[wasm_bindgen(js_name = Model)]
pub struct JsModel {
    inner: model::Model,
    /// What `exportModel` writes from (`export::prepared`: an unreduced model's competing closed forms
    /// developed and reduced), kept so that the page's nine targets pay for it once; dropped when the model
    /// changes (`develop`, `trace`).
    prepared: std::cell::OnceCell<model::Model>,
}

impl JsModel {
    fn new(inner: model::Model) -> JsModel {
        JsModel {
            inner,
            prepared: Default::default(),
        }
    }
}

fn generate_options(o: &Option<Object>) -> Result<Options, JsValue> {
    const F: &str = "generate";
    let mut opts = Options::default();
    if let Some(s) = bool_option(F, o, "symbolic")? {
        opts.symbolic = s;
    }
    if let Some(m) = bool_option(F, o, "mimic")? {
        opts.mimic = m;
    }
    if let Some(b) = bool_option(F, o, "baseParams")? {
        opts.base_params = b;
    }
    if let Some(b) = bool_option(F, o, "floatingBase")? {
        opts.floating_base = b;
    }
    if let Some(v) = option(o, "maxAddends")? {
        let n = v.as_f64().ok_or_else(|| {
            type_error(format!(
                "{F}: options.maxAddends must be a number (an integer from 1 to 2e6), got {}",
                describe(&v)
            ))
        })?;
        if !(n.fract() == 0.0 && (1.0..=MAX_ADDENDS_LIMIT).contains(&n)) {
            return Err(range_error(format!(
                "{F}: options.maxAddends must be an integer from 1 to 2e6 (a budget's development needs up to about 1 KB per addend, and WebAssembly has 4 GB), got {}",
                number_text(n)
            )));
        }
        opts.max_addends = n as usize;
    }
    if let Some(v) = option(o, "deadlineMs")? {
        let t = v.as_f64().ok_or_else(|| {
            type_error(format!(
                "{F}: options.deadlineMs must be a number (an integer of milliseconds from 0 to 1e12), got {}",
                describe(&v)
            ))
        })?;
        if !(t.fract() == 0.0 && (0.0..=1e12).contains(&t)) {
            return Err(range_error(format!(
                "{F}: options.deadlineMs must be an integer of milliseconds from 0 to 1e12, got {}",
                number_text(t)
            )));
        }
        opts.deadline_ms = Some(t as u64);
    }
    if let Some(v) = option(o, "gravity")? {
        let g = numbers_arg(F, "options.gravity", &v)?;
        if g.len() != 3 {
            return Err(range_error(format!(
                "{F}: options.gravity must have 3 entries (x, y, z in the root frame), got {}",
                entries(g.len())
            )));
        }
        if !(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).is_finite() {
            return Err(range_error(format!(
                "{F}: options.gravity must have a finite length (its square overflows double precision), got [{:e}, {:e}, {:e}]",
                g[0], g[1], g[2]
            )));
        }
        opts.gravity = [g[0], g[1], g[2]];
    }
    if let Some(p) = bool_option(F, o, "internalParameters")? {
        opts.internal_parameters = p;
    }
    if let Some(g) = name_option(
        F,
        o,
        "grouping",
        "\"rules\" or \"rank\"",
        model::Grouping::parse,
    )? {
        opts.grouping = g;
    }
    let frames = "\"auto\", \"internal\" or \"urdf\"";
    if let Some(f) = name_option(F, o, "frames", frames, model::Frames::parse)? {
        opts.frames = f;
    }
    if let Some(v) = option(o, "snapAngles")? {
        let t = v.as_f64().ok_or_else(|| {
            type_error(format!(
                "{F}: options.snapAngles must be a number (rad), got {}",
                describe(&v)
            ))
        })?;
        if !(t.is_finite() && (0.0..=0.1).contains(&t)) {
            return Err(range_error(format!(
                "{F}: options.snapAngles must be from 0 to 0.1 rad, got {}",
                number_text(t)
            )));
        }
        opts.snap_angles = t;
    }
    if let Some(a) = bool_option(F, o, "armature")? {
        opts.joint_terms.armature = a;
    }
    if let Some(v) = option(o, "friction")? {
        let words = crate::robot::JointTerms::FRICTION_WORDS;
        let not_array = || {
            type_error(format!(
                "{F}: options.friction must be an array of friction terms ({}), got {}",
                quoted_list(&words),
                describe(&v)
            ))
        };
        if !js_is_array(&v)? {
            return Err(not_array());
        }
        let a = js_array_from(&v).map_err(|_| not_array())?;
        let mut names = Vec::new();
        for (i, x) in a.iter().enumerate() {
            names.push(string_arg(
                F,
                &format!("options.friction[{i}]"),
                &x,
                "a friction term",
            )?);
        }
        opts.joint_terms
            .set_friction(&names)
            .map_err(|e| range_error(format!("{F}: options.friction: {e}")))?;
    }
    if let Some(v) = option(o, "active")? {
        let not_array = || {
            type_error(format!(
                "{F}: options.active must be an array of joint names, got {}",
                describe(&v)
            ))
        };
        if !js_is_array(&v)? {
            return Err(not_array());
        }
        let a = js_array_from(&v).map_err(|_| not_array())?;
        let mut names = Vec::new();
        for (i, x) in a.iter().enumerate() {
            names.push(string_arg(
                F,
                &format!("options.active[{i}]"),
                &x,
                "a joint name",
            )?);
        }
        opts.active = Some(names);
    }
    Ok(opts)
}

/// URDF text -> model: the robot, its calculating graph and every output's recursion (no full development;
/// fast for any size). Develop and reduce expressions with `reduce` or `Model.develop`.
///
/// @throws {TypeError} when an argument has the wrong type or `options` has an unknown key.
/// @throws {RangeError} when an option is out of range (`maxAddends` not an integer from 1 to 2e6, `gravity` not 3 finite numbers).
/// @throws {Error} when the URDF is not valid (the message names the link, joint, attribute or line), or `onProgress` cancelled (its exception is rethrown).
#[wasm_bindgen]
pub fn generate(
    #[wasm_bindgen(
        js_name = urdfText,
        unchecked_param_type = "string",
        param_description = "the URDF XML text"
    )]
    urdf_text: JsValue,
    #[wasm_bindgen(
        unchecked_optional_param_type = "GenerateOptions",
        param_description = "symbolic, maxAddends, gravity, mimic, active, snapAngles, frames, internalParameters, baseParams, deadlineMs, grouping, floatingBase"
    )]
    options: JsValue,
    #[wasm_bindgen(
        js_name = onProgress,
        unchecked_optional_param_type = "ProgressCallback",
        param_description = "progress reports; return false or throw to stop"
    )]
    on_progress: JsValue,
) -> Result<JsModel, JsValue> {
    panic_hook();
    const F: &str = "generate";
    if !urdf_text.is_string() {
        let what = describe(&urdf_text);
        let hint = if ArrayBuffer::is_view(&urdf_text) || what.ends_with("ArrayBuffer") {
            " (decode bytes first: new TextDecoder().decode(bytes), or buffer.toString(\"utf8\") in Node)"
        } else {
            ""
        };
        return Err(type_error(format!(
            "{F}: urdfText must be a string (the URDF XML text), got {what}{hint}"
        )));
    }
    // A UTF-16 length over the byte limit is over it in UTF-8 too: refuse before copying it into wasm memory.
    let len = urdf_text.unchecked_ref::<JsString>().length() as usize;
    let limit = crate::rules::limits::MAX_URDF_BYTES;
    if len > limit {
        return Err(range_error(format!(
            "{F}: urdfText has {len} characters, more than the {limit} bytes a URDF may have"
        )));
    }
    let opts = generate_options(&options_arg(F, &options, &GENERATE_KEYS)?)?;
    let mut cb = Progress::new(F, on_progress)?;
    let text = urdf_text.as_string().unwrap_or_default();
    let r =
        crate::pipeline::generate_with_progress(&text, &opts, &mut |p, a, b| cb.report(p, a, b));
    Ok(JsModel::new(cb.finish(r)?))
}

/// The names in a `develop` list: output names (P, H, hG, n, C, h) or expression names of the model.
fn develop_list(f: &str, m: &model::Model, v: &JsValue) -> Result<Selection, JsValue> {
    let a = js_array_from(v)?;
    let mut outputs = Vec::new();
    let mut names = Vec::new();
    for (i, v) in a.iter().enumerate() {
        let s = string_arg(
            f,
            &format!("options.develop[{i}]"),
            &v,
            "an output or expression name",
        )?;
        if let Some(o) = Output::parse(&s) {
            outputs.push(o);
        } else if analytic::parse_name(&s, m.dof()).is_some() {
            names.push(s);
        } else {
            return Err(range_error(format!(
                "{f}: options.develop[{i}] is \"{}\", which names no output ({}) and no expression of this {}-DOF model (P1, H12, C123, hG2, dP1/dq2{})",
                short(&s),
                output_names().join(", "),
                m.dof(),
                if m.dof() > 9 { "; with more than 9 DOF: H1_12" } else { "" }
            )));
        }
    }
    match (outputs.is_empty(), names.is_empty()) {
        (false, false) => {
            Err(range_error(format!(
            "{f}: options.develop mixes output names ({}) and expression names ({}): give one kind",
            outputs.iter().map(|o| o.name()).collect::<Vec<_>>().join(", "),
            names.join(", ")
        )))
        }
        (false, true) => Ok(Selection::Outputs(outputs)),
        _ => Ok(Selection::Names(names)),
    }
}

/// Develop (under the model's limits) and reduce: trigonometric identities and identical expressions
/// eliminated, the reduced calculating graph built, and per output the cheaper of closed form and recursion
/// chosen. Returns a new model; the input stays valid. An expression over its budget is recorded in
/// `expressions()` (status "not developed", with the reason) and its graph form stands in.
///
/// @throws {TypeError} when an argument has the wrong type or `options` has an unknown key.
/// @throws {RangeError} when `options.develop` names no output or expression.
/// @throws {Error} when `model` was freed, or `onProgress` cancelled (its exception is rethrown).
#[wasm_bindgen]
pub fn reduce(
    #[wasm_bindgen(param_description = "a model from generate or reduce")] model: &JsModel,
    #[wasm_bindgen(
        unchecked_optional_param_type = "ReduceOptions",
        param_description = "trig, develop"
    )]
    options: JsValue,
    #[wasm_bindgen(
        js_name = onProgress,
        unchecked_optional_param_type = "ProgressCallback",
        param_description = "progress reports; return false or throw to stop"
    )]
    on_progress: JsValue,
) -> Result<JsModel, JsValue> {
    panic_hook();
    const F: &str = "reduce";
    let o = options_arg(F, &options, &REDUCE_KEYS)?;
    let d = ReduceOptions::default();
    let develop = match option(&o, "develop")? {
        None => Selection::Default,
        Some(v) if js_is_array(&v)? => develop_list(F, &model.inner, &v)?,
        Some(v) if v.is_string() => match choice_arg(F, "options.develop", &v, &["none", "default", "all"])? {
            "none" => Selection::None,
            "all" => Selection::All,
            _ => Selection::Default,
        },
        Some(v) => {
            return Err(type_error(format!(
                "{F}: options.develop must be \"none\", \"default\", \"all\" or an array of output or expression names, got {}",
                describe(&v)
            )))
        }
    };
    let ro = ReduceOptions {
        trig: bool_option(F, &o, "trig")?.unwrap_or(d.trig),
        develop,
    };
    let mut cb = Progress::new(F, on_progress)?;
    let r = reduce::reduce_with_progress(&model.inner, &ro, &mut |p, a, b| cb.report(p, a, b));
    Ok(JsModel::new(cb.finish(r)?))
}

/// Columns of a recording: `q_<joint>`, `dq_<joint>`, `ddq_<joint>` and `tau_<joint>` of `object` for every
/// DOF, each a Float64Array (or array of numbers) of one length; other keys are ignored.
fn recording_arg(
    func: &str,
    param: &str,
    object: &JsValue,
    joints: &[String],
) -> Result<crate::identify::estimate::Recording, JsValue> {
    if !object.is_object() || js_is_array(object)? {
        return Err(type_error(format!(
            "{func}: {param} must be an object of columns (q_<joint>, dq_<joint>, ddq_<joint>, tau_<joint>: \
             Float64Arrays), got {}",
            describe(object)
        )));
    }
    let mut cols: Vec<Vec<Vec<f64>>> = Vec::new();
    let mut len: Option<(usize, String)> = None;
    for kind in ["q", "dq", "ddq", "tau"] {
        let mut per = Vec::new();
        for j in joints {
            let key = format!("{kind}_{j}");
            let what = format!("{param}[{}]", short(&format!("{key:?}")));
            let v = js_sys::Reflect::get(object, &JsValue::from_str(&key))?;
            if v.is_undefined() {
                return Err(type_error(format!(
                    "{func}: {param} has no column {} (the model's joints are {})",
                    short(&format!("{key:?}")),
                    short(&joints.join(", "))
                )));
            }
            let x = numbers_arg(func, &what, &v)?;
            if let Some(bad) = x.iter().position(|v| !v.is_finite()) {
                return Err(range_error(format!(
                    "{func}: {what}[{bad}] is {}, not a finite number",
                    number_text(x[bad])
                )));
            }
            match &len {
                None => len = Some((x.len(), what.clone())),
                Some((n, first)) if *n != x.len() => {
                    return Err(range_error(format!(
                        "{func}: {what} has {} but {first} has {}; every column has one entry per sample",
                        entries(x.len()),
                        entries(*n)
                    )))
                }
                _ => {}
            }
            per.push(x);
        }
        cols.push(per);
    }
    let samples = len.map_or(0, |l| l.0);
    if samples == 0 {
        return Err(range_error(format!("{func}: {param} has no samples")));
    }
    let row = |c: &Vec<Vec<f64>>, k: usize| c.iter().map(|col| col[k]).collect::<Vec<f64>>();
    let mut r = crate::identify::estimate::Recording::default();
    for k in 0..samples {
        r.q.push(row(&cols[0], k));
        r.dq.push(row(&cols[1], k));
        r.ddq.push(row(&cols[2], k));
        r.tau.push(row(&cols[3], k));
    }
    Ok(r)
}

/// The base parameters identified from a recording by weighted least squares (as `symdyn identify`): each
/// estimate with its standard deviation, the condition number, the residual per joint; with
/// `options.validate` (a second recording) the torques predicted there and their RMS error.
///
/// @throws {TypeError} when an argument has the wrong type, a column is missing, or `options` has an unknown key.
/// @throws {RangeError} when columns differ in length, are empty or hold a non-finite number.
/// @throws {Error} when the recording does not excite every base parameter, or has too few samples.
#[wasm_bindgen(unchecked_return_type = "IdentifyResult")]
pub fn identify(
    #[wasm_bindgen(
        param_description = "a model from generate (with its friction and armature options)"
    )]
    model: &JsModel,
    #[wasm_bindgen(
        unchecked_param_type = "RecordingColumns",
        param_description = "columns q_<joint>, dq_<joint>, ddq_<joint>, tau_<joint> as Float64Arrays"
    )]
    data: JsValue,
    #[wasm_bindgen(
        unchecked_optional_param_type = "IdentifyOptions",
        param_description = "validate: a second recording to predict"
    )]
    options: JsValue,
) -> Result<JsValue, JsValue> {
    panic_hook();
    const F: &str = "identify";
    let o = options_arg(F, &options, &IDENTIFY_KEYS)?;
    let m = &model.inner;
    crate::identify::estimate::check_model(m).map_err(core_err(F))?;
    let joints = m.dof_names();
    let train = recording_arg(F, "data", &data, &joints)?;
    let test = match option(&o, "validate")? {
        Some(v) => Some(recording_arg(F, "options.validate", &v, &joints)?),
        None => None,
    };
    let id = crate::identify::identify(m).map_err(core_err(F))?;
    let e =
        crate::identify::estimate::estimate(m, &id, &train, test.as_ref()).map_err(core_err(F))?;
    let finite = |x: f64| if x.is_finite() { Some(x) } else { None };
    let params: Vec<serde_json::Value> = e
        .base_parameters
        .iter()
        .map(|p| {
            serde_json::json!({"name": p.name, "value": p.value, "std": p.std,
                "relativeStd": finite(p.relative_std)})
        })
        .collect();
    let out = to_js_nulls(&serde_json::json!({
        "joints": e.joints, "samples": e.samples, "baseParameters": params,
        "conditionNumber": e.condition_number, "warnings": e.warnings, "validation": null,
    }))?;
    set_numbers(&out, "residualRms", &e.residual_rms)?;
    set_numbers(&out, "jointStd", &e.joint_std)?;
    if let Some(v) = &e.validation {
        let val: JsValue = js_sys::Object::new().into();
        // flat, row-major: a row per sample, a column per DOF
        set_numbers(&val, "tauPredicted", &v.tau_predicted.concat())?;
        set_numbers(&val, "rmsError", &v.rms_error)?;
        js_sys::Reflect::set(&out, &"validation".into(), &val)?;
    }
    Ok(out)
}

/// The model as source text in a target language: code of the chosen form of each output (functions
/// `inverse_dynamics`, `inertia_matrix`, `gravity`, `coriolis`, `christoffel`, `nonlinear_effects`), or a
/// LaTeX document. (`export` is reserved in JavaScript.)
///
/// @throws {TypeError} when an argument has the wrong type or `options` has an unknown key.
/// @throws {RangeError} when `target` or an output name is not one of the listed ones.
/// @throws {Error} when `model` was freed.
#[wasm_bindgen(js_name = exportModel)]
pub fn export_model(
    #[wasm_bindgen(param_description = "a model from generate or reduce")] model: &JsModel,
    #[wasm_bindgen(
        unchecked_param_type = "Target",
        param_description = "latex, c, c-header, rust, js, ts, python, numpy or matlab"
    )]
    target: JsValue,
    #[wasm_bindgen(
        unchecked_optional_param_type = "ExportOptions",
        param_description = "outputs: the functions to emit (default all); baseParams: the code in base parameters"
    )]
    options: JsValue,
) -> Result<String, JsValue> {
    panic_hook();
    const F: &str = "exportModel";
    let t = choice_arg(F, "target", &target, &TARGETS)?;
    let t = Target::parse(t).ok_or_else(|| error(format!("internal: target {t}")))?;
    let o = options_arg(F, &options, &EXPORT_KEYS)?;
    let mut eo = ExportOptions::default();
    if let Some(v) = option(&o, "outputs")? {
        let names = output_names();
        if !js_is_array(&v)? {
            return Err(type_error(format!(
                "{F}: options.outputs must be an array of output names ({}), got {}",
                quoted_list(&names),
                describe(&v)
            )));
        }
        let a = js_array_from(&v)?;
        if a.length() == 0 {
            return Err(range_error(format!(
                "{F}: options.outputs is empty: name at least one of {}",
                quoted_list(&names)
            )));
        }
        let mut outs = Vec::new();
        for (i, x) in a.iter().enumerate() {
            let s = choice_arg(F, &format!("options.outputs[{i}]"), &x, &names)?;
            if let Some(out) = Output::parse(s) {
                if !outs.contains(&out) {
                    outs.push(out);
                }
            }
        }
        eo.outputs = outs;
    }
    if bool_option(F, &o, "baseParams")? == Some(true) {
        let m = crate::pipeline::in_base_parameters(&model.inner).map_err(core_err(F))?;
        return export::export(&m, t, &eo).map_err(core_err(F));
    }
    // a reduced model is exported as it is; an unreduced one's preparation is kept
    if model.inner.reduction.is_some() {
        return export::export(&model.inner, t, &eo).map_err(core_err(F));
    }
    let prepared = match model.prepared.get() {
        Some(m) => m,
        None => {
            let m = crate::pipeline::prepared(&model.inner)
                .map_err(core_err(F))?
                .into_owned();
            model.prepared.get_or_init(|| m)
        }
    };
    export::export(prepared, t, &eo).map_err(core_err(F))
}

#[derive(Serialize)]
struct Bundled {
    id: &'static str,
    name: &'static str,
    urdf: &'static str,
}

/// The robots shipped inside the module (`robots/`), the PUMA 560 first: id, display name and URDF text.
#[wasm_bindgen(js_name = bundledRobots, unchecked_return_type = "BundledRobot[]")]
pub fn bundled_robots() -> Result<JsValue, JsValue> {
    let v: Vec<Bundled> = crate::robot::bundled::ROBOTS
        .iter()
        .map(|&(id, name, urdf)| Bundled { id, name, urdf })
        .collect();
    to_js(&v)
}

/// The version of symdyn (the crate's), e.g. "0.1.0".
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}
