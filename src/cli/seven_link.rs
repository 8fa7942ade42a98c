//! `ambler human seven-link TRIAL.c3d`: the seven-link model of seed 001 with spring-damper feet,
//! its joints on the trial's measured stride (or driven by torques with tracking feedback).

use super::output::{check_targets, write_atomic};
use super::plot::write_figures;
use ambler::human::seven_link_motion::GaitMotion;
use ambler::human::seven_link_request::{SevenLinkRequest, SevenLinkRun, seven_link_trial};
use ambler::human::seven_link_sim::{Run, Sample, com_arcs, humps, plate_rms_bw};
use ambler::human::seven_link_studies::{EulerSteps, KcRow};
use ambler::num::Options;
use ambler::plots::seven_link_animation;
use ambler::viz::plot::Figure;
use anyhow::Result;
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct SevenLinkArgs {
    /// A C3D walking trial with force plates (both legs' markers).
    pub trial: PathBuf,
    /// The body: table3 (seed 001's Table 3, the default), winter (Winter's table scaled to the
    /// subject), or a TOML body file.
    #[arg(long, default_value = "table3")]
    pub body: String,
    /// Which whole stride of the trial (0 the first), right foot strike to right foot strike.
    #[arg(long, default_value_t = 1)]
    pub stride: usize,
    /// How many strides to walk (the measured one repeated).
    #[arg(long, default_value_t = 1)]
    pub strides: usize,
    /// euler, rk4, dopri5 or dop853.
    #[arg(long, default_value = "dop853")]
    pub integrator: String,
    /// Step of euler and rk4 [s].
    #[arg(long, default_value_t = 1e-4, allow_negative_numbers = true)]
    pub dt: f64,
    /// Tolerance (relative and absolute) of dopri5 and dop853.
    #[arg(long, default_value_t = 1e-8, allow_negative_numbers = true)]
    pub tol: f64,
    /// Contact stiffness per sphere [N/m] (default: the body's).
    #[arg(long, allow_negative_numbers = true)]
    pub k: Option<f64>,
    /// Contact damping per sphere [N s/m] (default: the body's).
    #[arg(long, allow_negative_numbers = true)]
    pub c: Option<f64>,
    /// Keep the measured ankle angles and the body's soles as they are (no fit of the feet
    /// to the stride).
    #[arg(long)]
    pub no_fit: bool,
    /// Drive the joints by torques (the prescribed run's) with PD tracking of the measured
    /// stride, instead of prescribing them.
    #[arg(long)]
    pub tracked: bool,
    /// Proportional gain of the tracking law [N m/rad].
    #[arg(long, default_value_t = 2000.0, allow_negative_numbers = true)]
    pub kp: f64,
    /// Derivative gain of the tracking law [N m s/rad].
    #[arg(long, default_value_t = 60.0, allow_negative_numbers = true)]
    pub kd: f64,
    /// Also find the Euler step for a ground-force accuracy: Euler at steps from 2e-3 s down,
    /// against dop853 at tolerance 1e-10 (RMS of the total vertical force in body weights).
    #[arg(long)]
    pub euler_steps: bool,
    /// Also tabulate how the contact's k and c change the vertical force.
    #[arg(long)]
    pub kc_table: bool,
    /// Write every sample (time, coordinates, mass centre, forces, torques) to FILE.csv.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Draw the vertical ground force, the mass centre's path and the torques into this
    /// folder (SVG and PNG), or one of them to FILE.svg|png (the ground force).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub view: super::human_view::ViewArgs,
}

/// Print a line and keep it for the report page.
macro_rules! say {
    ($t:expr, $($arg:tt)*) => {{
        let line = format!($($arg)*);
        outln!("{line}");
        $t.push(line);
    }};
}

impl SevenLinkArgs {
    fn request(&self) -> SevenLinkRequest {
        SevenLinkRequest {
            trial: self.trial.clone(),
            body: self.body.clone(),
            stride: self.stride,
            strides: self.strides,
            integrator: self.integrator.clone(),
            dt: self.dt,
            tol: self.tol,
            k: self.k,
            c: self.c,
            fit: !self.no_fit,
            tracked: self.tracked,
            kp: self.kp,
            kd: self.kd,
            euler_steps: self.euler_steps,
            kc_table: self.kc_table,
        }
    }
}

fn pct(t: f64, period: f64) -> f64 {
    100.0 * t / period
}

