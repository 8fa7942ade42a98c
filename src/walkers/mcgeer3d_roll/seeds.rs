//! Start-of-step guesses for the roll-spring biped: `mcgeer-3d`'s gaits at the same geometry,
//! with each roll spring deflected to where it holds the static load at that pose.

use super::McGeer3dRoll;
use super::tree::tree_coordinates;
use crate::gait::find_gaits;
use crate::mech::multibody::{Data, bias_force};
use crate::num::Options;
use crate::walkers::Walker;
use crate::walkers::mcgeer3d::McGeer3d;

/// Iterations of the static balance and of the swing-pitch solve.
const ITERATIONS: usize = 40;

impl McGeer3dRoll {
    /// `x` with its roll angles at static balance, `k (beta - beta_0) + g_beta(q) = 0` for the
    /// gravity torque `g_beta` on each roll joint at the pose (the core's bias at rest), and
    /// the roll rates zero; by fixed-point iteration, which converges while `k` exceeds the
    /// gravity stiffness of a roll joint (`m_leg c` for the swing leg).
    pub fn static_deflection(&self, x: &[f64; 12]) -> [f64; 12] {
        let mut y = *x;
        y[10] = 0.0;
        y[11] = 0.0;
        let model = self.stance_tree();
        let mut d = Data::<f64>::new(model);
        for _ in 0..ITERATIONS {
            let (q, _) = tree_coordinates(&y);
            let Ok(g) = bias_force(model, &mut d, &q, &[0.0; 6]) else { break };
            let next = [
                self.springs.beta0[0] - g[3] / self.springs.k,
                self.springs.beta0[1] - g[5] / self.springs.k,
            ];
            let change = (next[0] - y[8]).abs().max((next[1] - y[9]).abs());
            y[8] = next[0];
            y[9] = next[1];
            if !change.is_finite() || change < 1e-15 {
                break;
            }
        }
        y
    }

    /// The swing pitch `theta_F` that puts the swing foot on the slope, by Newton's method
    /// from `x[3]` (or from `-theta_C` when `x[3]` is zero).
    pub fn swing_pitch_on_slope(&self, x: &[f64; 12]) -> f64 {
        let mut y = *x;
        if y[3] == 0.0 {
            y[3] = -y[0];
        }
        for _ in 0..ITERATIONS {
            let h = self.swing_foot(&y)[1];
            if h.abs() < 1e-14 {
                break;
            }
            let mut z = y;
            z[3] += 1e-7;
            let dh = (self.swing_foot(&z)[1] - h) / 1e-7;
            if dh == 0.0 || !dh.is_finite() {
                break;
            }
            y[3] -= h / dh;
        }
        y[3]
    }

    /// The rigid walker with the same geometry.
    pub fn rigid(&self) -> McGeer3d {
        McGeer3d::new(self.rigid_params.clone()).expect("the rigid walker's parameters are a subset of these")
    }

    /// Seeds: the rigid walker's gaits (found by its own search; its seeds when it finds
    /// none), each with static roll deflections and the swing foot put back on the slope.
    pub fn seeds(&self) -> Vec<[f64; 12]> {
        let rigid = self.rigid();
        let gaits = find_gaits(&rigid, Options::default()).gaits;
        let starts: Vec<[f64; 8]> = if gaits.is_empty() {
            rigid.gait_seeds()
        } else {
            gaits.iter().map(|g| g.fixed_point.state).collect()
        };
        starts
            .iter()
            .map(|s| {
                let mut x = [0.0; 12];
                x[..8].copy_from_slice(s);
                x[8] = self.springs.beta0[0];
                x[9] = self.springs.beta0[1];
                for _ in 0..3 {
                    x = self.static_deflection(&x);
                    x[3] = self.swing_pitch_on_slope(&x);
                }
                x
            })
            .collect()
    }
}
