//! Mass matrix, bias (velocity-product and gravity terms), accelerations, energy, the ground
//! reaction force and joint constraint torques, in the walker's coordinates.
//!
//! With body Jacobians `J_i` (world velocity of body `i`'s mass centre per coordinate rate)
//! and `a0_i` the velocity-product part of its acceleration, Lagrange's equations read
//! `sum_i m_i J_i^T (J_i q'' + a0_i - g) + sum_i I_i e_i e_i^T q'' = Q` (Greenwood,
//! "Principles of Dynamics", 2nd ed., Sec. 6.5; Kane's form of the same). The vector field
//! sums them over pairs of links instead of bodies ([`super::pairs`]); the body Jacobians are
//! formed only for the joint torques.

use super::kinematics::{
    LinkFrames, frames, point_position, point_velocity, slope_axes, velocity_product_acceleration,
};
use super::linalg::solve_spd_upper;
use super::model::{MAX_BODIES, MAX_COORDS, MAX_LINKS, Model};
use super::pairs::{mass_and_bias, momentum_rate};
use crate::real::{Real, c};

/// The state's link frames, the applied forces and the coordinate accelerations.
#[derive(Clone, Copy, Debug)]
pub struct Motion<D> {
    pub frames: LinkFrames<D>,
    /// Coordinate accelerations (a locked coordinate takes the one it follows).
    pub acc: [D; MAX_COORDS],
    /// Applied generalized forces on each link's angle (the actuators' torques).
    pub q_link: [D; MAX_LINKS],
}

/// Everything the field needs at one state, and what the checks reuse.
#[derive(Clone, Copy, Debug)]
pub struct Dynamics<D> {
    pub frames: LinkFrames<D>,
    /// Body Jacobians, `jac[i][c]` = d(velocity of body i)/d(rate of coordinate c).
    pub jac: [[[D; 2]; MAX_COORDS]; MAX_BODIES],
    /// Velocity-product accelerations of the bodies.
    pub a0: [[D; 2]; MAX_BODIES],
    /// Coordinate accelerations (a locked coordinate takes the one it follows).
    pub acc: [D; MAX_COORDS],
    /// Applied generalized forces on each link's angle (the actuators' torques).
    pub q_link: [D; MAX_LINKS],
}

/// Body Jacobians and velocity-product accelerations into `jac` and `a0` (zeroed).
#[inline]
fn jacobians<D: Real>(
    model: &Model,
    phase: usize,
    f: &LinkFrames<D>,
    jac: &mut [[[D; 2]; MAX_COORDS]; MAX_BODIES],
    a0: &mut [[D; 2]; MAX_BODIES],
) {
    let coord_of = &model.phases[phase].coord_of;
    let (t, _) = slope_axes(model);
    for (i, b) in model.bodies.iter().enumerate() {
        let cr = coord_of[model.root];
        jac[i][cr][0] += t[0] * model.radius;
        jac[i][cr][1] += t[1] * model.radius;
        let links = model.links_of_body(i);
        for &k in links {
            let v = f.along_d(k, b.com.ab[k]);
            let ck = coord_of[k];
            jac[i][ck][0] += v[0];
            jac[i][ck][1] += v[1];
        }
        a0[i] = velocity_product_acceleration(f, links, &b.com);
    }
}

/// The mass matrix (upper triangle) and the bias `h` of [`super::pairs`] in `phase` (a locked
/// coordinate gets a unit row and column and a zero bias), over the first `n` coordinates.
#[inline(always)]
fn mass_upper_and_bias<D: Real>(
    model: &Model,
    phase: usize,
    f: &LinkFrames<D>,
    n: usize,
) -> ([[D; MAX_COORDS]; MAX_COORDS], [D; MAX_COORDS]) {
    let (mut m, h) = mass_and_bias(&model.pairs, f, phase, model.gravity, n);
    for r in 0..n {
        if !model.pairs.free[phase][r] {
            m[r][r] = c(1.0);
        }
    }
    (m, h)
}

