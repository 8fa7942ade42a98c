//! The 3-D biped as a tree of the multibody core, its Euler-angle kinematics, its vector
//! field and its heel-strike impulse.
//!
//! Axes of the slope frame: `x` down the fall line, `y` along the slope normal, `z` lateral
//! (to the walker's right). The stance leg turns on its foot point by yaw `psi` about `y`,
//! roll `phi` about the yawed `x` and pitch `theta_C` about the rolled `-z` (positive leaning
//! forward): body to slope axes `R_C = R_y(psi) R_x(phi) R_z(-theta_C)`. The leg's own axes:
//! `x_b` fore/aft, `y_b` along the leg (foot to hip), `z_b` along the hip axle. The hip axle
//! carries the swing leg `w_hip` along `z_b`, hinged about `-z_b` by `q_rel = theta_F -
//! theta_C`. Body rates of the stance leg, `w_b = R_C^T w`, and Euler rates are related by
//!   w_b = psi' (-cos phi sin theta, cos phi cos theta, -sin phi) + phi' (cos theta, sin theta, 0)
//!         + theta' (0, 0, -1),
//! which inverts (for `cos phi != 0`) to
//!   psi' = (w_by cos theta - w_bx sin theta) / cos phi,  phi' = w_bx cos theta + w_by sin theta,
//!   theta' = -w_bz - psi' sin phi.
//! The body-axis angular acceleration is the derivative of the body-axis rates (`w_b x w_b =
//! 0`), so the core's body accelerations give the rates' derivatives directly.

use super::Geometry;
use crate::mech::multibody::spatial::Inertia;
use crate::mech::multibody::spatial::{M3, Transform, V3, mat_mul, mul, rotation_about_axis, transpose};
use crate::mech::multibody::{
    Constraint, Contact, ContactRows, Data, Joint, JointKind, Model, TreeError, body_accelerations,
    forward_dynamics_crba, impulse_solve,
};
use crate::real::{Real, c};
use std::any::{Any, TypeId};
use std::cell::RefCell;

/// A cached workspace: the tree's address, the scalar type, the `Data`.
type Workspace = (usize, TypeId, Box<dyn Any>);

thread_local! {
    /// Workspaces reused across calls, one per tree (by address) and scalar type.
    static WORKSPACES: RefCell<Vec<Workspace>> = const { RefCell::new(Vec::new()) };
}

/// Workspaces kept per thread before the cache starts afresh.
const MAX_WORKSPACES: usize = 16;

/// Run `f` with a workspace for `model` and scalar `D`, reused from earlier calls on this
/// thread when it has the model's shape; its body inertias are copied from `model` each time,
/// so a workspace left by a dropped tree at the same address is never read stale.
pub(crate) fn with_data<D: Real, R>(model: &Model, f: impl FnOnce(&mut Data<D>) -> R) -> R {
    let key = (model as *const Model as usize, TypeId::of::<D>());
    let mut entry = WORKSPACES.with(|w| {
        let mut w = w.borrow_mut();
        w.iter().position(|(a, t, _)| (*a, *t) == key).map(|i| w.swap_remove(i).2)
    });
    let fits = |d: &Data<D>| d.joint.len() == model.nb() && d.tau.len() == model.nv && d.lambda.len() >= 3;
    let mut data = match entry.take().and_then(|b| b.downcast::<Data<D>>().ok()) {
        Some(d) if fits(&d) => d,
        _ => Box::new(Data::<D>::new(model)),
    };
    for (slot, body) in data.inertia.iter_mut().zip(&model.bodies) {
        *slot = Inertia::lift(&body.inertia);
    }
    let out = f(&mut data);
    WORKSPACES.with(|w| {
        let mut w = w.borrow_mut();
        if w.len() >= MAX_WORKSPACES {
            w.clear();
        }
        w.push((key.0, key.1, data));
    });
    out
}

/// Bodies of the stance tree: yaw and roll frames (massless), the stance leg with the hip
/// mass, the swing leg.
pub const STANCE_LEG: usize = 2;
pub const SWING_LEG: usize = 3;

