//! Typed errors of the library. Each variant carries the values that were wrong and, where
//! there is one, the valid range.

use thiserror::Error;

#[derive(Debug, Error, Clone, PartialEq)]
pub enum AmblerError {
    #[error("unknown model '{name}'{}; the built-in models are: {known}", did_you_mean(.name, .known))]
    UnknownModel { name: String, known: String },
    #[error("model '{model}' has no parameter '{name}'{}; its parameters are: {valid}", did_you_mean(.name, .valid))]
    UnknownParameter { model: String, name: String, valid: String },
    #[error("'{text}' is not NAME=VALUE")]
    BadAssignment { text: String },
    #[error("parameter '{name}': '{value}' is not a number{hint}")]
    BadNumber { name: String, value: String, hint: String },
    #[error("parameter '{name}' = {} is outside its valid range {range}", crate::io::shortest(*.value))]
    OutOfRange { name: String, value: f64, range: String },
    #[error("parameter '{name}' is not an angle, so '{value}' cannot carry a unit suffix")]
    NotAnAngle { name: String, value: String },
    #[error("parameter '{name}' must be a whole number, got {}", crate::io::shortest(*.value))]
    NotAnInteger { name: String, value: f64 },
    #[error(
        "parameter '{name}' = {} is subnormal (nonzero but below {}, where floating point loses precision); use 0 or a value of at least that size",
        crate::io::shortest(*.value), crate::io::shortest(f64::MIN_POSITIVE)
    )]
    Subnormal { name: String, value: f64 },
    #[error("inconsistent parameters: l = {l} must equal a + b = {a} + {b} = {}", .a + .b)]
    LegLengthMismatch { l: f64, a: f64, b: f64 },
    #[error(
        "inconsistent parameters: {first} = {first_value} and {second} = {second_value} are both non-zero: give {choice}, not both"
    )]
    ExclusiveParameters { first: String, first_value: f64, second: String, second_value: f64, choice: String },
    #[error("inconsistent parameters: {name} = {value}: model '{model}' takes no {what}; set it to 0")]
    ActuatorNotTaken { model: String, name: String, value: f64, what: String },
    #[error(
        "inconsistent parameters: the range {from} to {to} of '{param}' is empty: give two different values"
    )]
    EmptyRange { param: String, from: f64, to: f64 },
    #[error(
        "inconsistent parameters: a logarithmic sweep needs positive values; got {from} to {to} for '{param}'"
    )]
    LogRangeNotPositive { param: String, from: f64, to: f64 },
    #[error("inconsistent parameters: {origin} has a {dim}-dimensional state, not {expected}")]
    StateSizeMismatch { origin: String, dim: usize, expected: usize },
    #[error(
        "inconsistent parameters: {equation}: {matrix} is {rows}x{cols}, expected {expected_rows}x{expected_cols}"
    )]
    MatrixShape {
        equation: &'static str,
        matrix: &'static str,
        rows: usize,
        cols: usize,
        expected_rows: usize,
        expected_cols: usize,
    },
    #[error("inconsistent parameters: {equation}: {matrix} is singular")]
    SingularMatrix { equation: &'static str, matrix: &'static str },
    #[error("inconsistent parameters: no control input given")]
    NoControlInput,
    #[error("inconsistent parameters: the control input '{name}' is given twice")]
    RepeatedControlInput { name: String },
    #[error("model '{model}' has no state variable '{name}'; its state is: {valid}")]
    UnknownStateVariable { model: String, name: String, valid: String },
    #[error("the start state must give every state variable; missing: {missing}")]
    MissingStateVariables { missing: String },
    #[error("Newton's method did not converge after {iters} iterations (residual {residual:.3e})")]
    FixedPointNotConverged { iters: usize, residual: f64 },
    #[error("cannot compute the multipliers: {reason}")]
    EigenFailed { reason: String },
    #[error("the stride from the current guess failed: {reason}")]
    StrideFailed { reason: String },
    #[error(
        "the Riccati iteration did not converge after {iters} iterations (relative change {change:.3e}); is the gait stabilisable by this input?"
    )]
    RiccatiNotConverged { iters: usize, change: f64 },
    #[error("control input '{input}' has no effect on {what} (derivative {derivative:.3e})")]
    NoControlAuthority { input: String, what: String, derivative: f64 },
    #[error("footholds file, line {line}: '{text}' {reason}")]
    BadFoothold { line: usize, text: String, reason: String },
    #[error("terrain: {0}")]
    Terrain(#[from] crate::gait::TerrainError),
    #[error("design search: {0}")]
    Design(#[from] crate::design::DesignError),
    #[error("inconsistent parameters: {0}")]
    Ballistic(#[from] crate::gait::BallisticError),
    #[error("inconsistent parameters: {0}")]
    FixedStride(#[from] crate::gait::FixedStrideError),
    #[error("inconsistent parameters: {0}")]
    Tree(#[from] crate::mech::multibody::TreeError),
    #[error("inconsistent parameters: {origin}: the walker's total mass is {}, must be > 0", crate::io::shortest(*.total))]
    Massless { origin: String, total: f64 },
    #[error(
        "inconsistent parameters: passive slope for step alpha0 = {alpha0} (valid (0, 0.6)), gait {gait} (0 or 1)"
    )]
    PassiveStepOutOfRange { alpha0: f64, gait: usize },
    #[error("inconsistent parameters: no passive gait {gait} on slope {slope}: {failures}")]
    NoPassiveGait { gait: usize, slope: f64, failures: String },
    #[error("inconsistent parameters: {0}")]
    Export(#[from] crate::export::ExportError),
    #[error(
        "inconsistent parameters: {origin}: a {dim}-dimensional state is not supported (walker files run with {supported})"
    )]
    UnsupportedStateSize { origin: String, dim: usize, supported: &'static str },
    #[error(
        "inconsistent parameters: {assignments} makes {field} (computed at {file}:{line}) invalid: it {message}"
    )]
    AssignmentInvalidates { assignments: String, field: String, file: String, line: usize, message: String },
    #[error("contour grid, {axis}: {message}")]
    BadGrid { axis: String, message: String },
    /// A grid axis `NAME:LO:HI` that cannot be read (the message names the flag).
    #[error("{message}")]
    BadAxis { message: String },
    #[error("cannot read the walker file '{path}': {reason}")]
    WalkerFileUnreadable { path: String, reason: String },
    #[error("{file}:{line}: field '{field}': {message}")]
    WalkerFile { file: String, line: usize, field: String, message: String },
}

