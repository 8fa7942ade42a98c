//! `ambler basin MODEL --x NAME:LO:HI --y NAME:LO:HI --grid NxM`: the basin of attraction on
//! a 2-D slice of start-of-step states, on all cores, resumable from a checkpoint.

use super::checkpoint::{self, Checkpoint};
use super::grid::parse_grid;
use super::output::write_atomic;
use super::plot::write_figures;
use super::progress::Progress;
use super::{WalkerArgs, integrator_options};
use ambler::gait::{
    Axis, BasinSpec, Cell, CellOutcome, basin, farthest_start, find_gaits, gait_attractors, spectral_radius,
    steps_to_settle,
};
use ambler::plots::basin_map;
use ambler::walkers::Walker;
use ambler::with_walker;
use anyhow::{Context, Result, bail};
use clap::Args;
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::PathBuf;
use std::sync::Mutex;

/// `ambler basin` options.
#[derive(Args, Debug)]
pub struct BasinArgs {
    #[command(flatten)]
    pub walker: WalkerArgs,
    /// Horizontal axis: a state variable and its range, `NAME:LO:HI`.
    #[arg(long, allow_hyphen_values = true)]
    pub x: String,
    /// Vertical axis, `NAME:LO:HI`.
    #[arg(long, allow_hyphen_values = true)]
    pub y: String,
    /// Cells along x and y, `NxM`.
    #[arg(long, default_value = "50x50")]
    pub grid: String,
    /// Most steps walked from each cell.
    #[arg(long, default_value_t = 50, allow_negative_numbers = true,
          value_parser = super::args::count_in("--steps", 1, 1_000_000))]
    pub steps: usize,
    /// The other state variables, `NAME=VALUE,...` (default: the stable gait's, completed by
    /// the walker's impact relations).
    #[arg(long)]
    pub at: Option<String>,
    /// Threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Write the cells (CSV) here; finished cells are kept in `FILE.checkpoint` until the end,
    /// so an interrupted run resumes where it stopped.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write the JSON summary here.
    #[arg(long)]
    pub summary: Option<PathBuf>,
    /// Draw the basin map (cells coloured by outcome, the gaits marked): a .svg/.png file or a
    /// folder.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print the JSON summary instead of the text one.
    #[arg(long)]
    pub json: bool,
    /// Leave the checkpoint in place at the end (for testing resumption).
    #[arg(long, hide = true)]
    pub keep_checkpoint: bool,
}

pub fn parse_axis<const N: usize, W: Walker<N>>(w: &W, flag: &str, text: &str, cells: usize) -> Result<Axis> {
    let names = w.state_names();
    let parts: Vec<&str> = text.split(':').collect();
    let [name, lo, hi] = parts[..] else {
        bail!("--{flag} '{text}' is not NAME:LO:HI (for example theta:0.1:0.3)");
    };
    let Some(index) = names.iter().position(|n| *n == name.trim()) else {
        bail!(
            "--{flag}: {} has no state variable '{}'; its state is: {}",
            w.name(),
            name.trim(),
            names.join(", ")
        );
    };
    let num = |s: &str| -> Result<f64> {
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .with_context(|| format!("--{flag}: '{s}' is not a finite number"))
    };
    let (lo, hi) = (num(lo)?, num(hi)?);
    if lo >= hi {
        bail!("--{flag}: LO = {lo} must be less than HI = {hi}");
    }
    Ok(Axis { index, lo, hi, cells })
}

/// Most cells in a basin: each is held in memory (about 150 bytes) until the map is written.
const MAX_CELLS: usize = 4_000_000;

pub fn run(a: &BasinArgs) -> Result<()> {
    super::output::check_targets([a.out.as_deref(), a.summary.as_deref()])?;
    let (nx, ny) = parse_grid(&a.grid, 10_000, "100x100")?;
    if nx * ny > MAX_CELLS {
        bail!(
            "--grid {}x{} is {} cells; a basin holds at most {MAX_CELLS} in memory: give a coarser grid or split the slice",
            nx,
            ny,
            nx * ny
        );
    }
    if !(1..=1_000_000).contains(&a.steps) {
        bail!("--steps {} is outside its valid range [1, 1000000]", a.steps);
    }
    if let Some(t) = a.threads
        && !(1..=1024).contains(&t)
    {
        bail!("--threads {t} is outside its valid range [1, 1024]");
    }
    let walker = super::build_walker(&a.walker.model, &a.walker.set)?;
    let integrator = integrator_options(&a.walker)?;
    with_walker!(&walker, w => prepare(w, a, (nx, ny), integrator))
}

