//! Gaits over a grid of two parameters (McGeer 1991, Sec. 4 and Fig. 14: walking speed, step
//! period and start-of-step angle over the toe-off impulse's energy and direction, for both
//! gaits of each pair). The walker's own gait search runs in the cell nearest the centre (and
//! then in any cell no gait has reached); each gait it finds is a family, followed from cell
//! to cell by Newton's method from the family's fixed points in the neighbouring cells, so a
//! family is one continuous branch. Families are listed by the number of cells they cover;
//! a gait on a branch that reaches no searched cell is not on the map.

use super::gaits::{Gait, find_gaits, gait_from_fixed_point};
use super::newton::{NewtonOptions, fixed_point};
use super::stride::StrideMap;
use crate::error::{AmblerError, Result};
use crate::num::Options;
use crate::walkers::Walker;

/// Largest number of cells along one axis.
pub const MAX_GRID_CELLS: usize = 200;

/// Two fixed points closer than this (max norm) are the same gait.
const SAME_GAIT: f64 = 1e-6;

/// One axis: parameter `param` at `cells` values from `lo` to `hi`, ends included.
#[derive(Clone, Debug, PartialEq)]
pub struct GridAxis {
    pub param: String,
    pub lo: f64,
    pub hi: f64,
    pub cells: usize,
}

impl GridAxis {
    /// The `i`-th value, `lo + i (hi - lo) / (cells - 1)` as the decimal the grid means
    /// (0.3, not 0.30000000000000004: [`crate::io::grid_value`]).
    pub fn value(&self, i: usize) -> f64 {
        crate::io::grid_value(self.lo, self.hi, i, self.cells)
    }
}

/// A gait at one cell.
#[derive(Clone, Debug)]
pub struct ContourGait<const N: usize> {
    pub gait: Gait<N>,
    /// Work of the impulses per step ([`Walker::impulse_work`]).
    pub impulse_work: f64,
    /// Whether the impulses are physical ([`Walker::impact_admissible`]).
    pub admissible: Option<bool>,
}

/// One cell: column `i` (x), row `j` (y), and each family's gait there if found.
#[derive(Clone, Debug)]
pub struct ContourCell<const N: usize> {
    pub i: usize,
    pub j: usize,
    pub x: f64,
    pub y: f64,
    pub gaits: Vec<Option<ContourGait<N>>>,
}

/// The grid: families are named by the walker (short- and long-period gaits).
#[derive(Clone, Debug)]
pub struct ContourMap<const N: usize> {
    pub x: GridAxis,
    pub y: GridAxis,
    pub families: Vec<String>,
    /// Row-major: `cells[j * x.cells + i]`.
    pub cells: Vec<ContourCell<N>>,
}

impl<const N: usize> ContourMap<N> {
    pub fn cell(&self, i: usize, j: usize) -> &ContourCell<N> {
        &self.cells[j * self.x.cells + i]
    }
    /// Cells where family `f` was found.
    pub fn found(&self, f: usize) -> usize {
        self.cells.iter().filter(|c| c.gaits.get(f).is_some_and(Option::is_some)).count()
    }
}

fn check_axis<const N: usize, W: Walker<N>>(w: &W, a: &GridAxis, which: &str) -> Result<()> {
    let axis = format!("{which} ({})", a.param);
    if !(1..=MAX_GRID_CELLS).contains(&a.cells) {
        return Err(AmblerError::BadGrid {
            axis,
            message: format!("{} cells is outside the valid range [1, {MAX_GRID_CELLS}]", a.cells),
        });
    }
    if a.cells > 1 && a.lo == a.hi {
        return Err(AmblerError::BadGrid {
            axis,
            message: format!("the range {}..{} is empty but {} cells were asked for", a.lo, a.hi, a.cells),
        });
    }
    for v in [a.lo, a.hi] {
        w.with_param(&a.param, v)?;
    }
    Ok(())
}

fn same<const N: usize>(a: &[f64; N], b: &[f64; N]) -> bool {
    (0..N).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max) <= SAME_GAIT
}

/// Solve every cell of the grid for every gait family.
pub fn contour<W: Walker<N>, const N: usize>(
    w: &W,
    x: &GridAxis,
    y: &GridAxis,
    options: Options,
) -> Result<ContourMap<N>> {
    contour_with_progress(w, x, y, options, &crate::progress::Quiet)
}

