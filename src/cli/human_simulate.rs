//! `ambler human simulate TRIAL.c3d`: the nine-segment model driven forward by its
//! inverse-dynamics moments through one gait cycle of the trial, open loop or tracked.

use super::output::{check_targets, write_atomic};
use super::plot::write_figures;
use ambler::human::simulate::{DRIVEN, DRIVEN_NAMES, Moments, Simulation, Tracking};
use ambler::human::simulate_request::{SimulateRequest, simulate_trial};
use ambler::plots::nine_segment_animation;
use ambler::viz::plot::Figure;
use anyhow::{Result, bail};
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct HumanSimulateArgs {
    /// A C3D trial.
    pub file: PathBuf,
    /// A human body file (default: the built-in models/human/nine-segment.toml).
    #[arg(long)]
    pub body: Option<PathBuf>,
    /// Feedback on the measured motion: none (open loop) or pd.
    #[arg(long, default_value = "none")]
    pub track: String,
    /// Proportional gain of pd [N m/rad] [default: 3000].
    #[arg(long, allow_negative_numbers = true)]
    pub kp: Option<f64>,
    /// Derivative gain of pd [N m s/rad] [default: 100].
    #[arg(long, allow_negative_numbers = true)]
    pub kd: Option<f64>,
    /// Which inverse-dynamics moments drive the model: plates or kinematic (kinematics alone).
    #[arg(long, default_value = "plates")]
    pub moments: String,
    /// Gravitational acceleration [m/s^2] of the model, for inverse and forward dynamics alike
    /// (default: the body file's).
    #[arg(long, allow_negative_numbers = true)]
    pub gravity: Option<f64>,
    /// Which gait cycle of the trial (0 the first), right foot strike to right foot strike.
    #[arg(long, default_value_t = 1)]
    pub stride: usize,
    /// Tolerance (relative and absolute) of the integrator, in [1e-14, 1e-2].
    #[arg(long, default_value_t = 1e-8, allow_negative_numbers = true)]
    pub tol: f64,
    /// The integrator: dop853 (explicit, order 8) or ros34pw2 (a Rosenbrock-W method, L-stable,
    /// order 3: for the stiff tracked model at loose tolerances).
    #[arg(long, default_value = "dop853")]
    pub integrator: String,
    /// Write every frame (coordinates simulated and measured, moments, ground forces) here (CSV).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Draw the joint angles (simulated and measured) to FILE.svg|png, or also the ground
    /// forces into a folder.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print one JSON object instead of the summary.
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub view: super::human_view::ViewArgs,
}

impl HumanSimulateArgs {
    fn request(&self) -> SimulateRequest {
        SimulateRequest {
            file: self.file.clone(),
            body: self.body.clone(),
            track: self.track.clone(),
            kp: self.kp,
            kd: self.kd,
            moments: self.moments.clone(),
            gravity: self.gravity,
            stride: self.stride,
            tol: self.tol,
            integrator: self.integrator.clone(),
        }
    }
}

pub fn run(a: &HumanSimulateArgs) -> Result<()> {
    check_targets([a.out.as_deref()])?;
    if let Some(out) = &a.out
        && !out.extension().is_some_and(|e| e.eq_ignore_ascii_case("csv"))
    {
        bail!("--out {}: give a .csv file", out.display());
    }
    if let Some(p) = &a.plot
        && p.extension().is_some()
    {
        check_targets([Some(p.as_path())])?;
    }
    a.view.check()?;
    let run = simulate_trial(&a.request())?;
    let (sim, gravity) = (&run.sim, run.body.gravity);
    let lines = summary(sim, &run.path, &run.body_name, gravity);
    if a.json {
        outln!("{}", serde_json::to_string_pretty(&json(sim, &run.path, &run.body_name, gravity))?);
    } else {
        for l in &lines {
            outln!("{l}");
        }
    }
    if let Some(out) = &a.out {
        write_atomic(out, run.csv().as_bytes())?;
        if !a.json {
            outln!("results: {} ({} frames)", out.display(), sim.samples.len());
        }
    }
    let figs = figures(sim, run.weight());
    if let Some(p) = &a.plot {
        let wrote = write_figures(p, &figs)?;
        if !a.json {
            for w in wrote {
                outln!("wrote {}", w.display());
            }
        }
    }
    if a.view.wanted() {
        let anim = nine_segment_animation(&run.model, &run.motion, sim, a.view.grf_scale)?;
        let about = "<p>The measured body (grey, wide: the trial's coordinates at each frame, as the \
            inverse dynamics uses them, with each plate's load moved with the foot) under the simulated \
            one (blue), on one ground: both start from the measured state and hold their contacts where \
            the measured feet are, so overlaid they show how far each joint and each foot's force has left \
            the measurement. Dots: joint centres; small circles: the contact points, filled while the \
            phase holds them; arrows: each foot's ground force from its centre of pressure.</p>";
        a.view.write(&anim, &lines, about, &figs, a.json)?;
    }
    Ok(())
}

fn tracking_line(t: &Tracking) -> String {
    match t {
        Tracking::None => "none (open loop)".into(),
        Tracking::Pd { kp, kd } => format!("PD on hip, knee and ankle, kp {kp} N m/rad, kd {kd} N m s/rad"),
    }
}

