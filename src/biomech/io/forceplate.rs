//! Force plates of a C3D file (FORCE_PLATFORM group; C3D.org user guide, ch. 5): the six
//! channels of a type-2 plate (or type 4 through its CAL_MATRIX) turned into the ground reaction
//! force, the centre of pressure and the free moment, in lab axes.
//!
//! With the plate's axes from its corners (x = c1 - c2, y = c1 - c4, z = x * y, as the standard
//! numbers them) as the columns of R, the mean of the corners C, and ORIGIN o (from the
//! transducer's origin to the centre of the surface, in plate axes, z below the surface):
//!
//! * moment about the surface centre, plate axes: `M_c = M + F x o`
//! * centre of pressure, plate axes: `p = (-M_c,y / F_z, M_c,x / F_z, 0)`
//! * free moment (about p): `T = M_c + F x p` (only its z component is non-zero)
//! * lab axes: `F_lab = R F`, `COP_lab = R p + C`, `T_lab = R T`.
//!
//! Files that store ORIGIN with z above the surface (z > 0) are read with the sign of o
//! flipped, as ezc3d and BTK do. The result is the load on the subject as the file's sign
//! convention gives it; for the Vicon/Motek files tested here, F_z > 0 when the plate is loaded.

use super::c3d::C3d;
use crate::biomech::error::{BiomechError, Result};
use crate::biomech::vec3::{cross, sub, unit};

/// One plate's geometry and channels.
#[derive(Debug, Clone, PartialEq)]
pub struct ForcePlate {
    /// FORCE_PLATFORM:TYPE (2 or 4).
    pub kind: u32,
    /// CORNERS in lab axes, in the point units.
    pub corners: [[f64; 3]; 4],
    /// ORIGIN in plate axes, z below the surface.
    pub origin: [f64; 3],
    /// Zero-based analog channels of Fx, Fy, Fz, Mx, My, Mz.
    pub channels: [usize; 6],
    /// CAL_MATRIX of a type-4 plate (row-major), identity for type 2.
    pub calibration: [[f64; 6]; 6],
    /// Factor that turns the moment channels into force units times point units.
    pub moment_factor: f64,
}

/// The load of one plate at every analog sample, in lab axes.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PlateLoad {
    /// Ground reaction force \[N\].
    pub force: Vec<[f64; 3]>,
    /// Centre of pressure [point units]; NaN where F_z is below the threshold.
    pub cop: Vec<[f64; 3]>,
    /// Free moment about the vertical at the centre of pressure [N point-unit]; NaN where F_z
    /// is below the threshold.
    pub free_moment: Vec<f64>,
}

impl ForcePlate {
    /// The columns of R: the plate's x, y, z axes in lab axes.
    pub fn axes(&self) -> [[f64; 3]; 3] {
        let c = &self.corners;
        let x = sub(c[0], c[1]);
        let y0 = sub(c[0], c[3]);
        let z = cross(x, y0);
        let y = cross(z, x);
        [unit(x), unit(y), unit(z)]
    }

    /// Mean of the four corners (the centre of the surface) in lab axes.
    pub fn centre(&self) -> [f64; 3] {
        let mut m = [0.0; 3];
        for c in &self.corners {
            for k in 0..3 {
                m[k] += c[k] / 4.0;
            }
        }
        m
    }
}

