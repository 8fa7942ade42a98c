//! The stride function: the Poincare map from just after one heel strike to just after the
//! next (McGeer 1991, Sec. 1, eqs. 1-7; Garcia 1998, Sec. 3), with its exact Jacobian.

use crate::hybrid::{Outcome, StepEnd, StepOptions, run_step, stride_options, switch_loss};
use crate::num::{Integrator, Options};
use crate::walkers::Walker;
use std::fmt;

/// One stride from a start-of-step state.
#[derive(Clone, Debug, PartialEq)]
pub struct Stride<const N: usize> {
    /// State just after the next heel strike.
    pub next: [f64; N],
    /// State just before it.
    pub pre: [f64; N],
    /// Step period.
    pub period: f64,
    /// Energy lost at the impacts inside the step before heel strike (the knee strike).
    pub switch_loss: f64,
    /// `d next / d start`, when asked for.
    pub jacobian: Option<[[f64; N]; N]>,
}

/// Why a stride did not reach heel strike.
#[derive(Clone, Debug, PartialEq)]
pub struct StrideFailure(pub Outcome);

impl StrideFailure {
    /// True when the stride ran out of its work budget (integrator steps, smallest step)
    /// rather than falling: a nearby start will not do better, so a search stops.
    pub fn is_budget(&self) -> bool {
        matches!(self.0, Outcome::IntegratorFailed { .. })
    }
}

impl fmt::Display for StrideFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.fmt(f)
    }
}

/// The stride function of a walker, with its integrators allocated once.
pub struct StrideMap<'a, W, const N: usize> {
    pub walker: &'a W,
    plain: Integrator,
    with_sens: Integrator,
}

/// The state magnitude an absolute tolerance is written for: a component smaller than this at
/// the walker's gait guesses tightens the absolute tolerance in proportion.
const STATE_SCALE: f64 = 1e-3;

/// `options` with the absolute tolerance scaled to the walker's state: `atol * s / 0.001` when
/// the smallest non-zero component `s` of its gait guesses is below 0.001. On a slope of 1e-6 the
/// simplest walker's `phi_dot` is 2e-6 at heel strike, and an absolute tolerance of 1e-10 would
/// leave its long gait's `theta*` wrong by 3e-6 relative.
pub fn scaled_to_state<W: Walker<N>, const N: usize>(walker: &W, options: Options) -> Options {
    let smallest = walker
        .gait_seeds()
        .iter()
        .flat_map(|x| x.iter().map(|v| v.abs()))
        .filter(|v| *v > 0.0 && v.is_finite())
        .fold(f64::INFINITY, f64::min);
    let factor = (smallest / STATE_SCALE).clamp(1e-6, 1.0);
    Options { atol: options.atol * factor, ..options }
}

impl<'a, W: Walker<N>, const N: usize> StrideMap<'a, W, N> {
    /// The stride map with `options`, its absolute tolerance scaled to the walker's state
    /// ([`scaled_to_state`]).
    pub fn new(walker: &'a W, options: Options) -> Self {
        let time_limit = walker.step_time_limit();
        let options = stride_options(options, time_limit);
        let options = scaled_to_state(walker, options);
        StrideMap {
            walker,
            plain: Integrator::new(options, N),
            with_sens: Integrator::new(options, N + N * N),
        }
    }

    /// `P(x)`.
    pub fn stride(&mut self, x: &[f64; N]) -> Result<Stride<N>, StrideFailure> {
        self.run(x, false)
    }

    /// `P(x)` and `DP(x)`.
    pub fn stride_with_jacobian(&mut self, x: &[f64; N]) -> Result<Stride<N>, StrideFailure> {
        self.run(x, true)
    }

    /// `P(x)` of another walker of the same kind (the same walker on another slope, for
    /// rough terrain), with this map's integrators.
    pub fn stride_of(&mut self, walker: &W, x: &[f64; N]) -> Result<Stride<N>, StrideFailure> {
        self.run_walker(walker, x, false)
    }

    fn run(&mut self, x: &[f64; N], sensitivities: bool) -> Result<Stride<N>, StrideFailure> {
        self.run_walker(self.walker, x, sensitivities)
    }

    fn run_walker(
        &mut self,
        walker: &W,
        x: &[f64; N],
        sensitivities: bool,
    ) -> Result<Stride<N>, StrideFailure> {
        let time_limit = walker.step_time_limit();
        let opts = StepOptions { time_limit, sample_dt: None, sensitivities };
        let integ = if sensitivities { &mut self.with_sens } else { &mut self.plain };
        let res = run_step(walker, integ, x, &opts);
        match res.end {
            StepEnd::HeelStrike { time, pre, post, jacobian } => {
                Ok(Stride { next: post, pre, period: time, switch_loss: switch_loss(&res.events), jacobian })
            }
            StepEnd::Fell { guard, time, .. } => {
                Err(StrideFailure(Outcome::Fell { guard: guard.into(), step: 0, time }))
            }
            StepEnd::TimeLimit { .. } => Err(StrideFailure(Outcome::NoHeelStrike { step: 0, time_limit })),
            StepEnd::NonFinite { time } => Err(StrideFailure(Outcome::NonFinite { step: 0, time })),
            StepEnd::Integrator(e) => {
                Err(StrideFailure(Outcome::IntegratorFailed { step: 0, message: e.to_string() }))
            }
        }
    }

    /// `DP(x)` by central finite differences with step `h` (for checking the exact Jacobian).
    pub fn jacobian_fd(&mut self, x: &[f64; N], h: f64) -> Result<[[f64; N]; N], StrideFailure> {
        let mut jac = [[0.0; N]; N];
        for j in 0..N {
            let (mut xp, mut xm) = (*x, *x);
            xp[j] += h;
            xm[j] -= h;
            let p = self.stride(&xp)?.next;
            let m = self.stride(&xm)?.next;
            for i in 0..N {
                jac[i][j] = (p[i] - m[i]) / (2.0 * h);
            }
        }
        Ok(jac)
    }
}
