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
    Solver(#[from] SolverError),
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

    /// An [`Error::Parse`]; a long field or input is cut to an [`excerpt`].
    pub fn parse(
        field: impl Into<String>,
        input: impl Into<String>,
        expected: impl Into<String>,
    ) -> Self {
        Error::Parse {
            field: excerpt(&field.into()),
            input: excerpt(&input.into()),
            expected: expected.into(),
        }
    }

    /// An [`Error::Decode`]; a long path or message (which may quote the input) is
    /// cut to an [`excerpt`].
    pub fn decode(path: impl Into<String>, message: impl Into<String>) -> Self {
        Error::Decode {
            path: excerpt(&path.into()),
            message: excerpt(&message.into()),
        }
    }

    /// An option key given more than once in one list (a tactic's or a game spec's
    /// options): refused everywhere, never resolved by order.
    pub fn repeated(field: impl Into<String>) -> Self {
        Error::Inconsistent {
            field: excerpt(&field.into()),
            rule: "given more than once (each option at most once)".into(),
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

/// Most characters of user text an error quotes: a 10 MB input gives a short
/// message, not a 10 MB one.
pub const EXCERPT_CHARS: usize = 120;

/// `text` as an error quotes it: whole when short, else its first
/// [`EXCERPT_CHARS`] characters and a note saying it was cut and how long it was.
pub fn excerpt(text: &str) -> String {
    match text.char_indices().nth(EXCERPT_CHARS) {
        None => text.to_string(),
        Some((end, _)) => format!(
            "{}... (cut: {} characters in all)",
            &text[..end],
            text.chars().count()
        ),
    }
}

/// Result alias used across the crate.
pub type Result<T, E = Error> = core::result::Result<T, E>;

/// An allowed interval of a number: the one statement of a rule that validation
/// checks and that the description given to JavaScript (`describe()`) shows, so a form
/// and the core can never disagree.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Range {
    /// Lower end.
    pub min: f64,
    /// Upper end.
    pub max: f64,
    /// The lower end itself is excluded.
    pub min_open: bool,
    /// The upper end itself is excluded.
    pub max_open: bool,
    /// Only whole numbers.
    pub integer: bool,
}

impl Range {
    /// `[min, max]`.
    pub const fn closed(min: f64, max: f64) -> Range {
        Range {
            min,
            max,
            min_open: false,
            max_open: false,
            integer: false,
        }
    }

    /// `(min, max]`.
    pub const fn open_closed(min: f64, max: f64) -> Range {
        Range {
            min_open: true,
            ..Range::closed(min, max)
        }
    }

    /// `[min, max)`.
    pub const fn closed_open(min: f64, max: f64) -> Range {
        Range {
            max_open: true,
            ..Range::closed(min, max)
        }
    }

    /// The integers in `[min, max]`.
    pub const fn integers(min: u64, max: u64) -> Range {
        Range {
            integer: true,
            ..Range::closed(min as f64, max as f64)
        }
    }

    /// The same interval with another lower end, open (`d_max > d_min`).
    pub const fn above(self, min: f64) -> Range {
        Range {
            min,
            min_open: true,
            ..self
        }
    }

    /// Is `value` allowed (finite, inside, whole if need be)?
    pub fn contains(&self, value: f64) -> bool {
        let lo = if self.min_open {
            value > self.min
        } else {
            value >= self.min
        };
        let hi = if self.max_open {
            value < self.max
        } else {
            value <= self.max
        };
        value.is_finite() && lo && hi && (!self.integer || value.fract() == 0.0)
    }

    /// The rule in words: `must be a finite number in [0.001, 10000]`.
    pub fn rule(&self) -> String {
        let (l, h) = (
            if self.min_open { "(" } else { "[" },
            if self.max_open { ")" } else { "]" },
        );
        let what = if self.integer {
            "an integer"
        } else {
            "a finite number"
        };
        format!(
            "must be {what} in {l}{}, {}{h}",
            fmt_num(self.min),
            fmt_num(self.max)
        )
    }

    /// `value` if allowed, else the error naming `field` and the rule. A subnormal
    /// number is refused even inside the interval: it is no physical quantity and
    /// turns lengths into infinities or zeros.
    pub fn check(&self, field: &str, value: f64) -> Result<f64> {
        if !self.contains(value) {
            return Err(Error::range(field, value, self.rule()));
        }
        if value.is_subnormal() {
            return Err(Error::range(
                field,
                value,
                format!(
                    "must be 0 or a normal number (at least {:e} in magnitude)",
                    f64::MIN_POSITIVE
                ),
            ));
        }
        Ok(value)
    }

    /// [`Range::check`] of an angle (`per_second`: an angular rate) in radians: the
    /// rule says the interval in radians and in degrees, rounded, with the value given
    /// in degrees, so a form in degrees and a caller in radians both read their units.
    pub fn check_angle(&self, field: &str, value: f64, per_second: bool) -> Result<f64> {
        if value.is_finite() && !self.contains(value) {
            let unit = if per_second { "°/s" } else { "°" };
            let rad = if per_second { "rad/s" } else { "rad" };
            let (l, h) = (
                if self.min_open { "(" } else { "[" },
                if self.max_open { ")" } else { "]" },
            );
            return Err(Error::range(
                field,
                value,
                format!(
                    "must be in {l}{}, {}{h} {rad}, that is {l}{}{unit}, {}{unit}{h} ({}{unit} given)",
                    fmt_num(self.min),
                    fmt_num(self.max),
                    degrees(self.min),
                    degrees(self.max),
                    degrees(value)
                ),
            ));
        }
        self.check(field, value)
    }

    /// [`Range::check`] of an integer field.
    pub fn check_int(&self, field: &str, value: u64) -> Result<u64> {
        self.check(field, value as f64).map(|_| value)
    }
}

/// Radians in degrees as people read them: at most two decimals, none when whole
/// (0.4014 rad is "23", 10000 rad/s "572957.8").
fn degrees(rad: f64) -> String {
    let d = rad.to_degrees();
    let r = (d * 100.0).round() / 100.0;
    if r == 0.0 { "0".into() } else { format!("{r}") }
}

fn fmt_num(x: f64) -> String {
    // Show pi-multiples and friends briefly; the exact digits are not the point here.
    if (x - core::f64::consts::PI).abs() < 1e-15 {
        "pi".into()
    } else if (x - core::f64::consts::FRAC_PI_2).abs() < 1e-15 {
        "pi/2".into()
    } else {
        format!("{x}")
    }
}

/// Which non-finite number an entry holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NonFinite {
    /// Not a number.
    NaN,
    /// Positive infinity.
    PosInfinity,
    /// Negative infinity.
    NegInfinity,
}

impl NonFinite {
    pub(crate) fn of(x: f64) -> NonFinite {
        if x.is_nan() {
            NonFinite::NaN
        } else if x > 0.0 {
            NonFinite::PosInfinity
        } else {
            NonFinite::NegInfinity
        }
    }
}

impl core::fmt::Display for NonFinite {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(match self {
            NonFinite::NaN => "NaN",
            NonFinite::PosInfinity => "+infinity",
            NonFinite::NegInfinity => "-infinity",
        })
    }
}

