//! The JavaScript interface (wasm-bindgen): the only module that knows about `JsValue`. A thin shell over
//! `generate`, `reduce` and `export`; the contract is docs/wasm-api.md.
//!
//! Every argument but a `Model` arrives as a `JsValue` and is checked here, type first, then value: nothing a
//! caller passes reaches the glue's memory copies unchecked (a number where a string belongs used to corrupt
//! the allocator). A wrong type is a `TypeError`, a value outside its set or range a `RangeError`, each naming
//! the function and the parameter; a failure of the model itself is an `Error`. The package's entry module
//! (`npm/symdyn.js`) adds what only JS can see: a `Model` that was freed or is not one, loading the module, an
//! instance that trapped.

use crate::export::{self, ExportOptions, Target};
use crate::expr::analytic::{self, ExprKind, Expression};
use crate::model::stats;
use crate::model::{self, Form, Options, State};
use crate::reduce::{self, Output, ReduceOptions};
use crate::Selection;
use js_sys::{Array, ArrayBuffer, Float64Array, Function, JsString, Object, Reflect};
use serde::Serialize;
use wasm_bindgen::prelude::*;

#[wasm_bindgen(typescript_custom_section)]
const TS_TYPES: &'static str = r#"
/** Options of `generate`; every key is optional, an unknown key is a `TypeError`. */
export interface GenerateOptions {
  /** The 10 inertial parameters of each moving body and g as symbols (default false: the URDF's numbers). */
  symbolic?: boolean;
  /** Most addends one developed expression (or intermediate) may reach, an integer from 1 to 1e9 (default 500000); it also sets the work limits of development. */
  maxAddends?: number;
  /** Gravity in the root frame (default [0, 0, -9.81]). */
  gravity?: [number, number, number] | Float64Array;
  /** Honour `<mimic>` joints (default true); false makes them independent DOF. */
  mimic?: boolean;
  /** The driven joints of a closed chain, by name (overrides the URDF's `<transmission>` elements). */
  active?: string[];
  /** rpy angles within this many rad of a multiple of pi/2 are taken as that multiple (default 1e-9; 0 to 0.1). */
  snapAngles?: number;
  /** Body frames of the model: "auto" (default: each output in the cheaper of symdyn's internal frames and the URDF's), "internal" or "urdf"; joint-space results are the same in all. */
  frames?: "auto" | "internal" | "urdf";
  /** In a symbolic model in internal frames, the parameters are the internal frames' (default false: the URDF frames'). */
  internalParameters?: boolean;
  /** Wall-clock milliseconds each call on this model (generate's developments, reduce, developExpression) may spend developing and reducing, an integer from 0 to 1e12 (default: no deadline). What it stops is reported: expressions with status "not developed" and reason "deadline", reductions cut short in `Stats.reductionLimited`. */
  deadlineMs?: number;
  /** The model in base parameters (default false): with `symbolic`, its parameters are the base parameters (`ZZ2R` ...; `Model.baseParameters()` defines them) and g; numeric, the same torques from fewer operations. */
  baseParams?: boolean;
  /** How the base parameters are found: "rules" (default: Gautier-Khalil's grouping rules in closed form on the internal frames, completed by the numerical rank where they leave combinations) or "rank" (the numerical rank of the regressor alone). */
  grouping?: "rules" | "rank";
}
/** Which expressions `reduce` develops first: none, the default set (P, H, h_G, and C up to 12 DOF), all (the C tensor included), or a list of output names or of expression names. */
export type DevelopSelection = "none" | "default" | "all" | OutputName[] | string[];
/** Options of `reduce`; every key is optional, an unknown key is a `TypeError`. */
export interface ReduceOptions {
  /** Eliminate trigonometric identities (default true). */
  trig?: boolean;
  /** What to develop before reducing (default "default"). */
  develop?: DevelopSelection;
}
/** The output functions of generated code: P (inverse dynamics), H (inertia matrix), hG (gravity), n (Coriolis/centrifugal vector C q'), C (Christoffel matrix), h (nonlinear effects n + hG); closed chains also B (matrix of chain closure, -J^T), phi (closure residual), J (constraint Jacobian), Pc (closed-chain inverse dynamics: P and sigma); identification Y (regressor, P = Y theta), Yb (base regressor), exported when asked for; a symbolic model in internal parameters also theta (its parameters from the URDF frames', exported with it). */
export type OutputName = "P" | "H" | "hG" | "n" | "C" | "h" | "B" | "phi" | "J" | "Pc" | "Y" | "Yb" | "theta";
/** Options of `exportModel`; an unknown key is a `TypeError`. */
export interface ExportOptions {
  /** The functions to emit (default all; at least one). */
  outputs?: OutputName[];
  /** Write the code in base parameters, as for a model generated with `baseParams` (default false: the model's own parameters). */
  baseParams?: boolean;
}
/** The languages `exportModel` writes. */
export type Target = "latex" | "c" | "c-header" | "rust" | "js" | "ts" | "python" | "numpy" | "matlab";
/** Which form of an expression `Model.latex` writes. */
export type ExpressionForm = "developed" | "reduced";
/** Which calculating graph `Model.graphEquations` lists: phase 1 (Newton-Euler) or phase 4 (the reduced expressions). */
export type GraphForm = "newton_euler" | "reduced";
/** The kinds of model expressions: P_i, H_ij, C_ijk (coefficient of q'_j q'_k in P_i) and h_G,i. */
export type ExprKind = "P" | "H" | "C" | "hG" | "B";
/** One progress report: `done` of `total` units of the step `phase`. */
export interface Progress {
  /** The step: "recursive forms", an expression name while developing, "trig", "graph", or a phase of one development. */
  phase: string;
  /** Units of the step done so far. */
  done: number;
  /** Units of the step in all. */
  total: number;
}
/** Called with each progress report; returning `false` or throwing stops the work (the call then throws: the callback's exception, or an `Error` saying it was cancelled). */
export type ProgressCallback = (p: Progress) => boolean | void;
/** Operation counts of an expression or phase. */
export interface Counts {
  /** Addends of the sum. */
  addends: number;
  /** Multiplications (x^k costs k-1; factors of ±1 free). */
  mul: number;
  /** Additions and subtractions. */
  add: number;
  /** sin and cos evaluations. */
  trig: number;
}
/** Operation counts of a function. */
export interface OpCounts { mul: number; add: number; trig: number }
/** Numbers taken as exact by a tolerance (src/numeric.rs), by tolerance; exact zeros and equalities are not counted (`symdyn stats --json` writes frames_snapped, frames_rounded). */
export interface Approximations {
  /** Addends whose coefficient was non-zero rounding residue after like addends were united, dropped (CANCEL_TOL). */
  cancelled: number;
  /** Identity applications that took unequal coefficients as equal or opposite, and negligible split parts dropped (COEF_EQ_TOL). */
  equated: number;
  /** Compound-angle coefficients and offsets moved onto the grid (ANGLE_GRID). */
  gridded: number;
  /** Non-zero constants written into a calculating graph as 0, each time (ROUND_ZERO). */
  rounded: number;
  /** Angles taken as a multiple of pi/2 that are not one in f64 (--snap-angles / snapAngles, RIGHT_ANGLE_TOL). */
  snapped: number;
  /** Internal frames: near-parallel axes taken as parallel, near-zero normals as zero, rotation entries and positions within FRAME_ROUND of 0 or ±1 as those (FRAME_LINE_TOL, FRAME_ROUND). */
  framesSnapped: number;
  /** Internal frames: numbers changed by rounding to FRAME_DIGITS = 12 significant digits. */
  framesRounded: number;
}
/** Why an expression has no developed form: over the size budget, the work limit, a variable's degree, the model's total bound, the deadline (`deadlineMs`), cancelled, or another error. */
export type NotDevelopedReason = "budget" | "work" | "degree" | "bound" | "deadline" | "cancelled" | "error";
/** One expression of the model and its state. */
export interface ExprInfo {
  /** P1, H12, C123, hG2 (with more than 9 DOF the indices are separated: H1_12). */
  name: string;
  kind: ExprKind;
  /** The name as LaTeX: H_{12}, h_{G,2} (separated where `name` is: H_{1,12}). */
  latexName: string;
  /** developed (counts present), not developed (reason and message present) or pending (not tried yet). */
  status: "developed" | "not developed" | "pending";
  /** Counts of the fully developed form, when developed. */
  developed?: Counts;
  /** Counts after reduction, when developed and the model is reduced. */
  reduced?: Counts;
  reason?: NotDevelopedReason;
  /** The error that stopped its development. */
  message?: string;
}
/** Statistics of a model: the reduction phases, the Newton-Euler graph and each output's form in this model (of a reduced model, the form export writes; an unreduced model's export first develops h_G and H where their closed forms can compete). */
export interface Stats {
  /** Totals over the developed expressions per phase: fully developed; after reduce also trig identities, identical expressions, the reduced graph. */
  phases: { phase: "developed" | "trig" | "identical" | "graph"; label: string; counts: Counts }[];
  /** The Newton-Euler calculating graph of P (phase 1): operation nodes and their cost. */
  newtonEuler: { nodes: number; mul: number; add: number; trig: number };
  /** Per output function, the form export emits and the cost of both forms (closed only where its expressions are developed); "mixed": some entries from the closed form, the others from the recursion, at the cost `mixed`; inBaseParameters: the recursion is the model's in base parameters (a symbolic model computes them from its parameters first; the same function, fewer operations). */
  chosen: { output: OutputName; form: "closed" | "recursive" | "mixed"; closed?: OpCounts; recursive?: OpCounts; mixed?: OpCounts; inBaseParameters: boolean }[];
  /** Addends that cancelled while developing (each once, where it cancelled). */
  droppedAddends: number;
  /** Numbers taken as exact by a tolerance (the fields of `symdyn stats --json`'s approximations, camelCase). */
  approximations: Approximations;
  /** Trigonometric identities applied by reduce. */
  identities: number;
  /** Expressions equal (up to a constant factor) to an earlier one. */
  identicalExpressions: number;
  /** Expressions whose identities a limit stopped short of their fixed point (still exact, less reduced): "rounds", "angles" (the angle table is full) or "deadline". */
  reductionLimited: { name: string; limit: "rounds" | "angles" | "deadline" }[];
}
/** The model's quantities at one state: tau = M ddq + n + g, n = C dq; matrices row-major n*n. */
export interface EvalResult {
  /** The generalized forces P (inverse dynamics). */
  tau: Float64Array;
  /** The inertia matrix H, row-major n*n. */
  M: Float64Array;
  /** The gravity vector h_G. */
  g: Float64Array;
  /** The Coriolis/centrifugal vector n = C dq. */
  n: Float64Array;
  /** The Christoffel matrix C, row-major n*n. */
  C: Float64Array;
}
/** A closed chain at a completed state (`Model.eval` of a model with loops adds these to EvalResult). */
export interface ClosedEval {
  /** Driven joints, in DOF order. */
  active: string[];
  /** The completed state: passive q closed by Newton, passive dq and ddq from the constraints. */
  q: Float64Array; dq: Float64Array; ddq: Float64Array;
  /** The tree's inverse dynamics at that state (tau is the closed chain's P, zero at passive joints). */
  treeTau: Float64Array;
  /** B = -J^T, row-major DOF x constraint rows. */
  B: Float64Array;
  /** Constraint row names (loop.x, loop.u, loop.rx, ...). */
  constraintRows: string[];
  /** Reactions of chain closure. */
  sigma: Float64Array;
  /** Largest closure residual at the completed state. */
  residual: number;
}
/** The loops of a closed chain. */
export interface ClosureInfo {
  loops: { name: string; kind: "spherical" | "revolute" | "fixed"; link1: string; link2: string }[];
  rows: string[];
  /** Rows dropped as identically zero (planar loops). */
  dropped: string[];
  active: string[];
  passive: string[];
}
/** How phase 3 reduced one expression, step by step (addends as KaTeX-ready LaTeX). */
export interface Trace {
  name: string;
  steps: { identity: string; compared: [string, string]; also: string[]; produced: string[]; united: string[] }[];
  counts: { [identity: string]: number };
  developed_addends: number;
  reduced_addends: number;
  truncated: boolean;
  identities: number;
}
/** The base inertial parameters: combinations of the standard ones (10 per moving body) that P depends on. */
export interface BaseParameters {
  /** Numerical rank of the regressor stacked over 200 random states = the number of base parameters. */
  rank: number;
  /** Standard parameters, in order (XX1 ... M1, XX2 ...). */
  standard: string[];
  unidentifiable: string[];
  /** `ZZ2R = ZZ2 + 0.186451 M3 + ...`, with their terms and their values from the URDF; `source`: from the closed-form rules alone, or completed (or found) by the numerical rank. */
  base: { name: string; text: string; terms: [string, number][]; value: number; source: "rules" | "rank" }[];
  /** How they were found (the model's `grouping` option; the rules fall back to the rank where they do not apply). */
  grouping: "rules" | "rank";
}
/** One named equation of a calculating graph. */
export interface GraphEquation { name: string; latex: string }
/** The geometry of the robot, for drawing. */
export interface RobotTree {
  links: { name: string; visuals: { kind: "box" | "cylinder" | "sphere" | "mesh"; size: number[]; xyz: number[]; rpy: number[] }[] }[];
  joints: { name: string; kind: "revolute" | "continuous" | "prismatic" | "fixed"; parent: string; child: string;
            xyz: number[]; rpy: number[]; axis: number[]; dof: number | null }[];
}
/** A robot shipped inside the module. */
export interface BundledRobot { id: string; name: string; urdf: string }
"#;

