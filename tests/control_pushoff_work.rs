//! Issue (powered walking), item 1: the push-off given by the work it does (McGeer 1991,
//! "Passive dynamic biped catalogue", Sec. 4 and Fig. 14, whose axes are the impulse's energy and
//! direction), `pushoff_work` of the simplest walker and of the compass gait. The impulse is
//! solved at each heel strike from the pre-impact state (derived in src/walkers/simplest.rs and
//! src/walkers/compass_pushoff.rs), so it depends on the state and the exact stride Jacobian
//! must carry that dependence.

use ambler::control::{pushoff_work_at_angle, step_energy};
use ambler::gait::{GridAxis, NewtonOptions, StrideMap, contour, find_gaits, fixed_point};
use ambler::num::Options;
use ambler::walkers::{CompassGait, SimplestWalker, Walker};

fn simplest(slope: f64, work: f64, angle: f64) -> SimplestWalker {
    SimplestWalker::with_slope(slope)
        .unwrap()
        .with_param("pushoff_work", work)
        .unwrap()
        .with_param("pushoff_angle", angle)
        .unwrap()
}

fn compass(work: f64, angle: f64) -> CompassGait {
    CompassGait::goswami(0.0)
        .unwrap()
        .with_param("pushoff_work", work)
        .unwrap()
        .with_param("pushoff_angle", angle)
        .unwrap()
}

#[allow(clippy::needless_range_loop)]
fn assert_jacobian_matches_fd<W: Walker<4>>(
    w: &W,
    x: &[f64; 4],
    exact: &[[f64; 4]; 4],
    tol: f64,
    what: &str,
) {
    let fd = StrideMap::new(w, Options::default()).jacobian_fd(x, 1e-6).unwrap();
    for i in 0..4 {
        for j in 0..4 {
            let d = (exact[i][j] - fd[i][j]).abs();
            assert!(
                d < tol * (1.0 + fd[i][j].abs()),
                "{what} ({i},{j}): exact {} fd {}",
                exact[i][j],
                fd[i][j]
            );
        }
    }
}

#[test]
fn the_solved_impulse_does_exactly_the_given_work() {
    // P^2/2 + v sin(beta) P = E, the non-negative root (src/walkers/simplest.rs), on both
    // branches of the evaluation (v sin beta >= 0 and < 0)
    for (e, beta) in [(2e-4, 0.0), (2e-4, 0.3), (5e-3, -0.4), (1e-6, -1.2)] {
        let w = simplest(0.0, e, beta);
        for pre in [[-0.13, -0.15, -0.26, 0.01], [-0.2, -0.3, -0.4, 0.02]] {
            let p: f64 = w.pushoff_impulse(&pre);
            assert!(p > 0.0);
            let v = -pre[1];
            // rounding of the two terms, P^2/2 and v P sin(beta), of the check itself
            let tol = 1e-17 + 2e-16 * p * p;
            assert!((pushoff_work_at_angle(v, p, beta) - e).abs() < tol, "E = {e}, beta = {beta}");
            assert!((w.impulse_work(&pre) - e).abs() < tol);
        }
    }
    // E = 0 with a backward impulse: of the roots P = 0 and P = -2 v sin(beta) > 0, no push-off
    assert_eq!(simplest(0.0, 0.0, -0.3).pushoff_impulse(&[-0.13, -0.15, -0.26, 0.01]), 0.0);
    // Kuo 2002: along the leg P = sqrt(2 E), whatever the state
    let w = simplest(0.0, 2e-4, 0.0);
    let p: f64 = w.pushoff_impulse(&[-0.1, -0.2, -0.2, 0.0]);
    assert!((p - 0.02).abs() < 1e-17);
}

#[test]
fn pushoff_and_pushoff_work_are_exclusive() {
    let w = SimplestWalker::with_slope(0.0).unwrap().with_param("pushoff", 0.02).unwrap();
    let e = w.with_param("pushoff_work", 1e-4).unwrap_err().to_string();
    assert!(e.contains("pushoff = 0.02") && e.contains("pushoff_work = 0.0001"), "{e}");
    let c = CompassGait::goswami(0.0).unwrap().with_param("pushoff_work", 0.1).unwrap();
    let e = c.with_param("pushoff", 2.0).unwrap_err().to_string();
    assert!(e.contains("pushoff = 2") && e.contains("pushoff_work = 0.1"), "{e}");
    // range: [0, 1] M g l for the simplest walker
    let e = w.with_param("pushoff_work", -1e-3).unwrap_err().to_string();
    assert!(e.contains("pushoff_work") && e.contains("[0, 1]"), "{e}");
}

