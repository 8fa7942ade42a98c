//! A walker file's torso PD, hip torque law and push-off are actuators on its mechanism: the
//! file walker is `Actuated<MechPlant, FileDrive>`. Composed by hand on the passive plant they
//! are the file walker bit for bit; the field is the dynamics with the actuators' torques on
//! the link angles added to the bias before the solve (`M q'' = h + Q`, `mech::motion_with`),
//! rebuilt here from the laws' equations; the generic actuators of `control` (`HipTorque`,
//! `PushoffImpulse` by its work) on the compass file equal the closed-form compass gait
//! (Goswami et al. 1998, with McGeer's 1991 hip torque and push-off); and the checks (ground
//! force, knee lock, lift-off after the push) see the actuators' forces and impulses.

#[path = "support/built.rs"]
mod built;
use ambler::control::{Actuated, HipTorque, PushoffImpulse, PushoffSize, TorsoPd};
use ambler::gait::find_gaits;
use ambler::hybrid::HybridModel;
use ambler::mech::{self, MAX_LINKS};
use ambler::num::Options;
use ambler::walkers::{FileDrive, ForceInput, Impulses, MechPlant, Walker};
use built::{compass, walker4, walker6};

/// States with angles in (-0.3, 0.3) and rates in (-0.75, 0.75).
fn states<const N: usize>(count: usize) -> Vec<[f64; N]> {
    let mut s = 0.314_159_265f64;
    (0..count)
        .map(|_| {
            std::array::from_fn(|i| {
                s = (s * 9301.0 + 0.49297).fract();
                if i < N / 2 { 0.6 * (s - 0.5) } else { 1.5 * (s - 0.5) }
            })
        })
        .collect()
}

fn bits<const N: usize>(x: [f64; N]) -> [u64; N] {
    x.map(f64::to_bits)
}

fn bits_v(x: &[f64]) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

/// Every guard, its enabling, every reset, the energy terms and the samples of `a` and `b`
/// are the same bits at `x`.
fn same_walker<const N: usize, A: Walker<N>, B: Walker<N>>(a: &A, b: &B, x: &[f64; N], what: &str) {
    for mode in 0..a.mode_names().len() {
        assert_eq!(bits(a.field(mode, x)), bits(b.field(mode, x)), "{what}: field in mode {mode}");
        for g in 0..a.guards(mode).len() {
            let (ga, gb): (f64, f64) = (a.guard(mode, g, x), b.guard(mode, g, x));
            assert_eq!(ga.to_bits(), gb.to_bits(), "{what}: guard {g} of mode {mode}");
            assert_eq!(a.guard_enabled(mode, g, x), b.guard_enabled(mode, g, x), "{what}: enabled {g}");
            assert_eq!(bits(a.reset(mode, g, x)), bits(b.reset(mode, g, x)), "{what}: reset {g}");
        }
        assert_eq!(a.actuator_power(mode, x).map(f64::to_bits), b.actuator_power(mode, x).map(f64::to_bits));
        assert_eq!(bits_v(&a.sample_values(mode, x)), bits_v(&b.sample_values(mode, x)), "{what}: samples");
        assert_eq!(bits_v(&a.impact_values(mode, x)), bits_v(&b.impact_values(mode, x)), "{what}: impact");
    }
    assert_eq!(a.sample_columns(), b.sample_columns());
    assert_eq!(a.impact_columns(), b.impact_columns());
    assert_eq!(a.impact_admissible(x), b.impact_admissible(x));
    assert_eq!(a.impulse_work(x).to_bits(), b.impulse_work(x).to_bits(), "{what}: impulse work");
    let y = a.reset(a.mode_names().len() - 1, 0, x);
    assert_eq!(a.swing_work(x, &y).to_bits(), b.swing_work(x, &y).to_bits(), "{what}: swing work");
    let (sa, sb) = (a.gait_seeds(), b.gait_seeds());
    assert_eq!(sa.len(), sb.len());
    for (p, q) in sa.iter().zip(&sb) {
        assert_eq!(bits(*p), bits(*q), "{what}: seeds");
    }
}

