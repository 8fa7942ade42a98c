//! A constant hip torque `tau` [torque unit] through the step (McGeer 1991, Sec. 5), positive
//! swinging the swing leg forward and reacting on the stance leg: on the walker's hip
//! coordinates `(stance, swing)` ([`ForceInput::hip_coords`]; the compass gait's leg angles)
//! the generalized forces are `u[stance] += tau`, `u[swing] -= tau`. Its work is `tau` times
//! the change of the inter-leg angle `phi = q[stance] - q[swing]`.

use super::actuator::Actuator;
use crate::error::{AmblerError, Result};
use crate::real::{Real, c};
use crate::walkers::{ForceInput, ImpulseInput, Walker};

/// A constant hip torque (parameter `hip_torque`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HipTorque {
    /// `tau` [torque unit].
    pub torque: f64,
}

impl HipTorque {
    /// The hip torque named by the walker's parameter `hip_torque`.
    pub fn from_params<W: Walker<N>, const N: usize>(walker: &W) -> Self {
        HipTorque { torque: walker.params().get("hip_torque") }
    }

    /// A torque `tau` on `walker`; an error for a non-zero torque on a walker without hip
    /// coordinates.
    pub fn on<W: ForceInput<N>, const N: usize>(walker: &W, torque: f64) -> Result<Self> {
        if torque != 0.0 && walker.hip_coords().is_none() {
            return Err(AmblerError::ActuatorNotTaken {
                model: walker.name().into(),
                name: "hip_torque".into(),
                value: torque,
                what: "torque at the hip".into(),
            });
        }
        Ok(HipTorque { torque })
    }
}

impl<W: ForceInput<N> + ImpulseInput<N>, const N: usize> Actuator<W, N> for HipTorque {
    /// Nothing on a walker without hip coordinates ([`HipTorque::on`] refuses it).
    fn add_forces<D: Real>(&self, walker: &W, _mode: usize, _x: &[D; N], u: &mut [D]) {
        if let Some((st, sw)) = walker.hip_coords() {
            u[st] += c::<D>(self.torque);
            u[sw] += c::<D>(-self.torque);
        }
    }
    fn power(&self, _walker: &W, _mode: usize, _x: &[f64; N]) -> Option<f64> {
        None
    }
    /// `tau (phi_pre - phi_start)`.
    fn swing_work(&self, walker: &W, start: &[f64; N], pre: &[f64; N]) -> f64 {
        match walker.hip_coords() {
            Some((st, sw)) => self.torque * ((pre[st] - pre[sw]) - (start[st] - start[sw])),
            None => 0.0,
        }
    }
    fn rebuild(&self, walker: &W) -> Result<Self> {
        Ok(Self::from_params(walker))
    }
}
