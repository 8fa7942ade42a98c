//! What a careful reader of the command's output found (issue 11): lines that mean nothing for
//! the walker at hand, a gait called "gait gait", parameters changed without a word.

use std::process::{Command, Output};

fn ambler(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ambler")).args(args).output().expect("runs")
}

fn text(o: &Output) -> String {
    format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr))
}

#[test]
fn passive_walkers_print_no_push_off_lines() {
    // item 8: `push-off impulse P ... 0.0000000000` only means something with a push-off on
    for model in ["simplest", "compass", "roundfoot"] {
        let o = ambler(&["cycle", model]);
        assert!(o.status.success());
        let s = text(&o);
        // the parameter line names the push-off parameters; no line reports a push-off
        let lines: Vec<&str> = s.lines().skip(1).collect();
        assert!(
            !lines.iter().any(|l| l.contains("push-off")
                || l.contains("pushoff_")
                || l.contains("compression margin")),
            "{model}:\n{s}"
        );
    }
    let s = text(&ambler(&["cycle", "simplest", "--set", "slope=0", "--set", "pushoff=0.02"]));
    assert!(s.contains("push-off impulse P"), "{s}");
}

#[test]
fn a_single_gait_is_never_the_gait_gait() {
    // item 10: "gait gait: state just after heel strike", "The gait gait walking"
    let o = ambler(&["cycle", "chen-kneed"]);
    let s = text(&o);
    assert!(s.contains("the gait: stable"), "{s}");
    let dir = std::env::temp_dir().join(format!("ambler-issue11-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("report");
    let o = ambler(&["report", "chen-kneed", "--steps", "2", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o));
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    assert!(!html.contains("gait gait"), "the report says 'gait gait'");
    assert!(html.contains("The gait walking") || html.contains("Gait: state"), "headings changed");
    for args in [
        vec!["simulate", "chen-kneed", "--steps", "1"],
        vec!["control", "torso", "--input", "slope", "--lqr", "--steps", "1"],
    ] {
        let s = text(&ambler(&args));
        assert!(!s.contains("gait gait"), "{args:?}:\n{s}");
    }
}

#[test]
fn compass_says_which_lengths_it_derived() {
    // item 17: `--set a=0.7` makes l = 1.2 and `--set l=2` rescales a and b; say so
    let s = text(&ambler(&["cycle", "compass", "--set", "a=0.7"]));
    assert!(s.contains("note: l = a + b = 0.7 + 0.5 = 1.2 m (was 1 m)"), "{s}");
    let s = text(&ambler(&["cycle", "compass", "--set", "l=2"]));
    assert!(s.contains("note: l = 2 m: a and b scaled in proportion, from 0.5 and 0.5 to 1 and 1 m"), "{s}");
    let s = text(&ambler(&["cycle", "compass", "--set", "a=0.6", "--set", "b=0.4"]));
    assert!(!s.contains("note:"), "a + b = l already:\n{s}");
}
