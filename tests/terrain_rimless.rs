//! Rough terrain on the rimless wheel, whose stride map is closed form (McGeer 1990, Sec. 2;
//! Coleman, Chatterjee & Ruina 1997): the Monte Carlo walk and the Markov chain of Byl &
//! Tedrake (2009) against an independent derivation of the same walk.
//!
//! Closed form. Let `alpha = pi / n`, `phi = theta - gamma` the stance spoke's angle from the
//! vertical (positive behind), `w` the roll rate, energy `w^2 / 2 + cos(phi)` per unit of
//! `M g l`. A step on ground of slope `g_next` starts just after a strike on ground of slope
//! `g_prev` with the stance spoke at `phi = alpha - g_prev`; it stalls unless
//! `w^2 > 2 (1 - cos(alpha - g_prev))` (it must vault over the vertical), and it strikes at
//! `phi = -(alpha + g_next)`, where angular momentum about the new contact is kept:
//!   w_next = cos(2 alpha) sqrt(w^2 + 2 cos(alpha - g_prev) - 2 cos(alpha + g_next)).
//! On the section where the stance spoke is vertical the map is one-dimensional in the roll
//! rate `v` there, and one slope `g` acts per step:
//!   v_next^2 = cos^2(2 alpha) (v^2 + 2 - 2 cos(alpha + g)) - 2 + 2 cos(alpha - g),
//! a fall when it is not positive. The survival rate per step of the metastable walk is the
//! same on either section, so the 1-D chain on `v` checks the general chain's `lambda_2`.

use ambler::gait::terrain::normal_cdf;
use ambler::gait::{
    Axis, ChainSpec, Passage, PassageSpec, PassageStats, Roughness, Terrain, first_passage, metastable,
    transition_rows,
};
use ambler::num::Options;
use ambler::walkers::{AnyWalker, RimlessWheel, build};

const GAMMA: f64 = 0.1;
const SD: f64 = 0.025;

fn wheel() -> RimlessWheel {
    match build("rimless", &[format!("slope={GAMMA}")]).unwrap() {
        AnyWalker::Rimless(w) => w,
        _ => unreachable!(),
    }
}

fn options() -> Options {
    Options { rtol: 1e-10, atol: 1e-10, ..Options::default() }
}

fn spec(w: &RimlessWheel, walkers: usize, seed: u64) -> PassageSpec<2> {
    PassageSpec {
        start: w.closed_form_fixed_point().unwrap(),
        terrain: Terrain { roughness: Roughness::Normal { sd: SD }, seed },
        max_steps: 100_000,
        walkers,
        batch: 256,
        rel_tol: 0.0,
        min_falls: 10,
        integrator: options(),
    }
}

/// The closed-form walk of walker `j` on the same draws as the integrated one.
fn closed_form_walk(w: &RimlessWheel, s: &PassageSpec<2>, j: usize) -> usize {
    let a = w.alpha;
    let mut roll = -s.start[1];
    let mut g_prev = GAMMA;
    for k in 0..s.max_steps {
        let g_next = GAMMA + s.terrain.slope_change(j as u64, k as u64);
        if roll * roll <= 2.0 * (1.0 - (a - g_prev).cos()) {
            return k + 1;
        }
        roll = (2.0 * a).cos() * (roll * roll + 2.0 * (a - g_prev).cos() - 2.0 * (a + g_next).cos()).sqrt();
        g_prev = g_next;
    }
    s.max_steps
}

#[test]
fn integrated_walks_match_the_closed_form_walker_by_walker() {
    let w = wheel();
    let s = spec(&w, 400, 11);
    let walks = first_passage(&w, &s, None, &[], &|_, _| {}).unwrap();
    let same = walks.iter().enumerate().filter(|(j, p)| p.steps == closed_form_walk(&w, &s, *j)).count();
    // a walk can differ only where a step grazes the stall boundary within the tolerance
    assert!(same >= 398, "{same} of 400 walks agree");
    assert!(walks.iter().all(|p| p.cause.as_deref().is_some_and(|c| c.starts_with("stalled"))));
}

#[test]
fn walks_do_not_depend_on_the_thread_count_or_the_batch() {
    let w = wheel();
    let s = spec(&w, 300, 5);
    let one = first_passage(&w, &s, Some(1), &[], &|_, _| {}).unwrap();
    let two = first_passage(&w, &PassageSpec { batch: 7, ..s.clone() }, Some(2), &[], &|_, _| {}).unwrap();
    assert_eq!(one, two);
    // a resumed run keeps the finished walks and walks the rest the same way
    let mut done: Vec<Option<Passage>> = one.iter().cloned().map(Some).collect();
    for d in done.iter_mut().skip(100) {
        *d = None;
    }
    let resumed = first_passage(&w, &s, Some(2), &done, &|_, _| {}).unwrap();
    assert_eq!(one, resumed);
}

