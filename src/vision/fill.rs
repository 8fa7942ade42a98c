//! Gap filling for hidden markers: seed 002's linear regression ("Linear Regression method is
//! used to obtain closest datum to the unknown data" when the near leg hides the far leg's
//! markers), the same regression with a cubic, or a natural cubic spline, each through the
//! frames found beside the gap. A gap
//! longer than the limit, or without enough frames on both sides, stays a gap: nothing is
//! extrapolated.

use super::markerset::{FillMethod, TrackingLimits};
use super::track::{Flag, Track};
use crate::biomech::signal::{NaturalSpline, least_squares_line, least_squares_polynomial};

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
                    let (a, b) = least_squares_line(t.iter().copied().zip(v.iter().copied()));
                    (start..end).map(|k| a + b * k as f64).collect()
                }
                FillMethod::Cubic => {
                    // about the gap's middle; at least four distinct frames, so never singular
                    let mid = (start + end - 1) as f64 / 2.0;
                    let coef = least_squares_polynomial(&t, &v, 3, mid).unwrap_or_else(|| vec![f64::NAN]);
                    (start..end)
                        .map(|k| coef.iter().rev().fold(0.0, |acc, cj| acc * (k as f64 - mid) + cj))
                        .collect()
                }
                _ => {
                    let s = NaturalSpline::new(&t, &v);
                    (start..end).map(|k| s.at(k as f64)).collect()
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

#[cfg(test)]
mod tests {
    use super::*;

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
