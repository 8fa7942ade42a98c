//! Design search (issue 19, item 5): the gait's derivative by the implicit function theorem
//! against finite differences of re-solved gaits, measure gradients against differences of
//! whole evaluations, McGeer's ballasting lesson on `mcgeer-kneed`, Pareto fronts, and bad
//! input from the command line.

use ambler::design::{
    Constraint, Evaluation, Evaluator, GradientOptions, Quantity, Variable, fixed_point_tangent,
    gradient_search, measure_gradient, nelder_mead, non_dominated, to_box, to_free,
};
use ambler::gait::{FixedPoint, NewtonOptions, StrideMap, find_gaits, fixed_point};
use ambler::num::Options;
use ambler::progress::Quiet;
use ambler::walkers::{AnyWalker, MechWalker, Walker, build};
use std::path::PathBuf;
use std::process::{Command, Output};

fn kneed() -> MechWalker<6> {
    let AnyWalker::Mech6(w) = build("mcgeer-kneed", &[]).unwrap() else { unreachable!() };
    w
}

fn stable_gait<W: Walker<N>, const N: usize>(w: &W) -> ([f64; N], String) {
    let g = find_gaits(w, Options::default()).gaits.into_iter().find(|g| g.stable).expect("a stable gait");
    (g.fixed_point.state, g.name)
}

fn gait_from<W: Walker<N>, const N: usize>(w: &W, x: &[f64; N]) -> FixedPoint<N> {
    fixed_point(&mut StrideMap::new(w, Options::default()), x, &NewtonOptions::default()).unwrap()
}

#[test]
fn the_gaits_tangent_by_the_implicit_function_theorem_matches_finite_differences() {
    // dx*/dp = (I - J)^-1 dP/dp against (x*(p + h) - x*(p - h)) / 2h, Newton re-solved
    let w = kneed();
    let (x0, _) = stable_gait(&w);
    let fp = gait_from(&w, &x0);
    let names = ["d".to_string(), "ms".to_string()];
    let tangents = fixed_point_tangent(&w, Options::default(), &fp, &names, 1e-6).unwrap();
    for (name, t) in names.iter().zip(&tangents) {
        let p = w.params().pairs().iter().find(|(n, _)| n == name).unwrap().1;
        let h = 1e-5;
        let up = gait_from(&w.with_param(name, p + h).unwrap(), &fp.state).state;
        let down = gait_from(&w.with_param(name, p - h).unwrap(), &fp.state).state;
        let scale = t.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(scale > 1e-3, "{name}: the gait moves with the parameter ({t:?})");
        for i in 0..6 {
            let fd = (up[i] - down[i]) / (2.0 * h);
            assert!((t[i] - fd).abs() < 1e-5 * scale.max(1.0), "{name}, state {i}: IFT {} vs FD {fd}", t[i]);
        }
    }
}

fn evaluator<'a, W: Walker<N> + Sync, const N: usize>(
    w: &'a W,
    vary: &[&str],
    objectives: &[&str],
    constraints: &[&str],
    budget: usize,
) -> Evaluator<'a, W, N> {
    let vars = vary.iter().map(|v| Variable::parse(w, v).unwrap()).collect();
    let obj = objectives.iter().map(|o| Quantity::parse(o).unwrap()).collect();
    let cons = constraints.iter().map(|c| Constraint::parse(c).unwrap()).collect();
    Evaluator::new(w, vars, obj, cons, Options::default(), stable_gait(w), budget, &Quiet).unwrap()
}

#[test]
fn measure_gradients_along_the_tangent_match_differences_of_whole_evaluations() {
    // the total derivative of speed, cost of transport, |z|max and the knee margin at the gait
    let w = kneed();
    // the other measures ride along as constraints that every design here meets
    let ev = evaluator(
        &w,
        &["d=0:0.12", "ms=0.02:0.1"],
        &["speed"],
        &["cost-of-transport<1", "max-multiplier<2", "knee-margin>-1"],
        100,
    );
    let p = [0.05, 0.05];
    let e = ev.evaluate(&p);
    assert!(e.feasible, "{:?}", e.reason);
    let x: [f64; 6] = std::array::from_fn(|i| e.gait.as_ref().unwrap()[i]);
    let grad = measure_gradient(&ev, &p, &x, 1e-5).unwrap();
    let h = 1e-4;
    for j in 0..2 {
        let (mut up, mut down) = (p, p);
        up[j] += h;
        down[j] -= h;
        let (mu, md) = (ev.evaluate(&up), ev.evaluate(&down));
        for (k, g) in grad.iter().enumerate() {
            let fd = (mu.measures[k] - md.measures[k]) / (2.0 * h);
            let name = ev.quantities()[k].name();
            // the knee margin is a minimum over samples: smooth while the same sample is least
            let tol = if name == "knee-margin" { 2e-3 } else { 1e-4 };
            assert!(
                (g[j] - fd).abs() < tol * fd.abs().max(1e-2),
                "d {name} / d {}: along the tangent {} vs evaluations {fd}",
                ev.variables[j].name,
                g[j]
            );
        }
    }
}

