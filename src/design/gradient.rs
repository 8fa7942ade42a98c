//! The gradient of a measure of the gait, and a projected gradient method on it.
//!
//! The gait `x*(p)` solves `P(x*, p) = x*`; by the implicit function theorem its tangent is
//!   dx*/dp_j = (I - J)^{-1} dP/dp_j,
//! with `J = dP/dx` the exact stride Jacobian at the gait (variational equations with
//! saltation) and `dP/dp_j` the stride's derivative in the parameter, by central differences
//! of whole strides ([`crate::control::linearise`], which the step-to-step controllers use
//! too). A measure `m(x, p)` of the gait then has the total derivative
//!   dm/dp_j = [m(x* + h t_j, p + h e_j) - m(x* - h t_j, p - h e_j)] / 2h,
//! a central difference along the gait's tangent that needs strides only, no Newton solve.
//! For `max-multiplier`, `m` is the spectral radius of the exact stride Jacobian at `(x, p)`,
//! so its derivative is the difference of the largest eigenvalue modulus along the tangent.

use super::DesignError;
use super::Stop;
use super::evaluate::Evaluator;
use crate::control::linearise;
use crate::error::{AmblerError, Result};
use crate::gait::{FixedPoint, NewtonOptions, StrideMap, fixed_point};
use crate::num::Options;
use crate::walkers::Walker;
use nalgebra::{DMatrix, DVector};

/// Settings of the projected gradient method, in fractions of each variable's range.
#[derive(Clone, Copy, Debug)]
pub struct GradientOptions {
    pub initial_step: f64,
    pub max_step: f64,
    /// Stop when the step that would still descend is below this.
    pub min_step: f64,
    /// Difference step of the derivatives.
    pub h: f64,
}

impl Default for GradientOptions {
    fn default() -> Self {
        GradientOptions { initial_step: 0.05, max_step: 0.25, min_step: 1e-4, h: 1e-5 }
    }
}

/// `dx*/dp_j` for each of `inputs` at the gait `fp` of `walker`, by the implicit function
/// theorem, with difference step `h` for `dP/dp`.
pub fn fixed_point_tangent<W: Walker<N>, const N: usize>(
    walker: &W,
    options: Options,
    fp: &FixedPoint<N>,
    inputs: &[String],
    h: f64,
) -> Result<Vec<[f64; N]>> {
    let lin = linearise(walker, options, fp, inputs, h)?;
    let a = DMatrix::<f64>::from_fn(N, N, |i, j| f64::from(i == j) - fp.jacobian[i][j]);
    let lu = a.lu();
    lin.b
        .iter()
        .map(|b| {
            let t = lu.solve(&DVector::from_column_slice(b)).ok_or(DesignError::NoTangent)?;
            Ok(std::array::from_fn(|i| t[i]))
        })
        .collect()
}

/// The gait of `w` from a state on it (one Newton iteration).
fn gait_again<W: Walker<N>, const N: usize>(w: &W, options: Options, x: &[f64; N]) -> Result<FixedPoint<N>> {
    fixed_point(&mut StrideMap::new(w, options), x, &NewtonOptions::default())
}

/// `d m_k / d p_j` of every measure `k` at design `p` whose gait starts at `x`.
pub fn measure_gradient<W: Walker<N> + Sync, const N: usize>(
    ev: &Evaluator<'_, W, N>,
    p: &[f64],
    x: &[f64; N],
    h: f64,
) -> Result<Vec<Vec<f64>>> {
    let w = ev.walker_at(p)?;
    let fp = gait_again(&w, ev.options, x)?;
    let names: Vec<String> = ev.variables.iter().map(|v| v.name.clone()).collect();
    let steps: Vec<f64> = ev.variables.iter().map(|v| h * (v.hi - v.lo)).collect();
    // linearise's own difference step, the smallest of the variables'
    let tangents = fixed_point_tangent(
        &w,
        ev.options,
        &fp,
        &names,
        steps.iter().copied().fold(f64::INFINITY, f64::min),
    )?;
    let failed = |reason: String| AmblerError::from(DesignError::Gradient { reason });
    let mut grad = vec![vec![0.0; p.len()]; ev.quantities().len()];
    for (j, v) in ev.variables.iter().enumerate() {
        let (up, down) = ((p[j] + steps[j]).min(v.hi), (p[j] - steps[j]).max(v.lo));
        let side = |to: f64| {
            let mut q = p.to_vec();
            q[j] = to;
            let xs: [f64; N] = std::array::from_fn(|i| fp.state[i] + (to - p[j]) * tangents[j][i]);
            ev.measure_at(&q, &xs).map_err(failed)
        };
        let (mu, md) = (side(up)?, side(down)?);
        for k in 0..grad.len() {
            grad[k][j] = (mu[k] - md[k]) / (up - down);
        }
    }
    Ok(grad)
}