/// The mass matrix in `phase` (a locked coordinate gets a unit row and column).
pub fn mass_matrix<D: Real, const N: usize>(
    model: &Model,
    phase: usize,
    x: &[D; N],
) -> [[D; MAX_COORDS]; MAX_COORDS] {
    let n = N / 2;
    let f = frames(model, phase, x);
    let mut m = mass_upper_and_bias(model, phase, &f, n).0;
    for r in 0..n {
        for s in 0..r {
            m[r][s] = m[s][r];
        }
    }
    m
}

/// Solve the equations of motion of the passive mechanism, `M q'' = h`, at `x` in `phase`.
#[inline(always)]
pub fn motion<D: Real, const N: usize>(model: &Model, phase: usize, x: &[D; N]) -> Motion<D> {
    motion_with(model, phase, x, &[c::<D>(0.0); MAX_LINKS])
}

/// Solve the equations of motion `M q'' = h + Q` at `x` in `phase`, with `Q` the applied
/// torques `q_link` on each link's own angle (the actuators', through the walker's force
/// port), each added to the coordinate that drives its link in `phase`. The coordinate count
/// is `N / 2`, a constant, so the loops over coordinates unroll.
#[inline(always)]
pub fn motion_with<D: Real, const N: usize>(
    model: &Model,
    phase: usize,
    x: &[D; N],
    q_link: &[D; MAX_LINKS],
) -> Motion<D> {
    let n = N / 2;
    debug_assert_eq!(n, model.n);
    let frames = frames(model, phase, x);
    let (m, mut rhs) = mass_upper_and_bias(model, phase, &frames, n);
    let coord_of = &model.phases[phase].coord_of;
    for k in 0..model.nl() {
        rhs[coord_of[k]] += q_link[k];
    }
    let mut acc = solve_spd_upper(m, rhs, n);
    for r in 0..n {
        if !model.pairs.free[phase][r] {
            acc[r] = acc[model.pairs.master[phase][r]];
        }
    }
    Motion { frames, acc, q_link: *q_link }
}

impl<D: Real> Dynamics<D> {
    /// All zero, to be filled by [`accelerations_with`].
    #[inline]
    pub fn zero() -> Self {
        let z = c::<D>(0.0);
        Dynamics {
            frames: LinkFrames {
                u: [[z; 2]; MAX_LINKS],
                p: [[z; 2]; MAX_LINKS],
                angle: [z; MAX_LINKS],
                rate: [z; MAX_LINKS],
            },
            jac: [[[z; 2]; MAX_COORDS]; MAX_BODIES],
            a0: [[z; 2]; MAX_BODIES],
            acc: [z; MAX_COORDS],
            q_link: [z; MAX_LINKS],
        }
    }
}

/// Solve the equations of motion of the passive mechanism at `x` in `phase`, with the body
/// Jacobians.
#[inline]
pub fn accelerations<D: Real, const N: usize>(model: &Model, phase: usize, x: &[D; N]) -> Dynamics<D> {
    accelerations_with(model, phase, x, &[c::<D>(0.0); MAX_LINKS])
}

/// [`accelerations`] with the applied torques `q_link` on the link angles ([`motion_with`]).
#[inline]
pub fn accelerations_with<D: Real, const N: usize>(
    model: &Model,
    phase: usize,
    x: &[D; N],
    q_link: &[D; MAX_LINKS],
) -> Dynamics<D> {
    let mut d = Dynamics::zero();
    let Motion { frames, acc, q_link } = motion_with(model, phase, x, q_link);
    jacobians(model, phase, &frames, &mut d.jac, &mut d.a0);
    d.frames = frames;
    d.acc = acc;
    d.q_link = q_link;
    d
}

/// World accelerations of the bodies' mass centres.
#[inline]
fn body_accelerations<D: Real>(model: &Model, d: &Dynamics<D>) -> [[D; 2]; MAX_BODIES] {
    let mut out = d.a0;
    for i in 0..model.bodies.len() {
        for r in 0..model.n {
            out[i][0] += d.jac[i][r][0] * d.acc[r];
            out[i][1] += d.jac[i][r][1] * d.acc[r];
        }
    }
    out
}

