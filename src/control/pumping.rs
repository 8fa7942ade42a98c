//! McGeer's estimate of the leg-length pumping a climb needs (McGeer 1991, "Passive dynamic
//! biped catalogue", Sec. 4, eq. 15): the legs put in `m g 2 Delta l` per step, what a passive
//! gait of the same step loses, `m g 2 alpha0 l gamma_g`, less what the slope gives,
//!   Delta l / l ~ alpha0 (gamma_g - gamma),
//! `gamma_g` the slope on which the passive walker takes the same step `alpha0`.

use crate::error::{AmblerError, Result};
use crate::gait::{Gait, NewtonOptions, StrideMap, find_gaits, fixed_point};
use crate::num::Options;
use crate::walkers::{SimplestPumped, SimplestWalker, simplest_pump};

/// The measured pumping of a gait of the pumped simplest walker.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PumpedGait {
    /// Half the inter-leg angle at heel strike, `-phi- / 2` \[rad\].
    pub alpha0: f64,
    /// Half the stance leg's extension over the step, `(l(theta-) - l(theta+)) / 2` \[l\].
    pub delta_l: f64,
}

/// `alpha0` and `Delta l` of a gait of `walker` (`simplest_pump.rs`).
pub fn pumped_gait(walker: &SimplestPumped, gait: &Gait<4>) -> PumpedGait {
    let fp = &gait.fixed_point;
    let (start, end) = (fp.state[0], fp.stride.pre[0]);
    let delta_l =
        0.5 * (simplest_pump::leg_length(walker.pump, end) - simplest_pump::leg_length(walker.pump, start));
    PumpedGait { alpha0: -0.5 * fp.stride.pre[2], delta_l }
}

/// McGeer's eq. 15: `Delta l / l ~ alpha0 (gamma_g - gamma)`.
pub fn mcgeer_eq15(alpha0: f64, gamma_g: f64, gamma: f64) -> f64 {
    alpha0 * (gamma_g - gamma)
}

/// The slope `gamma_g` on which the passive simplest walker's gait number `gait` (0 short
/// period, 1 long) has half inter-leg angle `alpha0` at heel strike, by the secant method
/// from Garcia's `alpha0 ~ 0.2 (gamma / 0.009)^(1/3)`, each fixed point found by Newton's
/// method from the one before.
pub fn passive_slope_for_step(alpha0: f64, gait: usize, options: Options) -> Result<f64> {
    if !(alpha0 > 0.0 && alpha0 < 0.6) || gait > 1 {
        return Err(AmblerError::PassiveStepOutOfRange { alpha0, gait });
    }
    let mut g0 = 0.009 * (alpha0 / 0.2).powi(3);
    let first = SimplestWalker::with_slope(g0)?;
    let search = find_gaits(&first, options);
    let Some(found) = search.gaits.get(gait) else {
        return Err(AmblerError::NoPassiveGait {
            gait,
            slope: g0,
            failures: format!("{:?}", search.failures),
        });
    };
    let mut state = found.fixed_point.state;
    let mut a0 = found.fixed_point.state[0] - alpha0;
    let mut g1 = g0 * 1.01;
    for _ in 0..30 {
        let w = SimplestWalker::with_slope(g1)?;
        let mut map = StrideMap::new(&w, options);
        let fp = fixed_point(&mut map, &state, &NewtonOptions::default())?;
        state = fp.state;
        let a1 = fp.state[0] - alpha0;
        if a1.abs() < 1e-13 || a1 == a0 {
            return Ok(g1);
        }
        let g2 = g1 - a1 * (g1 - g0) / (a1 - a0);
        (g0, a0, g1) = (g1, a1, g2);
    }
    Err(AmblerError::FixedPointNotConverged { iters: 30, residual: a0.abs() })
}
