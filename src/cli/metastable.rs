//! `ambler metastable MODEL --x NAME:LO:HI --y NAME:LO:HI --terrain normal:SD`: the Markov
//! chain of Byl & Tedrake (2009) on a grid of start-of-step states, its second eigenvalue,
//! mean first-passage time and metastable distribution; rows resumable from a checkpoint.

use super::basin::parse_axis;
use super::grid::parse_grid;
use super::output::write_atomic;
use super::passage::finite;
use super::plot::write_figures;
use super::progress::Progress;
use super::terrain::{
    Checkpoint, TerrainArgs, base_state, checkpoint_path, parse_roughness, start_gait, the_gait,
};
use super::{WalkerArgs, integrator_options};
use ambler::gait::{ChainSpec, Metastable, Roughness, Row, metastable, transition_rows};
use ambler::num::Options;
use ambler::plots::metastable_map;
use ambler::walkers::{Walker, build};
use ambler::with_walker;
use anyhow::{Result, bail};
use clap::Args;
use serde_json::{Value, json};
use std::fmt::Write as _;
use std::path::PathBuf;

/// The chain's options shared with `ambler roughness`.
#[derive(Args, Debug, Clone)]
pub struct ChainArgs {
    /// Horizontal axis of the grid: a state variable and its range, `NAME:LO:HI` (needed by
    /// the chain).
    #[arg(long, allow_hyphen_values = true)]
    pub x: Option<String>,
    /// Vertical axis, `NAME:LO:HI` (needed by the chain).
    #[arg(long, allow_hyphen_values = true)]
    pub y: Option<String>,
    /// Grid points along x and y, `NxM`.
    #[arg(long, default_value = "50x50")]
    pub grid: String,
    /// Terrain bins per grid point (stride evaluations per point, before bisection).
    #[arg(long, default_value_t = 20)]
    pub samples: usize,
    /// A normal terrain's bins reach this many standard deviations either side.
    #[arg(long, default_value_t = 5.0)]
    pub span: f64,
    /// Bisection steps locating each fall boundary in the slope change (0: none).
    #[arg(long, default_value_t = 8)]
    pub bisections: usize,
    /// The other state variables, `NAME=VALUE,...` (default: the gait's, completed by the
    /// walker's impact relations).
    #[arg(long)]
    pub at: Option<String>,
    /// The gait whose state fills the other variables and starts the iteration (default:
    /// the first stable one).
    #[arg(long)]
    pub gait: Option<String>,
    /// Threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
}

/// `ambler metastable` options.
#[derive(Args, Debug)]
pub struct MetastableArgs {
    #[command(flatten)]
    pub walker: WalkerArgs,
    #[command(flatten)]
    pub terrain: TerrainArgs,
    #[command(flatten)]
    pub chain: ChainArgs,
    /// Write the grid (CSV: x, y, metastable probability, fall probability) here; finished
    /// rows are kept in `FILE.checkpoint` until the end, so an interrupted run resumes.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write the JSON summary here.
    #[arg(long)]
    pub summary: Option<PathBuf>,
    /// Print the JSON summary instead of the text one.
    #[arg(long)]
    pub json: bool,
    /// Draw the metastable distribution: a .svg/.png file or a folder.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Leave the checkpoint in place at the end (for testing resumption).
    #[arg(long, hide = true)]
    pub keep_checkpoint: bool,
}

/// Power-iteration limits.
pub const MAX_ITERATIONS: usize = 100_000;
pub const TOLERANCE: f64 = 1e-12;

/// A chain ready to build: the spec and the grid point nearest the gait.
pub struct Prepared<const N: usize> {
    pub spec: ChainSpec<N>,
    pub gait_name: String,
    pub gait_point: usize,
}

