//! Issue 6, part 2: the general torque-law hook on the compass gait.

use ambler::control::{TorqueLaw, Torqued, step_energy};
use ambler::gait::{StrideMap, find_gaits};
use ambler::num::Options;
use ambler::real::{Real, c};
use ambler::walkers::{CompassGait, Walker};

/// A constant hip torque written as a law: must reproduce the `hip_torque` parameter.
#[derive(Clone, Debug)]
struct ConstantHip(f64);

impl TorqueLaw for ConstantHip {
    fn forces<D: Real>(&self, _w: &CompassGait, _x: &[D; 4]) -> [D; 2] {
        [c(self.0), c(-self.0)]
    }
}

impl ConstantHip {
    /// `tau (phi_pre - phi_start)` on the inter-leg angle `phi = theta_st - theta_sw`.
    fn work(&self, start: &[f64; 4], pre: &[f64; 4]) -> f64 {
        self.0 * ((pre[0] - pre[1]) - (start[0] - start[1]))
    }
}

/// Kuo 2002's hip spring on the swing leg, `tau = -k (theta_sw - theta_st)` pulling the legs
/// together: conservative, potential `k (theta_st - theta_sw)^2 / 2`.
#[derive(Clone, Debug)]
struct HipSpring(f64);

impl TorqueLaw for HipSpring {
    fn forces<D: Real>(&self, _w: &CompassGait, x: &[D; 4]) -> [D; 2] {
        let tau = (x[1] - x[0]) * self.0;
        [-tau, tau]
    }
}

impl HipSpring {
    /// The drop of the spring's potential `k (theta_st - theta_sw)^2 / 2`.
    fn work(&self, start: &[f64; 4], pre: &[f64; 4]) -> f64 {
        let v = |x: &[f64; 4]| 0.5 * self.0 * (x[0] - x[1]).powi(2);
        v(start) - v(pre)
    }
}

#[test]
fn a_constant_law_reproduces_the_hip_torque_parameter() {
    let base = CompassGait::goswami(0.0).unwrap();
    let by_param = base.with_param("hip_torque", 0.5).unwrap();
    let by_law = Torqued { base: base.clone(), law: ConstantHip(0.5) };
    let a = find_gaits(&by_param, Options::default());
    let b = find_gaits(&by_law, Options::default());
    assert_eq!(a.gaits.len(), b.gaits.len());
    for (ga, gb) in a.gaits.iter().zip(&b.gaits) {
        for i in 0..4 {
            assert!((ga.fixed_point.state[i] - gb.fixed_point.state[i]).abs() < 1e-12);
        }
        let fp = &gb.fixed_point;
        let e = step_energy(&by_law, &fp.state, &fp.stride);
        // the law's integrated power against its closed form
        let closed = by_law.law.work(&fp.state, &fp.stride.pre);
        assert!((e.swing_work - closed).abs() < 1e-9, "{} against {closed}", e.swing_work);
        assert!((e.swing_work - e.collision_loss).abs() < 1e-7, "{e:?}");
        assert!(e.imbalance.abs() < 1e-7);
    }
}

#[test]
#[allow(clippy::needless_range_loop)]
fn a_state_feedback_law_keeps_the_stride_jacobian_exact() {
    // The dual-number Jacobian of the stride with a hip spring against central differences.
    let w = Torqued { base: CompassGait::goswami(3f64.to_radians()).unwrap(), law: HipSpring(2.0) };
    let s = find_gaits(&w, Options::default());
    assert!(!s.gaits.is_empty(), "{:?}", s.failures);
    let g = &s.gaits[0];
    let mut map = StrideMap::new(&w, Options::default());
    let fd = map.jacobian_fd(&g.fixed_point.state, 1e-6).unwrap();
    for i in 0..4 {
        for j in 0..4 {
            let d = (g.fixed_point.jacobian[i][j] - fd[i][j]).abs();
            assert!(d < 1e-5 * (1.0 + fd[i][j].abs()), "({i},{j}): {d}");
        }
    }
    // the spring only trades energy within the step: the energy equation closes
    let fp = &g.fixed_point;
    let e = step_energy(&w, &fp.state, &fp.stride);
    assert!((e.swing_work - w.law.work(&fp.state, &fp.stride.pre)).abs() < 1e-9, "{e:?}");
    assert!(e.imbalance.abs() < 1e-7, "{e:?}");
    assert!((e.gravity_work + e.swing_work - e.collision_loss).abs() < 1e-7);
    // and it changes the gait
    let passive = find_gaits(&w.base, Options::default());
    assert!((g.period - passive.gaits[0].period).abs() > 1e-3);
}