pub type Result<T> = std::result::Result<T, AmblerError>;

/// An error in a walker file, with where it is.
pub fn walker_file_error(file: &str, line: usize, field: &str, message: impl Into<String>) -> AmblerError {
    AmblerError::WalkerFile { file: file.into(), line, field: field.into(), message: message.into() }
}

/// `"; did you mean 'x'?"` for the entry of the comma-separated `known` closest to `name`
/// (Levenshtein distance at most a third of its length, and at least 1), or `""`.
pub fn did_you_mean(name: &str, known: &str) -> String {
    let best = known
        .split(", ")
        .map(|k| (edit_distance(name, k), k))
        .filter(|(d, k)| *d > 0 && *d <= (k.chars().count() / 3).max(1))
        .min_by_key(|(d, _)| *d);
    best.map(|(_, k)| format!(" (did you mean '{k}'?)")).unwrap_or_default()
}

/// Levenshtein distance between `a` and `b`, in characters.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for j in 0..b.len() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != b[j])).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod suggestion_tests {
    use super::*;

    #[test]
    fn misspelled_names_get_a_suggestion() {
        // issue 11, item 16
        assert_eq!(did_you_mean("simplst", "rimless, simplest, compass"), " (did you mean 'simplest'?)");
        assert_eq!(did_you_mean("slop", "m, mh, slope"), " (did you mean 'slope'?)");
        assert_eq!(did_you_mean("mass", "m, mh, a, b, l, g, slope"), "");
        assert_eq!(edit_distance("kitten", "sitting"), 3);
    }
}
