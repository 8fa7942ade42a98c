//! The C3D reader and the sagittal model on a real split-belt treadmill trial
//! (data/gaitalytics_treadmill_c3d: gaitalytics 0.2.2, Vicon Nexus 2.14, subject SI02).

mod gait_support;

use ambler::biomech::anthropometry::Anthropometry;
use ambler::biomech::cycle_normalise::{mean_and_sd, per_stride, stance_percent, strides};
use ambler::biomech::events::{EventKind, times};
use ambler::biomech::io::table::read_csv;
use ambler::biomech::io::{C3d, force_plates, plate_load};
use ambler::biomech::leg2d::FilterSettings;
use ambler::biomech::signal::{PassStart, lowpass_values};
use ambler::biomech::trial::{JointCentres, Moments, Side, TrialResult, TrialSettings, c3d_inverse};
use gait_support::{data, shared};
use std::sync::OnceLock;

fn trial_file() -> C3d {
    C3d::read(&data("gaitalytics_treadmill_c3d/treadmill_events.c3d")).unwrap()
}

fn trial() -> &'static (C3d, TrialResult) {
    static T: OnceLock<(C3d, TrialResult)> = OnceLock::new();
    T.get_or_init(|| run_trial(JointCentres::Markers, Moments::Sagittal))
}

/// The trial with the joint centres of its own Plug-in Gait model outputs.
fn trial_with_model_centres() -> &'static (C3d, TrialResult) {
    static T: OnceLock<(C3d, TrialResult)> = OnceLock::new();
    T.get_or_init(|| run_trial(JointCentres::Model, Moments::Sagittal))
}

/// The trial with 3-D moments on its Plug-in Gait segments, resolved on the distal segments.
fn trial_with_3d_moments() -> &'static (C3d, TrialResult) {
    static T: OnceLock<(C3d, TrialResult)> = OnceLock::new();
    T.get_or_init(|| run_trial(JointCentres::Model, Moments::Distal3d))
}

fn run_trial(joint_centres: JointCentres, moments: Moments) -> (C3d, TrialResult) {
    let c = trial_file();
    let s = TrialSettings {
        filter: FilterSettings { cutoff_hz: 6.0, start: PassStart::Reset },
        anthro: Anthropometry::winter(),
        mass_kg: None,
        fz_threshold: 20.0,
        sides: vec![Side::Left, Side::Right],
        joint_centres,
        moments,
    };
    let r = c3d_inverse(&c, &s).unwrap();
    (c, r)
}

const MARKERS: [&str; 26] = [
    "LASIS", "RASIS", "LPSIS", "RPSIS", "LLTHI", "LLEK", "LMEK", "LLSHA", "LLM", "LMM", "LHEE", "LMT2",
    "LMT5", "RLTHI", "RLEK", "RMEK", "RLSHA", "RLM", "RMM", "RHEE", "RMT2", "RMT5", "C7", "T10", "XIPH",
    "JN",
];

/// `v` rounded to 10 significant digits, as the ezc3d CSVs print coordinates.
fn ten_digits(v: f64) -> f64 {
    format!("{v:.9e}").parse().unwrap()
}

fn check_markers(c: &C3d, csv: &std::path::Path) -> usize {
    let t = read_csv(csv).unwrap();
    let time = t.column("time_s").unwrap();
    let mut n = 0;
    for m in MARKERS {
        let traj = c.point(m).unwrap();
        for (k, axis) in ["X", "Y", "Z"].iter().enumerate() {
            let col = t.column(&format!("{m}_{axis}_mm")).unwrap();
            for (r, &v) in col.iter().enumerate() {
                let frame = ((time[r] - c.frame_time(0)) * c.point_rate).round() as usize;
                let mine = traj[frame][k];
                // ezc3d's value printed to 10 significant digits: equal to within 1e-9 mm.
                assert!((ten_digits(mine) - v).abs() <= 1e-9, "{m} {axis} frame {frame}: {mine} vs {v}");
                n += 1;
            }
        }
    }
    n
}

#[test]
fn markers_equal_ezc3d() {
    let c = trial_file();
    assert_eq!((c.n_frames, c.point_rate, c.first_frame, c.n_points()), (1206, 100.0, 44, 124));
    assert_eq!(c.point_units, "mm");
    assert_eq!(
        check_markers(&c, &data("gaitalytics_treadmill_c3d/ezc3d_markers_every10th.csv")),
        26 * 3 * 121
    );
    if let Some(full) = shared("gaitalytics_treadmill_c3d/markers_100hz.csv") {
        assert_eq!(check_markers(&c, &full), 26 * 3 * 1206);
    }
}

