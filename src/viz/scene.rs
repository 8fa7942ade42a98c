//! Stick-figure scenes: shapes in world coordinates (y up), frames, and the
//! camera that turns them into pictures with an equal aspect ratio.
//!
//! Units: positions, radii and view extents are in world units; line widths
//! (`Line::width`, `Arc::width`) are in output pixels, so a leg stays equally
//! thick however far the camera zooms out.

use std::fmt::Write as _;

use super::palette;
use super::svgutil::{n, svg_open, xml_escape};

/// One primitive of a stick figure, in world coordinates (y up).
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// Segment from `a` to `b`, `width` px wide, palette colour `color`.
    Line {
        /// Start point.
        a: (f64, f64),
        /// End point.
        b: (f64, f64),
        /// Stroke width in px.
        width: f64,
        /// Palette colour index.
        color: usize,
    },
    /// Circle of radius `r` (world units), filled or outlined (2 px).
    Circle {
        /// Centre.
        c: (f64, f64),
        /// Radius in world units.
        r: f64,
        /// Filled disc if `true`, outline if `false`.
        fill: bool,
        /// Palette colour index.
        color: usize,
    },
    /// Circular arc from angle `start` to `end` (radians, counter-clockwise
    /// positive in world coordinates).
    Arc {
        /// Centre.
        c: (f64, f64),
        /// Radius in world units.
        r: f64,
        /// Start angle \[rad\].
        start: f64,
        /// End angle \[rad\].
        end: f64,
        /// Stroke width in px.
        width: f64,
        /// Palette colour index.
        color: usize,
    },
    /// Filled polygon.
    Polygon {
        /// Corner points.
        points: Vec<(f64, f64)>,
        /// Palette colour index of the fill.
        fill_color: usize,
    },
    /// A text label whose baseline starts at `at`, 14 px high.
    Text {
        /// Position of the start of the baseline.
        at: (f64, f64),
        /// The text.
        text: String,
    },
}

impl Shape {
    /// All coordinates are finite (shapes that are not are skipped when drawing).
    pub fn is_finite(&self) -> bool {
        let f = |p: &(f64, f64)| p.0.is_finite() && p.1.is_finite();
        match self {
            Shape::Line { a, b, width, .. } => f(a) && f(b) && width.is_finite(),
            Shape::Circle { c, r, .. } => f(c) && r.is_finite(),
            Shape::Arc { c, r, start, end, width, .. } => {
                f(c) && r.is_finite() && start.is_finite() && end.is_finite() && width.is_finite()
            }
            Shape::Polygon { points, .. } => points.iter().all(f),
            Shape::Text { at, .. } => f(at),
        }
    }

    /// Bounding box `(xmin, xmax, ymin, ymax)` in world units.
    pub fn bbox(&self) -> Option<(f64, f64, f64, f64)> {
        if !self.is_finite() {
            return None;
        }
        let mut b = BBox::default();
        match self {
            Shape::Line { a, b: e, .. } => {
                b.add(*a);
                b.add(*e);
            }
            Shape::Circle { c, r, .. } | Shape::Arc { c, r, .. } => {
                b.add((c.0 - r.abs(), c.1 - r.abs()));
                b.add((c.0 + r.abs(), c.1 + r.abs()));
            }
            Shape::Polygon { points, .. } => points.iter().for_each(|p| b.add(*p)),
            Shape::Text { at, .. } => b.add(*at),
        }
        b.get()
    }

    /// Points whose mean is used as the centroid the camera follows.
    fn anchor_points(&self, out: &mut Vec<(f64, f64)>) {
        if !self.is_finite() {
            return;
        }
        match self {
            Shape::Line { a, b, .. } => {
                out.push(*a);
                out.push(*b);
            }
            Shape::Circle { c, .. } | Shape::Arc { c, .. } => out.push(*c),
            Shape::Polygon { points, .. } => out.extend(points.iter().copied()),
            Shape::Text { .. } => {}
        }
    }
}

#[derive(Debug, Clone, Copy)]
struct BBox {
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
}

impl Default for BBox {
    fn default() -> Self {
        BBox { x0: f64::INFINITY, x1: f64::NEG_INFINITY, y0: f64::INFINITY, y1: f64::NEG_INFINITY }
    }
}