fn summary(sim: &Simulation, path: &str, body_name: &str, gravity: f64) -> Vec<String> {
    let mut out = Vec::new();
    let s = &sim.settings;
    out.push(format!(
        "{path}: gait cycle {} from the right foot strike at {:.3} s to {:.3} s ({:.3} s)",
        s.stride,
        sim.start,
        sim.end,
        sim.end - sim.start
    ));
    out.push(format!("body: {body_name}, g {gravity} m/s^2, toes locked (no toe marker)"));
    let moments = match s.moments {
        Moments::Plates => "inverse dynamics with the plates",
        Moments::Kinematic => "inverse dynamics from kinematics alone",
    };
    out.push(format!(
        "moments: {moments}, linear between frames; the trial's phases ({} changes)",
        sim.phase_changes
    ));
    out.push(format!("tracking: {}", tracking_line(&s.tracking)));
    out.push(format!(
        "{} at tolerance {}, projected onto the contacts every frame: {} steps ({} rejected), {} right-hand sides",
        s.stepper.label(),
        ambler::io::shortest(s.tol),
        sim.stats.accepted,
        sim.stats.rejected,
        sim.stats.rhs_evals
    ));
    let last = sim.samples.last().map_or(sim.start, |x| x.time);
    match &sim.stopped {
        None => out.push(format!("simulated the whole gait cycle ({} frames)", sim.samples.len())),
        Some(why) => {
            out.push(format!("stopped at {last:.3} s ({:.0} % of the cycle): {why}", sim.percent(last)))
        }
    }
    let limit = s.departure.to_degrees();
    match &sim.departure {
        Some(d) => out.push(format!(
            "left the measured motion by {limit} deg: {} at {:.3} s ({:.1} % of the cycle)",
            d.joint, d.time, d.percent
        )),
        None => out.push(format!("every joint stayed within {limit} deg of the measured angle")),
    }
    let (rms, hat) = sim.rms_errors();
    out.push("joint angle error, simulated - measured, RMS [deg]:".into());
    out.push(format!("  {:<8}{:>10}{:>10}", "joint", "left", "right"));
    for (j, name) in ["hip", "knee", "ankle"].iter().enumerate() {
        out.push(format!("  {:<8}{:>10.3}{:>10.3}", name, rms[j].to_degrees(), rms[3 + j].to_degrees()));
    }
    out.push(format!("  HAT tilt {:.3} deg", hat.to_degrees()));
    if !matches!(s.tracking, Tracking::None) {
        out.push(format!(
            "feedback share of the joint moments (RMS feedback / RMS total): {:.1} %",
            100.0 * sim.feedback_share()
        ));
    }
    match sim.unphysical_contacts() {
        (None, _) => out.push(
            "contacts physical at every frame (normal forces positive, inside the friction cone)".into(),
        ),
        (Some(first), n) => out.push(format!(
            "contacts not physical at {n} of {} frames, first at {:.3} s ({})",
            sim.samples.len(),
            first.time,
            first.phase.label()
        )),
    }
    out
}

fn json(sim: &Simulation, path: &str, body_name: &str, gravity: f64) -> serde_json::Value {
    let (rms, hat) = sim.rms_errors();
    let rms: serde_json::Map<String, serde_json::Value> =
        DRIVEN_NAMES.iter().zip(rms).map(|(n, r)| (n.to_string(), r.to_degrees().into())).collect();
    let (first_bad, bad) = sim.unphysical_contacts();
    serde_json::json!({
        "trial": path,
        "body": body_name,
        "gravity": gravity,
        "stride": sim.settings.stride,
        "start_s": sim.start,
        "end_s": sim.end,
        "tracking": sim.settings.tracking.label(),
        "moments": match sim.settings.moments { Moments::Plates => "plates", Moments::Kinematic => "kinematic" },
        "tolerance": sim.settings.tol,
        "integrator": sim.settings.stepper.label(),
        "frames": sim.samples.len(),
        "stopped": sim.stopped,
        "departure": sim.departure.as_ref().map(|d| serde_json::json!({
            "joint": d.joint, "time_s": d.time, "percent": d.percent,
            "threshold_deg": sim.settings.departure.to_degrees(),
        })),
        "rms_error_deg": rms,
        "rms_hat_error_deg": hat.to_degrees(),
        "feedback_share": sim.feedback_share(),
        "unphysical_contact_frames": bad,
        "first_unphysical_contact_s": first_bad.map(|s| s.time),
        "steps": sim.stats.accepted,
        "rejected": sim.stats.rejected,
        "rhs_evals": sim.stats.rhs_evals,
    })
}

fn figures(sim: &Simulation, weight: f64) -> Vec<(String, Figure)> {
    let series = |f: &dyn Fn(&ambler::human::simulate::SimSample) -> f64| {
        sim.samples.iter().map(|s| (sim.percent(s.time), f(s))).collect::<Vec<_>>()
    };
    let mut angles = Figure::new(
        "Joint angles, simulated (solid) and measured (dashed)",
        "% gait cycle",
        "angle [deg] (model coordinates)",
    );
    for (k, name) in DRIVEN_NAMES.iter().enumerate() {
        let j = 3 + DRIVEN[k];
        angles = angles.line(*name, series(&|s| s.q[j].to_degrees()), k).dashed(
            format!("{name} measured"),
            series(&|s| s.q_measured[j].to_degrees()),
            k,
        );
    }
    let mut grf = Figure::new("Vertical ground force, simulated", "% gait cycle", "force [body weights]");
    for (side, name) in ["left foot", "right foot"].iter().enumerate() {
        grf = grf.line(*name, series(&|s| s.loads[side].force[1] / weight), side);
    }
    vec![("joint-angles".into(), angles), ("vertical-grf".into(), grf)]
}
