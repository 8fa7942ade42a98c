//! The seven-link model of seed 001 with spring-damper feet (issue 14, items 5 and 6):
//! invariants without contact, the contact law against the closed-form mass-spring-damper,
//! the stiff-contact limit against the core's constrained dynamics, and the model on the
//! real trial (data/gaitalytics_treadmill_c3d).

#[path = "support/seven_link.rs"]
mod seven_link_tree;

use ambler::human::seven_link::{NQ, SevenLink, SevenLinkBody, SevenLinkError};
use ambler::human::seven_link_fit::fit_feet;
use ambler::human::seven_link_motion::GaitMotion;
use ambler::human::seven_link_sim::{
    Gains, com_arcs, humps, plate_rms_bw, rms_difference, run_prescribed, run_tracked,
};
use ambler::mech::multibody::spatial::{Force, Transform};
use ambler::mech::multibody::{
    Constraint, ContactSphere, Data, GroundContact, Joint, JointKind, Model, SphereContact, compliant_forces,
    constrained_dynamics, energy, forward_dynamics, forward_kinematics, momentum,
};
use ambler::num::{Method, OdeSystem, Options, integrate};
use std::cell::RefCell;
use std::path::PathBuf;
use std::sync::OnceLock;

/// Workspace, body forces and sphere contacts.
type Scratch = (Data<f64>, Vec<Force<f64>>, Vec<SphereContact<f64>>);

/// Forward dynamics (ABA) of a tree with spheres on a ground, no joint torques.
struct Free<'a> {
    model: &'a Model,
    spheres: &'a [ContactSphere],
    ground: GroundContact,
    ws: RefCell<Scratch>,
}

impl<'a> Free<'a> {
    fn new(model: &'a Model, spheres: &'a [ContactSphere], ground: GroundContact) -> Free<'a> {
        let ws =
            (Data::new(model), vec![Force::zero(); model.nb()], vec![SphereContact::zero(); spheres.len()]);
        Free { model, spheres, ground, ws: RefCell::new(ws) }
    }
    /// The contact forces at a state, summed: (F_x, F_y, moment about `about`).
    fn contact_load(&self, x: &[f64], about: [f64; 2]) -> [f64; 3] {
        let (d, f, c) = &mut *self.ws.borrow_mut();
        let n = self.model.nv;
        forward_kinematics(self.model, d, &x[..n], &x[n..]).unwrap();
        compliant_forces(d, self.spheres, &self.ground, c, f);
        c.iter().fold([0.0; 3], |s, k| {
            let r = [k.point[0] - about[0], k.point[1] - about[1]];
            [s[0] + k.force[0], s[1] + k.force[1], s[2] + r[0] * k.force[1] - r[1] * k.force[0]]
        })
    }
}

impl OdeSystem for Free<'_> {
    fn dim(&self) -> usize {
        2 * self.model.nv
    }
    fn rhs(&self, _t: f64, x: &[f64], dx: &mut [f64]) {
        let (d, f, c) = &mut *self.ws.borrow_mut();
        let n = self.model.nv;
        let (q, v) = x.split_at(n);
        forward_kinematics(self.model, d, q, v).unwrap();
        compliant_forces(d, self.spheres, &self.ground, c, f);
        let tau = vec![0.0; n];
        forward_dynamics(self.model, d, q, v, &tau, Some(f)).unwrap();
        dx[..n].copy_from_slice(v);
        dx[n..].copy_from_slice(&d.qdd);
    }
}

fn tight() -> Options {
    Options { rtol: 1e-12, atol: 1e-12, max_steps: 1_000_000, ..Options::with_method(Method::Dop853) }
}

fn ground(k: f64, c: f64) -> GroundContact {
    GroundContact {
        normal: [0.0, 1.0, 0.0],
        height: 0.0,
        stiffness: k,
        damping: c,
        friction: 0.8,
        slip_speed: 0.01,
    }
}

