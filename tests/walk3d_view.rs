//! Seeing McGeer's 3-D biped (`mcgeer-3d`): its 3-D pose against the multibody core's
//! kinematics, the walk laid out in the world with the reflection of its states undone, and
//! the front and side views of its animation and report.

use ambler::gait::find_gaits;
use ambler::hybrid::{Trajectory, simulate};
use ambler::mech::multibody::{Data, contact_point, forward_kinematics, point_position};
use ambler::num::Options;
use ambler::plots::{
    Timeline, axle, hip_centre, hip_path_figure, hip_sway_figure, joint_at, timeline, to_world,
    walker_animation, yaw_roll, yaw_roll_figure,
};
use ambler::viz::html::animation_json;
use ambler::walkers::{Joint, McGeer3d, Walker};

/// States off the sagittal plane, on and off the section.
fn states(w: &McGeer3d) -> Vec<[f64; 8]> {
    let mut x = [-0.28, 0.03, 0.1, 0.0, 0.05, -0.04, 0.36, 0.1];
    x[3] = w.swing_pitch_on_slope(&x);
    vec![x, [0.1, -0.2, 0.4, -0.3, 0.0, 0.0, 0.0, 0.0], [-0.2, 0.0, 0.0, 0.25, 1.0, 2.0, 3.0, 4.0]]
}

#[test]
fn the_3d_pose_is_the_trees_forward_kinematics() {
    let w = McGeer3d::with(&[("w_hip", 0.15)]).unwrap();
    for x in states(&w) {
        let (joints, links) = w.pose_3d(&x).expect("a 3-D walker has a 3-D pose");
        assert_eq!(links, &[(0, 1), (1, 2), (2, 3)]);
        let tree = w.stance_tree();
        let (q, v) = w.tree_coordinates(&x);
        let mut d = Data::<f64>::new(tree);
        forward_kinematics(tree, &mut d, &q, &v).unwrap();
        // bodies of the stance tree: yaw, roll, stance leg (2), swing leg (3, hinged at the
        // swing hip); the contact is the swing foot
        let expected = [
            ("stance foot", point_position(&d, 2, [0.0; 3])),
            ("stance hip", point_position(&d, 2, [0.0, 1.0, 0.0])),
            ("swing hip", point_position(&d, 3, [0.0; 3])),
            ("swing foot", contact_point(tree, &d, 0)),
        ];
        for (name, p) in expected {
            let at = joint_at(&joints, name).unwrap_or_else(|| panic!("no joint {name}"));
            for k in 0..3 {
                assert!((at[k] - p[k]).abs() < 1e-12, "{name}[{k}]: {} against the tree's {}", at[k], p[k]);
            }
        }
        assert!((joint_at(&joints, "swing foot").unwrap()[1] - w.swing_foot(&x)[1]).abs() < 1e-12);
        // the hip mass sits at the middle of the axle, where the walker's sway is measured
        assert!((hip_centre(&joints).unwrap()[2] - w.hip_sway(&x)).abs() < 1e-12);
    }
}

#[test]
fn the_3d_pose_seen_from_the_side_is_the_pose() {
    let w = McGeer3d::with(&[]).unwrap();
    let mut upright = [-0.2, 0.0, 0.0, 0.0, 0.0, 0.0, 0.25, -0.05];
    upright[3] = w.swing_pitch_on_slope(&upright);
    for x in std::iter::once(upright).chain(states(&w)) {
        let (flat, flat_links) = w.pose(&x);
        let (joints, links) = w.pose_3d(&x).unwrap();
        assert_eq!(flat_links, links);
        assert_eq!(flat.len(), joints.len());
        for (a, b) in flat.iter().zip(&joints) {
            assert_eq!(a.name, b.name);
            assert_eq!(a.at, [b.at[0], b.at[1]], "{}", a.name);
        }
    }
    // at zero yaw and roll the figure is in the planes z = 0 and z = w_hip
    let (joints, _) = w.pose_3d(&upright).unwrap();
    let z: Vec<f64> = joints.iter().map(|j| j.at[2]).collect();
    assert_eq!(z, vec![0.0, 0.0, 0.05, 0.05]);
}