/// Rotation matrix (body to parent axes) of `angle` about a fixed unit `axis`.
pub fn rotation<D: Real>(axis: [f64; 3], angle: D) -> M3<D> {
    transpose(&rotation_about_axis(axis, angle))
}

/// `R_C = R_y(psi) R_x(phi) R_z(-theta)`: the stance leg's axes in the slope frame.
pub fn stance_rotation<D: Real>(psi: D, phi: D, theta: D) -> M3<D> {
    let yr = mat_mul(&rotation([0.0, 1.0, 0.0], psi), &rotation([1.0, 0.0, 0.0], phi));
    mat_mul(&yr, &rotation([0.0, 0.0, -1.0], theta))
}

/// Euler angles `(psi, phi, theta)` of a leg's axes `r = R_y(psi) R_x(phi) R_z(-theta)`.
pub fn euler_angles<D: Real>(r: &M3<D>) -> (D, D, D) {
    let psi = r[0][2].atan2(r[2][2]);
    let phi = -r[1][2].asin();
    let theta = (-r[1][0]).atan2(r[1][1]);
    (psi, phi, theta)
}

/// Euler rates `(psi', phi', theta')` from the stance leg's body rates (module doc).
pub fn euler_rates<D: Real>(angles: (D, D, D), wb: V3<D>) -> [D; 3] {
    let (_, phi, theta) = angles;
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = phi.sin_cos();
    let psi_d = (wb[1] * ct - wb[0] * st) / cp;
    [psi_d, wb[0] * ct + wb[1] * st, -wb[2] - psi_d * sp]
}

/// Body rates of the stance leg from the Euler rates (module doc).
pub fn body_rates<D: Real>(angles: (D, D, D), rates: [D; 3]) -> V3<D> {
    let (_, phi, theta) = angles;
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = phi.sin_cos();
    let [psi_d, phi_d, theta_d] = rates;
    [-(psi_d * cp * st) + phi_d * ct, psi_d * cp * ct + phi_d * st, -(psi_d * sp) - theta_d]
}

fn inertia_about(m: f64, d: V3<f64>) -> M3<f64> {
    let d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    std::array::from_fn(|i| std::array::from_fn(|j| m * ((i == j) as u8 as f64 * d2 - d[i] * d[j])))
}

fn add3(a: &M3<f64>, b: &M3<f64>) -> M3<f64> {
    std::array::from_fn(|i| std::array::from_fn(|j| a[i][j] + b[i][j]))
}

/// The leg's rotational inertia about its mass centre in its own axes: McGeer's radii of
/// gyration about the leg axis (`r_gyr_x`), fore/aft (`r_gyr_y`) and the hip axle (`r_gyr_z`).
pub(crate) fn leg_inertia(g: &Geometry) -> M3<f64> {
    let m = g.m_leg;
    [
        [m * g.r_gyr_y * g.r_gyr_y, 0.0, 0.0],
        [0.0, m * g.r_gyr_x * g.r_gyr_x, 0.0],
        [0.0, 0.0, m * g.r_gyr_z * g.r_gyr_z],
    ]
}

pub(crate) fn revolute(axis: [f64; 3], at: V3<f64>) -> Joint {
    Joint { kind: JointKind::Revolute { axis }, placement: Transform::translation(at) }
}

/// The stance leg's mass centre (leg and hip mass together) and inertia about it.
pub(super) fn stance_body(g: &Geometry) -> (f64, V3<f64>, M3<f64>) {
    let leg = [g.dy, g.c, g.dz];
    let hip = [0.0, 1.0, 0.5 * g.w_hip];
    let m = g.m_leg + g.m_t;
    let com: V3<f64> = std::array::from_fn(|k| (g.m_leg * leg[k] + g.m_t * hip[k]) / m);
    let rel = |p: V3<f64>| -> V3<f64> { std::array::from_fn(|k| p[k] - com[k]) };
    let inertia =
        add3(&add3(&leg_inertia(g), &inertia_about(g.m_leg, rel(leg))), &inertia_about(g.m_t, rel(hip)));
    (m, com, inertia)
}

