//! Random kinematic trees and states for the multibody property tests (in the manner of
//! Pinocchio's `humanoidRandom` and spatial_v2's `autoTree`): seeded, planar or spatial, up
//! to 12 bodies.
#![allow(dead_code)]

use ambler::mech::multibody::spatial::Transform;
use ambler::mech::multibody::spatial::{M3, mat_mul, rotation_about, transpose};
use ambler::mech::multibody::{Contact, ContactRows, Joint, JointKind, Model};

/// SplitMix64 (Steele, Lea & Flood 2014): a small seeded generator.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }
    pub fn unit3(&mut self) -> [f64; 3] {
        loop {
            let a = [self.uniform(-1.0, 1.0), self.uniform(-1.0, 1.0), self.uniform(-1.0, 1.0)];
            let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
            if n > 0.1 && n <= 1.0 {
                return a.map(|x| x / n);
            }
        }
    }
}

/// What kind of root a tree gets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Root {
    /// Any joint (fixed base).
    Any,
    /// A floating joint (planar 3-DOF or spatial 6-DOF).
    Floating,
    /// No floating joint anywhere (so `q' = v` everywhere).
    NoQuaternion,
}

fn random_inertia(rng: &mut Rng, planar: bool) -> M3<f64> {
    let d = [rng.uniform(0.01, 0.3), rng.uniform(0.01, 0.3), rng.uniform(0.01, 0.3)];
    let diag = [[d[0], 0.0, 0.0], [0.0, d[1], 0.0], [0.0, 0.0, d[2]]];
    if planar {
        return diag;
    }
    let e = rotation_about(rng.unit3(), rng.uniform(-3.0, 3.0));
    mat_mul(&transpose(&e), &mat_mul(&diag, &e))
}

/// A random tree of `nb` bodies, planar or spatial, with one contact on a random body.
pub fn random_tree(seed: u64, nb: usize, planar: bool, root: Root) -> Model {
    let mut rng = Rng(seed);
    let mut m = Model::new([0.0, -9.81, 0.0]);
    for i in 0..nb {
        let parent = if i == 0 { None } else { Some(rng.below(i)) };
        let kind = if i == 0 && root != Root::Any {
            match (planar, root) {
                (true, _) => JointKind::Planar,
                (false, Root::Floating) => JointKind::Floating,
                (false, _) => JointKind::Revolute { axis: rng.unit3() },
            }
        } else {
            let pick = rng.below(10);
            match (planar, pick) {
                (true, 0..=6) => JointKind::Revolute { axis: [0.0, 0.0, 1.0] },
                (true, 7 | 8) => {
                    let a = rng.uniform(-3.2, 3.2);
                    JointKind::Prismatic { axis: [a.cos(), a.sin(), 0.0] }
                }
                (true, _) => JointKind::Planar,
                (false, 0..=6) => JointKind::Revolute { axis: rng.unit3() },
                (false, 7 | 8) => JointKind::Prismatic { axis: rng.unit3() },
                (false, _) if root != Root::NoQuaternion => JointKind::Floating,
                (false, _) => JointKind::Revolute { axis: rng.unit3() },
            }
        };
        let placement = if planar {
            Transform {
                rot: rotation_about([0.0, 0.0, 1.0], rng.uniform(-3.0, 3.0)),
                trans: [rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), 0.0],
            }
        } else {
            Transform {
                rot: rotation_about(rng.unit3(), rng.uniform(-3.0, 3.0)),
                trans: [rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)],
            }
        };
        let com = if planar {
            [rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 0.0]
        } else {
            [rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)]
        };
        let mass = rng.uniform(0.2, 2.0);
        let inertia = random_inertia(&mut rng, planar);
        m.add_body(parent, Joint { kind, placement }, &format!("body {i}"), mass, com, inertia).unwrap();
    }
    let body = rng.below(nb);
    let centre =
        [rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), if planar { 0.0 } else { rng.uniform(-0.5, 0.5) }];
    let normal = if planar {
        let a = rng.uniform(-0.3, 0.3);
        [a.sin(), a.cos(), 0.0]
    } else {
        rng.unit3()
    };
    let rows = if planar { ContactRows::Planar } else { ContactRows::Spatial };
    m.add_contact(Contact { name: "foot".into(), body, centre, radius: rng.uniform(0.0, 0.4), normal, rows })
        .unwrap();
    m
}

/// A random configuration (unit quaternions for floating joints) and a random vector of
/// `nv` entries in `[-s, s]`.
pub fn random_q(model: &Model, rng: &mut Rng) -> Vec<f64> {
    let mut q = vec![0.0; model.nq];
    for (i, j) in model.joints.iter().enumerate() {
        let s = model.q_start[i];
        match j.kind {
            JointKind::Floating => {
                for k in 0..3 {
                    q[s + k] = rng.uniform(-1.0, 1.0);
                }
                let qt = [
                    rng.uniform(-1.0, 1.0),
                    rng.uniform(-1.0, 1.0),
                    rng.uniform(-1.0, 1.0),
                    rng.uniform(-1.0, 1.0),
                ];
                let n = qt.iter().map(|x| x * x).sum::<f64>().sqrt();
                for k in 0..4 {
                    q[s + 3 + k] = qt[k] / n;
                }
            }
            _ => {
                for k in 0..j.kind.nq() {
                    q[s + k] = rng.uniform(-2.0, 2.0);
                }
            }
        }
    }
    q
}

pub fn random_v(n: usize, rng: &mut Rng, s: f64) -> Vec<f64> {
    (0..n).map(|_| rng.uniform(-s, s)).collect()
}

/// The largest absolute entry, plus one: the scale relative tolerances are taken against.
pub fn scale(x: &[f64]) -> f64 {
    1.0 + x.iter().fold(0.0f64, |a, v| a.max(v.abs()))
}
