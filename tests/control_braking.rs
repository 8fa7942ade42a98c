//! Issue 6, part 3: torso-lean braking (McGeer 1991, Sec. 4, eqs. 16-19) on the
//! compass gait with a held torso.

use ambler::control::step_energy;
use ambler::gait::{Gait, find_gaits};
use ambler::num::Options;
use ambler::walkers::{CompassGait, Walker};

const M_T: f64 = 5.0;
const C_T: f64 = 0.3;
const TOL_E: f64 = 1e-7;

fn walker(slope: f64, lean: f64) -> CompassGait {
    CompassGait::goswami(slope)
        .unwrap()
        .with_param("torso_mass", M_T)
        .unwrap()
        .with_param("torso_com", C_T)
        .unwrap()
        .with_param("torso_lean", lean)
        .unwrap()
}

fn stable(w: &CompassGait) -> Gait<4> {
    let s = find_gaits(w, Options::default());
    s.gaits.into_iter().find(|g| g.stable).expect("a stable gait")
}

/// Half the inter-leg angle at heel strike.
fn alpha0(g: &Gait<4>) -> f64 {
    let pre = g.fixed_point.stride.pre;
    0.5 * (pre[0] - pre[1])
}

#[test]
fn torso_lean_brakes_a_steeper_descent_as_mcgeer_estimates() {
    let gamma_g = 3f64.to_radians();
    let gamma = 3.5f64.to_radians();
    let free = walker(gamma_g, 0.0);
    let g0 = stable(&free);
    let a0 = alpha0(&g0);
    let m = free.weight() / free.g; // total mass
    // eq. 19 (with beta positive reclining): sin(beta) = (m / m_T) (l / c_T) (gamma - gamma_g)
    let beta = ((m / M_T) * (free.l / C_T) * (gamma - gamma_g)).asin();
    let braked = walker(gamma, beta);
    let g = stable(&braked);
    let fp = &g.fixed_point;
    let e = step_energy(&braked, &fp.state, &fp.stride);
    let a = alpha0(&g);
    // eq. 16-17: the work of T_H = -m_T g c_T sin(beta) over the stance leg's swing through
    // 2 alpha0 is -2 m_T g c_T sin(beta) alpha0 (exact at the symmetric fixed point)
    let w17 = 2.0 * M_T * braked.g * C_T * beta.sin() * a;
    assert!((e.swing_work + w17).abs() < 1e-9 * w17, "{} vs {}", e.swing_work, -w17);
    // the energy balance at the fixed point is exact: gravity in, collisions and brake out
    assert!((e.gravity_work + e.swing_work - e.collision_loss).abs() < TOL_E, "{e:?}");
    assert!(e.imbalance.abs() < TOL_E);
    // eq. 18: the brake takes the excess 2 m g l alpha0 (gamma - gamma_g) (small angles)
    let e18 = 2.0 * m * braked.g * braked.l * a * (gamma - gamma_g);
    assert!((w17 - e18).abs() < 0.02 * e18, "eq. 17 {w17} vs eq. 18 {e18}");
    // McGeer's estimate: the braked walker on gamma walks much like the free one on gamma_g
    // (measured: beta = 8.36 deg; alpha0 0.28504 free on 3 deg, 0.28305 braked on 3.5 deg,
    // 0.30023 unbraked on 3.5 deg)
    let unbraked = stable(&walker(gamma, 0.0));
    let (a_u, a_b) = (alpha0(&unbraked), a);
    assert!(
        (a_b - a0).abs() < 0.25 * (a_u - a0).abs(),
        "alpha0: free on gamma_g {a0}, braked {a_b}, unbraked {a_u}"
    );
}

#[test]
fn torso_mass_with_no_lean_is_a_heavier_hip() {
    let w = walker(0.05, 0.0);
    let h = CompassGait::goswami(0.05).unwrap().with_param("mh", 10.0 + M_T).unwrap();
    let (a, b) = (stable(&w), stable(&h));
    for i in 0..4 {
        assert!((a.fixed_point.state[i] - b.fixed_point.state[i]).abs() < 1e-12);
    }
    assert_eq!(w.torso_torque(), 0.0);
}
