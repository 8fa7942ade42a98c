//! A trial through the gait lab in one call: read a C3D trial or a GaitAnalysisToolKit text
//! file, build the sagittal segment model the request names, run inverse dynamics on each leg,
//! and find the gait events. `ambler gait`, `ambler report FILE.c3d` and the Python package's
//! `ambler.gait_trial` all run [`analyse`], so their numbers are the same.

use crate::biomech::anthropometry::{Anthropometry, TABLES};
use crate::biomech::cycle_normalise::{Band, mean_and_sd, mean_sd, per_stride, stance_percent, strides};
use crate::biomech::error::{Result, invalid, out_of_range};
use crate::biomech::events::{EventKind, GaitEvent, force_events, times};
use crate::biomech::inverse::{GRAVITY, JOINTS, LegResult};
use crate::biomech::io::gatk::read_gatk;
use crate::biomech::io::{C3d, Table};
use crate::biomech::leg2d::{FilterSettings, leg2d_inverse, plate_of, side_of};
use crate::biomech::signal::PassStart;
use crate::biomech::trial::{JointCentres, Moments, Side, TrialSettings, c3d_inverse};
use std::path::{Path, PathBuf};

/// Points of the normalised gait cycle: 0, 1, ..., 100 %.
pub const CYCLE_POINTS: usize = 101;

/// Which trial and how to model it. Every option is named as the command line's
/// (`--cutoff`, `--side`, ...) and `None` takes the same default.
#[derive(Debug, Clone, PartialEq)]
pub struct TrialRequest {
    /// A C3D file, or GaitAnalysisToolKit text (`rawdata.txt`).
    pub file: PathBuf,
    /// Body mass \[kg\]; from PROCESSING:Bodymass of a C3D file when `None`.
    pub mass: Option<f64>,
    /// Low-pass cut-off \[Hz\] of markers and forces (6, or 4 with the `leg2d` preset).
    pub cutoff: Option<f64>,
    /// `butterworth` (zero-lag, reset between passes) or `leg2d` (no reset, as
    /// GaitAnalysisToolKit 2013).
    pub filter: Option<String>,
    /// Segment parameters: `winter`, `leg2d`, or a TOML file.
    pub segments: Option<String>,
    /// `leg2d`: GaitAnalysisToolKit's settings that reproduce its refresults.
    pub preset: Option<String>,
    /// `left`, `right` or `both`.
    pub side: String,
    /// Joint centres of a C3D trial: `markers` or `model` (the file's Plug-in Gait bones);
    /// `None` takes `markers` for sagittal moments and `model` for `distal-3d`.
    pub joint_centres: Option<String>,
    /// Moments of a C3D trial: `sagittal` (the planar model, the default) or `distal-3d`
    /// (3-D Newton-Euler on the file's Plug-in Gait segments, flexion moments on the distal
    /// segment's axes as Plug-in Gait reports them).
    pub moments: Option<String>,
}

impl TrialRequest {
    /// The trial `file` with every option at its default.
    pub fn new(file: impl Into<PathBuf>) -> TrialRequest {
        TrialRequest {
            file: file.into(),
            mass: None,
            cutoff: None,
            filter: None,
            segments: None,
            preset: None,
            side: "both".into(),
            joint_centres: None,
            moments: None,
        }
    }

    /// The filter and segments the request asks for.
    pub fn settings(&self) -> Result<(FilterSettings, Anthropometry)> {
        let preset = match self.preset.as_deref() {
            None => false,
            Some("leg2d") => true,
            Some(other) => {
                return Err(invalid(format!("preset '{other}'"), "not known; the presets are: leg2d"));
            }
        };
        let start = match self.filter.as_deref().unwrap_or(if preset { "leg2d" } else { "butterworth" }) {
            "butterworth" => PassStart::Reset,
            "leg2d" => PassStart::Leg2d,
            other => {
                return Err(invalid(format!("filter '{other}'"), "not known; choose butterworth or leg2d"));
            }
        };
        let cutoff = self.cutoff.unwrap_or(if preset { 4.0 } else { 6.0 });
        if !(cutoff.is_finite() && cutoff > 0.0) {
            return Err(out_of_range("cutoff", cutoff, "(0, inf) Hz"));
        }
        let seg = self.segments.as_deref().unwrap_or(if preset { "leg2d" } else { "winter" });
        let anthro = match Anthropometry::builtin(seg) {
            Some(a) => a,
            None if seg.ends_with(".toml") => Anthropometry::from_toml(Path::new(seg))?,
            None => {
                return Err(invalid(
                    format!("segments '{seg}'"),
                    format!("neither a table ({}) nor a .toml file", TABLES.join(", ")),
                ));
            }
        };
        Ok((FilterSettings { cutoff_hz: cutoff, start }, anthro))
    }

