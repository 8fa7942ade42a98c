//! Issue 6: `ambler contour`, McGeer 1991 Fig. 14 from the command line, and the push-off
//! validity margins reported by `ambler cycle`.

use std::process::{Command, Output};

fn ambler(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ambler")).args(args).output().expect("runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn contour_json_reports_speed_period_and_angle_per_gait() {
    let o = ambler(&[
        "contour",
        "simplest",
        "--set",
        "slope=0",
        "--x",
        "pushoff:0.01:0.03",
        "--y",
        "pushoff_angle:0:10deg",
        "--grid",
        "3x2",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["cells"].as_array().unwrap().len(), 6);
    assert!((v["y"]["hi"].as_f64().unwrap() - 10f64.to_radians()).abs() < 1e-15);
    let fams = v["families"].as_array().unwrap();
    assert_eq!(fams.len(), 2);
    for c in v["cells"].as_array().unwrap() {
        for f in fams {
            let g = &c["gaits"][f.as_str().unwrap()];
            // Kuo 2002 at beta = 0: P = v tan(alpha), v = -theta_dot, alpha = theta
            if c["y"].as_f64().unwrap() == 0.0 {
                let (th, thd) =
                    (g["state"]["theta"].as_f64().unwrap(), g["state"]["theta_dot"].as_f64().unwrap());
                assert!((-thd * th.tan() - c["x"].as_f64().unwrap()).abs() < 1e-9);
            }
            assert_eq!(g["admissible"], serde_json::json!(true));
            assert!(g["speed"].as_f64().unwrap() > 0.0 && g["period"].as_f64().unwrap() > 3.0);
        }
    }
}

#[test]
fn contour_writes_csv_and_maps() {
    let dir = std::env::temp_dir().join(format!("ambler-contour-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("cells.csv");
    let plots = dir.join("maps");
    let o = ambler(&[
        "contour",
        "simplest",
        "--set",
        "slope=0",
        "--x",
        "pushoff:0.01:0.03",
        "--y",
        "pushoff_angle:0:0.2",
        "--grid",
        "3x3",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        plots.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&csv).unwrap();
    // the axes carry their units (the parameters' own, `ambler show simplest`)
    assert!(
        text.starts_with(
            "pushoff [M sqrt(g l)],pushoff_angle [rad],gait,found,period [sqrt(l/g)],step_length [l],speed [l/sqrt(l/g)],theta [rad]"
        ),
        "{}",
        text.lines().next().unwrap()
    );
    assert_eq!(text.lines().count(), 1 + 9 * 2);
    for stem in ["short-period-speed", "long-period-period", "long-period-start-angle"] {
        let svg = std::fs::read_to_string(plots.join(format!("{stem}.svg"))).unwrap();
        assert!(svg.contains("<svg"), "{stem}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn contour_refuses_bad_input() {
    for (args, want) in [
        (vec!["--grid", "0x3"], "[1, 200]"),
        (vec!["--grid", "3by3"], "is not NxM"),
        (vec!["--x", "pushoff:0.01"], "is not NAME:LO:HI"),
        (vec!["--x", "push:0:0.1"], "has no parameter 'push'"),
        (vec!["--x", "pushoff:0.01:3"], "outside its valid range [0, 1]"),
        (vec!["--y", "pushoff:0.01:0.02"], "different parameters"),
    ] {
        let mut full = vec![
            "contour",
            "simplest",
            "--set",
            "slope=0",
            "--x",
            "pushoff:0.01:0.02",
            "--y",
            "pushoff_angle:0:0.1",
            "--grid",
            "2x2",
        ];
        for pair in args.chunks(2) {
            let at = full.iter().position(|a| *a == pair[0]).unwrap();
            full[at + 1] = pair[1];
        }
        let o = ambler(&full);
        assert!(!o.status.success(), "{full:?} should fail");
        assert!(stderr(&o).contains(want), "{full:?}: {}", stderr(&o));
    }
}

#[test]
fn cycle_reports_the_heel_strike_margins() {
    // docs/powered-walking.md: along the leg the heel strike compresses the leading leg while
    // P < v tan(2 alpha); at a level gait P = v tan(alpha), so the margin v sin 2a - P cos 2a
    // is positive
    let o = ambler(&["cycle", "simplest", "--set", "slope=0", "--set", "pushoff=0.02", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    for g in v["gaits"].as_array().unwrap() {
        let (a, speed) = (
            g["pre_impact_state"]["theta"].as_f64().unwrap().abs(),
            -g["pre_impact_state"]["theta_dot"].as_f64().unwrap(),
        );
        let m = g["impact"]["heel-strike compression margin [M sqrt(g l)]"].as_f64().unwrap();
        assert!((m - (speed * (2.0 * a).sin() - 0.02 * (2.0 * a).cos())).abs() < 1e-12);
        assert_eq!(g["impact_admissible"], serde_json::json!(true));
    }
    // the small-step pair past the fold region is inadmissible, and says so
    let o = ambler(&[
        "cycle",
        "simplest",
        "--set",
        "slope=0",
        "--set",
        "pushoff=0.02",
        "--set",
        "pushoff_angle=-0.05",
    ]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("warning: this gait's impulses are not physical"), "{text}");
}

#[test]
fn contour_over_impulse_energy_labels_its_axes() {
    // McGeer 1991 Fig. 14's axes: impulse energy (pushoff_work, in M g l) and direction
    let dir = std::env::temp_dir().join(format!("ambler-contour-work-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (csv, svg) = (dir.join("cells.csv"), dir.join("map.svg"));
    let common = [
        "contour",
        "simplest",
        "--set",
        "slope=0",
        "--x",
        "pushoff_work:1e-4:4e-4",
        "--y",
        "pushoff_angle:0:0.2",
        "--grid",
        "2x2",
    ];
    let mut args = common.to_vec();
    args.extend(["--out", csv.to_str().unwrap(), "--plot", svg.to_str().unwrap()]);
    let o = ambler(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with("pushoff_work [M g l],pushoff_angle [rad],gait,"), "{text}");
    let pic = std::fs::read_to_string(&svg).unwrap();
    assert!(pic.contains("pushoff_work [M g l]: work of the push-off per step"), "x label");
    assert!(pic.contains(">pushoff_angle [rad]<"), "y label: name and unit (the description is too long)");
    std::fs::remove_dir_all(&dir).unwrap();
    let mut args = common.to_vec();
    args.push("--json");
    let o = ambler(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["x"]["unit"], "M g l");
    assert!(v["x"]["description"].as_str().unwrap().contains("work of the push-off"));
    assert_eq!(v["y"]["unit"], "rad");
    for c in v["cells"].as_array().unwrap() {
        for g in c["gaits"].as_object().unwrap().values().filter(|g| !g.is_null()) {
            // each cell's gait does exactly the cell's work
            assert!((g["impulse_work"].as_f64().unwrap() - c["x"].as_f64().unwrap()).abs() < 1e-16);
        }
    }
    // both ways of giving the push-off at once are refused, naming both
    let o = ambler(&["cycle", "simplest", "--set", "pushoff=0.02", "--set", "pushoff_work=1e-4"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("pushoff = 0.02 and pushoff_work = 0.0001"), "{}", stderr(&o));
}