#[test]
fn the_file_actuators_composed_by_hand_are_the_file_walker() {
    // the torso's PD (models/torso.toml: kp = 5, kd = 1, beta = 0) on the passive mechanism
    let w = walker6("torso", &["beta=0.1"]);
    let hand = Actuated { base: w.base.clone(), law: TorsoPd { kp: 5.0, kd: 1.0, angle: 0.1 } };
    for x in states::<6>(20) {
        same_walker(&w, &hand, &x, "torso");
    }
    // Asano's hip law (models/roundfoot-level.toml)
    let w = walker4("roundfoot-level", &["virtual_slope=0.02"]);
    let law = w.model.hip_control.expect("the file's [hip_control]");
    let hand = Actuated { base: w.base.clone(), law };
    for x in states::<4>(20) {
        same_walker(&w, &hand, &x, "roundfoot-level");
    }
    assert_eq!(w.sample_columns().len(), 8, "{:?}", w.sample_columns());
    // the push-off (models/roundfoot.toml, chen-kneed.toml) on the walker without one
    for (p, beta) in [(0.1, 0.0), (0.05, 0.3)] {
        let set = [&format!("pushoff={p}")[..], &format!("pushoff_angle={beta}")[..]];
        let w = walker4("roundfoot", &set);
        let passive = walker4("roundfoot", &[]);
        assert!(w.pushoff.is_some() && passive.pushoff.is_none());
        let hand = Actuated {
            base: passive.base.clone(),
            law: PushoffImpulse { size: PushoffSize::Impulse(p), angle: beta },
        };
        for x in states::<4>(20) {
            same_walker(&w, &hand, &x, "roundfoot with a push-off");
        }
        assert_eq!(w.impact_columns().len(), 5);
    }
    let w = walker6("chen-kneed", &["pushoff=0.02"]);
    let passive = walker6("chen-kneed", &[]);
    let hand = Actuated {
        base: passive.base.clone(),
        law: PushoffImpulse { size: PushoffSize::Impulse(0.02), angle: 0.0 },
    };
    for x in states::<6>(20) {
        same_walker(&w, &hand, &x, "chen-kneed with a push-off");
    }
}

#[test]
fn the_field_is_the_dynamics_with_the_laws_torques_on_the_links() {
    // torso: tau = -kp (theta_T - beta) - kd theta_T' on the torso (link 2), -tau on the stance
    // leg (link 0)
    let w = walker6("torso", &["beta=0.1"]);
    let plant: &MechPlant<6> = &w.base;
    for x in states::<6>(20) {
        let tau = -(x[2] - 0.1) * 5.0 - x[5] * 1.0;
        let mut q = [0.0; MAX_LINKS];
        q[2] = tau;
        q[0] = -tau;
        let acc = mech::motion_with(&w.model, 0, &x, &q).acc;
        let f = w.field(0, &x);
        assert_eq!(bits([f[3], f[4], f[5]]), bits([acc[0], acc[1], acc[2]]));
        // the plant alone is the passive mechanism
        let passive = mech::motion(&w.model, 0, &x).acc;
        let g = plant.field(0, &x);
        assert_eq!(bits([g[3], g[4], g[5]]), bits([passive[0], passive[1], passive[2]]));
        assert_ne!(f, g);
        // the normal-force check sees the torque: the ground force of the driven mechanism
        let normal_guard = 3; // STRAIGHT: heel strike, no lift-off, hip, normal force, friction
        assert!(w.guards(0)[normal_guard].name.contains("normal force"));
        let (_, n) = mech::slope_axes(&w.model);
        let fg = mech::ground_force(&w.model, 0, &mech::motion_with(&w.model, 0, &x, &q));
        let want = fg[0] * n[0] + fg[1] * n[1];
        let got: f64 = w.guard(0, normal_guard, &x);
        assert_eq!(got.to_bits(), want.to_bits());
        let passive: f64 = plant.guard(0, normal_guard, &x);
        assert_ne!(got, passive);
        // power tau (w_T - w_st) (McGeer 1991 Fig. 4's torso)
        assert_eq!(w.actuator_power(0, &x), Some(tau * (x[5] - x[3])));
        assert_eq!(plant.actuator_power(0, &x), None);
    }
    // the hip law: u on the stance leg at the hip, -u on the swing leg
    let w = walker4("roundfoot-level", &[]);
    let h = w.model.hip_control.unwrap();
    for x in states::<4>(20) {
        let u = h.torque_at(&w.model, 0, &x).torque;
        let mut q = [0.0; MAX_LINKS];
        q[0] = u;
        q[1] = -u;
        let acc = mech::motion_with(&w.model, 0, &x, &q).acc;
        let f = w.field(0, &x);
        assert_eq!(bits([f[2], f[3]]), bits([acc[0], acc[1]]));
    }
}

