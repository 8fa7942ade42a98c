//! The nine-segment model (issue 14): invariants of the floating tree, the control system
//! model against the raw constrained dynamics, inverse dynamics against forward dynamics, and
//! the feet held by projection.

#![allow(clippy::needless_range_loop)]

use ambler::human::body::HumanBody;
use ambler::human::inverse::{ground_wrench, moments_under};
use ambler::human::nine_segment::{FootContact, NU, NineSegment, Phase, PhaseOde};
use ambler::mech::multibody::{
    Constraint, Data, angular_momentum_about, centre_of_mass, constraint_jacobian, energy,
    forward_kinematics, momentum,
};
use ambler::num::{Method, Options, integrate};
use std::cell::RefCell;

const OFF: FootContact = FootContact::Off;

fn body(gravity: f64) -> HumanBody {
    let mut b = HumanBody::nine_segment();
    b.gravity = gravity;
    b
}

/// A mid-stride pose: left leg forward, right leg behind, knees bent, toes level.
fn pose(m: &NineSegment) -> Vec<f64> {
    m.tree.configuration(0.2, 0.85, 0.05, [[0.35, -0.2, 0.1, 0.0], [-0.25, -0.3, 0.2, 0.05]])
}

fn state_energy_momentum(m: &NineSegment, x: &[f64]) -> (f64, [f64; 3], [f64; 3]) {
    let model = &m.tree.model;
    let mut d = Data::<f64>::new(model);
    let nv = model.nv;
    forward_kinematics(model, &mut d, &x[..nv], &x[nv..]).unwrap();
    let h = momentum(model, &d);
    let com = centre_of_mass(model, &d).unwrap();
    (energy(model, &d), h.lin, angular_momentum_about(model, &d, com))
}

#[test]
fn issue_14_free_flight_keeps_energy_and_momentum_for_a_second() {
    for g in [0.0, 9.81] {
        let m = NineSegment::new(&body(g)).unwrap();
        let q = pose(&m);
        let v = [0.8, 0.3, -0.5, 2.0, -3.0, 1.5, -4.0, -1.0, 2.5, -2.0, 3.0];
        let x0: Vec<f64> = q.iter().chain(v.iter()).copied().collect();
        let phase = Phase { feet: [OFF, OFF], toes_locked: false };
        let ode = PhaseOde { model: RefCell::new(m.clone()), phase, u: [0.0; NU] };
        let opts = Options { rtol: 1e-13, atol: 1e-13, ..Options::with_method(Method::Dop853) };
        let (x1, _) = integrate(&ode, opts, 0.0, &x0, 1.0).unwrap();
        let (e0, p0, l0) = state_energy_momentum(&m, &x0);
        let (e1, p1, l1) = state_energy_momentum(&m, &x1);
        let rel = |a: f64, b: f64, scale: f64| (a - b).abs() / scale;
        assert!(rel(e0, e1, e0.abs()) < 1e-10, "g {g}: energy {e0} -> {e1}");
        // horizontal momentum always; vertical momentum gains -m g t under gravity
        let mass = m.tree.model.total_mass();
        let pscale = (p0[0].powi(2) + p0[1].powi(2)).sqrt();
        assert!(rel(p0[0], p1[0], pscale) < 1e-10, "g {g}: p_x {} -> {}", p0[0], p1[0]);
        assert!(rel(p0[1] - mass * g, p1[1], pscale) < 1e-10, "g {g}: p_y {} -> {}", p0[1], p1[1]);
        // angular momentum about the centre of mass: gravity has no moment there
        assert!(rel(l0[2], l1[2], l0[2].abs()) < 1e-10, "g {g}: L_G {} -> {}", l0[2], l1[2]);
    }
}

