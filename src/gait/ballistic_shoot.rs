//! The shooting shared by the stiff-legged and the kneed ballistic swing: Newton's method on
//! the unknown starting rates of an unpowered mode so that its flow reaches given end angles
//! at a given time. A state of `N` components is `K = N / 2` angles and their `K` rates; the
//! start angles are given, the `K` start rates are the unknowns and the `K` end angles the
//! targets. The Jacobian `d q(T) / d q'(0)` is exact: the upper right block of the sensitivity
//! matrix `Phi(T)` of the variational equations `Phi' = Df(x) Phi`, integrated with the state
//! (`hybrid::ModeFlow`).

use super::BallisticError;
use crate::error::{AmblerError, Result};
use crate::hybrid::{HybridModel, ModeFlow};
use crate::num::{Options, integrate};
use nalgebra::{DMatrix, DVector};

/// Newton's method stops when every end angle is met to this \[rad\].
pub const ANGLE_TOLERANCE: f64 = 1e-10;
const MAX_ITERATIONS: usize = 40;
/// Samples along the swing at which its checks are evaluated.
pub const SWING_SAMPLES: usize = 200;

/// A solved shot: the start state, the end state at the step time, Newton's iterations.
#[derive(Clone, Debug, PartialEq)]
pub struct Shot<const N: usize> {
    pub start: [f64; N],
    pub end: [f64; N],
    pub iterations: usize,
}

fn failed(e: impl std::fmt::Display) -> AmblerError {
    AmblerError::StrideFailed { reason: e.to_string() }
}

/// The state at `time` from `start` in `mode`, and the Jacobian of its `N / 2` angles with
/// respect to the `N / 2` starting rates (row `i`: end angle `i`, column `j`: start rate `j`).
pub fn end_and_jacobian<M: HybridModel<N>, const N: usize>(
    model: &M,
    mode: usize,
    start: &[f64; N],
    time: f64,
    options: Options,
) -> Result<([f64; N], DMatrix<f64>)> {
    let k = N / 2;
    let mut x0 = vec![0.0; N + N * N];
    x0[..N].copy_from_slice(start);
    for i in 0..N {
        x0[N + i * N + i] = 1.0;
    }
    let sys = ModeFlow { model, mode, sensitivities: true };
    let (x, _) = integrate(&sys, options, 0.0, &x0, time).map_err(failed)?;
    let end: [f64; N] = x[..N].try_into().expect("state length");
    // Phi row-major: Phi[i][j] = d x_i(T) / d x_j(0)
    let jac = DMatrix::from_fn(k, k, |i, j| x[N + i * N + k + j]);
    Ok((end, jac))
}

/// Newton's method on the starting rates: from the start angles `angles` and the first guess
/// `rates` (each `N / 2` long) to the end angles `target` at `time`, in `mode`.
pub fn shoot<M: HybridModel<N>, const N: usize>(
    model: &M,
    mode: usize,
    angles: &[f64],
    rates: &[f64],
    target: &[f64],
    time: f64,
    options: Options,
) -> Result<Shot<N>> {
    let k = N / 2;
    debug_assert!(angles.len() == k && rates.len() == k && target.len() == k);
    let mut start = [0.0; N];
    start[..k].copy_from_slice(angles);
    start[k..].copy_from_slice(rates);
    let mut residual = f64::NAN;
    for iterations in 0..MAX_ITERATIONS {
        let (end, jac) = end_and_jacobian(model, mode, &start, time, options)?;
        let miss = DVector::from_fn(k, |i, _| end[i] - target[i]);
        residual = miss.amax();
        if residual < ANGLE_TOLERANCE {
            return Ok(Shot { start, end, iterations });
        }
        let Some(step) = jac.lu().solve(&miss) else { break };
        for j in 0..k {
            start[k + j] -= step[j];
        }
        if !start.iter().all(|v| v.is_finite()) {
            break;
        }
    }
    Err(AmblerError::FixedPointNotConverged { iters: MAX_ITERATIONS, residual })
}

/// Integrate from `start` over `[0, time]` in `mode`, calling `each(t, x)` at the start and
/// at [`SWING_SAMPLES`] equal steps after it (the swing's checks are evaluated there).
pub fn sample_swing<M: HybridModel<N>, const N: usize>(
    model: &M,
    mode: usize,
    start: &[f64; N],
    time: f64,
    options: Options,
    mut each: impl FnMut(f64, &[f64; N]),
) -> Result<()> {
    let sys = ModeFlow { model, mode, sensitivities: false };
    let mut x = *start;
    each(0.0, &x);
    for i in 1..=SWING_SAMPLES {
        let (t0, t1) = (time * (i - 1) as f64 / SWING_SAMPLES as f64, time * i as f64 / SWING_SAMPLES as f64);
        let (y, _) = integrate(&sys, options, t0, &x, t1).map_err(failed)?;
        x = y[..N].try_into().expect("state length");
        each(t1, &x);
    }
    Ok(())
}

/// The smallest of `value` along samples `(t, x)`, and where: `(value, t)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lowest {
    pub value: f64,
    pub at: f64,
}

impl Lowest {
    pub fn new() -> Self {
        Lowest { value: f64::INFINITY, at: f64::NAN }
    }
    pub fn see(&mut self, t: f64, v: f64) {
        if v < self.value {
            *self = Lowest { value: v, at: t };
        }
    }
}

impl Default for Lowest {
    fn default() -> Self {
        Self::new()
    }
}

/// Step lengths are checked against the legs' reach: the half-angle between the legs of a
/// step of length `length`, `asin(L / (2 l))`, with legs of length `l`.
pub fn half_angle(leg: f64, length: f64) -> Result<f64> {
    if !(length > 0.0 && length < 2.0 * leg) {
        return Err(BallisticError::Length { length, leg }.into());
    }
    Ok((length / (2.0 * leg)).asin())
}

/// A positive, finite step time, or an error naming it.
pub fn check_time(time: f64) -> Result<()> {
    if time > 0.0 && time.is_finite() { Ok(()) } else { Err(BallisticError::Time { time }.into()) }
}

/// Solve every `(length, time)` pair, lengths outer; each cell is given the last solved cell's
/// rates when it has one (the solutions change smoothly along a row), and `solve` falls back
/// on its own first guesses when those fail.
pub fn grid<S: Clone, G: Copy>(
    lengths: &[f64],
    times: &[f64],
    solve: impl Fn(f64, f64, Option<G>) -> Result<S>,
    rates_of: impl Fn(&S) -> G,
) -> Vec<(f64, f64, std::result::Result<S, String>)> {
    let mut cells = Vec::with_capacity(lengths.len() * times.len());
    for &length in lengths {
        let mut last: Option<G> = None;
        for &time in times {
            let step = solve(length, time, last);
            last = step.as_ref().ok().map(&rates_of);
            cells.push((length, time, step.map_err(|e| e.to_string())));
        }
    }
    cells
}
