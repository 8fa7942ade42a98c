//! Gap filling for hidden markers: seed 002's linear regression ("Linear Regression method is
//! used to obtain closest datum to the unknown data" when the near leg hides the far leg's
//! markers), or a natural cubic spline, each through the frames found beside the gap. A gap
//! longer than the limit, or without enough frames on both sides, stays a gap: nothing is
//! extrapolated.

use super::markerset::{FillMethod, TrackingLimits};
use super::track::{Flag, Track};

/// Fill the gaps of `track` (times are frame indices); returns the number of frames filled.
pub fn fill_gaps(track: &mut Track, limits: &TrackingLimits) -> usize {
    if limits.fill == FillMethod::None {
        return 0;
    }
    let n = track.flags.len();
    let found = |i: usize, t: &Track| t.flags[i] == Flag::Found;
    let mut filled = 0;
    let mut i = 0;
    while i < n {
        if found(i, track) {
            i += 1;
            continue;
        }
        let start = i;
        while i < n && !found(i, track) {
            i += 1;
        }
        let end = i; // gap is start..end
        if end - start > limits.max_gap || start == 0 || end == n {
            continue;
        }
        let before: Vec<usize> =
            (0..start).rev().take_while(|&k| found(k, track)).take(limits.fill_support).collect();
        let after: Vec<usize> = (end..n).take_while(|&k| found(k, track)).take(limits.fill_support).collect();
        if before.len() < 2 || after.len() < 2 {
            continue;
        }
        let support: Vec<usize> = before.into_iter().rev().chain(after).collect();
        let t: Vec<f64> = support.iter().map(|&k| k as f64).collect();
        for c in 0..2 {
            let v: Vec<f64> = support.iter().map(|&k| track.px[k][c]).collect();
            let values: Vec<f64> = match limits.fill {
                FillMethod::Linear => {
                    let (a, b) = linear_regression(&t, &v);
                    (start..end).map(|k| a + b * k as f64).collect()
                }
                _ => {
                    let s = NaturalSpline::new(&t, &v);
                    (start..end).map(|k| s.eval(k as f64)).collect()
                }
            };
            for (k, val) in (start..end).zip(values) {
                track.px[k][c] = val;
            }
        }
        for k in start..end {
            track.flags[k] = Flag::Filled;
        }
        filled += end - start;
    }
    filled
}

/// Least-squares line `v = a + b t`.
pub fn linear_regression(t: &[f64], v: &[f64]) -> (f64, f64) {
    let n = t.len() as f64;
    let (mt, mv) = (t.iter().sum::<f64>() / n, v.iter().sum::<f64>() / n);
    let sxy: f64 = t.iter().zip(v).map(|(a, b)| (a - mt) * (b - mv)).sum();
    let sxx: f64 = t.iter().map(|a| (a - mt).powi(2)).sum();
    let b = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    (mv - b * mt, b)
}

/// The natural cubic spline through `(t_k, v_k)`, `t` increasing: second derivatives `M_k`
/// from the tridiagonal system `h_{k-1} M_{k-1} + 2 (h_{k-1} + h_k) M_k + h_k M_{k+1} =
/// 6 (d_k - d_{k-1})` with `M_0 = M_n = 0` (de Boor, A Practical Guide to Splines, ch. IV).
pub struct NaturalSpline {
    t: Vec<f64>,
    v: Vec<f64>,
    m: Vec<f64>,
}

impl NaturalSpline {
    pub fn new(t: &[f64], v: &[f64]) -> NaturalSpline {
        let n = t.len();
        let mut m = vec![0.0; n];
        if n >= 3 {
            let h: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
            let d: Vec<f64> = (0..n - 1).map(|k| (v[k + 1] - v[k]) / h[k]).collect();
            // Thomas algorithm on the interior unknowns M_1..M_{n-2}
            let k = n - 2;
            let mut diag: Vec<f64> = (1..=k).map(|i| 2.0 * (h[i - 1] + h[i])).collect();
            let mut rhs: Vec<f64> = (1..=k).map(|i| 6.0 * (d[i] - d[i - 1])).collect();
            for i in 1..k {
                let w = h[i] / diag[i - 1];
                diag[i] -= w * h[i];
                rhs[i] -= w * rhs[i - 1];
            }
            for i in (0..k).rev() {
                let upper = if i + 1 < k { h[i + 1] * m[i + 2] } else { 0.0 };
                m[i + 1] = (rhs[i] - upper) / diag[i];
            }
        }
        NaturalSpline { t: t.to_vec(), v: v.to_vec(), m }
    }

    pub fn eval(&self, x: f64) -> f64 {
        let n = self.t.len();
        if n == 1 {
            return self.v[0];
        }
        let k = self.t.partition_point(|&tk| tk <= x).clamp(1, n - 1) - 1;
        let h = self.t[k + 1] - self.t[k];
        let (a, b) = ((self.t[k + 1] - x) / h, (x - self.t[k]) / h);
        a * self.v[k]
            + b * self.v[k + 1]
            + ((a * a * a - a) * self.m[k] + (b * b * b - b) * self.m[k + 1]) * h * h / 6.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spline_reproduces_a_line_and_interpolates_a_cubic_closely() {
        let t = [0.0, 1.0, 2.0, 6.0, 7.0, 8.0];
        let line: Vec<f64> = t.iter().map(|x| 2.0 - 0.5 * x).collect();
        let s = NaturalSpline::new(&t, &line);
        for x in [0.5, 3.0, 4.5, 7.5] {
            assert!((s.eval(x) - (2.0 - 0.5 * x)).abs() < 1e-12);
        }
        let (a, b) = linear_regression(&t, &line);
        assert!((a - 2.0).abs() < 1e-12 && (b + 0.5).abs() < 1e-12);
        // through the knots exactly
        let sine: Vec<f64> = t.iter().map(|x| (0.3 * x).sin()).collect();
        let s = NaturalSpline::new(&t, &sine);
        for (x, v) in t.iter().zip(&sine) {
            assert!((s.eval(*x) - v).abs() < 1e-12);
        }
        assert!((s.eval(4.0) - (1.2f64).sin()).abs() < 0.01);
    }

    #[test]
    fn a_long_gap_stays_a_gap_and_the_edges_are_not_extrapolated() {
        let limits = TrackingLimits {
            max_jump: 10.0,
            max_gap: 3,
            fill_support: 4,
            fill: FillMethod::Spline,
            partial: 0.8,
            lowpass_hz: None,
        };
        let n = 20;
        let mut t = Track {
            name: "m".into(),
            px: (0..n).map(|i| [i as f64, 2.0 * i as f64]).collect(),
            area: vec![10.0; n],
            flags: vec![Flag::Found; n],
        };
        for i in [0, 5, 6, 7, 12, 13, 14, 15] {
            t.flags[i] = Flag::Lost;
            t.px[i] = [f64::NAN; 2];
        }
        assert_eq!(fill_gaps(&mut t, &limits), 3);
        assert_eq!(t.flags[0], Flag::Lost);
        assert!(t.px[0][0].is_nan());
        for i in 5..8 {
            assert_eq!(t.flags[i], Flag::Filled);
            assert!((t.px[i][0] - i as f64).abs() < 1e-9 && (t.px[i][1] - 2.0 * i as f64).abs() < 1e-9);
        }
        for i in 12..16 {
            assert_eq!(t.flags[i], Flag::Lost);
            assert!(t.px[i][1].is_nan());
        }
    }
}
