//! Whole-body inverse dynamics of the nine-segment model on a trial ([`TrialMotion`]): every
//! joint moment at every frame, through single and double support, two ways.
//!
//! The model's Newton-Euler pass (RNEA) at the measured `(q, v, q'')` with no ground gives on
//! the floating base's rows the ground wrench the motion needs: the total force `(F_x, F_y)`
//! and its moment about the hip centre, so about the origin `M = tau_th + x_o F_y - y_o F_x`.
//! That is the model's whole-body Newton-Euler check against the sum of the plates.
//!
//! 1. **Plates**: each foot takes its plate load (moved with the foot: the wrench is carried by
//!    the model ankle's offset from the measured ankle, `M' = M + d_x F_y - d_y F_x`), and the
//!    RNEA with these external forces gives the moments. The floating base's rows are then the
//!    residual force and moment that the plates leave unexplained.
//! 2. **Kinematics alone**: in single support the stance foot takes the whole wrench. In
//!    double support each foot's centre of pressure is put at its contact (the heel point on the
//!    heel, the middle of heel and ball when flat, the toe tip on the toes), which splits the
//!    vertical force by the moment, `M = x_T F_Ty + x_L F_Ly`; the horizontal force is split
//!    by a smooth transition, the trailing foot's share `s = 1 - (3 w^2 - 2 w^3)` with `w` the
//!    fraction of double support gone (after the smooth transition assumption of Ren, Jones &
//!    Howard 2008, J Biomech 41:2750-2759). The base rows then vanish.
//!
//! Phases of each foot: in stance from foot strike to foot off (the trial's events); on the heel
//! while the rear foot points up more than [`FLAT_TOLERANCE`], on the toes while it points down
//! more, flat between. Toe joints are locked (the trial has no toe marker).

use crate::human::error::Result;
use crate::human::nine_segment::{FootContact, NU, NineSegment, Phase};
use crate::human::trial_motion::TrialMotion;
use crate::mech::multibody::spatial::Force;
use crate::mech::multibody::{contact_point, inverse_dynamics, point_position};

/// Rear-foot angle \[rad\] within which a foot in stance counts as flat.
pub const FLAT_TOLERANCE: f64 = 0.05;

/// A ground wrench on one foot: `(F_x, F_y)` \[N\] and the moment about the origin [N m].
pub type Wrench = [f64; 3];

/// One frame of the whole-body inverse dynamics.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameInverse {
    pub time: f64,
    pub phase: Phase,
    /// Trailing foot's share of the horizontal force in double support (kinematics alone),
    /// else NaN.
    pub share: f64,
    /// The ground wrench the motion needs (model) and the plates' sum.
    pub model_grf: Wrench,
    pub plates_grf: Wrench,
    /// Each foot's wrench (left, right), by kinematics alone.
    pub feet_kinematic: [Wrench; 2],
    /// Joint moments [N m] (model coordinates: hip, knee, ankle, toe, left then right), with the
    /// plates and with kinematics alone.
    pub moments_plates: [f64; NU],
    pub moments_kinematic: [f64; NU],
    /// Base rows left over with the plates: force \[N\] and moment about the hip centre [N m].
    pub residual_plates: [f64; 3],
}

/// The whole trial.
#[derive(Debug, Clone, PartialEq)]
pub struct WholeBodyInverse {
    pub mass_kg: f64,
    pub frames: Vec<FrameInverse>,
}

fn smoothstep(w: f64) -> f64 {
    let w = w.clamp(0.0, 1.0);
    w * w * (3.0 - 2.0 * w)
}

/// The contact of foot `side` at frame `i`.
pub fn foot_contact(motion: &TrialMotion, side: usize, i: usize) -> FootContact {
    if !motion.in_stance(side, motion.time[i]) {
        return FootContact::Off;
    }
    let q = &motion.q[i];
    let angle: f64 = q[2] + (0..3).map(|j| q[3 + 4 * side + j]).sum::<f64>();
    if angle > FLAT_TOLERANCE {
        FootContact::Heel
    } else if angle < -FLAT_TOLERANCE {
        FootContact::Toe
    } else {
        FootContact::Flat
    }
}

