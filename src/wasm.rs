//! The JavaScript interface (wasm-bindgen): the only module that knows about `JsValue`. A thin shell over
//! `generate`, `reduce` and `export`; the contract is docs/wasm-api.md.

use crate::analytic::Expression;
use crate::export::{self, ExportOptions, Target};
use crate::model::{self, Form, Options, State};
use crate::reduce::{self, Output, ReduceOptions};
use crate::stats;
use js_sys::{Float64Array, Function};
use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

#[wasm_bindgen(start)]
fn start() {
    console_error_panic_hook::set_once();
}

#[wasm_bindgen(typescript_custom_section)]
const TS_TYPES: &'static str = r#"
export interface GenerateOptions { symbolic?: boolean; maxAddends?: number; gravity?: [number, number, number]; mimic?: boolean }
export interface ReduceOptions { trig?: boolean; identical?: boolean; develop?: "none" | "default" | "all" | string[] }
export interface ExportOptions { outputs?: ("P" | "H" | "hG" | "C" | "n" | "h")[] }
export type Target = "latex" | "c" | "c-header" | "rust" | "js" | "ts" | "python" | "numpy" | "matlab";
export interface Progress { phase: string; done: number; total: number }
export interface Counts { addends: number; mul: number; add: number; trig: number }
export interface OpCounts { mul: number; add: number; trig: number }
export interface ExprInfo { name: string; kind: "P" | "H" | "C" | "hG"; latexName: string; status: "developed" | "not developed" | "pending"; developed?: Counts; reduced?: Counts; reason?: string; message?: string }
export interface Stats {
  phases: { phase: "developed" | "trig" | "identical" | "graph"; label: string; counts: Counts }[];
  newtonEuler: { nodes: number; mul: number; add: number; trig: number };
  chosen: { output: "P" | "H" | "hG" | "C" | "n" | "h"; form: "closed" | "recursive"; closed?: OpCounts; recursive?: OpCounts }[];
  droppedAddends: number;
  identities: number;
  identicalExpressions: number;
}
export interface EvalResult { tau: Float64Array; M: Float64Array; g: Float64Array; n: Float64Array; C: Float64Array }
export interface RobotTree {
  links: { name: string, visuals: { kind: "box" | "cylinder" | "sphere" | "mesh", size: number[], xyz: number[], rpy: number[] }[] }[];
  joints: { name: string, kind: string, parent: string, child: string, xyz: number[], rpy: number[], axis: number[], dof: number | null }[];
}
export interface BundledRobot { id: string; name: string; urdf: string }
"#;

fn err(e: crate::Error) -> JsError {
    JsError::new(&e.to_string())
}

fn to_js<T: Serialize>(v: &T) -> Result<JsValue, JsError> {
    v.serialize(&serde_wasm_bindgen::Serializer::new().serialize_maps_as_objects(true))
        .map_err(|e| JsError::new(&format!("internal: cannot convert result: {e}")))
}

fn from_js<T: for<'de> Deserialize<'de> + Default>(v: JsValue, what: &str) -> Result<T, JsError> {
    if v.is_undefined() || v.is_null() {
        return Ok(T::default());
    }
    serde_wasm_bindgen::from_value(v).map_err(|e| JsError::new(&format!("{what}: {e}")))
}

#[derive(Deserialize, Default)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct JsGenerateOptions {
    symbolic: Option<bool>,
    max_addends: Option<f64>,
    gravity: Option<Vec<f64>>,
    mimic: Option<bool>,
}

#[derive(Deserialize, Default)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct JsReduceOptions {
    trig: Option<bool>,
    identical: Option<bool>,
    /// "none" | "default" | "all" | names of outputs or expressions
    develop: Option<JsDevelop>,
}

#[derive(Deserialize)]
#[serde(untagged)]
enum JsDevelop {
    Word(String),
    List(Vec<String>),
}