/// The default walker's gait walked for `steps` steps, sampled at 25 per time unit.
fn walk(w: &McGeer3d, steps: usize) -> (Trajectory<8>, Timeline<8>) {
    let options = Options::default();
    let gait = find_gaits(w, options).gaits.into_iter().next().expect("mcgeer-3d has a gait");
    let traj = simulate(w, options, &gait.fixed_point.state, steps, w.step_time_limit(), Some(0.04));
    assert_eq!(traj.steps.len(), steps, "{}", traj.outcome);
    let tl = timeline(w, &traj);
    (traj, tl)
}

#[test]
fn the_world_walk_alternates_its_feet_and_undoes_the_mirror() {
    let w = McGeer3d::with(&[]).unwrap();
    let (traj, tl) = walk(&w, 6);
    let walk3d = tl.walk3d.as_ref().expect("a 3-D walk");
    assert_eq!(walk3d.feet.len(), 7);
    assert_eq!(walk3d.points.len(), tl.points.len());
    let w_hip = 0.05;
    for k in 0..6 {
        let (a, b) = (walk3d.feet[k], walk3d.feet[k + 1]);
        // each step advances by its step length down the slope, as the side view's feet do
        let d = w.step_length(&traj.steps[k].pre_impact);
        assert!((b[0] - a[0] - d).abs() < 1e-12, "step {k}: {} against {d}", b[0] - a[0]);
        let along = ((tl.feet[k + 1][0] - tl.feet[k][0]).powi(2)
            + (tl.feet[k + 1][1] - tl.feet[k][1]).powi(2))
        .sqrt();
        assert!((along - d).abs() < 1e-12);
        // and lands on the other side, right on even steps and left on odd ones, at least a
        // hip width away and by the same amount every step (the gait is periodic)
        let side = b[2] - a[2];
        let first = walk3d.feet[1][2] - walk3d.feet[0][2];
        assert!(first > w_hip, "the first step lands {first} to the right");
        let expected = if k % 2 == 0 { first } else { -first };
        assert!(
            (side - expected).abs() < 1e-6,
            "step {k}: the foot lands {side} to the side, not {expected}"
        );
        assert!(b[1].abs() < 1e-9, "step {k}: the foot lands {} off the slope", b[1]);
    }
    // so every other foot is on the same line: the walk goes straight down the slope
    for k in 0..5 {
        assert!((walk3d.feet[k + 2][2] - walk3d.feet[k][2]).abs() < 1e-6, "feet {k} and {}", k + 2);
    }
    // the pelvis turns continuously through each heel strike in the world, though the
    // state's yaw and roll jump there (each step is described mirrored)
    let world_angles = |step: usize, x: &[f64; 8]| -> (f64, f64) {
        let (joints, _) = w.pose_3d(x).unwrap();
        let world: Vec<Joint<3>> =
            joints.into_iter().map(|j| Joint { name: j.name, at: to_world(step, [0.0; 3], j.at) }).collect();
        yaw_roll(axle(step, &world).unwrap()).unwrap()
    };
    let mut yaw_at_strikes = Vec::new();
    for (k, r) in traj.steps.iter().enumerate() {
        let before = world_angles(k, &r.pre_impact);
        let after = world_angles(k + 1, &r.post_impact);
        assert!((before.0 - after.0).abs() < 1e-9 && (before.1 - after.1).abs() < 1e-9, "step {k}");
        assert!((r.pre_impact[2] - r.post_impact[2]).abs() > 1e-3, "the state's yaw jumps");
        // on even steps the world angles are the state's own yaw and roll
        let (yaw, roll) = world_angles(k, &r.start);
        let m = if k % 2 == 0 { 1.0 } else { -1.0 };
        assert!((yaw - m * r.start[2]).abs() < 1e-12 && (roll - m * r.start[1]).abs() < 1e-12);
        yaw_at_strikes.push(before.0);
    }
    // McGeer's synchronised yaw oscillation: the yaw at heel strike alternates in sign
    for pair in yaw_at_strikes.windows(2) {
        assert!(pair[0] * pair[1] < 0.0, "yaw at heel strikes {yaw_at_strikes:?}");
        assert!((pair[0] + pair[1]).abs() < 1e-6 * pair[0].abs().max(1e-3), "{yaw_at_strikes:?}");
    }
    // the hip's sway in the world repeats every two steps, and every step mirrored
    let by_step = |s: usize| -> Vec<[f64; 3]> {
        walk3d.points.iter().filter(|p| p.1 == s).filter_map(|p| hip_centre(&p.2)).collect()
    };
    let (s1, s2, s3) = (by_step(1), by_step(2), by_step(3));
    let n = s1.len().min(s3.len());
    assert!(n > 20);
    let stride = walk3d.feet[3][0] - walk3d.feet[1][0];
    for i in 0..n {
        assert!((s3[i][2] - s1[i][2]).abs() < 1e-6, "sample {i}: sway {} then {}", s1[i][2], s3[i][2]);
        assert!((s3[i][0] - s1[i][0] - stride).abs() < 1e-6);
    }
    // step 2 mirrors step 1 about the line midway between the feet
    let mid = 0.5 * (walk3d.feet[1][2] + walk3d.feet[2][2]);
    for i in 0..n.min(s2.len()) {
        assert!(((s2[i][2] - mid) + (s1[i][2] - mid)).abs() < 1e-6, "sample {i}");
    }
    let sway = s1.iter().chain(&s2).map(|h| h[2]).fold(f64::NEG_INFINITY, f64::max)
        - s1.iter().chain(&s2).map(|h| h[2]).fold(f64::INFINITY, f64::min);
    assert!(sway > w_hip, "the hip sways by {sway}, more than between the feet");
}

