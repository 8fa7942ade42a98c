//! `ambler passage MODEL --terrain normal:SD`: Monte Carlo first passage on rough terrain,
//! walkers in parallel from a gait until they fall, resumable from a checkpoint.

use super::output::write_atomic;
use super::plot::write_figures;
use super::progress::Progress;
use super::terrain::{
    Checkpoint, TerrainArgs, checkpoint_path, parse_roughness, share, start_gait, the_gait,
};
use super::{WalkerArgs, integrator_options};
use ambler::gait::{Passage, PassageSpec, PassageStats, Terrain, first_passage, histogram};
use ambler::plots::survival_figure;
use ambler::walkers::{Walker, build};
use ambler::with_walker;
use anyhow::{Result, bail};
use clap::Args;
use serde_json::json;
use std::fmt::Write as _;
use std::path::PathBuf;

/// `ambler passage` options.
#[derive(Args, Debug)]
pub struct PassageArgs {
    #[command(flatten)]
    pub walker: WalkerArgs,
    #[command(flatten)]
    pub terrain: TerrainArgs,
    /// The gait the walkers start from (default: the first stable one).
    #[arg(long)]
    pub gait: Option<String>,
    /// Most walkers.
    #[arg(long, default_value_t = 10_000)]
    pub walkers: usize,
    /// Walkers per batch; the stopping rule is checked after each batch.
    #[arg(long, default_value_t = 200)]
    pub batch: usize,
    /// A walker still walking after this many steps is counted as censored.
    #[arg(long = "censor-after", default_value_t = 100_000)]
    pub censor_after: usize,
    /// Stop after the first batch whose 95% interval is within this fraction of the mean
    /// (0: walk every walker).
    #[arg(long, default_value_t = 0.05)]
    pub rel_tol: f64,
    /// Threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Write each walker's steps and fall (CSV) here; finished walkers are kept in
    /// `FILE.checkpoint` until the end, so an interrupted run resumes where it stopped.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write the JSON summary here.
    #[arg(long)]
    pub summary: Option<PathBuf>,
    /// Print the JSON summary instead of the text one.
    #[arg(long)]
    pub json: bool,
    /// Draw the survival of the walkers against steps: a .svg/.png file or a folder.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Leave the checkpoint in place at the end (for testing resumption).
    #[arg(long, hide = true)]
    pub keep_checkpoint: bool,
}

pub fn run(a: &PassageArgs) -> Result<()> {
    if let Some(t) = a.threads
        && !(1..=1024).contains(&t)
    {
        bail!("--threads {t} is outside its valid range [1, 1024]");
    }
    if !(1..=100_000_000).contains(&a.walkers) {
        bail!("--walkers {} is outside its valid range [1, 100000000]", a.walkers);
    }
    if !(1..=1_000_000).contains(&a.batch) {
        bail!("--batch {} is outside its valid range [1, 1000000]", a.batch);
    }
    if !(1..=100_000_000).contains(&a.censor_after) {
        bail!("--censor-after {} is outside its valid range [1, 100000000]", a.censor_after);
    }
    if !(a.rel_tol.is_finite() && (0.0..1.0).contains(&a.rel_tol)) {
        bail!("--rel-tol {} is outside its valid range [0, 1)", a.rel_tol);
    }
    let roughness = parse_roughness(&a.terrain.terrain)?;
    let walker = build(&a.walker.model, &a.walker.set)?;
    let integrator = integrator_options(&a.walker)?;
    with_walker!(&walker, w => {
        ambler::gait::check_tiltable(w)?;
        let gait = start_gait(w, integrator, a.gait.as_deref())?;
        let spec = PassageSpec {
            start: gait.fixed_point.state,
            terrain: Terrain { roughness: roughness.clone(), seed: a.terrain.seed },
            max_steps: a.censor_after,
            walkers: a.walkers,
            batch: a.batch,
            rel_tol: a.rel_tol,
            min_falls: 10,
            integrator,
        };
        compute(w, &spec, &gait.name, a)
    })
}

