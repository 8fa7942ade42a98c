//! Walker files: a legged walker described as data (TOML), with named parameters.
//!
//! A file gives the parameters (`[[parameter]]`: name, value, unit, range, description), the
//! world (`gravity`, `slope`), the hip mass, one leg's segments from the hip down (`[[leg]]`:
//! length, mass, `c` below the segment's upper joint, `w` forward of its axis, and `gyration`
//! or `inertia`), the feet (`[foot]`: arc `radius`, arc `centre` above the lowest segment's
//! lower end and forward of it), a knee stop (`[knee]`), a torso with its PD hip torque
//! (`[torso]`), a hip torque law (`[hip_control]`: `law = "energy-constraint"`, Asano's
//! virtual passive walking, with `virtual_slope` and `max_torque`), a toe-off push-off just
//! before heel strike (`[pushoff]`: `impulse`, `angle`), the step's phases with their guards (`[[phase]]`, checked against what the
//! engine runs), the validity checks (`[validity]`) and gait guesses (`[gait]`). Any number
//! may be written as an expression of the parameters, such as `"a + b"`.

use super::expr::eval;
use super::params::{ParamKind, ParamSpec, Params};
use crate::error::{AmblerError, Result, walker_file_error};
use crate::io::shortest;
use crate::mech::{LeggedSpec, Pushoff, Segment, TorsoSpec};
use serde::Deserialize;
use std::collections::HashMap;
use toml::Spanned;

#[derive(Deserialize, Clone, Debug)]
#[serde(untagged)]
enum Num {
    Number(f64),
    Expr(String),
}

type V = Spanned<Num>;

#[derive(Deserialize, Clone, Debug)]
#[serde(deny_unknown_fields)]
struct Doc {
    name: String,
    title: String,
    source: String,
    units: Spanned<String>,
    #[serde(default)]
    parameter: Vec<ParamEntry>,
    world: World,
    hip: Hip,
    leg: Vec<Spanned<SegEntry>>,
    foot: Option<FootEntry>,
    knee: Option<Spanned<KneeEntry>>,
    torso: Option<TorsoEntry>,
    hip_control: Option<HipControlEntry>,
    phase: Option<Vec<Spanned<PhaseEntry>>>,
    validity: Option<ValidityEntry>,
    gait: Option<GaitEntry>,
    pushoff: Option<PushoffEntry>,
}

#[derive(Deserialize, Clone, Debug)]
#[serde(deny_unknown_fields)]
struct ParamEntry {
    name: Spanned<String>,
    /// A number, or an expression of constants as the source writes it (`"asin(7.25 / 144)"`).
    value: Spanned<Num>,
    unit: String,
    min: Option<f64>,
    max: Option<f64>,
    #[serde(default)]
    closed: bool,
    #[serde(default)]
    angle: bool,
    description: String,
}

#[derive(Deserialize, Clone, Debug)]
#[serde(deny_unknown_fields)]
struct World {
    gravity: V,
    slope: V,
}

#[derive(Deserialize, Clone, Debug)]
#[serde(deny_unknown_fields)]
struct Hip {
    mass: V,
}

#[derive(Deserialize, Clone, Debug)]
#[serde(deny_unknown_fields)]
struct SegEntry {
    name: String,
    length: V,
    mass: V,
    c: V,
    w: Option<V>,
    gyration: Option<V>,
    inertia: Option<V>,
}

#[derive(Deserialize, Clone, Debug)]
#[serde(deny_unknown_fields)]
struct FootEntry {
    radius: V,
    centre: Option<[V; 2]>,
}

#[derive(Deserialize, Clone, Debug)]
#[serde(deny_unknown_fields)]
struct KneeEntry {
    stop: Spanned<String>,
    /// Hyperextension at the stop [rad], >= 0 (default 0: the knee locks straight).
    angle: Option<V>,
}

#[derive(Deserialize, Clone, Debug)]
#[serde(deny_unknown_fields)]
struct TorsoEntry {
    length: V,
    mass: V,
    c: V,
    w: Option<V>,
    gyration: Option<V>,
    inertia: Option<V>,
    kp: V,
    kd: V,
    angle: V,
}

#[derive(Deserialize, Clone, Debug)]
#[serde(deny_unknown_fields)]
struct HipControlEntry {
    law: Spanned<String>,
    virtual_slope: V,
    max_torque: V,
}

/// The hip torque laws a walker file may declare.
const HIP_LAWS: &[&str] = &["energy-constraint"];

