//! Discrete LQR on the linearised stride function: `u_k = u* - K (x_k - x*)` minimises
//! `sum (x_k - x*)^T Q (x_k - x*) + (u_k - u*)^T R (u_k - u*)` over the linear model (Kalman
//! 1960). `Q = q I` and `R = r I`; the state is the start-of-step state in the walker's units,
//! the inputs are in their own units.

use super::linearise::Linearisation;
use super::riccati::solve_dare;
use crate::error::{AmblerError, Result};
use crate::gait::{Mode, modes};
use nalgebra::DMatrix;

/// An LQR gain with what it does to the linear model.
#[derive(Clone, Debug)]
pub struct LqrDesign<const N: usize> {
    /// One row of the gain per input.
    pub k: Vec<[f64; N]>,
    /// Eigenvalues of `A` and of the closed loop `A - B K`, by decreasing modulus.
    pub open_loop: Vec<Mode>,
    pub closed_loop: Vec<Mode>,
    pub riccati_iterations: usize,
}

/// The LQR gain for `lin` with weights `q` (state) and `r` (input), both > 0.
pub fn lqr_design<const N: usize>(lin: &Linearisation<N>, q: f64, r: f64) -> Result<LqrDesign<N>> {
    for (name, v) in [("q", q), ("r", r)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(AmblerError::OutOfRange {
                name: format!("LQR weight {name}"),
                value: v,
                range: "(0, inf)".into(),
            });
        }
    }
    let m = lin.b.len();
    let bnorm = lin.b.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    if bnorm == 0.0 || !bnorm.is_finite() {
        return Err(AmblerError::NoControlAuthority {
            input: lin.input_label(),
            what: "the next start-of-step state".into(),
            derivative: bnorm,
        });
    }
    let a = DMatrix::from_fn(N, N, |i, j| lin.a[i][j]);
    let b = DMatrix::from_fn(N, m, |i, j| lin.b[j][i]);
    let sol = solve_dare(&a, &b, &(DMatrix::identity(N, N) * q), &(DMatrix::identity(m, m) * r))?;
    let k: Vec<[f64; N]> = (0..m).map(|r| std::array::from_fn(|j| sol.k[(r, j)])).collect();
    let closed: [[f64; N]; N] = std::array::from_fn(|i| {
        std::array::from_fn(|j| lin.a[i][j] - (0..m).map(|r| lin.b[r][i] * k[r][j]).sum::<f64>())
    });
    Ok(LqrDesign {
        k,
        open_loop: modes(&lin.a)?,
        closed_loop: modes(&closed)?,
        riccati_iterations: sol.iterations,
    })
}
