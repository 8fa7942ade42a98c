//! `ambler simulate MODEL`: walk N steps, write a per-step CSV, the time series and plots.
//!
//! Steps and samples are written to their files as they are produced and the summary is
//! kept as running extremes, so memory does not grow with the number of steps (only
//! `--plot`, which draws the whole walk, keeps it, and is limited to [`MAX_PLOT_STEPS`]).

use super::output::{check_targets, num};
use super::plot::write_figures;
use super::start::start_state;
use super::{RunArgs, SimulateArgs, integrator_options};
use ambler::gait::collision_loss;
use ambler::hybrid::{Sample, StepRecord, Trajectory, simulate, simulate_streaming, switch_loss};
use ambler::io::{StagedFile, create_staged};
use ambler::num::Options;
use ambler::plots::{
    angles_figure, grf_figure, hip_path_figure, hip_sway_figure, phase_figure, timeline, yaw_roll_figure,
};
use ambler::walkers::{AnyWalker, Walker};
use ambler::with_walker;
use anyhow::{Context, Result, bail};
use std::io::Write;

/// Most samples in one step: a finer `--sample-dt` (or a step time limit this long) would
/// fill memory within a single step.
const MAX_SAMPLES_PER_STEP: f64 = 100_000.0;
/// Most rows of a time series: about 200 bytes each, so at most about 20 GB on disk.
const MAX_SAMPLE_ROWS: f64 = 1e8;
/// Most steps drawn by `--plot` (which keeps the whole walk in memory).
pub const MAX_PLOT_STEPS: usize = 10_000;

/// Check the walk's numbers and build the walker.
pub fn prepare(run: &RunArgs) -> Result<(AnyWalker, Options)> {
    if run.steps == 0 || run.steps > 10_000_000 {
        bail!("--steps {} is outside its valid range [1, 10000000]", run.steps);
    }
    Ok((super::build_walker(&run.walker.model, &run.walker.set)?, integrator_options(&run.walker)?))
}

/// Walk from the start the arguments give, recording samples every `sample_dt` if set.
pub fn walk<const N: usize, W: Walker<N>>(
    w: &W,
    options: Options,
    run: &RunArgs,
    sample_dt: Option<f64>,
) -> Result<(Trajectory<N>, String)> {
    if let Some(dt) = sample_dt {
        check_sample_dt(w, dt, "--sample-dt")?;
    }
    let (x0, origin) = start_state(w, options, &run.from, run.perturb.as_deref())?;
    Ok((simulate(w, options, &x0, run.steps, w.step_time_limit(), sample_dt), origin))
}

/// Refuse a sampling interval that could give more than [`MAX_SAMPLES_PER_STEP`] samples in
/// one step (which may last up to the walker's step time limit).
fn check_sample_dt<const N: usize, W: Walker<N>>(w: &W, dt: f64, flag: &str) -> Result<()> {
    let limit = w.step_time_limit();
    if limit / dt > MAX_SAMPLES_PER_STEP {
        bail!(
            "{flag} {} could give {} samples in one step (a step may last up to {} {} here); at most {MAX_SAMPLES_PER_STEP}: give {flag} {} or more",
            ambler::io::shortest(dt),
            ambler::io::shortest((limit / dt).ceil()),
            ambler::io::shortest(limit),
            w.units().time,
            ambler::io::shortest(limit / MAX_SAMPLES_PER_STEP)
        );
    }
    Ok(())
}

pub fn run(a: &SimulateArgs) -> Result<()> {
    if !(a.sample_dt.is_finite() && a.sample_dt > 0.0) {
        bail!("--sample-dt {} must be a positive number", ambler::io::shortest(a.sample_dt));
    }
    check_targets([a.out.as_deref(), a.samples.as_deref()])?;
    if a.plot.is_some() && a.run.steps > MAX_PLOT_STEPS {
        bail!(
            "--plot draws the whole walk, at most {MAX_PLOT_STEPS} steps; --steps {} is more (write --out and --samples instead)",
            a.run.steps
        );
    }
    let (walker, options) = prepare(&a.run)?;
    with_walker!(&walker, w => report(w, options, a))
}

