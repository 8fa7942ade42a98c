//! Issue 6, part 4: footfall ("stepping stone") control, McGeer 1991 (Sec. 5,
//! eqs. 23-24): a hip torque held through each step chosen from the linearised stride
//! function to put the next foot on a given foothold.

use ambler::control::{Controller, footfall_law, linearise, read_footholds, run_controlled};
use ambler::gait::find_gaits;
use ambler::num::Options;
use ambler::walkers::CompassGait;

fn footholds(start: f64, lengths: &[f64]) -> Vec<f64> {
    let mut x = start;
    lengths
        .iter()
        .map(|l| {
            x += l;
            x
        })
        .collect()
}

#[test]
fn hip_torque_footfall_control_hits_the_footholds() {
    // Goswami's compass gait on 3 degrees, long-period (stable) gait, input hip_torque.
    let w = CompassGait::goswami(3f64.to_radians()).unwrap();
    let s = find_gaits(&w, Options::default());
    let g = &s.gaits[1];
    let opts = Options::default();
    let lin = linearise(&w, opts, &g.fixed_point, &["hip_torque".into()], 1e-5).unwrap();
    assert!(lin.d[0].abs() > 1e-3, "hip torque changes this step's length: {}", lin.d[0]);
    let law = footfall_law(&lin).unwrap();
    let l0 = lin.step_length;
    // steps 1% longer and shorter than the gait's, alternating with runs of the gait's own
    let lengths: Vec<f64> =
        [1.0, 1.01, 1.01, 0.99, 1.0, 0.99, 1.01, 1.0, 1.0, 1.0].iter().map(|k| k * l0).collect();
    let targets = footholds(0.0, &lengths);
    let x0 = g.fixed_point.state;
    let linear =
        Controller::Footfall { law: Box::new(law.clone()), footholds: targets.clone(), exact: false };
    let run = run_controlled(&w, opts, &["hip_torque".into()], &x0, &linear, 100).unwrap();
    assert!(run.stopped.is_none(), "{:?}", run.stopped);
    assert_eq!(run.steps.len(), targets.len());
    // McGeer's linear law: each foot misses by second-order terms only (measured: at most
    // 0.22% of the step for these 1% changes), and the misses do not accumulate because each
    // step aims from where the last foot actually landed
    for st in &run.steps {
        let t = st.target.unwrap();
        assert!((st.foothold - t).abs() < 3e-3 * l0, "step {}: {} vs {t}", st.step, st.foothold);
    }
    let last = run.steps.last().unwrap();
    assert!((last.foothold - last.target.unwrap()).abs() < 1e-4 * l0);
    // and the first step, from the gait itself, is exact to the difference error
    assert!((run.steps[0].foothold - targets[0]).abs() < 1e-7);
    // with Newton on the real stride, every foot lands on its foothold
    let exact = Controller::Footfall { law: Box::new(law), footholds: targets.clone(), exact: true };
    let run = run_controlled(&w, opts, &["hip_torque".into()], &x0, &exact, 100).unwrap();
    assert!(run.stopped.is_none(), "{:?}", run.stopped);
    for st in &run.steps {
        assert!((st.foothold - st.target.unwrap()).abs() < 1e-10, "step {}", st.step);
        assert!(st.energy.imbalance.abs() < 1e-7, "{:?}", st.energy);
    }
    // a longer step needs more torque (it swings the leg forward faster and further)
    assert!(run.steps[1].input[0] > run.steps[0].input[0]);
}

#[test]
fn footholds_files_are_checked() {
    let ok = read_footholds("# positions [m]\n0.5\n1.0 # second\n\n1.6\n").unwrap();
    assert_eq!(ok, vec![0.5, 1.0, 1.6]);
    let e = read_footholds("0.5\n0.4\n").unwrap_err().to_string();
    assert!(e.contains("line 2") && e.contains("0.4") && e.contains("increasing"), "{e}");
    let e = read_footholds("0.5\nfar\n").unwrap_err().to_string();
    assert!(e.contains("line 2") && e.contains("not a number"), "{e}");
    assert!(read_footholds("# nothing\n").is_err());
}
