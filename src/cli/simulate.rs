//! `ambler simulate MODEL`: walk N steps, write a per-step CSV, the time series and plots.

use super::output::{num, write_atomic};
use super::plot::write_figures;
use super::start::start_state;
use super::{RunArgs, SimulateArgs, integrator_options};
use ambler::gait::collision_loss;
use ambler::hybrid::{StepRecord, Trajectory, simulate, switch_loss};
use ambler::num::Options;
use ambler::plots::{angles_figure, grf_figure, hip_path_figure, phase_figure, timeline};
use ambler::walkers::{AnyWalker, Walker};
use ambler::with_walker;
use anyhow::{Result, bail};
use std::fmt::Write as _;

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
    let (x0, origin) = start_state(w, options, &run.from, run.perturb.as_deref())?;
    Ok((simulate(w, options, &x0, run.steps, w.step_time_limit(), sample_dt), origin))
}

pub fn run(a: &SimulateArgs) -> Result<()> {
    if !(a.sample_dt.is_finite() && a.sample_dt > 0.0) {
        bail!("--sample-dt {} must be a positive number", a.sample_dt);
    }
    let (walker, options) = prepare(&a.run)?;
    with_walker!(&walker, w => report(w, options, a))
}

fn report<const N: usize, W: Walker<N>>(w: &W, options: Options, a: &SimulateArgs) -> Result<()> {
    // walkers with extra quantities (ground reaction force, validity margins) are sampled
    // even without --samples, for their per-step extremes
    let extra = w.sample_columns();
    let impact = w.impact_columns();
    let sampled = a.samples.is_some() || a.plot.is_some() || !extra.is_empty();
    let (traj, origin) = walk(w, options, &a.run, sampled.then_some(a.sample_dt))?;
    let extremes = step_extremes(w, &traj, extra.len());
    if let Some(path) = &a.out {
        write_atomic(path, steps_csv(w, &traj, &extremes).as_bytes())?;
    }
    if let Some(path) = &a.samples {
        write_atomic(path, samples_csv(w, &traj).as_bytes())?;
    }
    let written = match &a.plot {
        Some(target) => {
            let tl = timeline(w, &traj);
            write_figures(
                target,
                &[
                    ("angles".into(), angles_figure(w, &tl)),
                    ("phase".into(), phase_figure(w, &tl)),
                    ("hip-path".into(), hip_path_figure(w, &tl)),
                    ("ground-reaction".into(), grf_figure(w, &tl)),
                ],
            )?
        }
        None => Vec::new(),
    };
    let names = w.state_names();
    let units = w.state_units();
    let u = w.units();
    println!("{}: {} steps from {origin}", w.name(), a.run.steps);
    println!("outcome: {}", traj.outcome);
    if let (Some(first), Some(last)) = (traj.steps.first(), traj.steps.last()) {
        let total: f64 = traj.steps.iter().map(|r| r.duration).sum();
        println!("steps completed: {}, walking time {} {}", traj.steps.len(), num(total), u.time);
        println!(
            "first step period {} {}, last {} {}",
            num(first.duration),
            u.time,
            num(last.duration),
            u.time
        );
        println!("state after the last heel strike:");
        for i in 0..N {
            println!("  {:<14} {:>18}  {}", names[i], num(last.post_impact[i]), units[i]);
        }
    }
    if (!extra.is_empty() || !impact.is_empty()) && !traj.steps.is_empty() {
        if extra.is_empty() {
            println!("over the steps completed:");
        } else {
            println!("over the steps completed (sampled every {} {}):", a.sample_dt, u.time);
        }
        let done = &extremes[..traj.steps.len()];
        for (i, c) in extra.iter().enumerate() {
            let lo = done.iter().map(|r| r[i].0).fold(f64::INFINITY, f64::min);
            let hi = done.iter().map(|r| r[i].1).fold(f64::NEG_INFINITY, f64::max);
            if lo.is_finite() {
                println!("  {:<34} min {:>14}  max {:>14}", c, num(lo), num(hi));
            }
        }
        for (i, c) in impact.iter().enumerate() {
            let vals: Vec<f64> =
                traj.steps.iter().map(|r| w.impact_values(r.end_mode, &r.pre_impact)[i]).collect();
            let lo = vals.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = vals.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            println!("  {:<34} min {:>14}  max {:>14}", c, num(lo), num(hi));
        }
    }
    if let Some(p) = &a.out {
        println!("per-step CSV: {}", p.display());
    }
    if let Some(p) = &a.samples {
        println!("time series CSV: {} ({} samples)", p.display(), traj.samples.len());
    }
    for p in written {
        println!("plot: {}", p.display());
    }
    Ok(())
}

