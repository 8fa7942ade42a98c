//! Basins of attraction: classification, determinism, and resuming from a checkpoint (issue 4).

use ambler::gait::{Axis, BasinSpec, CellOutcome, basin, find_gaits, gait_attractors};
use ambler::num::Options;
use ambler::walkers::SimplestWalker;
use std::process::Command;

fn spec(w: &SimplestWalker, n: usize) -> BasinSpec<4> {
    let g = find_gaits(w, Options::default());
    BasinSpec {
        x: Axis { index: 0, lo: 0.1, hi: 0.3, cells: n },
        y: Axis { index: 1, lo: -0.4, hi: -0.1, cells: n },
        base: g.gaits[1].fixed_point.state,
        steps: 50,
        attractors: gait_attractors(&g.gaits),
        integrator: Options::default(),
    }
}

#[test]
fn same_basin_on_one_and_two_threads() {
    let w = SimplestWalker::with_slope(0.009).unwrap();
    let s = spec(&w, 24);
    let one = basin(&w, &s, Some(1), &[], &|_, _| {});
    let two = basin(&w, &s, Some(2), &[], &|_, _| {});
    assert_eq!(one, two);
    // Schwab & Wisse 2001: the simplest walker's basin is a thin band about the stable gait
    // in (theta, theta_dot); most of this window falls.
    let conv = one
        .iter()
        .filter(|c| matches!(c.outcome, CellOutcome::Converged { attractor: Some(0), period: 1 }))
        .count();
    let fell = one.iter().filter(|c| matches!(c.outcome, CellOutcome::Fell { .. })).count();
    assert!(conv > 0 && fell > one.len() * 9 / 10, "{conv} converged, {fell} fell");
}

#[test]
fn the_gait_itself_converges_at_once_and_far_starts_fall() {
    let w = SimplestWalker::with_slope(0.009).unwrap();
    let g = find_gaits(&w, Options::default());
    let x = g.gaits[1].fixed_point.state;
    // A one-cell grid centred on the long-period gait (Garcia 1998: theta = 0.2003, theta_dot
    // = -0.1998 at gamma = 0.009).
    let mut s = spec(&w, 1);
    s.x = Axis { index: 0, lo: x[0] - 1e-9, hi: x[0] + 1e-9, cells: 1 };
    s.y = Axis { index: 1, lo: x[1] - 1e-9, hi: x[1] + 1e-9, cells: 1 };
    let cells = basin(&w, &s, Some(1), &[], &|_, _| {});
    assert_eq!(cells[0].outcome, CellOutcome::Converged { attractor: Some(0), period: 1 });
    assert_eq!(cells[0].steps, 0);
    // phi and phi_dot follow theta and theta_dot by the impact relations.
    let start = s.start(&w, 0);
    assert!((start[2] - 2.0 * start[0]).abs() < 1e-15);
    assert!((start[3] - (1.0 - (2.0 * start[0]).cos()) * start[1]).abs() < 1e-15);
    // Far too slow: the walker falls back.
    s.y = Axis { index: 1, lo: -0.02, hi: -0.01, cells: 1 };
    let cells = basin(&w, &s, Some(1), &[], &|_, _| {});
    assert!(matches!(cells[0].outcome, CellOutcome::Fell { .. }), "{:?}", cells[0]);
}

fn ambler(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_ambler")).args(args).output().unwrap()
}

