//! Dense LU factorisation with partial pivoting on a row-major slice, and its solve
//! (Golub & Van Loan, "Matrix Computations", 4th ed., Alg. 3.4.1): `P A = L U`, `L` unit
//! lower triangular and `U` upper triangular, both written over `A`.

/// Factor the `n x n` matrix `a` (row-major) in place, the row interchanges into `piv`
/// (`piv[k]`: the row swapped with row `k` at step `k`). Returns false if a pivot is zero
/// or not finite (a singular or non-finite matrix), leaving `a` partly factored.
pub fn lu_factor(a: &mut [f64], piv: &mut [usize], n: usize) -> bool {
    debug_assert!(a.len() >= n * n && piv.len() >= n);
    for k in 0..n {
        let mut p = k;
        let mut big = a[k * n + k].abs();
        for i in k + 1..n {
            let v = a[i * n + k].abs();
            if v > big {
                big = v;
                p = i;
            }
        }
        piv[k] = p;
        if !(big > 0.0 && big.is_finite()) {
            return false;
        }
        if p != k {
            for j in 0..n {
                a.swap(k * n + j, p * n + j);
            }
        }
        let inv = 1.0 / a[k * n + k];
        let (top, rest) = a.split_at_mut((k + 1) * n);
        let row_k = &top[k * n..(k + 1) * n];
        for row_i in rest.chunks_exact_mut(n).take(n - k - 1) {
            let l = row_i[k] * inv;
            row_i[k] = l;
            if l != 0.0 {
                for (x, u) in row_i[k + 1..].iter_mut().zip(&row_k[k + 1..]) {
                    *x -= l * u;
                }
            }
        }
    }
    true
}

/// Overwrite `b` with `A^-1 b` from the factors of [`lu_factor`].
pub fn lu_solve(lu: &[f64], piv: &[usize], b: &mut [f64], n: usize) {
    for (k, &p) in piv.iter().enumerate().take(n) {
        b.swap(k, p);
    }
    for i in 0..n {
        let s: f64 = lu[i * n..i * n + i].iter().zip(&b[..i]).map(|(l, x)| l * x).sum();
        b[i] -= s;
    }
    for i in (0..n).rev() {
        let s: f64 = lu[i * n + i + 1..(i + 1) * n].iter().zip(&b[i + 1..n]).map(|(u, x)| u * x).sum();
        b[i] = (b[i] - s) / lu[i * n + i];
    }
}