fn check_plates(c: &C3d, csv: &std::path::Path) -> usize {
    let t = read_csv(csv).unwrap();
    let time = t.column("time_s").unwrap();
    let plates = force_plates(c).unwrap();
    let mut n = 0;
    for (p, plate) in plates.iter().enumerate() {
        let load = plate_load(c, plate, 20.0);
        let col = |q: &str| t.column(&format!("FP{}_{q}", p + 1)).unwrap();
        let (fz, fx, fy) = (col("Fz_N"), col("Fx_N"), col("Fy_N"));
        let (cx, cy, cz, tz) = (col("COPx_mm"), col("COPy_mm"), col("COPz_mm"), col("Tz_Nmm"));
        for r in 0..time.len() {
            let s = ((time[r] - c.frame_time(0)) * c.analog_rate).round() as usize;
            // The CSV prints 3 decimals: agreement to half a unit of the last digit.
            let close = |a: f64, b: f64| (a - b).abs() <= 5e-4 + 1e-6 * b.abs();
            let f = load.force[s];
            assert!(
                close(f[0], fx[r]) && close(f[1], fy[r]) && close(f[2], fz[r]),
                "plate {} sample {s}: {f:?}",
                p + 1
            );
            if fz[r] > 20.0 {
                let cop = load.cop[s];
                assert!(
                    close(cop[0], cx[r]) && close(cop[1], cy[r]) && close(cop[2], cz[r]),
                    "COP {s}: {cop:?}"
                );
                assert!(close(load.free_moment[s], tz[r]), "Tz {s}: {} vs {}", load.free_moment[s], tz[r]);
                n += 1;
            }
        }
    }
    n
}

#[test]
fn force_plates_give_ezc3d_force_cop_and_free_moment_in_lab_axes() {
    let c = trial_file();
    assert_eq!((c.analog_rate, c.n_analog(), c.analog_per_frame()), (1000.0, 24, 10));
    let plates = force_plates(&c).unwrap();
    assert_eq!(plates.len(), 2);
    assert!(check_plates(&c, &data("gaitalytics_treadmill_c3d/ezc3d_grf_cop_every10th.csv")) > 1000);
    if let Some(full) = shared("gaitalytics_treadmill_c3d/grf_cop_lab_1000hz.csv") {
        assert!(check_plates(&c, &full) > 10_000);
    }
}

/// Mean over strides, at 0..=100 %, of `ours` and of the Nexus output `nexus` (column `k`).
fn mean_cycles(time: &[f64], strikes: &[f64], ours: &[f64], nexus: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let st = strides(time, strikes);
    let avg = |x: &[f64]| {
        let c = per_stride(time, x, &st, 101);
        (0..101).map(|k| c.iter().map(|v| v[k]).sum::<f64>() / c.len() as f64).collect::<Vec<f64>>()
    };
    (avg(ours), avg(nexus))
}

fn side(side: Side) -> &'static ambler::biomech::trial::SideResult {
    side_of(trial(), side)
}

