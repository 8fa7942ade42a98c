//! `ambler gait ...`: the gait lab on a C3D trial or a GaitAnalysisToolKit text file.

use super::gait_output as out;
use ambler::biomech::lab::{self, Analysis, TrialRequest};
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
    /// mid-points) or model (the file's Plug-in Gait bones FEP, FEO, TIO) [default: markers;
    /// model with --moments distal-3d].
    #[arg(long)]
    pub joint_centres: Option<String>,
    /// Moments of a C3D trial: sagittal (the planar model) or distal-3d (3-D Newton-Euler on
    /// the file's Plug-in Gait segments, flexion moments on the distal segment's axes, as
    /// Plug-in Gait reports them) [default: sagittal].
    #[arg(long)]
    pub moments: Option<String>,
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
            joint_centres: None,
            moments: None,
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

impl TrialArgs {
    /// The library's request for these options.
    pub fn request(&self) -> TrialRequest {
        TrialRequest {
            file: self.file.clone(),
            mass: self.mass,
            cutoff: self.cutoff,
            filter: self.filter.clone(),
            segments: self.segments.clone(),
            preset: self.preset.clone(),
            side: self.side.clone(),
            joint_centres: self.joint_centres.clone(),
            moments: self.moments.clone(),
        }
    }
}

/// Read the file and run the inverse dynamics the options ask for.
pub fn analyse(t: &TrialArgs) -> Result<Analysis> {
    Ok(lab::analyse(&t.request())?)
}

/// The folder of `--plot` must be creatable before anything is written.
pub fn prepare_plot_dir(dir: &Path) -> Result<()> {
    if dir.extension().is_some() {
        bail!("--plot {}: give a folder; the panels are written into it as SVG and PNG", dir.display());
    }
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create the folder {}", dir.display()))
}