fn prepare<const N: usize, W: Walker<N>>(
    w: &W,
    a: &BasinArgs,
    (nx, ny): (usize, usize),
    integrator: ambler::num::Options,
) -> Result<()> {
    let x = parse_axis(w, "x", &a.x, nx)?;
    let y = parse_axis(w, "y", &a.y, ny)?;
    if x.index == y.index {
        bail!("--x and --y are both '{}': choose two different state variables", w.state_names()[x.index]);
    }
    let search = find_gaits(w, integrator);
    let given = a.at.as_deref().map(|t| super::start::parse_state(w, t, false)).transpose()?;
    let gait = search.gaits.iter().find(|g| g.stable).or(search.gaits.first());
    let mut base = [0.0; N];
    for (i, b) in base.iter_mut().enumerate() {
        *b = match (given.as_ref().and_then(|g| g[i]), gait) {
            (Some(v), _) => v,
            (None, Some(g)) => g.fixed_point.state[i],
            (None, None) if i == x.index || i == y.index => 0.0,
            (None, None) => bail!(
                "no gait of {} to take '{}' from; give the other state variables with --at NAME=VALUE,...",
                w.name(),
                w.state_names()[i]
            ),
        };
    }
    let spec =
        BasinSpec { x, y, base, steps: a.steps, attractors: gait_attractors(&search.gaits), integrator };
    // the slowest of the stable gaits, for the hint on undecided cells
    let settle = search
        .gaits
        .iter()
        .filter(|g| g.stable)
        .map(|g| {
            let radius = spectral_radius(&g.modes);
            let steps = steps_to_settle(radius, farthest_start(&spec, &g.fixed_point.state));
            Settle { name: g.name.clone(), radius, steps }
        })
        .max_by(|p, q| p.radius.total_cmp(&q.radius));
    compute(w, &spec, a, settle)
}

/// How long the slowest stable gait takes to draw in the slice's farthest start.
struct Settle {
    name: String,
    radius: f64,
    steps: Option<usize>,
}

fn fingerprint<const N: usize, W: Walker<N>>(w: &W, s: &BasinSpec<N>) -> String {
    json!({
        "model": w.name(),
        "parameters": super::cycle::parameters_json(w),
        "x": s.x, "y": s.y, "base": s.base.to_vec(), "steps": s.steps,
        "attractors": s.attractors.iter().map(|a| (a.name.clone(), a.points.iter().map(|p| p.to_vec()).collect::<Vec<_>>())).collect::<Vec<_>>(),
        "integrator": [s.integrator.method.name().to_string(), s.integrator.rtol.to_string(), s.integrator.atol.to_string(), s.integrator.dt.to_string()],
    })
    .to_string()
}

