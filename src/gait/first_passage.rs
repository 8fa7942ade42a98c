//! Monte Carlo first passage: walkers started from a gait walk rough terrain until they fall,
//! and the steps each took estimate the mean first-passage time (MFPT) of Byl & Tedrake
//! (2009, "Metastable walking machines", Int. J. Robot. Res. 28(8), Sec. 2).
//!
//! A walker's steps to failure is the number of the step in which it fell (the fall counts as
//! a step: the first passage into the absorbing fall state, as in the Markov chain). A walker
//! still walking after the most steps is censored. With `F` falls among walkers that took
//! `S` steps in all (censored ones counting their steps), the estimate is `S / F`: the
//! maximum-likelihood mean of a geometric first passage, and the sample mean when every
//! walker fell. Its 95% interval is `mean +- 1.96 s / sqrt(n)` with the sample standard
//! deviation when every walker fell, else `mean (1 +- 1.96 / sqrt(F))` (the geometric
//! distribution's standard deviation is close to its mean). Walkers run in fixed batches and
//! the run stops after the first batch whose interval is tight enough, so the answer does not
//! depend on the number of threads.

use super::TerrainError;
use super::rough_stride::{RoughStride, fall_cause};
use super::terrain::Terrain;
use crate::error::Result;
use crate::num::Options;
use crate::walkers::Walker;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// A Monte Carlo run.
#[derive(Clone, Debug)]
pub struct PassageSpec<const N: usize> {
    /// Where every walker starts (just after a heel strike, against the nominal slope).
    pub start: [f64; N],
    pub terrain: Terrain,
    /// A walker still walking after this many steps is censored.
    pub max_steps: usize,
    /// Most walkers.
    pub walkers: usize,
    /// Walkers per batch; the stopping rule is checked after each.
    pub batch: usize,
    /// Stop when the 95% interval's half-width is below `rel_tol` times the mean (0: walk
    /// every walker).
    pub rel_tol: f64,
    /// Falls needed before the stopping rule applies.
    pub min_falls: usize,
    pub integrator: Options,
}

/// One walker's walk.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Passage {
    /// The step in which it fell (1-based), or the most steps if it did not.
    pub steps: usize,
    /// Why it fell; `None` when still walking (censored).
    pub cause: Option<String>,
}

/// The estimate from a set of walks.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PassageStats {
    pub walkers: usize,
    pub falls: usize,
    pub censored: usize,
    /// Steps taken by all walkers.
    pub steps: u64,
    /// Mean steps to failure and its 95% interval.
    pub mean: f64,
    pub ci_low: f64,
    pub ci_high: f64,
    /// Falls by cause.
    pub causes: BTreeMap<String, usize>,
}

const Z95: f64 = 1.959_963_984_540_054;

impl PassageStats {
    pub fn of(walks: &[Passage]) -> PassageStats {
        let n = walks.len();
        let falls = walks.iter().filter(|w| w.cause.is_some()).count();
        let steps: u64 = walks.iter().map(|w| w.steps as u64).sum();
        let mut causes = BTreeMap::new();
        for c in walks.iter().filter_map(|w| w.cause.as_ref()) {
            *causes.entry(c.clone()).or_insert(0) += 1;
        }
        let (mean, half) = if falls == 0 {
            (f64::INFINITY, f64::INFINITY)
        } else if falls == n {
            let mean = steps as f64 / n as f64;
            let var = if n > 1 {
                walks.iter().map(|w| (w.steps as f64 - mean).powi(2)).sum::<f64>() / (n - 1) as f64
            } else {
                f64::INFINITY
            };
            (mean, Z95 * (var / n as f64).sqrt())
        } else {
            let mean = steps as f64 / falls as f64;
            (mean, Z95 * mean / (falls as f64).sqrt())
        };
        PassageStats {
            walkers: n,
            falls,
            censored: n - falls,
            steps,
            mean,
            ci_low: (mean - half).max(1.0),
            ci_high: mean + half,
            causes,
        }
    }

