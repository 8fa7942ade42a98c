//! The `L^T L` factorisation of a kinematic tree's joint-space inertia matrix, which keeps its
//! branch-induced sparsity (Featherstone 2005, "Efficient factorization of the joint-space
//! inertia matrix for branched kinematic trees", Int. J. Robotics Research 24(6); RBDA 2008,
//! Sec. 6.5, Table 6.3).
//!
//! With the coordinates numbered so that each one's parent `p(k)` (the coordinate before it on
//! the path to the root, `NONE` at a root) is lower, `H_ik` is zero unless `i` and `k` are on one
//! path, and `H = L^T L` with `L` lower triangular has no fill-in: `L_ki` is non-zero only for
//! `i` an ancestor of `k`. Factoring from the leaves in, `L_kk = sqrt(H_kk)`, `L_ki = H_ki /
//! L_kk`, and `H_ij -= L_ki L_kj` for each pair of ancestors `j <= i` of `k`; so `L^-T` keeps a
//! vector on a path to the root on that path, and `L^-T J^T` of a contact's row lies on the path
//! from the contact's body to the root.

use super::error::MultibodyError;

/// No parent: the coordinate is a root's first.
pub const NONE: usize = usize::MAX;

/// Overwrite the lower triangle of `h` (`n x n`, row-major, of coordinates with parents
/// `parent`) with `L` of `H = L^T L`. `diag` receives `H`'s diagonal first, against which a
/// pivot is judged: one that is not above `64 eps` of it (cancelled by the coordinates below
/// it: a dependent coordinate) is refused.
pub fn ltl_factor(
    h: &mut [f64],
    diag: &mut [f64],
    n: usize,
    parent: &[usize],
    what: &'static str,
) -> Result<(), MultibodyError> {
    for k in 0..n {
        diag[k] = h[k * n + k];
    }
    for k in (0..n).rev() {
        let pivot = h[k * n + k];
        if pivot.is_nan() || pivot <= 64.0 * f64::EPSILON * diag[k].abs() {
            return Err(MultibodyError::NotPositiveDefinite { what, pivot: k, size: n, value: pivot });
        }
        let lkk = pivot.sqrt();
        h[k * n + k] = lkk;
        let inv = lkk.recip();
        let mut i = parent[k];
        while i != NONE {
            h[k * n + i] *= inv;
            i = parent[i];
        }
        let mut i = parent[k];
        while i != NONE {
            let lki = h[k * n + i];
            let mut j = i;
            while j != NONE {
                h[i * n + j] -= lki * h[k * n + j];
                j = parent[j];
            }
            i = parent[i];
        }
    }
    Ok(())
}

/// Overwrite `b` with `L^-T b` for a `b` that is zero off the path from coordinate `tip` to the
/// root (`tip = n - 1` and a tree that is one path, or any `b` when `tip` is each leaf in
/// turn: use [`ltl_solve_transposed`] for a general `b`).
pub fn ltl_solve_transposed_on_path(l: &[f64], b: &mut [f64], n: usize, parent: &[usize], tip: usize) {
    let mut k = tip;
    while k != NONE {
        solve_transposed_at(l, b, n, parent, k);
        k = parent[k];
    }
}

/// One column of `L^-T`: `b_k /= L_kk`, then `b_i -= L_ki b_k` up the path from `k`.
#[inline(always)]
fn solve_transposed_at(l: &[f64], b: &mut [f64], n: usize, parent: &[usize], k: usize) {
    let x = b[k] / l[k * n + k];
    b[k] = x;
    let mut i = parent[k];
    while i != NONE {
        b[i] -= l[k * n + i] * x;
        i = parent[i];
    }
}

/// Overwrite `b` with `L^-T b`.
pub fn ltl_solve_transposed(l: &[f64], b: &mut [f64], n: usize, parent: &[usize]) {
    for k in (0..n).rev() {
        solve_transposed_at(l, b, n, parent, k);
    }
}

