//! Spring-mass running against its invariants (energy, the symmetry of stance at a fixed
//! point, the exact Jacobian) and against Seyfarth, Geyer, Günther and Blickhan (2002).

use ambler::gait::{GridAxis, StrideMap, find_gaits, stability_map};
use ambler::hybrid::{HybridModel, simulate};
use ambler::num::Options;
use ambler::walkers::{AnyWalker, SlipRunner, Walker, build};

fn runner(assignments: &[&str]) -> SlipRunner {
    let a: Vec<String> = assignments.iter().map(|s| s.to_string()).collect();
    match build("slip-run", &a).unwrap() {
        AnyWalker::SlipRun(w) => w,
        other => panic!("slip-run built {other:?}"),
    }
}

fn tight() -> Options {
    Options { rtol: 1e-12, atol: 1e-12, ..Options::default() }
}

/// The stable gait, if the runner has one.
fn stable_gait(w: &SlipRunner) -> Option<[f64; 5]> {
    find_gaits(w, Options::default()).gaits.into_iter().find(|g| g.stable).map(|g| g.fixed_point.state)
}

#[test]
fn seyfarth_default_runs_stably_with_one_nonzero_multiplier() {
    let w = runner(&[]);
    let s = find_gaits(&w, Options::default());
    let stable: Vec<_> = s.gaits.iter().filter(|g| g.stable).collect();
    assert_eq!(
        stable.len(),
        1,
        "{:?} {:?}",
        s.gaits.iter().map(|g| g.fixed_point.state).collect::<Vec<_>>(),
        s.failures
    );
    let g = stable[0];
    let x = g.fixed_point.state;
    // on the section: at rest vertically, on the energy surface, above the touch-down height
    assert!(x[3].abs() < 1e-9 && x[4] == 0.0);
    assert!(x[1] > w.touchdown_height());
    assert!((x[2] - w.apex_speed(x[1])).abs() < 1e-12);
    // the apex map's slope is the one multiplier that is not zero
    let mut mags: Vec<f64> = g.modes.iter().map(|m| m.value.norm()).collect();
    mags.sort_by(|a, b| b.partial_cmp(a).unwrap());
    assert!(mags[0] > 1e-3 && mags[0] < 1.0, "{mags:?}");
    assert!(mags[1..].iter().all(|m| *m < 1e-8), "{mags:?}");
    // a forward speed near the 5 m/s of the energy
    assert!(g.speed > 4.0 && g.speed < 5.5, "{}", g.speed);
}

#[test]
fn exact_jacobian_matches_finite_differences() {
    let w = runner(&[]);
    let x = stable_gait(&w).expect("a stable gait");
    let mut map = StrideMap::new(&w, tight());
    let exact = map.stride_with_jacobian(&x).unwrap().jacobian.unwrap();
    let fd = map.jacobian_fd(&x, 1e-5).unwrap();
    for i in 0..5 {
        for j in 0..5 {
            assert!((exact[i][j] - fd[i][j]).abs() < 1e-6, "[{i}][{j}] {} vs {}", exact[i][j], fd[i][j]);
        }
    }
    // away from the fixed point too
    let y = [x[0] + 0.05, x[1] + 0.01, w.apex_speed(x[1] + 0.01), 0.0, 0.0];
    let exact = map.stride_with_jacobian(&y).unwrap().jacobian.unwrap();
    let fd = map.jacobian_fd(&y, 1e-5).unwrap();
    for i in 0..5 {
        for j in 0..5 {
            assert!((exact[i][j] - fd[i][j]).abs() < 1e-6, "[{i}][{j}] {} vs {}", exact[i][j], fd[i][j]);
        }
    }
}

#[test]
fn energy_is_conserved_to_1e_10() {
    let w = runner(&[]);
    let x0 = w.apex_state(0.3, 1.02);
    let e0 = w.energy(0, &x0);
    let run = simulate(&w, tight(), &x0, 10, w.step_time_limit(), Some(1e-3));
    assert!(run.outcome.is_completed(), "{}", run.outcome);
    let worst =
        run.samples.iter().map(|(_, s)| ((w.energy(s.mode, &s.state) - e0) / e0).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-10, "relative energy drift {worst:e}");
    // in every mode: flight, stance (spring energy) and flight again
    for mode in 0..3 {
        assert!(run.samples.iter().any(|(_, s)| s.mode == mode));
    }
}

