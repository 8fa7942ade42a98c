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
        /// Hold a start-of-step variable, `NAME=VALUE` (McGeer's fixed stride: `theta_C=-0.3`),
        /// and solve for the parameter named by `--solve` instead.
        #[arg(long, value_name = "NAME=VALUE", allow_hyphen_values = true, requires = "solve")]
        fix: Option<String>,
        /// The parameter solved for when `--fix` holds a state variable (McGeer's equilibrium
        /// slope: `--solve slope`).
        #[arg(long, value_name = "PARAM", requires = "fix")]
        solve: Option<String>,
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
    /// Gaits over a grid of two parameters (McGeer 1991 Fig. 14): speed, period and start
    /// angle of each gait, and where the impulse is not physical.
    Contour(super::contour::ContourArgs),
    /// Stability over a grid of two parameters (Seyfarth et al. 2002 Fig. 3): the largest
    /// multiplier of the most stable gait in each cell.
    Stability(super::stability::StabilityArgs),
    /// Ballistic walking (Mochon & McMahon 1980): the unpowered swing joining two heel strikes
    /// of a given step length and time, by shooting, on stiff legs (compass) or with a free
    /// swing knee (human-knee, chen-kneed); one step or a grid of lengths and times.
    Ballistic(super::ballistic::BallisticArgs),
    /// The gait lab: motion capture and force plates in, joint angles, moments and powers out.
    Gait(super::gait::GaitArgs),
    /// The human body on a C3D trial: whole-body inverse dynamics of the nine-segment model,
    /// its forward simulation, and the seven-link model with spring-damper feet.
    Human(super::human::HumanArgs),
    /// Basin of attraction on a 2-D slice of start-of-step states.
    Basin(super::basin::BasinArgs),
    /// Rough terrain by Monte Carlo: walkers from a gait until they fall; mean steps to
    /// failure with its interval, and the causes.
    Passage(super::passage::PassageArgs),
    /// Rough terrain by Byl & Tedrake's Markov chain: second eigenvalue, mean steps to
    /// failure and the metastable distribution on a grid.
    Metastable(super::metastable::MetastableArgs),
    /// Mean steps to failure against terrain roughness, by the chain, Monte Carlo or both.
    Roughness(super::roughness::RoughnessArgs),
    /// Search a walker's parameters for the gait best by a measure (largest multiplier, knee
    /// locking margin, clearance, speed, cost of transport, MFPT), subject to its validity
    /// checks; a Pareto front for two measures.
    Design(super::design::DesignArgs),
    /// Film a walker's gait with coloured markers: frames (PNG folder, GIF or video) with a
    /// camera's faults, and the truth.
    Render(super::render::RenderArgs),
    /// Track coloured markers through frames: angles, rates, accelerations, and the model
    /// set against them.
    Track(super::track::TrackArgs),
    /// Write a walker for another tool: MuJoCo's MJCF, with a keyframe at the start of a gait.
    Export(super::export::ExportArgs),
    /// Step-to-step control of a gait by one input or several (any parameters, changed
    /// between steps): discrete LQR, or footfall control onto footholds.
    Control {
        #[command(flatten)]
        walker: WalkerArgs,
        /// The parameters to change between steps, e.g. pushoff, hip_torque, slope; several
        /// at once as a comma list, `hip_torque,pushoff` (McGeer 1991 eq. 25).
        #[arg(long, value_delimiter = ',', required = true)]
        input: Vec<String>,
        /// Stabilise the gait by discrete LQR on the linearised stride function.
        #[arg(long)]
        lqr: bool,
        /// Walk onto the foothold positions in FILE (one a line, from the first stance foot).
        #[arg(long, value_name = "FILE")]
        footholds: Option<PathBuf>,
        /// Number of steps (default 40 for --lqr, every foothold otherwise).
        #[arg(long, allow_negative_numbers = true, value_parser = count_in("--steps", 1, 100_000))]
        steps: Option<usize>,
        /// The gait to control (default: an unstable one for --lqr, a stable one otherwise).
        #[arg(long)]
        gait: Option<String>,
        /// Add to the start state, `NAME=DELTA,...`.
        #[arg(long)]
        perturb: Option<String>,
        /// LQR state weight (Q = q I).
        #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
        q: f64,
        /// LQR input weight.
        #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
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
    #[arg(long, default_value_t = 10, allow_negative_numbers = true, value_parser = count_in("--steps", 1, 10_000_000))]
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
    #[arg(long, default_value_t = 0.01, allow_negative_numbers = true)]
    pub sample_dt: f64,
    /// Draw the angles, phase portrait, hip path and ground reaction (and a 3-D walker's hip
    /// sway and yaw and roll): a .svg/.png file (the angles) or a folder (all of them, as SVG
    /// and PNG).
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
    #[arg(long, default_value_t = 25.0, allow_negative_numbers = true)]
    pub fps: f64,
}

#[derive(Args, Debug, Clone)]
pub struct ReportArgs {
    /// Model name (see `ambler models`), or a gait trial (FILE.c3d, GaitAnalysisToolKit .txt);
    /// the simplest walker by default.
    #[arg(default_value = "simplest")]
    pub model: String,
    /// Set a parameter, `NAME=VALUE`. Repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Folder for the report (index.html).
    #[arg(long, default_value = "report")]
    pub out: PathBuf,
    /// Steps to simulate and animate.
    #[arg(long, default_value_t = 6, allow_negative_numbers = true, value_parser = count_in("--steps", 1, 200))]
    pub steps: usize,
}

/// Which walker, its parameters, and how to integrate it.
#[derive(Args, Debug, Clone)]
pub struct WalkerArgs {
    /// Model name (see `ambler models`), or the path of a walker file; `ambler show MODEL`
    /// lists its parameters and its state variables with their units and signs.
    pub model: String,
    /// Set a parameter, `NAME=VALUE` (angles accept `deg`: `slope=3deg`). Repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Integration method: euler, rk4, dopri5 or dop853.
    #[arg(long, default_value = "dop853")]
    pub integrator: String,
    /// Fixed step for euler and rk4, in the walker's time unit, in (0, 1] [default: 0.001].
    #[arg(long, allow_negative_numbers = true)]
    pub dt: Option<f64>,
    /// Relative and absolute tolerance for dopri5 and dop853, in [1e-14, 1e-2]
    /// [default: 1e-10; for a stride whose start state has a component below 1e-3 the absolute
    /// tolerance is scaled down with it].
    #[arg(long, allow_negative_numbers = true)]
    pub tol: Option<f64>,
    /// Most integrator steps in one stride: a stride that needs more ends the run with a
    /// message saying so (the budget that makes every run end).
    #[arg(long, default_value_t = ambler::num::DEFAULT_MAX_STEPS, allow_negative_numbers = true,
          value_parser = count_in("--max-steps", 1, 100_000_000))]
    pub max_steps: usize,
}

/// A count on the command line checked against its valid range `[lo, hi]`; negative values
/// are parsed (not taken for a flag) so that the message names the value and the range.
pub fn count_in(
    flag: &'static str,
    lo: usize,
    hi: usize,
) -> impl Fn(&str) -> Result<usize, String> + Clone + Send + Sync + 'static {
    move |text: &str| match text.trim().parse::<i128>() {
        Ok(v) if (lo as i128..=hi as i128).contains(&v) => Ok(v as usize),
        Ok(_) => Err(format!("{flag} {} is outside its valid range [{lo}, {hi}]", text.trim())),
        Err(_) => Err(format!("{flag} '{text}' is not a whole number in the valid range [{lo}, {hi}]")),
    }
}
