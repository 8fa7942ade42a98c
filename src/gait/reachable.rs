//! The Markov chain of Byl & Tedrake (2009, "Metastable walking machines", Int. J. Robot.
//! Res. 28(8):1040-1064, Sec. 4.2) on a mesh of reachable states, for a walker of any state
//! dimension.
//!
//! A grid over two variables cannot stand for a walker whose start-of-step state has more
//! (a kneed walker's six); a grid over all of them is too big. Byl & Tedrake mesh only the
//! states the walker visits: walkers start from the gait and walk the rough terrain,
//! their post-impact states are kept, and the samples are thinned to a dispersed set.
//!
//! - Metric: each state variable is divided by its standard deviation over the samples, so
//!   that angles and rates weigh alike (a variable that does not vary keeps scale 1).
//! - Thinning: farthest-point sampling (Gonzalez 1985, "Clustering to minimize the maximum
//!   intercluster distance", Theor. Comput. Sci. 38): the gait first, then repeatedly the
//!   sample farthest from every point chosen so far, which bounds the distance from any
//!   sample to its nearest mesh point by the mesh's reach `r` (twice the optimum at most).
//! - Transitions: from each mesh point the stride is taken on the terrain's bins, with the
//!   fall boundaries found by bisection as on the grid ([`super::markov`]), and each landing
//!   state goes to its nearest mesh point in the scaled metric ([`KdTree`]). Nearest-point
//!   assignment keeps every row a probability distribution with no negative weights and
//!   needs no triangulation in six dimensions; its error shrinks with the mesh's reach, as
//!   the convergence tables of docs/terrain.md show. A landing state farther than `2 r` from
//!   every mesh point is counted as off the mesh (it is still assigned to the nearest).
//!
//! The sampling walks draw their terrain by the counter-based stream of [`Terrain`] and run
//! in fixed batches, so the mesh, like the rows, is the same on any number of threads.

use super::TerrainError;
use super::kd_tree::KdTree;
use super::markov::{NodeWalkers, Row, row_over_terrain};
use super::rough_stride::RoughStride;
use super::terrain::{Roughness, Terrain};
use crate::error::Result;
use crate::num::Options;
use crate::walkers::Walker;
use rayon::prelude::*;

/// Most steps of one sampling walk.
pub const SAMPLE_WALK_STEPS: usize = 100;

/// A chain on reachable states: the mesh's size and sampling, and the terrain.
#[derive(Clone, Debug)]
pub struct ReachableSpec<const N: usize> {
    /// The gait's start-of-step state: the sampling walks start here and it is mesh point 0.
    pub gait: [f64; N],
    /// Mesh points wanted.
    pub points: usize,
    /// Post-impact states sampled per mesh point before thinning.
    pub oversample: usize,
    /// Seed of the sampling walks' terrain.
    pub seed: u64,
    pub roughness: Roughness,
    /// Terrain bins per mesh point.
    pub samples: usize,
    /// The normal's bins reach this many standard deviations either side.
    pub span: f64,
    /// Bisection steps locating each fall boundary in the slope change (0: none).
    pub bisections: usize,
    pub integrator: Options,
}

impl<const N: usize> ReachableSpec<N> {
    pub fn validate(&self) -> Result<()> {
        let bad = |what, value: usize, range| {
            Err(TerrainError::OutOfRange { what, value: value as f64, unit: "", range }.into())
        };
        self.roughness.validate()?;
        if !(2..=200_000).contains(&self.points) {
            return bad("mesh points", self.points, "[2, 200000]");
        }
        if !(1..=1000).contains(&self.oversample) {
            return bad("oversampling", self.oversample, "[1, 1000]");
        }
        super::markov::validate_terrain_rows(self.samples, self.span, self.bisections)?;
        if self.gait.iter().any(|v| !v.is_finite()) {
            return Err(TerrainError::GaitNotFinite { state: format!("{:?}", self.gait) }.into());
        }
        Ok(())
    }
}

