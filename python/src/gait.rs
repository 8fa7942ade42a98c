//! The gait lab from Python: a trial through [`ambler::biomech::lab::analyse`], the call
//! `ambler gait inverse` and `ambler gait cycle` make, returned as numpy arrays.

use crate::convert::vector;
use crate::errors::{computation, parameter};
use ambler::biomech::BiomechError;
use ambler::biomech::lab::{Analysis, CYCLE_POINTS, TrialRequest, analyse};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The exception for a gait-lab error: a file that cannot be read or holds the wrong thing is
/// a file error, a bad option a parameter error.
fn from_biomech(e: BiomechError) -> PyErr {
    use BiomechError::*;
    let message = e.to_string();
    match e {
        OutOfRange { .. } | Invalid { .. } | UnknownMarker { .. } | UnknownChannel { .. } => {
            parameter(message)
        }
        Unreadable { .. } | NotC3d { .. } | Truncated { .. } | BadParameter { .. } | BadLine { .. } => {
            crate::errors::trial_file(message)
        }
        EmptyChannel { .. } => computation(message),
    }
}

/// `ambler gait inverse FILE` with the same options, as a dict: the trial's description,
/// and per side the per-sample columns (as `--out FILE.csv` names them), the events and the
/// mean cycle of every report quantity.
#[pyfunction]
#[pyo3(signature = (file, mass = None, cutoff = None, filter = None, segments = None, preset = None,
                    side = "both".to_string(), joint_centres = None, moments = None))]
#[allow(clippy::too_many_arguments)]
pub fn gait_trial<'py>(
    py: Python<'py>,
    file: std::path::PathBuf,
    mass: Option<f64>,
    cutoff: Option<f64>,
    filter: Option<String>,
    segments: Option<String>,
    preset: Option<String>,
    side: String,
    joint_centres: Option<String>,
    moments: Option<String>,
) -> PyResult<Bound<'py, PyDict>> {
    let request = TrialRequest { file, mass, cutoff, filter, segments, preset, side, joint_centres, moments };
    let a = py.detach(|| analyse(&request)).map_err(from_biomech)?;
    trial_dict(py, &a)
}

fn trial_dict<'py>(py: Python<'py>, a: &Analysis) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("file", &a.file)?;
    d.set_item("description", &a.description)?;
    d.set_item("mass_kg", a.mass_kg)?;
    d.set_item("mass_source", &a.mass_source)?;
    d.set_item("model", &a.model)?;
    d.set_item("segments", &a.anthro.source)?;
    d.set_item("filter", a.filter_name())?;
    d.set_item("cutoff_hz", a.filter.cutoff_hz)?;
    d.set_item("whole_stride_vertical_bw", a.whole_stride_vertical_bw)?;
    let sides = PyDict::new(py);
    for s in &a.sides {
        let sd = PyDict::new(py);
        sd.set_item("time_s", vector(py, &s.result.time))?;
        let columns = PyDict::new(py);
        for (name, values) in s.columns("") {
            columns.set_item(name, vector(py, &values))?;
        }
        sd.set_item("columns", columns)?;
        sd.set_item("vertical_grf_bw", vector(py, &s.vertical_grf_bw))?;
        sd.set_item("foot_strikes_s", vector(py, &s.strikes))?;
        sd.set_item("foot_offs_s", vector(py, &s.offs))?;
        sd.set_item("events_from", &s.event_source)?;
        sd.set_item("strides", s.strides().len())?;
        sd.set_item("stride_time_s", s.stride_time())?;
        sd.set_item("stance_percent", s.stance())?;
        let cycle = PyDict::new(py);
        for (name, unit, band) in s.cycle_bands() {
            let b = PyDict::new(py);
            b.set_item("unit", unit)?;
            b.set_item("mean", vector(py, &band.mean))?;
            b.set_item("sd", vector(py, &band.sd))?;
            cycle.set_item(name, b)?;
        }
        sd.set_item("cycle", cycle)?;
        sides.set_item(s.side, sd)?;
    }
    d.set_item("sides", sides)?;
    d.set_item("cycle_points", CYCLE_POINTS)?;
    Ok(d)
}
