//! The panels of a gait-lab report: a quantity against percent of the gait cycle, one colour
//! per side, the mean as a solid line and mean +/- one standard deviation dashed, with each
//! side's foot off (end of stance) marked by a dotted line.

use crate::biomech::cycle_normalise::Band;
use crate::viz::Figure;

/// One side's curve on a panel.
pub struct SideBand<'a> {
    /// "left" or "right".
    pub side: &'a str,
    pub band: &'a Band,
    /// Mean foot off, percent of the cycle.
    pub stance_percent: Option<f64>,
}

/// Palette colour of a side (right red-ish 3, left blue 0 in the shared palette).
pub fn side_colour(side: &str) -> usize {
    if side == "left" { 0 } else { 3 }
}

/// A panel: `title` with `y_label` (units included) against % gait cycle.
pub fn cycle_panel(title: &str, y_label: &str, sides: &[SideBand]) -> Figure {
    let mut fig = Figure::new(title, "gait cycle [%]", y_label).x_range(0.0, 100.0).size(640, 420);
    for (k, s) in sides.iter().enumerate() {
        let c = side_colour(s.side);
        let b = s.band;
        let pts = |k: f64| {
            b.percent.iter().zip(b.mean.iter().zip(&b.sd)).map(|(p, (m, sd))| (*p, m + k * sd)).collect()
        };
        fig = fig.line(format!("{} (mean of {})", s.side, b.strides), pts(0.0), c);
        if b.strides > 1 {
            fig = fig.dashed(format!("{} mean +/- sd", s.side), pts(1.0), c).dashed("", pts(-1.0), c);
        }
        if let Some(p) = s.stance_percent {
            // Both sides' foot offs are close: label the first only.
            fig = fig.vline(p, if k == 0 { "foot off" } else { "" });
        }
    }
    fig
}
