//! The `ambler` command: parse, build the walker, run the verb.

// First, so that its `outln!` is in scope in the others.
#[macro_use]
mod output;

mod animate;
mod args;
mod ballistic;
mod basin;
mod bifurcation;
mod chain;
mod checkpoint;
mod contour;
mod control;
mod cycle;
mod design;
mod export;
mod gait;
mod gait_output;
mod gait_report;
mod grid;
mod human;
mod human_simulate;
mod human_view;
mod metastable;
mod models;
mod passage;
mod plot;
mod progress;
mod render;
mod report;
mod roughness;
mod seven_link;
mod simulate;
mod stability;
mod start;
mod sweep;
mod sweep_fixed_stride;
mod terrain;
mod track;
mod track_plot;

pub use args::{AnimateArgs, Cli, Command, ReportArgs, RunArgs, SimulateArgs, WalkerArgs};
pub use output::{finish_stdout, require_stdout};

use ambler::num::{Method, Options};
use anyhow::{Result, bail};

/// Run a parsed command line.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Models => models::list(),
        Command::Show { model } => models::show(&model),
        Command::Cycle { walker, json, plot, fix, solve } => {
            let fixed = fix.zip(solve);
            cycle::run(&walker, json, plot.as_deref(), fixed.as_ref().map(|(f, s)| (f.as_str(), s.as_str())))
        }
        Command::Simulate(a) => simulate::run(&a),
        Command::Animate(a) => animate::run(&a),
        Command::Report(a) => report::run(&a),
        Command::Sweep(a) => sweep::run(&a),
        Command::Bifurcation(a) => bifurcation::run(&a),
        Command::Basin(a) => basin::run(&a),
        Command::Contour(a) => contour::run(&a),
        Command::Stability(a) => stability::run(&a),
        Command::Ballistic(a) => ballistic::run(&a),
        Command::Passage(a) => passage::run(&a),
        Command::Metastable(a) => metastable::run(&a),
        Command::Roughness(a) => roughness::run(&a),
        Command::Design(a) => design::run(&a),
        Command::Gait(a) => gait::run(&a),
        Command::Human(a) => human::run(&a),
        Command::Render(a) => render::run(&a),
        Command::Track(a) => track::run(&a),
        Command::Export(a) => export::run(&a),
        Command::Control { walker, input, lqr, footholds, steps, gait, perturb, q, r, exact, json, out } => {
            control::run(
                &walker,
                &control::ControlArgs { input, lqr, footholds, steps, gait, perturb, q, r, exact, json, out },
            )
        }
    }
}

/// Integrator options from the command line, checked.
/// The walker `model` with the assignments `set`; says on stderr which parameters it derived
/// from the ones set (the compass gait keeps `l = a + b`).
pub fn build_walker(model: &str, set: &[String]) -> Result<ambler::walkers::AnyWalker> {
    let walker = ambler::walkers::build(model, set)?;
    ambler::with_walker!(&walker, w => {
        for note in &ambler::walkers::Walker::params(w).derived {
            eprintln!("note: {note}");
        }
    });
    Ok(walker)
}

pub fn integrator_options(w: &WalkerArgs) -> Result<Options> {
    let Some(method) = Method::parse(&w.integrator) else {
        bail!("unknown integrator '{}'; choose one of: euler, rk4, dopri5, dop853", w.integrator);
    };
    let mut o = Options { method, max_steps: w.max_steps, ..Options::default() };
    if let Some(dt) = w.dt {
        if !(dt.is_finite() && dt > 0.0 && dt <= 1.0) {
            bail!("--dt {} is outside its valid range (0, 1]", ambler::io::shortest(dt));
        }
        if method.is_adaptive() {
            bail!("--dt sets the fixed step of euler and rk4; {} is adaptive: use --tol", method.name());
        }
        o.dt = dt;
    }
    if let Some(tol) = w.tol {
        if !(tol.is_finite() && (1e-14..=1e-2).contains(&tol)) {
            bail!("--tol {} is outside its valid range [1e-14, 1e-2]", ambler::io::shortest(tol));
        }
        if !method.is_adaptive() {
            bail!(
                "--tol sets the tolerance of dopri5 and dop853; {} uses a fixed step: use --dt",
                method.name()
            );
        }
        o.rtol = tol;
        o.atol = tol;
    }
    Ok(o)
}
