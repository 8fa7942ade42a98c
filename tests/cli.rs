//! The `ambler` command from the outside: output, JSON, and bad input.

use std::process::{Command, Output};

fn ambler(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ambler")).args(args).output().expect("runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn models_lists_every_walker_with_its_paper() {
    let o = ambler(&["models"]);
    assert!(o.status.success());
    let s = stdout(&o);
    for name in ["rimless", "simplest", "compass", "compass-hussain"] {
        assert!(s.lines().any(|l| l.starts_with(name)), "{name} missing:\n{s}");
    }
    assert!(s.contains("Garcia") && s.contains("Goswami") && s.contains("McGeer"));
}

#[test]
fn show_lists_parameters_with_units_and_ranges() {
    let o = ambler(&["show", "compass"]);
    assert!(o.status.success());
    let s = stdout(&o);
    assert!(s.contains("mh") && s.contains("kg") && s.contains("(0, inf)") && s.contains("9.81"));
}

#[test]
fn cycle_json_has_both_gaits_with_named_state() {
    let o = ambler(&["cycle", "simplest", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["model"], "simplest");
    assert_eq!(v["parameters"]["slope"], 0.009);
    let gaits = v["gaits"].as_array().unwrap();
    assert_eq!(gaits.len(), 2);
    let long = gaits.iter().find(|g| g["name"] == "long-period").unwrap();
    // Garcia 1998: theta* = 0.20031090049 for the long-period gait at slope 0.009
    assert!((long["state"]["theta"].as_f64().unwrap() - 0.200_310_900_49).abs() < 1e-9);
    assert_eq!(long["stable"], true);
    assert_eq!(long["eigenvalues"].as_array().unwrap().len(), 4);
    assert!(long["period"].as_f64().unwrap() > 3.0);
}

#[test]
fn degrees_are_accepted_for_angles() {
    let o = ambler(&["cycle", "compass", "--set", "slope=3deg", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!((v["parameters"]["slope"].as_f64().unwrap() - 3f64.to_radians()).abs() < 1e-15);
}

#[test]
fn bad_input_is_named_with_a_nonzero_exit() {
    let cases: &[(&[&str], &str)] = &[
        (&["cycle", "walker9"], "unknown model 'walker9'; the built-in models are: rimless, simplest"),
        (&["cycle", "compass", "--set", "mass=3"], "has no parameter 'mass'; its parameters are: m, mh"),
        (&["cycle", "compass", "--set", "m=-1"], "'m' = -1 is outside its valid range (0, inf)"),
        (&["cycle", "simplest", "--set", "slope=100deg"], "outside its valid range"),
        (&["cycle", "simplest", "--set", "slope=abc"], "'abc' is not a number"),
        (&["cycle", "compass", "--set", "m=2deg"], "not an angle"),
        (&["cycle", "rimless", "--set", "spokes=7.5"], "whole number"),
        (&["cycle", "compass", "--set", "a=0.3", "--set", "b=0.3", "--set", "l=1"], "must equal a + b"),
        (&["cycle", "simplest", "--integrator", "leapfrog"], "unknown integrator 'leapfrog'"),
        (&["cycle", "simplest", "--tol", "0"], "--tol 0 is outside its valid range"),
        (&["simulate", "simplest", "--from", "theta=0.2"], "missing: theta_dot, phi, phi_dot"),
        (&["simulate", "simplest", "--from", "x=1"], "no state variable 'x'"),
        (&["simulate", "simplest", "--steps", "0"], "--steps 0 is outside"),
        (&["simulate", "simplest", "--from", "cycle:medium"], "no gait named 'medium'"),
    ];
    for (args, expected) in cases {
        let o = ambler(args);
        assert!(!o.status.success(), "{args:?} should fail");
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let e = stderr(&o);
        assert!(e.contains(expected), "{args:?}: expected '{expected}' in:\n{e}");
        assert!(!e.contains("panicked"), "{args:?} panicked: {e}");
    }
}

#[test]
fn uphill_is_an_answer_not_an_error() {
    let o = ambler(&["cycle", "simplest", "--set", "slope=-0.01"]);
    assert!(o.status.success());
    assert!(stdout(&o).contains("no gait found: the slope -0.01 rad is not downhill"));
}

#[test]
fn simulate_writes_csv_and_reports_the_outcome() {
    let dir = std::env::temp_dir().join(format!("ambler-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("steps.csv");
    let samples = dir.join("samples.csv");
    let o = ambler(&[
        "simulate",
        "compass",
        "--steps",
        "20",
        "--out",
        out.to_str().unwrap(),
        "--samples",
        samples.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("outcome: walked all 20 steps"));
    let csv = std::fs::read_to_string(&out).unwrap();
    let mut lines = csv.lines();
    assert!(lines.next().unwrap().starts_with("step,theta_st [rad],theta_sw [rad]"));
    assert_eq!(lines.count(), 20);
    let s = std::fs::read_to_string(&samples).unwrap();
    assert!(s.lines().count() > 100);
    // nothing temporary left behind
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains(".tmp"))
        .collect();
    assert!(leftovers.is_empty());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_fall_is_reported_not_an_error() {
    let o = ambler(&[
        "simulate",
        "simplest",
        "--from",
        "theta=0.3,theta_dot=-0.05,phi=0.6,phi_dot=0",
        "--steps",
        "5",
    ]);
    assert!(o.status.success());
    let s = stdout(&o);
    assert!(s.contains("outcome: fell in step 0 at t ="), "{s}");
    assert!(s.contains("hip hit the ground"));
}

#[test]
fn writing_into_a_missing_folder_fails_cleanly() {
    let o = ambler(&["simulate", "simplest", "--out", "/nonexistent-dir/x.csv"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("does not exist"));
}

/// Output discarded on a `/dev/null` opened for reading and writing (Python's
/// `subprocess.DEVNULL`, systemd's `StandardOutput=null`) is meant, and runs; only a closed
/// standard output is refused (`tests/fuzz_cli.rs` closes it).
#[test]
fn a_read_write_dev_null_is_accepted_as_standard_output() {
    let null = std::fs::File::options().read(true).write(true).open("/dev/null").unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_ambler"))
        .args(["cycle", "simplest"])
        .stdout(null)
        .output()
        .expect("runs");
    assert!(o.status.success(), "exit {:?}: {}", o.status.code(), stderr(&o));
}