#[test]
fn the_figures_and_the_animation_show_the_world_walk() {
    let w = McGeer3d::with(&[]).unwrap();
    let (_, tl) = walk(&w, 4);
    let walk3d = tl.walk3d.as_ref().unwrap();
    let sway = hip_sway_figure(&w, walk3d);
    assert_eq!(sway.series[0].points.len(), walk3d.points.len());
    let yr = yaw_roll_figure(&w, walk3d);
    assert_eq!(yr.series.len(), 2);
    let yaw: Vec<f64> = yr.series[0].points.iter().map(|p| p.1).collect();
    let (lo, hi) = yaw.iter().fold((0.0_f64, 0.0_f64), |(l, h), y| (l.min(*y), h.max(*y)));
    assert!(lo < -0.01 && hi > 0.01, "the yaw swings both ways: {lo} to {hi}");

    // the side view's hip path is the middle of the axle, about a leg length off the slope
    let path = hip_path_figure(&w, &tl);
    let (sg, cg) = w.slope().sin_cos();
    for p in path.series[0].points.iter().filter(|p| p.0.is_finite()) {
        let height = p.0 * sg + p.1 * cg;
        assert!(height > 0.9 && height <= 1.0, "the hip {height} off the slope");
    }

    let anim = walker_animation(&w, &tl, 25.0);
    assert_eq!(anim.panels.len(), 1);
    assert_eq!(anim.frames.len(), tl.points.len());
    let doc = animation_json(&anim);
    assert_eq!(doc["width"], 640 + anim.panels[0].width);
    let panel = &doc["panels"][0];
    assert_eq!(panel["x"], 640);
    assert_eq!(panel["frames"].as_array().unwrap().len(), anim.frames.len());
    // the front view's shapes are drawn inside its column
    for f in panel["frames"].as_array().unwrap() {
        for s in f["g"].as_array().unwrap() {
            if s[0] == "L" {
                for x in [s[1].as_f64().unwrap(), s[3].as_f64().unwrap()] {
                    assert!((640.0..=940.0).contains(&x), "a front-view line at x = {x}");
                }
            }
        }
    }
    // the side view lands each swing foot on the next stance foot (slope frame to world)
    for pair in anim.frames.windows(2) {
        if pair[0].step != pair[1].step {
            let end = |f: &ambler::viz::Frame, color: usize| -> Vec<(f64, f64)> {
                f.shapes
                    .iter()
                    .filter_map(|s| match s {
                        ambler::viz::Shape::Line { a, b, width, color: c }
                            if *c == color && *width == 3.0 =>
                        {
                            Some([*a, *b])
                        }
                        _ => None,
                    })
                    .flatten()
                    .collect()
            };
            let landed = tl.feet[pair[1].step];
            for color in [0, 1] {
                let near = end(&pair[1], color)
                    .iter()
                    .map(|p| ((p.0 - landed[0]).powi(2) + (p.1 - landed[1]).powi(2)).sqrt())
                    .fold(f64::INFINITY, f64::min);
                if color == (pair[1].step % 2) {
                    assert!(near < 1e-9, "step {}: the stance leg stands {near} from its foot", pair[1].step);
                }
            }
        }
    }
}
