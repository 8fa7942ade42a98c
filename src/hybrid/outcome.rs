//! How a run ended. A fall is a result, not an error.

use crate::num::NumError;
use serde::{Deserialize, Serialize};
use std::fmt;

/// Why and when a simulation stopped.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum Outcome {
    /// All the requested steps were taken.
    Completed { steps: usize },
    /// A fall guard fired (the hip reached the ground, the stance leg went past a limit, ...).
    Fell { guard: String, step: usize, time: f64 },
    /// No heel strike within the time limit of a step.
    NoHeelStrike { step: usize, time_limit: f64 },
    /// The state stopped being finite.
    NonFinite { step: usize, time: f64 },
    /// The integrator gave up (step size underflow, too many steps), with its reason.
    IntegratorFailed { step: usize, error: NumError },
}

impl Outcome {
    /// True when the run took every requested step.
    pub fn is_completed(&self) -> bool {
        matches!(self, Outcome::Completed { .. })
    }
}

impl fmt::Display for Outcome {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Outcome::Completed { steps } => write!(f, "walked all {steps} steps"),
            Outcome::Fell { guard, step, time } => {
                write!(f, "fell in step {step} at t = {time:.6} into the step: {guard}")
            }
            Outcome::NoHeelStrike { step, time_limit } => {
                write!(f, "no heel strike in step {step} within the time limit of {time_limit} per step")
            }
            Outcome::NonFinite { step, time } => {
                write!(f, "state became non-finite in step {step} at t = {time:.6}")
            }
            Outcome::IntegratorFailed { step, error } => {
                write!(f, "integrator failed in step {step}: {error}")
            }
        }
    }
}
