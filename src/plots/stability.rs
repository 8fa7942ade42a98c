//! The stability map of a [`StabilityMap`]: each cell coloured by the spectral radius of its
//! most stable gait, in bands from 0 to 1, with the cells that have only unstable gaits and
//! those with none (Seyfarth et al. 2002, Fig. 3, draws the stable region so).

use crate::gait::StabilityMap;
use crate::viz::CellMap;

/// Bands of the spectral radius between 0 and 1.
pub const STABLE_BANDS: usize = 5;

/// The map; `x_label` and `y_label` name the parameters with their units.
pub fn stability_figure<const N: usize>(
    model: &str,
    map: &StabilityMap<N>,
    x_label: &str,
    y_label: &str,
) -> CellMap {
    let half =
        |cells: usize, lo: f64, hi: f64| if cells > 1 { 0.5 * (hi - lo) / (cells - 1) as f64 } else { 0.5 };
    let (hx, hy) = (half(map.x.cells, map.x.lo, map.x.hi), half(map.y.cells, map.y.lo, map.y.hi));
    let mut out = CellMap::new(
        format!("{model}: largest |multiplier| of the most stable gait"),
        x_label,
        y_label,
        (map.x.lo.min(map.x.hi) - hx.abs(), map.x.lo.max(map.x.hi) + hx.abs()),
        (map.y.lo.min(map.y.hi) - hy.abs(), map.y.lo.max(map.y.hi) + hy.abs()),
        map.x.cells,
        map.y.cells,
    );
    let width = 1.0 / STABLE_BANDS as f64;
    out.categories = (0..STABLE_BANDS)
        .map(|b| format!("stable, {:.1} to {:.1}", width * b as f64, width * (b + 1) as f64))
        .collect();
    out.categories.push("unstable gaits only".into());
    out.ordered = STABLE_BANDS + 1;
    out.categories.push("no gait found".into());
    let flip = |k: usize, cells: usize, rev: bool| if rev { cells - 1 - k } else { k };
    for c in &map.cells {
        let (i, j) =
            (flip(c.i, map.x.cells, map.x.hi < map.x.lo), flip(c.j, map.y.cells, map.y.hi < map.y.lo));
        let category = match c.radius() {
            Some(r) if r < 1.0 => ((r / width) as usize).min(STABLE_BANDS - 1),
            Some(_) => STABLE_BANDS,
            None => STABLE_BANDS + 1,
        };
        out.set(i, j, category);
    }
    out
}