/// A state consistent with `phase`: the pose put onto the ground and the velocity projected.
fn consistent_state(m: &mut NineSegment, phase: &Phase) -> (Vec<f64>, Vec<f64>) {
    let mut q = pose(m);
    // drop the body so the lowest stance point touches y = 0, then project rows onto the ground
    let mut anchors = m.anchors(&q, phase).unwrap();
    let cons = m.constraints(phase);
    let mut row = 0;
    for c in &cons {
        match c {
            Constraint::Contact(_) => {
                anchors[row + 1] = 0.0;
                row += 2;
            }
            Constraint::ContactNormal(_) => {
                anchors[row] = 0.0;
                row += 1;
            }
            Constraint::Lock(_) => row += 1,
        }
    }
    let mut v = vec![0.9, -0.1, 0.3, 1.0, -2.0, 0.5, 0.7, -1.5, 1.0, -0.4, 0.2];
    let err = m.project(&mut q, &mut v, phase, &anchors).unwrap();
    assert!(err < 1e-12, "projection left {err}");
    (q, v)
}

const U: [f64; NU] = [30.0, -20.0, 15.0, 2.0, -25.0, 10.0, -40.0, 3.0];

#[test]
fn issue_14_control_form_reproduces_the_constrained_dynamics_in_every_phase() {
    use FootContact::*;
    let mut m = NineSegment::new(&body(9.81)).unwrap();
    for feet in [[Heel, Off], [Flat, Off], [Toe, Off], [Off, Flat], [Flat, Toe], [Heel, Toe], [Flat, Flat]] {
        for toes_locked in [false, true] {
            let phase = Phase { feet, toes_locked };
            let (q, v) = consistent_state(&mut m, &phase);
            let cf = m.control_form(&q, &v, &phase).unwrap();
            let (qdd, l) = m.accelerations(&q, &v, &U, &phase).unwrap();
            let nv = q.len();
            for r in 0..nv {
                let x = cf.f[nv + r] + (0..NU).map(|k| cf.g[(nv + r) * NU + k] * U[k]).sum::<f64>();
                assert!(
                    (x - qdd[r]).abs() < 1e-9 * (1.0 + qdd[r].abs()),
                    "{feet:?}: q''[{r}] {x} vs {}",
                    qdd[r]
                );
            }
            for (r, lr) in l.iter().enumerate() {
                let x = cf.l0[r] + (0..NU).map(|k| cf.lg[r * NU + k] * U[k]).sum::<f64>();
                assert!((x - lr).abs() < 1e-9 * (1.0 + lr.abs()), "{feet:?}: l[{r}] {x} vs {lr}");
            }
            // q' = v on top, no moment on the velocity rows
            assert!((0..nv).all(|r| cf.f[r] == v[r] && (0..NU).all(|k| cf.g[r * NU + k] == 0.0)));
        }
    }
}

#[test]
fn issue_14_inverse_dynamics_gives_back_the_constraint_forces_and_moments() {
    use FootContact::*;
    let mut m = NineSegment::new(&body(9.81)).unwrap();
    // single support: the wrench from kinematics alone is the constraint force; double
    // support: given the split of the forward solution, the moments follow
    for (feet, toes_locked) in [
        ([Off, Flat], false),
        ([Flat, Off], false),
        ([Heel, Off], true),
        ([Flat, Toe], true),
        ([Heel, Toe], true),
    ] {
        let phase = Phase { feet, toes_locked };
        let (q, v) = consistent_state(&mut m, &phase);
        let (qdd, l) = m.accelerations(&q, &v, &U, &phase).unwrap();
        let loads = m.foot_loads(&phase, &l);
        let wrench = |s: usize| [loads[s].force[0], loads[s].force[1], loads[s].moment];
        let total = ground_wrench(&mut m, &q, &v, &qdd).unwrap();
        let sum = [0, 1, 2].map(|k| wrench(0)[k] + wrench(1)[k]);
        for k in 0..3 {
            assert!(
                (total[k] - sum[k]).abs() < 1e-8 * (1.0 + sum[k].abs()),
                "{feet:?}: wrench {total:?} vs {sum:?}"
            );
        }
        let (u, residual) = moments_under(&mut m, &q, &v, &qdd, &phase, &[wrench(0), wrench(1)]).unwrap();
        // a locked toe joint carries its moment plus the lock's multiplier (the last rows)
        let mut want = U;
        if toes_locked {
            want[3] += l[l.len() - 2];
            want[7] += l[l.len() - 1];
        }
        for k in 0..NU {
            assert!(
                (u[k] - want[k]).abs() < 1e-8 * (1.0 + want[k].abs()),
                "{feet:?}: u[{k}] {} vs {}",
                u[k],
                want[k]
            );
        }
        assert!(residual.iter().all(|r| r.abs() < 1e-8), "{feet:?}: residual {residual:?}");
    }
}

