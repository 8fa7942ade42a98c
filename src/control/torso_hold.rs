//! The torque that holds a torso at its lean (McGeer 1991, eqs. 16-19): a torso of mass `m_T`
//! with its centre `c_T` from the hip, held at a lean `beta` (positive reclining backward) by
//! a torque against the stance leg. Held at a fixed angle the torso only translates with the
//! hip, so its mass joins the hip mass (the compass gait's `CompassPlant`); the holding
//! torque is McGeer's quasi-static `T_H = -m_T g c_T sin(beta)` (eq. 16: the part of the exact
//! holding torque due to the hip's acceleration is neglected, as McGeer's estimate does), on
//! the stance leg: it brakes a descent for `beta > 0`. On the walker's force port it is
//! `u[stance] += T_H` on the stance leg's coordinate ([`ForceInput::hip_coords`]), with the
//! reaction `u[torso] -= T_H` on a walker whose torso is a coordinate
//! ([`ForceInput::torso_coords`]). Its work is `T_H` times the stance leg's rotation relative
//! to the torso (eq. 17; the held torso does not turn).

use super::actuator::Actuator;
use crate::error::Result;
use crate::real::{Real, c};
use crate::walkers::{ForceInput, ImpulseInput, Walker};

/// The torso's holding torque on the stance leg (parameters `torso_mass`, `torso_com`,
/// `torso_lean`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TorsoHold {
    /// `T_H` [torque unit].
    pub torque: f64,
}

impl TorsoHold {
    /// McGeer's eq. 16 from the walker's torso parameters and its gravity.
    pub fn from_params<W: Walker<N>, const N: usize>(walker: &W) -> Self {
        let p = walker.params();
        let (mass, com, lean) = (p.get("torso_mass"), p.get("torso_com"), p.get("torso_lean"));
        TorsoHold { torque: -mass * walker.gravity() * com * lean.sin() }
    }

    /// The coordinates it acts on: the stance leg's, and the torso's if it is one.
    fn coords<W: ForceInput<N>, const N: usize>(walker: &W) -> Option<(usize, Option<usize>)> {
        match walker.torso_coords() {
            Some((torso, stance)) => Some((stance, Some(torso))),
            None => walker.hip_coords().map(|(stance, _)| (stance, None)),
        }
    }
}

impl<W: ForceInput<N> + ImpulseInput<N>, const N: usize> Actuator<W, N> for TorsoHold {
    fn add_forces<D: Real>(&self, walker: &W, _mode: usize, _x: &[D; N], u: &mut [D]) {
        if let Some((stance, torso)) = Self::coords(walker) {
            u[stance] += c::<D>(self.torque);
            if let Some(t) = torso {
                u[t] += c::<D>(-self.torque);
            }
        }
    }
    fn power(&self, _walker: &W, _mode: usize, _x: &[f64; N]) -> Option<f64> {
        None
    }
    /// `T_H (theta_st,pre - theta_st,start)` (McGeer eq. 17), relative to the torso.
    fn swing_work(&self, walker: &W, start: &[f64; N], pre: &[f64; N]) -> f64 {
        match Self::coords(walker) {
            Some((s, None)) => self.torque * (pre[s] - start[s]),
            Some((s, Some(t))) => self.torque * ((pre[s] - pre[t]) - (start[s] - start[t])),
            None => 0.0,
        }
    }
    fn rebuild(&self, walker: &W) -> Result<Self> {
        Ok(Self::from_params(walker))
    }
}
