//! Building blocks shared by the explicit Runge-Kutta steppers (HNW I, Sec. II.1, (1.8)):
//! the stage derivatives of a step, stage values g_i = x + h sum_j a_ij k_j and the weighted
//! RMS error norm (HNW I, (4.11)).
//!
//! The sums over the stages run with the number of terms `I` a constant and the tableau row
//! a constant array, so the compiler unrolls them and drops the zero coefficients; the loop
//! over the state's components is the outer one. Each component's sum is the same sequence
//! of operations as a stage-by-stage accumulation (first term stored, the others added in
//! the order of j), so the results are the same to the bit.

/// Error-control parameters: tolerances and the number of leading components controlled.
#[derive(Clone, Copy, Debug)]
pub struct Tol {
    pub atol: f64,
    pub rtol: f64,
    pub n_err: usize,
}

/// The stage derivatives k_0, k_1, ... of a step, each of the state's length, row after
/// row in one buffer allocated once.
#[derive(Clone, Debug)]
pub struct Stages {
    k: Vec<f64>,
    dim: usize,
}

impl Stages {
    pub fn new(count: usize, dim: usize) -> Self {
        Stages { k: vec![0.0; count * dim], dim }
    }

    /// Length of a row.
    #[inline]
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The first `I` rows, to be written.
    #[inline]
    pub fn rows_mut<const I: usize>(&mut self) -> [&mut [f64]; I] {
        let n = self.dim;
        let mut rest = &mut self.k[..];
        std::array::from_fn(|_| {
            let (row, tail) = std::mem::take(&mut rest).split_at_mut(n);
            rest = tail;
            row
        })
    }

    /// k_j.
    #[inline]
    pub fn row(&self, j: usize) -> &[f64] {
        &self.k[j * self.dim..(j + 1) * self.dim]
    }

    /// k_j, to be written.
    #[inline]
    pub fn row_mut(&mut self, j: usize) -> &mut [f64] {
        &mut self.k[j * self.dim..(j + 1) * self.dim]
    }

    /// Every row, in one buffer.
    #[inline]
    pub fn all(&self) -> &[f64] {
        &self.k
    }

    /// k_to = k_from.
    #[inline]
    pub fn copy_row(&mut self, from: usize, to: usize) {
        let n = self.dim;
        self.k.copy_within(from * n..(from + 1) * n, to * n);
    }
}

/// The first `I` rows of length `n` of the buffer `k`.
#[inline(always)]
pub fn rows<const I: usize>(k: &[f64], n: usize) -> [&[f64]; I] {
    std::array::from_fn(|j| &k[j * n..(j + 1) * n])
}

/// The first `I` coefficients of a tableau row.
#[inline(always)]
pub fn first<const I: usize, const S: usize>(row: &[f64; S]) -> &[f64; I] {
    row.first_chunk::<I>().expect("a tableau row holds its stage's coefficients")
}

/// The most stages a tableau here has (DOP853 with its dense output).
pub const MAX_STAGES: usize = 16;

/// `sum_j w[j] k_j[c]` over the non-zero `w[j]`, in the order of `j`, the first term stored
/// rather than added to 0 (0 when every weight is 0). Written out term by term, so that with
/// `w` a constant tableau row the zero terms and their tests are gone after inlining.
#[inline(always)]
pub fn column_sum<const I: usize>(w: &[f64; I], k: &[&[f64]; I], c: usize) -> f64 {
    const { assert!(I <= MAX_STAGES) };
    let mut s = 0.0;
    let mut started = false;
    macro_rules! terms {
        ($($j:literal)+) => {$(
            if $j < I && w[$j] != 0.0 {
                let v = w[$j] * k[$j][c];
                s = if started { s + v } else { v };
                started = true;
            }
        )+};
    }
    terms!(0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15);
    let _ = started;
    s
}

/// The first `I` rows of `k`, each cut to the length `n` (one check a row, none a term).
#[inline(always)]
pub fn cut<const I: usize, R: AsRef<[f64]>>(k: &[R], n: usize) -> [&[f64]; I] {
    std::array::from_fn(|j| &k[j].as_ref()[..n])
}

