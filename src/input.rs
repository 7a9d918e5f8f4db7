//! Reading inputs: JSON text into any type, with errors that name the field, and the one
//! range of seeds. Below every layer that reads a configuration (game specs, studies,
//! the boundary to JavaScript), so none of them has to reach up for it.

use serde::de::DeserializeOwned;

use crate::error::{Error, Range, Result};

/// Decodes `json` into `T`; errors carry the path below `field`.
pub fn decode<T: DeserializeOwned>(field: &str, json: &str) -> Result<T> {
    let mut de = serde_json::Deserializer::from_str(json);
    let value = serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.inner();
        // The position is in a JSON text the caller may never have written (a JS value
        // stringified): the path says where, the position goes.
        let full = inner.to_string();
        let at = format!(" at line {} column {}", inner.line(), inner.column());
        let message = full.strip_suffix(&at).unwrap_or(&full);
        let message = if message.starts_with("invalid type: null, expected f64") {
            // JSON has no NaN or Infinity: JSON.stringify writes them as null.
            "must be a finite number, not null (a NaN or an Infinity arrives as null)".to_string()
        } else {
            message.to_string()
        };
        Error::decode(
            match path.as_str() {
                "." => field.to_string(),
                p if p.starts_with('[') => format!("{field}{p}"),
                p => format!("{field}.{p}"),
            },
            message,
        )
    })?;
    // Whatever follows the value (`[[1]]garbage`, `[[1]],x=1`) is refused, not ignored.
    de.end()
        .map_err(|e| Error::decode(field, format!("{e}: nothing may follow the value")))?;
    Ok(value)
}

/// The largest seed: `2^53 - 1`, the largest integer a JS number holds exactly.
pub const MAX_SEED: u64 = (1 << 53) - 1;

/// Allowed seeds (and other integers given as JS numbers): whole, in `[0, 2^53 - 1]`,
/// where JS numbers are exact. The one range of every seed, the CLI's flags and the
/// page's `checkSeed` alike, so that any run can be replayed in the browser.
pub const SEED: Range = Range::integers(0, MAX_SEED);

/// An integer given as a JS number: finite, whole, in `[0, 2^53 - 1]`.
pub fn whole_number(field: &str, x: f64) -> Result<u64> {
    SEED.check(field, x).map(|x| x as u64)
}