// ---- JS operations that may run the caller's code --------------------------------------------------------
//
// A getter, a Proxy trap or an iterator can throw. An imported function that throws without `catch` unwinds
// through the Rust frames, skipping their destructors (borrows of a Model left taken, allocations and shadow
// stack leaked), so every operation on a caller's value that can run its code goes through one of these
// (`catch`: the exception comes back as an `Err` and is rethrown once Rust has returned), or through js-sys
// functions that are `catch` already (`Reflect::get`, `Function::call1`). typeof checks (`is_string`,
// `as_f64`, `is_object`, ...) and `ArrayBuffer.isView` run no code of the caller.

#[wasm_bindgen]
extern "C" {
    /// `Array.isArray` (throws for a revoked Proxy).
    #[wasm_bindgen(catch, js_namespace = Array, js_name = isArray)]
    fn js_is_array(v: &JsValue) -> Result<bool, JsValue>;
    /// `Array.from`: a plain array copied from an array (or Proxy of one), whose elements are then plain data.
    #[wasm_bindgen(catch, js_namespace = Array, js_name = from)]
    fn js_array_from(v: &JsValue) -> Result<Array, JsValue>;
    /// `Object.keys` (Proxy traps).
    #[wasm_bindgen(catch, js_namespace = Object, js_name = keys)]
    fn js_object_keys(v: &JsValue) -> Result<Array, JsValue>;
    /// `Float64Array.from` of a typed array (throws for BigInt arrays).
    #[wasm_bindgen(catch, js_namespace = Float64Array, js_name = from)]
    fn js_f64_from(v: &JsValue) -> Result<Float64Array, JsValue>;
}

