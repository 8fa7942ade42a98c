//! Pictures of gait analyses: continuation branches, brute-force bifurcation diagrams and
//! basins of attraction.

use crate::gait::{Axis, Cell, CellOutcome, Continuation, DiagramColumn};
use crate::viz::{CellMap, Figure, LineStyle, Series};

/// Short labels for bifurcations in a figure.
fn short(kind: crate::gait::BifurcationKind) -> &'static str {
    match kind {
        crate::gait::BifurcationKind::Fold => "fold",
        crate::gait::BifurcationKind::PeriodDoubling => "PD",
        crate::gait::BifurcationKind::NeimarkSacker => "NS",
    }
}

/// Consecutive runs of `(x, y, stable)` with the same stability, each run joined to the next
/// so the branch is drawn without gaps.
fn stability_runs(points: &[(f64, f64, bool)]) -> Vec<(bool, Vec<(f64, f64)>)> {
    let mut runs: Vec<(bool, Vec<(f64, f64)>)> = Vec::new();
    for &(x, y, s) in points {
        match runs.last_mut() {
            Some((st, pts)) if *st == s => pts.push((x, y)),
            Some((_, pts)) => {
                let joint = *pts.last().expect("runs are non-empty");
                runs.push((s, vec![joint, (x, y)]));
            }
            None => runs.push((s, vec![(x, y)])),
        }
    }
    runs
}

/// State variable `index` along every branch against the parameter: stable solid, unstable
/// dashed, bifurcations marked and labelled (Garcia 1998 Fig. 5; Goswami 1998 Fig. 8).
pub fn continuation_figure<const N: usize>(
    model: &str,
    param: &str,
    state_label: &str,
    section: &str,
    index: usize,
    log_x: bool,
    cont: &Continuation<N>,
) -> Figure {
    let mut fig = Figure::new(
        format!("{model}: gaits against {param}"),
        param.to_string(),
        format!("{state_label}, just after {section}"),
    )
    .size(1000, 600)
    .x_log(log_x);
    for (b, branch) in cont.branches.iter().enumerate() {
        let name = branch.gait.clone();
        let mut named_stable = false;
        let mut named_unstable = false;
        // every point of a period-k cycle: k curves of one branch
        for j in 0..branch.period_multiple {
            let pts: Vec<(f64, f64, bool)> = branch
                .points
                .iter()
                .filter_map(|p| p.orbit.get(j).map(|x| (p.value, x[index], p.stable)))
                .collect();
            for (stable, run) in stability_runs(&pts) {
                let first = if stable { &mut named_stable } else { &mut named_unstable };
                let label = if *first {
                    String::new()
                } else {
                    format!("{name}, {}", if stable { "stable" } else { "unstable" })
                };
                *first = true;
                let style = if stable { LineStyle::Solid } else { LineStyle::Dashed };
                fig = fig.with_series(Series::new(label, run).style(style).color(b));
            }
        }
    }
    // the marker on the curve, its label at the top of the plot on a line through it, so
    // labels neither sit on the curves nor on each other
    for bif in &cont.bifurcations {
        fig = fig.annotate(bif.value, bif.state[index], "", bif.branch);
        fig = fig.vline(bif.value, format!("{} {:.5}", short(bif.kind), bif.value));
    }
    fig
}