#[test]
fn bounds_map_onto_free_coordinates_and_back() {
    let v = Variable { name: "d".into(), lo: -0.1, hi: 0.3 };
    for p in [-0.1, -0.05, 0.0, 0.123, 0.3] {
        assert!((to_box(&v, to_free(&v, p)) - p).abs() < 1e-15, "{p}");
    }
    for y in [-10.0, -1.0, 0.3, 2.0, 7.5] {
        let p = to_box(&v, y);
        assert!((v.lo..=v.hi).contains(&p), "{y} -> {p}");
    }
}

/// McGeer 1991 ("Passive dynamic biped catalogue", Sec. 2, item 3): the feet are "displaced
/// forward ... to put the contact force vector forward of the stance knee, and so keep it
/// locked against its stop". With the foot arc centre d = 0.04 l ahead of the shank axis
/// (models/mcgeer-kneed.toml) the stance knee's locking torque is negative at the start of
/// stance; the search over d and the shank mass finds a design whose torque stays positive
/// through the whole stance while the gait keeps its multipliers inside the unit circle.
#[test]
fn mcgeer_ballasting_keeps_the_stance_knee_locked_and_the_gait_stable() {
    let w = kneed();
    let ev = evaluator(&w, &["d=0:0.12", "ms=0.02:0.1"], &["knee-margin"], &["max-multiplier<0.9"], 150);
    let cost = |e: &Evaluation| ev.cost(e, 0);
    nelder_mead(&ev, &cost, &ev.start(), 150).unwrap();
    let start = ev.evaluate(&ev.start());
    let best = ev.best(0).expect("a feasible design");
    let (margin0, radius0) = (start.measures[0], start.measures[1]);
    let (margin, radius) = (best.measures[0], best.measures[1]);
    assert!(margin0 < 0.0, "the start design's knee margin {margin0} is negative");
    assert!(radius0 < 1.0, "the start design walks stably ({radius0})");
    assert!(margin > 5e-3, "the found design's margin {margin} is positive");
    assert!(radius < 0.9, "and its gait is stable ({radius} < 1)");
    // by moving the foot forward, as McGeer did
    assert!(best.design[0] > 0.06, "d = {}", best.design[0]);
    // the found design, built afresh, walks with the knee locked: its stride from the gait
    // returns to it
    let found = ev.walker_at(&best.design).unwrap();
    let x: [f64; 6] = std::array::from_fn(|i| best.gait.as_ref().unwrap()[i]);
    let s = StrideMap::new(&found, Options::default()).stride(&x).unwrap();
    assert!((0..6).all(|i| (s.next[i] - x[i]).abs() < 1e-9));
}

#[test]
fn the_gradient_method_slides_along_the_stability_constraint_to_a_locked_knee() {
    let w = kneed();
    let ev = evaluator(&w, &["d=0:0.12", "ms=0.02:0.1"], &["knee-margin"], &["max-multiplier<0.9"], 200);
    gradient_search(&ev, &ev.start(), 200, &GradientOptions::default()).unwrap();
    let best = ev.best(0).unwrap();
    assert!(best.measures[0] > 0.0, "margin {} after the gradient search", best.measures[0]);
    assert!(best.measures[1] < 0.9);
}

#[test]
fn infeasible_designs_carry_their_reason() {
    let w = kneed();
    let ev = evaluator(&w, &["d=0:0.12"], &["speed"], &["max-multiplier<0.3"], 10);
    let e = ev.evaluate(&[0.04]);
    assert!(!e.feasible);
    assert_eq!(e.reason.as_deref(), Some("max-multiplier < 0.3 not met"));
    assert!(e.measures[1] > 0.3);
    // far from the known gaits: no gait (a fold at d = 0.01914, models/mcgeer-kneed.toml)
    let e = ev.evaluate(&[0.0]);
    assert!(!e.feasible && e.reason.as_deref() == Some(ambler::design::REASON_NO_GAIT), "{:?}", e.reason);
    // a design asked twice is walked once
    let n = ev.count();
    ev.evaluate(&[0.04]);
    assert_eq!(ev.count(), n);
}

#[test]
fn measures_a_walker_lacks_are_refused_naming_it() {
    let AnyWalker::Compass(c) = build("compass", &[]).unwrap() else { unreachable!() };
    let vars = vec![Variable::parse(&c, "mh=5:15").unwrap()];
    let e = Evaluator::new(
        &c,
        vars,
        vec![Quantity::KneeMargin],
        vec![],
        Options::default(),
        stable_gait(&c),
        10,
        &Quiet,
    )
    .err()
    .unwrap()
    .to_string();
    assert!(e.contains("compass reports no stance knee torque"), "{e}");
    let e = Quantity::parse("basin").unwrap_err().to_string();
    assert!(e.contains("not offered"), "{e}");
}