pub fn prepare<const N: usize, W: Walker<N>>(
    w: &W,
    c: &ChainArgs,
    roughness: Roughness,
    integrator: Options,
) -> Result<Prepared<N>> {
    ambler::gait::check_tiltable(w)?;
    let (nx, ny) = parse_grid(&c.grid, 2000, "100x100")?;
    if let Some(t) = c.threads
        && !(1..=1024).contains(&t)
    {
        bail!("--threads {t} is outside its valid range [1, 1024]");
    }
    if !(1..=10_000).contains(&c.samples) {
        bail!("--samples {} is outside its valid range [1, 10000]", c.samples);
    }
    if !(c.span.is_finite() && (0.5..=10.0).contains(&c.span)) {
        bail!("--span {} is outside its valid range [0.5, 10]", c.span);
    }
    if c.bisections > 60 {
        bail!("--bisections {} is outside its valid range [0, 60]", c.bisections);
    }
    let (Some(xt), Some(yt)) = (&c.x, &c.y) else {
        bail!(
            "the Markov chain needs its grid: give --x NAME:LO:HI and --y NAME:LO:HI (for example --x theta:0.2:0.6 --y theta_dot:-0.8:-0.2)"
        );
    };
    let x = parse_axis(w, "x", xt, nx)?;
    let y = parse_axis(w, "y", yt, ny)?;
    if x.index == y.index {
        bail!("--x and --y are both '{}': choose two different state variables", w.state_names()[x.index]);
    }
    let gait = start_gait(w, integrator, c.gait.as_deref())?;
    let base = base_state(w, &gait.fixed_point.state, c.at.as_deref())?;
    let spec = ChainSpec {
        x,
        y,
        base,
        roughness,
        samples: c.samples,
        span: c.span,
        bisections: c.bisections,
        integrator,
    };
    let nearest = |ax: &ambler::gait::Axis, v: f64| -> usize {
        if ax.cells == 1 {
            0
        } else {
            (((v - ax.lo) / (ax.hi - ax.lo) * (ax.cells - 1) as f64)
                .round()
                .clamp(0.0, (ax.cells - 1) as f64)) as usize
        }
    };
    let s = gait.fixed_point.state;
    let gait_point = nearest(&spec.y, s[spec.y.index]) * spec.x.cells + nearest(&spec.x, s[spec.x.index]);
    Ok(Prepared { spec, gait_name: gait.name, gait_point })
}

/// The chain's metastable behaviour from its rows, started at the gait's grid point.
pub fn solve(rows: &[Row], gait_point: usize) -> Metastable {
    let mut start = vec![0.0; rows.len()];
    start[gait_point] = 1.0;
    metastable(rows, &start, MAX_ITERATIONS, TOLERANCE)
}

pub fn run(a: &MetastableArgs) -> Result<()> {
    let roughness = parse_roughness(&a.terrain.terrain)?;
    let walker = build(&a.walker.model, &a.walker.set)?;
    let integrator = integrator_options(&a.walker)?;
    with_walker!(&walker, w => {
        let p = prepare(w, &a.chain, roughness.clone(), integrator)?;
        compute(w, &p, a)
    })
}

fn fingerprint<const N: usize, W: Walker<N>>(w: &W, s: &ChainSpec<N>, terrain: &str) -> String {
    json!({
        "model": w.name(), "parameters": super::cycle::parameters_json(w),
        "x": s.x, "y": s.y, "base": s.base.to_vec(), "terrain": terrain,
        "samples": s.samples, "span": s.span, "bisections": s.bisections,
        "integrator": [s.integrator.method.name().to_string(), s.integrator.rtol.to_string(), s.integrator.dt.to_string()],
    })
    .to_string()
}

