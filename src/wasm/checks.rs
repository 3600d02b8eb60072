//! Argument checks, errors and descriptions of JS values: every value a caller passes is checked here, type
//! first, then value, before anything reaches the model.

use js_sys::{Array, ArrayBuffer, Float64Array, Function, JsString, Object, Reflect};
use serde::Serialize;
use wasm_bindgen::prelude::*;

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
    pub(super) fn js_is_array(v: &JsValue) -> Result<bool, JsValue>;
    /// `Array.from`: a plain array copied from an array (or Proxy of one), whose elements are then plain data.
    #[wasm_bindgen(catch, js_namespace = Array, js_name = from)]
    pub(super) fn js_array_from(v: &JsValue) -> Result<Array, JsValue>;
    /// `Object.keys` (Proxy traps).
    #[wasm_bindgen(catch, js_namespace = Object, js_name = keys)]
    pub(super) fn js_object_keys(v: &JsValue) -> Result<Array, JsValue>;
    /// `Float64Array.from` of a typed array (throws for BigInt arrays).
    #[wasm_bindgen(catch, js_namespace = Float64Array, js_name = from)]
    pub(super) fn js_f64_from(v: &JsValue) -> Result<Float64Array, JsValue>;
}

// ---- errors and descriptions -------------------------------------------------------------------------------

pub(super) fn type_error(msg: String) -> JsValue {
    js_sys::TypeError::new(&msg).into()
}

pub(super) fn range_error(msg: String) -> JsValue {
    js_sys::RangeError::new(&msg).into()
}

pub(super) fn error(msg: String) -> JsValue {
    js_sys::Error::new(&msg).into()
}

pub(super) fn panic_hook() {
    console_error_panic_hook::set_once();
}

/// A failure of the model itself (URDF errors, limits), prefixed with the function.
pub(super) fn core_err(func: &str) -> impl Fn(crate::Error) -> JsValue + '_ {
    // the core's own messages may already start with the function's name
    move |e| {
        let msg = e.to_string();
        // the CLI's name for exportModel
        let msg = match msg.strip_prefix("export: ") {
            Some(rest) if func == "exportModel" => rest.to_owned(),
            _ => msg,
        };
        if msg.starts_with(&format!("{func}: ")) {
            error(msg)
        } else {
            error(format!("{func}: {msg}"))
        }
    }
}

pub(super) fn to_js<T: Serialize>(v: &T) -> Result<JsValue, JsValue> {
    v.serialize(&serde_wasm_bindgen::Serializer::new().serialize_maps_as_objects(true))
        .map_err(|e| error(format!("internal: cannot convert a result: {e}")))
}

/// Sets `key` of the object `o` to a `Float64Array` of `v`: the JS API gives every list of numbers (vectors, flat
/// row-major matrices) as one, where serde would give an `Array`.
pub(super) fn set_numbers(o: &JsValue, key: &str, v: &[f64]) -> Result<(), JsValue> {
    js_sys::Reflect::set(o, &key.into(), &js_sys::Float64Array::from(v).into()).map(|_| ())
}

/// `to_js` with `None` as `null` (where the types declare `T | null`, not an optional key).
pub(super) fn to_js_nulls<T: Serialize>(v: &T) -> Result<JsValue, JsValue> {
    let s = serde_wasm_bindgen::Serializer::new()
        .serialize_maps_as_objects(true)
        .serialize_missing_as_null(true);
    v.serialize(&s)
        .map_err(|e| error(format!("internal: cannot convert a result: {e}")))
}

pub(super) fn number_text(n: f64) -> String {
    if n.is_nan() {
        "NaN".into()
    } else if n.is_infinite() {
        if n > 0.0 { "Infinity" } else { "-Infinity" }.into()
    } else {
        format!("{n}")
    }
}

/// What a value is, for messages ("the number 42", "a Buffer", "undefined"), without copying large strings.
pub(super) fn describe(v: &JsValue) -> String {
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
pub(super) fn closest<'a>(key: &str, valid: &[&'a str]) -> Option<&'a str> {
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
    // ASCII case: the valid names are ASCII, and Unicode's case tables would add their size to the module
    let k: Vec<char> = key.to_ascii_lowercase().chars().collect();
    valid
        .iter()
        .map(|v| {
            (
                distance(&k, &v.to_ascii_lowercase().chars().collect::<Vec<_>>()),
                *v,
            )
        })
        .filter(|(d, _)| *d <= 2 && 2 * d < k.len())
        .min_by_key(|(d, _)| *d)
        .map(|(_, v)| v)
}

