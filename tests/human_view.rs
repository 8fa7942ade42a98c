//! Drawing the human models: the stick figures' geometry against closed-form planar
//! kinematics, the ground-force arrows, and the commands' `--animate` and `--report`.

use ambler::human::body::HumanBody;
use ambler::human::nine_segment::{FootContact, FootLoad, NineSegment, Phase};
use ambler::human::seven_link::{NQ, SUBJECT_MASS, SevenLink, SevenLinkBody};
use ambler::human::seven_link_sim::Workspace;
use ambler::plots::{AppliedForce, BodyFigure, SIMULATED, arrow, nine_segment_figure, seven_link_figure};
use ambler::viz::Shape;
use std::path::{Path, PathBuf};
use std::process::Command;

type P = (f64, f64);

fn close(a: P, b: P, tol: f64) -> bool {
    (a.0 - b.0).abs() < tol && (a.1 - b.1).abs() < tol
}

/// `p + R(phi) (x, y)`: a point `(x, y)` of a segment turned `phi` counter-clockwise from its
/// zero pose.
fn turn(p: P, phi: f64, x: f64, y: f64) -> P {
    let (s, c) = phi.sin_cos();
    (p.0 + c * x - s * y, p.1 + s * x + c * y)
}

fn has_segment(fig: &BodyFigure, a: P, b: P) -> bool {
    fig.segments.iter().any(|(p, q)| close(*p, a, 1e-12) && close(*q, b, 1e-12))
}

/// Segment ends and joint centres of the nine-segment figure are the chain's closed-form
/// planar kinematics (each segment turned by the sum of the angles above it) to 1e-12.
#[test]
fn nine_segment_figure_is_the_models_kinematics() {
    let mut m = NineSegment::new(&HumanBody::nine_segment()).unwrap();
    let (x, y, th) = (0.4, 0.85, 0.07);
    let joints = [[0.3, -0.5, 0.2, 0.1], [-0.2, -0.1, -0.15, -0.05]];
    let q = m.tree.configuration(x, y, th, joints);
    let fig = nine_segment_figure(&mut m, &q, None, &[FootLoad::from_wrench([0.0; 3]); 2]).unwrap();
    let l = m.tree.lengths;
    let hip = (x, y);
    assert!(has_segment(&fig, hip, turn(hip, th, 0.0, l.hat)), "HAT");
    for j in joints {
        let thigh = th + j[0];
        let knee = turn(hip, thigh, 0.0, -l.thigh);
        let shank = thigh + j[1];
        let ankle = turn(knee, shank, 0.0, -l.shank);
        let foot = shank + j[2];
        let heel = turn(ankle, foot, -l.heel, -l.ankle_height);
        let ball = turn(ankle, foot, l.ball, -l.ankle_height);
        let toe = turn(ball, foot + j[3], l.toes, 0.0);
        for (a, b, what) in [
            (hip, knee, "thigh"),
            (knee, ankle, "shank"),
            (ankle, heel, "rear foot"),
            (heel, ball, "sole"),
            (ankle, ball, "foot axis"),
            (ball, toe, "toes"),
        ] {
            assert!(has_segment(&fig, a, b), "{what}: {a:?} to {b:?} not in {:?}", fig.segments);
        }
        for c in [knee, ankle, ball] {
            assert!(fig.joints.iter().any(|p| close(*p, c, 1e-12)), "joint {c:?}");
        }
        for c in [heel, ball, toe] {
            assert!(fig.contacts.iter().any(|(p, on)| close(*p, c, 1e-12) && !on), "contact {c:?}");
        }
    }
    assert!(fig.loads.is_empty(), "no load, no arrow");
}

