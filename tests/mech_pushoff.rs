//! The file walkers' toe-off push-off (`[pushoff]`, `src/mech/pushoff.rs`): zero is the passive
//! walker bit for bit; on the compass file it is the closed-form compass gait's push-off
//! (`walkers/compass_pushoff.rs`); level-ground gaits with the work in equal to the collision
//! loss; the exact stride Jacobian against finite differences; bad input.

#[path = "support/built.rs"]
mod built;
#[path = "support/jacobian.rs"]
mod jacobian;
use ambler::control::step_energy;
use ambler::gait::find_gaits;
use ambler::hybrid::HybridModel;
use ambler::mech;
use ambler::num::Options;
use ambler::real::jacobian;
use ambler::walkers::{Walker, WalkerFile, build};
use built::{compass, sets, walker4, walker6};
use jacobian::assert_jacobian_matches_fd;

/// Pre-impact-like states: stance leg behind, swing leg ahead, both rates forward.
fn states<const N: usize>(count: usize) -> Vec<[f64; N]> {
    let mut out = Vec::new();
    let mut s = 0.271_828_182_8f64;
    let mut next = || {
        s = (s * 9301.0 + 0.49297).fract();
        s
    };
    for _ in 0..count {
        let mut x = [0.0; N];
        let n = N / 2;
        x[0] = 0.1 + 0.3 * next();
        x[1] = -0.1 - 0.3 * next();
        let swing = x[1];
        for v in &mut x[2..n] {
            *v = swing + 0.1 * (next() - 0.5);
        }
        for v in &mut x[n..] {
            *v = 0.2 + 1.2 * next();
        }
        out.push(x);
    }
    out
}

fn tight() -> Options {
    Options { rtol: 1e-12, atol: 1e-12, ..Options::default() }
}

#[test]
fn zero_pushoff_is_the_passive_walker_bit_for_bit() {
    // the table is there but P = 0: no push-off at all, whatever its angle
    let zero = ["pushoff=0", "pushoff_angle=0.3"];
    for name in ["compass-file", "roundfoot", "mcgeer-arc"] {
        let (a, b) = (walker4(name, &[]), walker4(name, &zero));
        assert!(b.pushoff.is_none());
        for x in states::<4>(20) {
            let (p, q) = (a.reset(0, 0, &x), b.reset(0, 0, &x));
            assert_eq!(p.map(f64::to_bits), q.map(f64::to_bits), "{name}");
            assert_eq!(q.map(f64::to_bits), mech::heel_strike(&b.model, 0, &x).0.map(f64::to_bits));
            assert_eq!(b.impulse_work(&x), 0.0);
            assert_eq!(b.impact_admissible(&x), None);
            assert_eq!(b.impact_columns().len(), 3);
        }
    }
    for name in ["chen-kneed", "mcgeer-kneed"] {
        let (a, b) = (walker6(name, &[]), walker6(name, &zero));
        for x in states::<6>(20) {
            let (p, q) = (a.reset(1, 0, &x), b.reset(1, 0, &x));
            assert_eq!(p.map(f64::to_bits), q.map(f64::to_bits), "{name}");
        }
    }
    // and the gaits: Chen's, as before (docs/walker-files.md)
    let (a, b) = (
        find_gaits(&walker6("chen-kneed", &[]), tight()),
        find_gaits(&walker6("chen-kneed", &zero), tight()),
    );
    assert_eq!(a.gaits.len(), b.gaits.len());
    for (ga, gb) in a.gaits.iter().zip(&b.gaits) {
        assert_eq!(ga.fixed_point.state.map(f64::to_bits), gb.fixed_point.state.map(f64::to_bits));
    }
}

#[test]
fn compass_file_pushoff_is_the_closed_form_map_and_work() {
    // closed form: Pi = P (sin(th1 + beta), cos(th1 + beta), 0, 0) on the floating base, pushed
    // then projected; file: (J_h T)^T P d in one projection, with d from the contact to the
    // hip turned by beta (the same direction for point feet, mech/pushoff.rs)
    for (p, beta) in [("0.7", "0"), ("0.7", "0.25"), ("2", "-0.3"), ("0.05", "1.2")] {
        let set = [&format!("pushoff={p}")[..], &format!("pushoff_angle={beta}")[..], "slope=0.02"];
        let (file, closed) = (walker4("compass-file", &set), compass(&set));
        for x in states::<4>(30) {
            let (a, b) = (closed.reset(0, 0, &x), file.reset(0, 0, &x));
            for i in 0..4 {
                assert!(
                    (a[i] - b[i]).abs() < 1e-12 * (1.0 + a[i].abs()),
                    "P {p} beta {beta}: {a:?} vs {b:?}"
                );
            }
            let (wa, wb) = (closed.impulse_work(&x), file.impulse_work(&x));
            assert!((wa - wb).abs() < 1e-12 * (1.0 + wa.abs()), "work {wa} vs {wb}");
            // the push-off's normal impulse, the closed form's second impact column
            let (ca, cb) = (closed.impact_values(0, &x), file.impact_values(0, &x));
            assert!((ca[1] - cb[3]).abs() < 1e-12, "push-off normal {} vs {}", ca[1], cb[3]);
            // and its heel-strike normal impulse, the first
            assert!((ca[0] - cb[1]).abs() < 1e-10, "heel-strike normal {} vs {}", ca[0], cb[1]);
            assert_eq!(closed.impact_admissible(&x), file.impact_admissible(&x));
        }
    }
}