fn side_of(t: &'static (C3d, TrialResult), side: Side) -> &'static ambler::biomech::trial::SideResult {
    t.1.sides.iter().find(|s| s.side == side).unwrap()
}

fn peak(v: &[f64], from: usize, to: usize) -> f64 {
    v[from..to].iter().cloned().fold(f64::MIN, f64::max)
}

#[test]
fn events_agree_with_the_files_event_group() {
    // The trial's own EVENT group (events.csv): 11 foot strikes and 11 foot offs per side,
    // written at the 10 ms frame times.
    let (c, _) = trial();
    assert_eq!(c.events.len(), 43);
    for s in [Side::Left, Side::Right] {
        let ours = &side(s).events;
        for kind in [EventKind::FootStrike, EventKind::FootOff] {
            let mine = times(ours, kind);
            let theirs: Vec<f64> = c
                .events
                .iter()
                .filter(|e| e.context == s.context() && e.label == kind.label())
                .map(|e| e.time)
                .collect();
            assert!(theirs.len() >= 10, "{s:?} {kind:?}: {theirs:?}");
            // The toe-motion detector needs 0.3 s on either side.
            let (t0, t1) = (c.frame_time(0) + 0.3, c.frame_time(c.n_frames - 1) - 0.3);
            let gaps: Vec<f64> = theirs
                .iter()
                .filter(|t| (t0..=t1).contains(*t))
                .map(|t| mine.iter().map(|m| (m - t).abs()).fold(f64::MAX, f64::min))
                .collect();
            // Foot strike from the load (20 N), foot off from the toe's motion: on average within
            // 15 ms of Nexus (1.5 frames), each within 40 ms (one right strike lands first on the
            // left belt beside the left foot).
            let (mean, _) = mean_and_sd(&gaps);
            let worst = gaps.iter().cloned().fold(0.0, f64::max);
            assert!(
                gaps.len() >= 9 && mean <= 0.015 && worst <= 0.04,
                "{s:?} {kind:?}: mean {mean:.4} s, worst {worst:.4} s"
            );
        }
    }
}

#[test]
fn stride_time_stance_and_belt_speed_match_the_trial() {
    // data/gaitalytics_treadmill_c3d README: stride 1.133 +/- 0.010 s; stance 62.3 % (left),
    // 63.2 % (right); belt speed 1.10 m/s (MT5 in mid-stance, 1.100-1.104).
    for s in [Side::Left, Side::Right] {
        let r = side(s);
        let st = strides(&r.result.time, &times(&r.events, EventKind::FootStrike));
        assert!(st.len() >= 9, "{s:?}: {} strides", st.len());
        let (stride, _) = mean_and_sd(&st.iter().map(|(a, b)| b - a).collect::<Vec<_>>());
        assert!((stride - 1.133).abs() < 0.01, "{s:?} stride {stride}");
        let (stance, _) = mean_and_sd(&stance_percent(&st, &times(&r.events, EventKind::FootOff)));
        assert!((61.5..=64.5).contains(&stance), "{s:?} stance {stance} %");
        // Mid-stance: half way between foot strike and foot off; the foot moves with the belt.
        let offs = times(&r.events, EventKind::FootOff);
        let speeds: Vec<f64> = st
            .iter()
            .filter_map(|&(a, b)| offs.iter().find(|&&o| o > a && o < b).map(|o| 0.5 * (a + o)))
            .map(|t| -r.toe_velocity[((t - r.result.time[0]) * 100.0).round() as usize])
            .collect();
        let (v, _) = mean_and_sd(&speeds);
        assert!((v - 1.10).abs() < 0.015, "{s:?} belt speed {v}");
    }
}

#[test]
fn vertical_force_over_whole_strides_is_body_weight() {
    // README: both plates' vertical force averaged over whole strides (first to last right foot
    // strike) is 1.009 BW, BW = 55.33 kg x 9.81.
    let (_, r) = trial();
    let strikes = times(&side(Side::Right).events, EventKind::FootStrike);
    let (a, b) = (strikes[0], *strikes.last().unwrap());
    let v: Vec<f64> = r
        .analog_time
        .iter()
        .zip(&r.total_vertical_n)
        .filter(|(t, _)| **t >= a && **t < b)
        .map(|(_, f)| *f)
        .collect();
    let bw = v.iter().sum::<f64>() / v.len() as f64 / (r.mass_kg * 9.81);
    assert!((bw - 1.009).abs() < 0.002, "{bw}");
    assert!((r.mass_kg - 55.326).abs() < 1e-3);
}

/// The mean-cycle knee flexion of `t`'s side `s` and of Nexus PiG (the trial's LKneeAngles /
/// RKneeAngles, X = flexion), in degrees.
fn knee_cycles(t: &'static (C3d, TrialResult), s: Side) -> (Vec<f64>, Vec<f64>) {
    let r = side_of(t, s);
    let strikes = times(&r.events, EventKind::FootStrike);
    let knee: Vec<f64> = r.result.angle[1].iter().map(|a| a.to_degrees()).collect();
    let nx: Vec<f64> =
        t.0.point(&format!("{}KneeAngles", s.prefix())).unwrap().iter().map(|p| p[0]).collect();
    mean_cycles(&r.result.time, &strikes, &knee, &nx)
}

fn range(v: &[f64]) -> f64 {
    peak(v, 0, 101) - v.iter().cloned().fold(f64::MAX, f64::min)
}

#[test]
fn knee_angle_follows_nexus_plug_in_gait() {
    // Nexus PiG: peak swing flexion 71.0 +/- 0.7 deg left and 73.5 +/- 1.0 deg right (README).
    // With joint centres from the markers (epicondyle mid-points) the curve sits lower by a
    // near-constant offset (PiG's knee minimum is 8.8 / 10.1 deg, ours about 0 / 2): the peak
    // agrees within 6.5 deg, the swing range within 4 deg and the shape to r > 0.98. The
    // offset is the knee joint centre, not the planar projection: the file's femur origins
    // (LFEO, RFEO) lie 20 and 33 mm anterior to the epicondyle mid-points, and with them the
    // same planar model is within 1.5 deg (next test).
    for (s, nexus_peak) in [(Side::Left, 71.0), (Side::Right, 73.5)] {
        let (o, n) = knee_cycles(trial(), s);
        let (po, pn) = (peak(&o, 0, 101), peak(&n, 0, 101));
        assert!((pn - nexus_peak).abs() < 1.0, "{s:?}: Nexus mean-cycle peak {pn}");
        assert!((po - nexus_peak).abs() < 6.5, "{s:?}: peak {po} vs {nexus_peak}");
        assert!((range(&o) - range(&n)).abs() < 4.0, "{s:?}: range {} vs {}", range(&o), range(&n));
        assert!(correlation(&o, &n) > 0.98, "{s:?}: r = {}", correlation(&o, &n));
    }
}

#[test]
fn with_the_files_joint_centres_the_knee_matches_plug_in_gait() {
    // The same sagittal model on PiG's own joint centres (FEP, FEO, TIO): peak swing flexion
    // within 2 deg of Nexus's mean-cycle peak, the minimum within 2.5 deg and every sample of
    // the mean cycle within 4.5 deg (measured: left 0.4, 0.1, 0.7 deg; right 1.8, 1.9, 3.9).
    // What is left is the planar projection of a 3-D angle.
    for s in [Side::Left, Side::Right] {
        let (o, n) = knee_cycles(trial_with_model_centres(), s);
        let (po, pn) = (peak(&o, 0, 101), peak(&n, 0, 101));
        let low = |v: &[f64]| v.iter().cloned().fold(f64::MAX, f64::min);
        let worst = o.iter().zip(&n).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        eprintln!("{s:?}: peak {po:.2} vs {pn:.2}, min {:.2} vs {:.2}, worst {worst:.2}", low(&o), low(&n));
        assert!((po - pn).abs() < 2.0, "{s:?}: peak {po} vs Nexus {pn}");
        assert!((low(&o) - low(&n)).abs() < 2.5, "{s:?}: minimum {} vs Nexus {}", low(&o), low(&n));
        assert!(worst < 4.5, "{s:?}: worst sample {worst}");
    }
}

fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let (ma, mb) = (a.iter().sum::<f64>() / a.len() as f64, b.iter().sum::<f64>() / b.len() as f64);
    let c: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
    c / (a.iter().map(|x| (x - ma).powi(2)).sum::<f64>().sqrt()
        * b.iter().map(|y| (y - mb).powi(2)).sum::<f64>().sqrt())
}

