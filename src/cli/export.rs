//! `ambler export MODEL --mjcf FILE.xml`: the walker as MuJoCo's MJCF, with a keyframe at the
//! start of a gait found by `cycle`, on its slope.

use super::output::{check_targets, num, write_atomic};
use super::{WalkerArgs, integrator_options};
use ambler::export::mjcf;
use ambler::gait::{find_gaits, the_gait};
use ambler::walkers::{AnyWalker, MechWalker, Walker};
use anyhow::{Result, bail};
use clap::Args;
use std::path::PathBuf;

/// `ambler export` options.
#[derive(Args, Debug)]
pub struct ExportArgs {
    #[command(flatten)]
    pub walker: WalkerArgs,
    /// Write the walker as MuJoCo MJCF here (FILE.xml).
    #[arg(long)]
    pub mjcf: PathBuf,
    /// The gait whose start is the keyframe (default: the stable one, or the first).
    #[arg(long)]
    pub gait: Option<String>,
}

pub fn run(a: &ExportArgs) -> Result<()> {
    if a.mjcf.extension().is_none_or(|e| e != "xml") {
        bail!("--mjcf {}: MJCF is written as FILE.xml", a.mjcf.display());
    }
    check_targets([Some(a.mjcf.as_path())])?;
    let walker = super::build_walker(&a.walker.model, &a.walker.set)?;
    let options = integrator_options(&a.walker)?;
    match &walker {
        AnyWalker::Mech4(w) => export(w, options, a),
        AnyWalker::Mech6(w) => export(w, options, a),
        AnyWalker::Mech8(w) => export(w, options, a),
        _ => bail!(
            "{}: the MJCF export writes walkers from walker files (compass-file, roundfoot, mcgeer-arc, mcgeer-kneed, chen-kneed, guilan-kneed, or a FILE.toml); the built-in compass is compass-file",
            a.walker.model
        ),
    }
}

fn export<const N: usize>(w: &MechWalker<N>, options: ambler::num::Options, a: &ExportArgs) -> Result<()> {
    let search = find_gaits(w, options);
    if search.gaits.is_empty() {
        bail!(
            "no gait found for {} to start the keyframe from{}",
            w.name(),
            search.failures.first().map(|f| format!(" ({f})")).unwrap_or_default()
        );
    }
    let gait = match &a.gait {
        Some(name) => search.gaits.iter().find(|g| &g.name == name).ok_or_else(|| {
            let known: Vec<&str> = search.gaits.iter().map(|g| g.name.as_str()).collect();
            anyhow::anyhow!("no gait named '{name}'; the gaits found are: {}", known.join(", "))
        })?,
        None => search.gaits.iter().find(|g| g.stable).unwrap_or(&search.gaits[0]),
    };
    let layout = mjcf(w, &gait.fixed_point.state, &gait.name)?;
    write_atomic(&a.mjcf, layout.xml.as_bytes())?;
    let names = w.state_names();
    let units = w.state_units();
    outln!("{}: MJCF with a keyframe '{}' at the start of {}", w.name(), gait.name, the_gait(&gait.name));
    for i in 0..N {
        outln!("  {:<14} {:>18}  {}", names[i], num(gait.fixed_point.state[i]), units[i]);
    }
    outln!(
        "  step period {} {}, slope {} rad (the plane 'ramp')",
        num(gait.period),
        w.units().time,
        num(w.slope())
    );
    outln!(
        "  joints: hip_x, hip_z (slides), {} (leg A, stance), {} (leg B, swing)",
        layout.leg_a.join(", "),
        layout.leg_b.join(", ")
    );
    outln!("  feet: {}, {} (spheres colliding with the ramp only)", layout.feet[0], layout.feet[1]);
    outln!("mjcf: {}", a.mjcf.display());
    Ok(())
}