// ---- errors and descriptions -------------------------------------------------------------------------------

fn type_error(msg: String) -> JsValue {
    js_sys::TypeError::new(&msg).into()
}

fn range_error(msg: String) -> JsValue {
    js_sys::RangeError::new(&msg).into()
}

fn error(msg: String) -> JsValue {
    js_sys::Error::new(&msg).into()
}

fn panic_hook() {
    console_error_panic_hook::set_once();
}

/// A failure of the model itself (URDF errors, limits), prefixed with the function.
fn core_err(func: &str) -> impl Fn(crate::Error) -> JsValue + '_ {
    move |e| error(format!("{func}: {e}"))
}

fn to_js<T: Serialize>(v: &T) -> Result<JsValue, JsValue> {
    v.serialize(&serde_wasm_bindgen::Serializer::new().serialize_maps_as_objects(true))
        .map_err(|e| error(format!("internal: cannot convert a result: {e}")))
}

fn number_text(n: f64) -> String {
    if n.is_nan() {
        "NaN".into()
    } else if n.is_infinite() {
        if n > 0.0 { "Infinity" } else { "-Infinity" }.into()
    } else {
        format!("{n}")
    }
}

/// What a value is, for messages ("the number 42", "a Buffer", "undefined"), without copying large strings.
fn describe(v: &JsValue) -> String {
    if v.is_undefined() {
        return "undefined".into();
    }
    if v.is_null() {
        return "null".into();
    }
    if v.is_string() {
        let s: &JsString = v.unchecked_ref();
        let n = s.length();
        if n <= 40 {
            return format!("the string {:?}", String::from(s));
        }
        return format!("a string of {n} characters");
    }
    if let Some(n) = v.as_f64() {
        return format!("the number {}", number_text(n));
    }
    if let Some(b) = v.as_bool() {
        return format!("the boolean {b}");
    }
    if v.is_function() {
        return "a function".into();
    }
    if v.is_bigint() {
        return "a bigint".into();
    }
    if v.is_symbol() {
        return "a symbol".into();
    }
    if js_is_array(v).unwrap_or(false) {
        return match Reflect::get(v, &"length".into())
            .ok()
            .and_then(|n| n.as_f64())
        {
            Some(n) => format!("an array of {} items", number_text(n)),
            None => "an array".into(),
        };
    }
    let ctor = Reflect::get(v, &"constructor".into())
        .ok()
        .and_then(|c| Reflect::get(&c, &"name".into()).ok())
        .and_then(|n| n.as_string())
        .unwrap_or_default();
    match ctor.as_str() {
        "" | "Object" => "an object".into(),
        c => {
            let vowel = c.chars().next().is_some_and(|x| "AEIOU".contains(x));
            format!("{} {c}", if vowel { "an" } else { "a" })
        }
    }
}