/// Peak moments of single support (12-48 % of the mean cycle) against Nexus PiG's within
/// `tol[j]` (relative), and stance curves (0-60 %) correlated above `r_min[j]`, for the hip,
/// knee and ankle (j = 0, 1, 2).
fn check_moments(t: &'static (C3d, TrialResult), tol: [f64; 3], r_min: [f64; 3]) {
    for s in [Side::Left, Side::Right] {
        let r = side_of(t, s);
        let strikes = times(&r.events, EventKind::FootStrike);
        for (j, name, sign) in [(2, "Ankle", 1.0), (1, "Knee", -1.0), (0, "Hip", -1.0)] {
            let nx: Vec<f64> =
                t.0.point(&format!("{}{name}Moment", s.prefix()))
                    .unwrap()
                    .iter()
                    .map(|p| p[0] / 1000.0)
                    .collect();
            let ours: Vec<f64> = r.result.moment[j].iter().map(|m| sign * m).collect();
            let (o, n) = mean_cycles(&r.result.time, &strikes, &ours, &nx);
            let (po, pn) = (peak(&o, 12, 48), peak(&n, 12, 48));
            let rc = correlation(&o[..60], &n[..60]);
            eprintln!(
                "{s:?} {name}: peak {po:.3} vs Nexus {pn:.3} ({:+.1} %), r = {rc:.3}",
                100.0 * (po - pn) / pn
            );
            assert!(((po - pn) / pn).abs() < tol[j], "{s:?} {name}: peak {po:.3} vs Nexus {pn:.3}");
            assert!(rc > r_min[j], "{s:?} {name}: r = {rc}");
        }
    }
}

