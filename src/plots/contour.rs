//! Banded maps of a [`ContourMap`]: one quantity of one gait family over the grid, in equal
//! bands between its smallest and largest value, with a cross on every cell whose impulse is
//! not physical (McGeer 1991 Fig. 14 draws those contours broken).

use crate::gait::{ContourGait, ContourMap, axis_label, contour_quantities};
use crate::viz::CellMap;
use crate::walkers::Walker;

/// Number of colour bands.
pub const CONTOUR_BANDS: usize = 8;

/// The map of `value` for family `f`; `label` names the quantity with its unit.
pub fn contour_map<const N: usize>(
    model: &str,
    map: &ContourMap<N>,
    f: usize,
    label: &str,
    x_label: &str,
    y_label: &str,
    value: impl Fn(&ContourGait<N>) -> f64,
) -> CellMap {
    let half =
        |cells: usize, lo: f64, hi: f64| if cells > 1 { 0.5 * (hi - lo) / (cells - 1) as f64 } else { 0.5 };
    let (hx, hy) = (half(map.x.cells, map.x.lo, map.x.hi), half(map.y.cells, map.y.lo, map.y.hi));
    let mut out = CellMap::new(
        format!("{model}: {}, {label} (x: impulse not physical)", crate::gait::gait_label(&map.families[f])),
        x_label,
        y_label,
        (map.x.lo.min(map.x.hi) - hx.abs(), map.x.lo.max(map.x.hi) + hx.abs()),
        (map.y.lo.min(map.y.hi) - hy.abs(), map.y.lo.max(map.y.hi) + hy.abs()),
        map.x.cells,
        map.y.cells,
    );
    let vals: Vec<Option<f64>> =
        map.cells.iter().map(|c| c.gaits.get(f).and_then(|g| g.as_ref()).map(&value)).collect();
    let (lo, hi) =
        vals.iter().flatten().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
    let width = if hi > lo { (hi - lo) / CONTOUR_BANDS as f64 } else { 1.0 };
    let bands = if hi > lo { CONTOUR_BANDS } else { 1 };
    out.categories = (0..bands)
        .map(|b| format!("{:.4} to {:.4}", lo + width * b as f64, lo + width * (b + 1) as f64))
        .collect();
    out.ordered = bands;
    out.categories.push("no gait found".into());
    // the map's x and y run from lo to hi; a reversed axis is drawn mirrored back
    let flip = |k: usize, cells: usize, rev: bool| if rev { cells - 1 - k } else { k };
    for (c, v) in map.cells.iter().zip(&vals) {
        let (i, j) =
            (flip(c.i, map.x.cells, map.x.hi < map.x.lo), flip(c.j, map.y.cells, map.y.hi < map.y.lo));
        match v {
            Some(v) => {
                let b = (((v - lo) / width) as usize).min(bands - 1);
                out.set(i, j, b);
                let g = c.gaits[f].as_ref().expect("has a value");
                if g.admissible == Some(false) {
                    out.marks.push((c.x, c.y, String::new()));
                }
            }
            None => out.set(i, j, bands),
        }
    }
    out
}

/// Every map `ambler contour --plot` draws: speed, period and start angle of each family,
/// named `FAMILY-QUANTITY`.
pub fn contour_figures<const N: usize, W: Walker<N>>(w: &W, map: &ContourMap<N>) -> Vec<(String, CellMap)> {
    let (xl, yl) = (axis_label(w, &map.x), axis_label(w, &map.y));
    let start = w.state_names()[0];
    let mut out = Vec::new();
    for (f, family) in map.families.iter().enumerate() {
        for (name, unit, value) in contour_quantities(w) {
            let label = if name == "start angle" {
                format!("start-of-step {start} [{unit}]")
            } else {
                format!("{name} [{unit}]")
            };
            let stem = format!("{family}-{}", name.replace(' ', "-"));
            out.push((stem, contour_map(w.name(), map, f, &label, &xl, &yl, value)));
        }
    }
    out
}
