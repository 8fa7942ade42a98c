//! A sagittal body drawn as a stick figure: its segments as lines, its joint centres as dots,
//! its contact points (filled while in contact), its sole spheres, and each foot's ground
//! reaction force as an arrow from the centre of pressure, `scale` newtons to the metre.
//!
//! The figure holds world points only; the models' forward kinematics fill it
//! ([`super::human_poses`]), so a picture of any body model is drawn the same way.

use crate::viz::{Animation, Shape};

/// A point in the sagittal plane, world coordinates (x forward, y up) \[m\].
pub type P2 = (f64, f64);

/// A force applied at a point: the ground reaction of one foot at its centre of pressure, or
/// the force of one sole sphere at its contact point \[N\].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AppliedForce {
    pub at: P2,
    pub force: P2,
}

/// One body in one pose.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct BodyFigure {
    /// Each segment as a line from one point to another.
    pub segments: Vec<(P2, P2)>,
    /// Joint centres.
    pub joints: Vec<P2>,
    /// Contact points, and whether each is in contact.
    pub contacts: Vec<(P2, bool)>,
    /// Sole spheres: centre and radius \[m\].
    pub spheres: Vec<(P2, f64)>,
    /// Each foot's ground reaction at its centre of pressure (feet off the ground left out).
    pub loads: Vec<AppliedForce>,
    /// Forces of the single contacts (drawn thinner).
    pub point_forces: Vec<AppliedForce>,
}

/// How a figure is drawn: palette colours of the body and of its forces.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Style {
    pub body: usize,
    pub force: usize,
    /// Line width of the segments \[px\].
    pub width: f64,
}

/// The simulated body: blue, its forces vermillion.
pub const SIMULATED: Style = Style { body: 0, force: 1, width: 3.0 };
/// The measured body: grey, its forces purple, drawn under the simulated one.
pub const MEASURED: Style = Style { body: 8, force: 10, width: 5.0 };

/// Radius of a joint centre's dot and of a contact point's \[m\].
const JOINT_R: f64 = 0.012;
const CONTACT_R: f64 = 0.008;

/// An arrow for `force` from `at`: a shaft `force / scale` long \[m\] and a head of 0.04 m (or a
/// quarter of the shaft if shorter). A zero force draws nothing.
pub fn arrow(f: &AppliedForce, scale: f64, width: f64, color: usize) -> Vec<Shape> {
    let tip = (f.at.0 + f.force.0 / scale, f.at.1 + f.force.1 / scale);
    let (dx, dy) = (tip.0 - f.at.0, tip.1 - f.at.1);
    let len = (dx * dx + dy * dy).sqrt();
    if !(len.is_finite() && len > 0.0) {
        return Vec::new();
    }
    let head = (0.25 * len).min(0.04);
    let (ux, uy) = (dx / len, dy / len);
    let base = (tip.0 - head * ux, tip.1 - head * uy);
    let half = 0.4 * head;
    vec![
        Shape::Line { a: f.at, b: base, width, color },
        Shape::Polygon {
            points: vec![
                tip,
                (base.0 - half * uy, base.1 + half * ux),
                (base.0 + half * uy, base.1 - half * ux),
            ],
            fill_color: color,
        },
    ]
}

impl BodyFigure {
    /// The shapes of the figure in `style`, forces at `scale` \[N/m\].
    pub fn shapes(&self, style: Style, scale: f64) -> Vec<Shape> {
        let mut out = Vec::new();
        for (a, b) in &self.segments {
            out.push(Shape::Line { a: *a, b: *b, width: style.width, color: style.body });
        }
        for (c, r) in &self.spheres {
            out.push(Shape::Circle { c: *c, r: *r, fill: false, color: style.body });
        }
        for c in &self.joints {
            out.push(Shape::Circle { c: *c, r: JOINT_R, fill: true, color: 7 });
        }
        for (c, on) in &self.contacts {
            out.push(Shape::Circle { c: *c, r: CONTACT_R, fill: *on, color: style.force });
        }
        for f in &self.point_forces {
            out.extend(arrow(f, scale, 1.0, style.force));
        }
        for f in &self.loads {
            out.extend(arrow(f, scale, 2.5, style.force));
            out.push(Shape::Circle { c: f.at, r: CONTACT_R, fill: true, color: style.force });
        }
        out
    }

    /// The highest point and the mean x of the joints, where a legend goes.
    fn top(&self) -> Option<P2> {
        let ys = self.segments.iter().flat_map(|(a, b)| [a.1, b.1]);
        let top = ys.fold(f64::NEG_INFINITY, f64::max);
        let n = self.joints.len();
        (n > 0 && top.is_finite()).then(|| (self.joints.iter().map(|p| p.0).sum::<f64>() / n as f64, top))
    }
}

/// One frame: the time, a counter for the readout, the bodies with their styles, and lines of
/// text drawn above the first body.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneFrame {
    pub time: f64,
    pub step: usize,
    pub bodies: Vec<(BodyFigure, Style)>,
    pub notes: Vec<String>,
}

/// How far above the bodies' top \[m\] the legend's first line is drawn.
const LEGEND_RISE: f64 = 0.35;

/// The animation of `frames` on the ground `y = 0`, at `fps` frames a second of playback, the
/// forces at `scale` \[N/m\]; `legend` lines (what each colour is, the force scale) are drawn
/// above the bodies in every frame, then the frame's notes.
pub fn body_animation(
    title: &str,
    frames: &[SceneFrame],
    scale: f64,
    fps: f64,
    legend: &[String],
) -> Animation {
    let mut anim = Animation::new(title);
    anim.fps = fps;
    anim.width = 800;
    anim.height = 500;
    let (mut x0, mut x1) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut y1 = f64::NEG_INFINITY;
    for f in frames {
        let mut shapes = Vec::new();
        for (body, style) in &f.bodies {
            shapes.extend(body.shapes(*style, scale));
            for (a, b) in &body.segments {
                x0 = x0.min(a.0.min(b.0));
                x1 = x1.max(a.0.max(b.0));
                y1 = y1.max(a.1.max(b.1));
            }
        }
        if let Some((x, top)) = f.bodies.first().and_then(|(b, _)| b.top()) {
            for (k, line) in legend.iter().chain(&f.notes).enumerate() {
                shapes.push(Shape::Text {
                    at: (x - 0.6, top + LEGEND_RISE - 0.07 * k as f64),
                    text: line.clone(),
                });
            }
        }
        anim.push(f.time, f.step, shapes);
    }
    if x0.is_finite() && y1.is_finite() {
        anim.ground = vec![(x0 - 1.0, 0.0), (x1 + 1.0, 0.0)];
        // the camera frames the bodies and the legend above them, not the force arrows: an
        // arrow longer than the view (a constraint force's spike) is cut at its edge rather
        // than shrinking the bodies; the title and readout take the top 0.3 m or so
        anim.view = Some((x0 - 0.8, x1 + 0.8, -0.3, y1 + LEGEND_RISE + 0.45));
    }
    anim
}