#[test]
fn sagittal_moments_follow_nexus_plug_in_gait() {
    // Nexus PiG moments (N mm/kg, X = sagittal; hip and knee extensor positive, ankle
    // plantarflexor positive; ours: hip and knee flexor positive). Nexus gives each belt's plate
    // to one foot, so its moments are compared in single support (12-48 % of the mean cycle),
    // where no foot shares a belt. With joint centres from the markers: peak ankle
    // plantarflexor moment within 20 %; peak knee and hip extensor moments within 30 %; stance
    // curves correlated, r > 0.85 at the ankle and r > 0.7 at the knee and hip.
    check_moments(trial(), [0.30, 0.30, 0.20], [0.7, 0.7, 0.85]);
}

#[test]
fn an_unknown_marker_and_a_nan_only_marker_are_errors() {
    use ambler::biomech::BiomechError;
    let mut c = trial_file();
    let e = c.point("LBIGTOE").unwrap_err();
    assert!(matches!(e, BiomechError::UnknownMarker { .. }) && e.to_string().contains("LASIS"), "{e}");
    let k = c.point_index("C7").unwrap();
    let n = c.n_points();
    for f in 0..c.n_frames {
        c.points[f * n + k] = [f64::NAN; 3];
    }
    assert!(matches!(c.point("C7"), Err(BiomechError::EmptyChannel { .. })));
    // A parameter section that points outside the file.
    let mut bytes = std::fs::read(data("gaitalytics_treadmill_c3d/treadmill_events.c3d")).unwrap();
    bytes[0] = 250;
    assert!(C3d::parse(&bytes, "x.c3d").unwrap_err().to_string().contains("x.c3d"));
}

/// Nexus PiG's moment `{L,R}{name}Moment` (X = flexion/extension, N mm/kg; hip and knee
/// extensor, ankle plantarflexor positive) in N m/kg, raw or low-passed with the same zero-lag
/// filter and 6 Hz cut-off as our markers and forces.
fn nexus_moment(c: &C3d, time: &[f64], s: Side, name: &str, smoothed: bool) -> Vec<f64> {
    let raw: Vec<f64> =
        c.point(&format!("{}{name}Moment", s.prefix())).unwrap().iter().map(|p| p[0] / 1000.0).collect();
    if smoothed { lowpass_values(time, &raw, 6.0, PassStart::Reset) } else { raw }
}

/// Joint index, Nexus's name, and the sign that turns ours (hip and knee flexor, ankle
/// plantarflexor positive) into Nexus's.
const MOMENT_JOINTS: [(usize, &str, f64); 3] = [(2, "Ankle", 1.0), (1, "Knee", -1.0), (0, "Hip", -1.0)];

fn rms(a: &[f64], b: &[f64]) -> f64 {
    (a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / a.len() as f64).sqrt()
}

#[test]
fn nexus_moments_carry_noise_above_the_cut_off() {
    // The trial's Nexus moments jump from frame to frame (the hip's by +/- 0.2 N m/kg in mid
    // stance): their part above 6 Hz has an RMS of 0.11-0.23 N m/kg (measured: ankle 0.142 /
    // 0.115, knee 0.127 / 0.113, hip 0.227 / 0.209, left / right), the size of the knee and hip
    // single-support peaks themselves, while ours (markers and plates filtered at 6 Hz) has
    // much less (left ankle 0.035). A peak of their mean cycle is thus raised by noise (the hip's 12-48 % peak
    // from 0.23 to 0.49 N m/kg), so moments are compared with Nexus low-passed at 6 Hz.
    let (c, r) = trial_with_3d_moments();
    for s in [Side::Left, Side::Right] {
        let ours = side_of(trial_with_3d_moments(), s);
        for (j, name, _) in MOMENT_JOINTS {
            let raw = nexus_moment(c, &r.time, s, name, false);
            let smooth = nexus_moment(c, &r.time, s, name, true);
            let theirs = rms(&raw, &smooth);
            let m = &ours.result.moment[j];
            let own = rms(m, &lowpass_values(&r.time, m, 6.0, PassStart::Reset));
            eprintln!("{s:?} {name}: Nexus above 6 Hz {theirs:.3}, ours {own:.4} N m/kg");
            assert!(theirs > 0.1, "{s:?} {name}: {theirs}");
            assert!(own < 0.5 * theirs, "{s:?} {name}: {own} vs {theirs}");
        }
    }
}

