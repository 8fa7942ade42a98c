//! `ambler ballistic MODEL --length L --time T`: the swing of a step as a boundary-value
//! problem (Mochon and McMahon 1980), one step or a grid of step lengths and times: on the
//! compass gait's stiff legs (`compass`, `compass-hussain`), or with a free swing knee on a
//! kneed walker file (`human-knee`, the built-in human-proportioned legs of
//! `models/ballistic/human-knee.toml`; `chen-kneed`; a FILE.toml).

use super::grid::parse_grid;
use super::output::{num, write_atomic};
use super::{WalkerArgs, integrator_options};
use ambler::gait::{
    BallisticCell, BallisticStep, KneedCell, KneedStep, ballistic_grid, check_kneed, kneed_grid,
    kneed_leg_length, kneed_natural_swing_time, natural_swing_time,
};
use ambler::walkers::{AnyWalker, CompassGait, MechPlant, MechWalker, Params, Walker, WalkerFile};
use anyhow::{Result, bail};
use clap::Args;
use std::path::PathBuf;
use std::sync::Arc;

/// The built-in legs with knees for ballistic walking, by name.
const HUMAN_KNEE: (&str, &str) = ("human-knee", include_str!("../../models/ballistic/human-knee.toml"));

/// `ambler ballistic` options.
#[derive(Args, Debug)]
pub struct BallisticArgs {
    #[command(flatten)]
    pub walker: WalkerArgs,
    /// Step length [m]: one value, or `LO:HI` for a grid.
    #[arg(long, allow_hyphen_values = true)]
    pub length: String,
    /// Step time [s]: one value, or `LO:HI` for a grid.
    #[arg(long, allow_hyphen_values = true)]
    pub time: String,
    /// Cells along the lengths and the times of a grid, `NxM`.
    #[arg(long, default_value = "5x9")]
    pub grid: String,
    /// Write one CSV row per step solved here.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// `LO:HI` as a range of `cells` values, or one value.
fn values(flag: &str, text: &str, cells: usize) -> Result<Vec<f64>> {
    let parse = |t: &str| -> Result<f64> {
        match t.trim().parse::<f64>() {
            Ok(v) if v.is_finite() && v > 0.0 => Ok(v),
            _ => bail!("--{flag} '{t}' is not a positive number"),
        }
    };
    match text.split_once(':') {
        None => Ok(vec![parse(text)?]),
        Some((lo, hi)) => {
            let (lo, hi) = (parse(lo)?, parse(hi)?);
            if hi <= lo {
                bail!("--{flag} {text}: the upper end must exceed the lower");
            }
            Ok((0..cells.max(2)).map(|i| ambler::io::grid_value(lo, hi, i, cells.max(2))).collect())
        }
    }
}

/// The walker `model` names: the built-in `human-knee`, or any other walker.
fn walker(model: &str, set: &[String]) -> Result<AnyWalker> {
    if model != HUMAN_KNEE.0 {
        return super::build_walker(model, set);
    }
    let file = Arc::new(WalkerFile::parse("models/ballistic/human-knee.toml", HUMAN_KNEE.1)?);
    let mut params = Params::defaults(file.name, file.specs);
    for a in set {
        params.assign(a)?;
    }
    Ok(AnyWalker::Mech6(MechWalker::new(file, params)?))
}

pub fn run(a: &BallisticArgs) -> Result<()> {
    super::output::check_targets([a.out.as_deref()])?;
    let options = integrator_options(&a.walker)?;
    let (nl, nt) = parse_grid(&a.grid, 10_000, "5x9")?;
    let lengths = values("length", &a.length, nl)?;
    let times = values("time", &a.time, nt)?;
    match walker(&a.walker.model, &a.walker.set)? {
        AnyWalker::Compass(w) => stiff(a, &w, &lengths, &times, options),
        AnyWalker::Mech6(w) => kneed(a, &w.base, &lengths, &times, options),
        _ => bail!(
            "ballistic walking takes a compass-gait walker (compass, compass-hussain: stiff legs with point masses) \
             or a kneed walker file (human-knee, chen-kneed, or a FILE.toml); '{}' is neither",
            a.walker.model
        ),
    }
}

fn stiff(
    a: &BallisticArgs,
    w: &CompassGait,
    lengths: &[f64],
    times: &[f64],
    options: ambler::num::Options,
) -> Result<()> {
    let cells = ballistic_grid(w, lengths, times, options)?;
    if let Some(path) = &a.out {
        write_atomic(path, csv(&cells).as_bytes())?;
    }
    outln!(
        "{}: ballistic swing (Mochon & McMahon 1980), legs of {} m, hip mass {} kg, leg masses {} kg at {} m from the hip",
        w.name(),
        num(w.l),
        num(w.mh),
        num(w.m),
        num(w.b)
    );
    outln!("natural swing time of the swing leg, pi sqrt(b / g): {} s", num(natural_swing_time(w)));
    if let [cell] = cells.as_slice() {
        single(w, cell);
    } else {
        let rows: Vec<Row> = cells
            .iter()
            .map(|c| Row {
                length: c.length,
                time: c.time,
                possible: c.step.as_ref().is_ok_and(|s| s.feasible()),
                clears: None,
            })
            .collect();
        summary(&rows, lengths);
    }
    if let Some(p) = &a.out {
        outln!("steps: {}", p.display());
    }
    Ok(())
}

fn kneed(
    a: &BallisticArgs,
    w: &MechPlant<6>,
    lengths: &[f64],
    times: &[f64],
    options: ambler::num::Options,
) -> Result<()> {
    check_kneed(w)?;
    let cells = kneed_grid(w, lengths, times, options)?;
    if let Some(path) = &a.out {
        write_atomic(path, kneed_csv(&cells).as_bytes())?;
    }
    let t_n = kneed_natural_swing_time(w);
    outln!(
        "{}: ballistic swing with a free knee (Mochon & McMahon 1980), legs of {} m (thigh and shank), total mass {} kg",
        w.name(),
        num(kneed_leg_length(w)),
        num(w.model.total_mass())
    );
    outln!("natural swing time of the swing leg, knee locked, pi sqrt(I / (m d g)): {} s", num(t_n));
    if let [cell] = cells.as_slice() {
        kneed_single(w, cell, t_n);
    } else {
        let rows: Vec<Row> = cells
            .iter()
            .map(|c| {
                let ok = c.step.as_ref().ok().filter(|s| s.feasible());
                Row {
                    length: c.length,
                    time: c.time,
                    possible: ok.is_some(),
                    clears: Some(ok.is_some_and(|s| s.clears())),
                }
            })
            .collect();
        summary(&rows, lengths);
    }
    if let Some(p) = &a.out {
        outln!("steps: {}", p.display());
    }
    Ok(())
}

fn kneed_single(w: &MechPlant<6>, cell: &KneedCell, t_n: f64) {
    outln!("step length {} m in {} s:", num(cell.length), num(cell.time));
    let s = match &cell.step {
        Ok(s) => s,
        Err(e) => {
            outln!("  no swing joins the two heel strikes: {e}");
            return;
        }
    };
    for (i, name) in w.state_names().iter().enumerate() {
        outln!("  start {:<14} {:>16}   end {:>16}", name, num(s.start[i]), num(s.end[i]));
    }
    let f = &s.min_normal_force;
    let pushes = if f.value > 0.0 {
        "the ground pushes throughout"
    } else {
        "the ground would have to pull: not possible"
    };
    outln!(
        "  smallest normal force {} N at t = {} s (weight {} N): {pushes}",
        num(f.value),
        num(f.at),
        num(w.weight())
    );
    let (w0, w1) = s.knee_rates();
    let knee = if s.hyperextends() { "the knee hyperextends: not possible" } else { "the knee stays flexed" };
    outln!(
        "  knee flexion: largest {} rad, smallest inside the swing {} rad at t = {} s; rate {} rad/s at toe-off, {} rad/s at heel strike: {knee}",
        num(s.max_knee_flexion),
        num(s.min_knee_flexion.value),
        num(s.min_knee_flexion.at),
        num(w0),
        num(w1)
    );
    let clears = if s.clears() { "clears the ground" } else { "passes through the ground" };
    outln!(
        "  swing foot's lowest height over the middle half of the swing: {} m at t = {} s: {clears}",
        num(s.clearance.value),
        num(s.clearance.at)
    );
    outln!("  step time / natural swing time: {}", num(s.time / t_n));
}

fn single(w: &CompassGait, cell: &BallisticCell) {
    outln!("step length {} m in {} s:", num(cell.length), num(cell.time));
    match &cell.step {
        Ok(s) => {
            let names = w.state_names();
            for (i, name) in names.iter().enumerate() {
                outln!("  start {:<14} {:>16}   end {:>16}", name, num(s.start[i]), num(s.end[i]));
            }
            outln!(
                "  smallest normal force {} N at t = {} s (weight {} N): {}",
                num(s.min_normal_force),
                num(s.min_normal_force_at),
                num(w.weight()),
                verdict(s)
            );
            outln!("  step time / natural swing time: {}", num(s.time / natural_swing_time(w)));
        }
        Err(e) => outln!("  no swing joins the two heel strikes: {e}"),
    }
}

fn verdict(s: &BallisticStep) -> &'static str {
    if s.feasible() { "the ground pushes throughout" } else { "the ground would have to pull: not possible" }
}

