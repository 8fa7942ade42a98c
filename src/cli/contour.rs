//! `ambler contour MODEL --x NAME:LO:HI --y NAME:LO:HI --grid NxM`: every gait over a grid of
//! two parameters (McGeer 1991 Fig. 14), with the walking speed, step period and start-of-step
//! angle of each gait family, and the cells where the impulse is not physical.

use super::grid::parse_grid;
use super::output::{num, write_atomic};
use super::plot::write_figures;
use super::{WalkerArgs, integrator_options};
use ambler::gait::{ContourGait, ContourMap, GridAxis, MAX_GRID_CELLS, contour_with_progress};
use ambler::plots::contour_map;
use ambler::viz::CellMap;
use ambler::walkers::Walker;
use ambler::with_walker;
use anyhow::{Result, bail};
use clap::Args;
use serde_json::{Map, Value, json};
use std::path::PathBuf;

/// `ambler contour` options.
#[derive(Args, Debug)]
pub struct ContourArgs {
    #[command(flatten)]
    pub walker: WalkerArgs,
    /// The x axis, `NAME:LO:HI` (angles accept `deg`: `pushoff_angle:-10deg:30deg`).
    #[arg(long, allow_hyphen_values = true)]
    pub x: String,
    /// The y axis, `NAME:LO:HI`.
    #[arg(long, allow_hyphen_values = true)]
    pub y: String,
    /// Cells along x and y, `NxM`.
    #[arg(long, default_value = "11x11")]
    pub grid: String,
    /// Print one JSON object instead of the tables.
    #[arg(long)]
    pub json: bool,
    /// Write one CSV row per cell and gait here.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Draw banded maps of speed, period and start angle for each gait: a .svg/.png file
    /// (the first) or a folder (all of them).
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

/// `NAME:LO:HI` for the walker, each end checked against the parameter's range.
pub(super) fn parse_axis<const N: usize, W: Walker<N>>(
    w: &W,
    flag: &str,
    text: &str,
    cells: usize,
) -> Result<GridAxis> {
    let parts: Vec<&str> = text.split(':').collect();
    let [name, lo, hi] = parts[..] else {
        bail!("--{flag} '{text}' is not NAME:LO:HI (e.g. pushoff:0.005:0.05)");
    };
    let Some(spec) = w.params().specs.iter().find(|s| s.name == name) else {
        let valid: Vec<&str> = w.params().specs.iter().map(|s| s.name).collect();
        bail!(
            "--{flag}: model '{}' has no parameter '{name}'; its parameters are: {}",
            w.name(),
            valid.join(", ")
        );
    };
    let (lo, hi) = (spec.parse(lo)?, spec.parse(hi)?);
    if cells > 1 && lo == hi {
        bail!("--{flag}: LO and HI are both {lo}: the range of '{name}' must not be empty");
    }
    Ok(GridAxis { param: name.to_string(), lo, hi, cells })
}

pub fn run(a: &ContourArgs) -> Result<()> {
    super::output::check_targets([a.out.as_deref()])?;
    let (nx, ny) = parse_grid(&a.grid, MAX_GRID_CELLS, "11x11")?;
    let walker = super::build_walker(&a.walker.model, &a.walker.set)?;
    let options = integrator_options(&a.walker)?;
    with_walker!(&walker, w => {
        let x = parse_axis(w, "x", &a.x, nx)?;
        let y = parse_axis(w, "y", &a.y, ny)?;
        let progress = super::progress::Progress::reported("contour");
        let map = contour_with_progress(w, &x, &y, options, &progress);
        progress.finish();
        let map = map?;
        if let Some(path) = &a.out {
            write_atomic(path, csv(w, &map).as_bytes())?;
        }
        let written = match &a.plot {
            Some(target) => write_figures(target, &figures(w, &map))?,
            None => Vec::new(),
        };
        if a.json {
            outln!("{}", super::output::json_text(&to_json(w, &map))?);
        } else {
            summary(w, &map);
            if let Some(p) = &a.out {
                outln!("cells: {}", p.display());
            }
            for p in written {
                outln!("plot: {}", p.display());
            }
        }
        Ok(())
    })
}

/// The three quantities of McGeer's Fig. 14: name, unit and value.
type Quantity<const N: usize> = (&'static str, String, fn(&ContourGait<N>) -> f64);

fn quantities<const N: usize, W: Walker<N>>(w: &W) -> [Quantity<N>; 3] {
    let u = w.units();
    [
        ("speed", format!("{}/{}", u.length, u.time), |g| g.gait.speed),
        ("period", u.time.to_string(), |g| g.gait.period),
        ("start angle", w.state_units()[0].to_string(), |g| g.gait.fixed_point.state[0]),
    ]
}

/// Longest axis label that still fits along the side of an 800 x 600 map.
const LABEL_CHARS: usize = 64;

/// The axis's parameter with its unit, `pushoff_work [M g l]`.
pub(super) fn axis_name<const N: usize, W: Walker<N>>(w: &W, a: &GridAxis) -> String {
    let unit = w.params().specs.iter().find(|s| s.name == a.param).map_or("", |s| s.unit);
    if unit.is_empty() || unit == "1" { a.param.clone() } else { format!("{} [{unit}]", a.param) }
}

/// The plot's axis label: the name with its unit and the description up to its first `(`
/// or `,`, as in `pushoff_work [M g l]: work of the push-off per step`; the name and unit
/// alone when that would not fit.
pub(super) fn axis_label<const N: usize, W: Walker<N>>(w: &W, a: &GridAxis) -> String {
    let name = axis_name(w, a);
    let desc = w.params().specs.iter().find(|s| s.name == a.param).map_or("", |s| s.description);
    let short = desc.split(['(', ',']).next().unwrap_or("").trim();
    let full = format!("{name}: {short}");
    if short.is_empty() || full.chars().count() > LABEL_CHARS { name } else { full }
}

/// The axis as JSON, with the parameter's unit and description.
fn axis_json<const N: usize, W: Walker<N>>(w: &W, a: &GridAxis) -> Value {
    let spec = w.params().specs.iter().find(|s| s.name == a.param);
    json!({
        "param": a.param,
        "unit": spec.map(|s| s.unit),
        "description": spec.map(|s| s.description),
        "lo": a.lo,
        "hi": a.hi,
        "cells": a.cells,
    })
}

fn figures<const N: usize, W: Walker<N>>(w: &W, map: &ContourMap<N>) -> Vec<(String, CellMap)> {
    let (xl, yl) = (axis_label(w, &map.x), axis_label(w, &map.y));
    let start = w.state_names()[0];
    let mut out = Vec::new();
    for (f, family) in map.families.iter().enumerate() {
        for (name, unit, value) in quantities(w) {
            let label = if name == "start angle" {
                format!("start-of-step {start} [{unit}]")
            } else {
                format!("{name} [{unit}]")
            };
            let stem = format!("{family}-{}", name.replace(' ', "-"));
            out.push((stem, contour_map(w.name(), map, f, &label, &xl, &yl, value)));
        }
    }
    out
}

/// The map as CSV: a row per cell and gait family, every column with its unit, numbers in
/// their shortest exact form (an empty cell where there is no gait or no finite value),
/// booleans as `true`/`false` (which pandas reads as booleans).
fn csv<const N: usize, W: Walker<N>>(w: &W, map: &ContourMap<N>) -> String {
    let (names, units, u) = (w.state_names(), w.state_units(), w.units());
    let cell = |v: f64| if v.is_finite() { ambler::io::shortest(v) } else { String::new() };
    let mut s = format!(
        "{},{},gait,found,period [{t}],step_length [{l}],speed [{l}/{t}]",
        axis_name(w, &map.x),
        axis_name(w, &map.y),
        t = u.time,
        l = u.length
    );
    for (n, unit) in names.iter().zip(units) {
        s.push_str(&format!(",{n} [{unit}]"));
    }
    s.push_str(&format!(",stable,impulse_work [{e}],collision_loss [{e}],admissible\n", e = u.energy));
    for c in &map.cells {
        for (f, family) in map.families.iter().enumerate() {
            s.push_str(&format!("{},{},{family}", cell(c.x), cell(c.y)));
            match c.gaits.get(f).and_then(|g| g.as_ref()) {
                Some(g) => {
                    let gait = &g.gait;
                    s.push_str(&format!(
                        ",true,{},{},{}",
                        cell(gait.period),
                        cell(gait.step_length),
                        cell(gait.speed)
                    ));
                    for v in gait.fixed_point.state {
                        s.push_str(&format!(",{}", cell(v)));
                    }
                    let adm = g.admissible.map_or(String::new(), |b| b.to_string());
                    s.push_str(&format!(
                        ",{},{},{},{adm}\n",
                        gait.stable,
                        cell(g.impulse_work),
                        cell(gait.collision_loss)
                    ));
                }
                None => {
                    s.push_str(",false,,,");
                    s.push_str(&",".repeat(N));
                    s.push_str(",,,,\n");
                }
            }
        }
    }
    s
}

fn to_json<const N: usize, W: Walker<N>>(w: &W, map: &ContourMap<N>) -> Value {
    let names = w.state_names();
    let cells: Vec<Value> = map
        .cells
        .iter()
        .map(|c| {
            let mut gaits = Map::new();
            for (f, family) in map.families.iter().enumerate() {
                let v = match c.gaits.get(f).and_then(|g| g.as_ref()) {
                    Some(g) => {
                        let mut st = Map::new();
                        for (n, v) in names.iter().zip(g.gait.fixed_point.state) {
                            st.insert(n.to_string(), json!(v));
                        }
                        json!({
                            "state": st,
                            "period": g.gait.period,
                            "step_length": g.gait.step_length,
                            "speed": g.gait.speed,
                            "stable": g.gait.stable,
                            "impulse_work": g.impulse_work,
                            "collision_loss": g.gait.collision_loss,
                            "admissible": g.admissible,
                        })
                    }
                    None => Value::Null,
                };
                gaits.insert(family.clone(), v);
            }
            json!({"i": c.i, "j": c.j, "x": c.x, "y": c.y, "gaits": gaits})
        })
        .collect();
    json!({
        "model": w.name(),
        "parameters": super::cycle::parameters_json(w),
        "x": axis_json(w, &map.x),
        "y": axis_json(w, &map.y),
        "families": map.families,
        "cells": cells,
    })
}

/// Largest grid printed as tables; bigger ones only summarised (use --out or --json).
const TABLE_CELLS: usize = 12;

fn summary<const N: usize, W: Walker<N>>(w: &W, map: &ContourMap<N>) {
    let total = map.cells.len();
    outln!(
        "{}: gaits over {} in [{}, {}] ({} cells) x {} in [{}, {}] ({} cells)",
        w.name(),
        map.x.param,
        num(map.x.lo),
        num(map.x.hi),
        map.x.cells,
        map.y.param,
        num(map.y.lo),
        num(map.y.hi),
        map.y.cells
    );
    if map.families.is_empty() {
        outln!("no gait found in any cell");
        return;
    }
    for (f, family) in map.families.iter().enumerate() {
        let gaits: Vec<&ContourGait<N>> = map.cells.iter().filter_map(|c| c.gaits[f].as_ref()).collect();
        let bad = gaits.iter().filter(|g| g.admissible == Some(false)).count();
        let stable = gaits.iter().filter(|g| g.gait.stable).count();
        outln!();
        let title = if family == ambler::gait::ONLY_GAIT {
            ambler::gait::the_gait(family)
        } else {
            ambler::gait::gait_label(family)
        };
        outln!(
            "{title}: found in {} of {total} cells, {stable} stable, impulse not physical in {bad}",
            gaits.len()
        );
        for (name, unit, value) in quantities(w) {
            let (lo, hi) = gaits
                .iter()
                .map(|g| value(g))
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
            if lo.is_finite() {
                outln!("  {name:<12} {} to {} {unit}", num(lo), num(hi));
            }
        }
        if map.x.cells > TABLE_CELLS || map.y.cells > TABLE_CELLS {
            continue;
        }
        for (name, unit, value) in quantities(w) {
            outln!(
                "  {name} [{unit}] ({} across, {} down; * impulse not physical, - no gait):",
                map.x.param,
                map.y.param
            );
            let mut head = format!("  {:>12}", "");
            for i in 0..map.x.cells {
                head.push_str(&format!(" {:>10.5}", map.x.value(i)));
            }
            outln!("{head}");
            for j in (0..map.y.cells).rev() {
                let mut row = format!("  {:>12.6}", map.y.value(j));
                for i in 0..map.x.cells {
                    row.push_str(&match &map.cell(i, j).gaits[f] {
                        Some(g) => {
                            let mark = if g.admissible == Some(false) { "*" } else { " " };
                            format!(" {:>9.5}{mark}", value(g))
                        }
                        None => format!(" {:>10}", "-"),
                    });
                }
                outln!("{row}");
            }
        }
    }
}
