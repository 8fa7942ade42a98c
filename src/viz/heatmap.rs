//! Category maps on a regular grid (e.g. basins of attraction).
//!
//! SVG structure: `<g class="cells">` (runs of equal cells merged into one
//! `<rect>` each, `data-category` attribute), `<g class="marks">` with one
//! `<g class="mark" data-label="...">` per labelled cross, the usual
//! `<g class="axis x">` / `<g class="axis y">`, `<text class="title">` and a
//! `<g class="legend">` with one `<g class="legend-entry" data-name="...">`
//! per category.

use std::fmt::Write as _;

use super::palette;
use super::picture::Picture;
use super::plot::{PlotArea, left_margin, title_svg};
use super::svgutil::{n, svg_open, text_width, xml_escape};

/// Colour of cells whose category index has no legend entry.
const UNCLASSIFIED: &str = "#eeeeee";
/// The cells of an ordered map with no value: a mid grey, unlike every colour of the ramp.
const NO_VALUE: &str = "#bdbdbd";

/// Stops of the viridis ramp (van der Walt & Smith 2015), perceptually uniform and ordered in
/// lightness from dark blue to yellow.
const VIRIDIS: [(u8, u8, u8); 5] =
    [(0x44, 0x01, 0x54), (0x3b, 0x52, 0x8b), (0x21, 0x91, 0x8c), (0x5e, 0xc9, 0x62), (0xfd, 0xe7, 0x25)];

