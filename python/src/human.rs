//! The human models from Python: whole-body inverse dynamics of a C3D trial and the
//! nine-segment model's forward simulation (`ambler human inverse`, `ambler human simulate`),
//! and the seven-link model on spring-damper feet (`ambler human seven-link`), each through the
//! library call the command makes, returned as numpy arrays.

use crate::convert::{matrix, vector};
use crate::errors::{computation, parameter, trial_file};
use ambler::biomech::BiomechError;
use ambler::biomech::io::C3d;
use ambler::human::body::HumanBody;
use ambler::human::error::HumanError;
use ambler::human::inverse::{clinical_moments, whole_body_inverse};
use ambler::human::nine_segment::NineSegment;
use ambler::human::seven_link::SevenLinkError;
use ambler::human::seven_link_request::{SevenLinkRequest, SevenLinkRun, seven_link_trial};
use ambler::human::seven_link_sim::Run;
use ambler::human::simulate::{DRIVEN_NAMES, Moments};
use ambler::human::simulate_request::{SimulateRequest, simulate_trial};
use ambler::human::trial_motion::{default_settings, trial_motion};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

/// The exception for a human-model error.
fn from_human(e: HumanError) -> PyErr {
    let message = e.to_string();
    match e {
        HumanError::Unreadable { .. }
        | HumanError::Biomech(
            BiomechError::Unreadable { .. }
            | BiomechError::NotC3d { .. }
            | BiomechError::Truncated { .. }
            | BiomechError::BadParameter { .. }
            | BiomechError::BadLine { .. },
        ) => trial_file(message),
        HumanError::SevenLink(SevenLinkError::File { .. }) => trial_file(message),
        HumanError::OutOfRange { .. }
        | HumanError::Invalid { .. }
        | HumanError::BadOption { .. }
        | HumanError::Biomech(_)
        | HumanError::SevenLink(SevenLinkError::BadValue { .. }) => parameter(message),
        HumanError::Multibody(_)
        | HumanError::Tree(_)
        | HumanError::Run { .. }
        | HumanError::SevenLink(SevenLinkError::Tree(_)) => computation(message),
    }
}

const SIDES: [&str; 2] = ["left", "right"];
const JOINTS: [&str; 3] = ["hip", "knee", "ankle"];

/// `ambler human inverse FILE [--body BODY]` as a dict: per frame the phase, the ground wrench
/// the motion needs and the plates' sum, and per side the hip, knee and ankle moments [N m/kg]
/// (flexion and plantarflexion positive) with the plates and with kinematics alone.
#[pyfunction]
#[pyo3(signature = (file, body = None))]
pub fn human_inverse<'py>(
    py: Python<'py>,
    file: std::path::PathBuf,
    body: Option<std::path::PathBuf>,
) -> PyResult<Bound<'py, PyDict>> {
    let computed = py.detach(|| -> Result<_, HumanError> {
        let (body, body_name) = HumanBody::load(body.as_deref())?;
        let c3d = C3d::read(&file)?;
        let motion = trial_motion(&c3d, &default_settings(None))?;
        let mut model = NineSegment::new(&body)?;
        let wb = whole_body_inverse(&mut model, &motion)?;
        let newton = wb.newton_rms_bw(body.gravity);
        Ok((body, body_name, motion.belt_speed, wb, newton))
    });
    let (body, body_name, belt_speed, wb, newton) = computed.map_err(from_human)?;
    let d = PyDict::new(py);
    d.set_item("body", &body.name)?;
    d.set_item("body_file", body_name)?;
    d.set_item("mass_kg", wb.mass_kg)?;
    d.set_item("belt_speed_m_s", belt_speed)?;
    d.set_item("newton_rms_bw", (newton[0], newton[1]))?;
    let frames = &wb.frames;
    d.set_item("time_s", vector(py, &frames.iter().map(|f| f.time).collect::<Vec<_>>()))?;
    d.set_item("phase", frames.iter().map(|f| f.phase.label()).collect::<Vec<_>>())?;
    d.set_item("double_support", frames.iter().map(|f| f.phase.double_support()).collect::<Vec<_>>())?;
    d.set_item("trailing_share", vector(py, &frames.iter().map(|f| f.share).collect::<Vec<_>>()))?;
    d.set_item("model_grf", matrix(py, &frames.iter().map(|f| f.model_grf).collect::<Vec<_>>()))?;
    d.set_item("plates_grf", matrix(py, &frames.iter().map(|f| f.plates_grf).collect::<Vec<_>>()))?;
    let plates: Vec<_> = frames.iter().map(|f| clinical_moments(&f.moments_plates, wb.mass_kg)).collect();
    let kinematic: Vec<_> =
        frames.iter().map(|f| clinical_moments(&f.moments_kinematic, wb.mass_kg)).collect();
    let sides = PyDict::new(py);
    for (s, side) in SIDES.iter().enumerate() {
        let sd = PyDict::new(py);
        for (how, m) in [("plates", &plates), ("kinematic", &kinematic)] {
            for (j, joint) in JOINTS.iter().enumerate() {
                let v: Vec<f64> = m.iter().map(|f| f[s][j]).collect();
                sd.set_item(format!("{joint}_moment_{how}_Nm_per_kg"), vector(py, &v))?;
            }
        }
        sd.set_item(
            "kinematic_grf",
            matrix(py, &frames.iter().map(|f| f.feet_kinematic[s]).collect::<Vec<_>>()),
        )?;
        sides.set_item(*side, sd)?;
    }
    d.set_item("sides", sides)?;
    Ok(d)
}

