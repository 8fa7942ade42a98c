//! Where a run starts: a gait (`cycle`, `cycle:NAME`) or a given state (`NAME=VALUE,...`).

use ambler::gait::find_gaits;
use ambler::num::Options;
use ambler::walkers::Walker;
use anyhow::{Result, bail};

/// Parse `NAME=VALUE,...` against the walker's state names; `all` requires every variable.
pub fn parse_state<const N: usize, W: Walker<N>>(w: &W, text: &str, all: bool) -> Result<[Option<f64>; N]> {
    let names = w.state_names();
    let mut x = [None; N];
    for part in text.split(',').filter(|p| !p.trim().is_empty()) {
        let Some((k, v)) = part.split_once('=') else {
            bail!(
                "'{part}' is not NAME=VALUE; the state variables of {} are: {}",
                w.name(),
                names.join(", ")
            );
        };
        let Some(i) = names.iter().position(|n| *n == k.trim()) else {
            bail!("{} has no state variable '{}'; its state is: {}", w.name(), k.trim(), names.join(", "));
        };
        let Ok(val) = v.trim().parse::<f64>() else {
            bail!("state variable '{}': '{}' is not a number", k.trim(), v.trim());
        };
        if !val.is_finite() {
            bail!("state variable '{}' = {val} is not finite", k.trim());
        }
        x[i] = Some(val);
    }
    if all {
        let missing: Vec<&str> = (0..N).filter(|&i| x[i].is_none()).map(|i| names[i]).collect();
        if !missing.is_empty() {
            bail!("the start state must give every state variable; missing: {}", missing.join(", "));
        }
    }
    Ok(x)
}

/// The start state and a phrase saying where it came from.
pub fn start_state<const N: usize, W: Walker<N>>(
    w: &W,
    options: Options,
    from: &str,
    perturb: Option<&str>,
) -> Result<([f64; N], String)> {
    let (mut x0, origin) = if from == "cycle" || from.starts_with("cycle:") {
        let search = find_gaits(w, options);
        if search.gaits.is_empty() {
            bail!(
                "no gait found for {} to start from{}; give a start state with --from NAME=VALUE,...",
                w.name(),
                search.failures.first().map(|f| format!(" ({f})")).unwrap_or_default()
            );
        }
        let gait = match from.strip_prefix("cycle:") {
            Some(name) => search.gaits.iter().find(|g| g.name == name).ok_or_else(|| {
                let known: Vec<&str> = search.gaits.iter().map(|g| g.name.as_str()).collect();
                anyhow::anyhow!("no gait named '{name}'; the gaits found are: {}", known.join(", "))
            })?,
            None => search.gaits.iter().find(|g| g.stable).unwrap_or(&search.gaits[0]),
        };
        (gait.fixed_point.state, gait_title(&gait.name))
    } else {
        let x = parse_state(w, from, true)?;
        (std::array::from_fn(|i| x[i].unwrap_or(0.0)), "the given state".into())
    };
    if let Some(p) = perturb {
        let d = parse_state(w, p, false)?;
        for i in 0..N {
            x0[i] += d[i].unwrap_or(0.0);
        }
    }
    Ok((x0, origin))
}

/// "the long-period gait", or "the gait" for a walker's only, unnamed gait.
pub fn gait_title(name: &str) -> String {
    ambler::gait::the_gait(name)
}