fn selection(d: Option<JsDevelop>) -> Result<crate::Selection, JsError> {
    use crate::Selection;
    Ok(match d {
        None => Selection::Default,
        Some(JsDevelop::Word(w)) => match w.as_str() {
            "none" => Selection::None,
            "default" => Selection::Default,
            "all" => Selection::All,
            other => {
                return Err(JsError::new(&format!(
                    "reduce options: develop must be \"none\", \"default\", \"all\" or a list of names, got \"{other}\""
                )))
            }
        },
        Some(JsDevelop::List(items)) => {
            match items.iter().map(|s| Output::parse(s)).collect::<Option<Vec<_>>>() {
                Some(outs) => Selection::Outputs(outs),
                None => Selection::Names(items),
            }
        }
    })
}

#[derive(Deserialize, Default)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct JsExportOptions {
    outputs: Option<Vec<String>>,
}

/// Call the progress callback; false (stop the work) when it throws or returns `false`.
fn report(cb: &Option<Function>, phase: &str, done: usize, total: usize) -> bool {
    let Some(f) = cb else {
        return true;
    };
    let o = js_sys::Object::new();
    let _ = js_sys::Reflect::set(&o, &"phase".into(), &phase.into());
    let _ = js_sys::Reflect::set(&o, &"done".into(), &(done as f64).into());
    let _ = js_sys::Reflect::set(&o, &"total".into(), &(total as f64).into());
    match f.call1(&JsValue::NULL, &o) {
        Ok(v) => v.as_bool() != Some(false),
        Err(_) => false,
    }
}

/// The progress callback argument: a function, or nothing.
fn callback(v: JsValue, what: &str) -> Result<Option<Function>, JsError> {
    if v.is_undefined() || v.is_null() {
        return Ok(None);
    }
    v.dyn_into::<Function>()
        .map(Some)
        .map_err(|_| JsError::new(&format!("{what}: onProgress must be a function")))
}

/// A model kept in wasm memory; call `free()` when done.
#[wasm_bindgen(js_name = Model)]
pub struct JsModel {
    inner: model::Model,
}

/// URDF text -> model (calculating graph and fully developed expressions).
#[wasm_bindgen]
pub fn generate(
    urdf_text: &str,
    #[wasm_bindgen(unchecked_param_type = "GenerateOptions | undefined")] options: JsValue,
    #[wasm_bindgen(unchecked_param_type = "((p: Progress) => void) | undefined")]
    on_progress: JsValue,
) -> Result<JsModel, JsError> {
    let o: JsGenerateOptions = from_js(options, "generate options")?;
    let mut opts = Options::default();
    if let Some(s) = o.symbolic {
        opts.symbolic = s;
    }
    if let Some(m) = o.mimic {
        opts.mimic = m;
    }
    if let Some(n) = o.max_addends {
        if !(n.is_finite() && n >= 1.0) {
            return Err(JsError::new(&format!(
                "generate options: maxAddends must be a positive number, got {n}"
            )));
        }
        opts.max_addends = n.min(1e9) as usize;
    }
    if let Some(g) = o.gravity {
        if g.len() != 3 {
            return Err(JsError::new(
                "generate options: gravity must have 3 entries",
            ));
        }
        opts.gravity = [g[0], g[1], g[2]];
    }
    let cb = callback(on_progress, "generate")?;
    let m = model::generate_with_progress(urdf_text, &opts, &mut |p, a, b| report(&cb, p, a, b))
        .map_err(err)?;
    Ok(JsModel { inner: m })
}

/// Phases 3 and 4 (a new model; the input stays valid).
#[wasm_bindgen]
pub fn reduce(
    model: &JsModel,
    #[wasm_bindgen(unchecked_param_type = "ReduceOptions | undefined")] options: JsValue,
    #[wasm_bindgen(unchecked_param_type = "((p: Progress) => void) | undefined")]
    on_progress: JsValue,
) -> Result<JsModel, JsError> {
    let o: JsReduceOptions = from_js(options, "reduce options")?;
    let d = ReduceOptions::default();
    let ro = ReduceOptions {
        trig: o.trig.unwrap_or(d.trig),
        identical: o.identical.unwrap_or(d.identical),
        develop: selection(o.develop)?,
    };
    let cb = callback(on_progress, "reduce")?;
    let m = reduce::reduce_with_progress(&model.inner, &ro, &mut |p, a, b| report(&cb, p, a, b))
        .map_err(err)?;
    Ok(JsModel { inner: m })
}