/// The integrator's work as a dict: steps, rejected, rhs_evals.
fn stats<'py>(py: Python<'py>, s: &ambler::num::Stats) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("steps", s.accepted)?;
    d.set_item("rejected", s.rejected)?;
    d.set_item("rhs_evals", s.rhs_evals)?;
    Ok(d)
}

/// `ambler human simulate FILE` with the same options, as a dict: what `--json` prints, the
/// phase of every frame and the columns of `--out FILE.csv`.
#[pyfunction]
#[pyo3(signature = (file, body = None, track = "none".to_string(), kp = None, kd = None,
                    moments = "plates".to_string(), gravity = None, stride = 1, tol = 1e-8,
                    integrator = "dop853".to_string()))]
#[allow(clippy::too_many_arguments)]
pub fn human_simulate<'py>(
    py: Python<'py>,
    file: PathBuf,
    body: Option<PathBuf>,
    track: String,
    kp: Option<f64>,
    kd: Option<f64>,
    moments: String,
    gravity: Option<f64>,
    stride: usize,
    tol: f64,
    integrator: String,
) -> PyResult<Bound<'py, PyDict>> {
    let request = SimulateRequest { file, body, track, kp, kd, moments, gravity, stride, tol, integrator };
    let run = py.detach(|| simulate_trial(&request)).map_err(from_human)?;
    let sim = &run.sim;
    let d = PyDict::new(py);
    d.set_item("trial", &run.path)?;
    d.set_item("body", &run.body.name)?;
    d.set_item("body_file", &run.body_name)?;
    d.set_item("mass_kg", run.body.mass_kg)?;
    d.set_item("gravity", run.body.gravity)?;
    d.set_item("stride", sim.settings.stride)?;
    d.set_item("start_s", sim.start)?;
    d.set_item("end_s", sim.end)?;
    d.set_item("tracking", sim.settings.tracking.label())?;
    d.set_item(
        "moments",
        match sim.settings.moments {
            Moments::Plates => "plates",
            Moments::Kinematic => "kinematic",
        },
    )?;
    d.set_item("tolerance", sim.settings.tol)?;
    d.set_item("integrator", sim.settings.stepper.label())?;
    d.set_item("stopped", sim.stopped.clone())?;
    let departure = match &sim.departure {
        Some(dep) => {
            let x = PyDict::new(py);
            x.set_item("joint", dep.joint)?;
            x.set_item("time_s", dep.time)?;
            x.set_item("percent", dep.percent)?;
            x.set_item("threshold_deg", sim.settings.departure.to_degrees())?;
            Some(x)
        }
        None => None,
    };
    d.set_item("departure", departure)?;
    let (rms, hat) = sim.rms_errors();
    let r = PyDict::new(py);
    for (n, v) in DRIVEN_NAMES.iter().zip(rms) {
        r.set_item(*n, v.to_degrees())?;
    }
    d.set_item("rms_error_deg", r)?;
    d.set_item("rms_hat_error_deg", hat.to_degrees())?;
    d.set_item("feedback_share", sim.feedback_share())?;
    let (first_bad, bad) = sim.unphysical_contacts();
    d.set_item("unphysical_contact_frames", bad)?;
    d.set_item("first_unphysical_contact_s", first_bad.map(|s| s.time))?;
    d.set_item("phase_changes", sim.phase_changes)?;
    d.set_item("stats", stats(py, &sim.stats)?)?;
    d.set_item("phase", run.phases())?;
    let columns = PyDict::new(py);
    for (name, values) in run.columns() {
        columns.set_item(name, vector(py, &values))?;
    }
    d.set_item("columns", columns)?;
    Ok(d)
}

