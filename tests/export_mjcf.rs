//! `ambler export MODEL --mjcf`: the MJCF holds the walker's masses, its keyframe the gait's
//! start, and bad requests are refused with nothing written. (MuJoCo itself loads and walks
//! the file in python/tests/test_mujoco.py.)

use ambler::export::mjcf;
use ambler::gait::find_gaits;
use ambler::num::Options;
use ambler::walkers::{AnyWalker, Walker, build};
use std::process::Command;

fn attr(xml: &str, tag_start: &str, name: &str) -> Vec<f64> {
    let at = xml.find(tag_start).unwrap_or_else(|| panic!("no {tag_start}"));
    let rest = &xml[at..];
    let key = format!(" {name}=\"");
    let from = rest.find(&key).expect("attribute") + key.len();
    let to = rest[from..].find('"').expect("closing quote");
    rest[from..from + to].split_whitespace().map(|v| v.parse().expect("number")).collect()
}

#[test]
fn masses_add_up_and_the_keyframe_is_the_gaits_start() {
    let AnyWalker::Mech6(w) = build("mcgeer-kneed", &[]).unwrap() else { panic!("6-dimensional") };
    let gait =
        find_gaits(&w, Options::default()).gaits.into_iter().find(|g| g.stable).expect("a stable gait");
    let x = gait.fixed_point.state;
    let out = mjcf(&w, &x, "long-period").unwrap();
    // every mass of the model, once (McGeer's walker is scaled: total mass 1)
    let total: f64 =
        out.xml.match_indices("mass=\"").map(|(i, _)| attr(&out.xml[i - 1..], " mass", "mass")[0]).sum();
    let model_total: f64 = w.model.bodies.iter().map(|b| b.mass).sum();
    assert!((total - model_total).abs() < 1e-12, "{total} against {model_total}");
    // qpos: the hip where Ambler's stick figure has it, then each leg's hip and knee angles
    let qpos = attr(&out.xml, "<key ", "qpos");
    let (joints, _) = w.pose(&x);
    let hip = joints.iter().find(|j| j.name == "hip").unwrap().at;
    assert!((qpos[0] - hip[0]).abs() < 1e-12 && (qpos[1] - hip[1]).abs() < 1e-12);
    // leg A: stance thigh at theta_st + knee stop (0 here), its knee at the stop; leg B: the
    // swing thigh and the swing knee's relative angle
    assert_eq!(&qpos[2..], &[x[0], 0.0, x[1], x[2] - x[1]]);
    assert_eq!(out.leg_a, ["hip_a", "knee_a"]);
    assert!(out.xml.contains("joint name=\"lock_a\"") && out.xml.contains("active=\"true\""));
}

#[test]
fn straight_legs_have_no_knees_and_point_feet_a_small_ball() {
    let AnyWalker::Mech4(w) = build("compass-file", &[]).unwrap() else { panic!("4-dimensional") };
    let x = w.gait_seeds()[0];
    let out = mjcf(&w, &x, "seed").unwrap();
    assert!(!out.xml.contains("knee") && !out.xml.contains("<equality>"));
    let ball = attr(&out.xml, "<geom name=\"foot_a\"", "size")[0];
    assert!((ball - 0.01).abs() < 1e-15, "1% of the 1 m leg, got {ball}");
}

#[test]
fn controlled_walkers_are_refused() {
    let AnyWalker::Mech6(w) = build("torso", &[]).unwrap() else { panic!("6-dimensional") };
    let e = mjcf(&w, &w.gait_seeds()[0], "x").unwrap_err().to_string();
    assert!(e.contains("a torso held by a PD torque") && e.contains("passive walkers"), "{e}");
}

#[test]
fn bad_requests_fail_and_write_nothing() {
    let dir = std::env::temp_dir().join(format!("ambler-export-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let run = |args: &[&str]| Command::new(env!("CARGO_BIN_EXE_ambler")).args(args).output().unwrap();
    let txt = dir.join("walker.txt");
    let o = run(&["export", "mcgeer-kneed", "--mjcf", txt.to_str().unwrap()]);
    assert!(
        !o.status.success() && String::from_utf8_lossy(&o.stderr).contains("MJCF is written as FILE.xml")
    );
    let xml = dir.join("simplest.xml");
    let o = run(&["export", "simplest", "--mjcf", xml.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && err.contains("writes walkers from walker files"), "{err}");
    let o = run(&["export", "mcgeer-kneed", "--gait", "fast", "--mjcf", xml.to_str().unwrap()]);
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("no gait named 'fast'"));
    assert!(!txt.exists() && !xml.exists());
    let o = run(&["export", "mcgeer-kneed", "--mjcf", xml.to_str().unwrap()]);
    assert!(o.status.success() && xml.exists());
    std::fs::remove_dir_all(&dir).unwrap();
}