/// The swing leg's mass, mass centre from the hinge and inertia about it (its own axes).
pub(super) fn swing_body(g: &Geometry) -> (f64, V3<f64>, M3<f64>) {
    (g.m_leg, [g.dy, g.c - 1.0, -g.dz], leg_inertia(g))
}

/// The walker's tree: fixed on the stance foot (`floating = false`: `q = (psi, phi, theta_C,
/// q_rel)`), or free in translation for the impact (`floating = true`: three prismatic
/// joints first, `q = (x, y, z, psi, phi, theta_C, q_rel)`), with the swing foot as a point
/// contact.
pub fn build_tree(g: &Geometry, floating: bool) -> Result<Model, TreeError> {
    let (mut model, roll) = foot_frames(g, floating)?;
    let (m, com, inertia) = stance_body(g);
    let stance =
        model.add_body(Some(roll), revolute([0.0, 0.0, -1.0], [0.0; 3]), "stance leg", m, com, inertia)?;
    let (m_swing, swing_com, swing_inertia) = swing_body(g);
    let swing = model.add_body(
        Some(stance),
        revolute([0.0, 0.0, -1.0], [0.0, 1.0, g.w_hip]),
        "swing leg",
        m_swing,
        swing_com,
        swing_inertia,
    )?;
    model.add_contact(Contact {
        name: "swing foot".into(),
        body: swing,
        centre: [0.0, -1.0, 0.0],
        radius: 0.0,
        normal: [0.0, 1.0, 0.0],
        rows: ContactRows::Spatial,
    })?;
    Ok(model)
}

/// The start of a walker's tree on the slope (gravity along `(sin gamma, -cos gamma, 0)`):
/// three prismatic joints when `floating` (the impact tree), then the massless yaw frame about
/// `y` and roll frame about the yawed `x` at the stance foot; returns the model and the roll
/// frame, on which the stance leg's pitch joint hangs.
pub(crate) fn foot_frames(g: &Geometry, floating: bool) -> Result<(Model, usize), TreeError> {
    let (sg, cg) = g.slope.sin_cos();
    let mut model = Model::new([sg, -cg, 0.0]);
    let zero = [[0.0; 3]; 3];
    let mut parent = None;
    if floating {
        for (k, name) in ["x", "y", "z"].iter().enumerate() {
            let mut axis = [0.0; 3];
            axis[k] = 1.0;
            let joint = Joint { kind: JointKind::Prismatic { axis }, placement: Transform::identity() };
            parent = Some(model.add_body(parent, joint, name, 0.0, [0.0; 3], zero)?);
        }
    }
    let yaw = model.add_body(parent, revolute([0.0, 1.0, 0.0], [0.0; 3]), "yaw", 0.0, [0.0; 3], zero)?;
    let roll = model.add_body(Some(yaw), revolute([1.0, 0.0, 0.0], [0.0; 3]), "roll", 0.0, [0.0; 3], zero)?;
    Ok((model, roll))
}

/// Tree coordinates `(q, q')` of a state `[theta_C, phi, psi, theta_F, omega_x, omega_y,
/// Omega_C, Omega_F]`: McGeer's rates about the leg axis, fore/aft and the hip axle are the
/// body rates `(w_by, w_bx, -w_bz)`; `Omega_F` is the swing leg's rate about the axle.
pub fn tree_coordinates<D: Real>(x: &[D; 8]) -> ([D; 4], [D; 4]) {
    let [theta, phi, psi, theta_f, om_x, om_y, om_c, om_f] = *x;
    let rates = euler_rates((psi, phi, theta), [om_y, om_x, -om_c]);
    ([psi, phi, theta, theta_f - theta], [rates[0], rates[1], rates[2], om_f - om_c])
}

