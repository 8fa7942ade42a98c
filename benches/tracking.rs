//! Coloured-marker tracking on 640x480 frames: the rendered gait of seed 002's kneed walker
//! (`models/guilan-kneed.toml`) with the five markers of `models/markers/guilan-kneed.toml`,
//! sensor noise and uneven lighting. Throughput is in frames: criterion prints frames per
//! second. `scripts/tracking_opencv.py` runs OpenCV's `inRange` and
//! `connectedComponentsWithStats` on the same frames.

use ambler::num::Options;
use ambler::vision::detect::Detector;
use ambler::vision::{Faults, MarkerSet, Motion, RenderOptions, render, track_images};
use ambler::walkers::build;
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;

fn tracking(c: &mut Criterion) {
    let set = MarkerSet::load(std::path::Path::new("models/markers/guilan-kneed.toml")).expect("marker set");
    let w = build("guilan-kneed", &[]).expect("built-in");
    let motion = ambler::with_walker!(&w, w => Motion::of_gait(w, Options::default(), 1, 1e-3))
        .expect("the gait walks");
    let faults = Faults { noise: 4.0, light: 0.3, ..Faults::NONE };
    let r = render(&set, &motion, &RenderOptions { faults, ..RenderOptions::default() }).expect("frames");
    let frames = &r.frames;
    let detector = Detector::new(&set, 640, 480);
    let mut g = c.benchmark_group("tracking 640x480");
    g.throughput(Throughput::Elements(frames.len() as u64));
    g.sample_size(20);
    g.bench_function(format!("{} frames, all threads (track_images)", frames.len()), |b| {
        b.iter(|| track_images(black_box(frames), &set, 60.0).expect("tracked"))
    });
    g.bench_function(format!("{} frames, one thread (detect)", frames.len()), |b| {
        b.iter(|| frames.iter().map(|f| detector.detect(black_box(f)).len()).sum::<usize>())
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default();
    targets = tracking
}
criterion_main!(benches);