/// Frames at which Nexus's loads are each foot's: Nexus gives each plate whole to the foot of
/// its belt (plate 1, x > 0, the left; plate 2 the right; its L/RGroundReactionForce equal
/// those plates), which is right only while each loaded plate carries its own foot alone. We
/// give each plate's load to the foot nearest its centre of pressure, so at these frames our
/// load of each foot equals its own plate's. In 7 of the 10 right strides the right heel lands
/// on the left belt and stays there for up to 0.45 s (up to 490 N): Nexus then puts that load
/// on the left foot, in the air, and leaves it out of the right's.
fn nexus_loads_valid(t: &'static (C3d, TrialResult)) -> Vec<bool> {
    let plates = force_plates(&t.0).unwrap();
    let loads: Vec<_> = plates.iter().map(|p| plate_load(&t.0, p, 20.0)).collect();
    let per_frame = t.0.analog_per_frame();
    let bw = t.1.mass_kg * 9.81;
    (0..t.1.time.len())
        .map(|i| {
            [Side::Left, Side::Right].iter().enumerate().all(|(k, &s)| {
                let fz = loads[k].force[i * per_frame][2];
                let own = if fz > 20.0 { fz } else { 0.0 };
                (side_of(t, s).vertical_grf_bw[i] * bw - own).abs() < 1.0
            })
        })
        .collect()
}

