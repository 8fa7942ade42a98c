//! `ambler cycle MODEL`: the gaits, their eigenvalues and stability.

use super::output::num;
use super::plot::write_figures;
use super::{WalkerArgs, integrator_options};
use ambler::control::step_energy;
use ambler::gait::{
    FixedStride, Gait, find_fixed_stride_gaits, find_gaits, gait_label, spectral_radius, the_gait,
};
use ambler::hybrid::{simulate, switch_names};
use ambler::num::Options;
use ambler::plots::{angles_figure, eigenvalue_figure, phase_figure, timeline};
use ambler::viz::Figure;
use ambler::walkers::Walker;
use ambler::with_walker;
use anyhow::{Result, bail};
use serde_json::{Map, Value, json};
use std::path::Path;

/// `fixed`: `(NAME=VALUE, PARAM)` to hold a start-of-step variable and solve for a parameter.
pub fn run(args: &WalkerArgs, as_json: bool, plot: Option<&Path>, fixed: Option<(&str, &str)>) -> Result<()> {
    let walker = super::build_walker(&args.model, &args.set)?;
    let options = integrator_options(args)?;
    match fixed {
        None => with_walker!(&walker, w => report(w, options, as_json, plot)),
        Some((fix, param)) => with_walker!(&walker, w => {
            let spec = FixedStride::parse(w, fix, param)?;
            report_fixed_stride(w, options, &spec, as_json, plot)
        }),
    }
}

/// Steps drawn for each gait in the plots.
const PLOT_STEPS: usize = 4;

/// The multipliers of every gait, and each gait's angles and phase portrait over a few steps.
pub fn gait_figures<const N: usize, W: Walker<N>>(
    w: &W,
    options: Options,
    gaits: &[Gait<N>],
) -> Vec<(String, Figure)> {
    let mut figs = vec![("eigenvalues".to_string(), eigenvalue_figure(w.name(), gaits))];
    for g in gaits {
        let dt = g.period / 200.0;
        let traj = simulate(w, options, &g.fixed_point.state, PLOT_STEPS, w.step_time_limit(), Some(dt));
        let tl = timeline(w, &traj);
        let mut angles = angles_figure(w, &tl);
        let what = if w.state_units()[0] == "rad" { "angles" } else { "positions" };
        angles.title = format!("{}: {}, {what} over {PLOT_STEPS} steps", w.name(), gait_label(&g.name));
        let mut phase = phase_figure(w, &tl);
        phase.title = format!("{}: {}, phase portrait", w.name(), gait_label(&g.name));
        figs.push((format!("{}-angles", g.name), angles));
        figs.push((format!("{}-phase", g.name), phase));
    }
    figs
}

fn named<const N: usize>(names: [&str; N], x: &[f64; N]) -> Value {
    let mut m = Map::new();
    for (n, v) in names.iter().zip(x) {
        m.insert(n.to_string(), json!(v));
    }
    Value::Object(m)
}

/// The JSON object of a walker's parameters.
pub fn parameters_json<const N: usize, W: Walker<N>>(w: &W) -> Value {
    let mut m = Map::new();
    for (n, v) in w.params().pairs() {
        m.insert(n.to_string(), json!(v));
    }
    Value::Object(m)
}