/// The ground wrench that `(q, v, q'')` needs: the floating base's rows of the RNEA with no
/// ground, as force and moment about the origin. Leaves kinematics at `q` in `model.data`.
pub fn ground_wrench(model: &mut NineSegment, q: &[f64], v: &[f64], a: &[f64]) -> Result<Wrench> {
    let tau = inverse_dynamics(&model.tree.model, &mut model.data, q, v, a, None)?;
    let f = [tau[0], tau[1]];
    Ok([f[0], f[1], tau[2] + q[0] * f[1] - q[1] * f[0]])
}

/// The joint moments that `(q, v, q'')` needs with the feet's ground wrenches `feet` (left,
/// right), and the base rows left over (force, and moment about the hip centre). A foot's
/// wrench acts on its toes when it stands on them ([`FootContact::Toe`]), else on the rear
/// foot; with the toes locked the toe moment is then what the locked joint carries.
pub fn moments_under(
    model: &mut NineSegment,
    q: &[f64],
    v: &[f64],
    a: &[f64],
    phase: &Phase,
    feet: &[Wrench; 2],
) -> Result<([f64; NU], [f64; 3])> {
    let act = model.actuated();
    let mut fe = vec![Force::<f64>::zero(); model.tree.model.nb()];
    for (s, w) in feet.iter().enumerate() {
        let leg = &model.tree.legs[s];
        let on = if phase.feet[s] == FootContact::Toe { leg.toes } else { leg.foot };
        fe[on] = Force { ang: [0.0, 0.0, w[2]], lin: [w[0], w[1], 0.0] };
    }
    let tau = inverse_dynamics(&model.tree.model, &mut model.data, q, v, a, Some(&fe))?;
    Ok((std::array::from_fn(|k| tau[act[k]]), [tau[0], tau[1], tau[2]]))
}

/// The centre of pressure that kinematics alone gives a foot in contact `c` (after kinematics):
/// the x of its heel point on the heel, of the middle of heel and ball when flat, of its toe
/// tip on the toes.
fn cop_of_contact(model: &NineSegment, side: usize, c: FootContact) -> f64 {
    let (m, d, leg) = (&model.tree.model, &model.data, &model.tree.legs[side]);
    match c {
        FootContact::Heel => contact_point(m, d, leg.heel)[0],
        FootContact::Toe => contact_point(m, d, leg.toe_tip)[0],
        _ => 0.5 * (contact_point(m, d, leg.heel)[0] + contact_point(m, d, leg.ball)[0]),
    }
}

/// The plate load of foot `side` at frame `i` moved with the foot (after kinematics at the
/// frame's `q`): the wrench is carried by the model ankle's offset `d` from the measured ankle,
/// `M' = M + d_x F_y - d_y F_x`.
pub fn plate_wrench(model: &NineSegment, motion: &TrialMotion, side: usize, i: usize) -> Wrench {
    let l = motion.plate_load[side][i];
    let p = point_position(&model.data, model.tree.legs[side].foot, [0.0; 3]);
    let d = [p[0] - motion.ankle[side][i][0], p[1] - motion.ankle[side][i][1]];
    [l[0], l[1], l[2] + d[0] * l[1] - d[1] * l[0]]
}

