//! Issue 6: the direction of the toe-off impulse as a free parameter (McGeer 1991, "Passive
//! dynamic biped catalogue", Sec. 4 and Fig. 14: an impulse "by magnitude and direction"), its
//! validity, and the contour map over impulse and direction.

use ambler::control::{pushoff_for_level_gait_at_angle, pushoff_work_at_angle, step_energy};
use ambler::gait::{GridAxis, contour, find_gaits};
use ambler::hybrid::HybridModel;
use ambler::num::Options;
use ambler::walkers::{SimplestWalker, Walker};

fn level(pushoff: f64, angle: f64) -> SimplestWalker {
    SimplestWalker::with_slope(0.0)
        .unwrap()
        .with_param("pushoff", pushoff)
        .unwrap()
        .with_param("pushoff_angle", angle)
        .unwrap()
}

#[test]
fn angle_zero_is_kuos_pushoff_exactly() {
    // Kuo 2002: the push-off along the trailing leg. Setting the angle to 0 must change
    // nothing, bit for bit: the impact map, the push-off work and the gaits.
    let kuo = SimplestWalker::with_slope(0.0).unwrap().with_param("pushoff", 0.02).unwrap();
    let zero = level(0.02, 0.0);
    for pre in [[-0.13, -0.15, -0.26, 0.01], [-0.2, -0.3, -0.4, 0.02], [-0.05, -0.1, -0.1, 0.0]] {
        assert_eq!(kuo.reset(0, 0, &pre), zero.reset(0, 0, &pre));
        assert_eq!(kuo.impulse_work(&pre), zero.impulse_work(&pre));
    }
    let (a, b) = (find_gaits(&kuo, Options::default()), find_gaits(&zero, Options::default()));
    assert_eq!(a.gaits.len(), 2);
    for (g, h) in a.gaits.iter().zip(&b.gaits) {
        assert_eq!(g.fixed_point.state, h.fixed_point.state);
        assert_eq!(g.period, h.period);
    }
}

#[test]
fn angled_pushoff_balances_the_collision_at_level_gaits() {
    // McGeer 1991 Sec. 4: on the level the toe-off impulse supplies what heel strike takes,
    // for a range of impulse directions. Derived in src/walkers/simplest.rs: the push-off does
    // work v P sin(beta) + P^2/2, and a level gait has P = 2 v sin^2(a) / sin(2a + beta).
    for (p, beta) in [(0.02, 0.1), (0.03, 0.25), (0.02, -0.05)] {
        let w = level(p, beta);
        let s = find_gaits(&w, Options::default());
        assert!(!s.gaits.is_empty(), "P = {p}, beta = {beta}: {:?}", s.failures);
        for g in &s.gaits {
            let fp = &g.fixed_point;
            let (a, v) = (-fp.stride.pre[0], -fp.stride.pre[1]);
            assert!((v + fp.state[1]).abs() < 1e-9, "level gait: same hip speed after heel strike");
            // P sin(2a + beta) = 2 v sin^2(a); compared in this form, as sin(2a + beta) is
            // near zero at the short-step gaits that appear for beta < 0 (inadmissible ones)
            let (lhs, rhs) = (p * (2.0 * a + beta).sin(), 2.0 * v * a.sin().powi(2));
            assert!((lhs - rhs).abs() < 1e-10, "P = {p}, beta = {beta}, {}: {lhs} vs {rhs}", g.name);
            if (2.0 * a + beta).sin() > 0.1 {
                let predicted = pushoff_for_level_gait_at_angle(v, a, beta);
                assert!((predicted - p).abs() < 1e-9, "P = {p}, beta = {beta}, {}: {predicted}", g.name);
            }
            let e = step_energy(&w, &fp.state, &fp.stride);
            assert!((e.impulse_work - pushoff_work_at_angle(v, p, beta)).abs() < 1e-15);
            // work in = collision loss out, exactly at a fixed point
            assert!((e.collision_loss - e.impulse_work).abs() < 1e-11, "{e:?}");
            assert!(e.imbalance.abs() < 1e-11);
        }
    }
}

#[test]
fn forward_angle_buys_the_same_gait_with_less_impulse() {
    // At fixed hip speed and step angle, P = 2 v sin^2(a) / sin(2a + beta) falls as the
    // impulse turns forward towards the hip's velocity (up to beta = pi/2 - 2a).
    let (v, a) = (0.15, 0.135);
    let p0 = pushoff_for_level_gait_at_angle(v, a, 0.0);
    assert!((p0 - v * a.tan()).abs() < 1e-15, "Kuo's v tan(alpha) at beta = 0");
    assert!(pushoff_for_level_gait_at_angle(v, a, 0.3) < p0);
    assert!(pushoff_for_level_gait_at_angle(v, a, -0.1) > p0);
}

