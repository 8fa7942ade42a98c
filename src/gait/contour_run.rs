//! The contour map's computation as rounds of independent jobs, so that a round can run on
//! one thread, on many, or on other machines, and the map is the same bit for bit.
//!
//! Each gait family is followed over the grid in waves: a wave tries every cell next to a
//! cell the wave before it solved, by Newton's method from the fixed points of those freshly
//! solved neighbours (the older ones have already been tried there: Newton's method from the
//! same guess in the same cell gives the same answer). The cells of a wave see only the
//! waves before it, so they are independent jobs. Between floods, the walker's own gait
//! search runs in the first cell (centre outwards) that no gait has reached; a search depends
//! on its cell alone, so the searches of the next cells in that order may run ahead, as a
//! round of jobs, and are used when (and if) the run comes to them.

use super::contour::{ContourCell, ContourGait, ContourMap, GridAxis, check_axes, neighbours, same};
use super::gaits::{find_gaits, gait_from_fixed_point};
use super::newton::{FixedPoint, NewtonOptions, fixed_point};
use super::stride::StrideMap;
use crate::error::{AmblerError, Result};
use crate::num::Options;
use crate::walkers::Walker;
use std::collections::{BTreeSet, HashMap, VecDeque};

/// What one cell needs computed.
#[derive(Clone, Debug, PartialEq)]
pub enum ContourJob<const N: usize> {
    /// The walker's own gait search in cell `cell` (row-major, `j * nx + i`).
    Search { cell: usize },
    /// Newton's method in `cell` from each guess in turn: the first walking fixed point that
    /// is none of the gaits `taken` there by other families.
    Follow { cell: usize, guesses: Vec<[f64; N]>, taken: Vec<[f64; N]> },
}

/// A job's answer: the gaits a search found (name and fixed point), or the fixed point a
/// follow reached.
#[derive(Clone, Debug)]
pub enum ContourOutcome<const N: usize> {
    Search(Vec<(String, FixedPoint<N>)>),
    Follow(Option<FixedPoint<N>>),
}

/// The walker of cell `k` of the grid over `x` and `y`.
pub(super) fn cell_walker<W: Walker<N>, const N: usize>(
    w: &W,
    x: &GridAxis,
    y: &GridAxis,
    k: usize,
) -> Result<W> {
    w.with_param(&x.param, x.value(k % x.cells))?.with_param(&y.param, y.value(k / x.cells))
}

/// Compute one job of the contour map over `x` and `y` (on any thread or machine: it depends
/// on its inputs alone).
pub fn contour_job<W: Walker<N>, const N: usize>(
    w: &W,
    x: &GridAxis,
    y: &GridAxis,
    options: Options,
    job: &ContourJob<N>,
) -> Result<ContourOutcome<N>> {
    match job {
        ContourJob::Search { cell } => {
            let here = cell_walker(w, x, y, *cell)?;
            let found =
                find_gaits(&here, options).gaits.into_iter().map(|g| (g.name, g.fixed_point)).collect();
            Ok(ContourOutcome::Search(found))
        }
        ContourJob::Follow { cell, guesses, taken } => {
            let here = cell_walker(w, x, y, *cell)?;
            let mut stride = StrideMap::new(&here, options);
            let newton = NewtonOptions::default();
            for guess in guesses {
                let Ok(fp) = fixed_point(&mut stride, guess, &newton) else { continue };
                let walking = fp.stride.period > 0.0 && here.step_length(&fp.stride.pre) > 1e-9;
                if walking
                    && !taken.iter().any(|t| same(t, &fp.state))
                    && gait_from_fixed_point(&here, String::new(), fp.clone()).is_ok()
                {
                    return Ok(ContourOutcome::Follow(Some(fp)));
                }
            }
            Ok(ContourOutcome::Follow(None))
        }
    }
}

