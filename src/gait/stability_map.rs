//! The most stable gait over a grid of two parameters, as in the self-stability map of
//! spring-mass running (Seyfarth, Geyer, Günther and Blickhan 2002, J. Biomech. 35:649,
//! Fig. 3: stable running over the angle of attack and the leg stiffness).
//!
//! Each row of the grid (one value of the y parameter) is walked along x, each row on its
//! own thread: in a cell, Newton's method starts from the fixed points found in the cell
//! before it, and from the walker's own guesses where that cell had none. A cell keeps every
//! distinct fixed point found and the spectral radius of the most stable one. A family that
//! is born inside a run of cells that already have gaits is found only where the walker's
//! guesses run again: beyond the next cell without a gait, or in the next row. For the
//! spring-mass runner the stable and the unstable gait are born together, at the edge of the
//! region with no gait.

use super::contour::GridAxis;
use super::eigen::{modes, spectral_radius};
use super::newton::{NewtonOptions, fixed_point};
use super::stride::StrideMap;
use crate::error::{AmblerError, Result};
use crate::num::Options;
use crate::walkers::Walker;
use rayon::prelude::*;

/// Two fixed points closer than this (max norm) are the same gait.
const SAME_GAIT: f64 = 1e-6;

/// Newton iterations per start in a cell: a gait that moves little from the cell before
/// converges in a few, a start from a guess in fewer than this or not at all.
const MAP_ITERS: usize = 10;

/// The gaits of one cell.
#[derive(Clone, Debug, PartialEq)]
pub struct StabilityCell<const N: usize> {
    pub i: usize,
    pub j: usize,
    pub x: f64,
    pub y: f64,
    /// Every distinct fixed point found, with its spectral radius.
    pub gaits: Vec<([f64; N], f64)>,
}

impl<const N: usize> StabilityCell<N> {
    /// The spectral radius of the most stable gait, if any was found.
    pub fn radius(&self) -> Option<f64> {
        self.gaits.iter().map(|g| g.1).reduce(f64::min)
    }
}

/// The grid, cells row by row (`cells[j * x.cells + i]`).
#[derive(Clone, Debug)]
pub struct StabilityMap<const N: usize> {
    pub x: GridAxis,
    pub y: GridAxis,
    pub cells: Vec<StabilityCell<N>>,
}

/// The stability map of `walker` over `x` and `y` (parameters of the walker).
pub fn stability_map<W: Walker<N>, const N: usize>(
    walker: &W,
    x: &GridAxis,
    y: &GridAxis,
    options: Options,
) -> Result<StabilityMap<N>> {
    if x.param == y.param {
        return Err(AmblerError::BadGrid {
            axis: "y".into(),
            message: format!("the x and y axes are both '{}': a map needs two different parameters", x.param),
        });
    }
    // every corner checked against the parameters' ranges before the work starts
    for (xv, yv) in [(x.lo, y.lo), (x.hi, y.hi)] {
        walker.with_param(&x.param, xv)?.with_param(&y.param, yv)?;
    }
    let rows: Vec<Result<Vec<StabilityCell<N>>>> =
        (0..y.cells).into_par_iter().map(|j| row(walker, x, y, j, options)).collect();
    let mut cells = Vec::with_capacity(x.cells * y.cells);
    for r in rows {
        cells.extend(r?);
    }
    Ok(StabilityMap { x: x.clone(), y: y.clone(), cells })
}

fn row<W: Walker<N>, const N: usize>(
    walker: &W,
    x: &GridAxis,
    y: &GridAxis,
    j: usize,
    options: Options,
) -> Result<Vec<StabilityCell<N>>> {
    let newton = NewtonOptions { max_iters: MAP_ITERS, ..NewtonOptions::default() };
    let yv = y.value(j);
    let mut out: Vec<StabilityCell<N>> = Vec::with_capacity(x.cells);
    for i in 0..x.cells {
        let xv = x.value(i);
        let w = walker.with_param(&y.param, yv)?.with_param(&x.param, xv)?;
        let mut map = StrideMap::new(&w, options);
        let before: Vec<[f64; N]> =
            out.last().map(|c| c.gaits.iter().map(|g| g.0).collect()).unwrap_or_default();
        let starts = if before.is_empty() { w.gait_seeds() } else { before };
        let mut gaits: Vec<([f64; N], f64)> = Vec::new();
        for s in &starts {
            let Ok(fp) = fixed_point(&mut map, s, &newton) else { continue };
            let same = |g: &([f64; N], f64)| (0..N).all(|k| (g.0[k] - fp.state[k]).abs() < SAME_GAIT);
            if gaits.iter().any(same) {
                continue;
            }
            if let Ok(m) = modes(&fp.jacobian) {
                gaits.push((fp.state, spectral_radius(&m)));
            }
        }
        out.push(StabilityCell { i, j, x: xv, y: yv, gaits });
    }
    Ok(out)
}
