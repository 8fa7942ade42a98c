//! Every actuator's work is in the energy balance (issue 11, item 2). The torso walker's PD
//! torque has no closed-form work (its damping makes it depend on the path), so the step
//! integrates its power; a feedback law on the compass gait likewise. The balance
//! `gravity + actuators - impact losses - energy change` must close at every gait of every
//! built-in walker, passive or powered, to integration accuracy.

use ambler::control::{TorqueLaw, Torqued, step_energy};
use ambler::gait::find_gaits;
use ambler::num::Options;
use ambler::real::Real;
use ambler::walkers::{CompassGait, FILE_MODELS, MODELS, Walker, build};
use ambler::with_walker;

/// Relative closure of the balance, against the largest flow in it.
fn closure<W: Walker<N>, const N: usize>(w: &W, label: &str) -> usize {
    let search = find_gaits(w, Options::default());
    for g in &search.gaits {
        let fp = &g.fixed_point;
        let e = step_energy(w, &fp.state, &fp.stride);
        let flows = [e.gravity_work, e.swing_work, e.impulse_work, e.collision_loss, e.switch_loss];
        let mut scale = flows.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if w.conservative() {
            // a runner on springs: nothing flows, and the balance closes against its energy
            scale = w.energy(0, &fp.state).abs();
            assert!(flows.iter().all(|v| v.abs() < 1e-6 * scale), "{label} {}: {e:?}", g.name);
        }
        assert!(scale > 0.0, "{label} {}: no energy flows at all: {e:?}", g.name);
        assert!(e.imbalance.abs() < 1e-7 * scale, "{label} {}: imbalance {e:?}", g.name);
        // at a fixed point the energy change vanishes, so what goes in comes out
        let work_in = e.gravity_work + e.swing_work + e.impulse_work;
        let out = e.collision_loss + e.switch_loss;
        assert!((work_in - out).abs() < 1e-7 * scale, "{label} {}: in {work_in}, out {out}", g.name);
    }
    search.gaits.len()
}

#[test]
fn the_balance_closes_for_every_built_in_walker_at_its_defaults() {
    let names = MODELS.iter().map(|m| m.name).chain(FILE_MODELS.iter().map(|(n, _)| *n));
    let mut checked = 0;
    for name in names {
        let any = build(name, &[]).unwrap();
        checked += with_walker!(&any, w => closure(w, name));
    }
    assert!(checked >= 20, "only {checked} gaits checked");
}

#[test]
fn the_balance_closes_for_the_powered_variants() {
    for (name, set) in [
        ("compass", &["hip_torque=0.2"][..]),
        ("simplest", &["pump=0.02", "slope=-0.01"][..]),
        ("roundfoot-level", &[][..]),
    ] {
        let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
        let any = build(name, &set).unwrap();
        let label = format!("{name} {set:?}");
        let n = with_walker!(&any, w => closure(w, &label));
        assert!(n > 0, "{label}: no gait");
    }
}

/// The torso's PD work is what it was missing: its cost of transport was 0.0170 against
/// gravity's sin(slope) = 0.0200 with no actuator line (issue 11, item 2).
#[test]
fn the_torso_pd_work_makes_up_the_difference_to_gravity() {
    let any = build("torso", &[]).unwrap();
    with_walker!(&any, w => {
        let search = find_gaits(w, Options::default());
        assert!(!search.gaits.is_empty());
        for g in &search.gaits {
            let fp = &g.fixed_point;
            let e = step_energy(w, &fp.state, &fp.stride);
            assert!(fp.stride.actuator_work.is_some(), "the torso's power is integrated");
            assert!(e.swing_work.abs() > 1e-3 * e.gravity_work, "{e:?}");
            let per = |v: f64| v / (w.weight() * e.step_length);
            assert!((per(e.gravity_work) - w.slope().sin()).abs() < 1e-12);
            assert!((per(e.gravity_work + e.swing_work) - e.cost_of_transport).abs() < 1e-7, "{e:?}");
        }
    });
}

/// A dissipative feedback law, `u = -c (w_st, w_sw)`, whose work has no closed form: its
/// integrated power is negative and the balance still closes.
#[derive(Clone, Debug)]
struct LegDamper(f64);

impl TorqueLaw for LegDamper {
    fn forces<D: Real>(&self, _w: &CompassGait, x: &[D; 4]) -> [D; 2] {
        [x[2] * -self.0, (x[3] - x[2]) * -self.0]
    }
}

#[test]
fn a_dissipative_law_closes_the_balance_with_negative_work() {
    let w = Torqued { base: CompassGait::goswami(4f64.to_radians()).unwrap(), law: LegDamper(0.3) };
    let search = find_gaits(&w, Options::default());
    assert!(!search.gaits.is_empty(), "{:?}", search.failures);
    for g in &search.gaits {
        let e = step_energy(&w, &g.fixed_point.state, &g.fixed_point.stride);
        assert!(e.swing_work < 0.0, "{e:?}");
        assert!(e.imbalance.abs() < 1e-7 * e.gravity_work, "{e:?}");
    }
}
