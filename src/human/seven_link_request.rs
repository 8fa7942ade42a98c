//! The seven-link model on a C3D trial in one call: one measured stride as the joints' motion,
//! the body the request names, the feet fitted to the stride, the prescribed run and (asked
//! for) the torque-driven run with PD tracking. `ambler human seven-link` and the Python
//! package's `ambler.seven_link` both run [`seven_link_trial`] and tabulate it with
//! [`SevenLinkRun::columns`], so their numbers are the same.

use crate::human::error::{HumanError, Result, bad_option};
use crate::human::seven_link::{SUBJECT_HEIGHT, SevenLink, SevenLinkBody};
use crate::human::seven_link_fit::{FootFit, fit_feet};
use crate::human::seven_link_motion::GaitMotion;
use crate::human::seven_link_sim::{Gains, Run, Sample, run_prescribed, run_tracked};
use crate::human::seven_link_studies::{EulerSteps, KcRow, euler_steps, kc_table};
use crate::num::{Method, Options};
use std::path::{Path, PathBuf};

/// Samples every 2.5 ms.
pub const SAMPLE_DT: f64 = 0.0025;

/// Which trial and how to run the model on it. Every option is named as the command line's
/// (`--body`, `--stride`, ...) and [`SevenLinkRequest::new`] gives its defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct SevenLinkRequest {
    /// A C3D walking trial with force plates (both legs' markers).
    pub trial: PathBuf,
    /// `table3` (seed 001's Table 3), `winter` (Winter's table scaled to the subject), or a
    /// TOML body file.
    pub body: String,
    /// Which whole stride of the trial (0 the first), right foot strike to right foot strike.
    pub stride: usize,
    /// How many strides to walk (the measured one repeated), 1 to 20.
    pub strides: usize,
    /// `euler`, `rk4`, `dopri5` or `dop853`.
    pub integrator: String,
    /// Step of euler and rk4 \[s\], in (0, [`SAMPLE_DT`]].
    pub dt: f64,
    /// Tolerance (relative and absolute) of dopri5 and dop853.
    pub tol: f64,
    /// Contact stiffness \[N/m\] and damping \[N s/m\] per sphere (default: the body's).
    pub k: Option<f64>,
    pub c: Option<f64>,
    /// Fit the ankle angles and the soles to the stride (`--no-fit` turns it off).
    pub fit: bool,
    /// Also drive the joints by torques with PD tracking of the measured stride.
    pub tracked: bool,
    /// Gains of the tracking law [N m/rad], [N m s/rad], 0 to 1e6.
    pub kp: f64,
    pub kd: f64,
    /// Also find the Euler step for a ground-force accuracy (`--euler-steps`).
    pub euler_steps: bool,
    /// Also tabulate how the contact's k and c change the vertical force (`--kc-table`).
    pub kc_table: bool,
}

impl SevenLinkRequest {
    /// The trial with every option at the command line's default.
    pub fn new(trial: impl Into<PathBuf>) -> SevenLinkRequest {
        SevenLinkRequest {
            trial: trial.into(),
            body: "table3".into(),
            stride: 1,
            strides: 1,
            integrator: "dop853".into(),
            dt: 1e-4,
            tol: 1e-8,
            k: None,
            c: None,
            fit: true,
            tracked: false,
            kp: 2000.0,
            kd: 60.0,
            euler_steps: false,
            kc_table: false,
        }
    }

    /// The integrator's options.
    pub fn options(&self) -> Result<Options> {
        let Some(method) = Method::parse(&self.integrator) else {
            return Err(bad_option(
                "--integrator",
                format!(
                    "unknown integrator '{}'; choose one of: euler, rk4, dopri5, dop853",
                    self.integrator
                ),
            ));
        };
        let (dt, tol) = (self.dt, self.tol);
        if !(dt.is_finite() && dt > 0.0 && dt <= SAMPLE_DT) {
            return Err(bad_option("--dt", format!("--dt {dt} is out of range; valid: (0, {SAMPLE_DT}] s")));
        }
        if !(tol.is_finite() && (1e-14..=1e-2).contains(&tol)) {
            return Err(bad_option("--tol", format!("--tol {tol} is out of range; valid: 1e-14 to 1e-2")));
        }
        Ok(Options { method, dt, rtol: tol, atol: tol, ..Options::default() })
    }