/// Standing flat on both feet, the held contacts (heel and ball of each foot) are filled and on
/// the ground; each foot's ground force is an arrow from its centre of pressure, as long as the
/// force over the scale.
#[test]
fn flat_feet_stand_on_the_ground_and_the_arrows_start_at_the_centre_of_pressure() {
    let mut m = NineSegment::new(&HumanBody::nine_segment()).unwrap();
    let q = m.tree.configuration(0.2, m.tree.standing_height(), 0.0, [[0.0; 4]; 2]);
    let phase = Phase { feet: [FootContact::Flat, FootContact::Flat], toes_locked: true };
    let loads = [
        FootLoad::from_wrench([30.0, 250.0, 250.0 * 0.21]),
        FootLoad::from_wrench([-20.0, 300.0, 300.0 * 0.25]),
    ];
    let fig = nine_segment_figure(&mut m, &q, Some(&phase), &loads).unwrap();
    let held: Vec<P> = fig.contacts.iter().filter(|(_, on)| *on).map(|(p, _)| *p).collect();
    assert_eq!(held.len(), 4, "heel and ball of each foot: {:?}", fig.contacts);
    assert!(held.iter().all(|p| p.1.abs() < 1e-12), "{held:?}");
    assert_eq!(fig.loads.len(), 2);
    let scale = 800.0;
    let shapes = fig.shapes(SIMULATED, scale);
    for (l, cop) in loads.iter().zip([0.21, 0.25]) {
        // the shaft starts at the centre of pressure, the head's tip is force / scale from it
        let start = (cop, 0.0);
        assert!((l.cop - cop).abs() < 1e-12);
        assert!(
            shapes.iter().any(
                |s| matches!(s, Shape::Line { a, width, .. } if close(*a, start, 1e-12) && *width > 2.0)
            )
        );
        let tip = (cop + l.force[0] / scale, l.force[1] / scale);
        assert!(
            shapes.iter().any(|s| matches!(s, Shape::Polygon { points, .. } if close(points[0], tip, 1e-12))),
            "no arrow head at {tip:?}"
        );
    }
    // a force the arrow cannot draw is left out
    assert!(arrow(&AppliedForce { at: (0.0, 0.0), force: (0.0, 0.0) }, scale, 1.0, 0).is_empty());
    assert!(arrow(&AppliedForce { at: (0.0, 0.0), force: (f64::NAN, 1.0) }, scale, 1.0, 0).is_empty());
}