/// The closest of `valid` to `key` (case-insensitive edit distance at most 2), for "did you mean".
fn closest<'a>(key: &str, valid: &[&'a str]) -> Option<&'a str> {
    fn distance(a: &[char], b: &[char]) -> usize {
        let mut row: Vec<usize> = (0..=b.len()).collect();
        for (i, ca) in a.iter().enumerate() {
            let mut prev = row[0];
            row[0] = i + 1;
            for (j, cb) in b.iter().enumerate() {
                let cur = row[j + 1];
                row[j + 1] = (prev + usize::from(ca != cb)).min(row[j] + 1).min(cur + 1);
                prev = cur;
            }
        }
        row[b.len()]
    }
    let k: Vec<char> = key.to_lowercase().chars().collect();
    valid
        .iter()
        .map(|v| {
            (
                distance(&k, &v.to_lowercase().chars().collect::<Vec<_>>()),
                *v,
            )
        })
        .filter(|(d, _)| *d <= 2 && 2 * d < k.len())
        .min_by_key(|(d, _)| *d)
        .map(|(_, v)| v)
}

/// A name from the caller, shortened for a message.
fn short(s: &str) -> String {
    if s.chars().count() <= 40 {
        s.to_string()
    } else {
        format!("{}…", s.chars().take(40).collect::<String>())
    }
}

