//! Continuation, bifurcations and scaling laws against the papers (issue 4).

mod common;

use ambler::gait::{BifurcationKind, BranchEnd, Continuation, ContinuationOptions, Scale, continue_gaits};
use ambler::num::Options;
use ambler::walkers::{CompassGait, Params, SimplestWalker, Walker};
use common::{FoldToy, RotationToy};

fn sweep<const N: usize, W: Walker<N>>(
    w: &W,
    param: &str,
    from: f64,
    to: f64,
    scale: Scale,
) -> Continuation<N> {
    let opts = ContinuationOptions::new(param, from, to, scale, Options::default());
    continue_gaits(w, &opts).expect("continuation runs")
}

fn doublings<const N: usize>(c: &Continuation<N>) -> Vec<(f64, usize)> {
    let mut v: Vec<(f64, usize)> = c
        .bifurcations
        .iter()
        .filter(|b| b.kind == BifurcationKind::PeriodDoubling)
        .map(|b| (b.value, b.period_multiple))
        .collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    v
}

#[test]
fn simplest_long_gait_period_doubles_near_0_0151() {
    let w = SimplestWalker::with_slope(0.009).unwrap();
    let c = sweep(&w, "slope", 0.005, 0.019, Scale::Linear);
    let pd = doublings(&c);
    // Garcia, Chatterjee, Ruina & Coleman 1998, Sec. 4 and Fig. 5: the long-period gait
    // loses stability by period doubling at gamma ~ 0.0151, and the period-two gait doubles
    // again before chaos.
    assert!(pd.len() >= 2, "period doublings found: {pd:?}");
    assert_eq!(pd[0].1, 1);
    assert!((pd[0].0 - 0.0151).abs() < 1e-4, "first doubling at {}", pd[0].0);
    assert_eq!(pd[1].1, 2);
    assert!(pd[1].0 > 0.0175 && pd[1].0 < 0.0179, "second doubling at {}", pd[1].0);
    // Located to 1e-8 in the slope.
    for b in &c.bifurcations {
        assert!(b.accuracy < 1e-8, "{:?} located only to {}", b.kind, b.accuracy);
        let mu = b.eigenvalues.iter().map(|m| (m.re + 1.0).abs() + m.im.abs());
        assert!(mu.fold(f64::INFINITY, f64::min) < 1e-5);
    }
    // The doubling is on the long-period gait; the short-period gait is unstable throughout.
    let long = c.branches.iter().position(|b| b.gait == "long-period").unwrap();
    assert!(c.bifurcations.iter().any(|b| b.branch == long && b.period_multiple == 1));
    let short = c.branches.iter().find(|b| b.gait == "short-period").unwrap();
    assert!(short.points.iter().all(|p| !p.stable));
    // The period-two branch starts at the first doubling and is stable just past it.
    let p2 = c.branches.iter().find(|b| b.period_multiple == 2).unwrap();
    assert!((p2.points[0].value - pd[0].0).abs() < 1e-4);
    assert!(p2.points[1].stable);
    assert_eq!(p2.end, BranchEnd::RangeEnd { value: 0.019 });
}

#[test]
fn simplest_gaits_scale_as_slope_to_the_one_third() {
    let w = SimplestWalker::with_slope(0.009).unwrap();
    let c = sweep(&w, "slope", 1e-6, 1e-3, Scale::Log);
    assert_eq!(c.branches.len(), 2, "both gaits followed");
    for b in &c.branches {
        let law = ambler::gait::fit_power_law(b, 0).unwrap();
        // Garcia et al. 1998, Sec. 5: theta* ~ C gamma^(1/3) for both gaits as gamma -> 0.
        assert!((law.exponent - 1.0 / 3.0).abs() < 2e-3, "{}: exponent {}", b.gait, law.exponent);
        assert!(law.r_squared > 0.9999);
        // The fitted coefficients approach the small-slope limits found by continuation to
        // 1e-6 (theta*/gamma^(1/3) -> 0.944 short period, 0.971 long period).
        let c0 = if b.gait == "short-period" { 0.944 } else { 0.971 };
        assert!((law.coefficient - c0).abs() < 0.01, "{}: {}", b.gait, law.coefficient);
    }
}

#[test]
fn simplest_gaits_do_not_fold_but_end_in_a_fall() {
    // The two period-one gaits never meet as the slope grows: each is followed until its
    // strides fall (the hip reaches the ground), near gamma = 0.78 (long) and 0.86 (short).
    let w = SimplestWalker::with_slope(0.009).unwrap();
    let opts = ContinuationOptions {
        max_period: 1,
        ..ContinuationOptions::new("slope", 0.01, 1.2, Scale::Linear, Options::default())
    };
    let c = continue_gaits(&w, &opts).unwrap();
    assert!(c.bifurcations.iter().all(|b| b.kind != BifurcationKind::Fold));
    for b in &c.branches {
        let BranchEnd::StridesFail { value, reason } = &b.end else {
            panic!("{} ended with {:?}", b.gait, b.end);
        };
        assert!(reason.contains("hip hit the ground"), "{reason}");
        let expected = if b.gait == "long-period" { 0.777 } else { 0.859 };
        assert!((value - expected).abs() < 0.01, "{} ends at {value}", b.gait);
    }
}

