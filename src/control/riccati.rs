//! The discrete algebraic Riccati equation of infinite-horizon LQR,
//!   P = Q + A^T P A - A^T P B (R + B^T P B)^-1 B^T P A,
//! solved by iterating the Riccati difference equation from `P = Q` (value iteration;
//! Bertsekas, "Dynamic Programming and Optimal Control", Vol. 1, Sec. 4.1), which converges
//! to the stabilising solution when `(A, B)` is stabilisable and `(A, Q^1/2)` detectable. The
//! gain `K = (R + B^T P B)^-1 B^T P A` makes `u = -K x` optimal for `sum x^T Q x + u^T R u`.

use crate::error::{AmblerError, Result};
use nalgebra::DMatrix;

/// A converged solution.
#[derive(Clone, Debug)]
pub struct RiccatiSolution {
    pub p: DMatrix<f64>,
    pub k: DMatrix<f64>,
    pub iterations: usize,
    /// `max |P - (Q + A^T P A - ...)|` at the returned `P`.
    pub residual: f64,
}

/// The right-hand side of the Riccati equation at `p`, and the gain there.
fn riccati_step(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    p: &DMatrix<f64>,
) -> Option<(DMatrix<f64>, DMatrix<f64>)> {
    let btp = b.transpose() * p;
    let s = r + &btp * b;
    let k = s.lu().solve(&(&btp * a))?;
    let next = q + a.transpose() * p * a - a.transpose() * p * b * &k;
    // keep it symmetric against round-off
    Some((0.5 * (&next + next.transpose()), k))
}

/// Solve the DARE for `A` (n x n), `B` (n x m), `Q` (n x n, symmetric >= 0), `R` (m x m,
/// symmetric > 0).
pub fn solve_dare(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<RiccatiSolution> {
    let n = a.nrows();
    let m = b.ncols();
    let shapes = [
        ("A", a.shape(), (n, n)),
        ("B", b.shape(), (n, m)),
        ("Q", q.shape(), (n, n)),
        ("R", r.shape(), (m, m)),
    ];
    for (name, found, expected) in shapes {
        if found != expected {
            return Err(AmblerError::MatrixShape {
                equation: "Riccati equation",
                matrix: name,
                rows: found.0,
                cols: found.1,
                expected_rows: expected.0,
                expected_cols: expected.1,
            });
        }
    }
    const MAX_ITERS: usize = 100_000;
    const TOL: f64 = 1e-13;
    let mut p = q.clone();
    for it in 1..=MAX_ITERS {
        let Some((next, _)) = riccati_step(a, b, q, r, &p) else {
            break;
        };
        let scale = 1.0 + next.amax();
        let change = (&next - &p).amax();
        p = next;
        if !change.is_finite() {
            break;
        }
        if change <= TOL * scale {
            let (again, k) = riccati_step(a, b, q, r, &p)
                .ok_or(AmblerError::SingularMatrix { equation: "Riccati equation", matrix: "R + B^T P B" })?;
            return Ok(RiccatiSolution { residual: (&again - &p).amax(), p, k, iterations: it });
        }
        if it == MAX_ITERS {
            return Err(AmblerError::RiccatiNotConverged { iters: it, change: change / scale });
        }
    }
    Err(AmblerError::RiccatiNotConverged { iters: MAX_ITERS, change: f64::INFINITY })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn m(rows: usize, cols: usize, v: &[f64]) -> DMatrix<f64> {
        DMatrix::from_row_slice(rows, cols, v)
    }

    #[test]
    fn scalar_dare_matches_its_closed_form() {
        // b^2 p^2 + (r - a^2 r - q b^2) p - q r = 0, the positive root (a = 2: unstable).
        let (a, b, q, r): (f64, f64, f64, f64) = (2.0, 0.5, 1.0, 0.3);
        let c1 = r - a * a * r - q * b * b;
        let p = (-c1 + (c1 * c1 + 4.0 * b * b * q * r).sqrt()) / (2.0 * b * b);
        let s = solve_dare(&m(1, 1, &[a]), &m(1, 1, &[b]), &m(1, 1, &[q]), &m(1, 1, &[r])).unwrap();
        assert!((s.p[(0, 0)] - p).abs() < 1e-10 * p, "{} vs {p}", s.p[(0, 0)]);
        let k = b * p * a / (r + b * b * p);
        assert!((s.k[(0, 0)] - k).abs() < 1e-10);
        assert!((a - b * k).abs() < 1.0);
    }

    #[test]
    fn double_integrator_solution_satisfies_the_equation_and_stabilises() {
        // x+ = [[1, 1], [0, 1]] x + [0.5, 1] u, Q = I, R = 1: a textbook stabilisable pair.
        let a = m(2, 2, &[1.0, 1.0, 0.0, 1.0]);
        let b = m(2, 1, &[0.5, 1.0]);
        let q = DMatrix::identity(2, 2);
        let r = m(1, 1, &[1.0]);
        let s = solve_dare(&a, &b, &q, &r).unwrap();
        assert!(s.residual < 1e-10, "{}", s.residual);
        assert!((&s.p - s.p.transpose()).amax() < 1e-12);
        assert!(s.p.clone().cholesky().is_some(), "P is positive definite");
        let cl = &a - &b * &s.k;
        let rho = cl.complex_eigenvalues().iter().map(|z| z.norm()).fold(0.0, f64::max);
        assert!(rho < 1.0, "{rho}");
        // the optimal cost from x0 is x0' P x0: check it against a long closed-loop sum
        let x0 = m(2, 1, &[1.0, -0.5]);
        let mut x = x0.clone();
        let mut cost = 0.0;
        for _ in 0..2000 {
            let u = -(&s.k * &x);
            cost += (x.transpose() * &x)[(0, 0)] + (u.transpose() * &u)[(0, 0)];
            x = &a * &x + &b * u;
        }
        let predicted = (x0.transpose() * &s.p * &x0)[(0, 0)];
        assert!((cost - predicted).abs() < 1e-9 * predicted);
    }

    #[test]
    fn bad_shapes_and_uncontrollable_unstable_modes_are_errors() {
        let e = solve_dare(
            &DMatrix::identity(2, 2),
            &m(1, 1, &[1.0]),
            &DMatrix::identity(2, 2),
            &m(1, 1, &[1.0]),
        )
        .unwrap_err();
        assert!(e.to_string().contains("B is 1x1, expected 2x1"), "{e}");
        // an unstable mode (2) that the input cannot reach
        let e = solve_dare(
            &m(2, 2, &[2.0, 0.0, 0.0, 0.5]),
            &m(2, 1, &[0.0, 1.0]),
            &DMatrix::identity(2, 2),
            &m(1, 1, &[1.0]),
        )
        .unwrap_err();
        assert!(matches!(e, AmblerError::RiccatiNotConverged { .. }), "{e}");
    }
}
