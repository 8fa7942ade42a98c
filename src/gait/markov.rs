//! The Markov-chain method of Byl & Tedrake (2009, "Metastable walking machines", Int. J.
//! Robot. Res. 28(8):1040-1064, Secs. 2 and 4): the start-of-step states on a grid become the
//! states of a Markov chain, with one absorbing state for a fall. The transition
//! probabilities come from stride-map evaluations over the terrain distribution. The
//! chain's largest eigenvalue is 1 (the fall state); the second largest, `lambda_2`, is the
//! probability of surviving one more step once the walker has settled into its metastable
//! distribution (the corresponding left eigenvector), so the mean first-passage time is
//!   MFPT = 1 / (1 - lambda_2).
//!
//! Grid: the points of two [`Axis`]es (ends included); the other state variables come from a
//! base state completed by the walker's impact relations, as for the basin. A state that
//! lands between points is shared among the four around it by bilinear weights, and one
//! beyond the grid is moved to its edge (its probability is reported as off-grid). The chain
//! is exact in the fine-grid limit when the two variables determine the start-of-step state
//! (the rimless wheel, whose state is `(theta, theta_dot)`); for a walker with more state it
//! is the chain of that slice.
//!
//! Terrain: the distribution is cut into bins ([`Nodes`]), each stood for by its node. Where
//! neighbouring nodes disagree on whether the walker falls, the slope change at which the
//! outcome changes is found by bisection, and the bins are recut there, so a cell's fall
//! probability is the distribution's mass beyond that slope change, however small.

use super::TerrainError;
use super::basin::Axis;
use super::rough_stride::{RoughStride, fall_cause};
use super::stride::StrideFailure;
use super::terrain::{Nodes, Roughness};
use crate::error::Result;
use crate::num::Options;
use crate::walkers::Walker;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The grid and the terrain of a chain.
#[derive(Clone, Debug)]
pub struct ChainSpec<const N: usize> {
    pub x: Axis,
    pub y: Axis,
    /// The other state variables (completed on the section for each grid point).
    pub base: [f64; N],
    pub roughness: Roughness,
    /// Terrain bins per grid point.
    pub samples: usize,
    /// The normal's bins reach this many standard deviations either side.
    pub span: f64,
    /// Bisection steps locating each fall boundary in the slope change (0: none).
    pub bisections: usize,
    pub integrator: Options,
}

/// The checks every chain makes of how its rows are built: the number of terrain bins
/// (`samples`), how many standard deviations they span, and the bisections of the fall
/// boundary.
pub(crate) fn validate_terrain_rows(samples: usize, span: f64, bisections: usize) -> Result<()> {
    let bad = |what, value, unit, range| Err(TerrainError::OutOfRange { what, value, unit, range }.into());
    if !(1..=10_000).contains(&samples) {
        return bad("terrain samples", samples as f64, "", "[1, 10000]");
    }
    if !(span.is_finite() && (0.5..=10.0).contains(&span)) {
        return bad("span", span, " standard deviations", "[0.5, 10]");
    }
    if bisections > 60 {
        return bad("bisections", bisections as f64, "", "[0, 60]");
    }
    Ok(())
}

/// One row of the transition matrix: where grid point `i` goes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// `(grid point, probability)`.
    pub to: Vec<(u32, f64)>,
    /// Probability of falling in this step.
    pub fall: f64,
    /// The fall probability by cause.
    pub causes: Vec<(String, f64)>,
    /// Probability of landing beyond the grid (moved to its edge), or, on a reachable mesh,
    /// farther from every mesh point than the mesh's reach.
    pub off_grid: f64,
}

