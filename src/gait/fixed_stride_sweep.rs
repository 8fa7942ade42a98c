//! Following fixed-stride gaits in a second parameter (McGeer 1991, Fig. 13: period,
//! equilibrium slope and dominant multipliers against hip width at `theta_C = -0.3`) by
//! natural-parameter continuation: each point is the fixed-stride solve
//! ([`fixed_stride_point`]) from the last two points' linear extrapolation, the step halved
//! where it fails. Where the two gaits merge (McGeer's "pinch off") neither continues; the
//! fold is estimated from the gap between them, which near a fold closes as
//! `gap^2 ~ (v_fold - v)`.

use super::FixedStrideError;
use super::eigen::modes;
use super::fixed_stride::{FixedStride, find_fixed_stride_gaits, fixed_stride_point};
use super::newton::NewtonOptions;
use crate::error::{AmblerError, Result};
use crate::num::Options;
use crate::walkers::Walker;
use nalgebra::Complex;

/// One point of a fixed-stride branch.
#[derive(Clone, Debug)]
pub struct FixedStridePoint<const N: usize> {
    /// The swept parameter's value.
    pub value: f64,
    /// The solved parameter's value (the equilibrium slope).
    pub solved: f64,
    pub state: [f64; N],
    pub period: f64,
    /// Multipliers by decreasing modulus.
    pub eigenvalues: Vec<Complex<f64>>,
    /// Their eigenvectors, scaled to unit length over the state without `skip` (a variable the
    /// section fixes, such as McGeer's swing pitch), or over the whole state.
    pub eigenvectors: Vec<Vec<Complex<f64>>>,
}

/// A followed fixed-stride gait.
#[derive(Clone, Debug)]
pub struct FixedStrideBranch<const N: usize> {
    pub gait: String,
    pub points: Vec<FixedStridePoint<N>>,
    /// Why it stopped: the end of the range, or the last value with a gait.
    pub end: String,
}

/// The branches, and where the first two merge if they stop together.
#[derive(Clone, Debug)]
pub struct FixedStrideSweep<const N: usize> {
    pub branches: Vec<FixedStrideBranch<N>>,
    /// The fold estimated from the two gaits' closing gap, and the gap at their last common value.
    pub merge: Option<(f64, f64)>,
    pub notes: Vec<String>,
}

/// Settings of the sweep.
#[derive(Clone, Debug)]
pub struct FixedStrideSweepOptions {
    pub param: String,
    pub from: f64,
    pub to: f64,
    /// Largest step in the swept parameter.
    pub step: f64,
    /// The step is halved down to this before a branch is given up.
    pub min_step: f64,
    /// A state variable left out of the eigenvectors' length (one the section fixes:
    /// `mcgeer-3d`'s swing pitch, index 3, to compare with McGeer's Table 2).
    pub skip: Option<usize>,
}

fn point<const N: usize>(
    value: f64,
    solved: f64,
    fp: &super::newton::FixedPoint<N>,
    skip: Option<usize>,
) -> Result<FixedStridePoint<N>> {
    let ms = modes(&fp.jacobian)?;
    let unit = |v: &[Complex<f64>]| -> Vec<Complex<f64>> {
        let n = (0..N).filter(|&k| Some(k) != skip).map(|k| v[k].norm_sqr()).sum::<f64>().sqrt();
        v.iter().map(|c| if n > 0.0 { c / n } else { *c }).collect()
    };
    Ok(FixedStridePoint {
        value,
        solved,
        state: fp.state,
        period: fp.stride.period,
        eigenvalues: ms.iter().map(|m| m.value).collect(),
        eigenvectors: ms.iter().map(|m| unit(&m.vector)).collect(),
    })
}

