//! Run the gait lab's whole C3D pipeline (read, filter, inverse dynamics of both legs) N times,
//! for instruction counts that do not depend on the machine's load:
//! `valgrind --tool=callgrind --dump-instr=no target/release/examples/gaitlab_loop 10`, less the
//! run with `0`, over 10.

use ambler::biomech::anthropometry::Anthropometry;
use ambler::biomech::io::C3d;
use ambler::biomech::leg2d::FilterSettings;
use ambler::biomech::signal::PassStart;
use ambler::biomech::trial::{JointCentres, Moments, Side, TrialSettings, c3d_inverse};
use std::path::Path;

fn main() {
    let n: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(1);
    let file =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("data/gaitalytics_treadmill_c3d/treadmill_events.c3d");
    let settings = TrialSettings {
        filter: FilterSettings { cutoff_hz: 6.0, start: PassStart::Reset },
        anthro: Anthropometry::winter(),
        mass_kg: None,
        fz_threshold: 20.0,
        sides: vec![Side::Left, Side::Right],
        joint_centres: JointCentres::Markers,
        moments: Moments::Sagittal,
    };
    let mut frames = 0;
    for _ in 0..n {
        let c3d = C3d::read(&file).expect("the trial");
        frames += c3d_inverse(&c3d, &settings).expect("both legs").time.len();
    }
    println!("{n} runs, {frames} frames");
}
