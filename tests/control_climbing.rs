//! Issue 6, part 3: climbing by toe-off impulse. McGeer 1991 (Sec. 4), the
//! "projector argument": a film of the passive walker going down slope gamma, run backwards
//! and mirrored, shows a walker pumping itself up slope gamma by a toe-off impulse at each
//! step, the mirror image of the heel-strike impulse, with nothing lost at heel strike. For the
//! hip mass of the simplest walker the mirror of the passive transition is Kuo's push-off
//! `P = v- sin(2 alpha)`, which leaves the velocity perpendicular to the new stance leg. The
//! reversal is not exact for the whole walker: the simplest walker's swing leg always starts
//! a step with its foot at rest (Garcia's reset), while the reversed film's swing leg starts
//! with the passive swing's final rate; so the climbing gait is near, not equal to, the film.

use ambler::control::step_energy;
use ambler::gait::{NewtonOptions, StrideMap, find_gaits, fixed_point};
use ambler::num::Options;
use ambler::walkers::{SimplestWalker, Walker};

#[test]
fn pushoff_from_the_projector_argument_climbs_with_almost_no_collision_loss() {
    let gamma = 0.009;
    let passive = SimplestWalker::with_slope(gamma).unwrap();
    let s = find_gaits(&passive, Options::default());
    assert_eq!(s.gaits.len(), 2);
    for g in &s.gaits {
        let pre = g.fixed_point.stride.pre;
        let (alpha, v_minus) = (-pre[0], -pre[1]);
        let p = v_minus * (2.0 * alpha).sin();
        let climber = SimplestWalker::with_slope(-gamma).unwrap().with_param("pushoff", p).unwrap();
        // the film run backwards starts where the passive step ended, mirrored
        let x0 = SimplestWalker::on_section(alpha, -v_minus);
        let mut map = StrideMap::new(&climber, Options::default());
        let fp = fixed_point(&mut map, &x0, &NewtonOptions::default()).unwrap();
        // near the film's start (the hip's angle to 1e-3, its rate to 2%)
        assert!((fp.state[0] - alpha).abs() < 1e-3, "{}: {:?}", g.name, fp.state);
        assert!((fp.state[1] + v_minus).abs() < 0.02 * v_minus);
        // energy, exact at the fixed point: push-off work = climbing work + collision loss
        let e = step_energy(&climber, &fp.state, &fp.stride);
        assert!(e.gravity_work < 0.0);
        assert!((e.impulse_work + e.gravity_work - e.collision_loss).abs() < 1e-11, "{e:?}");
        assert!(e.imbalance.abs() < 1e-11);
        // and the heel strike takes almost nothing (measured: 0.03% of the push-off work
        // for the short-period gait), as the projector argument says
        assert!(e.collision_loss >= 0.0 && e.collision_loss < 1e-3 * e.impulse_work, "{e:?}");
        // the passive walker's collision loss is what the climber puts in, to within that
        assert!((e.impulse_work - g.collision_loss).abs() < 2e-3 * g.collision_loss);
    }
}