/// The model as text in a target language (`export` is reserved in JS).
#[wasm_bindgen(js_name = exportModel)]
pub fn export_model(
    model: &JsModel,
    #[wasm_bindgen(unchecked_param_type = "Target")] target: &str,
    #[wasm_bindgen(unchecked_param_type = "ExportOptions | undefined")] options: JsValue,
) -> Result<String, JsError> {
    let t = Target::parse(target).ok_or_else(|| JsError::new(&format!("unknown export target \"{target}\" (latex, c, c-header, rust, js, ts, python, numpy, matlab)")))?;
    let o: JsExportOptions = from_js(options, "export options")?;
    let mut eo = ExportOptions::default();
    if let Some(list) = o.outputs {
        eo.outputs = list
            .iter()
            .map(|s| {
                Output::parse(s).ok_or_else(|| {
                    JsError::new(&format!(
                        "export options: unknown output \"{s}\" (P, H, hG, n, C, h)"
                    ))
                })
            })
            .collect::<Result<_, _>>()?;
    }
    export::export(&model.inner, t, &eo).map_err(err)
}

#[derive(Serialize)]
struct Bundled {
    id: &'static str,
    name: &'static str,
    urdf: &'static str,
}

#[wasm_bindgen(js_name = bundledRobots, unchecked_return_type = "BundledRobot[]")]
pub fn bundled_robots() -> Result<JsValue, JsError> {
    let v: Vec<Bundled> = crate::bundled::ROBOTS
        .iter()
        .map(|&(id, name, urdf)| Bundled { id, name, urdf })
        .collect();
    to_js(&v)
}

#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct ExprInfo {
    name: String,
    kind: &'static str,
    latex_name: String,
    status: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    developed: Option<stats::Counts>,
    #[serde(skip_serializing_if = "Option::is_none")]
    reduced: Option<stats::Counts>,
    #[serde(skip_serializing_if = "Option::is_none")]
    reason: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    message: Option<String>,
}

fn latex_name(kind: crate::ExprKind, index: &[usize]) -> String {
    let idx: Vec<String> = index.iter().map(|i| (i + 1).to_string()).collect();
    let sep = if idx.len() > 1 && index.iter().any(|&i| i >= 9) {
        ","
    } else {
        ""
    };
    match kind {
        crate::ExprKind::HG => format!("h_{{G,{}}}", idx.join(sep)),
        k => format!("{}_{{{}}}", k.prefix(), idx.join(sep)),
    }
}

