//! One design evaluated: the walker at the parameters, its gait, its measures, and whether it
//! is feasible. Evaluations are kept, so a search that comes back to a design (Nelder-Mead's
//! shrink steps, a second scalarisation of a Pareto search) does not walk it again.

use super::DesignError;
use super::problem::{Constraint, Variable};
use super::quantity::{Quantity, measure};
use crate::error::Result;
use crate::gait::{FixedPoint, NewtonOptions, StrideMap, find_gaits, fixed_point, spectral_radius};
use crate::num::Options;
use crate::progress::Progress;
use crate::walkers::Walker;
use serde::Serialize;
use std::sync::Mutex;

/// The reason of a design with no gait near the start design's, nor among its own.
pub const REASON_NO_GAIT: &str = "no gait found";

/// One design and what was found there.
#[derive(Clone, Debug, Serialize)]
pub struct Evaluation {
    /// The varied parameters' values, in the order of the variables.
    pub design: Vec<f64>,
    /// The measures, in the order of [`Evaluator::quantities`] (NaN where not got).
    pub measures: Vec<f64>,
    pub feasible: bool,
    /// Why it is infeasible.
    pub reason: Option<String>,
    /// The gait's start-of-step state.
    pub gait: Option<Vec<f64>>,
}

/// Evaluates designs of one walker.
pub struct Evaluator<'a, W, const N: usize> {
    pub walker: &'a W,
    pub variables: Vec<Variable>,
    /// The objectives first, then the constrained measures not among them.
    quantities: Vec<Quantity>,
    pub objectives: usize,
    pub constraints: Vec<Constraint>,
    pub options: Options,
    /// The start design's gait, where Newton's method starts for every design.
    pub start_gait: [f64; N],
    pub gait_name: String,
    done: Mutex<Vec<Evaluation>>,
    progress: &'a dyn Progress,
    budget: usize,
}

