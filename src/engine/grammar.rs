//! The one grammar of named specs, `name` or `name:key=value,key=value,...`: tactics
//! (`smcts-m:policy=rm,iterations=500`) and game specs (`oshi-zumo:coins=10`) both read
//! through [`Spec::parse`], so they follow one set of rules:
//!
//! * the name is what comes before the first `:`, trimmed;
//! * options are separated by `,`; each key and value is trimmed and empty parts are
//!   skipped (a trailing comma is harmless);
//! * a **bare key** (no `=`) is a flag set to true: `smcts-m:reuse` is
//!   `smcts-m:reuse=true` (a key that is not a flag then refuses the value `true`);
//! * a **repeated key** is refused, in any spelling: the caller's canonical form of a
//!   key (case, `_` for `-`, aliases) decides what is the same key.
//!
//! A spec whose options are not `key=value` (`matrix:[[0,1],[1,0]]`) reads its text
//! after the `:` itself ([`Spec::split`]).

use crate::error::{Error, Result};

/// The value a bare key stands for.
pub const BARE: &str = "true";

/// One `key=value` of a spec.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Pair<'a> {
    /// The key as written (trimmed), for messages.
    pub key: &'a str,
    /// The key in the caller's canonical form.
    pub canonical: String,
    /// The value (trimmed), [`BARE`] for a bare key.
    pub value: &'a str,
}

/// A parsed spec.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Spec<'a> {
    /// The name, trimmed (as written: matching it is the caller's).
    pub name: &'a str,
    /// The options, in the order written.
    pub options: Vec<Pair<'a>>,
}

impl<'a> Spec<'a> {
    /// The name and, after a `:`, the rest as written.
    pub fn split(text: &'a str) -> (&'a str, Option<&'a str>) {
        match text.trim().split_once(':') {
            Some((name, rest)) => (name.trim(), Some(rest)),
            None => (text.trim(), None),
        }
    }

    /// `text` read by the rules above; `canonical` gives a key's canonical form and
    /// `field` prefixes the key of a repeat error (`game.` gives `game.coins`).
    ///
    /// # Errors
    ///
    /// A key given twice.
    pub fn parse(text: &'a str, field: &str, canonical: impl Fn(&str) -> String) -> Result<Self> {
        let (name, rest) = Spec::split(text);
        Ok(Spec {
            name,
            options: options(rest.unwrap_or(""), field, canonical)?,
        })
    }

    /// The value of the key whose canonical form is `key`, if given.
    pub fn get(&self, key: &str) -> Option<&'a str> {
        self.options
            .iter()
            .find(|p| p.canonical == key)
            .map(|p| p.value)
    }
}

/// The `key=value` list after a spec's `:`, by the rules of [`Spec::parse`].
///
/// # Errors
///
/// A key given twice (the error names it as written, after `field`).
pub fn options<'a>(
    list: &'a str,
    field: &str,
    canonical: impl Fn(&str) -> String,
) -> Result<Vec<Pair<'a>>> {
    let mut out: Vec<Pair<'a>> = Vec::new();
    for part in list.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let (key, value) = match part.split_once('=') {
            Some((k, v)) => (k.trim(), v.trim()),
            None => (part, BARE),
        };
        let canonical = canonical(key);
        if out.iter().any(|p| p.canonical == canonical) {
            return Err(Error::repeated(format!("{field}{key}")));
        }
        out.push(Pair {
            key,
            canonical,
            value,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lower(k: &str) -> String {
        k.to_ascii_lowercase()
    }

    #[test]
    fn names_options_bare_keys_and_repeats() {
        let s = Spec::parse(" oshi-zumo : Coins = 10 , ,size=3,", "game.", lower).unwrap();
        assert_eq!(s.name, "oshi-zumo");
        assert_eq!(s.get("coins"), Some("10"));
        assert_eq!(s.options[0].key, "Coins");
        assert_eq!(s.get("size"), Some("3"));
        assert_eq!(
            Spec::parse("smcts:reuse", "", lower).unwrap().get("reuse"),
            Some(BARE)
        );
        assert_eq!(Spec::parse("brps", "", lower).unwrap().options, vec![]);
        let e = Spec::parse("g:coins=1,COINS=2", "game.", lower).unwrap_err();
        assert!(e.to_string().contains("game.COINS"), "{e}");
        assert_eq!(Spec::split("matrix:[[0,1]]"), ("matrix", Some("[[0,1]]")));
    }
}