/// Issue 14 item 6: with no moments and no contact, energy and momentum are kept (1e-10
/// relative over a second). The base cannot rotate, so the kept momentum is the linear one:
/// horizontal under gravity, both components without it.
#[test]
fn no_contact_no_torque_keeps_energy_and_momentum() {
    for g in [9.81, 0.0] {
        let body = SevenLinkBody { gravity: g, ..SevenLinkBody::table3(72.0) };
        let sl = SevenLink::new(&body).unwrap();
        let far = GroundContact { height: -100.0, ..sl.ground };
        let sys = Free::new(&sl.model, &sl.spheres, far);
        let mut x0 = vec![0.0; 2 * NQ];
        x0[..NQ].copy_from_slice(&[0.1, 1.0, 0.4, -0.6, 0.2, -0.3, -0.1, -0.2]);
        x0[NQ..].copy_from_slice(&[1.2, 0.3, -2.0, 3.0, 1.5, 2.5, -1.0, 4.0]);
        let measure = |x: &[f64]| {
            let mut d = Data::<f64>::new(&sl.model);
            forward_kinematics(&sl.model, &mut d, &x[..NQ], &x[NQ..]).unwrap();
            (energy(&sl.model, &d), momentum(&sl.model, &d).lin)
        };
        let (e0, p0) = measure(&x0);
        let (x1, _) = integrate(&sys, tight(), 0.0, &x0, 1.0).unwrap();
        let (e1, p1) = measure(&x1);
        let scale_e = e0.abs().max(1.0);
        assert!(((e1 - e0) / scale_e).abs() < 1e-10, "g {g}: energy {e0} -> {e1}");
        let scale_p = (p0[0] * p0[0] + p0[1] * p0[1]).sqrt();
        assert!(((p1[0] - p0[0]) / scale_p).abs() < 1e-10, "g {g}: p_x {} -> {}", p0[0], p1[0]);
        if g == 0.0 {
            assert!(((p1[1] - p0[1]) / scale_p).abs() < 1e-10, "p_y {} -> {}", p0[1], p1[1]);
        }
    }
}

/// A ball of mass m on a vertical slide with one sphere of radius r.
fn ball(m: f64, r: f64) -> (Model, Vec<ContactSphere>) {
    let mut model = Model::new([0.0, -9.81, 0.0]);
    let slide =
        Joint { kind: JointKind::Prismatic { axis: [0.0, 1.0, 0.0] }, placement: Transform::identity() };
    model.add_body(None, slide, "ball", m, [0.0; 3], [[0.0; 3]; 3]).unwrap();
    let spheres = vec![ContactSphere { name: "ball".into(), body: 0, centre: [0.0; 3], radius: r }];
    (model, spheres)
}

/// The contact law against the closed form: landing at `v0` on the spring-damper and staying
/// on it, `m delta'' = m g - k delta - c delta'` from `delta = 0`, `delta' = v0`:
/// `delta = delta_s + e^(-z w t) (A cos w_d t + B sin w_d t)`, `delta_s = m g / k`,
/// `A = -delta_s`, `B = (v0 + z w A) / w_d` (an underdamped oscillator settling on its spring).
#[test]
fn sphere_settles_as_the_closed_form_mass_spring_damper() {
    let (m, r, k, v0): (f64, f64, f64, f64) = (10.0, 0.02, 1.0e4, 0.05);
    let c = 0.6 * (k * m).sqrt();
    let (model, spheres) = ball(m, r);
    let sys = Free::new(&model, &spheres, ground(k, c));
    let (w, z) = ((k / m).sqrt(), c / (2.0 * (k * m).sqrt()));
    let wd = w * (1.0 - z * z).sqrt();
    let ds = m * 9.81 / k;
    let (a, b) = (-ds, (v0 - z * w * ds) / wd);
    let delta = |t: f64| ds + (-z * w * t).exp() * (a * (wd * t).cos() + b * (wd * t).sin());
    let mut x = vec![r, -v0];
    let mut t = 0.0;
    for i in 1..=20 {
        let t1 = 0.05 * i as f64;
        x = integrate(&sys, tight(), t, &x, t1).unwrap().0;
        t = t1;
        let d = r - x[0];
        assert!((d - delta(t)).abs() < 1e-9, "t {t}: delta {d} against {}", delta(t));
    }
    assert!((r - x[0] - ds).abs() < 1e-6, "settled at {} against m g / k = {ds}", r - x[0]);
}

/// Without damping the ball leaves the spring at the speed it landed with, after the closed
/// form's contact time `(pi + 2 asin(delta_s / a)) / w`, `a = sqrt(delta_s^2 + (v0 / w)^2)`.
#[test]
fn undamped_rebound_keeps_the_landing_speed_and_the_closed_form_contact_time() {
    let (m, r, k, v0) = (2.0, 0.02, 5.0e4, 1.5);
    let (model, spheres) = ball(m, r);
    let sys = Free::new(&model, &spheres, ground(k, 0.0));
    let w = (k / m).sqrt();
    let ds = m * 9.81 / k;
    let amp = (ds * ds + (v0 / w) * (v0 / w)).sqrt();
    let t_contact = (std::f64::consts::PI + 2.0 * (ds / amp).asin()) / w;
    let (x, _) = integrate(&sys, tight(), 0.0, &[r, -v0], t_contact).unwrap();
    assert!((x[0] - r).abs() < 1e-9, "height at the closed-form lift-off {} (radius {r})", x[0]);
    assert!((x[1] - v0).abs() < 1e-7, "lift-off speed {} against landing speed {v0}", x[1]);
}

