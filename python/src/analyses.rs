//! The analyses of a walker, each the library call the `ambler` command makes, with the
//! command's input checks and its messages; the GIL is released while they compute.

use crate::Walker;
use crate::convert::{complex, complex_rows, matrix, vector};
use crate::errors::{computation, from_ambler, parameter};
use ambler::gait::{
    Axis, BasinSpec, Cell, CellOutcome, ContinuationOptions, DiagramColumn, DiagramOptions, Gait, Scale,
    basin as basin_cells_of, bifurcation_diagram, classify, continue_gaits, diagram_part, find_gaits,
    gait_attractors, spectral_radius,
};
use ambler::gait::{StrideMap, collision_loss};
use ambler::hybrid::{simulate as walk, switch_loss};
use ambler::num::Options;
use ambler::plots::{
    angles_figure, basin_map, diagram_figures, eigenvalue_figure, phase_figure, sweep_figures, timeline,
    walker_animation,
};
use ambler::walkers::Walker as W;
use ambler::with_walker;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// Steps drawn for each gait in the cycle figures (as `ambler cycle --plot`).
const PLOT_STEPS: usize = 4;

// ---------------------------------------------------------------- cycle

pub fn cycle<'py>(py: Python<'py>, me: &Walker, figures: bool) -> PyResult<Bound<'py, PyDict>> {
    with_walker!(&me.walker, w => cycle_of(py, w, me.options, figures))
}

fn cycle_of<'py, const N: usize, M: W<N> + Sync>(
    py: Python<'py>,
    w: &M,
    options: Options,
    figures: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let (search, figs) = py.detach(|| {
        let search = find_gaits(w, options);
        let figs = figures.then(|| cycle_figures(w, options, &search.gaits));
        (search, figs)
    });
    let out = PyDict::new(py);
    let gaits = PyList::empty(py);
    for (i, g) in search.gaits.iter().enumerate() {
        let d = gait_dict(py, w, g)?;
        if let Some((_, per_gait)) = &figs {
            d.set_item("angles_svg", &per_gait[i].0)?;
            d.set_item("phase_svg", &per_gait[i].1)?;
        }
        gaits.append(d)?;
    }
    out.set_item("gaits", gaits)?;
    out.set_item("failures", search.failures.clone())?;
    if let Some((eig, _)) = figs {
        out.set_item("eigenvalues_svg", eig)?;
    }
    Ok(out)
}

/// The multipliers of every gait, and each gait's angles and phase portrait over a few steps
/// (the figures of `ambler cycle --plot`).
fn cycle_figures<const N: usize, M: W<N>>(
    w: &M,
    options: Options,
    gaits: &[Gait<N>],
) -> (String, Vec<(String, String)>) {
    let eig = eigenvalue_figure(w.name(), gaits).to_svg();
    let per = gaits
        .iter()
        .map(|g| {
            let dt = g.period / 200.0;
            let traj = walk(w, options, &g.fixed_point.state, PLOT_STEPS, w.step_time_limit(), Some(dt));
            let tl = timeline(w, &traj);
            let label = ambler::gait::gait_label(&g.name);
            let mut angles = angles_figure(w, &tl);
            let what = if w.state_units()[0] == "rad" { "angles" } else { "positions" };
            angles.title = format!("{}: {label}, {what} over {PLOT_STEPS} steps", w.name());
            let mut phase = phase_figure(w, &tl);
            phase.title = format!("{}: {label}, phase portrait", w.name());
            (angles.to_svg(), phase.to_svg())
        })
        .collect();
    (eig, per)
}

fn gait_dict<'py, const N: usize, M: W<N>>(
    py: Python<'py>,
    w: &M,
    g: &Gait<N>,
) -> PyResult<Bound<'py, PyDict>> {
    let fp = &g.fixed_point;
    let d = PyDict::new(py);
    d.set_item("name", &g.name)?;
    d.set_item("state", vector(py, &fp.state))?;
    d.set_item("pre_impact_state", vector(py, &fp.stride.pre))?;
    d.set_item("period", g.period)?;
    d.set_item("step_length", g.step_length)?;
    d.set_item("speed", g.speed)?;
    d.set_item("collision_loss", g.collision_loss)?;
    d.set_item("switch_loss", g.switch_loss)?;
    d.set_item("cost_of_transport", g.cost_of_transport)?;
    let values: Vec<_> = g.modes.iter().map(|m| m.value).collect();
    d.set_item("multipliers", complex(py, &values))?;
    let vectors: Vec<_> = g.modes.iter().map(|m| m.vector.clone()).collect();
    d.set_item("eigenvectors", complex_rows(py, &vectors)?)?;
    let modes: Vec<_> = g.modes.iter().map(|m| (m.value, m.vector.as_slice())).collect();
    d.set_item("mode_names", w.eigen_names(&modes))?;
    d.set_item("spectral_radius", spectral_radius(&g.modes))?;
    d.set_item("stable", g.stable)?;
    d.set_item("jacobian", matrix(py, &fp.jacobian))?;
    d.set_item("newton_iterations", fp.iterations)?;
    d.set_item("residual", fp.residual)?;
    Ok(d)
}

// ---------------------------------------------------------------- simulate