/// One gait as JSON, the state in the walker's own variables and units.
pub fn gait_json<const N: usize, W: Walker<N>>(w: &W, g: &Gait<N>) -> Value {
    let fp = &g.fixed_point;
    json!({
        "name": g.name,
        "state": named(w.state_names(), &fp.state),
        "pre_impact_state": named(w.state_names(), &fp.stride.pre),
        "period": g.period,
        "step_length": g.step_length,
        "speed": g.speed,
        "collision_loss": g.collision_loss,
        "switch_loss": g.switch_loss,
        "cost_of_transport": g.cost_of_transport,
        "eigenvalues": g.modes.iter().map(|m| [m.value.re, m.value.im]).collect::<Vec<_>>(),
        "eigenvalue_moduli": g.modes.iter().map(|m| m.value.norm()).collect::<Vec<_>>(),
        "eigenvectors": g.modes.iter()
            .map(|m| m.vector.iter().map(|c| [c.re, c.im]).collect::<Vec<_>>())
            .collect::<Vec<_>>(),
        "mode_names": eigen_names(w, g),
        "spectral_radius": spectral_radius(&g.modes),
        "energy": step_energy(w, &fp.state, &fp.stride),
        "stable": g.stable,
        "impact": named_values(&w.impact_columns(), &w.impact_values(w.mode_names().len() - 1, &fp.stride.pre)),
        "impact_admissible": w.impact_admissible(&fp.stride.pre),
        "newton_iterations": fp.iterations,
        "residual": fp.residual,
    })
}

fn report<const N: usize, W: Walker<N>>(
    w: &W,
    options: Options,
    as_json: bool,
    plot: Option<&Path>,
) -> Result<()> {
    let search = find_gaits(w, options);
    let written = match plot {
        Some(target) if !search.gaits.is_empty() => {
            write_figures(target, &gait_figures(w, options, &search.gaits))?
        }
        Some(target) => bail!("no gait found, so nothing to plot in {}", target.display()),
        None => Vec::new(),
    };
    let u = w.units();
    let no_gait = search.gaits.is_empty().then(|| no_gait_reason(w, &search.failures));
    if as_json {
        let mut out = json!({
            "model": w.name(),
            "parameters": parameters_json(w),
            "units": {"length": u.length, "time": u.time, "mass": u.mass, "energy": u.energy},
            "state_units": named_str(w.state_names(), w.state_units()),
            "integrator": {"method": options.method.name(), "rtol": options.rtol, "atol": options.atol, "dt": options.dt},
            "gaits": search.gaits.iter().map(|g| gait_json(w, g)).collect::<Vec<_>>(),
        });
        if let Some(reason) = &no_gait {
            out["message"] = json!(reason);
        }
        outln!("{}", super::output::json_text(&out)?);
        return Ok(());
    }
    for p in &written {
        outln!("plot: {}", p.display());
    }
    outln!("{} ({})", w.name(), params_line(w));
    if let Some(reason) = no_gait {
        outln!("no gait found: {reason}");
        return Ok(());
    }
    for g in &search.gaits {
        print_gait(w, g, None);
    }
    Ok(())
}

/// One gait's summary: start state, period, losses, multipliers; `solved` names the parameter
/// solved for at a fixed stride and its value.
fn print_gait<const N: usize, W: Walker<N>>(w: &W, g: &Gait<N>, solved: Option<(&str, f64)>) {
    let names = w.state_names();
    let units = w.state_units();
    let u = w.units();
    outln!();
    let title = if g.name == ambler::gait::ONLY_GAIT { the_gait(&g.name) } else { gait_label(&g.name) };
    outln!("{title}: {}", if g.stable { "stable" } else { "unstable" });
    if let Some((param, value)) = solved {
        let unit = w.params().specs.iter().find(|s| s.name == param).map_or("", |s| s.unit);
        outln!("  {:<16} {:>18}  {} (solved)", param, num(value), unit);
    }
    outln!("  start of step (just after {}):", w.section());
    for i in 0..N {
        outln!("    {:<14} {:>18}  {}", names[i], num(g.fixed_point.state[i]), units[i]);
    }
    outln!("  step period      {:>18}  {}", num(g.period), u.time);
    outln!("  step length      {:>18}  {}", num(g.step_length), u.length);
    outln!("  speed            {:>18}  {}/{}", num(g.speed), u.length, u.time);
    outln!("  collision loss   {:>18}  {} per step ({})", num(g.collision_loss), u.energy, w.section());
    if g.switch_loss != 0.0 {
        outln!(
            "  impact loss      {:>18}  {} per step ({})",
            num(g.switch_loss),
            u.energy,
            switch_names(w).join(", ")
        );
    }
    outln!("  cost of transport{:>18}  (energy / weight / distance)", num(g.cost_of_transport));
    let e = step_energy(w, &g.fixed_point.state, &g.fixed_point.stride);
    if e.swing_work != 0.0 || e.impulse_work != 0.0 {
        outln!(
            "  actuator work    {:>18}  {} per step (in swing {}, impulses {})",
            num(e.swing_work + e.impulse_work),
            u.energy,
            num(e.swing_work),
            num(e.impulse_work)
        );
        outln!(
            "  gravity work     {:>18}  {} per step; work in - impact losses = {:.3e}",
            num(e.gravity_work),
            u.energy,
            e.gravity_work + e.swing_work + e.impulse_work - e.collision_loss - e.switch_loss
        );
        outln!("  actuator cost of transport {:>8}", num(e.actuator_cost_of_transport));
    }
    impact_lines(w, &g.fixed_point.stride.pre);
    outln!("  eigenvalues (|lambda|):");
    let names = eigen_names(w, g);
    for (i, m) in g.modes.iter().enumerate() {
        outln!(
            "    {:>15} {:+.10}i   ({:.10}){}",
            num(without_round_off(m.value.re)),
            m.value.im,
            m.value.norm(),
            names.get(i).map(|n| format!("  {n}")).unwrap_or_default()
        );
    }
}