/// One CSV cell: the shortest form that reads back exactly, empty for a non-finite value.
fn cell(v: f64) -> String {
    if v.is_finite() { ambler::io::shortest(v) } else { String::new() }
}

/// The walk's summary, kept as it goes.
struct Summary<const N: usize> {
    completed: usize,
    walking_time: f64,
    first_period: f64,
    last_period: f64,
    last_state: [f64; N],
    /// `(min, max)` of each extra sampled quantity over the completed steps.
    extra: Vec<(f64, f64)>,
    /// `(min, max)` of each heel-strike quantity.
    impact: Vec<(f64, f64)>,
    samples: usize,
}

fn widen(range: &mut (f64, f64), v: f64) {
    if v.is_finite() {
        *range = (range.0.min(v), range.1.max(v));
    }
}

/// The open output files of a walk and what their rows need from the steps before.
struct Writer<'a, const N: usize, W> {
    w: &'a W,
    steps: Option<StagedFile>,
    samples: Option<StagedFile>,
    /// Height of this step's stance foot above the first one's: each step moves the contact
    /// `step_length sin(slope)` down the slope.
    datum: f64,
    /// Time at the start of this step.
    t0: f64,
    /// Samples in the whole run so far.
    rows: f64,
    summary: Summary<N>,
}

impl<const N: usize, W: Walker<N>> Writer<'_, N, W> {
    /// Write a step's samples and its row, and fold them into the summary.
    fn step(&mut self, index: usize, record: Option<&StepRecord<N>>, inside: &[Sample<N>]) -> Result<()> {
        let w = self.w;
        let mut extremes = vec![(f64::INFINITY, f64::NEG_INFINITY); w.sample_columns().len()];
        for s in inside {
            let values = w.sample_values(s.mode, &s.state);
            for (e, &v) in extremes.iter_mut().zip(&values) {
                widen(e, v);
            }
            if let Some(f) = &mut self.samples {
                let mut row =
                    format!("{index},{},{},{}", cell(s.time), cell(self.t0 + s.time), w.mode_names()[s.mode]);
                for v in &s.state {
                    row.push(',');
                    row.push_str(&cell(*v));
                }
                row.push(',');
                row.push_str(&cell(w.energy(s.mode, &s.state) + w.weight() * self.datum));
                for v in values {
                    row.push(',');
                    row.push_str(&cell(v));
                }
                writeln!(f, "{row}").with_context(|| format!("cannot write {}", f.path().display()))?;
            }
        }
        self.summary.samples += inside.len();
        self.rows += inside.len() as f64;
        let Some(r) = record else { return Ok(()) };
        let impact = w.impact_values(r.end_mode, &r.pre_impact);
        if let Some(f) = &mut self.steps {
            let mut row = r.index.to_string();
            for v in &r.start {
                row.push(',');
                row.push_str(&cell(*v));
            }
            for v in [
                r.duration,
                r.energy_start + w.weight() * self.datum,
                collision_loss(w, r.end_mode, &r.pre_impact, &r.post_impact),
                switch_loss(&r.events),
                w.step_length(&r.pre_impact),
            ] {
                row.push(',');
                row.push_str(&cell(v));
            }
            for (lo, hi) in &extremes {
                row.push_str(&format!(",{},{}", cell(*lo), cell(*hi)));
            }
            for v in &impact {
                row.push(',');
                row.push_str(&cell(*v));
            }
            writeln!(f, "{row}").with_context(|| format!("cannot write {}", f.path().display()))?;
        }
        let s = &mut self.summary;
        if s.completed == 0 {
            s.first_period = r.duration;
        }
        s.completed += 1;
        s.walking_time += r.duration;
        s.last_period = r.duration;
        s.last_state = r.post_impact;
        for (e, x) in s.extra.iter_mut().zip(&extremes) {
            widen(e, x.0);
            widen(e, x.1);
        }
        for (e, &v) in s.impact.iter_mut().zip(&impact) {
            widen(e, v);
        }
        self.datum -= w.step_length(&r.pre_impact) * w.slope().sin();
        self.t0 += r.duration;
        Ok(())
    }
}

