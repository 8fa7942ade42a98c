//! The gait lab's whole C3D pipeline on the treadmill trial (data/gaitalytics_treadmill_c3d:
//! 1206 frames, 124 points of which 26 markers are used, 24 analog channels at 1000 Hz, two
//! plates): read the file, filter markers and forces (6 Hz), inverse dynamics of both legs.
//! Goal: under 20 ms. `scripts/gaitlab_python.py` times the same pipeline in Python.

use ambler::biomech::anthropometry::Anthropometry;
use ambler::biomech::io::C3d;
use ambler::biomech::io::gatk::read_gatk;
use ambler::biomech::leg2d::{FilterSettings, leg2d_2013_filter, leg2d_inverse};
use ambler::biomech::signal::PassStart;
use ambler::biomech::trial::{JointCentres, Moments, Side, TrialSettings, c3d_inverse};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::Path;

fn gaitlab(c: &mut Criterion) {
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
    c.bench_function("C3D trial: read, filter, inverse dynamics of both legs", |b| {
        b.iter(|| {
            let c3d = C3d::read(black_box(&file)).expect("the trial");
            c3d_inverse(&c3d, &settings).expect("both legs")
        })
    });
    let bytes = std::fs::read(&file).expect("the trial");
    c.bench_function("C3D trial: parse only (bytes in memory)", |b| {
        b.iter(|| C3d::parse(black_box(&bytes), "trial").expect("the trial"))
    });
    let raw = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/gatk_leg2d_treadmill/rawdata.txt");
    c.bench_function("leg2d preset on rawdata.txt (read and inverse dynamics)", |b| {
        b.iter(|| {
            let t = read_gatk(black_box(&raw)).expect("rawdata");
            leg2d_inverse(&t, 67.2, leg2d_2013_filter(), &Anthropometry::leg2d_2013()).expect("leg")
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30);
    targets = gaitlab
}
criterion_main!(benches);