/// Most gait seeds in a file: each one costs a Newton search and a walk of its own.
const MAX_SEEDS: usize = 64;

/// A hip torque law from a walker file's `[hip_control]`, evaluated: Asano's energy
/// constraint (`crate::mech::HipControl`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HipLaw {
    /// Virtual slope \[rad\], in (-pi/2, pi/2).
    pub virtual_slope: f64,
    /// Bound on the hip torque \[torque\], > 0 and finite.
    pub max_torque: f64,
}

#[derive(Deserialize, Clone, Debug)]
#[serde(deny_unknown_fields)]
struct PhaseEntry {
    name: String,
    knee: Option<String>,
    ends: String,
}

#[derive(Deserialize, Clone, Debug)]
#[serde(deny_unknown_fields)]
struct ValidityEntry {
    normal_force: Option<bool>,
    knee_lock: Option<bool>,
    lift_off: Option<bool>,
    friction: Option<V>,
}

/// `[pushoff]`: a toe-off impulse just before heel strike (`mech/pushoff.rs`).
#[derive(Deserialize, Clone, Debug)]
#[serde(deny_unknown_fields)]
struct PushoffEntry {
    /// Impulse [the file's impulse unit], >= 0.
    impulse: V,
    /// Angle from the trailing foot's contact-to-hip direction [rad], positive forward.
    angle: Option<V>,
}

#[derive(Deserialize, Clone, Debug)]
#[serde(deny_unknown_fields)]
struct GaitEntry {
    seeds: Spanned<Vec<Vec<f64>>>,
}

/// Which validity checks end a run when violated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Validity {
    /// The stance foot's normal force must stay positive.
    pub normal_force: bool,
    /// The stance knee's locking torque must stay positive.
    pub knee_lock: bool,
    /// The trailing foot must leave the ground at heel strike.
    pub lift_off: bool,
    /// Friction coefficient the foot may use (`None`: not checked).
    pub friction: Option<f64>,
}

/// A parsed walker file: its parameters, and its structure to evaluate with them.
#[derive(Clone, Debug)]
pub struct WalkerFile {
    /// Where it came from (a path, or `models/NAME.toml` for the built-in ones).
    pub origin: String,
    pub name: &'static str,
    pub title: &'static str,
    pub source: &'static str,
    pub scaled: bool,
    pub specs: &'static [ParamSpec],
    /// State dimension `N` (4, 6 or 8).
    pub dim: usize,
    pub kneed: bool,
    pub torso: bool,
    pub seeds: Vec<Vec<f64>>,
    text: String,
    doc: Doc,
}

/// The field a TOML error is about, as `table.key`: the key named by "missing field `key`"
/// in the table the error points at, or the key on the error's line, in the table above it
/// (`world.gravity`, `leg.mass`, `name` at the top level).
fn toml_error_field(text: &str, line: usize, message: &str) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let here = lines.get(line.saturating_sub(1)).map_or("", |l| l.trim());
    let header = |l: &str| {
        let l = l.trim();
        l.starts_with('[').then(|| l.trim_matches(|c| c == '[' || c == ']').trim().to_string())
    };
    // the table the line is in: its own header, or the nearest one above
    let table = header(here)
        .or_else(|| lines[..line.saturating_sub(1).min(lines.len())].iter().rev().find_map(|l| header(l)));
    let quoted = message.split('`').nth(1).filter(|_| message.contains("field `"));
    let key = match quoted {
        Some(k) => Some(k.to_string()),
        None => here.split_once('=').map(|(k, _)| k.trim().trim_matches('"').to_string()),
    };
    let in_table = |k: String| match &table {
        // a missing field at the top level is reported at the start of the file
        Some(t) if !(quoted.is_some() && header(here).is_none() && line == 1) => format!("{t}.{k}"),
        _ => k,
    };
    match (key, &table) {
        (Some(k), _) => in_table(k),
        (None, Some(t)) => t.clone(),
        (None, None) => "document".into(),
    }
}

fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

fn leak(s: &str) -> &'static str {
    Box::leak(s.to_string().into_boxed_str())
}