fn compute<const N: usize, W: Walker<N>>(
    w: &W,
    spec: &PassageSpec<N>,
    gait: &str,
    a: &PassageArgs,
) -> Result<()> {
    let print = json!({
        "model": w.name(), "parameters": super::cycle::parameters_json(w), "start": spec.start.to_vec(),
        "terrain": a.terrain.terrain, "seed": spec.terrain.seed, "max_steps": spec.max_steps,
        "walkers": spec.walkers, "batch": spec.batch, "rel_tol": spec.rel_tol,
        "integrator": [spec.integrator.method.name().to_string(), spec.integrator.rtol.to_string(), spec.integrator.dt.to_string()],
    })
    .to_string();
    let (ckpt, done) = match &a.out {
        Some(p) => {
            let (c, d) = Checkpoint::open::<Passage>(checkpoint_path(p), "passage", &print, spec.walkers)?;
            (Some(c), d)
        }
        None => (None, Vec::new()),
    };
    let resumed = done.iter().filter(|d| d.is_some()).count();
    let progress = Progress::new("passage", spec.walkers, resumed);
    let started = std::time::Instant::now();
    let walks = first_passage(w, spec, a.threads, &done, &|i, p| {
        if let Some(c) = &ckpt {
            c.record(i, p);
        }
        progress.tick();
    })?;
    progress.finish();
    let seconds = started.elapsed().as_secs_f64();
    let stats = PassageStats::of(&walks);
    if let Some(path) = &a.out {
        let mut s = String::from("walker,steps,fell,cause\n");
        for (i, p) in walks.iter().enumerate() {
            let _ = writeln!(
                s,
                "{i},{},{},\"{}\"",
                p.steps,
                p.cause.is_some(),
                p.cause.as_deref().unwrap_or("").replace('"', "'")
            );
        }
        write_atomic(path, s.as_bytes())?;
        if let Some(c) = ckpt.filter(|_| !a.keep_checkpoint) {
            c.remove();
        }
    }
    let names = w.state_names();
    let summary = json!({
        "model": w.name(),
        "parameters": super::cycle::parameters_json(w),
        "terrain": {"distribution": spec.terrain.roughness.describe(), "sd": spec.terrain.roughness.sd(), "seed": spec.terrain.seed},
        "gait": gait,
        "start": names.iter().zip(spec.start).map(|(n, v)| (n.to_string(), json!(v))).collect::<serde_json::Map<_, _>>(),
        "walkers": stats.walkers,
        "falls": stats.falls,
        "censored": stats.censored,
        "max_steps": spec.max_steps,
        "steps": stats.steps,
        "mean_steps_to_failure": finite(stats.mean),
        "ci95": [finite(stats.ci_low), finite(stats.ci_high)],
        "causes": stats.causes,
        "histogram": histogram(&walks, 20).iter().map(|(lo, hi, n)| json!({"from": lo, "to": hi, "walkers": n})).collect::<Vec<_>>(),
        "resumed_walkers": resumed,
        "seconds": seconds,
    });
    if let Some(p) = &a.summary {
        write_atomic(p, serde_json::to_string_pretty(&summary)?.as_bytes())?;
    }
    let written = match &a.plot {
        Some(t) => {
            let title = format!("{}: survival on terrain {}", w.name(), spec.terrain.roughness.describe());
            write_figures(t, &[("survival".to_string(), survival_figure(&title, &walks, stats.mean))])?
        }
        None => Vec::new(),
    };
    if a.json {
        outln!("{}", serde_json::to_string_pretty(&summary)?);
        return Ok(());
    }
    outln!(
        "{}: first passage by Monte Carlo on terrain {} (seed {})",
        w.name(),
        spec.terrain.roughness.describe(),
        spec.terrain.seed
    );
    let start: Vec<String> = names.iter().zip(spec.start).map(|(n, v)| format!("{n} = {v:.10}")).collect();
    outln!("  from {}: {}", the_gait(gait), start.join(", "));
    outln!(
        "  walkers        {} ({} still walking after {} steps){}",
        stats.walkers,
        stats.censored,
        spec.max_steps,
        if resumed > 0 { format!(", {resumed} from the checkpoint") } else { String::new() }
    );
    outln!("  steps walked   {}", stats.steps);
    if stats.falls == 0 {
        outln!("  mean steps to failure: none fell; more than {} steps", stats.steps);
    } else {
        outln!(
            "  mean steps to failure  {:.2} (95% interval {:.2} to {:.2})",
            stats.mean,
            stats.ci_low,
            stats.ci_high
        );
    }
    for (cause, n) in &stats.causes {
        outln!("  {n:>8} fell ({}): {cause}", share(*n as f64, stats.walkers as f64));
    }
    for p in written {
        outln!("plot: {}", p.display());
    }
    Ok(())
}

/// JSON has no infinity: `null` for it.
pub fn finite(v: f64) -> serde_json::Value {
    if v.is_finite() { json!(v) } else { serde_json::Value::Null }
}
