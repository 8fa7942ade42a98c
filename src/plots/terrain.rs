//! Pictures of walking on rough terrain: the mean first-passage time against roughness (Byl &
//! Tedrake 2009, Figs. 6 and 10 plot it on a log scale), the survival of Monte Carlo walkers,
//! and the metastable distribution over a grid.

use crate::gait::{Axis, Passage};
use crate::viz::{CellMap, Figure};

/// `log10` of the mean steps to failure against the terrain's standard deviation, one line
/// per series `(name, points (sd, mfpt))`; infinite or missing values are left out.
pub fn mfpt_figure(title: &str, series: &[(String, Vec<(f64, f64)>)]) -> Figure {
    let mut fig = Figure::new(title, "terrain slope standard deviation [rad]", "log10 mean steps to failure");
    for (k, (name, pts)) in series.iter().enumerate() {
        let pts: Vec<(f64, f64)> =
            pts.iter().filter(|(_, m)| m.is_finite() && *m > 0.0).map(|&(s, m)| (s, m.log10())).collect();
        fig = if name.contains("Monte Carlo") {
            fig.markers(name.clone(), pts, k)
        } else {
            fig.line(name.clone(), pts, k)
        };
    }
    fig
}

/// `log10` of the fraction of walkers still walking against steps, with the geometric
/// survival `(1 - 1/mean)^k` of the estimated mean.
pub fn survival_figure(title: &str, walks: &[Passage], mean: f64) -> Figure {
    let mut steps: Vec<usize> = walks.iter().filter(|w| w.cause.is_some()).map(|w| w.steps).collect();
    steps.sort_unstable();
    let n = walks.len() as f64;
    let pts: Vec<(f64, f64)> = steps
        .iter()
        .enumerate()
        .filter(|(i, _)| (*i as f64) < n - 1.0)
        .map(|(i, &k)| (k as f64, (1.0 - (i + 1) as f64 / n).log10()))
        .collect();
    let last = steps.last().copied().unwrap_or(1) as f64;
    let mut fig = Figure::new(title, "steps", "log10 fraction still walking").markers("walkers", pts, 0);
    if mean.is_finite() && mean > 1.0 {
        let rate = (1.0 - 1.0 / mean).log10();
        fig = fig.line(format!("geometric, mean {mean:.1}"), vec![(0.0, 0.0), (last, rate * last)], 1);
    }
    fig
}

/// The metastable distribution on the grid, in bands of `log10` probability.
pub fn metastable_map(title: &str, x: &Axis, y: &Axis, labels: (&str, &str), p: &[f64]) -> CellMap {
    let half = |a: &Axis| if a.cells > 1 { 0.5 * (a.hi - a.lo) / (a.cells - 1) as f64 } else { 0.5 };
    let mut map = CellMap::new(
        title,
        labels.0,
        labels.1,
        (x.lo - half(x), x.hi + half(x)),
        (y.lo - half(y), y.hi + half(y)),
        x.cells,
        y.cells,
    );
    let top = p.iter().copied().fold(0.0, f64::max);
    // bands of a factor of 10 below the most likely grid point
    const BANDS: usize = 6;
    map.categories = (0..BANDS)
        .map(|b| {
            if b + 1 == BANDS {
                format!("< 1e-{b} of the peak")
            } else {
                format!("1e-{} to 1e-{b} of the peak", b + 1)
            }
        })
        .collect();
    for (k, &v) in p.iter().enumerate() {
        let band = if v <= 0.0 || top <= 0.0 {
            usize::MAX
        } else {
            ((-(v / top).log10()).floor().max(0.0) as usize).min(BANDS - 1)
        };
        map.set(k % x.cells, k / x.cells, band);
    }
    map
}
