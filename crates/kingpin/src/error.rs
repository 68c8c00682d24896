//! The error of the chain: each library crate's error as it is, an I/O error with its path,
//! a bad value given by the caller, and the step or file it happened in.

use std::path::PathBuf;

/// What stops a run of the chain.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file could not be read or written.
    #[error("cannot {action} {path}")]
    Io {
        /// "read", "write", "create".
        action: &'static str,
        /// The file or folder.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// A value given by the caller (an option, an entry of a study file) that cannot be used.
    #[error("{0}")]
    Invalid(String),
    /// A property file.
    #[error(transparent)]
    Tir(#[from] kingpin_mf::TirError),
    /// A Magic Formula evaluation.
    #[error(transparent)]
    Eval(#[from] kingpin_mf::EvalError),
    /// Test data.
    #[error(transparent)]
    Data(#[from] kingpin_data::DataError),
    /// A selection of sweeps.
    #[error(transparent)]
    Selection(#[from] kingpin_data::segment::SelectionError),
    /// The staged fit.
    #[error(transparent)]
    Fit(#[from] kingpin_fit::staged::StagedError),
    /// The design of experiments.
    #[error(transparent)]
    Doe(#[from] kingpin_analysis::doe::DoeError),
    /// A tyre model.
    #[error(transparent)]
    Model(#[from] kingpin_tire::ModelError),
    /// The physical tyre.
    #[error(transparent)]
    Brush(#[from] kingpin_physics::brush::BrushError),
    /// A vehicle file or analysis.
    #[error(transparent)]
    Vehicle(#[from] kingpin_steer::schema::VehicleError),
    /// The suspension kinematics.
    #[error(transparent)]
    Kinematics(#[from] kingpin_steer::kinematics::KinematicsError),
    /// A report could not be written.
    #[error(transparent)]
    Report(#[from] kingpin_report::ReportError),
    /// JSON output.
    #[error(transparent)]
    Json(#[from] serde_json::Error),
    /// An error inside a named step or file.
    #[error("{context}")]
    Context {
        /// Where (a step, a file, a tyre).
        context: String,
        /// What.
        #[source]
        source: Box<Error>,
    },
}

/// The chain's result.
pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    /// A bad value, with its message.
    pub fn invalid(message: impl Into<String>) -> Error {
        Error::Invalid(message.into())
    }

    /// An I/O error on `path`.
    pub fn io(action: &'static str, path: impl Into<PathBuf>, source: std::io::Error) -> Error {
        Error::Io {
            action,
            path: path.into(),
            source,
        }
    }
}

/// Names the step or file an error happened in (the chain's `with_context`).
pub trait Context<T> {
    /// Wrap the error with `context`.
    fn context(self, context: impl Into<String>) -> Result<T>;
    /// Wrap the error with the context `f` makes (only on error).
    fn with_context<S: Into<String>>(self, f: impl FnOnce() -> S) -> Result<T>;
}

impl<T, E: Into<Error>> Context<T> for std::result::Result<T, E> {
    fn context(self, context: impl Into<String>) -> Result<T> {
        self.map_err(|e| Error::Context {
            context: context.into(),
            source: Box::new(e.into()),
        })
    }
    fn with_context<S: Into<String>>(self, f: impl FnOnce() -> S) -> Result<T> {
        self.map_err(|e| Error::Context {
            context: f().into(),
            source: Box::new(e.into()),
        })
    }
}

impl<T> Context<T> for Option<T> {
    fn context(self, context: impl Into<String>) -> Result<T> {
        self.ok_or_else(|| Error::Invalid(context.into()))
    }
    fn with_context<S: Into<String>>(self, f: impl FnOnce() -> S) -> Result<T> {
        self.ok_or_else(|| Error::Invalid(f().into()))
    }
}

/// Return an [`Error::Invalid`] with a formatted message.
macro_rules! bail {
    ($($t:tt)*) => {
        return Err($crate::Error::Invalid(format!($($t)*)))
    };
}
pub(crate) use bail;

#[cfg(test)]
mod tests {
    use super::*;

    /// The message with its causes, as the CLI prints it (anyhow's `{:#}`).
    fn chain(e: &dyn std::error::Error) -> String {
        let mut s = e.to_string();
        let mut src = e.source();
        while let Some(c) = src {
            s = format!("{s}: {c}");
            src = c.source();
        }
        s
    }

    #[test]
    fn context_names_the_step_and_keeps_the_cause() {
        let missing = std::path::Path::new("/no/such/dir/x.toml");
        let e = crate::files::read_text(missing)
            .context("step 1 (read) of study.toml")
            .expect_err("no file");
        let msg = chain(&e);
        assert!(
            msg.starts_with("step 1 (read) of study.toml: cannot read /no/such/dir/x.toml: "),
            "{msg}"
        );
        let e: Result<()> = None.context("no radius range");
        assert_eq!(chain(&e.expect_err("none")), "no radius range");
    }
}
