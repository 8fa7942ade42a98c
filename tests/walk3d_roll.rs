//! McGeer's 3-D biped with roll-spring hips (`mcgeer-3d-roll`): the invariants of its stance
//! and heel strike, the exact stride Jacobian, the stiff-spring limit and its gait.

use ambler::gait::{StrideMap, find_gaits};
use ambler::hybrid::{HybridModel, StepEnd, StepOptions, run_step, stride_options};
use ambler::mech::multibody::spatial::{cross, sub};
use ambler::num::{Integrator, Options};
use ambler::walkers::mcgeer3d_roll::tree::{frames, points};
use ambler::walkers::{McGeer3d, McGeer3dRoll, Walker};

type V3 = [f64; 3];

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn column(r: &[[f64; 3]; 3], j: usize) -> V3 {
    [r[0][j], r[1][j], r[2][j]]
}

fn tight() -> Options {
    Options { rtol: 1e-12, atol: 1e-12, ..Options::default() }
}

/// One step from `x` to heel strike: the pre-impact state, the reset state and the time.
fn step<W: Walker<N>, const N: usize>(w: &W, x: &[f64; N]) -> ([f64; N], [f64; N], f64) {
    let o = stride_options(tight(), w.step_time_limit());
    let mut integ = Integrator::new(o, N);
    let r = run_step(
        w,
        &mut integ,
        x,
        &StepOptions { time_limit: w.step_time_limit(), sample_dt: None, sensitivities: false },
    );
    match r.end {
        StepEnd::HeelStrike { pre, post, time, .. } => (pre, post, time),
        e => panic!("no heel strike: {e:?}"),
    }
}

/// A walker off the sagittal plane: wide hips, a lateral mass offset, springs away from zero.
fn lateral_walker(c_roll: f64) -> McGeer3dRoll {
    McGeer3dRoll::with(&[
        ("w_hip", 0.15),
        ("dz", 0.02),
        ("beta0_C", 0.02),
        ("step_width", 0.2),
        ("c_roll", c_roll),
    ])
    .unwrap()
}

/// A start with yaw, roll, both hip rolls and all rates non-zero, the swing foot on the slope.
fn lateral_start(w: &McGeer3dRoll) -> [f64; 12] {
    let mut x = [-0.2, 0.02, 0.2, 0.0, -0.05, -0.02, 0.28, 0.2, 0.01, -0.01, 0.3, -0.2];
    x[3] = w.swing_pitch_on_slope(&x);
    x
}

#[test]
fn stance_keeps_kinetic_gravity_and_spring_energy() {
    let w = lateral_walker(0.0);
    let x = lateral_start(&w);
    assert!(w.swing_foot(&x)[1].abs() < 1e-13);
    let (pre, _, _) = step(&w, &x);
    let (e0, e1) = (w.energy(0, &x), w.energy(0, &pre));
    assert!((e0 - e1).abs() < 1e-9, "energy {e0} -> {e1}");
    // the springs did work: the roll angles moved
    assert!((pre[8] - x[8]).abs() > 1e-3 && (pre[9] - x[9]).abs() > 1e-3, "{pre:?}");
}

#[test]
fn the_damper_takes_energy_out() {
    let w = McGeer3dRoll::with(&[]).unwrap();
    let gait = find_gaits(&w, Options::default()).gaits.into_iter().next().expect("the default gait");
    let x = gait.fixed_point.state;
    let (pre, _, _) = step(&w, &x);
    assert!(w.energy(0, &pre) < w.energy(0, &x) - 1e-3, "{} -> {}", w.energy(0, &x), w.energy(0, &pre));
}

/// The angular momentum of `bodies` (stance-tree indices) about the slope-frame point `p`.
fn momentum_about(w: &McGeer3dRoll, x: &[f64; 12], bodies: &[usize], p: V3) -> V3 {
    let d = w.kinematics(x);
    let mut l = [0.0; 3];
    for &i in bodies {
        let h = d.x_world[i].inv_apply_force(&d.inertia[i].mul_motion(&d.vel[i]));
        let about = sub(h.ang, cross(p, h.lin));
        for k in 0..3 {
            l[k] += about[k];
        }
    }
    l
}

/// Bodies of the stance tree: stance leg, axle, swing pitch frame, swing leg.
const STANCE: usize = 2;
const AXLE: usize = 3;
const PITCH: usize = 4;
const SWING: usize = 5;
const ALL: [usize; 4] = [STANCE, AXLE, PITCH, SWING];

