//! The brute-force bifurcation diagram against the papers (issue 4).

use ambler::gait::{DiagramOptions, bifurcation_diagram, find_gaits};
use ambler::hybrid::Outcome;
use ambler::num::Options;
use ambler::walkers::{CompassGait, MODELS, Params, SimplestWalker, Walker};

fn diagram<const N: usize, W: Walker<N>>(
    w: &W,
    values: Vec<f64>,
    transient: usize,
) -> Vec<ambler::gait::DiagramColumn<N>> {
    let w0 = w.with_param("slope", values[0]).unwrap();
    let g = find_gaits(&w0, Options::default());
    let start = g.gaits.iter().find(|g| g.stable).unwrap().fixed_point.state;
    let opts =
        DiagramOptions { param: "slope".into(), values, transient, keep: 32, integrator: Options::default() };
    bifurcation_diagram(w, &start, &opts).unwrap()
}

#[test]
fn simplest_walker_cascades_then_falls_near_0_019() {
    let w = SimplestWalker::with_slope(0.009).unwrap();
    let values = vec![0.014, 0.016, 0.0178, 0.0185, 0.0189, 0.0192, 0.0195];
    let cols = diagram(&w, values, 300);
    let periods: Vec<Option<usize>> = cols.iter().map(|c| c.period).collect();
    // Garcia, Chatterjee, Ruina & Coleman 1998, Fig. 5: period one below 0.0151, period two,
    // period four, then chaos, and no walking beyond gamma ~ 0.019.
    assert_eq!(&periods[..3], &[Some(1), Some(2), Some(4)]);
    assert!(cols[3].failure.is_none() && cols[3].period.is_none(), "chaotic walking at 0.0185");
    assert!(cols[4].failure.is_none(), "still walking at 0.0189");
    for c in &cols[5..] {
        match &c.failure {
            Some(Outcome::Fell { guard, .. }) => assert!(guard.contains("hip hit the ground")),
            other => panic!("at {} expected a fall, got {other:?}", c.value),
        }
    }
}

#[test]
fn finite_transients_show_the_compass_doubling_early() {
    // Continuation puts the compass gait's first period doubling at 4.391 deg; Goswami,
    // Thuilot & Espiau 1998 read 4.37 deg off a brute-force diagram. Near the doubling the
    // multiplier is close to -1, so the alternation decays slowly: after 100 steps it is still
    // visible at 4.33 deg, and it is gone after 3000.
    let w = CompassGait::new("compass", Params::defaults("compass", MODELS[2].specs)).unwrap();
    let v = vec![4.30f64.to_radians(), 4.33f64.to_radians()];
    let short = diagram(&w, v.clone(), 100);
    assert_eq!(short[1].period, Some(2));
    let long = diagram(&w, v, 3000);
    assert_eq!(long[1].period, Some(1));
}

#[test]
fn cycle_period_finds_the_smallest_period() {
    use ambler::gait::cycle_period;
    let two: Vec<[f64; 1]> = (0..12).map(|i| [if i % 2 == 0 { 0.2 } else { 0.3 }]).collect();
    assert_eq!(cycle_period(&two, 6), Some(2));
    let one: Vec<[f64; 1]> = vec![[0.25]; 8];
    assert_eq!(cycle_period(&one, 4), Some(1));
    let drift: Vec<[f64; 1]> = (0..8).map(|i| [i as f64 * 1e-3]).collect();
    assert_eq!(cycle_period(&drift, 4), None);
}

/// A walker without angles draws the state variables that vary, labelled at its own section:
/// on slip-walk's mid-stance section the horizontal position and the distance walked are 0.
#[test]
fn spring_mass_walker_draws_its_varying_states_at_mid_stance() {
    let w = ambler::walkers::build("slip-walk", &[]).unwrap();
    let ambler::walkers::AnyWalker::SlipWalk(w) = w else { panic!("slip-walk builds a SlipWalker") };
    let g = find_gaits(&w, Options::default());
    let start =
        g.gaits.iter().find(|g| g.stable).expect("slip-walk's default gait is stable").fixed_point.state;
    let alpha = w.params().get("alpha");
    let opts = DiagramOptions {
        param: "alpha".into(),
        values: vec![alpha, alpha + 0.002],
        transient: 20,
        keep: 4,
        integrator: Options::default(),
    };
    let cols = bifurcation_diagram(&w, &start, &opts).unwrap();
    let figs = ambler::plots::diagram_figures(&w, "alpha", &cols);
    let names: Vec<&str> = figs.iter().map(|(n, _)| n.as_str()).collect();
    assert!(!names.is_empty() && !names.contains(&"diagram-x") && !names.contains(&"diagram-s"), "{names:?}");
    assert!(names.contains(&"diagram-y"), "{names:?}");
    for (_, f) in &figs {
        assert!(f.y_label.ends_with("just after mid-stance"), "{}", f.y_label);
        assert_eq!(f.x_label, "alpha [rad]");
    }
}

/// A diagram walked in parts, each from the state the part before it ended in, is the whole
/// diagram exactly: the values are a chain, and the parts only cut it.
#[test]
fn parts_walked_in_turn_are_the_whole_diagram() {
    use ambler::gait::diagram_part;
    let w = SimplestWalker::with_slope(0.009).unwrap();
    let values = vec![0.014, 0.016, 0.0178, 0.0185, 0.0189, 0.0192, 0.0195];
    let w0 = w.with_param("slope", values[0]).unwrap();
    let g = find_gaits(&w0, Options::default());
    let start = g.gaits.iter().find(|g| g.stable).unwrap().fixed_point.state;
    let opts = DiagramOptions {
        param: "slope".into(),
        values: values.clone(),
        transient: 60,
        keep: 8,
        integrator: Options::default(),
    };
    let whole = bifurcation_diagram(&w, &start, &opts).unwrap();
    // the diagram has values that walk on a cycle and values that fall, on both sides of the cuts
    assert!(whole.iter().any(|c| c.failure.is_some()) && whole.iter().any(|c| c.period.is_some()));
    for cuts in [vec![3], vec![1, 2, 5], vec![1, 2, 3, 4, 5, 6]] {
        let mut at = start;
        let mut cols = Vec::new();
        let mut lo = 0;
        for hi in cuts.iter().copied().chain([values.len()]) {
            let (part, next) = diagram_part(&w, &at, &opts, &values[lo..hi]).unwrap();
            cols.extend(part);
            at = next;
            lo = hi;
        }
        assert_eq!(cols.len(), whole.len());
        for (a, b) in cols.iter().zip(&whole) {
            assert_eq!(
                (a.value, &a.kept, &a.failure, a.period),
                (b.value, &b.kept, &b.failure, b.period),
                "cuts {cuts:?}"
            );
        }
    }
}
