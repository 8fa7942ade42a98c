//! The brute-force bifurcation diagram (Garcia 1998, Fig. 5; Goswami 1998, Fig. 9): at each
//! parameter value walk from the previous value's attractor, drop a transient, and keep the
//! start-of-step states that follow. It shows what the walker does, stable or not: the
//! period-doubling cascade, chaos, and the value where walking fails.

use super::stride::StrideMap;
use crate::error::Result;
use crate::hybrid::Outcome;
use crate::num::Options;
use crate::walkers::Walker;

/// One parameter value of the diagram.
#[derive(Clone, Debug)]
pub struct DiagramColumn<const N: usize> {
    pub value: f64,
    /// Start-of-step states after the transient.
    pub kept: Vec<[f64; N]>,
    /// How the walk failed, if it did (the step counts from the start at this value).
    pub failure: Option<Outcome>,
    /// The smallest `p` with `kept[i + p] = kept[i]` for all kept states, if any.
    pub period: Option<usize>,
}

/// Settings of a diagram.
#[derive(Clone, Debug)]
pub struct DiagramOptions {
    pub param: String,
    pub values: Vec<f64>,
    pub transient: usize,
    pub keep: usize,
    pub integrator: Options,
}

/// States closer than this (max norm) count as the same point of a cycle.
pub const SAME_STATE: f64 = 1e-6;

/// Walk each value in turn from the last state reached at a value where the walker walked
/// (the first from `start`).
pub fn bifurcation_diagram<W: Walker<N>, const N: usize>(
    walker: &W,
    start: &[f64; N],
    opts: &DiagramOptions,
) -> Result<Vec<DiagramColumn<N>>> {
    bifurcation_diagram_with_progress(walker, start, opts, &crate::progress::Quiet)
}

/// [`bifurcation_diagram`], telling `progress` after each value.
pub fn bifurcation_diagram_with_progress<W: Walker<N>, const N: usize>(
    walker: &W,
    start: &[f64; N],
    opts: &DiagramOptions,
    progress: &dyn crate::progress::Progress,
) -> Result<Vec<DiagramColumn<N>>> {
    let mut attractor = *start;
    let mut out = Vec::with_capacity(opts.values.len());
    for &value in &opts.values {
        let (column, next) = diagram_column(walker, &attractor, opts, value)?;
        attractor = next;
        out.push(column);
        progress.report(out.len() as f64, opts.values.len() as f64);
    }
    Ok(out)
}

/// The values `values` of a diagram walked in turn from `start` (a part of
/// [`bifurcation_diagram`]'s values, walked from the state the values before them left):
/// their columns and the state the next value walks from. Parts walked one after another
/// give the whole diagram's columns exactly.
pub fn diagram_part<W: Walker<N>, const N: usize>(
    walker: &W,
    start: &[f64; N],
    opts: &DiagramOptions,
    values: &[f64],
) -> Result<(Vec<DiagramColumn<N>>, [f64; N])> {
    let mut attractor = *start;
    let mut out = Vec::with_capacity(values.len());
    for &value in values {
        let (column, next) = diagram_column(walker, &attractor, opts, value)?;
        attractor = next;
        out.push(column);
    }
    Ok((out, attractor))
}

/// One value of the diagram walked from `start`, and the state the next value walks from:
/// the last state reached if the walker walked, else `start`.
fn diagram_column<W: Walker<N>, const N: usize>(
    walker: &W,
    start: &[f64; N],
    opts: &DiagramOptions,
    value: f64,
) -> Result<(DiagramColumn<N>, [f64; N])> {
    let w = walker.with_param(&opts.param, value)?;
    let mut map = StrideMap::new(&w, opts.integrator);
    let mut x = *start;
    let mut kept = Vec::with_capacity(opts.keep);
    let mut failure = None;
    for step in 0..opts.transient + opts.keep {
        if step >= opts.transient {
            kept.push(x);
        }
        match map.stride(&x) {
            Ok(s) => x = s.next,
            Err(e) => {
                failure = Some(with_step(e.0, step));
                break;
            }
        }
    }
    let next = if failure.is_none() { x } else { *start };
    let period = if failure.is_none() { cycle_period(&kept, opts.keep / 2) } else { None };
    Ok((DiagramColumn { value, kept, failure, period }, next))
}

/// The outcome of a failed stride, with the step it failed in.
pub fn with_step(o: Outcome, step: usize) -> Outcome {
    match o {
        Outcome::Fell { guard, time, .. } => Outcome::Fell { guard, step, time },
        Outcome::NoHeelStrike { time_limit, .. } => Outcome::NoHeelStrike { step, time_limit },
        Outcome::NonFinite { time, .. } => Outcome::NonFinite { step, time },
        Outcome::IntegratorFailed { error, .. } => Outcome::IntegratorFailed { step, error },
        Outcome::Completed { .. } => Outcome::Completed { steps: step },
    }
}

/// The smallest period `p <= max_period` of the sequence `xs` (every `xs[i + p]` within
/// [`SAME_STATE`] of `xs[i]`).
pub fn cycle_period<const N: usize>(xs: &[[f64; N]], max_period: usize) -> Option<usize> {
    (1..=max_period.min(xs.len().saturating_sub(1)))
        .find(|&p| (0..xs.len() - p).all(|i| (0..N).all(|j| (xs[i + p][j] - xs[i][j]).abs() < SAME_STATE)))
}
