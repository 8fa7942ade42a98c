//! Time normalisation of each stride (foot strike to the next foot strike of the same foot) to
//! 0-100 % of the gait cycle, and the mean and standard deviation across strides.

use super::signal::interp::linear_at;

/// Mean and sample standard deviation at each percent of the cycle.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Band {
    pub percent: Vec<f64>,
    pub mean: Vec<f64>,
    pub sd: Vec<f64>,
    pub strides: usize,
}

/// The strides `[strikes[k], strikes[k+1]]` that lie inside the samples.
pub fn strides(t: &[f64], strikes: &[f64]) -> Vec<(f64, f64)> {
    let (Some(&t0), Some(&t1)) = (t.first(), t.last()) else { return Vec::new() };
    strikes.windows(2).filter(|w| w[0] >= t0 && w[1] <= t1 && w[1] > w[0]).map(|w| (w[0], w[1])).collect()
}

/// `x` over each stride, resampled at `points` equally spaced percents (0 and 100 included).
pub fn per_stride(t: &[f64], x: &[f64], strides: &[(f64, f64)], points: usize) -> Vec<Vec<f64>> {
    strides
        .iter()
        .map(|&(a, b)| {
            let at: Vec<f64> = (0..points).map(|k| a + (b - a) * k as f64 / (points - 1) as f64).collect();
            linear_at(t, x, &at)
        })
        .collect()
}

/// Mean and standard deviation (n - 1) across the curves of equal length.
pub fn mean_sd(curves: &[Vec<f64>]) -> Band {
    let points = curves.first().map_or(0, Vec::len);
    let n = curves.len();
    let mut b = Band {
        percent: (0..points).map(|k| 100.0 * k as f64 / (points.max(2) - 1) as f64).collect(),
        mean: vec![0.0; points],
        sd: vec![0.0; points],
        strides: n,
    };
    for k in 0..points {
        let m = curves.iter().map(|c| c[k]).sum::<f64>() / n as f64;
        let v =
            if n > 1 { curves.iter().map(|c| (c[k] - m).powi(2)).sum::<f64>() / (n - 1) as f64 } else { 0.0 };
        b.mean[k] = m;
        b.sd[k] = v.sqrt();
    }
    b
}

/// Stance as a percent of each stride: the first foot off inside each stride.
pub fn stance_percent(strides: &[(f64, f64)], offs: &[f64]) -> Vec<f64> {
    strides
        .iter()
        .filter_map(|&(a, b)| offs.iter().find(|&&o| o > a && o < b).map(|o| 100.0 * (o - a) / (b - a)))
        .collect()
}

/// Mean and sample standard deviation of numbers.
pub fn mean_and_sd(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let m = v.iter().sum::<f64>() / n;
    let s =
        if v.len() > 1 { (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0)).sqrt() } else { 0.0 };
    (m, s)
}
