//! Derivatives of uniformly sampled signals by the five-point differences of seed 002 (Sec. 5.1,
//! with h the time between samples):
//!
//! ```text
//! x'_i  = (x_{i-2} - 8 x_{i-1} + 8 x_{i+1} - x_{i+2}) / (12 h)
//! x''_i = (-x_{i-2} + 16 x_{i-1} - 30 x_i + 16 x_{i+1} - x_{i+2}) / (12 h^2)
//! ```
//!
//! and, at the first and last two samples, the one-sided five-point formulas of the same order
//! (Burden & Faires, Numerical Analysis, Sec. 4.1). A stencil that meets a non-finite sample
//! gives NaN.

/// First and second derivatives of `x` sampled every `h` (all NaN for fewer than five samples).
pub fn five_point(x: &[f64], h: f64) -> (Vec<f64>, Vec<f64>) {
    let n = x.len();
    let mut d1 = vec![f64::NAN; n];
    let mut d2 = vec![f64::NAN; n];
    if n < 5 {
        return (d1, d2);
    }
    let (h12, hh12) = (12.0 * h, 12.0 * h * h);
    for i in 0..n {
        // (first index of the stencil, weights of x', weights of x'')
        let (s, w1, w2): (usize, [f64; 5], [f64; 5]) = match i {
            0 => (0, [-25.0, 48.0, -36.0, 16.0, -3.0], [35.0, -104.0, 114.0, -56.0, 11.0]),
            1 => (0, [-3.0, -10.0, 18.0, -6.0, 1.0], [11.0, -20.0, 6.0, 4.0, -1.0]),
            _ if i + 2 < n => (i - 2, [1.0, -8.0, 0.0, 8.0, -1.0], [-1.0, 16.0, -30.0, 16.0, -1.0]),
            _ if i + 2 == n => (n - 5, [-1.0, 6.0, -18.0, 10.0, 3.0], [-1.0, 4.0, 6.0, -20.0, 11.0]),
            _ => (n - 5, [3.0, -16.0, 36.0, -48.0, 25.0], [11.0, -56.0, 114.0, -104.0, 35.0]),
        };
        let v = &x[s..s + 5];
        if v.iter().all(|x| x.is_finite()) {
            d1[i] = (0..5).map(|k| w1[k] * v[k]).sum::<f64>() / h12;
            d2[i] = (0..5).map(|k| w2[k] * v[k]).sum::<f64>() / hh12;
        }
    }
    (d1, d2)
}

#[cfg(test)]
mod tests {
    use super::five_point;

    #[test]
    fn exact_on_low_order_polynomials_everywhere() {
        // x' is exact for degree 4 and x'' for degree 3 (the one-sided x'' carries x^(5)),
        // the end samples included
        let h = 0.1;
        let at = |i: usize| i as f64 * h;
        let quartic: Vec<f64> = (0..12)
            .map(|i| {
                let t = at(i);
                1.0 - 2.0 * t + 0.5 * t * t - 0.3 * t * t * t + 0.2 * t.powi(4)
            })
            .collect();
        let cubic: Vec<f64> = (0..12)
            .map(|i| {
                let t = at(i);
                1.0 - 2.0 * t + 0.5 * t * t - 0.3 * t * t * t
            })
            .collect();
        let (d1, _) = five_point(&quartic, h);
        let (_, d2) = five_point(&cubic, h);
        for i in 0..12 {
            let t = at(i);
            let exact = -2.0 + t - 0.9 * t * t + 0.8 * t * t * t;
            assert!((d1[i] - exact).abs() < 1e-10, "x' at {i}: {} vs {exact}", d1[i]);
            assert!((d2[i] - (1.0 - 1.8 * t)).abs() < 1e-8, "x'' at {i}: {}", d2[i]);
        }
    }

    #[test]
    fn a_stencil_across_a_gap_gives_nan() {
        let (d1, _) = five_point(&[0.0, 1.0, f64::NAN, 3.0, 4.0, 5.0, 6.0, 7.0], 1.0);
        assert!(d1[0].is_nan() && d1[4].is_nan());
        assert!((d1[5] - 1.0).abs() < 1e-12);
        assert!(five_point(&[1.0; 4], 1.0).0.iter().all(|v| v.is_nan()));
    }
}