impl BBox {
    fn add(&mut self, p: (f64, f64)) {
        if p.0.is_finite() && p.1.is_finite() {
            self.x0 = self.x0.min(p.0);
            self.x1 = self.x1.max(p.0);
            self.y0 = self.y0.min(p.1);
            self.y1 = self.y1.max(p.1);
        }
    }
    fn merge(&mut self, o: (f64, f64, f64, f64)) {
        self.add((o.0, o.2));
        self.add((o.1, o.3));
    }
    fn get(&self) -> Option<(f64, f64, f64, f64)> {
        (self.x0 <= self.x1).then_some((self.x0, self.x1, self.y0, self.y1))
    }
}

/// One animation frame.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Frame {
    /// Simulation time \[s\], shown as `t = 1.23 s`.
    pub time: f64,
    /// Step counter, shown as `step 4`.
    pub step: usize,
    /// What to draw.
    pub shapes: Vec<Shape>,
    /// What to draw in each of the animation's [`Panel`]s, in the panel's own world
    /// coordinates (empty without panels).
    pub beside: Vec<Vec<Shape>>,
}

/// A further view drawn to the right of the main one in every frame (a front view beside a
/// side view), with its own ground and camera, chosen as the main one's is; the picture is
/// as high as the animation and wider by the panel's width.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// Label drawn in the panel's top-left corner.
    pub title: String,
    /// Width in px.
    pub width: u32,
    /// Ground polyline drawn in every frame (filled below).
    pub ground: Vec<(f64, f64)>,
    /// Fixed view, as [`Animation::view`]; `None` = automatic.
    pub view: Option<(f64, f64, f64, f64)>,
}

/// A sequence of frames with a camera.
#[derive(Debug, Clone, PartialEq)]
pub struct Animation {
    /// Title drawn in the top-left corner.
    pub title: String,
    /// The frames, in order.
    pub frames: Vec<Frame>,
    /// Playback rate in frames per second of simulation-time display.
    pub fps: f64,
    /// Fixed view `(xmin, xmax, ymin, ymax)` in world units (widened to the
    /// picture's aspect ratio); `None` = automatic: a still camera if the
    /// whole motion fits comfortably, else a camera that follows the
    /// (smoothed) centroid of the shapes.
    pub view: Option<(f64, f64, f64, f64)>,
    /// Ground polyline drawn in every frame (filled below).
    pub ground: Vec<(f64, f64)>,
    /// Picture width in px (default 640).
    pub width: u32,
    /// Picture height in px (default 400).
    pub height: u32,
    /// Unit of the frame times in the readout (`s`, or a scaled unit such as `sqrt(l/g)`).
    pub time_unit: String,
    /// Views drawn beside the main one, left to right (each frame's [`Frame::beside`]).
    pub panels: Vec<Panel>,
}

impl Animation {
    /// An empty 640×400 animation at 30 fps with an automatic camera.
    pub fn new(title: impl Into<String>) -> Self {
        Animation {
            title: title.into(),
            frames: Vec::new(),
            fps: 30.0,
            view: None,
            ground: Vec::new(),
            width: 640,
            height: 400,
            time_unit: "s".into(),
            panels: Vec::new(),
        }
    }
    /// Appends a frame.
    pub fn push(&mut self, time: f64, step: usize, shapes: Vec<Shape>) {
        self.frames.push(Frame { time, step, shapes, beside: Vec::new() });
    }
    /// Appends a frame with the shapes of each panel.
    pub fn push_with_panels(&mut self, time: f64, step: usize, shapes: Vec<Shape>, beside: Vec<Vec<Shape>>) {
        self.frames.push(Frame { time, step, shapes, beside });
    }
    /// Panel `k` as an animation of its own (its frames, ground and width), from which its
    /// camera is chosen.
    fn panel_animation(&self, k: usize) -> Animation {
        let p = &self.panels[k];
        let frames = self
            .frames
            .iter()
            .map(|f| Frame {
                time: f.time,
                step: f.step,
                shapes: f.beside.get(k).cloned().unwrap_or_default(),
                beside: Vec::new(),
            })
            .collect();
        Animation {
            title: p.title.clone(),
            frames,
            fps: self.fps,
            view: p.view,
            ground: p.ground.clone(),
            width: p.width,
            height: self.height,
            time_unit: self.time_unit.clone(),
            panels: Vec::new(),
        }
    }
}

