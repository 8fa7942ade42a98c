//! Two studies of the seven-link model on its stride, beside the run itself (`ambler human
//! seven-link --euler-steps`, `--kc-table`): the Euler step a ground-force accuracy needs,
//! against dop853 at tolerance 1e-10; and how the contact's stiffness `k` and damping `c`
//! (per sole sphere) shape the vertical ground force.

use crate::human::error::{HumanError, Result};
use crate::human::seven_link::SevenLink;
use crate::human::seven_link_motion::GaitMotion;
use crate::human::seven_link_request::SAMPLE_DT;
use crate::human::seven_link_sim::{Humps, Run, humps, plate_rms_bw, rms_difference, run_prescribed};
use crate::num::{Method, Options};

/// The Euler steps tried \[s\], from 2.5 ms down.
pub const EULER_STEPS: [f64; 8] = [2.5e-3, 1e-3, 5e-4, 2.5e-4, 1e-4, 5e-5, 2.5e-5, 1e-5];

/// The stiffnesses \[N/m\] and dampings \[N s/m\] per sphere of the k-c table.
pub const KC_STIFFNESS: [f64; 3] = [5e4, 2e5, 1e6];
pub const KC_DAMPING: [f64; 3] = [500.0, 2000.0, 5000.0];

/// Euler's error at one step: the RMS of the total vertical force against the reference
/// \[body weights\], or why the run failed.
#[derive(Clone, Debug, PartialEq)]
pub struct EulerStep {
    pub dt: f64,
    pub rms_bw: std::result::Result<f64, String>,
}

/// Euler's steps against dop853 at tolerance 1e-10, and the reference's accepted steps.
#[derive(Clone, Debug, PartialEq)]
pub struct EulerSteps {
    pub reference_steps: usize,
    pub steps: Vec<EulerStep>,
}

/// The total vertical force of every sample \[body weights\].
fn vertical_bw(r: &Run, weight: f64) -> Vec<f64> {
    r.samples.iter().map(|s| s.vertical() / weight).collect()
}

/// Euler's step for a ground-force accuracy: the prescribed stride at each of
/// [`EULER_STEPS`] against dop853 at tolerance 1e-10.
pub fn euler_steps(sl: &SevenLink, motion: &GaitMotion) -> Result<EulerSteps> {
    let w = sl.weight();
    let reference =
        run_prescribed(sl, motion, Options { rtol: 1e-10, atol: 1e-10, ..Options::default() }, SAMPLE_DT, 1)
            .map_err(|error| HumanError::Run { what: "the dop853 reference run failed".into(), error })?;
    let f_ref = vertical_bw(&reference, w);
    let steps = EULER_STEPS
        .iter()
        .map(|&dt| {
            let o = Options { method: Method::Euler, dt, max_steps: 1_000_000, ..Options::default() };
            let rms_bw = run_prescribed(sl, motion, o, SAMPLE_DT, 1)
                .map(|r| rms_difference(&vertical_bw(&r, w), &f_ref))
                .map_err(|e| e.to_string());
            EulerStep { dt, rms_bw }
        })
        .collect();
    Ok(EulerSteps { reference_steps: reference.stats.accepted, steps })
}

/// One row of the k-c table: the right foot's two-humped vertical force (if it has one),
/// the largest total vertical force and its RMS against the plates, in body weights.
#[derive(Clone, Debug, PartialEq)]
pub struct KcRow {
    pub k: f64,
    pub c: f64,
    pub humps: Option<Humps>,
    pub largest_bw: f64,
    pub plates_rms_bw: f64,
}

/// The prescribed stride with the contact's k and c set to each pair of [`KC_STIFFNESS`]
/// and [`KC_DAMPING`], integrated with `options`.
pub fn kc_table(base: &SevenLink, motion: &GaitMotion, options: Options) -> Result<Vec<KcRow>> {
    let mut rows = Vec::new();
    for k in KC_STIFFNESS {
        for c in KC_DAMPING {
            let mut sl = base.clone();
            sl.body.contact.stiffness = k;
            sl.body.contact.damping = c;
            sl.ground = sl.body.ground();
            let w = sl.weight();
            let r = run_prescribed(&sl, motion, options, SAMPLE_DT, 1).map_err(|error| HumanError::Run {
                what: format!("the run with k {k} N/m and c {c} N s/m failed"),
                error,
            })?;
            rows.push(KcRow {
                k,
                c,
                humps: humps(&r.samples, 1, w),
                largest_bw: r.samples.iter().map(|s| s.vertical() / w).fold(0.0, f64::max),
                plates_rms_bw: plate_rms_bw(&r.samples, motion, w),
            });
        }
    }
    Ok(rows)
}