/// Per step, the `(min, max)` of each of the walker's extra quantities over its samples.
fn step_extremes<const N: usize, W: Walker<N>>(
    w: &W,
    traj: &Trajectory<N>,
    count: usize,
) -> Vec<Vec<(f64, f64)>> {
    let mut extremes = vec![vec![(f64::INFINITY, f64::NEG_INFINITY); count]; traj.steps.len() + 1];
    if count > 0 {
        for (step, s) in &traj.samples {
            if let Some(row) = extremes.get_mut(*step) {
                for (e, v) in row.iter_mut().zip(w.sample_values(s.mode, &s.state)) {
                    if v.is_finite() {
                        *e = (e.0.min(v), e.1.max(v));
                    }
                }
            }
        }
    }
    extremes
}

/// The name of a column `name [unit]` without its unit, and the unit.
fn split_unit(c: &str) -> (&str, &str) {
    c.split_once(" [").map_or((c, ""), |(n, u)| (n, u.trim_end_matches(']')))
}

fn steps_csv<const N: usize, W: Walker<N>>(
    w: &W,
    traj: &Trajectory<N>,
    extremes: &[Vec<(f64, f64)>],
) -> String {
    let names = w.state_names();
    let units = w.state_units();
    let u = w.units();
    let mut csv = String::from("step");
    for i in 0..N {
        let _ = write!(csv, ",{} [{}]", names[i], units[i]);
    }
    let _ = write!(
        csv,
        ",step_time [{t}],energy [{e}],collision_loss [{e}],switch_loss [{e}],step_length [{l}]",
        t = u.time,
        e = u.energy,
        l = u.length
    );
    for c in w.sample_columns() {
        let (n, unit) = split_unit(&c);
        let _ = write!(csv, ",min_{n} [{unit}],max_{n} [{unit}]");
    }
    for c in w.impact_columns() {
        let _ = write!(csv, ",{c}");
    }
    csv.push('\n');
    let datum = stance_foot_heights(w, &traj.steps);
    for r in &traj.steps {
        let _ = write!(csv, "{}", r.index);
        for v in &r.start {
            let _ = write!(csv, ",{v:.17e}");
        }
        let _ = write!(
            csv,
            ",{:.17e},{:.17e},{:.17e},{:.17e},{:.17e}",
            r.duration,
            r.energy_start + w.weight() * datum[r.index],
            collision_loss(w, r.end_mode, &r.pre_impact, &r.post_impact),
            switch_loss(&r.events),
            w.step_length(&r.pre_impact)
        );
        for (lo, hi) in &extremes[r.index] {
            let _ = write!(csv, ",{lo:.10e},{hi:.10e}");
        }
        for v in w.impact_values(r.end_mode, &r.pre_impact) {
            let _ = write!(csv, ",{v:.10e}");
        }
        csv.push('\n');
    }
    csv
}

fn samples_csv<const N: usize, W: Walker<N>>(w: &W, traj: &Trajectory<N>) -> String {
    let names = w.state_names();
    let units = w.state_units();
    let u = w.units();
    let mut csv = format!("step,time_in_step [{t}],time [{t}],mode", t = u.time);
    for i in 0..N {
        let _ = write!(csv, ",{} [{}]", names[i], units[i]);
    }
    let _ = write!(csv, ",energy [{}]", u.energy);
    for c in w.sample_columns() {
        let _ = write!(csv, ",{c}");
    }
    csv.push('\n');
    let datum = stance_foot_heights(w, &traj.steps);
    let mut t0 = 0.0;
    let mut last_step = 0;
    for (step, s) in &traj.samples {
        if *step != last_step {
            t0 += traj.steps.get(last_step).map_or(0.0, |r| r.duration);
            last_step = *step;
        }
        let _ = write!(csv, "{step},{:.10e},{:.10e},{}", s.time, t0 + s.time, w.mode_names()[s.mode]);
        for v in &s.state {
            let _ = write!(csv, ",{v:.12e}");
        }
        let h = datum.get(*step).copied().unwrap_or(*datum.last().unwrap_or(&0.0));
        let _ = write!(csv, ",{:.12e}", w.energy(s.mode, &s.state) + w.weight() * h);
        for v in w.sample_values(s.mode, &s.state) {
            let _ = write!(csv, ",{v:.12e}");
        }
        csv.push('\n');
    }
    csv
}

/// Height of each step's stance foot above the first one's: every step moves the contact
/// `step_length sin(slope)` down the slope.
fn stance_foot_heights<const N: usize, W: Walker<N>>(w: &W, steps: &[StepRecord<N>]) -> Vec<f64> {
    let mut h = vec![0.0];
    for r in steps {
        let last = *h.last().unwrap_or(&0.0);
        h.push(last - w.step_length(&r.pre_impact) * w.slope().sin());
    }
    h
}