#[test]
fn compass_file_level_ground_gaits_equal_the_closed_form() {
    // ambler cycle compass-file --set slope=0 --set pushoff=0.5: theta_st = -0.0696683015,
    // period 0.6859830072 s, as `ambler cycle compass` with the same settings
    for set in
        [["slope=0", "pushoff=0.5", "pushoff_angle=0"], ["slope=0", "pushoff=0.5", "pushoff_angle=0.2"]]
    {
        let (file, closed) = (walker4("compass-file", &set), compass(&set));
        let (a, b) = (find_gaits(&closed, tight()), find_gaits(&file, tight()));
        assert!(!a.gaits.is_empty(), "{set:?}: {:?}", a.failures);
        assert_eq!(a.gaits.len(), b.gaits.len(), "{set:?}");
        for (ga, gb) in a.gaits.iter().zip(&b.gaits) {
            for i in 0..4 {
                let (p, q) = (ga.fixed_point.state[i], gb.fixed_point.state[i]);
                assert!((p - q).abs() < 1e-10, "{set:?} state {i}: {p} vs {q}");
            }
            assert!((ga.period - gb.period).abs() < 1e-10);
            assert!((ga.collision_loss - gb.collision_loss).abs() < 1e-10);
        }
    }
    let b = find_gaits(&walker4("compass-file", &["slope=0", "pushoff=0.5"]), tight());
    assert!((b.gaits[0].fixed_point.state[0] + 0.069_668_301_5).abs() < 1e-9);
    assert!((b.gaits[0].period - 0.685_983_007_2).abs() < 1e-9);
}

#[test]
fn round_feet_on_level_ground_work_in_equals_collision_loss() {
    // ambler cycle roundfoot --set slope=0 --set pushoff=0.1: two gaits, the long one stable,
    // collision loss 0.0025728814 and 0.0025873566 M g l per step (docs/powered-walking.md)
    let w = walker4("roundfoot", &["slope=0", "pushoff=0.1"]);
    let g = find_gaits(&w, tight());
    assert_eq!(g.gaits.len(), 2, "{:?}", g.failures);
    assert!(!g.gaits[0].stable && g.gaits[1].stable);
    for (gait, loss) in g.gaits.iter().zip([0.002_572_881_4, 0.002_587_356_6]) {
        let e = step_energy(&w, &gait.fixed_point.state, &gait.fixed_point.stride);
        assert_eq!(e.gravity_work, 0.0);
        assert!(e.impulse_work > 0.0);
        assert!((e.impulse_work - e.collision_loss).abs() < 1e-9, "{e:?}");
        assert!(e.imbalance.abs() < 1e-9, "{e:?}");
        assert!((e.collision_loss - loss).abs() < 1e-9, "{}", e.collision_loss);
        assert_eq!(w.impact_admissible(&gait.fixed_point.stride.pre), Some(true));
    }
}