#[test]
fn the_generic_actuators_on_the_compass_file_are_the_closed_form_compass_gait() {
    // a constant hip torque (McGeer 1991 Sec. 5): the closed form's hip_torque parameter
    // against HipTorque composed on the file's passive mechanism
    let slope = "slope=0.03";
    let closed = compass(&[slope, "hip_torque=0.4"]);
    let file = walker4("compass-file", &[slope]);
    let driven = Actuated { base: file.base.clone(), law: HipTorque { torque: 0.4 } };
    for x in states::<4>(30) {
        let (a, b) = (closed.field(0, &x), driven.field(0, &x));
        for i in 0..4 {
            assert!((a[i] - b[i]).abs() < 1e-12 * (1.0 + a[i].abs()), "field {i}: {a:?} vs {b:?}");
        }
        let y = [x[0] - 0.1, x[1] + 0.2, x[2], x[3]];
        let (wa, wb) = (closed.swing_work(&x, &y), driven.swing_work(&x, &y));
        assert!((wa - wb).abs() < 1e-15, "work {wa} vs {wb}");
    }
    let tight = Options { rtol: 1e-12, atol: 1e-12, ..Options::default() };
    let (a, b) = (find_gaits(&closed, tight), find_gaits(&driven, tight));
    assert!(!a.gaits.is_empty(), "{:?}", a.failures);
    assert_eq!(a.gaits.len(), b.gaits.len());
    for (ga, gb) in a.gaits.iter().zip(&b.gaits) {
        for i in 0..4 {
            let (p, q) = (ga.fixed_point.state[i], gb.fixed_point.state[i]);
            assert!((p - q).abs() < 1e-10, "state {i}: {p} vs {q}");
        }
        assert!((ga.period - gb.period).abs() < 1e-10);
    }
    // a push-off by its work (McGeer 1991 Fig. 14's impulse energy), solved at each heel
    // strike through the file walker's impulse port
    let closed = compass(&["pushoff_work=0.7", "pushoff_angle=0.3", "slope=0"]);
    let file = walker4("compass-file", &["slope=0"]);
    let push = PushoffImpulse { size: PushoffSize::Work(0.7), angle: 0.3 };
    let driven = Actuated { base: file.base.clone(), law: push };
    for x in states::<4>(30) {
        let x = [x[0].abs() + 0.05, -x[0].abs() - 0.05, x[2], x[3]];
        let (a, b) = (closed.reset(0, 0, &x), driven.reset(0, 0, &x));
        for i in 0..4 {
            assert!((a[i] - b[i]).abs() < 1e-12 * (1.0 + a[i].abs()), "reset {i}: {a:?} vs {b:?}");
        }
        assert!((driven.impulse_work(&x) - 0.7).abs() < 1e-12, "{}", driven.impulse_work(&x));
        assert_eq!(closed.impact_admissible(&x), driven.impact_admissible(&x));
    }
}

#[test]
fn a_file_walker_with_actuators_keeps_every_check() {
    // a driven file walker driven again (no actuator, then a zero torque) is the same walker
    let w = walker6("torso", &[]);
    let again = Actuated { base: w.clone(), law: () };
    let zero = Actuated { base: w.clone(), law: HipTorque { torque: 0.0 } };
    for x in states::<6>(20) {
        same_walker(&w, &again, &x, "torso, driven again");
        same_walker(&w, &zero, &x, "torso with a zero hip torque");
    }
    let w = walker6("chen-kneed", &["pushoff=0.02"]);
    let again = Actuated { base: w.clone(), law: () };
    for x in states::<6>(20) {
        same_walker(&w, &again, &x, "chen-kneed with a push-off, driven again");
    }
    // the lift-off check sees the push: at a pre-impact state where the passive walker's
    // trailing foot would stay down, the push-off lifts it (or the reverse), and the guard
    // that ends the step follows the walker with the push-off
    let pushed = walker4("roundfoot", &["pushoff=0.3"]);
    let passive = walker4("roundfoot", &[]);
    let mut differ = 0;
    for x in states::<4>(400) {
        let (a, b) = (pushed.guard_enabled(0, 0, &x), passive.guard_enabled(0, 0, &x));
        if a != b {
            // the swing foot is ahead for both: the difference is the lift-off after the push
            differ += 1;
            let imp = pushed.impulses(0, &x, &Impulses::none());
            let (_, r) = pushed.heel_strike(0, &x, Some([imp.before[0], imp.before[1]]));
            assert_eq!(a, r.trailing_normal_velocity > 0.0 && r.impulse_normal(&pushed.model) > 0.0, "{x:?}");
        }
    }
    assert!(differ > 0, "the push-off changes the lift-off check somewhere");
    // and a parameter change rebuilds the actuators from the file
    let w = walker6("torso", &[]).with_param("kp", 7.0).unwrap();
    assert_eq!(w.law.torso().map(|t| t.kp), Some(7.0));
    let f = FileDrive::of(&w.base);
    assert_eq!(f.torso(), w.law.torso());
    assert!(
        walker4("roundfoot", &["pushoff=0.1"]).with_param("pushoff", 0.0).unwrap().law.pushoff().is_none()
    );
    assert!(w.hip_coords() == Some((0, 1)) && w.torso_coords() == Some((2, 0)));
}
