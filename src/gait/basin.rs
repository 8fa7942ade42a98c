//! Basins of attraction on a 2-D slice of start-of-step states (Schwab & Wisse 2001, "Basin of
//! attraction of the simplest walking model"): each cell of a grid is walked until it lands on
//! a known gait, repeats itself (a period-k cycle), falls, or runs out of steps. Cells are
//! independent, so the map is the same whatever the number of threads.

use super::bifurcation_diagram::SAME_STATE;
use super::stride::StrideMap;
use crate::hybrid::Outcome;
use crate::num::Options;
use crate::walkers::Walker;
use serde::{Deserialize, Serialize};

/// One axis of the grid: state variable `index` at `cells` values from `lo` to `hi`, ends
/// included (one cell sits at the middle).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Axis {
    pub index: usize,
    pub lo: f64,
    pub hi: f64,
    pub cells: usize,
}

impl Axis {
    pub fn value(&self, i: usize) -> f64 {
        if self.cells == 1 {
            0.5 * (self.lo + self.hi)
        } else {
            self.lo + (self.hi - self.lo) * i as f64 / (self.cells - 1) as f64
        }
    }
}

/// A stable cycle a cell can converge to: its name and its points (one per step).
#[derive(Clone, Debug)]
pub struct Attractor<const N: usize> {
    pub name: String,
    pub points: Vec<[f64; N]>,
}

/// The slice and how long to walk each cell.
#[derive(Clone, Debug)]
pub struct BasinSpec<const N: usize> {
    pub x: Axis,
    pub y: Axis,
    /// The other state variables (completed on the section for each cell).
    pub base: [f64; N],
    /// Most steps walked from a cell.
    pub steps: usize,
    pub attractors: Vec<Attractor<N>>,
    pub integrator: Options,
}

/// Longest cycle recognised by repetition.
pub const MAX_PERIOD: usize = 16;

/// What a cell's walk did.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "outcome", rename_all = "kebab-case")]
pub enum CellOutcome {
    /// Reached a cycle of `period` steps: one of the spec's attractors (by index), or a cycle
    /// found by repetition.
    Converged { attractor: Option<usize>, period: usize },
    /// A fall guard fired.
    Fell { guard: String },
    /// The stride failed otherwise (no heel strike, non-finite state, integrator).
    Failed { reason: String },
    /// Still walking, on no cycle, after the most steps.
    Undecided,
}

/// A classified cell and the steps walked to classify it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cell {
    #[serde(flatten)]
    pub outcome: CellOutcome,
    pub steps: usize,
}

