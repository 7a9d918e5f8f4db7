//! The errors every binding throws: the core's errors as `DogfightError`s, whose
//! `path` is the field as JS spells it.

use super::*;

#[wasm_bindgen(inline_js = "export class DogfightError extends Error {
  constructor(message, path, rule) {
    super(message);
    this.name = 'DogfightError';
    this.path = path;
    this.rule = rule;
  }
}")]
extern "C" {
    /// What every refused input throws: an `Error` with `path` (the field as JS spells
    /// it, `aircraft1.rollRate`, `rules.winSet.dMax`; empty for an input as a whole),
    /// `rule` (what the value must be) and `message` (both in a sentence).
    #[wasm_bindgen(extends = js_sys::Error)]
    type DogfightError;

    #[wasm_bindgen(constructor)]
    fn new(message: &str, path: &str, rule: &str) -> DogfightError;
}

/// True when `error` is a [`DogfightError`], an input the engine refused (rather than
/// a bug or a broken instance).
#[wasm_bindgen(js_name = isDogfightError, unchecked_return_type = "error is DogfightError")]
pub fn is_dogfight_error(error: JsValue) -> bool {
    error.is_instance_of::<DogfightError>()
}

/// The names a function gives its arguments, which decoders put in front of paths
/// (`config.rules.check`): a path is reported within its argument.
pub(super) const ARGUMENTS: [&str; 13] = [
    "config",
    "study",
    "tactic",
    "options",
    "matrix",
    "report",
    "reports",
    "other",
    "line",
    "results",
    "limits",
    "path",
    "attributes",
];

/// A core field path as JS spells it: each `snake_case` segment in camelCase, within
/// its argument (`config.aircraft1.roll_rate` is `aircraft1.rollRate`). Tactic keys
/// (`p1.time-ms`) keep the spelling of the tactic strings they come from.
pub(super) fn js_path(path: &str) -> String {
    let inner = ARGUMENTS
        .iter()
        .find_map(|a| path.strip_prefix(a).and_then(|r| r.strip_prefix('.')))
        .unwrap_or(path);
    crate::boundary::describe::camel_case(inner, &['_'])
}

/// The thrown error of a core error, its path in JS spelling.
pub(super) fn js_err(e: impl Into<crate::error::Error>) -> JsValue {
    use crate::error::Error as E;
    use crate::error::short_number;
    let (path, rule, message) = match e.into() {
        E::OutOfRange { field, value, rule } => {
            let path = js_path(&field);
            let message = format!("{path} = {} is not allowed: {rule}", short_number(value));
            (path, rule, message)
        }
        E::Inconsistent { field, rule } => {
            let path = js_path(&field);
            let message = format!("{path} is not allowed: {rule}");
            (path, rule, message)
        }
        E::Parse {
            field,
            input,
            expected,
        } => {
            let path = js_path(&field);
            let message = format!("{path}: cannot read {input:?}: {expected}");
            (path, expected, message)
        }
        E::Decode { path, message } => {
            let path = js_path(&path);
            let text = if path.is_empty() {
                message.clone()
            } else {
                format!("{path}: {message}")
            };
            (path, message, text)
        }
        E::Solver(e) => ("matrix".to_string(), e.to_string(), format!("matrix: {e}")),
    };
    DogfightError::new(&message, &path, &rule).into()
}

/// A refused argument: `path` and the `rule` it breaks (message `path: rule`).
pub(super) fn fail(path: &str, rule: &str) -> JsValue {
    DogfightError::new(&format!("{path}: {rule}"), path, rule).into()
}

/// A refused value: message `path = value is not allowed: rule`.
pub(super) fn fail_value(path: &str, value: impl core::fmt::Display, rule: &str) -> JsValue {
    DogfightError::new(
        &format!("{path} = {value} is not allowed: {rule}"),
        path,
        rule,
    )
    .into()
}