impl<const N: usize> ChainSpec<N> {
    pub fn len(&self) -> usize {
        self.x.cells * self.y.cells
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    pub fn nodes(&self) -> Nodes {
        Nodes::new(&self.roughness, self.samples, self.span)
    }
    /// `(x value, y value)` of grid point `i` (row-major: `x` varies fastest).
    pub fn coordinates(&self, i: usize) -> (f64, f64) {
        (self.x.value(i % self.x.cells), self.y.value(i / self.x.cells))
    }
    /// The start state of grid point `i`.
    pub fn start<W: Walker<N>>(&self, w: &W, i: usize) -> [f64; N] {
        let (a, b) = self.coordinates(i);
        let mut x = self.base;
        x[self.x.index] = a;
        x[self.y.index] = b;
        let mut given = [false; N];
        given[self.x.index] = true;
        given[self.y.index] = true;
        w.complete_on_section(&mut x, &given);
        x
    }

    pub fn validate(&self) -> Result<()> {
        self.roughness.validate()?;
        validate_terrain_rows(self.samples, self.span, self.bisections)?;
        if self.len() > u32::MAX as usize {
            return Err(TerrainError::TooManyPoints { points: self.len(), max: u32::MAX as usize }.into());
        }
        Ok(())
    }

    /// Bilinear weights of `(a, b)` on the grid, and whether it lay beyond it.
    fn spread(&self, a: f64, b: f64, p: f64, out: &mut Vec<(u32, f64)>) -> bool {
        let locate = |ax: &Axis, v: f64| -> ([(usize, f64); 2], bool) {
            let outside = !(ax.lo..=ax.hi).contains(&v);
            if ax.cells == 1 {
                return ([(0, 1.0), (0, 0.0)], outside);
            }
            let f = ((v - ax.lo) / (ax.hi - ax.lo) * (ax.cells - 1) as f64).clamp(0.0, (ax.cells - 1) as f64);
            let i = (f.floor() as usize).min(ax.cells - 2);
            let t = f - i as f64;
            ([(i, 1.0 - t), (i + 1, t)], outside)
        };
        let (wx, ox) = locate(&self.x, a);
        let (wy, oy) = locate(&self.y, b);
        for &(j, py) in &wy {
            for &(i, px) in &wx {
                let w = p * px * py;
                if w > 0.0 {
                    out.push(((j * self.x.cells + i) as u32, w));
                }
            }
        }
        ox || oy
    }
}

/// The slope changes standing for the terrain's bins, with the walker on each.
pub struct NodeWalkers<W> {
    pub nodes: Nodes,
    walkers: Vec<std::result::Result<W, StrideFailure>>,
    total: f64,
}

impl<W> NodeWalkers<W> {
    /// `samples` bins of `roughness` reaching `span` standard deviations either side.
    pub fn new<const N: usize>(
        rs: &RoughStride<'_, W, N>,
        roughness: &Roughness,
        samples: usize,
        span: f64,
    ) -> Self
    where
        W: Walker<N>,
    {
        let nodes = Nodes::new(roughness, samples, span);
        let walkers = nodes.values.iter().map(|&d| rs.walker_at(d)).collect();
        let total = nodes.edges.windows(2).map(|e| roughness.mass(e[0], e[1])).sum();
        NodeWalkers { nodes, walkers, total }
    }
}

/// The row of grid point `i`.
pub fn transition_row<W: Walker<N>, const N: usize>(
    rs: &mut RoughStride<'_, W, N>,
    spec: &ChainSpec<N>,
    nw: &NodeWalkers<W>,
    i: usize,
) -> Row {
    let x0 = spec.start(rs.walker(), i);
    row_over_terrain(rs, &spec.roughness, spec.bisections, nw, &x0, |next, p, to| {
        spec.spread(next[spec.x.index], next[spec.y.index], p, to)
    })
}

/// The row of the chain state whose start state is `x0`, whatever the chain's states are:
/// the stride from `x0` on each terrain node, the bins recut at the fall boundaries, and each
/// surviving bin's probability `p` handed to `assign(next, p, to)`, which adds
/// `(state, probability)` entries to `to` and returns whether `next` lay beyond the chain's
/// states.
pub(crate) fn row_over_terrain<W: Walker<N>, const N: usize>(
    rs: &mut RoughStride<'_, W, N>,
    roughness: &Roughness,
    bisections: usize,
    nw: &NodeWalkers<W>,
    x0: &[f64; N],
    mut assign: impl FnMut(&[f64; N], f64, &mut Vec<(u32, f64)>) -> bool,
) -> Row {
    let nodes = &nw.nodes;
    let outcomes: Vec<std::result::Result<[f64; N], StrideFailure>> = nodes
        .values
        .iter()
        .zip(&nw.walkers)
        .map(|(&d, w)| match w {
            Ok(w) => rs.step_on(w, x0, d),
            Err(e) => Err(e.clone()),
        })
        .collect();
    // cuts between the bins, moved to the fall boundary where neighbours disagree
    let mut cuts = nodes.edges.clone();
    for k in 1..nodes.len() {
        if outcomes[k - 1].is_ok() == outcomes[k].is_ok() || bisections == 0 {
            continue;
        }
        let (mut lo, mut hi) = (nodes.values[k - 1], nodes.values[k]);
        let lo_ok = outcomes[k - 1].is_ok();
        for _ in 0..bisections {
            let mid = 0.5 * (lo + hi);
            if rs.step(x0, mid).is_ok() == lo_ok {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        cuts[k] = 0.5 * (lo + hi);
    }
    let mut row =
        Row { to: Vec::with_capacity(4 * nodes.len()), fall: 0.0, causes: Vec::new(), off_grid: 0.0 };
    let mut causes: BTreeMap<String, f64> = BTreeMap::new();
    for (k, out) in outcomes.iter().enumerate() {
        let p = roughness.mass(cuts[k], cuts[k + 1]) / nw.total;
        if p <= 0.0 {
            continue;
        }
        match out {
            Ok(next) => {
                if assign(next, p, &mut row.to) {
                    row.off_grid += p;
                }
            }
            Err(f) => {
                row.fall += p;
                *causes.entry(fall_cause(f)).or_insert(0.0) += p;
            }
        }
    }
    row.to.sort_by_key(|e| e.0);
    row.to.dedup_by(|b, a| {
        if a.0 == b.0 {
            a.1 += b.1;
            true
        } else {
            false
        }
    });
    row.causes = causes.into_iter().collect();
    row
}

/// Every row not already in `done` (indexed like the grid; empty for none), on `threads`
/// threads (all cores when `None`), calling `on_row` as each row is built.
pub fn transition_rows<W: Walker<N>, const N: usize>(
    walker: &W,
    spec: &ChainSpec<N>,
    threads: Option<usize>,
    done: &[Option<Row>],
    on_row: &(dyn Fn(usize, &Row) + Sync),
) -> Result<Vec<Row>> {
    spec.validate()?;
    let rs0 = RoughStride::new(walker, spec.integrator)?;
    let nw = NodeWalkers::new(&rs0, &spec.roughness, spec.samples, spec.span);
    Ok(super::resumable::fill_missing(
        spec.len(),
        done,
        threads,
        4,
        || RoughStride::new(walker, spec.integrator).expect("checked above"),
        |rs, i| {
            let row = transition_row(rs, spec, &nw, i);
            on_row(i, &row);
            row
        },
    ))
}

/// The chain's metastable behaviour.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Metastable {
    /// `lambda_2`: the probability of surviving a step from the metastable distribution.
    pub eigenvalue: f64,
    /// `1 / (1 - lambda_2)` steps (infinite when no grid point can fall).
    pub mfpt: f64,
    /// The metastable distribution over the grid points (sums to 1).
    pub distribution: Vec<f64>,
    /// Falls from the metastable distribution by cause, as fractions of all falls.
    pub causes: Vec<(String, f64)>,
    /// Probability per step, from the metastable distribution, of landing beyond the grid.
    pub off_grid: f64,
    pub iterations: usize,
    /// Whether the distribution settled to `tolerance` (L1 change per iteration).
    pub converged: bool,
}

/// `lambda_2` and the metastable distribution by power iteration on the chain without its
/// fall state, `p <- (p Q + p) / 2` renormalised: the same eigenvector as `Q`'s Perron
/// vector (Q is non-negative), and the shift keeps a period-two chain from oscillating.
/// `1 - lambda_2` is summed as the fall probability under the distribution, which keeps its
/// digits when it is tiny. `start` is the initial distribution (the gait's grid point, say).
pub fn metastable(rows: &[Row], start: &[f64], max_iterations: usize, tolerance: f64) -> Metastable {
    let n = rows.len();
    let mut p: Vec<f64> = start.to_vec();
    let s: f64 = p.iter().sum();
    p.iter_mut().for_each(|v| *v /= s);
    let mut next = vec![0.0; n];
    let (mut iterations, mut converged) = (0, false);
    while iterations < max_iterations {
        iterations += 1;
        next.iter_mut().zip(&p).for_each(|(q, v)| *q = 0.5 * v);
        for (i, row) in rows.iter().enumerate() {
            let w = 0.5 * p[i];
            if w == 0.0 {
                continue;
            }
            for &(j, t) in &row.to {
                next[j as usize] += w * t;
            }
        }
        let total: f64 = next.iter().sum();
        if total <= 0.0 {
            // every grid point falls at once
            p.iter_mut().for_each(|v| *v = 1.0 / n as f64);
            break;
        }
        let mut change = 0.0;
        for (v, q) in p.iter_mut().zip(&next) {
            let q = q / total;
            change += (q - *v).abs();
            *v = q;
        }
        if change < tolerance {
            converged = true;
            break;
        }
    }
    let fall: f64 = rows.iter().zip(&p).map(|(r, v)| v * r.fall).sum();
    let off_grid = rows.iter().zip(&p).map(|(r, v)| v * r.off_grid).sum();
    let mut causes: BTreeMap<String, f64> = BTreeMap::new();
    for (r, v) in rows.iter().zip(&p) {
        for (c, q) in &r.causes {
            *causes.entry(c.clone()).or_insert(0.0) += v * q;
        }
    }
    Metastable {
        eigenvalue: 1.0 - fall,
        mfpt: if fall > 0.0 { 1.0 / fall } else { f64::INFINITY },
        distribution: p,
        causes: causes.into_iter().map(|(c, q)| (c, if fall > 0.0 { q / fall } else { 0.0 })).collect(),
        off_grid,
        iterations,
        converged,
    }
}

/// The mean steps to failure from each chain state, the fall step counted (as Monte Carlo
/// counts it): the solution of `t = 1 + Q t`, `Q` the chain without its fall state (Kemeny &
/// Snell 1960, "Finite Markov Chains", Thm. 3.3.5: `t = (I - Q)^-1 1`), by the iteration
/// `t <- 1 + Q t` from `t = 1`, which rises monotonically to the solution at the rate
/// `lambda_2`. Returns `None` when it has not settled (relative change below `tolerance`)
/// within `max_iterations`: a chain whose MFPT is large needs about `MFPT ln(1 / tolerance)`.
pub fn expected_steps(rows: &[Row], max_iterations: usize, tolerance: f64) -> Option<Vec<f64>> {
    let mut t = vec![1.0; rows.len()];
    let mut next = vec![0.0; rows.len()];
    for _ in 0..max_iterations {
        let mut change: f64 = 0.0;
        for (i, row) in rows.iter().enumerate() {
            let v = 1.0 + row.to.iter().map(|&(j, q)| q * t[j as usize]).sum::<f64>();
            change = change.max((v - t[i]).abs() / v);
            next[i] = v;
        }
        std::mem::swap(&mut t, &mut next);
        if change < tolerance {
            return Some(t);
        }
    }
    None
}