/// `x' = f(x)`: the tree's forward dynamics (CRBA and Cholesky) and the body accelerations of
/// both legs; NaN where the mass matrix is singular (roll at 90 degrees).
pub fn field<D: Real>(model: &Model, x: &[D; 8]) -> [D; 8] {
    let (q, v) = tree_coordinates(x);
    with_data::<D, _>(model, |data| {
        let zero = [D::zero(); 4];
        let qdd: [D; 4] = match forward_dynamics_crba(model, data, &q, &v, &zero) {
            Ok(a) => std::array::from_fn(|k| a[k]),
            Err(_) => return [c(f64::NAN); 8],
        };
        if body_accelerations(model, data, &qdd).is_err() {
            return [c(f64::NAN); 8];
        }
        let a = data.acc[STANCE_LEG].ang;
        let a_f = data.acc[SWING_LEG].ang;
        [v[2], v[1], v[0], v[2] + v[3], a[1], a[0], -a[2], -a_f[2]]
    })
}

/// The swing foot's position in the slope frame (stance foot at the origin).
pub fn swing_foot<D: Real>(w_hip: f64, x: &[D; 8]) -> V3<D> {
    let r_c = stance_rotation(x[2], x[1], x[0]);
    let r_f = mat_mul(&r_c, &rotation([0.0, 0.0, -1.0], x[3] - x[0]));
    let hip = mul(&r_c, [c(0.0), c(1.0), c(w_hip)]);
    let down = mul(&r_f, [c(0.0), c(-1.0), c(0.0)]);
    std::array::from_fn(|k| hip[k] + down[k])
}

/// The stance hip's position in the slope frame.
pub fn stance_hip<D: Real>(x: &[D; 8]) -> V3<D> {
    mul(&stance_rotation(x[2], x[1], x[0]), [c(0.0), c(1.0), c(0.0)])
}

/// Heel strike (McGeer 1991, Sec. 3): a plastic impulse at the swing foot, solved by the core
/// on the tree free in translation, keeps the whole machine's angular momentum about the
/// heel-strike point and the trailing leg's about the hip axle; the old stance foot leaves
/// the ground. The legs swap and the state is reflected in the sagittal plane (`z -> -z`), so
/// that the next step is described as this one: yaw, roll and the rates about the leg axis
/// and fore/aft change sign, the pitch angles and rates do not.
pub fn heel_strike<D: Real>(impact: &Model, x: &[D; 8]) -> [D; 8] {
    let (q, v) = tree_coordinates(x);
    let zero = D::zero();
    let q7 = [zero, zero, zero, q[0], q[1], q[2], q[3]];
    let v7 = [zero, zero, zero, v[0], v[1], v[2], v[3]];
    let solved = with_data::<D, _>(impact, |data| {
        impulse_solve(impact, data, &q7, &v7, &[Constraint::Contact(0)], None)
            .map(|(vp, _)| -> [D; 7] { std::array::from_fn(|k| vp[k]) })
    });
    let Ok(vp) = solved else {
        return [c(f64::NAN); 8];
    };
    post_impact(x, [vp[3], vp[4], vp[5]], vp[6])
}

/// The reflected, leg-swapped state from the pre-impact angles and the post-impact Euler
/// rates and hinge rate.
pub fn post_impact<D: Real>(x: &[D; 8], euler_plus: [D; 3], q_rel_plus: D) -> [D; 8] {
    let [theta, phi, psi, theta_f, ..] = *x;
    let q_rel = theta_f - theta;
    let wc = body_rates((psi, phi, theta), euler_plus);
    // the swing leg's body rates: the stance leg's turned into the swing axes, plus the hinge
    let r_rel = rotation([0.0, 0.0, -1.0], q_rel);
    let wf_in = crate::mech::multibody::spatial::tmul(&r_rel, wc);
    let wf = [wf_in[0], wf_in[1], wf_in[2] - q_rel_plus];
    let r_f = mat_mul(&stance_rotation(psi, phi, theta), &r_rel);
    let (psi_n, phi_n, theta_n) = euler_angles(&r_f);
    [theta_n, -phi_n, -psi_n, theta_n - q_rel, -wf[1], -wf[0], -wf[2], -wc[2]]
}