    /// Every option that needs no file checked.
    pub fn check(&self) -> Result<Options> {
        let opts = self.options()?;
        if !(1..=20).contains(&self.strides) {
            return Err(bad_option(
                "--strides",
                format!("--strides {} is out of range; valid: 1 to 20", self.strides),
            ));
        }
        for (name, v) in [("--kp", self.kp), ("--kd", self.kd)] {
            if !(v.is_finite() && (0.0..=1e6).contains(&v)) {
                return Err(bad_option(name, format!("{name} {v} is out of range; valid: 0 to 1e6")));
            }
        }
        Ok(opts)
    }

    /// The body for a subject of `mass` \[kg\], with the contact's k and c set.
    pub fn body(&self, mass: f64) -> Result<SevenLinkBody> {
        let mut b = match SevenLinkBody::builtin(&self.body) {
            Some(mut b) => {
                if self.body == "winter" {
                    b = SevenLinkBody::winter(mass, SUBJECT_HEIGHT);
                }
                b.upper_body.body_mass = mass;
                b
            }
            None if self.body.ends_with(".toml") => SevenLinkBody::from_toml(Path::new(&self.body))?,
            None => {
                return Err(bad_option(
                    "--body",
                    format!("--body {}: unknown body; give table3, winter or a .toml body file", self.body),
                ));
            }
        };
        if let Some(k) = self.k {
            b.contact.stiffness = k;
        }
        if let Some(c) = self.c {
            b.contact.damping = c;
        }
        b.check()?;
        Ok(b)
    }
}

/// The model on the trial's stride: the prescribed run and, asked for, the tracked one.
#[derive(Debug, Clone)]
pub struct SevenLinkRun {
    /// The model (with the feet as fitted).
    pub model: SevenLink,
    /// The measured stride (with the ankle offsets of the fit).
    pub motion: GaitMotion,
    pub fit: Option<FootFit>,
    pub options: Options,
    /// Prescribed joints, base free in x and y.
    pub prescribed: Run,
    /// Torque-driven joints with PD tracking, and its gains.
    pub tracked: Option<(Run, Gains)>,
    /// Euler's steps against dop853, asked for.
    pub euler_steps: Option<EulerSteps>,
    /// The k-c table, asked for (with the run's integrator).
    pub kc_table: Option<Vec<KcRow>>,
}