#[test]
fn stance_is_symmetric_about_mid_stance_at_the_fixed_point() {
    let w = runner(&[]);
    let x = stable_gait(&w).expect("a stable gait");
    let run = simulate(&w, tight(), &x, 1, w.step_time_limit(), Some(10.0));
    assert!(run.outcome.is_completed(), "{}", run.outcome);
    let first = |mode: usize| run.samples.iter().map(|(_, s)| s).find(|s| s.mode == mode).unwrap().clone();
    let td = first(1); // just after touch-down
    let lo = first(2); // just after lift-off
    let l = w.l0 * w.alpha.cos();
    assert!((td.state[0] + l).abs() < 1e-12);
    // the lift-off mirrors the touch-down: x -> -x, vy -> -vy
    assert!((lo.state[0] - l).abs() < 1e-8, "{} vs {l}", lo.state[0]);
    assert!((lo.state[1] - td.state[1]).abs() < 1e-8);
    assert!((lo.state[2] - td.state[2]).abs() < 1e-8);
    assert!((lo.state[3] + td.state[3]).abs() < 1e-8);
    // and the apex returns to the same height and position
    let next = run.steps[0].post_impact;
    assert!((next[0] - x[0]).abs() < 1e-8 && (next[1] - x[1]).abs() < 1e-8);
}

#[test]
fn leg_force_is_zero_at_touch_down_and_lift_off_and_positive_between() {
    let w = runner(&[]);
    let x = stable_gait(&w).expect("a stable gait");
    let run = simulate(&w, tight(), &x, 1, w.step_time_limit(), Some(1e-3));
    let stance: Vec<f64> =
        run.samples.iter().filter(|(_, s)| s.mode == 1).map(|(_, s)| w.leg_force(1, &s.state)).collect();
    assert!(stance.len() > 10);
    assert!(stance.first().unwrap().abs() < 1e-6 && stance.last().unwrap().abs() < 1e-6);
    assert!(stance[1..stance.len() - 1].iter().all(|f| *f > 0.0));
    // the peak leg force of running at 5 m/s is a few body weights
    let peak = stance.iter().cloned().fold(0.0, f64::max) / w.weight();
    assert!(peak > 1.5 && peak < 4.0, "{peak}");
}

/// The angles of attack [deg] on a grid of 0.25 deg at which the runner has a stable gait.
fn stable_angles(k: f64) -> Vec<f64> {
    (0..=80)
        .map(|i| 60.0 + 0.25 * i as f64)
        .filter(|a| stable_gait(&runner(&[&format!("k={k}"), &format!("alpha={a}deg")])).is_some())
        .collect()
}

#[test]
fn stable_angles_of_attack_at_20_kn_per_m() {
    // Seyfarth et al. 2002, J. Biomech. 35:649, Fig. 3 (m = 80 kg, l0 = 1 m, 5 m/s from an
    // apex at 1 m): at k = 20 kN/m running is self-stable for angles of attack of about 67 to
    // 70 deg, read off the figure; Ambler finds 66.5 to 68.75 deg on a 0.25 deg grid, the
    // upper edge a period doubling at 68.85 deg (`ambler sweep slip-run --param alpha`).
    let angles = stable_angles(20000.0);
    let (lo, hi) = (angles[0], *angles.last().unwrap());
    assert!((66.0..=67.5).contains(&lo) && (68.5..=70.0).contains(&hi), "{angles:?}");
    // one band, no holes
    assert_eq!(angles.len(), ((hi - lo) / 0.25).round() as usize + 1, "{angles:?}");
    // stiffer legs run stably at steeper angles (the band of Fig. 3 rises to the right)
    let stiff = stable_angles(30000.0);
    assert!(stiff[0] > lo && *stiff.last().unwrap() > hi, "{stiff:?}");
}