    /// Half the interval's width over the mean.
    pub fn relative_half_width(&self) -> f64 {
        0.5 * (self.ci_high - self.ci_low) / self.mean
    }
}

impl<const N: usize> PassageSpec<N> {
    pub fn validate(&self) -> Result<()> {
        let bad = |what, value, range| Err(TerrainError::OutOfRange { what, value, unit: "", range }.into());
        self.terrain.roughness.validate()?;
        if !(1..=100_000_000).contains(&self.max_steps) {
            return bad("most steps", self.max_steps as f64, "[1, 100000000]");
        }
        if !(1..=100_000_000).contains(&self.walkers) {
            return bad("walker count", self.walkers as f64, "[1, 100000000]");
        }
        if self.batch == 0 {
            return bad("batch size", 0.0, "[1, inf)");
        }
        if !(self.rel_tol.is_finite() && (0.0..1.0).contains(&self.rel_tol)) {
            return bad("relative tolerance", self.rel_tol, "[0, 1)");
        }
        Ok(())
    }
}

/// Walk walker `index` until it falls or has taken the most steps.
pub fn walk<W: Walker<N>, const N: usize>(
    rs: &mut RoughStride<'_, W, N>,
    spec: &PassageSpec<N>,
    index: usize,
) -> Passage {
    let mut x = spec.start;
    for k in 0..spec.max_steps {
        let delta = spec.terrain.slope_change(index as u64, k as u64);
        match rs.step(&x, delta) {
            Ok(next) => x = next,
            Err(f) => return Passage { steps: k + 1, cause: Some(fall_cause(&f)) },
        }
    }
    Passage { steps: spec.max_steps, cause: None }
}

/// Walk walkers batch by batch until the interval is tight or every walker has walked; walks
/// already in `done` (indexed by walker; empty for none) are kept. `on_walk` is called as each
/// walk finishes. Returns the walks in walker order.
pub fn first_passage<W: Walker<N>, const N: usize>(
    walker: &W,
    spec: &PassageSpec<N>,
    threads: Option<usize>,
    done: &[Option<Passage>],
    on_walk: &(dyn Fn(usize, &Passage) + Sync),
) -> Result<Vec<Passage>> {
    spec.validate()?;
    RoughStride::new(walker, spec.integrator)?;
    let run = || -> Vec<Passage> {
        let mut walks: Vec<Passage> = Vec::new();
        let mut first = 0;
        while first < spec.walkers {
            let last = (first + spec.batch).min(spec.walkers);
            let batch: Vec<Passage> = (first..last)
                .into_par_iter()
                .map_init(
                    || RoughStride::new(walker, spec.integrator).expect("checked above"),
                    |rs, i| match done.get(i).cloned().flatten() {
                        Some(p) => p,
                        None => {
                            let p = walk(rs, spec, i);
                            on_walk(i, &p);
                            p
                        }
                    },
                )
                .collect();
            walks.extend(batch);
            first = last;
            let stats = PassageStats::of(&walks);
            if spec.rel_tol > 0.0
                && stats.falls >= spec.min_falls
                && stats.relative_half_width() <= spec.rel_tol
            {
                break;
            }
        }
        walks
    };
    Ok(match threads {
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .map(|pool| pool.install(run))
            .unwrap_or_else(|_| run()),
        None => run(),
    })
}

/// Counts of steps to failure in `bins` equal bins from 1 to the longest walk: `(from, to,
/// count)`, with `to` inclusive; censored walks are left out.
pub fn histogram(walks: &[Passage], bins: usize) -> Vec<(usize, usize, usize)> {
    let longest = walks.iter().filter(|w| w.cause.is_some()).map(|w| w.steps).max().unwrap_or(0);
    if longest == 0 || bins == 0 {
        return Vec::new();
    }
    let width = longest.div_ceil(bins).max(1);
    let mut out: Vec<(usize, usize, usize)> =
        (0..longest.div_ceil(width)).map(|b| (b * width + 1, (b + 1) * width, 0)).collect();
    for w in walks.iter().filter(|w| w.cause.is_some()) {
        out[(w.steps - 1) / width].2 += 1;
    }
    out
}
