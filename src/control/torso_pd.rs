//! A torso held upright by a PD torque at the hip (McGeer 1991, "Passive dynamic biped
//! catalogue", Fig. 4): on a walker whose torso is a coordinate ([`ForceInput::torso_coords`])
//! the torque on the torso is `tau = -kp (theta_T - theta_ref) - kd theta_T'`, reacting on
//! the stance leg: `u[torso] += tau`, `u[stance] -= tau`. Its power `tau (theta_T' -
//! theta_st')` is integrated along the step (the damping makes its work depend on the path).
//! A walker file's `[torso]` table (`kp`, `kd`, `angle`) names it.

use super::actuator::Actuator;
use crate::real::Real;
use crate::walkers::{ForceInput, ImpulseInput};

/// A PD torque holding the torso at the angle `angle` from the vertical.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TorsoPd {
    /// Proportional gain [torque/rad] and derivative gain [torque time/rad].
    pub kp: f64,
    pub kd: f64,
    /// Target torso angle from the vertical \[rad\], positive leaning forward.
    pub angle: f64,
}

impl TorsoPd {
    /// `tau` at `x` on the torso at coordinate `torso` of a state of `N` entries.
    #[inline]
    fn torque<D: Real, const N: usize>(&self, torso: usize, x: &[D; N]) -> D {
        -(x[torso] - self.angle) * self.kp - x[N / 2 + torso] * self.kd
    }
}

impl<W: ForceInput<N> + ImpulseInput<N>, const N: usize> Actuator<W, N> for TorsoPd {
    /// Nothing on a walker whose torso is not a coordinate.
    fn add_forces<D: Real>(&self, walker: &W, _mode: usize, x: &[D; N], u: &mut [D]) {
        if let Some((torso, stance)) = walker.torso_coords() {
            let tau = self.torque(torso, x);
            u[torso] += tau;
            u[stance] -= tau;
        }
    }
    /// `tau (theta_T' - theta_st')`.
    fn power(&self, walker: &W, _mode: usize, x: &[f64; N]) -> Option<f64> {
        let (torso, stance) = walker.torso_coords()?;
        let n = N / 2;
        Some(self.torque(torso, x) * (x[n + torso] - x[n + stance]))
    }
}
