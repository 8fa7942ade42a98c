//! The stride function on rough terrain: the step starting at `x` walks on ground turned by a
//! slope change `delta` from the walker's own slope `gamma`.
//!
//! The ground of one step is a ramp of slope `gamma + delta` through the stance foot
//! (Byl & Tedrake 2009, Sec. 3). The walker's own slope parameter carries it into the
//! dynamics and the heel-strike guard, as on a plain ramp; states are always described
//! against the nominal slope `gamma`, so the step re-expresses the start state against the
//! turned ground ([`Walker::turn_ground`]), takes the stride there, and turns the result back:
//!   P_delta(x) = T(-delta) P_{gamma + delta}(T(delta) x).
//! With `delta = 0` this is the plain stride function. The stance foot rolls on the step's
//! ramp; a round foot that crosses the kink between two ramps sees the new ramp only at the
//! next step.

use super::TerrainError;
use super::stride::{StrideFailure, StrideMap};
use crate::error::Result;
use crate::hybrid::Outcome;
use crate::num::Options;
use crate::walkers::Walker;

/// The parameter that tilts the ground.
pub const SLOPE: &str = "slope";

/// Check that `w` has a slope parameter to tilt.
pub fn check_tiltable<W: Walker<N>, const N: usize>(w: &W) -> Result<()> {
    if w.params().specs.iter().any(|s| s.name == SLOPE) {
        Ok(())
    } else {
        Err(TerrainError::NotTiltable { model: w.name().into(), param: SLOPE }.into())
    }
}

/// A stride map over rough terrain, with its integrators allocated once.
pub struct RoughStride<'a, W, const N: usize> {
    map: StrideMap<'a, W, N>,
}

impl<'a, W: Walker<N>, const N: usize> RoughStride<'a, W, N> {
    /// `walker` on its nominal slope; fails when it has no slope parameter.
    pub fn new(walker: &'a W, options: Options) -> Result<Self> {
        check_tiltable(walker)?;
        Ok(RoughStride { map: StrideMap::new(walker, options) })
    }

    /// The walker on ground turned by `delta`.
    pub fn walker_at(&self, delta: f64) -> std::result::Result<W, StrideFailure> {
        let w = self.map.walker;
        w.with_param(SLOPE, w.slope() + delta).map_err(|e| {
            StrideFailure(Outcome::Fell {
                guard: format!("terrain beyond the walker's slope range ({e})"),
                step: 0,
                time: 0.0,
            })
        })
    }

    /// `P_delta(x)`: the state after the next heel strike, against the nominal slope.
    pub fn step(&mut self, x: &[f64; N], delta: f64) -> std::result::Result<[f64; N], StrideFailure> {
        if delta == 0.0 {
            return self.map.stride(x).map(|s| s.next);
        }
        let turned = self.walker_at(delta)?;
        self.step_on(&turned, x, delta)
    }

    /// `P_delta(x)` with the turned walker already built (`turned = walker_at(delta)`).
    pub fn step_on(
        &mut self,
        turned: &W,
        x: &[f64; N],
        delta: f64,
    ) -> std::result::Result<[f64; N], StrideFailure> {
        let start = turned.turn_ground(x, delta);
        let s = self.map.stride_of(turned, &start)?;
        Ok(turned.turn_ground(&s.next, -delta))
    }

    pub fn walker(&self) -> &'a W {
        self.map.walker
    }
}

/// A short name for why a stride failed: the fall guard's name, or the kind of failure.
pub fn fall_cause(f: &StrideFailure) -> String {
    match &f.0 {
        Outcome::Fell { guard, .. } => guard.clone(),
        Outcome::NoHeelStrike { .. } => "no heel strike within the step's time limit".into(),
        Outcome::NonFinite { .. } => "state became non-finite".into(),
        Outcome::IntegratorFailed { error, .. } => format!("integrator failed: {error}"),
        Outcome::Completed { .. } => "completed".into(),
    }
}
