//! The long analyses report their progress (issue 11, item 18: sweep, bifurcation, contour
//! and control ran for seconds to minutes with nothing on screen). The command line draws
//! the reports on a terminal; here a recorder checks what they say.

use ambler::control::{Controller, linearise, lqr_design, run_controlled_with_progress};
use ambler::gait::{
    ContinuationOptions, DiagramOptions, GridAxis, Scale, bifurcation_diagram_with_progress,
    continue_gaits_with_progress, contour_with_progress, find_gaits,
};
use ambler::num::Options;
use ambler::progress::Progress;
use ambler::walkers::{CompassGait, SimplestWalker, Walker};
use std::sync::Mutex;

#[derive(Default)]
struct Recorder(Mutex<Vec<(f64, f64)>>);

impl Progress for Recorder {
    fn report(&self, done: f64, total: f64) {
        self.0.lock().unwrap().push((done, total));
    }
}

impl Recorder {
    fn reports(&self) -> Vec<(f64, f64)> {
        self.0.lock().unwrap().clone()
    }
}

/// Every report within `[0, total]` with a constant total.
fn in_range(r: &[(f64, f64)]) -> bool {
    r.iter().all(|&(d, t)| t > 0.0 && (0.0..=t).contains(&d) && t == r[0].1)
}

#[test]
fn a_sweep_reports_its_position_in_the_range() {
    let w = SimplestWalker::with_slope(0.004).unwrap();
    let opts = ContinuationOptions::new("slope", 0.004, 0.012, Scale::Linear, Options::default());
    let rec = Recorder::default();
    let c = continue_gaits_with_progress(&w, &opts, &rec).unwrap();
    let r = rec.reports();
    let points: usize = c.branches.iter().map(|b| b.points.len()).sum();
    assert!(
        r.len() + 2 * c.branches.len() >= points && !r.is_empty(),
        "{} reports, {points} points",
        r.len()
    );
    assert!(in_range(&r), "{r:?}");
    // both gaits reach the far end of the range
    assert!(r.iter().filter(|&&(d, _)| d > 0.999).count() >= 2, "{r:?}");
}

#[test]
fn a_diagram_a_contour_and_a_controlled_walk_report_their_counts() {
    let w = SimplestWalker::with_slope(0.01).unwrap();
    let start = find_gaits(&w, Options::default()).gaits[1].fixed_point.state;
    let values: Vec<f64> = (0..6).map(|i| 0.010 + 0.001 * i as f64).collect();
    let opts = DiagramOptions {
        param: "slope".into(),
        values,
        transient: 20,
        keep: 8,
        integrator: Options::default(),
    };
    let rec = Recorder::default();
    bifurcation_diagram_with_progress(&w, &start, &opts, &rec).unwrap();
    assert_eq!(rec.reports(), (1..=6).map(|i| (i as f64, 6.0)).collect::<Vec<_>>());

    let lvl = SimplestWalker::with_slope(0.0).unwrap();
    let x = GridAxis { param: "pushoff".into(), lo: 0.01, hi: 0.04, cells: 4 };
    let y = GridAxis { param: "pushoff_angle".into(), lo: 0.0, hi: 0.2, cells: 3 };
    let rec = Recorder::default();
    contour_with_progress(&lvl, &x, &y, Options::default(), &rec).unwrap();
    let r = rec.reports();
    assert!(!r.is_empty() && in_range(&r) && r[0].1 == 12.0, "{r:?}");

    let c = CompassGait::goswami(3f64.to_radians()).unwrap();
    let g = find_gaits(&c, Options::default()).gaits.into_iter().find(|g| g.name == "short-period").unwrap();
    let inputs = vec!["hip_torque".to_string()];
    let lin = linearise(&c, Options::default(), &g.fixed_point, &inputs, 1e-6).unwrap();
    let k = lqr_design(&lin, 1.0, 1.0).unwrap().k;
    let ctl = Controller::Lqr { u_star: lin.u_star.clone(), x_star: lin.x_star, k };
    let rec = Recorder::default();
    let run =
        run_controlled_with_progress(&c, Options::default(), &inputs, &g.fixed_point.state, &ctl, 5, &rec)
            .unwrap();
    assert_eq!(run.steps.len(), 5);
    assert_eq!(rec.reports(), (1..=5).map(|i| (i as f64, 5.0)).collect::<Vec<_>>());
    let _ = c.name();
}