#[test]
fn issue_14_standing_still_the_feet_carry_the_weight_and_the_checks_pass() {
    let mut m = NineSegment::new(&body(9.81)).unwrap();
    let phase = Phase { feet: [FootContact::Flat, FootContact::Flat], toes_locked: true };
    // left foot forward, right back, both flat; at rest
    let mut q = m.tree.configuration(0.0, 0.85, 0.0, [[0.3, -0.3, 0.0, 0.0], [-0.2, -0.1, 0.3, 0.0]]);
    let mut anchors = m.anchors(&q, &phase).unwrap();
    for r in [1, 2, 4, 5] {
        anchors[r] = 0.0;
    }
    let mut v = vec![0.0; 11];
    m.project(&mut q, &mut v, &phase, &anchors).unwrap();
    let a = vec![0.0; 11];
    // static moments: the force split so that each centre of pressure is under its ankle
    let total = ground_wrench(&mut m, &q, &v, &a).unwrap();
    let weight = m.tree.model.total_mass() * 9.81;
    assert!((total[1] - weight).abs() < 1e-9 * weight && total[0].abs() < 1e-9 * weight);
    let pts = m.contact_points(&q).unwrap();
    let legs = m.tree.legs;
    let heel_len = m.tree.lengths.heel;
    // a flat foot's ankle is the heel length in front of the heel
    let ankle = |s: usize| pts[legs[s].heel][0] + heel_len;
    let x_com = total[2] / weight;
    let s = (x_com - ankle(1)) / (ankle(0) - ankle(1));
    assert!(s > 0.0 && s < 1.0, "centre of mass between the feet: share {s}");
    let feet =
        [[0.0, s * weight, ankle(0) * s * weight], [0.0, (1.0 - s) * weight, ankle(1) * (1.0 - s) * weight]];
    let (u, _) = moments_under(&mut m, &q, &v, &a, &phase, &feet).unwrap();
    let (qdd, l) = m.accelerations(&q, &v, &u, &phase).unwrap();
    assert!(qdd.iter().all(|x| x.abs() < 1e-9), "static: {qdd:?}");
    let loads = m.foot_loads(&phase, &l);
    assert!((loads[0].force[1] + loads[1].force[1] - weight).abs() < 1e-9 * weight);
    for sd in 0..2 {
        assert!((loads[sd].cop - ankle(sd)).abs() < 1e-9, "cop {} vs ankle {}", loads[sd].cop, ankle(sd));
    }
    let margins = m.contact_margins(&phase, &l);
    assert!(margins.normal > 0.0 && margins.friction > 0.0, "{margins:?}");
    // a strong plantarflexing moment at the left ankle lifts its heel: the check sees it
    let mut pull = u;
    pull[2] -= 400.0;
    let (_, l) = m.accelerations(&q, &v, &pull, &phase).unwrap();
    assert!(m.contact_margins(&phase, &l).normal < 0.0);
}