/// Minimise `sense * objective` by projected gradient descent in the box from `start`, with
/// backtracking (halve the step until the design is feasible and the cost falls by at least
/// `1e-4` of the first-order prediction, Armijo's rule) and at most `budget` designs. A
/// constraint that a trial breaks becomes active: the direction is then projected onto its
/// level set (Rosen 1960, "The gradient projection method for nonlinear programming", J. SIAM
/// 8:181-217), so the search slides along a constraint it has reached.
pub fn gradient_search<W: Walker<N> + Sync, const N: usize>(
    ev: &Evaluator<'_, W, N>,
    start: &[f64],
    budget: usize,
    opts: &GradientOptions,
) -> Result<Stop> {
    let objective = &ev.quantities()[0];
    if !objective.smooth() {
        return Err(DesignError::NoDerivative { name: objective.name() }.into());
    }
    let limit = ev.count() + budget;
    let mut e = ev.evaluate(start);
    if !e.feasible {
        return Err(DesignError::InfeasibleStart { reason: e.reason.clone().unwrap_or_default() }.into());
    }
    let range: Vec<f64> = ev.variables.iter().map(|v| v.hi - v.lo).collect();
    let sign = objective.sense().sign();
    let mut step = opts.initial_step;
    loop {
        if ev.count() >= limit {
            return Ok(Stop::Budget);
        }
        let x: [f64; N] = std::array::from_fn(|i| e.gait.as_ref().expect("a feasible design has a gait")[i]);
        let dm = measure_gradient(ev, &e.design, &x, opts.h)?;
        // d/du_j with u_j = (p_j - lo_j) / range_j: of the cost, and of each constraint's
        // violation (positive towards breaking it)
        let scaled =
            |k: usize, s: f64| -> Vec<f64> { dm[k].iter().zip(&range).map(|(d, r)| s * d * r).collect() };
        let g = scaled(0, sign);
        let mut active: Vec<Vec<f64>> = Vec::new();
        let cost = ev.cost(&e, 0);
        let mut tries = 0;
        'direction: loop {
            let dir = projected_descent(&g, &active);
            let dmax = dir.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            if !(dmax.is_finite() && dmax > 1e-12 * g.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1e-300))
            {
                return Ok(Stop::Stationary);
            }
            loop {
                let trial: Vec<f64> = ev
                    .variables
                    .iter()
                    .enumerate()
                    .map(|(j, v)| (e.design[j] + step * dir[j] / dmax * range[j]).clamp(v.lo, v.hi))
                    .collect();
                if trial == e.design {
                    return Ok(Stop::Stationary);
                }
                let predicted: f64 = (0..g.len()).map(|j| g[j] * (trial[j] - e.design[j]) / range[j]).sum();
                let next = ev.evaluate(&trial);
                if next.feasible && ev.cost(&next, 0) <= cost + 1e-4 * predicted {
                    e = next;
                    step = (2.0 * step).min(opts.max_step);
                    break 'direction;
                }
                // a broken constraint joins the active set: descend along its level set
                // (Rosen 1960, the gradient projection method)
                if let Some(k) = broken_constraint(ev, &next)
                    && tries < ev.constraints.len()
                {
                    let q =
                        ev.quantities().iter().position(|q| *q == ev.constraints[k].quantity).expect("kept");
                    let towards = if ev.constraints[k].relation == super::problem::Relation::Above {
                        -1.0
                    } else {
                        1.0
                    };
                    let a = scaled(q, towards);
                    if !active.contains(&a) {
                        active.push(a);
                        tries += 1;
                        continue 'direction;
                    }
                }
                step *= 0.5;
                if step < opts.min_step {
                    return Ok(Stop::Converged);
                }
                if ev.count() >= limit {
                    return Ok(Stop::Budget);
                }
            }
        }
    }
}

/// The constraint an evaluation breaks, if it breaks one.
fn broken_constraint<W: Walker<N> + Sync, const N: usize>(
    ev: &Evaluator<'_, W, N>,
    e: &super::Evaluation,
) -> Option<usize> {
    ev.constraints.iter().position(|c| {
        let q = ev.quantities().iter().position(|q| *q == c.quantity).expect("kept");
        !e.measures[q].is_nan() && c.violation(e.measures[q]) > 0.0
    })
}

/// `-g` projected onto the null space of the active constraints' gradients `a_k` (each
/// pointing towards breaking its constraint), when `-g` points into them: the steepest
/// descent along their level sets. Gram-Schmidt on the active gradients.
fn projected_descent(g: &[f64], active: &[Vec<f64>]) -> Vec<f64> {
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    let mut basis: Vec<Vec<f64>> = Vec::new();
    for a in active {
        let mut v = a.clone();
        for b in &basis {
            let c = dot(&v, b);
            v.iter_mut().zip(b).for_each(|(x, y)| *x -= c * y);
        }
        let n = dot(&v, &v).sqrt();
        if n > 1e-12 {
            basis.push(v.iter().map(|x| x / n).collect());
        }
    }
    let mut d: Vec<f64> = g.iter().map(|x| -x).collect();
    for b in &basis {
        let c = dot(&d, b);
        if c > 0.0 {
            d.iter_mut().zip(b).for_each(|(x, y)| *x -= c * y);
        }
    }
    d
}