/// Parse `NAME=VALUE,...` against the walker's state names (as `--from` and `--perturb`).
fn parse_state<const N: usize, M: W<N>>(w: &M, text: &str, all: bool) -> PyResult<[Option<f64>; N]> {
    let names = w.state_names();
    let mut x = [None; N];
    for part in text.split(',').filter(|p| !p.trim().is_empty()) {
        let Some((k, v)) = part.split_once('=') else {
            return Err(parameter(format!(
                "'{part}' is not NAME=VALUE; the state variables of {} are: {}",
                w.name(),
                names.join(", ")
            )));
        };
        let Some(i) = names.iter().position(|n| *n == k.trim()) else {
            return Err(parameter(format!(
                "{} has no state variable '{}'; its state is: {}",
                w.name(),
                k.trim(),
                names.join(", ")
            )));
        };
        let val = v.trim().parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| {
            parameter(format!("state variable '{}': '{}' is not a finite number", k.trim(), v.trim()))
        })?;
        x[i] = Some(val);
    }
    if all {
        let missing: Vec<&str> = (0..N).filter(|&i| x[i].is_none()).map(|i| names[i]).collect();
        if !missing.is_empty() {
            return Err(parameter(format!(
                "the start state must give every state variable; missing: {}",
                missing.join(", ")
            )));
        }
    }
    Ok(x)
}

/// The stable gait, or the first (the command line's `--from cycle`), or the one named.
fn pick_gait<'g, const N: usize>(gaits: &'g [Gait<N>], name: Option<&str>) -> PyResult<&'g Gait<N>> {
    match name {
        Some(n) => gaits.iter().find(|g| g.name == n).ok_or_else(|| {
            let known: Vec<&str> = gaits.iter().map(|g| g.name.as_str()).collect();
            parameter(format!("no gait named '{n}'; the gaits found are: {}", known.join(", ")))
        }),
        None => Ok(gaits.iter().find(|g| g.stable).unwrap_or(&gaits[0])),
    }
}

/// The start state of a walk: `cycle`, `cycle:NAME` or `NAME=VALUE,...`, plus `perturb`.
fn start_state<const N: usize, M: W<N> + Sync>(
    py: Python<'_>,
    w: &M,
    options: Options,
    from: &str,
    perturb: Option<&str>,
) -> PyResult<([f64; N], String)> {
    let (mut x0, origin) = if from == "cycle" || from.starts_with("cycle:") {
        let search = py.detach(|| find_gaits(w, options));
        if search.gaits.is_empty() {
            return Err(computation(format!(
                "no gait found for {} to start from{}; give a start state",
                w.name(),
                search.failures.first().map(|f| format!(" ({f})")).unwrap_or_default()
            )));
        }
        let g = pick_gait(&search.gaits, from.strip_prefix("cycle:"))?;
        (g.fixed_point.state, ambler::gait::the_gait(&g.name))
    } else {
        let x = parse_state(w, from, true)?;
        (std::array::from_fn(|i| x[i].unwrap_or(0.0)), "the given state".into())
    };
    if let Some(p) = perturb {
        let d = parse_state(w, p, false)?;
        for i in 0..N {
            x0[i] += d[i].unwrap_or(0.0);
        }
    }
    Ok((x0, origin))
}

/// Most samples in one step and most steps, as the command line.
const MAX_SAMPLES_PER_STEP: f64 = 100_000.0;
const MAX_STEPS: usize = 10_000_000;
/// Most steps drawn or animated (every sample is kept for the figures).
const MAX_FIGURE_STEPS: usize = 1000;

pub fn simulate<'py>(
    py: Python<'py>,
    me: &Walker,
    steps: usize,
    start: &str,
    perturb: Option<&str>,
    sample_dt: f64,
    figures: bool,
) -> PyResult<Bound<'py, PyDict>> {
    if steps == 0 || steps > MAX_STEPS {
        return Err(parameter(format!("steps {steps} is outside its valid range [1, {MAX_STEPS}]")));
    }
    if !(sample_dt.is_finite() && sample_dt > 0.0) {
        return Err(parameter(format!(
            "sample_dt {} must be a positive number",
            ambler::io::shortest(sample_dt)
        )));
    }
    with_walker!(&me.walker, w => simulate_of(py, w, me.options, steps, (start, perturb), sample_dt, figures))
}