#[test]
fn at_a_fixed_point_the_work_is_the_collision_loss_less_gravity() {
    // McGeer 1991 Sec. 4: on the level the push-off supplies what heel strike takes; on a
    // slope gravity supplies the rest (E + W d sin(gamma) = collision loss)
    for (slope, e, beta) in [(0.0, 2e-4, 0.0), (0.0, 2e-4, 0.25), (0.0, 1e-3, -0.05), (0.004, 1e-4, 0.1)] {
        let w = simplest(slope, e, beta);
        let s = find_gaits(&w, Options::default());
        assert!(!s.gaits.is_empty(), "E = {e}, beta = {beta}: {:?}", s.failures);
        for g in &s.gaits {
            let fp = &g.fixed_point;
            let en = step_energy(&w, &fp.state, &fp.stride);
            assert!((en.impulse_work - e).abs() < 1e-16, "{en:?}");
            assert!((en.impulse_work + en.gravity_work - en.collision_loss).abs() < 1e-11, "{en:?}");
            assert_eq!(slope == 0.0, en.gravity_work == 0.0);
        }
    }
}

#[test]
fn a_gait_by_work_is_the_gait_by_the_impulse_it_used() {
    // the gait found with pushoff_work = E is the gait of pushoff = P, P the impulse it used
    for (e, beta) in [(2e-4, 0.2), (1e-3, -0.05), (5e-4, 0.4)] {
        let by_work = simplest(0.0, e, beta);
        for g in find_gaits(&by_work, Options::default()).gaits {
            let p: f64 = by_work.pushoff_impulse(&g.fixed_point.stride.pre);
            let by_p = SimplestWalker::with_slope(0.0)
                .unwrap()
                .with_param("pushoff", p)
                .unwrap()
                .with_param("pushoff_angle", beta)
                .unwrap();
            let mut map = StrideMap::new(&by_p, Options::default());
            let fp = fixed_point(&mut map, &g.fixed_point.state, &NewtonOptions::default()).unwrap();
            for k in 0..4 {
                assert!((fp.state[k] - g.fixed_point.state[k]).abs() < 1e-9, "E = {e}, {}: {k}", g.name);
            }
            assert!((fp.stride.period - g.period).abs() < 1e-9);
        }
    }
}

#[test]
fn the_stride_jacobian_carries_the_solved_impulse() {
    // with beta != 0 the impulse depends on theta_dot- (dP/dv = -P sin(beta) / (P + v sin beta)),
    // so the stride Jacobian of pushoff_work = E differs from that of the fixed P it used; the
    // exact Jacobian (dual numbers through the solved P) must match finite differences
    let beta = 0.3;
    let w = simplest(0.0, 3e-4, beta);
    let s = find_gaits(&w, Options::default());
    assert_eq!(s.gaits.len(), 2, "{:?}", s.failures);
    for g in &s.gaits {
        let fp = &g.fixed_point;
        assert_jacobian_matches_fd(&w, &fp.state, &fp.jacobian, 1e-6, &g.name);
        let p = w.pushoff_impulse(&fp.stride.pre);
        let fixed = SimplestWalker::with_slope(0.0)
            .unwrap()
            .with_param("pushoff", p)
            .unwrap()
            .with_param("pushoff_angle", beta)
            .unwrap();
        let jp = StrideMap::new(&fixed, Options::default())
            .stride_with_jacobian(&fp.state)
            .unwrap()
            .jacobian
            .unwrap();
        let diff = (0..4)
            .flat_map(|i| (0..4).map(move |j| (i, j)))
            .map(|(i, j)| (jp[i][j] - fp.jacobian[i][j]).abs());
        assert!(diff.fold(0.0, f64::max) > 1e-3, "{}: dP/dx must show in the Jacobian", g.name);
    }
}