fn entries(n: usize) -> String {
    format!("{n} {}", if n == 1 { "entry" } else { "entries" })
}

fn quoted_list(items: &[&str]) -> String {
    items
        .iter()
        .map(|s| format!("\"{s}\""))
        .collect::<Vec<_>>()
        .join(", ")
}

// ---- argument checks ---------------------------------------------------------------------------------------

/// Longest name (expression, output, target, form) worth copying out of JS: longer ones are refused unread.
const MAX_NAME_CHARS: u32 = 64;

/// A short string argument, a name (`what` says what it should hold).
fn string_arg(func: &str, param: &str, v: &JsValue, what: &str) -> Result<String, JsValue> {
    if !v.is_string() {
        return Err(type_error(format!(
            "{func}: {param} must be a string ({what}), got {}",
            describe(v)
        )));
    }
    if v.unchecked_ref::<JsString>().length() > MAX_NAME_CHARS {
        return Err(range_error(format!(
            "{func}: {param} must be {what}, got {}",
            describe(v)
        )));
    }
    Ok(v.as_string().unwrap_or_default())
}

/// A string argument from a closed set.
fn choice_arg<'a>(
    func: &str,
    param: &str,
    v: &JsValue,
    valid: &[&'a str],
) -> Result<&'a str, JsValue> {
    let list = quoted_list(valid);
    if !v.is_string() {
        return Err(type_error(format!(
            "{func}: {param} must be one of {list}, got {}",
            describe(v)
        )));
    }
    let s = string_arg(func, param, v, &format!("one of {list}"))?;
    valid.iter().find(|x| **x == s).copied().ok_or_else(|| {
        let hint = closest(&s, valid)
            .map(|c| format!(" (did you mean \"{c}\"?)"))
            .unwrap_or_default();
        range_error(format!(
            "{func}: {param} must be one of {list}, got {}{hint}",
            describe(v)
        ))
    })
}

