//! A forward simulation of the nine-segment model on a C3D trial in one call: read the body and
//! the trial, run the inverse dynamics whose moments drive the model, and simulate the gait
//! cycle the request names. `ambler human simulate` and the Python package's
//! `ambler.human_simulate` both run [`simulate_trial`] and tabulate it with
//! [`SimulateRun::columns`], so their numbers are the same.

use crate::biomech::io::C3d;
use crate::human::body::{COORDINATES, HumanBody};
use crate::human::error::{Result, bad_option};
use crate::human::inverse::whole_body_inverse;
use crate::human::nine_segment::NineSegment;
use crate::human::simulate::{
    DRIVEN, DRIVEN_NAMES, Moments, Simulation, SimulationSettings, Stepper, Tracking, simulate,
};
use crate::human::trial_motion::{TrialMotion, default_settings, trial_motion};
use std::path::PathBuf;

/// Default proportional gain of PD tracking \[N m/rad\].
pub const DEFAULT_KP: f64 = 3000.0;
/// Default derivative gain of PD tracking \[N m s/rad\].
pub const DEFAULT_KD: f64 = 100.0;

/// Which trial and how to simulate it. Every option is named as the command line's (`--track`,
/// `--kp`, ...) and `None` takes the same default.
#[derive(Debug, Clone, PartialEq)]
pub struct SimulateRequest {
    /// A C3D trial.
    pub file: PathBuf,
    /// A human body file (default: the built-in `models/human/nine-segment.toml`).
    pub body: Option<PathBuf>,
    /// Feedback on the measured motion: `none` (open loop) or `pd`.
    pub track: String,
    /// Gains of `pd` (default [`DEFAULT_KP`], [`DEFAULT_KD`]); refused with `none`.
    pub kp: Option<f64>,
    pub kd: Option<f64>,
    /// Which inverse-dynamics moments drive the model: `plates` or `kinematic`.
    pub moments: String,
    /// Gravitational acceleration \[m/s^2\] for inverse and forward dynamics (default: the
    /// body file's).
    pub gravity: Option<f64>,
    /// Which gait cycle (0 the first), right foot strike to right foot strike.
    pub stride: usize,
    /// Tolerance (relative and absolute) of the integrator, in \[1e-14, 1e-2\].
    pub tol: f64,
    /// The integrator: `dop853` or `ros34pw2` ([`Stepper`]).
    pub integrator: String,
}

impl SimulateRequest {
    /// The trial `file` with every option at its default: open loop, the plates' moments,
    /// gait cycle 1, tolerance 1e-8.
    pub fn new(file: impl Into<PathBuf>) -> SimulateRequest {
        SimulateRequest {
            file: file.into(),
            body: None,
            track: "none".into(),
            kp: None,
            kd: None,
            moments: "plates".into(),
            gravity: None,
            stride: 1,
            tol: 1e-8,
            integrator: "dop853".into(),
        }
    }

    /// The feedback the request asks for.
    pub fn tracking(&self) -> Result<Tracking> {
        let gain = |v: Option<f64>, default: f64, option: &'static str| -> Result<f64> {
            let g = v.unwrap_or(default);
            if !(g.is_finite() && (0.0..=1e7).contains(&g)) {
                return Err(bad_option(
                    option,
                    format!("{option} {} is outside its valid range [0, 1e7]", crate::io::shortest(g)),
                ));
            }
            Ok(g)
        };
        Ok(match self.track.as_str() {
            "none" => {
                if self.kp.is_some() || self.kd.is_some() {
                    return Err(bad_option(
                        "--track",
                        "--kp and --kd set the feedback of --track pd; --track is none",
                    ));
                }
                Tracking::None
            }
            "pd" => Tracking::Pd {
                kp: gain(self.kp, DEFAULT_KP, "--kp")?,
                kd: gain(self.kd, DEFAULT_KD, "--kd")?,
            },
            other => return Err(bad_option("--track", format!("--track '{other}': choose none or pd"))),
        })
    }

    /// The moments the request asks for.
    pub fn moments(&self) -> Result<Moments> {
        match self.moments.as_str() {
            "plates" => Ok(Moments::Plates),
            "kinematic" => Ok(Moments::Kinematic),
            other => Err(bad_option("--moments", format!("--moments '{other}': choose plates or kinematic"))),
        }
    }

    /// The integrator the request asks for.
    pub fn stepper(&self) -> Result<Stepper> {
        match self.integrator.as_str() {
            "dop853" => Ok(Stepper::Dop853),
            "ros34pw2" => Ok(Stepper::Ros34pw2),
            other => {
                Err(bad_option("--integrator", format!("--integrator '{other}': choose dop853 or ros34pw2")))
            }
        }
    }

    /// Every option checked, before any file is read.
    pub fn settings(&self) -> Result<SimulationSettings> {
        let tracking = self.tracking()?;
        let moments = self.moments()?;
        let stepper = self.stepper()?;
        if !(self.tol.is_finite() && (1e-14..=1e-2).contains(&self.tol)) {
            return Err(bad_option(
                "--tol",
                format!("--tol {} is outside its valid range [1e-14, 1e-2]", crate::io::shortest(self.tol)),
            ));
        }
        Ok(SimulationSettings {
            moments,
            stride: self.stride,
            tol: self.tol,
            stepper,
            ..SimulationSettings::new(tracking)
        })
    }
}

