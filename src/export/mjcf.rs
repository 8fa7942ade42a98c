//! A planar walker from a walker file as MuJoCo's MJCF: the same links, masses and
//! inertias, feet as spheres (the arc of an arc foot, a small ball at a point foot), knee
//! stops as joint limits, the ramp as an inclined plane, and a keyframe at a gait's start.
//!
//! Frames: MuJoCo's x is Ambler's world x (forward, horizontal), its z Ambler's y (up); the
//! walker moves in the x-z plane and every hinge turns about +y, which maps a body's +z to
//! `(sin th, cos th)`: Ambler's link direction `u = (sin th, cos th)` at angle `th` from the
//! vertical, and its `p = (cos th, -sin th)` to the body's +x. The tree is rooted at the hip
//! (slide x, slide z): each leg hangs from a hinge at the hip (its absolute angle), a shank
//! from a hinge at the knee (the relative angle `th_shank - th_thigh`, limited below by the
//! stop at `-knee_stop`, as the knee-strike guard of `walkers/mech_walker`, and held there by
//! a switchable joint equality `lock_a`/`lock_b`, Ambler's knee lock). The plane passes
//! through the stance contact at the origin with normal `(sin slope, cos slope)`, so the
//! walker's world positions are MuJoCo's.

use super::ExportError;
use crate::error::Result;
use crate::mech::{self, Model, Point};
use crate::walkers::{MechWalker, Walker};
use std::fmt::Write as _;

/// Radius of the ball standing for a point foot, as a fraction of the longest leg.
pub const POINT_FOOT_BALL: f64 = 0.01;
/// Rotational inertia given to a body that has none (point masses on a link, the hip),
/// `m (1e-3 L)^2`: MuJoCo needs a positive inertia in every moving body; it changes the
/// mass matrix by a relative 1e-6.
const INERTIA_FLOOR: f64 = 1e-6;
/// MuJoCo's time step and its contacts' time constant, in units of the walker's natural time
/// `sqrt(L / g)`.
pub const TIMESTEP: f64 = 1e-4;
pub const CONTACT_TIME: f64 = 1e-2;
/// Most flexion of a knee, from straight [rad].
const MAX_FLEXION: f64 = 2.5;

/// How an exported walker is laid out, for the tools that drive it.
#[derive(Clone, Debug, PartialEq)]
pub struct MjcfLayout {
    /// The MJCF text.
    pub xml: String,
    /// Names of the hinge joints of leg A (stance at the keyframe) and leg B, hip first.
    pub leg_a: Vec<String>,
    pub leg_b: Vec<String>,
    /// The foot geoms of leg A and B.
    pub feet: [String; 2],
}

/// The links of one leg from the hip down.
struct Leg {
    links: Vec<usize>,
}

fn n(v: f64) -> String {
    crate::io::shortest(v)
}

/// Where point `pt` on link `k` lies in that link's body frame (origin at the link's upper
/// end, +z along `u`, +x along `p`): `(x, z)`.
fn local(model: &Model, k: usize, pt: &Point) -> (f64, f64) {
    let l = &model.links[k];
    let [a, b] = pt.ab[k];
    let [a0, b0] = l.origin.ab[k];
    (b - b0, a - a0 - l.length)
}

/// The chain of links from the hip down to a foot: each link's upper end is the hip or the
/// lower end of the link above it.
fn legs(model: &Model) -> Result<[Leg; 2]> {
    let top = |k: usize| model.links[k].origin.plus(k, model.links[k].length, 0.0);
    let same = |p: &Point, q: &Point| (0..model.nl()).all(|k| p.ab[k] == q.ab[k]);
    let mut out = Vec::new();
    for k in 0..model.nl() {
        if !same(&top(k), &model.hip) {
            continue;
        }
        let mut links = vec![k];
        loop {
            let last = *links.last().expect("a leg has a link");
            let below =
                (0..model.nl()).find(|&j| !links.contains(&j) && same(&top(j), &model.links[last].origin));
            match below {
                Some(j) => links.push(j),
                None => break,
            }
        }
        out.push(Leg { links });
    }
    let [a, b]: [Leg; 2] = out.try_into().map_err(|v: Vec<Leg>| ExportError::Legs { legs: v.len() })?;
    Ok([a, b])
}

