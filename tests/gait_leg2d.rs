//! GaitAnalysisToolKit's leg2d on its own treadmill data (data/gatk_leg2d_treadmill): the preset
//! reproduces refresults.mat, and the physical default agrees with it where the 2013 run was
//! physically meaningful.

mod gait_support;

use ambler::biomech::anthropometry::Anthropometry;
use ambler::biomech::inverse::LegResult;
use ambler::biomech::io::gatk::read_gatk;
use ambler::biomech::leg2d::{FilterSettings, leg2d_2013_filter, leg2d_inverse};
use ambler::biomech::signal::PassStart;
use gait_support::{data, mat5_matrix};

/// Body mass of subject 7 of the HBM paper, as GaitAnalysisToolKit's test.m gives it.
const MASS: f64 = 67.2;

fn columns(r: &LegResult) -> Vec<(&'static str, &Vec<f64>)> {
    let j = ["hip", "knee", "ankle"];
    let mut c = Vec::new();
    for k in 0..3 {
        c.push((["hip_angle", "knee_angle", "ankle_angle"][k], &r.angle[k]));
    }
    for k in 0..3 {
        c.push((["hip_angvel", "knee_angvel", "ankle_angvel"][k], &r.angvel[k]));
    }
    for k in 0..3 {
        c.push((["hip_moment", "knee_moment", "ankle_moment"][k], &r.moment[k]));
    }
    for (k, _) in j.iter().enumerate() {
        c.push((["hip_Fx", "knee_Fx", "ankle_Fx"][k], &r.force[k][0]));
        c.push((["hip_Fy", "knee_Fy", "ankle_Fy"][k], &r.force[k][1]));
    }
    c
}

fn reference() -> (usize, usize, Vec<f64>) {
    let bytes = std::fs::read(data("gatk_leg2d_treadmill/refresults.mat")).unwrap();
    mat5_matrix(&bytes)
}

#[test]
fn leg2d_preset_reproduces_refresults_to_1e_12_in_all_15_columns() {
    // Oracle: refresults.mat of GaitAnalysisToolKit 0.2.0 (2013), 301 x 15, full doubles.
    // Settings that reproduce it (data/gatk_leg2d_treadmill/README.md): 4 Hz, no filter reset
    // between the passes, thigh and shank with the foot's mass and gyration fractions.
    let table = read_gatk(&data("gatk_leg2d_treadmill/rawdata.txt")).unwrap();
    let r = leg2d_inverse(&table, MASS, leg2d_2013_filter(), &Anthropometry::leg2d_2013()).unwrap();
    let (rows, cols, m) = reference();
    assert_eq!((rows, cols), (301, 15));
    for (j, (name, col)) in columns(&r).into_iter().enumerate() {
        let worst = (0..rows).map(|i| (col[i] - m[j * rows + i]).abs()).fold(0.0, f64::max);
        assert!(worst <= 1e-12, "{name}: max |difference| {worst:e}");
    }
}

fn max_diff_to_reference(r: &LegResult, from: usize, to: usize) -> Vec<f64> {
    let (rows, _, m) = reference();
    columns(r)
        .into_iter()
        .enumerate()
        .map(|(j, (_, c))| (from..to).map(|i| (c[i] - m[j * rows + i]).abs()).fold(0.0, f64::max))
        .collect()
}

#[test]
fn each_odd_setting_is_needed_to_match_the_reference() {
    let table = read_gatk(&data("gatk_leg2d_treadmill/rawdata.txt")).unwrap();
    let bug = Anthropometry::leg2d_2013();
    // 6 Hz (what test.m states) misses it everywhere.
    let six = leg2d_inverse(&table, MASS, FilterSettings { cutoff_hz: 6.0, start: PassStart::Leg2d }, &bug)
        .unwrap();
    assert!(max_diff_to_reference(&six, 50, 250)[0] > 1e-3);
    // Winter's thigh and shank change the knee and hip moments but not the ankle's.
    let winter = leg2d_inverse(&table, MASS, leg2d_2013_filter(), &Anthropometry::winter()).unwrap();
    let d = max_diff_to_reference(&winter, 0, 301);
    assert!(d[8] < 1e-12, "ankle moment depends only on the foot: {:e}", d[8]);
    assert!(d[6] > 1e-2 && d[7] > 1e-2, "hip and knee moments: {:e} {:e}", d[6], d[7]);
    // A clean reset between the passes changes only the first samples (README: about 1e-6
    // in the interior).
    let clean = leg2d_inverse(&table, MASS, FilterSettings { cutoff_hz: 4.0, start: PassStart::Reset }, &bug)
        .unwrap();
    let early = max_diff_to_reference(&clean, 0, 5);
    let interior = max_diff_to_reference(&clean, 100, 301);
    assert!(early.iter().cloned().fold(0.0, f64::max) > 1e-3, "{early:?}");
    assert!(interior[0] < 1e-5 && interior[3] < 1e-4, "{interior:?}");
}