pub fn run(a: &SevenLinkArgs) -> Result<()> {
    let t = &mut Vec::new();
    check_targets([a.out.as_deref()])?;
    a.view.check()?;
    let run = seven_link_trial(&a.request())?;
    let (sl, motion, w) = (&run.model, &run.motion, run.weight());
    say!(
        t,
        "seven-link model ({}): {:.2} kg, upper body {:.2} kg; 8 sole spheres, k {} N/m, c {} N s/m, mu {}",
        a.body,
        sl.mass(),
        sl.body.upper_mass(),
        sl.body.contact.stiffness,
        sl.body.contact.damping,
        sl.body.contact.friction
    );
    say!(
        t,
        "trial {}: stride {} from the right foot strike at {:.3} s, {:.3} s long",
        a.trial.display(),
        a.stride,
        motion.t0,
        motion.period
    );
    let ev: Vec<String> =
        motion.events.iter().map(|(n, t)| format!("{n} {:.0} %", pct(*t, motion.period))).collect();
    say!(t, "  events: {}", ev.join(", "));
    match run.fit {
        Some(f) => say!(
            t,
            "  feet fitted to the stride: ankle offsets {:.2} and {:.2} deg, soles shifted {:.1} and {:.1} mm (left, right)",
            f.ankle_offset[0].to_degrees(),
            f.ankle_offset[1].to_degrees(),
            1000.0 * f.sole_shift[0],
            1000.0 * f.sole_shift[1]
        ),
        None => say!(t, "  feet not fitted (the measured angles as they are)"),
    }
    say!(t, "prescribed joints, base free in x and y ({}):", describe(&run.options));
    summarise(t, &run.prescribed, motion, w);
    if let Some((tracked, gains)) = &run.tracked {
        say!(t, "torque-driven joints, PD tracking (kp {} N m/rad, kd {} N m s/rad):", gains.kp, gains.kd);
        summarise(t, tracked, motion, w);
        say!(
            t,
            "  largest joint tracking error {:.2} deg; feedback {:.1} % of the joint torques (RMS)",
            run.tracking_error(tracked).to_degrees(),
            100.0 * SevenLinkRun::feedback_share(tracked)
        );
    }
    if let Some(e) = &run.euler_steps {
        euler_steps(t, e);
    }
    if let Some(rows) = &run.kc_table {
        kc_table(t, rows);
    }
    if let Some(out) = &a.out {
        write_atomic(out, run.csv().as_bytes())?;
        say!(t, "wrote {}", out.display());
    }
    let figs = figures(run.shown(), motion, w);
    if let Some(dir) = &a.plot {
        let files = write_figures(dir, &figs)?;
        say!(t, "wrote {} pictures into {}", files.len(), dir.display());
    }
    if a.view.wanted() {
        let measured = run.tracked.is_some().then_some(run.prescribed.samples.as_slice());
        // every fourth sample: 100 frames a second of the walk
        let anim =
            seven_link_animation(sl, &run.shown().samples, measured, motion.period, a.view.grf_scale, 4)?;
        let about = "<p>The model in blue with its sole spheres (circles), each sphere's \
            spring-damper force (thin arrows) and each foot's resultant from its centre of pressure \
            (wide arrows). With <code>--tracked</code> the prescribed run (the joints on the measured \
            angles) is drawn under it in grey; without, the run shown is the prescribed one, whose \
            joints are the measured angles.</p>";
        a.view.write(&anim, t, about, &figs, false)?;
    }
    Ok(())
}

fn describe(o: &Options) -> String {
    if o.method.is_adaptive() {
        format!("{}, tolerance {}", o.method, ambler::io::shortest(o.rtol))
    } else {
        format!("{}, step {} s", o.method, o.dt)
    }
}