#[test]
fn non_dominated_points_are_not_beaten_in_both_objectives() {
    let pts: Vec<Vec<f64>> = (0..40)
        .map(|k| {
            let t = k as f64 / 39.0;
            vec![(7.3 * t).sin() + t, (5.1 * t).cos() - t]
        })
        .collect();
    let front = non_dominated(&pts);
    for &i in &front {
        for q in &pts {
            assert!(!(q[0] <= pts[i][0] && q[1] <= pts[i][1] && (q[0] < pts[i][0] || q[1] < pts[i][1])));
        }
    }
    for i in (0..pts.len()).filter(|i| !front.contains(i)) {
        assert!(front.iter().any(|&f| pts[f][0] <= pts[i][0] && pts[f][1] <= pts[i][1]), "{i} is dominated");
    }
}

fn ambler(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ambler")).args(args).output().expect("runs")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ambler-design-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

#[test]
fn the_pareto_front_written_is_non_dominated_among_the_feasible_designs() {
    let out = scratch("front.csv");
    let o = ambler(&[
        "design",
        "mcgeer-kneed",
        "--vary",
        "d=0.03:0.1",
        "--vary",
        "ms=0.02:0.1",
        "--objective",
        "knee-margin,speed",
        "--subject-to",
        "max-multiplier<1",
        "--max-evals",
        "60",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(head[3], "knee-margin [M g l]");
    assert_eq!(head[4], "speed [l/sqrt(l/g)]");
    let rows: Vec<Vec<String>> = lines.map(|l| l.split(',').map(str::to_string).collect()).collect();
    let feasible: Vec<&Vec<String>> = rows.iter().filter(|r| r[6] == "true").collect();
    let on: Vec<&&Vec<String>> = feasible.iter().filter(|r| r.last().unwrap() == "true").collect();
    assert!(on.len() >= 2, "a front of {} designs", on.len());
    let val = |r: &Vec<String>, k: usize| r[k].parse::<f64>().unwrap();
    for f in &on {
        for q in &feasible {
            let beats = val(q, 3) >= val(f, 3)
                && val(q, 4) >= val(f, 4)
                && (val(q, 3) > val(f, 3) || val(q, 4) > val(f, 4));
            assert!(!beats, "a front design is beaten");
        }
    }
}

fn fails_with(args: &[&str], needle: &str) {
    let o = ambler(args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "{args:?} succeeded");
    assert!(err.contains(needle), "{args:?}: expected '{needle}' in:\n{err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn bad_design_input_is_refused_with_the_value_and_nothing_written() {
    let out = scratch("never.csv");
    let o = out.to_str().unwrap();
    let base = ["design", "mcgeer-kneed", "--out", o];
    let with =
        |extra: &[&'static str]| -> Vec<&str> { base.iter().copied().chain(extra.iter().copied()).collect() };
    fails_with(&with(&["--vary", "d", "--objective", "speed"]), "is not NAME=LO:HI");
    fails_with(&with(&["--vary", "d=0.1:0", "--objective", "speed"]), "is not below the upper bound");
    fails_with(&with(&["--vary", "d=0:0.5", "--objective", "speed"]), "outside its valid range (-0.2, 0.2)");
    fails_with(&with(&["--vary", "zz=0:1", "--objective", "speed"]), "has no parameter 'zz'");
    fails_with(&with(&["--vary", "d=0:0.1", "--objective", "height"]), "unknown measure 'height'");
    fails_with(&with(&["--vary", "d=0:0.1", "--objective", "basin"]), "not offered");
    fails_with(
        &with(&["--vary", "d=0:0.1", "--objective", "speed", "--subject-to", "speed=1"]),
        "is not MEASURE>VALUE",
    );
    fails_with(
        &with(&["--vary", "d=0:0.1", "--objective", "speed", "--method", "newton"]),
        "is not nelder-mead or gradient",
    );
    fails_with(
        &with(&["--vary", "d=0:0.1", "--objective", "mfpt:0.01", "--method", "gradient"]),
        "no derivative",
    );
    fails_with(&with(&["--vary", "d=0.05:0.1", "--objective", "speed"]), "outside --vary d=0.05:0.1");
    fails_with(
        &with(&["--vary", "d=0:0.1", "--objective", "speed", "--start", "ms=0.05"]),
        "ms is not varied",
    );
    fails_with(
        &with(&["--vary", "d=0:0.1", "--objective", "speed", "--max-evals", "-3"]),
        "--max-evals -3 is outside its valid range",
    );
    fails_with(
        &["design", "compass", "--vary", "mh=5:15", "--objective", "knee-margin"],
        "compass reports no stance knee torque",
    );
    assert!(!out.exists(), "nothing written on bad input");
}