/// A multiplier's real part as printed: below 1e-12 in size it is round-off of a multiplier
/// that is zero in exact arithmetic (the section's own direction, a state the reset forgets),
/// and printed as 0 so that the digits do not change with the order of floating-point
/// operations. `--json` keeps the computed value.
fn without_round_off(v: f64) -> f64 {
    if v.abs() < 1e-12 { 0.0 } else { v }
}

/// `cycle --fix NAME=VALUE --solve PARAM`: the gaits with a start-of-step variable held and a
/// parameter solved for, each printed with the walker at its solved value.
fn report_fixed_stride<const N: usize, W: Walker<N>>(
    w: &W,
    options: Options,
    spec: &FixedStride,
    as_json: bool,
    plot: Option<&Path>,
) -> Result<()> {
    let search = find_fixed_stride_gaits(w, options, spec);
    let mut solved = Vec::new();
    for g in &search.gaits {
        solved.push(w.with_param(&spec.param, g.value)?);
    }
    let written = match plot {
        Some(target) if !search.gaits.is_empty() => {
            let mut figs = Vec::new();
            for (g, wg) in search.gaits.iter().zip(&solved) {
                for (name, fig) in gait_figures(wg, options, std::slice::from_ref(&g.gait)) {
                    let name =
                        if name == "eigenvalues" { format!("{}-eigenvalues", g.gait.name) } else { name };
                    figs.push((name, fig));
                }
            }
            write_figures(target, &figs)?
        }
        Some(target) => bail!("no gait found, so nothing to plot in {}", target.display()),
        None => Vec::new(),
    };
    let held = w.state_names()[spec.variable];
    let held_unit = w.state_units()[spec.variable];
    let no_gait = search.gaits.is_empty().then(|| {
        format!(
            "Newton's method on the state and {} with {held} = {} held converged from none of the walker's guesses{}",
            spec.param,
            spec.value,
            search.failures.first().map(|f| format!("; from the first guess: {f}")).unwrap_or_default()
        )
    });
    if as_json {
        let u = w.units();
        let gaits: Vec<Value> = search
            .gaits
            .iter()
            .zip(&solved)
            .map(|(g, wg)| {
                let mut j = gait_json(wg, &g.gait);
                j["solved"] = json!({ spec.param.as_str(): g.value });
                j["parameters"] = parameters_json(wg);
                j
            })
            .collect();
        let mut out = json!({
            "model": w.name(),
            "parameters": parameters_json(w),
            "held": { held: spec.value },
            "solved_for": spec.param,
            "units": {"length": u.length, "time": u.time, "mass": u.mass, "energy": u.energy},
            "state_units": named_str(w.state_names(), w.state_units()),
            "integrator": {"method": options.method.name(), "rtol": options.rtol, "atol": options.atol, "dt": options.dt},
            "gaits": gaits,
        });
        if let Some(reason) = &no_gait {
            out["message"] = json!(reason);
        }
        outln!("{}", super::output::json_text(&out)?);
        return Ok(());
    }
    for p in &written {
        outln!("plot: {}", p.display());
    }
    outln!("{} ({})", w.name(), params_line(w));
    outln!("held: {held} = {} {held_unit}; solved for: {}", spec.value, spec.param);
    if let Some(reason) = no_gait {
        outln!("no gait found: {reason}");
        return Ok(());
    }
    for (g, wg) in search.gaits.iter().zip(&solved) {
        print_gait(wg, &g.gait, Some((spec.param.as_str(), g.value)));
    }
    Ok(())
}

