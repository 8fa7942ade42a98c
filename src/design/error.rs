//! Faults in a design-search request, and in the search itself: each names what was given
//! and what would be taken.

use thiserror::Error;

/// A design search that cannot run, or that stopped without an answer.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum DesignError {
    /// No `--vary`.
    #[error("nothing to vary: give --vary NAME=LO:HI")]
    NothingToVary,
    /// One parameter in two `--vary`.
    #[error("the parameter '{name}' is varied twice")]
    VariedTwice { name: String },
    /// A `--vary` that is not `NAME=LO:HI`.
    #[error("--vary '{text}' is not NAME=LO:HI (for example d=0:0.1)")]
    VaryNotAssignment { text: String },
    /// A `--vary` whose range is not `LO:HI`.
    #[error("--vary '{text}': '{range}' is not LO:HI (for example 0:0.1)")]
    VaryNotRange { text: String, range: String },
    /// A `--vary` of a parameter the walker does not have (when the walker cannot name it).
    #[error("no parameter '{name}'")]
    NoParameter { name: String },
    /// A `--vary` of a whole-number parameter.
    #[error("--vary {name}: {name} is a whole number; the search varies real parameters")]
    WholeNumber { name: String },
    /// A `--vary` range with its bounds the wrong way round or equal.
    #[error("--vary {text}: the lower bound {} is not below the upper bound {}", crate::io::shortest(*.lo), crate::io::shortest(*.hi))]
    EmptyRange { text: String, lo: f64, hi: f64 },
    /// Not one or two objectives.
    #[error("give one objective, or two for a Pareto front; got {count}")]
    ObjectiveCount { count: usize },
    /// Two objectives that are one measure.
    #[error("the two objectives are both '{name}'")]
    SameObjectives { name: String },
    /// A `--subject-to` without `>` or `<`.
    #[error("--subject-to '{text}' is not MEASURE>VALUE or MEASURE<VALUE (for example knee-margin>0)")]
    ConstraintNotRelation { text: String },
    /// A `--subject-to` bound that is not a finite number.
    #[error("--subject-to '{text}': '{value}' is not a finite number")]
    ConstraintBound { text: String, value: String },
    /// The basin size, which the search does not offer.
    #[error(
        "'basin' (basin size) is not offered: one basin map walks thousands of starts, too many for each design of a search; map the found design with `ambler basin`"
    )]
    BasinNotOffered,
    /// An `mfpt:SD` whose SD is not a number.
    #[error("'{text}': '{value}' is not a standard deviation (rad, in (0, 1])")]
    SpreadNotNumber { text: String, value: String },
    /// An `mfpt:SD` whose SD is outside (0, 1] rad.
    #[error("'{text}': standard deviation {value} is outside its valid range (0, 1] rad")]
    SpreadOutOfRange { text: String, value: String },
    /// A measure that is not one of the search's.
    #[error("unknown measure '{name}'; the measures are: {known}")]
    UnknownMeasure { name: String, known: &'static str },
    /// A measure the walker cannot report (`knee-margin` without knees, `clearance` without
    /// two feet).
    #[error("{model} {reason}")]
    MeasureNotAvailable { model: String, reason: &'static str },
    /// A Monte Carlo objective given to the gradient method.
    #[error("'{name}' is a Monte Carlo estimate with no derivative; use --method nelder-mead")]
    NoDerivative { name: String },
    /// The gradient method's start design is infeasible.
    #[error(
        "the start design is infeasible ({reason}); the gradient method needs a feasible start (or use --method nelder-mead)"
    )]
    InfeasibleStart { reason: String },
    /// `I - J` singular at the gait: the implicit function theorem gives no tangent.
    #[error("I - J is singular at the gait (a multiplier at 1): the gait has no tangent")]
    NoTangent,
    /// A gradient whose one-sided designs failed.
    #[error("the gradient could not be taken: {reason}")]
    Gradient { reason: String },
    /// The Nelder-Mead solver (argmin) stopped with an error.
    #[error("Nelder-Mead failed: {reason}")]
    NelderMead { reason: String },
}