/// The reset swaps the legs and reflects in `z` (impact.rs), under which an angular momentum
/// `L` becomes `-M L` and an axis `a` of a leg `M a` (`M = diag(1, 1, -1)`), so a component
/// `L . a` about a leg's axis changes sign; about the axle line (`a -> -M a`) it does not.
#[test]
fn heel_strike_keeps_the_momenta_of_the_free_joints() {
    let w = lateral_walker(0.0);
    let (pre, post, _) = step(&w, &lateral_start(&w));
    assert_eq!(post, w.heel_strike(&pre));
    let close = |what: &str, a: f64, b: f64| assert!((a - b).abs() < 1e-11, "{what}: {a} against {b}");
    // the whole machine about the strike point (the new stance foot)
    let l_pre = momentum_about(&w, &pre, &ALL, w.swing_foot(&pre));
    let l_post = momentum_about(&w, &post, &ALL, [0.0; 3]);
    close("whole machine x", l_post[0], -l_pre[0]);
    close("whole machine y", l_post[1], -l_pre[1]);
    close("whole machine z", l_post[2], l_pre[2]);
    let (f_pre, f_post) = (frames(&pre), frames(&post));
    let (p_pre, p_post) = (points(w.geometry.w_hip, &pre), points(w.geometry.w_hip, &post));
    // the trailing leg about its own roll axis at its hip (joint beta_C before, beta_F after)
    let before = dot(momentum_about(&w, &pre, &[STANCE], p_pre.stance_hip), column(&f_pre[0], 0));
    let after = dot(momentum_about(&w, &post, &[SWING], p_post.swing_hip), column(&f_post[3], 0));
    close("trailing leg about its roll axis", after, -before);
    // the trailing leg about the axle line (the hip mass on the line adds nothing)
    let before = dot(momentum_about(&w, &pre, &[STANCE, AXLE], p_pre.stance_hip), column(&f_pre[1], 2));
    let after =
        dot(momentum_about(&w, &post, &[AXLE, PITCH, SWING], p_post.stance_hip), column(&f_post[1], 2));
    close("trailing leg about the axle", after, before);
    // the trailing leg and the hip mass about the leading leg's roll axis at the far hip
    let before = dot(momentum_about(&w, &pre, &[STANCE, AXLE, PITCH], p_pre.swing_hip), column(&f_pre[3], 0));
    let after =
        dot(momentum_about(&w, &post, &[AXLE, PITCH, SWING], p_post.stance_hip), column(&f_post[0], 0));
    close("trailing side about the leading leg's roll axis", after, -before);
    // the impulse does act on the roll joints: their rates jump
    assert!((post[10] - pre[11]).abs() > 1e-2 && (post[11] - pre[10]).abs() > 1e-2, "{pre:?} -> {post:?}");
    // the roll angles swap (positive roll is abduction on both sides)
    assert_eq!([post[8], post[9]], [pre[9], pre[8]]);
}

#[test]
fn the_stride_jacobian_is_exact() {
    let w = lateral_walker(0.0);
    let x = lateral_start(&w);
    let mut map = StrideMap::new(&w, tight());
    let exact = map.stride_with_jacobian(&x).unwrap().jacobian.unwrap();
    let fd = map.jacobian_fd(&x, 1e-6).unwrap();
    let scale = exact.iter().flatten().fold(1.0f64, |m, v| m.max(v.abs()));
    for i in 0..12 {
        for j in 0..12 {
            let err = (exact[i][j] - fd[i][j]).abs();
            assert!(err < 1e-5 * scale, "J[{i}][{j}] = {} against differences {}", exact[i][j], fd[i][j]);
        }
    }
}

/// As `k_roll` grows, one stance from `mcgeer-3d`'s start (with the static deflections)
/// approaches the rigid walker's: the rigid part of the pre-impact state and the step time
/// differ by a deflection that falls with k (by 14x over the two decades).
#[test]
fn stiff_springs_approach_the_rigid_stance() {
    let rigid = McGeer3d::with(&[]).unwrap();
    let x8 = rigid.gait_seeds()[0];
    let (pre8, _, t8) = step(&rigid, &x8);
    let mut errors = Vec::new();
    for k in [1e2, 1e3, 1e4] {
        let w = McGeer3dRoll::with(&[("k_roll", k), ("c_roll", 0.0)]).unwrap();
        let mut x = [0.0; 12];
        x[..8].copy_from_slice(&x8);
        let mut x = w.static_deflection(&x);
        x[3] = w.swing_pitch_on_slope(&x);
        let (pre, _, t) = step(&w, &x);
        let err = (0..8).map(|i| (pre[i] - pre8[i]).abs()).fold((t - t8).abs(), f64::max);
        errors.push(err);
    }
    assert!(errors[0] < 0.05, "{errors:?}");
    assert!(errors[1] < errors[0] && errors[2] < errors[1] / 4.0, "error does not fall with k: {errors:?}");
    assert!(errors[2] < errors[0] / 10.0, "{errors:?}");
}

