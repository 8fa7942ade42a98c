//! Fixed points of the stride function by Newton's method on `P(x) - x = 0` with the exact
//! Jacobian (McGeer 1991, Sec. 1, eqs. 1-7; Garcia 1998, Sec. 3), damped by backtracking on the residual.

use super::stride::{Stride, StrideMap};
use crate::error::{AmblerError, Result};
use crate::walkers::Walker;
use nalgebra::{DMatrix, DVector};

/// Newton settings.
#[derive(Clone, Copy, Debug)]
pub struct NewtonOptions {
    /// Stop when `max |P(x) - x| < tol`.
    pub tol: f64,
    pub max_iters: usize,
    /// Largest change of the state in one iteration (max norm).
    pub max_step: f64,
}

impl Default for NewtonOptions {
    fn default() -> Self {
        NewtonOptions { tol: 1e-11, max_iters: 40, max_step: 0.25 }
    }
}

/// A converged fixed point.
#[derive(Clone, Debug)]
pub struct FixedPoint<const N: usize> {
    pub state: [f64; N],
    pub stride: Stride<N>,
    pub jacobian: [[f64; N]; N],
    pub iterations: usize,
    pub residual: f64,
}

fn residual<const N: usize>(x: &[f64; N], p: &[f64; N]) -> f64 {
    (0..N).map(|i| (p[i] - x[i]).abs()).fold(0.0, f64::max)
}

/// Solve `P(x) = x` from `x0`.
pub fn fixed_point<W: Walker<N>, const N: usize>(
    map: &mut StrideMap<'_, W, N>,
    x0: &[f64; N],
    opts: &NewtonOptions,
) -> Result<FixedPoint<N>> {
    let mut x = *x0;
    let failed = |e: super::stride::StrideFailure| AmblerError::StrideFailed { reason: e.to_string() };
    let mut s = map.stride_with_jacobian(&x).map_err(failed)?;
    let mut r = residual(&x, &s.next);
    // whether the last iteration accepted its first trial (the first iteration hopes so)
    let mut first_taken = true;
    for it in 0..opts.max_iters {
        let jac = s.jacobian.expect("asked for the Jacobian");
        if r < opts.tol {
            return Ok(FixedPoint { state: x, stride: s, jacobian: jac, iterations: it, residual: r });
        }
        let a = DMatrix::<f64>::from_fn(N, N, |i, j| jac[i][j] - if i == j { 1.0 } else { 0.0 });
        let rhs = DVector::<f64>::from_fn(N, |i, _| x[i] - s.next[i]);
        let Some(dx) = a.lu().solve(&rhs) else {
            return Err(AmblerError::FixedPointNotConverged { iters: it, residual: r });
        };
        let norm = dx.amax();
        let mut lambda = if norm > opts.max_step { opts.max_step / norm } else { 1.0 };
        // Backtrack until the stride succeeds and the residual does not grow much. The first
        // trial carries its Jacobian when the iteration before accepted its first (Newton's
        // full step, as near a fixed point); the other trials are judged on their strides
        // alone (the integrators control the error on the state only, so the state of a
        // stride is that with the sensitivities to round-off), and the one accepted is run
        // again for its Jacobian, which the last iteration needs only if it converged.
        let last = it + 1 == opts.max_iters;
        let mut accepted = None;
        for trial_no in 0..12 {
            let trial: [f64; N] = std::array::from_fn(|i| x[i] + lambda * dx[i]);
            let with_jacobian = trial_no == 0 && first_taken && !last;
            let st = if with_jacobian { map.stride_with_jacobian(&trial) } else { map.stride(&trial) };
            match st {
                Ok(st) => {
                    let rt = residual(&trial, &st.next);
                    if rt.is_finite() && (rt < r || lambda < 1e-3 || rt < 10.0 * opts.tol) {
                        if with_jacobian {
                            accepted = Some((trial, st, rt, trial_no));
                            break;
                        }
                        // not converged beyond doubt: the last iteration ends here
                        if last && rt >= 2.0 * opts.tol {
                            return Err(AmblerError::FixedPointNotConverged { iters: it + 1, residual: rt });
                        }
                        match map.stride_with_jacobian(&trial) {
                            Ok(sj) => {
                                let rj = residual(&trial, &sj.next);
                                accepted = Some((trial, sj, rj, trial_no));
                                break;
                            }
                            Err(e) if e.is_budget() => return Err(failed(e)),
                            Err(_) => {}
                        }
                    }
                }
                // out of budget: shorter Newton steps would spend it again
                Err(e) if e.is_budget() => return Err(failed(e)),
                Err(_) => {}
            }
            lambda *= 0.5;
        }
        let Some((xn, sn, rn, trial_no)) = accepted else {
            return Err(AmblerError::FixedPointNotConverged { iters: it + 1, residual: r });
        };
        first_taken = trial_no == 0;
        x = xn;
        s = sn;
        r = rn;
    }
    let jac = s.jacobian.expect("asked for the Jacobian");
    if r < opts.tol {
        return Ok(FixedPoint {
            state: x,
            stride: s,
            jacobian: jac,
            iterations: opts.max_iters,
            residual: r,
        });
    }
    Err(AmblerError::FixedPointNotConverged { iters: opts.max_iters, residual: r })
}
