//! Dense Cholesky factorisation and solves on row-major slices, generic over the scalar
//! (Golub & Van Loan, "Matrix Computations", 4th ed., Alg. 4.2.1).

use super::error::MultibodyError;
use crate::real::Real;

/// `a - sum_k x_k y_k`, subtracted term by term in order.
#[inline(always)]
fn sub_dot<T: Real>(a: T, x: &[T], y: &[T]) -> T {
    let mut s = a;
    for (p, q) in x.iter().zip(y) {
        s -= *p * *q;
    }
    s
}

/// Factor the symmetric positive definite `n x n` matrix `a` (row-major, lower triangle read)
/// into `l` (lower triangle written, `a = L L^T`), row by row (the Cholesky-Banachiewicz
/// order, `L_ij = (a_ij - L_i,<j . L_j,<j) / L_jj`: every product runs over two rows' leading
/// parts, contiguous). A pivot that is not above `64 eps` times its diagonal entry (all of it
/// cancelled by the rows before: a dependent row) is refused.
pub fn cholesky<T: Real>(a: &[T], l: &mut [T], n: usize, what: &'static str) -> Result<(), MultibodyError> {
    let (a, l) = (&a[..n * n], &mut l[..n * n]);
    for i in 0..n {
        let (done, rest) = l.split_at_mut(i * n);
        let li = &mut rest[..n];
        let ai = &a[i * n..i * n + n];
        for j in 0..i {
            let lj = &done[j * n..j * n + j + 1];
            li[j] = sub_dot(ai[j], &li[..j], &lj[..j]) * lj[j].recip();
        }
        let d = sub_dot(ai[i], &li[..i], &li[..i]);
        let pivot = d.re();
        if pivot.is_nan() || pivot <= 64.0 * f64::EPSILON * ai[i].re().abs() {
            return Err(MultibodyError::NotPositiveDefinite { what, pivot: i, size: n, value: pivot });
        }
        li[i] = d.sqrt();
    }
    Ok(())
}

/// Overwrite `b` with `A^-1 b` given the factor `l` of [`cholesky`].
pub fn cholesky_solve<T: Real>(l: &[T], b: &mut [T], n: usize) {
    forward_substitute(l, b, n);
    back_substitute(l, b, n);
}

/// Overwrite `b` with `L^-1 b` (the first half of [`cholesky_solve`]).
pub fn forward_substitute<T: Real>(l: &[T], b: &mut [T], n: usize) {
    let (l, b) = (&l[..n * n], &mut b[..n]);
    for i in 0..n {
        let row = &l[i * n..i * n + i + 1];
        let (before, rest) = b.split_at_mut(i);
        rest[0] = sub_dot(rest[0], &row[..i], before) / row[i];
    }
}

/// Overwrite `b` with `L^-T b` (the second half of [`cholesky_solve`]).
pub fn back_substitute<T: Real>(l: &[T], b: &mut [T], n: usize) {
    let (l, b) = (&l[..n * n], &mut b[..n]);
    for i in (0..n).rev() {
        let (head, after) = b.split_at_mut(i + 1);
        let mut s = head[i];
        for (lk, bk) in l.get((i + 1) * n + i..).unwrap_or(&[]).iter().step_by(n).zip(after.iter()) {
            s -= *lk * *bk;
        }
        head[i] = s / l[i * n + i];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_an_spd_system_and_refuses_an_indefinite_one() {
        let a = [4.0, 1.0, 0.5, 1.0, 3.0, 0.2, 0.5, 0.2, 2.0];
        let mut l = [0.0; 9];
        cholesky(&a, &mut l, 3, "A").unwrap();
        let x = [1.0, -2.0, 0.5];
        let mut b: Vec<f64> = (0..3).map(|i| (0..3).map(|j| a[i * 3 + j] * x[j]).sum()).collect();
        cholesky_solve(&l, &mut b, 3);
        for i in 0..3 {
            assert!((b[i] - x[i]).abs() < 1e-14);
        }
        let bad = [1.0, 2.0, 2.0, 1.0];
        let e = cholesky(&bad, &mut l, 2, "A").unwrap_err();
        assert!(matches!(e, MultibodyError::NotPositiveDefinite { pivot: 1, .. }), "{e}");
    }
}
