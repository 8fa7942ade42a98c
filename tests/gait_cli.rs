//! `ambler gait ...` from the outside: outputs, the leg2d preset, and bad input.

mod gait_support;

use gait_support::data;
use std::process::{Command, Output};

fn ambler(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ambler"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs")
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

fn scratch(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("ambler-gait-cli-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

const RAW: &str = "data/gatk_leg2d_treadmill/rawdata.txt";
const TRIAL: &str = "data/gaitalytics_treadmill_c3d/treadmill_events.c3d";

#[test]
fn preset_leg2d_writes_refresults_columns_that_match_refresults_csv() {
    let out = scratch("leg2d.csv");
    let o = ambler(&[
        "gait",
        "inverse",
        RAW,
        "--mass",
        "67.2",
        "--preset",
        "leg2d",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let ours = std::fs::read_to_string(&out).unwrap();
    let reference = std::fs::read_to_string(data("gatk_leg2d_treadmill/refresults.csv")).unwrap();
    let header: Vec<&str> = reference.lines().next().unwrap().split(',').collect();
    let our_header: Vec<&str> = ours.lines().next().unwrap().split(',').collect();
    assert_eq!(&our_header[..16], &header[..], "the refresults column names, then the powers");
    assert_eq!(&our_header[16..], ["hip_power_W_per_kg", "knee_power_W_per_kg", "ankle_power_W_per_kg"]);
    // refresults.csv holds 10 significant digits of refresults.mat.
    for (a, b) in ours.lines().skip(1).zip(reference.lines().skip(1)) {
        for (x, y) in a.split(',').zip(b.split(',')) {
            let (x, y): (f64, f64) = (x.parse().unwrap(), y.parse().unwrap());
            assert!((x - y).abs() <= 1e-9 * y.abs().max(1e-3), "{x} vs {y}");
        }
    }
}

#[test]
fn c3d_trial_gives_both_legs_with_plots_and_json() {
    let dir = scratch("plots");
    let o = ambler(&["gait", "inverse", TRIAL, "--plot", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = text(&o.stdout);
    assert!(s.contains("left: ") && s.contains("right: ") && s.contains("1.0095 BW"), "{s}");
    for f in ["knee-angle.svg", "ankle-moment.png", "ankle-power.svg", "vertical-grf.svg"] {
        assert!(dir.join(f).exists(), "{f}");
    }
    let o = ambler(&["gait", "inverse", TRIAL, "--side", "right", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["sides"].as_array().unwrap().len(), 1);
    let stride = v["sides"][0]["stride_time_s"]["mean"].as_f64().unwrap();
    assert!((stride - 1.133).abs() < 0.01);
}

#[test]
fn cycle_writes_mean_and_sd_per_percent() {
    let out = scratch("cycles.csv");
    let o = ambler(&["gait", "cycle", TRIAL, "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let csv = std::fs::read_to_string(&out).unwrap();
    assert_eq!(csv.lines().count(), 102);
    assert!(csv.lines().next().unwrap().contains("left_knee_angle_mean,left_knee_angle_sd"));
}

#[test]
fn export_round_trips_through_trc_and_mot() {
    let trc = scratch("trial.trc");
    let mot = scratch("trial.mot");
    let o =
        ambler(&["gait", "export", TRIAL, "--trc", trc.to_str().unwrap(), "--mot", mot.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let m = ambler::biomech::io::trc::read_trc(&trc).unwrap();
    let c = ambler::biomech::io::C3d::read(&data("gaitalytics_treadmill_c3d/treadmill_events.c3d")).unwrap();
    assert_eq!((m.time.len(), m.labels.len(), m.rate_hz), (1206, 124, 100.0));
    assert_eq!(m.marker("RHEE", "trc").unwrap()[500], c.point("RHEE").unwrap()[500]);
    let t = ambler::biomech::io::mot::read_mot(&mot).unwrap();
    assert_eq!(t.n_rows(), 12060);
    assert!(t.column("ground_force_1_vz").unwrap().iter().cloned().fold(0.0, f64::max) > 500.0);
}

#[test]
fn bad_input_names_the_file_and_writes_nothing() {
    let out = scratch("never.csv");
    let bad = scratch("truncated.c3d");
    let bytes = std::fs::read(data("gaitalytics_treadmill_c3d/treadmill_events.c3d")).unwrap();
    std::fs::write(&bad, &bytes[..100_000]).unwrap();
    let notc3d = scratch("text.c3d");
    std::fs::write(
        &notc3d,
        "this is not a C3D file, only text long enough to fill a header block ".repeat(10),
    )
    .unwrap();
    let cases: Vec<(Vec<String>, &str)> = vec![
        (vec![bad.display().to_string()], "truncated"),
        (vec![notc3d.display().to_string()], "not a C3D file"),
        (vec![RAW.into()], "--mass"),
        (vec![RAW.into(), "--mass=-3".into()], "outside its valid range (0, 500]"),
        (vec![RAW.into(), "--mass".into(), "67".into(), "--cutoff".into(), "60".into()], "cut-off"),
        (
            vec![RAW.into(), "--mass".into(), "67".into(), "--side".into(), "left".into()],
            "only the right leg",
        ),
        (vec![TRIAL.into(), "--segments".into(), "dempster".into()], "winter, leg2d"),
        (vec![TRIAL.into(), "--filter".into(), "bessel".into()], "butterworth or leg2d"),
        (vec!["data/missing.c3d".into()], "data/missing.c3d"),
        (vec![TRIAL.into(), "--joint-centres".into(), "davis".into()], "not one of: markers, model"),
        (
            vec![RAW.into(), "--mass".into(), "67".into(), "--joint-centres".into(), "model".into()],
            "needs a C3D file with model outputs",
        ),
    ];
    for (extra, message) in cases {
        let mut args = vec!["gait".to_string(), "inverse".into()];
        args.extend(extra.iter().cloned());
        args.extend(["--out".into(), out.display().to_string()]);
        let a: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = ambler(&a);
        let e = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {e}");
        assert!(e.contains(message), "{args:?}: {e}");
        assert!(!out.exists(), "{args:?} wrote {}", out.display());
    }
}
