//! The contour map as text: its axes named with their units, the CSV of `ambler contour
//! --out` (one row per cell and gait family), and the three quantities of McGeer's Fig. 14.

use super::contour::{ContourGait, ContourMap, GridAxis};
use crate::walkers::Walker;

/// The three quantities of McGeer's Fig. 14: name, unit and value.
pub type ContourQuantity<const N: usize> = (&'static str, String, fn(&ContourGait<N>) -> f64);

pub fn contour_quantities<const N: usize, W: Walker<N>>(w: &W) -> [ContourQuantity<N>; 3] {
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
pub fn axis_name<const N: usize, W: Walker<N>>(w: &W, a: &GridAxis) -> String {
    let unit = w.params().specs.iter().find(|s| s.name == a.param).map_or("", |s| s.unit);
    if unit.is_empty() || unit == "1" { a.param.clone() } else { format!("{} [{unit}]", a.param) }
}

/// The plot's axis label: the name with its unit and the description up to its first `(`
/// or `,`, as in `pushoff_work [M g l]: work of the push-off per step`; the name and unit
/// alone when that would not fit.
pub fn axis_label<const N: usize, W: Walker<N>>(w: &W, a: &GridAxis) -> String {
    let name = axis_name(w, a);
    let desc = w.params().specs.iter().find(|s| s.name == a.param).map_or("", |s| s.description);
    let short = desc.split(['(', ',']).next().unwrap_or("").trim();
    let full = format!("{name}: {short}");
    if short.is_empty() || full.chars().count() > LABEL_CHARS { name } else { full }
}

/// The map as CSV: a row per cell and gait family, every column with its unit, numbers in
/// their shortest exact form (an empty cell where there is no gait or no finite value),
/// booleans as `true`/`false` (which pandas reads as booleans).
pub fn contour_csv<const N: usize, W: Walker<N>>(w: &W, map: &ContourMap<N>) -> String {
    let (names, units, u) = (w.state_names(), w.state_units(), w.units());
    let cell = |v: f64| if v.is_finite() { crate::io::shortest(v) } else { String::new() };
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
