//! Walking step by step with the control inputs changed between steps, recording the inputs,
//! the errors and the energy of every step.

use super::energetics::{StepEnergy, step_energy};
use super::footfall::FootfallLaw;
use super::linearise::{check_inputs, input_range, with_inputs};
use crate::error::Result;
use crate::gait::StrideMap;
use crate::num::Options;
use crate::walkers::Walker;

/// How the input of each step is chosen.
#[derive(Clone, Debug)]
pub enum Controller<const N: usize> {
    /// Hold the walker's own value (open loop).
    Hold,
    /// `u_k = u* - K (x_k - x*)`, one row of `K` per input.
    Lqr { u_star: Vec<f64>, x_star: [f64; N], k: Vec<[f64; N]> },
    /// McGeer's stepping-stone law to the foothold positions; with `exact`, each step's input
    /// is then corrected by Newton's method on the real stride until the foot lands on its
    /// target.
    Footfall { law: Box<FootfallLaw<N>>, footholds: Vec<f64>, exact: bool },
}

/// One controlled step.
#[derive(Clone, Debug)]
pub struct ControlledStep<const N: usize> {
    pub step: usize,
    /// The inputs used, after limiting each to its parameter's range.
    pub input: Vec<f64>,
    /// Whether the law asked for a value outside an input's range.
    pub saturated: bool,
    pub start: [f64; N],
    pub period: f64,
    pub step_length: f64,
    /// Where the foot landed and where it was meant to (footfall control).
    pub foothold: f64,
    pub target: Option<f64>,
    /// Max-norm distance of the start state from the gait's (LQR and hold).
    pub state_error: Option<f64>,
    pub energy: StepEnergy,
}

/// A controlled walk: the steps taken, and why it stopped early if it did.
#[derive(Clone, Debug)]
pub struct ControlledRun<const N: usize> {
    pub steps: Vec<ControlledStep<N>>,
    pub stopped: Option<String>,
    pub final_state: [f64; N],
}

fn limit(u: f64, lo: f64, hi: f64) -> (f64, bool) {
    let eps = 1e-12 * (1.0 + u.abs());
    if u < lo {
        (lo + eps, true)
    } else if u > hi {
        (hi - eps, true)
    } else {
        (u, false)
    }
}

/// Each input limited to its range, and whether any had to be.
fn limit_all(u: &[f64], ranges: &[(f64, f64)]) -> (Vec<f64>, bool) {
    let mut any = false;
    let limited = u
        .iter()
        .zip(ranges)
        .map(|(&v, &(lo, hi))| {
            let (v, sat) = limit(v, lo, hi);
            any |= sat;
            v
        })
        .collect();
    (limited, any)
}

/// Walk `steps` steps of `walker` from `x0` with the parameters `inputs` set by `controller`.
pub fn run_controlled<W: Walker<N>, const N: usize>(
    walker: &W,
    options: Options,
    inputs: &[String],
    x0: &[f64; N],
    controller: &Controller<N>,
    steps: usize,
) -> Result<ControlledRun<N>> {
    run_controlled_with_progress(walker, options, inputs, x0, controller, steps, &crate::progress::Quiet)
}

/// [`run_controlled`], telling `progress` after every step.
pub fn run_controlled_with_progress<W: Walker<N>, const N: usize>(
    walker: &W,
    options: Options,
    inputs: &[String],
    x0: &[f64; N],
    controller: &Controller<N>,
    steps: usize,
    progress: &dyn crate::progress::Progress,
) -> Result<ControlledRun<N>> {
    let u_hold = check_inputs(walker, inputs)?;
    let ranges: Vec<(f64, f64)> = inputs.iter().map(|n| input_range(walker, n)).collect();
    let mut x = *x0;
    let mut foot = 0.0;
    let mut out = Vec::with_capacity(steps);
    for k in 0..steps {
        let (wanted, target, x_star) = match controller {
            Controller::Hold => (u_hold.clone(), None, None),
            Controller::Lqr { u_star, x_star, k } => {
                let u: Vec<f64> = u_star
                    .iter()
                    .zip(k)
                    .map(|(us, row)| us - (0..N).map(|i| row[i] * (x[i] - x_star[i])).sum::<f64>())
                    .collect();
                (u, None, Some(*x_star))
            }
            Controller::Footfall { law, footholds, .. } => match footholds.get(k) {
                Some(&t) => (law.input(&x, t - foot), Some(t), None),
                None => break,
            },
        };
        let (mut u, mut saturated) = limit_all(&wanted, &ranges);
        let mut w = with_inputs(walker, inputs, &u)?;
        let mut stride = match StrideMap::new(&w, options).stride(&x) {
            Ok(s) => s,
            Err(e) => {
                return Ok(ControlledRun {
                    steps: out,
                    stopped: Some(format!("step {}: {e}", k + 1)),
                    final_state: x,
                });
            }
        };
        if let (Controller::Footfall { law, exact: true, .. }, Some(t)) = (controller, target) {
            // Newton with the linear model's slope D (along the law's direction of least
            // change for several inputs): the foot lands on t to round-off
            for _ in 0..30 {
                let miss = foot + w.step_length(&stride.pre) - t;
                if miss.abs() < 1e-12 {
                    break;
                }
                let next: Vec<f64> = u.iter().zip(&law.direction).map(|(v, dir)| v - dir * miss).collect();
                let (un, sat) = limit_all(&next, &ranges);
                let wn = with_inputs(walker, inputs, &un)?;
                let Ok(sn) = StrideMap::new(&wn, options).stride(&x) else {
                    break;
                };
                (u, saturated, w, stride) = (un, sat, wn, sn);
            }
        }
        let energy = step_energy(&w, &x, &stride);
        let step_length = w.step_length(&stride.pre);
        foot += step_length;
        out.push(ControlledStep {
            step: k + 1,
            input: u,
            saturated,
            start: x,
            period: stride.period,
            step_length,
            foothold: foot,
            target,
            state_error: x_star.map(|xs| (0..N).map(|i| (x[i] - xs[i]).abs()).fold(0.0, f64::max)),
            energy,
        });
        x = stride.next;
        progress.report(out.len() as f64, steps as f64);
    }
    Ok(ControlledRun { steps: out, stopped: None, final_state: x })
}
