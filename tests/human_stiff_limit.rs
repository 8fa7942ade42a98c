//! The stiff-contact limit between the two human models: the seven-link model on spring-damper
//! feet (seed 001) approaches the nine-segment model's constrained dynamics (seed 004) with the
//! toes locked as the contact stiffness grows, on one body (`ambler::human::shared_body`: the
//! same segments; the HAT's angle locked, as the seven-link upper body cannot rotate).
//!
//! Both start at rest in double support, both feet flat on the ground, knees bent, no joint
//! torques, and fall for 0.1 s: rigidly, the feet held (heel and ball rows, the toe locks and
//! the HAT lock: 9 rows on 11 coordinates, a closed chain with 2 degrees of freedom); on
//! springs, the eight sole spheres pressing into the floor. Each foot's ground force and centre
//! of pressure, and the joint angles, at 0.1 s approach the constrained ones over two decades
//! of stiffness (and of the slip speed below which the spring feet's friction is viscous: the
//! constraints hold the feet still, where viscous friction lets them creep).

use ambler::human::nine_segment::{FootContact, NineSegment, Phase};
use ambler::human::seven_link::{NQ, SUBJECT_HEIGHT, SUBJECT_MASS, SevenLink, SevenLinkBody};
use ambler::human::shared_body::nine_segment_body;
use ambler::mech::multibody::spatial::Force;
use ambler::mech::multibody::{
    Constraint, Data, SphereContact, compliant_forces, constrained_dynamics, forward_dynamics,
    forward_kinematics,
};
use ambler::num::{Method, OdeSystem, Options, integrate};
use std::cell::RefCell;

/// Joint angles of the pose (hip, knee, ankle; left then right): the left thigh 0.1 rad
/// forward, the right 0.1 rad back, knees bent so that both ankles are at one height (the
/// right knee `2 (0.1) - 0.4`), each foot level.
const JOINTS: [f64; 6] = [0.1, -0.4, 0.3, -0.1, -0.2, 0.3];
const T1: f64 = 0.1;

fn opts(tol: f64) -> Options {
    Options { rtol: tol, atol: tol, max_steps: 2_000_000, ..Options::with_method(Method::Dop853) }
}

/// Hip height of the pose with the soles on the ground.
fn hip_height(b: &SevenLinkBody) -> f64 {
    let (lt, ls) = (b.thigh.length, b.shank.length);
    lt * JOINTS[0].cos() + ls * (JOINTS[0] + JOINTS[1]).cos() + b.foot.ankle_height
}

/// The nine-segment model under its constraints and the HAT lock, no moments.
struct Rigid {
    model: RefCell<NineSegment>,
    cons: Vec<Constraint>,
}

impl OdeSystem for Rigid {
    fn dim(&self) -> usize {
        2 * self.model.borrow().tree.model.nv
    }
    fn rhs(&self, _t: f64, x: &[f64], dx: &mut [f64]) {
        let m = &mut *self.model.borrow_mut();
        let n = m.tree.model.nv;
        let tau = vec![0.0; n];
        let (qdd, _) =
            constrained_dynamics(&m.tree.model, &mut m.data, &x[..n], &x[n..], &tau, &self.cons).unwrap();
        dx[n..].copy_from_slice(qdd);
        dx[..n].copy_from_slice(&x[n..]);
    }
}

type Scratch = (Data<f64>, Vec<Force<f64>>, Vec<SphereContact<f64>>);

/// The seven-link model on its spring-damper feet, no torques.
struct Soft<'a> {
    sl: &'a SevenLink,
    ws: RefCell<Scratch>,
}

impl<'a> Soft<'a> {
    fn new(sl: &'a SevenLink) -> Soft<'a> {
        let ws = (
            Data::new(&sl.model),
            vec![Force::zero(); sl.model.nb()],
            vec![SphereContact::zero(); sl.spheres.len()],
        );
        Soft { sl, ws: RefCell::new(ws) }
    }
    /// Each foot's ground wrench: force and moment about the origin.
    fn loads(&self, x: &[f64]) -> [[f64; 3]; 2] {
        let (d, f, c) = &mut *self.ws.borrow_mut();
        forward_kinematics(&self.sl.model, d, &x[..NQ], &x[NQ..]).unwrap();
        compliant_forces(d, &self.sl.spheres, &self.sl.ground, c, f);
        let mut out = [[0.0; 3]; 2];
        for (s, k) in self.sl.spheres.iter().zip(c.iter()) {
            let side = if s.body == self.sl.feet[0] { 0 } else { 1 };
            out[side][0] += k.force[0];
            out[side][1] += k.force[1];
            out[side][2] += k.point[0] * k.force[1] - k.point[1] * k.force[0];
        }
        out
    }
}

impl OdeSystem for Soft<'_> {
    fn dim(&self) -> usize {
        2 * NQ
    }
    fn rhs(&self, _t: f64, x: &[f64], dx: &mut [f64]) {
        let (d, f, c) = &mut *self.ws.borrow_mut();
        let (q, v) = x.split_at(NQ);
        forward_kinematics(&self.sl.model, d, q, v).unwrap();
        compliant_forces(d, &self.sl.spheres, &self.sl.ground, c, f);
        forward_dynamics(&self.sl.model, d, q, v, &[0.0; NQ], Some(f)).unwrap();
        dx[..NQ].copy_from_slice(v);
        dx[NQ..].copy_from_slice(&d.qdd);
    }
}