/// The seven-link figure: segments by closed-form kinematics, the spheres where the model has
/// them, and each foot's resultant the sum of its spheres' forces at the centre of pressure.
#[test]
fn seven_link_figure_draws_its_spheres_and_their_forces() {
    let b = SevenLinkBody::table3(SUBJECT_MASS);
    let sl = SevenLink::new(&b).unwrap();
    let mut ws = Workspace::new(&sl);
    let joints = [0.4, -0.6, 0.2, -0.1, -0.1, 0.2];
    // both feet level (angles sum to zero), the right pressed 2 mm into the floor, the left 3 cm
    // above it
    let (lt, ls, h) = (b.thigh.length, b.shank.length, b.foot.ankle_height);
    let y = lt * (-0.1f64).cos() + ls * (-0.2f64).cos() + h - 0.002;
    let mut q = [0.0; NQ];
    q[0] = 0.3;
    q[1] = y;
    q[2..].copy_from_slice(&joints);
    let fig = seven_link_figure(&sl, &mut ws, &q, &[0.0; NQ]).unwrap();
    let hip = (0.3, y);
    assert!(has_segment(&fig, hip, (0.3, y + 2.0 * b.upper_body.com_height)), "upper body");
    for side in 0..2 {
        let j = &joints[3 * side..3 * side + 3];
        let knee = turn(hip, j[0], 0.0, -lt);
        let ankle = turn(knee, j[0] + j[1], 0.0, -ls);
        let f = j[0] + j[1] + j[2];
        let heel = turn(ankle, f, -b.foot.heel_behind_ankle, -h);
        let toe = turn(ankle, f, b.foot.length - b.foot.heel_behind_ankle, -h);
        for (a, c) in [(hip, knee), (knee, ankle), (ankle, heel), (heel, toe), (ankle, toe)] {
            assert!(has_segment(&fig, a, c), "side {side}: {a:?} to {c:?}");
        }
        for x in [heel, toe] {
            let centre = turn(
                ankle,
                f,
                if x == heel { -b.foot.heel_behind_ankle } else { b.foot.length - b.foot.heel_behind_ankle },
                -h + b.foot.sphere_radius,
            );
            assert!(fig.spheres.iter().any(|(c, r)| close(*c, centre, 1e-12) && *r == b.foot.sphere_radius));
        }
    }
    assert_eq!(fig.spheres.len(), 8);
    // only the right foot touches: its four spheres push, and its resultant is their sum
    assert_eq!(fig.point_forces.len(), 4);
    assert_eq!(fig.loads.len(), 1);
    let sum = fig.point_forces.iter().fold((0.0, 0.0), |s, f| (s.0 + f.force.0, s.1 + f.force.1));
    let load = fig.loads[0];
    assert!(close(load.force, sum, 1e-9), "{load:?} against {sum:?}");
    // 2 mm at 5e4 N/m a sphere, at rest: 100 N each, so 400 N; the centre of pressure between
    // the heel and toe pairs (equal forces: halfway)
    assert!((sum.1 - 400.0).abs() < 1e-6, "{sum:?}");
    let xs: Vec<f64> = fig.point_forces.iter().map(|f| f.at.0).collect();
    let mid = 0.5
        * (xs.iter().cloned().fold(f64::INFINITY, f64::min)
            + xs.iter().cloned().fold(f64::NEG_INFINITY, f64::max));
    assert!((load.at.0 - mid).abs() < 1e-9 && load.at.1 == 0.0, "{load:?}, halfway {mid}");
}

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn trial() -> String {
    repo().join("data/gaitalytics_treadmill_c3d/treadmill_events.c3d").to_string_lossy().into_owned()
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ambler-human-view-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn ambler(args: &[&str]) -> (bool, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_ambler")).args(args).output().unwrap();
    (
        o.status.success(),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// The number of frames a player holds.
fn frames(html: &str) -> usize {
    let at = html.find("data-frames=\"").unwrap() + "data-frames=\"".len();
    html[at..].split('"').next().unwrap().parse().unwrap()
}

fn files_in(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> =
        walk(dir).into_iter().map(|p| p.strip_prefix(dir).unwrap().display().to_string()).collect();
    v.sort();
    v
}

fn walk(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            out.extend(walk(&p));
        }
        out.push(p);
    }
    out
}

/// `ambler human simulate --animate --report`: the player holds one frame per simulated frame,
/// measured and simulated bodies in each, and the report has the player, the figures and the
/// numbers.
#[test]
fn simulate_writes_the_animation_and_the_report() {
    let dir = scratch("simulate");
    let html = dir.join("walk.html");
    let report = dir.join("report");
    let (ok, out, err) = ambler(&[
        "human",
        "simulate",
        &trial(),
        "--animate",
        html.to_str().unwrap(),
        "--report",
        report.to_str().unwrap(),
        "--grf-scale",
        "1500",
    ]);
    assert!(ok, "{err}");
    let frames_line =
        out.lines().find(|l| l.starts_with("stopped at") || l.starts_with("simulated the whole")).unwrap();
    let page = std::fs::read_to_string(&html).unwrap();
    let n = frames(&page);
    assert!(out.contains(&format!("animation: {} ({n} frames)", html.display())), "{out}");
    // the open loop stops after 11 frames (README), one animation frame each
    assert_eq!(n, 11, "{frames_line}");
    assert!(page.contains("1500 N per m"), "the legend gives the scale");
    let index = std::fs::read_to_string(report.join("index.html")).unwrap();
    assert_eq!(frames(&index), n);
    assert!(index.contains("Joint angles, simulated (solid) and measured (dashed)"));
    assert!(index.contains("left the measured motion by 5 deg"), "the numbers");
    assert!(out.contains(&format!("report: {}", report.join("index.html").display())));
    assert_eq!(files_in(&dir), ["report", "report/index.html", "walk.html"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Bad targets and scales are named before any work, with a non-zero exit and no file.
#[test]
fn bad_view_input_is_named_and_nothing_is_written() {
    let dir = scratch("bad");
    let file = dir.join("plain");
    std::fs::write(&file, b"x").unwrap();
    let under_file = file.join("report");
    let html = dir.join("walk.html");
    let (mp4, missing) = (dir.join("walk.mp4"), dir.join("none/walk.html"));
    let s = |p: &Path| p.to_str().unwrap().to_string();
    let cases: [(Vec<String>, String); 4] = [
        (
            vec!["--animate".into(), s(&html), "--report".into(), s(&under_file)],
            format!("{} is not a folder", file.display()),
        ),
        (vec!["--animate".into(), s(&mp4)], "FILE.html or FILE.gif".into()),
        (
            vec!["--report".into(), s(&dir.join("r")), "--animate".into(), s(&missing)],
            "does not exist".into(),
        ),
        (
            vec!["--animate".into(), s(&html), "--grf-scale".into(), "0".into()],
            "--grf-scale 0 is outside its valid range [10, 1e6]".into(),
        ),
    ];
    let t = trial();
    for verb in ["simulate", "seven-link"] {
        for (args, says) in &cases {
            let mut all = vec!["human", verb, t.as_str()];
            all.extend(args.iter().map(String::as_str));
            let (ok, _, err) = ambler(&all);
            assert!(!ok && err.contains(says.as_str()), "{verb} {args:?}: {err}");
            assert_eq!(files_in(&dir), ["plain"], "{verb} {args:?} left a file");
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `ambler human seven-link --animate`: the stride at 100 frames a second, spheres and forces.
#[test]
fn seven_link_animates_its_stride() {
    let dir = scratch("seven");
    let html = dir.join("seven.html");
    let (ok, out, err) = ambler(&["human", "seven-link", &trial(), "--animate", html.to_str().unwrap()]);
    assert!(ok, "{err}");
    let page = std::fs::read_to_string(&html).unwrap();
    // 1.168 s every 2.5 ms is 467 steps, 468 samples with the start; every fourth drawn
    let n = frames(&page);
    assert_eq!(n, 117, "{out}");
    assert!(out.contains(&format!("animation: {} (117 frames)", html.display())));
    assert!(page.contains("sole spheres"));
    std::fs::remove_dir_all(&dir).unwrap();
}