#[test]
fn impact_margins_mark_a_heel_strike_that_would_pull() {
    // docs/powered-walking.md: along the leg the heel strike compresses the leading leg while
    // P < v tan(2a). At a = 0.15, v = 0.2: v tan(2a) = 0.061867.
    let pre = [-0.15, -0.2, -0.3, 0.0];
    let limit = 0.2 * (0.3f64).tan();
    let ok = level(limit - 1e-3, 0.0).impact_margins(&pre);
    let bad = level(limit + 1e-3, 0.0).impact_margins(&pre);
    assert!(ok.valid() && ok.heel_strike > 0.0, "{ok:?}");
    assert!(!bad.valid() && bad.heel_strike < 0.0, "{bad:?}");
    let at = level(limit, 0.0).impact_margins(&pre);
    assert!(at.heel_strike.abs() < 1e-15);
    assert_eq!(level(limit - 1e-3, 0.0).impact_admissible(&pre), Some(true));
    assert_eq!(level(limit + 1e-3, 0.0).impact_admissible(&pre), Some(false));
    // the ground cannot pull the trailing foot down: an impulse turned past the ground
    // (beta > pi/2 - a) has a negative normal component P cos(a + beta)
    let down = level(0.01, 1.5).impact_margins(&pre);
    assert!(down.pushoff < 0.0 && !down.valid(), "{down:?}");
    // no push-off, nothing to check at the trailing foot
    assert_eq!(level(0.0, 0.0).impact_margins(&pre).pushoff, 0.0);
}

#[test]
fn level_gaits_need_the_impulse_forward_of_the_vertical() {
    // McGeer 1991 Sec. 4, Fig. 14: in some areas a gait is "formally inadmissible because the
    // impulse would throw the model off the ground (mathematically the heel strike impulse
    // then becomes a non-physical downward pull)". With P = 2 v sin^2(a) / sin(2a + beta) the
    // heel-strike margin v sin(2a) - P cos(2a + beta) changes sign at beta = -a, where the
    // impulse points straight up: a level gait is admissible iff the impulse is forward of the
    // vertical (McGeer's angle a + beta > 0). Followed by the contour grid from beta = 0.
    let w = level(0.02, 0.0);
    let x = GridAxis { param: "pushoff".into(), lo: 0.02, hi: 0.02, cells: 1 };
    let y = GridAxis { param: "pushoff_angle".into(), lo: 0.0, hi: -0.12, cells: 25 };
    let map = contour(&w, &x, &y, Options::default()).unwrap();
    // Kuo's two gaits at beta = 0, and near their fold (beta ~ -0.107) a second pair with
    // short steps, 2a + beta ~ 0, inadmissible wherever found
    assert!(map.families.len() >= 2, "{:?}", map.families);
    assert!(map.cell(0, 0).gaits[..2].iter().all(Option::is_some));
    let mut seen = [false, false];
    for c in &map.cells {
        for g in c.gaits.iter().flatten() {
            let a = -g.gait.fixed_point.stride.pre[0];
            let vertical = a + c.y;
            if vertical.abs() > 1e-6 {
                assert_eq!(g.admissible, Some(vertical > 0.0), "beta = {}, a = {a}", c.y);
                seen[usize::from(vertical > 0.0)] = true;
            }
            // the same gait checked by the walker's own margin
            let wc = w.with_param("pushoff_angle", c.y).unwrap();
            let m = wc.impact_margins(&g.gait.fixed_point.stride.pre);
            let v = -g.gait.fixed_point.stride.pre[1];
            let closed = v * (2.0 * a).sin() - 0.02 * (2.0 * a + c.y).cos();
            assert!((m.heel_strike - closed).abs() < 1e-12);
        }
    }
    assert_eq!(seen, [true, true], "the grid crosses beta = -a for some gait");
}

#[test]
fn contour_follows_both_gaits_over_impulse_and_direction() {
    // McGeer 1991 Fig. 14: "for any point in this space a pair of gaits can be calculated".
    let w = level(0.01, 0.0);
    let x = GridAxis { param: "pushoff".into(), lo: 0.01, hi: 0.04, cells: 4 };
    let y = GridAxis { param: "pushoff_angle".into(), lo: 0.0, hi: 0.3, cells: 4 };
    let map = contour(&w, &x, &y, Options::default()).unwrap();
    assert_eq!(map.families.len(), 2);
    for f in 0..2 {
        assert_eq!(map.found(f), 16, "{} gait in every cell", map.families[f]);
    }
    for c in &map.cells {
        let (s, l) = (c.gaits[0].as_ref().unwrap(), c.gaits[1].as_ref().unwrap());
        assert!(s.gait.period < l.gait.period);
        assert_eq!(s.admissible, Some(true));
        // each cell's gait is a fixed point of that cell's walker: work in = loss out
        assert!((s.impulse_work - s.gait.collision_loss).abs() < 1e-10);
        assert!((l.impulse_work - l.gait.collision_loss).abs() < 1e-10);
    }
    // more impulse, faster walking, along each row
    for j in 0..4 {
        for i in 1..4 {
            let (a, b) = (map.cell(i - 1, j), map.cell(i, j));
            assert!(b.gaits[1].as_ref().unwrap().gait.speed > a.gaits[1].as_ref().unwrap().gait.speed);
        }
    }
}

#[test]
fn bad_grids_are_refused_with_the_valid_range() {
    let w = level(0.02, 0.0);
    let ok = GridAxis { param: "pushoff".into(), lo: 0.01, hi: 0.02, cells: 3 };
    let zero = GridAxis { param: "pushoff_angle".into(), lo: 0.0, hi: 0.1, cells: 0 };
    let e = contour(&w, &ok, &zero, Options::default()).unwrap_err().to_string();
    assert!(e.contains("[1, 200]"), "{e}");
    let out = GridAxis { param: "pushoff".into(), lo: 0.01, hi: 2.0, cells: 3 };
    let e = contour(&w, &out, &zero, Options::default()).unwrap_err().to_string();
    assert!(e.contains("[1, 200]") || e.contains("outside its valid range"), "{e}");
    let same = contour(&w, &ok, &ok, Options::default()).unwrap_err().to_string();
    assert!(same.contains("different parameters"), "{same}");
}
