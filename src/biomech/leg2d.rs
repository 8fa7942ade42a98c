//! GaitAnalysisToolKit's 2-D treadmill inverse dynamics (`leg2d.m`, van den Bogert and Moore,
//! GaitAnalysisToolKit 0.2.0) on its own text files: markers SHO, GTRO, LEK, LM, HEE, MT5 of one
//! side (x forward, y up, m) and one force plate (ForX, ForY in N, MomZ in N m about the lab
//! origin, the load of the plate on the foot).
//!
//! Segments: trunk SHO -> GTRO (the hip angle's reference), thigh GTRO -> LEK, shank LEK -> LM,
//! foot HEE -> MT5 (axis and body); joints at GTRO, LEK and LM. Every marker coordinate and every
//! plate channel (divided by body mass) goes through the same filter; markers are filtered over
//! their finite samples and the gaps interpolated afterwards.

use crate::biomech::anthropometry::Anthropometry;
use crate::biomech::error::{BiomechError, Result, out_of_range};
use crate::biomech::inverse::{LegResult, LegTracks, inverse_dynamics};
use crate::biomech::io::Table;
use crate::biomech::segments::Track;
use crate::biomech::signal::{PassStart, lowpass_values};

/// The filter: cut-off of the pair of passes and how the forward pass starts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FilterSettings {
    pub cutoff_hz: f64,
    pub start: PassStart,
}

impl FilterSettings {
    /// The cut-off must lie below the Nyquist frequency of the samples.
    pub fn check(&self, rate_hz: f64) -> Result<()> {
        let nyquist = rate_hz / 2.0;
        // f_c = f_0 / 0.802 is what each pass uses; keep it below Nyquist.
        let top = nyquist * 0.802;
        if !(self.cutoff_hz > 0.0 && self.cutoff_hz < top) {
            return Err(out_of_range(
                "cut-off [Hz]",
                self.cutoff_hz,
                format!("(0, {top:.4}) at {rate_hz} Hz sampling"),
            ));
        }
        Ok(())
    }
}

/// `leg2d`'s settings that reproduce `refresults.mat`: 4 Hz, no reset between the passes,
/// and the 2013 segment table ([`Anthropometry::leg2d_2013`]).
pub fn leg2d_2013_filter() -> FilterSettings {
    FilterSettings { cutoff_hz: 4.0, start: PassStart::Leg2d }
}

/// Body mass in (0, 500] kg.
pub fn check_mass(mass_kg: f64) -> Result<()> {
    if !(mass_kg > 0.0 && mass_kg <= 500.0) {
        return Err(out_of_range("body mass [kg]", mass_kg, "(0, 500]"));
    }
    Ok(())
}

/// The side ("R" or "L") whose markers the table holds (R first).
pub fn side_of(table: &Table) -> Result<&'static str> {
    for side in ["R", "L"] {
        if table.names.iter().any(|n| *n == format!("{side}GTRO.PosX")) {
            return Ok(side);
        }
    }
    Err(BiomechError::UnknownMarker {
        path: table.path.clone(),
        label: "RGTRO or LGTRO".into(),
        known: table.names.join(", "),
    })
}

/// The force plate whose channels the table holds (`FP1`, `FP2`, ...).
pub fn plate_of(table: &Table) -> Result<String> {
    table.names.iter().find_map(|n| n.strip_suffix(".ForX").map(str::to_string)).ok_or_else(|| {
        BiomechError::UnknownChannel {
            path: table.path.clone(),
            label: "FP*.ForX".into(),
            known: table.names.join(", "),
        }
    })
}

/// Inverse dynamics of the table's leg.
pub fn leg2d_inverse(
    table: &Table,
    mass_kg: f64,
    filter: FilterSettings,
    anthro: &Anthropometry,
) -> Result<LegResult> {
    check_mass(mass_kg)?;
    anthro.check()?;
    let t = table.finite_column("TimeStamp")?;
    if t.len() < 3 {
        return Err(BiomechError::Invalid {
            what: table.path.clone(),
            reason: format!("{} samples; at least 3 needed", t.len()),
        });
    }
    if t.iter().any(|v| !v.is_finite()) {
        return Err(BiomechError::Invalid {
            what: table.path.clone(),
            reason: "a TimeStamp is missing".into(),
        });
    }
    let rate = (t.len() - 1) as f64 / (t[t.len() - 1] - t[0]);
    filter.check(rate)?;
    let side = side_of(table)?;
    let track = |m: &str| -> Result<Track> {
        let name = format!("{side}{m}");
        let x = table.finite_column(&format!("{name}.PosX"))?;
        let y = table.finite_column(&format!("{name}.PosY"))?;
        Track::filtered(t, x, y, filter.cutoff_hz, filter.start, &format!("{}: marker {name}", table.path))
    };
    let (sho, gtro, lek, lm, hee, mt5) =
        (track("SHO")?, track("GTRO")?, track("LEK")?, track("LM")?, track("HEE")?, track("MT5")?);
    let plate = plate_of(table)?;
    let channel = |c: &str| -> Result<Vec<f64>> {
        let name = format!("{plate}.{c}");
        let v = table.finite_column(&name)?;
        if v.iter().any(|x| !x.is_finite()) {
            return Err(BiomechError::Invalid {
                what: format!("{}: {name}", table.path),
                reason: "a force-plate sample is missing".into(),
            });
        }
        let per_kg: Vec<f64> = v.iter().map(|x| x / mass_kg).collect();
        Ok(lowpass_values(t, &per_kg, filter.cutoff_hz, filter.start))
    };
    let (fx, fy, mz) = (channel("ForX")?, channel("ForY")?, channel("MomZ")?);
    let load: Vec<[f64; 3]> = (0..t.len()).map(|i| [fx[i], fy[i], mz[i]]).collect();
    let leg = LegTracks {
        trunk_top: sho,
        trunk_bottom: gtro.clone(),
        hip: gtro,
        knee: lek,
        ankle: lm,
        heel: hee.clone(),
        toe: mt5.clone(),
        foot_from: hee,
        foot_to: mt5,
    };
    Ok(inverse_dynamics(t, &leg, &load, anthro))
}