    fn sides(&self) -> Result<Vec<Side>> {
        Ok(match self.side.as_str() {
            "both" => vec![Side::Left, Side::Right],
            "left" => vec![Side::Left],
            "right" => vec![Side::Right],
            other => return Err(invalid(format!("side '{other}'"), "not one of: left, right, both")),
        })
    }

    fn moments(&self) -> Result<Moments> {
        match self.moments.as_deref().unwrap_or("sagittal") {
            "sagittal" => Ok(Moments::Sagittal),
            "distal-3d" => Ok(Moments::Distal3d),
            other => Err(invalid(format!("moments '{other}'"), "not one of: sagittal, distal-3d")),
        }
    }

    fn joint_centres(&self, moments: Moments) -> Result<JointCentres> {
        match (self.joint_centres.as_deref(), moments) {
            (None | Some("markers"), Moments::Sagittal) => Ok(JointCentres::Markers),
            (None | Some("model"), Moments::Distal3d) | (Some("model"), Moments::Sagittal) => {
                Ok(JointCentres::Model)
            }
            (Some("markers"), Moments::Distal3d) => Err(invalid(
                "joint-centres 'markers'",
                "--moments distal-3d takes its joint centres with its segment axes from the file's Plug-in Gait segments (FEP, FEO, TIO); leave --joint-centres out or give model",
            )),
            (Some(other), _) => {
                Err(invalid(format!("joint-centres '{other}'"), "not one of: markers, model"))
            }
        }
    }
}

/// One leg of an analysis.
#[derive(Debug, Clone)]
pub struct SideData {
    pub side: &'static str,
    pub result: LegResult,
    pub strikes: Vec<f64>,
    pub offs: Vec<f64>,
    /// Vertical ground reaction under this foot at each sample \[body weights\].
    pub vertical_grf_bw: Vec<f64>,
    /// Where the events came from.
    pub event_source: String,
}