fn simulate_of<'py, const N: usize, M: W<N> + Sync>(
    py: Python<'py>,
    w: &M,
    options: Options,
    steps: usize,
    (from, perturb): (&str, Option<&str>),
    sample_dt: f64,
    figures: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let limit = w.step_time_limit();
    if limit / sample_dt > MAX_SAMPLES_PER_STEP {
        return Err(parameter(format!(
            "sample_dt {} could give {} samples in one step (a step may last up to {} {} here); at most {MAX_SAMPLES_PER_STEP}",
            ambler::io::shortest(sample_dt),
            ambler::io::shortest((limit / sample_dt).ceil()),
            ambler::io::shortest(limit),
            w.units().time,
        )));
    }
    let (x0, origin) = start_state(py, w, options, from, perturb)?;
    let (traj, figs) = py.detach(|| {
        let traj = walk(w, options, &x0, steps, limit, Some(sample_dt));
        let figs = (figures && steps <= MAX_FIGURE_STEPS).then(|| {
            let tl = timeline(w, &traj);
            let fps = (1.0 / sample_dt).clamp(1.0, 120.0);
            (
                angles_figure(w, &tl).to_svg(),
                phase_figure(w, &tl).to_svg(),
                ambler::viz::html::to_html(&walker_animation(w, &tl, fps)),
            )
        });
        (traj, figs)
    });
    // the per-step and per-sample columns of `ambler simulate --out --samples`: energies are
    // measured from the first stance foot, which each step moves `step_length sin(slope)` down
    let mut datum = 0.0;
    let mut t0 = 0.0;
    let (mut st_start, mut st_dur, mut st_energy, mut st_coll, mut st_switch, mut st_len) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut st_pre = Vec::new();
    let mut st_impact: Vec<Vec<f64>> = Vec::new();
    let (mut sa_step, mut sa_t, mut sa_time, mut sa_mode, mut sa_x, mut sa_e) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut sa_extra: Vec<Vec<f64>> = Vec::new();
    let mut samples = traj.samples.iter().peekable();
    for index in 0..=traj.steps.len() {
        while let Some((_, s)) = samples.next_if(|(k, _)| *k == index) {
            sa_step.push(index);
            sa_t.push(s.time);
            sa_time.push(t0 + s.time);
            sa_mode.push(s.mode);
            sa_x.push(s.state);
            sa_e.push(w.energy(s.mode, &s.state) + w.weight() * datum);
            sa_extra.push(w.sample_values(s.mode, &s.state));
        }
        let Some(r) = traj.steps.get(index) else { break };
        st_start.push(r.start);
        st_pre.push(r.pre_impact);
        st_dur.push(r.duration);
        st_energy.push(r.energy_start + w.weight() * datum);
        st_coll.push(collision_loss(w, r.end_mode, &r.pre_impact, &r.post_impact));
        st_switch.push(switch_loss(&r.events));
        st_len.push(w.step_length(&r.pre_impact));
        st_impact.push(w.impact_values(r.end_mode, &r.pre_impact));
        datum -= w.step_length(&r.pre_impact) * w.slope().sin();
        t0 += r.duration;
    }
    let out = PyDict::new(py);
    out.set_item("origin", origin)?;
    out.set_item("start", vector(py, &x0))?;
    out.set_item("outcome", traj.outcome.to_string())?;
    out.set_item("completed", traj.outcome.is_completed())?;
    out.set_item("final_state", vector(py, &traj.final_state))?;
    let st = PyDict::new(py);
    st.set_item("step", (0..traj.steps.len()).collect::<Vec<_>>())?;
    st.set_item("start", matrix(py, &st_start))?;
    st.set_item("pre_impact", matrix(py, &st_pre))?;
    st.set_item("step_time", vector(py, &st_dur))?;
    st.set_item("energy", vector(py, &st_energy))?;
    st.set_item("collision_loss", vector(py, &st_coll))?;
    st.set_item("switch_loss", vector(py, &st_switch))?;
    st.set_item("step_length", vector(py, &st_len))?;
    st.set_item("impact_columns", w.impact_columns())?;
    st.set_item("impact", st_impact)?;
    out.set_item("steps", st)?;
    let sa = PyDict::new(py);
    sa.set_item("step", sa_step)?;
    sa.set_item("time_in_step", vector(py, &sa_t))?;
    sa.set_item("time", vector(py, &sa_time))?;
    sa.set_item("mode", sa_mode)?;
    sa.set_item("mode_names", w.mode_names().to_vec())?;
    sa.set_item("state", matrix(py, &sa_x))?;
    sa.set_item("energy", vector(py, &sa_e))?;
    sa.set_item("extra_columns", w.sample_columns())?;
    sa.set_item("extra", sa_extra)?;
    out.set_item("samples", sa)?;
    if let Some((angles, phase, html)) = figs {
        out.set_item("angles_svg", angles)?;
        out.set_item("phase_svg", phase)?;
        out.set_item("animation_html", html)?;
    }
    Ok(out)
}

// ---------------------------------------------------------------- sweep, bifurcation

/// The parameter `param` of `w` and the values `from`, `to` checked against its range
/// (`ambler sweep --param --from --to`).
fn parse_range<const N: usize, M: W<N>>(
    w: &M,
    param: &str,
    (from, to): (&str, &str),
    log: bool,
) -> PyResult<(f64, f64)> {
    let Some(spec) = w.params().specs.iter().find(|s| s.name == param) else {
        let valid: Vec<&str> = w.params().specs.iter().map(|s| s.name).collect();
        return Err(parameter(format!(
            "model '{}' has no parameter '{param}'; its parameters are: {}",
            w.name(),
            valid.join(", ")
        )));
    };
    let a = spec.parse(from).map_err(from_ambler)?;
    let b = spec.parse(to).map_err(from_ambler)?;
    if a == b {
        return Err(parameter(format!("from and to are both {a}: the range of '{param}' must not be empty")));
    }
    if log && (a <= 0.0 || b <= 0.0) {
        return Err(parameter(format!("log needs positive values; got from {a} to {b} for '{param}'")));
    }
    Ok((a, b))
}

pub fn sweep<'py>(
    py: Python<'py>,
    me: &Walker,
    param: &str,
    range: (&str, &str),
    log: bool,
    max_period: usize,
    figures: bool,
) -> PyResult<Bound<'py, PyDict>> {
    if !max_period.is_power_of_two() || max_period > 64 {
        return Err(parameter(format!("max_period {max_period} must be a power of two in [1, 64]")));
    }
    with_walker!(&me.walker, w => sweep_of(py, w, me.options, param, range, log, max_period, figures))
}