#[test]
fn work_is_linear_then_quadratic_in_the_impulse() {
    // W = P d . v_h- + P^2 A (mech/pushoff.rs): the linear term from the hip's velocity,
    // computed here independently from the walker's mass points by dual numbers
    let slope = 0.03;
    for beta in [0.0f64, 0.3] {
        let at = |p: f64| {
            walker4(
                "roundfoot",
                &[&format!("pushoff={p}")[..], &format!("pushoff_angle={beta}")[..], "slope=0.03"],
            )
        };
        let (w1, w2) = (at(0.1), at(0.2));
        let hip = w1.model.bodies.iter().position(|b| b.name == "hip").unwrap();
        let r = w1.model.radius;
        for x in states::<4>(10) {
            let (pos, jac) = jacobian(|y| w1.mass_points(y)[hip].1, &x);
            let v = [jac[0][0] * x[2] + jac[0][1] * x[3], jac[1][0] * x[2] + jac[1][1] * x[3]];
            // contact point on the slope line through the origin, R (th_st - slope) along it
            let roll = r * (x[0] - slope);
            let contact = [roll * slope.cos(), -roll * slope.sin()];
            let h = [pos[0] - contact[0], pos[1] - contact[1]];
            let len = h[0].hypot(h[1]);
            let e = [h[0] / len, h[1] / len];
            let d = [e[0] * beta.cos() + e[1] * beta.sin(), e[1] * beta.cos() - e[0] * beta.sin()];
            let b = d[0] * v[0] + d[1] * v[1];
            let (e1, e2) = (w1.impulse_work(&x), w2.impulse_work(&x));
            // e1 = 0.1 b + 0.01 a, e2 = 0.2 b + 0.04 a
            let a = (e2 - 2.0 * e1) / 0.02;
            assert!((e1 - 0.1 * b - 0.01 * a).abs() < 1e-14, "beta {beta}: {e1} {e2} {b}");
            assert!(((2.0 * e1 - 0.5 * e2) / 0.1 - b).abs() < 1e-12, "linear term {b}");
            assert!(a > 0.0);
        }
    }
}

#[test]
fn the_exact_jacobian_includes_the_pushoff() {
    // the reset alone, dual numbers against central differences
    let w = walker4("roundfoot", &["pushoff=0.1", "pushoff_angle=0.3"]);
    for x in states::<4>(10) {
        let (y, jd) = jacobian(|y| w.reset(0, 0, y), &x);
        let y0 = w.reset(0, 0, &x);
        assert!((0..4).all(|i| (y[i] - y0[i]).abs() < 1e-14 * (1.0 + y0[i].abs())), "{y:?} vs {y0:?}");
        for j in 0..4 {
            let (mut xp, mut xm) = (x, x);
            xp[j] += 1e-6;
            xm[j] -= 1e-6;
            let (p, m) = (w.reset(0, 0, &xp), w.reset(0, 0, &xm));
            for i in 0..4 {
                let fd = (p[i] - m[i]) / 2e-6;
                assert!((jd[i][j] - fd).abs() < 1e-7 * (1.0 + fd.abs()), "({i},{j}) {} vs {fd}", jd[i][j]);
            }
        }
    }
    // the whole stride, at gaits: rolling feet on level ground, and a kneed walker
    let r = walker4("roundfoot", &["slope=0", "pushoff=0.1", "pushoff_angle=0.2"]);
    let g = find_gaits(&r, Options::default());
    assert!(!g.gaits.is_empty(), "{:?}", g.failures);
    for gait in &g.gaits {
        assert_jacobian_matches_fd(&r, &gait.fixed_point.state, 1e-11, 1e-6);
    }
    let k = walker6("chen-kneed", &["pushoff=0.02"]);
    let g = find_gaits(&k, Options::default());
    assert_eq!(g.gaits.len(), 2, "{:?}", g.failures);
    for gait in &g.gaits {
        assert_jacobian_matches_fd(&k, &gait.fixed_point.state, 1e-11, 1e-5);
    }
}

#[test]
fn bad_pushoff_is_a_clear_error() {
    let e = build("roundfoot", &sets(&["pushoff=-0.1"])).err().unwrap().to_string();
    assert!(e.contains("'pushoff' = -0.1") && e.contains("[0, inf)"), "{e}");
    // a [pushoff] whose impulse evaluates negative, or whose angle is off the leg's half-plane
    let base =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/models/roundfoot.toml")).unwrap();
    let bad = base.replace("impulse = \"pushoff\"", "impulse = \"pushoff - 0.5\"");
    let e = WalkerFile::parse("bad.toml", &bad).err().unwrap().to_string();
    assert!(e.contains("pushoff.impulse") && e.contains("-0.5") && e.contains(">= 0"), "{e}");
    let bad = base.replace("angle = \"pushoff_angle\"", "angle = \"pushoff_angle + 2\"");
    let e = WalkerFile::parse("bad.toml", &bad).err().unwrap().to_string();
    assert!(e.contains("pushoff.angle") && e.contains("(-pi/2, pi/2)"), "{e}");
    let bad = base.replace("impulse = \"pushoff\"", "impulse = \"pushof\"");
    let e = WalkerFile::parse("bad.toml", &bad).err().unwrap().to_string();
    assert!(e.contains("pushoff.impulse"), "{e}");
    let bad = base.replace("angle = \"pushoff_angle\"", "angel = 0.1");
    assert!(WalkerFile::parse("bad.toml", &bad).is_err());
}
