//! Three-dimensional inverse dynamics of one leg, Newton-Euler from the foot upwards, with the
//! joint moments resolved on the distal segment's axes as Vicon Plug-in Gait reports them
//! (Plug-in Gait Reference Guide, "Kinetic outputs": moments in the distal segment's frame;
//! the flexion/extension moment is the component about its lateral axis). Everything per kg
//! of body mass.
//!
//! For a segment of mass m, centre of mass c (acceleration a), angular velocity w and
//! acceleration alpha, inertia I about c, and a distal load (F_d, M_d) with F_d acting at D:
//!
//! `F_p = m (a - g) - F_d`,
//! `M_p = I alpha + w x (I w) - M_d - (D - c) x F_d - (P - c) x F_p`,
//!
//! where (F_p, M_p) is the load of the proximal segment on this one at its joint P (the
//! internal joint load). The foot's distal load is the ground reaction with its moment about
//! the lab origin (D = 0); each segment above takes minus the proximal load of the one below.
//! The segments are slender: `I = m (k L)^2 (E - u u^T)` with u the unit long axis (joint to
//! joint), so the inertia about the long axis is neglected (on the trial of the tests, giving
//! it a radius of gyration of 0.3 L moves no single-support peak by more than 1.3 %).
//!
//! Outputs, with s = -1 at the hip and +1 at the knee and ankle so that hip flexion, knee
//! flexion and ankle plantarflexion moments are positive as in the sagittal model: moment
//! `s M_p . l` with l the distal segment's lateral axis; force F_p; power `M_p . (w_distal -
//! w_proximal)`, the whole 3-D joint power.

use crate::biomech::anthropometry::{Anthropometry, SegmentParams};
use crate::biomech::inverse::GRAVITY;
use crate::biomech::segment_frames::{SegmentFrames, Track3};
use crate::biomech::vec3::{V3, add, cross, dot, norm, scale, sub, unit};

/// One leg in 3-D: joint centres and the frames of the segments, filtered.
#[derive(Debug, Clone)]
pub struct Leg3 {
    pub hip: Track3,
    pub knee: Track3,
    pub ankle: Track3,
    /// The foot's distal end (with the ankle, its centre of mass and length).
    pub toe: Track3,
    pub pelvis: SegmentFrames,
    pub thigh: SegmentFrames,
    pub shank: SegmentFrames,
    pub foot: SegmentFrames,
}

/// The ground reaction on one foot per kg of body mass, in lab axes: force \[N/kg\] and its
/// moment about the lab origin, free moment included \[N m/kg\].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Load3 {
    pub force: V3,
    pub moment: V3,
}

/// Per joint (hip, knee, ankle) at every sample.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Leg3Result {
    /// Flexion moment on the distal segment's lateral axis (signs as the module notes) [N m/kg].
    pub flexion_moment: [Vec<f64>; 3],
    /// The whole internal joint moment on the distal segment, lab axes [N m/kg].
    pub moment: [Vec<V3>; 3],
    /// The joint force on the distal segment, lab axes [N/kg].
    pub force: [Vec<V3>; 3],
    /// `M_p . (w_distal - w_proximal)` [W/kg].
    pub power: [Vec<f64>; 3],
}

struct Body<'a> {
    params: &'a SegmentParams,
    proximal: &'a Track3,
    distal: &'a Track3,
    frames: &'a SegmentFrames,
    length: f64,
}

impl Body<'_> {
    /// The proximal load from the distal one (the Newton-Euler step above) at sample `i`.
    fn proximal_load(&self, i: usize, gravity: V3, at: V3, f_d: V3, m_d: V3) -> (V3, V3) {
        let p = self.params;
        let m = p.mass_fraction;
        let (prox, dist) = (self.proximal, self.distal);
        let c = add(prox.p[i], scale(sub(dist.p[i], prox.p[i]), p.com_fraction));
        let a = add(prox.a[i], scale(sub(dist.a[i], prox.a[i]), p.com_fraction));
        let u = unit(sub(prox.p[i], dist.p[i]));
        let it = m * (p.gyration_fraction * self.length).powi(2);
        // I v = it (v - u (u . v)) for the slender segment
        let inertia = |v: V3| scale(sub(v, scale(u, dot(u, v))), it);
        let (w, al) = (self.frames.omega[i], self.frames.alpha[i]);
        let f_p = sub(scale(sub(a, gravity), m), f_d);
        let m_p = sub(
            sub(add(inertia(al), cross(w, inertia(w))), m_d),
            add(cross(sub(at, c), f_d), cross(sub(prox.p[i], c), f_p)),
        );
        (f_p, m_p)
    }
}

fn mean_length(a: &Track3, b: &Track3) -> f64 {
    let n = a.p.len().max(1);
    a.p.iter().zip(&b.p).map(|(p, q)| norm(sub(*p, *q))).sum::<f64>() / n as f64
}

