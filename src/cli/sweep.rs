//! `ambler sweep MODEL --param NAME --from A --to B`: follow every gait in a parameter by
//! pseudo-arclength continuation, with its bifurcations and period-doubled branches.

use super::output::{num, write_atomic};
use super::plot::write_figures;
use super::{WalkerArgs, integrator_options};
use ambler::gait::{
    Branch, Continuation, ContinuationOptions, PowerLaw, Scale, continue_gaits_with_progress, fit_power_law,
};
use ambler::plots::sweep_figures;
use ambler::walkers::{ParamKind, Walker};
use ambler::with_walker;
use anyhow::{Result, bail};
use clap::Args;
use serde_json::{Map, Value, json};
use std::path::PathBuf;

/// `ambler sweep` options.
#[derive(Args, Debug)]
pub struct SweepArgs {
    #[command(flatten)]
    pub walker: WalkerArgs,
    #[command(flatten)]
    pub range: RangeArgs,
    /// Largest period multiple to switch to at period doublings (1, 2, 4, 8, ...).
    #[arg(long, default_value_t = 4)]
    pub max_period: usize,
    /// Print one JSON object instead of the summary.
    #[arg(long)]
    pub json: bool,
    /// Write the JSON here.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Draw the branches (each angle against the parameter, or for a walker without angles each
    /// state variable that varies; stable solid, unstable dashed, bifurcations marked) and the
    /// largest multiplier: a .svg/.png file or a folder.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Hold a start-of-step variable, `NAME=VALUE`, and solve for the parameter `--solve` at
    /// every point (McGeer's fixed stride: `--fix theta_C=-0.3 --solve slope`).
    #[arg(long, value_name = "NAME=VALUE", allow_hyphen_values = true, requires = "solve")]
    pub fix: Option<String>,
    /// The parameter solved for with `--fix`.
    #[arg(long, value_name = "PARAM", requires = "fix")]
    pub solve: Option<String>,
}

/// A parameter and the range it runs over.
#[derive(Args, Debug, Clone)]
pub struct RangeArgs {
    /// The parameter to vary (see `ambler show MODEL`).
    #[arg(long)]
    pub param: String,
    /// First value (angles accept `deg`: `4deg`).
    #[arg(long, allow_hyphen_values = true)]
    pub from: String,
    /// Last value.
    #[arg(long, allow_hyphen_values = true)]
    pub to: String,
    /// Step the parameter on a logarithmic scale (for ranges over decades).
    #[arg(long)]
    pub log: bool,
}

/// The range's two values, checked against the parameter's valid range.
pub fn parse_range<const N: usize, W: Walker<N>>(w: &W, r: &RangeArgs) -> Result<(f64, f64)> {
    let Some(spec) = w.params().specs.iter().find(|s| s.name == r.param) else {
        let valid: Vec<&str> = w.params().specs.iter().map(|s| s.name).collect();
        bail!(
            "--param: model '{}' has no parameter '{}'; its parameters are: {}",
            w.name(),
            r.param,
            valid.join(", ")
        );
    };
    let from = spec.parse(&r.from)?;
    let to = spec.parse(&r.to)?;
    if from == to {
        bail!("--from and --to are both {from}: the range of '{}' must not be empty", r.param);
    }
    if r.log && (from <= 0.0 || to <= 0.0) {
        bail!("--log needs positive values; got --from {from} --to {to} for '{}'", r.param);
    }
    Ok((from, to))
}

