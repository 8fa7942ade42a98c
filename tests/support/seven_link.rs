//! The seven-link walker of seed 001 as a planar tree, shared by the multibody benchmark and
//! the MuJoCo cross-check example.

use ambler::mech::multibody::spatial::Transform;
use ambler::mech::multibody::{Contact, ContactRows, Joint, JointKind, Model};

/// The seven-link lower-limb model of seed 001 ("Lower limb models used for biomechanical
/// analysis of human walking", Table 3: shank 4.889 kg, 0.419 m, 0.04202 kg m^2; thigh
/// 5.664 kg, 0.421 m, 0.0982 kg m^2; foot 1.5 kg, 0.225 m, 0.01005 kg m^2), as a planar chain
/// from the stance foot (a planar floating joint) up the stance leg and down the swing leg,
/// with the upper body on the hip. Each segment's moment of inertia is taken about all three
/// axes and its mass centre at its middle (the homogeneous mass distribution the paper's
/// review of active models assumes); the upper body's 50 kg, 0.6 m and 3 kg m^2 are not in
/// Table 3 and are this model's choice.
pub fn seven_link_walker() -> Model {
    let z = [0.0, 0.0, 1.0];
    let rev = |x: f64, y: f64| Joint {
        kind: JointKind::Revolute { axis: z },
        placement: Transform::translation([x, y, 0.0]),
    };
    let inertia = |i: f64| [[i, 0.0, 0.0], [0.0, i, 0.0], [0.0, 0.0, i]];
    let (ms, ls, is) = (4.889, 0.419, 0.04202);
    let (mt, lt, it) = (5.664, 0.421, 0.0982);
    let (mf, lf, i_f) = (1.5, 0.225, 0.01005);
    let mut m = Model::new([0.0, -9.81, 0.0]);
    let planar = Joint { kind: JointKind::Planar, placement: Transform::identity() };
    let foot = m.add_body(None, planar, "stance foot", mf, [lf / 2.0, 0.0, 0.0], inertia(i_f)).unwrap();
    let shank =
        m.add_body(Some(foot), rev(0.0, 0.0), "stance shank", ms, [0.0, ls / 2.0, 0.0], inertia(is)).unwrap();
    let thigh =
        m.add_body(Some(shank), rev(0.0, ls), "stance thigh", mt, [0.0, lt / 2.0, 0.0], inertia(it)).unwrap();
    let swing_thigh =
        m.add_body(Some(thigh), rev(0.0, lt), "swing thigh", mt, [0.0, -lt / 2.0, 0.0], inertia(it)).unwrap();
    let swing_shank = m
        .add_body(Some(swing_thigh), rev(0.0, -lt), "swing shank", ms, [0.0, -ls / 2.0, 0.0], inertia(is))
        .unwrap();
    let swing_foot = m
        .add_body(Some(swing_shank), rev(0.0, -ls), "swing foot", mf, [lf / 2.0, 0.0, 0.0], inertia(i_f))
        .unwrap();
    m.add_body(Some(thigh), rev(0.0, lt), "upper body", 50.0, [0.0, 0.3, 0.0], inertia(3.0)).unwrap();
    for (name, body) in [("stance heel", foot), ("swing heel", swing_foot)] {
        m.add_contact(Contact {
            name: name.into(),
            body,
            centre: [0.0; 3],
            radius: 0.0,
            normal: [0.0, 1.0, 0.0],
            rows: ContactRows::Planar,
        })
        .unwrap();
    }
    m
}
