//! Design search speed: one evaluation of a design of McGeer's kneed walker (its gait by
//! Newton's method, the multipliers and the knee's locking torque along the step), and the
//! whole ballasting search of docs/design.md (Nelder-Mead over foot offset and shank mass).

use ambler::design::{Constraint, Evaluator, Quantity, Variable, nelder_mead};
use ambler::gait::find_gaits;
use ambler::num::Options;
use ambler::progress::Quiet;
use ambler::walkers::{AnyWalker, build};
use criterion::{Criterion, criterion_group, criterion_main};

fn bench(c: &mut Criterion) {
    let AnyWalker::Mech6(w) = build("mcgeer-kneed", &[]).unwrap() else { unreachable!() };
    let options = Options::default();
    let gait = find_gaits(&w, options).gaits.into_iter().find(|g| g.stable).unwrap();
    let start = (gait.fixed_point.state, gait.name.clone());
    let vars = vec![Variable::parse(&w, "d=0:0.12").unwrap(), Variable::parse(&w, "ms=0.02:0.1").unwrap()];
    let objectives = vec![Quantity::KneeMargin];
    let constraints = vec![Constraint::parse("max-multiplier<0.9").unwrap()];
    let mut g = c.benchmark_group("design");
    g.sample_size(10);
    // The evaluator of the ballasting problem with a budget of `designs`.
    let evaluator = |designs: usize| {
        Evaluator::new(
            &w,
            vars.clone(),
            objectives.clone(),
            constraints.clone(),
            options,
            start.clone(),
            designs,
            &Quiet,
        )
        .unwrap()
    };
    g.bench_function("mcgeer-kneed: one design (gait, multipliers, knee margin)", |b| {
        b.iter(|| evaluator(1).evaluate(&[0.05, 0.05]).feasible)
    });
    g.bench_function("mcgeer-kneed: ballasting search, 150 designs", |b| {
        b.iter(|| {
            let ev = evaluator(150);
            let cost = |e: &ambler::design::Evaluation| ev.cost(e, 0);
            nelder_mead(&ev, &cost, &ev.start(), 150).unwrap();
            ev.count()
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