#[allow(clippy::too_many_arguments)]
fn sweep_of<'py, const N: usize, M: W<N> + Sync>(
    py: Python<'py>,
    w: &M,
    options: Options,
    param: &str,
    range: (&str, &str),
    log: bool,
    max_period: usize,
    figures: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let (from, to) = parse_range(w, param, range, log)?;
    let scale = if log { Scale::Log } else { Scale::Linear };
    let mut opts = ContinuationOptions::new(param, from, to, scale, options);
    opts.max_period = max_period;
    let (c, figs) = py.detach(|| {
        let c = continue_gaits(w, &opts);
        let figs = match (&c, figures) {
            (Ok(c), true) => {
                sweep_figures(w, param, log, c).into_iter().map(|(n, f)| (n, f.to_svg())).collect()
            }
            _ => Vec::new(),
        };
        (c, figs)
    });
    let c = c.map_err(from_ambler)?;
    let out = PyDict::new(py);
    out.set_item("param", param)?;
    out.set_item("from", from)?;
    out.set_item("to", to)?;
    let branches = PyList::empty(py);
    for b in &c.branches {
        let d = PyDict::new(py);
        d.set_item("gait", &b.gait)?;
        d.set_item("period_multiple", b.period_multiple)?;
        d.set_item("parent", b.parent)?;
        d.set_item("end", b.end.to_string())?;
        let values: Vec<f64> = b.points.iter().map(|p| p.value).collect();
        let states: Vec<[f64; N]> = b.points.iter().map(|p| p.state).collect();
        let periods: Vec<f64> = b.points.iter().map(|p| p.period).collect();
        d.set_item("values", vector(py, &values))?;
        d.set_item("states", matrix(py, &states))?;
        d.set_item("periods", vector(py, &periods))?;
        d.set_item("stable", b.points.iter().map(|p| p.stable).collect::<Vec<_>>())?;
        let eig = PyList::empty(py);
        let orbits = PyList::empty(py);
        for p in &b.points {
            eig.append(complex(py, &p.eigenvalues))?;
            orbits.append(matrix(py, &p.orbit))?;
        }
        d.set_item("eigenvalues", eig)?;
        d.set_item("orbits", orbits)?;
        branches.append(d)?;
    }
    out.set_item("branches", branches)?;
    let bifs = PyList::empty(py);
    for b in &c.bifurcations {
        let d = PyDict::new(py);
        d.set_item("kind", b.kind.name())?;
        d.set_item("value", b.value)?;
        d.set_item("branch", b.branch)?;
        d.set_item("period_multiple", b.period_multiple)?;
        d.set_item("state", vector(py, &b.state))?;
        d.set_item("eigenvalues", complex(py, &b.eigenvalues))?;
        d.set_item("accuracy", b.accuracy)?;
        bifs.append(d)?;
    }
    out.set_item("bifurcations", bifs)?;
    out.set_item("notes", c.notes.clone())?;
    out.set_item("figures", figs)?;
    Ok(out)
}

/// `n` values from `a` to `b`, evenly spaced or in geometric progression (`ambler bifurcation`'s).
fn spaced(a: f64, b: f64, n: usize, log: bool) -> Vec<f64> {
    (0..n)
        .map(|i| {
            let f = i as f64 / (n - 1) as f64;
            if log { (a.ln() + f * (b.ln() - a.ln())).exp() } else { a + f * (b - a) }
        })
        .collect()
}

/// A diagram's range and sizes as the command line gives them.
pub struct DiagramArgs<'a> {
    pub param: &'a str,
    pub range: (&'a str, &'a str),
    pub log: bool,
    pub points: usize,
    pub transient: usize,
    pub keep: usize,
}

/// The gait search's part of a diagram, done once for all its parts: the gait walked from,
/// its start-of-step state, and the parameter values.
pub type DiagramPlan = (String, Vec<f64>, Vec<f64>);

/// The diagram's options and its plan (the gait search's result).
fn diagram_setup<const N: usize, M: W<N> + Sync>(
    py: Python<'_>,
    w: &M,
    options: Options,
    a: &DiagramArgs,
) -> PyResult<(DiagramOptions, DiagramPlan)> {
    let (points, transient, keep) = (a.points, a.transient, a.keep);
    if !(2..=100_000).contains(&points) {
        return Err(parameter(format!("points {points} is outside its valid range [2, 100000]")));
    }
    if !(1..=100_000).contains(&keep) {
        return Err(parameter(format!("keep {keep} is outside its valid range [1, 100000]")));
    }
    if transient > 1_000_000 {
        return Err(parameter(format!("transient {transient} is outside its valid range [0, 1000000]")));
    }
    let param = a.param;
    let (from, to) = parse_range(w, param, a.range, a.log)?;
    let w0 = w.with_param(param, from).map_err(from_ambler)?;
    let search = py.detach(|| find_gaits(&w0, options));
    let Some(gait) = search.gaits.iter().find(|g| g.stable).or(search.gaits.first()) else {
        return Err(computation(format!(
            "no gait of {} at {param} = {from} to start walking from{}",
            w.name(),
            search.failures.first().map(|f| format!(" ({f})")).unwrap_or_default()
        )));
    };
    let opts = DiagramOptions {
        param: param.into(),
        values: spaced(from, to, points, a.log),
        transient,
        keep,
        integrator: options,
    };
    let plan = (gait.name.clone(), gait.fixed_point.state.to_vec(), opts.values.clone());
    Ok((opts, plan))
}

