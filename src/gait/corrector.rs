//! The corrector of the continuation: Newton's method on `F(x, u) = P_u^k(x) - x = 0`
//! bordered by the arclength equation `t . (y - y0) = s` (Keller 1977), with `DP^k` exact
//! (variational equations with saltation, composed over the `k` steps) and `dF/du` by central
//! differences; and the branch's tangent, the null vector of `[DP^k - I | F_u]`.

use super::bifurcation::{self, TestValues};
use super::continuation::{BranchPoint, ContinuationOptions, Scale};
use super::stride::{StrideFailure, StrideMap};
use crate::error::AmblerError;
use crate::walkers::Walker;
use nalgebra::{Complex, DMatrix, DVector};
/// `F`, `DP^k` and `dF/du` at one point.
pub(crate) struct Eval<const N: usize> {
    pub f: [f64; N],
    pub jac: [[f64; N]; N],
    pub fu: [f64; N],
    pub period: f64,
    /// The start-of-step states of the cycle's `k` steps, `x` first.
    pub orbit: Vec<[f64; N]>,
}

/// Why an evaluation failed.
#[derive(Clone, Debug)]
pub(crate) enum EvalError {
    Stride(StrideFailure),
    Param(AmblerError),
}

impl std::fmt::Display for EvalError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            EvalError::Stride(s) => s.fmt(f),
            EvalError::Param(e) => e.fmt(f),
        }
    }
}

/// The walker at a parameter value.
pub(crate) struct Problem<'a, W, const N: usize> {
    pub walker: &'a W,
    pub opts: &'a ContinuationOptions,
    /// Newton iterations of the last successful correction.
    pub iterations: std::cell::Cell<usize>,
    /// Told the branch's position in the range after every accepted point.
    pub progress: &'a dyn crate::progress::Progress,
}

impl<W: Walker<N>, const N: usize> Problem<'_, W, N> {
    fn walker_at(&self, u: f64) -> std::result::Result<W, EvalError> {
        self.walker.with_param(&self.opts.param, self.opts.to_value(u)).map_err(EvalError::Param)
    }

    /// `P^k(x)` at `u`, with the cycle's duration.
    fn iterate(&self, w: &W, x: &[f64; N], k: usize) -> std::result::Result<[f64; N], EvalError> {
        let mut map = StrideMap::new(w, self.opts.integrator);
        let mut y = *x;
        for _ in 0..k {
            y = map.stride(&y).map_err(EvalError::Stride)?.next;
        }
        Ok(y)
    }

    /// Central-difference step in `u`.
    fn h(&self, u: f64) -> f64 {
        match self.opts.scale {
            Scale::Log => 1e-4,
            Scale::Linear => 1e-4 * u.abs().max(1e-2 * (self.opts.to - self.opts.from).abs()),
        }
    }

    pub fn eval(&self, x: &[f64; N], u: f64, k: usize) -> std::result::Result<Eval<N>, EvalError> {
        let w = self.walker_at(u)?;
        let mut map = StrideMap::new(&w, self.opts.integrator);
        let mut y = *x;
        let mut jac = identity::<N>();
        let mut period = 0.0;
        let mut orbit = Vec::with_capacity(k);
        for _ in 0..k {
            orbit.push(y);
            let s = map.stride_with_jacobian(&y).map_err(EvalError::Stride)?;
            jac = matmul(&s.jacobian.expect("asked for the Jacobian"), &jac);
            period += s.period;
            y = s.next;
        }
        let h = self.h(u);
        let yp = self.iterate(&self.walker_at(u + h)?, x, k)?;
        let ym = self.iterate(&self.walker_at(u - h)?, x, k)?;
        Ok(Eval {
            f: std::array::from_fn(|i| y[i] - x[i]),
            jac,
            fu: std::array::from_fn(|i| (yp[i] - ym[i]) / (2.0 * h)),
            period,
            orbit,
        })
    }

    /// Newton's method on `F = 0` with the extra equation `t . (y - y0) = s`; returns the
    /// converged point and its evaluation.
    pub fn correct(
        &self,
        guess: &[f64],
        k: usize,
        t: &[f64],
        y0: &[f64],
        s: f64,
    ) -> std::result::Result<(Vec<f64>, Eval<N>), EvalError> {
        let mut y = guess.to_vec();
        let mut last_step = f64::INFINITY;
        for it in 0..10 {
            let x: [f64; N] = std::array::from_fn(|i| y[i]);
            let e = self.eval(&x, y[N], k)?;
            let r = e.f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            // The integrator's error grows with the cycle's sensitivity `|DP^k|`.
            let gain = e.jac.iter().map(|row| row.iter().map(|v| v.abs()).sum::<f64>());
            let tol = self.opts.tol * (1.0 + gain.fold(0.0, f64::max));
            if r < tol && (it > 0 || last_step < 1e-9) {
                self.iterations.set(it);
                return Ok((y, e));
            }
            let (a, mut rhs) = augmented(&e, t);
            rhs[N] = s - (0..=N).map(|i| t[i] * (y[i] - y0[i])).sum::<f64>();
            let Some(dy) = a.lu().solve(&rhs) else {
                return Err(EvalError::Param(AmblerError::FixedPointNotConverged { iters: it, residual: r }));
            };
            last_step = dy.amax();
            for i in 0..=N {
                y[i] += dy[i];
            }
            if !y.iter().all(|v| v.is_finite()) || last_step > 1.0 + y[N].abs() {
                break;
            }
            // Strongly unstable cycles magnify the integrator's error in the residual: accept
            // once Newton's steps have stopped changing the point.
            if last_step < 1e-11 && r < 1e2 * tol {
                let x: [f64; N] = std::array::from_fn(|i| y[i]);
                let e = self.eval(&x, y[N], k)?;
                self.iterations.set(it + 1);
                return Ok((y, e));
            }
        }
        Err(EvalError::Param(AmblerError::FixedPointNotConverged { iters: 10, residual: f64::NAN }))
    }
}