fn named_values(names: &[String], values: &[f64]) -> Value {
    Value::Object(names.iter().zip(values).map(|(n, v)| (n.clone(), json!(v))).collect())
}

/// The walker's heel-strike quantities at a gait (validity margins), and a warning when its
/// impulses are not physical.
fn impact_lines<const N: usize, W: Walker<N>>(w: &W, pre: &[f64; N]) {
    let values = w.impact_values(w.mode_names().len() - 1, pre);
    for (c, v) in w.impact_columns().iter().zip(values) {
        outln!("  {c:<40} {:>14}", num(v));
    }
    if w.impact_admissible(pre) == Some(false) {
        outln!(
            "  warning: this gait's impulses are not physical (McGeer 1991 Sec. 4): the heel strike would have to pull the leading leg, or the push-off pull the trailing foot down"
        );
    }
}

fn named_str<const N: usize>(names: [&str; N], units: [&str; N]) -> Value {
    let mut m = Map::new();
    for (n, u) in names.iter().zip(units) {
        m.insert(n.to_string(), json!(u));
    }
    Value::Object(m)
}

fn params_line<const N: usize, W: Walker<N>>(w: &W) -> String {
    w.params()
        .specs
        .iter()
        .zip(&w.params().values)
        .map(
            |(s, v)| {
                if s.unit == "1" {
                    format!("{} = {v}", s.name)
                } else {
                    format!("{} = {v} {}", s.name, s.unit)
                }
            },
        )
        .collect::<Vec<_>>()
        .join(", ")
}

/// Why no gait exists, from the slope and from how the guesses failed.
fn no_gait_reason<const N: usize, W: Walker<N>>(w: &W, failures: &[String]) -> String {
    let mut why = String::new();
    // powered: its actuators do work between two different states
    let powered = w.gait_seeds().first().is_some_and(|x| {
        let y: [f64; N] = std::array::from_fn(|i| x[i] * 1.1 + 0.01);
        w.impulse_work(x) != 0.0 || w.swing_work(x, &y) != 0.0 || w.actuator_power(0, x).is_some()
    });
    if w.slope() <= 0.0 && !powered && !w.conservative() {
        why.push_str(&format!(
            "the slope {} rad is not downhill, and a passive walker loses energy at every heel strike with none to replace it",
            w.slope()
        ));
    } else {
        why.push_str("Newton's method converged to no walking gait from any of the walker's guesses");
    }
    if let Some(f) = failures.first() {
        why.push_str(&format!("; from the first guess: {f}"));
    }
    why
}

/// The walker's names for a gait's eigenvalues (empty if it names none).
fn eigen_names<const N: usize, W: Walker<N>>(w: &W, g: &Gait<N>) -> Vec<String> {
    let modes: Vec<_> = g.modes.iter().map(|m| (m.value, m.vector.as_slice())).collect();
    w.eigen_names(&modes)
}
