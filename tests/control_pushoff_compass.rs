//! Issue 6, part 1: push-off for the compass gait (Kuo 2002's toe-off impulse on a walker with
//! leg masses; floating-base impact in `src/walkers/compass_pushoff.rs`).

use ambler::control::step_energy;
use ambler::gait::{StrideMap, find_gaits};
use ambler::num::Options;
use ambler::walkers::{CompassGait, Walker};

const TOL_E: f64 = 1e-7;

#[test]
#[allow(clippy::needless_range_loop)]
fn pushoff_powers_level_walking_and_balances_the_collisions() {
    for p in [0.5, 2.0, 4.0] {
        let w = CompassGait::goswami(0.0).unwrap().with_param("pushoff", p).unwrap();
        let s = find_gaits(&w, Options::default());
        assert!(!s.gaits.is_empty(), "P = {p}: {:?}", s.failures);
        for g in &s.gaits {
            let fp = &g.fixed_point;
            let e = step_energy(&w, &fp.state, &fp.stride);
            assert!(e.impulse_work > 0.0 && e.gravity_work == 0.0);
            // a level gait: all the push-off work is lost again at heel strike (Kuo 2002)
            assert!((e.impulse_work - e.collision_loss).abs() < TOL_E, "{e:?}");
            assert!(e.imbalance.abs() < TOL_E);
            // the exact stride Jacobian (dual numbers through the floating-base impact)
            let mut map = StrideMap::new(&w, Options::default());
            let fd = map.jacobian_fd(&fp.state, 1e-6).unwrap();
            for i in 0..4 {
                for j in 0..4 {
                    let d = (fp.jacobian[i][j] - fd[i][j]).abs();
                    assert!(d < 1e-5 * (1.0 + fd[i][j].abs()), "P = {p} ({i},{j}): {d}");
                }
            }
        }
    }
}

#[test]
fn more_pushoff_walks_faster_with_longer_steps() {
    let speeds: Vec<(f64, f64)> = [0.5, 1.0, 2.0]
        .iter()
        .map(|&p| {
            let w = CompassGait::goswami(0.0).unwrap().with_param("pushoff", p).unwrap();
            let g =
                find_gaits(&w, Options::default()).gaits.into_iter().find(|g| g.stable).expect("stable gait");
            (g.speed, g.step_length)
        })
        .collect();
    for k in 1..speeds.len() {
        assert!(speeds[k].0 > speeds[k - 1].0 && speeds[k].1 > speeds[k - 1].1, "{speeds:?}");
    }
}

fn angled(p: f64, beta: f64) -> CompassGait {
    CompassGait::goswami(0.0)
        .unwrap()
        .with_param("pushoff", p)
        .unwrap()
        .with_param("pushoff_angle", beta)
        .unwrap()
}

#[test]
fn angle_zero_is_the_pushoff_along_the_leg_bit_for_bit() {
    // docs/powered-walking.md, `ambler cycle compass --set slope=0 --set pushoff=2` before the
    // angle existed: theta_st = -0.1407272536, period 0.6895623742 s
    let (a, b) = (CompassGait::goswami(0.0).unwrap().with_param("pushoff", 2.0).unwrap(), angled(2.0, 0.0));
    let (ga, gb) = (find_gaits(&a, Options::default()).gaits, find_gaits(&b, Options::default()).gaits);
    assert_eq!(ga.len(), 1);
    assert_eq!(ga[0].fixed_point.state, gb[0].fixed_point.state);
    assert_eq!(ga[0].fixed_point.jacobian, gb[0].fixed_point.jacobian);
    assert!((ga[0].fixed_point.state[0] + 0.1407272536).abs() < 1e-10);
    assert!((ga[0].period - 0.6895623742).abs() < 1e-10);
}