/// The mesh: its points (in the walker's own variables) and the scaled metric.
#[derive(Clone, Debug)]
pub struct ReachableMesh<const N: usize> {
    pub points: Vec<[f64; N]>,
    /// Each variable's scale (its standard deviation over the samples).
    pub scale: [f64; N],
    /// The reach `r`: every sample lies within `r` of a mesh point (scaled metric).
    pub reach: f64,
    /// Post-impact states sampled.
    pub sampled: usize,
    tree: KdTree<N>,
}

impl<const N: usize> ReachableMesh<N> {
    fn scaled(&self, x: &[f64; N]) -> [f64; N] {
        std::array::from_fn(|k| x[k] / self.scale[k])
    }

    /// The nearest mesh point to `x` and its distance in the scaled metric.
    pub fn nearest(&self, x: &[f64; N]) -> (usize, f64) {
        let (i, d2) = self.tree.nearest(&self.scaled(x)).expect("a mesh has points");
        (i, d2.sqrt())
    }

    pub fn len(&self) -> usize {
        self.points.len()
    }

    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }
}

/// Post-impact states visited by walkers from the gait: walker `j` walks until it falls or
/// has taken [`SAMPLE_WALK_STEPS`] steps, on the terrain keyed by `(seed, j)`; walkers run in
/// batches until `count` states are kept (in walker order, so independent of threads).
pub fn reachable_states<W: Walker<N>, const N: usize>(
    walker: &W,
    spec: &ReachableSpec<N>,
    count: usize,
) -> Result<Vec<[f64; N]>> {
    RoughStride::new(walker, spec.integrator)?;
    let terrain = Terrain { roughness: spec.roughness.clone(), seed: spec.seed };
    let batch = 64;
    let mut states: Vec<[f64; N]> = Vec::with_capacity(count + batch * SAMPLE_WALK_STEPS);
    let mut first = 0usize;
    while states.len() < count {
        let walks: Vec<Vec<[f64; N]>> = (first..first + batch)
            .into_par_iter()
            .map_init(
                || RoughStride::new(walker, spec.integrator).expect("checked above"),
                |rs, j| {
                    let mut x = spec.gait;
                    let mut seen = Vec::new();
                    for k in 0..SAMPLE_WALK_STEPS {
                        match rs.step(&x, terrain.slope_change(j as u64, k as u64)) {
                            Ok(next) => {
                                seen.push(next);
                                x = next;
                            }
                            Err(_) => break,
                        }
                    }
                    seen
                },
            )
            .collect();
        first += batch;
        walks.into_iter().for_each(|w| states.extend(w));
        if states.is_empty() && first >= 16 * batch {
            return Err(TerrainError::NoReachableStates { walkers: first }.into());
        }
    }
    states.truncate(count);
    Ok(states)
}

/// Thin `samples` to at most `points` mesh points by farthest-point sampling from `gait`.
pub fn thin<const N: usize>(gait: [f64; N], samples: &[[f64; N]], points: usize) -> ReachableMesh<N> {
    let n = samples.len().max(1) as f64;
    let sd: [f64; N] = std::array::from_fn(|k| {
        let mean = samples.iter().map(|s| s[k]).sum::<f64>() / n;
        (samples.iter().map(|s| (s[k] - mean).powi(2)).sum::<f64>() / n).sqrt()
    });
    let widest = sd.iter().copied().fold(0.0, f64::max);
    // a variable fixed by the others (to rounding) carries no distance
    let scale: [f64; N] = std::array::from_fn(|k| if sd[k] > 1e-9 * widest { sd[k] } else { 1.0 });
    let scaled = |x: &[f64; N]| -> [f64; N] { std::array::from_fn(|k| x[k] / scale[k]) };
    let z: Vec<[f64; N]> = samples.iter().map(scaled).collect();
    let dist2 = |a: &[f64; N], b: &[f64; N]| a.iter().zip(b).map(|(p, q)| (p - q) * (p - q)).sum::<f64>();
    let g = scaled(&gait);
    let mut chosen = vec![gait];
    let mut tree_points = vec![g];
    let mut nearest: Vec<f64> = z.iter().map(|s| dist2(s, &g)).collect();
    let farthest = |nearest: &[f64]| -> Option<(usize, f64)> {
        nearest.iter().copied().enumerate().fold(None, |best, (i, d)| match best {
            Some((_, b)) if b >= d => best,
            _ => Some((i, d)),
        })
    };
    while chosen.len() < points {
        match farthest(&nearest) {
            Some((i, d)) if d > 0.0 => {
                chosen.push(samples[i]);
                tree_points.push(z[i]);
                let zi = z[i];
                nearest.par_iter_mut().zip(&z).for_each(|(m, s)| *m = m.min(dist2(s, &zi)));
            }
            _ => break,
        }
    }
    let reach = farthest(&nearest).map_or(0.0, |(_, d)| d.sqrt());
    ReachableMesh { points: chosen, scale, reach, sampled: samples.len(), tree: KdTree::new(tree_points) }
}

