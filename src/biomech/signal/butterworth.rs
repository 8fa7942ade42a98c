//! Zero-lag second-order Butterworth low-pass as a state equation, with its own analytic first
//! and second derivatives (van den Bogert's `rtfilter`/`myfiltfilt`, GaitAnalysisToolKit 0.2.0,
//! `leg2d`). The filter
//!
//! `y'' = a (x - y) - b y'`, `a = (2 pi f_c)^2`, `b = sqrt(2) 2 pi f_c`,
//!
//! is stepped per sample with the trapezoidal rule, so the time stamps may be irregular. It runs
//! backwards and then forwards; the two passes make it zero-lag, and the cut-off of each pass is
//! raised to `f_c = f_0 / 0.802` so that the pair cuts at `f_0` (Winter 2009, "Biomechanics and
//! Motor Control of Human Movement", 4th ed., sec. 2.2.4.4: the correction for a dual pass of a
//! second-order filter). y, y' and y'' come from the forward pass.

/// How the second (forward) pass starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PassStart {
    /// Reset to the first sample (y = x, y' = y'' = 0): the clean zero-lag filter.
    Reset,
    /// Continue from the backward pass's final state, as `myfiltfilt.m` (2013) does: its reset
    /// test (time does not increase) never fires because the forward pass starts at +t1 after
    /// the backward pass ended at -t1, so the first forward step integrates over h = 2 t1.
    Leg2d,
}

/// A filtered signal and its derivatives at the input's time stamps.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Filtered {
    pub y: Vec<f64>,
    pub dy: Vec<f64>,
    pub ddy: Vec<f64>,
}

/// The running filter (`rtfilter`).
#[derive(Debug, Clone, Copy)]
struct StateFilter {
    a: f64,
    b: f64,
    t: f64,
    x: f64,
    y: f64,
    dy: f64,
    started: bool,
}

impl StateFilter {
    fn new(cutoff_hz: f64) -> StateFilter {
        let w = 2.0 * std::f64::consts::PI * cutoff_hz / 0.802;
        StateFilter {
            a: w * w,
            b: std::f64::consts::SQRT_2 * w,
            t: 0.0,
            x: 0.0,
            y: 0.0,
            dy: 0.0,
            started: false,
        }
    }

    /// One sample: (y, y', y'') at time `t`.
    fn step(&mut self, t: f64, x: f64) -> (f64, f64, f64) {
        if !self.started || t <= self.t {
            *self = StateFilter { t, x, y: x, dy: 0.0, started: true, ..*self };
            return (x, 0.0, 0.0);
        }
        let (a, b) = (self.a, self.b);
        let h = t - self.t;
        let d = 4.0 + 2.0 * h * b + h * h * a;
        let xs = x + self.x;
        let y = ((4.0 + 2.0 * h * b - h * h * a) * self.y + 4.0 * h * self.dy + h * h * a * xs) / d;
        let dy = (-4.0 * h * a * self.y + (4.0 - 2.0 * h * b - h * h * a) * self.dy + 2.0 * h * a * xs) / d;
        let ddy = (dy - self.dy) / h;
        *self = StateFilter { t, x, y, dy, ..*self };
        (y, dy, ddy)
    }
}

/// Filter `x` sampled at times `t` (increasing) with cut-off `cutoff_hz` (of the pair of passes).
pub fn lowpass(t: &[f64], x: &[f64], cutoff_hz: f64, start: PassStart) -> Filtered {
    let n = t.len();
    let mut out =
        Filtered { y: Vec::with_capacity(n), dy: Vec::with_capacity(n), ddy: Vec::with_capacity(n) };
    both_passes(t, x, cutoff_hz, start, |(y, dy, ddy)| {
        out.y.push(y);
        out.dy.push(dy);
        out.ddy.push(ddy);
    });
    out
}