#[test]
#[allow(clippy::needless_range_loop)]
fn angled_pushoff_balances_the_collisions_with_exact_jacobians() {
    // McGeer 1991 Sec. 4: an impulse "by magnitude and direction" powers level walking; the
    // work (src/walkers/compass_pushoff.rs) is Pi^T v- + Pi^T M_f^-1 Pi / 2
    for (p, beta) in [(2.0, 0.2), (1.0, -0.05), (3.0, 0.4)] {
        let w = angled(p, beta);
        let s = find_gaits(&w, Options::default());
        assert!(!s.gaits.is_empty(), "P = {p}, beta = {beta}: {:?}", s.failures);
        for g in &s.gaits {
            let fp = &g.fixed_point;
            let e = step_energy(&w, &fp.state, &fp.stride);
            assert!((e.impulse_work - e.collision_loss).abs() < TOL_E, "{e:?}");
            assert!(e.imbalance.abs() < TOL_E);
            assert!((w.pushoff_impulse(&fp.stride.pre) - p).abs() < 1e-12);
            let fd = StrideMap::new(&w, Options::default()).jacobian_fd(&fp.state, 1e-6).unwrap();
            for i in 0..4 {
                for j in 0..4 {
                    let d = (fp.jacobian[i][j] - fd[i][j]).abs();
                    assert!(d < 1e-5 * (1.0 + fd[i][j].abs()), "P = {p}, beta = {beta} ({i},{j}): {d}");
                }
            }
        }
    }
    // turning the same impulse forward walks faster (it also pushes along the hip's velocity)
    let speed = |beta: f64| {
        let s = find_gaits(&angled(2.0, beta), Options::default());
        s.gaits.into_iter().find(|g| g.stable).expect("stable gait").speed
    };
    assert!(speed(0.2) > speed(0.0) && speed(0.0) > speed(-0.05));
}

#[test]
fn a_symmetric_gaits_heel_strike_mirrors_its_pushoff() {
    // McGeer 1991 Sec. 4 (seed 003), the projector argument: run backwards, a level gait's heel
    // strike is a toe-off impulse and its toe-off a heel strike, so for a gait that is its own
    // time reverse (the stance and swing rates the same just after heel strike as just before)
    // the two normal impulses are equal. "For any specified impulse, cyclic gaits come in pairs
    // ... but only one of the two gaits is symmetric": at P = 4 N s the pair is found, and one
    // is not symmetric.
    let mut symmetric = 0;
    let mut asymmetric = 0;
    for p in [0.5, 2.0, 4.0] {
        let w = angled(p, 0.0);
        for g in find_gaits(&w, Options::default()).gaits {
            let (x, pre) = (g.fixed_point.state, g.fixed_point.stride.pre);
            let m = w.impact_margins(&pre);
            assert_eq!(w.impact_values(0, &pre), vec![m.heel_strike, m.pushoff, p]);
            assert_eq!(w.impact_admissible(&pre), Some(m.valid()));
            if (x[2] - pre[2]).abs().max((x[3] - pre[3]).abs()) < 1e-6 {
                symmetric += 1;
                assert!((m.heel_strike - m.pushoff).abs() < 1e-7, "P = {p}: {m:?}");
            } else {
                asymmetric += 1;
                assert!((m.heel_strike - m.pushoff).abs() > 1e-2, "P = {p}: {m:?}");
            }
            // along the leg on level ground the push-off's normal impulse is P cos(theta_1)
            assert!((m.pushoff - p * pre[0].cos()).abs() < 1e-12);
        }
    }
    assert_eq!((symmetric, asymmetric), (3, 1), "one gait at 0.5 and 2 N s, a pair at 4 N s");
    // the passive walker reports nothing
    let passive = CompassGait::goswami(0.05).unwrap();
    assert!(passive.impact_columns().is_empty());
    assert_eq!(passive.impact_admissible(&[0.3, -0.2, 1.1, 0.4]), None);
}

#[test]
fn an_impulse_behind_the_vertical_makes_the_heel_strike_pull() {
    // McGeer 1991 Sec. 4: gaits are "formally inadmissible because the impulse would throw the
    // model off the ground". For the simplest walker a level gait is admissible exactly when the
    // impulse points forward of the vertical, theta_1 + beta > 0 (tests/control_pushoff_angle.rs);
    // the compass gait's gaits at P = 2 N s follow the same rule on both sides of it (measured:
    // the stable gait has theta_1 = 0.1067 at beta = -0.09, 0.0981 at beta = -0.1).
    for beta in [-0.05, -0.09, -0.1] {
        let w = angled(2.0, beta);
        let gaits = find_gaits(&w, Options::default()).gaits;
        assert_eq!(gaits.len(), 2, "beta = {beta}");
        for g in gaits {
            let pre = g.fixed_point.stride.pre;
            let forward = pre[0] + beta;
            assert!(forward.abs() > 1e-3, "beta = {beta}: too close to call");
            assert_eq!(w.impact_admissible(&pre), Some(forward > 0.0), "beta = {beta}, {}", g.name);
            assert_eq!(w.impact_margins(&pre).heel_strike > 0.0, forward > 0.0);
        }
    }
}
