//! `ambler models` and `ambler show MODEL`.

use ambler::walkers::{FILE_MODELS, MODELS, ParamKind, model_info};
use anyhow::Result;

pub fn list() -> Result<()> {
    let w = MODELS
        .iter()
        .map(|m| m.name)
        .chain(FILE_MODELS.iter().map(|(n, _)| *n))
        .map(str::len)
        .max()
        .unwrap_or(0);
    for m in MODELS {
        outln!("{:<w$}  {}", m.name, m.title);
        outln!("{:<w$}  source: {}", "", m.source);
        outln!("{:<w$}  units: {}", "", m.units);
    }
    for (name, _) in FILE_MODELS {
        let m = model_info(name)?;
        outln!("{:<w$}  {} (models/{name}.toml)", m.name, m.title);
        outln!("{:<w$}  source: {}", "", m.source);
        outln!("{:<w$}  units: {}", "", m.units);
    }
    Ok(())
}

pub fn show(name: &str) -> Result<()> {
    let m = model_info(name)?;
    outln!("{}: {}", m.name, m.title);
    outln!("source: {}", m.source);
    outln!("units: {}", m.units);
    outln!();
    outln!("{:<8} {:<7} {:>14}  {:<34} description", "name", "unit", "default", "valid range");
    for s in m.specs {
        let default =
            if s.kind == ParamKind::Angle { format!("{:.6}", s.default) } else { format!("{}", s.default) };
        outln!("{:<8} {:<7} {:>14}  {:<34} {}", s.name, s.unit, default, s.range_text(), s.description);
    }
    if m.specs.iter().any(|s| s.kind == ParamKind::Angle) {
        outln!("\nangles are in radians; write --set slope=3deg for degrees");
    }
    let walker = super::build_walker(name, &[])?;
    ambler::with_walker!(&walker, w => {
        let (names, units) = (ambler::walkers::Walker::state_names(w), ambler::walkers::Walker::state_units(w));
        outln!("\nstate (just after heel strike; --from, --perturb and --x/--y take these names):");
        for (n, u) in names.iter().zip(units) {
            outln!("  {n:<14} {u}");
        }
    });
    Ok(())
}
