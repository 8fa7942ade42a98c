//! Named walker parameters with units, paper defaults and valid ranges, and their parsing
//! from `NAME=VALUE` (angles accept a `deg` or `rad` suffix).

use crate::error::{AmblerError, Result};
use serde::Serialize;

/// What kind of number a parameter is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ParamKind {
    Real,
    /// Radians internally; `deg` and `rad` suffixes accepted.
    Angle,
    Integer,
}

/// One named parameter.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct ParamSpec {
    pub name: &'static str,
    pub unit: &'static str,
    pub default: f64,
    /// Lower and upper limits; `open` says whether the limits themselves are excluded.
    pub min: f64,
    pub max: f64,
    pub open: bool,
    pub kind: ParamKind,
    pub description: &'static str,
}

impl ParamSpec {
    /// An angle in radians on the open range `(-pi/2, pi/2)` (a slope, a lean, a direction).
    pub const fn angle(name: &'static str, default: f64, description: &'static str) -> ParamSpec {
        ParamSpec {
            name,
            unit: "rad",
            default,
            min: -std::f64::consts::FRAC_PI_2,
            max: std::f64::consts::FRAC_PI_2,
            open: true,
            kind: ParamKind::Angle,
            description,
        }
    }

    /// A real parameter on the open range `(0, inf)` (a mass, a length, a stiffness, gravity).
    pub const fn positive(
        name: &'static str,
        unit: &'static str,
        default: f64,
        description: &'static str,
    ) -> ParamSpec {
        ParamSpec {
            name,
            unit,
            default,
            min: 0.0,
            max: f64::INFINITY,
            open: true,
            kind: ParamKind::Real,
            description,
        }
    }

    /// A real parameter on the closed range `[min, max]`.
    pub const fn closed(
        name: &'static str,
        unit: &'static str,
        default: f64,
        (min, max): (f64, f64),
        description: &'static str,
    ) -> ParamSpec {
        ParamSpec { name, unit, default, min, max, open: false, kind: ParamKind::Real, description }
    }

    /// A real parameter on the closed range `[0, max]`, 0 by default (an actuator that is off
    /// unless set: an impulse, a work, a torso mass).
    pub const fn non_negative(
        name: &'static str,
        unit: &'static str,
        max: f64,
        description: &'static str,
    ) -> ParamSpec {
        ParamSpec { name, unit, default: 0.0, min: 0.0, max, open: false, kind: ParamKind::Real, description }
    }

    /// The valid range as text, e.g. `(0, inf)` or `[3, 100]`; an infinite end is always
    /// open (`[0, inf)`): no parameter may be infinite.
    pub fn range_text(&self) -> String {
        let l = if self.open || self.min.is_infinite() { '(' } else { '[' };
        let r = if self.open || self.max.is_infinite() { ')' } else { ']' };
        let fmt = |v: f64| {
            if v.is_infinite() {
                if v > 0.0 { "inf".to_string() } else { "-inf".to_string() }
            } else if self.kind == ParamKind::Angle {
                format!("{:.6} rad ({:.4} deg)", v, v.to_degrees())
            } else {
                crate::io::shortest(v)
            }
        };
        format!("{l}{}, {}{r}", fmt(self.min), fmt(self.max))
    }

    /// The valid range as a table shows it: angles in degrees to four decimals at most
    /// (`(-90 deg, 90 deg)`), the rest as [`ParamSpec::range_text`].
    pub fn range_text_compact(&self) -> String {
        if self.kind != ParamKind::Angle {
            return self.range_text();
        }
        let l = if self.open || self.min.is_infinite() { '(' } else { '[' };
        let r = if self.open || self.max.is_infinite() { ')' } else { ']' };
        let fmt = |v: f64| {
            if v.is_infinite() {
                return if v > 0.0 { "inf".to_string() } else { "-inf".to_string() };
            }
            let d = format!("{:.4}", v.to_degrees());
            let d = d.trim_end_matches('0').trim_end_matches('.');
            format!("{} deg", if d == "-0" { "0" } else { d })
        };
        format!("{l}{}, {}{r}", fmt(self.min), fmt(self.max))
    }

