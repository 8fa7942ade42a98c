//! Filling gaps (NaN runs) in a sampled signal: linear, natural cubic spline, and the local
//! linear regression of seed 002 (a least-squares line through the samples on both sides of
//! an occlusion, evaluated in the gap). Samples before the first or after the last finite one
//! take the nearest finite value.

use super::interp::linear_at;

/// How to fill a gap.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GapFill {
    Linear,
    CubicSpline,
    /// Least-squares line through up to `window` finite samples on each side of the gap.
    Regression {
        window: usize,
    },
}

/// Fill the non-finite samples of `x` (sampled at `t`). `None` if fewer than two are finite.
pub fn fill_gaps(t: &[f64], x: &[f64], how: GapFill) -> Option<Vec<f64>> {
    let (tv, xv): (Vec<f64>, Vec<f64>) =
        t.iter().zip(x).filter(|(_, v)| v.is_finite()).map(|(a, b)| (*a, *b)).unzip();
    if tv.len() < 2 {
        return None;
    }
    if tv.len() == x.len() {
        return Some(x.to_vec());
    }
    let mut out = x.to_vec();
    match how {
        GapFill::Linear => {
            let filled = linear_at(&tv, &xv, t);
            for (o, f) in out.iter_mut().zip(filled) {
                if !o.is_finite() {
                    *o = f;
                }
            }
        }
        GapFill::CubicSpline => {
            let s = NaturalSpline::new(&tv, &xv);
            for (i, o) in out.iter_mut().enumerate() {
                if !o.is_finite() {
                    *o = s.at(t[i]);
                }
            }
        }
        GapFill::Regression { window } => {
            let window = window.max(1);
            let mut i = 0;
            while i < x.len() {
                if x[i].is_finite() {
                    i += 1;
                    continue;
                }
                let start = i;
                while i < x.len() && !x[i].is_finite() {
                    i += 1;
                }
                let before = (0..start).rev().filter(|&k| x[k].is_finite()).take(window);
                let after = (i..x.len()).filter(|&k| x[k].is_finite()).take(window);
                let idx: Vec<usize> = before.chain(after).collect();
                let (a, b) = least_squares_line(idx.iter().map(|&k| (t[k], x[k])));
                for k in start..i {
                    out[k] = a + b * t[k];
                }
            }
        }
    }
    // Ends: the nearest finite value.
    let first = x.iter().position(|v| v.is_finite())?;
    let last = x.iter().rposition(|v| v.is_finite())?;
    for o in &mut out[..first] {
        *o = x[first];
    }
    for o in &mut out[last + 1..] {
        *o = x[last];
    }
    Some(out)
}

/// `x = a + b t` by least squares through the points `(t, x)`; a constant if only one sample
/// or all at one time.
pub fn least_squares_line(pts: impl Iterator<Item = (f64, f64)>) -> (f64, f64) {
    let pts: Vec<(f64, f64)> = pts.collect();
    let n = pts.len() as f64;
    let mt = pts.iter().map(|p| p.0).sum::<f64>() / n;
    let mx = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let stt: f64 = pts.iter().map(|p| (p.0 - mt) * (p.0 - mt)).sum();
    let stx: f64 = pts.iter().map(|p| (p.0 - mt) * (p.1 - mx)).sum();
    if stt == 0.0 {
        return (mx, 0.0);
    }
    let b = stx / stt;
    (mx - b * mt, b)
}

/// Coefficients `c_0..c_d` of the degree-`d` polynomial `x = sum c_j (t - t0)^j` closest to
/// the points `(t, x)` in least squares (the normal equations, solved by Gaussian elimination
/// with partial pivoting), or `None` with fewer than `d + 1` points or a singular system.
/// Centring at `t0` (a time among the points) keeps the equations well conditioned. Degree 1
/// is [`least_squares_line`]'s line, about `t0`.
pub fn least_squares_polynomial(t: &[f64], x: &[f64], degree: usize, t0: f64) -> Option<Vec<f64>> {
    let m = degree + 1;
    if t.len() < m {
        return None;
    }
    // augmented normal equations [A^T A | A^T x]
    let mut a = vec![vec![0.0; m + 1]; m];
    for (ti, xi) in t.iter().zip(x) {
        let powers: Vec<f64> = (0..m).map(|j| (ti - t0).powi(j as i32)).collect();
        for r in 0..m {
            for c in 0..m {
                a[r][c] += powers[r] * powers[c];
            }
            a[r][m] += powers[r] * xi;
        }
    }
    for i in 0..m {
        let pivot = (i..m).max_by(|&p, &q| a[p][i].abs().total_cmp(&a[q][i].abs()))?;
        if a[pivot][i].abs() < 1e-300 {
            return None;
        }
        a.swap(i, pivot);
        let (upper, lower) = a.split_at_mut(i + 1);
        let row_i = &upper[i];
        for row in lower.iter_mut() {
            let f = row[i] / row_i[i];
            for (x, p) in row[i..].iter_mut().zip(&row_i[i..]) {
                *x -= f * p;
            }
        }
    }
    let mut coef = vec![0.0; m];
    for i in (0..m).rev() {
        let tail: f64 = (i + 1..m).map(|j| a[i][j] * coef[j]).sum();
        coef[i] = (a[i][m] - tail) / a[i][i];
    }
    Some(coef)
}