#[test]
fn compass_gait_period_doubling_cascade() {
    let w =
        CompassGait::new("compass", Params::defaults("compass", ambler::walkers::MODELS[2].specs)).unwrap();
    let c = sweep(&w, "slope", 4.0f64.to_radians(), 5.1f64.to_radians(), Scale::Linear);
    let pd: Vec<(f64, usize)> = doublings(&c).into_iter().map(|(v, k)| (v.to_degrees(), k)).collect();
    // Goswami, Thuilot & Espiau 1998, Sec. 5 (mh/m = 2, b/a = 1): period doublings near 4.37,
    // 4.9 and 5.01 degrees. Continuation locates them at 4.391, 4.914 and 5.012 degrees; the
    // paper's first value is read from a brute-force diagram, whose finite transients show the
    // alternation before the multiplier reaches -1 (tests/bifurcation_diagram.rs).
    assert_eq!(pd.iter().map(|p| p.1).collect::<Vec<_>>(), vec![1, 2, 4]);
    assert!((pd[0].0 - 4.37).abs() < 0.03, "{pd:?}");
    assert!((pd[1].0 - 4.9).abs() < 0.03, "{pd:?}");
    assert!((pd[2].0 - 5.01).abs() < 0.01, "{pd:?}");
    // every point of a period-k branch carries its whole cycle: k distinct start states, each
    // the stride of the one before, the last back to the first (issue 11, item 11)
    let mut checked = 0;
    for b in c.branches.iter().filter(|b| b.period_multiple > 1) {
        for p in b.points.iter().skip(1).step_by(7) {
            assert_eq!(p.orbit.len(), b.period_multiple);
            assert_eq!(p.orbit[0], p.state);
            let wv = w.with_param("slope", p.value).unwrap();
            let mut map = ambler::gait::StrideMap::new(&wv, Options::default());
            for j in 0..b.period_multiple {
                let next = map.stride(&p.orbit[j]).unwrap().next;
                let want = p.orbit[(j + 1) % b.period_multiple];
                assert!((0..4).all(|i| (next[i] - want[i]).abs() < 1e-7), "{next:?} vs {want:?}");
            }
            assert!((0..4).any(|i| (p.orbit[0][i] - p.orbit[1][i]).abs() > 1e-9), "distinct points");
            checked += 1;
        }
    }
    assert!(checked > 3, "{checked}");
}

#[test]
fn fold_is_located_and_the_branch_turns_around_it() {
    // s' = mu - s^2: the gaits s = +-sqrt(mu) meet at mu = 0 and vanish.
    let w = FoldToy::new(1.0);
    let c = sweep(&w, "mu", 1.0, -0.5, Scale::Linear);
    let folds: Vec<_> = c.bifurcations.iter().filter(|b| b.kind == BifurcationKind::Fold).collect();
    assert_eq!(folds.len(), 1, "{:?}", c.bifurcations);
    assert!(folds[0].value.abs() < 1e-8, "fold at {}", folds[0].value);
    assert!(folds[0].state[0].abs() < 1e-3);
    // One branch: it turned at the fold and came back as the other gait.
    assert_eq!(c.branches.len(), 1);
    assert!(matches!(c.branches[0].end, BranchEnd::JoinedBranch { .. }));
    assert!(c.branches[0].points.iter().all(|p| p.value >= -1e-6));
}

#[test]
fn neimark_sacker_is_located() {
    // Multipliers exp(mu +- i): a complex pair crosses the unit circle at mu = 0.
    let w = RotationToy::new(-0.5);
    let c = sweep(&w, "mu", -0.5, 0.5, Scale::Linear);
    assert_eq!(c.bifurcations.len(), 1, "{:?}", c.bifurcations);
    let b = &c.bifurcations[0];
    assert_eq!(b.kind, BifurcationKind::NeimarkSacker);
    assert!(b.value.abs() < 1e-8, "Neimark-Sacker at {}: {b:?}", b.value);
    let stable: Vec<bool> = c.branches[0].points.iter().map(|p| p.stable).collect();
    assert!(stable.first() == Some(&true) && stable.last() == Some(&false));
}

#[test]
fn bad_ranges_are_rejected_with_the_values() {
    let w = SimplestWalker::with_slope(0.009).unwrap();
    let e =
        continue_gaits(&w, &ContinuationOptions::new("mass", 0.01, 0.02, Scale::Linear, Options::default()))
            .unwrap_err()
            .to_string();
    assert!(e.contains("no parameter 'mass'") && e.contains("slope"), "{e}");
    let e =
        continue_gaits(&w, &ContinuationOptions::new("slope", 0.01, 0.01, Scale::Linear, Options::default()))
            .unwrap_err()
            .to_string();
    assert!(e.contains("0.01"), "{e}");
    let e =
        continue_gaits(&w, &ContinuationOptions::new("slope", -0.01, 0.01, Scale::Log, Options::default()))
            .unwrap_err()
            .to_string();
    assert!(e.contains("positive"), "{e}");
}

#[test]
fn power_law_fit_recovers_a_known_law() {
    use ambler::gait::{Branch, BranchPoint, fit_power_law};
    let points = (0..20)
        .map(|i| {
            let v = 1e-6 * 10f64.powf(i as f64 / 5.0);
            BranchPoint {
                value: v,
                state: [0.5 * v.powf(0.25), 1.0],
                period: 1.0,
                orbit: vec![[0.5 * v.powf(0.25), 1.0]],
                eigenvalues: vec![],
                stable: true,
            }
        })
        .collect();
    let b =
        Branch { gait: "test".into(), period_multiple: 1, parent: None, points, end: BranchEnd::MaxPoints };
    let law = fit_power_law(&b, 0).unwrap();
    assert!((law.exponent - 0.25).abs() < 1e-12);
    assert!((law.coefficient - 0.5).abs() < 1e-12);
    assert_eq!(law.points, 20);
}
