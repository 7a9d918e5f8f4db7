//! The crate's error type: every rejected input names the field and the rule it broke.

use thiserror::Error;

/// Everything that can go wrong when building or running an engagement from user input.
///
/// No input reachable from the CLI or from JavaScript panics: it ends up here, with a
/// message that names the field and the allowed range, so that a user can fix it.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// A number outside its allowed range (or NaN / infinite).
    #[error("{field} = {shown} is not allowed: {rule}", shown = short_number(*.value))]
    OutOfRange {
        /// Dotted path of the offending field, e.g. `aircraft1.speed`.
        field: String,
        /// The value given.
        value: f64,
        /// The rule, e.g. `must be a finite number > 0`.
        rule: String,
    },
    /// Two fields that must agree do not (e.g. the aircraft's time steps).
    #[error("{field} is not allowed: {rule}")]
    Inconsistent {
        /// Dotted path of the offending field.
        field: String,
        /// What it must agree with.
        rule: String,
    },
    /// Text that does not parse (a maneuver letter, a tactic name, a number list).
    #[error("{field}: cannot read {input:?}: {expected}")]
    Parse {
        /// What was being read.
        field: String,
        /// The text given.
        input: String,
        /// What was expected instead.
        expected: String,
    },
    /// A configuration (JSON from JS or a file) that does not decode: the path of the
    /// offending field and what is wrong with it.
    #[error("{path}: {message}")]
    Decode {
        /// Dotted path, e.g. `config.rules.check`.
        path: String,
        /// What is wrong, e.g. "unknown variant `sometimes`, expected `substep` or `decision`".
        message: String,
    },
    /// A matrix game that the solver refuses.
    #[error(transparent)]
    Solver(#[from] crate::solver::SolverError),
}

impl Error {
    /// An [`Error::OutOfRange`].
    pub fn range(field: impl Into<String>, value: f64, rule: impl Into<String>) -> Self {
        Error::OutOfRange {
            field: field.into(),
            value,
            rule: rule.into(),
        }
    }

    /// An [`Error::Parse`].
    pub fn parse(
        field: impl Into<String>,
        input: impl Into<String>,
        expected: impl Into<String>,
    ) -> Self {
        Error::Parse {
            field: field.into(),
            input: input.into(),
            expected: expected.into(),
        }
    }

    /// The same error with `prefix.` put in front of its field, so that nested
    /// validation can report `aircraft2.roll_rate` rather than `roll_rate`.
    pub fn within(self, prefix: &str) -> Self {
        let join = |f: String| format!("{prefix}.{f}");
        match self {
            Error::OutOfRange { field, value, rule } => Error::OutOfRange {
                field: join(field),
                value,
                rule,
            },
            Error::Inconsistent { field, rule } => Error::Inconsistent {
                field: join(field),
                rule,
            },
            Error::Parse {
                field,
                input,
                expected,
            } => Error::Parse {
                field: join(field),
                input,
                expected,
            },
            other => other,
        }
    }
}

impl Error {
    /// The same error about `field` instead (for a value the user spelled differently
    /// from the field that holds it: `time-ms` for `budget.time_ms`).
    pub fn with_field(self, field: &str) -> Self {
        match self {
            Error::OutOfRange { value, rule, .. } => Error::OutOfRange {
                field: field.into(),
                value,
                rule,
            },
            Error::Inconsistent { rule, .. } => Error::Inconsistent {
                field: field.into(),
                rule,
            },
            Error::Parse {
                input, expected, ..
            } => Error::Parse {
                field: field.into(),
                input,
                expected,
            },
            Error::Decode { message, .. } => Error::Decode {
                path: field.into(),
                message,
            },
            other => other,
        }
    }
}

/// A number as a user would write it: plain digits for ordinary magnitudes, else
/// exponent form (`5e-324`, not 324 digits).
pub fn short_number(x: f64) -> String {
    let a = x.abs();
    if a != 0.0 && a.is_finite() && !(1e-4..1e16).contains(&a) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// Result alias used across the crate.
pub type Result<T, E = Error> = core::result::Result<T, E>;

/// Checks that `value` is finite and in `lo < value` (open) or `lo <= value` (closed)
/// and likewise at the top; the rule text is written from the bounds.
pub(crate) fn check_range(field: &str, value: f64, lo: Bound, hi: Bound) -> Result<f64> {
    let ok_lo = match lo {
        Bound::Open(b) => value > b,
        Bound::Closed(b) => value >= b,
    };
    let ok_hi = match hi {
        Bound::Open(b) => value < b,
        Bound::Closed(b) => value <= b,
    };
    if value.is_finite() && ok_lo && ok_hi {
        if value.is_subnormal() {
            // Far below any physical scale, and a divisor or factor that turns lengths
            // into infinities or zeros: refused whatever the interval.
            return Err(Error::range(
                field,
                value,
                format!(
                    "must be 0 or a normal number (at least {:e} in magnitude)",
                    f64::MIN_POSITIVE
                ),
            ));
        }
        return Ok(value);
    }
    Err(Error::range(
        field,
        value,
        format!("must be a finite number in {}", interval(lo, hi)),
    ))
}

fn interval(lo: Bound, hi: Bound) -> String {
    let (l, a) = match lo {
        Bound::Open(b) => ("(", b),
        Bound::Closed(b) => ("[", b),
    };
    let (h, b) = match hi {
        Bound::Open(b) => (")", b),
        Bound::Closed(b) => ("]", b),
    };
    format!("{l}{}, {}{h}", fmt_num(a), fmt_num(b))
}

fn fmt_num(x: f64) -> String {
    // Show pi-multiples and friends briefly; the exact digits are not the point here.
    if (x - core::f64::consts::PI).abs() < 1e-15 {
        "pi".into()
    } else {
        format!("{x}")
    }
}

/// One end of an allowed interval.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Bound {
    Open(f64),
    Closed(f64),
}