/// The readout text of a frame: `t = 1.23 s  step 4`.
pub fn readout(anim: &Animation, frame: &Frame) -> String {
    format!("t = {:.2} {}  step {}", frame.time, anim.time_unit, frame.step)
}

/// Size of the main view in px.
fn main_dims(anim: &Animation) -> (u32, u32) {
    (anim.width.clamp(16, 4096), anim.height.clamp(16, 4096))
}

/// Size of the whole picture in px: the main view and the panels beside it.
pub(crate) fn dims(anim: &Animation) -> (u32, u32) {
    let (w, h) = main_dims(anim);
    let panels: u32 = anim.panels.iter().map(|p| p.width.clamp(16, 4096)).sum();
    (w + panels, h)
}

/// Where each panel starts and how wide it is, in px.
pub(crate) fn panel_columns(anim: &Animation) -> Vec<(u32, u32)> {
    let mut x = main_dims(anim).0;
    anim.panels
        .iter()
        .map(|p| {
            let w = p.width.clamp(16, 4096);
            x += w;
            (x - w, w)
        })
        .collect()
}

/// Each panel's cameras, one per frame (panel by panel), shifted to the panel's column.
pub(crate) fn panel_cameras(anim: &Animation) -> Vec<Vec<Camera>> {
    let (_, h) = dims(anim);
    panel_columns(anim)
        .into_iter()
        .enumerate()
        .map(|(k, (x0, w))| {
            frame_views(&anim.panel_animation(k))
                .into_iter()
                .map(|v| Camera::new(v, w, h).shifted(x0))
                .collect()
        })
        .collect()
}

/// Widens `(xmin, xmax, ymin, ymax)` around its centre to the aspect
/// ratio `aspect` = width / height.
fn fit_aspect(v: (f64, f64, f64, f64), aspect: f64) -> (f64, f64, f64, f64) {
    let (mut w, mut h) = (v.1 - v.0, v.3 - v.2);
    if !(w.is_finite() && w > 0.0) {
        w = 0.0;
    }
    if !(h.is_finite() && h > 0.0) {
        h = 0.0;
    }
    if w == 0.0 && h == 0.0 {
        w = 1.0;
        h = 1.0;
    }
    let cx = if (v.0 + v.1).is_finite() { (v.0 + v.1) / 2.0 } else { 0.0 };
    let cy = if (v.2 + v.3).is_finite() { (v.2 + v.3) / 2.0 } else { 0.0 };
    if w / aspect > h {
        h = w / aspect;
    } else {
        w = h * aspect;
    }
    (cx - w / 2.0, cx + w / 2.0, cy - h / 2.0, cy + h / 2.0)
}

fn smooth(values: &[f64], half: usize) -> Vec<f64> {
    let n = values.len();
    (0..n)
        .map(|i| {
            let a = i.saturating_sub(half);
            let b = (i + half + 1).min(n);
            values[a..b].iter().sum::<f64>() / (b - a) as f64
        })
        .collect()
}