/// `[[DP^k - I, F_u], [t^T]]` and the right-hand side `[-F, 0]`.
fn augmented<const N: usize>(e: &Eval<N>, t: &[f64]) -> (DMatrix<f64>, DVector<f64>) {
    let a = DMatrix::from_fn(N + 1, N + 1, |i, j| {
        if i == N {
            t[j]
        } else if j == N {
            e.fu[i]
        } else {
            e.jac[i][j] - if i == j { 1.0 } else { 0.0 }
        }
    });
    let rhs = DVector::from_fn(N + 1, |i, _| if i < N { -e.f[i] } else { 0.0 });
    (a, rhs)
}

/// The unit tangent of the branch at `e`, oriented along `prev`.
pub(crate) fn tangent<const N: usize>(e: &Eval<N>, prev: &[f64]) -> Option<Vec<f64>> {
    let (a, _) = augmented(e, prev);
    let rhs = DVector::from_fn(N + 1, |i, _| if i == N { 1.0 } else { 0.0 });
    let z = a.lu().solve(&rhs)?;
    let norm = z.norm();
    if !(norm.is_finite() && norm > 0.0) {
        return None;
    }
    let sign = if z.dot(&DVector::from_column_slice(prev)) < 0.0 { -1.0 } else { 1.0 };
    Some(z.iter().map(|v| sign * v / norm).collect())
}

fn identity<const N: usize>() -> [[f64; N]; N] {
    std::array::from_fn(|i| std::array::from_fn(|j| if i == j { 1.0 } else { 0.0 }))
}

fn matmul<const N: usize>(a: &[[f64; N]; N], b: &[[f64; N]; N]) -> [[f64; N]; N] {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..N).map(|m| a[i][m] * b[m][j]).sum()))
}

/// A converged point with what the branch keeps of it.
#[derive(Clone)]
pub(crate) struct Node<const N: usize> {
    pub y: Vec<f64>,
    pub tangent: Vec<f64>,
    pub tests: TestValues,
    pub point: BranchPoint<N>,
    /// Real eigenvector of the multiplier nearest -1 (for branch switching).
    pub jac: [[f64; N]; N],
}

impl<W: Walker<N>, const N: usize> Problem<'_, W, N> {
    pub fn node(&self, y: Vec<f64>, e: &Eval<N>, prev_tangent: &[f64]) -> Option<Node<N>> {
        let tangent = tangent(e, prev_tangent)?;
        let modes = super::eigen::modes(&e.jac).ok()?;
        let eigenvalues: Vec<Complex<f64>> = modes.iter().map(|m| m.value).collect();
        let point = BranchPoint {
            value: self.opts.to_value(y[N]),
            state: std::array::from_fn(|i| y[i]),
            period: e.period,
            orbit: e.orbit.clone(),
            stable: super::eigen::is_stable(&modes),
            eigenvalues: eigenvalues.clone(),
        };
        Some(Node { tests: bifurcation::test_values(&e.jac, &eigenvalues), y, tangent, point, jac: e.jac })
    }
}
