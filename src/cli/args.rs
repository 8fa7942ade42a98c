//! The command line: subcommands are verbs on a walker.

use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

#[derive(Parser, Debug)]
#[command(
    name = "ambler",
    version,
    about = "Dynamics of walking: passive walkers, their gaits and their stability"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// List the built-in walkers with their papers.
    Models,
    /// List a walker's parameters with units, defaults and valid ranges.
    Show {
        /// Model name (see `ambler models`).
        model: String,
    },
    /// Find a walker's period-one gaits, their eigenvalues and stability.
    Cycle {
        #[command(flatten)]
        walker: WalkerArgs,
        /// Print one JSON object instead of the summary.
        #[arg(long)]
        json: bool,
        /// Draw the multipliers and each gait's angles and phase portrait: a .svg/.png file
        /// (the multipliers) or a folder (all of them).
        #[arg(long)]
        plot: Option<PathBuf>,
    },
    /// Walk a number of steps from a gait or a given start state.
    Simulate(SimulateArgs),
    /// Animate the walker walking: an animated GIF or a self-contained HTML page.
    Animate(AnimateArgs),
    /// Write one self-contained HTML page about a walker: parameters, gaits, stability,
    /// plots, an animation and a slope sweep.
    Report(ReportArgs),
    /// Follow the gaits in a parameter: branches, folds, period doublings (continuation).
    Sweep(super::sweep::SweepArgs),
    /// Brute-force bifurcation diagram: walk each parameter value from the last attractor.
    Bifurcation(super::bifurcation::DiagramArgs),
    /// Gaits over a grid of two parameters (McGeer 1990 Fig. 14): speed, period and start
    /// angle of each gait, and where the impulse is not physical.
    Contour(super::contour::ContourArgs),
    /// Basin of attraction on a 2-D slice of start-of-step states.
    Basin(super::basin::BasinArgs),
    /// Film a walker's gait with coloured markers: frames (PNG folder, GIF or video) with a
    /// camera's faults, and the truth.
    Render(super::render::RenderArgs),
    /// Track coloured markers through frames: angles, rates, accelerations, and the model
    /// set against them.
    Track(super::track::TrackArgs),
    /// Step-to-step control of a gait by one input (any parameter, changed between steps):
    /// discrete LQR, or footfall control onto footholds.
    Control {
        #[command(flatten)]
        walker: WalkerArgs,
        /// The parameter to change between steps, e.g. pushoff, hip_torque, slope.
        #[arg(long)]
        input: String,
        /// Stabilise the gait by discrete LQR on the linearised stride function.
        #[arg(long)]
        lqr: bool,
        /// Walk onto the foothold positions in FILE (one a line, from the first stance foot).
        #[arg(long, value_name = "FILE")]
        footholds: Option<PathBuf>,
        /// Number of steps (default 40 for --lqr, every foothold otherwise).
        #[arg(long)]
        steps: Option<usize>,
        /// The gait to control (default: an unstable one for --lqr, a stable one otherwise).
        #[arg(long)]
        gait: Option<String>,
        /// Add to the start state, `NAME=DELTA,...`.
        #[arg(long)]
        perturb: Option<String>,
        /// LQR state weight (Q = q I).
        #[arg(long, default_value_t = 1.0)]
        q: f64,
        /// LQR input weight.
        #[arg(long, default_value_t = 1.0)]
        r: f64,
        /// Footfall: correct each step's input by Newton's method on the real stride.
        #[arg(long)]
        exact: bool,
        /// Print one JSON object instead of the summary.
        #[arg(long)]
        json: bool,
        /// Write the per-step CSV here.
        #[arg(long)]
        out: Option<PathBuf>,
    },
}

/// A walk: which walker, from where, how many steps.
#[derive(Args, Debug, Clone)]
pub struct RunArgs {
    #[command(flatten)]
    pub walker: WalkerArgs,
    /// Number of steps.
    #[arg(long, default_value_t = 10)]
    pub steps: usize,
    /// Start state: `cycle` (the stable gait, or the first), `cycle:NAME`, or
    /// `NAME=VALUE,...` giving every state variable just after heel strike.
    #[arg(long, default_value = "cycle")]
    pub from: String,
    /// Add to the start state, `NAME=DELTA,...`.
    #[arg(long)]
    pub perturb: Option<String>,
}

#[derive(Args, Debug, Clone)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub run: RunArgs,
    /// Write the per-step CSV here.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write the time series within each step (CSV) here.
    #[arg(long)]
    pub samples: Option<PathBuf>,
    /// Sampling interval of the time series, in the walker's time unit.
    #[arg(long, default_value_t = 0.01)]
    pub sample_dt: f64,
    /// Draw the angles, phase portrait, hip path and ground reaction: a .svg/.png file (the
    /// angles) or a folder (all of them, as SVG and PNG).
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

#[derive(Args, Debug, Clone)]
pub struct AnimateArgs {
    #[command(flatten)]
    pub run: RunArgs,
    /// The animation: FILE.gif or FILE.html.
    #[arg(long)]
    pub out: PathBuf,
    /// Frames per second of walking time (one time unit of the walker per second).
    #[arg(long, default_value_t = 25.0)]
    pub fps: f64,
}

#[derive(Args, Debug, Clone)]
pub struct ReportArgs {
    /// Model name (see `ambler models`); the simplest walker by default.
    #[arg(default_value = "simplest")]
    pub model: String,
    /// Set a parameter, `NAME=VALUE`. Repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Folder for the report (index.html).
    #[arg(long, default_value = "report")]
    pub out: PathBuf,
    /// Steps to simulate and animate.
    #[arg(long, default_value_t = 6)]
    pub steps: usize,
}

/// Which walker, its parameters, and how to integrate it.
#[derive(Args, Debug, Clone)]
pub struct WalkerArgs {
    /// Model name (see `ambler models`).
    pub model: String,
    /// Set a parameter, `NAME=VALUE` (angles accept `deg`: `slope=3deg`). Repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Integration method: euler, rk4, dopri5 or dop853.
    #[arg(long, default_value = "dop853")]
    pub integrator: String,
    /// Fixed step for euler and rk4, in the walker's time unit.
    #[arg(long)]
    pub dt: Option<f64>,
    /// Relative and absolute tolerance for dopri5 and dop853.
    #[arg(long)]
    pub tol: Option<f64>,
}