#[test]
fn an_interrupted_basin_resumes_from_its_checkpoint() {
    let dir = std::env::temp_dir().join(format!("ambler-basin-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let full = dir.join("full.csv");
    let part = dir.join("part.csv");
    let common = [
        "basin",
        "simplest",
        "--x",
        "theta:0.15:0.25",
        "--y",
        "theta_dot:-0.3:-0.15",
        "--grid",
        "12x10",
        "--steps",
        "40",
    ];
    let run = |out: &std::path::Path, extra: &[&str]| {
        let mut a: Vec<&str> = common.to_vec();
        a.extend(["--out", out.to_str().unwrap()]);
        a.extend(extra);
        let o = ambler(&a);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        o
    };
    run(&full, &["--keep-checkpoint"]);
    let ckpt = std::fs::read_to_string(dir.join("full.csv.checkpoint")).unwrap();
    let lines: Vec<&str> = ckpt.lines().collect();
    assert_eq!(lines.len(), 1 + 120);
    // An interruption: the header, half the cells, and a torn line. One finished cell is
    // replaced by a record with an impossible step count and its checksum (FNV-1a of the
    // run's fingerprint, a newline and `INDEX CELL`, as src/cli/checkpoint.rs documents), to
    // show it is reused rather than recomputed.
    let fingerprint = lines[0].strip_prefix("# ambler basin checkpoint v2 ").expect("v2 header");
    let fnv = |text: &str| {
        text.bytes()
            .fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3))
    };
    let mut kept: Vec<String> = lines[..61].iter().map(|l| l.to_string()).collect();
    let (idx, _) = kept[1].split_once(' ').unwrap();
    let idx: usize = idx.parse().unwrap();
    let cell = r#"{"outcome":"undecided","steps":999}"#;
    let sum = fnv(&format!("{fingerprint}\n{idx} {cell}"));
    kept[1] = format!("{idx} {sum:016x} {cell}");
    let torn = &lines[61][..lines[61].len() / 2];
    let text = format!("{}\n{torn}", kept.join("\n"));
    // an edited record (the same cell without its checksum) is refused, naming the line
    let edited = format!("{}\n", kept.join("\n")).replace(&format!("{sum:016x} "), "0000000000000000 ");
    std::fs::write(dir.join("part.csv.checkpoint"), &edited).unwrap();
    let mut a: Vec<&str> = common.to_vec();
    a.extend(["--out", part.to_str().unwrap()]);
    let o = ambler(&a);
    assert!(!o.status.success());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("line 2 does not match its checksum"), "{e}");
    assert_eq!(std::fs::read_to_string(dir.join("part.csv.checkpoint")).unwrap(), edited, "left alone");
    std::fs::write(dir.join("part.csv.checkpoint"), text).unwrap();
    let o = run(&part, &["--json"]);
    let summary: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(summary["resumed_cells"], 60);
    assert!(!dir.join("part.csv.checkpoint").exists(), "checkpoint removed at the end");
    let a = std::fs::read_to_string(&full).unwrap();
    let b = std::fs::read_to_string(&part).unwrap();
    let (a, b): (Vec<&str>, Vec<&str>) = (a.lines().collect(), b.lines().collect());
    assert_eq!(a.len(), b.len());
    for (i, (la, lb)) in a.iter().zip(&b).enumerate() {
        if i == idx + 1 {
            assert!(lb.contains(",undecided,,,999,"), "{lb}");
        } else {
            assert_eq!(la, lb, "line {i}");
        }
    }
    // A checkpoint of another run is refused, naming the file.
    std::fs::write(dir.join("part.csv.checkpoint"), "# ambler basin checkpoint v2 {}\n").unwrap();
    let mut a: Vec<&str> = common.to_vec();
    a.extend(["--out", part.to_str().unwrap()]);
    let o = ambler(&a);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("part.csv.checkpoint"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// Spring-mass walking's stable gait draws starts in slowly (|lambda| = 0.918, a spiral): 50
/// steps leave the slice's cells that do not fall undecided, and the summary says how many
/// steps the farthest start (0.1 m/s from the gait's y_dot) needs, ln(1e-6 / 0.1) / ln(0.918)
/// = 134.4, so 135; with them every cell is decided.
#[test]
fn undecided_cells_are_told_the_steps_they_need() {
    let run = |steps: &str| {
        let out = Command::new(env!("CARGO_BIN_EXE_ambler"))
            .args(["basin", "slip-walk", "--x", "y:0.95:0.99", "--y", "y_dot:-0.1:0.1", "--grid", "12x8"])
            .args(["--steps", steps])
            .output()
            .expect("runs");
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        String::from_utf8(out.stdout).unwrap()
    };
    let short = run("50");
    assert!(short.contains("32 cells ( 33.33%)  undecided"), "{short}");
    let hint = short.lines().find(|l| l.contains("largest multiplier")).expect("a hint");
    let n: usize = hint.split("about ").nth(1).and_then(|t| t.split(' ').next()).unwrap().parse().unwrap();
    assert_eq!(n, 135, "{hint}");
    let long = run(&n.to_string());
    assert!(!long.contains("%)  undecided") && !long.contains("largest multiplier"), "{long}");
    assert!(long.contains("converged: walking-2"), "{long}");
}

#[test]
fn steps_to_settle_follows_the_linearised_map() {
    use ambler::gait::steps_to_settle;
    // 0.5^20 = 9.5e-7 < 1e-6 / 1, 0.5^19 = 1.9e-6
    assert_eq!(steps_to_settle(0.5, 1.0), Some(20));
    assert_eq!(steps_to_settle(0.9, 1e-7), Some(0));
    assert_eq!(steps_to_settle(1.0, 0.1), None);
    assert_eq!(steps_to_settle(f64::NAN, 0.1), None);
    assert_eq!(steps_to_settle(0.0, 0.1), Some(1));
}
