//! Many steps in a row: the trajectory, its events, a record per step, and how the run ended.

use super::model::HybridModel;
use super::outcome::Outcome;
use super::step::{Sample, StepEnd, StepEvent, StepOptions, run_step};
use crate::num::{Integrator, Options};

/// What one completed step did.
#[derive(Clone, Debug, PartialEq)]
pub struct StepRecord<const N: usize> {
    /// Step number, from 0.
    pub index: usize,
    /// State just after the previous heel strike.
    pub start: [f64; N],
    /// Duration of the step.
    pub duration: f64,
    /// State just before heel strike.
    pub pre_impact: [f64; N],
    /// State just after heel strike (the next step's start).
    pub post_impact: [f64; N],
    /// Energy at the start of the step, just before and just after heel strike.
    pub energy_start: f64,
    pub energy_pre_impact: f64,
    pub energy_post_impact: f64,
    /// The mode the step was in at heel strike.
    pub end_mode: usize,
    pub events: Vec<StepEvent>,
}

/// A simulation: the completed steps, the samples inside them, and the outcome.
#[derive(Clone, Debug)]
pub struct Trajectory<const N: usize> {
    pub steps: Vec<StepRecord<N>>,
    /// `(step index, sample)`, empty unless samples were asked for.
    pub samples: Vec<(usize, Sample<N>)>,
    pub outcome: Outcome,
    /// The state where the run stopped (the fall state, or the last heel strike).
    pub final_state: [f64; N],
}

/// Simulate up to `steps` steps from `x0`, the state just after a heel strike, keeping
/// every step and sample in memory (see [`simulate_streaming`] for long runs).
pub fn simulate<M: HybridModel<N>, const N: usize>(
    model: &M,
    integrator: Options,
    x0: &[f64; N],
    steps: usize,
    time_limit: f64,
    sample_dt: Option<f64>,
) -> Trajectory<N> {
    let mut records = Vec::with_capacity(steps.min(1 << 16));
    let mut samples = Vec::new();
    let (outcome, final_state) =
        simulate_streaming(model, integrator, x0, steps, time_limit, sample_dt, |index, record, inside| {
            samples.extend(inside.iter().cloned().map(|s| (index, s)));
            if let Some(r) = record {
                records.push(r.clone());
            }
        });
    Trajectory { steps: records, samples, outcome, final_state }
}

/// Simulate up to `steps` steps from `x0` in memory independent of their number: after each
/// step, `on_step(index, record, samples)` gets the step's record (`None` for the step that
/// ended the run early) and the samples inside it. Returns the outcome and the state where
/// the run stopped.
pub fn simulate_streaming<M: HybridModel<N>, const N: usize>(
    model: &M,
    integrator: Options,
    x0: &[f64; N],
    steps: usize,
    time_limit: f64,
    sample_dt: Option<f64>,
    mut on_step: impl FnMut(usize, Option<&StepRecord<N>>, &[Sample<N>]),
) -> (Outcome, [f64; N]) {
    let mut integ = Integrator::new(super::step::stride_options(integrator, time_limit), N);
    let opts = StepOptions { time_limit, sample_dt, sensitivities: false };
    let mut x = *x0;
    for index in 0..steps {
        let res = run_step(model, &mut integ, &x, &opts);
        let outcome = match res.end {
            StepEnd::HeelStrike { time, pre, post, .. } => {
                let end_mode = last_mode(model, &res.events);
                let record = StepRecord {
                    index,
                    start: x,
                    duration: time,
                    pre_impact: pre,
                    post_impact: post,
                    energy_start: model.energy(0, &x),
                    energy_pre_impact: model.energy(end_mode, &pre),
                    energy_post_impact: model.energy(0, &post),
                    end_mode,
                    events: res.events,
                };
                on_step(index, Some(&record), &res.samples);
                x = post;
                continue;
            }
            StepEnd::Fell { guard, time, state } => {
                x = state;
                Outcome::Fell { guard: guard.to_string(), step: index, time }
            }
            StepEnd::TimeLimit { .. } => Outcome::NoHeelStrike { step: index, time_limit },
            StepEnd::NonFinite { time } => Outcome::NonFinite { step: index, time },
            StepEnd::Integrator(e) => Outcome::IntegratorFailed { step: index, error: e },
        };
        on_step(index, None, &res.samples);
        return (outcome, x);
    }
    (Outcome::Completed { steps }, x)
}

/// The mode the step was in when it ended, from its mode-switch events.
fn last_mode<M: HybridModel<N>, const N: usize>(model: &M, events: &[StepEvent]) -> usize {
    let mut mode = 0;
    for ev in events {
        if let Some(g) = model.guards(mode).iter().find(|g| g.name == ev.name)
            && let super::model::GuardEffect::Switch { to } = g.effect
        {
            mode = to;
        }
    }
    mode
}
