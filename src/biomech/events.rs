//! Gait events: foot strike and foot off from the vertical force of a plate under the foot
//! (threshold crossings), or from the foot's kinematics when no plate is under it (Zeni,
//! Richards & Higginson 2008, Gait Posture 27:710-714: foot strike at the most forward heel
//! position relative to the pelvis, foot off at the most backward toe position).

/// Foot strike or foot off.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EventKind {
    FootStrike,
    FootOff,
}

impl EventKind {
    /// As C3D files and Nexus name it.
    pub fn label(self) -> &'static str {
        match self {
            EventKind::FootStrike => "Foot Strike",
            EventKind::FootOff => "Foot Off",
        }
    }
}

/// One event of one foot.
#[derive(Debug, Clone, PartialEq)]
pub struct GaitEvent {
    pub time: f64,
    pub kind: EventKind,
}

/// Where `fz` crosses `threshold` upwards (foot strike) and downwards (foot off), the times
/// interpolated linearly between samples. Contacts and flights shorter than `min_phase` seconds
/// are treated as noise and removed.
pub fn force_events(t: &[f64], fz: &[f64], threshold: f64, min_phase: f64) -> Vec<GaitEvent> {
    let mut ev: Vec<GaitEvent> = Vec::new();
    for i in 1..t.len() {
        let (a, b) = (fz[i - 1], fz[i]);
        if !(a.is_finite() && b.is_finite()) {
            continue;
        }
        let kind = if a < threshold && b >= threshold {
            EventKind::FootStrike
        } else if a >= threshold && b < threshold {
            EventKind::FootOff
        } else {
            continue;
        };
        let w = (threshold - a) / (b - a);
        ev.push(GaitEvent { time: t[i - 1] + w * (t[i] - t[i - 1]), kind });
    }
    // Remove the shortest phase below min_phase (with both its ends) until none is left.
    loop {
        let short = (1..ev.len())
            .filter(|&k| ev[k].time - ev[k - 1].time < min_phase)
            .min_by(|&a, &b| (ev[a].time - ev[a - 1].time).total_cmp(&(ev[b].time - ev[b - 1].time)));
        match short {
            Some(k) => {
                ev.drain(k - 1..=k);
            }
            None => break,
        }
    }
    ev
}

/// Zeni et al. (2008): foot strikes at the maxima of `heel_forward - pelvis_forward`, foot offs
/// at the minima of `toe_forward - pelvis_forward`, each the extreme within `half_window`
/// seconds on either side.
pub fn kinematic_events(t: &[f64], heel_rel: &[f64], toe_rel: &[f64], half_window: f64) -> Vec<GaitEvent> {
    let mut ev: Vec<GaitEvent> = extrema(t, heel_rel, half_window, true)
        .into_iter()
        .map(|i| GaitEvent { time: t[i], kind: EventKind::FootStrike })
        .chain(
            extrema(t, toe_rel, half_window, false)
                .into_iter()
                .map(|i| GaitEvent { time: t[i], kind: EventKind::FootOff }),
        )
        .collect();
    ev.sort_by(|a, b| a.time.total_cmp(&b.time));
    ev
}

/// Indices of samples that are the largest (or smallest) within `half_window` on both sides,
/// away from the ends.
fn extrema(t: &[f64], x: &[f64], half_window: f64, max: bool) -> Vec<usize> {
    let better = |a: f64, b: f64| if max { a > b } else { a < b };
    // x[i] beats x[k] (ties go to the later sample).
    let beats = |i: usize, k: usize| k == i || better(x[i], x[k]) || (x[i] == x[k] && k > i);
    let mut out = Vec::new();
    let (mut lo, mut hi) = (0, 0);
    for i in 0..t.len() {
        // The window [lo, hi] of samples within half_window of t[i]; both ends only move on.
        while t[i] - t[lo] > half_window {
            lo += 1;
        }
        hi = hi.max(i);
        while hi + 1 < t.len() && t[hi + 1] - t[i] <= half_window {
            hi += 1;
        }
        if t[i] - t[0] < half_window || t[t.len() - 1] - t[i] < half_window {
            continue;
        }
        // Nearest neighbours first: most samples lose to one of them.
        if (1..=(i - lo).max(hi - i))
            .all(|d| (d > i - lo || beats(i, i - d)) && (i + d > hi || beats(i, i + d)))
        {
            out.push(i);
        }
    }
    out
}

/// Times of the events of one kind.
pub fn times(events: &[GaitEvent], kind: EventKind) -> Vec<f64> {
    events.iter().filter(|e| e.kind == kind).map(|e| e.time).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn threshold_crossings_interpolate_and_drop_blips() {
        let t: Vec<f64> = (0..100).map(|i| i as f64 * 0.01).collect();
        let mut fz: Vec<f64> = t.iter().map(|&t| if (0.2..0.6).contains(&t) { 500.0 } else { 0.0 }).collect();
        fz[80] = 50.0; // a 10 ms blip
        let ev = force_events(&t, &fz, 20.0, 0.05);
        assert_eq!(ev.len(), 2, "{ev:?}");
        assert_eq!(ev[0].kind, EventKind::FootStrike);
        assert!((ev[0].time - (0.19 + 0.01 * 20.0 / 500.0)).abs() < 1e-12);
        assert_eq!(ev[1].kind, EventKind::FootOff);
    }
}
