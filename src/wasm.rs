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
export interface ReduceOptions { trig?: boolean; identical?: boolean }
export interface ExportOptions { outputs?: ("P" | "H" | "hG" | "C" | "n")[] }
export type Target = "latex" | "c" | "c-header" | "rust" | "js" | "ts" | "python" | "numpy" | "matlab";
export interface Progress { phase: string; done: number; total: number }
export interface Counts { addends: number; mul: number; add: number; trig: number }
export interface OpCounts { mul: number; add: number; trig: number }
export interface ExprInfo { name: string; kind: "P" | "H" | "C" | "hG"; latexName: string; developed: Counts; reduced: Counts | null }
export interface Stats {
  phases: { phase: "developed" | "trig" | "identical" | "graph"; label: string; counts: Counts }[];
  newtonEuler: { nodes: number; mul: number; add: number; trig: number };
  chosen: { output: "P" | "H" | "hG" | "C" | "n"; form: "closed" | "recursive"; closed: OpCounts; recursive: OpCounts | null }[];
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
}

#[derive(Deserialize, Default)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct JsExportOptions {
    outputs: Option<Vec<String>>,
}

fn report(cb: &Option<Function>, phase: &str, done: usize, total: usize) {
    if let Some(f) = cb {
        let o = js_sys::Object::new();
        let _ = js_sys::Reflect::set(&o, &"phase".into(), &phase.into());
        let _ = js_sys::Reflect::set(&o, &"done".into(), &(done as f64).into());
        let _ = js_sys::Reflect::set(&o, &"total".into(), &(total as f64).into());
        let _ = f.call1(&JsValue::NULL, &o);
    }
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
    let cb = on_progress.dyn_into::<Function>().ok();
    report(&cb, "robot", 0, 3);
    let mut m = model::generate_graph(urdf_text, &opts).map_err(err)?;
    report(&cb, "graph", 1, 3);
    m.develop().map_err(err)?;
    report(&cb, "developed", 3, 3);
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
    };
    let cb = on_progress.dyn_into::<Function>().ok();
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
                        "export options: unknown output \"{s}\" (P, H, hG, n, C)"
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
    developed: stats::Counts,
    reduced: Option<stats::Counts>,
}

fn latex_name(e: &Expression) -> String {
    let idx: Vec<String> = e.index.iter().map(|i| (i + 1).to_string()).collect();
    let sep = if idx.len() > 1 && e.index.iter().any(|&i| i >= 9) {
        ","
    } else {
        ""
    };
    match e.kind {
        crate::ExprKind::HG => format!("h_{{G,{}}}", idx.join(sep)),
        k => format!("{}_{{{}}}", k.prefix(), idx.join(sep)),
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
    closed: crate::graph::OpCounts,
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

    #[wasm_bindgen(unchecked_return_type = "ExprInfo[]")]
    pub fn expressions(&self) -> Result<JsValue, JsError> {
        let m = &self.inner;
        let v: Vec<ExprInfo> = m
            .expressions
            .iter()
            .map(|e| ExprInfo {
                name: e.name.clone(),
                kind: e.kind.prefix(),
                latex_name: latex_name(e),
                developed: stats::flat(&e.developed, &m.symbols),
                reduced: e.reduced.as_ref().map(|p| stats::flat(p, &m.symbols)),
            })
            .collect();
        to_js(&v)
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
            chosen: red
                .map(|r| {
                    r.outputs
                        .iter()
                        .map(|o| Chosen {
                            output: o.output.name(),
                            form: o.chosen,
                            closed: o.closed,
                            recursive: o.recursive,
                        })
                        .collect()
                })
                .unwrap_or_default(),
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