/// The world-coordinate view `(xmin, xmax, ymin, ymax)` of every frame,
/// already fitted to the picture's aspect ratio (one entry per frame).
pub fn frame_views(anim: &Animation) -> Vec<(f64, f64, f64, f64)> {
    let (w, h) = main_dims(anim);
    let aspect = w as f64 / h as f64;
    let nf = anim.frames.len();
    if let Some(v) = anim.view {
        return vec![fit_aspect(v, aspect); nf];
    }
    let mut global = BBox::default();
    let mut max_w: f64 = 0.0;
    let mut max_h: f64 = 0.0;
    let mut cx = Vec::with_capacity(nf);
    let mut cy = Vec::with_capacity(nf);
    let mut pts = Vec::new();
    for f in &anim.frames {
        let mut b = BBox::default();
        pts.clear();
        for s in &f.shapes {
            if let Some(sb) = s.bbox() {
                b.merge(sb);
            }
            s.anchor_points(&mut pts);
        }
        if let Some(fb) = b.get() {
            global.merge(fb);
            max_w = max_w.max(fb.1 - fb.0);
            max_h = max_h.max(fb.3 - fb.2);
        }
        if pts.is_empty() {
            cx.push(f64::NAN);
            cy.push(f64::NAN);
        } else {
            cx.push(pts.iter().map(|p| p.0).sum::<f64>() / pts.len() as f64);
            cy.push(pts.iter().map(|p| p.1).sum::<f64>() / pts.len() as f64);
        }
    }
    let Some(g) = global.get() else {
        // nothing to draw: show the ground, or the unit square
        let mut gb = BBox::default();
        anim.ground.iter().for_each(|p| gb.add(*p));
        let v = gb.get().unwrap_or((-1.0, 1.0, -1.0, 1.0));
        return vec![fit_aspect(v, aspect); nf];
    };
    let pad = 1.3;
    let fixed = fit_aspect(
        (
            g.0 - (g.1 - g.0) * 0.12,
            g.1 + (g.1 - g.0) * 0.12,
            g.2 - (g.3 - g.2) * 0.12,
            g.3 + (g.3 - g.2) * 0.12,
        ),
        aspect,
    );
    let mut view_h = (max_h.max(max_w / aspect) * pad).max(1e-9);
    if !view_h.is_finite() || view_h <= 1e-9 {
        view_h = 1.0;
    }
    let view_w = view_h * aspect;
    if fixed.3 - fixed.2 <= 2.5 * view_h {
        return vec![fixed; nf];
    }
    // fill frames without shapes from neighbours, then smooth
    let fill = |v: &mut Vec<f64>, dflt: f64| {
        let mut last = v.iter().copied().find(|x| x.is_finite()).unwrap_or(dflt);
        for x in v.iter_mut() {
            if x.is_finite() {
                last = *x;
            } else {
                *x = last;
            }
        }
    };
    fill(&mut cx, (g.0 + g.1) / 2.0);
    fill(&mut cy, (g.2 + g.3) / 2.0);
    let half = ((anim.fps.max(1.0) / 4.0).round() as usize).max(1);
    let cx = smooth(&cx, half);
    let cy = smooth(&cy, half);
    let track_y = (g.3 - g.2) * 1.15 > view_h;
    let gy = (g.2 + g.3) / 2.0;
    (0..nf)
        .map(|i| {
            let y = if track_y { cy[i] } else { gy };
            (cx[i] - view_w / 2.0, cx[i] + view_w / 2.0, y - view_h / 2.0, y + view_h / 2.0)
        })
        .collect()
}

/// World → pixel mapping of one frame.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Camera {
    pub xmin: f64,
    pub ymin: f64,
    pub k: f64,
    pub h: f64,
}

impl Camera {
    pub fn new(view: (f64, f64, f64, f64), w: u32, h: u32) -> Self {
        let span = (view.1 - view.0).max(1e-12);
        Camera { xmin: view.0, ymin: view.2, k: w as f64 / span, h: h as f64 }
    }
    /// The same camera drawing `x0` px further right.
    pub fn shifted(self, x0: u32) -> Self {
        Camera { xmin: self.xmin - x0 as f64 / self.k, ..self }
    }
    pub fn p(&self, p: (f64, f64)) -> (f64, f64) {
        (
            ((p.0 - self.xmin) * self.k).clamp(-1e5, 1e5),
            (self.h - (p.1 - self.ymin) * self.k).clamp(-1e5, 1e5),
        )
    }
}