/// The ground's force on the stance foot, world frame: `sum m_i (a_i - g)`, with
/// `sum m_i a_i` from `momentum_rate`.
pub fn ground_force<D: Real>(model: &Model, phase: usize, m: &Motion<D>) -> [D; 2] {
    let p = momentum_rate(&model.pairs, &m.frames, phase, &m.acc);
    [p[0], p[1] + model.total_mass() * model.gravity]
}

/// The generalized constraint force on link `link`'s own angle, `-(M q'' + h - Q)` restricted
/// to the bodies it carries: the torque a lock at the link's lower joint exerts on it, in the
/// sense of the link's own rotation (for a knee: the stop's torque on the thigh, negated).
pub fn joint_torque_residual<D: Real>(model: &Model, phase: usize, d: &Dynamics<D>, link: usize) -> D {
    let a = body_accelerations(model, d);
    let f = &d.frames;
    let coord_of = &model.phases[phase].coord_of;
    let mut r = c::<D>(0.0);
    for (i, b) in model.bodies.iter().enumerate() {
        let v = f.along_d(link, b.com.ab[link]);
        r += (v[0] * a[i][0] + v[1] * (a[i][1] + model.gravity)) * b.mass;
        if b.link == Some(link) {
            r += d.acc[coord_of[link]] * b.inertia;
        }
    }
    r - d.q_link[link]
}

/// Kinetic energy at `x` in `phase`.
pub fn kinetic_energy<D: Real, const N: usize>(model: &Model, phase: usize, x: &[D; N]) -> D {
    let f = frames(model, phase, x);
    let mut t = c::<D>(0.0);
    for b in &model.bodies {
        let v = point_velocity(model, &f, &b.com, model.root);
        t += (v[0] * v[0] + v[1] * v[1]) * (0.5 * b.mass);
        if let Some(k) = b.link {
            t += f.rate[k] * f.rate[k] * (0.5 * b.inertia);
        }
    }
    t
}

/// Potential energy, heights from the world origin (the stance contact at zero roll).
pub fn potential_energy<D: Real, const N: usize>(model: &Model, x: &[D; N]) -> D {
    let f = frames(model, 0, x);
    let mut v = c::<D>(0.0);
    for b in &model.bodies {
        v += point_position(model, &f, &b.com)[1] * (b.mass * model.gravity);
    }
    v
}

/// Kinetic plus potential energy.
pub fn energy<D: Real, const N: usize>(model: &Model, phase: usize, x: &[D; N]) -> D {
    kinetic_energy(model, phase, x) + potential_energy(model, x)
}

#[cfg(test)]
mod tests {
    //! The pair sums of [`super::super::pairs`] against the body sums they rearrange.
    use super::*;
    use crate::mech::{LeggedSpec, Segment, TorsoSpec};

    /// Agreement of two rearrangements of the same sums, relative to their size.
    const TOL_SUMS: f64 = 1e-12;

    fn spec(kneed: bool, torso: bool, radius: f64) -> LeggedSpec {
        let seg = |name: &str, length: f64, mass: f64, c: f64, w: f64, inertia: f64| Segment {
            name: name.into(),
            length,
            mass,
            c,
            w,
            inertia,
        };
        let segments = if kneed {
            vec![seg("thigh", 0.45, 0.7, 0.2, 0.03, 0.011), seg("shank", 0.55, 0.4, 0.25, -0.02, 0.007)]
        } else {
            vec![seg("leg", 1.0, 0.3, 0.4, 0.05, 0.02)]
        };
        LeggedSpec {
            hip_mass: 1.3,
            segments,
            foot_radius: radius,
            foot_centre: [radius + 0.01, 0.02],
            torso: torso.then_some(TorsoSpec {
                length: 0.6,
                mass: 0.9,
                c: 0.3,
                w: 0.04,
                inertia: 0.05,
                kp: 2.0,
                kd: 0.3,
                angle: 0.1,
            }),
            knee_stop: if kneed { 0.05 } else { 0.0 },
            gravity: 9.81,
            slope: 0.07,
        }
    }