/// [`contour`], telling `progress` how many cells have been searched or reached.
pub fn contour_with_progress<W: Walker<N>, const N: usize>(
    w: &W,
    x: &GridAxis,
    y: &GridAxis,
    options: Options,
    progress: &dyn crate::progress::Progress,
) -> Result<ContourMap<N>> {
    check_axis(w, x, "x")?;
    check_axis(w, y, "y")?;
    if x.param == y.param {
        return Err(AmblerError::BadGrid {
            axis: format!("x and y ({})", x.param),
            message: "the two axes must be different parameters".into(),
        });
    }
    let (nx, ny) = (x.cells, y.cells);
    let mut map = ContourMap {
        x: x.clone(),
        y: y.clone(),
        families: Vec::new(),
        cells: (0..nx * ny)
            .map(|k| {
                let (i, j) = (k % nx, k / nx);
                ContourCell { i, j, x: x.value(i), y: y.value(j), gaits: Vec::new() }
            })
            .collect(),
    };
    // seed cells from the centre outwards: the walker's own search runs only where no gait
    // has reached yet, and every gait it finds is followed over the grid from there
    let centre = |k: usize| {
        let (i, j) = ((k % nx) as f64, (k / nx) as f64);
        let (ci, cj) = ((nx - 1) as f64 / 2.0, (ny - 1) as f64 / 2.0);
        ((i - ci) / nx as f64).powi(2) + ((j - cj) / ny as f64).powi(2)
    };
    let mut order: Vec<usize> = (0..nx * ny).collect();
    order.sort_by(|&a, &b| centre(a).total_cmp(&centre(b)));
    let total = (nx * ny) as f64;
    for (searched, k) in order.into_iter().enumerate() {
        if map.cells[k].gaits.iter().any(Option::is_some) {
            continue;
        }
        // the cells reached by a gait so far, or the cells in search order up to this one
        let reached = map.cells.iter().filter(|c| c.gaits.iter().any(Option::is_some)).count();
        progress.report(reached.max(searched) as f64, total);
        let here = cell_walker(w, &map, k)?;
        for g in find_gaits(&here, options).gaits {
            let name = if map.families.contains(&g.name) {
                format!(
                    "{} (from {} = {}, {} = {})",
                    g.name, x.param, map.cells[k].x, y.param, map.cells[k].y
                )
            } else {
                g.name.clone()
            };
            map.families.push(name);
            let f = map.families.len() - 1;
            let mut gait = g;
            gait.name = map.families[f].clone();
            set(&mut map, k, f, measure(&here, gait));
            flood(w, &mut map, k, f, options)?;
        }
    }
    for c in &mut map.cells {
        c.gaits.resize(map.families.len(), None);
    }
    sort_families(&mut map);
    Ok(map)
}

fn cell_walker<W: Walker<N>, const N: usize>(w: &W, map: &ContourMap<N>, k: usize) -> Result<W> {
    w.with_param(&map.x.param, map.cells[k].x)?.with_param(&map.y.param, map.cells[k].y)
}

fn get<const N: usize>(map: &ContourMap<N>, k: usize, f: usize) -> Option<&ContourGait<N>> {
    map.cells[k].gaits.get(f).and_then(Option::as_ref)
}

fn set<const N: usize>(map: &mut ContourMap<N>, k: usize, f: usize, g: ContourGait<N>) {
    let gaits = &mut map.cells[k].gaits;
    if gaits.len() <= f {
        gaits.resize(f + 1, None);
    }
    gaits[f] = Some(g);
}

/// Follow family `f` from cell `start` to every cell it reaches: Newton's method from the
/// family's fixed points in the neighbouring cells, retried whenever a neighbour is solved.
fn flood<W: Walker<N>, const N: usize>(
    w: &W,
    map: &mut ContourMap<N>,
    start: usize,
    f: usize,
    options: Options,
) -> Result<()> {
    let (nx, ny) = (map.x.cells, map.y.cells);
    let newton = NewtonOptions::default();
    let mut queue: std::collections::VecDeque<usize> = neighbours(nx, ny, start).into();
    while let Some(k) = queue.pop_front() {
        if get(map, k, f).is_some() {
            continue;
        }
        let here = cell_walker(w, map, k)?;
        let mut stride = StrideMap::new(&here, options);
        let guesses: Vec<[f64; N]> = neighbours(nx, ny, k)
            .into_iter()
            .filter_map(|n| get(map, n, f).map(|g| g.gait.fixed_point.state))
            .collect();
        for guess in guesses {
            let Ok(fp) = fixed_point(&mut stride, &guess, &newton) else { continue };
            let walking = fp.stride.period > 0.0 && here.step_length(&fp.stride.pre) > 1e-9;
            let taken =
                map.cells[k].gaits.iter().flatten().any(|g| same(&g.gait.fixed_point.state, &fp.state));
            if walking && !taken {
                let Ok(gait) = gait_from_fixed_point(&here, map.families[f].clone(), fp) else { continue };
                set(map, k, f, measure(&here, gait));
                queue.extend(neighbours(nx, ny, k));
                break;
            }
        }
    }
    Ok(())
}

/// Families in order of the cells they cover, most first (ties: first found first).
fn sort_families<const N: usize>(map: &mut ContourMap<N>) {
    let mut order: Vec<usize> = (0..map.families.len()).collect();
    order.sort_by_key(|&f| std::cmp::Reverse(map.found(f)));
    map.families = order.iter().map(|&f| map.families[f].clone()).collect();
    for c in &mut map.cells {
        c.gaits = order.iter().map(|&f| c.gaits[f].take()).collect();
    }
}

/// The neighbours of cell `k` (all eight; unsolved ones are skipped by the caller).
fn neighbours(nx: usize, ny: usize, k: usize) -> Vec<usize> {
    let (i, j) = ((k % nx) as i64, (k / nx) as i64);
    let mut out = Vec::new();
    for (di, dj) in [(-1, 0), (0, -1), (1, 0), (0, 1), (-1, -1), (1, -1), (-1, 1), (1, 1)] {
        let (a, b) = (i + di, j + dj);
        if a >= 0 && b >= 0 && (a as usize) < nx && (b as usize) < ny {
            out.push(b as usize * nx + a as usize);
        }
    }
    out
}

fn measure<W: Walker<N>, const N: usize>(w: &W, gait: Gait<N>) -> ContourGait<N> {
    let pre = gait.fixed_point.stride.pre;
    ContourGait { impulse_work: w.impulse_work(&pre), admissible: w.impact_admissible(&pre), gait }
}