/// An options object: undefined or null (no options), or a plain object whose own keys are all in `valid`.
fn options_arg(func: &str, v: &JsValue, valid: &[&str]) -> Result<Option<Object>, JsValue> {
    if v.is_undefined() || v.is_null() {
        return Ok(None);
    }
    if !v.is_object() || js_is_array(v)? {
        return Err(type_error(format!(
            "{func}: options must be an object with the keys {}, got {}",
            valid.join(", "),
            describe(v)
        )));
    }
    let obj: Object = v.clone().unchecked_into();
    for key in js_object_keys(&obj)?.iter() {
        let k = short(&key.as_string().unwrap_or_default());
        if !valid.contains(&k.as_str()) {
            let hint = closest(&k, valid)
                .map(|c| format!("did you mean \"{c}\"? "))
                .unwrap_or_default();
            return Err(type_error(format!(
                "{func}: unknown option \"{k}\" ({hint}valid options: {})",
                valid.join(", ")
            )));
        }
    }
    Ok(Some(obj))
}

/// One option's value; `undefined` counts as absent.
fn option(obj: &Option<Object>, key: &str) -> Result<Option<JsValue>, JsValue> {
    let Some(o) = obj else {
        return Ok(None);
    };
    let v = Reflect::get(o, &key.into())?;
    Ok((!v.is_undefined()).then_some(v))
}

fn bool_option(func: &str, obj: &Option<Object>, key: &str) -> Result<Option<bool>, JsValue> {
    option(obj, key)?
        .map(|v| {
            v.as_bool().ok_or_else(|| {
                type_error(format!(
                    "{func}: options.{key} must be a boolean, got {}",
                    describe(&v)
                ))
            })
        })
        .transpose()
}

/// An option that names one of a few choices (`grouping`, `frames`): a string that `parse` knows.
fn name_option<T>(
    func: &str,
    obj: &Option<Object>,
    key: &str,
    choices: &str,
    parse: impl Fn(&str) -> Option<T>,
) -> Result<Option<T>, JsValue> {
    option(obj, key)?
        .map(|v| {
            v.as_string().and_then(|name| parse(&name)).ok_or_else(|| {
                type_error(format!(
                    "{func}: options.{key} must be {choices}, got {}",
                    describe(&v)
                ))
            })
        })
        .transpose()
}