/// Why a matrix cannot be solved.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SolverError {
    /// No rows or no columns.
    #[error("matrix is empty ({rows} rows x {cols} columns): it needs at least 1 row and 1 column")]
    Empty {
        /// Rows given.
        rows: usize,
        /// Columns given.
        cols: usize,
    },
    /// More rows than the solver's `MAX_ACTIONS` (9).
    #[error("matrix has {0} rows: 1 to 9 are allowed")]
    TooManyRows(usize),
    /// More columns than the solver's `MAX_ACTIONS` (9).
    #[error("matrix has {0} columns: 1 to 9 are allowed")]
    TooManyCols(usize),
    /// Nested rows of different lengths.
    #[error(
        "matrix row {row} has {len} entries, row 0 has {expected}: rows must have the same length"
    )]
    RaggedRow {
        /// Index of the first row whose length differs from row 0's.
        row: usize,
        /// Its length.
        len: usize,
        /// Length of row 0.
        expected: usize,
    },
    /// A row-major slice whose length is not `rows * cols`.
    #[error(
        "matrix slice has {len} entries, but {rows} rows x {cols} columns needs {expected}: the slice length must be rows * cols"
    )]
    LengthMismatch {
        /// Length of the slice given.
        len: usize,
        /// Rows given.
        rows: usize,
        /// Columns given.
        cols: usize,
        /// `rows * cols`.
        expected: usize,
    },
    /// An entry that is NaN or infinite.
    #[error("matrix entry [{row}][{col}] is {kind}: every entry must be a finite number")]
    NotFinite {
        /// Row of the first offending entry (row-major order).
        row: usize,
        /// Its column.
        col: usize,
        /// What it holds.
        kind: NonFinite,
    },
}