/// A quantity over the gait cycle: name, unit, and the mean and sd across strides.
pub type NamedBand = (String, &'static str, Band);

impl SideData {
    /// Whole strides, foot strike to foot strike.
    pub fn strides(&self) -> Vec<(f64, f64)> {
        strides(&self.result.time, &self.strikes)
    }
    /// Stride time, mean and sd \[s\].
    pub fn stride_time(&self) -> Option<(f64, f64)> {
        let s = self.strides();
        (!s.is_empty()).then(|| mean_and_sd(&s.iter().map(|(a, b)| b - a).collect::<Vec<_>>()))
    }
    /// Stance as a percentage of the stride, mean and sd.
    pub fn stance(&self) -> Option<(f64, f64)> {
        let st = stance_percent(&self.strides(), &self.offs);
        (!st.is_empty()).then(|| mean_and_sd(&st))
    }

    /// The per-sample columns of this leg, named as GaitAnalysisToolKit's refresults
    /// (`hip_angle_rad`, ..., `ankle_power_W_per_kg`) after `prefix`.
    pub fn columns(&self, prefix: &str) -> Vec<(String, Vec<f64>)> {
        let r = &self.result;
        let mut c = Vec::new();
        let each = |c: &mut Vec<(String, Vec<f64>)>, what: &str, v: &[Vec<f64>; 3]| {
            for (j, n) in JOINTS.iter().enumerate() {
                c.push((format!("{prefix}{n}_{what}"), v[j].clone()));
            }
        };
        each(&mut c, "angle_rad", &r.angle);
        each(&mut c, "angvel_rad_s", &r.angvel);
        each(&mut c, "moment_Nm_per_kg", &r.moment);
        for (j, n) in JOINTS.iter().enumerate() {
            c.push((format!("{prefix}{n}_Fx_N_per_kg"), r.force[j][0].clone()));
            c.push((format!("{prefix}{n}_Fy_N_per_kg"), r.force[j][1].clone()));
        }
        each(&mut c, "power_W_per_kg", &r.power);
        c
    }

    /// The quantities of the gait report per sample: (name, unit, values); angles in degrees.
    pub fn report_quantities(&self) -> Vec<(String, &'static str, Vec<f64>)> {
        let r = &self.result;
        let deg = |v: &[f64]| v.iter().map(|x| x.to_degrees()).collect::<Vec<_>>();
        let mut q = Vec::new();
        for (j, n) in JOINTS.iter().enumerate() {
            q.push((format!("{n}_angle"), "deg", deg(&r.angle[j])));
        }
        for (j, n) in JOINTS.iter().enumerate() {
            q.push((format!("{n}_moment"), "N m/kg", r.moment[j].clone()));
        }
        for (j, n) in JOINTS.iter().enumerate() {
            q.push((format!("{n}_power"), "W/kg", r.power[j].clone()));
        }
        q.push(("vertical_grf".into(), "BW", self.vertical_grf_bw.clone()));
        q
    }

    /// Every report quantity over the normalised gait cycle ([`CYCLE_POINTS`] points), mean and
    /// sd across strides; empty without two foot strikes.
    pub fn cycle_bands(&self) -> Vec<NamedBand> {
        let st = self.strides();
        if st.is_empty() {
            return Vec::new();
        }
        self.report_quantities()
            .into_iter()
            .map(|(n, u, v)| (n, u, mean_sd(&per_stride(&self.result.time, &v, &st, CYCLE_POINTS))))
            .collect()
    }
}

/// A trial run through the model.
#[derive(Debug, Clone)]
pub struct Analysis {
    pub file: String,
    /// What the file is, e.g. "C3D, 1206 frames at 100 Hz".
    pub description: String,
    pub mass_kg: f64,
    /// Where the body mass came from (`--mass` or PROCESSING:Bodymass).
    pub mass_source: String,
    pub model: String,
    pub filter: FilterSettings,
    pub anthro: Anthropometry,
    pub sides: Vec<SideData>,
    /// For a C3D trial, the mean total vertical force over whole strides in body weights.
    pub whole_stride_vertical_bw: Option<f64>,
}

impl Analysis {
    /// Every leg's per-sample columns after `time_s`; prefixed `left_`/`right_` when there
    /// are two legs (the table `ambler gait inverse --out` writes).
    pub fn results_table(&self) -> Table {
        let mut t = Table::new(&self.file);
        t.push("time_s", self.sides[0].result.time.clone());
        let one = self.sides.len() == 1;
        for s in &self.sides {
            let prefix = if one { String::new() } else { format!("{}_", s.side) };
            for (n, c) in s.columns(&prefix) {
                t.push(n, c);
            }
        }
        t
    }

    /// The filter in words.
    pub fn filter_name(&self) -> String {
        let kind = match self.filter.start {
            PassStart::Reset => "zero-lag Butterworth (state equation, reset between the passes)",
            PassStart::Leg2d => "leg2d's Butterworth (no reset between the passes, as in 2013)",
        };
        format!("{kind}, cut-off {} Hz", self.filter.cutoff_hz)
    }
}

/// Is `path` a C3D file (by its extension)?
pub fn is_c3d(path: &Path) -> bool {
    path.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("c3d"))
}

/// Read the file and run the inverse dynamics the request asks for.
pub fn analyse(t: &TrialRequest) -> Result<Analysis> {
    let (filter, anthro) = t.settings()?;
    let sides = t.sides()?;
    t.moments()?;
    if let Some(m) = t.mass
        && !(m > 0.0 && m <= 500.0)
    {
        return Err(out_of_range("mass", m, "(0, 500] kg"));
    }
    if is_c3d(&t.file) {
        analyse_c3d(t, filter, anthro, sides)
    } else {
        analyse_gatk(t, filter, anthro, sides)
    }
}