/// Issue 14 item 6: the stiff-contact limit. The seven-link chain of seed 001 rooted at its
/// stance foot (tests/support/seven_link.rs), falling from rest with no torques: on four
/// spring-damper spheres (heel and toe pairs) and, rigidly, with the foot's three planar
/// coordinates locked (the core's constrained dynamics: the locks' multipliers are the
/// ground's force and moment). After 0.1 s the compliant ground force and moment approach the
/// rigid ones as k grows.
#[test]
fn stiff_contact_approaches_the_constrained_flat_foot() {
    let model = seven_link_tree::seven_link_walker();
    let weight = model.total_mass() * 9.81;
    let lf = 0.225;
    let r = 0.01;
    let spheres: Vec<ContactSphere> = [(0.0, -0.04), (0.0, 0.04), (lf, -0.04), (lf, 0.04)]
        .iter()
        .map(|&(x, zz)| ContactSphere { name: "sole".into(), body: 0, centre: [x, r, zz], radius: r })
        .collect();
    let mut q0 = vec![0.0; model.nq];
    q0[3..].copy_from_slice(&[0.05, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let t1 = 0.1;
    // rigid: the root locked
    let locks = [Constraint::Lock(0), Constraint::Lock(1), Constraint::Lock(2)];
    struct Rigid<'a>(&'a Model, RefCell<Data<f64>>, &'a [Constraint]);
    impl OdeSystem for Rigid<'_> {
        fn dim(&self) -> usize {
            2 * self.0.nv
        }
        fn rhs(&self, _t: f64, x: &[f64], dx: &mut [f64]) {
            let n = self.0.nv;
            let d = &mut *self.1.borrow_mut();
            let tau = vec![0.0; n];
            let (qdd, _) = constrained_dynamics(self.0, d, &x[..n], &x[n..], &tau, self.2).unwrap();
            dx[n..].copy_from_slice(qdd);
            dx[..n].copy_from_slice(&x[n..]);
        }
    }
    let rigid = Rigid(&model, RefCell::new(Data::new(&model)), &locks);
    let mut x0 = q0.clone();
    x0.extend(vec![0.0; model.nv]);
    let (xr, _) = integrate(&rigid, tight(), 0.0, &x0, t1).unwrap();
    let mut d = Data::<f64>::new(&model);
    let tau = vec![0.0; model.nv];
    let (_, l) =
        constrained_dynamics(&model, &mut d, &xr[..model.nq], &xr[model.nq..], &tau, &locks).unwrap();
    let rigid_load = [l[0], l[1], l[2]];
    assert!(rigid_load[1] > 0.5 * weight, "the rigid foot carries the body: {rigid_load:?}");
    let mut errors = Vec::new();
    for k in [1e5, 1e6, 1e7] {
        let c = 2.0 * (k * model.total_mass() / 4.0).sqrt();
        let g = GroundContact { friction: 1.0, slip_speed: 1e-3, ..ground(k, c) };
        let soft = Free::new(&model, &spheres, g);
        let mut xs = x0.clone();
        xs[1] = -weight / (4.0 * k);
        let opts = Options { rtol: 1e-10, atol: 1e-10, ..tight() };
        let (x, _) = integrate(&soft, opts, 0.0, &xs, t1).unwrap();
        let load = soft.contact_load(&x, [x[0], x[1]]);
        let e = ((load[0] - rigid_load[0]).powi(2) + (load[1] - rigid_load[1]).powi(2)).sqrt() / weight;
        let em = (load[2] - rigid_load[2]).abs() / (weight * lf);
        errors.push((k, e, em));
    }
    for w in errors.windows(2) {
        assert!(w[1].1 < w[0].1 && w[1].2 < w[0].2, "no approach to the rigid answer: {errors:?}");
    }
    eprintln!("rigid {rigid_load:?}, compliant errors {errors:?}");
    let (_, e, em) = errors[2];
    // measured: 9.6e-3, 1.5e-3, 1.3e-4 BW for k = 1e5, 1e6, 1e7 N/m
    assert!(e < 1e-3 && em < 1e-3, "k 1e7: force {e} BW, moment {em} BW foot-lengths off: {errors:?}");
}

#[test]
fn body_files_say_which_value_is_bad() {
    let dir = std::env::temp_dir().join(format!("ambler-seven-link-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let good = std::fs::read_to_string(repo().join("models/human/seven-link-table3.toml")).unwrap();
    let b = SevenLinkBody::from_toml(&repo().join("models/human/seven-link-table3.toml")).unwrap();
    assert_eq!(b, SevenLinkBody::table3(ambler::human::seven_link::SUBJECT_MASS));
    // seed 001, Table 3
    assert_eq!((b.shank.mass, b.shank.length, b.shank.inertia), (4.889, 0.419, 0.04202));
    assert_eq!((b.thigh.mass, b.thigh.length, b.thigh.inertia), (5.664, 0.421, 0.0982));
    assert_eq!((b.foot.mass, b.foot.length, b.foot.inertia), (1.5, 0.225, 0.01005));
    let cases = [
        ("mass = 5.664", "mass = -1.0", "thigh.mass = -1"),
        ("stiffness = 5e4", "stiffness = 0.0", "contact.stiffness = 0"),
        ("body_mass = 55.32619857788086", "body_mass = 20.0", "more than the legs' 24.106 kg"),
        ("com_fraction = 0.433\n\n[shank]", "com_fraction = 1.5\n\n[shank]", "thigh.com_fraction = 1.5"),
    ];
    for (from, to, says) in cases {
        assert!(good.contains(from), "{from}");
        let p = dir.join("bad.toml");
        std::fs::write(&p, good.replacen(from, to, 1)).unwrap();
        let e = SevenLinkBody::from_toml(&p).unwrap_err();
        assert!(e.to_string().contains(says), "{e}");
    }
    let p = dir.join("typo.toml");
    std::fs::write(&p, good.replacen("inertia = 0.0982", "inertai = 0.0982", 1)).unwrap();
    assert!(matches!(SevenLinkBody::from_toml(&p), Err(SevenLinkError::File { .. })));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Table 3's segments against Winter's table (Winter 2009, Table 4.1): the thigh is that of
/// a 56.6 kg body, the shank and foot those of a 105 and a 103 kg body; the shank's moment
/// of inertia is Winter's at the trial's 55.33 kg, 1.72 m.
#[test]
fn table3_against_winter() {
    assert!((5.664f64 / 0.100 - 56.64).abs() < 1e-9);
    assert!((4.889f64 / 0.0465 - 105.1).abs() < 0.1);
    assert!((1.5f64 / 0.0145 - 103.4).abs() < 0.1);
    let w = SevenLinkBody::winter(
        ambler::human::seven_link::SUBJECT_MASS,
        ambler::human::seven_link::SUBJECT_HEIGHT,
    );
    assert!((w.shank.inertia - 0.04202).abs() / 0.04202 < 0.01, "{}", w.shank.inertia);
    assert!((w.thigh.length - 0.421).abs() < 0.001 && (w.shank.length - 0.419).abs() < 0.005);
}

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The fitted default model on the trial's stride 1.
fn walking() -> &'static (SevenLink, GaitMotion) {
    static W: OnceLock<(SevenLink, GaitMotion)> = OnceLock::new();
    W.get_or_init(|| {
        let path = repo().join("data/gaitalytics_treadmill_c3d/treadmill_events.c3d");
        let mut motion = GaitMotion::from_file(&path, 1).unwrap();
        let mut sl = SevenLink::new(&SevenLinkBody::table3(motion.mass_kg)).unwrap();
        fit_feet(&mut sl, &mut motion).unwrap();
        (sl, motion)
    })
}

/// Seed 001, Sec. 3 and Figs. 10-11: on the measured stride the vertical force of each foot
/// has two maxima with a minimum between, the mass centre moves in two arcs (one a step),
/// and over the stride the ground carries the body's weight on average (periodic motion).
#[test]
fn prescribed_stride_gives_two_humps_two_arcs_and_the_weight() {
    let (sl, motion) = walking();
    let w = sl.weight();
    let r = run_prescribed(sl, motion, Options { rtol: 1e-8, atol: 1e-8, ..tight() }, 0.0025, 1).unwrap();
    for foot in [0, 1] {
        let h = humps(&r.samples, foot, w).unwrap();
        assert!(h.first_max.1 > 1.0 && h.second_max.1 > 1.0, "foot {foot}: {h:?}");
        assert!(h.minimum.1 < 0.9 && h.first_max.0 < h.minimum.0 && h.minimum.0 < h.second_max.0, "{h:?}");
    }
    assert_eq!(com_arcs(&r.samples, 0.002).len(), 2);
    let mean = r.samples.iter().skip(1).map(|s| s.vertical()).sum::<f64>() / (r.samples.len() - 1) as f64;
    assert!((mean / w - 1.0).abs() < 0.02, "mean vertical force {} BW", mean / w);
    let rms = plate_rms_bw(&r.samples, motion, w);
    assert!(rms < 0.2, "against the plates: RMS {rms} BW");
}

/// Euler at 2.5e-4 s is within 1 % of body weight (RMS of the vertical force) of dop853 at
/// tolerance 1e-10.
#[test]
fn euler_step_for_one_percent_of_body_weight() {
    let (sl, motion) = walking();
    let w = sl.weight();
    let reference =
        run_prescribed(sl, motion, Options { rtol: 1e-10, atol: 1e-10, ..tight() }, 0.0025, 1).unwrap();
    let euler = Options { method: Method::Euler, dt: 2.5e-4, ..tight() };
    let e = run_prescribed(sl, motion, euler, 0.0025, 1).unwrap();
    let f = |r: &ambler::human::seven_link_sim::Run| {
        r.samples.iter().map(|s| s.vertical() / w).collect::<Vec<_>>()
    };
    let rms = rms_difference(&f(&e), &f(&reference));
    assert!(rms < 0.01, "Euler 2.5e-4 s: {rms} BW");
    let coarse = Options { dt: 2.5e-3, ..euler };
    let rms_coarse =
        rms_difference(&f(&run_prescribed(sl, motion, coarse, 0.0025, 1).unwrap()), &f(&reference));
    assert!(rms_coarse > rms, "a ten times larger step is no worse: {rms_coarse} against {rms}");
}

/// Issue 14 item 5: driven by torques with PD tracking, the model walks the measured stride
/// twice (every joint within 5 degrees of the measurement, forward at about the trial's
/// 1 m/s) and its vertical force stays near the plates'.
#[test]
fn tracked_model_walks_the_stride() {
    let (sl, motion) = walking();
    let w = sl.weight();
    let opts = Options { rtol: 1e-8, atol: 1e-8, ..tight() };
    let reference = run_prescribed(sl, motion, opts, 0.0025, 1).unwrap();
    let r = run_tracked(sl, motion, &reference, Gains { kp: 2000.0, kd: 60.0 }, opts, 0.0025, 2).unwrap();
    for s in &r.samples {
        let (qr, _, _) = motion.eval(s.t);
        for (j, (q, q_ref)) in s.q[2..].iter().zip(qr).enumerate() {
            assert!((q - q_ref).abs() < 5f64.to_radians(), "t {}: joint {j} off by {}", s.t, q - q_ref);
        }
    }
    let last = r.samples.last().unwrap();
    let speed = (last.com[0] - r.samples[0].com[0]) / last.t;
    assert!((0.8..1.3).contains(&speed), "walking speed {speed} m/s");
    let rms = plate_rms_bw(&r.samples, motion, w);
    assert!(rms < 0.4, "against the plates: RMS {rms} BW");
}

/// Bad input to `ambler human seven-link`: a message naming the value, a non-zero exit, no file.
#[test]
fn bad_input_is_named_and_nothing_is_written() {
    let dir = std::env::temp_dir().join(format!("ambler-seven-link-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let trial = repo().join("data/gaitalytics_treadmill_c3d/treadmill_events.c3d");
    let trial = trial.to_str().unwrap();
    let out = dir.join("run.csv");
    let out = out.to_str().unwrap();
    let cases: [(&[&str], &str); 8] = [
        (&["--k", "0"], "contact.stiffness = 0"),
        (&["--c", "nan"], "contact.damping = NaN"),
        (&["--dt", "0"], "--dt 0 is out of range"),
        (&["--integrator", "rk45"], "unknown integrator 'rk45'"),
        (&["--strides", "0"], "--strides 0 is out of range"),
        (&["--stride", "40"], "stride 40 asked for"),
        (&["--body", "tall"], "--body tall: unknown body"),
        (&["--kp", "-1"], "--kp -1 is out of range"),
    ];
    for (args, says) in cases {
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_ambler"))
            .args(["human", "seven-link", trial, "--out", out])
            .args(args)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && err.contains(says), "{args:?}: {err}");
        assert!(!std::path::Path::new(out).exists(), "{args:?} wrote {out}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