#[test]
fn compass_pushoff_work_balances_collisions_and_matches_its_impulse() {
    // tests/control_pushoff_compass.rs: pushoff = 2 N s walks a gait losing 0.1028653751 J a step
    // (docs/powered-walking.md); with pushoff_work = that loss along the leg, the same gait
    for (e, beta) in [(0.1028653751, 0.0), (0.3, 0.15), (0.2, -0.05)] {
        let w = compass(e, beta);
        let s = find_gaits(&w, Options::default());
        assert!(!s.gaits.is_empty(), "E = {e}, beta = {beta}: {:?}", s.failures);
        for g in &s.gaits {
            let fp = &g.fixed_point;
            let en = step_energy(&w, &fp.state, &fp.stride);
            assert!((en.impulse_work - e).abs() < 1e-14, "{en:?}");
            assert!((en.impulse_work - en.collision_loss).abs() < 1e-7, "{en:?}");
            assert_jacobian_matches_fd(&w, &fp.state, &fp.jacobian, 1e-5, &g.name);
            let p = w.pushoff_impulse(&fp.stride.pre);
            if beta == 0.0 {
                assert!((p - 2.0).abs() < 1e-8, "P = {p}");
            }
            let by_p = CompassGait::goswami(0.0)
                .unwrap()
                .with_param("pushoff", p)
                .unwrap()
                .with_param("pushoff_angle", beta)
                .unwrap();
            let mut map = StrideMap::new(&by_p, Options::default());
            let q = fixed_point(&mut map, &fp.state, &NewtonOptions::default()).unwrap();
            for k in 0..4 {
                assert!((q.state[k] - fp.state[k]).abs() < 1e-9, "E = {e}, beta = {beta}: {k}");
            }
        }
    }
}

#[test]
fn contour_over_mcgeers_axes_energy_and_direction() {
    // McGeer 1991 Fig. 14: both gaits over impulse energy and direction; every cell's gaits do
    // exactly the cell's work, and more energy walks faster
    let w = simplest(0.0, 1e-4, 0.0);
    let x = GridAxis { param: "pushoff_work".into(), lo: 1e-4, hi: 1e-3, cells: 3 };
    let y = GridAxis { param: "pushoff_angle".into(), lo: 0.0, hi: 0.3, cells: 3 };
    let map = contour(&w, &x, &y, Options::default()).unwrap();
    // the pair, in every cell (the centre cell's search also finds a slow gait with three
    // swings of the leg per step, period ~10.1, on part of the map)
    assert!(map.families.len() >= 2, "{:?}", map.families);
    for f in 0..2 {
        assert_eq!(map.found(f), 9, "{}", map.families[f]);
    }
    for c in &map.cells {
        for g in c.gaits.iter().flatten() {
            assert!((g.impulse_work - c.x).abs() < 1e-16);
            assert!((g.gait.collision_loss - c.x).abs() < 1e-11);
            assert_eq!(g.admissible, Some(true));
        }
    }
    for j in 0..3 {
        for i in 1..3 {
            for f in 0..2 {
                let (a, b) = (map.cell(i - 1, j), map.cell(i, j));
                assert!(b.gaits[f].as_ref().unwrap().gait.speed > a.gaits[f].as_ref().unwrap().gait.speed);
            }
        }
    }
}

#[test]
fn the_search_finds_both_admissible_gaits_with_the_impulse_turned_back() {
    // at a fixed work an impulse turned back takes longer steps (docs/powered-walking.md);
    // measured: at E = 5e-4, beta = -0.1 the pair has theta = 0.2063 (period 3.190) and 0.2094
    // (period 3.830, stable), with a second, inadmissible pair of short steps (theta ~ 0.055)
    let w = simplest(0.0, 5e-4, -0.1);
    let gaits = find_gaits(&w, Options::default()).gaits;
    let ok: Vec<_> =
        gaits.iter().filter(|g| w.impact_admissible(&g.fixed_point.stride.pre) == Some(true)).collect();
    assert_eq!(ok.len(), 2, "{:?}", gaits.iter().map(|g| g.fixed_point.state[0]).collect::<Vec<_>>());
    assert!(ok.iter().any(|g| g.stable && (g.period - 3.83).abs() < 0.01));
    assert!(ok.iter().any(|g| !g.stable && (g.period - 3.19).abs() < 0.01));
    for g in gaits.iter().filter(|g| g.fixed_point.state[0] < 0.1) {
        assert_eq!(w.impact_admissible(&g.fixed_point.stride.pre), Some(false));
    }
}
