//! Several control inputs at once (McGeer 1991, eq. 25: hip torque, toe-off and pumping
//! together; issue 11, item 5): the linearisation in a vector of inputs, LQR with a gain row
//! per input, and footfall control taking the smallest change of inputs that places the foot.

use ambler::control::{Controller, Linearisation, footfall_law, linearise, lqr_design, run_controlled};
use ambler::gait::{Gait, find_gaits};
use ambler::num::Options;
use ambler::walkers::{CompassGait, Walker};
use std::process::Command;

fn gait<const N: usize, W: Walker<N>>(w: &W, name: &str) -> Gait<N> {
    let s = find_gaits(w, Options::default());
    s.gaits.into_iter().find(|g| g.name == name).unwrap_or_else(|| panic!("no {name} gait"))
}

fn names(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| s.to_string()).collect()
}

/// The LQR cost `sum x^T x + u^T u` of the linear closed loop from `x0` (Q = I, R = I).
fn linear_cost<const N: usize>(lin: &Linearisation<N>, k: &[[f64; N]], x0: &[f64; N]) -> f64 {
    let mut x = *x0;
    let mut cost = 0.0;
    for _ in 0..2000 {
        let u: Vec<f64> = k.iter().map(|row| -(0..N).map(|i| row[i] * x[i]).sum::<f64>()).collect();
        cost += x.iter().map(|v| v * v).sum::<f64>() + u.iter().map(|v| v * v).sum::<f64>();
        x = std::array::from_fn(|i| {
            (0..N).map(|j| lin.a[i][j] * x[j]).sum::<f64>()
                + (0..u.len()).map(|r| lin.b[r][i] * u[r]).sum::<f64>()
        });
    }
    cost
}

#[test]
fn hip_torque_and_toe_off_together_stabilise_goswamis_short_gait() {
    // Goswami 1998's compass gait on 3 degrees with a small toe-off: the short-period gait is
    // unstable; McGeer's pair of inputs, a hip torque through the step and the toe-off
    // impulse at its end, closes it.
    let w = CompassGait::goswami(3f64.to_radians()).unwrap().with_param("pushoff", 0.5).unwrap();
    let g = gait(&w, "short-period");
    assert!(!g.stable);
    let opts = Options::default();
    let one = linearise(&w, opts, &g.fixed_point, &names(&["hip_torque"]), 1e-6).unwrap();
    let two = linearise(&w, opts, &g.fixed_point, &names(&["hip_torque", "pushoff"]), 1e-6).unwrap();
    // the hip torque's column is the same whether or not the toe-off is also an input
    for i in 0..4 {
        assert!((two.b[0][i] - one.b[0][i]).abs() < 1e-12);
    }
    assert_eq!(two.u_star, vec![0.0, 0.5]);
    assert!(two.b[1].iter().any(|v| v.abs() > 1e-3), "the toe-off moves the next state: {:?}", two.b[1]);
    let d1 = lqr_design(&one, 1.0, 1.0).unwrap();
    let d2 = lqr_design(&two, 1.0, 1.0).unwrap();
    assert_eq!(d2.k.len(), 2);
    let rho = d2.closed_loop.iter().map(|m| m.value.norm()).fold(0.0, f64::max);
    assert!(rho < 1.0, "closed loop {rho}");
    // optimality: a second input can only lower the optimal cost, from any start
    for x0 in [[1e-3, 2e-3, 0.0, 0.0], [0.0, 0.0, 1e-3, -1e-3], [1e-3, -1e-3, 2e-3, 1e-3]] {
        let (c1, c2) = (linear_cost(&one, &d1.k, &x0), linear_cost(&two, &d2.k, &x0));
        assert!(c2 <= c1 * (1.0 + 1e-9), "two inputs cost {c2}, one input {c1}");
    }
    // the nonlinear walk from a perturbed start returns to the gait with both inputs at u*
    let mut x0 = g.fixed_point.state;
    x0[2] += 1e-3;
    let ctl = Controller::Lqr { u_star: two.u_star.clone(), x_star: two.x_star, k: d2.k.clone() };
    let run = run_controlled(&w, opts, &two.inputs, &x0, &ctl, 40).unwrap();
    assert!(run.stopped.is_none(), "{:?}", run.stopped);
    let last = run.steps.last().unwrap();
    assert!(last.state_error.unwrap() < 1e-9, "{:?}", last.state_error);
    assert!(last.input[0].abs() < 1e-8 && (last.input[1] - 0.5).abs() < 1e-8, "{:?}", last.input);
    assert!(run.steps.iter().any(|s| (s.input[1] - 0.5).abs() > 1e-6), "the toe-off was used");
    for s in &run.steps {
        assert!(s.energy.imbalance.abs() < 1e-7, "{:?}", s.energy);
    }
}

