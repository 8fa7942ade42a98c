//! Derivatives of uniformly sampled signals by the five-point central difference of seed 002:
//! `x'_i = (x_{i-2} - 8 x_{i-1} + 8 x_{i+1} - x_{i+2}) / (12 h)` and
//! `x''_i = (-x_{i-2} + 16 x_{i-1} - 30 x_i + 16 x_{i+1} - x_{i+2}) / (12 h^2)`, fourth-order;
//! the two samples at each end use the three-point second-order formulas.

/// First and second derivatives of `x` sampled every `h`.
pub fn five_point(x: &[f64], h: f64) -> (Vec<f64>, Vec<f64>) {
    let n = x.len();
    let mut d1 = vec![0.0; n];
    let mut d2 = vec![0.0; n];
    if n < 3 {
        return (d1, d2);
    }
    for i in 0..n {
        if i >= 2 && i + 2 < n {
            d1[i] = (x[i - 2] - 8.0 * x[i - 1] + 8.0 * x[i + 1] - x[i + 2]) / (12.0 * h);
            d2[i] = (-x[i - 2] + 16.0 * x[i - 1] - 30.0 * x[i] + 16.0 * x[i + 1] - x[i + 2]) / (12.0 * h * h);
        } else if i == 0 {
            d1[i] = (-3.0 * x[0] + 4.0 * x[1] - x[2]) / (2.0 * h);
            d2[i] = (x[0] - 2.0 * x[1] + x[2]) / (h * h);
        } else if i == n - 1 {
            d1[i] = (3.0 * x[i] - 4.0 * x[i - 1] + x[i - 2]) / (2.0 * h);
            d2[i] = (x[i] - 2.0 * x[i - 1] + x[i - 2]) / (h * h);
        } else {
            d1[i] = (x[i + 1] - x[i - 1]) / (2.0 * h);
            d2[i] = (x[i + 1] - 2.0 * x[i] + x[i - 1]) / (h * h);
        }
    }
    (d1, d2)
}

#[cfg(test)]
mod tests {
    #[test]
    fn exact_on_a_quartic_in_the_interior() {
        let h = 0.1;
        let x: Vec<f64> = (0..20).map(|i| (i as f64 * h).powi(3)).collect();
        let (d1, d2) = super::five_point(&x, h);
        for i in 2..18 {
            let t = i as f64 * h;
            assert!((d1[i] - 3.0 * t * t).abs() < 1e-10);
            assert!((d2[i] - 6.0 * t).abs() < 1e-9);
        }
    }
}