pub fn bifurcation_plan(py: Python<'_>, me: &Walker, a: &DiagramArgs) -> PyResult<DiagramPlan> {
    with_walker!(&me.walker, w => Ok(diagram_setup(py, w, me.options, a)?.1))
}

/// A diagram's column as JSON: value, kept states, failure, period.
fn column_json<const N: usize>(c: &DiagramColumn<N>) -> serde_json::Value {
    serde_json::json!({
        "value": c.value,
        "kept": c.kept.iter().map(|x| x.to_vec()).collect::<Vec<_>>(),
        "failure": c.failure,
        "period": c.period,
    })
}

/// A column back from [`column_json`].
fn column_from_json<const N: usize>(v: &serde_json::Value) -> Result<DiagramColumn<N>, String> {
    let value = v["value"].as_f64().ok_or("no value")?;
    let kept = v["kept"]
        .as_array()
        .ok_or("no kept states")?
        .iter()
        .map(|x| {
            let x: Vec<f64> = serde_json::from_value(x.clone()).map_err(|e| e.to_string())?;
            <[f64; N]>::try_from(x.as_slice())
                .map_err(|_| format!("a kept state has {} values, not {N}", x.len()))
        })
        .collect::<Result<Vec<_>, String>>()?;
    let failure = serde_json::from_value(v["failure"].clone()).map_err(|e| e.to_string())?;
    let period = serde_json::from_value(v["period"].clone()).map_err(|e| e.to_string())?;
    Ok(DiagramColumn { value, kept, failure, period })
}

/// The columns of `values` (consecutive values of the diagram) walked from `start`, as JSON
/// text `{"columns": [...], "attractor": [...]}`: the attractor is the state the next part
/// starts from.
pub fn bifurcation_part(
    py: Python<'_>,
    me: &Walker,
    param: &str,
    (transient, keep): (usize, usize),
    values: Vec<f64>,
    start: Vec<f64>,
) -> PyResult<String> {
    with_walker!(&me.walker, w => {
        let start = start.as_slice().try_into().map_err(|_| {
            parameter(format!("a diagram part's start has {} values; the walker has {}", start.len(), w.state_names().len()))
        })?;
        let opts = DiagramOptions { param: param.into(), values: Vec::new(), transient, keep, integrator: me.options };
        let (cols, attractor) = py.detach(|| diagram_part(w, &start, &opts, &values)).map_err(from_ambler)?;
        let text = serde_json::json!({
            "columns": cols.iter().map(column_json).collect::<Vec<_>>(),
            "attractor": attractor.to_vec(),
        });
        Ok(text.to_string())
    })
}

pub fn bifurcation<'py>(
    py: Python<'py>,
    me: &Walker,
    a: &DiagramArgs,
    parts: Option<Vec<String>>,
    figures: bool,
) -> PyResult<Bound<'py, PyDict>> {
    with_walker!(&me.walker, w => {
        let (opts, (gait, start, _)) = diagram_setup(py, w, me.options, a)?;
        let start = start.as_slice().try_into().expect("the gait's state has the walker's size");
        let cols = match parts {
            None => py.detach(|| bifurcation_diagram(w, &start, &opts)).map_err(from_ambler)?,
            Some(texts) => {
                let mut cols = Vec::with_capacity(opts.values.len());
                for (k, t) in texts.iter().enumerate() {
                    let bad = |e: String| parameter(format!("part {k} is not a part of a bifurcation diagram: {e}"));
                    let v: serde_json::Value = serde_json::from_str(t).map_err(|e| bad(e.to_string()))?;
                    for c in v["columns"].as_array().ok_or_else(|| bad("no columns".into()))? {
                        cols.push(column_from_json(c).map_err(bad)?);
                    }
                }
                let values: Vec<f64> = cols.iter().map(|c| c.value).collect();
                if values != opts.values {
                    return Err(parameter(format!(
                        "the parts hold {} values; the diagram has {} (or they are not its values in order)",
                        values.len(),
                        opts.values.len()
                    )));
                }
                cols
            }
        };
        let figs: Vec<(String, String)> = if figures {
            py.detach(|| diagram_figures(w, a.param, &cols).into_iter().map(|(n, f)| (n, f.to_svg())).collect())
        } else {
            Vec::new()
        };
        let out = PyDict::new(py);
        out.set_item("param", a.param)?;
        out.set_item("gait", &gait)?;
        out.set_item("values", vector(py, &opts.values))?;
        let kept = PyList::empty(py);
        for c in &cols {
            kept.append(matrix(py, &c.kept))?;
        }
        out.set_item("kept", kept)?;
        out.set_item("periods", cols.iter().map(|c| c.period).collect::<Vec<_>>())?;
        out.set_item("failures", cols.iter().map(|c| c.failure.as_ref().map(|f| f.to_string())).collect::<Vec<_>>())?;
        out.set_item("figures", figs)?;
        Ok(out)
    })
}

// ---------------------------------------------------------------- basin

/// A basin's slice as the command line gives it: `NAME:LO:HI` axes, `(nx, ny)` cells, the
/// most steps, and the other state variables `NAME=VALUE,...`.
pub struct BasinArgs<'a> {
    pub x: &'a str,
    pub y: &'a str,
    pub grid: (usize, usize),
    pub steps: usize,
    pub at: Option<&'a str>,
}

/// Most cells along one axis and in all (the command line's limits).
const MAX_AXIS_CELLS: usize = 10_000;
const MAX_CELLS: usize = 4_000_000;

