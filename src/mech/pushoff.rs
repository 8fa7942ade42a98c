//! Toe-off push-off: an impulse `P` from the ground on the trailing foot just before heel
//! strike (Kuo 2002, for the simplest walker; McGeer 1991, Sec. 4 and Fig. 14), then the
//! heel-strike collision, with the trailing foot free to leave the ground.
//!
//! Direction: `e` points from the trailing foot's contact point `c = C - R n` to the hip `h`
//! (for point feet, the trailing leg's axis), `f = (e_y, -e_x)` is `e` turned forward, and the
//! impulse is `P d` with `d = cos(beta) e + sin(beta) f` (`beta` > 0 turned forward). Its line
//! of action passes through the hip, as on the simplest walker (`walkers/simplest.rs`) and the
//! compass gait (`walkers/compass_pushoff.rs`): at `beta = 0` it is exactly an impulse at the
//! contact point, since `(h - c) x e = 0` gives `J_c^T e = J_h^T e` (the trailing leg is rigid
//! through the impact, its knee locked); at `beta != 0` it is the impulse `P d` at the contact
//! plus an ankle moment `|h - c| P sin(beta)` from the ground.
//!
//! Collision: the post-impact rates `w` (new coordinates, `v+ = T w`) solve
//!   T^T M T w = T^T M v- + (J_h T)^T P d
//! (`impact.rs`). This equals pushing first on the free (floating-base) mechanism,
//! `v' = v- + M_f^-1 J_h^T P d`, then the plastic collision `T^T M_f (T w - v') = 0`, since
//! `T^T M_f M_f^-1 J_h^T = (J_h T)^T` (the projection is linear); the closed-form compass gait
//! does it in that order, and `tests/mech_pushoff.rs` checks the two agree.
//!
//! Work: the kinetic energy the push adds to the free mechanism before the collision,
//!   W = Pi^T v- + Pi^T M_f^-1 Pi / 2,   Pi = J_h^T P d,
//! on the floating coordinates `q_f = (C_x, C_y, q)` (the stance arc's centre and the phase's
//! coordinates, knees locked): `Pi^T v- = P d . v_h-`.
//!
//! Validity (McGeer 1991, Sec. 4): the ground must push on the trailing foot, `P d . n >= 0`.

use super::impact::{ImpactResult, heel_strike_pushed};
use super::kinematics::{LinkFrames, frames, point_position, point_velocity, slope_axes};
use super::linalg::solve_spd;
use super::model::{MAX_COORDS, Model, Point};
use crate::real::{Real, c};

/// A push-off: impulse `P` [impulse unit] >= 0 and its angle `beta` \[rad\] from the trailing
/// foot's contact-to-hip direction, positive forward.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pushoff {
    pub impulse: f64,
    pub angle: f64,
}

/// Floating coordinates: the stance arc's centre, then the walker's coordinates.
const KF: usize = MAX_COORDS + 2;

impl Pushoff {
    /// The impulse vector `P d` (world frame) on the trailing foot at the state `x` in `phase`.
    pub fn vector<D: Real, const N: usize>(&self, model: &Model, phase: usize, x: &[D; N]) -> [D; 2] {
        let f = frames(model, phase, x);
        self.vector_at(model, &f)
    }

    fn vector_at<D: Real>(&self, model: &Model, f: &LinkFrames<D>) -> [D; 2] {
        let (_, n) = slope_axes(model);
        let centre = point_position(model, f, &Point::default());
        let hip = point_position(model, f, &model.hip);
        let r = model.radius;
        let h = [hip[0] - (centre[0] - r * n[0]), hip[1] - (centre[1] - r * n[1])];
        let len = (h[0] * h[0] + h[1] * h[1]).sqrt();
        let e = [h[0] / len, h[1] / len];
        let (sb, cb) = self.angle.sin_cos();
        [(e[0] * cb + e[1] * sb) * self.impulse, (e[1] * cb - e[0] * sb) * self.impulse]
    }

    /// The push-off's component along the slope normal (>= 0: the ground pushes).
    pub fn normal<D: Real, const N: usize>(&self, model: &Model, phase: usize, x: &[D; N]) -> D {
        let (_, n) = slope_axes(model);
        let p = self.vector(model, phase, x);
        p[0] * n[0] + p[1] * n[1]
    }

    /// Push-off then heel strike from `phase` (module docs).
    pub fn heel_strike<D: Real, const N: usize>(
        &self,
        model: &Model,
        phase: usize,
        x: &[D; N],
    ) -> ([D; N], ImpactResult<D>) {
        let p = self.vector(model, phase, x);
        heel_strike_pushed(model, phase, x, Some((&model.hip, p)))
    }

    /// Work of the push-off, `Pi^T v- + Pi^T M_f^-1 Pi / 2` (module docs).
    pub fn work<D: Real, const N: usize>(&self, model: &Model, phase: usize, x: &[D; N]) -> D {
        push_work(model, phase, x, self.vector(model, phase, x))
    }
}

/// Work of the world impulse `p` at the hip on the free mechanism at `x` in `phase`,
/// `Pi^T v- + Pi^T M_f^-1 Pi / 2` with `Pi = J_h^T p` (module docs).
pub fn push_work<D: Real, const N: usize>(model: &Model, phase: usize, x: &[D; N], p: [D; 2]) -> D {
    let (linear, half) = push_work_terms(model, phase, x, p);
    linear + half
}

/// The two terms of [`push_work`]: `p . v_h-` and `Pi^T M_f^-1 Pi / 2`.
pub fn push_work_terms<D: Real, const N: usize>(
    model: &Model,
    phase: usize,
    x: &[D; N],
    p: [D; 2],
) -> (D, D) {
    let f = frames(model, phase, x);
    let n = model.n;
    let nl = model.nl();
    let coord_of = &model.phases[phase].coord_of;
    let z = c::<D>(0.0);
    // floating-base Jacobian of a point: d(velocity)/d(C', q')
    let jac_of = |pt: &Point| {
        let mut jac = [[z; 2]; KF];
        jac[0][0] = c(1.0);
        jac[1][1] = c(1.0);
        for k in 0..nl {
            let v = f.along_d(k, pt.ab[k]);
            jac[2 + coord_of[k]][0] += v[0];
            jac[2 + coord_of[k]][1] += v[1];
        }
        jac
    };
    let m = n + 2;
    let mut a = [[z; KF]; KF];
    for b in &model.bodies {
        let jac = jac_of(&b.com);
        for r in 0..m {
            for s in 0..m {
                a[r][s] += (jac[r][0] * jac[s][0] + jac[r][1] * jac[s][1]) * b.mass;
            }
        }
        if let Some(k) = b.link {
            a[2 + coord_of[k]][2 + coord_of[k]] += b.inertia;
        }
    }
    for cdx in 0..n {
        if !(0..nl).any(|k| coord_of[k] == cdx) {
            a[2 + cdx][2 + cdx] = c(1.0);
        }
    }
    let jh = jac_of(&model.hip);
    let pi: [D; KF] = std::array::from_fn(|r| jh[r][0] * p[0] + jh[r][1] * p[1]);
    let dv = solve_spd(a, pi, m);
    let vh = point_velocity(model, &f, &model.hip, model.root);
    let half: D = (0..m).fold(z, |s, r| s + pi[r] * dv[r]) * 0.5;
    (p[0] * vh[0] + p[1] * vh[1], half)
}
