//! Design search: the walker parameters that make a gait best by a chosen measure, subject to
//! the walker's validity checks and to bounds on other measures (McGeer 1991, "Passive dynamic
//! biped catalogue", Sec. 2: a kneed walker is ballasted, by foot offset and shank mass, so
//! that its stance knee stays locked while the gait stays stable).
//!
//! A design is a point `p` of a box of parameters. Its gait is the fixed point `x*(p)` of the
//! stride function, found by Newton's method from the start design's gait; each measure
//! ([`Quantity`]) is a function `m(x, p)` of the start-of-step state and the parameters, taken
//! at the gait. A design whose gait is not found, whose heel strike is not physical, whose
//! measure cannot be got or that breaks a constraint is infeasible, with its reason.
//!
//! Searches: Nelder-Mead ([`nelder_mead`], argmin 0.11, on bounds transformed away), a
//! projected gradient method on the implicit-function-theorem derivative of the gait
//! ([`gradient_search`], [`fixed_point_tangent`]), and the non-dominated set for two
//! objectives ([`pareto_search`]).

mod error;
mod evaluate;
mod gradient;
mod nelder_mead;
mod pareto;
mod problem;
mod quantity;

pub use error::DesignError;
pub use evaluate::{Evaluation, Evaluator, REASON_NO_GAIT};
pub use gradient::{GradientOptions, fixed_point_tangent, gradient_search, measure_gradient};
pub use nelder_mead::{SIMPLEX_STEP, nelder_mead, to_box, to_free};
pub use pareto::{non_dominated, pareto_search, scalarised};
pub use problem::{Constraint, Relation, Variable};
pub use quantity::{MFPT_CENSOR, MFPT_WALKERS, QUANTITY_NAMES, Quantity, Sense};

/// Why a search stopped.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Stop {
    /// The simplex (or the step) shrank below the tolerance.
    Converged,
    /// The evaluation budget was spent.
    Budget,
    /// The gradient method found no descent direction along the box.
    Stationary,
}

impl Stop {
    pub fn describe(&self) -> &'static str {
        match self {
            Stop::Converged => "converged",
            Stop::Budget => "evaluation budget spent",
            Stop::Stationary => "no descent direction within the bounds",
        }
    }
}
