//! Two objectives at once: the designs no other design beats in both (the non-dominated set,
//! Pareto front), from the designs visited by Nelder-Mead runs on weighted sums of the two
//! (Marler & Arora 2004, "Survey of multi-objective optimization methods for engineering",
//! Struct. Multidisc. Optim. 26:369-395, Sec. 3.1), each measure scaled by its value at the
//! start design.

use super::Stop;
use super::evaluate::{Evaluation, Evaluator};
use super::nelder_mead::nelder_mead;
use crate::error::Result;
use crate::walkers::Walker;

/// Indices of the points (to minimise in every coordinate) that no other point dominates:
/// none is at most as large in every coordinate and smaller in one. Equal points are kept
/// once, the first.
pub fn non_dominated(points: &[Vec<f64>]) -> Vec<usize> {
    let dominates =
        |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| x <= y) && a.iter().zip(b).any(|(x, y)| x < y);
    (0..points.len())
        .filter(|&i| {
            !points.iter().enumerate().any(|(j, q)| dominates(q, &points[i]) || (j < i && *q == points[i]))
        })
        .collect()
}

/// The cost `w c0 / s0 + (1 - w) c1 / s1` of an evaluation for objective weight `w`, with the
/// scales `s` the magnitudes of the start design's costs (1 where that is 0 or not a number).
pub fn scalarised<W: Walker<N> + Sync, const N: usize>(
    ev: &Evaluator<'_, W, N>,
    e: &Evaluation,
    weight: f64,
    scales: [f64; 2],
) -> f64 {
    if !e.feasible {
        return ev.cost(e, 0);
    }
    weight * ev.cost(e, 0) / scales[0] + (1.0 - weight) * ev.cost(e, 1) / scales[1]
}

/// Nelder-Mead on `weights` weighted sums from `start`, splitting `budget` between them;
/// returns the indices of the non-dominated feasible designs among all the evaluations and
/// how each run stopped.
pub fn pareto_search<W: Walker<N> + Sync, const N: usize>(
    ev: &Evaluator<'_, W, N>,
    start: &[f64],
    weights: usize,
    budget: usize,
) -> Result<(Vec<usize>, Vec<Stop>)> {
    let first = ev.evaluate(start);
    let scale = |i: usize| {
        let c = first.measures[i].abs();
        if c.is_finite() && c > 0.0 { c } else { 1.0 }
    };
    let scales = [scale(0), scale(1)];
    let weights = weights.max(2);
    let mut stops = Vec::new();
    for k in 0..weights {
        let w = k as f64 / (weights - 1) as f64;
        let cost = move |e: &Evaluation| scalarised(ev, e, w, scales);
        stops.push(nelder_mead(ev, &cost, start, budget / weights)?);
    }
    Ok((front(ev), stops))
}

/// Indices (into [`Evaluator::evaluations`]) of the non-dominated feasible designs.
pub fn front<W: Walker<N> + Sync, const N: usize>(ev: &Evaluator<'_, W, N>) -> Vec<usize> {
    let all = ev.evaluations();
    let feasible: Vec<usize> = (0..all.len()).filter(|&i| all[i].feasible).collect();
    let points: Vec<Vec<f64>> =
        feasible.iter().map(|&i| vec![ev.cost(&all[i], 0), ev.cost(&all[i], 1)]).collect();
    non_dominated(&points).into_iter().map(|k| feasible[k]).collect()
}

#[cfg(test)]
mod tests {
    use super::non_dominated;

    #[test]
    fn the_front_keeps_only_undominated_points() {
        let pts = vec![
            vec![1.0, 5.0],
            vec![2.0, 2.0],
            vec![3.0, 3.0],
            vec![5.0, 1.0],
            vec![2.0, 2.0],
            vec![1.0, 6.0],
        ];
        // (3,3) is beaten by (2,2); (1,6) by (1,5); the second (2,2) repeats the first
        assert_eq!(non_dominated(&pts), vec![0, 1, 3]);
    }
}
