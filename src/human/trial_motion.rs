//! The motion of the nine-segment model in a C3D trial: its generalized coordinates, rates and
//! accelerations at every frame, the feet's events and each foot's measured ground reaction,
//! all in the frame of the ground the feet stand on.
//!
//! Markers are projected onto the plane of progression and filtered as in
//! [`crate::biomech::trial`] (the same Butterworth filter with analytic derivatives). Segment
//! axes: HAT from the mid-point of the hip joint centres to the mid-point of C7 and the jugular
//! notch (JN); thigh hip joint centre to knee, shank knee to ankle (epicondyle and malleolus
//! mid-points); rear foot heel to MT2, less its angle when flat (the median over the frames
//! where the foot carries more than half the body weight and turns slower than 0.5 rad/s). The
//! marker set has no toe tip, so the toe joint is taken as held at zero. The HAT's position is the
//! mid-point of the hip joint centres.
//!
//! On a treadmill the ground is the belt, which moves backwards at a constant speed: the
//! belt speed is minus the median forward velocity of the ankles while they carry more than half
//! the body weight, and every position is carried into the belt's frame, `x_belt = x + v_belt
//! (t - t_0)` (a Galilean change, so accelerations and forces are unchanged and a moment about
//! the origin becomes `M + v_belt (t - t_0) F_y`). Over ground the estimate is near zero.

use crate::biomech::anthropometry::Anthropometry;
use crate::biomech::io::C3d;
use crate::biomech::leg2d::FilterSettings;
use crate::biomech::segments::{SegmentMotion, Track, axis_motion};
use crate::biomech::signal::PassStart;
use crate::biomech::trial::{
    JointCentres, Moments, SagittalPlane, Side, SideResult, TrialSettings, c3d_inverse, strikes_and_offs,
};
use crate::human::error::Result;
use std::f64::consts::FRAC_PI_2;

/// Coordinates of the nine-segment model ([`crate::human::body::COORDINATES`]).
pub const NQ: usize = 11;

/// The model's motion through a trial.
#[derive(Debug, Clone)]
pub struct TrialMotion {
    pub path: String,
    pub mass_kg: f64,
    pub time: Vec<f64>,
    /// Generalized coordinates, rates and accelerations at each frame.
    pub q: Vec<[f64; NQ]>,
    pub v: Vec<[f64; NQ]>,
    pub a: Vec<[f64; NQ]>,
    /// Belt speed [m/s] (positive: the belt runs backwards).
    pub belt_speed: f64,
    /// Per side (left, right): foot strikes and foot offs \[s\].
    pub strikes: [Vec<f64>; 2],
    pub offs: [Vec<f64>; 2],
    /// Per side: the plates' sagittal load on the foot at each frame, belt frame: `(F_x, F_y)`
    /// \[N\] and the moment about the origin [N m]; zero when the foot is off the plates.
    pub plate_load: [Vec<[f64; 3]>; 2],
    /// Per side: the measured ankle joint centre, belt frame \[m\].
    pub ankle: [Vec<[f64; 2]>; 2],
    /// Per side: the rear foot's marker angle when flat \[rad\].
    pub foot_flat_angle: [f64; 2],
    /// Per side: the gait lab's leg-only inverse dynamics ([`crate::biomech::inverse`]) with
    /// the plates: hip, knee, ankle moments [N m/kg] (flexion, flexion, plantarflexion +).
    pub lab_moment: [[Vec<f64>; 3]; 2],
    /// Mean measured thigh and shank lengths, per side \[m\].
    pub thigh_length: [f64; 2],
    pub shank_length: [f64; 2],
}

/// The gait lab's settings for this: 6 Hz zero-lag Butterworth, Winter's table, body mass from
/// the file unless given, plates loaded above 20 N, both sides.
pub fn default_settings(mass_kg: Option<f64>) -> TrialSettings {
    TrialSettings {
        filter: FilterSettings { cutoff_hz: 6.0, start: PassStart::Reset },
        anthro: Anthropometry::winter(),
        mass_kg,
        fz_threshold: 20.0,
        sides: vec![Side::Left, Side::Right],
        joint_centres: JointCentres::Markers,
        moments: Moments::Sagittal,
    }
}

fn mid(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0, (a[2] + b[2]) / 2.0]
}

fn median(mut x: Vec<f64>) -> Option<f64> {
    x.retain(|v| v.is_finite());
    if x.is_empty() {
        return None;
    }
    x.sort_by(f64::total_cmp);
    Some(x[x.len() / 2])
}

