//! The file walker's input ports: generalized forces on its coordinates (`M q'' = h + u`,
//! each coordinate's force on its link nearest the hip) and, before the collision, a world
//! impulse `P = (P_x, P_y)` at the hip, `Impulses::before = (P_x, P_y, 0, 0)`: the hip's part
//! of the free mechanism's coordinates (hip position, link angles), as on the compass gait.
//! Pushed, the heel strike solves `T^T M T w = T^T M v- + (J_h T)^T P` (`mech/pushoff.rs`);
//! the trailing foot must still leave the ground, and the push-off's work, its normal
//! component and the heel strike's impulse are the impact's columns. No impulse after the
//! collision (no kick).

use super::MechPlant;
use crate::mech::{self, Pushoff};
use crate::real::{Real, c};
use crate::walkers::input::{ForceInput, ImpulseInput, Impulses, MAX_IMPULSES, SeedHint};
use crate::walkers::walker::Walker;

impl<const N: usize> MechPlant<N> {
    /// The world impulse at the hip that `imp` gives before the collision, if one acts.
    fn push<D: Real>(imp: &Impulses<D>) -> Option<[D; 2]> {
        imp.pushes().then(|| [imp.before[0], imp.before[1]])
    }

    /// The push-off's direction at `x` (a unit impulse at `angle`, `mech::Pushoff`).
    fn unit_push<D: Real>(&self, x: &[D; N], angle: f64) -> [D; 2] {
        Pushoff { impulse: 1.0, angle }.vector(&self.model, self.impact_mode(), x)
    }

    /// The samples with the applied forces `u` on the coordinates.
    pub(super) fn samples(&self, mode: usize, x: &[f64; N], u: &[f64]) -> Vec<f64> {
        let f = self.ground_reaction(mode, x, u);
        vec![
            f[0],
            f[1],
            (f[0] / f[1]).abs(),
            self.swing_foot(x).0,
            self.stance_knee_torque(mode, x, u),
            self.swing_knee_torque(mode, x, u),
        ]
    }
}

impl<const N: usize> ForceInput<N> for MechPlant<N> {
    fn field_with_forces<D: Real>(&self, mode: usize, x: &[D; N], u: &[D]) -> [D; N] {
        let n = N / 2;
        let acc = mech::motion_with(&self.model, mode, x, &self.link_torques(u)).acc;
        std::array::from_fn(|i| if i < n { x[n + i] } else { acc[i - n] })
    }
    /// The file's seeds, else compass-like guesses (Goswami 1998's two gaits at 3 degrees,
    /// scaled by slope^(1/3), on the slope steeper by what the actuators act like). With a
    /// push-off, both, and the guesses also at longer steps: its work over a step of about
    /// `0.4 l` acts like a slope (as `compass.rs`).
    fn gait_seeds_driven(&self, drive: &SeedHint) -> Vec<[f64; N]> {
        let from_file = || self.file.seeds.iter().map(|s| std::array::from_fn(|i| s[i])).collect::<Vec<_>>();
        let pushes = drive.acting[0];
        if !self.file.seeds.is_empty() && !pushes {
            return from_file();
        }
        let m = &self.model;
        let gm = m.slope;
        let w = (m.gravity / m.leg_length()).sqrt();
        let (push, scales): (f64, &[f64]) = if pushes {
            let total = m.total_mass();
            (drive.work_before / (total * m.gravity * 0.4 * m.leg_length()), &[1.0, 1.5, 2.0, 3.0])
        } else {
            (0.0, &[1.0])
        };
        // a virtual slope powers the walker like a real one
        let effective = gm + drive.slope;
        let s = ((effective.abs() + push) / 0.052_359_877_559_829_89).cbrt().max(0.05);
        let n = m.n;
        let mut seeds = if pushes { from_file() } else { Vec::new() };
        for spread in scales {
            for (alpha, k1, k2) in
                [(0.271, 1.29, 0.44), (0.257, 1.50, 0.886), (0.30, 1.2, 0.3), (0.22, 1.6, 1.2)]
            {
                let a = alpha * s * spread;
                let mut x = [0.0; N];
                x[0] = gm - a;
                x[1] = gm + a;
                x[n] = k1 * a * w;
                x[n + 1] = k2 * a * w;
                if m.knees.is_some() {
                    x[2] = x[1] - m.knee_stop;
                    x[n + 2] = x[n + 1];
                }
                if let Some(t) = &m.torso {
                    x[m.angle_of[t.torso]] = t.angle;
                }
                seeds.push(x);
            }
        }
        seeds
    }
    /// `(stance leg, swing thigh)`: the coordinates of the links at the hip.
    fn hip_coords(&self) -> Option<(usize, usize)> {
        let m = &self.model;
        let swing = match m.knees {
            Some(k) => k.swing_thigh,
            None => 1,
        };
        Some((m.angle_of[m.root], m.angle_of[swing]))
    }
    fn torso_coords(&self) -> Option<(usize, usize)> {
        let m = &self.model;
        m.torso.map(|t| (m.angle_of[t.torso], m.angle_of[t.stance]))
    }
    /// The ground-force and knee-lock checks with the applied forces.
    fn guard_with_forces<D: Real>(
        &self,
        mode: usize,
        guard: usize,
        x: &[D; N],
        forces: impl Fn() -> [D; N],
    ) -> D {
        if self.guard_takes_forces(mode, guard) {
            let u = forces();
            self.guard_u(mode, guard, x, &u[..N / 2])
        } else {
            self.guard_u(mode, guard, x, &[])
        }
    }
    fn sample_values_with_forces(&self, mode: usize, x: &[f64; N], u: &[f64]) -> Vec<f64> {
        self.samples(mode, x, u)
    }
}