fn steps_header<const N: usize, W: Walker<N>>(w: &W) -> String {
    let (names, units, u) = (w.state_names(), w.state_units(), w.units());
    let mut csv = String::from("step");
    for i in 0..N {
        csv.push_str(&format!(",{} [{}]", names[i], units[i]));
    }
    csv.push_str(&format!(
        ",step_time [{t}],energy [{e}],collision_loss [{e}],switch_loss [{e}],step_length [{l}]",
        t = u.time,
        e = u.energy,
        l = u.length
    ));
    for c in w.sample_columns() {
        let (n, unit) = split_unit(&c);
        csv.push_str(&format!(",min_{n} [{unit}],max_{n} [{unit}]"));
    }
    for c in w.impact_columns() {
        csv.push_str(&format!(",{c}"));
    }
    csv
}

fn samples_header<const N: usize, W: Walker<N>>(w: &W) -> String {
    let (names, units, u) = (w.state_names(), w.state_units(), w.units());
    let mut csv = format!("step,time_in_step [{t}],time [{t}],mode", t = u.time);
    for i in 0..N {
        csv.push_str(&format!(",{} [{}]", names[i], units[i]));
    }
    csv.push_str(&format!(",energy [{}]", u.energy));
    for c in w.sample_columns() {
        csv.push_str(&format!(",{c}"));
    }
    csv
}

/// A staged CSV file with its header written.
fn open_csv(path: &std::path::Path, header: &str) -> Result<StagedFile> {
    let mut f = create_staged(path)?;
    writeln!(f, "{header}").with_context(|| format!("cannot write {}", path.display()))?;
    Ok(f)
}

