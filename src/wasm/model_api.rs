//! The methods of a `Model` in JavaScript and the result objects they return.

use super::checks::*;
use super::JsModel;
use crate::export;
use crate::expr::analytic::{self, ExprKind, Expression};
use crate::model::stats;
use crate::model::{self, Form, State};
use crate::reduce;
use crate::Selection;
use js_sys::{Float64Array, Object, Reflect};
use serde::Serialize;
use wasm_bindgen::prelude::*;

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
pub(super) struct ExprInfo {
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

pub(super) fn expr_info(m: &model::Model, kind: ExprKind, index: &[usize]) -> ExprInfo {
    let name = analytic::expr_name(kind, index, m.dof());
    let e: Option<&Expression> = m.developed_index(kind, index).map(|i| &m.expressions[i]);
    let u = m.not_developed(&name);
    ExprInfo {
        latex_name: analytic::latex_name(kind, index, m.dof()),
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

/// `stats::Stats` under the names of the JS API (camelCase; `chosen` for `outputs`, `form` for `chosen`).
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
pub(super) struct JsStats<'a> {
    phases: &'a [reduce::PhaseCounts],
    newton_euler: &'a stats::GraphCounts,
    chosen: Vec<Chosen>,
    dropped_addends: usize,
    approximations: JsApproximations,
    identities: usize,
    identical_expressions: usize,
    reduction_limited: &'a [reduce::Limited],
}

/// `numeric::Approximations` under the JS API's names.
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
pub(super) struct JsApproximations {
    cancelled: usize,
    equated: usize,
    gridded: usize,
    rounded: usize,
    snapped: usize,
    frames_snapped: usize,
    frames_rounded: usize,
}

impl From<crate::rules::numeric::Approximations> for JsApproximations {
    fn from(a: crate::rules::numeric::Approximations) -> Self {
        JsApproximations {
            cancelled: a.cancelled,
            equated: a.equated,
            gridded: a.gridded,
            rounded: a.rounded,
            snapped: a.snapped,
            frames_snapped: a.frames_snapped,
            frames_rounded: a.frames_rounded,
        }
    }
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
pub(super) struct Chosen {
    output: &'static str,
    form: reduce::Choice,
    #[serde(skip_serializing_if = "Option::is_none")]
    closed: Option<crate::rules::cost::OpCounts>,
    #[serde(skip_serializing_if = "Option::is_none")]
    recursive: Option<crate::rules::cost::OpCounts>,
    #[serde(skip_serializing_if = "Option::is_none")]
    mixed: Option<crate::rules::cost::OpCounts>,
    /// The recursion is the model's in base parameters.
    in_base_parameters: bool,
}

/// `export::trace::Trace` under the JS API's names (camelCase; `symdyn trace --json` keeps its own).
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
pub(super) struct JsTrace<'a> {
    name: &'a str,
    steps: &'a [crate::export::trace::TraceStep],
    /// Applications of each identity, by its formula.
    counts: &'a std::collections::BTreeMap<&'static str, usize>,
    developed_addends: usize,
    reduced_addends: usize,
    truncated: bool,
    identities: usize,
}

#[derive(Serialize)]
pub(super) struct Equation {
    name: String,
    latex: String,
}

/// An expression name of the model, checked.
pub(super) fn expression_arg(
    func: &str,
    m: &model::Model,
    v: &JsValue,
) -> Result<(String, ExprKind, Vec<usize>), JsValue> {
    let name = string_arg(func, "name", v, "an expression name like \"H11\"")?;
    let n = m.dof();
    let (kind, index) = analytic::parse_name(&name, n).ok_or_else(|| {
        range_error(format!(
            "{func}: no expression named \"{}\" in this {n}-DOF model (names like {}; see expressions())",
            short(&name),
            if n > 9 { "P1, H1_12, C1_2_3, hG2, dP1/dq12, dP1/ddq12" } else { "P1, H12, C123, hG2, dP1/dq2, dP1/ddq2" }
        ))
    })?;
    Ok((name, kind, index))
}

#[wasm_bindgen(js_class = Model)]
impl JsModel {
    /// The robot's name (the URDF's `<robot name>`).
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

    /// The DOF in the model's order: moving, non-mimic joints depth-first, children in URDF order (Pinocchio's).
    #[wasm_bindgen(getter, js_name = dofNames)]
    pub fn dof_names(&self) -> Vec<String> {
        self.inner.dof_names()
    }

    /// Whether the robot floats (a free-flyer root: `generate` with `floatingBase: true`, or the URDF's own
    /// floating joint).
    #[wasm_bindgen(getter, js_name = floatingBase)]
    pub fn floating_base(&self) -> bool {
        self.inner.robot.floating.is_some()
    }

    /// "floating base (free-flyer root)" or "fixed base".
    #[wasm_bindgen(getter, js_name = baseModel)]
    pub fn base_model(&self) -> String {
        self.inner.robot.base_model().to_string()
    }

    /// For a fixed base whose root link is not `world`: the note that says so and how to float it (else undefined).
    #[wasm_bindgen(getter, js_name = floatingBaseNote)]
    pub fn floating_base_note(&self) -> Option<String> {
        self.inner.robot.floating_base_note()
    }

    /// The order of the configuration q `eval` takes: a floating base's base_x, base_y, base_z, base_qx,
    /// base_qy, base_qz, base_qw, then the joints (dofNames otherwise).
    #[wasm_bindgen(getter, js_name = configNames)]
    pub fn config_names(&self) -> Vec<String> {
        self.inner.robot.config_names()
    }

    /// Whether inertial parameters and g are symbols (`generate` with `symbolic: true`).
    #[wasm_bindgen(getter)]
    pub fn symbolic(&self) -> bool {
        self.inner.options.symbolic
    }

    /// Whether this model came from `reduce`.
    #[wasm_bindgen(getter)]
    pub fn reduced(&self) -> bool {
        self.inner.reduction.is_some()
    }

    /// Whether the model is written in base parameters (`generate` with `baseParams: true`).
    #[wasm_bindgen(getter, js_name = baseParams)]
    pub fn base_params(&self) -> bool {
        self.inner.base.is_some()
    }

    /// Names of the symbolic parameters, XX1 … M1, XX2 … M_n, g (empty for a numeric model); in base
    /// parameters, the base parameters (ZZ2R …) and g.
    #[wasm_bindgen(js_name = parameterNames)]
    pub fn parameter_names(&self) -> Vec<String> {
        self.inner.symbols.param_names.clone()
    }

    /// The URDF's values of `parameterNames()`, in that order (empty for a numeric model).
    #[wasm_bindgen(js_name = parameterValues)]
    pub fn parameter_values(&self) -> Float64Array {
        Float64Array::from(self.inner.param_values.as_slice())
    }

    /// Every expression of the model's default set (P, H, h_G, and C up to 12 DOF, or more once developed),
    /// and those of the outputs named (`["dP"]`: the derivative entries dP1/dq2, dP1/ddq2), in the order P, H,
    /// C, h_G, B, dP/dq, dP/dq', with its status: developed (with counts), not developed (with the reason) or
    /// pending.
    ///
    /// @throws {TypeError} when `outputs` is not an array of strings.
    /// @throws {RangeError} when an entry of `outputs` names no output.
    #[wasm_bindgen(unchecked_return_type = "ExprInfo[]")]
    pub fn expressions(
        &self,
        #[wasm_bindgen(
            unchecked_optional_param_type = "OutputName[]",
            param_description = "outputs whose expressions are listed too, e.g. [\"dP\"] (default none)"
        )]
        outputs: JsValue,
    ) -> Result<JsValue, JsValue> {
        const F: &str = "Model.expressions";
        let m = &self.inner;
        let mut keys = m.selected(&Selection::Default).map_err(core_err(F))?;
        if !outputs.is_undefined() && !outputs.is_null() {
            if !js_is_array(&outputs)? {
                return Err(type_error(format!(
                    "{F}: outputs must be an array of output names (e.g. [\"dP\"]), got {}",
                    describe(&outputs)
                )));
            }
            let mut outs = Vec::new();
            for (i, v) in js_array_from(&outputs)?.iter().enumerate() {
                let s = string_arg(F, &format!("outputs[{i}]"), &v, "an output name")?;
                let o = crate::reduce::Output::parse(&s).ok_or_else(|| {
                    range_error(format!(
                        "{F}: outputs[{i}] is \"{}\", which names no output (P, H, hG, n, C, h, B, dP, ...)",
                        short(&s)
                    ))
                })?;
                outs.push(o);
            }
            for k in m.selected(&Selection::Outputs(outs)).map_err(core_err(F))? {
                if !keys.contains(&k) {
                    keys.push(k);
                }
            }
        }
        for e in &m.expressions {
            if !keys.iter().any(|(k, ix)| *k == e.kind && *ix == e.index) {
                keys.push((e.kind, e.index.clone()));
            }
        }
        crate::rules::sort::sort_by(&mut keys, |a, b| {
            crate::develop::order(a.0, &a.1).cmp(&crate::develop::order(b.0, &b.1))
        });
        let v: Vec<ExprInfo> = keys.iter().map(|(k, ix)| expr_info(m, *k, ix)).collect();
        to_js(&v)
    }