#[test]
fn the_shared_body_has_the_seven_link_segments() {
    let b = SevenLinkBody::table3(SUBJECT_MASS);
    let nine = NineSegment::new(&nine_segment_body(&b, SUBJECT_HEIGHT).unwrap()).unwrap();
    let sl = SevenLink::new(&b).unwrap();
    let (t9, t7) = (&nine.tree.model, &sl.model);
    assert!((t9.total_mass() - sl.mass()).abs() < 1e-12, "{} against {}", t9.total_mass(), sl.mass());
    // thigh and shank: mass, mass centre, inertia about it
    let legs = nine.tree.legs[0];
    let parent = |b: usize| t7.parent[b].unwrap();
    let (foot7, shank7) = (sl.feet[0], parent(sl.feet[0]));
    let thigh7 = parent(shank7);
    for (b9, b7) in [(legs.thigh, thigh7), (legs.shank, shank7)] {
        let (x, y) = (&t9.bodies[b9], &t7.bodies[b7]);
        assert!((x.mass - y.mass).abs() < 1e-12);
        for k in 0..3 {
            assert!((x.com[k] - y.com[k]).abs() < 1e-12, "{:?} {:?}", x.com, y.com);
            assert!((x.inertia_com[2][2] - y.inertia_com[2][2]).abs() < 1e-12);
        }
    }
    // the locked foot (rear foot and toes) is the seven-link foot: mass, mass centre, inertia
    let (rear, toes) = (&t9.bodies[legs.foot], &t9.bodies[legs.toes]);
    let ball = [nine.tree.lengths.ball, -nine.tree.lengths.ankle_height];
    let toe_com = [ball[0] + toes.com[0], ball[1] + toes.com[1]];
    let m = rear.mass + toes.mass;
    let com = [
        (rear.mass * rear.com[0] + toes.mass * toe_com[0]) / m,
        (rear.mass * rear.com[1] + toes.mass * toe_com[1]) / m,
    ];
    let d2 = |p: [f64; 2]| (p[0] - com[0]).powi(2) + (p[1] - com[1]).powi(2);
    let inertia = rear.inertia_com[2][2]
        + rear.mass * d2([rear.com[0], rear.com[1]])
        + toes.inertia_com[2][2]
        + toes.mass * d2(toe_com);
    let f7 = &t7.bodies[foot7];
    assert!((m - f7.mass).abs() < 1e-12);
    assert!((com[0] - f7.com[0]).abs() < 1e-12 && (com[1] - f7.com[1]).abs() < 1e-12, "{com:?} {:?}", f7.com);
    assert!((inertia - f7.inertia_com[2][2]).abs() < 1e-12, "{inertia} {}", f7.inertia_com[2][2]);
    // heel and toe tip at the spheres' lowest points, the upper body's mass centre 0.3 m up
    let l = nine.tree.lengths;
    assert!((l.heel - b.foot.heel_behind_ankle).abs() < 1e-12);
    assert!((l.ball + l.toes - (b.foot.length - b.foot.heel_behind_ankle)).abs() < 1e-12);
    assert!((t9.bodies[nine.tree.hat].com[1] - b.upper_body.com_height).abs() < 1e-12);
    // a body that cannot be shared says why
    let mut bad = b;
    bad.upper_body.com_height = -0.1;
    let e = nine_segment_body(&bad, SUBJECT_HEIGHT).unwrap_err().to_string();
    assert!(e.contains("upper_body.com_height = -0.1"), "{e}");
}

