//! Segment parameters as fractions of body mass and segment length: Winter's table, the
//! parameters of GaitAnalysisToolKit's 2013 `leg2d` run, or a TOML file.
//!
//! A TOML file names its source and gives each of foot, shank and thigh:
//!
//! ```toml
//! source = "Winter 2009, Table 4.1"
//! [foot]
//! mass_fraction = 0.0145      # segment mass / body mass
//! com_fraction = 0.5          # centre of mass from the proximal end / segment length
//! gyration_fraction = 0.475   # radius of gyration about the centre of mass / segment length
//! [shank]
//! ...
//! ```

use crate::biomech::error::{BiomechError, Result, out_of_range};
use serde::Deserialize;
use std::path::Path;

/// One segment's parameters.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SegmentParams {
    /// Segment mass / body mass, in (0, 1).
    pub mass_fraction: f64,
    /// Distance of the centre of mass from the proximal end / segment length, in [0, 1].
    pub com_fraction: f64,
    /// Radius of gyration about the centre of mass / segment length, > 0.
    pub gyration_fraction: f64,
}

/// Parameters of the three segments of a leg.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Anthropometry {
    #[serde(default)]
    pub name: String,
    pub source: String,
    pub foot: SegmentParams,
    pub shank: SegmentParams,
    pub thigh: SegmentParams,
}

/// The built-in tables, by the name `--segments` takes.
pub const TABLES: [&str; 2] = ["winter", "leg2d"];

impl Anthropometry {
    /// Winter 2009, "Biomechanics and Motor Control of Human Movement", 4th ed., Table 4.1:
    /// foot (lateral malleolus / head of metatarsal II) 0.0145, 0.50, 0.475; leg (femoral
    /// condyles / medial malleolus) 0.0465, 0.433, 0.302; thigh (greater trochanter / femoral
    /// condyles) 0.100, 0.433, 0.323.
    pub fn winter() -> Anthropometry {
        Anthropometry {
            name: "winter".into(),
            source: "Winter 2009, Biomechanics and Motor Control of Human Movement, 4th ed., Table 4.1"
                .into(),
            foot: SegmentParams { mass_fraction: 0.0145, com_fraction: 0.50, gyration_fraction: 0.475 },
            shank: SegmentParams { mass_fraction: 0.0465, com_fraction: 0.433, gyration_fraction: 0.302 },
            thigh: SegmentParams { mass_fraction: 0.100, com_fraction: 0.433, gyration_fraction: 0.323 },
        }
    }

    /// The parameters that reproduce GaitAnalysisToolKit 0.2.0's `refresults.mat` (2013): thigh
    /// and shank carry the foot's mass fraction and radius of gyration (a bug of that code), with
    /// their own centre-of-mass fractions. Physically wrong above the ankle; kept as a regression
    /// oracle only.
    pub fn leg2d_2013() -> Anthropometry {
        let w = Anthropometry::winter();
        let bug = |own: SegmentParams| SegmentParams { com_fraction: own.com_fraction, ..w.foot };
        Anthropometry {
            name: "leg2d".into(),
            source: "GaitAnalysisToolKit 0.2.0 leg2d as run for refresults.mat (2013): thigh and shank with the foot's mass and gyration fractions".into(),
            foot: w.foot,
            shank: bug(w.shank),
            thigh: bug(w.thigh),
        }
    }

    /// A built-in table by name (see [`TABLES`]).
    pub fn builtin(name: &str) -> Option<Anthropometry> {
        match name {
            "winter" => Some(Anthropometry::winter()),
            "leg2d" => Some(Anthropometry::leg2d_2013()),
            _ => None,
        }
    }

    /// Read a table from a TOML file and check it.
    pub fn from_toml(path: &Path) -> Result<Anthropometry> {
        let name = path.display().to_string();
        let text = std::fs::read_to_string(path)
            .map_err(|e| BiomechError::Unreadable { path: name.clone(), reason: e.to_string() })?;
        let mut a: Anthropometry = toml::from_str(&text)
            .map_err(|e| BiomechError::Unreadable { path: name.clone(), reason: e.message().to_string() })?;
        if a.name.is_empty() {
            a.name = name;
        }
        a.check()?;
        Ok(a)
    }

    /// Every fraction inside its valid range.
    pub fn check(&self) -> Result<()> {
        for (seg, p) in [("foot", &self.foot), ("shank", &self.shank), ("thigh", &self.thigh)] {
            if !(p.mass_fraction > 0.0 && p.mass_fraction < 1.0) {
                return Err(out_of_range(format!("{seg}.mass_fraction"), p.mass_fraction, "(0, 1)"));
            }
            if !(0.0..=1.0).contains(&p.com_fraction) {
                return Err(out_of_range(format!("{seg}.com_fraction"), p.com_fraction, "[0, 1]"));
            }
            if !(p.gyration_fraction > 0.0 && p.gyration_fraction.is_finite()) {
                return Err(out_of_range(
                    format!("{seg}.gyration_fraction"),
                    p.gyration_fraction,
                    "(0, inf)",
                ));
            }
        }
        Ok(())
    }
}