impl<'a, W: Walker<N> + Sync, const N: usize> Evaluator<'a, W, N> {
    /// A search over `variables` of `walker` (at its start design) for `objectives` subject to
    /// `constraints`, from the gait `start_gait` of `walker` named `gait_name`; `budget`
    /// evaluations are reported to `progress`.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        walker: &'a W,
        variables: Vec<Variable>,
        objectives: Vec<Quantity>,
        constraints: Vec<Constraint>,
        options: Options,
        start_gait: ([f64; N], String),
        budget: usize,
        progress: &'a dyn Progress,
    ) -> Result<Self> {
        if variables.is_empty() {
            return Err(DesignError::NothingToVary.into());
        }
        for (i, v) in variables.iter().enumerate() {
            if variables[..i].iter().any(|u| u.name == v.name) {
                return Err(DesignError::VariedTwice { name: v.name.clone() }.into());
            }
        }
        if objectives.is_empty() || objectives.len() > 2 {
            return Err(DesignError::ObjectiveCount { count: objectives.len() }.into());
        }
        if objectives.len() == 2 && objectives[0] == objectives[1] {
            return Err(DesignError::SameObjectives { name: objectives[0].name() }.into());
        }
        let mut quantities = objectives.clone();
        for c in &constraints {
            if !quantities.contains(&c.quantity) {
                quantities.push(c.quantity.clone());
            }
        }
        for q in &quantities {
            q.check_available(walker)?;
        }
        Ok(Evaluator {
            walker,
            variables,
            quantities,
            objectives: objectives.len(),
            constraints,
            options,
            start_gait: start_gait.0,
            gait_name: start_gait.1,
            done: Mutex::new(Vec::new()),
            progress,
            budget,
        })
    }

    pub fn quantities(&self) -> &[Quantity] {
        &self.quantities
    }

    /// The start design: the varied parameters' values in the walker.
    pub fn start(&self) -> Vec<f64> {
        self.variables.iter().map(|v| v.value(self.walker)).collect()
    }

    /// The walker at design `p`.
    pub fn walker_at(&self, p: &[f64]) -> Result<W> {
        let mut w = self.walker.clone();
        for (v, &x) in self.variables.iter().zip(p) {
            w = w.with_param(&v.name, x)?;
        }
        Ok(w)
    }

    /// Every design evaluated so far, in order.
    pub fn evaluations(&self) -> Vec<Evaluation> {
        self.done.lock().unwrap_or_else(|e| e.into_inner()).clone()
    }

    pub fn count(&self) -> usize {
        self.done.lock().unwrap_or_else(|e| e.into_inner()).len()
    }

    /// The gait of `w`: Newton's method from the start design's gait, else the most stable
    /// of the gaits found from the walker's own guesses.
    pub fn gait_of(&self, w: &W) -> Option<FixedPoint<N>> {
        let mut map = StrideMap::new(w, self.options);
        let walking = |fp: &FixedPoint<N>| fp.stride.period > 0.0 && w.step_length(&fp.stride.pre) > 1e-9;
        if let Ok(fp) = fixed_point(&mut map, &self.start_gait, &NewtonOptions::default())
            && walking(&fp)
        {
            return Some(fp);
        }
        let found = find_gaits(w, self.options).gaits;
        found
            .into_iter()
            .min_by(|a, b| spectral_radius(&a.modes).total_cmp(&spectral_radius(&b.modes)))
            .map(|g| g.fixed_point)
    }

    /// Evaluate design `p` (again only if it was not evaluated before).
    pub fn evaluate(&self, p: &[f64]) -> Evaluation {
        if let Some(e) = self.done.lock().unwrap_or_else(|e| e.into_inner()).iter().find(|e| e.design == p) {
            return e.clone();
        }
        let e = self.evaluate_afresh(p);
        let mut done = self.done.lock().unwrap_or_else(|e| e.into_inner());
        done.push(e.clone());
        self.progress.report(done.len() as f64, self.budget as f64);
        e
    }

    fn evaluate_afresh(&self, p: &[f64]) -> Evaluation {
        let nan = vec![f64::NAN; self.quantities.len()];
        let infeasible = |reason: String, measures: Vec<f64>, gait: Option<Vec<f64>>| Evaluation {
            design: p.to_vec(),
            measures,
            feasible: false,
            reason: Some(reason),
            gait,
        };
        let w = match self.walker_at(p) {
            Ok(w) => w,
            Err(e) => return infeasible(format!("parameters not valid: {e}"), nan, None),
        };
        let Some(fp) = self.gait_of(&w) else {
            return infeasible(REASON_NO_GAIT.into(), nan, None);
        };
        let gait = Some(fp.state.to_vec());
        let measures = match measure(&w, self.options, &self.quantities, &fp.state) {
            Ok(m) => m,
            Err(reason) => return infeasible(reason, nan, gait),
        };
        if let Some(c) = self.constraints.iter().find(|c| {
            let i = self.quantities.iter().position(|q| *q == c.quantity).expect("constrained measure kept");
            c.violation(measures[i]) > 0.0
        }) {
            return infeasible(format!("{} not met", c.describe()), measures, gait);
        }
        Evaluation { design: p.to_vec(), measures, feasible: true, reason: None, gait }
    }

    /// The measures of the step from `x` at design `p` (off the gait too: the gradient
    /// method's differences along the gait's tangent).
    pub fn measure_at(&self, p: &[f64], x: &[f64; N]) -> std::result::Result<Vec<f64>, String> {
        let w = self.walker_at(p).map_err(|e| e.to_string())?;
        measure(&w, self.options, &self.quantities, x)
    }

    /// The cost the scalar searches minimise: `sense * objective` for a feasible design;
    /// an infeasible one gets the barrier `INFEASIBLE` plus how far it breaks its
    /// constraints, so that the search is led back towards them.
    pub fn cost(&self, e: &Evaluation, objective: usize) -> f64 {
        if e.feasible {
            return self.quantities[objective].sense().sign() * e.measures[objective];
        }
        let broken: f64 = self
            .constraints
            .iter()
            .map(|c| {
                let i = self.quantities.iter().position(|q| *q == c.quantity).expect("kept");
                c.violation(e.measures[i])
            })
            .filter(|v| v.is_finite())
            .sum();
        INFEASIBLE + broken
    }

    /// The best feasible evaluation by objective `objective`, if any.
    pub fn best(&self, objective: usize) -> Option<Evaluation> {
        self.evaluations()
            .into_iter()
            .filter(|e| e.feasible)
            .min_by(|a, b| self.cost(a, objective).total_cmp(&self.cost(b, objective)))
    }

    /// Whether the evaluation budget is spent.
    pub fn spent(&self) -> bool {
        self.count() >= self.budget
    }
}

/// The barrier cost of an infeasible design, far above any measure's.
pub const INFEASIBLE: f64 = 1e9;
