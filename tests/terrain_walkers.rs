//! Rough terrain on the compass gait (Goswami, Thuilot & Espiau 1998) and a kneed walker
//! (Chen 2007, `chen-kneed`): the Markov chain of Byl & Tedrake (2009) against Monte Carlo,
//! and the mean steps to failure growing as the terrain gets smoother (Byl & Tedrake 2009,
//! Figs. 6 and 10).

use ambler::gait::{
    Axis, ChainSpec, PassageSpec, PassageStats, Roughness, Terrain, find_gaits, first_passage, metastable,
    transition_rows,
};
use ambler::num::Options;
use ambler::walkers::{AnyWalker, CompassGait, Walker, build};

fn compass() -> CompassGait {
    match build("compass", &[]).unwrap() {
        AnyWalker::Compass(w) => w,
        _ => unreachable!(),
    }
}

fn stable_gait<W: Walker<N>, const N: usize>(w: &W) -> [f64; N] {
    find_gaits(w, Options::default())
        .gaits
        .into_iter()
        .find(|g| g.stable)
        .expect("a stable gait")
        .fixed_point
        .state
}

fn monte_carlo<W: Walker<N>, const N: usize>(
    w: &W,
    sd: f64,
    walkers: usize,
    max_steps: usize,
) -> PassageStats {
    let spec = PassageSpec {
        start: stable_gait(w),
        terrain: Terrain { roughness: Roughness::Normal { sd }, seed: 2 },
        max_steps,
        walkers,
        batch: 100,
        rel_tol: 0.0,
        min_falls: 10,
        integrator: Options::default(),
    };
    PassageStats::of(&first_passage(w, &spec, None, &[], &|_, _| {}).unwrap())
}

fn compass_chain(w: &CompassGait, sd: f64) -> f64 {
    let spec = ChainSpec {
        x: Axis { index: 0, lo: -0.34, hi: -0.10, cells: 40 },
        y: Axis { index: 2, lo: 0.5, hi: 1.7, cells: 40 },
        base: stable_gait(w),
        roughness: Roughness::Normal { sd },
        samples: 20,
        span: 5.0,
        bisections: 8,
        integrator: Options::default(),
    };
    let rows = transition_rows(w, &spec, None, &[], &|_, _| {}).unwrap();
    let m = metastable(&rows, &vec![1.0; rows.len()], 100_000, 1e-12);
    // rougher ground spreads the walk beyond the grid's edges a little
    assert!(
        m.converged && m.off_grid < 0.05,
        "sd {sd}: off the grid {}, converged {}",
        m.off_grid,
        m.converged
    );
    m.mfpt
}

#[test]
fn compass_gait_chain_agrees_with_monte_carlo() {
    let w = compass();
    let chain = compass_chain(&w, 0.006);
    let mc = monte_carlo(&w, 0.006, 600, 10_000);
    eprintln!("compass sd 0.006: chain {chain}, Monte Carlo {mc:?}");
    assert_eq!(mc.censored, 0);
    assert!(mc.causes.keys().all(|c| c.contains("hip hit the ground")), "{:?}", mc.causes);
    // The chain's grid is the (theta_st, theta_st_dot) slice: the swing leg's angle and rate
    // come from the gait and the impact relation, so the chain is the slice's approximation
    // of the 4-D walk; it stays within 30% of Monte Carlo here.
    assert!((chain / mc.mean - 1.0).abs() < 0.3, "chain {chain} vs Monte Carlo {}", mc.mean);
}

#[test]
fn compass_gait_mfpt_grows_as_the_terrain_gets_smoother() {
    let w = compass();
    let m: Vec<f64> = [0.004, 0.007, 0.01].iter().map(|&sd| compass_chain(&w, sd)).collect();
    eprintln!("compass chain MFPT at sd 0.004, 0.007, 0.01: {m:?}");
    assert!(m[0] > 2.0 * m[1] && m[1] > m[2], "{m:?}");
}

#[test]
fn kneed_walker_falls_sooner_on_rougher_ground() {
    let w = match build("chen-kneed", &[]).unwrap() {
        AnyWalker::Mech6(w) => w,
        _ => unreachable!(),
    };
    // the same seed draws the same quantiles, scaled: common random numbers
    let smooth = monte_carlo(&w, 0.008, 40, 3000);
    let rough = monte_carlo(&w, 0.016, 40, 3000);
    eprintln!("chen-kneed: sd 0.008 {smooth:?}; sd 0.016 {rough:?}");
    assert!(smooth.mean > 2.0 * rough.mean, "{} vs {}", smooth.mean, rough.mean);
    assert!(rough.causes.values().sum::<usize>() == rough.falls && rough.falls > 30);
}