/// Inverse dynamics of one leg; `up` is the lab's unit up axis and `load[i]` the ground
/// reaction on the foot at sample i.
pub fn inverse_dynamics_3d(leg: &Leg3, load: &[Load3], anthro: &Anthropometry, up: V3) -> Leg3Result {
    let n = load.len();
    let gravity = scale(up, -GRAVITY);
    let body = |params, proximal, distal, frames| Body {
        params,
        proximal,
        distal,
        frames,
        length: mean_length(proximal, distal),
    };
    let foot = body(&anthro.foot, &leg.ankle, &leg.toe, &leg.foot);
    let shank = body(&anthro.shank, &leg.knee, &leg.ankle, &leg.shank);
    let thigh = body(&anthro.thigh, &leg.hip, &leg.knee, &leg.thigh);
    // (distal frames, proximal frames, sign) per joint: hip, knee, ankle
    let joints =
        [(&leg.thigh, &leg.pelvis, -1.0), (&leg.shank, &leg.thigh, 1.0), (&leg.foot, &leg.shank, 1.0)];
    let mut r = Leg3Result::default();
    for j in 0..3 {
        r.flexion_moment[j] = Vec::with_capacity(n);
        r.moment[j] = Vec::with_capacity(n);
        r.force[j] = Vec::with_capacity(n);
        r.power[j] = Vec::with_capacity(n);
    }
    for (i, l) in load.iter().enumerate() {
        let (f_a, m_a) = foot.proximal_load(i, gravity, [0.0; 3], l.force, l.moment);
        let (f_k, m_k) = shank.proximal_load(i, gravity, leg.ankle.p[i], scale(f_a, -1.0), scale(m_a, -1.0));
        let (f_h, m_h) = thigh.proximal_load(i, gravity, leg.knee.p[i], scale(f_k, -1.0), scale(m_k, -1.0));
        for (j, (f, m)) in [(f_h, m_h), (f_k, m_k), (f_a, m_a)].into_iter().enumerate() {
            let (distal, proximal, sign) = joints[j];
            r.flexion_moment[j].push(sign * dot(m, distal.axes[i][1]));
            r.power[j].push(dot(m, sub(distal.omega[i], proximal.omega[i])));
            r.moment[j].push(m);
            r.force[j].push(f);
        }
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::biomech::segment_frames::SegmentFrames;

    fn still(p: V3, n: usize) -> Track3 {
        Track3 { p: vec![p; n], v: vec![[0.0; 3]; n], a: vec![[0.0; 3]; n] }
    }

    fn fixed_frames(n: usize) -> SegmentFrames {
        // anterior -y, lateral +x, proximal +z (the left side of the trial: walking towards -y)
        SegmentFrames {
            axes: vec![[[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]; n],
            omega: vec![[0.0; 3]; n],
            alpha: vec![[0.0; 3]; n],
        }
    }

    /// A leg standing still and straight, the whole body weight through a point ahead of the
    /// ankle: statics gives every joint moment in closed form.
    #[test]
    fn a_still_leg_under_a_forward_load_has_the_static_moments() {
        let n = 2;
        let (hip, knee, ankle, toe) = ([0.0, 0.0, 0.9], [0.0, 0.0, 0.5], [0.0, 0.0, 0.1], [0.0, -0.15, 0.0]);
        let f = frames_leg(n, hip, knee, ankle, toe);
        let a = Anthropometry::winter();
        // ground reaction of 9.81 N/kg upwards at the point (0, -0.1, 0), forward of the ankle
        let cop = [0.0, -0.1, 0.0];
        let force = [0.0, 0.0, GRAVITY];
        let load = vec![Load3 { force, moment: cross(cop, force) }; n];
        let r = inverse_dynamics_3d(&f, &load, &a, [0.0, 0.0, 1.0]);
        // The foot in equilibrium about the ankle P: M_p + (cop - P) x F + (c - P) x m g = 0;
        // about +x, (r x F)_x = r_y F_z for vertical forces.
        let g = GRAVITY;
        let foot_c = [0.0, -0.075, 0.05];
        let expect_ankle = -((cop[1] - ankle[1]) * g - (foot_c[1] - ankle[1]) * a.foot.mass_fraction * g);
        assert!(
            (r.flexion_moment[2][0] - expect_ankle).abs() < 1e-12,
            "{} vs {expect_ankle}",
            r.flexion_moment[2][0]
        );
        // Above the ankle the shank and thigh lie on the vertical through the joints, so their
        // weights add no moment and the knee and hip carry the same moment as the ankle.
        let knee_m = r.moment[1][0][0];
        let hip_m = r.moment[0][0][0];
        assert!((knee_m - r.moment[2][0][0]).abs() < 1e-12 && (hip_m - knee_m).abs() < 1e-12);
        // signs: knee flexion positive (+lateral), hip flexion positive (-lateral)
        assert!((r.flexion_moment[1][0] - knee_m).abs() < 1e-12);
        assert!((r.flexion_moment[0][0] + hip_m).abs() < 1e-12);
        // the hip force holds up the leg: the load less the leg's weight, downwards on the thigh
        let leg_mass = a.foot.mass_fraction + a.shank.mass_fraction + a.thigh.mass_fraction;
        assert!((r.force[0][0][2] - (leg_mass - 1.0) * g).abs() < 1e-12);
        assert!(r.power.iter().all(|p| p.iter().all(|x| *x == 0.0)));
    }

    fn frames_leg(n: usize, hip: V3, knee: V3, ankle: V3, toe: V3) -> Leg3 {
        Leg3 {
            hip: still(hip, n),
            knee: still(knee, n),
            ankle: still(ankle, n),
            toe: still(toe, n),
            pelvis: fixed_frames(n),
            thigh: fixed_frames(n),
            shank: fixed_frames(n),
            foot: fixed_frames(n),
        }
    }
}