/// (side, joint, strides, relative peak difference, RMS, whole-cycle RMS, peak difference).
type Agreement = (Side, &'static str, usize, f64, f64, f64, f64);

/// Single support, % of the gait cycle.
const SINGLE_SUPPORT: (usize, usize) = (12, 48);

/// Mean-cycle moments of `t` against Nexus's (low-passed at 6 Hz), per side and joint: the
/// single-support peak's relative difference and the RMS difference over single support, on
/// the strides whose single support has Nexus's loads right (`nexus_loads_valid`); and the
/// RMS difference over the whole cycle of every stride. Returns (side, joint, strides used,
/// relative peak difference, RMS, whole-cycle RMS, absolute peak difference).
fn moment_agreement(t: &'static (C3d, TrialResult)) -> Vec<Agreement> {
    let valid = nexus_loads_valid(t);
    let (lo, hi) = SINGLE_SUPPORT;
    let mut out = Vec::new();
    for s in [Side::Left, Side::Right] {
        let r = side_of(t, s);
        let time = &r.result.time;
        let all = strides(time, &times(&r.events, EventKind::FootStrike));
        let frame = |x: f64| ((x - time[0]) * 100.0).round() as usize;
        let good: Vec<(f64, f64)> = all
            .iter()
            .filter(|(a, b)| {
                let (a, b) = (frame(*a), frame(*b));
                let w = |p: usize| a + (b - a) * p / 100;
                valid[w(lo)..=w(hi)].iter().all(|v| *v)
            })
            .cloned()
            .collect();
        let mean = |x: &[f64], st: &[(f64, f64)]| {
            let c = per_stride(time, x, st, 101);
            (0..101).map(|k| c.iter().map(|v| v[k]).sum::<f64>() / c.len() as f64).collect::<Vec<f64>>()
        };
        for (j, name, sign) in MOMENT_JOINTS {
            let nx = nexus_moment(&t.0, time, s, name, true);
            let ours: Vec<f64> = r.result.moment[j].iter().map(|m| sign * m).collect();
            let (o, n) = (mean(&ours, &good), mean(&nx, &good));
            let (po, pn) = (peak(&o, lo, hi), peak(&n, lo, hi));
            let (rel, e) = ((po - pn) / pn, rms(&o[lo..=hi], &n[lo..=hi]));
            let whole = rms(&mean(&ours, &all), &mean(&nx, &all));
            eprintln!(
                "{s:?} {name}: {} strides, peak {po:.3} vs Nexus {pn:.3} ({:+.1} %), RMS {e:.3}; whole cycle, all strides, RMS {whole:.3} N m/kg",
                good.len(),
                100.0 * rel
            );
            out.push((s, name, good.len(), rel, e, whole, po - pn));
        }
    }
    out
}

#[test]
fn distal_3d_moments_match_nexus_plug_in_gait() {
    // Newton-Euler in 3-D on the file's Plug-in Gait segments, each moment on the distal
    // segment's lateral axis as Plug-in Gait reports it, against the trial's Nexus moments
    // (LAnkleMoment ... RHipMoment, X; hip and knee extensor, ankle plantarflexor positive)
    // low-passed at 6 Hz (see nexus_moments_carry_noise_above_the_cut_off), on the strides
    // where Nexus's loads are the feet's (see nexus_loads_valid: 8 left, 3 right). Measured:
    // ankle and knee single-support peaks within 2 % (left -0.1 / -1.2 %, right -1.9 / -1.8 %),
    // every single-support curve within an RMS of 0.014-0.023 N m/kg. The hip's extensor peak
    // of single support is small (Nexus 0.118 / 0.121 N m/kg), so it is held to an absolute
    // 0.1 N m/kg (measured +0.050 / +0.067, i.e. +42 / +55 %): a relative bound on it says
    // nothing.
    let a = moment_agreement(trial_with_3d_moments());
    for &(s, name, n, rel, e, _, abs) in &a {
        assert!(n >= 3, "{s:?}: {n} strides");
        if name == "Hip" {
            assert!(abs.abs() < 0.1, "{s:?} {name}: peak {abs:+.3} N m/kg");
        } else {
            assert!(rel.abs() < 0.20, "{s:?} {name}: peak {:+.1} %", 100.0 * rel);
        }
        assert!(e < 0.06, "{s:?} {name}: RMS {e:.3} N m/kg");
    }
}

#[test]
fn sagittal_moments_miss_what_the_distal_axes_catch() {
    // The same comparison for the planar model on the same (Plug-in Gait) joint centres: the
    // moment about the normal of the plane of progression is not Plug-in Gait's flexion
    // moment, which is about the distal segment's own lateral axis, and the two part where the
    // thigh or shank turns out of the plane.
    let sagittal = moment_agreement(trial_with_model_centres());
    let distal = moment_agreement(trial_with_3d_moments());
    let worst = |v: &[Agreement]| v.iter().map(|x| x.3.abs()).fold(0.0, f64::max);
    let mean_rms = |v: &[Agreement]| v.iter().map(|x| x.4).sum::<f64>() / v.len() as f64;
    eprintln!(
        "worst peak: sagittal {:.1} %, distal-3d {:.1} %; mean RMS {:.3} vs {:.3} N m/kg",
        100.0 * worst(&sagittal),
        100.0 * worst(&distal),
        mean_rms(&sagittal),
        mean_rms(&distal)
    );
    assert!(worst(&distal) < worst(&sagittal));
    assert!(mean_rms(&distal) < mean_rms(&sagittal));
}

#[test]
fn distal_3d_moments_need_the_plug_in_gait_segments() {
    let mut c = trial_file();
    for l in ["LFEA", "RTIL"] {
        let k = c.point_index(l).unwrap();
        c.point_labels[k] = format!("X{l}");
    }
    let settings = |joint_centres, sides| TrialSettings {
        filter: FilterSettings { cutoff_hz: 6.0, start: PassStart::Reset },
        anthro: Anthropometry::winter(),
        mass_kg: None,
        fz_threshold: 20.0,
        sides,
        joint_centres,
        moments: Moments::Distal3d,
    };
    let both = vec![Side::Left, Side::Right];
    let e = c3d_inverse(&c, &settings(JointCentres::Model, both.clone())).unwrap_err().to_string();
    assert!(e.contains("missing: LFEA, RTIL") && e.contains("treadmill_events.c3d"), "{e}");
    // One side asks only for its own segments.
    let e = c3d_inverse(&c, &settings(JointCentres::Model, vec![Side::Left])).unwrap_err().to_string();
    assert!(e.contains("missing: LFEA") && !e.contains("RTIL"), "{e}");
    let e = c3d_inverse(&trial_file(), &settings(JointCentres::Markers, both)).unwrap_err().to_string();
    assert!(e.contains("joint centres"), "{e}");
}