fn compute<const N: usize, W: Walker<N>>(w: &W, p: &Prepared<N>, a: &MetastableArgs) -> Result<()> {
    let spec = &p.spec;
    let (ckpt, done) = match &a.out {
        Some(path) => {
            let print = fingerprint(w, spec, &a.terrain.terrain);
            let (c, d) = Checkpoint::open::<Row>(checkpoint_path(path), "metastable", &print, spec.len())?;
            (Some(c), d)
        }
        None => (None, Vec::new()),
    };
    let resumed = done.iter().filter(|d| d.is_some()).count();
    let progress = Progress::new("metastable", spec.len(), resumed);
    let started = std::time::Instant::now();
    let rows = transition_rows(w, spec, a.chain.threads, &done, &|i, r| {
        if let Some(c) = &ckpt {
            c.record(i, r);
        }
        progress.tick();
    })?;
    progress.finish();
    let build_seconds = started.elapsed().as_secs_f64();
    let m = solve(&rows, p.gait_point);
    let seconds = started.elapsed().as_secs_f64();
    let names = w.state_names();
    let (xn, yn) = (names[spec.x.index], names[spec.y.index]);
    if let Some(path) = &a.out {
        let mut s = format!("{xn},{yn},metastable_probability,fall_probability,off_grid_probability\n");
        for (i, (r, q)) in rows.iter().zip(&m.distribution).enumerate() {
            let (x, y) = spec.coordinates(i);
            let _ = writeln!(s, "{x},{y},{q:e},{:e},{:e}", r.fall, r.off_grid);
        }
        write_atomic(path, s.as_bytes())?;
        if let Some(c) = ckpt.filter(|_| !a.keep_checkpoint) {
            c.remove();
        }
    }
    let summary = summary_json(w, p, &m, &rows);
    let mut summary = summary;
    summary["resumed_rows"] = json!(resumed);
    summary["seconds"] = json!(seconds);
    summary["build_seconds"] = json!(build_seconds);
    if let Some(path) = &a.summary {
        write_atomic(path, serde_json::to_string_pretty(&summary)?.as_bytes())?;
    }
    let written = match &a.plot {
        Some(t) => {
            let title =
                format!("{}: metastable distribution, terrain {}", w.name(), spec.roughness.describe());
            let map = metastable_map(&title, &spec.x, &spec.y, (xn, yn), &m.distribution);
            write_figures(t, &[("metastable".to_string(), map)])?
        }
        None => Vec::new(),
    };
    if a.json {
        outln!("{}", serde_json::to_string_pretty(&summary)?);
        return Ok(());
    }
    outln!(
        "{}: Markov chain on terrain {} over {xn} in [{}, {}] x {yn} in [{}, {}], {}x{} points, {} terrain bins each",
        w.name(),
        spec.roughness.describe(),
        spec.x.lo,
        spec.x.hi,
        spec.y.lo,
        spec.y.hi,
        spec.x.cells,
        spec.y.cells,
        spec.samples
    );
    print_result(&m, &p.gait_name);
    if resumed > 0 {
        outln!("  {resumed} rows from the checkpoint");
    }
    for f in written {
        outln!("plot: {}", f.display());
    }
    Ok(())
}

/// The text summary of a solved chain.
pub fn print_result(m: &Metastable, gait: &str) {
    outln!("  second eigenvalue      {:.10}", m.eigenvalue);
    if m.mfpt.is_finite() {
        outln!("  mean steps to failure  {:.2} (1 / (1 - lambda_2))", m.mfpt);
    } else {
        outln!("  mean steps to failure  infinite: no grid point can fall");
    }
    let peak = m.distribution.iter().copied().fold(0.0, f64::max);
    outln!("  metastable distribution: peak {peak:.4} per grid point; iteration from {}", the_gait(gait));
    outln!(
        "  off the grid per step   {:.2e}{}",
        m.off_grid,
        if m.off_grid > 1e-3 { " (widen the grid: states beyond it are moved to its edge)" } else { "" }
    );
    if !m.converged {
        outln!("  warning: the distribution had not settled after {} iterations", m.iterations);
    }
    for (c, q) in &m.causes {
        if *q >= 5e-5 {
            outln!("  falls {:>6.2}%: {c}", 100.0 * q);
        } else {
            outln!("  falls  <0.01%: {c}");
        }
    }
}

pub fn summary_json<const N: usize, W: Walker<N>>(
    w: &W,
    p: &Prepared<N>,
    m: &Metastable,
    rows: &[Row],
) -> Value {
    let s = &p.spec;
    let names = w.state_names();
    let stride_evaluations: usize = rows.len() * s.samples;
    json!({
        "model": w.name(),
        "parameters": super::cycle::parameters_json(w),
        "terrain": {"distribution": s.roughness.describe(), "sd": s.roughness.sd()},
        "x": {"variable": names[s.x.index], "lo": s.x.lo, "hi": s.x.hi, "points": s.x.cells},
        "y": {"variable": names[s.y.index], "lo": s.y.lo, "hi": s.y.hi, "points": s.y.cells},
        "base_state": names.iter().zip(s.base).map(|(n, v)| (n.to_string(), json!(v))).collect::<serde_json::Map<String, Value>>(),
        "samples": s.samples, "span": s.span, "bisections": s.bisections,
        "node_stride_evaluations": stride_evaluations,
        "gait": p.gait_name,
        "second_eigenvalue": m.eigenvalue,
        "mean_steps_to_failure": finite(m.mfpt),
        "off_grid_per_step": m.off_grid,
        "iterations": m.iterations,
        "converged": m.converged,
        "fall_causes": m.causes.iter().map(|(c, q)| json!({"cause": c, "fraction": q})).collect::<Vec<_>>(),
    })
}