/// A column of [`SevenLinkRun::columns`]: its name and one value a sample.
pub type Column = (&'static str, Vec<f64>);

/// The column names of [`SevenLinkRun::columns`], in order.
pub const COLUMNS: [&str; 24] = [
    "t_s",
    "percent",
    "x_m",
    "y_m",
    "hip_l_rad",
    "knee_l_rad",
    "ankle_l_rad",
    "hip_r_rad",
    "knee_r_rad",
    "ankle_r_rad",
    "com_x_m",
    "com_y_m",
    "grf_l_x_n",
    "grf_l_y_n",
    "grf_r_x_n",
    "grf_r_y_n",
    "vertical_bw",
    "plates_bw",
    "torque_hip_l_nm",
    "torque_knee_l_nm",
    "torque_ankle_l_nm",
    "torque_hip_r_nm",
    "torque_knee_r_nm",
    "torque_ankle_r_nm",
];

impl SevenLinkRun {
    /// The model's weight \[N\].
    pub fn weight(&self) -> f64 {
        self.model.weight()
    }

    /// The run `--out` writes and `--plot` draws: the tracked one if there is one.
    pub fn shown(&self) -> &Run {
        self.tracked.as_ref().map_or(&self.prescribed, |(r, _)| r)
    }

    /// Share of the stride \[%\] at `t` from its start.
    pub fn percent(&self, t: f64) -> f64 {
        100.0 * t / self.motion.period
    }

    /// The tracked run's largest joint angle error from the measured stride \[rad\].
    pub fn tracking_error(&self, r: &Run) -> f64 {
        r.samples
            .iter()
            .flat_map(|s| {
                let (qr, _, _) = self.motion.eval(s.t);
                (0..6).map(move |j| (s.q[2 + j] - qr[j]).abs())
            })
            .fold(0.0, f64::max)
    }

    /// The feedback's share of the joint torques (RMS over the samples and joints).
    pub fn feedback_share(r: &Run) -> f64 {
        let rms =
            |f: &dyn Fn(&Sample) -> [f64; 6]| r.samples.iter().flat_map(f).map(|x| x * x).sum::<f64>().sqrt();
        rms(&|s| s.feedback) / rms(&|s| s.torque)
    }

    /// The columns of [`COLUMNS`] for the run `r`, one value every [`SAMPLE_DT`]: time,
    /// % of the stride, the eight coordinates, the mass centre, each foot's ground force, the
    /// total vertical force and the plates' in body weights, and the six joint torques.
    pub fn columns(&self, r: &Run) -> Vec<Column> {
        let w = self.weight();
        let period = self.motion.period;
        let mut values: Vec<Vec<f64>> = vec![Vec::with_capacity(r.samples.len()); COLUMNS.len()];
        for x in &r.samples {
            let tf = x.t.rem_euclid(period);
            let mut row = vec![x.t, self.percent(tf)];
            row.extend(x.q);
            row.extend(x.com);
            row.extend(x.grf.iter().flatten());
            row.push(x.vertical() / w);
            row.push(self.motion.plate_vertical_bw(tf));
            row.extend(x.torque);
            for (v, c) in row.into_iter().zip(values.iter_mut()) {
                c.push(v);
            }
        }
        COLUMNS.into_iter().zip(values).collect()
    }

    /// The CSV `--out` writes: the columns of [`SevenLinkRun::shown`], every number in its
    /// shortest form that reads back exactly.
    pub fn csv(&self) -> String {
        let columns = self.columns(self.shown());
        let mut s = COLUMNS.join(",");
        s.push('\n');
        let rows = columns.first().map_or(0, |c| c.1.len());
        for i in 0..rows {
            let row: Vec<String> = columns.iter().map(|(_, v)| crate::io::shortest(v[i])).collect();
            s.push_str(&row.join(","));
            s.push('\n');
        }
        s
    }
}

/// Read the stride, build the body and the model, fit the feet and run the model as the
/// request asks.
pub fn seven_link_trial(r: &SevenLinkRequest) -> Result<SevenLinkRun> {
    let options = r.check()?;
    let mut motion = GaitMotion::from_file(&r.trial, r.stride)?;
    let body = r.body(motion.mass_kg)?;
    let mut model = SevenLink::new(&body)?;
    let fit = if r.fit { fit_feet(&mut model, &mut motion) } else { None };
    let failed = |what: &str| {
        let what = what.to_string();
        move |error| HumanError::Run { what, error }
    };
    let prescribed = run_prescribed(&model, &motion, options, SAMPLE_DT, r.strides)
        .map_err(failed("the prescribed-motion run failed"))?;
    let tracked = if r.tracked {
        let gains = Gains { kp: r.kp, kd: r.kd };
        let run = run_tracked(&model, &motion, &prescribed, gains, options, SAMPLE_DT, r.strides)
            .map_err(failed("the tracked run failed"))?;
        Some((run, gains))
    } else {
        None
    };
    let euler_steps = if r.euler_steps { Some(euler_steps(&model, &motion)?) } else { None };
    let kc_table = if r.kc_table { Some(kc_table(&model, &motion, options)?) } else { None };
    Ok(SevenLinkRun { model, motion, fit, options, prescribed, tracked, euler_steps, kc_table })
}
