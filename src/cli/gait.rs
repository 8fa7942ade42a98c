//! `ambler gait ...`: the gait lab on a C3D trial or a GaitAnalysisToolKit text file.

use super::gait_output as out;
use ambler::biomech::anthropometry::{Anthropometry, TABLES};
use ambler::biomech::cycle_normalise::{mean_and_sd, stance_percent, strides};
use ambler::biomech::events::{EventKind, GaitEvent, force_events, times};
use ambler::biomech::inverse::{GRAVITY, LegResult};
use ambler::biomech::io::gatk::read_gatk;
use ambler::biomech::io::{C3d, Table};
use ambler::biomech::leg2d::{FilterSettings, leg2d_inverse, plate_of, side_of};
use ambler::biomech::signal::PassStart;
use ambler::biomech::trial::{JointCentres, Side, TrialSettings, c3d_inverse};
use anyhow::{Context, Result, bail};
use clap::{Args, Subcommand};
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
pub struct GaitArgs {
    #[command(subcommand)]
    pub command: GaitCommand,
}

#[derive(Subcommand, Debug)]
pub enum GaitCommand {
    /// Joint angles, angular velocities, moments, forces and powers of each leg (sagittal
    /// inverse dynamics, per kg of body mass).
    Inverse(InverseArgs),
    /// Each stride normalised to 0-100 % of the gait cycle: mean and sd across strides.
    Cycle(InverseArgs),
    /// Foot strikes and foot offs from the force plates (or the feet's motion), against the
    /// file's own events.
    Events(EventsArgs),
    /// A C3D trial's markers to OpenSim TRC and its force plates to MOT.
    Export(ExportArgs),
}

/// Which trial and how to model it.
#[derive(Args, Debug, Clone)]
pub struct TrialArgs {
    /// A C3D file, or GaitAnalysisToolKit text (rawdata.txt).
    pub file: PathBuf,
    /// Body mass [kg] (default: PROCESSING:Bodymass of a C3D file).
    #[arg(long)]
    pub mass: Option<f64>,
    /// Low-pass cut-off [Hz] of markers and forces (default 6; 4 with --preset leg2d).
    #[arg(long)]
    pub cutoff: Option<f64>,
    /// butterworth (zero-lag, reset between passes) or leg2d (no reset, as GaitAnalysisToolKit 2013).
    #[arg(long)]
    pub filter: Option<String>,
    /// Segment parameters: winter, leg2d, or a TOML file.
    #[arg(long)]
    pub segments: Option<String>,
    /// leg2d: GaitAnalysisToolKit's settings that reproduce its refresults (4 Hz, --filter leg2d,
    /// --segments leg2d).
    #[arg(long)]
    pub preset: Option<String>,
    /// left, right or both.
    #[arg(long, default_value = "both")]
    pub side: String,
    /// Joint centres of a C3D trial: markers (Harrington hip, epicondyle and malleolus
    /// mid-points) or model (the file's Plug-in Gait bones FEP, FEO, TIO).
    #[arg(long, default_value = "markers")]
    pub joint_centres: String,
}

impl TrialArgs {
    /// The trial `file` with every option at its default.
    pub fn defaults(file: PathBuf) -> TrialArgs {
        TrialArgs {
            file,
            mass: None,
            cutoff: None,
            filter: None,
            segments: None,
            preset: None,
            side: "both".into(),
            joint_centres: "markers".into(),
        }
    }
}

#[derive(Args, Debug, Clone)]
pub struct InverseArgs {
    #[command(flatten)]
    pub trial: TrialArgs,
    /// Write the results: FILE.csv, or FILE.mot / FILE.sto for OpenSim.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print one JSON object instead of the summary.
    #[arg(long)]
    pub json: bool,
    /// Draw the gait-report panels (angles, moments, powers, vertical force against % gait
    /// cycle) into this folder, as SVG and PNG.
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

#[derive(Args, Debug, Clone)]
pub struct EventsArgs {
    /// A C3D file, or GaitAnalysisToolKit text.
    pub file: PathBuf,
    /// Vertical force [N] above which a foot is on a plate.
    #[arg(long, default_value_t = 20.0)]
    pub threshold: f64,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug, Clone)]
pub struct ExportArgs {
    /// A C3D file.
    pub file: PathBuf,
    /// Write the markers here (OpenSim TRC).
    #[arg(long)]
    pub trc: Option<PathBuf>,
    /// Write the force plates here (OpenSim MOT: force, point of application, free moment).
    #[arg(long)]
    pub mot: Option<PathBuf>,
}

pub fn run(a: &GaitArgs) -> Result<()> {
    match &a.command {
        GaitCommand::Inverse(i) => out::inverse(&analyse(&i.trial)?, i),
        GaitCommand::Cycle(i) => out::cycle(&analyse(&i.trial)?, i),
        GaitCommand::Events(e) => out::events(e),
        GaitCommand::Export(e) => out::export(e),
    }
}

/// One leg of an analysis.
pub struct SideData {
    pub side: &'static str,
    pub result: LegResult,
    pub strikes: Vec<f64>,
    pub offs: Vec<f64>,
    /// Vertical ground reaction under this foot at each sample [body weights].
    pub vertical_grf_bw: Vec<f64>,
    /// Where the events came from.
    pub event_source: String,
}

impl SideData {
    pub fn strides(&self) -> Vec<(f64, f64)> {
        strides(&self.result.time, &self.strikes)
    }
    pub fn stride_time(&self) -> Option<(f64, f64)> {
        let s = self.strides();
        (!s.is_empty()).then(|| mean_and_sd(&s.iter().map(|(a, b)| b - a).collect::<Vec<_>>()))
    }
    pub fn stance(&self) -> Option<(f64, f64)> {
        let st = stance_percent(&self.strides(), &self.offs);
        (!st.is_empty()).then(|| mean_and_sd(&st))
    }
}

