//! Walker files: every built-in preset finds its gaits from `ambler cycle`'s own guesses,
//! a file loads by path, and a malformed file gets a message naming its line and field.

use ambler::AmblerError;
use ambler::gait::find_gaits;
use ambler::num::Options;
use ambler::walkers::{AnyWalker, FILE_MODELS, WalkerFile, build};
use ambler::with_walker;

fn gaits(name: &str) -> Vec<(String, bool)> {
    let w = build(name, &[]).unwrap();
    with_walker!(&w, w => find_gaits(w, Options::default())
        .gaits
        .iter()
        .map(|g| (g.name.clone(), g.stable))
        .collect())
}

#[test]
fn presets_find_their_gaits() {
    // McGeer 1991 Table 1: two gaits, the long-period one stable and the
    // short-period one unstable in its totter mode
    assert_eq!(gaits("mcgeer-arc"), [("short-period".to_string(), false), ("long-period".to_string(), true)]);
    assert_eq!(gaits("roundfoot").len(), 2);
    assert_eq!(gaits("compass-file").len(), 2);
    assert_eq!(gaits("chen-kneed"), [("gait".to_string(), true)]);
    assert_eq!(gaits("torso"), [("gait".to_string(), true)]);
}

#[test]
fn mcgeer_arc_short_gait_is_unstable_in_its_totter_mode() {
    let AnyWalker::Mech4(w) = build("mcgeer-arc", &[]).unwrap() else { panic!("4-dimensional") };
    let s = find_gaits(&w, Options::default());
    let short = &s.gaits[0];
    let modes: Vec<_> = short.modes.iter().map(|m| (m.value, m.vector.as_slice())).collect();
    let names = ambler::walkers::Walker::eigen_names(&w, &modes);
    assert_eq!(names, ["totter", "speed", "swing", "section"]);
    assert!(short.modes[0].value.norm() > 1.0);
}

#[test]
fn every_built_in_file_parses_and_builds() {
    for (name, _) in FILE_MODELS {
        build(name, &[]).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
}

#[test]
fn set_works_on_any_file_parameter_and_checks_its_range() {
    assert!(build("roundfoot", &["R=0.3".into(), "slope=0.5deg".into()]).is_ok());
    let e = build("roundfoot", &["R=-1".into()]).unwrap_err().to_string();
    assert!(e.contains("'R'") && e.contains("[0, inf)"), "{e}");
    let e = build("roundfoot", &["Q=1".into()]).unwrap_err().to_string();
    assert!(e.contains("no parameter 'Q'"), "{e}");
}

#[test]
fn a_file_loads_by_path() {
    let text = FILE_MODELS.iter().find(|(n, _)| *n == "compass-file").unwrap().1;
    let dir = std::env::temp_dir().join(format!("ambler-mech-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("my-walker.toml");
    std::fs::write(&path, text.replace("name = \"compass-file\"", "name = \"my-walker\"")).unwrap();
    let w = build(path.to_str().unwrap(), &["mh=12".into()]).unwrap();
    assert!(matches!(w, AnyWalker::Mech4(_)));
    std::fs::remove_dir_all(&dir).unwrap();
}

fn error_of(text: &str) -> (usize, String, String) {
    match WalkerFile::parse("test.toml", text) {
        Err(AmblerError::WalkerFile { line, field, message, .. }) => (line, field, message),
        other => panic!("expected a walker-file error, got {other:?}"),
    }
}

#[test]
fn malformed_files_name_the_line_and_field() {
    let good = FILE_MODELS.iter().find(|(n, _)| *n == "roundfoot").unwrap().1;
    let line_of = |text: &str, pat: &str| text.lines().position(|l| l.contains(pat)).unwrap() + 1;
    // a wrong type
    let bad = good.replacen("value = 0.5", "value = \"half\"", 1);
    let (line, _, msg) = error_of(&bad);
    assert_eq!(line, line_of(&bad, "\"half\""));
    assert!(msg.contains("not a number"), "{msg}");
    // an unknown parameter in an expression
    let bad = good.replace("mass = \"m\"", "mass = \"m2\"");
    let (line, field, msg) = error_of(&bad);
    assert_eq!(line, line_of(&bad, "\"m2\""));
    assert_eq!(field, "leg[0].mass");
    assert!(msg.contains("unknown parameter 'm2'"), "{msg}");
    // an unknown field
    let bad = good.replace("inertia = \"I\"", "inertia = \"I\"\nmoment = 3");
    let (line, _, msg) = error_of(&bad);
    assert_eq!(line, line_of(&bad, "moment = 3"));
    assert!(msg.contains("moment"), "{msg}");
    // a negative radius
    let bad = good.replace("radius = \"R\"", "radius = \"-R\"");
    let (line, field, msg) = error_of(&bad);
    assert_eq!((line, field.as_str()), (line_of(&bad, "\"-R\""), "foot.radius"));
    assert!(msg.contains("must be >= 0"), "{msg}");
    // a phase the engine does not run
    let bad = good.replace("ends = \"heel strike\"", "ends = \"toe off\"");
    let (_, field, msg) = error_of(&bad);
    assert_eq!(field, "phase");
    assert!(msg.contains("this walker's step is 'stance' (ends at heel strike)"), "{msg}");
}
