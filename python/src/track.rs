//! Coloured-marker tracking from Python: a folder of frames, a GIF or a video through
//! [`ambler::vision::track_request::track_frames`], the call `ambler track` makes, returned as
//! numpy arrays.

use crate::convert::vector;
use crate::errors::{computation, from_ambler, parameter, trial_file};
use ambler::vision::VisionError;
use ambler::vision::compare::FRACTIONS;
use ambler::vision::track_request::{TrackRequest, track_frames};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

/// The exception for a tracking error: frames that cannot be read are a file error, a bad
/// marker set or option a parameter error, a failed write a computation error.
fn from_vision(e: VisionError) -> PyErr {
    use VisionError::*;
    let message = e.to_string();
    match e {
        NotFound { .. }
        | Read { .. }
        | Decode { .. }
        | NoFrames { .. }
        | MixedSizes { .. }
        | FfmpegMissing { .. }
        | Ffmpeg { .. } => trial_file(message),
        MarkerSet { .. }
        | MarkerRange { .. }
        | UnknownMarker { .. }
        | NeverFound { .. }
        | BadFps { .. }
        | Invalid { .. }
        | BadOption { .. } => parameter(message),
        Walker(e) => from_ambler(e),
        Write { .. } => computation(message),
    }
}

/// One array per angle, as a dict `{angle: array}`.
fn per_angle<'py>(py: Python<'py>, names: &[String], values: &[Vec<f64>]) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (n, v) in names.iter().zip(values) {
        d.set_item(n, vector(py, v))?;
    }
    Ok(d)
}

/// `ambler track FRAMES --markers SET` with the same options, as a dict: the frames, per
/// marker its positions (pixels and metres) and flags, per angle its values, rates,
/// accelerations and flags (the columns of `--out FILE.csv`), and the comparison with
/// `compare`'s gait.
#[pyfunction]
#[pyo3(signature = (frames, markers, fps = None, fill = None, compare = None, set = Vec::new()))]
pub fn track<'py>(
    py: Python<'py>,
    frames: PathBuf,
    markers: PathBuf,
    fps: Option<f64>,
    fill: Option<String>,
    compare: Option<String>,
    set: Vec<String>,
) -> PyResult<Bound<'py, PyDict>> {
    let request = TrackRequest { frames, markers, fps, fill, compare, set };
    let run = py.detach(|| track_frames(&request)).map_err(from_vision)?;
    let tr = &run.tracking;
    let d = PyDict::new(py);
    d.set_item("frames", tr.info.count)?;
    d.set_item("size", (tr.info.width, tr.info.height))?;
    d.set_item("fps", tr.fps)?;
    d.set_item("fps_from", if request.fps.is_some() { "fps" } else { "the file's rate" })?;
    d.set_item("metres_per_pixel", tr.metres_per_pixel)?;
    d.set_item("origin_px", (tr.origin[0], tr.origin[1]))?;
    d.set_item("fill", run.set.limits.fill.name())?;
    d.set_item("max_gap", run.set.limits.max_gap)?;
    d.set_item("time_s", vector(py, &(0..tr.info.count).map(|i| tr.time(i)).collect::<Vec<_>>()))?;
    let markers = PyDict::new(py);
    for (k, t) in tr.tracks.iter().enumerate() {
        let m = PyDict::new(py);
        let metres: Vec<[f64; 2]> = t.px.iter().map(|p| tr.metres(*p)).collect();
        m.set_item("x_px", vector(py, &t.px.iter().map(|p| p[0]).collect::<Vec<_>>()))?;
        m.set_item("y_px", vector(py, &t.px.iter().map(|p| p[1]).collect::<Vec<_>>()))?;
        m.set_item("x_m", vector(py, &metres.iter().map(|p| p[0]).collect::<Vec<_>>()))?;
        m.set_item("y_m", vector(py, &metres.iter().map(|p| p[1]).collect::<Vec<_>>()))?;
        m.set_item("area_px", vector(py, &t.area))?;
        m.set_item("flag", t.flags.iter().map(|f| f.name()).collect::<Vec<_>>())?;
        m.set_item("partly_hidden", tr.dropped[k])?;
        markers.set_item(&t.name, m)?;
    }
    d.set_item("markers", markers)?;
    let angles = PyDict::new(py);
    for a in &tr.angles {
        let x = PyDict::new(py);
        x.set_item("rad", vector(py, &a.angle))?;
        x.set_item("rate_rad_s", vector(py, &a.rate))?;
        x.set_item("acc_rad_s2", vector(py, &a.acc))?;
        x.set_item("flag", a.flags.iter().map(|f| f.name()).collect::<Vec<_>>())?;
        angles.set_item(&a.name, x)?;
    }
    d.set_item("angles", angles)?;
    let names: Vec<String> = tr.angles.iter().map(|a| a.name.clone()).collect();
    let comparison = match &run.comparison {
        Some((model, c)) => {
            let x = PyDict::new(py);
            x.set_item("model", model)?;
            x.set_item("shift_s", c.shift)?;
            let rms = PyDict::new(py);
            for (n, r) in names.iter().zip(&c.rms) {
                rms.set_item(n, *r)?;
            }
            x.set_item("rms_rad", rms)?;
            x.set_item("frames", c.frames)?;
            x.set_item("model_rad", per_angle(py, &names, &c.model)?)?;
            let step = match &c.step {
                Some(s) => {
                    let st = PyDict::new(py);
                    st.set_item("start_s", s.start)?;
                    st.set_item("period_s", s.period)?;
                    st.set_item("fractions", vector(py, &FRACTIONS))?;
                    st.set_item("tracked", per_angle(py, &names, &s.tracked)?)?;
                    st.set_item("model", per_angle(py, &names, &s.model)?)?;
                    Some(st)
                }
                None => None,
            };
            x.set_item("step", step)?;
            Some(x)
        }
        None => None,
    };
    d.set_item("comparison", comparison)?;
    Ok(d)
}