fn analyse_c3d(
    t: &TrialRequest,
    filter: FilterSettings,
    anthro: Anthropometry,
    sides: Vec<Side>,
) -> Result<Analysis> {
    let file = t.file.display().to_string();
    let moments = t.moments()?;
    let joint_centres = t.joint_centres(moments)?;
    let c3d = C3d::read(&t.file)?;
    let settings = TrialSettings {
        filter,
        anthro: anthro.clone(),
        mass_kg: t.mass,
        fz_threshold: 20.0,
        sides,
        joint_centres,
        moments,
    };
    let trial = c3d_inverse(&c3d, &settings)?;
    let mut out_sides = Vec::new();
    for s in trial.sides {
        let event_source = if s.plates.is_empty() {
            "foot kinematics (no plate under the foot)".to_string()
        } else {
            let p: Vec<String> = s.plates.iter().map(|k| (k + 1).to_string()).collect();
            format!("load on plates {} (strikes) and toe motion (offs)", p.join(" and "))
        };
        out_sides.push(SideData {
            side: s.side.name(),
            strikes: times(&s.events, EventKind::FootStrike),
            offs: times(&s.events, EventKind::FootOff),
            result: s.result,
            vertical_grf_bw: s.vertical_grf_bw,
            event_source,
        });
    }
    // Whole strides: first to last foot strike of the right foot (or the first side).
    let whole = out_sides.iter().find(|s| s.side == "right").or(out_sides.first()).and_then(|s| {
        let (a, b) = (*s.strikes.first()?, *s.strikes.last()?);
        let v: Vec<f64> = trial
            .analog_time
            .iter()
            .zip(&trial.total_vertical_n)
            .filter(|(t, _)| **t >= a && **t < b)
            .map(|(_, f)| *f)
            .collect();
        (b > a && !v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64 / (trial.mass_kg * GRAVITY))
    });
    let f = trial.forward;
    Ok(Analysis {
        file,
        description: format!(
            "C3D, {} frames at {} Hz, {} analog channels at {} Hz",
            c3d.n_frames,
            c3d.point_rate,
            c3d.n_analog(),
            c3d.analog_rate
        ),
        mass_kg: trial.mass_kg,
        mass_source: if t.mass.is_some() { "--mass".into() } else { "PROCESSING:Bodymass".into() },
        model: format!(
            "sagittal, projected onto the plane of progression (forward = ({:.3}, {:.3}, {:.3}) in lab axes){}",
            f[0],
            f[1],
            f[2],
            match (settings.moments, settings.joint_centres) {
                (Moments::Distal3d, _) => {
                    "; joint centres from the file's model outputs; moments, forces and powers by 3-D Newton-Euler on its Plug-in Gait segments, flexion moments on the distal segment's lateral axis"
                }
                (Moments::Sagittal, JointCentres::Model) => "; joint centres from the file's model outputs",
                (Moments::Sagittal, JointCentres::Markers) => "",
            }
        ),
        filter,
        anthro,
        sides: out_sides,
        whole_stride_vertical_bw: whole,
    })
}

fn analyse_gatk(
    t: &TrialRequest,
    filter: FilterSettings,
    anthro: Anthropometry,
    sides: Vec<Side>,
) -> Result<Analysis> {
    let file = t.file.display().to_string();
    if let Some(what) = t
        .joint_centres
        .as_deref()
        .filter(|j| *j != "markers")
        .map(|j| format!("joint-centres {j}"))
        .or_else(|| t.moments.as_deref().filter(|m| *m != "sagittal").map(|m| format!("moments {m}")))
    {
        return Err(invalid(
            what,
            format!(
                "needs a C3D file with model outputs; {file} is GaitAnalysisToolKit text, whose joints are its markers"
            ),
        ));
    }
    let table = read_gatk(&t.file)?;
    let Some(mass) = t.mass else {
        return Err(invalid(
            file,
            "a GaitAnalysisToolKit file does not hold the body mass; give it with --mass KG",
        ));
    };
    let side = if side_of(&table)? == "R" { Side::Right } else { Side::Left };
    if !sides.contains(&side) {
        return Err(invalid(
            file,
            format!("holds only the {} leg; --side {} asks for another", side.name(), t.side),
        ));
    }
    let result = leg2d_inverse(&table, mass, filter, &anthro)?;
    let (events, vertical) = gatk_events(&table, 20.0, mass)?;
    Ok(Analysis {
        description: format!("GaitAnalysisToolKit text, {} samples", table.n_rows()),
        mass_kg: mass,
        mass_source: "--mass".into(),
        model: "sagittal (the file is 2-D: x forward, y up)".into(),
        filter,
        anthro,
        sides: vec![SideData {
            side: side.name(),
            result,
            strikes: times(&events, EventKind::FootStrike),
            offs: times(&events, EventKind::FootOff),
            vertical_grf_bw: vertical,
            event_source: format!("force plate {}", plate_of(&table)?),
        }],
        whole_stride_vertical_bw: None,
        file,
    })
}

/// Events from a GaitAnalysisToolKit file's plate (vertical channel ForY), and the vertical
/// force in body weights.
pub fn gatk_events(table: &Table, threshold: f64, mass: f64) -> Result<(Vec<GaitEvent>, Vec<f64>)> {
    let plate = plate_of(table)?;
    let t = table.finite_column("TimeStamp")?;
    let fy = table.finite_column(&format!("{plate}.ForY"))?;
    let ev = force_events(t, fy, threshold, 0.05);
    Ok((ev, fy.iter().map(|f| f / (mass * GRAVITY)).collect()))
}