impl<const N: usize> ImpulseInput<N> for MechPlant<N> {
    /// Heel strike with the impulse at the hip; knee strike takes none.
    fn reset_with_impulses<D: Real>(
        &self,
        mode: usize,
        guard: usize,
        x: &[D; N],
        imp: &Impulses<D>,
    ) -> [D; N] {
        self.reset_pushed(mode, guard, x, Self::push(imp))
    }
    /// `(cos(beta) e + sin(beta) f)` with `e` from the trailing foot's contact point to the
    /// hip and `f` it turned forward (`mech/pushoff.rs`).
    fn hip_impulse<D: Real>(&self, x: &[D; N], angle: f64) -> [D; MAX_IMPULSES] {
        let d = self.unit_push(x, angle);
        let z = c::<D>(0.0);
        [d[0], d[1], z, z]
    }
    /// `A = Pi^T M_f^-1 Pi / 2` and `B = d . v_h-` of the unit impulse (`mech/pushoff.rs`).
    fn hip_impulse_work<D: Real>(&self, x: &[D; N], angle: f64) -> (D, D) {
        let (linear, half) =
            mech::push_work_terms(&self.model, self.impact_mode(), x, self.unit_push(x, angle));
        (half, linear)
    }
    /// `P^2 / 2 M`, the work on the walker's mass alone.
    fn push_energy(&self, impulse: f64) -> f64 {
        impulse * impulse / (2.0 * self.model.total_mass())
    }
    /// `P . v_h- + Pi^T M_f^-1 Pi / 2` (`mech/pushoff.rs`); 0 without a push.
    fn impulse_work_with(&self, pre: &[f64; N], imp: &Impulses<f64>) -> f64 {
        Self::push(imp).map_or(0.0, |p| mech::push_work(&self.model, self.impact_mode(), pre, p))
    }
    /// With a push-off also its normal component at the trailing foot and its work.
    fn impact_columns_with(&self, acting: [bool; 2]) -> Vec<String> {
        let u = self.units();
        let imp = if self.file.scaled { "M sqrt(g l)" } else { "N s" };
        let mut cols = vec![
            format!("heel_impulse_tangential [{imp}]"),
            format!("heel_impulse_normal [{imp}]"),
            format!("trailing_foot_normal_velocity [{}/{}]", u.length, u.time),
        ];
        if acting[0] {
            cols.push(format!("pushoff_normal [{imp}]"));
            cols.push(format!("pushoff_work [{}]", u.energy));
        }
        cols
    }
    fn impact_values_with(&self, mode: usize, pre: &[f64; N], imp: &Impulses<f64>) -> Vec<f64> {
        let push = Self::push(imp);
        let (_, r) = self.heel_strike(mode, pre, push);
        let (t, n) = mech::slope_axes(&self.model);
        let mut vals = vec![
            r.impulse[0] * t[0] + r.impulse[1] * t[1],
            r.impulse[0] * n[0] + r.impulse[1] * n[1],
            r.trailing_normal_velocity,
        ];
        if let Some(p) = push {
            vals.push(p[0] * n[0] + p[1] * n[1]);
            vals.push(mech::push_work(&self.model, mode, pre, p));
        }
        vals
    }
    /// With a push-off: the heel-strike impulse presses on the ground and the push-off pushes
    /// (McGeer 1991, Sec. 4); `None` for the passive walker.
    fn impact_admissible_with(&self, pre: &[f64; N], imp: &Impulses<f64>) -> Option<bool> {
        let p = Self::push(imp)?;
        let (_, r) = self.heel_strike(self.impact_mode(), pre, Some(p));
        let (_, n) = mech::slope_axes(&self.model);
        Some(r.impulse_normal(&self.model) > 0.0 && p[0] * n[0] + p[1] * n[1] >= 0.0)
    }
    /// Heel strike needs the trailing foot to leave the ground after the push-off.
    fn guard_enabled_with(
        &self,
        mode: usize,
        guard: usize,
        x: &[f64; N],
        impulses: impl Fn() -> Impulses<f64>,
    ) -> bool {
        self.guard_enabled_pushed(mode, guard, x, || Self::push(&impulses()))
    }
}