fn parse_axis<const N: usize, M: W<N>>(w: &M, flag: &str, text: &str, cells: usize) -> PyResult<Axis> {
    let names = w.state_names();
    let parts: Vec<&str> = text.split(':').collect();
    let [name, lo, hi] = parts[..] else {
        return Err(parameter(format!("{flag} '{text}' is not NAME:LO:HI (for example theta:0.1:0.3)")));
    };
    let Some(index) = names.iter().position(|n| *n == name.trim()) else {
        return Err(parameter(format!(
            "{flag}: {} has no state variable '{}'; its state is: {}",
            w.name(),
            name.trim(),
            names.join(", ")
        )));
    };
    let num = |s: &str| -> PyResult<f64> {
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| parameter(format!("{flag}: '{s}' is not a finite number")))
    };
    let (lo, hi) = (num(lo)?, num(hi)?);
    if lo >= hi {
        return Err(parameter(format!("{flag}: LO = {lo} must be less than HI = {hi}")));
    }
    Ok(Axis { index, lo, hi, cells })
}

/// The basin's spec, built as `ambler basin` builds it: the other state variables from `at`
/// or the stable gait (else the first), the stable gaits as attractors; without `search`,
/// the slice checked and no base state or attractors (for [`with_plan`]).
fn basin_spec<const N: usize, M: W<N> + Sync>(
    py: Python<'_>,
    w: &M,
    options: Options,
    a: &BasinArgs,
    search: bool,
) -> PyResult<BasinSpec<N>> {
    let (nx, ny) = a.grid;
    if !(1..=MAX_AXIS_CELLS).contains(&nx) || !(1..=MAX_AXIS_CELLS).contains(&ny) {
        return Err(parameter(format!("grid {nx}x{ny}: each side must be in [1, {MAX_AXIS_CELLS}]")));
    }
    if nx * ny > MAX_CELLS {
        return Err(parameter(format!(
            "grid {nx}x{ny} is {} cells; a basin holds at most {MAX_CELLS}",
            nx * ny
        )));
    }
    if !(1..=1_000_000).contains(&a.steps) {
        return Err(parameter(format!("steps {} is outside its valid range [1, 1000000]", a.steps)));
    }
    let x = parse_axis(w, "x", a.x, nx)?;
    let y = parse_axis(w, "y", a.y, ny)?;
    if x.index == y.index {
        return Err(parameter(format!(
            "x and y are both '{}': choose two different state variables",
            w.state_names()[x.index]
        )));
    }
    if !search {
        return Ok(BasinSpec {
            x,
            y,
            base: [0.0; N],
            steps: a.steps,
            attractors: Vec::new(),
            integrator: options,
        });
    }
    let search = py.detach(|| find_gaits(w, options));
    let given = a.at.map(|t| parse_state(w, t, false)).transpose()?;
    let gait = search.gaits.iter().find(|g| g.stable).or(search.gaits.first());
    let mut base = [0.0; N];
    for (i, b) in base.iter_mut().enumerate() {
        *b = match (given.as_ref().and_then(|g| g[i]), gait) {
            (Some(v), _) => v,
            (None, Some(g)) => g.fixed_point.state[i],
            (None, None) if i == x.index || i == y.index => 0.0,
            (None, None) => {
                return Err(parameter(format!(
                    "no gait of {} to take '{}' from; give the other state variables with at",
                    w.name(),
                    w.state_names()[i]
                )));
            }
        };
    }
    Ok(BasinSpec {
        x,
        y,
        base,
        steps: a.steps,
        attractors: gait_attractors(&search.gaits),
        integrator: options,
    })
}

/// The parts of a basin's spec that come from the gait search: the base state and the
/// attractors `(name, points)`, so that tiles computed elsewhere need not search again.
pub type BasinPlan = (Vec<f64>, Vec<(String, Vec<Vec<f64>>)>);

pub fn basin_plan(py: Python<'_>, me: &Walker, a: &BasinArgs) -> PyResult<BasinPlan> {
    with_walker!(&me.walker, w => {
        let spec = basin_spec(py, w, me.options, a, true)?;
        let attractors =
            spec.attractors.iter().map(|t| (t.name.clone(), t.points.iter().map(|p| p.to_vec()).collect())).collect();
        Ok((spec.base.to_vec(), attractors))
    })
}

/// `spec` with the base state and attractors of `plan`.
fn with_plan<const N: usize>(mut spec: BasinSpec<N>, plan: &BasinPlan) -> PyResult<BasinSpec<N>> {
    let state = |v: &[f64]| -> PyResult<[f64; N]> {
        v.try_into().map_err(|_| {
            parameter(format!("a basin plan's state has {} values; the walker has {N}", v.len()))
        })
    };
    spec.base = state(&plan.0)?;
    let mut attractors = Vec::with_capacity(plan.1.len());
    for (name, pts) in &plan.1 {
        let points = pts.iter().map(|p| state(p)).collect::<PyResult<Vec<_>>>()?;
        attractors.push(ambler::gait::Attractor { name: name.clone(), points });
    }
    spec.attractors = attractors;
    Ok(spec)
}