#[test]
fn issue_14_projection_holds_the_feet_within_1e_9_m_over_a_gait_cycle() {
    let mut m = NineSegment::new(&body(9.81)).unwrap();
    let phase = Phase { feet: [FootContact::Flat, FootContact::Toe], toes_locked: false };
    let (q, v) = consistent_state(&mut m, &phase);
    let anchors = m.anchors(&q, &phase).unwrap();
    // moments that roughly hold the pose up for a while; the chain moves all the same
    let u = [40.0, -60.0, 20.0, 0.0, -10.0, -50.0, 30.0, 0.0];
    let ode = PhaseOde { model: RefCell::new(m.clone()), phase, u };
    let opts = Options { rtol: 1e-8, atol: 1e-8, ..Options::with_method(Method::Dop853) };
    let mut x: Vec<f64> = q.iter().chain(v.iter()).copied().collect();
    let nv = q.len();
    let (mut worst, mut worst_free) = (0.0f64, 0.0f64);
    let mut x_free = x.clone();
    let dt = 0.01;
    for k in 0..110 {
        let t = k as f64 * dt;
        x = integrate(&ode, opts, t, &x, t + dt).unwrap().0;
        x_free = integrate(&ode, opts, t, &x_free, t + dt).unwrap().0;
        let (qs, vs) = x.split_at_mut(nv);
        m.project(qs, vs, &phase, &anchors).unwrap();
        let drift = |m: &mut NineSegment, q: &[f64]| {
            m.anchors(q, &phase).unwrap().iter().zip(&anchors).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max)
        };
        worst = worst.max(drift(&mut m, &x[..nv]));
        worst_free = worst_free.max(drift(&mut m, &x_free[..nv]));
    }
    assert!(worst < 1e-9, "projected drift {worst} m");
    assert!(worst_free > worst, "unprojected drift {worst_free} m");
}

#[test]
fn issue_14_a_normal_row_is_the_normal_component_of_the_full_contact() {
    let m = NineSegment::new(&body(9.81)).unwrap();
    let model = &m.tree.model;
    let mut d = Data::<f64>::new(model);
    let q = pose(&m);
    let v = [0.3; 11];
    forward_kinematics(model, &mut d, &q, &v).unwrap();
    ambler::mech::multibody::bias_accelerations(model, &mut d);
    let ball = m.tree.legs[0].ball;
    constraint_jacobian(model, &mut d, &[Constraint::Contact(ball)], true).unwrap();
    let (full, full_jv) = (d.jac[11..22].to_vec(), d.jdot_v[1]);
    constraint_jacobian(model, &mut d, &[Constraint::ContactNormal(ball)], true).unwrap();
    assert_eq!(&d.jac[..11], &full[..]);
    assert_eq!(d.jdot_v[0], full_jv);
}

#[test]
fn issue_14_whole_body_inverse_dynamics_on_the_treadmill_trial() {
    use ambler::biomech::io::C3d;
    use ambler::human::inverse::{clinical_moments, whole_body_inverse};
    use ambler::human::trial_motion::{default_settings, trial_motion};
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("data/gaitalytics_treadmill_c3d/treadmill_events.c3d");
    let motion = trial_motion(&C3d::read(&path).unwrap(), &default_settings(None)).unwrap();
    let mut m = NineSegment::new(&body(9.81)).unwrap();
    let wb = whole_body_inverse(&mut m, &motion).unwrap();
    // whole-body Newton: the segments' accelerations against the sum of the two plates
    let [fx, fy] = wb.newton_rms_bw(9.81);
    assert!(fx < 0.05 && fy < 0.08, "Newton RMS {fx} {fy} BW");
    // both double supports of every stride are seen
    let ds = wb.frames.iter().filter(|f| f.phase.double_support()).count();
    assert!(ds > 200, "{ds} double-support frames");
    // with the plates, the whole body and the gait lab's leg-only Newton-Euler agree in stance
    let mut worst: f64 = 0.0;
    for (i, f) in wb.frames.iter().enumerate() {
        let c = clinical_moments(&f.moments_plates, wb.mass_kg);
        for s in 0..2 {
            if f.phase.feet[s] != FootContact::Off {
                for j in 0..3 {
                    worst = worst.max((c[s][j] - motion.lab_moment[s][j][i]).abs());
                }
            }
        }
    }
    assert!(worst < 0.3, "largest stance difference to the leg-only moments {worst} N m/kg");
    // kinematics alone in double support: a stated assumption, within 0.7 N m/kg RMS of the plates
    let (diff, _) = wb.double_support_difference();
    assert!(diff.iter().flatten().all(|d| *d < 0.7), "{diff:?}");
}