#[test]
fn stiff_spring_feet_approach_the_constrained_nine_segment_model() {
    let base = SevenLinkBody::table3(SUBJECT_MASS);
    let mut nine = NineSegment::new(&nine_segment_body(&base, SUBJECT_HEIGHT).unwrap()).unwrap();
    let weight = nine.tree.model.total_mass() * base.gravity;
    let y0 = hip_height(&base);
    let j = JOINTS;
    let q9 = nine.tree.configuration(0.0, y0, 0.0, [[j[0], j[1], j[2], 0.0], [j[3], j[4], j[5], 0.0]]);
    let phase = Phase { feet: [FootContact::Flat; 2], toes_locked: true };
    let mut cons = nine.constraints(&phase).to_vec();
    cons.push(Constraint::Lock(2));
    // the pose stands on its soles
    let points = nine.contact_points(&q9).unwrap();
    for leg in &nine.tree.legs {
        for k in [leg.heel, leg.ball, leg.toe_tip] {
            assert!(points[k][1].abs() < 1e-12, "contact {k} at height {}", points[k][1]);
        }
    }
    let rigid = Rigid { model: RefCell::new(nine.clone()), cons: cons.clone() };
    let mut x0 = q9.clone();
    x0.extend(vec![0.0; nine.tree.model.nv]);
    let (xr, _) = integrate(&rigid, opts(1e-12), 0.0, &x0, T1).unwrap();
    let n = nine.tree.model.nv;
    let tau = vec![0.0; n];
    let (_, l) =
        constrained_dynamics(&nine.tree.model, &mut nine.data, &xr[..n], &xr[n..], &tau, &cons).unwrap();
    let l = l.to_vec();
    let rigid_loads = nine.foot_loads(&phase, &l);
    let total = rigid_loads[0].force[1] + rigid_loads[1].force[1];
    assert!(total > 0.1 * weight && rigid_loads.iter().all(|f| f.force[1] > 0.0), "{rigid_loads:?}");
    // the rigid joint angles, as the seven-link model's (hip, knee, ankle; left, right)
    let legs = nine.tree.legs;
    let rigid_joints: Vec<f64> = legs.iter().flat_map(|leg| leg.joints[..3].iter().map(|&c| xr[c])).collect();
    let fell = (xr[1] - y0).abs();
    assert!(fell > 0.01, "the rigid body falls: {fell} m");
    let mut rows = Vec::new();
    for k in [1e5, 1e6, 1e7] {
        let mut b = base;
        b.contact.stiffness = k;
        // each of the eight spheres critically damped on an eighth of the body
        b.contact.damping = 2.0 * (k * b.upper_body.body_mass / 8.0).sqrt();
        b.contact.friction = 1.0;
        // the friction's viscous regularisation refined with the spring: below the slip speed
        // the foot creeps at about `slip_speed F_t / (mu F_n)`, so the rigid limit needs both
        b.contact.slip_speed = 100.0 / k;
        let sl = SevenLink::new(&b).unwrap();
        let soft = Soft::new(&sl);
        let mut x = [0.0; 2 * NQ];
        x[1] = y0 - weight / (8.0 * k);
        x[2..NQ].copy_from_slice(&JOINTS);
        let (xs, _) = integrate(&soft, opts(1e-10), 0.0, &x, T1).unwrap();
        let loads = soft.loads(&xs);
        let force = (0..2)
            .map(|s| {
                (loads[s][0] - rigid_loads[s].force[0]).hypot(loads[s][1] - rigid_loads[s].force[1]) / weight
            })
            .fold(0.0, f64::max);
        let cop = (0..2).map(|s| (loads[s][2] / loads[s][1] - rigid_loads[s].cop).abs()).fold(0.0, f64::max);
        let angle = (0..6).map(|i| (xs[2 + i] - rigid_joints[i]).abs()).fold(0.0, f64::max);
        let hip = ((xs[0] - xr[0]).hypot(xs[1] - xr[1])).abs();
        rows.push((k, force, cop, angle, hip));
    }
    eprintln!("rigid loads {rigid_loads:?}");
    eprintln!("k, force error [BW], centre of pressure error [m], joint angle error [rad], hip error [m]:");
    for r in &rows {
        eprintln!("  {:e} {:.3e} {:.3e} {:.3e} {:.3e}", r.0, r.1, r.2, r.3, r.4);
    }
    // measured: force 3.7e-3, 2.5e-4, 2.1e-5 BW; centre of pressure 8.3e-4, 5.0e-5, 4.0e-6 m;
    // joint angles 2.7e-3, 2.4e-4, 2.2e-5 rad for k = 1e5, 1e6, 1e7 N/m: about 1/k
    for w in rows.windows(2) {
        let (a, b) = (w[0], w[1]);
        assert!(
            b.1 < a.1 / 5.0 && b.2 < a.2 / 5.0 && b.3 < a.3 / 5.0 && b.4 < a.4 / 5.0,
            "no approach to the constrained model by a factor 5 a decade: {rows:?}"
        );
    }
    let last = rows[2];
    assert!(last.1 < 1e-4 && last.2 < 1e-5 && last.3 < 1e-4, "k = 1e7: {last:?}");
}