/// The ramp at `t` in [0, 1] as `#rrggbb`.
fn sequential(t: f64) -> String {
    let x = t.clamp(0.0, 1.0) * (VIRIDIS.len() - 1) as f64;
    let k = (x.floor() as usize).min(VIRIDIS.len() - 2);
    let f = x - k as f64;
    let mix = |a: u8, b: u8| (a as f64 + (b as f64 - a as f64) * f).round() as u8;
    let (a, b) = (VIRIDIS[k], VIRIDIS[k + 1]);
    format!("#{:02x}{:02x}{:02x}", mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// A grid of `nx`×`ny` cells over `x_range`×`y_range`, each cell holding a
/// category index (its palette colour is the index itself).
#[derive(Debug, Clone, PartialEq)]
pub struct CellMap {
    /// Title above the map.
    pub title: String,
    /// x-axis label with units.
    pub x_label: String,
    /// y-axis label with units.
    pub y_label: String,
    /// Extent of the grid in x (left edge of the first column, right edge of the last).
    pub x_range: (f64, f64),
    /// Extent of the grid in y (bottom edge of row 0, top edge of the last row).
    pub y_range: (f64, f64),
    /// Number of columns.
    pub nx: usize,
    /// Number of rows.
    pub ny: usize,
    /// Row-major category indices: `cells[j * nx + i]` is column `i`, row `j`;
    /// row 0 is at the bottom (`y_range.0`). An index `>= categories.len()`
    /// (e.g. `usize::MAX`) is drawn light grey as "unclassified"; missing cells too.
    pub cells: Vec<usize>,
    /// Legend labels; category `k` is drawn in palette colour `k`, except the first
    /// [`ordered`](Self::ordered) ones.
    pub categories: Vec<String>,
    /// How many of the first categories are bands of an ordered quantity (a contour map's
    /// speed bands): they are drawn on a sequential ramp, dark to light, not in the
    /// qualitative palette; the categories after them keep theirs, and a last category
    /// after the bands (no gait) is drawn grey.
    pub ordered: usize,
    /// Labelled crosses in data coordinates (e.g. fixed points).
    pub marks: Vec<(f64, f64, String)>,
    /// Picture width in px (default 800).
    pub width: u32,
    /// Picture height in px (default 600).
    pub height: u32,
}

impl CellMap {
    /// A map with all cells in category 0, 800×600 px.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
        x_range: (f64, f64),
        y_range: (f64, f64),
        nx: usize,
        ny: usize,
    ) -> Self {
        CellMap {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            x_range,
            y_range,
            nx,
            ny,
            cells: vec![0; nx * ny],
            categories: Vec::new(),
            ordered: 0,
            marks: Vec::new(),
            width: 800,
            height: 600,
        }
    }
    /// Sets cell (column `i`, row `j`).
    pub fn set(&mut self, i: usize, j: usize, category: usize) {
        if i < self.nx && j < self.ny {
            self.cells[j * self.nx + i] = category;
        }
    }
    /// Same as [`to_svg`].
    pub fn to_svg(&self) -> String {
        to_svg(self)
    }
}

fn fix_range(r: (f64, f64)) -> (f64, f64) {
    if r.0.is_finite() && r.1.is_finite() && r.1 > r.0 {
        r
    } else {
        super::plot::pad_range(r.0.min(r.1), r.0.max(r.1), 0.0)
    }
}

/// Renders the map as a standalone SVG document.
pub fn to_svg(map: &CellMap) -> String {
    let w = map.width.max(50);
    let h = map.height.max(50);
    let (wf, hf) = (w as f64, h as f64);
    let xr = fix_range(map.x_range);
    let yr = fix_range(map.y_range);
    let legend_w = if map.categories.is_empty() {
        0.0
    } else {
        let widest = map.categories.iter().map(|c| text_width(c, 12.0)).fold(0.0, f64::max);
        (widest + 40.0).min(wf * 0.35)
    };
    // names longer than the legend is wide are wrapped, never cut at the picture's edge
    let legend_lines: Vec<Vec<String>> =
        map.categories.iter().map(|c| wrap_words(c, legend_w - 40.0, 12.0)).collect();
    let top = 44.0;
    let bottom = 56.0;
    let ph = (hf - top - bottom).max(10.0);
    let left = left_margin(yr, ph, false);
    let pw = (wf - left - 20.0 - legend_w).max(10.0);
    let area =
        PlotArea { x0: left, x1: left + pw, y0: top, y1: top + ph, xr, yr, x_log: false, y_log: false };
    let mut out = svg_open(w, h);
    out.push_str(&area.clip_def("map-area"));
    title_svg(&mut out, &map.title, wf);

    let ncat = map.categories.len();
    let ordered = map.ordered.min(ncat);
    let color_of = |c: usize| {
        if c < ordered {
            sequential(c as f64 / (ordered.max(2) - 1) as f64)
        } else if ordered > 0 && c < ncat {
            NO_VALUE.to_string()
        } else if c < ncat || ncat == 0 {
            palette::hex_light(c, 0.25)
        } else {
            UNCLASSIFIED.to_string()
        }
    };
    out.push_str("<g class=\"cells\" shape-rendering=\"crispEdges\" clip-path=\"url(#map-area)\">\n");
    if map.nx > 0 && map.ny > 0 {
        let xe = |i: usize| area.x0 + pw * i as f64 / map.nx as f64;
        let ye = |j: usize| area.y1 - ph * j as f64 / map.ny as f64;
        for j in 0..map.ny {
            let mut i = 0;
            while i < map.nx {
                let c = map.cells.get(j * map.nx + i).copied().unwrap_or(usize::MAX);
                let mut k = i + 1;
                while k < map.nx && map.cells.get(j * map.nx + k).copied().unwrap_or(usize::MAX) == c {
                    k += 1;
                }
                let (xa, xb) = (xe(i), xe(k));
                let (ya, yb) = (ye(j + 1), ye(j));
                let cat = if c < ncat || ncat == 0 { c.to_string() } else { "none".to_string() };
                // a hair of overlap hides anti-aliasing seams
                let _ = writeln!(
                    out,
                    "<rect data-category=\"{cat}\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>",
                    n(xa),
                    n(ya),
                    n(xb - xa + 0.3),
                    n(yb - ya + 0.3),
                    color_of(c)
                );
                i = k;
            }
        }
    }
    out.push_str("</g>\n");

    if !map.marks.is_empty() {
        out.push_str("<g class=\"marks\" font-size=\"12\">\n");
        for (x, y, label) in &map.marks {
            if !(x.is_finite() && y.is_finite()) {
                continue;
            }
            let (px, py) = (area.px(*x), area.py(*y));
            let s = 6.0;
            let cross = format!(
                "M {} {} L {} {} M {} {} L {} {}",
                n(px - s),
                n(py - s),
                n(px + s),
                n(py + s),
                n(px - s),
                n(py + s),
                n(px + s),
                n(py - s)
            );
            let _ = writeln!(
                out,
                "<g class=\"mark\" data-label=\"{lab}\"><path d=\"{cross}\" stroke=\"#ffffff\" stroke-width=\"4.5\" stroke-linecap=\"round\"/>\
                 <path d=\"{cross}\" stroke=\"#111111\" stroke-width=\"2\" stroke-linecap=\"round\"/>\
                 <text x=\"{tx}\" y=\"{ty}\" fill=\"#111111\" stroke=\"#ffffff\" stroke-width=\"2.5\" stroke-opacity=\"0.85\" paint-order=\"stroke\">{lab}</text></g>",
                lab = xml_escape(label),
                tx = n(px + 9.0),
                ty = n(py - 8.0),
            );
        }
        out.push_str("</g>\n");
    }

    area.axes(&mut out, &map.x_label, &map.y_label);

    if ncat > 0 {
        let lx = area.x1 + 12.0;
        let ly = area.y0;
        let (row, line) = (22.0, 14.0);
        let height: f64 = legend_lines.iter().map(|l| row + line * (l.len().max(1) - 1) as f64).sum();
        let _ = writeln!(
            out,
            "<g class=\"legend\" font-size=\"12\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#ffffff\" stroke=\"#cccccc\"/>",
            n(lx),
            n(ly),
            n(legend_w - 4.0),
            n(height + 8.0)
        );
        let mut cy = ly + 15.0;
        for (k, name) in map.categories.iter().enumerate() {
            let mut text = String::new();
            for (i, l) in legend_lines[k].iter().enumerate() {
                let _ = write!(
                    text,
                    "<tspan x=\"{}\" y=\"{}\">{}</tspan>",
                    n(lx + 28.0),
                    n(cy + 4.0 + line * i as f64),
                    xml_escape(l)
                );
            }
            let _ = writeln!(
                out,
                "<g class=\"legend-entry\" data-name=\"{nm}\"><rect x=\"{}\" y=\"{}\" width=\"16\" height=\"14\" fill=\"{}\" stroke=\"#888888\" stroke-width=\"0.5\"/>\
                 <text fill=\"#222222\">{text}</text></g>",
                n(lx + 6.0),
                n(cy - 7.0),
                color_of(k),
                nm = xml_escape(name)
            );
            cy += row + line * (legend_lines[k].len().max(1) - 1) as f64;
        }
        out.push_str("</g>\n");
    }
    out.push_str("</svg>\n");
    out
}

impl Picture for CellMap {
    fn svg(&self) -> String {
        to_svg(self)
    }
    fn pixels(&self) -> (u32, u32) {
        (self.width, self.height)
    }
}

/// `text` broken at spaces into lines at most `width` px wide (a longer word keeps its own line).
fn wrap_words(text: &str, width: f64, size: f64) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in text.split_whitespace() {
        match lines.last_mut() {
            Some(l) if text_width(&format!("{l} {word}"), size) <= width => {
                l.push(' ');
                l.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;
    use resvg::usvg::roxmltree;

    fn map() -> CellMap {
        let mut m = CellMap::new("Basin", "θ [rad]", "θ̇ [rad/s]", (-1.0, 1.0), (0.0, 2.0), 4, 3);
        m.categories = vec!["falls".into(), "gait".into()];
        m.cells = vec![0, 0, 1, 1, 0, 1, 1, 0, 7, 7, 7, 7];
        m.marks = vec![(0.0, 1.0, "fixed point".into())];
        m
    }

    #[test]
    fn ordered_bands_use_a_sequential_ramp_and_no_value_is_grey() {
        // issue 11, item 12: contour bands were drawn in the qualitative palette, the top one
        // close to the "no gait" grey
        let lightness = |hex: &str| {
            let v = |k: usize| u8::from_str_radix(&hex[k..k + 2], 16).unwrap() as f64;
            0.2126 * v(1) + 0.7152 * v(3) + 0.0722 * v(5)
        };
        let ramp: Vec<f64> = (0..8).map(|b| lightness(&sequential(b as f64 / 7.0))).collect();
        assert!(ramp.windows(2).all(|w| w[1] > w[0]), "ramp lightness {ramp:?}");
        let mut m = map();
        m.categories = vec!["a".into(), "b".into(), "c".into(), "no gait found".into()];
        m.ordered = 3;
        m.cells = vec![0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3];
        let svg = to_svg(&m);
        assert!(svg.contains(NO_VALUE) && svg.contains(&sequential(1.0)));
    }

    #[test]
    fn long_legend_names_wrap_inside_the_picture() {
        // issue 11, item 12: the basin legend was cut off at the right edge
        let mut m = map();
        m.categories = vec![
            "walks: long-period gait".into(),
            "falls: hip hit the ground (stance leg reached the slope)".into(),
        ];
        let svg = to_svg(&m);
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let spans: Vec<_> = doc.descendants().filter(|n| n.has_tag_name("tspan")).collect();
        assert!(spans.len() > 2, "the long name is wrapped");
        for t in spans {
            let x: f64 = t.attribute("x").unwrap().parse().unwrap();
            let right = x + text_width(t.text().unwrap(), 12.0);
            assert!(right <= m.width as f64, "legend text '{}' ends at {right} px", t.text().unwrap());
        }
    }

    #[test]
    fn svg_structure() {
        let svg = to_svg(&map());
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let cells = doc.descendants().find(|n| n.attribute("class") == Some("cells")).unwrap();
        let rects: Vec<_> = cells.children().filter(|n| n.has_tag_name("rect")).collect();
        // runs merged: row0 [0,0][1,1], row1 [0][1,1][0], row2 [7,7,7,7]
        assert_eq!(rects.len(), 6);
        assert_eq!(rects[5].attribute("data-category"), Some("none"));
        let entries: Vec<_> = doc
            .descendants()
            .filter(|n| n.attribute("class") == Some("legend-entry"))
            .map(|n| n.attribute("data-name").unwrap())
            .collect();
        assert_eq!(entries, vec!["falls", "gait"]);
        assert!(doc.descendants().any(|n| n.attribute("data-label") == Some("fixed point")));
        assert!(doc.descendants().any(|n| n.attribute("class") == Some("axis x")));
        // row 0 is at the bottom
        let y0: f64 = rects[0].attribute("y").unwrap().parse().unwrap();
        let y_last: f64 = rects[5].attribute("y").unwrap().parse().unwrap();
        assert!(y0 > y_last);
    }

    #[test]
    fn png_and_degenerate_inputs() {
        let bytes = map().to_png().unwrap();
        let dec = png::Decoder::new(&bytes[..]).read_info().unwrap();
        assert_eq!((dec.info().width, dec.info().height), (800, 600));
        let mut m = map();
        m.cells.truncate(2); // too few cells
        m.x_range = (1.0, 1.0);
        m.nx = 0;
        roxmltree::Document::parse(&to_svg(&m)).unwrap();
        assert!(m.save(std::path::Path::new("/nonexistent-dir/x.gif")).is_err());
    }
}
