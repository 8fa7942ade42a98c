//! `ambler design MODEL --vary NAME=LO:HI --objective MEASURE`: search a walker's parameters
//! for the gait best by a measure, subject to its validity checks and to constraints.

use super::output::{check_targets, json_text, write_atomic};
use super::plot::write_figures;
use super::progress::Progress;
use super::{WalkerArgs, args::count_in, integrator_options};
use ambler::design::{
    Constraint, Evaluation, Evaluator, GradientOptions, MFPT_CENSOR, MFPT_WALKERS, Quantity, Stop, Variable,
    gradient_search, nelder_mead, pareto_search,
};
use ambler::gait::{find_gaits, spectral_radius, the_gait};
use ambler::io::shortest;
use ambler::plots::{pareto_figure, search_figure};
use ambler::walkers::Walker;
use ambler::with_walker;
use anyhow::{Result, bail};
use clap::Args;
use serde_json::json;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::PathBuf;

/// `ambler design` options.
#[derive(Args, Debug)]
pub struct DesignArgs {
    #[command(flatten)]
    pub walker: WalkerArgs,
    /// A parameter to vary between bounds, `NAME=LO:HI`. Repeatable.
    #[arg(long, value_name = "NAME=LO:HI", required = true, allow_hyphen_values = true)]
    pub vary: Vec<String>,
    /// The measure to optimise: max-multiplier, speed, cost-of-transport, clearance,
    /// knee-margin or mfpt:SD; two, comma-separated, for a Pareto front.
    #[arg(long, required = true)]
    pub objective: String,
    /// A bound on a measure, `MEASURE>VALUE` or `MEASURE<VALUE`. Repeatable.
    #[arg(long = "subject-to", value_name = "CONSTRAINT", allow_hyphen_values = true)]
    pub subject_to: Vec<String>,
    /// nelder-mead, or gradient (one smooth objective).
    #[arg(long, default_value = "nelder-mead")]
    pub method: String,
    /// The start design, `NAME=VALUE,...` over the varied parameters (default: their values
    /// in the walker).
    #[arg(long, allow_hyphen_values = true)]
    pub start: Option<String>,
    /// The gait to follow (default: the start design's most stable gait).
    #[arg(long)]
    pub gait: Option<String>,
    /// Most designs to evaluate.
    #[arg(long = "max-evals", default_value_t = 200, allow_negative_numbers = true,
          value_parser = count_in("--max-evals", 4, 100_000))]
    pub max_evals: usize,
    /// Weighted sums searched for a Pareto front.
    #[arg(long, default_value_t = 5, allow_negative_numbers = true, value_parser = count_in("--weights", 2, 50))]
    pub weights: usize,
    /// Print one JSON object instead of the summary.
    #[arg(long)]
    pub json: bool,
    /// Write every design evaluated (CSV) here.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Draw the search (one objective) or the Pareto front (two): a .svg/.png file or a folder.
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

pub fn run(a: &DesignArgs) -> Result<()> {
    let method = match a.method.as_str() {
        "nelder-mead" | "gradient" => a.method.as_str(),
        m => bail!("--method '{m}' is not nelder-mead or gradient"),
    };
    check_targets([a.out.as_deref()])?;
    let objectives: Vec<Quantity> = a.objective.split(',').map(Quantity::parse).collect::<Result<_, _>>()?;
    if objectives.len() > 2 {
        bail!("--objective '{}': give one measure, or two for a Pareto front", a.objective);
    }
    if objectives.len() == 2 && method == "gradient" {
        bail!("--method gradient takes one objective; a Pareto front (two) is searched by nelder-mead");
    }
    let constraints: Vec<Constraint> =
        a.subject_to.iter().map(|c| Constraint::parse(c)).collect::<Result<_, _>>()?;
    let walker = super::build_walker(&a.walker.model, &a.walker.set)?;
    let options = integrator_options(&a.walker)?;
    with_walker!(&walker, w => {
        let variables: Vec<Variable> = a.vary.iter().map(|v| Variable::parse(w, v)).collect::<Result<_, _>>()?;
        let w0 = start_walker(w, &variables, a.start.as_deref())?;
        let gait = start_gait(&w0, options, a.gait.as_deref())?;
        let progress = Progress::reported("design");
        let ev = Evaluator::new(&w0, variables, objectives, constraints, options, gait, a.max_evals, &progress)?;
        let started = std::time::Instant::now();
        let start = ev.start();
        let result = search(&ev, method, &start, a);
        progress.finish();
        let (front, stops) = result?;
        report(&ev, method, &start, &front, &stops, started.elapsed().as_secs_f64(), a)
    })
}

