//! `ambler bifurcation MODEL --param NAME --from A --to B --points N`: the brute-force
//! bifurcation diagram, walking from each value's predecessor's attractor.

use super::output::{num, write_atomic};
use super::plot::write_figures;
use super::sweep::{RangeArgs, parse_range};
use super::{WalkerArgs, integrator_options};
use ambler::gait::{DiagramColumn, DiagramOptions, bifurcation_diagram_with_progress, find_gaits};
use ambler::plots::diagram_figures;
use ambler::walkers::Walker;
use ambler::with_walker;
use anyhow::{Result, bail};
use clap::Args;
use serde_json::{Map, Value, json};
use std::fmt::Write as _;
use std::path::PathBuf;

/// `ambler bifurcation` options.
#[derive(Args, Debug)]
pub struct DiagramArgs {
    #[command(flatten)]
    pub walker: WalkerArgs,
    #[command(flatten)]
    pub range: RangeArgs,
    /// Number of parameter values, both ends included.
    #[arg(long, default_value_t = 101)]
    pub points: usize,
    /// Steps dropped at each value before recording.
    #[arg(long, default_value_t = 200)]
    pub transient: usize,
    /// Start-of-step states recorded at each value.
    #[arg(long, default_value_t = 32)]
    pub keep: usize,
    /// Print one JSON object instead of the summary.
    #[arg(long)]
    pub json: bool,
    /// Write every kept state here: JSON if the name ends in `.json`, CSV otherwise.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Draw the diagram (each angle of the state against the parameter; a walker without angles,
    /// each state variable that varies): a .svg/.png file or a folder.
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

/// `n` values from `a` to `b`, evenly spaced or, with `log`, in geometric progression.
pub fn spaced(a: f64, b: f64, n: usize, log: bool) -> Vec<f64> {
    (0..n)
        .map(|i| {
            let f = i as f64 / (n - 1) as f64;
            if log { (a.ln() + f * (b.ln() - a.ln())).exp() } else { a + f * (b - a) }
        })
        .collect()
}

pub fn run(a: &DiagramArgs) -> Result<()> {
    super::output::check_targets([a.out.as_deref()])?;
    if !(2..=100_000).contains(&a.points) {
        bail!("--points {} is outside its valid range [2, 100000]", a.points);
    }
    if !(1..=100_000).contains(&a.keep) {
        bail!("--keep {} is outside its valid range [1, 100000]", a.keep);
    }
    if a.transient > 1_000_000 {
        bail!("--transient {} is outside its valid range [0, 1000000]", a.transient);
    }
    let walker = super::build_walker(&a.walker.model, &a.walker.set)?;
    let integrator = integrator_options(&a.walker)?;
    with_walker!(&walker, w => {
        let (from, to) = parse_range(w, &a.range)?;
        let w0 = w.with_param(&a.range.param, from)?;
        let search = find_gaits(&w0, integrator);
        let Some(gait) = search.gaits.iter().find(|g| g.stable).or(search.gaits.first()) else {
            bail!(
                "no gait of {} at {} = {from} to start walking from{}",
                w.name(),
                a.range.param,
                search.failures.first().map(|f| format!(" ({f})")).unwrap_or_default()
            );
        };
        let opts = DiagramOptions {
            param: a.range.param.clone(),
            values: spaced(from, to, a.points, a.range.log),
            transient: a.transient,
            keep: a.keep,
            integrator,
        };
        let progress = super::progress::Progress::reported("bifurcation");
        let cols = bifurcation_diagram_with_progress(w, &gait.fixed_point.state, &opts, &progress);
        progress.finish();
        let cols = cols?;
        if let Some(path) = &a.out {
            let is_json = path.extension().is_some_and(|e| e == "json");
            let text = if is_json {
                super::output::json_text(&to_json(w, &opts, &gait.name, &cols))?
            } else {
                to_csv(w, &opts, &cols)
            };
            write_atomic(path, text.as_bytes())?;
        }
        let written = match &a.plot {
            Some(target) => write_figures(target, &diagram_figures(w, &a.range.param, &cols))?,
            None => Vec::new(),
        };
        if a.json {
            outln!("{}", super::output::json_text(&to_json(w, &opts, &gait.name, &cols))?);
        } else {
            summary(w, &opts, &gait.name, &cols);
            for p in written {
                outln!("plot: {}", p.display());
            }
        }
        Ok(())
    })
}

fn behaviour<const N: usize>(c: &DiagramColumn<N>) -> String {
    match (&c.failure, c.period) {
        (Some(f), _) => format!("fails: {f}"),
        (None, Some(p)) => format!("period {p}"),
        (None, None) => "no period up to half the kept steps (chaotic or slow)".into(),
    }
}

fn to_json<const N: usize, W: Walker<N>>(
    w: &W,
    o: &DiagramOptions,
    start: &str,
    cols: &[DiagramColumn<N>],
) -> Value {
    let names = w.state_names();
    let state = |x: &[f64; N]| {
        let mut m = Map::new();
        for (n, v) in names.iter().zip(x) {
            m.insert(n.to_string(), json!(v));
        }
        Value::Object(m)
    };
    json!({
        "model": w.name(),
        "parameters": super::cycle::parameters_json(w),
        "param": o.param,
        "started_from": start,
        "transient": o.transient,
        "keep": o.keep,
        "columns": cols.iter().map(|c| json!({
            "value": c.value,
            "period": c.period,
            "failure": c.failure,
            "behaviour": behaviour(c),
            "states": c.kept.iter().map(state).collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
    })
}

fn to_csv<const N: usize, W: Walker<N>>(w: &W, o: &DiagramOptions, cols: &[DiagramColumn<N>]) -> String {
    let names = w.state_names();
    let units = w.state_units();
    let mut s = String::new();
    let _ = write!(s, "{},sample", o.param);
    for (n, u) in names.iter().zip(units) {
        let _ = write!(s, ",{n} [{u}]");
    }
    s.push_str(",period,failure\n");
    for c in cols {
        let period = c.period.map(|p| p.to_string()).unwrap_or_default();
        let failure = c
            .failure
            .as_ref()
            .map(|f| format!("\"{}\"", f.to_string().replace('"', "'")))
            .unwrap_or_default();
        for (i, x) in c.kept.iter().enumerate() {
            let _ = write!(s, "{},{i}", c.value);
            for v in x {
                let _ = write!(s, ",{v}");
            }
            let _ = writeln!(s, ",{period},{failure}");
        }
        if c.failure.is_some() {
            let _ = write!(s, "{},", c.value);
            s.push_str(&",".repeat(N));
            let _ = writeln!(s, ",,{failure}");
        }
    }
    s
}

fn summary<const N: usize, W: Walker<N>>(w: &W, o: &DiagramOptions, start: &str, cols: &[DiagramColumn<N>]) {
    let name0 = w.state_names()[0];
    outln!(
        "{}: brute-force bifurcation diagram in {} ({} values, from {}; {} steps dropped, {} kept per value)",
        w.name(),
        o.param,
        cols.len(),
        ambler::gait::the_gait(start),
        o.transient,
        o.keep
    );
    outln!("{:>18}  {:<40} {name0} range", o.param, "behaviour");
    for c in cols {
        let (lo, hi) =
            c.kept.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |m, x| (m.0.min(x[0]), m.1.max(x[0])));
        let range = if c.kept.is_empty() { String::new() } else { format!("{} .. {}", num(lo), num(hi)) };
        outln!("{:>18}  {:<40} {range}", num(c.value), behaviour(c));
    }
    outln!();
    let mut last = None;
    for c in cols {
        let key = c.failure.as_ref().map(|_| 0).or(c.period).unwrap_or(usize::MAX);
        if last.is_some() && last != Some(key) {
            outln!("  from {} = {}: {}", o.param, num(c.value), behaviour(c));
        }
        last = Some(key);
    }
    if let Some(i) = (0..cols.len()).find(|&i| cols[i..].iter().all(|c| c.failure.is_some())) {
        outln!(
            "walking fails from {} = {} on (last value that walked: {})",
            o.param,
            num(cols[i].value),
            i.checked_sub(1).map(|j| num(cols[j].value)).unwrap_or_else(|| "none".into())
        );
    }
}