pub fn run(a: &SweepArgs) -> Result<()> {
    super::output::check_targets([a.out.as_deref()])?;
    if !a.max_period.is_power_of_two() || a.max_period > 64 {
        bail!("--max-period {} must be a power of two in [1, 64]", a.max_period);
    }
    let walker = super::build_walker(&a.walker.model, &a.walker.set)?;
    let integrator = integrator_options(&a.walker)?;
    with_walker!(&walker, w => {
        let (from, to) = parse_range(w, &a.range)?;
        if let (Some(fix), Some(param)) = (&a.fix, &a.solve) {
            return super::sweep_fixed_stride::run(w, a, integrator, (from, to), (fix, param));
        }
        let scale = if a.range.log { Scale::Log } else { Scale::Linear };
        let mut opts = ContinuationOptions::new(&a.range.param, from, to, scale, integrator);
        opts.max_period = a.max_period;
        let progress = super::progress::Progress::reported("sweep");
        let c = continue_gaits_with_progress(w, &opts, &progress);
        progress.finish();
        let c = c?;
        let laws = power_laws(&c, a.range.log);
        let out = to_json(w, &opts, &c, &laws);
        if let Some(path) = &a.out {
            write_atomic(path, super::output::json_text(&out)?.as_bytes())?;
        }
        let written = match &a.plot {
            Some(target) => write_figures(target, &sweep_figures(w, &a.range.param, a.range.log, &c))?,
            None => Vec::new(),
        };
        if a.json {
            outln!("{}", super::output::json_text(&out)?);
        } else {
            summary(w, &opts, &c, &laws);
            for p in written {
                outln!("plot: {}", p.display());
            }
        }
        Ok(())
    })
}

/// The power law of the first state variable on each period-one branch (for `--log`).
fn power_laws<const N: usize>(c: &Continuation<N>, log: bool) -> Vec<Option<PowerLaw>> {
    c.branches
        .iter()
        .map(|b| (log && b.period_multiple == 1).then(|| fit_power_law(b, 0)).flatten())
        .collect()
}

fn named<const N: usize>(names: [&str; N], x: &[f64; N]) -> Value {
    let mut m = Map::new();
    for (n, v) in names.iter().zip(x) {
        m.insert(n.to_string(), json!(v));
    }
    Value::Object(m)
}

fn to_json<const N: usize, W: Walker<N>>(
    w: &W,
    o: &ContinuationOptions,
    c: &Continuation<N>,
    laws: &[Option<PowerLaw>],
) -> Value {
    let names = w.state_names();
    let branches: Vec<Value> = c
        .branches
        .iter()
        .zip(laws)
        .map(|(b, law)| {
            let mut v = json!({
                "gait": b.gait,
                "period_multiple": b.period_multiple,
                "parent": b.parent,
                "end": b.end.to_string(),
                "points": b.points.iter().map(|p| json!({
                    "value": p.value,
                    "state": named(names, &p.state),
                    "orbit": p.orbit.iter().map(|x| named(names, x)).collect::<Vec<_>>(),
                    "period": p.period,
                    "eigenvalues": p.eigenvalues.iter().map(|m| [m.re, m.im]).collect::<Vec<_>>(),
                    "stable": p.stable,
                })).collect::<Vec<_>>(),
            });
            if let Some(l) = law {
                v["scaling"] = json!({
                    "variable": names[l.variable],
                    "exponent": l.exponent,
                    "coefficient": l.coefficient,
                    "r_squared": l.r_squared,
                    "points": l.points,
                });
            }
            v
        })
        .collect();
    json!({
        "model": w.name(),
        "parameters": super::cycle::parameters_json(w),
        "param": o.param,
        "from": o.from,
        "to": o.to,
        "scale": if o.scale == Scale::Log { "log" } else { "linear" },
        "branches": branches,
        "bifurcations": c.bifurcations.iter().map(|b| json!({
            "kind": b.kind.name(),
            "value": b.value,
            "branch": b.branch,
            "period_multiple": b.period_multiple,
            "state": named(names, &b.state),
            "eigenvalues": b.eigenvalues.iter().map(|m| [m.re, m.im]).collect::<Vec<_>>(),
            "accuracy": b.accuracy,
        })).collect::<Vec<_>>(),
        "notes": c.notes,
    })
}