/// The nine-segment model's motion in `c3d`.
pub fn trial_motion(c3d: &C3d, settings: &TrialSettings) -> Result<TrialMotion> {
    let mut settings = settings.clone();
    settings.sides = vec![Side::Left, Side::Right];
    let lab = c3d_inverse(c3d, &settings)?;
    let plane = SagittalPlane::of(c3d)?;
    let n = c3d.n_frames;
    let time = lab.time.clone();
    let f = settings.filter;
    let track = |pts: &[[f64; 3]], name: &str| -> Result<Track> {
        let (x, y): (Vec<f64>, Vec<f64>) =
            pts.iter().map(|&p| plane.project(p)).map(|q| (q[0], q[1])).unzip();
        Ok(Track::filtered(&time, &x, &y, f.cutoff_hz, f.start, &format!("{}: {name}", c3d.path))?)
    };
    let marker = |l: &str| plane.marker(c3d, l);
    let pelvis = plane.pelvis(c3d)?;
    let hip_mid: Vec<[f64; 3]> =
        pelvis.hips[0].iter().zip(&pelvis.hips[1]).map(|(a, b)| mid(*a, *b)).collect();
    let shoulder: Vec<[f64; 3]> =
        marker("C7")?.iter().zip(&marker("JN")?).map(|(a, b)| mid(*a, *b)).collect();
    let base = track(&hip_mid, "hip joint centres")?;
    let hat = axis_motion(&base, &track(&shoulder, "C7 and JN")?);
    let sides: [&SideResult; 2] = [&lab.sides[0], &lab.sides[1]];

    struct LegMotion {
        thigh: SegmentMotion,
        shank: SegmentMotion,
        foot: SegmentMotion,
        ankle: Track,
    }
    let mut legs = Vec::new();
    let mut stance_ankle_vx = Vec::new();
    for (si, side) in [Side::Left, Side::Right].into_iter().enumerate() {
        let p = side.prefix();
        let pair = |a: &str, b: &str| -> Result<Vec<[f64; 3]>> {
            Ok(marker(&format!("{p}{a}"))?
                .iter()
                .zip(&marker(&format!("{p}{b}"))?)
                .map(|(x, y)| mid(*x, *y))
                .collect())
        };
        let hip = track(&pelvis.hips[si], &format!("{} hip joint centre", side.name()))?;
        let knee = track(&pair("LEK", "MEK")?, &format!("{} knee joint centre", side.name()))?;
        let ankle = track(&pair("LM", "MM")?, &format!("{} ankle joint centre", side.name()))?;
        let heel = track(&marker(&format!("{p}HEE"))?, &format!("{p}HEE"))?;
        let toe = track(&marker(&format!("{p}MT2"))?, &format!("{p}MT2"))?;
        let foot = axis_motion(&heel, &toe);
        for i in 0..n {
            if sides[si].vertical_grf_bw[i] > 0.5 && foot.omega[i].abs() < 0.5 {
                stance_ankle_vx.push(ankle.v[i][0]);
            }
        }
        legs.push(LegMotion {
            thigh: axis_motion(&hip, &knee),
            shank: axis_motion(&knee, &ankle),
            foot,
            ankle,
        });
    }
    let belt_speed = -median(stance_ankle_vx).unwrap_or(0.0);
    let t0 = time.first().copied().unwrap_or(0.0);
    let shift = |i: usize| belt_speed * (time[i] - t0);

    let mut flat = [0.0; 2];
    for (si, leg) in legs.iter().enumerate() {
        let loaded: Vec<f64> = (0..n)
            .filter(|&i| sides[si].vertical_grf_bw[i] > 0.5 && leg.foot.omega[i].abs() < 0.5)
            .map(|i| leg.foot.angle[i])
            .collect();
        flat[si] = median(loaded).unwrap_or(0.0);
    }

    let mut q = vec![[0.0; NQ]; n];
    let mut v = vec![[0.0; NQ]; n];
    let mut a = vec![[0.0; NQ]; n];
    for i in 0..n {
        q[i][0] = base.p[i][0] + shift(i);
        q[i][1] = base.p[i][1];
        q[i][2] = hat.angle[i] - FRAC_PI_2;
        v[i][0] = base.v[i][0] + belt_speed;
        v[i][1] = base.v[i][1];
        v[i][2] = hat.omega[i];
        a[i][0] = base.a[i][0];
        a[i][1] = base.a[i][1];
        a[i][2] = hat.alpha[i];
        for (si, leg) in legs.iter().enumerate() {
            // absolute rotations from the segment's zero pose: thigh and shank hang down
            let abs = [
                (hat.angle[i] - FRAC_PI_2, hat.omega[i], hat.alpha[i]),
                (leg.thigh.angle[i] + FRAC_PI_2, leg.thigh.omega[i], leg.thigh.alpha[i]),
                (leg.shank.angle[i] + FRAC_PI_2, leg.shank.omega[i], leg.shank.alpha[i]),
                (leg.foot.angle[i] - flat[si], leg.foot.omega[i], leg.foot.alpha[i]),
            ];
            let k0 = 3 + 4 * si;
            for j in 0..3 {
                q[i][k0 + j] = abs[j + 1].0 - abs[j].0;
                v[i][k0 + j] = abs[j + 1].1 - abs[j].1;
                a[i][k0 + j] = abs[j + 1].2 - abs[j].2;
            }
        }
    }
    let mass = lab.mass_kg;
    let mut strikes = [Vec::new(), Vec::new()];
    let mut offs = [Vec::new(), Vec::new()];
    let mut plate_load = [Vec::new(), Vec::new()];
    let mut ankle = [Vec::new(), Vec::new()];
    for si in 0..2 {
        (strikes[si], offs[si]) = strikes_and_offs(&sides[si].events);
        plate_load[si] = (0..n)
            .map(|i| {
                let l = sides[si].load[i];
                let (fx, fy) = (l[0] * mass, l[1] * mass);
                [fx, fy, l[2] * mass + shift(i) * fy]
            })
            .collect();
        ankle[si] = (0..n).map(|i| [legs[si].ankle.p[i][0] + shift(i), legs[si].ankle.p[i][1]]).collect();
    }
    Ok(TrialMotion {
        path: c3d.path.clone(),
        mass_kg: mass,
        time,
        q,
        v,
        a,
        belt_speed,
        strikes,
        offs,
        plate_load,
        ankle,
        foot_flat_angle: flat,
        lab_moment: [sides[0].result.moment.clone(), sides[1].result.moment.clone()],
        thigh_length: [legs[0].thigh.length, legs[1].thigh.length],
        shank_length: [legs[0].shank.length, legs[1].shank.length],
    })
}