impl<const N: usize> BasinSpec<N> {
    pub fn len(&self) -> usize {
        self.x.cells * self.y.cells
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// `(x value, y value)` of cell `i` (row-major: `x` varies fastest).
    pub fn coordinates(&self, i: usize) -> (f64, f64) {
        (self.x.value(i % self.x.cells), self.y.value(i / self.x.cells))
    }
    /// The start state of cell `i`.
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
}

/// Steps for a start `distance` (max norm) from a gait whose largest multiplier has modulus
/// `radius` to come within [`SAME_STATE`] of it, the distance at which a cell is taken to have
/// reached the gait: `ln(SAME_STATE / distance) / ln(radius)` rounded up, from the return map
/// linearised at the gait (`x_k - x* ~ radius^k (x_0 - x*)`). `None` for a gait that does not
/// attract (`radius >= 1`); 0 for a start already within reach.
pub fn steps_to_settle(radius: f64, distance: f64) -> Option<usize> {
    if !((0.0..1.0).contains(&radius) && distance.is_finite()) {
        return None;
    }
    if distance < SAME_STATE || radius == 0.0 {
        return Some(usize::from(distance >= SAME_STATE));
    }
    Some(((SAME_STATE / distance).ln() / radius.ln()).ceil() as usize)
}

/// The farthest start of the slice from `gait` in the slice's two variables (its corners).
pub fn farthest_start<const N: usize>(spec: &BasinSpec<N>, gait: &[f64; N]) -> f64 {
    let far = |a: &Axis| (a.lo - gait[a.index]).abs().max((a.hi - gait[a.index]).abs());
    far(&spec.x).max(far(&spec.y))
}

fn near<const N: usize>(a: &[f64; N], b: &[f64; N], tol: f64) -> bool {
    (0..N).all(|j| (a[j] - b[j]).abs() < tol)
}

fn close<const N: usize>(a: &[f64; N], b: &[f64; N]) -> bool {
    near(a, b, SAME_STATE)
}

/// The smallest `p` such that the last `p + 1` states (with `x`) each repeat the state `p`
/// steps before them: a cycle seen through one whole period and one step more, so that a
/// chance return of a spiralling approach is not taken for a cycle.
fn repetition<const N: usize>(hist: &[[f64; N]], x: &[f64; N]) -> Option<usize> {
    let at = |k: usize| if k == hist.len() { x } else { &hist[k] };
    let n = hist.len();
    (1..=MAX_PERIOD).find(|&p| n >= 2 * p && (0..=p).all(|i| close(at(n - i), at(n - i - p))))
}

/// Walk one cell.
pub fn classify<W: Walker<N>, const N: usize>(
    map: &mut StrideMap<'_, W, N>,
    spec: &BasinSpec<N>,
    x0: &[f64; N],
) -> Cell {
    let mut hist: Vec<[f64; N]> = Vec::with_capacity(2 * MAX_PERIOD);
    let mut x = *x0;
    for step in 0..=spec.steps {
        if let Some(a) = spec.attractors.iter().position(|a| a.points.iter().any(|p| close(p, &x))) {
            return Cell {
                outcome: CellOutcome::Converged {
                    attractor: Some(a),
                    period: spec.attractors[a].points.len(),
                },
                steps: step,
            };
        }
        if let Some(p) = repetition(&hist, &x) {
            // A cycle reached by repetition is a known attractor when it lies near one.
            let known = spec.attractors.iter().position(|a| {
                a.points.len() == p && a.points.iter().any(|q| near(q, &x, 100.0 * SAME_STATE))
            });
            return Cell { outcome: CellOutcome::Converged { attractor: known, period: p }, steps: step };
        }
        if step == spec.steps {
            break;
        }
        if hist.len() == 2 * MAX_PERIOD {
            hist.remove(0);
        }
        hist.push(x);
        match map.stride(&x) {
            Ok(s) => x = s.next,
            Err(e) => {
                let outcome = match e.0 {
                    Outcome::Fell { guard, .. } => CellOutcome::Fell { guard },
                    other => CellOutcome::Failed { reason: other.to_string() },
                };
                return Cell { outcome, steps: step };
            }
        }
    }
    Cell { outcome: CellOutcome::Undecided, steps: spec.steps }
}

/// Classify every cell not already in `done` (indexed like the grid; empty for none), on
/// `threads` threads (all cores when `None`), calling `on_cell` as each cell finishes.
pub fn basin<W: Walker<N>, const N: usize>(
    walker: &W,
    spec: &BasinSpec<N>,
    threads: Option<usize>,
    done: &[Option<Cell>],
    on_cell: &(dyn Fn(usize, &Cell) + Sync),
) -> Vec<Cell> {
    super::resumable::fill_missing(
        spec.len(),
        done,
        threads,
        8,
        || StrideMap::new(walker, spec.integrator),
        |map, i| {
            let cell = classify(map, spec, &spec.start(walker, i));
            on_cell(i, &cell);
            cell
        },
    )
}

/// The stable gaits of a search as period-one attractors.
pub fn gait_attractors<const N: usize>(gaits: &[super::Gait<N>]) -> Vec<Attractor<N>> {
    gaits
        .iter()
        .filter(|g| g.stable)
        .map(|g| Attractor { name: g.name.clone(), points: vec![g.fixed_point.state] })
        .collect()
}