/// A simulated gait cycle with what it was run on.
#[derive(Debug, Clone)]
pub struct SimulateRun {
    /// The trial's path as the C3D reader names it.
    pub path: String,
    pub body: HumanBody,
    /// The body file's name (or "built in: ...").
    pub body_name: String,
    /// The model the moments drove, and the trial's motion they came from (for drawing the
    /// measured body beside the simulated one).
    pub model: NineSegment,
    pub motion: TrialMotion,
    pub sim: Simulation,
}

/// A column of [`SimulateRun::columns`]: its name and one value a frame.
pub type Column = (String, Vec<f64>);

impl SimulateRun {
    /// The body's weight \[N\] under the model's gravity.
    pub fn weight(&self) -> f64 {
        self.body.mass_kg * self.body.gravity
    }

    /// The phase of every frame (`left-right`, each `off`, `heel`, `flat` or `toe`).
    pub fn phases(&self) -> Vec<String> {
        self.sim.samples.iter().map(|s| s.phase.label()).collect()
    }

    /// The numeric columns of the table, in order (the phase comes third, after `percent`):
    /// `time_s`, `percent`, the 11 coordinates simulated (`*_sim`) and measured
    /// (`*_measured`), the six driven moments applied (`*_moment_Nm`) and their
    /// inverse-dynamics part (`*_moment_inverse_Nm`), each foot's `Fx_N`, `Fy_N`, `cop_m`.
    pub fn columns(&self) -> Vec<Column> {
        let sim = &self.sim;
        let s = &sim.samples;
        let col = |f: &dyn Fn(&crate::human::simulate::SimSample) -> f64| s.iter().map(f).collect::<Vec<_>>();
        let mut c: Vec<Column> =
            vec![("time_s".into(), col(&|x| x.time)), ("percent".into(), col(&|x| sim.percent(x.time)))];
        for (j, n) in COORDINATES.iter().enumerate() {
            c.push((format!("{n}_sim"), col(&|x| x.q[j])));
        }
        for (j, n) in COORDINATES.iter().enumerate() {
            c.push((format!("{n}_measured"), col(&|x| x.q_measured[j])));
        }
        for (k, n) in DRIVEN.iter().zip(DRIVEN_NAMES) {
            c.push((format!("{n}_moment_Nm"), col(&|x| x.u[*k])));
        }
        for (k, n) in DRIVEN.iter().zip(DRIVEN_NAMES) {
            c.push((format!("{n}_moment_inverse_Nm"), col(&|x| x.u_inverse[*k])));
        }
        for (side, name) in ["left", "right"].iter().enumerate() {
            c.push((format!("{name}_Fx_N"), col(&|x| x.loads[side].force[0])));
            c.push((format!("{name}_Fy_N"), col(&|x| x.loads[side].force[1])));
            c.push((format!("{name}_cop_m"), col(&|x| x.loads[side].cop)));
        }
        c
    }

    /// The CSV `ambler human simulate --out` writes: [`SimulateRun::columns`] with the phase
    /// third, every number in its shortest form that reads back exactly (`nan` if not finite).
    pub fn csv(&self) -> String {
        let columns = self.columns();
        let phases = self.phases();
        let mut head: Vec<&str> = columns.iter().map(|(n, _)| n.as_str()).collect();
        head.insert(2, "phase");
        let mut t = head.join(",");
        t.push('\n');
        let f = |v: f64| if v.is_finite() { crate::io::shortest(v) } else { "nan".into() };
        for (i, phase) in phases.iter().enumerate() {
            let mut row: Vec<String> = columns.iter().map(|(_, v)| f(v[i])).collect();
            row.insert(2, phase.clone());
            t.push_str(&row.join(","));
            t.push('\n');
        }
        t
    }
}

/// Read the body and the trial, run the inverse dynamics and simulate the gait cycle the
/// request asks for.
pub fn simulate_trial(r: &SimulateRequest) -> Result<SimulateRun> {
    let settings = r.settings()?;
    let (mut body, body_name) = HumanBody::load(r.body.as_deref())?;
    if let Some(g) = r.gravity {
        body.gravity = g;
        body.check()?;
    }
    let c3d = C3d::read(&r.file)?;
    let motion = trial_motion(&c3d, &default_settings(None))?;
    let mut model = NineSegment::new(&body)?;
    let inverse = whole_body_inverse(&mut model, &motion)?;
    let sim = simulate(&model, &motion, &inverse, &settings)?;
    Ok(SimulateRun { path: c3d.path, body, body_name, model, motion, sim })
}