fn summarise(t: &mut Vec<String>, r: &Run, motion: &GaitMotion, w: f64) {
    let p = motion.period;
    say!(
        t,
        "  {} steps ({} rejected), {} right-hand sides",
        r.stats.accepted,
        r.stats.rejected,
        r.stats.rhs_evals
    );
    for (foot, name) in [(1, "right"), (0, "left")] {
        match humps(&r.samples, foot, w) {
            Some(h) => say!(
                t,
                "  {name} foot vertical force [BW]: max {:.3} at {:.0} %, min {:.3} at {:.0} %, max {:.3} at {:.0} %",
                h.first_max.1,
                pct(h.first_max.0, p),
                h.minimum.1,
                pct(h.minimum.0, p),
                h.second_max.1,
                pct(h.second_max.0, p)
            ),
            None => say!(t, "  {name} foot: no stance with two maxima"),
        }
    }
    let arcs = com_arcs(&r.samples, 0.002);
    let ys: Vec<f64> = r.samples.iter().map(|s| s.com[1]).collect();
    let (lo, hi) = ys.iter().fold((f64::MAX, f64::MIN), |(a, b), &y| (a.min(y), b.max(y)));
    let at: Vec<String> = arcs.iter().map(|(t, _)| format!("{:.0} %", pct(*t, p))).collect();
    say!(
        t,
        "  mass centre: {} arcs (tops at {}), height {:.3} to {:.3} m",
        arcs.len(),
        at.join(", "),
        lo,
        hi
    );
    let last = r.samples.last().map_or(0.0, |s| s.com[0] - r.samples[0].com[0]);
    say!(t, "  walked {:.3} m, {:.3} m/s", last, last / r.samples.last().map_or(1.0, |s| s.t));
    let names = ["hip", "knee", "ankle"];
    let peaks: Vec<String> = (0..3)
        .map(|j| {
            let m = r.samples.iter().map(|s| s.torque[3 + j].abs()).fold(0.0, f64::max);
            format!("{} {:.1}", names[j], m)
        })
        .collect();
    say!(t, "  largest right-leg torques [N m]: {}", peaks.join(", "));
    say!(t, "  total vertical force against the plates: RMS {:.3} BW", plate_rms_bw(&r.samples, motion, w));
}

/// Euler's step against dop853 at tolerance 1e-10: RMS of the total vertical force.
fn euler_steps(t: &mut Vec<String>, e: &EulerSteps) {
    say!(t, "Euler's step against dop853 at tolerance 1e-10 ({} steps):", e.reference_steps);
    say!(t, "  step [s]   RMS vertical force error [BW]");
    for s in &e.steps {
        let dt = s.dt;
        match &s.rms_bw {
            Ok(rms) => say!(t, "  {dt:<9}  {rms:.4}"),
            Err(e) => say!(t, "  {dt:<9}  fails: {e}"),
        }
    }
}

/// Peaks of the right foot's vertical force and the plate RMS for a few k and c.
fn kc_table(t: &mut Vec<String>, rows: &[KcRow]) {
    say!(t, "contact stiffness and damping (per sphere) against the vertical force [BW]:");
    say!(t, "  k [N/m]   c [N s/m]  first max  minimum  second max  largest  plates RMS");
    for r in rows {
        let (k, c, top, rms) = (r.k, r.c, r.largest_bw, r.plates_rms_bw);
        match &r.humps {
            Some(h) => say!(
                t,
                "  {k:<9} {c:<9}  {:>9.3}  {:>7.3}  {:>10.3}  {top:>7.3}  {rms:>10.3}",
                h.first_max.1,
                h.minimum.1,
                h.second_max.1
            ),
            None => say!(t, "  {k:<9} {c:<9}  (no two-humped stance)  {top:>7.3}  {rms:>10.3}"),
        }
    }
}

fn figures(r: &Run, motion: &GaitMotion, w: f64) -> Vec<(String, Figure)> {
    let p = motion.period;
    let first: Vec<&Sample> = r.samples.iter().filter(|s| s.t <= p).collect();
    let series = |f: &dyn Fn(&Sample) -> f64| first.iter().map(|s| (pct(s.t, p), f(s))).collect::<Vec<_>>();
    let plates: Vec<(f64, f64)> =
        motion.plate_time.iter().step_by(5).map(|t| (pct(*t, p), motion.plate_vertical_bw(*t))).collect();
    let grf = Figure::new(
        "Vertical ground force (seven-link model, spring-damper feet)",
        "% gait cycle",
        "force [body weights]",
    )
    .line("right foot", series(&|s| s.grf[1][1] / w), 0)
    .line("left foot", series(&|s| s.grf[0][1] / w), 1)
    .line("total", series(&|s| s.vertical() / w), 2)
    .dashed("force plates (total)", plates, 3);
    let com = Figure::new("Mass centre", "forward [m]", "height [m]").line(
        "mass centre",
        r.samples.iter().map(|s| (s.com[0], s.com[1])).collect(),
        0,
    );
    let names = ["hip", "knee", "ankle"];
    let mut torques = Figure::new("Driving torques, right leg", "% gait cycle", "torque [N m]");
    for (j, n) in names.iter().enumerate() {
        torques = torques.line(*n, series(&|s| s.torque[3 + j]), j);
    }
    vec![("vertical-grf".into(), grf), ("mass-centre".into(), com), ("torques".into(), torques)]
}
