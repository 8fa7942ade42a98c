//! Nelder-Mead (Nelder & Mead 1965, "A simplex method for function minimization", Comput. J.
//! 7:308-313) from argmin 0.11, on free coordinates that map onto the box of bounds:
//!   p = lo + (hi - lo) (1 + sin y) / 2,
//! so every design the simplex visits lies in the box and the bounds need no penalty
//! (the transformation of Box 1965, "A new method of constrained optimization", Comput. J.
//! 8:42-52). Infeasible designs get a barrier cost ([`super::evaluate::INFEASIBLE`]).

use super::DesignError;
use super::Stop;
use super::evaluate::Evaluator;
use super::problem::Variable;
use crate::error::{AmblerError, Result};
use crate::walkers::Walker;
use argmin::core::{CostFunction, Error, Executor};
use argmin::solver::neldermead::NelderMead;

/// The initial simplex's edge in the free coordinates [rad of `y`]: a quarter of the box
/// about its middle.
pub const SIMPLEX_STEP: f64 = 0.5;

/// Stop when the standard deviation of the simplex's costs is below this.
const COST_TOLERANCE: f64 = 1e-10;

/// `p` from the free coordinate `y`.
pub fn to_box(v: &Variable, y: f64) -> f64 {
    (v.lo + (v.hi - v.lo) * 0.5 * (1.0 + y.sin())).clamp(v.lo, v.hi)
}

/// The free coordinate of `p` (in `[-pi/2, pi/2]`).
pub fn to_free(v: &Variable, p: f64) -> f64 {
    (2.0 * (p - v.lo) / (v.hi - v.lo) - 1.0).clamp(-1.0, 1.0).asin()
}

struct Problem<'e, 'a, W, const N: usize> {
    ev: &'e Evaluator<'a, W, N>,
    cost: &'e (dyn Fn(&super::Evaluation) -> f64 + Sync),
    /// Evaluations after which the run stops, and the calls of the simplex's first vertices.
    limit: usize,
    first_calls: usize,
    calls: std::sync::atomic::AtomicUsize,
}

/// argmin's error for a spent budget, told apart from real errors by this text.
const BUDGET: &str = "evaluation budget spent";

impl<W: Walker<N> + Sync, const N: usize> CostFunction for Problem<'_, '_, W, N> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, y: &Vec<f64>) -> std::result::Result<f64, Error> {
        let calls = self.calls.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        // argmin unwraps the costs of the first simplex: the budget is checked after them
        if calls >= self.first_calls && self.ev.count() >= self.limit {
            return Err(Error::msg(BUDGET));
        }
        let p: Vec<f64> = self.ev.variables.iter().zip(y).map(|(v, &y)| to_box(v, y)).collect();
        Ok((self.cost)(&self.ev.evaluate(&p)))
    }
}

/// Minimise `cost` over the box from design `start`, with at most `budget` new evaluations
/// (past those of the first simplex). The designs visited are kept in `ev`.
pub fn nelder_mead<W: Walker<N> + Sync, const N: usize>(
    ev: &Evaluator<'_, W, N>,
    cost: &(dyn Fn(&super::Evaluation) -> f64 + Sync),
    start: &[f64],
    budget: usize,
) -> Result<Stop> {
    let y0: Vec<f64> = ev.variables.iter().zip(start).map(|(v, &p)| to_free(v, p)).collect();
    let mut simplex = vec![y0.clone()];
    for i in 0..y0.len() {
        let mut y = y0.clone();
        // step towards the box's middle
        y[i] += if y0[i] > 0.0 { -SIMPLEX_STEP } else { SIMPLEX_STEP };
        simplex.push(y);
    }
    let problem = Problem {
        ev,
        cost,
        limit: ev.count() + budget,
        first_calls: simplex.len(),
        calls: std::sync::atomic::AtomicUsize::new(0),
    };
    let failed = |e: Error| AmblerError::from(DesignError::NelderMead { reason: e.to_string() });
    let solver = NelderMead::new(simplex).with_sd_tolerance(COST_TOLERANCE).map_err(failed)?;
    match Executor::new(problem, solver).configure(|s| s.max_iters(u64::MAX)).run() {
        Ok(_) => Ok(Stop::Converged),
        Err(e) if e.to_string() == BUDGET => Ok(Stop::Budget),
        Err(e) => Err(failed(e)),
    }
}
