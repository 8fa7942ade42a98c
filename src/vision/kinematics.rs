//! Angles from marker pairs, and their rates and accelerations by the five-point difference
//! (seed 002, Sec. 5.1, with h the time between frames):
//!
//! ```text
//! f'(t)  = [f(t-2h) - 8 f(t-h) + 8 f(t+h) - f(t+2h)] / (12 h)
//! f''(t) = [-f(t-2h) + 16 f(t-h) - 30 f(t) + 16 f(t+h) - f(t+2h)] / (12 h^2)
//! ```
//!
//! and, in the first and last two frames, the one-sided five-point formulas of the same order
//! (Burden & Faires, Numerical Analysis, Sec. 4.1). A stencil that meets a gap gives NaN.

use super::markerset::AngleDef;
use super::track::{Flag, Track};

/// Angle of the line from pixel `a` to pixel `b` (image y down) from the image's vertical
/// (up), counter-clockwise positive, in (-pi, pi].
pub fn line_angle(a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy_up) = (b[0] - a[0], a[1] - b[1]);
    (-dx).atan2(dy_up)
}

/// Remove the 2 pi jumps of an angle series (NaNs are skipped over).
pub fn unwrap(values: &mut [f64]) {
    use std::f64::consts::PI;
    let mut last: Option<f64> = None;
    for v in values.iter_mut().filter(|v| v.is_finite()) {
        if let Some(l) = last {
            *v -= 2.0 * PI * ((*v - l) / (2.0 * PI)).round();
        }
        last = Some(*v);
    }
}

/// First and second derivatives of `f` sampled every `h` by five-point differences.
pub fn five_point(f: &[f64], h: f64) -> (Vec<f64>, Vec<f64>) {
    let n = f.len();
    let mut d1 = vec![f64::NAN; n];
    let mut d2 = vec![f64::NAN; n];
    if n < 5 {
        return (d1, d2);
    }
    let (h12, hh12) = (12.0 * h, 12.0 * h * h);
    for i in 0..n {
        // (first index of the stencil, weights of f', weights of f'')
        let (s, w1, w2): (usize, [f64; 5], [f64; 5]) = match i {
            0 => (0, [-25.0, 48.0, -36.0, 16.0, -3.0], [35.0, -104.0, 114.0, -56.0, 11.0]),
            1 => (0, [-3.0, -10.0, 18.0, -6.0, 1.0], [11.0, -20.0, 6.0, 4.0, -1.0]),
            _ if i + 2 < n => (i - 2, [1.0, -8.0, 0.0, 8.0, -1.0], [-1.0, 16.0, -30.0, 16.0, -1.0]),
            _ if i + 2 == n => (n - 5, [-1.0, 6.0, -18.0, 10.0, 3.0], [-1.0, 4.0, 6.0, -20.0, 11.0]),
            _ => (n - 5, [3.0, -16.0, 36.0, -48.0, 25.0], [11.0, -56.0, 114.0, -104.0, 35.0]),
        };
        let v = &f[s..s + 5];
        if v.iter().all(|x| x.is_finite()) {
            d1[i] = (0..5).map(|k| w1[k] * v[k]).sum::<f64>() / h12;
            d2[i] = (0..5).map(|k| w2[k] * v[k]).sum::<f64>() / hh12;
        }
    }
    (d1, d2)
}

/// One angle through the frames.
#[derive(Clone, Debug, PartialEq)]
pub struct AngleSeries {
    pub name: String,
    /// [rad]
    pub angle: Vec<f64>,
    /// [rad/s]
    pub rate: Vec<f64>,
    /// [rad/s^2]
    pub acc: Vec<f64>,
    /// Lost if either marker is lost, filled if either is filled, else found.
    pub flags: Vec<Flag>,
}

/// Each angle of `defs` from the tracks, with rate and acceleration at `fps` frames per second.
pub fn angle_series(defs: &[AngleDef], tracks: &[Track], fps: f64) -> Vec<AngleSeries> {
    defs.iter()
        .map(|d| {
            let (a, b) = (&tracks[d.from], &tracks[d.to]);
            let mut angle: Vec<f64> = a.px.iter().zip(&b.px).map(|(p, q)| line_angle(*p, *q)).collect();
            unwrap(&mut angle);
            let (rate, acc) = five_point(&angle, 1.0 / fps);
            let flags = a
                .flags
                .iter()
                .zip(&b.flags)
                .map(|(x, y)| match (x, y) {
                    (Flag::Lost, _) | (_, Flag::Lost) => Flag::Lost,
                    (Flag::Filled, _) | (_, Flag::Filled) => Flag::Filled,
                    _ => Flag::Found,
                })
                .collect();
            AngleSeries { name: d.name.clone(), angle, rate, acc, flags }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angle_convention_ccw_from_up() {
        use std::f64::consts::FRAC_PI_2;
        assert_eq!(line_angle([0.0, 10.0], [0.0, 0.0]), 0.0); // straight up the image
        assert!((line_angle([0.0, 0.0], [-5.0, 0.0]) - FRAC_PI_2).abs() < 1e-15); // to the left
        assert!((line_angle([0.0, 0.0], [5.0, 0.0]) + FRAC_PI_2).abs() < 1e-15); // to the right
        assert!((line_angle([0.0, 0.0], [-1.0, -1.0]) - FRAC_PI_2 / 2.0).abs() < 1e-15);
    }

    #[test]
    fn five_point_is_exact_on_quartics_everywhere() {
        // the five-point formulas are exact for polynomials of degree 4 (first derivative)
        // and 3 (second derivative, whose error term carries f^(5) at the ends)
        let h = 0.1;
        let f: Vec<f64> = (0..12)
            .map(|i| {
                let t = i as f64 * h;
                1.0 - 2.0 * t + 0.5 * t * t - 0.3 * t * t * t + 0.2 * t.powi(4)
            })
            .collect();
        let (d1, _) = five_point(&f, h);
        let g: Vec<f64> = (0..12)
            .map(|i| {
                let t = i as f64 * h;
                1.0 - 2.0 * t + 0.5 * t * t - 0.3 * t * t * t
            })
            .collect();
        let (_, d2c) = five_point(&g, h);
        for i in 0..12 {
            let t = i as f64 * h;
            let exact = -2.0 + t - 0.9 * t * t + 0.8 * t * t * t;
            assert!((d1[i] - exact).abs() < 1e-10, "f' at {i}: {} vs {exact}", d1[i]);
            assert!((d2c[i] - (1.0 - 1.8 * t)).abs() < 1e-8, "f'' at {i}: {}", d2c[i]);
        }
    }

    #[test]
    fn unwrap_removes_turns_and_gaps_give_nan_rates() {
        let mut v = vec![3.0, 3.1, -3.1, f64::NAN, -3.0];
        unwrap(&mut v);
        assert!((v[2] - (2.0 * std::f64::consts::PI - 3.1)).abs() < 1e-12);
        assert!(v[4] > 3.0);
        let (d1, _) = five_point(&[0.0, 1.0, f64::NAN, 3.0, 4.0, 5.0, 6.0, 7.0], 1.0);
        assert!(d1[0].is_nan() && d1[4].is_nan());
        assert!((d1[5] - 1.0).abs() < 1e-12);
    }
}