/// The plates described in the file's FORCE_PLATFORM group.
pub fn force_plates(c3d: &C3d) -> Result<Vec<ForcePlate>> {
    let p = &c3d.parameters;
    let bad = |name: &str, reason: String| BiomechError::BadParameter {
        path: c3d.path.clone(),
        group: "FORCE_PLATFORM".into(),
        name: name.into(),
        reason,
    };
    let Some(used) = p.unsigned("FORCE_PLATFORM", "USED") else { return Ok(Vec::new()) };
    let used = used as usize;
    let types = p.numbers("FORCE_PLATFORM", "TYPE").unwrap_or_default();
    let corners = p.numbers("FORCE_PLATFORM", "CORNERS").unwrap_or_default();
    let origins = p.numbers("FORCE_PLATFORM", "ORIGIN").unwrap_or_default();
    let channel = p.get("FORCE_PLATFORM", "CHANNEL");
    let channels = p.numbers("FORCE_PLATFORM", "CHANNEL").unwrap_or_default();
    let per_plate = channel.and_then(|c| c.dims.first().copied()).unwrap_or(6);
    if types.len() < used {
        return Err(bad("TYPE", format!("{} values for {used} plates", types.len())));
    }
    if corners.len() < 12 * used {
        return Err(bad("CORNERS", format!("{} values for {used} plates (12 each)", corners.len())));
    }
    if origins.len() < 3 * used {
        return Err(bad("ORIGIN", format!("{} values for {used} plates (3 each)", origins.len())));
    }
    if per_plate < 6 || channels.len() < per_plate * used {
        return Err(bad("CHANNEL", format!("{} values for {used} plates (6 each)", channels.len())));
    }
    let cal = p.numbers("FORCE_PLATFORM", "CAL_MATRIX").unwrap_or_default();
    let point_units = c3d.point_units.to_ascii_lowercase();
    let mut out = Vec::with_capacity(used);
    for i in 0..used {
        let kind = types[i] as u32;
        if kind != 2 && kind != 4 {
            return Err(bad(
                "TYPE",
                format!("plate {} is of type {kind}; the types read are 2 and 4", i + 1),
            ));
        }
        let mut c = [[0.0; 3]; 4];
        for (k, corner) in c.iter_mut().enumerate() {
            for j in 0..3 {
                corner[j] = corners[12 * i + 3 * k + j];
            }
        }
        let mut o = [origins[3 * i], origins[3 * i + 1], origins[3 * i + 2]];
        if o[2] > 0.0 {
            o = [-o[0], -o[1], -o[2]];
        }
        let mut ch = [0usize; 6];
        for (k, slot) in ch.iter_mut().enumerate() {
            let v = channels[per_plate * i + k];
            if !(v >= 1.0 && (v as usize) <= c3d.n_analog()) {
                return Err(bad(
                    "CHANNEL",
                    format!(
                        "plate {} channel {} = {v} is outside the analog channels 1..={}",
                        i + 1,
                        k + 1,
                        c3d.n_analog()
                    ),
                ));
            }
            *slot = v as usize - 1;
        }
        let mut calibration = [[0.0; 6]; 6];
        for (r, row) in calibration.iter_mut().enumerate() {
            row[r] = 1.0;
        }
        if kind == 4 {
            if cal.len() < 36 * (i + 1) {
                return Err(bad(
                    "CAL_MATRIX",
                    format!("{} values; a type-4 plate {} needs 36", cal.len(), i + 1),
                ));
            }
            for (r, row) in calibration.iter_mut().enumerate() {
                for (col, v) in row.iter_mut().enumerate() {
                    *v = cal[36 * i + 6 * col + r];
                }
            }
        }
        let moment_unit = c3d.analog_units.get(ch[3]).map(|u| u.to_ascii_lowercase()).unwrap_or_default();
        let moment_factor = match (moment_unit.as_str(), point_units.as_str()) {
            ("nm", "mm") => 1000.0,
            ("nmm", "m") => 0.001,
            _ => 1.0,
        };
        out.push(ForcePlate { kind, corners: c, origin: o, channels: ch, calibration, moment_factor });
    }
    Ok(out)
}

/// The load of `plate` at every analog sample; COP and free moment only where F_z > `fz_min`.
pub fn plate_load(c3d: &C3d, plate: &ForcePlate, fz_min: f64) -> PlateLoad {
    let n = c3d.n_analog();
    let samples = c3d.analogs.len().checked_div(n).unwrap_or(0);
    let r = plate.axes();
    let centre = plate.centre();
    let to_lab =
        |v: [f64; 3]| -> [f64; 3] { [0, 1, 2].map(|k| r[0][k] * v[0] + r[1][k] * v[1] + r[2][k] * v[2]) };
    let mut load = PlateLoad {
        force: Vec::with_capacity(samples),
        cop: Vec::with_capacity(samples),
        free_moment: Vec::with_capacity(samples),
    };
    for s in 0..samples {
        let row = &c3d.analogs[s * n..(s + 1) * n];
        let mut raw = plate.channels.map(|c| row[c]);
        for v in &mut raw[3..] {
            *v *= plate.moment_factor;
        }
        let d: [f64; 6] = std::array::from_fn(|i| (0..6).map(|j| plate.calibration[i][j] * raw[j]).sum());
        let f = [d[0], d[1], d[2]];
        let m0 = [d[3], d[4], d[5]];
        let fo = cross(f, plate.origin);
        let mc = [m0[0] + fo[0], m0[1] + fo[1], m0[2] + fo[2]];
        let f_lab = to_lab(f);
        load.force.push(f_lab);
        if f_lab[2].abs() > fz_min && f_lab[2] > 0.0 {
            let p = [-mc[1] / f[2], mc[0] / f[2], 0.0];
            let fp = cross(f, p);
            let t = [mc[0] + fp[0], mc[1] + fp[1], mc[2] + fp[2]];
            let cop = to_lab(p);
            load.cop.push([cop[0] + centre[0], cop[1] + centre[1], cop[2] + centre[2]]);
            load.free_moment.push(to_lab(t)[2]);
        } else {
            load.cop.push([f64::NAN; 3]);
            load.free_moment.push(f64::NAN);
        }
    }
    load
}