fn shape_svg(out: &mut String, s: &Shape, cam: &Camera) {
    if !s.is_finite() {
        return;
    }
    match s {
        Shape::Line { a, b, width, color } => {
            let (a, b) = (cam.p(*a), cam.p(*b));
            let _ = writeln!(
                out,
                "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"{}\" stroke-linecap=\"round\"/>",
                n(a.0),
                n(a.1),
                n(b.0),
                n(b.1),
                palette::hex(*color),
                n(width.max(0.0))
            );
        }
        Shape::Circle { c, r, fill, color } => {
            let c = cam.p(*c);
            let col = palette::hex(*color);
            let paint = if *fill {
                format!("fill=\"{col}\"")
            } else {
                format!("fill=\"none\" stroke=\"{col}\" stroke-width=\"2\"")
            };
            let _ = writeln!(
                out,
                "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" {paint}/>",
                n(c.0),
                n(c.1),
                n((r.abs() * cam.k).min(1e5))
            );
        }
        Shape::Arc { c, r, start, end, width, color } => {
            let rp = (r.abs() * cam.k).min(1e5);
            let sweep = end - start;
            let col = palette::hex(*color);
            if sweep.abs() >= std::f64::consts::TAU - 1e-9 {
                let c = cam.p(*c);
                let _ = writeln!(
                    out,
                    "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"none\" stroke=\"{col}\" stroke-width=\"{}\"/>",
                    n(c.0),
                    n(c.1),
                    n(rp),
                    n(width.max(0.0))
                );
                return;
            }
            let pa = cam.p((c.0 + r * start.cos(), c.1 + r * start.sin()));
            let pb = cam.p((c.0 + r * end.cos(), c.1 + r * end.sin()));
            let large = u8::from(sweep.abs() > std::f64::consts::PI);
            // counter-clockwise in world (y up) is sweep-flag 0 on screen (y down)
            let flag = u8::from(sweep < 0.0);
            let _ = writeln!(
                out,
                "<path d=\"M {} {} A {r} {r} 0 {large} {flag} {} {}\" fill=\"none\" stroke=\"{col}\" stroke-width=\"{}\" stroke-linecap=\"round\"/>",
                n(pa.0),
                n(pa.1),
                n(pb.0),
                n(pb.1),
                n(width.max(0.0)),
                r = n(rp)
            );
        }
        Shape::Polygon { points, fill_color } => {
            if points.len() < 2 {
                return;
            }
            let pts: Vec<String> = points
                .iter()
                .map(|p| {
                    let q = cam.p(*p);
                    format!("{},{}", n(q.0), n(q.1))
                })
                .collect();
            let _ = writeln!(
                out,
                "<polygon points=\"{}\" fill=\"{}\"/>",
                pts.join(" "),
                palette::hex(*fill_color)
            );
        }
        Shape::Text { at, text } => {
            let p = cam.p(*at);
            let _ = writeln!(
                out,
                "<text x=\"{}\" y=\"{}\" font-size=\"14\" fill=\"#222222\">{}</text>",
                n(p.0),
                n(p.1),
                xml_escape(text)
            );
        }
    }
}

/// Frame `index` as a standalone SVG picture (ground, shapes, title and
/// the `t = … s  step …` readout, and the panels beside). An index past the end gives an
/// empty scene.
pub fn frame_to_svg(anim: &Animation, index: usize) -> String {
    let views = frame_views(anim);
    let view = views.get(index).copied().unwrap_or((-1.0, 1.0, -1.0, 1.0));
    let panels: Vec<Camera> = panel_cameras(anim).iter().filter_map(|c| c.get(index).copied()).collect();
    frame_svg_with_view(anim, index, view, &panels)
}

/// The ground polyline, filled below, as an SVG group.
fn ground_svg(out: &mut String, ground: &[(f64, f64)], cam: &Camera, h: u32) {
    if ground.len() < 2 {
        return;
    }
    let mut pts: Vec<(f64, f64)> = ground.iter().map(|p| cam.p(*p)).collect();
    pts.retain(|p| p.0.is_finite() && p.1.is_finite());
    if pts.len() >= 2 {
        let line: Vec<String> = pts.iter().map(|p| format!("{},{}", n(p.0), n(p.1))).collect();
        let fill = format!(
            "{} {},{} {},{}",
            line.join(" "),
            n(pts[pts.len() - 1].0),
            n(h as f64 + 10.0),
            n(pts[0].0),
            n(h as f64 + 10.0)
        );
        let _ = writeln!(
            out,
            "<g class=\"ground\"><polygon points=\"{fill}\" fill=\"#ebe6dc\"/><polyline points=\"{}\" fill=\"none\" stroke=\"#6b5f4f\" stroke-width=\"2\"/></g>",
            line.join(" ")
        );
    }
}