pub fn basin_cells(
    py: Python<'_>,
    me: &Walker,
    a: &BasinArgs,
    (start, stop): (usize, usize),
    plan: Option<BasinPlan>,
) -> PyResult<String> {
    with_walker!(&me.walker, w => {
        let spec = match &plan {
            // the slice checked, the gait search skipped: the plan holds its results
            Some(p) => with_plan(basin_spec(py, w, me.options, a, false)?, p)?,
            None => basin_spec(py, w, me.options, a, true)?,
        };
        if start > stop || stop > spec.len() {
            return Err(parameter(format!("cells {start}..{stop} are not within the basin's {} cells", spec.len())));
        }
        let cells: Vec<Cell> = py.detach(|| {
            let mut map = StrideMap::new(w, spec.integrator);
            (start..stop).map(|i| classify(&mut map, &spec, &spec.start(w, i))).collect()
        });
        serde_json::to_string(&cells).map_err(|e| computation(e.to_string()))
    })
}

pub fn basin<'py>(
    py: Python<'py>,
    me: &Walker,
    a: &BasinArgs,
    threads: Option<usize>,
    tiles: Option<Vec<String>>,
    figures: bool,
) -> PyResult<Bound<'py, PyDict>> {
    if let Some(t) = threads
        && !(1..=1024).contains(&t)
    {
        return Err(parameter(format!("threads {t} is outside its valid range [1, 1024]")));
    }
    with_walker!(&me.walker, w => {
        let spec = basin_spec(py, w, me.options, a, true)?;
        let cells: Vec<Cell> = match tiles {
            None => py.detach(|| basin_cells_of(w, &spec, threads, &[], &|_, _| {})),
            Some(texts) => {
                let mut all = Vec::with_capacity(spec.len());
                for (k, t) in texts.iter().enumerate() {
                    let part: Vec<Cell> = serde_json::from_str(t)
                        .map_err(|e| parameter(format!("tile {k} is not a list of basin cells: {e}")))?;
                    all.extend(part);
                }
                if all.len() != spec.len() {
                    return Err(parameter(format!("the tiles hold {} cells; the basin has {}", all.len(), spec.len())));
                }
                all
            }
        };
        basin_dict(py, w, &spec, &cells, figures)
    })
}

fn basin_dict<'py, const N: usize, M: W<N>>(
    py: Python<'py>,
    w: &M,
    spec: &BasinSpec<N>,
    cells: &[Cell],
    figures: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let names = w.state_names();
    let out = PyDict::new(py);
    out.set_item("x_variable", names[spec.x.index])?;
    out.set_item("y_variable", names[spec.y.index])?;
    let xs: Vec<f64> = (0..spec.x.cells).map(|i| spec.x.value(i)).collect();
    let ys: Vec<f64> = (0..spec.y.cells).map(|i| spec.y.value(i)).collect();
    out.set_item("x", vector(py, &xs))?;
    out.set_item("y", vector(py, &ys))?;
    out.set_item("base_state", vector(py, &spec.base))?;
    out.set_item("attractors", spec.attractors.iter().map(|a| a.name.clone()).collect::<Vec<_>>())?;
    // per cell: outcome, gait (the attractor's name, or a period-k cycle), period, steps, detail
    let (mut outcome, mut gait, mut period, mut steps, mut detail) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for c in cells {
        let (o, g, p, d) = match &c.outcome {
            CellOutcome::Converged { attractor: Some(k), period } => {
                ("converged", spec.attractors[*k].name.clone(), *period, String::new())
            }
            CellOutcome::Converged { period, .. } => {
                ("converged", format!("period-{period} cycle"), *period, String::new())
            }
            CellOutcome::Fell { guard } => ("fell", String::new(), 0, guard.clone()),
            CellOutcome::Failed { reason } => ("failed", String::new(), 0, reason.clone()),
            CellOutcome::Undecided => ("undecided", String::new(), 0, String::new()),
        };
        outcome.push(o);
        gait.push(g);
        period.push(p);
        steps.push(c.steps);
        detail.push(d);
    }
    out.set_item("outcome", outcome)?;
    out.set_item("gait", gait)?;
    out.set_item("period", period)?;
    out.set_item("steps", steps)?;
    out.set_item("detail", detail)?;
    out.set_item("cells_json", serde_json::to_string(cells).map_err(|e| computation(e.to_string()))?)?;
    if figures {
        let attractors: Vec<String> = spec.attractors.iter().map(|t| t.name.clone()).collect();
        let marks = spec
            .attractors
            .iter()
            .flat_map(|t| t.points.iter().map(move |p| (p[spec.x.index], p[spec.y.index], t.name.clone())))
            .collect();
        let map = basin_map(w.name(), &spec.x, &spec.y, (names, w.section()), &attractors, cells, marks);
        out.set_item("svg", map.to_svg())?;
    }
    Ok(out)
}

// ---------------------------------------------------------------- control

/// Difference step of the input and state derivatives (`ambler control`'s).
const CONTROL_H: f64 = 1e-6;

/// A controller as `ambler control` takes it: `--lqr` with `(q, r)`, or `--footholds` with
/// the positions (and `--exact`).
pub enum ControlKind {
    Lqr { q: f64, r: f64 },
    Footfall { footholds: Vec<f64>, exact: bool },
}