/// Runs of consecutive stable points, as value intervals; an end where stability changes is
/// the bifurcation located between the two points when there is one.
fn stable_ranges<const N: usize>(b: &Branch<N>, bifs: &[f64]) -> Vec<(f64, f64)> {
    let edge = |p: f64, q: f64, fallback: f64| {
        bifs.iter().copied().find(|v| (v - p) * (v - q) <= 0.0).unwrap_or(fallback)
    };
    let mut out = Vec::new();
    let mut run: Option<(f64, f64)> = None;
    for (i, p) in b.points.iter().enumerate() {
        let prev = i.checked_sub(1).map(|j| b.points[j].value);
        match (&mut run, p.stable) {
            (Some(r), true) => r.1 = p.value,
            (None, true) => {
                let start = prev.map_or(p.value, |q| edge(q, p.value, p.value));
                run = Some((start, p.value));
            }
            (Some(r), false) => {
                r.1 = edge(r.1, p.value, r.1);
                out.extend(run.take());
            }
            (None, false) => {}
        }
    }
    out.extend(run);
    out
}

/// A parameter value, with degrees beside radians for an angle.
fn show_value<const N: usize, W: Walker<N>>(w: &W, name: &str, v: f64) -> String {
    let angle = w.params().specs.iter().any(|s| s.name == name && s.kind == ParamKind::Angle);
    if angle { format!("{} ({:.6} deg)", num(v), v.to_degrees()) } else { num(v) }
}

fn summary<const N: usize, W: Walker<N>>(
    w: &W,
    o: &ContinuationOptions,
    c: &Continuation<N>,
    laws: &[Option<PowerLaw>],
) {
    let scale = if o.scale == Scale::Log { "log" } else { "linear" };
    outln!(
        "{}: continuation in {} from {} to {} ({scale} steps)",
        w.name(),
        o.param,
        show_value(w, &o.param, o.from),
        show_value(w, &o.param, o.to)
    );
    for note in &c.notes {
        outln!("note: {note}");
    }
    for (i, (b, law)) in c.branches.iter().zip(laws).enumerate() {
        let (lo, hi) = b
            .points
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |m, p| (m.0.min(p.value), m.1.max(p.value)));
        outln!();
        outln!(
            "branch {i}: {} (period {}{}), {} points over {} in [{}, {}]",
            b.gait,
            b.period_multiple,
            b.parent.map(|p| format!(", from branch {p}")).unwrap_or_default(),
            b.points.len(),
            o.param,
            show_value(w, &o.param, lo),
            show_value(w, &o.param, hi)
        );
        let bifs: Vec<f64> = c
            .bifurcations
            .iter()
            .filter(|f| f.branch == i || Some(f.branch) == b.parent)
            .map(|f| f.value)
            .collect();
        let stable = stable_ranges(b, &bifs);
        if stable.is_empty() {
            outln!("  unstable everywhere followed");
        }
        for (a, z) in stable {
            outln!(
                "  stable for {} in [{}, {}]",
                o.param,
                show_value(w, &o.param, a.min(z)),
                show_value(w, &o.param, a.max(z))
            );
        }
        outln!("  {}", b.end.describe(|v| show_value(w, &o.param, v)));
        if let Some(l) = law {
            outln!(
                "  scaling: |{}| = {:.6} * {}^{:.6}  (log-log least squares over {} points, R^2 = {:.8})",
                w.state_names()[l.variable],
                l.coefficient,
                o.param,
                l.exponent,
                l.points,
                l.r_squared
            );
        }
    }
    outln!();
    if c.bifurcations.is_empty() {
        outln!("no bifurcations in the range");
    } else {
        outln!("bifurcations:");
    }
    for b in &c.bifurcations {
        let crit = b
            .eigenvalues
            .iter()
            .min_by(|p, q| (p.norm() - 1.0).abs().total_cmp(&(q.norm() - 1.0).abs()))
            .map(|m| format!("{:+.6}{:+.6}i", m.re, m.im))
            .unwrap_or_default();
        outln!(
            "  {:<16} {} = {} on branch {} (period {}), critical multiplier {crit}",
            b.kind.name(),
            o.param,
            show_value(w, &o.param, b.value),
            b.branch,
            b.period_multiple
        );
    }
}