/// The natural cubic spline through `(t_k, x_k)`, `t` increasing: second derivatives `M_k`
/// from the tridiagonal system `h_{k-1} M_{k-1} + 2 (h_{k-1} + h_k) M_k + h_k M_{k+1} =
/// 6 (d_k - d_{k-1})`, `d_k` the slope of interval k, with `M_0 = M_n = 0` (de Boor, A
/// Practical Guide to Splines, ch. IV).
#[derive(Debug, Clone)]
pub struct NaturalSpline {
    t: Vec<f64>,
    x: Vec<f64>,
    m: Vec<f64>,
}

impl NaturalSpline {
    /// The spline through at least one point.
    pub fn new(t: &[f64], x: &[f64]) -> NaturalSpline {
        debug_assert!(!t.is_empty() && t.len() == x.len());
        let n = t.len();
        let mut m = vec![0.0; n];
        if n >= 3 {
            let mut c = vec![0.0; n];
            let mut d = vec![0.0; n];
            for i in 1..n - 1 {
                let h0 = t[i] - t[i - 1];
                let h1 = t[i + 1] - t[i];
                let diag = 2.0 * (h0 + h1);
                let rhs = 6.0 * ((x[i + 1] - x[i]) / h1 - (x[i] - x[i - 1]) / h0);
                let denom = diag - h0 * c[i - 1];
                c[i] = h1 / denom;
                d[i] = (rhs - h0 * d[i - 1]) / denom;
            }
            for i in (1..n - 1).rev() {
                m[i] = d[i] - c[i] * m[i + 1];
            }
        }
        NaturalSpline { t: t.to_vec(), x: x.to_vec(), m }
    }

    /// The spline's value at `at` (the end intervals' cubics continued outside `t`).
    pub fn at(&self, at: f64) -> f64 {
        let (t, x, m) = (&self.t, &self.x, &self.m);
        if t.len() == 1 {
            return x[0];
        }
        let k = t.partition_point(|&v| v <= at).clamp(1, t.len() - 1) - 1;
        let h = t[k + 1] - t[k];
        let a = (t[k + 1] - at) / h;
        let b = (at - t[k]) / h;
        a * x[k] + b * x[k + 1] + ((a * a * a - a) * m[k] + (b * b * b - b) * m[k + 1]) * h * h / 6.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_method_restores_what_it_can_represent() {
        let t: Vec<f64> = (0..40).map(|i| i as f64 * 0.01).collect();
        let line: Vec<f64> = t.iter().map(|t| 2.0 - 3.0 * t).collect();
        let cubic: Vec<f64> = t.iter().map(|t| (3.0 * t).sin()).collect();
        let holed = |v: &[f64]| {
            let mut h = v.to_vec();
            for x in &mut h[10..15] {
                *x = f64::NAN;
            }
            h
        };
        for how in [GapFill::Linear, GapFill::CubicSpline, GapFill::Regression { window: 5 }] {
            let f = fill_gaps(&t, &holed(&line), how).unwrap();
            assert!(f.iter().zip(&line).all(|(a, b)| (a - b).abs() < 1e-12), "{how:?}");
        }
        let s = fill_gaps(&t, &holed(&cubic), GapFill::CubicSpline).unwrap();
        assert!(s.iter().zip(&cubic).all(|(a, b)| (a - b).abs() < 1e-5));
        assert!(fill_gaps(&t, &[f64::NAN; 40], GapFill::Linear).is_none());
    }

    #[test]
    fn least_squares_polynomial_reproduces_a_cubic_and_agrees_with_the_line() {
        let t: Vec<f64> = [0.0, 1.0, 2.0, 3.0, 9.0, 10.0, 11.0, 12.0].to_vec();
        let cubic = |x: f64| 2.0 - 0.5 * x + 0.25 * x * x - 0.02 * x * x * x;
        let x: Vec<f64> = t.iter().map(|&v| cubic(v)).collect();
        let c = least_squares_polynomial(&t, &x, 3, 6.0).unwrap();
        let at = |v: f64| c.iter().enumerate().map(|(j, cj)| cj * (v - 6.0).powi(j as i32)).sum::<f64>();
        for v in [4.0, 6.0, 8.0] {
            assert!((at(v) - cubic(v)).abs() < 1e-10, "{v}: {} vs {}", at(v), cubic(v));
        }
        let (a, b) = least_squares_line(t.iter().copied().zip(x.iter().copied()));
        let line = least_squares_polynomial(&t, &x, 1, 0.0).unwrap();
        assert!((line[0] - a).abs() < 1e-10 && (line[1] - b).abs() < 1e-10);
        assert!(least_squares_polynomial(&t[..3], &x[..3], 3, 0.0).is_none());
    }
}
