//! `ambler stability MODEL --x NAME:LO:HI --y NAME:LO:HI --grid NxM`: where over two
//! parameters the walker has a stable gait, and how stable (Seyfarth et al. 2002 Fig. 3: the
//! self-stable region of spring-mass running over the angle of attack and the leg stiffness).

use super::contour::{axis_label, axis_name, parse_axis};
use super::grid::parse_grid;
use super::output::{num, write_atomic};
use super::plot::write_figures;
use super::{WalkerArgs, integrator_options};
use ambler::gait::{MAX_GRID_CELLS, StabilityMap, stability_map};
use ambler::plots::stability_figure;
use ambler::walkers::Walker;
use ambler::with_walker;
use anyhow::Result;
use clap::Args;
use std::path::PathBuf;

/// `ambler stability` options.
#[derive(Args, Debug)]
pub struct StabilityArgs {
    #[command(flatten)]
    pub walker: WalkerArgs,
    /// The x axis, `NAME:LO:HI` (angles accept `deg`: `alpha:60deg:75deg`).
    #[arg(long, allow_hyphen_values = true)]
    pub x: String,
    /// The y axis, `NAME:LO:HI`.
    #[arg(long, allow_hyphen_values = true)]
    pub y: String,
    /// Cells along x and y, `NxM`.
    #[arg(long, default_value = "21x21")]
    pub grid: String,
    /// Write one CSV row per cell here.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Draw the map: a .svg or .png file, or a folder (both).
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

pub fn run(a: &StabilityArgs) -> Result<()> {
    super::output::check_targets([a.out.as_deref()])?;
    let (nx, ny) = parse_grid(&a.grid, MAX_GRID_CELLS, "21x21")?;
    let walker = super::build_walker(&a.walker.model, &a.walker.set)?;
    let options = integrator_options(&a.walker)?;
    with_walker!(&walker, w => {
        let x = parse_axis(w, "x", &a.x, nx)?;
        let y = parse_axis(w, "y", &a.y, ny)?;
        let map = stability_map(w, &x, &y, options)?;
        if let Some(path) = &a.out {
            write_atomic(path, csv(w, &map).as_bytes())?;
        }
        let written = match &a.plot {
            Some(target) => {
                let fig = stability_figure(w.name(), &map, &axis_label(w, &map.x), &axis_label(w, &map.y));
                write_figures(target, &[("stability".to_string(), fig)])?
            }
            None => Vec::new(),
        };
        summary(w, &map);
        if let Some(p) = &a.out {
            outln!("cells: {}", p.display());
        }
        for p in written {
            outln!("plot: {}", p.display());
        }
        Ok(())
    })
}

/// How many cells have a stable gait, where, and the most stable of all.
fn summary<const N: usize, W: Walker<N>>(w: &W, map: &StabilityMap<N>) {
    let (xn, yn) = (axis_name(w, &map.x), axis_name(w, &map.y));
    outln!(
        "{}: stability over {xn} in [{}, {}] ({} cells) x {yn} in [{}, {}] ({} cells)",
        w.name(),
        num(map.x.lo),
        num(map.x.hi),
        map.x.cells,
        num(map.y.lo),
        num(map.y.hi),
        map.y.cells
    );
    let total = map.cells.len();
    let found = map.cells.iter().filter(|c| !c.gaits.is_empty()).count();
    let stable: Vec<_> = map.cells.iter().filter(|c| c.radius().is_some_and(|r| r < 1.0)).collect();
    outln!("a gait in {found} of {total} cells, a stable gait in {}", stable.len());
    if stable.is_empty() {
        return;
    }
    let range = |v: &dyn Fn(&&ambler::gait::StabilityCell<N>) -> f64| {
        stable.iter().map(v).fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)))
    };
    let (x0, x1) = range(&|c| c.x);
    let (y0, y1) = range(&|c| c.y);
    outln!("  stable {xn} from {} to {}", num(x0), num(x1));
    outln!("  stable {yn} from {} to {}", num(y0), num(y1));
    let best = stable
        .iter()
        .min_by(|a, b| a.radius().unwrap_or(1.0).total_cmp(&b.radius().unwrap_or(1.0)))
        .expect("not empty");
    outln!(
        "  most stable: largest |multiplier| {} at {} = {}, {} = {}",
        num(best.radius().unwrap_or(f64::NAN)),
        map.x.param,
        num(best.x),
        map.y.param,
        num(best.y)
    );
}

/// One row per cell: the axes, the number of gaits, the most stable gait's spectral radius
/// and start-of-step state (empty where there is none).
fn csv<const N: usize, W: Walker<N>>(w: &W, map: &StabilityMap<N>) -> String {
    let cell = |v: f64| if v.is_finite() { ambler::io::shortest(v) } else { String::new() };
    let mut s = format!("{},{},gaits,stable,spectral_radius", axis_name(w, &map.x), axis_name(w, &map.y));
    for (n, u) in w.state_names().iter().zip(w.state_units()) {
        s.push_str(&format!(",{n} [{u}]"));
    }
    s.push('\n');
    for c in &map.cells {
        let best = c.gaits.iter().min_by(|a, b| a.1.total_cmp(&b.1));
        s.push_str(&format!("{},{},{}", cell(c.x), cell(c.y), c.gaits.len()));
        match best {
            Some((state, r)) => {
                s.push_str(&format!(",{},{}", *r < 1.0, cell(*r)));
                for v in state {
                    s.push_str(&format!(",{}", cell(*v)));
                }
            }
            None => s.push_str(&",".repeat(N + 2)),
        }
        s.push('\n');
    }
    s
}