impl WalkerFile {
    /// Parse and check a walker file; `origin` names it in error messages.
    pub fn parse(origin: &str, text: &str) -> Result<WalkerFile> {
        let doc: Doc = toml::from_str(text).map_err(|e| {
            let line = e.span().map_or(1, |s| line_of(text, s.start));
            let mut message = e.message().trim().replace('\n', " ");
            if message.contains("untagged enum Num") {
                message = "is neither a number nor an expression in quotes (such as \"a + b\")".into();
            }
            walker_file_error(origin, line, &toml_error_field(text, line, &message), message)
        })?;
        let err = |span: std::ops::Range<usize>, field: &str, msg: String| {
            walker_file_error(origin, line_of(text, span.start), field, msg)
        };
        let scaled = match doc.units.get_ref().as_str() {
            "SI" => false,
            "scaled" => true,
            other => {
                return Err(err(doc.units.span(), "units", format!("'{other}' is not one of: SI, scaled")));
            }
        };
        let mut specs = Vec::new();
        let mut seen = std::collections::HashSet::new();
        for p in &doc.parameter {
            let name = p.name.get_ref();
            if !seen.insert(name.as_str()) {
                return Err(err(p.name.span(), "name", format!("parameter '{name}' is given twice")));
            }
            let default = match p.value.get_ref() {
                Num::Number(x) => *x,
                Num::Expr(text) => eval(text, &HashMap::new()).map_err(|m| {
                    let m = if m.starts_with("unknown parameter") {
                        format!("'{text}' is not a number or an expression of constants (a value cannot name a parameter)")
                    } else {
                        m
                    };
                    err(p.value.span(), &format!("{name}.value"), m)
                })?,
            };
            let spec = ParamSpec {
                name: leak(name),
                unit: leak(&p.unit),
                default,
                min: p.min.unwrap_or(f64::NEG_INFINITY),
                max: p.max.unwrap_or(f64::INFINITY),
                open: !p.closed,
                kind: if p.angle { ParamKind::Angle } else { ParamKind::Real },
                description: leak(&p.description),
            };
            spec.check(spec.default)
                .map_err(|e| err(p.value.span(), &format!("{name}.value"), e.to_string()))?;
            specs.push(spec);
        }
        let nseg = doc.leg.len();
        if !(1..=2).contains(&nseg) {
            let span = doc.leg.first().map_or(0..0, |s| s.span());
            return Err(err(
                span,
                "leg",
                format!("a leg has 1 segment (straight) or 2 (thigh and shank), not {nseg}"),
            ));
        }
        let kneed = nseg == 2;
        match (&doc.knee, kneed) {
            (None, true) => {
                return Err(err(
                    doc.leg[1].span(),
                    "knee",
                    "a leg of two segments needs a [knee] table with stop = \"hyperextension\"".into(),
                ));
            }
            (Some(k), false) => {
                return Err(err(k.span(), "knee", "a straight leg (one segment) has no knee".into()));
            }
            (Some(k), true) if k.get_ref().stop.get_ref() != "hyperextension" => {
                return Err(err(
                    k.get_ref().stop.span(),
                    "knee.stop",
                    format!(
                        "'{}' is not a supported stop; the knee stop is \"hyperextension\" (the knee locks straight)",
                        k.get_ref().stop.get_ref()
                    ),
                ));
            }
            _ => {}
        }
        if let Some(phases) = &doc.phase {
            let expected: &[(&str, Option<&str>, &str)] = if kneed {
                &[("knee free", Some("free"), "knee strike"), ("knee locked", Some("locked"), "heel strike")]
            } else {
                &[("stance", None, "heel strike")]
            };
            let describe = || {
                expected
                    .iter()
                    .map(|(n, k, e)| match k {
                        Some(k) => format!("'{n}' (knee {k}, ends at {e})"),
                        None => format!("'{n}' (ends at {e})"),
                    })
                    .collect::<Vec<_>>()
                    .join(" then ")
            };
            if phases.len() != expected.len() {
                let span = phases.first().map_or(0..0, |p| p.span());
                return Err(err(
                    span,
                    "phase",
                    format!("{} phases given; this walker's step is {}", phases.len(), describe()),
                ));
            }
            for (p, (n, k, e)) in phases.iter().zip(expected) {
                let q = p.get_ref();
                if q.name != *n || q.knee.as_deref() != *k || q.ends != *e {
                    return Err(err(
                        p.span(),
                        "phase",
                        format!("phase '{}' does not match; this walker's step is {}", q.name, describe()),
                    ));
                }
            }
        }
        if let Some(h) = &doc.hip_control
            && !HIP_LAWS.contains(&h.law.get_ref().as_str())
        {
            return Err(err(
                h.law.span(),
                "hip_control.law",
                format!("'{}' is not a hip law; the laws are: {}", h.law.get_ref(), HIP_LAWS.join(", ")),
            ));
        }
        let torso = doc.torso.is_some();
        let dim = 2 * (nseg + 1 + usize::from(torso));
        let seeds = match &doc.gait {
            Some(g) => {
                if g.seeds.get_ref().len() > MAX_SEEDS {
                    return Err(err(
                        g.seeds.span(),
                        "gait.seeds",
                        format!("{} seeds given; at most {MAX_SEEDS}", g.seeds.get_ref().len()),
                    ));
                }
                for s in g.seeds.get_ref() {
                    if s.len() != dim {
                        return Err(err(
                            g.seeds.span(),
                            "gait.seeds",
                            format!("each seed gives the {dim} state variables, one has {}", s.len()),
                        ));
                    }
                }
                g.seeds.get_ref().clone()
            }
            None => Vec::new(),
        };
        let specs: &'static [ParamSpec] = Box::leak(specs.into_boxed_slice());
        let file = WalkerFile {
            origin: origin.into(),
            name: leak(&doc.name),
            title: leak(&doc.title),
            source: leak(&doc.source),
            scaled,
            specs,
            dim,
            kneed,
            torso,
            seeds,
            text: text.into(),
            doc,
        };
        // every expression must evaluate with the defaults
        let defaults = Params::defaults(file.name, file.specs);
        file.evaluate(&defaults)?;
        file.hip_law(&defaults)?;
        file.pushoff(&defaults)?;
        Ok(file)
    }