fn report<const N: usize, W: Walker<N>>(w: &W, options: Options, a: &SimulateArgs) -> Result<()> {
    // walkers with extra quantities (ground reaction force, validity margins) are sampled
    // even without --samples, for their per-step extremes, at most MAX_SAMPLES_PER_STEP a step
    let extra = w.sample_columns();
    let impact = w.impact_columns();
    let asked = a.samples.is_some() || a.plot.is_some();
    if asked {
        check_sample_dt(w, a.sample_dt, "--sample-dt")?;
    }
    let sample_dt =
        if asked { a.sample_dt } else { a.sample_dt.max(w.step_time_limit() / MAX_SAMPLES_PER_STEP) };
    let sampled = asked || !extra.is_empty();
    let (x0, origin) = start_state(w, options, &a.run.from, a.run.perturb.as_deref())?;
    let mut out = Writer {
        w,
        steps: a.out.as_deref().map(|p| open_csv(p, &steps_header(w))).transpose()?,
        samples: a.samples.as_deref().map(|p| open_csv(p, &samples_header(w))).transpose()?,
        datum: 0.0,
        t0: 0.0,
        rows: 0.0,
        summary: Summary {
            completed: 0,
            walking_time: 0.0,
            first_period: 0.0,
            last_period: 0.0,
            last_state: x0,
            extra: vec![(f64::INFINITY, f64::NEG_INFINITY); extra.len()],
            impact: vec![(f64::INFINITY, f64::NEG_INFINITY); impact.len()],
            samples: 0,
        },
    };
    let mut kept = a.plot.is_some().then(|| Trajectory {
        steps: Vec::new(),
        samples: Vec::new(),
        outcome: ambler::hybrid::Outcome::Completed { steps: 0 },
        final_state: x0,
    });
    let mut failure = None;
    let time_limit = w.step_time_limit();
    let steps = a.run.steps;
    let (outcome, final_state) = simulate_streaming(
        w,
        options,
        &x0,
        steps,
        time_limit,
        sampled.then_some(sample_dt),
        |index, record, inside| {
            if failure.is_some() {
                return;
            }
            if let Err(e) = out.step(index, record, inside) {
                failure = Some(e);
                return;
            }
            if index == 0 && a.samples.is_some() {
                let estimate = out.rows * steps as f64;
                if estimate > MAX_SAMPLE_ROWS {
                    failure = Some(anyhow::anyhow!(
                        "--samples would hold about {} rows ({} a step for {steps} steps); at most {MAX_SAMPLE_ROWS}: give a larger --sample-dt or fewer --steps",
                        ambler::io::shortest(estimate),
                        out.rows
                    ));
                }
            }
            if let Some(t) = &mut kept {
                t.samples.extend(inside.iter().cloned().map(|s| (index, s)));
                if let Some(r) = record {
                    t.steps.push(r.clone());
                }
            }
        },
    );
    if let Some(e) = failure {
        return Err(e);
    }
    for f in [out.steps.take(), out.samples.take()].into_iter().flatten() {
        f.finish()?;
    }
    let written = match (&a.plot, kept) {
        (Some(target), Some(mut traj)) => {
            traj.outcome = outcome.clone();
            traj.final_state = final_state;
            let tl = timeline(w, &traj);
            let mut figs = vec![
                ("angles".into(), angles_figure(w, &tl)),
                ("phase".into(), phase_figure(w, &tl)),
                ("hip-path".into(), hip_path_figure(w, &tl)),
                ("ground-reaction".into(), grf_figure(w, &tl)),
            ];
            if let Some(walk) = &tl.walk3d {
                figs.push(("hip-sway".into(), hip_sway_figure(w, walk)));
                figs.push(("yaw-roll".into(), yaw_roll_figure(w, walk)));
            }
            write_figures(target, &figs)?
        }
        _ => Vec::new(),
    };
    let s = &out.summary;
    let names = w.state_names();
    let units = w.state_units();
    let u = w.units();
    outln!("{}: {} steps from {origin}", w.name(), a.run.steps);
    outln!("outcome: {outcome}");
    if s.completed > 0 {
        outln!("steps completed: {}, walking time {} {}", s.completed, num(s.walking_time), u.time);
        outln!(
            "first step period {} {}, last {} {}",
            num(s.first_period),
            u.time,
            num(s.last_period),
            u.time
        );
        outln!("state after the last {}:", w.section());
        for i in 0..N {
            outln!("  {:<14} {:>18}  {}", names[i], num(s.last_state[i]), units[i]);
        }
    }
    if (!extra.is_empty() || !impact.is_empty()) && s.completed > 0 {
        if extra.is_empty() {
            outln!("over the steps completed:");
        } else {
            outln!(
                "over the steps completed (sampled every {} {}):",
                ambler::io::shortest(sample_dt),
                u.time
            );
        }
        for (c, (lo, hi)) in extra.iter().zip(&s.extra) {
            if lo.is_finite() {
                outln!("  {:<34} min {:>14}  max {:>14}", c, num(*lo), num(*hi));
            }
        }
        for (c, (lo, hi)) in impact.iter().zip(&s.impact) {
            if lo.is_finite() {
                outln!("  {:<34} min {:>14}  max {:>14}", c, num(*lo), num(*hi));
            }
        }
    }
    if let Some(p) = &a.out {
        outln!("per-step CSV: {}", p.display());
    }
    if let Some(p) = &a.samples {
        outln!("time series CSV: {} ({} samples)", p.display(), s.samples);
    }
    for p in written {
        outln!("plot: {}", p.display());
    }
    Ok(())
}

/// The name of a column `name [unit]` without its unit, and the unit.
fn split_unit(c: &str) -> (&str, &str) {
    c.split_once(" [").map_or((c, ""), |(n, u)| (n, u.trim_end_matches(']')))
}