    /// Develop (and, on a reduced model, reduce) one expression, with progress over the graph's nodes; its
    /// `ExprInfo` afterwards. Already developed: returns at once.
    ///
    /// @throws {TypeError} when `name` is not a string or `onProgress` not a function.
    /// @throws {RangeError} when `name` names no expression of the model.
    /// @throws {Error} when the expression is over the size budget or the work limit (it is then recorded as not developed and its graph form stands in), or `onProgress` cancelled (its exception is rethrown).
    #[wasm_bindgen(unchecked_return_type = "ExprInfo")]
    pub fn develop(
        &mut self,
        #[wasm_bindgen(
            unchecked_param_type = "string",
            param_description = "an expression name: P1, H12, C123, hG2 (H1_12 above 9 DOF)"
        )]
        name: JsValue,
        #[wasm_bindgen(
            js_name = onProgress,
            unchecked_optional_param_type = "ProgressCallback",
            param_description = "progress reports; return false or throw to stop"
        )]
        on_progress: JsValue,
    ) -> Result<JsValue, JsValue> {
        panic_hook();
        const F: &str = "Model.develop";
        let (name, kind, index) = expression_arg(F, &self.inner, &name)?;
        let mut cb = Progress::new(F, on_progress)?;
        self.prepared.take();
        let m = &mut self.inner;
        let r = reduce::develop_expression(m, &name, &mut |p, a, b| cb.report(p, a, b));
        cb.finish(r)?;
        to_js(&expr_info(m, kind, &index))
    }

    /// KaTeX-ready LaTeX of one developed expression (`H_{12} = …`; long sums in `\begin{aligned}`), in its
    /// developed form or, on a reduced model, its reduced form.
    ///
    /// @throws {TypeError} when an argument is not a string.
    /// @throws {RangeError} when `name` names no expression or `form` is not "developed" or "reduced".
    /// @throws {Error} when the expression is not developed (call `develop(name)`), or `form` is "reduced" and the model is not reduced (call `reduce(model)` first).
    pub fn latex(
        &self,
        #[wasm_bindgen(
            unchecked_param_type = "string",
            param_description = "an expression name: P1, H12, C123, hG2"
        )]
        name: JsValue,
        #[wasm_bindgen(
            unchecked_param_type = "ExpressionForm",
            param_description = "\"developed\" or \"reduced\""
        )]
        form: JsValue,
    ) -> Result<String, JsValue> {
        const F: &str = "Model.latex";
        let m = &self.inner;
        let (name, kind, index) = expression_arg(F, m, &name)?;
        let form = match choice_arg(F, "form", &form, &["developed", "reduced"])? {
            "reduced" => Form::Reduced,
            _ => Form::Developed,
        };
        if form == Form::Reduced && m.reduction.is_none() {
            return Err(error(format!(
                "{F}: this model is not reduced, so {name} has no reduced form: call reduce(model) first and use the model it returns (or ask for \"developed\")"
            )));
        }
        if m.developed_index(kind, &index).is_none() {
            return Err(error(match m.not_developed(&name) {
                Some(u) => format!(
                    "{F}: {name} is not developed ({}: {}); its graph form stands in (graphEquations)",
                    u.reason, u.message
                ),
                None => format!(
                    "{F}: {name} is not developed yet: call model.develop(\"{name}\") first"
                ),
            }));
        }
        export::latex::expression(m, &name, form).map_err(core_err(F))
    }

    /// A calculating graph as named equations (KaTeX-ready): "newton_euler" (phase 1, the recursion of P) or
    /// "reduced" (phase 4, the reduced expressions; a reduced model only).
    ///
    /// @throws {TypeError} when `which` is not a string.
    /// @throws {RangeError} when `which` is not "newton_euler" or "reduced".
    /// @throws {Error} when `which` is "reduced" and the model is not reduced.
    #[wasm_bindgen(js_name = graphEquations, unchecked_return_type = "GraphEquation[]")]
    pub fn graph_equations(
        &self,
        #[wasm_bindgen(
            unchecked_param_type = "GraphForm",
            param_description = "\"newton_euler\" or \"reduced\""
        )]
        which: JsValue,
    ) -> Result<JsValue, JsValue> {
        const F: &str = "Model.graphEquations";
        let w = match choice_arg(F, "which", &which, &["newton_euler", "reduced"])? {
            "reduced" => {
                if self.inner.reduction.is_none() {
                    return Err(error(format!(
                        "{F}: this model is not reduced, so it has no reduced graph: call reduce(model) first and use the model it returns"
                    )));
                }
                export::latex::Which::Reduced
            }
            _ => export::latex::Which::NewtonEuler,
        };
        let v: Vec<Equation> = export::latex::graph_equations(&self.inner, w)
            .into_iter()
            .map(|(name, latex)| Equation { name, latex })
            .collect();
        to_js(&v)
    }

    /// Statistics: counts per reduction phase, the Newton-Euler graph's cost, and per output the form this
    /// model has with the counts of both forms (of a reduced model, the form export writes; an unreduced one's
    /// export first develops h_G and H where their closed forms can compete, `export::prepared`).
    #[wasm_bindgen(unchecked_return_type = "Stats")]
    pub fn stats(&self) -> Result<JsValue, JsValue> {
        let st = stats::Stats::of(&self.inner);
        to_js(&JsStats {
            phases: &st.phases,
            newton_euler: &st.newton_euler,
            chosen: st
                .outputs
                .iter()
                .map(|o| Chosen {
                    output: o.output.name(),
                    form: o.chosen,
                    closed: o.closed,
                    recursive: o.recursive,
                    mixed: o.mixed,
                    in_base_parameters: o.in_base_parameters,
                })
                .collect(),
            dropped_addends: st.dropped_addends,
            approximations: st.approximations.into(),
            identities: st.identities,
            identical_expressions: st.identical_expressions,
            reduction_limited: &st.reduction_limited,
        })
    }

    /// tau, M (row-major), g, n, C (row-major) at a state, from the developed expressions when all are
    /// developed, else from the calculating graph; `params` defaults to the URDF's values.
    ///
    /// @throws {TypeError} when a vector is not a Float64Array or an array of numbers.
    /// @throws {RangeError} when a vector's length is not the DOF (parameters: `parameterNames().length`), an entry is not finite, or a floating base's quaternion is not of norm 1.
    #[wasm_bindgen(unchecked_return_type = "EvalResult")]
    pub fn eval(
        &self,
        #[wasm_bindgen(
            unchecked_param_type = "Float64Array | number[]",
            param_description = "joint positions, in dofNames order"
        )]
        q: JsValue,
        #[wasm_bindgen(
            unchecked_param_type = "Float64Array | number[]",
            param_description = "joint velocities"
        )]
        dq: JsValue,
        #[wasm_bindgen(
            unchecked_param_type = "Float64Array | number[]",
            param_description = "joint accelerations"
        )]
        ddq: JsValue,
        #[wasm_bindgen(
            unchecked_optional_param_type = "Float64Array | number[]",
            param_description = "symbolic parameters (default parameterValues())"
        )]
        params: JsValue,
    ) -> Result<JsValue, JsValue> {
        const F: &str = "Model.eval";
        let m = &self.inner;
        let n = m.dof();
        let mut v = Vec::with_capacity(3);
        for (name, x) in [("q", &q), ("dq", &dq), ("ddq", &ddq)] {
            let x = numbers_arg(F, name, x)?;
            if name == "q" && m.robot.floating.is_some() {
                let nq = m.robot.config_len();
                if x.len() != nq {
                    return Err(range_error(format!(
                        "{F}: q has {}; a floating base's q has {nq} (configNames: the base's position and \
                         quaternion x y z w, then the joints)",
                        entries(x.len())
                    )));
                }
                if let Some(why) =
                    crate::rules::numeric::quaternion_refusal([x[3], x[4], x[5], x[6]])
                {
                    return Err(range_error(format!("{F}: {why}")));
                }
            } else if x.len() != n {
                return Err(range_error(format!(
                    "{F}: {name} has {}; the model has {n} DOF (dofNames)",
                    entries(x.len())
                )));
            }
            v.push(x);
        }
        let params = if params.is_undefined() || params.is_null() {
            None
        } else {
            let p = numbers_arg(F, "params", &params)?;
            let want = m.symbols.param_names.len();
            if p.len() != want {
                return Err(range_error(format!(
                    "{F}: params has {}; the model has {want} parameters (parameterNames){}",
                    entries(p.len()),
                    if want == 0 {
                        ": leave params out for a numeric model"
                    } else {
                        ""
                    }
                )));
            }
            Some(p)
        };
        let ddq = v.pop().unwrap_or_default();
        let dq = v.pop().unwrap_or_default();
        let q = v.pop().unwrap_or_default();
        let (v0, v1, v2) = (q.clone(), dq.clone(), ddq.clone());
        let form = if m.is_developed() {
            Form::Reduced
        } else {
            Form::Graph
        };
        let d = m
            .eval(&State { q, dq, ddq }, params.as_deref(), form)
            .map_err(core_err(F))?;
        let o = Object::new();
        let flat = |rows: &Vec<Vec<f64>>| Float64Array::from(rows.concat().as_slice());
        let set = |k: &str, v: Float64Array| Reflect::set(&o, &k.into(), &v.into()).map(|_| ());
        if m.closure.is_some() {
            // a closed chain: complete the state, then P (zero at the passive joints), B and sigma
            let c = m
                .eval_closed(&State {
                    q: v0.clone(),
                    dq: v1.clone(),
                    ddq: v2.clone(),
                })
                .map_err(core_err(F))?;
            // the scale of P: the tree's at the completed state, plus the reactions' terms (B sigma)
            let (tree_scale, g_scale) = m
                .magnitudes(
                    &State {
                        q: c.q.clone(),
                        dq: c.dq.clone(),
                        ddq: c.ddq.clone(),
                    },
                    params.as_deref(),
                )
                .map_err(core_err(F))?;
            let tau_scale: Vec<f64> = (0..n)
                .map(|i| {
                    tree_scale[i]
                        + c.b[i]
                            .iter()
                            .zip(&c.sigma)
                            .map(|(b, s)| (b * s).abs())
                            .sum::<f64>()
                })
                .collect();
            set("tauScale", Float64Array::from(tau_scale.as_slice()))?;
            set("gScale", Float64Array::from(g_scale.as_slice()))?;
            set("tau", Float64Array::from(c.tau.as_slice()))?;
            set("treeTau", Float64Array::from(c.tree.tau.as_slice()))?;
            set("M", flat(&c.tree.m))?;
            set("g", Float64Array::from(c.tree.g.as_slice()))?;
            set("n", Float64Array::from(c.tree.n.as_slice()))?;
            set("C", flat(&c.tree.c))?;
            set("q", Float64Array::from(c.q.as_slice()))?;
            set("dq", Float64Array::from(c.dq.as_slice()))?;
            set("ddq", Float64Array::from(c.ddq.as_slice()))?;
            set("B", flat(&c.b))?;
            set("sigma", Float64Array::from(c.sigma.as_slice()))?;
            Reflect::set(&o, &"residual".into(), &c.residual.into())?;
            Reflect::set(&o, &"active".into(), &to_js(&c.active)?)?;
            Reflect::set(&o, &"constraintRows".into(), &to_js(&c.constraint_rows)?)?;
            return Ok(o.into());
        }
        let (tau_scale, g_scale) = m
            .magnitudes(
                &State {
                    q: v0.clone(),
                    dq: v1.clone(),
                    ddq: v2.clone(),
                },
                params.as_deref(),
            )
            .map_err(core_err(F))?;
        set("tauScale", Float64Array::from(tau_scale.as_slice()))?;
        set("gScale", Float64Array::from(g_scale.as_slice()))?;
        set("tau", Float64Array::from(d.tau.as_slice()))?;
        set("M", flat(&d.m))?;
        set("g", Float64Array::from(d.g.as_slice()))?;
        set("n", Float64Array::from(d.n.as_slice()))?;
        set("C", flat(&d.c))?;
        if m.robot.floating.is_some() && m.symbols.param_names.is_empty() {
            let ag = m
                .centroidal_map(&State {
                    q: v0,
                    dq: v1,
                    ddq: v2,
                })
                .map_err(core_err(F))?;
            set("Ag", flat(&ag))?;
        }
        Ok(o.into())
    }

    /// The loops of a closed chain (null for a tree): loop joints, constraint rows kept and dropped, driven and
    /// passive joints.
    #[wasm_bindgen(unchecked_return_type = "ClosureInfo | null")]
    pub fn closure(&self) -> Result<JsValue, JsValue> {
        let m = &self.inner;
        let Some(c) = &m.closure else {
            return Ok(JsValue::NULL);
        };
        let names = |ix: &[usize]| -> Vec<String> {
            ix.iter().map(|&i| m.robot.dofs[i].joint.clone()).collect()
        };
        let loops: Vec<serde_json::Value> = m
            .robot
            .loops
            .iter()
            .map(|l| {
                serde_json::json!({"name": l.name, "kind": l.kind, "link1": l.a.link, "link2": l.b.link})
            })
            .collect();
        to_js(&serde_json::json!({
            "loops": loops,
            "rows": c.rows.iter().map(|r| r.name.clone()).collect::<Vec<_>>(),
            "dropped": c.dropped,
            "active": names(&c.active),
            "passive": names(&c.passive),
        }))
    }

    /// How phase 3 reduced one expression: every identity application (the two addends compared, the
    /// identity, the addends produced and those united with existing ones), with counts per identity. The
    /// expression is developed first if needed.
    ///
    /// @throws {TypeError} when `name` is not a string.
    /// @throws {Error} when no expression has that name or it is over its budget.
    #[wasm_bindgen(unchecked_return_type = "Trace")]
    pub fn trace(
        &mut self,
        #[wasm_bindgen(
            unchecked_param_type = "string",
            param_description = "an expression name such as H11"
        )]
        name: JsValue,
    ) -> Result<JsValue, JsValue> {
        const F: &str = "Model.trace";
        let name = string_arg(F, "name", &name, "an expression name")?;
        self.prepared.take();
        let t = crate::export::trace::trace(&mut self.inner, &name).map_err(core_err(F))?;
        to_js(&JsTrace {
            name: &t.name,
            steps: &t.steps,
            counts: &t.counts,
            developed_addends: t.developed_addends,
            reduced_addends: t.reduced_addends,
            truncated: t.truncated,
            identities: t.identities,
        })
    }

    /// The base inertial parameters (identification): their number is the numerical rank of the regressor,
    /// each a combination of standard parameters with its URDF value. The code of the regressor and base
    /// regressor comes from `exportModel(model, target, { outputs: ["Y", "Yb"] })`.
    #[wasm_bindgen(js_name = baseParameters, unchecked_return_type = "BaseParameters")]
    pub fn base_parameters(&self) -> Result<JsValue, JsValue> {
        const F: &str = "Model.baseParameters";
        let id = crate::identify::identify(&self.inner).map_err(core_err(F))?;
        to_js(&id.base_parameters_json(true))
    }

    /// The robot's links (with their visuals) and joints, for drawing.
    #[wasm_bindgen(unchecked_return_type = "RobotTree")]
    pub fn tree(&self) -> Result<JsValue, JsValue> {
        #[derive(Serialize)]
        struct Tree<'a> {
            links: &'a [crate::robot::TreeLink],
            joints: &'a [crate::robot::TreeJoint],
        }
        let robot = &self.inner.robot;
        let t = to_js_nulls(&Tree {
            links: &robot.links,
            joints: &robot.joints,
        })?;
        // every list of numbers as a Float64Array, as in the rest of the API
        let item = |v: &JsValue, key: &str, k: usize| -> Result<JsValue, JsValue> {
            Ok(js_sys::Array::from(&Reflect::get(v, &key.into())?).get(k as u32))
        };
        for (k, l) in robot.links.iter().enumerate() {
            let jl = item(&t, "links", k)?;
            set_numbers(&jl, "com", &l.com)?;
            for (i, v) in l.visuals.iter().enumerate() {
                let jv = item(&jl, "visuals", i)?;
                set_numbers(&jv, "size", &v.size)?;
                set_numbers(&jv, "xyz", &v.xyz)?;
                set_numbers(&jv, "rpy", &v.rpy)?;
            }
        }
        for (k, j) in robot.joints.iter().enumerate() {
            let jj = item(&t, "joints", k)?;
            set_numbers(&jj, "xyz", &j.xyz)?;
            set_numbers(&jj, "rpy", &j.rpy)?;
            set_numbers(&jj, "axis", &j.axis)?;
        }
        Ok(t)
    }
}