#[test]
fn stability_map_agrees_with_the_gait_search() {
    let w = runner(&[]);
    let alpha = GridAxis { param: "alpha".into(), lo: 66f64.to_radians(), hi: 70f64.to_radians(), cells: 5 };
    let k = GridAxis { param: "k".into(), lo: 15000.0, hi: 25000.0, cells: 3 };
    let map = stability_map(&w, &alpha, &k, Options::default()).unwrap();
    assert_eq!(map.cells.len(), 15);
    // the middle cell is the default runner: 68 deg, 20 kN/m
    let c = &map.cells[5 + 2];
    assert!((c.x - 68f64.to_radians()).abs() < 1e-15 && c.y == 20000.0);
    let g = find_gaits(&w, Options::default()).gaits.into_iter().find(|g| g.stable).unwrap();
    let radius = g.modes.iter().map(|m| m.value.norm()).fold(0.0, f64::max);
    assert!((c.radius().unwrap() - radius).abs() < 1e-8, "{:?} vs {radius}", c.radius());
    // 70 deg at 20 kN/m is past the period doubling: only unstable gaits
    assert!(map.cells[5 + 4].radius().is_some_and(|r| r > 1.0));
    // the same parameter on both axes is refused
    let e = stability_map(&w, &k, &k, Options::default()).unwrap_err().to_string();
    assert!(e.contains("both 'k'"), "{e}");
}

#[test]
fn bad_parameters_are_refused_by_name() {
    let e = build("slip-run", &["k=-5".to_string()]).unwrap_err().to_string();
    assert!(e.contains('k') && e.contains("-5"), "{e}");
    let e = build("slip-run", &["alpha=95deg".to_string()]).unwrap_err().to_string();
    assert!(e.contains("alpha"), "{e}");
}

#[test]
fn energy_below_the_touch_down_height_falls() {
    // all the energy in height below the touch-down height: the leg never lands
    let w = runner(&["speed=0.1", "alpha=80deg"]);
    let x0 = w.apex_state(0.0, 0.99);
    let run = simulate(&w, Options::default(), &x0, 1, w.step_time_limit(), None);
    assert!(!run.outcome.is_completed(), "{}", run.outcome);
    let _ = w.name();
}