/// One run of the seven-link model as a dict: its columns (of `--out FILE.csv`) and the
/// integrator's work.
fn seven_link_run<'py>(py: Python<'py>, run: &SevenLinkRun, r: &Run) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let columns = PyDict::new(py);
    for (name, values) in run.columns(r) {
        columns.set_item(name, vector(py, &values))?;
    }
    d.set_item("columns", columns)?;
    d.set_item("stats", stats(py, &r.stats)?)?;
    Ok(d)
}

/// `ambler human seven-link TRIAL` with the same options, as a dict: the model, the stride,
/// the fit of the feet, and the prescribed run (and the tracked one with `tracked`). Every
/// argument is given: the defaults are `ambler.seven_link`'s (`ambler/human.py`).
#[pyfunction]
#[allow(clippy::too_many_arguments)]
pub fn seven_link<'py>(
    py: Python<'py>,
    trial: PathBuf,
    body: String,
    stride: usize,
    strides: usize,
    integrator: String,
    dt: f64,
    tol: f64,
    k: Option<f64>,
    c: Option<f64>,
    fit: bool,
    tracked: bool,
    kp: f64,
    kd: f64,
    euler_steps: bool,
    kc_table: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let request = SevenLinkRequest {
        trial,
        body,
        stride,
        strides,
        integrator,
        dt,
        tol,
        k,
        c,
        fit,
        tracked,
        kp,
        kd,
        euler_steps,
        kc_table,
    };
    let run = py.detach(|| seven_link_trial(&request)).map_err(from_human)?;
    let (sl, motion) = (&run.model, &run.motion);
    let d = PyDict::new(py);
    d.set_item("body", &request.body)?;
    d.set_item("mass_kg", sl.mass())?;
    d.set_item("upper_mass_kg", sl.body.upper_mass())?;
    d.set_item("weight_n", run.weight())?;
    let contact = &sl.body.contact;
    d.set_item("contact", (contact.stiffness, contact.damping, contact.friction))?;
    d.set_item("stride_start_s", motion.t0)?;
    d.set_item("period_s", motion.period)?;
    d.set_item("events", motion.events.clone())?;
    d.set_item("fit", run.fit.map(|f| (f.ankle_offset, f.sole_shift)))?;
    d.set_item("prescribed", seven_link_run(py, &run, &run.prescribed)?)?;
    let tracked = match &run.tracked {
        Some((r, gains)) => {
            let t = seven_link_run(py, &run, r)?;
            t.set_item("kp", gains.kp)?;
            t.set_item("kd", gains.kd)?;
            t.set_item("tracking_error_rad", run.tracking_error(r))?;
            t.set_item("feedback_share", SevenLinkRun::feedback_share(r))?;
            Some(t)
        }
        None => None,
    };
    d.set_item("tracked", tracked)?;
    // `--euler-steps`: (step [s], RMS vertical force error [BW] or None, why it failed or None)
    let euler = run.euler_steps.as_ref().map(|e| {
        let steps: Vec<(f64, Option<f64>, Option<String>)> = e
            .steps
            .iter()
            .map(|s| (s.dt, s.rms_bw.as_ref().ok().copied(), s.rms_bw.as_ref().err().cloned()))
            .collect();
        (e.reference_steps, steps)
    });
    d.set_item("euler_steps", euler)?;
    // `--kc-table`: (k, c, (first max, minimum, second max) or None, largest, plates RMS) [BW]
    let kc = run.kc_table.as_ref().map(|rows| {
        rows.iter()
            .map(|r| {
                let h = r.humps.map(|h| (h.first_max.1, h.minimum.1, h.second_max.1));
                (r.k, r.c, h, r.largest_bw, r.plates_rms_bw)
            })
            .collect::<Vec<_>>()
    });
    d.set_item("kc_table", kc)?;
    Ok(d)
}
