//! The figure sets of `sweep` and `bifurcation`: one figure for each state variable worth
//! drawing against the parameter, labelled with the walker's units and its section.

use super::analysis::{continuation_figure, diagram_figure, multiplier_figure};
use crate::gait::{Continuation, DiagramColumn};
use crate::viz::Figure;
use crate::walkers::Walker;

/// The state variables a figure set draws: the angles; for a walker without angles (the
/// spring-mass models), each variable that is not the same in every one of `states`, since a
/// variable the section fixes (a runner's horizontal position at its apex, the distance it has
/// covered) is a flat line. A spread within 1e-9 of the variable's size is the round-off of
/// locating the section, not a variation.
pub fn drawn_states<const N: usize>(units: [&str; N], states: &[[f64; N]]) -> Vec<usize> {
    let angles: Vec<usize> = (0..N).filter(|&i| units[i] == "rad").collect();
    if !angles.is_empty() {
        return angles;
    }
    (0..N)
        .filter(|&i| {
            let values = states.iter().map(|x| x[i]).filter(|v| v.is_finite());
            let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| (l.min(v), h.max(v)));
            hi - lo > 1e-9 * (1.0 + lo.abs().max(hi.abs()))
        })
        .collect()
}

/// A parameter's axis label with its unit: `slope [rad]`, `spokes` for a pure number.
pub fn param_label<const N: usize, W: Walker<N>>(w: &W, param: &str) -> String {
    match w.params().specs.iter().find(|s| s.name == param).map(|s| s.unit) {
        Some(u) if !u.is_empty() && u != "1" => format!("{param} [{u}]"),
        _ => param.to_string(),
    }
}

fn state_label<const N: usize, W: Walker<N>>(w: &W, i: usize) -> String {
    format!("{} [{}]", w.state_names()[i], w.state_units()[i])
}

/// `sweep`'s figures: the branches in each drawn state variable (`branches-NAME`), then the
/// largest multiplier (`multipliers`).
pub fn sweep_figures<const N: usize, W: Walker<N>>(
    w: &W,
    param: &str,
    log_x: bool,
    cont: &Continuation<N>,
) -> Vec<(String, Figure)> {
    let label = param_label(w, param);
    let states: Vec<[f64; N]> =
        cont.branches.iter().flat_map(|b| b.points.iter().flat_map(|p| p.orbit.iter().copied())).collect();
    let mut figs: Vec<(String, Figure)> = drawn_states(w.state_units(), &states)
        .into_iter()
        .map(|i| {
            let fig = continuation_figure(w.name(), &label, &state_label(w, i), w.section(), i, log_x, cont);
            (format!("branches-{}", w.state_names()[i]), fig)
        })
        .collect();
    figs.push(("multipliers".into(), multiplier_figure(w.name(), &label, log_x, cont)));
    figs
}

/// `bifurcation`'s figures: the kept states in each drawn state variable (`diagram-NAME`).
pub fn diagram_figures<const N: usize, W: Walker<N>>(
    w: &W,
    param: &str,
    cols: &[DiagramColumn<N>],
) -> Vec<(String, Figure)> {
    let label = param_label(w, param);
    let states: Vec<[f64; N]> =
        cols.iter().filter(|c| c.failure.is_none()).flat_map(|c| c.kept.iter().copied()).collect();
    drawn_states(w.state_units(), &states)
        .into_iter()
        .map(|i| {
            let fig = diagram_figure(w.name(), &label, &state_label(w, i), w.section(), i, cols);
            (format!("diagram-{}", w.state_names()[i]), fig)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::drawn_states;

    #[test]
    fn angles_are_drawn_when_there_are_any() {
        let states = [[0.1, 0.0, 2.0], [0.2, 0.0, 2.0]];
        assert_eq!(drawn_states(["rad", "m", "m/s"], &states), vec![0]);
    }

    #[test]
    fn without_angles_the_varying_variables_are_drawn() {
        // an apex: x = 0 and s = 0 on the section, the height and speed vary
        let states = [[0.0, 1.00, 5.0, 0.0], [0.0, 1.01, 4.9, 0.0], [0.0, 0.99, 5.1, 0.0]];
        assert_eq!(drawn_states(["m", "m", "m/s", "m"], &states), vec![1, 2]);
        assert!(drawn_states(["m", "m", "m/s", "m"], &states[..1]).is_empty());
    }
}