/// Overwrite `b` with `L^-1 b`.
pub fn ltl_solve(l: &[f64], b: &mut [f64], n: usize, parent: &[usize]) {
    for k in 0..n {
        let mut s = b[k];
        let mut i = parent[k];
        while i != NONE {
            s -= l[k * n + i] * b[i];
            i = parent[i];
        }
        b[k] = s / l[k * n + k];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A tree of five coordinates: 0 - 1 - {2 - 3, 4}.
    const PARENT: [usize; 5] = [NONE, 0, 1, 2, 1];

    fn on_one_path(i: usize, j: usize) -> bool {
        let ancestor = |a: usize, mut b: usize| {
            while b != NONE {
                if b == a {
                    return true;
                }
                b = PARENT[b];
            }
            false
        };
        ancestor(i, j) || ancestor(j, i)
    }

    /// A tree's inertia pattern: `H = I + sum_b w_b s_b s_b^T` with `s_b` non-zero on body
    /// `b`'s path only (each body moves with the coordinates on its path).
    fn tree_matrix() -> Vec<f64> {
        let n = 5;
        let mut h = vec![0.0; n * n];
        let weight = [1.3, 0.7, 2.1, 0.4, 0.9];
        for b in 0..n {
            let mut s = vec![0.0; n];
            let mut k = b;
            while k != NONE {
                s[k] = 1.0 + 0.1 * (k + 3 * b) as f64;
                k = PARENT[k];
            }
            for i in 0..n {
                for j in 0..n {
                    h[i * n + j] += weight[b] * s[i] * s[j];
                }
            }
        }
        for i in 0..n {
            h[i * n + i] += 1.0;
        }
        h
    }

    #[test]
    fn factors_without_fill_in_and_solves() {
        let n = 5;
        let h = tree_matrix();
        for i in 0..n {
            for j in 0..n {
                assert!(on_one_path(i, j) || h[i * n + j] == 0.0);
            }
        }
        let mut l = h.clone();
        let mut diag = vec![0.0; n];
        ltl_factor(&mut l, &mut diag, n, &PARENT, "H").unwrap();
        // L^T L = H on the lower triangle's pattern
        let lij =
            |i: usize, j: usize| if j == i || (j < i && on_one_path(i, j)) { l[i * n + j] } else { 0.0 };
        for i in 0..n {
            for j in 0..n {
                let s: f64 = (0..n).map(|k| lij(k, i) * lij(k, j)).sum();
                assert!((s - h[i * n + j]).abs() < 1e-13, "({i}, {j}): {s} vs {}", h[i * n + j]);
            }
        }
        let x = [0.3, -1.2, 0.8, 2.0, -0.5];
        let mut b: Vec<f64> = (0..n).map(|i| (0..n).map(|j| h[i * n + j] * x[j]).sum()).collect();
        ltl_solve_transposed(&l, &mut b, n, &PARENT);
        ltl_solve(&l, &mut b, n, &PARENT);
        for i in 0..n {
            assert!((b[i] - x[i]).abs() < 1e-13);
        }
        // a vector on the path 3 - 2 - 1 - 0 stays on it, and equals the general solve
        let mut on_path = vec![0.4, 1.1, -0.7, 0.2, 0.0];
        let mut general = on_path.clone();
        ltl_solve_transposed_on_path(&l, &mut on_path, n, &PARENT, 3);
        ltl_solve_transposed(&l, &mut general, n, &PARENT);
        assert_eq!(on_path[4], 0.0);
        for i in 0..n {
            assert!((on_path[i] - general[i]).abs() < 1e-15);
        }
    }

    #[test]
    fn refuses_a_dependent_coordinate() {
        let n = 2;
        let mut h = vec![1.0, 1.0, 1.0, 1.0];
        let mut diag = vec![0.0; n];
        let e = ltl_factor(&mut h, &mut diag, n, &[NONE, 0], "H").unwrap_err();
        assert!(matches!(e, MultibodyError::NotPositiveDefinite { pivot: 0, .. }), "{e}");
    }
}
