//! CSV tables of a tracking run and of a rendered truth: one row per frame, `time_s` first,
//! each column named with its unit; NaN where a value is missing, with the flag saying why.

use super::markerset::MarkerSet;
use super::render::Rendered;
use super::tracking::Tracking;
use std::fmt::Write as _;

/// `time_s`, each marker's `x_px, y_px, x_m, y_m, flag`, each angle's `rad, rate_rad_s,
/// acc_rad_s2, flag`.
pub fn tracking_csv(tr: &Tracking) -> String {
    let mut s = String::from("frame,time_s");
    for t in &tr.tracks {
        let n = &t.name;
        let _ = write!(s, ",{n}_x_px,{n}_y_px,{n}_x_m,{n}_y_m,{n}_flag");
    }
    for a in &tr.angles {
        let n = &a.name;
        let _ = write!(s, ",{n}_rad,{n}_rate_rad_s,{n}_acc_rad_s2,{n}_flag");
    }
    s.push('\n');
    let mpp = tr.metres_per_pixel;
    let origin = tr.origin;
    for i in 0..tr.info.count {
        let _ = write!(s, "{i},{:.6}", tr.time(i));
        for t in &tr.tracks {
            let p = t.px[i];
            let m = [(p[0] - origin[0]) * mpp, (origin[1] - p[1]) * mpp];
            let _ = write!(s, ",{:.4},{:.4},{:.6},{:.6},{}", p[0], p[1], m[0], m[1], t.flags[i].name());
        }
        for a in &tr.angles {
            let _ = write!(s, ",{:.6},{:.5},{:.4},{}", a.angle[i], a.rate[i], a.acc[i], a.flags[i].name());
        }
        s.push('\n');
    }
    s
}

/// The truth of a rendered video: `time_s` (mid-exposure), each marker's `x_px, y_px`, each
/// angle's `rad, rate_rad_s`.
pub fn truth_csv(r: &Rendered, set: &MarkerSet) -> String {
    let mut s = String::from("frame,time_s");
    for m in &set.markers {
        let _ = write!(s, ",{0}_x_px,{0}_y_px", m.name);
    }
    for a in &set.angles {
        let _ = write!(s, ",{0}_rad,{0}_rate_rad_s", a.name);
    }
    s.push('\n');
    for i in 0..r.frames.len() {
        let _ = write!(s, "{i},{:.6}", i as f64 / r.fps);
        for m in &r.markers {
            let _ = write!(s, ",{:.4},{:.4}", m[i][0], m[i][1]);
        }
        for k in 0..set.angles.len() {
            let _ = write!(s, ",{:.6},{:.5}", r.angles[k][i], r.rates[k][i]);
        }
        s.push('\n');
    }
    s
}