pub fn control<'py>(
    py: Python<'py>,
    me: &Walker,
    inputs: Vec<String>,
    kind: ControlKind,
    steps: Option<usize>,
    gait: Option<&str>,
    perturb: Option<&str>,
) -> PyResult<Bound<'py, PyDict>> {
    use ambler::control::{Controller, check_inputs, footfall_law, linearise, lqr_design, run_controlled};
    if let Some(n) = steps
        && !(1..=100_000).contains(&n)
    {
        return Err(parameter(format!("steps {n} is outside its valid range [1, 100000]")));
    }
    if inputs.is_empty() {
        return Err(parameter("control needs at least one input parameter".into()));
    }
    with_walker!(&me.walker, w => {
        for input in &inputs {
            if !w.params().specs.iter().any(|s| s.name == input) {
                let names: Vec<&str> = w.params().specs.iter().map(|s| s.name).collect();
                return Err(parameter(format!(
                    "{} has no parameter '{input}' to use as an input; its parameters are: {}",
                    w.name(),
                    names.join(", ")
                )));
            }
        }
        check_inputs(w, &inputs).map_err(from_ambler)?;
        let options = me.options;
        let lqr = matches!(kind, ControlKind::Lqr { .. });
        let search = py.detach(|| find_gaits(w, options));
        if search.gaits.is_empty() {
            return Err(computation(format!(
                "no gait found for {} to control{}",
                w.name(),
                search.failures.first().map(|f| format!(" ({f})")).unwrap_or_default()
            )));
        }
        // the gait named, else an unstable one for LQR and a stable one for footfall control
        let g = match gait {
            Some(_) => pick_gait(&search.gaits, gait)?,
            None => search.gaits.iter().find(|g| g.stable != lqr).unwrap_or(&search.gaits[0]),
        };
        let lin = py.detach(|| linearise(w, options, &g.fixed_point, &inputs, CONTROL_H)).map_err(from_ambler)?;
        let mut x0 = g.fixed_point.state;
        if let Some(p) = perturb {
            let d = parse_state(w, p, false)?;
            for i in 0..x0.len() {
                x0[i] += d[i].unwrap_or(0.0);
            }
        }
        let out = PyDict::new(py);
        let (controller, n) = match kind {
            ControlKind::Lqr { q, r } => {
                let d = lqr_design(&lin, q, r).map_err(from_ambler)?;
                out.set_item("gain", d.k.iter().map(|r| r.to_vec()).collect::<Vec<_>>())?;
                let cl: Vec<_> = d.closed_loop.iter().map(|m| m.value).collect();
                out.set_item("closed_loop_multipliers", complex(py, &cl))?;
                (Controller::Lqr { u_star: lin.u_star.clone(), x_star: lin.x_star, k: d.k }, steps.unwrap_or(40))
            }
            ControlKind::Footfall { footholds, exact } => {
                if let Some(n) = steps
                    && n > footholds.len()
                {
                    return Err(parameter(format!(
                        "steps {n} asks for more steps than the {} footholds given",
                        footholds.len()
                    )));
                }
                let law = footfall_law(&lin).map_err(from_ambler)?;
                out.set_item("gain", law.gain.iter().map(|r| r.to_vec()).collect::<Vec<_>>())?;
                out.set_item("direction", law.direction.clone())?;
                let cl: Vec<_> = law.closed_loop.iter().map(|m| m.value).collect();
                out.set_item("closed_loop_multipliers", complex(py, &cl))?;
                let n = steps.unwrap_or(footholds.len());
                (Controller::Footfall { law: Box::new(law), footholds, exact }, n)
            }
        };
        let run = py.detach(|| run_controlled(w, options, &inputs, &x0, &controller, n)).map_err(from_ambler)?;
        out.set_item("gait", &g.name)?;
        out.set_item("inputs", inputs.clone())?;
        out.set_item("u_star", lin.u_star.clone())?;
        out.set_item("x_star", vector(py, &lin.x_star))?;
        out.set_item("b", lin.b.iter().map(|r| r.to_vec()).collect::<Vec<_>>())?;
        out.set_item("c", lin.c.to_vec())?;
        out.set_item("d", lin.d.clone())?;
        let s = &run.steps;
        out.set_item("step", s.iter().map(|s| s.step).collect::<Vec<_>>())?;
        out.set_item("input", s.iter().map(|s| s.input.clone()).collect::<Vec<_>>())?;
        out.set_item("saturated", s.iter().map(|s| s.saturated).collect::<Vec<_>>())?;
        out.set_item("start", matrix(py, &s.iter().map(|s| s.start).collect::<Vec<_>>()))?;
        out.set_item("period", vector(py, &s.iter().map(|s| s.period).collect::<Vec<_>>()))?;
        out.set_item("step_length", vector(py, &s.iter().map(|s| s.step_length).collect::<Vec<_>>()))?;
        out.set_item("foothold", vector(py, &s.iter().map(|s| s.foothold).collect::<Vec<_>>()))?;
        out.set_item("target", s.iter().map(|s| s.target).collect::<Vec<_>>())?;
        out.set_item("state_error", s.iter().map(|s| s.state_error).collect::<Vec<_>>())?;
        let e = |f: fn(&ambler::control::StepEnergy) -> f64| s.iter().map(|s| f(&s.energy)).collect::<Vec<_>>();
        out.set_item("swing_work", vector(py, &e(|e| e.swing_work)))?;
        out.set_item("impulse_work", vector(py, &e(|e| e.impulse_work)))?;
        out.set_item("gravity_work", vector(py, &e(|e| e.gravity_work)))?;
        out.set_item("collision_loss", vector(py, &e(|e| e.collision_loss)))?;
        out.set_item("stopped", run.stopped.clone())?;
        Ok(out)
    })
}