    fn contains(&self, v: f64) -> bool {
        if self.open { v > self.min && v < self.max } else { v >= self.min && v <= self.max }
    }

    /// Parse a value for this parameter.
    pub fn parse(&self, text: &str) -> Result<f64> {
        let t = text.trim();
        let (num, scale) = if let Some(s) = t.strip_suffix("deg") {
            (s, std::f64::consts::PI / 180.0)
        } else if let Some(s) = t.strip_suffix("rad") {
            (s, 1.0)
        } else {
            (t, 1.0)
        };
        if num.len() != t.len() && self.kind != ParamKind::Angle {
            return Err(AmblerError::NotAnAngle { name: self.name.into(), value: text.into() });
        }
        let v: f64 = num.trim().parse().map_err(|_| AmblerError::BadNumber {
            name: self.name.into(),
            value: text.into(),
            hint: if self.kind == ParamKind::Angle {
                " (angles are in radians, or give a suffix: 3deg)".into()
            } else {
                String::new()
            },
        })?;
        let v = v * scale;
        self.check(v)?;
        Ok(v)
    }

    /// Check a value against the kind and range. Subnormal values (nonzero, below
    /// `f64::MIN_POSITIVE`) are refused in every range: no physical quantity is meant by them,
    /// and they make the dynamics lose all precision.
    pub fn check(&self, v: f64) -> Result<()> {
        if !v.is_finite() || !self.contains(v) {
            return Err(AmblerError::OutOfRange {
                name: self.name.into(),
                value: v,
                range: self.range_text(),
            });
        }
        if v != 0.0 && v.abs() < f64::MIN_POSITIVE {
            return Err(AmblerError::Subnormal { name: self.name.into(), value: v });
        }
        if self.kind == ParamKind::Integer && v.fract() != 0.0 {
            return Err(AmblerError::NotAnInteger { name: self.name.into(), value: v });
        }
        Ok(())
    }
}

/// Values for a walker's parameters, in the order of its specs.
#[derive(Clone, Debug)]
pub struct Params {
    pub model: &'static str,
    pub specs: &'static [ParamSpec],
    pub values: Vec<f64>,
    /// Which parameters the user set explicitly.
    pub set_by_user: Vec<bool>,
    /// Parameters the walker changed to stay consistent with the ones set (the compass gait's
    /// `l = a + b`), each said in a sentence for the user.
    pub derived: Vec<String>,
}

impl Params {
    pub fn defaults(model: &'static str, specs: &'static [ParamSpec]) -> Self {
        Params {
            model,
            specs,
            values: specs.iter().map(|s| s.default).collect(),
            set_by_user: vec![false; specs.len()],
            derived: Vec::new(),
        }
    }

    fn index(&self, name: &str) -> Result<usize> {
        self.specs.iter().position(|s| s.name == name).ok_or_else(|| AmblerError::UnknownParameter {
            model: self.model.into(),
            name: name.into(),
            valid: self.specs.iter().map(|s| s.name).collect::<Vec<_>>().join(", "),
        })
    }

    /// Apply `NAME=VALUE`.
    pub fn assign(&mut self, text: &str) -> Result<()> {
        let (name, value) =
            text.split_once('=').ok_or_else(|| AmblerError::BadAssignment { text: text.into() })?;
        let i = self.index(name.trim())?;
        self.values[i] = self.specs[i].parse(value)?;
        self.set_by_user[i] = true;
        Ok(())
    }

    /// Set a value by name, checked against its range.
    pub fn set(&mut self, name: &str, v: f64) -> Result<()> {
        let i = self.index(name)?;
        self.specs[i].check(v)?;
        self.values[i] = v;
        self.set_by_user[i] = true;
        Ok(())
    }