/// The whole-body inverse dynamics of `motion` on `model`.
pub fn whole_body_inverse(model: &mut NineSegment, motion: &TrialMotion) -> Result<WholeBodyInverse> {
    let legs = model.tree.legs;
    let mut frames = Vec::with_capacity(motion.len());
    for i in 0..motion.len() {
        let (q, v, a) = (&motion.q[i], &motion.v[i], &motion.a[i]);
        let t = motion.time[i];
        let phase =
            Phase { feet: [foot_contact(motion, 0, i), foot_contact(motion, 1, i)], toes_locked: true };
        let total = ground_wrench(model, q, v, a)?;
        let f = [total[0], total[1]];
        // kinematics alone: who carries the wrench
        let stance = [phase.feet[0] != FootContact::Off, phase.feet[1] != FootContact::Off];
        let mut feet = [[0.0; 3]; 2];
        let mut share = f64::NAN;
        let ankle =
            |d: &crate::mech::multibody::Data<f64>, s: usize| point_position(d, legs[s].foot, [0.0; 3]);
        match stance {
            [true, true] => {
                let last = |s: usize| {
                    motion.strikes[s].iter().rev().find(|&&x| x <= t).copied().unwrap_or(f64::NEG_INFINITY)
                };
                let trail = if last(0) <= last(1) { 0 } else { 1 };
                let lead = 1 - trail;
                let start = last(lead);
                let end = motion.offs[trail].iter().find(|&&x| x > t).copied().unwrap_or(t);
                let w = if end > start && start.is_finite() { (t - start) / (end - start) } else { 0.0 };
                share = 1.0 - smoothstep(w);
                // each foot's centre of pressure at its contact: the vertical split follows
                // from the moment, M = x_T F_Ty + x_L F_Ly on the ground y = 0
                let x = |s: usize| cop_of_contact(model, s, phase.feet[s]);
                let (xt, xl) = (x(trail), x(lead));
                let fty =
                    if (xt - xl).abs() > 1e-6 { (total[2] - xl * f[1]) / (xt - xl) } else { share * f[1] };
                let ftx = share * f[0];
                feet[trail] = [ftx, fty, xt * fty];
                feet[lead] = [f[0] - ftx, f[1] - fty, total[2] - xt * fty];
            }
            [true, false] => feet[0] = total,
            [false, true] => feet[1] = total,
            [false, false] => {
                // no foot in stance by the events: the lower ankle takes it
                let low = if ankle(&model.data, 0)[1] <= ankle(&model.data, 1)[1] { 0 } else { 1 };
                feet[low] = total;
            }
        }
        let plates: [Wrench; 2] = std::array::from_fn(|s| plate_wrench(model, motion, s, i));
        let (moments_plates, residual_plates) = moments_under(model, q, v, a, &phase, &plates)?;
        let (moments_kinematic, _) = moments_under(model, q, v, a, &phase, &feet)?;
        let plates_grf =
            [plates[0][0] + plates[1][0], plates[0][1] + plates[1][1], plates[0][2] + plates[1][2]];
        frames.push(FrameInverse {
            time: t,
            phase,
            share,
            model_grf: total,
            plates_grf,
            feet_kinematic: feet,
            moments_plates,
            moments_kinematic,
            residual_plates,
        });
    }
    Ok(WholeBodyInverse { mass_kg: motion.mass_kg, frames })
}

/// Joint moments in the gait lab's convention, per kg: hip flexion, knee flexion, ankle
/// plantarflexion positive (the model's knee and ankle coordinates turn the other way).
pub fn clinical_moments(u: &[f64; NU], mass_kg: f64) -> [[f64; 3]; 2] {
    std::array::from_fn(|s| [u[4 * s] / mass_kg, -u[4 * s + 1] / mass_kg, -u[4 * s + 2] / mass_kg])
}

impl WholeBodyInverse {
    /// Whole-body Newton check: RMS over the frames of the difference between the model's
    /// ground force and the plates' sum, `(F_x, F_y)`, in body weights (`g` = `gravity`).
    pub fn newton_rms_bw(&self, gravity: f64) -> [f64; 2] {
        let bw = self.mass_kg * gravity;
        let n = self.frames.len().max(1) as f64;
        std::array::from_fn(|k| {
            (self.frames.iter().map(|f| ((f.model_grf[k] - f.plates_grf[k]) / bw).powi(2)).sum::<f64>() / n)
                .sqrt()
        })
    }

    /// RMS difference [N m/kg] of each joint moment (hip, knee, ankle; left, right) between the
    /// plates and kinematics alone over the frames of double support.
    pub fn double_support_difference(&self) -> ([[f64; 3]; 2], usize) {
        let ds: Vec<&FrameInverse> = self.frames.iter().filter(|f| f.phase.double_support()).collect();
        let mut out = [[0.0; 3]; 2];
        for f in &ds {
            let p = clinical_moments(&f.moments_plates, self.mass_kg);
            let k = clinical_moments(&f.moments_kinematic, self.mass_kg);
            for s in 0..2 {
                for j in 0..3 {
                    out[s][j] += (p[s][j] - k[s][j]).powi(2);
                }
            }
        }
        let n = ds.len().max(1) as f64;
        for row in &mut out {
            for x in row.iter_mut() {
                *x = (*x / n).sqrt();
            }
        }
        (out, ds.len())
    }
}
