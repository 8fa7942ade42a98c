//! The discrete algebraic Riccati equation of infinite-horizon LQR,
//!   P = Q + A^T P A - A^T P B (R + B^T P B)^-1 B^T P A,
//! solved by iterating the Riccati difference equation from `P = Q` (value iteration;
//! Bertsekas, "Dynamic Programming and Optimal Control", Vol. 1, Sec. 4.1), which converges
//! to the stabilising solution when `(A, B)` is stabilisable and `(A, Q^1/2)` detectable. The
//! gain `K = (R + B^T P B)^-1 B^T P A` makes `u = -K x` optimal for `sum x^T Q x + u^T R u`.
//!
//! Where the iteration stalls at round-off before its tolerance (a strongly unstable mode next
//! to nearly dead ones: the change stops shrinking far below the solution's size), the
//! structure-preserving doubling algorithm solves the equation instead (Chu, Fan and Lin 2005,
//! "A structure-preserving doubling algorithm for continuous-time algebraic Riccati equations",
//! Linear Algebra Appl. 396, and its discrete form, Chu et al. 2004): with `A_0 = A`,
//! `G_0 = B R^-1 B^T`, `H_0 = Q` and `W_k = I + G_k H_k`,
//!   `A_k+1 = A_k W_k^-1 A_k`, `G_k+1 = G_k + A_k W_k^-1 G_k A_k^T`,
//!   `H_k+1 = H_k + A_k^T H_k W_k^-1 A_k`,
//! and `H_k` converges quadratically to `P`. Its answer is kept only if it satisfies the
//! equation to `1e-8` of `P`'s size and its gain makes `A - B K` stable.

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
    // below STALL_TOL of the solution, a change that has not halved in STALL_CHECK iterations
    // is round-off
    const STALL_TOL: f64 = 1e-9;
    const STALL_CHECK: usize = 2000;
    let mut stalled_at: Option<f64> = None;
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
        if change <= STALL_TOL * scale && it % STALL_CHECK == 0 {
            // the change has stopped shrinking at round-off: solve by doubling
            if stalled_at.is_some_and(|c: f64| change > 0.5 * c) {
                if let Some(s) = doubling_solution(a, b, q, r, it) {
                    return Ok(s);
                }
                return Err(AmblerError::RiccatiNotConverged { iters: it, change: change / scale });
            }
            stalled_at = Some(change);
        }
        if it == MAX_ITERS {
            if let Some(s) = doubling_solution(a, b, q, r, it) {
                return Ok(s);
            }
            return Err(AmblerError::RiccatiNotConverged { iters: it, change: change / scale });
        }
    }
    Err(AmblerError::RiccatiNotConverged { iters: MAX_ITERS, change: f64::INFINITY })
}

/// The doubling algorithm's `P` (module doc), with its gain and residual, if it converges to
/// a stabilising solution of the equation; `iterations` counts the value iteration's before it.
fn doubling_solution(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    iterations: usize,
) -> Option<RiccatiSolution> {
    let n = a.nrows();
    let id = DMatrix::<f64>::identity(n, n);
    let mut ak = a.clone();
    let mut gk = b * r.clone().lu().solve(&b.transpose())?;
    let mut hk = q.clone();
    let mut last = f64::INFINITY;
    let mut steps = 0;
    for k in 1..=64 {
        steps = k;
        let w = (&id + &gk * &hk).lu();
        let (wa, wg) = (w.solve(&ak)?, w.solve(&gk)?);
        let g_next = &gk + &ak * wg * ak.transpose();
        let h_next = &hk + ak.transpose() * &hk * &wa;
        ak = &ak * wa;
        let change = (&h_next - &hk).amax();
        let scale = 1.0 + h_next.amax();
        gk = 0.5 * (&g_next + g_next.transpose());
        hk = 0.5 * (&h_next + h_next.transpose());
        if !change.is_finite() {
            return None;
        }
        // quadratic convergence ends at round-off: the change stops falling
        if change <= 1e-15 * scale || (change <= 1e-8 * scale && change >= 0.5 * last) {
            break;
        }
        last = change;
    }
    let (again, k) = riccati_step(a, b, q, r, &hk)?;
    let residual = (&again - &hk).amax();
    let closed = a - b * &k;
    let rho = closed.complex_eigenvalues().iter().map(|z| z.norm()).fold(0.0, f64::max);
    (residual <= 1e-8 * (1.0 + hk.amax()) && rho < 1.0).then_some(RiccatiSolution {
        p: hk,
        k,
        iterations: iterations + steps,
        residual,
    })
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
    fn doubling_gives_the_value_iterations_solution() {
        // a stable mode, an unstable one and a fast one, two inputs
        let a = m(3, 3, &[1.2, 0.3, 0.0, -0.1, 0.6, 0.2, 0.05, 0.0, -2.5]);
        let b = m(3, 2, &[1.0, 0.0, 0.2, 0.5, 0.0, 1.0]);
        let q = DMatrix::identity(3, 3);
        let r = m(2, 2, &[1.0, 0.1, 0.1, 2.0]);
        let iterated = solve_dare(&a, &b, &q, &r).unwrap();
        let doubled = doubling_solution(&a, &b, &q, &r, 0).unwrap();
        assert!(doubled.iterations < 20, "{}", doubled.iterations);
        assert!((&iterated.p - &doubled.p).amax() < 1e-10 * iterated.p.amax());
        assert!((&iterated.k - &doubled.k).amax() < 1e-10 * iterated.k.amax());
        assert!(doubled.residual < 1e-10);
        // and finds nothing where an unstable mode cannot be reached
        assert!(
            doubling_solution(
                &m(2, 2, &[2.0, 0.0, 0.0, 0.5]),
                &m(2, 1, &[0.0, 1.0]),
                &q.view((0, 0), (2, 2)).into(),
                &m(1, 1, &[1.0]),
                0
            )
            .is_none()
        );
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