#[test]
fn footfall_with_two_inputs_takes_the_smallest_change() {
    // Goswami's compass gait on 3 degrees, long-period gait; the hip torque and a virtual
    // gravity field both act through the step and change its length.
    let w = CompassGait::goswami(3f64.to_radians()).unwrap();
    let g = gait(&w, "long-period");
    let opts = Options::default();
    let one = linearise(&w, opts, &g.fixed_point, &names(&["hip_torque"]), 1e-5).unwrap();
    let two = linearise(&w, opts, &g.fixed_point, &names(&["hip_torque", "virtual_gravity"]), 1e-5).unwrap();
    let (l1, l2) = (footfall_law(&one).unwrap(), footfall_law(&two).unwrap());
    // the law's direction places the foot: D . direction = 1
    let dd: f64 = two.d.iter().zip(&l2.direction).map(|(d, e)| d * e).sum();
    assert!((dd - 1.0).abs() < 1e-12, "{dd}");
    // least change: the hip torque alone is one way to place the foot, so the pair's change
    // is no larger
    let x = g.fixed_point.state;
    let target = 1.01 * two.step_length;
    let du1 = (l1.input(&x, target)[0] - one.u_star[0]).abs();
    let u2 = l2.input(&x, target);
    let du2 = ((u2[0] - two.u_star[0]).powi(2) + (u2[1] - two.u_star[1]).powi(2)).sqrt();
    assert!(du2 < du1, "two inputs change by {du2}, one by {du1}");
    // with Newton on the real stride the feet land on their footholds
    let mut at = 0.0;
    let holds: Vec<f64> = [1.0, 1.01, 0.99, 1.0, 1.01]
        .iter()
        .map(|k| {
            at += k * two.step_length;
            at
        })
        .collect();
    let ctl = Controller::Footfall { law: Box::new(l2), footholds: holds, exact: true };
    let run = run_controlled(&w, opts, &two.inputs, &x, &ctl, 10).unwrap();
    assert!(run.stopped.is_none(), "{:?}", run.stopped);
    assert_eq!(run.steps.len(), 5);
    for s in &run.steps {
        assert!((s.foothold - s.target.unwrap()).abs() < 1e-10, "step {}", s.step);
        assert_eq!(s.input.len(), 2);
    }
}

fn ambler(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_ambler")).args(args).output().unwrap()
}

#[test]
fn the_command_line_takes_a_list_of_inputs() {
    let base = ["control", "compass", "--set", "slope=3deg", "--set", "pushoff=0.5", "--lqr", "--steps", "3"];
    let mut args = base.to_vec();
    args.extend(["--input", "hip_torque,pushoff"]);
    let out = ambler(&args);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(text.contains("inputs hip_torque = 0.0000000000 N m, pushoff = 0.5000000000 N s"), "{text}");
    assert!(text.contains("dx_next/du(pushoff)") && text.contains("pushoff [N s]"), "{text}");
    let mut twice = base.to_vec();
    twice.extend(["--input", "pushoff,pushoff"]);
    let out = ambler(&twice);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("'pushoff' is given twice"), "{err}");
}
