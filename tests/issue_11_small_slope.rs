//! At very small slopes the state is small too (issue 11, item 6): on a slope of 1e-6 the
//! simplest walker's `phi_dot` is about 2e-6 at heel strike, so an absolute tolerance of 1e-10
//! that does not scale with it left the long gait's `theta*` wrong by 3e-6 relative. The
//! stride map scales it to the walker's state; the default tolerance now agrees with 1e-13 to 1e-7 relative (it was 3e-6 off).

use ambler::gait::find_gaits;
use ambler::num::Options;
use ambler::walkers::{MODELS, Params, SimplestWalker, Walker};

fn simplest(slope: f64) -> SimplestWalker {
    let base = SimplestWalker::new(Params::defaults("simplest", MODELS[1].specs)).unwrap();
    base.with_param("slope", slope).unwrap()
}

fn theta_star(w: &SimplestWalker, tol: f64) -> Vec<(String, f64)> {
    let options = Options { rtol: tol, atol: tol, ..Options::default() };
    find_gaits(w, options).gaits.iter().map(|g| (g.name.clone(), g.fixed_point.state[0])).collect()
}

#[test]
fn default_tolerance_is_accurate_on_tiny_slopes() {
    for slope in [1e-6, 1e-5, 1e-4] {
        let w = simplest(slope);
        let default = theta_star(&w, Options::default().atol);
        let tight = theta_star(&w, 1e-13);
        assert_eq!(default.len(), 2, "slope {slope}: both gaits");
        for ((name, a), (_, b)) in default.iter().zip(&tight) {
            let rel = (a - b).abs() / b.abs();
            assert!(
                rel < 1e-7,
                "slope {slope}, {name}: theta* {a} at 1e-10 against {b} at 1e-13 ({rel:.1e})"
            );
        }
    }
}