#[test]
fn no_hip_width_is_refused() {
    let e = McGeer3dRoll::with(&[("w_hip", 0.0)]).unwrap_err().to_string();
    assert!(e.contains("w_hip") && e.contains("(0, 1]"), "{e}");
    let e = McGeer3dRoll::with(&[("step_width", 0.9)]).unwrap_err().to_string();
    assert!(e.contains("step_width") && e.contains("w_hip + 0.5"), "{e}");
}

/// `ambler cycle mcgeer-3d-roll` finds its gait from `mcgeer-3d`'s, with eleven multipliers
/// besides the section's zero, each named.
#[test]
fn the_default_gait_is_found_from_the_rigid_one() {
    let w = McGeer3dRoll::with(&[]).unwrap();
    let search = find_gaits(&w, Options::default());
    assert!(!search.gaits.is_empty(), "{:?}", search.failures);
    let g = &search.gaits[0];
    assert_eq!(g.modes.len(), 12);
    let mut map = StrideMap::new(&w, Options::default());
    let next = map.stride(&g.fixed_point.state).unwrap().next;
    for i in 0..12 {
        assert!((next[i] - g.fixed_point.state[i]).abs() < 1e-8, "{i}: {next:?}");
    }
    let views: Vec<_> = g.modes.iter().map(|m| (m.value, m.vector.as_slice())).collect();
    let names = w.eigen_names(&views);
    assert_eq!(names.len(), 12);
    assert!(names.iter().all(|n| !n.is_empty()));
}

/// McGeer (1991), end of Sec. 3: "one could stabilise the cycle by varying the equilibrium
/// positions of the roll springs". Step-to-step LQR on the swing spring's equilibrium alone
/// (as the step width it aims the foot at) puts all eleven closed-loop multipliers inside the
/// unit circle, and a walk from a rolled start comes back to the gait, where the passive gait's
/// largest multiplier is 9.6.
#[test]
fn lqr_on_the_step_width_stabilises_the_gait() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_ambler"))
        .args(["control", "mcgeer-3d-roll", "--input", "step_width", "--lqr", "--steps", "12"])
        .args(["--perturb", "phi=1e-5", "--json"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let closed = v["design"]["closed_loop_eigenvalues"].as_array().unwrap();
    assert_eq!(closed.len(), 12);
    let rho = closed.iter().map(|z| z[0].as_f64().unwrap().hypot(z[1].as_f64().unwrap())).fold(0.0, f64::max);
    assert!(rho < 0.5, "closed-loop spectral radius {rho}");
    let steps = v["steps"].as_array().unwrap();
    assert_eq!(steps.len(), 12);
    let err: Vec<f64> = steps.iter().map(|s| s["state_error"].as_f64().unwrap()).collect();
    assert!((err[0] - 1e-5).abs() < 1e-12, "{err:?}");
    // the unstable passive gait would multiply the error by about 9.6 a step
    assert!(err.iter().all(|e| *e < 1e-2), "{err:?}");
    assert!(err[11] < 0.2 * err[0], "{err:?}");
    assert!(steps.iter().all(|s| !s["saturated"].as_bool().unwrap()));
}

/// The 3-D figure the animation draws is the tree's: its swing foot is the one heel strike
/// looks for, and seen from the side it is the side view's figure.
#[test]
fn the_3d_pose_is_the_trees() {
    let w = lateral_walker(0.0);
    let x = lateral_start(&w);
    let (joints, links) = w.pose_3d(&x).unwrap();
    let (side, side_links) = w.pose(&x);
    assert_eq!(links, side_links);
    for (j, s) in joints.iter().zip(&side) {
        assert_eq!(j.name, s.name);
        assert_eq!([j.at[0], j.at[1]], s.at);
    }
    assert_eq!(joints[3].at, w.swing_foot(&x));
    assert!(joints[3].at[1].abs() < 1e-12, "the start has the swing foot on the slope");
    // the axle is w_hip long, and the legs one leg length
    let len = |a: [f64; 3], b: [f64; 3]| sub(a, b).iter().map(|v| v * v).sum::<f64>().sqrt();
    assert!((len(joints[2].at, joints[1].at) - 0.15).abs() < 1e-12);
    assert!((len(joints[1].at, joints[0].at) - 1.0).abs() < 1e-12);
    assert!((len(joints[3].at, joints[2].at) - 1.0).abs() < 1e-12);
}