/// The filtered signal alone, without its derivatives (the same numbers as `lowpass(..).y`).
pub fn lowpass_values(t: &[f64], x: &[f64], cutoff_hz: f64, start: PassStart) -> Vec<f64> {
    let mut y = Vec::with_capacity(t.len());
    both_passes(t, x, cutoff_hz, start, |(v, _, _)| y.push(v));
    y
}

/// The backward pass, then the forward pass handing each sample's (y, y', y'') to `out`.
fn both_passes(t: &[f64], x: &[f64], cutoff_hz: f64, start: PassStart, mut out: impl FnMut((f64, f64, f64))) {
    debug_assert_eq!(t.len(), x.len());
    let n = t.len();
    let mut f = StateFilter::new(cutoff_hz);
    let mut back = vec![0.0; n];
    for k in (0..n).rev() {
        back[k] = f.step(-t[k], x[k]).0;
    }
    if start == PassStart::Reset {
        f = StateFilter::new(cutoff_hz);
    }
    for k in 0..n {
        out(f.step(t[k], back[k]));
    }
}

/// Filter only the finite samples, at their own times, then interpolate y, y' and y''
/// linearly back onto every time stamp (`leg2d` step 2: gaps are filled after filtering).
/// `None` if fewer than two samples are finite.
pub fn lowpass_with_gaps(t: &[f64], x: &[f64], cutoff_hz: f64, start: PassStart) -> Option<Filtered> {
    if x.iter().all(|v| v.is_finite()) {
        return Some(lowpass(t, x, cutoff_hz, start));
    }
    let (tv, xv): (Vec<f64>, Vec<f64>) =
        t.iter().zip(x).filter(|(_, v)| v.is_finite()).map(|(a, b)| (*a, *b)).unzip();
    if tv.len() < 2 {
        return None;
    }
    let f = lowpass(&tv, &xv, cutoff_hz, start);
    let interp = |v: &[f64]| super::interp::linear_at(&tv, v, t);
    Some(Filtered { y: interp(&f.y), dy: interp(&f.dy), ddy: interp(&f.ddy) })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn passes_a_constant_and_a_slow_ramp_unchanged() {
        let t: Vec<f64> = (0..500).map(|i| i as f64 * 0.01).collect();
        let c = lowpass(&t, &vec![3.0; 500], 6.0, PassStart::Reset);
        assert!(c.y.iter().all(|y| (y - 3.0).abs() < 1e-12));
        assert!(c.dy.iter().all(|d| d.abs() < 1e-12));
        // A sine well below the cut-off keeps its amplitude; its derivative is the filter's own.
        let x: Vec<f64> = t.iter().map(|t| (2.0 * std::f64::consts::PI * 0.5 * t).sin()).collect();
        let s = lowpass(&t, &x, 6.0, PassStart::Reset);
        for k in 100..400 {
            assert!((s.y[k] - x[k]).abs() < 2e-3, "{k}: {} vs {}", s.y[k], x[k]);
            let dx = std::f64::consts::PI * (std::f64::consts::PI * t[k]).cos();
            assert!((s.dy[k] - dx).abs() < 1e-2, "{k}: {} vs {dx}", s.dy[k]);
        }
    }

    #[test]
    fn the_pair_of_passes_halves_the_power_at_the_cut_off() {
        // Winter's correction: each pass has |H|^2 = 1 / (1 + (f / f_c)^4) with
        // (f_0 / f_c)^4 = 0.802^4 = sqrt(2) - 1, so the pair's amplitude at f_0 is 1/sqrt(2).
        let f0 = 6.0;
        let t: Vec<f64> = (0..4000).map(|i| i as f64 * 0.001).collect();
        let x: Vec<f64> = t.iter().map(|t| (2.0 * std::f64::consts::PI * f0 * t).sin()).collect();
        let s = lowpass(&t, &x, f0, PassStart::Reset);
        let amp = s.y[1000..3000].iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        assert!((amp - std::f64::consts::FRAC_1_SQRT_2).abs() < 0.02, "gain at f0 {amp}");
    }
}