/// `out = x + h * sum_j a[j] k_j` over the first `I` rows of `k` (zero coefficients skipped).
/// The increment is summed first and added to `x` last, to lose fewer digits of the
/// increment.
#[inline(always)]
pub fn stage_value<const I: usize, R: AsRef<[f64]>>(
    out: &mut [f64],
    x: &[f64],
    h: f64,
    a: &[f64; I],
    k: &[R],
) {
    let n = out.len();
    let k = cut::<I, R>(k, n);
    let x = &x[..n];
    for c in 0..n {
        out[c] = x[c] + h * column_sum(a, &k, c);
    }
}

/// `out = sum_j w[j] k_j` over the first `I` rows of `k` (zero weights skipped).
#[inline(always)]
pub fn linear_combination<const I: usize, R: AsRef<[f64]>>(out: &mut [f64], w: &[f64; I], k: &[R]) {
    let n = out.len();
    let k = cut::<I, R>(k, n);
    for (c, o) in out.iter_mut().enumerate() {
        *o = column_sum(w, &k, c);
    }
}

/// Weight 1 / (atol + rtol max(|x0|, |x1|)) of one component (HNW I, (4.10)).
#[inline]
pub fn inv_scale(atol: f64, rtol: f64, x0: f64, x1: f64) -> f64 {
    1.0 / (atol + rtol * x0.abs().max(x1.abs()))
}

/// Sum over i of (err_i / sk_i)^2 with sk_i from [`inv_scale`], over the given slices.
#[inline]
pub fn weighted_sum_sq(err: &[f64], x0: &[f64], x1: &[f64], atol: f64, rtol: f64) -> f64 {
    err.iter()
        .zip(x0)
        .zip(x1)
        .map(|((&e, &a), &b)| {
            let r = e * inv_scale(atol, rtol, a, b);
            r * r
        })
        .sum()
}

/// True if every entry is finite.
#[inline]
pub fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stage_value_is_x_plus_h_sum() {
        let k = [[1.0, 2.0], [10.0, 20.0], [100.0, 200.0]];
        let mut out = [0.0; 2];
        stage_value::<3, _>(&mut out, &[1.0, -1.0], 0.5, &[1.0, 0.0, 0.1], &k);
        assert_eq!(out, [1.0 + 0.5 * 11.0, -1.0 + 0.5 * 22.0]);
        // all weights zero: the increment is 0
        linear_combination::<2, _>(&mut out, &[0.0, 0.0], &k);
        assert_eq!(out, [0.0, 0.0]);
    }

    #[test]
    fn column_sums_add_stage_by_stage() {
        // The same operations as accumulating row by row: first term stored, then added.
        let k = [[0.1, -0.3], [0.7, 1e-17], [3.0, -2.5]];
        let w = [0.3, 0.0, -1.7];
        let mut acc = [0.0; 2];
        for c in 0..2 {
            acc[c] = w[0] * k[0][c];
            acc[c] += w[2] * k[2][c];
        }
        let mut out = [0.0; 2];
        linear_combination::<3, _>(&mut out, &w, &k);
        assert_eq!(out.map(f64::to_bits), acc.map(f64::to_bits));
        let mut st = Stages::new(3, 2);
        st.row_mut(2).copy_from_slice(&[5.0, 6.0]);
        st.copy_row(2, 0);
        assert_eq!(st.row(0), &[5.0, 6.0]);
        let [a, b, c] = st.rows_mut::<3>();
        assert_eq!((a.len(), b.len(), c.len()), (2, 2, 2));
    }

    #[test]
    fn weighted_norm() {
        let s = weighted_sum_sq(&[1.0, 2.0], &[0.0, -3.0], &[1.0, 1.0], 1.0, 1.0);
        assert_eq!(s, 0.25 + 0.25);
        assert!(all_finite(&[1.0, 2.0]) && !all_finite(&[1.0, f64::NAN]));
    }
}
