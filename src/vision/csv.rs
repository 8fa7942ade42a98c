//! CSV tables of a tracking run and of a rendered truth: one row per frame, `time_s` first,
//! each column named with its unit; a value that is missing (a lost marker, a rate whose
//! five-point stencil meets a gap) is an empty field, with the flag saying why.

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
    for i in 0..tr.info.count {
        let _ = write!(s, "{i},{:.6}", tr.time(i));
        for t in &tr.tracks {
            let p = t.px[i];
            let m = tr.metres(p);
            let _ = write!(
                s,
                ",{},{},{},{},{}",
                field(p[0], 4),
                field(p[1], 4),
                field(m[0], 6),
                field(m[1], 6),
                t.flags[i].name()
            );
        }
        for a in &tr.angles {
            let _ = write!(
                s,
                ",{},{},{},{}",
                field(a.angle[i], 6),
                field(a.rate[i], 5),
                field(a.acc[i], 4),
                a.flags[i].name()
            );
        }
        s.push('\n');
    }
    s
}

/// `v` with `digits` decimals, or nothing if it is not finite.
fn field(v: f64, digits: usize) -> String {
    if v.is_finite() { format!("{v:.digits$}") } else { String::new() }
}

/// The truth of a rendered video: `time_s` (the camera's clock, frame i at i / fps, as
/// `ambler track` counts it), each marker's `x_px, y_px` and each angle's `rad, rate_rad_s`
/// at the middle of the frame's exposure.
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
            let _ = write!(s, ",{},{}", field(m[i][0], 4), field(m[i][1], 4));
        }
        for k in 0..set.angles.len() {
            let _ = write!(s, ",{},{}", field(r.angles[k][i], 6), field(r.rates[k][i], 5));
        }
        s.push('\n');
    }
    s
}
