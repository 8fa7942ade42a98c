//! The seven-link walker of seed 001 as a multibody tree: its description (bodies, joints,
//! mass properties), and its mass matrix and bias `C v + g` at a fixed state, as JSON, for
//! `scripts/mujoco_crosscheck.py` to rebuild in MuJoCo and compare.
//!
//! `cargo run --release --example multibody_seven_link`

#[path = "../tests/support/seven_link.rs"]
mod seven_link;

use ambler::mech::multibody::{Data, JointKind, bias_force, mass_matrix};
use serde_json::json;

fn main() {
    let model = seven_link::seven_link_walker();
    let q = [0.12, 0.03, -0.2, 0.35, -0.1, 0.6, -0.45, 0.3, 0.05];
    let v = [0.4, -0.2, 1.1, -0.7, 0.5, -1.3, 0.9, -0.6, 0.2];
    let mut d = Data::<f64>::new(&model);
    let m = mass_matrix(&model, &mut d, &q).expect("sizes").to_vec();
    let h = bias_force(&model, &mut d, &q, &v).expect("sizes").to_vec();
    let bodies: Vec<_> = (0..model.nb())
        .map(|i| {
            let b = &model.bodies[i];
            let j = &model.joints[i];
            json!({
                "name": b.name,
                "parent": model.parent[i],
                "joint": match j.kind { JointKind::Planar => "planar", JointKind::Revolute { .. } => "hinge z", _ => "other" },
                "position": j.placement.trans,
                "mass": b.mass,
                "com": b.com,
                "inertia": [b.inertia_com[0][0], b.inertia_com[1][1], b.inertia_com[2][2]],
            })
        })
        .collect();
    let out =
        json!({ "gravity": model.gravity, "bodies": bodies, "q": q, "v": v, "mass_matrix": m, "bias": h });
    println!("{}", serde_json::to_string_pretty(&out).expect("json"));
}