/// A trial run through the model.
pub struct Analysis {
    pub file: String,
    /// What the file is, e.g. "C3D, 1206 frames at 100 Hz".
    pub description: String,
    pub mass_kg: f64,
    pub mass_source: String,
    pub model: String,
    pub filter: FilterSettings,
    pub anthro: Anthropometry,
    pub sides: Vec<SideData>,
    /// For a C3D trial, the mean total vertical force over whole strides in body weights.
    pub whole_stride_vertical_bw: Option<f64>,
}

/// The filter and segments the options ask for.
pub fn settings(t: &TrialArgs) -> Result<(FilterSettings, Anthropometry)> {
    let preset = match t.preset.as_deref() {
        None => false,
        Some("leg2d") => true,
        Some(other) => bail!("--preset '{other}' is not known; the presets are: leg2d"),
    };
    let start = match t.filter.as_deref().unwrap_or(if preset { "leg2d" } else { "butterworth" }) {
        "butterworth" => PassStart::Reset,
        "leg2d" => PassStart::Leg2d,
        other => bail!("--filter '{other}' is not known; choose butterworth or leg2d"),
    };
    let cutoff = t.cutoff.unwrap_or(if preset { 4.0 } else { 6.0 });
    if !(cutoff.is_finite() && cutoff > 0.0) {
        bail!("--cutoff {cutoff} is outside its valid range (0, inf) Hz");
    }
    let seg = t.segments.as_deref().unwrap_or(if preset { "leg2d" } else { "winter" });
    let anthro = match Anthropometry::builtin(seg) {
        Some(a) => a,
        None if seg.ends_with(".toml") => Anthropometry::from_toml(Path::new(seg))?,
        None => bail!("--segments '{seg}' is neither a table ({}) nor a .toml file", TABLES.join(", ")),
    };
    Ok((FilterSettings { cutoff_hz: cutoff, start }, anthro))
}

fn wanted_sides(side: &str) -> Result<Vec<Side>> {
    Ok(match side {
        "both" => vec![Side::Left, Side::Right],
        "left" => vec![Side::Left],
        "right" => vec![Side::Right],
        other => bail!("--side '{other}' is not one of: left, right, both"),
    })
}

pub fn is_c3d(path: &Path) -> bool {
    path.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("c3d"))
}

/// Read the file and run the inverse dynamics the options ask for.
pub fn analyse(t: &TrialArgs) -> Result<Analysis> {
    let (filter, anthro) = settings(t)?;
    let sides = wanted_sides(&t.side)?;
    if let Some(m) = t.mass
        && !(m > 0.0 && m <= 500.0)
    {
        bail!("--mass {m} is outside its valid range (0, 500] kg");
    }
    let file = t.file.display().to_string();
    if is_c3d(&t.file) {
        let c3d = C3d::read(&t.file)?;
        let joint_centres = match t.joint_centres.as_str() {
            "markers" => JointCentres::Markers,
            "model" => JointCentres::Model,
            other => bail!("--joint-centres '{other}' is not one of: markers, model"),
        };
        let settings = TrialSettings {
            filter,
            anthro: anthro.clone(),
            mass_kg: t.mass,
            fz_threshold: 20.0,
            sides,
            joint_centres,
        };
        let trial = c3d_inverse(&c3d, &settings)?;
        let mut out_sides = Vec::new();
        for s in trial.sides {
            let strikes = times(&s.events, EventKind::FootStrike);
            let offs = times(&s.events, EventKind::FootOff);
            let event_source = if s.plates.is_empty() {
                "foot kinematics (no plate under the foot)".to_string()
            } else {
                let p: Vec<String> = s.plates.iter().map(|k| (k + 1).to_string()).collect();
                format!("load on plates {} (strikes) and toe motion (offs)", p.join(" and "))
            };
            out_sides.push(SideData {
                side: s.side.name(),
                result: s.result,
                strikes,
                offs,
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
            (b > a && !v.is_empty())
                .then(|| v.iter().sum::<f64>() / v.len() as f64 / (trial.mass_kg * GRAVITY))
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
                if settings.joint_centres == JointCentres::Model {
                    "; joint centres from the file's model outputs"
                } else {
                    ""
                }
            ),
            filter,
            anthro,
            sides: out_sides,
            whole_stride_vertical_bw: whole,
        })
    } else {
        if t.joint_centres != "markers" {
            bail!(
                "--joint-centres {} needs a C3D file with model outputs; {file} is GaitAnalysisToolKit text, whose joints are its markers",
                t.joint_centres
            );
        }
        let table = read_gatk(&t.file)?;
        let Some(mass) = t.mass else {
            bail!("{file}: a GaitAnalysisToolKit file does not hold the body mass; give it with --mass KG");
        };
        let side = if side_of(&table)? == "R" { Side::Right } else { Side::Left };
        if !sides.contains(&side) {
            bail!("{file} holds only the {} leg; --side {} asks for another", side.name(), t.side);
        }
        let result = leg2d_inverse(&table, mass, filter, &anthro)?;
        let (events, vertical) = gatk_events(&table, 20.0, mass)?;
        Ok(Analysis {
            file,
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
        })
    }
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

/// The folder of `--plot` must be creatable before anything is written.
pub fn prepare_plot_dir(dir: &Path) -> Result<()> {
    if dir.extension().is_some() {
        bail!("--plot {}: give a folder; the panels are written into it as SVG and PNG", dir.display());
    }
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create the folder {}", dir.display()))
}