fn compute<const N: usize, W: Walker<N>>(
    w: &W,
    spec: &BasinSpec<N>,
    a: &BasinArgs,
    settle: Option<Settle>,
) -> Result<()> {
    let print = fingerprint(w, spec);
    let ckpt = a.out.as_deref().map(checkpoint::path_for);
    let (file, done) = match &ckpt {
        Some(p) => {
            let (c, done) = Checkpoint::open::<Cell>(p, &print, spec.len())?;
            (Some(Mutex::new(c)), done)
        }
        None => (None, Vec::new()),
    };
    let resumed = done.iter().filter(|c| c.is_some()).count();
    let progress = Progress::new("basin", spec.len(), resumed);
    let started = std::time::Instant::now();
    let failed = Mutex::new(None);
    let on_cell = |i: usize, c: &Cell| {
        if let Some(f) = &file
            && let Ok(mut f) = f.lock()
            && let Err(e) = f.record(i, c)
            && let Ok(mut slot) = failed.lock()
        {
            slot.get_or_insert(e);
        }
        progress.tick();
    };
    let cells = basin(w, spec, a.threads, &done, &on_cell);
    progress.finish();
    if let Some(e) = failed.into_inner().unwrap_or_else(|p| p.into_inner()) {
        return Err(e);
    }
    let seconds = started.elapsed().as_secs_f64();
    let names = w.state_names();
    let label = |c: &Cell| -> (String, String) {
        match &c.outcome {
            CellOutcome::Converged { attractor: Some(k), .. } => {
                ("converged".into(), spec.attractors[*k].name.clone())
            }
            CellOutcome::Converged { period, .. } => ("converged".into(), format!("period-{period} cycle")),
            CellOutcome::Fell { guard } => ("fell".into(), guard.clone()),
            CellOutcome::Failed { reason } => ("failed".into(), reason.clone()),
            CellOutcome::Undecided => ("undecided".into(), String::new()),
        }
    };
    if let Some(path) = &a.out {
        let units = w.state_units();
        let mut s = format!(
            "{} [{}],{} [{}],outcome,gait,period_multiple,steps,detail\n",
            names[spec.x.index], units[spec.x.index], names[spec.y.index], units[spec.y.index]
        );
        for (i, c) in cells.iter().enumerate() {
            let (x, y) = spec.coordinates(i);
            let (outcome, what) = label(c);
            let (gait, period, detail) = match &c.outcome {
                CellOutcome::Converged { period, .. } => (what, period.to_string(), String::new()),
                _ => (String::new(), String::new(), what),
            };
            let (x, y) = (ambler::io::shortest(x), ambler::io::shortest(y));
            let _ =
                writeln!(s, "{x},{y},{outcome},{gait},{period},{},\"{}\"", c.steps, detail.replace('"', "'"));
        }
        write_atomic(path, s.as_bytes())?;
        drop(file);
        if let Some(p) = ckpt.as_ref().filter(|_| !a.keep_checkpoint) {
            // only once the cells are in place
            ambler::io::Transaction::remove_after_commit(p);
        }
    }
    let mut counts: BTreeMap<(String, String), usize> = BTreeMap::new();
    for c in &cells {
        *counts.entry(label(c)).or_default() += 1;
    }
    let summary = json!({
        "model": w.name(),
        "parameters": super::cycle::parameters_json(w),
        "x": {"variable": names[spec.x.index], "lo": spec.x.lo, "hi": spec.x.hi, "cells": spec.x.cells},
        "y": {"variable": names[spec.y.index], "lo": spec.y.lo, "hi": spec.y.hi, "cells": spec.y.cells},
        "base_state": names.iter().zip(spec.base).map(|(n, v)| (n.to_string(), json!(v))).collect::<serde_json::Map<String, Value>>(),
        "steps": spec.steps,
        "cells": cells.len(),
        "resumed_cells": resumed,
        "seconds": seconds,
        "outcomes": counts.iter().map(|((o, d), n)| json!({"outcome": o, "what": d, "cells": n, "fraction": *n as f64 / cells.len() as f64})).collect::<Vec<_>>(),
    });
    if let Some(p) = &a.summary {
        write_atomic(p, super::output::json_text(&summary)?.as_bytes())?;
    }
    let written = match &a.plot {
        Some(target) => {
            let names_owned: Vec<String> = spec.attractors.iter().map(|t| t.name.clone()).collect();
            let marks = spec
                .attractors
                .iter()
                .flat_map(|t| {
                    t.points.iter().map(move |p| (p[spec.x.index], p[spec.y.index], t.name.clone()))
                })
                .collect();
            let map =
                basin_map(w.name(), &spec.x, &spec.y, (names, w.section()), &names_owned, &cells, marks);
            write_figures(target, &[("basin".to_string(), map)])?
        }
        None => Vec::new(),
    };
    if a.json {
        outln!("{}", super::output::json_text(&summary)?);
        return Ok(());
    }
    outln!(
        "{}: basin of attraction over {} in [{}, {}] x {} in [{}, {}], {}x{} cells, up to {} steps each ({:.2} s{})",
        w.name(),
        names[spec.x.index],
        spec.x.lo,
        spec.x.hi,
        names[spec.y.index],
        spec.y.lo,
        spec.y.hi,
        spec.x.cells,
        spec.y.cells,
        spec.steps,
        seconds,
        if resumed > 0 { format!(", {resumed} cells from the checkpoint") } else { String::new() }
    );
    for ((o, d), n) in &counts {
        outln!(
            "  {:>8} cells ({:>6.2}%)  {o}{}",
            n,
            100.0 * *n as f64 / cells.len() as f64,
            if d.is_empty() { String::new() } else { format!(": {d}") }
        );
    }
    let undecided = cells.iter().filter(|c| c.outcome == CellOutcome::Undecided).count();
    if let Some(Settle { name, radius, steps: Some(n) }) = &settle
        && undecided > 0
        && *n > spec.steps
    {
        outln!(
            "  the {name} gait's largest multiplier has modulus {radius:.4}: the farthest start of the slice needs \
             about {n} steps to come within 1e-6 of it; --steps {n} or more would decide more cells"
        );
    }
    if spec.x.cells <= 100 && spec.y.cells <= 60 {
        print_map(spec, &cells);
    }
    for p in written {
        outln!("plot: {}", p.display());
    }
    Ok(())
}

/// A character map, y up: a letter per gait, a digit for other cycles, `.` fell, `?` undecided.
fn print_map<const N: usize>(spec: &BasinSpec<N>, cells: &[Cell]) {
    outln!();
    for (k, a) in spec.attractors.iter().enumerate() {
        let name = if a.name == "gait" { "gait".to_string() } else { format!("{} gait", a.name) };
        outln!("  {} = converged to the {name}", (b'A' + k as u8) as char);
    }
    outln!("  digit = other period-k cycle (k mod 10), . = fell, ! = failed, ? = undecided");
    for row in (0..spec.y.cells).rev() {
        let line: String = (0..spec.x.cells)
            .map(|col| match &cells[row * spec.x.cells + col].outcome {
                CellOutcome::Converged { attractor: Some(k), .. } => (b'A' + (*k as u8 % 26)) as char,
                CellOutcome::Converged { period, .. } => {
                    char::from_digit((*period % 10) as u32, 10).unwrap_or('#')
                }
                CellOutcome::Fell { .. } => '.',
                CellOutcome::Failed { .. } => '!',
                CellOutcome::Undecided => '?',
            })
            .collect();
        outln!("  |{line}|");
    }
}