#[test]
fn closed_form_flights_equal_the_integrated_ones() {
    use ambler::hybrid::{Integrated, StepEnd, StepOptions, run_step, stride_options};
    use ambler::num::Integrator;
    let w = runner(&[]);
    let x = stable_gait(&w).expect("a stable gait");
    let opts =
        stride_options(Options { rtol: 1e-10, atol: 1e-10, ..Options::default() }, w.step_time_limit());
    let ends = |start: &[f64; 5], sensitivities: bool| {
        let step = StepOptions { time_limit: w.step_time_limit(), sample_dt: Some(0.01), sensitivities };
        let dim = if sensitivities { 30 } else { 5 };
        let closed = run_step(&w, &mut Integrator::new(opts, dim), start, &step);
        let integrated = run_step(&Integrated(&w), &mut Integrator::new(opts, dim), start, &step);
        (closed, integrated)
    };
    // the gait, an apex off it, and one that rises into the flight after lift-off
    for start in [x, w.apex_state(0.4, 1.03), w.apex_state(-0.2, 0.95)] {
        for sensitivities in [false, true] {
            let (a, b) = ends(&start, sensitivities);
            let (
                StepEnd::HeelStrike { time: ta, pre: pa, post: qa, jacobian: ja, .. },
                StepEnd::HeelStrike { time: tb, pre: pb, post: qb, jacobian: jb, .. },
            ) = (&a.end, &b.end)
            else {
                panic!("{:?} vs {:?}", a.end, b.end);
            };
            assert!((ta - tb).abs() < 1e-12, "period {ta} vs {tb}");
            for i in 0..5 {
                assert!((pa[i] - pb[i]).abs() < 1e-12 && (qa[i] - qb[i]).abs() < 1e-12, "{pa:?} vs {pb:?}");
            }
            if let (Some(ja), Some(jb)) = (ja, jb) {
                for i in 0..5 {
                    for j in 0..5 {
                        assert!(
                            (ja[i][j] - jb[i][j]).abs() < 1e-9,
                            "[{i}][{j}] {} vs {}",
                            ja[i][j],
                            jb[i][j]
                        );
                    }
                }
            }
            // the same events, and the samples on the same parabolas
            let names =
                |r: &ambler::hybrid::StepResult<5>| r.events.iter().map(|e| e.name).collect::<Vec<_>>();
            assert_eq!(names(&a), names(&b));
            assert_eq!(a.samples.len(), b.samples.len());
            for (sa, sb) in a.samples.iter().zip(&b.samples) {
                assert_eq!(sa.mode, sb.mode);
                assert!((0..5).all(|i| (sa.state[i] - sb.state[i]).abs() < 1e-12), "{sa:?} vs {sb:?}");
            }
        }
    }
    // a fall to the ground in flight is found in closed form too
    let low = runner(&["speed=0.1", "alpha=89deg"]);
    let start = low.apex_state(0.0, 0.5);
    let step = StepOptions { time_limit: low.step_time_limit(), sample_dt: None, sensitivities: false };
    let fell = run_step(&low, &mut Integrator::new(opts, 5), &start, &step);
    let also = run_step(&Integrated(&low), &mut Integrator::new(opts, 5), &start, &step);
    match (&fell.end, &also.end) {
        (StepEnd::Fell { guard: ga, time: ta, .. }, StepEnd::Fell { guard: gb, time: tb, .. }) => {
            assert_eq!(ga, gb);
            assert!((ta - (2.0 * 0.5 / low.g).sqrt()).abs() < 1e-14 && (ta - tb).abs() < 1e-12);
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn stability_map_is_the_same_on_any_number_of_threads() {
    let w = runner(&[]);
    let alpha = GridAxis { param: "alpha".into(), lo: 64f64.to_radians(), hi: 72f64.to_radians(), cells: 9 };
    let k = GridAxis { param: "k".into(), lo: 12000.0, hi: 32000.0, cells: 5 };
    let on = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| stability_map(&w, &alpha, &k, Options::default()).unwrap())
    };
    let one = on(1);
    // some cells with gaits and some without, so that the warm starts are exercised
    assert!(one.cells.iter().any(|c| c.gaits.is_empty()) && one.cells.iter().any(|c| c.radius().is_some()));
    for threads in [2, 3] {
        assert_eq!(on(threads).cells, one.cells, "{threads} threads");
    }
}

/// Newton's method on `P(x) = x` written out in full, as a reference for the stability map's
/// search: every backtracking trial with its Jacobian, every iteration run (its last stride
/// with its Jacobian too), with the update, damping and acceptance rule of
/// `gait::fixed_point` and `max_iters = 10`. `gait::fixed_point` judges a trial on its stride
/// alone and integrates the Jacobian only where the next iteration needs it.
fn reference_fixed_point(map: &mut StrideMap<'_, SlipRunner, 5>, x0: &[f64; 5]) -> Option<([f64; 5], f64)> {
    use ambler::gait::{modes, spectral_radius};
    use nalgebra::{DMatrix, DVector};
    let (tol, max_iters, max_step) = (1e-11, 10, 0.25);
    let residual = |x: &[f64; 5], p: &[f64; 5]| (0..5).map(|i| (p[i] - x[i]).abs()).fold(0.0, f64::max);
    let mut x = *x0;
    let mut s = map.stride_with_jacobian(&x).ok()?;
    let mut r = residual(&x, &s.next);
    for it in 0..=max_iters {
        let jac = s.jacobian.unwrap();
        if r < tol {
            return modes(&jac).ok().map(|m| (x, spectral_radius(&m)));
        }
        if it == max_iters {
            return None;
        }
        let a = DMatrix::<f64>::from_fn(5, 5, |i, j| jac[i][j] - if i == j { 1.0 } else { 0.0 });
        let dx = a.lu().solve(&DVector::<f64>::from_fn(5, |i, _| x[i] - s.next[i]))?;
        let mut lambda = if dx.amax() > max_step { max_step / dx.amax() } else { 1.0 };
        let mut accepted = None;
        for _ in 0..12 {
            let trial: [f64; 5] = std::array::from_fn(|i| x[i] + lambda * dx[i]);
            match map.stride_with_jacobian(&trial) {
                Ok(st) => {
                    let rt = residual(&trial, &st.next);
                    if rt.is_finite() && (rt < r || lambda < 1e-3 || rt < 10.0 * tol) {
                        accepted = Some((trial, st, rt));
                        break;
                    }
                }
                Err(e) if e.is_budget() => return None,
                Err(_) => {}
            }
            lambda *= 0.5;
        }
        (x, s, r) = accepted?;
    }
    None
}

#[test]
fn stability_map_is_that_of_newtons_method_in_full() {
    // Over the map of the README (60-75 deg, 10-40 kN/m) on 40 x 40 cells: cells with two
    // gaits, with one and with none. Each row walks along alpha from the walker's guesses,
    // then from the gaits of the cell before, as `stability_map` does. The gaits must be
    // the same to the bit: the same states and the same spectral radii.
    let w = runner(&[]);
    let n = 40;
    let alpha = GridAxis { param: "alpha".into(), lo: 60f64.to_radians(), hi: 75f64.to_radians(), cells: n };
    let k = GridAxis { param: "k".into(), lo: 10000.0, hi: 40000.0, cells: n };
    let map = stability_map(&w, &alpha, &k, Options::default()).unwrap();
    let (mut empty, mut two, mut stable) = (0, 0, 0);
    for j in 0..k.cells {
        let mut before: Vec<[f64; 5]> = Vec::new();
        for i in 0..alpha.cells {
            let wc = w.with_param("k", k.value(j)).unwrap().with_param("alpha", alpha.value(i)).unwrap();
            let mut sm = StrideMap::new(&wc, Options::default());
            let starts = if before.is_empty() { wc.gait_seeds() } else { before.clone() };
            let mut gaits: Vec<([f64; 5], f64)> = Vec::new();
            for s in &starts {
                let Some((x, radius)) = reference_fixed_point(&mut sm, s) else { continue };
                if !gaits.iter().any(|g| (0..5).all(|n| (g.0[n] - x[n]).abs() < 1e-6)) {
                    gaits.push((x, radius));
                }
            }
            let cell = &map.cells[j * alpha.cells + i];
            assert_eq!(cell.gaits, gaits, "cell ({i}, {j})");
            empty += usize::from(gaits.is_empty());
            two += usize::from(gaits.len() == 2);
            stable += usize::from(gaits.iter().any(|g| g.1 < 1.0));
            before = gaits.iter().map(|g| g.0).collect();
        }
    }
    // about half the cells have no gait (the 200 x 200 map: 20,587 of 40,000)
    assert!(empty > n * n / 4 && empty < 3 * n * n / 4, "{empty} cells without a gait");
    assert!(two > 50 && stable > 100, "{two} cells with two gaits, {stable} with a stable one");
}

/// The premise of judging Newton's trials without their Jacobian: a stride's state is that
/// with the sensitivities riding along to round-off (the integrators control the error on the
/// state alone, so both take the same steps; the dual numbers' division rounds differently),
/// far below Newton's tolerance of 1e-11, and so is whether it falls.
#[test]
fn stride_is_the_same_with_and_without_its_jacobian() {
    let w = runner(&[]);
    let mut checked = 0;
    for (alpha, k) in [(60.0, 10000.0), (64.0, 15000.0), (68.0, 20000.0), (72.0, 30000.0), (75.0, 40000.0)] {
        let wc = w.with_param("alpha", f64::to_radians(alpha)).unwrap().with_param("k", k).unwrap();
        let mut sm = StrideMap::new(&wc, Options::default());
        for seed in wc.gait_seeds() {
            // the guesses, and states off the energy surface as Newton's trials are
            for (dy, dvx, dvy) in [(0.0, 0.0, 0.0), (0.01, -0.05, 0.1), (-0.02, 0.1, -0.3), (0.1, 0.5, 1.0)] {
                let x = [seed[0], seed[1] + dy, seed[2] + dvx, seed[3] + dvy, seed[4]];
                match (sm.stride(&x), sm.stride_with_jacobian(&x)) {
                    (Ok(a), Ok(b)) => {
                        let gap = (0..5).map(|i| (a.next[i] - b.next[i]).abs()).fold(0.0, f64::max);
                        assert!(gap < 1e-12 && (a.period - b.period).abs() < 1e-12, "{x:?}: {gap:e}");
                        checked += 1;
                    }
                    (Err(a), Err(b)) => {
                        assert_eq!(std::mem::discriminant(&a.0), std::mem::discriminant(&b.0), "{x:?}")
                    }
                    (a, b) => panic!("{x:?}: {a:?} without the Jacobian, {b:?} with it"),
                }
            }
        }
    }
    assert!(checked > 40, "{checked} strides");
}