/// Sample the reachable states and thin them to the mesh.
pub fn reachable_mesh<W: Walker<N>, const N: usize>(
    walker: &W,
    spec: &ReachableSpec<N>,
) -> Result<ReachableMesh<N>> {
    spec.validate()?;
    let samples = reachable_states(walker, spec, spec.points * spec.oversample)?;
    Ok(thin(spec.gait, &samples, spec.points))
}

/// Every row of the chain on `mesh` not already in `done` (indexed like the mesh), on
/// `threads` threads (all cores when `None`), calling `on_row` as each row is built.
pub fn mesh_rows<W: Walker<N>, const N: usize>(
    walker: &W,
    spec: &ReachableSpec<N>,
    mesh: &ReachableMesh<N>,
    threads: Option<usize>,
    done: &[Option<Row>],
    on_row: &(dyn Fn(usize, &Row) + Sync),
) -> Result<Vec<Row>> {
    spec.validate()?;
    let rs0 = RoughStride::new(walker, spec.integrator)?;
    let nw = NodeWalkers::new(&rs0, &spec.roughness, spec.samples, spec.span);
    let far = 2.0 * mesh.reach;
    Ok(super::resumable::fill_missing(
        mesh.len(),
        done,
        threads,
        4,
        || RoughStride::new(walker, spec.integrator).expect("checked above"),
        |rs, i| {
            let row = row_over_terrain(
                rs,
                &spec.roughness,
                spec.bisections,
                &nw,
                &mesh.points[i],
                |next, p, to| {
                    let (j, d) = mesh.nearest(next);
                    to.push((j as u32, p));
                    d > far
                },
            );
            on_row(i, &row);
            row
        },
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thinning_spreads_the_points_and_bounds_the_reach() {
        // a 2-D cloud, one variable 100 times the other's spread
        let samples: Vec<[f64; 2]> = (0..2000)
            .map(|k| [crate::gait::terrain::uniform(3, k, 0), 100.0 * crate::gait::terrain::uniform(3, k, 1)])
            .collect();
        let mesh = thin([0.5, 50.0], &samples, 100);
        assert_eq!(mesh.len(), 100);
        assert_eq!(mesh.points[0], [0.5, 50.0]);
        // the reach bounds every sample's distance to the mesh
        for s in &samples {
            assert!(mesh.nearest(s).1 <= mesh.reach + 1e-12);
        }
        // 100 points covering a square of side 1/sd = sqrt(12) in scaled units: a reach of
        // the order of the spacing sqrt(12) / 10
        assert!(mesh.reach > 0.2 && mesh.reach < 0.7, "{}", mesh.reach);
        // duplicates do not make points: two distinct states give two mesh points
        let twice = thin([0.0, 0.0], &[[1.0, 1.0], [1.0, 1.0], [0.0, 0.0]], 10);
        assert_eq!(twice.len(), 2);
        assert_eq!(twice.reach, 0.0);
    }
}