/// Numbers from an array of numbers or a Float64Array / Float32Array, each finite.
fn numbers_arg(func: &str, param: &str, v: &JsValue) -> Result<Vec<f64>, JsValue> {
    let values: Vec<f64> = if ArrayBuffer::is_view(v) {
        js_f64_from(v)?.to_vec()
    } else if js_is_array(v)? {
        let a = js_array_from(v)?;
        let mut out = Vec::with_capacity(a.length() as usize);
        for (i, x) in a.iter().enumerate() {
            out.push(x.as_f64().ok_or_else(|| {
                type_error(format!(
                    "{func}: {param}[{i}] must be a number, got {}",
                    describe(&x)
                ))
            })?);
        }
        out
    } else {
        return Err(type_error(format!(
            "{func}: {param} must be a Float64Array or an array of numbers, got {}",
            describe(v)
        )));
    };
    if let Some(i) = values.iter().position(|x| !x.is_finite()) {
        return Err(range_error(format!(
            "{func}: {param}[{i}] must be a finite number, got {}",
            number_text(values[i])
        )));
    }
    Ok(values)
}

/// The progress callback of one call: reports go to it; it cancels by returning false or throwing, and its
/// exception is what the call then throws.
struct Progress {
    func: &'static str,
    f: Option<Function>,
    thrown: Option<JsValue>,
    stopped: bool,
}

impl Progress {
    fn new(func: &'static str, v: JsValue) -> Result<Progress, JsValue> {
        let f = if v.is_undefined() || v.is_null() {
            None
        } else {
            if !v.is_function() {
                return Err(type_error(format!(
                    "{func}: onProgress must be a function, got {}",
                    describe(&v)
                )));
            }
            Some(v.unchecked_into::<Function>())
        };
        Ok(Progress {
            func,
            f,
            thrown: None,
            stopped: false,
        })
    }

    fn report(&mut self, phase: &str, done: usize, total: usize) -> bool {
        if self.thrown.is_some() || self.stopped {
            return false;
        }
        let Some(f) = &self.f else {
            return true;
        };
        let o = Object::new();
        let _ = Reflect::set(&o, &"phase".into(), &phase.into());
        let _ = Reflect::set(&o, &"done".into(), &(done as f64).into());
        let _ = Reflect::set(&o, &"total".into(), &(total as f64).into());
        match f.call1(&JsValue::NULL, &o) {
            Ok(v) if v.as_bool() == Some(false) => {
                self.stopped = true;
                false
            }
            Ok(_) => true,
            Err(e) => {
                self.thrown = Some(e);
                false
            }
        }
    }

    /// The call's result: the callback's exception or the cancellation first, then the work's own result.
    fn finish<T>(self, r: crate::Result<T>) -> Result<T, JsValue> {
        if let Some(e) = self.thrown {
            return Err(e);
        }
        if self.stopped {
            return Err(error(format!(
                "{}: cancelled (onProgress returned false)",
                self.func
            )));
        }
        r.map_err(core_err(self.func))
    }
}

// ---- the API ------------------------------------------------------------------------------------------------

const GENERATE_KEYS: [&str; 11] = [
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
];
const REDUCE_KEYS: [&str; 2] = ["trig", "develop"];
const EXPORT_KEYS: [&str; 2] = ["outputs", "baseParams"];
const TARGETS: [&str; 9] = [
    "latex", "c", "c-header", "rust", "js", "ts", "python", "numpy", "matlab",
];
const MAX_ADDENDS_LIMIT: f64 = 1e9;