    /// The number `v` (a constant or an expression of the parameters in `vars`).
    fn number(&self, vars: &HashMap<&str, f64>, v: &V, field: &str) -> Result<f64> {
        let x = match v.get_ref() {
            Num::Number(x) => Ok(*x),
            Num::Expr(s) => eval(s, vars),
        };
        let line = || line_of(&self.text, v.span().start);
        match x {
            Ok(x) if x.is_finite() => Ok(x),
            Ok(x) => {
                Err(walker_file_error(&self.origin, line(), field, format!("evaluates to {}", shortest(x))))
            }
            Err(m) => Err(walker_file_error(&self.origin, line(), field, m)),
        }
    }

    /// The hip torque law with the parameter values `params` (`None` without `[hip_control]`).
    pub fn hip_law(&self, params: &Params) -> Result<Option<HipLaw>> {
        let Some(h) = &self.doc.hip_control else { return Ok(None) };
        let vars: HashMap<&str, f64> = params.pairs().into_iter().collect();
        let slope = self.number(&vars, &h.virtual_slope, "hip_control.virtual_slope")?;
        let half_pi = std::f64::consts::FRAC_PI_2;
        if slope.abs() >= half_pi {
            return Err(walker_file_error(
                &self.origin,
                line_of(&self.text, h.virtual_slope.span().start),
                "hip_control.virtual_slope",
                format!("is {} rad, must be in (-{half_pi}, {half_pi})", shortest(slope)),
            ));
        }
        let max_torque = self.number(&vars, &h.max_torque, "hip_control.max_torque")?;
        if max_torque <= 0.0 {
            return Err(walker_file_error(
                &self.origin,
                line_of(&self.text, h.max_torque.span().start),
                "hip_control.max_torque",
                format!("is {}, must be > 0 (and finite)", shortest(max_torque)),
            ));
        }
        Ok(Some(HipLaw { virtual_slope: slope, max_torque }))
    }