/// One cell of a grid: whether its swing is possible, and (kneed) whether its foot clears.
struct Row {
    length: f64,
    time: f64,
    possible: bool,
    clears: Option<bool>,
}

/// For each length, the range of step times whose swing is possible (and, kneed, how many of
/// them lift the swing foot clear of the ground).
fn summary(rows: &[Row], lengths: &[f64]) {
    let kneed = rows.iter().any(|r| r.clears.is_some());
    let clear_head = if kneed { format!("  {:>7}", "clear") } else { String::new() };
    outln!(
        "{:>12}  {:>7}  {:>14}  {:>14}{clear_head}",
        "length [m]",
        "possible",
        "shortest [s]",
        "longest [s]"
    );
    for &length in lengths {
        let row: Vec<&Row> = rows.iter().filter(|c| c.length == length).collect();
        let ok: Vec<&Row> = row.iter().copied().filter(|c| c.possible).collect();
        let (lo, hi) =
            ok.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), c| (a.min(c.time), b.max(c.time)));
        let show = |v: f64| if v.is_finite() { num(v) } else { "-".into() };
        let clear = if kneed {
            format!("  {:>4}/{:<3}", ok.iter().filter(|c| c.clears == Some(true)).count(), ok.len())
        } else {
            String::new()
        };
        outln!(
            "{:>12}  {:>4}/{:<3}  {:>14}  {:>14}{clear}",
            num(length),
            ok.len(),
            row.len(),
            show(lo),
            show(hi)
        );
    }
}

