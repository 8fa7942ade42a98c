//! A walker with actuators keeps every method of the walker without them.
//!
//! `Actuated` forwards each method of `HybridModel` and `Walker` by name. The first test reads
//! the two trait definitions from the source and fails when `Actuated`'s impls do not define a
//! method of the trait (a defaulted method left out would silently answer with the default).
//! The same holds for the two input ports (`ForceInput`, `ImpulseInput`). The others check that a driven
//! compass gait with a push-off keeps its validity check, its impact columns and its completion
//! on the section, and that the impulse actuators (push-off, kick) compose on any walker with
//! the port.

use ambler::control::{
    Actuated, Actuator, KickImpulse, PushoffImpulse, PushoffSize, TorqueLaw, Torqued, step_energy,
};
use ambler::gait::find_gaits;
use ambler::hybrid::HybridModel;
use ambler::num::Options;
use ambler::real::{Real, c};
use ambler::walkers::{CompassGait, ImpulseInput, Impulses, SimplestWalker, Walker};

fn source(path: &str) -> String {
    std::fs::read_to_string(format!("{}/{path}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

/// The text of the `{ ... }` block that follows the first occurrence of `head` in `text`.
fn block<'a>(text: &'a str, head: &str) -> &'a str {
    let at = text.find(head).unwrap_or_else(|| panic!("no '{head}'"));
    let open = at + text[at..].find('{').unwrap();
    let mut depth = 0;
    for (i, ch) in text[open..].char_indices() {
        match ch {
            '{' => depth += 1,
            '}' => {
                depth -= 1;
                if depth == 0 {
                    return &text[open + 1..open + i];
                }
            }
            _ => {}
        }
    }
    panic!("unclosed block after '{head}'")
}

/// Names of the functions declared at the top level of a trait or impl body.
fn fn_names(body: &str) -> Vec<String> {
    let mut names = Vec::new();
    let mut depth = 0;
    for line in body.lines() {
        let t = line.trim_start();
        if depth == 0
            && let Some(rest) = t.strip_prefix("fn ")
        {
            let name: String = rest.chars().take_while(|ch| ch.is_alphanumeric() || *ch == '_').collect();
            names.push(name);
        }
        let code = t.split("//").next().unwrap();
        depth += code.matches('{').count() as i32 - code.matches('}').count() as i32;
    }
    names
}

fn missing(trait_file: &str, trait_head: &str, impl_head: &str) -> Vec<String> {
    let declared = fn_names(block(&source(trait_file), trait_head));
    assert!(declared.len() > 5, "{trait_head}: found only {declared:?}");
    let forwarded = fn_names(block(&source("src/control/actuated.rs"), impl_head));
    declared.into_iter().filter(|m| !forwarded.contains(m)).collect()
}

#[test]
fn actuated_forwards_every_method_of_both_traits() {
    let hybrid = missing(
        "src/hybrid/model.rs",
        "pub trait HybridModel<const N: usize>",
        "HybridModel<N> for Actuated<W, A>",
    );
    assert!(hybrid.is_empty(), "Actuated does not forward HybridModel::{hybrid:?}");
    let walker =
        missing("src/walkers/walker.rs", "pub trait Walker<const N: usize>", "Walker<N> for Actuated<W, A>");
    assert!(walker.is_empty(), "Actuated does not forward Walker::{walker:?}");
    let impulse = missing(
        "src/walkers/input.rs",
        "pub trait ImpulseInput<const N: usize>",
        "ImpulseInput<N> for Actuated<W, A>",
    );
    assert!(impulse.is_empty(), "Actuated does not forward ImpulseInput::{impulse:?}");
    let force = missing(
        "src/walkers/input.rs",
        "pub trait ForceInput<const N: usize>",
        "ForceInput<N> for Actuated<W, A>",
    );
    assert!(force.is_empty(), "Actuated does not forward ForceInput::{force:?}");
}

#[test]
fn the_scanner_sees_a_missing_method() {
    // the check itself can fail: a body without one of the trait's methods is reported
    let body = "fn name(&self) -> &'static str {\n    self.base.name()\n}\n";
    assert_eq!(fn_names(body), vec!["name".to_string()]);
    let declared = fn_names(block(&source("src/walkers/walker.rs"), "pub trait Walker<const N: usize>"));
    assert!(declared.iter().any(|m| m == "impact_admissible") && declared.iter().any(|m| m == "name"));
    assert!(declared.iter().filter(|m| !fn_names(body).contains(m)).count() == declared.len() - 1);
}

/// A hip spring `tau = -k (theta_sw - theta_st)`.
#[derive(Clone, Debug)]
struct HipSpring(f64);

impl TorqueLaw for HipSpring {
    fn forces<D: Real>(&self, _w: &CompassGait, x: &[D; 4]) -> [D; 2] {
        let tau = (x[1] - x[0]) * self.0;
        [-tau, tau]
    }
}

#[test]
fn a_driven_compass_gait_with_pushoff_keeps_its_checks() {
    let base = CompassGait::goswami(0.0).unwrap().with_param("pushoff", 2.0).unwrap();
    let driven: Torqued<HipSpring> = Actuated { base: base.clone(), law: HipSpring(1.5) };
    let pre = [0.2, -0.2, -1.1, -0.4];
    assert!(base.impact_admissible(&pre).is_some());
    assert_eq!(driven.impact_admissible(&pre), base.impact_admissible(&pre));
    assert_eq!(driven.impact_columns(), base.impact_columns());
    assert_eq!(driven.impact_columns().len(), 3);
    assert_eq!(driven.impact_values(0, &pre), base.impact_values(0, &pre));
    assert_eq!(driven.impulse_work(&pre), base.impulse_work(&pre));
    let (mut a, mut b) = ([0.15, 0.0, 1.0, 0.5], [0.15, 0.0, 1.0, 0.5]);
    driven.complete_on_section(&mut a, &[true, false, true, true]);
    base.complete_on_section(&mut b, &[true, false, true, true]);
    assert_eq!(a, b);
    assert_eq!(a[1], -0.15);
    assert_eq!(driven.guard_same_as(0, 1), base.guard_same_as(0, 1));
    let r: [f64; 4] = driven.reset(0, 0, &pre);
    assert_eq!(r, base.reset(0, 0, &pre));
    // and a parameter change keeps the law and reaches the base
    let steeper = driven.with_param("slope", 0.01).unwrap();
    assert_eq!(steeper.slope(), 0.01);
    assert_eq!(steeper.law.0, 1.5);
}

#[test]
fn the_field_adds_the_law_to_the_base() {
    let base = CompassGait::goswami(0.02).unwrap();
    let driven = Torqued { base: base.clone(), law: HipSpring(2.0) };
    let x = [0.2, -0.1, -0.9, 0.3];
    let f: [f64; 4] = driven.field(0, &x);
    let tau = (x[1] - x[0]) * 2.0;
    let g: [f64; 4] = base.field_with(&x, [c(-tau), c(tau)]);
    assert_eq!(f, g);
    let p = driven.actuator_power(0, &x).unwrap();
    assert_eq!(p, -tau * x[2] + tau * x[3]);
    assert_eq!(base.actuator_power(0, &x), None);
}

/// The worked example of `docs/architecture.md`: the hip spring as an actuator with a
/// closed-form work.
#[derive(Clone, Debug)]
struct SpringActuator {
    k: f64,
}

impl Actuator<CompassGait, 4> for SpringActuator {
    fn add_forces<D: Real>(&self, _w: &CompassGait, _mode: usize, x: &[D; 4], u: &mut [D]) {
        let tau = (x[1] - x[0]) * self.k;
        u[0] -= tau;
        u[1] += tau;
    }
    fn power(&self, _w: &CompassGait, _mode: usize, _x: &[f64; 4]) -> Option<f64> {
        None
    }
    fn swing_work(&self, _w: &CompassGait, start: &[f64; 4], pre: &[f64; 4]) -> f64 {
        let v = |x: &[f64; 4]| 0.5 * self.k * (x[0] - x[1]).powi(2);
        v(start) - v(pre)
    }
}

#[test]
fn an_actuator_with_a_closed_form_work_equals_the_same_law_integrated() {
    let base = CompassGait::goswami(3f64.to_radians()).unwrap();
    let closed = Actuated { base: base.clone(), law: SpringActuator { k: 2.0 } };
    let integrated = Torqued { base: base.clone(), law: HipSpring(2.0) };
    let (a, b) = (find_gaits(&closed, Options::default()), find_gaits(&integrated, Options::default()));
    assert!(!a.gaits.is_empty() && a.gaits.len() == b.gaits.len(), "{:?}", a.failures);
    for (ga, gb) in a.gaits.iter().zip(&b.gaits) {
        for i in 0..4 {
            assert!((ga.fixed_point.state[i] - gb.fixed_point.state[i]).abs() < 1e-12);
        }
        let (fa, fb) = (&ga.fixed_point, &gb.fixed_point);
        let (ea, eb) =
            (step_energy(&closed, &fa.state, &fa.stride), step_energy(&integrated, &fb.state, &fb.stride));
        // the closed form against the integrated power (to the quadrature's error, about 2e-9
        // here), and both balances close
        assert!((ea.swing_work - eb.swing_work).abs() < 1e-8, "{ea:?} {eb:?}");
        assert!(ea.imbalance.abs() < 1e-7 && eb.imbalance.abs() < 1e-7);
    }
    // two actuators compose: the spring and its opposite are the passive walker
    let cancel =
        Actuated { base: base.clone(), law: (SpringActuator { k: 2.0 }, SpringActuator { k: -2.0 }) };
    let x = [0.2, -0.1, -0.9, 0.3];
    let (f, g): ([f64; 4], [f64; 4]) = (cancel.field(0, &x), base.field(0, &x));
    for i in 0..4 {
        assert!((f[i] - g[i]).abs() < 1e-14);
    }
    assert_eq!(cancel.swing_work(&x, &[0.1, -0.3, 0.0, 0.0]), base.swing_work(&x, &[0.1, -0.3, 0.0, 0.0]));
}

/// The impulse hook: a push-off put on a walker as an actuator is the walker whose parameter
/// names it, bit for bit, on the compass gait and on the simplest walker.
#[test]
fn a_pushoff_actuator_on_a_passive_walker_is_the_parameter() {
    let pre = [0.2, -0.2, -1.1, -0.4];
    let push = PushoffImpulse { size: PushoffSize::Work(0.7), angle: 0.3 };
    let passive = CompassGait::goswami(0.0).unwrap();
    let named = passive.with_param("pushoff_work", 0.7).unwrap().with_param("pushoff_angle", 0.3).unwrap();
    let added = Actuated { base: passive.clone(), law: push };
    let (a, b): ([f64; 4], [f64; 4]) = (added.reset(0, 0, &pre), named.reset(0, 0, &pre));
    assert_eq!(a, b);
    assert_ne!(a, passive.reset(0, 0, &pre));
    assert_eq!(added.impact_admissible(&pre), named.impact_admissible(&pre));
    assert_eq!(added.impact_columns(), named.impact_columns());
    assert_eq!(added.impact_values(0, &pre), named.impact_values(0, &pre));
    assert_eq!(added.impulse_work(&pre), named.impulse_work(&pre));
    assert!((added.impulse_work(&pre) - 0.7).abs() < 1e-14, "{}", added.impulse_work(&pre));
    assert_eq!(passive.impact_admissible(&pre), None);
    // the simplest walker: push-off (Kuo 2002) and kick through the same port
    let pre = [-0.2, -0.21, -0.4, 0.02];
    let garcia = SimplestWalker::with_slope(0.0).unwrap();
    let named = garcia.with_param("pushoff", 0.02).unwrap().with_param("kick", 0.01).unwrap();
    let law =
        (PushoffImpulse { size: PushoffSize::Impulse(0.02), angle: 0.0 }, KickImpulse { impulse: 0.01 });
    let added = Actuated { base: garcia.clone(), law };
    let (a, b): ([f64; 4], [f64; 4]) = (added.reset(0, 0, &pre), named.reset(0, 0, &pre));
    assert_eq!(a, b);
    // Kuo 2002: theta'+ = cos(2 theta-) theta'- + sin(2 theta-) P, less the kick
    let (s2, c2) = (2.0 * pre[0]).sin_cos();
    assert_eq!(a[1], c2 * pre[1] + s2 * 0.02 - 0.01);
    assert_eq!(added.impact_values(0, &pre), named.impact_values(0, &pre));
    assert_eq!(added.impulse_work(&pre), named.impulse_work(&pre));
    assert_eq!(added.impact_admissible(&pre), Some(true));
}

#[test]
fn impulses_reach_the_impact_map_of_a_driven_walker_and_its_jacobian() {
    // impulses given from outside (`reset_with_impulses`) add to the actuators' own
    let w = CompassGait::goswami(0.0).unwrap().with_param("pushoff", 1.0).unwrap();
    let pre = [0.2, -0.2, -1.1, -0.4];
    let mut more = Impulses::none();
    more.before[0] = 0.5;
    more.before[1] = 0.5 * 0.2f64.cos() / 0.2f64.sin();
    let r: [f64; 4] = w.reset_with_impulses(0, 0, &pre, &more);
    assert_ne!(r, w.reset(0, 0, &pre));
    // the dual-number path of the simplest walker's push-off by its work: dP/dtheta' enters
    let s = SimplestWalker::with_slope(0.0).unwrap().with_param("pushoff_work", 1e-3).unwrap();
    let s = s.with_param("pushoff_angle", 0.2).unwrap();
    let pre = [-0.2, -0.21, -0.4, 0.02];
    let (y, jac) = ambler::real::jacobian(|x| s.reset(0, 0, x), &pre);
    let h = 1e-7;
    let (mut p, mut m) = (pre, pre);
    p[1] += h;
    m[1] -= h;
    let (yp, ym): ([f64; 4], [f64; 4]) = (s.reset(0, 0, &p), s.reset(0, 0, &m));
    assert_eq!(y, s.reset(0, 0, &pre));
    assert!((jac[1][1] - (yp[1] - ym[1]) / (2.0 * h)).abs() < 1e-7);
}

#[test]
fn a_kick_on_a_walker_without_a_kick_port_is_refused() {
    let w = CompassGait::goswami(0.0).unwrap();
    assert!(w.kick_impulse().is_none());
    let e = ambler::walkers::build("compass", &["kick=0.1".into()]).unwrap_err().to_string();
    assert!(e.contains("no parameter 'kick'"), "{e}");
}