/// A name from the caller, shortened for a message.
pub(super) fn short(s: &str) -> String {
    if s.chars().count() <= 40 {
        s.to_string()
    } else {
        format!("{}…", s.chars().take(40).collect::<String>())
    }
}

pub(super) fn entries(n: usize) -> String {
    format!("{n} {}", if n == 1 { "entry" } else { "entries" })
}

pub(super) fn quoted_list(items: &[&str]) -> String {
    items
        .iter()
        .map(|s| format!("\"{s}\""))
        .collect::<Vec<_>>()
        .join(", ")
}

// ---- argument checks ---------------------------------------------------------------------------------------

/// Longest name (expression, output, target, form) worth copying out of JS: longer ones are refused unread.
pub(super) const MAX_NAME_CHARS: u32 = 64;

/// A short string argument, a name (`what` says what it should hold).
pub(super) fn string_arg(
    func: &str,
    param: &str,
    v: &JsValue,
    what: &str,
) -> Result<String, JsValue> {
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
pub(super) fn choice_arg<'a>(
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
pub(super) fn options_arg(
    func: &str,
    v: &JsValue,
    valid: &[&str],
) -> Result<Option<Object>, JsValue> {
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
pub(super) fn option(obj: &Option<Object>, key: &str) -> Result<Option<JsValue>, JsValue> {
    let Some(o) = obj else {
        return Ok(None);
    };
    let v = Reflect::get(o, &key.into())?;
    Ok((!v.is_undefined()).then_some(v))
}

pub(super) fn bool_option(
    func: &str,
    obj: &Option<Object>,
    key: &str,
) -> Result<Option<bool>, JsValue> {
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
pub(super) fn name_option<T>(
    func: &str,
    obj: &Option<Object>,
    key: &str,
    choices: &str,
    parse: impl Fn(&str) -> Option<T>,
) -> Result<Option<T>, JsValue> {
    option(obj, key)?
        .map(|v| {
            let Some(name) = v.as_string() else {
                return Err(type_error(format!(
                    "{func}: options.{key} must be a string ({choices}), got {}",
                    describe(&v)
                )));
            };
            parse(&name).ok_or_else(|| {
                range_error(format!(
                    "{func}: options.{key} must be {choices}, got {}",
                    describe(&v)
                ))
            })
        })
        .transpose()
}

/// Whether a typed array or DataView is a Float64Array (of this realm, or of a subclass): its prototype chain,
/// walked with `Reflect.getPrototypeOf`, which runs no code of the caller's on a view.
fn is_float64_view(v: &JsValue) -> Result<bool, JsValue> {
    let target: JsValue = Reflect::get_prototype_of(&Float64Array::new_with_length(0))?.into();
    let mut p = v.clone();
    for _ in 0..16 {
        let next: JsValue = Reflect::get_prototype_of(&p)?.into();
        if next.is_null() || next.is_undefined() {
            return Ok(false);
        }
        if next == target {
            return Ok(true);
        }
        p = next;
    }
    Ok(false)
}

/// Numbers from an array of numbers or a Float64Array, each finite. Other typed arrays are refused: a
/// Float32Array has already lost the precision the model computes with.
pub(super) fn numbers_arg(func: &str, param: &str, v: &JsValue) -> Result<Vec<f64>, JsValue> {
    let values: Vec<f64> = if ArrayBuffer::is_view(v) {
        if !is_float64_view(v)? {
            let what = describe(v);
            let hint = if what == "a Float32Array" {
                " (single precision: pass a Float64Array or an array)"
            } else {
                ""
            };
            return Err(type_error(format!(
                "{func}: {param} must be a Float64Array or an array of numbers, got {what}{hint}"
            )));
        }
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
pub(super) struct Progress {
    func: &'static str,
    f: Option<Function>,
    thrown: Option<JsValue>,
    stopped: bool,
}

impl Progress {
    pub(super) fn new(func: &'static str, v: JsValue) -> Result<Progress, JsValue> {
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

    pub(super) fn report(&mut self, phase: &str, done: usize, total: usize) -> bool {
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
    pub(super) fn finish<T>(self, r: crate::Result<T>) -> Result<T, JsValue> {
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