fn output_names() -> Vec<&'static str> {
    Output::ALL
        .iter()
        .chain(Output::CLOSURE.iter())
        .chain(Output::IDENTIFICATION.iter())
        .chain(Output::PARAMETERS.iter())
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
    if let Some(v) = option(o, "maxAddends")? {
        let n = v.as_f64().ok_or_else(|| {
            type_error(format!(
                "{F}: options.maxAddends must be a number (an integer from 1 to 1e9), got {}",
                describe(&v)
            ))
        })?;
        if !(n.fract() == 0.0 && (1.0..=MAX_ADDENDS_LIMIT).contains(&n)) {
            return Err(range_error(format!(
                "{F}: options.maxAddends must be an integer from 1 to 1e9, got {}",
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
/// @throws {RangeError} when an option is out of range (`maxAddends` not an integer from 1 to 1e9, `gravity` not 3 finite numbers).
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
        param_description = "symbolic, maxAddends, gravity, mimic, active, snapAngles, frames, internalParameters, baseParams, deadlineMs, grouping"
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
    let limit = crate::robot::urdf::MAX_URDF_BYTES;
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
                "{f}: options.develop[{i}] is \"{}\", which names no output ({}) and no expression of this {}-DOF model (P1, H12, C123, hG2{})",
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
            let m = export::prepared(&model.inner)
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

fn expr_info(m: &model::Model, kind: ExprKind, index: &[usize]) -> ExprInfo {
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
struct JsStats<'a> {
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
struct JsApproximations {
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
struct Chosen {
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

#[derive(Serialize)]
struct Equation {
    name: String,
    latex: String,
}

/// An expression name of the model, checked.
fn expression_arg(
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
            if n > 9 { "P1, H1_12, C1_2_3, hG2" } else { "P1, H12, C123, hG2" }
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
    /// in the order P, H, C, h_G, with its status: developed (with counts), not developed (with the reason) or
    /// pending.
    #[wasm_bindgen(unchecked_return_type = "ExprInfo[]")]
    pub fn expressions(&self) -> Result<JsValue, JsValue> {
        let m = &self.inner;
        let mut keys = m
            .selected(&Selection::Default)
            .map_err(core_err("Model.expressions"))?;
        for e in &m.expressions {
            if !keys.iter().any(|(k, ix)| *k == e.kind && *ix == e.index) {
                keys.push((e.kind, e.index.clone()));
            }
        }
        keys.sort_by(|a, b| {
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
        let r = m
            .develop_expression(&name, &mut |p, a, b| cb.report(p, a, b))
            .map(|_| ());
        cb.finish(r)?;
        if m.reduction.is_some() {
            if let Some(i) = m.developed_index(kind, &index) {
                if m.expressions[i].reduced.is_none() {
                    let p = m.expressions[i].developed.clone();
                    let limits = m.limits();
                    let (r, _) = crate::expr::trig::eliminate(&p, &mut m.symbols, &limits);
                    m.expressions[i].reduced = Some(r);
                }
            }
        }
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
    /// @throws {RangeError} when a vector's length is not the DOF (parameters: `parameterNames().length`) or an entry is not finite.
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
            if x.len() != n {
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
        set("tau", Float64Array::from(d.tau.as_slice()))?;
        set("M", flat(&d.m))?;
        set("g", Float64Array::from(d.g.as_slice()))?;
        set("n", Float64Array::from(d.n.as_slice()))?;
        set("C", flat(&d.c))?;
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
        to_js(&t)
    }

    /// The base inertial parameters (identification): their number is the numerical rank of the regressor,
    /// each a combination of standard parameters with its URDF value. The code of the regressor and base
    /// regressor comes from `exportModel(model, target, { outputs: ["Y", "Yb"] })`.
    #[wasm_bindgen(js_name = baseParameters, unchecked_return_type = "BaseParameters")]
    pub fn base_parameters(&self) -> Result<JsValue, JsValue> {
        const F: &str = "Model.baseParameters";
        let id = crate::identify::identify(&self.inner).map_err(core_err(F))?;
        let values = id.base_values(&id.values);
        let base: Vec<serde_json::Value> = id
            .base
            .iter()
            .zip(values)
            .map(|(b, v)| {
                serde_json::json!({
                    "name": b.name, "text": b.text, "value": v, "source": b.source,
                    "terms": b.terms.iter().map(|(j, k)| serde_json::json!([id.params[*j], k])).collect::<Vec<_>>(),
                })
            })
            .collect();
        to_js(&serde_json::json!({
            "rank": id.rank, "standard": id.params, "unidentifiable": id.unidentifiable, "base": base,
            "grouping": id.grouping,
        }))
    }

    /// The robot's links (with their visuals) and joints, for drawing.
    #[wasm_bindgen(unchecked_return_type = "RobotTree")]
    pub fn tree(&self) -> Result<JsValue, JsValue> {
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