    /// The model and checks with the parameter values `params`.
    pub fn evaluate(&self, params: &Params) -> Result<(LeggedSpec, Validity)> {
        let vars: HashMap<&str, f64> = params.pairs().into_iter().collect();
        let value = |v: &V, field: &str| self.number(&vars, v, field);
        let nonneg = |v: &V, field: &str| -> Result<f64> {
            let x = value(v, field)?;
            if x < 0.0 {
                return Err(walker_file_error(
                    &self.origin,
                    line_of(&self.text, v.span().start),
                    field,
                    format!("is {}, must be >= 0", shortest(x)),
                ));
            }
            Ok(x)
        };
        let inertia = |m: f64, g: &Option<V>, i: &Option<V>, at: &str| -> Result<f64> {
            match (g, i) {
                (Some(g), None) => {
                    let r = nonneg(g, &format!("{at}.gyration"))?;
                    Ok(m * r * r)
                }
                (None, Some(i)) => nonneg(i, &format!("{at}.inertia")),
                (None, None) => Ok(0.0),
                (Some(g), Some(_)) => Err(walker_file_error(
                    &self.origin,
                    line_of(&self.text, g.span().start),
                    &format!("{at}.gyration"),
                    "give gyration or inertia, not both",
                )),
            }
        };
        let d = &self.doc;
        let mut segments = Vec::new();
        for (i, s) in d.leg.iter().enumerate() {
            let s = s.get_ref();
            let at = format!("leg[{i}]");
            let mass = nonneg(&s.mass, &format!("{at}.mass"))?;
            let length = nonneg(&s.length, &format!("{at}.length"))?;
            segments.push(Segment {
                name: s.name.clone(),
                length,
                mass,
                c: value(&s.c, &format!("{at}.c"))?,
                w: s.w.as_ref().map_or(Ok(0.0), |w| value(w, &format!("{at}.w")))?,
                inertia: inertia(mass, &s.gyration, &s.inertia, &at)?,
            });
        }
        let (foot_radius, foot_centre) = match &d.foot {
            Some(f) => {
                let r = nonneg(&f.radius, "foot.radius")?;
                let c = match &f.centre {
                    Some([a, b]) => [value(a, "foot.centre[0]")?, value(b, "foot.centre[1]")?],
                    None => [0.0, 0.0],
                };
                (r, c)
            }
            None => (0.0, [0.0, 0.0]),
        };
        let torso = match &d.torso {
            Some(t) => {
                let mass = nonneg(&t.mass, "torso.mass")?;
                Some(TorsoSpec {
                    length: nonneg(&t.length, "torso.length")?,
                    mass,
                    c: value(&t.c, "torso.c")?,
                    w: t.w.as_ref().map_or(Ok(0.0), |w| value(w, "torso.w"))?,
                    inertia: inertia(mass, &t.gyration, &t.inertia, "torso")?,
                    kp: value(&t.kp, "torso.kp")?,
                    kd: value(&t.kd, "torso.kd")?,
                    angle: value(&t.angle, "torso.angle")?,
                })
            }
            None => None,
        };
        let knee_stop = match d.knee.as_ref().and_then(|k| k.get_ref().angle.as_ref()) {
            Some(a) => nonneg(a, "knee.angle")?,
            None => 0.0,
        };
        let spec = LeggedSpec {
            knee_stop,
            hip_mass: nonneg(&d.hip.mass, "hip.mass")?,
            segments,
            foot_radius,
            foot_centre,
            torso,
            gravity: value(&d.world.gravity, "world.gravity")?,
            slope: value(&d.world.slope, "world.slope")?,
        };
        let total: f64 = spec.hip_mass
            + spec.segments.iter().map(|s| s.mass).sum::<f64>()
            + spec.torso.as_ref().map_or(0.0, |t| t.mass);
        if total <= 0.0 {
            return Err(AmblerError::Massless { origin: self.origin.clone(), total });
        }
        let v = d.validity.as_ref();
        let validity = Validity {
            normal_force: v.and_then(|v| v.normal_force).unwrap_or(true),
            knee_lock: v.and_then(|v| v.knee_lock).unwrap_or(true),
            lift_off: v.and_then(|v| v.lift_off).unwrap_or(true),
            friction: match v.and_then(|v| v.friction.as_ref()) {
                Some(f) => Some(nonneg(f, "validity.friction")?),
                None => None,
            },
        };
        Ok((spec, validity))
    }
}

impl WalkerFile {
    /// The `[pushoff]` table with the parameter values `params` (`None` without one).
    pub fn pushoff(&self, params: &Params) -> Result<Option<Pushoff>> {
        let Some(p) = &self.doc.pushoff else { return Ok(None) };
        let vars: HashMap<&str, f64> = params.pairs().into_iter().collect();
        let value = |v: &V, field: &str| self.number(&vars, v, field);
        let impulse = value(&p.impulse, "pushoff.impulse")?;
        if impulse < 0.0 {
            let line = line_of(&self.text, p.impulse.span().start);
            return Err(walker_file_error(
                &self.origin,
                line,
                "pushoff.impulse",
                format!("is {}, must be >= 0 (the ground pushes on the trailing foot)", shortest(impulse)),
            ));
        }
        let angle = p.angle.as_ref().map_or(Ok(0.0), |a| value(a, "pushoff.angle"))?;
        if angle.abs() >= std::f64::consts::FRAC_PI_2 {
            let line = line_of(&self.text, p.angle.as_ref().map_or(0, |a| a.span().start));
            return Err(walker_file_error(
                &self.origin,
                line,
                "pushoff.angle",
                format!("is {} rad, must lie in (-pi/2, pi/2) from the trailing leg", shortest(angle)),
            ));
        }
        Ok(Some(Pushoff { impulse, angle }))
    }
}