fn csv(cells: &[BallisticCell]) -> String {
    let mut s = String::from(
        "length [m],time [s],solved,theta_st_dot [rad/s],theta_sw_dot [rad/s],min_normal_force [N],min_normal_force_at [s],possible\n",
    );
    for c in cells {
        let head = format!("{},{}", ambler::io::shortest(c.length), ambler::io::shortest(c.time));
        match &c.step {
            Ok(st) => s.push_str(&format!(
                "{head},true,{},{},{},{},{}\n",
                ambler::io::shortest(st.start[2]),
                ambler::io::shortest(st.start[3]),
                ambler::io::shortest(st.min_normal_force),
                ambler::io::shortest(st.min_normal_force_at),
                st.feasible()
            )),
            Err(_) => s.push_str(&format!("{head},false,,,,,false\n")),
        }
    }
    s
}

fn kneed_csv(cells: &[KneedCell]) -> String {
    let mut s = String::from(
        "length [m],time [s],solved,theta_st_dot [rad/s],theta_th_dot [rad/s],theta_sh_dot [rad/s],min_normal_force [N],min_normal_force_at [s],min_knee_flexion [rad],max_knee_flexion [rad],knee_rate_toe_off [rad/s],knee_rate_heel_strike [rad/s],clearance [m],clearance_at [s],possible,clears\n",
    );
    let sh = ambler::io::shortest;
    for c in cells {
        let head = format!("{},{}", sh(c.length), sh(c.time));
        match &c.step {
            Ok(st) => {
                let st: &KneedStep = st;
                let (w0, w1) = st.knee_rates();
                s.push_str(&format!(
                    "{head},true,{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                    sh(st.start[3]),
                    sh(st.start[4]),
                    sh(st.start[5]),
                    sh(st.min_normal_force.value),
                    sh(st.min_normal_force.at),
                    sh(st.min_knee_flexion.value),
                    sh(st.max_knee_flexion),
                    sh(w0),
                    sh(w1),
                    sh(st.clearance.value),
                    sh(st.clearance.at),
                    st.feasible(),
                    st.clears()
                ))
            }
            Err(_) => s.push_str(&format!("{head},false,,,,,,,,,,,,,false,false\n")),
        }
    }
    s
}