/// The walker at the start design: `NAME=VALUE,...` over the varied parameters, in bounds.
fn start_walker<const N: usize, W: Walker<N>>(w: &W, vars: &[Variable], start: Option<&str>) -> Result<W> {
    let mut w0 = w.clone();
    for part in start.unwrap_or("").split(',').filter(|p| !p.trim().is_empty()) {
        let Some((name, value)) = part.split_once('=') else { bail!("--start '{part}' is not NAME=VALUE") };
        let name = name.trim();
        if !vars.iter().any(|v| v.name == name) {
            bail!("--start {name}: {name} is not varied (vary it with --vary, or fix it with --set)");
        }
        let spec = w.params().specs.iter().find(|s| s.name == name).expect("a varied parameter");
        w0 = w0.with_param(name, spec.parse(value)?)?;
    }
    for v in vars {
        let x = v.value(&w0);
        if !(v.lo..=v.hi).contains(&x) {
            bail!(
                "the start design has {} = {}, outside --vary {}={}:{}; give --start {}=VALUE in the bounds",
                v.name,
                shortest(x),
                v.name,
                shortest(v.lo),
                shortest(v.hi),
                v.name
            );
        }
    }
    Ok(w0)
}

/// The start design's gait: the one named, else its most stable.
fn start_gait<const N: usize, W: Walker<N>>(
    w: &W,
    options: ambler::num::Options,
    name: Option<&str>,
) -> Result<([f64; N], String)> {
    let gaits = find_gaits(w, options).gaits;
    let names: Vec<String> = gaits.iter().map(|g| g.name.clone()).collect();
    let found = match name {
        Some(n) => gaits.into_iter().find(|g| g.name == n),
        None => {
            gaits.into_iter().min_by(|a, b| spectral_radius(&a.modes).total_cmp(&spectral_radius(&b.modes)))
        }
    };
    match (found, name) {
        (Some(g), _) => Ok((g.fixed_point.state, g.name)),
        (None, Some(n)) => {
            bail!("{} has no gait '{n}' at the start design; its gaits are: {}", w.name(), names.join(", "))
        }
        (None, None) => bail!(
            "no gait of {} found at the start design; check its parameters with `ambler cycle`, or give --start",
            w.name()
        ),
    }
}

type Found = (Vec<usize>, Vec<Stop>);

/// Designs of a Pareto front listed in the summary.
const FRONT_LINES: usize = 7;

fn search<const N: usize, W: Walker<N> + Sync>(
    ev: &Evaluator<'_, W, N>,
    method: &str,
    start: &[f64],
    a: &DesignArgs,
) -> Result<Found> {
    if ev.objectives == 2 {
        return Ok(pareto_search(ev, start, a.weights, a.max_evals)?);
    }
    let stop = if method == "gradient" {
        gradient_search(ev, start, a.max_evals, &GradientOptions::default())?
    } else {
        let cost = |e: &Evaluation| ev.cost(e, 0);
        nelder_mead(ev, &cost, start, a.max_evals)?
    };
    Ok((Vec::new(), vec![stop]))
}

fn assignments(names: &[String], values: &[f64]) -> String {
    names.iter().zip(values).map(|(n, v)| format!("{n} = {}", short(*v))).collect::<Vec<_>>().join(", ")
}

/// Ten significant digits: enough to set the design again, short enough to read.
fn short(v: f64) -> String {
    if v == 0.0 || !v.is_finite() { shortest(v) } else { shortest(format!("{v:.9e}").parse().unwrap_or(v)) }
}

fn measures_text(ev_names: &[String], e: &Evaluation) -> String {
    ev_names
        .iter()
        .zip(&e.measures)
        .filter(|(_, v)| !v.is_nan())
        .map(|(n, v)| format!("{n} {}", short(*v)))
        .collect::<Vec<_>>()
        .join(", ")
}