impl TrialMotion {
    /// Frames in the trial.
    pub fn len(&self) -> usize {
        self.time.len()
    }

    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }

    /// Whether foot `side` (0 left, 1 right) is on the ground at time `t`: after a strike and
    /// before the next foot off.
    pub fn in_stance(&self, side: usize, t: f64) -> bool {
        let last_strike = self.strikes[side].iter().rev().find(|&&s| s <= t);
        let last_off = self.offs[side].iter().rev().find(|&&s| s <= t);
        match (last_strike, last_off) {
            (Some(s), Some(o)) => s > o,
            (Some(_), None) => true,
            (None, Some(_)) => false,
            // before the first event: in stance if the first event is a foot off
            (None, None) => {
                let next_s = self.strikes[side].first().copied().unwrap_or(f64::INFINITY);
                let next_o = self.offs[side].first().copied().unwrap_or(f64::INFINITY);
                next_o < next_s
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn trial() -> TrialMotion {
        let path =
            Path::new(env!("CARGO_MANIFEST_DIR")).join("data/gaitalytics_treadmill_c3d/treadmill_events.c3d");
        let c3d = C3d::read(&path).unwrap();
        trial_motion(&c3d, &default_settings(None)).unwrap()
    }

    #[test]
    fn the_treadmill_trial_gives_the_belt_speed_and_a_stance_foot_at_rest_on_it() {
        let m = trial();
        // data/README.md: the split-belt treadmill ran at 1.10 m/s.
        assert!((m.belt_speed - 1.10).abs() < 0.05, "belt {}", m.belt_speed);
        // in the belt frame the ankle of a loaded, flat foot is nearly at rest
        let mut speeds = Vec::new();
        for si in 0..2 {
            for i in 1..m.len() - 1 {
                let foot_angle: f64 = m.q[i][2] + (0..3).map(|j| m.q[i][3 + 4 * si + j]).sum::<f64>();
                if m.plate_load[si][i][1] > 0.5 * m.mass_kg * 9.81 && foot_angle.abs() < 0.03 {
                    let vx =
                        (m.ankle[si][i + 1][0] - m.ankle[si][i - 1][0]) / (m.time[i + 1] - m.time[i - 1]);
                    speeds.push(vx.abs());
                }
            }
        }
        assert!(speeds.len() > 200, "{} flat loaded frames", speeds.len());
        let typical = median(speeds.clone()).unwrap();
        assert!(typical < 0.05, "median ankle speed of a flat loaded foot {typical} m/s");
        // measured segment lengths near Winter's fractions of the 1.720 m height (Fig. 4.1)
        for si in 0..2 {
            assert!((m.thigh_length[si] / 1.720 - 0.245).abs() < 0.03, "{}", m.thigh_length[si]);
            assert!((m.shank_length[si] / 1.720 - 0.246).abs() < 0.03, "{}", m.shank_length[si]);
        }
    }

    #[test]
    fn joint_rates_are_the_derivatives_of_the_joint_angles() {
        let m = trial();
        let mut worst: f64 = 0.0;
        for i in 1..m.len() - 1 {
            let h = m.time[i + 1] - m.time[i - 1];
            for k in 2..NQ {
                let d = (m.q[i + 1][k] - m.q[i - 1][k]) / h;
                worst = worst.max((d - m.v[i][k]).abs());
            }
        }
        assert!(worst < 0.1, "central difference against the filter's rate: {worst} rad/s");
        // stance and swing alternate: each side has strikes and offs
        for si in 0..2 {
            assert!(m.strikes[si].len() >= 5 && m.offs[si].len() >= 5);
        }
    }
}
