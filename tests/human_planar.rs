//! The planar fast path of the multibody core (`mech::multibody::planar`) against the spatial
//! core on the nine-segment model: the same `q''`, multipliers, bias and mass matrix in every
//! phase, at states away from any symmetry (every joint bent, every velocity non-zero, the
//! body off the origin).

use ambler::human::body::HumanBody;
use ambler::human::nine_segment::{FootContact, NU, NineSegment, Phase};
use ambler::mech::multibody::{Joint, JointKind, Model, PlanarTree, spatial::Transform};

#[test]
fn the_planar_right_hand_side_is_the_spatial_cores_in_every_phase() {
    let mut m = NineSegment::new(&HumanBody::nine_segment()).unwrap();
    let contacts = [FootContact::Off, FootContact::Heel, FootContact::Flat, FootContact::Toe];
    let mut worst: f64 = 0.0;
    let mut n = 0;
    for left in contacts {
        for right in contacts {
            for toes_locked in [true, false] {
                n += 1;
                let phase = Phase { feet: [left, right], toes_locked };
                let k = n as f64;
                let q: Vec<f64> = (0..11)
                    .map(|i| {
                        0.3 * ((i as f64 + 1.0) * (0.7 + 0.1 * k)).sin() + if i == 0 { 1.7 } else { 0.0 }
                    })
                    .collect();
                let v: Vec<f64> =
                    (0..11).map(|i| 1.5 * ((i as f64 + 2.0) * (1.3 + 0.07 * k)).cos()).collect();
                let u: [f64; NU] = std::array::from_fn(|i| 40.0 * (i as f64 - 3.5) + k);
                let tau = m.tau(&u);
                let cons = m.constraints(&phase);
                let (qdd, l) = m.accelerations(&q, &v, &u, &phase).unwrap();
                let fast = m.rates(&q, &v, &tau, &cons).unwrap().to_vec();
                let lf = m.planar_data.lambda[..l.len()].to_vec();
                // relative to each vector's largest entry (a locked joint's q'' is 0 in one and
                // the rounding of the Schur solve, 1e-14 of the others, in the other)
                for (x, y) in [(&qdd, &fast), (&l, &lf)] {
                    let scale = 1.0 + x.iter().fold(0.0f64, |m, a| m.max(a.abs()));
                    for (a, b) in x.iter().zip(y.iter()) {
                        let e = (a - b).abs() / scale;
                        assert!(e < 1e-10, "{}: {a} vs {b}", phase.label());
                        worst = worst.max(e);
                    }
                }
                let d = &m.data;
                let p = &m.planar_data;
                for (x, y) in [(&d.bias, &p.bias), (&d.mass, &p.mass)] {
                    let scale = 1.0 + x.iter().fold(0.0f64, |m, a| m.max(a.abs()));
                    for (a, b) in x.iter().zip(y.iter()) {
                        assert!((a - b).abs() < 1e-10 * scale, "{a} vs {b}");
                    }
                }
            }
        }
    }
    assert_eq!(n, 32);
    eprintln!("largest relative difference, planar against spatial: {worst:e}");
}

#[test]
fn a_tree_that_leaves_the_plane_has_no_planar_view() {
    let hinge =
        |axis: [f64; 3]| Joint { kind: JointKind::Revolute { axis }, placement: Transform::identity() };
    let mut flat = Model::new([0.0, -9.81, 0.0]);
    flat.add_body(
        None,
        hinge([0.0, 0.0, 1.0]),
        "a",
        1.0,
        [0.5, 0.0, 0.0],
        [[0.1, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, 0.0, 0.1]],
    )
    .unwrap();
    assert!(PlanarTree::new(&flat).is_some());
    let mut tilted = flat.clone();
    tilted
        .add_body(
            Some(0),
            hinge([1.0, 0.0, 0.0]),
            "b",
            1.0,
            [0.0; 3],
            [[0.1, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, 0.0, 0.1]],
        )
        .unwrap();
    assert!(PlanarTree::new(&tilted).is_none());
    let mut off = flat.clone();
    off.add_body(
        Some(0),
        hinge([0.0, 0.0, 1.0]),
        "c",
        1.0,
        [0.0, 0.0, 0.2],
        [[0.1, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, 0.0, 0.1]],
    )
    .unwrap();
    assert!(PlanarTree::new(&off).is_none());
}