/// A contour map being computed: ask it for a round of [`jobs`](ContourRun::jobs), compute
/// them with [`contour_job`] anywhere, give back their outcomes in order with
/// [`apply`](ContourRun::apply), until a round is empty; then [`finish`](ContourRun::finish).
#[derive(Clone, Debug)]
pub struct ContourRun<const N: usize> {
    map: ContourMap<N>,
    /// Cells in search order, nearest the centre first, and how many of them are behind.
    order: Vec<usize>,
    next: usize,
    /// Searches done ahead of their turn, by cell.
    searches: HashMap<usize, Vec<(String, FixedPoint<N>)>>,
    /// The gaits of the current search not yet followed, and the cell it ran in.
    seeds: VecDeque<(String, FixedPoint<N>)>,
    seed_cell: usize,
    /// The family being followed and the cells its last wave solved.
    flood: Option<(usize, Vec<usize>)>,
    pending: Vec<ContourJob<N>>,
}

impl<const N: usize> ContourRun<N> {
    /// A run over `x` and `y` for `w`, the axes checked.
    pub fn new<W: Walker<N>>(w: &W, x: &GridAxis, y: &GridAxis) -> Result<Self> {
        check_axes(w, x, y)?;
        let (nx, ny) = (x.cells, y.cells);
        let map = ContourMap {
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
        let centre = |k: usize| {
            let (i, j) = ((k % nx) as f64, (k / nx) as f64);
            let (ci, cj) = ((nx - 1) as f64 / 2.0, (ny - 1) as f64 / 2.0);
            ((i - ci) / nx as f64).powi(2) + ((j - cj) / ny as f64).powi(2)
        };
        let mut order: Vec<usize> = (0..nx * ny).collect();
        order.sort_by(|&a, &b| centre(a).total_cmp(&centre(b)));
        Ok(ContourRun {
            map,
            order,
            next: 0,
            searches: HashMap::new(),
            seeds: VecDeque::new(),
            seed_cell: 0,
            flood: None,
            pending: Vec::new(),
        })
    }

    /// Cells reached by a gait, or passed in search order, and the grid's cells.
    pub fn progress(&self) -> (usize, usize) {
        let reached = self.map.cells.iter().filter(|c| c.gaits.iter().any(Option::is_some)).count();
        (reached.max(self.next), self.map.cells.len())
    }

    /// The next round of jobs (empty when the map is done). `ahead` is how many searches may
    /// run at once (1: only the one needed now); the map does not depend on it.
    pub fn jobs<W: Walker<N>>(&mut self, w: &W, ahead: usize) -> Result<Vec<ContourJob<N>>> {
        if !self.pending.is_empty() {
            return Err(AmblerError::BadGrid {
                axis: "x and y".into(),
                message: format!("{} jobs of the last round have no outcome yet", self.pending.len()),
            });
        }
        loop {
            if let Some((f, fresh)) = &self.flood {
                let wave = self.wave(*f, fresh);
                if !wave.is_empty() {
                    self.pending = wave.clone();
                    return Ok(wave);
                }
                self.flood = None;
            }
            if let Some((name, fp)) = self.seeds.pop_front() {
                self.start_family(w, name, fp)?;
                continue;
            }
            while self.next < self.order.len() && self.reached(self.order[self.next]) {
                self.next += 1;
            }
            let Some(&k) = self.order.get(self.next) else { return Ok(Vec::new()) };
            if let Some(found) = self.searches.remove(&k) {
                self.seeds = found.into();
                self.seed_cell = k;
                self.next += 1;
                continue;
            }
            let round: Vec<ContourJob<N>> = self.order[self.next..]
                .iter()
                .filter(|&&c| !self.reached(c) && !self.searches.contains_key(&c))
                .take(ahead.max(1))
                .map(|&cell| ContourJob::Search { cell })
                .collect();
            self.pending = round.clone();
            return Ok(round);
        }
    }

    /// The outcomes of the last round's jobs, in their order.
    pub fn apply<W: Walker<N>>(&mut self, w: &W, outcomes: Vec<ContourOutcome<N>>) -> Result<()> {
        let jobs = std::mem::take(&mut self.pending);
        if outcomes.len() != jobs.len() {
            return Err(AmblerError::BadGrid {
                axis: "x and y".into(),
                message: format!("{} outcomes for a round of {} jobs", outcomes.len(), jobs.len()),
            });
        }
        let mut fresh = Vec::new();
        for (job, outcome) in jobs.into_iter().zip(outcomes) {
            match (job, outcome) {
                (ContourJob::Search { cell }, ContourOutcome::Search(found)) => {
                    self.searches.insert(cell, found);
                }
                (ContourJob::Follow { cell, .. }, ContourOutcome::Follow(fp)) => {
                    let Some(fp) = fp else { continue };
                    let f = self.flood.as_ref().map(|(f, _)| *f).expect("a follow job belongs to a flood");
                    let here = cell_walker(w, &self.map.x, &self.map.y, cell)?;
                    let gait = gait_from_fixed_point(&here, self.map.families[f].clone(), fp)?;
                    self.set(cell, f, measure(&here, gait));
                    fresh.push(cell);
                }
                _ => {
                    return Err(AmblerError::BadGrid {
                        axis: "x and y".into(),
                        message: "an outcome is not of its job's kind".into(),
                    });
                }
            }
        }
        if let Some((_, last)) = &mut self.flood {
            *last = fresh;
        }
        Ok(())
    }

    /// The map, families listed by the cells they cover (most first, ties as found).
    pub fn finish(mut self) -> ContourMap<N> {
        let families = self.map.families.len();
        for c in &mut self.map.cells {
            c.gaits.resize(families, None);
        }
        let map = &mut self.map;
        let mut order: Vec<usize> = (0..families).collect();
        order.sort_by_key(|&f| std::cmp::Reverse(map.found(f)));
        map.families = order.iter().map(|&f| map.families[f].clone()).collect();
        for c in &mut map.cells {
            c.gaits = order.iter().map(|&f| c.gaits[f].take()).collect();
        }
        self.map
    }

    fn reached(&self, k: usize) -> bool {
        self.map.cells[k].gaits.iter().any(Option::is_some)
    }

    fn get(&self, k: usize, f: usize) -> Option<&ContourGait<N>> {
        self.map.cells[k].gaits.get(f).and_then(Option::as_ref)
    }

    fn set(&mut self, k: usize, f: usize, g: ContourGait<N>) {
        let gaits = &mut self.map.cells[k].gaits;
        if gaits.len() <= f {
            gaits.resize(f + 1, None);
        }
        gaits[f] = Some(g);
    }

    /// A gait of the search in `seed_cell` as a new family, and its flood started.
    fn start_family<W: Walker<N>>(&mut self, w: &W, name: String, fp: FixedPoint<N>) -> Result<()> {
        let (k, x, y) = (self.seed_cell, &self.map.x, &self.map.y);
        let name = if self.map.families.contains(&name) {
            let c = &self.map.cells[k];
            format!("{name} (from {} = {}, {} = {})", x.param, c.x, y.param, c.y)
        } else {
            name
        };
        let here = cell_walker(w, x, y, k)?;
        let gait = gait_from_fixed_point(&here, name.clone(), fp)?;
        self.map.families.push(name);
        let f = self.map.families.len() - 1;
        self.set(k, f, measure(&here, gait));
        self.flood = Some((f, vec![k]));
        Ok(())
    }

    /// The follow jobs of family `f`'s next wave: every cell next to one of `fresh` that `f`
    /// has not reached, with the fresh neighbours' fixed points as guesses (in neighbour order).
    fn wave(&self, f: usize, fresh: &[usize]) -> Vec<ContourJob<N>> {
        let (nx, ny) = (self.map.x.cells, self.map.y.cells);
        let is_fresh: BTreeSet<usize> = fresh.iter().copied().collect();
        let cells: BTreeSet<usize> =
            fresh.iter().flat_map(|&k| neighbours(nx, ny, k)).filter(|&n| self.get(n, f).is_none()).collect();
        cells
            .into_iter()
            .map(|cell| {
                let guesses = neighbours(nx, ny, cell)
                    .into_iter()
                    .filter(|n| is_fresh.contains(n))
                    .filter_map(|n| self.get(n, f).map(|g| g.gait.fixed_point.state))
                    .collect();
                let taken =
                    self.map.cells[cell].gaits.iter().flatten().map(|g| g.gait.fixed_point.state).collect();
                ContourJob::Follow { cell, guesses, taken }
            })
            .collect()
    }
}

/// The gait with the work of its impulses and whether they are physical.
fn measure<W: Walker<N>, const N: usize>(w: &W, gait: super::gaits::Gait<N>) -> ContourGait<N> {
    let pre = gait.fixed_point.stride.pre;
    ContourGait { impulse_work: w.impulse_work(&pre), admissible: w.impact_admissible(&pre), gait }
}
