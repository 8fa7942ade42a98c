//! Heel strike of the roll-spring biped and the leg swap.
//!
//! The impact is `mcgeer-3d`'s (McGeer 1991, Sec. 3): a plastic impulse at the swing foot,
//! solved by the core on the tree free in translation with every joint free (a spring's
//! torque is finite, so it gives no impulse). The impulse acts on the machine at the swing
//! foot alone, and a free joint passes no moment about its axis, so the impact keeps
//! (Featherstone 2008, Sec. 11.3) the whole machine's angular momentum about the strike point
//! and, for each hip joint, the angular momentum about that joint's axis of the bodies on the
//! trailing side of it: the trailing leg's about its own roll axis at its hip (`beta_C`), the
//! trailing leg's about the axle line (`q_rel`; the hip mass on that line adds nothing,
//! McGeer's condition), and the trailing leg's with the hip mass about the leading leg's
//! roll axis at the far hip (`beta_F`).
//!
//! The reset swaps the legs and reflects the state in the sagittal plane (`M = diag(1, 1, -1)`,
//! rotations `R -> M R M`, body rates `w -> -M w`). The new stance leg is the old swing leg
//! and the new axle frame is the old swing pitch frame `P` (the axle's spin is free of mass,
//! so the gauge in which it pitches with the stance leg is kept): `M R_x(b) M = R_x(-b)` and
//! `M R_z(q) M = R_z(q)` give `beta_C+ = beta_F-`, `beta_F+ = beta_C-` (no sign change,
//! since positive roll is abduction on both sides) and `q_rel+ = -q_rel-`.

use super::tree::{PITCH_AXIS, ROLL_AXIS, frames, tree_coordinates};
use crate::mech::multibody::spatial::{add, tmul};
use crate::mech::multibody::{Constraint, Model, impulse_solve};
use crate::real::{Real, c};
use crate::walkers::mcgeer3d::tree::{body_rates, euler_angles, rotation, with_data};

/// The post-impact, leg-swapped and reflected state from the pre-impact state.
pub fn heel_strike<D: Real>(impact: &Model, x: &[D; 12]) -> [D; 12] {
    let (q, v) = tree_coordinates(x);
    let zero = D::zero();
    let q9 = [zero, zero, zero, q[0], q[1], q[2], q[3], q[4], q[5]];
    let v9 = [zero, zero, zero, v[0], v[1], v[2], v[3], v[4], v[5]];
    let solved = with_data::<D, _>(impact, |data| {
        impulse_solve(impact, data, &q9, &v9, &[Constraint::Contact(0)], None)
            .map(|(vp, _)| -> [D; 9] { std::array::from_fn(|k| vp[k]) })
    });
    let Ok(vp) = solved else {
        return [c(f64::NAN); 12];
    };
    post_impact(x, [vp[3], vp[4], vp[5]], [vp[6], vp[7], vp[8]])
}

/// The swapped, reflected state from the pre-impact angles, the post-impact Euler rates of
/// the stance leg and the post-impact hip rates `(beta_C', q_rel', beta_F')`.
pub fn post_impact<D: Real>(x: &[D; 12], euler_plus: [D; 3], hips_plus: [D; 3]) -> [D; 12] {
    let [theta, phi, psi, theta_f, ..] = *x;
    let (beta_c, q_rel, beta_f) = (x[8], theta_f - theta, x[9]);
    let [bc_rate, q_rate, bf_rate] = hips_plus;
    let zero = D::zero();
    // body rates down the chain: child = parent's turned into the child's axes + axis * rate
    let w_c = body_rates((psi, phi, theta), euler_plus);
    let w_a = add(tmul(&rotation(ROLL_AXIS, beta_c), w_c), [-bc_rate, zero, zero]);
    let w_p = add(tmul(&rotation(PITCH_AXIS, q_rel), w_a), [zero, zero, -q_rate]);
    let w_f = add(tmul(&rotation(ROLL_AXIS, beta_f), w_p), [-bf_rate, zero, zero]);
    let (psi_n, phi_n, theta_n) = euler_angles(&frames(x)[3]);
    [
        theta_n,
        -phi_n,
        -psi_n,
        theta_n - q_rel,
        -w_f[1],
        -w_f[0],
        -w_f[2],
        -w_f[2] - q_rate,
        beta_f,
        beta_c,
        bf_rate,
        bc_rate,
    ]
}