/// `panels[k]` is panel `k`'s camera in this frame.
pub(crate) fn frame_svg_with_view(
    anim: &Animation,
    index: usize,
    view: (f64, f64, f64, f64),
    panels: &[Camera],
) -> String {
    let (w, h) = dims(anim);
    let cam = Camera::new(view, main_dims(anim).0, h);
    let mut out = svg_open(w, h);
    ground_svg(&mut out, &anim.ground, &cam, h);
    out.push_str("<g class=\"shapes\">\n");
    if let Some(f) = anim.frames.get(index) {
        for s in &f.shapes {
            shape_svg(&mut out, s, &cam);
        }
    }
    out.push_str("</g>\n");
    for (k, ((x0, pw), pcam)) in panel_columns(anim).into_iter().zip(panels).enumerate() {
        // the panel's own clip, so that neither view draws into the other
        let _ = writeln!(
            out,
            "<g class=\"panel\"><clipPath id=\"panel{k}\"><rect x=\"{x0}\" y=\"0\" width=\"{pw}\" height=\"{h}\"/></clipPath>\n\
             <rect x=\"{x0}\" y=\"0\" width=\"{pw}\" height=\"{h}\" fill=\"#ffffff\"/>\n<g clip-path=\"url(#panel{k})\">"
        );
        ground_svg(&mut out, &anim.panels[k].ground, pcam, h);
        if let Some(shapes) = anim.frames.get(index).and_then(|f| f.beside.get(k)) {
            for s in shapes {
                shape_svg(&mut out, s, pcam);
            }
        }
        let _ = writeln!(
            out,
            "</g>\n<line x1=\"{x0}\" y1=\"0\" x2=\"{x0}\" y2=\"{h}\" stroke=\"#cccccc\" stroke-width=\"1\"/>\n\
             <text class=\"title\" x=\"{}\" y=\"22\" font-size=\"14\" fill=\"#111111\">{}</text></g>",
            x0 + 10,
            xml_escape(&anim.panels[k].title)
        );
    }
    let _ = writeln!(
        out,
        "<text class=\"title\" x=\"10\" y=\"22\" font-size=\"16\" fill=\"#111111\">{}</text>",
        xml_escape(&anim.title)
    );
    if let Some(f) = anim.frames.get(index) {
        let _ = writeln!(
            out,
            "<text class=\"readout\" xml:space=\"preserve\" x=\"10\" y=\"42\" font-size=\"14\" fill=\"#333333\">{}</text>",
            xml_escape(&readout(anim, f))
        );
    }
    out.push_str("</svg>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stick(x: f64) -> Vec<Shape> {
        vec![
            Shape::Line { a: (x, 0.0), b: (x + 0.2, 1.0), width: 3.0, color: 0 },
            Shape::Circle { c: (x + 0.2, 1.0), r: 0.05, fill: true, color: 1 },
        ]
    }

    #[test]
    fn views_have_picture_aspect() {
        let mut a = Animation::new("t");
        for k in 0..10 {
            a.push(k as f64 * 0.1, 0, stick(0.01 * k as f64));
        }
        for v in frame_views(&a) {
            let ratio = (v.1 - v.0) / (v.3 - v.2);
            assert!((ratio - 640.0 / 400.0).abs() < 1e-9);
        }
        a.view = Some((0.0, 1.0, 0.0, 1.0));
        let v = frame_views(&a)[0];
        assert!((v.3 - v.2 - 1.0).abs() < 1e-12 && (v.1 - v.0 - 1.6).abs() < 1e-12);
    }

    #[test]
    fn camera_follows_a_long_walk() {
        let mut a = Animation::new("walk");
        for k in 0..200 {
            a.push(k as f64 / 30.0, k / 20, stick(k as f64 * 0.1));
        }
        let views = frame_views(&a);
        let c0 = (views[0].0 + views[0].1) / 2.0;
        let c1 = (views[199].0 + views[199].1) / 2.0;
        assert!(c1 - c0 > 15.0, "camera moved from {c0} to {c1}");
        // the walker stays in view
        assert!(views[199].0 < 19.9 && views[199].1 > 20.1);
        // same zoom in every frame
        assert!(((views[0].1 - views[0].0) - (views[199].1 - views[199].0)).abs() < 1e-9);
    }

    #[test]
    fn frame_svg_flips_y_and_skips_non_finite() {
        let mut a = Animation::new("t <1>");
        a.push(
            1.234,
            4,
            vec![
                Shape::Line { a: (0.0, 0.0), b: (0.0, 1.0), width: 2.0, color: 0 },
                Shape::Line { a: (f64::NAN, 0.0), b: (0.0, 1.0), width: 2.0, color: 0 },
                Shape::Arc { c: (0.0, 0.0), r: 0.5, start: 0.0, end: 1.0, width: 1.0, color: 2 },
                Shape::Polygon { points: vec![(0.0, 0.0), (1.0, 0.0), (0.5, 0.5)], fill_color: 3 },
                Shape::Text { at: (0.0, 1.1), text: "hip & head".into() },
            ],
        );
        a.ground = vec![(-1.0, 0.0), (1.0, 0.0)];
        let svg = frame_to_svg(&a, 0);
        resvg::usvg::roxmltree::Document::parse(&svg).unwrap();
        assert_eq!(svg.matches("<line ").count(), 1);
        assert!(svg.contains("t = 1.23 s  step 4"));
        assert!(svg.contains("t &lt;1&gt;") && svg.contains("hip &amp; head"));
        assert!(svg.contains("class=\"ground\""));
        // the top of the line (world y = 1) is above its foot on screen
        let l = svg.split("<line ").nth(1).unwrap();
        let num = |key: &str| -> f64 {
            l.split(&format!("{key}=\"")).nth(1).unwrap().split('"').next().unwrap().parse().unwrap()
        };
        assert!(num("y2") < num("y1"));
        // counter-clockwise arc in world → sweep flag 0
        assert!(svg.contains(" 0 0 0 "));
        // out-of-range frames and empty animations do not panic
        let _ = frame_to_svg(&a, 99);
        let _ = frame_to_svg(&Animation::new("empty"), 0);
        assert!(!svg.contains("panel"));
    }

    #[test]
    fn a_panel_is_drawn_in_its_own_column_with_its_own_camera() {
        let mut a = Animation::new("two views");
        for k in 0..5 {
            let front = vec![Shape::Line { a: (0.0, 0.0), b: (0.1 * k as f64, 1.0), width: 3.0, color: 1 }];
            a.push_with_panels(k as f64, 0, stick(0.5 * k as f64), vec![front]);
        }
        a.ground = vec![(-1.0, 0.0), (3.0, 0.0)];
        a.panels.push(Panel {
            title: "front".into(),
            width: 200,
            ground: vec![(-1.0, 0.0), (1.0, 0.0)],
            view: None,
        });
        assert_eq!(dims(&a), (840, 400));
        assert_eq!(panel_columns(&a), vec![(640, 200)]);
        // the main view's camera is the one it has alone
        let mut alone = a.clone();
        alone.panels.clear();
        assert_eq!(frame_views(&a), frame_views(&alone));
        let cams = panel_cameras(&a);
        assert_eq!(cams[0].len(), 5);
        for cam in &cams[0] {
            // the panel's shapes fall inside its column
            for p in [(0.0, 0.0), (0.4, 1.0)] {
                let q = cam.p(p);
                assert!((640.0..=840.0).contains(&q.0) && (0.0..=400.0).contains(&q.1), "{q:?}");
            }
        }
        let svg = frame_to_svg(&a, 2);
        resvg::usvg::roxmltree::Document::parse(&svg).unwrap();
        assert!(svg.contains("width=\"840\"") && svg.contains("clip-path=\"url(#panel0)\""));
        assert_eq!(svg.matches("class=\"ground\"").count(), 2);
        assert!(svg.contains(">front</text>"));
        let png = crate::viz::raster::svg_to_rgba(&svg, 840, 400).unwrap();
        assert_eq!(png.len(), 840 * 400 * 4);
    }
}
