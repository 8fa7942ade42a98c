//! Zero-lag low-pass filter for marker coordinates before differentiation: a second-order
//! Butterworth run forwards and backwards, its cutoff corrected for the two passes
//! (Winter, Biomechanics and Motor Control of Human Movement, 4th ed. 2009, Sec. 3.4.4:
//! f_c / 0.802), over each run of frames without a gap, the ends padded by odd reflection.

/// Low-pass `x` (sampled at `fs`) at `fc` [Hz], in place, over each run of finite values.
pub fn lowpass(x: &mut [f64], fs: f64, fc: f64) {
    let mut i = 0;
    while i < x.len() {
        if !x[i].is_finite() {
            i += 1;
            continue;
        }
        let start = i;
        while i < x.len() && x[i].is_finite() {
            i += 1;
        }
        if i - start >= 4 {
            filtfilt(&mut x[start..i], fs, fc);
        }
    }
}

/// Coefficients `(b0, b1, b2, a1, a2)` of a second-order Butterworth low-pass (bilinear
/// transform with pre-warping).
fn butterworth(fs: f64, fc: f64) -> [f64; 5] {
    let k = (std::f64::consts::PI * (fc / 0.802).min(0.45 * fs) / fs).tan();
    let s2 = std::f64::consts::SQRT_2;
    let norm = 1.0 / (1.0 + s2 * k + k * k);
    let b0 = k * k * norm;
    [b0, 2.0 * b0, b0, 2.0 * (k * k - 1.0) * norm, (1.0 - s2 * k + k * k) * norm]
}

fn pass(x: &mut [f64], c: &[f64; 5]) {
    let (mut x1, mut x2, mut y1, mut y2) = (x[0], x[0], x[0], x[0]);
    for v in x.iter_mut() {
        let y = c[0] * *v + c[1] * x1 + c[2] * x2 - c[3] * y1 - c[4] * y2;
        (x2, x1, y2, y1) = (x1, *v, y1, y);
        *v = y;
    }
}

fn filtfilt(x: &mut [f64], fs: f64, fc: f64) {
    let n = x.len();
    let pad = (n - 1).min(3 * (fs / fc).ceil() as usize).max(1);
    let mut ext = Vec::with_capacity(n + 2 * pad);
    ext.extend((1..=pad).rev().map(|k| 2.0 * x[0] - x[k]));
    ext.extend_from_slice(x);
    ext.extend((1..=pad).map(|k| 2.0 * x[n - 1] - x[n - 1 - k]));
    let c = butterworth(fs, fc);
    pass(&mut ext, &c);
    ext.reverse();
    pass(&mut ext, &c);
    ext.reverse();
    x.copy_from_slice(&ext[pad..pad + n]);
}

#[cfg(test)]
mod tests {
    use super::lowpass;

    #[test]
    fn keeps_slow_motion_and_removes_fast_noise() {
        let fs = 60.0;
        let slow = |i: usize| (2.0 * std::f64::consts::PI * 1.0 * i as f64 / fs).sin();
        let mut x: Vec<f64> = (0..240).map(|i| slow(i) + if i % 2 == 0 { 0.1 } else { -0.1 }).collect();
        lowpass(&mut x, fs, 6.0);
        for i in 20..220 {
            assert!((x[i] - slow(i)).abs() < 0.01, "{i}: {} vs {}", x[i], slow(i));
        }
        // a line passes unchanged, ends included
        let mut line: Vec<f64> = (0..50).map(|i| 3.0 - 0.5 * i as f64).collect();
        lowpass(&mut line, fs, 6.0);
        for (i, v) in line.iter().enumerate() {
            assert!((v - (3.0 - 0.5 * i as f64)).abs() < 1e-9, "{i}: {v}");
        }
    }
}
