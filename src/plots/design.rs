//! Pictures of a design search: the objective of each feasible design against the order it
//! was evaluated in, with the best so far; for two objectives, every feasible design and the
//! non-dominated ones (the Pareto front).

use crate::viz::Figure;

/// `values[k]` is the objective of evaluation `k` (`None` when infeasible); `minimise` says
/// which way is better.
pub fn search_figure(title: &str, label: &str, values: &[Option<f64>], minimise: bool) -> Figure {
    let feasible: Vec<(f64, f64)> =
        values.iter().enumerate().filter_map(|(k, v)| v.map(|v| ((k + 1) as f64, v))).collect();
    let mut best: Option<f64> = None;
    let mut path = Vec::new();
    for &(k, v) in &feasible {
        let better = best.is_none_or(|b| if minimise { v < b } else { v > b });
        if better {
            best = Some(v);
        }
        path.push((k, best.unwrap_or(v)));
    }
    Figure::new(title, "evaluation", label).markers("feasible designs", feasible, 0).line(
        "best so far",
        path,
        1,
    )
}

/// Every feasible design's two objectives, and the front (sorted along the first).
pub fn pareto_figure(title: &str, labels: (&str, &str), all: &[(f64, f64)], front: &[(f64, f64)]) -> Figure {
    let mut front = front.to_vec();
    front.sort_by(|a, b| a.0.total_cmp(&b.0));
    Figure::new(title, labels.0, labels.1)
        .markers("feasible designs", all.to_vec(), 0)
        .line("non-dominated (Pareto front)", front.clone(), 1)
        .markers("front designs", front, 1)
}
