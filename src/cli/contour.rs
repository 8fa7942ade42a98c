//! `ambler contour MODEL --x NAME:LO:HI --y NAME:LO:HI --grid NxM`: every gait over a grid of
//! two parameters (McGeer 1991 Fig. 14), with the walking speed, step period and start-of-step
//! angle of each gait family, and the cells where the impulse is not physical.

use super::grid::parse_grid;
use super::output::{num, write_atomic};
use super::plot::write_figures;
use super::{WalkerArgs, integrator_options};
use ambler::gait::{
    ContourGait, ContourMap, GridAxis, MAX_GRID_CELLS, contour_csv, contour_quantities,
    contour_with_progress, parse_grid_axis,
};
pub(super) use ambler::gait::{axis_label, axis_name};
use ambler::plots::contour_figures;
use ambler::walkers::Walker;
use ambler::with_walker;
use anyhow::Result;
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
    Ok(parse_grid_axis(w, &format!("--{flag}"), text, cells)?)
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
            write_atomic(path, contour_csv(w, &map).as_bytes())?;
        }
        let written = match &a.plot {
            Some(target) => write_figures(target, &contour_figures(w, &map))?,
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
        for (name, unit, value) in contour_quantities(w) {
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
        for (name, unit, value) in contour_quantities(w) {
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