    /// `M = sum m J^T J + sum I e e^T` and `h = sum m J^T (-a0 - g)` body by body.
    fn body_sums<const N: usize>(
        model: &Model,
        phase: usize,
        x: &[f64; N],
    ) -> ([[f64; MAX_COORDS]; MAX_COORDS], [f64; MAX_COORDS]) {
        let n = N / 2;
        let f = frames(model, phase, x);
        let mut jac = [[[0.0; 2]; MAX_COORDS]; MAX_BODIES];
        let mut a0 = [[0.0; 2]; MAX_BODIES];
        jacobians(model, phase, &f, &mut jac, &mut a0);
        let coord_of = &model.phases[phase].coord_of;
        let mut m = [[0.0; MAX_COORDS]; MAX_COORDS];
        let mut h = [0.0; MAX_COORDS];
        for (i, b) in model.bodies.iter().enumerate() {
            let e = [-a0[i][0], -a0[i][1] - model.gravity];
            for r in 0..n {
                h[r] += (jac[i][r][0] * e[0] + jac[i][r][1] * e[1]) * b.mass;
                for s in 0..n {
                    m[r][s] += (jac[i][r][0] * jac[i][s][0] + jac[i][r][1] * jac[i][s][1]) * b.mass;
                }
            }
            if let Some(k) = b.link {
                m[coord_of[k]][coord_of[k]] += b.inertia;
            }
        }
        (m, h)
    }

    fn states<const N: usize>() -> Vec<[f64; N]> {
        (0..5)
            .map(|j| std::array::from_fn(|i| (0.37 * (i + 1) as f64 + 1.1 * j as f64).sin() * 1.3))
            .collect()
    }

    fn check<const N: usize>(model: &Model) {
        let n = N / 2;
        for x in states::<N>() {
            for phase in 0..model.phases.len() {
                let (mb, hb) = body_sums(model, phase, &x);
                let f = frames(model, phase, &x);
                let hp = mass_upper_and_bias(model, phase, &f, n).1;
                let mp = mass_matrix(model, phase, &x);
                let scale = 1.0 + mb.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
                for r in 0..n {
                    if !model.is_free(phase, r) {
                        assert_eq!(hp[r], 0.0, "bias of locked coordinate {r}");
                        continue;
                    }
                    assert!((hp[r] - hb[r]).abs() <= TOL_SUMS * (scale + hb[r].abs()), "h[{r}]");
                    for s in 0..n {
                        if model.is_free(phase, s) {
                            assert!((mp[r][s] - mb[r][s]).abs() <= TOL_SUMS * scale, "M[{r}][{s}]");
                        }
                    }
                }
                // the ground force from the momentum rate against body by body
                let mo = motion(model, phase, &x);
                let d = accelerations(model, phase, &x);
                let a = body_accelerations(model, &d);
                let mut want = [0.0; 2];
                for (i, b) in model.bodies.iter().enumerate() {
                    want[0] += a[i][0] * b.mass;
                    want[1] += (a[i][1] + model.gravity) * b.mass;
                }
                let got = ground_force(model, phase, &mo);
                for j in 0..2 {
                    assert!((got[j] - want[j]).abs() <= TOL_SUMS * (1.0 + want[j].abs()), "force {j}");
                }
            }
        }
    }

    #[test]
    fn pair_sums_equal_body_sums() {
        for radius in [0.0, 0.3] {
            check::<4>(&Model::legged(&spec(false, false, radius)));
            check::<6>(&Model::legged(&spec(false, true, radius)));
            check::<6>(&Model::legged(&spec(true, false, radius)));
            check::<8>(&Model::legged(&spec(true, true, radius)));
        }
    }
}