/// Follow every fixed-stride gait found at `opts.from` to `opts.to`.
pub fn sweep_fixed_stride<W: Walker<N>, const N: usize>(
    walker: &W,
    options: Options,
    spec: &FixedStride,
    opts: &FixedStrideSweepOptions,
) -> Result<FixedStrideSweep<N>> {
    if opts.param == spec.param {
        return Err(FixedStrideError::SweepOfSolved { param: opts.param.clone() }.into());
    }
    if !(opts.step > 0.0 && opts.min_step > 0.0 && opts.from.is_finite() && opts.to.is_finite())
        || opts.from == opts.to
    {
        return Err(AmblerError::EmptyRange { param: opts.param.clone(), from: opts.from, to: opts.to });
    }
    walker.with_param(&opts.param, opts.to)?;
    let w0 = walker.with_param(&opts.param, opts.from)?;
    let search = find_fixed_stride_gaits(&w0, options, spec);
    let mut notes: Vec<String> = Vec::new();
    if search.gaits.is_empty() {
        notes.push(format!(
            "no fixed-stride gait at {} = {}{}",
            opts.param,
            opts.from,
            search.failures.first().map(|f| format!(": {f}")).unwrap_or_default()
        ));
    }
    let dir = (opts.to - opts.from).signum();
    let newton = NewtonOptions::default();
    let mut branches = Vec::new();
    for g in &search.gaits {
        let mut points = vec![point(opts.from, g.value, &g.gait.fixed_point, opts.skip)?];
        let mut h = opts.step;
        let end = loop {
            let last = points.last().expect("a first point");
            if (last.value - opts.to) * dir >= 0.0 {
                break format!("reached the end of the range at {}", opts.to);
            }
            if h < opts.min_step {
                break format!("no gait beyond {} = {:.6} (step {:.1e})", opts.param, last.value, h);
            }
            let v =
                if ((last.value + dir * h) - opts.to) * dir > 0.0 { opts.to } else { last.value + dir * h };
            // linear extrapolation from the last two points
            let (guess, u0) = match points.len() {
                1 => (last.state, last.solved),
                n => {
                    let prev = &points[n - 2];
                    let t = (v - last.value) / (last.value - prev.value);
                    (
                        std::array::from_fn(|k| last.state[k] + t * (last.state[k] - prev.state[k])),
                        last.solved + t * (last.solved - prev.solved),
                    )
                }
            };
            let attempt = walker
                .with_param(&opts.param, v)
                .and_then(|wv| fixed_stride_point(&wv, options, spec, &guess, u0, &newton));
            match attempt {
                Ok((ws, fp)) => {
                    let solved = ws.params().get(&spec.param);
                    points.push(point(v, solved, &fp, opts.skip)?);
                    h = (1.5 * h).min(opts.step);
                }
                Err(_) => h *= 0.5,
            }
        };
        branches.push(FixedStrideBranch { gait: g.gait.name.clone(), points, end });
    }
    let merge = if branches.len() >= 2 { merge_estimate(&branches[0], &branches[1]) } else { None };
    Ok(FixedStrideSweep { branches, merge, notes })
}

/// `b` interpolated linearly at `value` (state and solved parameter), inside its points.
fn interpolate<const N: usize>(b: &FixedStrideBranch<N>, value: f64) -> Option<([f64; N], f64)> {
    b.points.windows(2).find_map(|w| {
        let (p, q) = (&w[0], &w[1]);
        let (lo, hi) = (p.value.min(q.value), p.value.max(q.value));
        if value < lo || value > hi || p.value == q.value {
            return None;
        }
        let t = (value - p.value) / (q.value - p.value);
        Some((
            std::array::from_fn(|k| p.state[k] + t * (q.state[k] - p.state[k])),
            p.solved + t * (q.solved - p.solved),
        ))
    })
}

/// The fold where two branches meet, from the gap between them (max norm over the state and
/// the solved parameter; `b` interpolated at `a`'s values): a line through `(v, gap^2)` over
/// the last three values, extrapolated to zero gap. `None` unless both branches stopped
/// short of the range's end and the estimate lies near their ends.
fn merge_estimate<const N: usize>(a: &FixedStrideBranch<N>, b: &FixedStrideBranch<N>) -> Option<(f64, f64)> {
    if !a.end.starts_with("no gait") || !b.end.starts_with("no gait") {
        return None;
    }
    let common: Vec<(f64, f64)> = a
        .points
        .iter()
        .filter_map(|p| {
            let (x, u) = interpolate(b, p.value)?;
            Some((p.value, (0..N).map(|k| (p.state[k] - x[k]).abs()).fold((p.solved - u).abs(), f64::max)))
        })
        .collect();
    if common.len() < 3 {
        return None;
    }
    let tail = &common[common.len() - 3..];
    let n = tail.len() as f64;
    let mx = tail.iter().map(|p| p.0).sum::<f64>() / n;
    let my = tail.iter().map(|p| p.1 * p.1).sum::<f64>() / n;
    let sxx: f64 = tail.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = tail.iter().map(|p| (p.0 - mx) * (p.1 * p.1 - my)).sum();
    if sxx <= 0.0 || sxy == 0.0 {
        return None;
    }
    let fold = mx - my / (sxy / sxx);
    let (la, lb) = (a.points.last()?.value, b.points.last()?.value);
    let span = (tail[2].0 - tail[0].0).abs() + (la - lb).abs();
    if (fold - la.max(lb)).abs() > 3.0 * span {
        return None;
    }
    Some((fold, tail[2].1))
}