    /// The value of a parameter; panics on a name the model does not have (a programming error).
    pub fn get(&self, name: &str) -> f64 {
        self.values[self.index(name).unwrap_or_else(|_| panic!("no parameter {name}"))]
    }

    pub fn was_set(&self, name: &str) -> bool {
        self.index(name).map(|i| self.set_by_user[i]).unwrap_or(false)
    }

    /// `(name, value)` pairs in spec order.
    pub fn pairs(&self) -> Vec<(&'static str, f64)> {
        self.specs.iter().map(|s| s.name).zip(self.values.iter().copied()).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SPECS: &[ParamSpec] = &[
        ParamSpec {
            name: "slope",
            unit: "rad",
            default: 0.009,
            min: -std::f64::consts::FRAC_PI_2,
            max: std::f64::consts::FRAC_PI_2,
            open: true,
            kind: ParamKind::Angle,
            description: "",
        },
        ParamSpec {
            name: "m",
            unit: "kg",
            default: 5.0,
            min: 0.0,
            max: f64::INFINITY,
            open: true,
            kind: ParamKind::Real,
            description: "",
        },
    ];

    #[test]
    fn degrees_are_converted() {
        let mut p = Params::defaults("t", SPECS);
        p.assign("slope=3deg").unwrap();
        assert!((p.get("slope") - 3f64.to_radians()).abs() < 1e-16);
    }

    #[test]
    fn compact_range_gives_angles_in_degrees() {
        let slope = SPECS.iter().find(|s| s.name == "slope").unwrap();
        assert_eq!(slope.range_text_compact(), "(-90 deg, 90 deg)");
        let m = SPECS.iter().find(|s| s.name == "m").unwrap();
        assert_eq!(m.range_text_compact(), m.range_text());
    }

    #[test]
    fn bad_inputs_name_the_value_and_range() {
        let mut p = Params::defaults("t", SPECS);
        let e = p.assign("m=-1").unwrap_err().to_string();
        assert!(e.contains("m") && e.contains("-1") && e.contains("(0, inf)"), "{e}");
        let e = p.assign("slope=100deg").unwrap_err().to_string();
        assert!(e.contains("outside"), "{e}");
        let e = p.assign("mass=1").unwrap_err().to_string();
        assert!(e.contains("slope, m"), "{e}");
        assert!(matches!(p.assign("m=3deg"), Err(AmblerError::NotAnAngle { .. })));
        assert!(matches!(p.assign("m=abc"), Err(AmblerError::BadNumber { .. })));
        assert!(matches!(p.assign("m"), Err(AmblerError::BadAssignment { .. })));
    }

    // issue 12: `--set pushoff_work=5e-324` reached the eigenvalue solver; `torso_mass = inf is
    // outside its valid range [0, inf]` read as a contradiction
    #[test]
    fn issue_12_subnormals_refused_and_infinite_ends_open() {
        let mut p = Params::defaults("t", SPECS);
        assert!(matches!(p.assign("m=5e-324"), Err(AmblerError::Subnormal { .. })));
        let e = p.assign("m=1e-310").unwrap_err().to_string();
        assert!(e.contains("1e-310") && e.contains("2.2250738585072014e-308"), "{e}");
        p.assign("m=1e-300").unwrap();
        let nonneg = ParamSpec::non_negative("w", "J", f64::INFINITY, "");
        assert_eq!(nonneg.range_text(), "[0, inf)");
        let e = nonneg.parse("inf").unwrap_err().to_string();
        assert!(e.contains("= inf is outside its valid range [0, inf)"), "{e}");
        let e = nonneg.parse("-1e308").unwrap_err().to_string();
        assert!(e.contains("= -1e308 "), "{e}");
        assert_eq!(nonneg.parse("0").unwrap(), 0.0);
    }
}
