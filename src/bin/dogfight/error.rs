//! What a command can fail with: the core refusing an input, a file or stream that
//! cannot be read or written, or a plot that cannot be drawn. Each prints as one line.

use std::io;
use std::path::Path;

use smcts_dogfight::Error;

/// A command's failure.
#[derive(Debug)]
pub enum CliError {
    /// An input the core refuses (its message names the field and the rule).
    Core(Error),
    /// Reading or writing `what` failed.
    Io {
        /// The file or stream, as the user named it.
        what: String,
        /// The operating system's reason.
        error: io::Error,
    },
    /// A figure could not be drawn or written (the message is one line).
    Plot(String),
}

impl CliError {
    /// An I/O failure on `path`.
    pub fn io(path: &Path, error: io::Error) -> CliError {
        CliError::Io {
            what: path.display().to_string(),
            error,
        }
    }

    /// An I/O failure on standard output.
    pub fn stdout(error: io::Error) -> CliError {
        CliError::Io {
            what: "standard output".into(),
            error,
        }
    }

    /// True for a reader that went away (`dogfight ... | head`): not worth a message.
    pub fn is_broken_pipe(&self) -> bool {
        matches!(self, CliError::Io { error, .. } if error.kind() == io::ErrorKind::BrokenPipe)
    }
}

impl std::fmt::Display for CliError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CliError::Core(e) => write!(f, "{e}"),
            CliError::Io { what, error } => {
                // io::Error's Display is "No space left on device (os error 28)": the
                // reason without Rust's debug form.
                write!(f, "{what}: {error}")
            }
            CliError::Plot(m) => write!(f, "plot: {m}"),
        }
    }
}

impl From<Error> for CliError {
    fn from(e: Error) -> Self {
        CliError::Core(e)
    }
}

/// The result of a command.
pub type CliResult<T = ()> = Result<T, CliError>;