#[test]
fn early_stopping_ends_on_a_batch_with_a_tight_interval() {
    let w = wheel();
    let s = PassageSpec { walkers: 100_000, batch: 200, rel_tol: 0.1, ..spec(&w, 0, 3) };
    let walks = first_passage(&w, &s, None, &[], &|_, _| {}).unwrap();
    let stats = PassageStats::of(&walks);
    assert!(walks.len() < 100_000 && walks.len() % 200 == 0, "{}", walks.len());
    assert!(stats.relative_half_width() <= 0.1);
    let shorter = PassageStats::of(&walks[..walks.len() - 200]);
    assert!(shorter.relative_half_width() > 0.1);
}

/// `lambda_2` of the 1-D chain on the roll rate `v` at the vertical section: `cells` grid
/// points on `[0, v_max]`, the normal integrated on `bins` equal bins over +-8 sd.
fn vertical_section_lambda(w: &RimlessWheel, cells: usize, bins: usize) -> f64 {
    let a = w.alpha;
    let c2 = (2.0 * a).cos().powi(2);
    let v_max = 1.0;
    let h = v_max / (cells - 1) as f64;
    let width = 16.0 * SD / bins as f64;
    let mut rows: Vec<Vec<(usize, f64)>> = vec![Vec::new(); cells];
    for (i, row) in rows.iter_mut().enumerate() {
        let v = i as f64 * h;
        for b in 0..bins {
            let (lo, hi) = (-8.0 * SD + width * b as f64, -8.0 * SD + width * (b + 1) as f64);
            let p = normal_cdf(hi / SD) - normal_cdf(lo / SD);
            let g = GAMMA + 0.5 * (lo + hi);
            let v2 = c2 * (v * v + 2.0 - 2.0 * (a + g).cos()) - 2.0 + 2.0 * (a - g).cos();
            if v2 <= 0.0 {
                continue;
            }
            let f = (v2.sqrt() / h).min((cells - 1) as f64);
            let j = (f.floor() as usize).min(cells - 2);
            let t = f - j as f64;
            row.push((j, p * (1.0 - t)));
            row.push((j + 1, p * t));
        }
    }
    let mut p = vec![1.0 / cells as f64; cells];
    let mut lambda = 0.0;
    for _ in 0..5_000 {
        let mut next = vec![0.0; cells];
        for (i, row) in rows.iter().enumerate() {
            for &(j, t) in row {
                next[j] += p[i] * t;
            }
        }
        let total: f64 = next.iter().sum();
        let change: f64 = next.iter().zip(&p).map(|(q, v)| (q / total - v).abs()).sum();
        lambda = total;
        p = next.into_iter().map(|q| q / total).collect();
        if change < 1e-13 {
            return lambda;
        }
    }
    panic!("the 1-D chain did not settle: lambda {lambda}");
}

#[test]
fn markov_chain_agrees_with_the_exact_one_dimensional_chain_and_monte_carlo() {
    let w = wheel();
    // the exact chain, fine in both the grid and the terrain: refining changes it little
    let exact = vertical_section_lambda(&w, 800, 800);
    let coarse = vertical_section_lambda(&w, 400, 400);
    let mfpt_exact = 1.0 / (1.0 - exact);
    assert!((1.0 / (1.0 - coarse) / mfpt_exact - 1.0).abs() < 0.01, "{coarse} vs {exact}");

    // the general chain: integrated strides on a (theta, theta_dot) grid, 20 terrain bins
    let a = w.alpha;
    let spec = ChainSpec {
        x: Axis { index: 0, lo: a - 5.0 * SD, hi: a + 5.0 * SD, cells: 41 },
        y: Axis { index: 1, lo: -0.8, hi: -0.2, cells: 121 },
        base: w.closed_form_fixed_point().unwrap(),
        roughness: Roughness::Normal { sd: SD },
        samples: 20,
        span: 5.0,
        bisections: 10,
        integrator: options(),
    };
    let rows = transition_rows(&w, &spec, None, &[], &|_, _| {}).unwrap();
    let start = vec![1.0; rows.len()];
    let m = metastable(&rows, &start, 100_000, 1e-13);
    assert!(m.converged);
    assert!(m.off_grid < 1e-6, "{}", m.off_grid);

    let walks = first_passage(&w, &spec_for_mc(&w), None, &[], &|_, _| {}).unwrap();
    let mc = PassageStats::of(&walks);
    eprintln!(
        "exact MFPT {mfpt_exact}, chain {} (lambda {}), Monte Carlo {} [{}, {}]",
        m.mfpt, m.eigenvalue, mc.mean, mc.ci_low, mc.ci_high
    );
    assert!((m.mfpt / mfpt_exact - 1.0).abs() < 0.05, "chain {} vs exact {mfpt_exact}", m.mfpt);
    // Monte Carlo starts at the gait rather than in the metastable distribution: its mean
    // differs from the MFPT by the transient, a step or two here
    assert!(mc.ci_low - 2.0 < mfpt_exact && mfpt_exact < mc.ci_high + 2.0, "{mc:?} vs {mfpt_exact}");
}

fn spec_for_mc(w: &RimlessWheel) -> PassageSpec<2> {
    PassageSpec { walkers: 4000, ..spec(w, 0, 21) }
}