/// The MJCF of a passive planar walker file, with a keyframe at the start-of-step state `x0`
/// (leg A the stance leg). Walkers with a torso, a hip torque law or a push-off are refused:
/// MJCF holds the mechanism, not Ambler's controllers.
pub fn mjcf<const N: usize>(w: &MechWalker<N>, x0: &[f64; N], keyframe: &str) -> Result<MjcfLayout> {
    let m = &w.model;
    let refuse =
        |actuator: &'static str| Err(ExportError::Actuated { model: w.name().into(), actuator }.into());
    if m.torso.is_some() {
        return refuse("a torso held by a PD torque");
    }
    if m.hip_control.is_some() {
        return refuse("a hip torque law");
    }
    if w.pushoff.is_some() {
        return refuse("a push-off");
    }
    let [leg_a, leg_b] = legs(m)?;
    // leg A must hold the stance foot (link `root`)
    let (leg_a, leg_b) = if leg_a.links.contains(&m.root) { (leg_a, leg_b) } else { (leg_b, leg_a) };
    let frames = mech::frames(m, 0, x0);
    let longest: f64 = [&leg_a, &leg_b]
        .iter()
        .map(|l| l.links.iter().map(|&k| m.links[k].length).sum::<f64>())
        .fold(0.0, f64::max);
    let ball = if m.radius > 0.0 { m.radius } else { POINT_FOOT_BALL * longest };
    let g = m.gravity;
    let mut xml = String::new();
    let _ = writeln!(xml, "<mujoco model=\"{}\">", w.name());
    let _ = writeln!(
        xml,
        "  <!-- written by ambler export: {} ({}), planar in x-z, hinges about +y; keyframe '{keyframe}' -->",
        w.name(),
        w.params().pairs().iter().map(|(k, v)| format!("{k} = {}", n(*v))).collect::<Vec<_>>().join(", ")
    );
    let _ = writeln!(xml, "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>");
    // the natural time sqrt(L/g): steps of 1e-4 of it, contacts with a time constant of 1e-2
    let t = (longest / g).sqrt();
    let _ = writeln!(
        xml,
        "  <option gravity=\"0 0 {}\" timestep=\"{}\" integrator=\"RK4\"/>",
        n(-g),
        n(TIMESTEP * t)
    );
    let _ = writeln!(xml, "  <default><geom solref=\"{} 1\"/></default>", n(CONTACT_TIME * t));
    let _ = writeln!(xml, "  <worldbody>");
    let _ = writeln!(
        xml,
        "    <geom name=\"ramp\" type=\"plane\" size=\"{} 1 0.1\" pos=\"0 0 0\" euler=\"0 {} 0\" contype=\"0\" conaffinity=\"1\" friction=\"1 0.005 0.0001\"/>",
        n(1000.0 * longest),
        n(m.slope)
    );
    let hip_mass: f64 = m.bodies.iter().filter(|b| b.link.is_none()).map(|b| b.mass).sum();
    let _ = writeln!(xml, "    <body name=\"hip\" pos=\"0 0 0\">");
    let _ = writeln!(xml, "      <joint name=\"hip_x\" type=\"slide\" axis=\"1 0 0\" damping=\"0\"/>");
    let _ = writeln!(xml, "      <joint name=\"hip_z\" type=\"slide\" axis=\"0 0 1\" damping=\"0\"/>");
    let hm = hip_mass.max(1e-9 * longest);
    let hi = hm * INERTIA_FLOOR * longest * longest;
    let _ = writeln!(
        xml,
        "      <inertial pos=\"0 0 0\" mass=\"{}\" diaginertia=\"{} {} {}\"/>",
        n(hm),
        n(hi),
        n(hi),
        n(hi)
    );
    let mut names = [Vec::new(), Vec::new()];
    let mut feet = [String::new(), String::new()];
    for (side, leg) in [(0usize, &leg_a), (1, &leg_b)] {
        let tag = if side == 0 { "a" } else { "b" };
        let mut indent = 6;
        for (depth, &k) in leg.links.iter().enumerate() {
            let pad = " ".repeat(indent);
            let link = &m.links[k];
            let pos = if depth == 0 {
                "0 0 0".to_string()
            } else {
                format!("0 0 {}", n(-m.links[leg.links[depth - 1]].length))
            };
            let segment = if depth == 0 && leg.links.len() > 1 {
                "thigh"
            } else if depth == 0 {
                "leg"
            } else {
                "shank"
            };
            let body = format!("{segment}_{tag}");
            let _ = writeln!(xml, "{pad}<body name=\"{body}\" pos=\"{pos}\">");
            let joint = if depth == 0 { format!("hip_{tag}") } else { format!("knee_{tag}") };
            if depth == 0 {
                let _ = writeln!(xml, "{pad}  <joint name=\"{joint}\" type=\"hinge\" axis=\"0 1 0\"/>");
            } else {
                let _ = writeln!(
                    xml,
                    "{pad}  <joint name=\"{joint}\" type=\"hinge\" axis=\"0 1 0\" limited=\"true\" range=\"{} {}\"/>",
                    n(0.0 - m.knee_stop + 0.0),
                    n(MAX_FLEXION)
                );
            }
            names[side].push(joint);
            // the link's masses as one inertial: total mass, mass centre, planar inertia
            let on: Vec<_> = m.bodies.iter().filter(|b| b.link == Some(k)).collect();
            let mass: f64 = on.iter().map(|b| b.mass).sum();
            let (cx, cz) = if mass > 0.0 {
                on.iter().fold((0.0, 0.0), |(x, z), b| {
                    let (bx, bz) = local(m, k, &b.com);
                    (x + b.mass * bx / mass, z + b.mass * bz / mass)
                })
            } else {
                (0.0, -0.5 * link.length)
            };
            let inertia: f64 = on
                .iter()
                .map(|b| {
                    let (bx, bz) = local(m, k, &b.com);
                    b.inertia + b.mass * ((bx - cx).powi(2) + (bz - cz).powi(2))
                })
                .sum::<f64>();
            let mass = mass.max(1e-9 * longest);
            let inertia = inertia.max(mass * INERTIA_FLOOR * longest * longest);
            let _ = writeln!(
                xml,
                "{pad}  <inertial pos=\"{} 0 {}\" mass=\"{}\" diaginertia=\"{} {} {}\"/>",
                n(cx),
                n(cz),
                n(mass),
                n(inertia),
                n(inertia),
                n(inertia)
            );
            let _ = writeln!(
                xml,
                "{pad}  <geom name=\"{body}_link\" type=\"capsule\" fromto=\"0 0 0 0 0 {}\" size=\"{}\" contype=\"0\" conaffinity=\"0\" rgba=\"0.3 0.4 0.7 1\"/>",
                n(-link.length),
                n(0.2 * ball.min(0.05 * longest).max(0.005 * longest))
            );
            if depth + 1 == leg.links.len() {
                // the foot: the arc's centre (the foot point for point feet, raised by the
                // ball's radius along the link so that the ball touches where the point does)
                let point = if side == 0 { Point::default() } else { m.swing_foot };
                let (x, z) = local(m, k, &point);
                let centre = if m.radius > 0.0 { (x, z) } else { (x, z + ball) };
                let foot = format!("foot_{tag}");
                let _ = writeln!(
                    xml,
                    "{pad}  <geom name=\"{foot}\" type=\"sphere\" pos=\"{} 0 {}\" size=\"{}\" contype=\"1\" conaffinity=\"0\" condim=\"3\" rgba=\"0.8 0.3 0.2 1\"/>",
                    n(centre.0),
                    n(centre.1),
                    n(ball)
                );
                feet[side] = foot;
            }
            indent += 2;
        }
        for d in (0..leg.links.len()).rev() {
            let _ = writeln!(xml, "{}</body>", " ".repeat(6 + 2 * d));
        }
    }
    let _ = writeln!(xml, "    </body>");
    let _ = writeln!(xml, "  </worldbody>");
    if m.knees.is_some() {
        // Ambler's knee locks: the stance knee held at its stop, the swing knee from knee
        // strike to heel strike (walkers/mech_walker's phases); a driver switches them with
        // `data.eq_active` (see python/ambler/mujoco.py)
        let _ = writeln!(xml, "  <equality>");
        for (tag, on) in [("a", true), ("b", false)] {
            let _ = writeln!(
                xml,
                "    <joint name=\"lock_{tag}\" joint1=\"knee_{tag}\" polycoef=\"{} 0 0 0 0\" active=\"{on}\"/>",
                n(0.0 - m.knee_stop + 0.0)
            );
        }
        let _ = writeln!(xml, "  </equality>");
    }
    // the keyframe: hip position and velocity from the stance foot (rolling on its arc), each
    // hinge's angle and rate (relative to the link above for a knee)
    let hip = mech::point_position(m, &frames, &m.hip);
    let hip_v = mech::point_velocity(m, &frames, &m.hip, m.root);
    let mut qpos = vec![hip[0], hip[1]];
    let mut qvel = vec![hip_v[0], hip_v[1]];
    for leg in [&leg_a, &leg_b] {
        let mut above = (0.0, 0.0);
        for &k in &leg.links {
            qpos.push(frames.angle[k] - above.0);
            qvel.push(frames.rate[k] - above.1);
            above = (frames.angle[k], frames.rate[k]);
        }
    }
    let join = |v: &[f64]| v.iter().map(|x| n(*x)).collect::<Vec<_>>().join(" ");
    let _ = writeln!(xml, "  <keyframe>");
    let _ = writeln!(xml, "    <key name=\"{keyframe}\" qpos=\"{}\" qvel=\"{}\"/>", join(&qpos), join(&qvel));
    let _ = writeln!(xml, "  </keyframe>");
    let _ = writeln!(xml, "</mujoco>");
    Ok(MjcfLayout { xml, leg_a: names[0].clone(), leg_b: names[1].clone(), feet })
}