fn expr_info(m: &model::Model, kind: crate::ExprKind, index: &[usize]) -> ExprInfo {
    let name = crate::analytic::expr_name(kind, index, m.dof());
    let e: Option<&Expression> = m.developed_index(kind, index).map(|i| &m.expressions[i]);
    let u = m.not_developed(&name);
    ExprInfo {
        latex_name: latex_name(kind, index),
        kind: kind.prefix(),
        status: match (e, u) {
            (Some(_), _) => "developed",
            (None, Some(_)) => "not developed",
            _ => "pending",
        },
        developed: e.map(|e| stats::flat(&e.developed, &m.symbols)),
        reduced: e.and_then(|e| e.reduced.as_ref().map(|p| stats::flat(p, &m.symbols))),
        reason: u.map(|u| u.reason),
        message: u.map(|u| u.message.clone()),
        name,
    }
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct JsStats {
    phases: Vec<reduce::PhaseCounts>,
    newton_euler: NeCounts,
    chosen: Vec<Chosen>,
    dropped_addends: usize,
    identities: usize,
    identical_expressions: usize,
}

#[derive(Serialize)]
struct NeCounts {
    nodes: usize,
    mul: usize,
    add: usize,
    trig: usize,
}

#[derive(Serialize)]
struct Chosen {
    output: &'static str,
    form: reduce::Choice,
    #[serde(skip_serializing_if = "Option::is_none")]
    closed: Option<crate::graph::OpCounts>,
    #[serde(skip_serializing_if = "Option::is_none")]
    recursive: Option<crate::graph::OpCounts>,
}

#[derive(Serialize)]
struct Equation {
    name: String,
    latex: String,
}

#[wasm_bindgen(js_class = Model)]
impl JsModel {
    #[wasm_bindgen(getter, js_name = robotName)]
    pub fn robot_name(&self) -> String {
        self.inner.robot.name.clone()
    }

    /// The identifier the generated code is named after (`<fileStem>_inverse_dynamics`, `<fileStem>_dynamics.h`):
    /// the page names downloads with it so file and function names agree.
    #[wasm_bindgen(getter, js_name = fileStem)]
    pub fn file_stem(&self) -> String {
        export::names::prefix(&self.inner.robot.name)
    }

    #[wasm_bindgen(getter, js_name = dofNames)]
    pub fn dof_names(&self) -> Vec<String> {
        self.inner.dof_names()
    }

    #[wasm_bindgen(getter)]
    pub fn symbolic(&self) -> bool {
        self.inner.options.symbolic
    }

    #[wasm_bindgen(getter)]
    pub fn reduced(&self) -> bool {
        self.inner.reduction.is_some()
    }

    #[wasm_bindgen(js_name = parameterNames)]
    pub fn parameter_names(&self) -> Vec<String> {
        self.inner.symbols.param_names.clone()
    }

    #[wasm_bindgen(js_name = parameterValues)]
    pub fn parameter_values(&self) -> Float64Array {
        Float64Array::from(self.inner.param_values.as_slice())
    }

    /// Every expression of the model's default set (P, H, h_G, and C up to 12 DOF, or more once developed)
    /// with its status: developed (with counts), not developed (with the reason) or pending.
    #[wasm_bindgen(unchecked_return_type = "ExprInfo[]")]
    pub fn expressions(&self) -> Result<JsValue, JsError> {
        let m = &self.inner;
        let mut keys = m.selected(&crate::Selection::Default).map_err(err)?;
        for e in &m.expressions {
            if !keys.iter().any(|(k, ix)| *k == e.kind && *ix == e.index) {
                keys.push((e.kind, e.index.clone()));
            }
        }
        keys.sort_by_key(|(k, ix)| crate::develop::order(*k, ix));
        let v: Vec<ExprInfo> = keys.iter().map(|(k, ix)| expr_info(m, *k, ix)).collect();
        to_js(&v)
    }

    /// Develop (and, on a reduced model, reduce) one expression, with progress over the graph's nodes;
    /// throws when it is over the size budget or the work limit (then its graph form stands in).
    #[wasm_bindgen(unchecked_return_type = "ExprInfo")]
    pub fn develop(
        &mut self,
        name: &str,
        #[wasm_bindgen(unchecked_param_type = "((p: Progress) => void) | undefined")]
        on_progress: JsValue,
    ) -> Result<JsValue, JsError> {
        let cb = callback(on_progress, "develop")?;
        let m = &mut self.inner;
        m.develop_expression(name, &mut |p, a, b| report(&cb, p, a, b))
            .map_err(err)?;
        let (kind, index) = crate::analytic::parse_name(name, m.dof())
            .ok_or_else(|| JsError::new(&format!("no expression named \"{name}\"")))?;
        if m.reduction.is_some() {
            if let Some(i) = m.developed_index(kind, &index) {
                if m.expressions[i].reduced.is_none() {
                    let p = m.expressions[i].developed.clone();
                    let (r, _) = crate::reduce::trig::eliminate(&p, &mut m.symbols);
                    m.expressions[i].reduced = Some(r);
                }
            }
        }
        to_js(&expr_info(m, kind, &index))
    }

    /// KaTeX-ready LaTeX of one expression, `form` "developed" or "reduced".
    pub fn latex(&self, name: &str, form: &str) -> Result<String, JsError> {
        let f = match form {
            "developed" => Form::Developed,
            "reduced" => Form::Reduced,
            other => {
                return Err(JsError::new(&format!(
                    "latex: form must be \"developed\" or \"reduced\", got \"{other}\""
                )))
            }
        };
        export::latex::expression(&self.inner, name, f).map_err(err)
    }

    /// The graph as named equations: "newton_euler" (phase 1) or "reduced" (phase 4).
    #[wasm_bindgen(js_name = graphEquations, unchecked_return_type = "{ name: string, latex: string }[]")]
    pub fn graph_equations(&self, which: &str) -> Result<JsValue, JsError> {
        let w = match which {
            "newton_euler" => export::latex::Which::NewtonEuler,
            "reduced" => export::latex::Which::Reduced,
            other => {
                return Err(JsError::new(&format!(
                    "graphEquations: expected \"newton_euler\" or \"reduced\", got \"{other}\""
                )))
            }
        };
        let v: Vec<Equation> = export::latex::graph_equations(&self.inner, w)
            .into_iter()
            .map(|(name, latex)| Equation { name, latex })
            .collect();
        to_js(&v)
    }

    #[wasm_bindgen(unchecked_return_type = "Stats")]
    pub fn stats(&self) -> Result<JsValue, JsError> {
        let m = &self.inner;
        let ne = m.graph.counts(&m.tau, &m.symbols);
        let red = m.reduction.as_ref();
        let developed = stats::flat_total(m.expressions.iter().map(|e| &e.developed), &m.symbols);
        let s = JsStats {
            phases: red.map(|r| r.phases.clone()).unwrap_or_else(|| {
                vec![reduce::PhaseCounts {
                    phase: "developed",
                    label: "fully developed",
                    counts: developed,
                }]
            }),
            newton_euler: NeCounts {
                nodes: m.graph.op_nodes(&m.tau),
                mul: ne.mul,
                add: ne.add,
                trig: ne.trig,
            },
            chosen: m
                .outputs
                .iter()
                .map(|o| Chosen {
                    output: o.output.name(),
                    form: o.chosen,
                    closed: o.closed,
                    recursive: o.recursive,
                })
                .collect(),
            dropped_addends: m.dropped_addends(),
            identities: red.map_or(0, |r| r.identities),
            identical_expressions: red.map_or(0, |r| r.identical_expressions),
        };
        to_js(&s)
    }

    /// tau, M (row-major), g, n, C (row-major) at a state; `params` defaults to the URDF's values.
    #[wasm_bindgen(unchecked_return_type = "EvalResult")]
    pub fn eval(
        &self,
        q: Vec<f64>,
        dq: Vec<f64>,
        ddq: Vec<f64>,
        params: Option<Vec<f64>>,
    ) -> Result<JsValue, JsError> {
        let m = &self.inner;
        let form = if m.is_developed() {
            Form::Reduced
        } else {
            Form::Graph
        };
        let d = m
            .eval(&State { q, dq, ddq }, params.as_deref(), form)
            .map_err(err)?;
        let o = js_sys::Object::new();
        let flat = |rows: &Vec<Vec<f64>>| Float64Array::from(rows.concat().as_slice());
        let set =
            |k: &str, v: Float64Array| js_sys::Reflect::set(&o, &k.into(), &v.into()).map(|_| ());
        let r = set("tau", Float64Array::from(d.tau.as_slice()))
            .and_then(|_| set("M", flat(&d.m)))
            .and_then(|_| set("g", Float64Array::from(d.g.as_slice())))
            .and_then(|_| set("n", Float64Array::from(d.n.as_slice())))
            .and_then(|_| set("C", flat(&d.c)));
        r.map_err(|_| JsError::new("internal: cannot build the result object"))?;
        Ok(o.into())
    }

    #[wasm_bindgen(unchecked_return_type = "RobotTree")]
    pub fn tree(&self) -> Result<JsValue, JsError> {
        #[derive(Serialize)]
        struct Tree<'a> {
            links: &'a [crate::robot::TreeLink],
            joints: &'a [crate::robot::TreeJoint],
        }
        to_js(&Tree {
            links: &self.inner.robot.links,
            joints: &self.inner.robot.joints,
        })
    }
}
