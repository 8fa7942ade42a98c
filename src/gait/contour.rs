//! Gaits over a grid of two parameters (McGeer 1991, Sec. 4 and Fig. 14: walking speed, step
//! period and start-of-step angle over the toe-off impulse's energy and direction, for both
//! gaits of each pair). The walker's own gait search runs in the cell nearest the centre (and
//! then in any cell no gait has reached); each gait it finds is a family, followed from cell
//! to cell by Newton's method from the family's fixed points in the neighbouring cells, so a
//! family is one continuous branch. Families are listed by the number of cells they cover;
//! a gait on a branch that reaches no searched cell is not on the map.

use super::contour_run::{ContourJob, ContourRun, contour_job};
use super::gaits::Gait;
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

/// Both axes checked, and that they are different parameters.
pub(super) fn check_axes<const N: usize, W: Walker<N>>(w: &W, x: &GridAxis, y: &GridAxis) -> Result<()> {
    check_axis(w, x, "x")?;
    check_axis(w, y, "y")?;
    if x.param == y.param {
        return Err(AmblerError::BadGrid {
            axis: format!("x and y ({})", x.param),
            message: "the two axes must be different parameters".into(),
        });
    }
    Ok(())
}

/// The axis `NAME:LO:HI` of `cells` cells over a parameter of `w` (angles accept `deg`:
/// `pushoff_angle:-10deg:30deg`), each end checked against the parameter's range; `flag`
/// names the axis in the errors (`--x`).
pub fn parse_grid_axis<const N: usize, W: Walker<N>>(
    w: &W,
    flag: &str,
    text: &str,
    cells: usize,
) -> Result<GridAxis> {
    let bad = |message: String| AmblerError::BadAxis { message };
    let parts: Vec<&str> = text.split(':').collect();
    let [name, lo, hi] = parts[..] else {
        return Err(bad(format!("{flag} '{text}' is not NAME:LO:HI (e.g. pushoff:0.005:0.05)")));
    };
    let Some(spec) = w.params().specs.iter().find(|s| s.name == name) else {
        let valid: Vec<&str> = w.params().specs.iter().map(|s| s.name).collect();
        return Err(bad(format!(
            "{flag}: model '{}' has no parameter '{name}'; its parameters are: {}",
            w.name(),
            valid.join(", ")
        )));
    };
    let (lo, hi) = (spec.parse(lo)?, spec.parse(hi)?);
    if cells > 1 && lo == hi {
        return Err(bad(format!("{flag}: LO and HI are both {lo}: the range of '{name}' must not be empty")));
    }
    Ok(GridAxis { param: name.to_string(), lo, hi, cells })
}

pub(super) fn same<const N: usize>(a: &[f64; N], b: &[f64; N]) -> bool {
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

/// [`contour`], telling `progress` how many cells have been searched or reached: the
/// rounds of a [`ContourRun`] computed here, one search at a time.
pub fn contour_with_progress<W: Walker<N>, const N: usize>(
    w: &W,
    x: &GridAxis,
    y: &GridAxis,
    options: Options,
    progress: &dyn crate::progress::Progress,
) -> Result<ContourMap<N>> {
    let mut run = ContourRun::new(w, x, y)?;
    loop {
        let jobs = run.jobs(w, 1)?;
        if jobs.is_empty() {
            return Ok(run.finish());
        }
        if matches!(jobs[0], ContourJob::Search { .. }) {
            let (done, total) = run.progress();
            progress.report(done as f64, total as f64);
        }
        let outcomes = jobs.iter().map(|j| contour_job(w, x, y, options, j)).collect::<Result<Vec<_>>>()?;
        run.apply(w, outcomes)?;
    }
}

/// The neighbours of cell `k` (all eight; unsolved ones are skipped by the caller).
pub(super) fn neighbours(nx: usize, ny: usize, k: usize) -> Vec<usize> {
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