/// Largest multiplier modulus along every branch; the walker is stable below 1.
pub fn multiplier_figure<const N: usize>(
    model: &str,
    param: &str,
    log_x: bool,
    cont: &Continuation<N>,
) -> Figure {
    // a log axis: the multipliers span decades, and the region near |lambda| = 1 matters
    let mut fig = Figure::new(
        format!("{model}: largest multiplier against {param}"),
        param.to_string(),
        "max |lambda| of the branch's return map (log scale)",
    )
    .size(1000, 600)
    .x_log(log_x)
    .y_log(true);
    for (b, branch) in cont.branches.iter().enumerate() {
        let pts = branch
            .points
            .iter()
            .map(|p| (p.value, p.eigenvalues.iter().map(|z| z.norm()).fold(0.0, f64::max)))
            .collect();
        let name = match branch.period_multiple {
            1 => format!("{} (P)", branch.gait),
            k => format!("{} (P^{k})", branch.gait),
        };
        fig = fig.with_series(Series::new(name, pts).color(b));
    }
    let (lo, hi) = cont
        .branches
        .iter()
        .flat_map(|b| b.points.iter().map(|p| p.value))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| (l.min(v), h.max(v)));
    if lo.is_finite() {
        fig = fig.dashed("|lambda| = 1", vec![(lo, 1.0), (hi, 1.0)], 7);
    }
    fig
}

/// Recorded start-of-step values against the parameter, with the falls marked (Garcia 1998
/// Fig. 6; Goswami 1998 Fig. 9).
pub fn diagram_figure<const N: usize>(
    model: &str,
    param: &str,
    state_label: &str,
    section: &str,
    index: usize,
    columns: &[DiagramColumn<N>],
) -> Figure {
    // the states of the values that walked: a failed value's last states before its fall
    // would only stretch the axis
    let walking: Vec<(f64, f64)> = columns
        .iter()
        .filter(|c| c.failure.is_none())
        .flat_map(|c| c.kept.iter().map(move |x| (c.value, x[index])))
        .collect();
    let mut fig = Figure::new(
        format!("{model}: bifurcation diagram in {param}"),
        param.to_string(),
        format!("{state_label}, just after {section}"),
    )
    .markers("walking", walking, 0);
    if let Some(c) = columns.iter().find(|c| c.failure.is_some()) {
        fig = fig.vline(c.value, "walking fails");
    }
    fig
}

/// Categories of a basin's cells: the attractors, other cycles, each kind of fall, other
/// failures, and undecided cells; the axes name the state variables and the section they are
/// taken at.
pub fn basin_map<const N: usize>(
    model: &str,
    x: &Axis,
    y: &Axis,
    (names, section): ([&str; N], &str),
    attractors: &[String],
    cells: &[Cell],
    marks: Vec<(f64, f64, String)>,
) -> CellMap {
    let half = |a: &Axis| if a.cells > 1 { 0.5 * (a.hi - a.lo) / (a.cells - 1) as f64 } else { 0.5 };
    let (hx, hy) = (half(x), half(y));
    let mut map = CellMap::new(
        format!("{model}: basin of attraction"),
        format!("{} just after {section}", names[x.index]),
        format!("{} just after {section}", names[y.index]),
        (x.lo - hx, x.hi + hx),
        (y.lo - hy, y.hi + hy),
        x.cells,
        y.cells,
    );
    let mut categories: Vec<String> =
        attractors.iter().map(|a| format!("walks: {}", crate::gait::gait_label(a))).collect();
    let index_of = |label: String, categories: &mut Vec<String>| {
        categories.iter().position(|c| *c == label).unwrap_or_else(|| {
            categories.push(label);
            categories.len() - 1
        })
    };
    for (k, cell) in cells.iter().enumerate() {
        let label = match &cell.outcome {
            CellOutcome::Converged { attractor: Some(a), .. } => {
                format!("walks: {}", crate::gait::gait_label(&attractors[*a]))
            }
            CellOutcome::Converged { period, .. } => format!("walks: another period-{period} cycle"),
            CellOutcome::Fell { guard } => format!("falls: {guard}"),
            CellOutcome::Failed { reason } => {
                format!("fails: {}", reason.split(':').next().unwrap_or(reason))
            }
            CellOutcome::Undecided => "undecided".to_string(),
        };
        let c = index_of(label, &mut categories);
        map.set(k % x.cells, k / x.cells, c);
    }
    map.categories = categories;
    map.marks = marks;
    map
}
