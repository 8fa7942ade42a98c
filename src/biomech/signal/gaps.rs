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
            let m = natural_spline_second_derivatives(&tv, &xv);
            for (i, o) in out.iter_mut().enumerate() {
                if !o.is_finite() {
                    *o = spline_at(&tv, &xv, &m, t[i]);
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

/// `x = a + b t` by least squares; a constant if only one sample or all at one time.
fn least_squares_line(pts: impl Iterator<Item = (f64, f64)>) -> (f64, f64) {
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

/// Second derivatives of the natural cubic spline through `(t, x)` (tridiagonal solve).
fn natural_spline_second_derivatives(t: &[f64], x: &[f64]) -> Vec<f64> {
    let n = t.len();
    let mut m = vec![0.0; n];
    if n < 3 {
        return m;
    }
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
    m
}

fn spline_at(t: &[f64], x: &[f64], m: &[f64], at: f64) -> f64 {
    let k = t.partition_point(|&v| v <= at).clamp(1, t.len() - 1) - 1;
    let h = t[k + 1] - t[k];
    let a = (t[k + 1] - at) / h;
    let b = (at - t[k]) / h;
    a * x[k] + b * x[k + 1] + ((a * a * a - a) * m[k] + (b * b * b - b) * m[k + 1]) * h * h / 6.0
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
}