fn report<const N: usize, W: Walker<N> + Sync>(
    ev: &Evaluator<'_, W, N>,
    method: &str,
    start: &[f64],
    front: &[usize],
    stops: &[Stop],
    seconds: f64,
    a: &DesignArgs,
) -> Result<()> {
    let w = ev.walker;
    let all = ev.evaluations();
    let names: Vec<String> = ev.variables.iter().map(|v| v.name.clone()).collect();
    let qnames: Vec<String> = ev.quantities().iter().map(Quantity::name).collect();
    let unit_of = |name: &str| w.params().specs.iter().find(|s| s.name == name).map_or("", |s| s.unit);
    let first = ev.evaluate(start);
    let best = if ev.objectives == 1 { ev.best(0) } else { None };
    let mut reasons: BTreeMap<String, usize> = BTreeMap::new();
    for e in all.iter().filter(|e| !e.feasible) {
        *reasons.entry(e.reason.clone().unwrap_or_default()).or_insert(0) += 1;
    }
    let feasible = all.iter().filter(|e| e.feasible).count();
    let method_name = if ev.objectives == 2 {
        format!("Nelder-Mead on {} weighted sums", a.weights)
    } else if method == "gradient" {
        "projected gradient".to_string()
    } else {
        "Nelder-Mead".to_string()
    };
    let stopped: Vec<&str> = stops.iter().map(Stop::describe).collect();
    let mut stop_counts: BTreeMap<&str, usize> = BTreeMap::new();
    for s in &stopped {
        *stop_counts.entry(s).or_insert(0) += 1;
    }
    let stop_text = stop_counts
        .iter()
        .map(
            |(s, n)| {
                if stops.len() == 1 { s.to_string() } else { format!("{n} of {} runs: {s}", stops.len()) }
            },
        )
        .collect::<Vec<_>>()
        .join("; ");
    if let Some(path) = &a.out {
        let mut s = String::from("evaluation");
        for n in &names {
            let _ = write!(s, ",{n} [{}]", unit_of(n));
        }
        for q in ev.quantities() {
            let _ = write!(s, ",{} [{}]", q.name(), q.unit(w));
        }
        s.push_str(",feasible,reason");
        if ev.objectives == 2 {
            s.push_str(",on_front");
        }
        s.push('\n');
        for (k, e) in all.iter().enumerate() {
            let _ = write!(s, "{}", k + 1);
            for v in e.design.iter().chain(&e.measures) {
                let _ = write!(s, ",{}", if v.is_nan() { String::new() } else { shortest(*v) });
            }
            let _ = write!(s, ",{},\"{}\"", e.feasible, e.reason.as_deref().unwrap_or("").replace('"', "'"));
            if ev.objectives == 2 {
                let _ = write!(s, ",{}", front.contains(&k));
            }
            s.push('\n');
        }
        write_atomic(path, s.as_bytes())?;
    }
    let label = |i: usize| format!("{} [{}]", qnames[i], ev.quantities()[i].unit(w));
    let written = match &a.plot {
        Some(t) if ev.objectives == 2 => {
            let point = |e: &Evaluation| (e.measures[0], e.measures[1]);
            let feas: Vec<(f64, f64)> = all.iter().filter(|e| e.feasible).map(point).collect();
            let fr: Vec<(f64, f64)> = front.iter().map(|&k| point(&all[k])).collect();
            let title = format!("{}: Pareto front of {} and {}", w.name(), qnames[0], qnames[1]);
            write_figures(
                t,
                &[("pareto".to_string(), pareto_figure(&title, (&label(0), &label(1)), &feas, &fr))],
            )?
        }
        Some(t) => {
            let values: Vec<Option<f64>> = all.iter().map(|e| e.feasible.then(|| e.measures[0])).collect();
            let title = format!("{}: {} by {method_name}", w.name(), qnames[0]);
            let minimise = ev.quantities()[0].sense() == ambler::design::Sense::Minimise;
            write_figures(t, &[("search".to_string(), search_figure(&title, &label(0), &values, minimise))])?
        }
        None => Vec::new(),
    };
    let design_json = |e: &Evaluation| {
        json!({
            "design": names.iter().zip(&e.design).map(|(n, v)| (n.clone(), json!(v))).collect::<serde_json::Map<_, _>>(),
            "measures": qnames.iter().zip(&e.measures).map(|(n, v)| (n.clone(), json!(v))).collect::<serde_json::Map<_, _>>(),
            "feasible": e.feasible,
            "reason": e.reason,
            "gait": e.gait.as_ref().map(|g| w.state_names().iter().zip(g).map(|(n, v)| (n.to_string(), json!(v))).collect::<serde_json::Map<_, _>>()),
        })
    };
    if a.json {
        let summary = json!({
            "model": w.name(),
            "parameters": super::cycle::parameters_json(w),
            "method": method_name,
            "variables": ev.variables.iter().map(|v| json!({"name": v.name, "unit": unit_of(&v.name), "lo": v.lo, "hi": v.hi})).collect::<Vec<_>>(),
            "objectives": ev.quantities()[..ev.objectives].iter().map(|q| json!({"name": q.name(), "unit": q.unit(w), "sense": q.sense().verb()})).collect::<Vec<_>>(),
            "constraints": ev.constraints.iter().map(|c| c.describe()).collect::<Vec<_>>(),
            "gait": ev.gait_name,
            "start": design_json(&first),
            "best": best.as_ref().map(design_json),
            "front": front.iter().map(|&k| design_json(&all[k])).collect::<Vec<_>>(),
            "evaluations": all.len(),
            "feasible": feasible,
            "infeasible": reasons,
            "stopped": stopped,
            "seconds": seconds,
        });
        outln!("{}", json_text(&summary)?);
        return Ok(());
    }
    let bounds: Vec<String> = ev
        .variables
        .iter()
        .map(|v| format!("{} in [{}, {}] {}", v.name, shortest(v.lo), shortest(v.hi), unit_of(&v.name)))
        .collect();
    outln!("{}: design search by {method_name} over {}", w.name(), bounds.join(", "));
    let goals: Vec<String> =
        (0..ev.objectives).map(|i| format!("{} {}", ev.quantities()[i].sense().verb(), label(i))).collect();
    let subject = if ev.constraints.is_empty() {
        String::new()
    } else {
        format!(" subject to {}", ev.constraints.iter().map(|c| c.describe()).collect::<Vec<_>>().join(", "))
    };
    outln!("  {}{subject}, following {}", goals.join(" and "), the_gait(&ev.gait_name));
    if ev.quantities().iter().any(|q| matches!(q, Quantity::Mfpt { .. })) {
        outln!(
            "  mfpt: {MFPT_WALKERS} Monte Carlo walkers a design on the same terrain, censored after {MFPT_CENSOR} steps"
        );
    }
    let line = |tag: &str, e: &Evaluation| {
        let state = if e.feasible {
            String::new()
        } else {
            format!(" (infeasible: {})", e.reason.as_deref().unwrap_or(""))
        };
        outln!("  {tag:<6} {}: {}{state}", assignments(&names, &e.design), measures_text(&qnames, e));
    };
    line("start", &first);
    match &best {
        Some(b) => line("best", b),
        None if ev.objectives == 1 => outln!("  best   none: no feasible design was found"),
        None => {}
    }
    if ev.objectives == 2 {
        outln!("  Pareto front: {} non-dominated designs of {feasible} feasible", front.len());
        let mut sorted: Vec<usize> = front.to_vec();
        sorted.sort_by(|&i, &j| all[i].measures[0].total_cmp(&all[j].measures[0]));
        // at most FRONT_LINES of them, evenly spread along the first objective
        let shown: Vec<usize> = if sorted.len() <= FRONT_LINES {
            sorted
        } else {
            (0..FRONT_LINES).map(|i| sorted[i * (sorted.len() - 1) / (FRONT_LINES - 1)]).collect()
        };
        if shown.len() < front.len() {
            outln!("  {} of them, evenly spread (all in --out, on_front):", shown.len());
        }
        for k in shown {
            outln!("    {}: {}", assignments(&names, &all[k].design), measures_text(&qnames[..2], &all[k]));
        }
    }
    outln!(
        "  evaluations {} ({stop_text}): {feasible} feasible, {} infeasible",
        all.len(),
        all.len() - feasible
    );
    for (reason, n) in &reasons {
        outln!("  {n:>8} {reason}");
    }
    for p in written {
        outln!("plot: {}", p.display());
    }
    Ok(())
}
